//! Theory T9: small vibrations about the steady spin. Linearised about
//! the steady state `d*` of [`crate::statics`], the motion in the rotating
//! frame is the gyroscopic problem
//!
//! ```text
//! M x'' + G x' + K x = 0,   G = 2 Omega M (x) J,   K = K_T(d*) = d^2(U_b + U_a)/dd^2(d*) - Omega^2 M (x) P
//! ```
//!
//! The out-of-plane (`z`) motion decouples exactly (`J` and `P` have no
//! `z` row); the in-plane motion keeps `x` and `y` together (Coriolis
//! couples bending to the axial motion, which vanishes as `EA` grows, the
//! seed's inextensible limit). The eigenvalues `lambda = sigma + i omega`
//! are those of the first-order system; they are computed as the inverses
//! of the eigenvalues of
//!
//! ```text
//! A^-1 = [ -K^-1 G   -K^-1 M ]
//!        [    I          0   ]
//! ```
//!
//! whose largest eigenvalues are the lowest modes: the stiff axial
//! modes (frequencies near `sqrt(K)`) then cost no accuracy.
//!
//! ```
//! use flexhub_exact::{Plane, Problem, Section, SectionProblem};
//! use flexhub_reference::{modal, DEFAULT_EA_RATIO};
//!
//! // Out of plane at eta = 10 (Wright et al. 1982: omega_1 = 11.2023).
//! let problem = Problem::new(Plane::OutOfPlane, 10.0, 0.0, 0.0)?;
//! let modes = modal(&problem, 16, DEFAULT_EA_RATIO, 2)?;
//! assert!((modes[0].omega - 11.2023).abs() < 1e-4);
//! assert!(modes[0].sigma.abs() < 1e-9);
//! # Ok::<(), flexhub_reference::ReferenceError>(())
//! ```

use crate::band::Sink;
use crate::mesh::{Mesh, IDENTITY, PLANE, SPIN};
use crate::statics::steady_state;
use crate::{ReferenceBeam, ReferenceError};
use flexhub_beam::BeamParameters;
use flexhub_exact::{Plane, Problem, Section, SectionProblem};
use nalgebra::{DMatrix, Schur};

/// One eigenvalue `lambda = sigma + i omega` of the linearised motion,
/// nondimensional (`sqrt(EI / (rhoA l^4))` units, as `flexhub-exact`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceMode {
    /// Frequency `omega = Im lambda >= 0`.
    pub omega: f64,
    /// Growth rate `sigma = Re lambda` (zero for the stable beam, to round-off).
    pub sigma: f64,
}

/// Iterations allowed to nalgebra's Schur decomposition.
const SCHUR_ITERATIONS: usize = 100_000;

/// A dense matrix over the degrees of freedom of one plane.
struct PlaneSink {
    /// Full index -> row, for the kept degrees of freedom.
    map: Vec<Option<usize>>,
    m: DMatrix<f64>,
}

impl Sink for PlaneSink {
    fn add(&mut self, i: usize, j: usize, value: f64) {
        if let (Some(a), Some(b)) = (self.map[i], self.map[j]) {
            self.m[(a, b)] += value;
        }
    }
}

/// The lowest `modes` eigenvalues of the reference beam (nondimensional:
/// `l = rhoA = EI = 1`, `R = alpha`, tip mass `mu`, `Omega = eta`,
/// `EA = ea_ratio`) with `elements` elements, linearised about the steady
/// spin in the problem's plane, ascending in `omega`.
///
/// # Errors
/// [`ReferenceError::Problem`] for a bad problem, the checks of
/// [`ReferenceBeam::validate`], [`ReferenceError::InvalidCount`] for
/// `modes` of zero or more than the plane's degrees of freedom, the
/// steady state's errors ([`steady_state`]), [`ReferenceError::Singular`]
/// or [`ReferenceError::Eigen`].
pub fn modal(
    problem: &Problem,
    elements: usize,
    ea_ratio: f64,
    modes: usize,
) -> Result<Vec<ReferenceMode>, ReferenceError> {
    problem.validate()?;
    let beam = nondimensional(problem.alpha, problem.mu, elements, ea_ratio, modes)?;
    plane_modes(&Mesh::new(&beam), problem.plane, problem.eta, modes)
}

