//! FMI 2.0 Co-Simulation importer and co-simulation master.
//!
//! - [`Fmu`] / [`FmuInstance`]: load any FMI 2.0 Co-Simulation FMU (safe unpacking, quick-xml
//!   modelDescription parsing, `dlopen` of `binaries/linux64/<modelIdentifier>.so`, all 34
//!   functions resolved) and drive it through typed, checked calls.
//! - [`System`]: components, parameters and start values, connections, and a fixed-step master
//!   with Jacobi or Gauss–Seidel order that records outputs and per-component wall time.
//! - [`ssp`]: read and write SSP 1.0 `SystemStructure.ssd` files and `.ssp` packages.
//! - [`units`]: unit checks and conversions on connections; [`order`]: the Gauss–Seidel order
//!   derived from the connections and the declared output dependencies.
//!
//! This is the one place besides `src/fmi` where `unsafe` is allowed: the C boundary of the
//! importer. Every unsafe block states why it holds.

pub mod archive;
pub mod fmi2;
mod imported_fmu;
mod library;
pub mod logger;
pub mod model_description;
pub mod order;
pub mod units;

pub use crate::fmi2_schema::{Value, VarType};
pub use archive::{ArchiveError, UnpackBudget, UnpackLimits};
pub use fmi2::Status;
pub use imported_fmu::{Fmu, FmuError, FmuInstance, FmuState, InstanceOptions};
pub use library::LibraryError;
pub use logger::{LogRecord, LogSink};
pub use model_description::{
    Causality, Initial, ModelDescription, ScalarVariable, Variability, VariableClass,
};
pub mod system;

pub use system::{
    Algorithm, Channel, ComponentTiming, Connection, InitialInputs, InitializationWave,
    MasterError, Recording, RunConfig, RunResult, Simulation, System, Timings, VarRef,
    initialization_waves,
};
pub mod ssp;
