use flexhub_scene::Simulation;
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scene = r#"
    [world]
    t_end = 1.0                  # s
    
    [[body]]
    name = "ground"
    type = "fixed"
    
    [[body]]
    name = "hub"
    shape = "ball"
    radius = 0.3                 # m
    density = 2000.0             # kg/m^3
    angvel = [0.0, 2.0, 0.0]     # rad/s
    gyroscopic = false
    
    [[joint]]
    type = "revolute"
    body1 = "ground"
    body2 = "hub"
    axis = [0.0, 1.0, 0.0]
    
    [[beam]]
    name = "blade"
    host = "hub"
    axis = [0.0, 1.0, 0.0]       # the beam's base z: the spin axis
    direction = [1.0, 0.0, 0.0]  # along the beam
    [beam.properties]
    length = 5.0
    rho_a = 10.0
    ei = 1.0e6
    hub_radius = 0.3
    "#;
    let mut sim = Simulation::from_toml_str(scene, std::path::Path::new("."))?;
    let mut rows = Vec::new();
    let t_end = sim.t_end;
    sim.run(t_end, |row| Ok(rows.push(row.clone())))?;
    assert_eq!(rows.len(), 101); // t = 0, 0.01, ..., 1
    let droop = rows[5].tips[0][2]; // t = 0.05, out of plane: down under gravity
    assert!(droop < 0.0 && droop > -0.05, "{droop}");
    // Nothing acts about the axis: the hub keeps its 2 rad/s (column `hub.wy`),
    // and the energy is kept to rapier's own joint error (7e-4 of it in 1 s
    // at this dt, first order in dt: `flexhub-rapier`'s `tests/hook_unbalanced.rs`).
    let e0 = rows[0].energy;
    for row in &rows {
        let wy = row.bodies[1][11];
        assert!((wy - 2.0).abs() < 0.01, "t = {}: {wy}", row.t);
        assert!((row.energy - e0).abs() < 1e-3 * e0, "t = {}: {} J", row.t, row.energy);
    }
    println!("doc example OK");
    Ok(())
}
