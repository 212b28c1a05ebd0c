//! Validation scenes with section tables ([`crate::section`]): the advisor
//! on a table, its choice *simulated* against the geometrically exact
//! reference beam on the same table (`flexhub_reference::ReferenceRun::with_section`,
//! refined as for a uniform tip scene, [`super::tip`]), and the cheapest
//! adequate configuration found by simulation ([`super::search`]).
//!
//! * The tapered Kane blade of `flexhub-reference`'s
//!   `tests/section_second_order.rs` (and `models/advise_tapered_blade.toml`):
//!   10 m, `rhoA` 1.8 -> 0.6 kg/m and `EI` 21000 -> 7000 N m^2 linear
//!   along the span, the Kane spin-up to 6 rad/s in 15 s; the in-plane tip
//!   to 1e-3, 1e-4 and 1e-5 of the length (rungs Stiffened n = 1,
//!   Stiffened n = 3 and, below Stiffened's floor, SecondOrder).
//! * The tapered robot-arm link of `models/tapered_link.toml` (1.2 m, 0.1 m
//!   hub, 0.5 kg gripper, three stations, flap and edge not proportional),
//!   swung from rest to 8 rad/s in 0.4 s (40 rad/s^2 at the peak); the
//!   in-plane tip to 1e-3, 1e-4 and 1e-5 of the length; and the same
//!   swing under 1 g along the spin axis, the tip in both planes to the
//!   same tolerances (the motion is in both planes at once and the link's
//!   flap `EI` is half its edge `EI`).
//!
//! * Frequency scenes (the first two modes, both planes): the tapered blade
//!   over 0..6 rad/s at 1e-3 and 1e-4, and the NREL 5 MW blade
//!   (`models/nrel5mw_blade.toml`, 49 stations) over 0..12.1 rpm at 1e-2,
//!   1e-3 and 1e-4, the chosen beam's simulated free vibration
//!   ([`super::frequency`]) against the table's exact frequencies
//!   (flexhub-exact's non-uniform solver). On the table's own bases
//!   (flexhub-beam's `section` docs) the NREL blade's frequencies converge
//!   as fast as a uniform beam's; on the uniform cantilever's modes that
//!   stood in for them until session 12 the in-plane mode 1 was still 4e-3
//!   off at n = 8 and tolerances below 2e-3 were refused.
//!
//! The reference bends with both of the table's columns, flap out of the
//! plane of rotation and edge in it, on its section frame
//! (`flexhub-reference`'s theory T3b: geometrically exact, no structural
//! twist, a large torsional stiffness), so tables are validated under
//! gravity and in both planes.

use super::{evaluate, in_parallel, ValidationRow};
use crate::request::{AdviceRequest, PlaneSet, Quantity};
use crate::scene::{AdviceScene, Host, MotionEnvelope};
use crate::AdviceError;
use flexhub_beam::Integrator;
use flexhub_exact::{Section, SectionBeam};

/// The tapered Kane blade (module docs).
///
/// # Errors
/// None in practice (the table is fixed); the exact crate's checks.
pub fn tapered_blade() -> Result<SectionBeam, AdviceError> {
    let table = Section::new(vec![0.0, 1.0], vec![1.8, 0.6], vec![21000.0, 7000.0], vec![21000.0, 7000.0])?;
    Ok(SectionBeam::new(table, 10.0, 0.0, 0.0)?)
}

/// The tapered robot-arm link of `models/tapered_link.toml`.
///
/// # Errors
/// None in practice (the table is fixed); the exact crate's checks.
pub fn tapered_link() -> Result<SectionBeam, AdviceError> {
    let table = Section::new(
        vec![0.0, 0.5, 1.0],
        vec![3.0, 2.1, 1.2],
        vec![2.0e4, 9.0e3, 3.0e3],
        vec![4.0e4, 1.8e4, 6.0e3],
    )?;
    Ok(SectionBeam::new(table, 1.2, 0.1, 0.5)?)
}

/// The envelope of a Kane spin-up to `omega_s` in `t_s` (as a `[spinup]` gives it).
fn spinup(omega_s: f64, t_s: f64) -> MotionEnvelope {
    MotionEnvelope {
        min_spin_rate: 0.0,
        max_spin_rate: omega_s,
        max_angular_acceleration: 2.0 * omega_s / t_s,
        gravity: 0.0,
        bandwidth: omega_s.max(std::f64::consts::TAU / t_s),
    }
}

