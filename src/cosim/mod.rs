//! The locomotive as a co-simulation: LocomotiveTrack plus four GearTransmission FMUs coupled by
//! locogear's own master ([`crate::master`]) through an SSP system structure (docs/model.md sections 9
//! and 10).
//!
//! - [`locomotive_ssp`]: the SystemStructure.ssd of the reference system (components, connections, the
//!   parameter set that cracks drive 1), written into `systems/locomotive.ssp` with the FMUs by
//!   `tools/build-fmus`;
//! - [`general`]: runs any `.ssp` (components, connections with unit conversion, parameter
//!   bindings, start values) and streams the chosen `component.variable` columns;
//! - [`run`]: runs an `.ssp` at a fixed communication step and returns the channels of the
//!   standalone solver (in memory, or streamed to a `ChannelSink` by [`run_cosim_into`], the
//!   master's recording drained after every step), so that `locogear cosim` and
//!   `locogear simulate` write the same `responses.csv` columns;
//! - [`compare`]: e = rms(co - standalone) / rms(standalone) point by point, both solvers' rows
//!   through one output path ([`SameOutput`]).

pub mod compare;
pub mod general;
pub mod locomotive_ssp;
pub mod run;

pub use compare::{
    COMPARED_CHANNELS, CompareError, PointComparison, SameOutput, compare_channel,
    compare_channels, internal_steps_per, standalone_same_output,
};
pub use general::{Column, SystemRunOptions, SystemRunSummary, run_system};
pub use locomotive_ssp::locomotive_system;
pub use run::{
    ComponentIo, CosimControl, CosimError, CosimOptions, CosimResult, CosimRun, CosimSummary,
    locomotive_view, output_polynomial_degree, run_cosim, run_cosim_into,
    run_cosim_into_with_points, run_cosim_recording_io, run_cosim_with,
};
