//! SVG line plots (plotters' SVG backend; text is emitted as SVG `<text>`,
//! so no font files are needed).

use crate::ReportError;
use plotters::prelude::*;
use std::path::Path;

/// One curve: legend label and points.
pub struct Series {
    /// Legend label.
    pub label: String,
    /// `(x, y)` points, in order.
    pub points: Vec<(f64, f64)>,
    /// Drawn as unjoined markers (a scatter plot) instead of a line.
    pub scatter: bool,
}

/// Axis scale.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Linear axis.
    Linear,
    /// Base-10 logarithmic axis (non-positive values are dropped).
    Log,
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn range(series: &[Series], pick: impl Fn(&(f64, f64)) -> f64, scale: Scale) -> (f64, f64) {
    let vals = series.iter().flat_map(|s| s.points.iter().map(&pick)).filter(|v| v.is_finite());
    let vals: Vec<f64> = match scale {
        Scale::Linear => vals.collect(),
        Scale::Log => vals.filter(|v| *v > 0.0).collect(),
    };
    let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    match scale {
        Scale::Linear => {
            let pad = ((hi - lo) * 0.05).max(1e-12);
            (lo - pad, hi + pad)
        }
        Scale::Log => (lo / 2.0, hi * 2.0),
    }
}

/// A tick label: `1e-7` style at the decades of a log axis (plotters'
/// default prints binary round-off digits there), `0` on a linear axis
/// for a value below a millionth of the axis `span` (a tick at binary
/// round-off of zero, `-2.2e-16`, otherwise prints as such), else the
/// value rounded to six significant digits (in `1.5e-5` form outside
/// `[1e-3, 1e6)`).
fn tick(v: f64, scale: Scale, span: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if scale == Scale::Linear && v.abs() < 1e-6 * span.abs() {
        return "0".into();
    }
    let e = v.abs().log10();
    if scale == Scale::Log && (e - e.round()).abs() < 1e-6 {
        return format!("1e{}", e.round());
    }
    let m = 10f64.powi(5 - e.floor() as i32);
    let rounded = (v * m).round() / m;
    if (-3.0..6.0).contains(&e.floor()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// The axes of a plot: label and scale of `x`, then of `y`.
#[derive(Clone, Copy)]
pub struct Axes<'a> {
    /// Label and scale of the horizontal axis.
    pub x: (&'a str, Scale),
    /// Label and scale of the vertical axis.
    pub y: (&'a str, Scale),
}

/// Worst frequency error against cost, both on log axes (section 4).
pub const ERROR_VS_COST: Axes<'static> =
    Axes { x: ("CPU s per simulated s", Scale::Log), y: ("max(|err omega_1|, |err omega_2|)", Scale::Log) };

impl Axes<'_> {
    /// Draws `series` on these axes to `path` ([`lines`]).
    ///
    /// # Errors
    /// [`ReportError::Plot`] when plotters fails.
    pub fn draw(&self, path: &Path, title: &str, series: &[Series]) -> Result<(), ReportError> {
        lines(path, title, self.x, self.y, series)
    }
}

/// The legend box of every plot, upper left.
fn legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| e.to_string())
}

/// Draws a line plot to `path`.
///
/// # Errors
/// [`ReportError::Plot`] when plotters fails.
pub fn lines(
    path: &Path,
    title: &str,
    (xlabel, xscale): (&str, Scale),
    (ylabel, yscale): (&str, Scale),
    series: &[Series],
) -> Result<(), ReportError> {
    let err = |e: String| ReportError::Plot { path: path.into(), reason: e };
    let root = SVGBackend::new(path, (800, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
    let (x0, x1) = range(series, |p| p.0, xscale);
    let (y0, y1) = range(series, |p| p.1, yscale);
    let keep = |p: &(f64, f64)| {
        p.0.is_finite()
            && p.1.is_finite()
            && (xscale == Scale::Linear || p.0 > 0.0)
            && (yscale == Scale::Linear || p.1 > 0.0)
    };
    macro_rules! draw {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc(xlabel)
                .y_desc(ylabel)
                .x_label_formatter(&|v| tick(*v, xscale, x1 - x0))
                .y_label_formatter(&|v| tick(*v, yscale, y1 - y0))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            for (i, s) in series.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(keep).collect();
                if s.scatter {
                    chart
                        .draw_series(pts.iter().map(|p| Circle::new(*p, 4, color.filled())))
                        .map_err(|e| err(e.to_string()))?
                        .label(s.label.clone())
                        .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
                    continue;
                }
                chart
                    .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                    .map_err(|e| err(e.to_string()))?
                    .label(s.label.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
                if pts.len() <= 40 {
                    chart
                        .draw_series(pts.iter().map(|p| Circle::new(*p, 3, color.filled())))
                        .map_err(|e| err(e.to_string()))?;
                }
            }
            legend(&mut chart).map_err(err)?;
        }};
    }
    macro_rules! builder {
        () => {
            ChartBuilder::on(&root)
                .caption(title, ("sans-serif", 20))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(70)
        };
    }
    match (xscale, yscale) {
        (Scale::Linear, Scale::Linear) => {
            draw!(builder!().build_cartesian_2d(x0..x1, y0..y1).map_err(|e| err(e.to_string()))?)
        }
        (Scale::Linear, Scale::Log) => draw!(builder!()
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
            .map_err(|e| err(e.to_string()))?),
        (Scale::Log, Scale::Linear) => draw!(builder!()
            .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
            .map_err(|e| err(e.to_string()))?),
        (Scale::Log, Scale::Log) => draw!(builder!()
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(|e| err(e.to_string()))?),
    }
    root.present().map_err(|e| err(e.to_string()))?;
    Ok(())
}

