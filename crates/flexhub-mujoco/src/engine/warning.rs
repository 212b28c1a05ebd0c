//! MuJoCo's warning counters, which [`super::Data::step`] turns into errors.

/// MuJoCo's `mjtWarning` counters, in `d->warning` order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Warning {
    /// `mjWARN_INERTIA`: a body's inertia became invalid.
    Inertia,
    /// `mjWARN_CONTACTFULL`: contact buffer full.
    ContactFull,
    /// `mjWARN_CNSTRFULL`: constraint buffer full.
    ConstraintFull,
    /// `mjWARN_VGEOMFULL`: visual geom buffer full.
    VisualGeomFull,
    /// `mjWARN_BADQPOS`: NaN or huge `qpos`; MuJoCo reset the state.
    BadQpos,
    /// `mjWARN_BADQVEL`: NaN or huge `qvel`; MuJoCo reset the state.
    BadQvel,
    /// `mjWARN_BADQACC`: NaN or huge `qacc`; MuJoCo reset the state.
    BadQacc,
    /// `mjWARN_BADCTRL`: NaN or huge `ctrl`; MuJoCo zeroed it.
    BadCtrl,
}

impl Warning {
    pub(super) const ALL: [Warning; 8] = [
        Warning::Inertia,
        Warning::ContactFull,
        Warning::ConstraintFull,
        Warning::VisualGeomFull,
        Warning::BadQpos,
        Warning::BadQvel,
        Warning::BadQacc,
        Warning::BadCtrl,
    ];
}
