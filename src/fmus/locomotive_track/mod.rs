//! The LocomotiveTrack FMU: the Bo-Bo locomotive on Zhai's track with its four drives external
//! (each coupled to a GearTransmission FMU through the variables `drive[k].*`).
//!
//! - [`model`]: the [`crate::fmi::FmuModel`] over [`crate::simulate::ExternalDriveLocomotive`];
//! - [`variables`]: value references by block and the variable table;
//! - [`parameters`]: every parameter declared once, and the scenario they describe;
//! - `documentation.html`: the FMU's documentation text.

pub mod model;
pub mod parameters;
pub mod variables;

pub use model::LocomotiveTrack;
pub use parameters::{LocomotiveTrackParams, PARAMETERS};
pub use variables::*;

/// The model the FMU crate `fmu/locomotive_track` exports.
pub type Model = LocomotiveTrack;
