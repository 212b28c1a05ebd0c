//! Chain modes from a linearised step map, each identified by its shape:
//! a result is mode `k` of the beam, or [`ChainError::ModeNotIdentified`],
//! never another mode, and the same whatever number of modes is asked for.
//!
//! Input: the Jacobian `A` of `K` steps of `dt` of a chain at steady spin
//! (rapier's over `K` steps, MuJoCo's transition matrix with `K = 1`),
//! on the state `x = (theta_1..theta_N, theta_dot_1..theta_dot_N)` (hinge
//! rotations and rates, root first), however the engine obtained it
//! ([`StepMap`]); the chain's geometry ([`ChainGeometry`]); the exact
//! problem of the beam it discretises.
//!
//! ```text
//! A v = lambda v,                     s = ln(lambda) / (K dt) + 2 pi i m / (K dt)
//! ```
//!
//! 1. Eigenvalues by the Schur form; each oscillatory one (`Im lambda > 0`)
//!    gets its eigenvector by two steps of inverse iteration.
//! 2. The branch `m` (a mode may turn more than half a cycle in `K` steps):
//!    an engine that sets `q_{n+1} = q_n + dt v_{n+1}` (rapier, MuJoCo's
//!    Euler) has, in a mode, `q_n = q_{n-1} (1 - r dt)^-1` with
//!    `r = v_n / q_n`, so the eigenvector's own ratio `r = <theta, theta_dot>
//!    / <theta, theta>` gives the one-step `s_1 = -ln(1 - r dt) / dt`; `m`
//!    puts `Im s` nearest `Im s_1`. (Unambiguous while the two agree to
//!    better than `pi / (K dt)`.) A one-step map (`K = 1`, MuJoCo's
//!    transition matrix) has no branch to choose: `Im s` is the
//!    eigenvalue's argument over `dt`, whatever the integrator.
//! 3. Shape: the links' absolute angles `psi_j = theta_1 + .. + theta_j`
//!    against the exact mode's chord slopes over the same links,
//!    `c_j = (phi(xi_{j+1}) - phi(xi_j)) / (xi_{j+1} - xi_j)` (`xi` of the
//!    hinges, then of the free end), each turned into the displacements of
//!    the links' ends (`W_{j+1} = W_j + L_j psi_j`, `W_0 = 0`), by the
//!    modal assurance criterion in the beam's mass metric ([`BeamMass`],
//!    [`metric`]): `MAC = |<W_psi, W_c>|^2 / (<W_psi, W_psi> <W_c, W_c>)`,
//!    `<u, v> = int m u v + mu u(1) v(1)` over the links, which on the
//!    links is the chain's own mass matrix.
//! 4. The rule: mode `k` is the eigenvector with the largest MAC against
//!    exact mode `k`, if that MAC is at least [`MAC_MIN`] and exact mode `k`
//!    is more than [`MAC_MIN_SEPARATION`] away from exact modes `k - 1` and
//!    `k + 1` on the same links (their MAC is below `0.64`). MAC is
//!    `cos^2` of the Hermitian angle between the vectors in the metric's
//!    inner product, angles obey the triangle inequality, and
//!    `acos(sqrt 0.9) = 18.4` degrees is less than half of
//!    `acos(sqrt 0.64) = 36.9` degrees: an accepted eigenvector is closer
//!    to mode `k` than to either neighbour, and no eigenvector can be
//!    accepted as two modes. Nothing in the rule depends on how many modes
//!    are asked for.
//!
//! Why the mass metric (and not the plain `|psi^H c|^2 / (|psi|^2 |c|^2)`
//! of earlier sessions): the beam's modes are orthogonal in it (module
//! [`metric`]), so neighbouring exact modes are `90` degrees apart there
//! and their chord interpolants on the links only by the interpolation's
//! `O(N^-2)` less; the separation test then fails only where the links do
//! not resolve the modes. The plain MAC of slopes has no such property: on
//! a strongly tapered blade (the NREL 5 MW blade, flap) the slopes of
//! modes 1 and 2 are both dominated by the flexible tip, their plain MAC
//! on 32 equal links is above `0.64`, and the rule could not certify an
//! eigenvector whose own MAC was `0.9999996`. The chain's modes are
//! orthogonal in the same metric (its mass matrix), so a chain mode's
//! angle to the beam's mode is its discretisation error alone.
//!
//! Why a threshold of 0.9: a chain's mode differs from the beam's by its
//! `O(1/N^2)` discretisation, so its MAC is `1 - O(N^-4)` (measured on the
//! rapier chain: above 0.997 for modes 1-2 at N = 8, 0.995 at N = 20 with
//! `alpha = mu = 1`, `eta = 10`, in the plain MAC), far above 0.9; a
//! mixture of two modes (two eigenvalues so close that the eigenvectors
//! mix) falls below it.

