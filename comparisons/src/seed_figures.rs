//! The seed's figures 2-9, regenerated from flexhub-exact, with its four
//! conclusions checked against our numbers, and the published table.

use crate::cells::{Fixed, Num};
use crate::output::{num, Report};
use crate::plot::{lines, Scale, Series};
use crate::{ReportError, ReportOptions};
use flexhub_exact::published::WRIGHT_1982;
use flexhub_exact::{frequencies, mac, mode_shape, Certificate, Plane, Problem};
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;

/// One mode-shape figure: file, title, mode, labelled problems.
type ShapeFigure = (&'static str, &'static str, usize, Vec<(String, Problem)>);

/// In-plane `[omega_1, omega_2]` per eta of a grid.
type Curve = Vec<[f64; 2]>;

/// MAC below which two mode shapes "differ markedly" (seed conclusion 4):
/// at 0.9 more than 30 % of the shape's norm (`sqrt(1 - MAC)`) is
/// orthogonal to the other shape.
const MARKEDLY_DIFFERENT_MAC: f64 = 0.9;

/// How many roots of figs. 2-5 each certificate vouches for.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
struct Certified {
    /// Isolated by the eigenvalue count.
    by_count: usize,
    /// Found by the fallback scan, certified by the node count.
    by_nodes: usize,
}

impl Certified {
    fn add(&mut self, certificates: &[Certificate]) {
        for c in certificates {
            match c {
                Certificate::EigenvalueCount => self.by_count += 1,
                Certificate::NodeCount => self.by_nodes += 1,
            }
        }
    }
}

/// In-plane `omega_1, omega_2` on an eta grid for one `(alpha, mu)`, and
/// the certificates of their roots.
fn sweep(etas: &[f64], alpha: f64, mu: f64, certified: &mut Certified) -> Result<Curve, ReportError> {
    let spectra: Vec<_> = etas
        .par_iter()
        .map(|&eta| Ok(frequencies(&Problem::new(Plane::InPlane, eta, alpha, mu)?, 2)?))
        .collect::<Result<_, ReportError>>()?;
    for s in &spectra {
        certified.add(&s.certificate);
    }
    Ok(spectra.iter().map(|s| [s.omega[0], s.omega[1]]).collect())
}

fn increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

/// One entry of the published table (`published_table.csv`).
#[derive(Serialize)]
struct PublishedRow {
    eta: Num,
    mode: usize,
    wright_1982: Fixed<4>,
    flexhub_exact: Num,
    /// The exact value rounds to the printed 4-decimal one.
    rounds_to_printed: bool,
    /// The 20-digit mpmath value, where tabulated.
    mpmath: Option<Num>,
    /// `(flexhub_exact - mpmath) / mpmath`.
    rel_diff_mpmath: Option<Num>,
}

/// One point of figs. 2-5 (`seed_fig2_5_frequencies.csv`).
#[derive(Serialize)]
struct FrequencyRow {
    eta: Num,
    alpha: Num,
    mu: Num,
    omega1: Num,
    omega2: Num,
}

/// One point of a mode shape of figs. 6-9 (`seed_fig6_9_shapes.csv`).
#[derive(Serialize)]
struct ShapeRow {
    figure: &'static str,
    case: String,
    xi: Num,
    phi: Num,
}

/// The 20-digit mpmath values of `scripts/reference/frobenius_mp.py` (an
/// independent implementation of the series, not this workspace's code;
/// rows `eta,alpha,mu,mode,omega_out`), shared with flexhub-exact's tests.
const MP_REFERENCE: &str = include_str!("../../crates/flexhub-exact/tests/data/mp_reference.csv");

/// The mpmath out-of-plane `omega_mode` at `(eta, alpha = 0, mu = 0)`, if tabulated.
fn mp_reference(eta: f64, mode: usize) -> Option<f64> {
    MP_REFERENCE.lines().skip(1).find_map(|line| {
        let f: Vec<&str> = line.split(',').collect();
        let num = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok());
        let hit = num(0) == Some(eta) && num(1) == Some(0.0) && num(2) == Some(0.0);
        (hit && f.get(3).and_then(|m| m.parse::<usize>().ok()) == Some(mode)).then(|| num(4)).flatten()
    })
}

/// The solver's published accuracy (relative), the criterion of "agrees".
const EXACT_ACCURACY: f64 = 1e-10;

