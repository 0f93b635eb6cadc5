//! The locomotive as a co-simulation: LocomotiveTrack plus four GearTransmission FMUs coupled by
//! locogear's own master ([`crate::master`]) through an SSP system structure (docs/model.md sections 9
//! and 10).
//!
//! - [`locomotive_ssp`]: the SystemStructure.ssd of the reference system (components, connections, the
//!   parameter set that cracks drive 1), written into `systems/locomotive.ssp` with the FMUs by
//!   `tools/build-fmus`;
//! - [`general`]: runs any `.ssp` (components, connections with unit conversion, parameter
//!   bindings, start values) and streams the chosen `component.variable` columns;
//! - [`run`]: runs an `.ssp` at a fixed communication step (Jacobi or Gauss–Seidel) and returns
//!   the channels of the standalone solver, so that `locogear cosim` and `locogear simulate`
//!   write the same `responses.csv` columns.

pub mod compare;
pub mod general;
pub mod locomotive_ssp;
pub mod run;

pub use compare::{
    COMPARED_CHANNELS, CompareError, PointComparison, compare_channel, compare_channels,
};
pub use general::{Column, SystemRunOptions, SystemRunSummary, run_system};
pub use locomotive_ssp::locomotive_system;
pub use run::{
    ComponentIo, CosimControl, CosimError, CosimOptions, CosimResult, CosimSummary,
    locomotive_view, run_cosim, run_cosim_recording_io, run_cosim_with,
};