pub mod metric;
pub mod reference;

pub use metric::BeamMass;
use metric::Metric;
pub use reference::BeamReference;

use crate::{ChainError, ChainSpec};
use flexhub_exact::{mode_shape, Problem};
use nalgebra::{Complex, DMatrix, DVector};

/// Least MAC against the exact mode for an eigenvector to be that mode.
pub const MAC_MIN: f64 = 0.9;
/// Schur iterations allowed per row of the step map.
const SCHUR_MAX_ITER_PER_ROW: usize = 100;

/// Largest MAC between neighbouring exact modes on the chain's links for
/// [`MAC_MIN`] to separate them (module docs, step 4).
pub const MAC_MIN_SEPARATION: f64 = 0.64;

/// The Jacobian of `steps` engine steps of `dt` at steady spin, on
/// `(hinge angles, hinge rates)`.
#[derive(Debug, Clone, PartialEq)]
pub struct StepMap {
    /// `2N x 2N`; column `j` is the response to a unit change of state `j`
    /// (angles \[rad\] first, then rates \[rad / time\]).
    pub matrix: DMatrix<f64>,
    /// Engine step \[time\].
    pub dt: f64,
    /// Steps the map spans (`K`).
    pub steps: usize,
}

impl StepMap {
    /// The map from its columns (each `2N` long, `2N` of them).
    ///
    /// # Errors
    /// [`ChainError::Estimation`] for an odd, empty or non-square set of
    /// columns or a non-finite entry; [`ChainError::InvalidParameter`] for a
    /// non-positive `dt` or zero `steps`.
    pub fn from_columns(columns: &[Vec<f64>], dt: f64, steps: usize) -> Result<Self, ChainError> {
        flexhub_check::positive("dt", dt)?;
        if steps == 0 {
            return Err(flexhub_check::ParamError::rule("steps", 0.0, "must be at least 1").into());
        }
        let n = columns.len();
        if n == 0 || n % 2 != 0 || columns.iter().any(|c| c.len() != n) {
            return Err(ChainError::Estimation("a step map needs 2N columns of length 2N"));
        }
        if columns.iter().flatten().any(|x| !x.is_finite()) {
            return Err(ChainError::Estimation("the step map has a non-finite entry"));
        }
        Ok(Self { matrix: DMatrix::from_fn(n, n, |i, j| columns[j][i]), dt, steps })
    }

    /// Hinges `N`.
    #[must_use]
    pub fn links(&self) -> usize {
        self.matrix.nrows() / 2
    }
}

/// Where the chain's hinges are along the beam.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainGeometry {
    /// `xi = (r - R) / l` of each hinge, root first (`r` its distance from
    /// the spin axis in the straight chain).
    pub hinges: Vec<f64>,
    /// `xi` of the free end.
    pub end: f64,
}

impl ChainGeometry {
    /// The geometry of hinges at radii `hinges` and a tip at `tip` on a
    /// beam of length `length` from a hub of radius `hub_radius`.
    #[must_use]
    pub fn from_radii(hinges: &[f64], tip: f64, hub_radius: f64, length: f64) -> Self {
        let xi = |r: f64| (r - hub_radius) / length;
        Self { hinges: hinges.iter().map(|&r| xi(r)).collect(), end: xi(tip) }
    }

    /// The geometry of the chain of `spec` as written ([`ChainSpec::segments`]:
    /// a hinge at the inner end of each sprung segment, none at a welded
    /// stub).
    #[must_use]
    pub fn of_spec(spec: &ChainSpec) -> Self {
        let (mut x, mut hinges) = (0.0, Vec::new());
        for s in spec.segments() {
            if s.stiffness.is_some() {
                hinges.push(x / spec.length);
            }
            x += s.length;
        }
        Self { hinges, end: x / spec.length }
    }

    /// The hinges, then the free end.
    fn nodes(&self) -> Vec<f64> {
        self.hinges.iter().copied().chain([self.end]).collect()
    }