/// The published table against the solver and the mpmath values; returns
/// the README paragraph.
fn published_table(report: &Report) -> Result<String, ReportError> {
    let mut rows = Vec::new();
    for (eta, table) in WRIGHT_1982 {
        let p = Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0)?;
        let s = frequencies(&p, 3)?;
        for (k, (printed, ours)) in table.iter().zip(&s.omega).enumerate() {
            let mp = mp_reference(eta, k + 1);
            rows.push(PublishedRow {
                eta: Num(eta),
                mode: k + 1,
                wright_1982: Fixed(*printed),
                flexhub_exact: Num(*ours),
                // A printed 4-decimal value is right if ours rounds to it.
                rounds_to_printed: (ours - printed).abs() <= 5e-5,
                mpmath: mp.map(Num),
                rel_diff_mpmath: mp.map(|m| Num((ours - m) / m)),
            });
        }
    }
    report.rows("published_table.csv", &rows)?;
    let off: Vec<String> = rows
        .iter()
        .filter(|r| !r.rounds_to_printed)
        .map(|r| {
            let mp = r.mpmath.as_ref().map_or("not tabulated".into(), |m| {
                format!(
                    "{:.10} (the printed value is {:+.2} units of its last digit away)",
                    m.0,
                    (r.wright_1982.0 - m.0) / 1e-4
                )
            });
            format!(
                "eta = {}, mode {}: printed {:.4}, flexhub-exact {:.10}, mpmath {mp}",
                r.eta.0, r.mode, r.wright_1982.0, r.flexhub_exact.0
            )
        })
        .collect();
    let diffs: Vec<f64> = rows.iter().filter_map(|r| r.rel_diff_mpmath.as_ref().map(|d| d.0.abs())).collect();
    let worst = diffs.iter().copied().fold(0.0, f64::max);
    Ok(format!(
        "**Published check** (`published_table.csv`): out-of-plane, alpha = mu = 0, against the table of \
         Wright et al. (1982) as printed in MODEL.md: {} of {} entries agree to every printed digit.{} \
         Against an independent 20-digit mpmath evaluation of the series (`scripts/reference/frobenius_mp.py`, \
         {} of the entries tabulated) flexhub-exact differs by at most {} relative: {} its stated {:.0e}.\n\n",
        rows.len() - off.len(),
        rows.len(),
        if off.is_empty() { String::new() } else { format!(" Not matching: {}.", off.join("; ")) },
        diffs.len(),
        num(worst),
        if worst <= EXACT_ACCURACY { "within" } else { "OUTSIDE" },
        EXACT_ACCURACY
    ))
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let n_eta = if options.quick { 11 } else { 41 };
    let etas: Vec<f64> = (0..n_eta).map(|i| 10.0 * i as f64 / (n_eta - 1) as f64).collect();
    let alphas = [0.0, 0.5, 1.0, 2.0];
    let mus = [0.0, 0.5, 1.0, 2.0];
    let mut figures = String::new();
    let mut certified = Certified::default();
    let (by_alpha, by_mu) = frequency_figures(report, &etas, (&alphas, &mus), &mut certified, &mut figures)?;
    let mut md = String::new();
    md.push_str("## 1. The seed's figures, regenerated from the exact solution\n\n");
    let _ = write!(
        md,
        "In-plane (chordwise) bending, the seed's eq. (20), solved by `flexhub-exact` \
         (Frobenius series with a running error bound, escalating to the stepped compound-matrix \
         expansion). Of the {} roots of figs. 2-5, {} are isolated by the eigenvalue count (a bracket with \
         counts k - 1 and k holds the k-th eigenvalue and no other) and {} by the fallback scan with the node \
         count of the mode shape. Command: `flexhub report` (section `seed_figures`), or point by point \
         `flexhub exact --plane in --eta E --alpha A --mu M --modes 2`.\n\n",
        certified.by_count + certified.by_nodes,
        certified.by_count,
        certified.by_nodes
    );
    // Published table first: the solver against an independent source.
    md.push_str(&published_table(report)?);
    md.push_str(&figures);
    shape_figures(report, &mut md)?;
    md.push_str(&conclusions(&etas, &by_alpha, &by_mu)?.text);
    report.md(&md);
    Ok(())
}