/// As [`modal()`] for a beam with a section table: the nondimensional
/// [`SectionProblem`] (scaled by the root values, so `eta`, `mu` and the
/// frequencies are in its units), each element's matrices integrated from
/// the interpolated table ([`Mesh::with_table`]: `rhoA(x)` and the `EI(x)`
/// of the problem's plane; `EA(x) = ea_ratio EI(x)`, nondimensional).
///
/// ```
/// use flexhub_exact::{nonuniform, Plane, Section, SectionProblem};
/// use flexhub_reference::{modal_section, DEFAULT_EA_RATIO};
///
/// let taper = Section::new(vec![0.0, 1.0], vec![1.0, 0.5], vec![1.0, 0.5], vec![1.0, 0.5])?;
/// let problem = SectionProblem::new(Plane::OutOfPlane, 3.0, 0.1, 0.0, &taper)?;
/// let reference = modal_section(&problem, 16, DEFAULT_EA_RATIO, 2)?;
/// let exact = nonuniform::frequencies(&problem, 2)?;
/// assert!((reference[1].omega / exact.omega[1] - 1.0).abs() < 1e-5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// As [`modal()`].
pub fn modal_section(
    problem: &SectionProblem,
    elements: usize,
    ea_ratio: f64,
    modes: usize,
) -> Result<Vec<ReferenceMode>, ReferenceError> {
    let beam = nondimensional(problem.alpha(), problem.mu(), elements, ea_ratio, modes)?;
    let e = problem.stiffness().to_vec();
    let table = Section::new(problem.stations().to_vec(), problem.mass().to_vec(), e.clone(), e)?;
    plane_modes(&Mesh::with_table(&beam, &table, problem.plane()), problem.plane(), problem.eta(), modes)
}

/// The lowest `modes` eigenvalues of a dimensional beam linearised about
/// its steady spin at `omega` \[rad/s\] (no gravity) in `plane`, in rad/s
/// and 1/s, ascending in `omega` (solved in the units `l = rhoA = ei = 1`
/// of the beam's values, a table's root values being the natural ones):
/// uniform (`section` `None`; `ei` in the
/// plane of rotation, `ei_out` out of it, theory T3b when they differ) or
/// with a section table's `rhoA(x)` and both `EI(x)` columns
/// ([`Mesh::with_section`]). About the straight steady state the roll
/// unknowns decouple from the centreline (the section frame's terms are
/// of second order in the curvature) and are left out.
///
/// ```
/// use flexhub_beam::BeamParameters;
/// use flexhub_exact::{frequencies, Plane, Problem};
/// use flexhub_reference::{modal_beam, ReferenceBeam};
///
/// // Flap four times as stiff as edge: the out-of-plane frequencies double.
/// let p = BeamParameters { length: 1.0, rho_a: 1.0, ei: 1.0, ei_out: 4.0, tip_mass: 0.0, hub_radius: 0.0 };
/// let beam = ReferenceBeam::new(p).elements(16);
/// let flap = modal_beam(&beam, None, Plane::OutOfPlane, 0.0, 1)?;
/// let exact = frequencies(&Problem::new(Plane::OutOfPlane, 0.0, 0.0, 0.0)?, 1)?;
/// assert!((flap[0].omega / (2.0 * exact.omega[0]) - 1.0).abs() < 1e-5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// The checks of [`ReferenceBeam::validate`], `omega` finite and
/// non-negative, `modes` as [`modal()`], and the eigen-analysis' errors.
pub fn modal_beam(
    beam: &ReferenceBeam,
    section: Option<&Section>,
    plane: Plane,
    omega: f64,
    modes: usize,
) -> Result<Vec<ReferenceMode>, ReferenceError> {
    beam.validate()?;
    flexhub_check::non_negative("omega", omega)?;
    if modes == 0 || modes > 2 * beam.elements {
        return Err(ReferenceError::InvalidCount {
            name: "modes",
            value: modes,
            reason: "must be between 1 and 2 x elements",
        });
    }
    // Solved nondimensional (l = rhoA = EI_edge = 1, by the beam's values):
    // in SI units the eigen-analysis of a stiff beam (K near its limit)
    // is not reliable (measured: spurious real pairs for the tapered link
    // at K = 1e9 from N = 16, none nondimensional).
    let p = &beam.beam;
    let scale = (p.ei / (p.rho_a * p.length.powi(4))).sqrt();
    let unit = BeamParameters {
        length: 1.0,
        rho_a: 1.0,
        ei: 1.0,
        ei_out: p.ei_out / p.ei,
        tip_mass: p.tip_mass / (p.rho_a * p.length),
        hub_radius: p.hub_radius / p.length,
    };
    let scaled = ReferenceBeam { beam: unit, ..*beam };
    let mesh = match section {
        Some(t) => {
            let by = |column: &[f64], v: f64| column.iter().map(|x| x / v).collect::<Vec<_>>();
            let table = Section::new(
                t.stations().to_vec(),
                by(t.mass(), p.rho_a),
                by(t.stiffness(Plane::OutOfPlane), p.ei),
                by(t.stiffness(Plane::InPlane), p.ei),
            )?;
            Mesh::with_section(&scaled, &table)
        }
        None => Mesh::new(&scaled),
    };
    let out = plane_modes(&mesh, plane, omega / scale, modes)?;
    Ok(out.into_iter().map(|m| ReferenceMode { omega: m.omega * scale, sigma: m.sigma * scale }).collect())
}