    /// The exact mode's chord slope over each link (module docs, step 3).
    fn chord_slopes(&self, phi: &dyn Fn(f64) -> f64) -> Vec<f64> {
        self.nodes().windows(2).map(|w| (phi(w[1]) - phi(w[0])) / (w[1] - w[0])).collect()
    }
}

/// One identified mode (time unit of the step map).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainMode {
    /// Mode number, 1-based.
    pub mode: usize,
    /// Undamped natural frequency `|s|`.
    pub omega: f64,
    /// Damped frequency `Im s` (what a simulation oscillates at).
    pub omega_damped: f64,
    /// Growth rate `Re s` (negative: the integrator's numerical damping).
    pub sigma: f64,
    /// MAC of its shape against the exact mode (`0` for a mode taken in
    /// frequency order by [`in_frequency_order`], whose shape was not
    /// compared).
    pub mac: f64,
}

/// One oscillatory eigenpair of the step map.
struct Eigenpair {
    s: Complex<f64>,
    /// Absolute link angles `psi` of the eigenvector.
    psi: Vec<Complex<f64>>,
}

/// The oscillatory eigenpairs of `map`, with `s` on its branch (module
/// docs, steps 1-2). `omega_ref` balances rates against angles.
fn eigenpairs(map: &StepMap, omega_ref: f64) -> Result<Vec<Eigenpair>, ChainError> {
    let n = map.links();
    let span = map.dt * map.steps as f64;
    // Balanced: rates in units of omega_ref (same eigenvalues).
    let a = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
        let row = if i < n { 1.0 } else { 1.0 / omega_ref };
        let col = if j < n { 1.0 } else { omega_ref };
        map.matrix[(i, j)] * row * col
    });
    let ac = a.map(|x| Complex::new(x, 0.0));
    let scale = a.norm().max(f64::MIN_POSITIVE);
    let mut pairs = Vec::new();
    // One of each conjugate pair (the other has the conjugate eigenvector).
    // Bounded Schur iteration (nalgebra's `complex_eigenvalues` iterates
    // without limit and can hang on a near-identity map).
    let schur = a
        .clone()
        .try_schur(f64::EPSILON, SCHUR_MAX_ITER_PER_ROW * 2 * n)
        .ok_or(ChainError::EigenSolver { size: 2 * n })?;
    for lambda in schur.complex_eigenvalues().iter().filter(|z| z.im >= 0.0) {
        let shift = lambda + Complex::new(1e-10 * scale, 1e-10 * scale);
        let m = &ac - DMatrix::from_diagonal_element(2 * n, 2 * n, shift);
        let lu = m.lu();
        let mut v = DVector::from_element(2 * n, Complex::new(1.0, 0.0));
        for _ in 0..2 {
            v = lu.solve(&v).ok_or(ChainError::Estimation("singular inverse iteration"))?;
            let norm = v.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(ChainError::Estimation("inverse iteration failed"));
            }
            v /= Complex::new(norm, 0.0);
        }
        let theta: Vec<Complex<f64>> = (0..n).map(|i| v[i]).collect();
        let rate: Vec<Complex<f64>> = (0..n).map(|i| v[n + i] * omega_ref).collect();
        let tt: f64 = theta.iter().map(|t| t.norm_sqr()).sum();
        let r: Complex<f64> = theta.iter().zip(&rate).map(|(t, v)| t.conj() * v).sum::<Complex<f64>>() / tt;
        let s1 = -(Complex::new(1.0, 0.0) - r * map.dt).ln() / map.dt;
        let s0 = lambda.ln() / span;
        // A one-step map's phase is its eigenvalue's argument: no branch.
        let turns = if map.steps == 1 {
            0.0
        } else {
            ((s1.im - s0.im) * span / (2.0 * std::f64::consts::PI)).round()
        };
        let s = s0 + Complex::new(0.0, 2.0 * std::f64::consts::PI * turns / span);
        // The member of the pair with Im s >= 0 (a mode that turned more than
        // half a cycle shows its conjugate at Im lambda >= 0).
        let (s, flip) = if s.im < 0.0 { (s.conj(), true) } else { (s, false) };
        let mut acc = Complex::new(0.0, 0.0);
        let psi = theta
            .iter()
            .map(|t| {
                acc += if flip { t.conj() } else { *t };
                acc
            })
            .collect();
        pairs.push(Eigenpair { s, psi });
    }
    Ok(pairs)
}

