//! The coupled locomotive-track model and the standalone (monolithic) solver.
//!
//! - [`track_model`]: what the coupled model needs from a track ([`TrackModel`]), and a rigid track
//!   (for vehicle-only checks);
//! - [`zhai_track`]: Zhai's ballasted track as a [`TrackModel`] ([`ZhaiTrack`], the default);
//! - [`assembly`]: the core [`VehicleTrackCore`] (bodies, track, contacts, irregularity) and its two
//!   assemblies, [`ExternalDriveLocomotive`] (drive loads as inputs: the LocomotiveTrack FMU) and
//!   [`MonolithicLocomotive`] (drive units inside: the monolithic solver);
//! - [`initial`]: static equilibrium and the steady-running initial state;
//! - [`standalone`]: the standalone (monolithic) solver: build a scenario's model, the time loop
//!   with the traction controller, the recorded channels and the summary;
//! - [`scenario`]: the scenario file, validated once into model parameters and run settings;
//! - [`channels`]: the output channels and where they are streamed to.

pub mod assembly;
pub mod initial;
pub mod track_model;
pub mod zhai_track;

pub use assembly::{
    ContactSnapshot, ExternalDriveLocomotive, MonolithicLocomotive, PartTimes, SimError,
    VehicleTrackCore,
};
pub use initial::{LocomotiveInitial, SteadyState};
pub use track_model::{RigidTrack, TrackModel};
pub use zhai_track::ZhaiTrack;

pub mod channels;
pub mod scenario;
pub mod standalone;

pub use channels::{ChannelSink, Channels, CsvChannelWriter, DiscardChannels};
pub use scenario::Scenario;
pub use standalone::{
    ChannelStats, RunResult, RunSummary, build_locomotive, main_channel_stats, run_scenario,
    run_scenario_into, run_track_length_m,
};

#[cfg(test)]
mod tests;
#[cfg(test)]
mod window_tests;
