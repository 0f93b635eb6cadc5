//! The generic FMI 2.0 Co-Simulation export layer.
//!
//! A model implements [`FmuModel`] (variable table, defaults, typed get/set, end of
//! initialisation, `do_step`); it knows nothing of C. This layer gives it the 34 FMI 2.0
//! functions (25 common + 9 Co-Simulation) through one mechanism: `src/fmi/exports.rs`, a file of
//! thin `#[unsafe(no_mangle)] extern "C"` forwarders to [`glue`], which every FMU crate under
//! `fmu/` pulls in with
//!
//! ```text
//! type Model = locogear::fmus::oscillator::Model;
//! include!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../src/fmi/exports.rs"));
//! ```
//!
//! `exports.rs` is not part of the library's module tree (it names the type alias `Model` that
//! the including crate defines); cbindgen reads it directly to write the C header.
//!
//! The same variable table produces the modelDescription.xml ([`model_description`]), the GUID
//! ([`hash::guid`]), the documentation and the `.fmu` package ([`package`]).
//!
//! Rules enforced for every model: the FMI 2.0.5 state machine ([`state_machine`]); null
//! pointers, unknown value references and wrong types give `fmi2Error` with a log line; every
//! `fmi2Error` moves the instance to the error state (recover with `fmi2SetFMUstate` or
//! `fmi2Reset`); every call runs inside `catch_unwind`; no global mutable state; non-finite Real
//! inputs and outputs and over-long communication steps are refused ([`limits`]).

pub mod derivatives;
#[cfg(feature = "tools")]
pub mod documentation;
pub mod ffi;
pub mod glue;
pub mod hash;
pub mod instance;
pub mod limits;
pub mod logging;
pub mod model;
#[cfg(feature = "tools")]
pub mod model_description;
#[cfg(feature = "tools")]
pub mod package;
pub mod parameter;
#[cfg(feature = "tools")]
pub mod registry;
pub mod serialize;
pub mod state_machine;
pub mod units;
pub mod variables;

pub use model::{FmuModel, LogKind, ModelError, ModelInfo, ModelLog, NullLog, VecLog};
pub use state_machine::{FnId, Phase};
pub use variables::{Causality, Initial, Range, VarType, Variability, Variable, VariableClass};
