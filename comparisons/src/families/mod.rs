//! Model families: the common face every model shows the report.
//!
//! A *family* is one way of modelling the spinning cantilever: the modal
//! beam ([`ModalBeam`]), the MuJoCo and the rapier link chains ([`chains`]);
//! the rapier-hooked beam ([`hooked`]); the geometrically exact reference beam ([`ReferenceFamily`]). One value of a type implementing [`Family`] is one
//! *setting* of that family's knobs (modes `n`, links `N`, step `dt`,
//! integrator, ...). The sections ask a setting three questions:
//!
//! * [`Family::modes_at`] (and [`Family::frequencies`] on a sweep): the nondimensional `omega_k` (and growth
//!   rates `sigma_k`) of the seed problem at constant spin, on an `eta`
//!   sweep (section a, section d's eigen column);
//! * [`Family::spinup`]: the Kane-Ryan-Banerjee spin-up of a scene
//!   (section b);
//! * [`Family::free_vibration`] and [`Family::stepper`]: a simulated free
//!   vibration at constant spin, and a bare step loop to time (sections c
//!   and d).
//!
//! A family that cannot answer a question returns a [`FamilyError`]; the
//! sections print its text instead of a number. To add a family:
//! implement [`Family`] for its settings struct and add settings to the
//! lists in [`settings`] (one list per section).

pub mod chains;
mod error;
mod family;
mod fit;
pub mod hooked;
mod kane;
mod modal;
mod reference;
pub mod settings;

pub use error::{no_gravity, FamilyError, FamilyResult};
pub use family::{
    fmt_dt, Description, Family, Measured, Mode, ModeQuery, ModesAt, SpinCase, Stepper, GROWTH_TOL,
};
pub use fit::fit_one_step;
pub use kane::kane_scene;
pub use modal::{fmt_integrator, ModalBeam, MIN_STEPS};
pub use reference::ReferenceFamily;