/// A Campbell diagram: frequency `curves` in colour, excitation `lines`
/// (`nP`) in grey with their label at the right end, and a text `table`
/// (the crossings) below the chart.
///
/// # Errors
/// [`ReportError::Plot`] when plotters fails.
pub fn campbell_svg(
    path: &Path,
    title: &str,
    curves: &[Series],
    lines: &[Series],
    table: &[String],
) -> Result<(), ReportError> {
    let err = |e: String| ReportError::Plot { path: path.into(), reason: e };
    let table_height = 24 + 16 * u32::try_from(table.len()).unwrap_or(u32::MAX / 32);
    let root = SVGBackend::new(path, (900, 600 + table_height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
    let (chart_area, table_area) = root.split_vertically(600);
    let (x0, x1) = range(curves, |p| p.0, Scale::Linear);
    // One rotor speed: a chart from 0 to twice it (or to 1 rpm at rest),
    // its points drawn as markers below.
    let one_speed = curves.iter().all(|c| c.points.len() <= 1);
    let (x0, x1) = if one_speed { (0.0, if x1 > 0.0 { 2.0 * x1 } else { 1.0 }) } else { (x0, x1) };
    let (_, y1) = range(curves, |p| p.1, Scale::Linear);
    let mut chart = ChartBuilder::on(&chart_area)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0.max(0.0)..x1, 0.0..y1)
        .map_err(|e| err(e.to_string()))?;
    chart
        .configure_mesh()
        .x_desc("rotor speed [rpm]")
        .y_desc("frequency [Hz]")
        .x_label_formatter(&|v| tick(*v, Scale::Linear, x1 - x0))
        .y_label_formatter(&|v| tick(*v, Scale::Linear, y1))
        .draw()
        .map_err(|e| err(e.to_string()))?;
    let grey = RGBColor(150, 150, 150);
    for l in lines {
        // Clip each line to the frequency range so its label stays inside.
        let clipped: Vec<(f64, f64)> = match l.points[..] {
            [(xa, ya), (xb, yb)] if yb > y1 => vec![(xa, ya), (xa + (xb - xa) * (y1 - ya) / (yb - ya), y1)],
            _ => l.points.clone(),
        };
        chart
            .draw_series(LineSeries::new(clipped.clone(), grey.stroke_width(1)))
            .map_err(|e| err(e.to_string()))?;
        if let Some(&end) = clipped.last() {
            chart
                .draw_series(std::iter::once(Text::new(
                    l.label.clone(),
                    end,
                    ("sans-serif", 13).into_font().color(&grey),
                )))
                .map_err(|e| err(e.to_string()))?;
        }
    }
    for (i, s) in curves.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        chart
            .draw_series(LineSeries::new(s.points.clone(), color.stroke_width(2)))
            .map_err(|e| err(e.to_string()))?
            .label(s.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
        if s.points.len() == 1 {
            // A single point draws no line.
            chart
                .draw_series(s.points.iter().map(|&p| Circle::new(p, 4, color.filled())))
                .map_err(|e| err(e.to_string()))?;
        }
    }
    legend(&mut chart).map_err(err)?;
    let style = ("sans-serif", 13).into_font();
    let heading = if table.is_empty() { "No crossings in this range." } else { "Crossings:" };
    table_area
        .draw(&Text::new(heading.to_string(), (20, 4), style.clone()))
        .map_err(|e| err(e.to_string()))?;
    for (i, row) in table.iter().enumerate() {
        let y = 20 + 16 * i32::try_from(i).unwrap_or(i32::MAX / 32);
        table_area.draw(&Text::new(row.clone(), (30, y), style.clone())).map_err(|e| err(e.to_string()))?;
    }
    root.present().map_err(|e| err(e.to_string()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_short_and_zero_is_zero() {
        assert_eq!(tick(-f64::EPSILON, Scale::Linear, 0.6), "0");
        assert_eq!(tick(0.25, Scale::Linear, 1.0), "0.25");
        assert_eq!(tick(1e-7 * (1.0 + 1e-12), Scale::Log, 1.0), "1e-7");
        assert_eq!(tick(1.0 / 3.0, Scale::Linear, 1.0), "0.333333");
        // A genuinely small value on a small axis stays.
        assert_eq!(tick(2e-16, Scale::Linear, 1e-15), "2e-16");
    }
}