/// The checked nondimensional beam (`l = rhoA = EI = 1`) of a modal request.
fn nondimensional(
    alpha: f64,
    mu: f64,
    elements: usize,
    ea_ratio: f64,
    modes: usize,
) -> Result<ReferenceBeam, ReferenceError> {
    let p = BeamParameters { length: 1.0, rho_a: 1.0, ei: 1.0, ei_out: 1.0, tip_mass: mu, hub_radius: alpha };
    let beam = ReferenceBeam::new(p).elements(elements).ea_ratio(ea_ratio);
    beam.validate()?;
    let bending_dofs = 2 * elements;
    if modes == 0 || modes > bending_dofs {
        return Err(ReferenceError::InvalidCount {
            name: "modes",
            value: modes,
            reason: "must be between 1 and 2 x elements",
        });
    }
    Ok(beam)
}

/// The lowest `modes` eigenvalues of `mesh` in `plane` about the steady
/// spin `om` (the module docs' eigenproblem).
fn plane_modes(
    mesh: &Mesh,
    plane: Plane,
    om: f64,
    modes: usize,
) -> Result<Vec<ReferenceMode>, ReferenceError> {
    let components: &[usize] = match plane {
        Plane::InPlane => &[0, 1],
        Plane::OutOfPlane => &[2],
    };
    let d = steady_state(mesh, om, [0.0; 3])?;
    let mut map = vec![None; mesh.dofs()];
    let mut n = 0;
    for i in crate::band::free_dofs(mesh.dofs()) {
        if !mesh.is_roll(i) && components.contains(&(i % 3)) {
            map[i] = Some(n);
            n += 1;
        }
    }
    let sink = |f: &dyn Fn(&mut PlaneSink)| {
        let mut s = PlaneSink { map: map.clone(), m: DMatrix::zeros(n, n) };
        f(&mut s);
        s.m
    };
    let mass = sink(&|s| mesh.add_mass(IDENTITY, 1.0, s));
    let gyro = sink(&|s| mesh.add_mass(SPIN, 2.0 * om, s));
    let stiff = sink(&|s| {
        mesh.add_bending_tangent(&d, 1.0, s);
        mesh.add_axial_tangent(&d, 1.0, s);
        mesh.add_mass(PLANE, -om * om, s);
    });
    let lu = stiff.lu();
    let singular = || ReferenceError::Singular { stage: "eigen-analysis", t: 0.0, pivot: 0 };
    let kg = lu.solve(&gyro).ok_or_else(singular)?;
    let km = lu.solve(&mass).ok_or_else(singular)?;
    let mut inv = DMatrix::zeros(2 * n, 2 * n);
    inv.view_mut((0, 0), (n, n)).copy_from(&(-kg));
    inv.view_mut((0, n), (n, n)).copy_from(&(-km));
    inv.view_mut((n, 0), (n, n)).fill_with_identity();
    let schur =
        Schur::try_new(inv, f64::EPSILON, SCHUR_ITERATIONS).ok_or(ReferenceError::Eigen { index: 0 })?;
    let mut out = Vec::with_capacity(n);
    for (index, nu) in schur.complex_eigenvalues().iter().enumerate() {
        if !(nu.re.is_finite() && nu.im.is_finite()) {
            return Err(ReferenceError::Eigen { index });
        }
        let lambda = nu.inv();
        // One of each conjugate pair (Im > 0), and the growing one of a real pair.
        if lambda.im > 0.0 || (lambda.im == 0.0 && lambda.re >= 0.0) {
            out.push(ReferenceMode { omega: lambda.im, sigma: lambda.re });
        }
    }
    out.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    out.truncate(modes);
    Ok(out)
}
