//! The section table: mass per length and the two bending stiffnesses at
//! stations along the span, linear between stations.

use crate::quadrature::GaussLegendre;
use crate::{ExactError, Plane};

/// Cross-section properties of a beam along its span, **linear between
/// stations** (as OpenFAST ElastoDyn interpolates its blade table).
///
/// The two bending planes are taken as uncoupled principal directions:
/// structural twist is ignored.
///
/// * `flap` is the stiffness for bending **out of the plane of rotation**
///   ([`Plane::OutOfPlane`]; a wind-turbine blade's flapwise direction at
///   zero pitch and twist, ElastoDyn's `FlpStff`);
/// * `edge` is the stiffness for bending **in the plane of rotation**
///   ([`Plane::InPlane`]; edgewise, ElastoDyn's `EdgStff`).
///
/// ```
/// use flexhub_exact::{Plane, Section};
/// let s = Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![8.0, 1.0], vec![16.0, 2.0])?;
/// assert_eq!(s.mass_at(0.5), 1.5);
/// assert_eq!(s.stiffness_at(Plane::InPlane, 0.25), 12.5);
/// # Ok::<(), flexhub_exact::ExactError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    station: Vec<f64>,
    mass: Vec<f64>,
    flap: Vec<f64>,
    edge: Vec<f64>,
}

fn bad(row: usize, column: &'static str, value: f64, reason: &'static str) -> ExactError {
    ExactError::InvalidSection { row, line: 0, column, value, reason }
}

fn shape(column: &'static str, len: usize, reason: &'static str) -> ExactError {
    ExactError::SectionShape { column, len, reason }
}

impl Section {
    /// A table from its columns: `station` = fraction of the span from the
    /// root (`0` first, `1` last, strictly increasing, at least two),
    /// `mass` = mass per length \[kg/m\], `flap` and `edge` = bending
    /// stiffness out of and in the plane of rotation \[N m^2\], all finite
    /// and positive.
    ///
    /// # Errors
    /// [`ExactError::SectionShape`] for fewer than two stations or columns
    /// of different lengths; [`ExactError::InvalidSection`] naming the
    /// first bad station and column.
    pub fn new(
        station: Vec<f64>,
        mass: Vec<f64>,
        flap: Vec<f64>,
        edge: Vec<f64>,
    ) -> Result<Self, ExactError> {
        let n = station.len();
        if n < 2 {
            return Err(shape("station", n, "a section table needs at least two stations"));
        }
        for (column, values) in [("mass", &mass), ("flap", &flap), ("edge", &edge)] {
            if values.len() != n {
                return Err(shape(column, values.len(), "the column's length differs from the stations'"));
            }
        }
        for (i, &x) in station.iter().enumerate() {
            if !x.is_finite() {
                return Err(bad(i, "station", x, "must be finite"));
            }
            if i > 0 && x <= station[i - 1] {
                return Err(bad(i, "station", x, "stations must increase strictly"));
            }
        }
        if station[0] != 0.0 {
            return Err(bad(0, "station", station[0], "the first station must be 0 (the root)"));
        }
        if station[n - 1] != 1.0 {
            return Err(bad(n - 1, "station", station[n - 1], "the last station must be 1 (the tip)"));
        }
        for (column, values) in [("mass", &mass), ("flap", &flap), ("edge", &edge)] {
            for (i, &v) in values.iter().enumerate() {
                if !v.is_finite() {
                    return Err(bad(i, column, v, "must be finite"));
                }
                if v <= 0.0 {
                    return Err(bad(i, column, v, "must be positive"));
                }
            }
        }
        Ok(Self { station, mass, flap, edge })
    }

    /// A uniform beam as a two-station table.
    ///
    /// # Errors
    /// As [`Section::new`].
    pub fn uniform(mass: f64, flap: f64, edge: f64) -> Result<Self, ExactError> {
        Self::new(vec![0.0, 1.0], vec![mass; 2], vec![flap; 2], vec![edge; 2])
    }

    /// Samples a closed-form section at `stations` equally spaced points
    /// (piecewise-linear interpolation of it in between): `f(xi)` returns
    /// `(mass, flap, edge)`. Exact for properties linear in `xi`.
    ///
    /// # Errors
    /// [`ExactError::InvalidCount`] for fewer than two stations; else as
    /// [`Section::new`].
    pub fn sampled(stations: usize, f: impl Fn(f64) -> (f64, f64, f64)) -> Result<Self, ExactError> {
        if !(2..=100_000).contains(&stations) {
            return Err(ExactError::InvalidCount {
                name: "section stations",
                value: stations,
                reason: "must be between 2 and 100000",
            });
        }
        let station: Vec<f64> = (0..stations).map(|i| i as f64 / (stations - 1) as f64).collect();
        let rows: Vec<(f64, f64, f64)> = station.iter().map(|&x| f(x)).collect();
        Self::new(
            station,
            rows.iter().map(|r| r.0).collect(),
            rows.iter().map(|r| r.1).collect(),
            rows.iter().map(|r| r.2).collect(),
        )
    }