/// Figs. 2-5: frequency against eta, per alpha (mu = 0) and per mu (alpha = 0).
fn frequency_figures(
    report: &Report,
    etas: &[f64],
    (alphas, mus): (&[f64; 4], &[f64; 4]),
    certified: &mut Certified,
    md: &mut String,
) -> Result<(Vec<Curve>, Vec<Curve>), ReportError> {
    // Figures 2-5: frequency vs eta.
    let mut by_alpha = Vec::new();
    for &a in alphas {
        by_alpha.push(sweep(etas, a, 0.0, certified)?);
    }
    let mut by_mu = Vec::new();
    for &m in mus {
        by_mu.push(sweep(etas, 0.0, m, certified)?);
    }
    let mut rows = Vec::new();
    for (i, &eta) in etas.iter().enumerate() {
        let row = |alpha: f64, mu: f64, w: [f64; 2]| FrequencyRow {
            eta: Num(eta),
            alpha: Num(alpha),
            mu: Num(mu),
            omega1: Num(w[0]),
            omega2: Num(w[1]),
        };
        rows.extend(alphas.iter().enumerate().map(|(j, &a)| row(a, 0.0, by_alpha[j][i])));
        rows.extend(mus.iter().enumerate().skip(1).map(|(j, &m)| row(0.0, m, by_mu[j][i])));
    }
    report.rows("seed_fig2_5_frequencies.csv", &rows)?;
    let figs = [
        (
            "seed_fig2_omega1_alpha.svg",
            "Fig. 2: in-plane omega_1 vs eta, mu = 0",
            &by_alpha,
            alphas,
            "alpha",
            0,
        ),
        (
            "seed_fig3_omega2_alpha.svg",
            "Fig. 3: in-plane omega_2 vs eta, mu = 0",
            &by_alpha,
            alphas,
            "alpha",
            1,
        ),
        ("seed_fig4_omega1_mu.svg", "Fig. 4: in-plane omega_1 vs eta, alpha = 0", &by_mu, mus, "mu", 0),
        ("seed_fig5_omega2_mu.svg", "Fig. 5: in-plane omega_2 vs eta, alpha = 0", &by_mu, mus, "mu", 1),
    ];
    for (file, title, data, params, pname, k) in figs {
        let series: Vec<Series> = data
            .iter()
            .zip(params.iter())
            .map(|(d, p)| Series {
                label: format!("{pname} = {p}"),
                points: etas.iter().zip(d.iter()).map(|(&e, w)| (e, w[k])).collect(),
                scatter: false,
            })
            .collect();
        lines(
            &report.path(file),
            title,
            ("eta", Scale::Linear),
            (&format!("omega_{}", k + 1), Scale::Linear),
            &series,
        )?;
        let _ = writeln!(md, "![{title}]({file})");
    }
    md.push('\n');
    Ok((by_alpha, by_mu))
}

/// The labelled problems `name = v` of one mode-shape figure.
fn cases(
    name: &str,
    values: &[f64],
    problem: impl Fn(f64) -> Result<Problem, flexhub_exact::ExactError>,
) -> Result<Vec<(String, Problem)>, ReportError> {
    values.iter().map(|&v| Ok((format!("{name} = {v}"), problem(v)?))).collect()
}

/// Figs. 6-9: mode shapes.
fn shape_figures(report: &Report, md: &mut String) -> Result<(), ReportError> {
    let xs: Vec<f64> = (0..=50).map(|i| i as f64 / 50.0).collect();
    let in_plane = |eta, alpha, mu| Problem::new(Plane::InPlane, eta, alpha, mu);
    let shape_sets: [ShapeFigure; 4] = [
        (
            "seed_fig6_mode1_eta.svg",
            "Fig. 6: in-plane mode 1 vs eta, alpha = mu = 0",
            1,
            cases("eta", &[0.0, 2.0, 5.0, 10.0], |e| in_plane(e, 0.0, 0.0))?,
        ),
        (
            "seed_fig7_mode2_eta.svg",
            "Fig. 7: in-plane mode 2 vs eta, alpha = mu = 0",
            2,
            cases("eta", &[0.0, 2.0, 5.0, 10.0], |e| in_plane(e, 0.0, 0.0))?,
        ),
        (
            "seed_fig8_mode1_alpha.svg",
            "Fig. 8: in-plane mode 1 vs alpha, eta = 10, mu = 0",
            1,
            cases("alpha", &[0.0, 1.0, 2.0, 5.0], |a| in_plane(10.0, a, 0.0))?,
        ),
        (
            "seed_fig9_mode2_mu.svg",
            "Fig. 9: in-plane mode 2 vs mu, eta = 10, alpha = 0",
            2,
            cases("mu", &[0.0, 0.5, 1.0, 2.0], |m| in_plane(10.0, 0.0, m))?,
        ),
    ];
    let mut rows = Vec::new();
    for (file, title, mode, cases) in &shape_sets {
        let mut series = Vec::new();
        for (label, p) in cases {
            let shape = mode_shape(p, *mode)?;
            let pts: Vec<(f64, f64)> = xs.iter().map(|&x| (x, shape.phi(x))).collect();
            rows.extend(pts.iter().map(|&(x, y)| ShapeRow {
                figure: file,
                case: label.clone(),
                xi: Num(x),
                phi: Num(y),
            }));
            series.push(Series { label: label.clone(), points: pts, scatter: false });
        }
        lines(&report.path(file), title, ("xi", Scale::Linear), ("phi", Scale::Linear), &series)?;
        let _ = writeln!(md, "![{title}]({file})");
    }
    report.rows("seed_fig6_9_shapes.csv", &rows)
}

