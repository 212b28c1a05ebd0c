//! Prints the validation table (predicted vs simulated error, chosen vs
//! cheapest simulated-adequate cost): `cargo run --release -p
//! flexhub-advisor --example validation_table [quick|full]` (default full).
use flexhub_advisor::{ValidationRow, ValidationScope};

fn main() -> Result<(), flexhub_advisor::AdviceError> {
    let scope = match std::env::args().nth(1).as_deref() {
        Some("quick") => ValidationScope::Quick,
        _ => ValidationScope::Full,
    };
    let t = std::time::Instant::now();
    let rows = flexhub_advisor::validation_set(scope)?;
    println!("{}", ValidationRow::MARKDOWN_HEADER);
    let mut worst: f64 = 1.0;
    for r in &rows {
        println!(
            "{} adequate={} agree={} cheapest={} peak={:.3e}",
            r.markdown_row(),
            r.adequate(),
            r.agrees(),
            r.cheapest_chosen(),
            r.peak_tip_over_l
        );
        worst = worst.max(r.ratio_factor());
    }
    let count = |f: fn(&ValidationRow) -> bool| rows.iter().filter(|r| f(r)).count();
    println!(
        "rows {} adequate {} agree {} cheapest {} worst ratio {worst:.3} in {:?}",
        rows.len(),
        count(ValidationRow::adequate),
        count(ValidationRow::agrees),
        count(ValidationRow::cheapest_chosen),
        t.elapsed()
    );
    Ok(())
}