    /// Stations, fractions of the span from the root, ascending.
    #[must_use]
    pub fn stations(&self) -> &[f64] {
        &self.station
    }

    /// Mass per length at the stations \[kg/m\].
    #[must_use]
    pub fn mass(&self) -> &[f64] {
        &self.mass
    }

    /// Bending stiffness at the stations for bending in `plane` \[N m^2\]
    /// (`edge` in-plane, `flap` out-of-plane).
    #[must_use]
    pub fn stiffness(&self, plane: Plane) -> &[f64] {
        match plane {
            Plane::InPlane => &self.edge,
            Plane::OutOfPlane => &self.flap,
        }
    }

    /// Mass per length and bending stiffness in `plane` at the stations,
    /// each divided by its root value (the nondimensional `m`, `e` of a
    /// [`crate::SectionProblem`]).
    #[must_use]
    pub fn root_scaled(&self, plane: Plane) -> (Vec<f64>, Vec<f64>) {
        let scaled = |column: &[f64]| column.iter().map(|v| v / column[0]).collect();
        (scaled(&self.mass), scaled(self.stiffness(plane)))
    }

    /// Mass per length at `xi` (clamped to `[0, 1]`) \[kg/m\].
    #[must_use]
    pub fn mass_at(&self, xi: f64) -> f64 {
        self.interpolate(&self.mass, xi)
    }

    /// Bending stiffness in `plane` at `xi` (clamped to `[0, 1]`) \[N m^2\].
    #[must_use]
    pub fn stiffness_at(&self, plane: Plane, xi: f64) -> f64 {
        self.interpolate(self.stiffness(plane), xi)
    }

    /// Whether every column is constant along the span.
    #[must_use]
    pub fn is_uniform(&self) -> bool {
        [&self.mass, &self.flap, &self.edge].iter().all(|c| c.iter().all(|&v| v == c[0]))
    }

    /// Calls `f(xi, w)` at every node of the Gauss-Legendre `rule` on
    /// each piece of `[a, b]` (clamped to `[0, 1]`) between stations, `w`
    /// the weight in units of `xi`: a sum that integrates, over `[a, b]`,
    /// any integrand that is a polynomial of degree `<= 2 n - 1` on every
    /// segment of the table (`n` the rule's points), e.g. a column (linear
    /// between stations) times a polynomial, exactly. The one quadrature of
    /// the interpolated table that the chains' link lumping and the
    /// reference beam's element matrices use.
    ///
    /// ```
    /// use flexhub_exact::{quadrature::GaussLegendre, Section};
    /// let s = Section::new(vec![0.0, 0.5, 1.0], vec![2.0, 1.0, 1.0], vec![1.0; 3], vec![1.0; 3])?;
    /// let mut mass = 0.0;
    /// s.integrate(0.25, 1.0, &GaussLegendre::new(2), |xi, w| mass += w * s.mass_at(xi));
    /// assert!((mass - (0.25 * 1.25 + 0.5)).abs() < 1e-15);
    /// # Ok::<(), flexhub_exact::ExactError>(())
    /// ```
    pub fn integrate(&self, a: f64, b: f64, rule: &GaussLegendre, mut f: impl FnMut(f64, f64)) {
        let (a, b) = (a.clamp(0.0, 1.0), b.clamp(0.0, 1.0));
        // The stations strictly inside (a, b), found by bisection: a
        // quadrature point's tension integrates from it outwards, so a
        // scan of every station here made a modal beam's build quadratic
        // in the station count.
        let (first, last) =
            (self.station.partition_point(|&x| x <= a), self.station.partition_point(|&x| x < b));
        let inner = self.station[first..last.max(first)].iter().copied();
        let mut lo = a;
        for hi in inner.chain([b]) {
            let width = hi - lo;
            if width > 0.0 {
                for (x, w) in rule.nodes.iter().zip(&rule.weights) {
                    f(lo + width * x, width * w);
                }
            }
            lo = hi;
        }
    }

    fn interpolate(&self, values: &[f64], xi: f64) -> f64 {
        let xi = xi.clamp(0.0, 1.0);
        let j = self.station.partition_point(|&x| x <= xi).clamp(1, self.station.len() - 1) - 1;
        let (a, b) = (self.station[j], self.station[j + 1]);
        let t = (xi - a) / (b - a);
        values[j] + t * (values[j + 1] - values[j])
    }
}