/// The seed's four conclusions as computed verdicts, and their README text.
#[derive(Debug)]
#[cfg_attr(
    not(test),
    expect(dead_code, reason = "the verdicts are read by the tests; the report prints `text`")
)]
struct Conclusions {
    /// 1: omega_1 and omega_2 rise strictly with eta along every curve.
    rises_eta: bool,
    /// 2: at every eta > 0 the curves are ordered by alpha.
    rises_alpha: bool,
    /// 3a: omega_1 falls with mu at every eta.
    falls_mu1: bool,
    /// 3b: omega_2 rises with mu somewhere / falls somewhere.
    mu2: (bool, bool),
    /// 4: the MAC of modes 1 and 2 at eta = 10 against eta = 0 (alpha = mu = 0).
    macs: [f64; 2],
    /// 4: the largest change of the tip-normalised shapes of modes 1, 2.
    shape_change: [f64; 2],
    text: String,
}

/// Largest `|phi_10(x) - phi_0(x)|` over 51 points, both normalised to a
/// unit tip (in-plane, alpha = mu = 0, eta = 10 against eta = 0).
fn shape_change(mode: usize) -> Result<f64, ReportError> {
    let at = |eta| -> Result<Vec<f64>, ReportError> {
        let shape = mode_shape(&Problem::new(Plane::InPlane, eta, 0.0, 0.0)?, mode)?;
        let tip = shape.phi(1.0);
        Ok((0..=50).map(|i| shape.phi(f64::from(i) / 50.0) / tip).collect())
    };
    let (spinning, still) = (at(10.0)?, at(0.0)?);
    Ok(spinning.iter().zip(&still).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max))
}

