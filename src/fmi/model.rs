//! The trait a model implements to become an FMU. Models know nothing of C: no pointers, no
//! status codes, no state machine.

use serde::Serialize;
use serde::de::DeserializeOwned;

use super::variables::Variable;
use crate::InputError;

/// Why a model call failed. The export layer turns every variant into `fmi2Error` (or
/// `fmi2Discard` for [`ModelError::Terminated`]) and logs the message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter or input is out of range; the message names it, its value and the limit.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The model has no variable of the requested type with this value reference.
    #[error("no {kind} variable with value reference {vr}")]
    UnknownReference {
        /// Requested type (Real, Integer, ...).
        kind: &'static str,
        /// The value reference.
        vr: u32,
    },
    /// The computation failed (e.g. a non-finite state); the step cannot be completed.
    #[error("{0}")]
    Failed(String),
    /// The model cannot go beyond `at_s` (e.g. the end of the track) and has advanced exactly
    /// there. `fmi2DoStep` returns `fmi2Discard` and the instance enters stepFailed, where
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` reports `at_s`.
    #[error("the model stops at t = {at_s} s: {reason}")]
    Terminated {
        /// Time reached, s.
        at_s: f64,
        /// Why it stops.
        reason: String,
    },
}

/// Severity of a message a model sends to the host.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogKind {
    /// Progress and diagnostic information (category `logModel`).
    Info,
    /// Something is not quite right but the computation goes on (category `logStatusWarning`).
    Warning,
}

/// Where a model writes its messages. The FMU hands it the host's logger (filtered by
/// `fmi2SetDebugLogging`); a native Rust run can hand [`NullLog`] or [`VecLog`].
pub trait ModelLog {
    /// Whether messages of this kind reach anyone (to skip formatting when nobody listens).
    fn enabled(&self, kind: LogKind) -> bool;
    /// Send one message.
    fn log(&mut self, kind: LogKind, message: &str);
}

/// A sink that drops everything.
#[derive(Clone, Copy, Debug, Default)]
pub struct NullLog;

impl ModelLog for NullLog {
    fn enabled(&self, _: LogKind) -> bool {
        false
    }
    fn log(&mut self, _: LogKind, _: &str) {}
}

/// A sink that keeps every message (for tests and native runs).
#[derive(Clone, Debug, Default)]
pub struct VecLog(pub Vec<(LogKind, String)>);

impl ModelLog for VecLog {
    fn enabled(&self, _: LogKind) -> bool {
        true
    }
    fn log(&mut self, kind: LogKind, message: &str) {
        self.0.push((kind, message.to_string()));
    }
}

/// Facts about a model written into its modelDescription.xml and documentation.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    /// `modelName` and documentation title.
    pub name: &'static str,
    /// One-line `description` attribute.
    pub description: &'static str,
    /// What the model computes, its equations and sources (HTML paragraphs for the documentation).
    pub documentation_html: &'static str,
    /// `version` attribute.
    pub version: &'static str,
    /// DefaultExperiment: start time, s.
    pub start_time_s: f64,
    /// DefaultExperiment: stop time, s.
    pub stop_time_s: f64,
    /// DefaultExperiment: communication step size, s.
    pub step_size_s: f64,
}

/// A model that the export layer can turn into an FMI 2.0 Co-Simulation FMU.
///
/// FMU state capture is `Clone`, serialisation is serde, so the model keeps *all* its state in
/// `self` (no globals, no interior pointers). Value references are those of [`FmuModel::variables`];
/// the layer checks the reference and its type against that table before calling the typed
/// getters and setters, which only map a reference to a field.
pub trait FmuModel: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// `modelIdentifier`: file name of the shared library and of the `.fmu`.
    const MODEL_IDENTIFIER: &'static str;

    /// Default of the layer's parameter `max_communication_step` (s): `fmi2DoStep` refuses a
    /// longer communication step with `fmi2Error`, so that one call cannot run for hours (see
    /// [`crate::fmi::limits`]). 1 s of simulated time costs a few seconds of wall time for the
    /// locogear models at their default internal steps; a model with a cheaper or dearer step may
    /// choose another default.
    const MAX_COMMUNICATION_STEP_S: f64 = 1.0;

    /// `canInterpolateInputs`: the model takes Real input derivatives
    /// ([`FmuModel::set_real_input_derivative`]) and uses them inside the next step.
    const CAN_INTERPOLATE_INPUTS: bool = false;

    /// `maxOutputDerivativeOrder`: the highest order [`FmuModel::get_real_output_derivative`]
    /// answers for every Real output (0: none).
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 0;

    /// Name, description, documentation and default experiment.
    fn info() -> ModelInfo;

    /// The variable table (see [`crate::fmi::variables`]).
    fn variables() -> Vec<Variable>;

    /// The model with its documented defaults (the start values of the table).
    fn new() -> Self;

    /// Read a Real variable.
    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;

    /// Write a Real input or parameter.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;

    /// Read an Integer variable (the default: the model has none).
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        Err(ModelError::UnknownReference {
            kind: "Integer",
            vr,
        })
    }

    /// Write an Integer input or parameter.
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), ModelError> {
        Err(ModelError::UnknownReference {
            kind: "Integer",
            vr,
        })
    }

    /// Read a Boolean variable.
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        Err(ModelError::UnknownReference {
            kind: "Boolean",
            vr,
        })
    }

    /// Write a Boolean input or parameter.
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), ModelError> {
        Err(ModelError::UnknownReference {
            kind: "Boolean",
            vr,
        })
    }

    /// Read a String variable.
    fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        Err(ModelError::UnknownReference { kind: "String", vr })
    }

    /// Write a String input or parameter.
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), ModelError> {
        Err(ModelError::UnknownReference { kind: "String", vr })
    }

    /// Called after every fmi2SetReal batch: a model whose outputs depend on its inputs through
    /// a costly update (re-evaluating accelerations) does it here once, so the outputs read next
    /// are those of the new inputs. The default does nothing.
    fn real_inputs_set(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Whether every Real output is finite, if the model can tell more cheaply than the layer,
    /// which otherwise reads each output through [`FmuModel::get_real`] after every
    /// `fmi2DoStep` (for a model with many outputs, a dispatch per output and step). The
    /// layer trusts `Some(true)` and then reads nothing; on `Some(false)` or `None` (the
    /// default) it reads every output and names the first non-finite one. So an override must
    /// check exactly the values its outputs are (or values they are finite whenever these are).
    fn real_outputs_finite(&self) -> Option<bool> {
        None
    }

    /// fmi2SetRealInputDerivatives for one Real input `vr` (checked to be one): its derivative
    /// of `order` (>= 1) at the current communication point, for the next step (see
    /// [`crate::fmi::derivatives::InputDerivatives`]). Only called when
    /// [`FmuModel::CAN_INTERPOLATE_INPUTS`].
    fn set_real_input_derivative(
        &mut self,
        vr: u32,
        order: u32,
        _value: f64,
    ) -> Result<(), ModelError> {
        Err(ModelError::Failed(format!(
            "input {vr}: no input derivative of order {order} (canInterpolateInputs=\"false\")"
        )))
    }

    /// fmi2GetRealOutputDerivatives for one Real output `vr` (checked to be one): its derivative
    /// of `order` (1..=[`FmuModel::MAX_OUTPUT_DERIVATIVE_ORDER`]) at the current time.
    fn get_real_output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        Err(ModelError::Failed(format!(
            "output {vr}: no output derivative of order {order} (maxOutputDerivativeOrder=\"0\")"
        )))
    }

    /// [`FmuModel::get_real`] of the consecutive value references `first..first + out.len()`
    /// into `out`. The layer calls it for a run of consecutive references of one class in an
    /// fmi2GetReal call (a master reading a block of outputs), each checked to be a Real
    /// variable, so that a model keeping such a block together copies it instead of decoding
    /// each reference. The default reads them one by one ([`each`]); an override must give
    /// exactly what `get_real` gives, and the same first error.
    fn get_real_run(&self, first: u32, out: &mut [f64]) -> Result<(), ModelError> {
        each::get_real(self, first, out)
    }

    /// [`FmuModel::set_real`] of `values` to the consecutive value references from `first`,
    /// which the layer checked to be settable Real variables of one class, with finite values
    /// (see [`FmuModel::get_real_run`]). The default writes them one by one, in order.
    fn set_real_run(&mut self, first: u32, values: &[f64]) -> Result<(), ModelError> {
        each::set_real(self, first, values)
    }

    /// [`FmuModel::set_real_input_derivative`] of one `order` for the consecutive Real inputs
    /// from `first` (checked by the layer), in order. The default sets them one by one.
    fn set_real_input_derivative_run(
        &mut self,
        first: u32,
        order: u32,
        values: &[f64],
    ) -> Result<(), ModelError> {
        each::set_real_input_derivative(self, first, order, values)
    }

    /// [`FmuModel::get_real_output_derivative`] of one `order` for the consecutive Real outputs
    /// from `first` (checked by the layer). The default reads them one by one.
    fn get_real_output_derivative_run(
        &self,
        first: u32,
        order: u32,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        each::get_real_output_derivative(self, first, order, out)
    }

    /// Initialization Mode (FMI 2.0.5 section 4.2.4 lets a master read the InitialUnknowns
    /// there): bring the outputs up to date with the parameters and the inputs set so far, so that
    /// every output reads what it will read right after `fmi2ExitInitializationMode` (the state
    /// the model starts from, not 0). The layer calls it before a getter that reads an output in
    /// Initialization Mode, after the range check of the parameters; a model that builds its state
    /// at the end of initialisation builds it here and reuses it at
    /// [`FmuModel::exit_initialization_mode`] unless a parameter changed since. The default does
    /// nothing: the outputs read as the getters give them.
    fn update_initial_outputs(&mut self, _log: &mut dyn ModelLog) -> Result<(), ModelError> {
        Ok(())
    }

    /// End of initialisation: check the parameters (an out-of-range one gives
    /// [`ModelError::Input`] naming it) and build whatever derives from them. The layer has
    /// already checked every parameter against its declared `[min, max]`.
    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> Result<(), ModelError>;

    /// Advance from `t` to exactly `t + h` (h > 0) with the model's own internal sub-steps,
    /// holding the inputs constant over the step.
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), ModelError>;
}

/// The one-by-one forms of the run methods of [`FmuModel`] (their defaults; an override calls them
/// for the runs it does not keep together): each reference from `first` in order, the first error
/// returned.
pub mod each {
    use super::{FmuModel, ModelError};

    /// [`FmuModel::get_real`] of `first..first + out.len()`.
    pub fn get_real<M: FmuModel>(m: &M, first: u32, out: &mut [f64]) -> Result<(), ModelError> {
        for (vr, o) in (first..).zip(out.iter_mut()) {
            *o = m.get_real(vr)?;
        }
        Ok(())
    }

    /// [`FmuModel::set_real`] of `values` from `first`.
    pub fn set_real<M: FmuModel>(m: &mut M, first: u32, values: &[f64]) -> Result<(), ModelError> {
        for (vr, &x) in (first..).zip(values) {
            m.set_real(vr, x)?;
        }
        Ok(())
    }

    /// [`FmuModel::set_real_input_derivative`] of `order` for `values` from `first`.
    pub fn set_real_input_derivative<M: FmuModel>(
        m: &mut M,
        first: u32,
        order: u32,
        values: &[f64],
    ) -> Result<(), ModelError> {
        for (vr, &x) in (first..).zip(values) {
            m.set_real_input_derivative(vr, order, x)?;
        }
        Ok(())
    }

    /// [`FmuModel::get_real_output_derivative`] of `order` for `first..first + out.len()`.
    pub fn get_real_output_derivative<M: FmuModel>(
        m: &M,
        first: u32,
        order: u32,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        for (vr, o) in (first..).zip(out.iter_mut()) {
            *o = m.get_real_output_derivative(vr, order)?;
        }
        Ok(())
    }
}