/// Modes `1..=modes` of the chain whose step map is `map`, identified
/// against the exact modes of `problem` (module docs) in its mass metric
/// ([`BeamMass::of_problem`]). Frequencies are in the step map's time
/// unit; `problem` is nondimensional, so a chain in physical units passes
/// its map's `dt` over the time scale.
///
/// # Errors
/// [`ChainError::ModeNotIdentified`] for the first mode without an
/// eigenvector that passes the rule; [`ChainError::Exact`] if an exact
/// mode fails; [`ChainError::Estimation`] for a map that does not fit the
/// geometry or a failed inverse iteration; [`ChainError::EigenSolver`] for
/// an unconverged Schur iteration.
pub fn identify(
    map: &StepMap,
    geometry: &ChainGeometry,
    problem: &Problem,
    modes: usize,
) -> Result<Vec<ChainMode>, ChainError> {
    check_request(map, geometry, modes)?;
    // Exact modes 1..=modes and the next one (the upper neighbour), within
    // what the exact solver validates.
    let shapes = (1..=(modes + 1).min(flexhub_exact::MAX_MODES))
        .map(|k| mode_shape(problem, k))
        .collect::<Result<Vec<_>, _>>()?;
    let phis: Vec<_> = shapes.iter().map(|shape| move |xi: f64| shape.phi(xi)).collect();
    let reference: Vec<&dyn Fn(f64) -> f64> = phis.iter().map(|phi| phi as &dyn Fn(f64) -> f64).collect();
    let omega_ref = flexhub_exact::frequencies(problem, 1)?.omega[0];
    identify_against(map, geometry, &reference, &BeamMass::of_problem(problem)?, omega_ref, modes)
}

/// [`identify`] against given mode shapes `reference[k](xi)` of the beam
/// (modes `1..`, at least `modes` of them; one more, the upper
/// neighbour, makes the separation check of mode `modes` complete) in the
/// beam's mass metric `mass`: for a beam whose shapes come from elsewhere
/// than [`mode_shape`] (a section table's, say, with
/// [`BeamMass::of_table`]). The rule is the module docs' step 4 with these
/// shapes in place of the exact ones; `omega_ref` (an estimate of
/// `omega_1`) balances rates against angles.
///
/// # Errors
/// As [`identify`]; [`ChainError::InvalidParameter`] for fewer shapes
/// than `modes`.
pub fn identify_against(
    map: &StepMap,
    geometry: &ChainGeometry,
    reference: &[&dyn Fn(f64) -> f64],
    mass: &BeamMass,
    omega_ref: f64,
    modes: usize,
) -> Result<Vec<ChainMode>, ChainError> {
    check_request(map, geometry, modes)?;
    if reference.len() < modes {
        return Err(flexhub_check::ParamError::rule(
            "reference shapes",
            reference.len() as f64,
            "must be at least one per mode asked for",
        )
        .into());
    }
    let (metric, shapes) = on_links(geometry, reference, mass);
    let pairs = eigenpairs(map, omega_ref.max(1e-3))?;
    let pairs: Vec<_> = pairs.into_iter().map(|p| (metric.displacements(&p.psi), p)).collect();
    (0..modes)
        .map(|k| {
            let separated = neighbour_mac(&metric, &shapes, k) < MAC_MIN_SEPARATION;
            let best =
                pairs.iter().map(|(w, p)| (metric.mac(w, &shapes[k]), p)).max_by(|a, b| a.0.total_cmp(&b.0));
            match best {
                Some((m, p)) if m >= MAC_MIN && separated => Ok(ChainMode {
                    mode: k + 1,
                    omega: p.s.norm(),
                    omega_damped: p.s.im,
                    sigma: p.s.re,
                    mac: m,
                }),
                other => Err(ChainError::ModeNotIdentified {
                    mode: k + 1,
                    best_mac: other.map_or(0.0, |(m, _)| m),
                }),
            }
        })
        .collect()
}

/// The metric on the links of `geometry` and the displacements of the
/// chord interpolants of `reference` there (module docs, step 3).
fn on_links(
    geometry: &ChainGeometry,
    reference: &[&dyn Fn(f64) -> f64],
    mass: &BeamMass,
) -> (Metric, Vec<Vec<Complex<f64>>>) {
    let metric = Metric::new(mass, &geometry.nodes());
    let real = |c: &[f64]| c.iter().map(|&c| Complex::new(c, 0.0)).collect::<Vec<_>>();
    let shapes =
        reference.iter().map(|phi| metric.displacements(&real(&geometry.chord_slopes(phi)))).collect();
    (metric, shapes)
}