/// Gravity of the table scene under gravity \[m/s^2\] (along `-z`, the spin axis).
pub const GRAVITY: f64 = 9.81;

/// Tolerances of each table scene (relative to the length).
pub const TABLE_TOLERANCES: [f64; 3] = [1e-3, 1e-4, 1e-5];

/// The table scenes: label, scene and request (nothing is run).
///
/// # Errors
/// As [`AdviceScene::with_section`].
pub fn table_scenes() -> Result<Vec<(String, AdviceScene, AdviceRequest)>, AdviceError> {
    let host = Host { dt: 1e-3, integrator: Integrator::ImplicitMidpoint };
    let scenes = [
        (
            "tapered Kane blade, 6 rad/s in 15 s",
            AdviceScene::with_section(tapered_blade()?, spinup(6.0, 15.0), host)?,
        ),
        (
            "tapered link, 8 rad/s in 0.4 s",
            AdviceScene::with_section(tapered_link()?, spinup(8.0, 0.4), host)?,
        ),
    ];
    let mut out = Vec::new();
    for (label, scene) in &scenes {
        for tol in TABLE_TOLERANCES {
            let mut req = AdviceRequest::new(Quantity::TipDeflection, tol);
            req.planes = PlaneSet::InPlane;
            out.push((format!("table: {label}, tip tol {tol:.0e} In"), scene.clone(), req));
        }
    }
    // The link under gravity, both planes: flap and edge differ, and the
    // motion is in both planes at once (the reference's section frame).
    let heavy = MotionEnvelope { gravity: GRAVITY, ..spinup(8.0, 0.4) };
    let link = AdviceScene::with_section(tapered_link()?, heavy, host)?;
    for tol in TABLE_TOLERANCES {
        let req = AdviceRequest::new(Quantity::TipDeflection, tol);
        out.push((
            format!("table: tapered link under 1 g, 8 rad/s in 0.4 s, tip tol {tol:.0e} Both"),
            link.clone(),
            req,
        ));
    }
    // Frequencies, both planes, the first two modes: the tapered blade
    // over its spin-up's range, the NREL 5 MW blade up to its rated 12.1 rpm.
    let rated = 12.1 * std::f64::consts::TAU / 60.0;
    let constant = MotionEnvelope { max_angular_acceleration: 0.0, ..spinup(rated, 1.0) };
    let nrel =
        AdviceScene::with_section(nrel5mw_blade()?, MotionEnvelope { bandwidth: rated, ..constant }, host)?;
    let frequency = [
        ("tapered Kane blade, 0..6 rad/s", &scenes[0].1, 1e-3),
        ("tapered Kane blade, 0..6 rad/s", &scenes[0].1, 1e-4),
        ("NREL 5 MW blade, 0..12.1 rpm", &nrel, 1e-2),
        ("NREL 5 MW blade, 0..12.1 rpm", &nrel, 1e-3),
        ("NREL 5 MW blade, 0..12.1 rpm", &nrel, 1e-4),
    ];
    for (label, scene, tol) in frequency {
        let mut req = AdviceRequest::new(Quantity::Frequency, tol);
        req.modes = 2;
        out.push((format!("table: {label}, freq tol {tol:.0e} k=2"), scene.clone(), req));
    }
    Ok(out)
}

/// The NREL 5 MW blade of `models/nrel5mw_blade.toml` (61.5 m, 1.5 m hub,
/// the 49-station table of `models/nrel5mw_blade.csv`).
///
/// # Errors
/// None in practice (the table is fixed); the exact crate's checks.
pub fn nrel5mw_blade() -> Result<SectionBeam, AdviceError> {
    let table = Section::from_csv_str(include_str!("../../../../models/nrel5mw_blade.csv"))?;
    Ok(SectionBeam::new(table, 61.5, 1.5, 0.0)?)
}

/// Runs the advisor on the table scenes and simulates each choice (and
/// the cheapest-adequate search) against the reference on the table; two threads.
///
/// # Errors
/// The first scene the advisor, a simulation or a reference fails on.
pub fn table_validation() -> Result<Vec<ValidationRow>, AdviceError> {
    in_parallel(&table_scenes()?, |(label, scene, req)| evaluate(label.clone(), scene, req))
        .into_iter()
        .collect()
}
