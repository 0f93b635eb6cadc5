//! The TractionMotor FMU: the inverter-fed traction motor between LocomotiveTrack's torque demand
//! and GearTransmission's rotor (`docs/model.md` section 13).
//!
//! - [`model`]: the [`crate::fmi::FmuModel`] over [`crate::motor::TractionMotor`];
//! - [`variables`]: value references (inputs 0..=1, outputs 100..=103, Real parameters
//!   200..=205, Integer parameter 300), the inputs and outputs;
//! - [`parameters`]: every parameter declared once;
//! - `documentation.html`: the FMU's documentation text.

pub mod model;
pub mod parameters;
pub mod variables;

pub use model::TractionMotorFmu;
pub use parameters::{PARAMETERS, TractionMotorParams};
pub use variables::*;

/// The model the FMU crate `fmu/traction_motor` exports.
pub type Model = TractionMotorFmu;