/// The largest MAC of shape `k` against its neighbours `k - 1`, `k + 1`
/// (those given) on the links (module docs, step 4); 0 without any.
fn neighbour_mac(metric: &Metric, shapes: &[Vec<Complex<f64>>], k: usize) -> f64 {
    [k.checked_sub(1), Some(k + 1)]
        .into_iter()
        .flatten()
        .filter(|&j| j < shapes.len())
        .map(|j| metric.mac(&shapes[k], &shapes[j]))
        .fold(0.0, f64::max)
}

/// [`identify_against`]'s separation measure: the largest MAC, in the
/// metric `mass` on the links of `geometry`, of `reference[k]` (0-based)
/// against its neighbours `reference[k - 1]` and `reference[k + 1]`
/// (those given). The rule needs it below [`MAC_MIN_SEPARATION`].
///
/// # Errors
/// [`ChainError::Estimation`] for hinges and end not finite and ascending;
/// [`ChainError::InvalidParameter`] for `k` outside `reference`.
pub fn separation(
    geometry: &ChainGeometry,
    reference: &[&dyn Fn(f64) -> f64],
    mass: &BeamMass,
    k: usize,
) -> Result<f64, ChainError> {
    check_geometry(geometry)?;
    if k >= reference.len() {
        return Err(flexhub_check::ParamError::rule("k", k as f64, "must index a reference shape").into());
    }
    let (metric, shapes) = on_links(geometry, reference, mass);
    Ok(neighbour_mac(&metric, &shapes, k))
}

/// One hinge position per hinge of the map, and `modes` in `1..=links`.
fn check_request(map: &StepMap, geometry: &ChainGeometry, modes: usize) -> Result<(), ChainError> {
    if geometry.hinges.len() != map.links() {
        return Err(ChainError::Estimation("one hinge position per hinge of the step map"));
    }
    check_geometry(geometry)?;
    if modes == 0 || modes > map.links() {
        return Err(flexhub_check::ParamError::rule("modes", modes as f64, "must be in 1..=links").into());
    }
    Ok(())
}

/// Hinges and free end finite and strictly ascending.
fn check_geometry(geometry: &ChainGeometry) -> Result<(), ChainError> {
    let nodes = geometry.nodes();
    if geometry.hinges.is_empty()
        || nodes.iter().any(|x| !x.is_finite())
        || nodes.windows(2).any(|w| w[1] <= w[0])
    {
        return Err(ChainError::Estimation("the hinges and the free end must be finite and ascending"));
    }
    Ok(())
}