/// The seed's four conclusions, checked against the numbers of figs. 2-5.
fn conclusions(etas: &[f64], by_alpha: &[Curve], by_mu: &[Curve]) -> Result<Conclusions, ReportError> {
    let (n_alpha, n_mu) = (by_alpha.len(), by_mu.len());
    let mut md = String::new();
    let rises_eta = by_alpha.iter().chain(by_mu.iter()).all(|d| {
        increasing(&d.iter().map(|w| w[0]).collect::<Vec<_>>())
            && increasing(&d.iter().map(|w| w[1]).collect::<Vec<_>>())
    });
    let last = etas.len() - 1;
    let rises_alpha = (1..=last).all(|i| {
        (1..n_alpha)
            .all(|j| by_alpha[j][i][0] > by_alpha[j - 1][i][0] && by_alpha[j][i][1] > by_alpha[j - 1][i][1])
    });
    let falls_mu1 = (0..=last).all(|i| (1..n_mu).all(|j| by_mu[j][i][0] < by_mu[j - 1][i][0]));
    let mu2_up = (0..=last).any(|i| by_mu[1][i][1] > by_mu[0][i][1]);
    let mu2_down = (0..=last).any(|i| by_mu[1][i][1] < by_mu[0][i][1]);
    let p10 = Problem::new(Plane::InPlane, 10.0, 0.0, 0.0)?;
    let macs = [mac(&p10, 1)?, mac(&p10, 2)?];
    let shape_change = [shape_change(1)?, shape_change(2)?];
    let yes = |b: bool| if b { "confirmed" } else { "NOT confirmed" };
    let _ = writeln!(md, "\n**The seed's four conclusions against these numbers** (eta in [0, 10]):\n");
    let _ = writeln!(
        md,
        "1. *Frequencies rise with the spin rate* (dynamic stiffening): {} — omega_1 and omega_2 increase \
         strictly along every curve of figs. 2-5 (in-plane omega_1 at alpha = mu = 0: {} at eta = 0, {} at eta = 10).",
        yes(rises_eta),
        num(by_alpha[0][0][0]),
        num(by_alpha[0][last][0])
    );
    let _ = writeln!(
        md,
        "2. *Frequencies rise with the hub radius*: {} — at every eta > 0 the curves are ordered by alpha \
         (omega_1 at eta = 10: {} for alpha = 0, {} for alpha = 2).",
        yes(rises_alpha),
        num(by_alpha[0][last][0]),
        num(by_alpha[3][last][0])
    );
    let _ = writeln!(
        md,
        "3. *The first frequency falls with the tip mass, the second may fall or rise*: first {}; second: \
         {} (omega_2 at eta = 0: {} for mu = 0, {} for mu = 0.5; at eta = 10: {} and {}).",
        yes(falls_mu1),
        match (mu2_up, mu2_down) {
            (true, true) => "falls at low eta and rises at high eta — confirmed",
            (false, true) => "falls throughout this range",
            (true, false) => "rises throughout this range",
            (false, false) => "unchanged",
        },
        num(by_mu[0][0][1]),
        num(by_mu[1][0][1]),
        num(by_mu[0][last][1]),
        num(by_mu[1][last][1])
    );
    let marked: Vec<usize> = (0..2).filter(|&k| macs[k] < MARKEDLY_DIFFERENT_MAC).map(|k| k + 1).collect();
    let verdict4 = match marked.as_slice() {
        [] => "NOT confirmed at eta = 10 (neither mode)".to_string(),
        [1, 2] => "confirmed for both modes".to_string(),
        [k] => format!("confirmed for mode {k} only"),
        _ => unreachable!("two modes"),
    };
    let _ = writeln!(
        md,
        "4. *Mode shapes at high spin differ markedly from the non-rotating ones* (criterion: MAC against the \
         non-rotating shape below {MARKEDLY_DIFFERENT_MAC}): {verdict4} — MAC at eta = 10: mode 1 {:.4}, mode 2 \
         {:.4} (1 = identical shape); the tip-normalised shapes move by at most {:.3} (mode 1) and {:.3} (mode 2) \
         of the tip deflection (figs. 6, 7).\n",
        macs[0], macs[1], shape_change[0], shape_change[1]
    );
    Ok(Conclusions {
        rises_eta,
        rises_alpha,
        falls_mu1,
        mu2: (mu2_up, mu2_down),
        macs,
        shape_change,
        text: md,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The verdicts the report prints on the quick grid: a test that fails
    /// when one of the seed's conclusions stops holding in our numbers.
    #[test]
    fn the_seed_conclusions_hold_as_the_report_says() {
        let etas: Vec<f64> = (0..11).map(f64::from).collect();
        let mut certified = Certified::default();
        let curves = |params: &[f64], by_alpha: bool, certified: &mut Certified| -> Vec<Curve> {
            params
                .iter()
                .map(|&p| {
                    let (a, m) = if by_alpha { (p, 0.0) } else { (0.0, p) };
                    sweep(&etas, a, m, certified).unwrap()
                })
                .collect()
        };
        let by_alpha = curves(&[0.0, 0.5, 1.0, 2.0], true, &mut certified);
        let by_mu = curves(&[0.0, 0.5, 1.0, 2.0], false, &mut certified);
        assert_eq!(certified, Certified { by_count: 176, by_nodes: 0 });
        let c = conclusions(&etas, &by_alpha, &by_mu).unwrap();
        assert!(c.rises_eta && c.rises_alpha && c.falls_mu1);
        assert_eq!(c.mu2, (true, true), "omega_2 falls with mu at low eta and rises at high eta");
        // Conclusion 4 is not borne out at eta = 10: both shapes stay
        // within MAC 0.99 of the non-rotating ones.
        assert!(c.macs.iter().all(|&m| m > 0.99 && m <= 1.0), "{:?}", c.macs);
        assert!(c.text.contains("NOT confirmed at eta = 10"));
        assert!(c.shape_change.iter().all(|&d| d > 0.0 && d < 1.0), "{:?}", c.shape_change);
    }
}
