//! Prints the validation table (predicted vs measured error, chosen vs cheapest cost).
use flexhub_advisor::ValidationRow;

fn main() -> Result<(), flexhub_advisor::AdviceError> {
    let t = std::time::Instant::now();
    let rows = flexhub_advisor::validation_set()?;
    println!("{}", ValidationRow::MARKDOWN_HEADER);
    let mut worst: f64 = 1.0;
    for r in &rows {
        println!("{}", r.markdown_row());
        worst = worst.max(r.ratio_factor());
    }
    println!("rows {} worst ratio {worst:.3} in {:?}", rows.len(), t.elapsed());
    Ok(())
}
