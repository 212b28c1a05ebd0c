//! Prints the validation table (predicted vs measured error, chosen vs cheapest cost).
fn main() -> Result<(), flexhub_advisor::AdviceError> {
    let t = std::time::Instant::now();
    let rows = flexhub_advisor::validation_set()?;
    println!(
        "| scene | choice | predicted | measured | ratio | conservative | cost ns | cheapest | cost ns |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut worst: f64 = 1.0;
    for r in &rows {
        println!(
            "| {} | {} | {:.2e} | {:.2e} | {:.2} | {} | {:.0} | {} | {:.0} |",
            r.label,
            r.choice_text,
            r.predicted_error,
            r.measured_error,
            r.ratio,
            r.conservative,
            r.chosen_cost_ns,
            r.cheapest,
            r.cheapest_cost_ns
        );
        let q = if r.ratio > 1.0 { r.ratio } else { 1.0 / r.ratio };
        worst = worst.max(q);
    }
    println!("rows {} worst ratio {worst:.3} in {:?}", rows.len(), t.elapsed());
    Ok(())
}