/// Modes `1..=modes` of the chain whose step map is `map`, taken as its
/// oscillatory eigenvalues in ascending `|s|` (each on its branch, module
/// docs steps 1-2; no shape check: `mac` is 0): the fallback of
/// [`BeamReference::identify`] where the rule's separation test fails (links
/// too coarse to tell two of the beam's shapes apart). For a chain of a
/// planar Sturm-Liouville problem the frequency order is the mode order; a
/// misordered mode would show as a frequency that does not converge to the
/// exact one in `N`. `omega_ref` (an estimate of `omega_1`) balances rates
/// against angles.
///
/// # Errors
/// [`ChainError::InvalidParameter`] for `modes` outside `1..=links`;
/// [`ChainError::EigenSolver`] or [`ChainError::Estimation`] for a failed
/// decomposition, [`ChainError::Estimation`] for fewer
/// oscillatory eigenvalues than `modes`.
pub fn in_frequency_order(map: &StepMap, omega_ref: f64, modes: usize) -> Result<Vec<ChainMode>, ChainError> {
    if modes == 0 || modes > map.links() {
        return Err(flexhub_check::ParamError::rule("modes", modes as f64, "must be in 1..=links").into());
    }
    let mut pairs = eigenpairs(map, omega_ref.max(1e-3))?;
    pairs.sort_by(|a, b| a.s.norm().total_cmp(&b.s.norm()));
    if pairs.len() < modes {
        return Err(ChainError::Estimation("fewer oscillatory eigenvalues than modes asked for"));
    }
    Ok(pairs
        .iter()
        .take(modes)
        .enumerate()
        .map(|(k, p)| ChainMode {
            mode: k + 1,
            omega: p.s.norm(),
            omega_damped: p.s.im,
            sigma: p.s.re,
            mac: 0.0,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_exact::Plane;

    const N: usize = 8;

    /// Hinge angles (differences of the link slopes) of exact mode `k` on
    /// `N` equal links.
    fn hinge_angles(problem: &Problem, geometry: &ChainGeometry, k: usize) -> Vec<f64> {
        let shape = mode_shape(problem, k).unwrap();
        let c = geometry.chord_slopes(&|xi| shape.phi(xi));
        (0..N).map(|j| c[j] - if j == 0 { 0.0 } else { c[j - 1] }).collect()
    }

    /// The `K`-step map of a system whose modes have hinge angles
    /// `shapes[m]` and frequencies `omegas[m]` (undamped), in `dt` steps.
    fn synthetic(shapes: &[Vec<f64>], omegas: &[f64], dt: f64, steps: usize) -> StepMap {
        let t = DMatrix::from_fn(2 * N, 2 * N, |i, j| match (i < N, j < N) {
            (true, true) => shapes[j][i],
            (false, false) => shapes[j - N][i - N],
            _ => 0.0,
        });
        let span = dt * steps as f64;
        let r = DMatrix::from_fn(2 * N, 2 * N, |i, j| {
            let (m, w) = (i % N, omegas[i % N]);
            let phi = w * span;
            match (i < N, j == m, j == m + N) {
                (true, true, _) => phi.cos(),
                (true, _, true) => phi.sin() / w,
                (false, true, _) => -w * phi.sin(),
                (false, _, true) => phi.cos(),
                _ => 0.0,
            }
        });
        let matrix = &t * r * t.try_inverse().unwrap();
        StepMap { matrix, dt, steps }
    }

    fn setup() -> (Problem, ChainGeometry, Vec<Vec<f64>>) {
        let problem = Problem::new(Plane::InPlane, 3.0, 0.0, 0.0).unwrap();
        let hinges: Vec<f64> = (0..N).map(|j| j as f64 / N as f64).collect();
        let geometry = ChainGeometry { hinges, end: 1.0 };
        let shapes = (1..=N).map(|k| hinge_angles(&problem, &geometry, k)).collect();
        (problem, geometry, shapes)
    }

    #[test]
    fn modes_are_found_by_shape_on_their_branch_whatever_their_order() {
        let (problem, geometry, shapes) = setup();
        // Mode 2's frequency below mode 1's, and both turning many cycles in
        // the span (branch from the eigenvector): still found by shape.
        let omegas: Vec<f64> =
            (0..N).map(|m| [30.0, 7.0][..].get(m).copied().unwrap_or(100.0 + 50.0 * m as f64)).collect();
        let map = synthetic(&shapes, &omegas, 1e-4, 2000);
        let found = identify(&map, &geometry, &problem, 2).unwrap();
        for (k, m) in found.iter().enumerate() {
            assert_eq!(m.mode, k + 1);
            assert!((m.omega / omegas[k] - 1.0).abs() < 1e-9, "{m:?}");
            assert!(m.sigma.abs() < 1e-9 && m.mac > 1.0 - 1e-12, "{m:?}");
        }
    }

    #[test]
    fn a_mixed_shape_is_not_identified() {
        let (problem, geometry, mut shapes) = setup();
        // Mode 2's shape replaced by an equal mix of modes 2 and 3 (and mode
        // 3's by their difference, keeping the basis): neither is mode 2.
        let (a, b) = (shapes[1].clone(), shapes[2].clone());
        shapes[1] = a.iter().zip(&b).map(|(x, y)| x + y).collect();
        shapes[2] = a.iter().zip(&b).map(|(x, y)| x - y).collect();
        let omegas: Vec<f64> = (0..N).map(|m| 5.0 * (m + 1) as f64).collect();
        let map = synthetic(&shapes, &omegas, 1e-3, 100);
        let one = identify(&map, &geometry, &problem, 1).unwrap();
        assert!((one[0].omega - 5.0).abs() < 1e-9);
        match identify(&map, &geometry, &problem, 2) {
            Err(ChainError::ModeNotIdentified { mode: 2, best_mac }) => {
                assert!(best_mac < MAC_MIN, "{best_mac}")
            }
            other => panic!("expected mode 2 not identified, got {other:?}"),
        }
    }
}
