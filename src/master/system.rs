//! The co-simulation master: a system of FMU instances coupled output-to-input, stepped with a
//! fixed communication step by one of three algorithms ([`Algorithm`]).
//!
//! Jacobi and Gauss–Seidel couple by zero-order hold: an input keeps the value it was given at
//! the start of a communication step for the whole step. Both orders are therefore first-order
//! accurate in the communication step on smooth problems (the coupling error halves when the step
//! halves). The interpolated algorithm passes polynomials instead (input and output derivatives).
//!
//! - **Jacobi**: at each communication point every input is set from the outputs at that point,
//!   then all components step (they could run in parallel).
//! - **Gauss–Seidel**: components step one after another, each setting its inputs just before
//!   its step, so it already sees the new outputs of the components stepped before it. The order
//!   is the one given with [`System::set_gauss_seidel_order`], else the one derived from the
//!   connections and the declared output dependencies (`super::order`: data-flow order, loops
//!   opened at a component without direct feedthrough; for locogear LocomotiveTrack, then
//!   drive1..drive4).
//!
//! A connection between Real variables of different units is converted linearly
//! (`super::units`: km/h to m/s, degC to K) and refused between incompatible units; every
//! algorithm converts (the interpolated one scales the exchanged derivatives too).
//!
//! - **Interpolated** (the default): the components that report output derivatives
//!   (`maxOutputDerivativeOrder` >= 1, the *leaders*: for locogear the four GearTransmission
//!   drives) step first from t_n to t_{n+1} with their inputs of t_n. Each other component (a
//!   *follower*: LocomotiveTrack) then gets every connected leader output not as a held value
//!   but as the polynomial the leader reports at t_{n+1} through its derivatives of orders
//!   1..m (m = the leader's maxOutputDerivativeOrder), re-expanded exactly about t_n,
//!   p^(j)(t_n) = sum_{k >= j} p^(k)(t_{n+1}) (-H)^(k-j) / (k-j)!, and set as the input's value
//!   and its derivatives (fmi2SetRealInputDerivatives; a follower that cannot interpolate inputs
//!   gets the value at t_{n+1}). Follower outputs reach the leaders at t_{n+1} right after the
//!   followers' step, and the leaders' outputs are read again: an output with direct
//!   feedthrough (a drive's mesh force) is then that of the exchanged state, in the recording and
//!   at the next step. With GearTransmission's derivatives (the polynomial through its internal
//!   sub-step values) LocomotiveTrack sees at each of its sub-steps the force the drive computed
//!   there, and at a communication step equal to the internal step the scheme is the monolithic
//!   solver's (docs/cosimulation.md gives the measured accuracy). Leaders are the components
//!   with `maxOutputDerivativeOrder` >= 1 and a connected output with direct feedthrough
//!   (ModelStructure); a follower that reports output derivatives gives them at each
//!   communication point to the leaders that can interpolate inputs (LocomotiveTrack's
//!   velocities and accelerations to the drives).
//!
//! Initialisation: instantiate, fmi2SetupExperiment, start values, fmi2EnterInitializationMode,
//! then one exchange in dependency order ([`initialization_waves`]): a connected output is read
//! once every input it depends on at initialisation (ModelStructure/InitialUnknowns, on inputs; an
//! omitted list means all of them) has been set, and the inputs it feeds are set right after. For
//! the locomotive system that is two waves: LocomotiveTrack's connector outputs (they depend on
//! parameters only) to the drives' inputs, then the drives' mesh loads to LocomotiveTrack. Only
//! connections caught in a declared loop fall back to as many passes of "read connected outputs,
//! set connected inputs" as there are components. Then fmi2ExitInitializationMode and one read of
//! every output (the recording at the start time, and the values the first step sets): FMUs that
//! report in Initialization Mode the outputs they start from (as locogear's do) need no exchange
//! after it.
//!
//! Start convention ([`InitialInputs`], `locogear cosim --initial-inputs`): the above is
//! `exchanged`, the default. `zero` is fmpy's `simulate_ssp` convention: no exchange in
//! Initialization Mode, every connected input 0 for the first step (Jacobi, Gauss–Seidel).

use std::time::Instant;

use crate::InputError;

use super::imported_fmu::{Fmu, FmuError, FmuInstance, InstanceOptions};
use super::model_description::Causality;
use super::order;
use super::units::{self, Conversion, DeclaredUnit, UnitError};
use crate::fmi2_schema::{Value, VarType};

/// A variable of a component: `component.variable`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct VarRef {
    /// Component (instance) name.
    pub component: String,
    /// Variable name in that component's modelDescription.
    pub variable: String,
}

impl VarRef {
    /// `component.variable`.
    pub fn new(component: impl Into<String>, variable: impl Into<String>) -> Self {
        Self {
            component: component.into(),
            variable: variable.into(),
        }
    }
}

impl std::fmt::Display for VarRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// An output of one component feeding an input of another.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    /// The output.
    pub from: VarRef,
    /// The input.
    pub to: VarRef,
}

/// Order in which components exchange values and step (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// All inputs from the outputs at the communication point, then all steps.
    Jacobi,
    /// One component after another in the order they were added.
    GaussSeidel,
    /// Leaders (components with maxOutputDerivativeOrder >= 1) step first; the others then get
    /// each leader output as the polynomial through the leader's values over the step just
    /// computed (value and input derivatives at the step's start, re-expanded from the output
    /// derivatives at its end); the leaders' inputs are then refreshed at the new point
    /// (see the module documentation and docs/cosimulation.md).
    #[default]
    Interpolated,
}

impl Algorithm {
    /// Every algorithm, the default first.
    pub const ALL: [Algorithm; 3] = [
        Algorithm::Interpolated,
        Algorithm::Jacobi,
        Algorithm::GaussSeidel,
    ];
}

impl std::str::FromStr for Algorithm {
    type Err = InputError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "jacobi" => Ok(Self::Jacobi),
            "gauss-seidel" | "gauss_seidel" | "gaussseidel" => Ok(Self::GaussSeidel),
            "interpolated" => Ok(Self::Interpolated),
            _ => Err(InputError::new(
                "algorithm",
                s,
                "must be interpolated, jacobi or gauss-seidel",
            )),
        }
    }
}

impl std::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Jacobi => "jacobi",
            Self::GaussSeidel => "gauss-seidel",
            Self::Interpolated => "interpolated",
        })
    }
}

/// What the connected inputs hold at the first communication step (the start convention;
/// docs/cosimulation.md, "Start conventions").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InitialInputs {
    /// The default: connected inputs are exchanged in Initialization Mode in dependency order
    /// ([`initialization_waves`]) and the first step sets them from the outputs read after
    /// fmi2ExitInitializationMode, as every later step does.
    #[default]
    Exchanged,
    /// As fmpy's `simulate_ssp`: no exchange in Initialization Mode (the inputs keep their start
    /// values there), and every connected input is 0 (false for Booleans) for the first step;
    /// from the second step on the inputs come from the outputs as usual. Jacobi and
    /// Gauss–Seidel only (the interpolated algorithm has no zero polynomial to pass).
    Zero,
}

impl std::str::FromStr for InitialInputs {
    type Err = InputError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "exchanged" => Ok(Self::Exchanged),
            "zero" => Ok(Self::Zero),
            _ => Err(InputError::new(
                "initial_inputs",
                s,
                "must be exchanged or zero",
            )),
        }
    }
}

impl std::fmt::Display for InitialInputs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Exchanged => "exchanged",
            Self::Zero => "zero",
        })
    }
}

/// Time grid and options of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunConfig {
    /// Start time, s.
    pub start_time_s: f64,
    /// Stop time, s (> start).
    pub stop_time_s: f64,
    /// Communication step, s (> 0). When it does not divide the interval, the last step is
    /// shortened to end exactly at the stop time.
    pub step_s: f64,
    /// Exchange order.
    pub algorithm: Algorithm,
    /// Relative tolerance passed to fmi2SetupExperiment, if any.
    pub tolerance: Option<f64>,
    /// Options of every instance.
    pub instance_options: InstanceOptions,
    /// Record every `record_every`-th communication point (1 = all; the start and the stop time
    /// are always recorded), to keep long runs at a fine step within memory.
    pub record_every: usize,
    /// What the connected inputs hold at the first step.
    pub initial_inputs: InitialInputs,
    /// [`Algorithm::Interpolated`]: the highest derivative order asked of a leader's outputs and
    /// set on its followers' inputs (`None`: the leader's maxOutputDerivativeOrder; the
    /// followers' own output derivatives fed to the leaders keep their declared order). A leader
    /// whose outputs follow a polynomial of degree `d` over each step (GearTransmission: the
    /// polynomial through its sub-step values, `d` = sub-steps per communication step,
    /// docs/cosimulation.md) reports zero above order `d`: a limit of `d` gives the same run and
    /// saves the calls and values of the zero orders.
    pub derivative_order_limit: Option<usize>,
}

impl RunConfig {
    /// A run from 0 to `stop_time_s` with step `step_s` and the given order.
    pub fn new(stop_time_s: f64, step_s: f64, algorithm: Algorithm) -> Self {
        Self {
            start_time_s: 0.0,
            stop_time_s,
            step_s,
            algorithm,
            tolerance: None,
            instance_options: InstanceOptions::default(),
            record_every: 1,
            initial_inputs: InitialInputs::Exchanged,
            derivative_order_limit: None,
        }
    }

    /// The communication points t_0 = start, ..., t_N = stop (computed as start + n h, no drift).
    pub fn communication_points(&self) -> Result<Vec<f64>, InputError> {
        let grid = self.grid()?;
        Ok((0..=grid.steps).map(|n| grid.point(n)).collect())
    }

    /// The communication grid, its points computed when asked, not stored (a 600 s run at
    /// 2e-5 s has 3e7 of them).
    fn grid(&self) -> Result<Grid, InputError> {
        InputError::check_positive("step_s", self.step_s)?;
        if !self.start_time_s.is_finite() {
            return Err(InputError::new(
                "start_time_s",
                self.start_time_s,
                "must be finite",
            ));
        }
        let span = self.stop_time_s - self.start_time_s;
        if !(span.is_finite() && span > 0.0) {
            return Err(InputError::new(
                "stop_time_s",
                self.stop_time_s,
                format!("must be finite and > start_time_s = {}", self.start_time_s),
            ));
        }
        let ratio = span / self.step_s;
        const MAX_STEPS: f64 = 1e9;
        if ratio > MAX_STEPS {
            return Err(InputError::new(
                "step_s",
                self.step_s,
                format!("gives more than {MAX_STEPS:e} steps over {span} s"),
            ));
        }
        let whole = ratio.round();
        let steps = if (ratio - whole).abs() <= 1e-9 * ratio.max(1.0) {
            whole
        } else {
            ratio.ceil()
        } as usize;
        Ok(Grid {
            start_s: self.start_time_s,
            stop_s: self.stop_time_s,
            step_s: self.step_s,
            steps,
        })
    }
}

/// Communication points t_n = start + n h for n < `steps`, t_steps = stop.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Grid {
    start_s: f64,
    stop_s: f64,
    step_s: f64,
    steps: usize,
}

impl Grid {
    /// t_n (the stop time for n >= steps).
    fn point(&self, n: usize) -> f64 {
        if n >= self.steps {
            self.stop_s
        } else {
            self.start_s + n as f64 * self.step_s
        }
    }
}

/// Why a system could not be built or run.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// An FMU call failed during initialisation or termination.
    #[error(transparent)]
    Fmu(Box<FmuError>),
    /// An FMU call failed while stepping.
    #[error("step from t = {time_s} s failed")]
    Step {
        /// Communication point at which the step started.
        time_s: f64,
        /// The failed call.
        source: Box<FmuError>,
    },
    /// Bad run configuration.
    #[error(transparent)]
    Input(#[from] InputError),
    /// Two components share a name.
    #[error("component {0:?} is defined twice")]
    DuplicateComponent(String),
    /// Reference to a component that is not in the system.
    #[error("no component named {0:?} in the system")]
    UnknownComponent(String),
    /// Reference to a variable the component does not have.
    #[error("component {component:?} has no variable {variable:?}")]
    UnknownVariable {
        /// Component.
        component: String,
        /// Variable.
        variable: String,
    },
    /// A connection end has the wrong causality.
    #[error("{var} has causality {found}, a connection {side} must be {expected}")]
    Causality {
        /// The variable.
        var: VarRef,
        /// Its causality.
        found: Causality,
        /// "start" or "end".
        side: &'static str,
        /// Required causality.
        expected: &'static str,
    },
    /// The two ends of a connection have different types.
    #[error("cannot connect {from} ({from_type}) to {to} ({to_type}): types differ")]
    TypeMismatch {
        /// Output.
        from: VarRef,
        /// Its type.
        from_type: VarType,
        /// Input.
        to: VarRef,
        /// Its type.
        to_type: VarType,
    },
    /// An input is the end of more than one connection.
    #[error("input {0} is connected twice")]
    InputConnectedTwice(VarRef),
    /// A String variable was asked to be recorded.
    #[error("{0} is a String; only numeric variables can be recorded")]
    NotRecordable(VarRef),
    /// The two ends of a connection have incompatible (or uncheckable) units.
    #[error("cannot connect {from} to {to}: {source}")]
    Unit {
        /// Output.
        from: VarRef,
        /// Input.
        to: VarRef,
        /// Why (boxed: the unit descriptions are large and this error is rare).
        source: Box<UnitError>,
    },
    /// A Gauss–Seidel order that does not list every component exactly once.
    #[error("Gauss-Seidel order {given:?}: {why}")]
    Order {
        /// The order given.
        given: Vec<String>,
        /// What is wrong with it.
        why: String,
    },
}

impl From<FmuError> for MasterError {
    fn from(e: FmuError) -> Self {
        Self::Fmu(Box::new(e))
    }
}

/// A system of components and connections, ready to run.
#[derive(Debug, Default, Clone)]
pub struct System {
    components: Vec<(String, Fmu)>,
    connections: Vec<Connection>,
    /// Unit conversions of connected inputs (the input, the conversion from its source's unit).
    conversions: Vec<(VarRef, Conversion)>,
    start_values: Vec<(VarRef, Value)>,
    recorded: Option<Vec<VarRef>>,
    /// Gauss–Seidel order given explicitly (component indices), else derived.
    order: Option<Vec<usize>>,
}

/// One recorded variable over the communication points.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// The variable.
    pub var: VarRef,
    /// Its unit, if declared.
    pub unit: Option<String>,
    /// One value per communication point (Integer and Boolean as numbers).
    pub values: Vec<f64>,
}

/// Time series recorded at the communication points.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    /// The communication points, s.
    pub time_s: Vec<f64>,
    /// The recorded variables, in the order of [`System::record`] (or components, then
    /// modelDescription order of their outputs).
    pub channels: Vec<Channel>,
}

impl Recording {
    /// The series of `component.variable`, if it was recorded.
    pub fn get(&self, component: &str, variable: &str) -> Option<&[f64]> {
        self.channels
            .iter()
            .find(|c| c.var.component == component && c.var.variable == variable)
            .map(|c| c.values.as_slice())
    }
}

/// Wall time spent in one component.
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentTiming {
    /// Component name.
    pub name: String,
    /// Sum of fmi2DoStep wall time, s: measured on every [`TIMED_EVERY`]-th communication step
    /// and scaled to all of them (an estimate, see [`TIMED_EVERY`]).
    pub do_step_s: f64,
    /// Sum of the fmi2Get*/fmi2Set* wall time of the exchange, s (estimated as `do_step_s`).
    pub exchange_s: f64,
    /// Number of fmi2DoStep calls.
    pub steps: usize,
}

/// Where the wall time of the stepping loop went.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Timings {
    /// Per component, in system order.
    pub components: Vec<ComponentTiming>,
    /// Instantiation and initialisation, s.
    pub initialization_s: f64,
    /// The stepping loop from the first to the last communication point, s.
    pub stepping_s: f64,
    /// The master's own part of `stepping_s` (bookkeeping, copying, recording), s: on the timed
    /// steps (every [`TIMED_EVERY`]-th) their wall time minus every component's do-step and
    /// exchange time on them, that share applied to `stepping_s`. (The timed steps carry the
    /// clock readings, which the untimed ones do not: comparing their component times, scaled,
    /// with the stepping time of all steps put more than all of it into the components.)
    pub master_s: f64,
}

impl Timings {
    /// `master_s / stepping_s` (0 for an empty run).
    pub fn master_share(&self) -> f64 {
        if self.stepping_s > 0.0 {
            self.master_s / self.stepping_s
        } else {
            0.0
        }
    }
}

/// Outcome of [`System::run`].
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Recorded series.
    pub recording: Recording,
    /// Wall times.
    pub timings: Timings,
}

impl System {
    /// An empty system.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a component (an instance of `fmu` called `name`). The order of calls is the
    /// Gauss–Seidel order.
    pub fn add_component(&mut self, name: &str, fmu: &Fmu) -> Result<(), MasterError> {
        if self.components.iter().any(|(n, _)| n == name) {
            return Err(MasterError::DuplicateComponent(name.to_string()));
        }
        self.components.push((name.to_string(), fmu.clone()));
        Ok(())
    }

    /// The component names in order.
    pub fn component_names(&self) -> Vec<&str> {
        self.components.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// The FMU of component `name`.
    pub fn fmu(&self, name: &str) -> Option<&Fmu> {
        self.components
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, fmu)| fmu)
    }

    /// The connections.
    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }

    fn lookup(&self, var: &VarRef) -> Result<&super::ScalarVariable, MasterError> {
        let (_, fmu) = self
            .components
            .iter()
            .find(|(n, _)| *n == var.component)
            .ok_or_else(|| MasterError::UnknownComponent(var.component.clone()))?;
        fmu.model_description()
            .variable(&var.variable)
            .ok_or_else(|| MasterError::UnknownVariable {
                component: var.component.clone(),
                variable: var.variable.clone(),
            })
    }

    /// Connect output `from` to input `to` (types must match; an input takes one connection;
    /// the units declared by the two FMUs must be compatible and are converted if they differ).
    pub fn connect(&mut self, from: VarRef, to: VarRef) -> Result<(), MasterError> {
        self.connect_in_units(from, to, None, None)
    }

    /// The unit `var` declares in its FMU, with that FMU's definition of it, if any.
    pub fn unit_of(&self, var: &VarRef) -> Option<DeclaredUnit> {
        let (_, fmu) = self.components.iter().find(|(n, _)| *n == var.component)?;
        let md = fmu.model_description();
        let unit = md.variable(&var.variable)?.unit.as_deref()?;
        Some(DeclaredUnit::lookup(unit, &[&md.unit_definitions]))
    }

    /// As [`System::connect`], with the units of the two ends given (an SSD connector's unit
    /// where the FMU declares none); `None` takes the unit the FMU declares.
    pub(crate) fn connect_in_units(
        &mut self,
        from: VarRef,
        to: VarRef,
        from_unit: Option<DeclaredUnit>,
        to_unit: Option<DeclaredUnit>,
    ) -> Result<(), MasterError> {
        let out = self.lookup(&from)?;
        if out.class.causality != Causality::Output {
            return Err(MasterError::Causality {
                var: from,
                found: out.class.causality,
                side: "start",
                expected: "output",
            });
        }
        let input = self.lookup(&to)?;
        if input.class.causality != Causality::Input {
            return Err(MasterError::Causality {
                var: to,
                found: input.class.causality,
                side: "end",
                expected: "input",
            });
        }
        let integer_like = |t: VarType| matches!(t, VarType::Integer | VarType::Enumeration);
        let same = out.class.var_type == input.class.var_type
            || (integer_like(out.class.var_type) && integer_like(input.class.var_type));
        if !same {
            return Err(MasterError::TypeMismatch {
                from_type: out.class.var_type,
                to_type: input.class.var_type,
                from,
                to,
            });
        }
        if self.connections.iter().any(|c| c.to == to) {
            return Err(MasterError::InputConnectedTwice(to));
        }
        if out.class.var_type == VarType::Real {
            let from_unit = from_unit.or_else(|| self.unit_of(&from));
            let to_unit = to_unit.or_else(|| self.unit_of(&to));
            match units::conversion(from_unit.as_ref(), to_unit.as_ref()) {
                Ok(None) => {}
                Ok(Some(conversion)) => self.conversions.push((to.clone(), conversion)),
                Err(source) => {
                    return Err(MasterError::Unit {
                        from,
                        to,
                        source: Box::new(source),
                    });
                }
            }
        }
        self.connections.push(Connection { from, to });
        Ok(())
    }

    /// The conversion applied to the value an input receives through its connection, if the
    /// two ends have different units.
    pub fn conversion(&self, input: &VarRef) -> Option<Conversion> {
        self.conversions
            .iter()
            .find(|(v, _)| v == input)
            .map(|(_, c)| *c)
    }

    /// Step the components in this order under Gauss–Seidel (every component exactly once),
    /// instead of the one derived from the connections and output dependencies.
    pub fn set_gauss_seidel_order(&mut self, names: &[String]) -> Result<(), MasterError> {
        let bad = |why: String| MasterError::Order {
            given: names.to_vec(),
            why,
        };
        let mut order = Vec::with_capacity(names.len());
        for name in names {
            let index = self
                .components
                .iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| bad(format!("no component named {name:?}")))?;
            if order.contains(&index) {
                return Err(bad(format!("{name:?} is listed twice")));
            }
            order.push(index);
        }
        if order.len() != self.components.len() {
            return Err(bad(format!(
                "lists {} of the {} components",
                order.len(),
                self.components.len()
            )));
        }
        self.order = Some(order);
        Ok(())
    }

    /// The Gauss–Seidel order (component names): the one given, else derived from the
    /// connections and the declared output dependencies (module documentation).
    pub fn gauss_seidel_order(&self) -> Vec<&str> {
        self.order_indices()
            .into_iter()
            .map(|i| self.components[i].0.as_str())
            .collect()
    }

    fn order_indices(&self) -> Vec<usize> {
        if let Some(order) = &self.order {
            return order.clone();
        }
        let index = |name: &str| {
            self.components
                .iter()
                .position(|(n, _)| n == name)
                .unwrap_or(0)
        };
        let edges: Vec<(usize, usize)> = self
            .connections
            .iter()
            .map(|c| (index(&c.from.component), index(&c.to.component)))
            .collect();
        let feedthrough: Vec<bool> = self
            .components
            .iter()
            .map(|(name, fmu)| {
                self.connections.iter().any(|c| {
                    c.from.component == *name
                        && order::output_has_feedthrough(fmu.model_description(), &c.from.variable)
                })
            })
            .collect();
        order::gauss_seidel_order(self.components.len(), &edges, &feedthrough)
    }

    /// Give `var` a value before initialisation (parameters, inputs without a connection, start
    /// values). A later call for the same variable replaces the earlier one.
    pub fn set_start(&mut self, var: VarRef, value: Value) -> Result<(), MasterError> {
        let declared = self.lookup(&var)?;
        let integer_like =
            declared.class.var_type == VarType::Enumeration && value.var_type() == VarType::Integer;
        if declared.class.var_type != value.var_type() && !integer_like {
            return Err(MasterError::from(FmuError::WrongType {
                component: var.component.clone(),
                variable: var.variable.clone(),
                expected: value.var_type(),
                found: declared.class.var_type,
            }));
        }
        self.start_values.retain(|(v, _)| *v != var);
        self.start_values.push((var, value));
        Ok(())
    }

    /// The declared type of `var`, if the component and variable exist.
    pub(crate) fn start_type(&self, var: &VarRef) -> Option<VarType> {
        self.lookup(var).ok().map(|v| v.class.var_type)
    }

    /// The start values given so far.
    pub fn start_values(&self) -> &[(VarRef, Value)] {
        &self.start_values
    }

    /// Record `var` at the communication points. Without any call, every numeric output of every
    /// component is recorded.
    pub fn record(&mut self, var: VarRef) -> Result<(), MasterError> {
        if self.lookup(&var)?.class.var_type == VarType::String {
            return Err(MasterError::NotRecordable(var));
        }
        let list = self.recorded.get_or_insert_with(Vec::new);
        if !list.contains(&var) {
            list.push(var);
        }
        Ok(())
    }

    fn recorded_vars(&self) -> Vec<VarRef> {
        if let Some(list) = &self.recorded {
            return list.clone();
        }
        self.components
            .iter()
            .flat_map(|(name, fmu)| {
                fmu.model_description()
                    .variables
                    .iter()
                    .filter(|v| {
                        v.class.causality == Causality::Output
                            && v.class.var_type != VarType::String
                    })
                    .map(|v| VarRef::new(name.clone(), v.name.clone()))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// Instantiate and initialise every component for `config`.
    pub fn start(&self, config: &RunConfig) -> Result<Simulation, MasterError> {
        let grid = config.grid()?;
        let zero = config.initial_inputs == InitialInputs::Zero;
        if zero && config.algorithm == Algorithm::Interpolated {
            return Err(MasterError::Input(InputError::new(
                "initial_inputs",
                config.initial_inputs,
                "zero needs the jacobi or gauss-seidel algorithm (the interpolated one passes \
                 the outputs' polynomials, which a zero start does not have)",
            )));
        }
        if config.derivative_order_limit == Some(0) {
            return Err(MasterError::Input(InputError::new(
                "derivative_order_limit",
                0,
                "must be at least 1 (order 1 is the least the interpolated algorithm passes)",
            )));
        }
        let started = Instant::now();
        let plan = Plan::new(self)?;
        let mut instances = Vec::with_capacity(self.components.len());
        for (name, fmu) in &self.components {
            let mut instance = fmu.instantiate(name, config.instance_options)?;
            instance.setup_experiment(
                config.tolerance,
                config.start_time_s,
                Some(config.stop_time_s),
            )?;
            instances.push(instance);
        }
        for (var, value) in &self.start_values {
            instances[plan.index(&var.component)].set_value(&var.variable, value)?;
        }
        for instance in &mut instances {
            instance.enter_initialization_mode()?;
        }
        let mut sim = Simulation {
            timings: Timings {
                components: self
                    .components
                    .iter()
                    .map(|(name, _)| ComponentTiming {
                        name: name.clone(),
                        do_step_s: 0.0,
                        exchange_s: 0.0,
                        steps: 0,
                    })
                    .collect(),
                ..Timings::default()
            },
            instances,
            plan,
            grid,
            next: 0,
            timed_stepping_s: 0.0,
            config: *config,
            recording: Recording::default(),
            interpolation: Interpolation::default(),
            zero_inputs: zero,
        };
        if config.algorithm == Algorithm::Interpolated {
            sim.interpolation = Interpolation::new(self, &sim.plan, config.derivative_order_limit)?;
        }
        // The zero start (fmpy's simulate_ssp) exchanges nothing in Initialization Mode.
        let waves = if zero {
            Vec::new()
        } else {
            initialization_waves(self)
        };
        for wave in waves {
            for &index in &wave.read {
                sim.read_outputs(index, true).map_err(MasterError::from)?;
            }
            for &index in &wave.write {
                sim.write_inputs(index).map_err(MasterError::from)?;
            }
        }
        for instance in &mut sim.instances {
            instance.exit_initialization_mode()?;
        }
        for index in 0..sim.instances.len() {
            sim.read_outputs(index, true).map_err(MasterError::from)?;
        }
        sim.recording.channels = sim
            .plan
            .recorded
            .iter()
            .map(|r| Channel {
                var: r.var.clone(),
                unit: r.unit.clone(),
                values: Vec::new(),
            })
            .collect();
        sim.record();
        for t in &mut sim.timings.components {
            t.exchange_s = 0.0;
        }
        sim.timings.initialization_s = started.elapsed().as_secs_f64();
        Ok(sim)
    }

    /// Run from start to stop: [`System::start`], every step, [`Simulation::finish`].
    pub fn run(&self, config: &RunConfig) -> Result<RunResult, MasterError> {
        let mut sim = self.start(config)?;
        while sim.step()? {}
        sim.finish()
    }
}

/// One step of the initial exchange: the components whose connected outputs are read, then those
/// whose connected inputs are set.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InitializationWave {
    /// Components read (indices in the order of [`System::add_component`]).
    pub read: Vec<usize>,
    /// Components whose connected inputs are set afterwards.
    pub write: Vec<usize>,
}

/// The initial exchange of `system` in dependency order (see the module docs). Each connection's
/// source output is read in the first wave in which every input of its component that it depends
/// on at initialisation (ModelStructure/InitialUnknowns, else Outputs, on inputs only: parameters
/// are set before initialisation; an omitted list means every input) is connected and already
/// set, or not connected. Connections that never become ready (a declared algebraic loop) are
/// exchanged in as many full passes as there are components, as a fixed-point iteration.
pub fn initialization_waves(system: &System) -> Vec<InitializationWave> {
    let count = system.components.len();
    let index = |name: &str| {
        system
            .components
            .iter()
            .position(|(n, _)| n == name)
            .unwrap_or(0)
    };
    // Per component: its inputs that a connection sets (by name), not yet set.
    let mut unset: Vec<Vec<&str>> = vec![Vec::new(); count];
    for c in &system.connections {
        unset[index(&c.to.component)].push(&c.to.variable);
    }
    // The inputs (names) a connected output depends on at initialisation; None: all inputs.
    let depends = |component: usize, output: &str| -> Option<Vec<String>> {
        let md = system.components[component].1.model_description();
        let i = md.variables.iter().position(|v| v.name == output)? + 1;
        let structure = &md.model_structure;
        let unknown = structure
            .initial_unknowns
            .iter()
            .chain(&structure.outputs)
            .find(|u| u.index == i)?;
        let deps = unknown.dependencies.as_ref()?;
        Some(
            deps.iter()
                .filter_map(|&d| md.variables.get(d.wrapping_sub(1)))
                .filter(|v| v.class.causality == Causality::Input)
                .map(|v| v.name.clone())
                .collect(),
        )
    };
    let mut pending: Vec<&Connection> = system.connections.iter().collect();
    let mut waves = Vec::new();
    while !pending.is_empty() {
        let ready = |c: &Connection| {
            let from = index(&c.from.component);
            match depends(from, &c.from.variable) {
                Some(deps) => deps.iter().all(|d| !unset[from].contains(&d.as_str())),
                None => unset[from].is_empty(),
            }
        };
        let (now, later): (Vec<&Connection>, Vec<&Connection>) =
            pending.into_iter().partition(|c| ready(c));
        if now.is_empty() {
            // A loop of initial dependencies: iterate over everything still pending.
            let all: Vec<usize> = (0..count).collect();
            for _ in 0..count {
                waves.push(InitializationWave {
                    read: all.clone(),
                    write: all.clone(),
                });
            }
            break;
        }
        let mut wave = InitializationWave {
            read: Vec::new(),
            write: Vec::new(),
        };
        for c in &now {
            let (from, to) = (index(&c.from.component), index(&c.to.component));
            if !wave.read.contains(&from) {
                wave.read.push(from);
            }
            if !wave.write.contains(&to) {
                wave.write.push(to);
            }
            unset[to].retain(|v| *v != c.to.variable);
        }
        wave.read.sort_unstable();
        wave.write.sort_unstable();
        waves.push(wave);
        pending = later;
    }
    waves
}

/// Where a value lives: component index and slot in that component's buffer of its type.
#[derive(Debug, Clone, Copy)]
struct Slot {
    component: usize,
    var_type: VarType,
    index: usize,
}

/// Values read from one component after each step (connected outputs and recorded variables),
/// batched per type.
#[derive(Debug, Default)]
struct Reads {
    /// The first `connected_reals` entries of `real_vrs` feed connections and are read at every
    /// step; the rest are only recorded and are read at the recorded points only.
    connected_reals: usize,
    real_vrs: Vec<u32>,
    reals: Vec<f64>,
    integer_vrs: Vec<u32>,
    integers: Vec<i32>,
    boolean_vrs: Vec<u32>,
    booleans: Vec<bool>,
    string_vrs: Vec<u32>,
    strings: Vec<String>,
    /// What to read again once new inputs are set at a recorded point, after the connected
    /// outputs were read just after the step: the indices into `real_vrs` of the connected
    /// outputs that depend on an input (ModelStructure; undeclared dependencies count as
    /// dependent) and of every recorded-only one; `refresh_vrs` alongside, `refreshed` scratch.
    refresh: Vec<usize>,
    refresh_vrs: Vec<u32>,
    refreshed: Vec<f64>,
}

impl Reads {
    fn slot(&mut self, component: usize, var_type: VarType, vr: u32) -> Slot {
        let vrs = match var_type {
            VarType::Real => &mut self.real_vrs,
            VarType::Integer | VarType::Enumeration => &mut self.integer_vrs,
            VarType::Boolean => &mut self.boolean_vrs,
            VarType::String => &mut self.string_vrs,
        };
        let index = match vrs.iter().position(|v| *v == vr) {
            Some(i) => i,
            None => {
                vrs.push(vr);
                vrs.len() - 1
            }
        };
        let var_type = if var_type == VarType::Enumeration {
            VarType::Integer
        } else {
            var_type
        };
        Slot {
            component,
            var_type,
            index,
        }
    }

    /// Sets `refresh` from `feeds_through(vr)`: whether output `vr` depends on an input.
    fn plan_refresh(&mut self, feeds_through: impl Fn(u32) -> bool) {
        self.refresh = (0..self.real_vrs.len())
            .filter(|&i| i >= self.connected_reals || feeds_through(self.real_vrs[i]))
            .collect();
        self.refresh_vrs = self.refresh.iter().map(|&i| self.real_vrs[i]).collect();
        self.refreshed = vec![0.0; self.refresh.len()];
    }

    fn size_buffers(&mut self) {
        self.reals = vec![0.0; self.real_vrs.len()];
        self.integers = vec![0; self.integer_vrs.len()];
        self.booleans = vec![false; self.boolean_vrs.len()];
        self.strings = vec![String::new(); self.string_vrs.len()];
    }
}

/// Inputs set on one component before each step, batched per type, with their sources.
#[derive(Debug, Default)]
struct Writes {
    real_vrs: Vec<u32>,
    real_sources: Vec<Slot>,
    reals: Vec<f64>,
    integer_vrs: Vec<u32>,
    integer_sources: Vec<Slot>,
    integers: Vec<i32>,
    boolean_vrs: Vec<u32>,
    boolean_sources: Vec<Slot>,
    booleans: Vec<bool>,
    string_vrs: Vec<u32>,
    string_sources: Vec<Slot>,
    /// Unit conversions: (index into `reals`, conversion), applied after the copy.
    converted: Vec<(usize, Conversion)>,
}

#[derive(Debug)]
struct RecordedVar {
    var: VarRef,
    unit: Option<String>,
    slot: Slot,
}

/// Connections and recordings resolved to value references and buffer slots.
#[derive(Debug)]
struct Plan {
    names: Vec<String>,
    reads: Vec<Reads>,
    writes: Vec<Writes>,
    recorded: Vec<RecordedVar>,
    /// Gauss–Seidel order (component indices).
    order: Vec<usize>,
}

impl Plan {
    fn new(system: &System) -> Result<Self, MasterError> {
        let names: Vec<String> = system.components.iter().map(|(n, _)| n.clone()).collect();
        let count = names.len();
        let mut plan = Self {
            names,
            reads: (0..count).map(|_| Reads::default()).collect(),
            writes: (0..count).map(|_| Writes::default()).collect(),
            recorded: Vec::new(),
            order: system.order_indices(),
        };
        for connection in &system.connections {
            let out = system.lookup(&connection.from)?;
            let input = system.lookup(&connection.to)?;
            let from = plan.index(&connection.from.component);
            let to = plan.index(&connection.to.component);
            let slot = plan.reads[from].slot(from, out.class.var_type, out.value_reference);
            let writes = &mut plan.writes[to];
            let vr = input.value_reference;
            match slot.var_type {
                VarType::Real => {
                    if let Some(conversion) = system.conversion(&connection.to) {
                        writes.converted.push((writes.real_vrs.len(), conversion));
                    }
                    writes.real_vrs.push(vr);
                    writes.real_sources.push(slot);
                }
                VarType::Integer | VarType::Enumeration => {
                    writes.integer_vrs.push(vr);
                    writes.integer_sources.push(slot);
                }
                VarType::Boolean => {
                    writes.boolean_vrs.push(vr);
                    writes.boolean_sources.push(slot);
                }
                VarType::String => {
                    writes.string_vrs.push(vr);
                    writes.string_sources.push(slot);
                }
            }
        }
        for reads in &mut plan.reads {
            reads.connected_reals = reads.real_vrs.len();
        }
        for var in system.recorded_vars() {
            let declared = system.lookup(&var)?;
            if declared.class.var_type == VarType::String {
                return Err(MasterError::NotRecordable(var));
            }
            let component = plan.index(&var.component);
            let slot = plan.reads[component].slot(
                component,
                declared.class.var_type,
                declared.value_reference,
            );
            plan.recorded.push(RecordedVar {
                unit: declared.unit.clone(),
                var,
                slot,
            });
        }
        for (reads, (_, fmu)) in plan.reads.iter_mut().zip(&system.components) {
            reads.size_buffers();
            let md = fmu.model_description();
            reads.plan_refresh(|vr| {
                md.variables
                    .iter()
                    .find(|v| v.value_reference == vr && v.class.causality == Causality::Output)
                    .is_none_or(|v| order::output_has_feedthrough(md, &v.name))
            });
        }
        for writes in &mut plan.writes {
            writes.reals = vec![0.0; writes.real_vrs.len()];
            writes.integers = vec![0; writes.integer_vrs.len()];
            writes.booleans = vec![false; writes.boolean_vrs.len()];
        }
        Ok(plan)
    }

    /// Index of a component known to exist (checked by `System::lookup`).
    fn index(&self, name: &str) -> usize {
        self.names.iter().position(|n| n == name).unwrap_or(0)
    }
}

/// Every how many communication steps the per-component times of [`Timings`] are measured (step
/// 0 and every `TIMED_EVERY`-th after it); [`Simulation::finish`] scales them to the run. Two
/// clock readings per FMI call and component (about 60 a step for the locomotive) cost as much as
/// a small model's exchange.
pub(crate) const TIMED_EVERY: usize = 16;

/// Seconds since `started` (0 for an untimed step, see [`Simulation::clock`]).
fn since(started: Option<Instant>) -> f64 {
    started.map_or(0.0, |s| s.elapsed().as_secs_f64())
}

/// A running system: instances initialised, stepping one communication step at a time.
#[derive(Debug)]
pub struct Simulation {
    instances: Vec<FmuInstance>,
    plan: Plan,
    grid: Grid,
    next: usize,
    config: RunConfig,
    recording: Recording,
    timings: Timings,
    /// The stepping wall time of the timed steps only (see [`Timings::master_s`]), s.
    timed_stepping_s: f64,
    /// Leaders, followers and the interpolated connections of [`Algorithm::Interpolated`].
    interpolation: Interpolation,
    /// [`InitialInputs::Zero`] and the first step not taken yet: every connected input is set
    /// to 0 instead of its source's output.
    zero_inputs: bool,
}

impl Simulation {
    /// Current communication point, s.
    pub fn time_s(&self) -> f64 {
        self.grid.point(self.next)
    }

    /// Number of communication steps in the run.
    pub(crate) fn step_count(&self) -> usize {
        self.grid.steps
    }

    /// The recording so far.
    pub fn recording(&self) -> &Recording {
        &self.recording
    }

    /// A start time when the current step is one of the timed ones (every [`TIMED_EVERY`]-th),
    /// else None.
    fn clock(&self) -> Option<Instant> {
        self.is_timed_step().then(Instant::now)
    }

    /// Whether the current step is one of the timed ones (every [`TIMED_EVERY`]-th).
    fn is_timed_step(&self) -> bool {
        self.next % TIMED_EVERY == 0
    }

    /// Hands every point recorded since the last drain to `push(t, values)` (`values` in the
    /// order of [`Recording::channels`], gathered into `row`) and forgets them, keeping the
    /// buffers: a caller that drains after every step streams the run (e.g. to `responses.csv`)
    /// and the recording never holds more than one point, whatever the duration, without an
    /// allocation per step ([`Simulation::take_recorded`] moves the buffers out instead). Stops
    /// at the first error of `push` (the points not yet handed over are dropped too).
    pub fn drain_recording<E>(
        &mut self,
        row: &mut Vec<f64>,
        mut push: impl FnMut(f64, &[f64]) -> Result<(), E>,
    ) -> Result<(), E> {
        let mut result = Ok(());
        for (i, &t) in self.recording.time_s.iter().enumerate() {
            row.clear();
            row.extend(self.recording.channels.iter().map(|c| c.values[i]));
            result = push(t, row);
            if result.is_err() {
                break;
            }
        }
        self.recording.time_s.clear();
        for channel in &mut self.recording.channels {
            channel.values.clear();
        }
        result
    }

    /// Reads the outputs of component `index`: all of them when `all`, else only those that feed
    /// connections (the recorded-only ones are not needed between recorded points).
    fn read_outputs(&mut self, index: usize, all: bool) -> Result<(), FmuError> {
        let started = self.clock();
        let reads = &mut self.plan.reads[index];
        let instance = &mut self.instances[index];
        let n = if all {
            reads.real_vrs.len()
        } else {
            reads.connected_reals
        };
        if n > 0 {
            instance.get_real(&reads.real_vrs[..n], &mut reads.reals[..n])?;
        }
        self.timings.components[index].exchange_s += since(started);
        self.read_outputs_other_types(index)
    }

    /// The Integer, Boolean and String outputs of component `index`.
    fn read_outputs_other_types(&mut self, index: usize) -> Result<(), FmuError> {
        let started = self.clock();
        let reads = &mut self.plan.reads[index];
        let instance = &mut self.instances[index];
        if !reads.integer_vrs.is_empty() {
            instance.get_integer(&reads.integer_vrs, &mut reads.integers)?;
        }
        if !reads.boolean_vrs.is_empty() {
            instance.get_boolean(&reads.boolean_vrs, &mut reads.booleans)?;
        }
        if !reads.string_vrs.is_empty() {
            reads.strings = instance.get_string(&reads.string_vrs)?;
        }
        self.timings.components[index].exchange_s += since(started);
        Ok(())
    }

    /// After new inputs at a recorded point, reads what they may have changed and what was not
    /// read after the step ([`Reads::refresh`]); the other outputs keep the values read just
    /// after the step, which the inputs do not move.
    fn refresh_outputs(&mut self, index: usize) -> Result<(), FmuError> {
        let reads = &self.plan.reads[index];
        if reads.refresh.len() == reads.real_vrs.len() {
            return self.read_outputs(index, true);
        }
        let started = self.clock();
        let reads = &mut self.plan.reads[index];
        if !reads.refresh.is_empty() {
            self.instances[index].get_real(&reads.refresh_vrs, &mut reads.refreshed)?;
            for (&i, &x) in reads.refresh.iter().zip(&reads.refreshed) {
                reads.reals[i] = x;
            }
        }
        self.timings.components[index].exchange_s += since(started);
        self.read_outputs_other_types(index)
    }

    fn write_inputs(&mut self, index: usize) -> Result<(), FmuError> {
        let started = self.clock();
        let (reads, writes) = (&self.plan.reads, &mut self.plan.writes[index]);
        if self.zero_inputs {
            // InitialInputs::Zero, first step: 0 whatever the source (no unit conversion: fmpy
            // sets the connector's 0 as it is).
            writes.reals.fill(0.0);
            writes.integers.fill(0);
            writes.booleans.fill(false);
        } else {
            for (value, slot) in writes.reals.iter_mut().zip(&writes.real_sources) {
                *value = reads[slot.component].reals[slot.index];
            }
            for (i, conversion) in &writes.converted {
                writes.reals[*i] = conversion.apply(writes.reals[*i]);
            }
            for (value, slot) in writes.integers.iter_mut().zip(&writes.integer_sources) {
                *value = reads[slot.component].integers[slot.index];
            }
            for (value, slot) in writes.booleans.iter_mut().zip(&writes.boolean_sources) {
                *value = reads[slot.component].booleans[slot.index];
            }
        }
        let instance = &mut self.instances[index];
        if !writes.real_vrs.is_empty() {
            instance.set_real(&writes.real_vrs, &writes.reals)?;
        }
        if !writes.integer_vrs.is_empty() {
            instance.set_integer(&writes.integer_vrs, &writes.integers)?;
        }
        if !writes.boolean_vrs.is_empty() {
            instance.set_boolean(&writes.boolean_vrs, &writes.booleans)?;
        }
        if !writes.string_vrs.is_empty() {
            let zero = self.zero_inputs;
            let strings: Vec<&str> = writes
                .string_sources
                .iter()
                .map(|s| {
                    if zero {
                        ""
                    } else {
                        reads[s.component].strings[s.index].as_str()
                    }
                })
                .collect();
            instance.set_string(&writes.string_vrs, &strings)?;
        }
        self.timings.components[index].exchange_s += since(started);
        Ok(())
    }

    fn do_step(&mut self, index: usize, t: f64, h: f64) -> Result<(), FmuError> {
        let started = self.clock();
        self.instances[index].do_step(t, h)?;
        let timing = &mut self.timings.components[index];
        timing.do_step_s += since(started);
        timing.steps += 1;
        Ok(())
    }

    fn record(&mut self) {
        self.recording.time_s.push(self.grid.point(self.next));
        for (channel, recorded) in self.recording.channels.iter_mut().zip(&self.plan.recorded) {
            let reads = &self.plan.reads[recorded.slot.component];
            let i = recorded.slot.index;
            let value = match recorded.slot.var_type {
                VarType::Real => reads.reals[i],
                VarType::Boolean => f64::from(u8::from(reads.booleans[i])),
                _ => f64::from(reads.integers[i]),
            };
            channel.values.push(value);
        }
    }

    /// Advance one communication step; `Ok(false)` once the stop time is reached.
    pub fn step(&mut self) -> Result<bool, MasterError> {
        if self.next >= self.grid.steps {
            return Ok(false);
        }
        let started = Instant::now();
        let timed = self.is_timed_step();
        let t = self.grid.point(self.next);
        let h = self.grid.point(self.next + 1) - t;
        let at = |source| MasterError::Step {
            time_s: t,
            source: Box::new(source),
        };
        let count = self.instances.len();
        let recorded = self.next + 1 == self.grid.steps
            || (self.next + 1) % self.config.record_every.max(1) == 0;
        match self.config.algorithm {
            Algorithm::Jacobi => {
                for i in 0..count {
                    self.write_inputs(i).map_err(at)?;
                }
                for i in 0..count {
                    self.do_step(i, t, h).map_err(at)?;
                }
                for i in 0..count {
                    self.read_outputs(i, recorded).map_err(at)?;
                }
            }
            Algorithm::GaussSeidel => {
                for k in 0..count {
                    let i = self.plan.order[k];
                    self.write_inputs(i).map_err(at)?;
                    self.do_step(i, t, h).map_err(at)?;
                    self.read_outputs(i, recorded).map_err(at)?;
                }
            }
            Algorithm::Interpolated => self.interpolated_step(t, h, recorded).map_err(at)?,
        }
        self.zero_inputs = false;
        self.next += 1;
        if recorded {
            self.record();
        }
        let elapsed = started.elapsed().as_secs_f64();
        self.timings.stepping_s += elapsed;
        if timed {
            self.timed_stepping_s += elapsed;
        }
        Ok(true)
    }

    /// fmi2Terminate every instance, free them, and return the recording and timings.
    pub(crate) fn finish(mut self) -> Result<RunResult, MasterError> {
        for instance in &mut self.instances {
            instance.terminate()?;
        }
        // The component times were measured on steps 0, TIMED_EVERY, 2 TIMED_EVERY, ...: scaled
        // to all the steps done.
        let done = self.next;
        let timed = done.div_ceil(TIMED_EVERY);
        let spent_timed: f64 = self
            .timings
            .components
            .iter()
            .map(|c| c.do_step_s + c.exchange_s)
            .sum();
        if self.timed_stepping_s > 0.0 {
            let share = (1.0 - spent_timed / self.timed_stepping_s).clamp(0.0, 1.0);
            self.timings.master_s = share * self.timings.stepping_s;
        }
        if timed > 0 {
            let scale = done as f64 / timed as f64;
            for c in &mut self.timings.components {
                c.do_step_s *= scale;
                c.exchange_s *= scale;
            }
        }
        Ok(RunResult {
            recording: std::mem::take(&mut self.recording),
            timings: std::mem::take(&mut self.timings),
        })
    }
}

/// A follower input fed by a leader output ([`Algorithm::Interpolated`]).
#[derive(Debug, Clone)]
struct InterpolatedInput {
    /// The follower's input.
    input_vr: u32,
    /// The leader.
    leader: usize,
    /// Index of the output in the leader's `output_vrs`.
    output: usize,
    /// Unit conversion of the connection (value: scale and offset; derivatives: scale).
    conversion: Option<Conversion>,
}

/// One leader's outputs whose derivatives the followers need.
#[derive(Debug, Clone, Default)]
struct LeaderOutputs {
    index: usize,
    /// maxOutputDerivativeOrder of the leader.
    order: usize,
    output_vrs: Vec<u32>,
    /// The value references of `fmi2GetRealOutputDerivatives`: each of `output_vrs` for orders
    /// 1..=order (order-major), with `orders` alongside.
    request_vrs: Vec<u32>,
    orders: Vec<i32>,
    /// Derivatives read after the leader's step, in request order.
    derivatives: Vec<f64>,
    /// The outputs at t_{n+1}.
    values: Vec<f64>,
    /// Inputs fed by followers with derivatives: (input vr, index into `feeds`, index into that
    /// feed's `output_vrs`, the scale of the connection's unit conversion if any).
    fed: Vec<(u32, usize, usize, Option<f64>)>,
    /// fmi2SetRealInputDerivatives arguments for `fed` (orders 1..=the feed's order each,
    /// order-major up to `fed_top`, the highest of them).
    fed_top: usize,
    fed_vrs: Vec<u32>,
    fed_orders: Vec<i32>,
    fed_values: Vec<f64>,
}

/// A follower's outputs whose derivatives at the communication point go to the leaders' inputs.
#[derive(Debug, Clone, Default)]
struct FollowerOutputs {
    index: usize,
    order: usize,
    output_vrs: Vec<u32>,
    request_vrs: Vec<u32>,
    orders: Vec<i32>,
    derivatives: Vec<f64>,
}

/// One follower's interpolated inputs.
#[derive(Debug, Clone, Default)]
struct FollowerInputs {
    index: usize,
    /// Derivative order passed (0: the follower cannot interpolate inputs).
    order: usize,
    inputs: Vec<InterpolatedInput>,
    value_vrs: Vec<u32>,
    values: Vec<f64>,
    derivative_vrs: Vec<u32>,
    derivative_orders: Vec<i32>,
    derivatives: Vec<f64>,
}

/// Roles and buffers of [`Algorithm::Interpolated`].
#[derive(Debug, Clone, Default)]
struct Interpolation {
    leaders: Vec<LeaderOutputs>,
    followers: Vec<FollowerInputs>,
    feeds: Vec<FollowerOutputs>,
    /// Whether the leaders got their input derivatives for the coming step.
    fed: bool,
    /// Scratch: Taylor coefficients about t_{n+1} of one output, orders 0..=order.
    taylor: Vec<f64>,
    /// Scratch: the same about t_n.
    shifted: Vec<f64>,
    /// Scratch: the weights of [`shift_taylor`] for the step.
    weights: Vec<f64>,
}

impl Interpolation {
    fn new(system: &System, plan: &Plan, limit: Option<usize>) -> Result<Self, MasterError> {
        let capabilities: Vec<(usize, bool)> = system
            .components
            .iter()
            .map(|(_, fmu)| {
                let cs = fmu.model_description().co_simulation.as_ref();
                (
                    cs.map_or(0, |c| c.max_output_derivative_order as usize),
                    cs.is_some_and(|c| c.can_interpolate_inputs),
                )
            })
            .collect();
        // A leader reports output derivatives and has a connected output with direct feedthrough
        // (ModelStructure: it depends on an input at the same communication point).
        let feedthrough: Vec<bool> = system
            .components
            .iter()
            .map(|(name, fmu)| {
                let md = fmu.model_description();
                system.connections.iter().any(|c| {
                    c.from.component == *name
                        && md
                            .variables
                            .iter()
                            .position(|v| v.name == c.from.variable)
                            .is_some_and(|i| {
                                md.model_structure
                                    .outputs
                                    .iter()
                                    .find(|u| u.index == i + 1)
                                    .is_none_or(|u| {
                                        u.dependencies.as_ref().is_none_or(|d| !d.is_empty())
                                    })
                            })
                })
            })
            .collect();
        let is_leader = |i: usize| capabilities[i].0 >= 1 && feedthrough[i];
        let mut this = Self::default();
        for (i, (order, _)) in capabilities.iter().enumerate() {
            if is_leader(i) {
                this.leaders.push(LeaderOutputs {
                    index: i,
                    order: limit.map_or(*order, |l| (*order).min(l)),
                    ..Default::default()
                });
            }
        }
        for (i, (_, interpolates)) in capabilities.iter().enumerate() {
            if is_leader(i) {
                continue;
            }
            let mut follower = FollowerInputs {
                index: i,
                ..Default::default()
            };
            let mut order = usize::MAX;
            for c in system
                .connections
                .iter()
                .filter(|c| plan.index(&c.to.component) == i)
            {
                let from = plan.index(&c.from.component);
                let out = system.lookup(&c.from)?;
                if !is_leader(from) || out.class.var_type != VarType::Real {
                    continue;
                }
                let leader = this
                    .leaders
                    .iter_mut()
                    .position(|l| l.index == from)
                    .unwrap_or(0);
                let outputs = &mut this.leaders[leader].output_vrs;
                let output = match outputs.iter().position(|v| *v == out.value_reference) {
                    Some(k) => k,
                    None => {
                        outputs.push(out.value_reference);
                        outputs.len() - 1
                    }
                };
                order = order.min(this.leaders[leader].order);
                follower.inputs.push(InterpolatedInput {
                    input_vr: system.lookup(&c.to)?.value_reference,
                    leader,
                    output,
                    conversion: system.conversion(&c.to),
                });
            }
            if follower.inputs.is_empty() {
                continue;
            }
            follower.order = if *interpolates { order } else { 0 };
            follower.value_vrs = follower.inputs.iter().map(|x| x.input_vr).collect();
            follower.values = vec![0.0; follower.inputs.len()];
            for k in 1..=follower.order {
                for x in &follower.inputs {
                    follower.derivative_vrs.push(x.input_vr);
                    follower.derivative_orders.push(k as i32);
                }
            }
            follower.derivatives = vec![0.0; follower.derivative_vrs.len()];
            this.followers.push(follower);
        }
        // Follower outputs into leaders, with the follower's derivatives when both sides can.
        for connection in &system.connections {
            let from = plan.index(&connection.from.component);
            let to = plan.index(&connection.to.component);
            let (order, _) = capabilities[from];
            if is_leader(from) || !is_leader(to) || order == 0 || !capabilities[to].1 {
                continue;
            }
            let out = system.lookup(&connection.from)?;
            if out.class.var_type != VarType::Real {
                continue;
            }
            let feed = match this.feeds.iter().position(|f| f.index == from) {
                Some(f) => f,
                None => {
                    this.feeds.push(FollowerOutputs {
                        index: from,
                        order,
                        ..Default::default()
                    });
                    this.feeds.len() - 1
                }
            };
            let outputs = &mut this.feeds[feed].output_vrs;
            let output = match outputs.iter().position(|v| *v == out.value_reference) {
                Some(k) => k,
                None => {
                    outputs.push(out.value_reference);
                    outputs.len() - 1
                }
            };
            let input_vr = system.lookup(&connection.to)?.value_reference;
            let leader = this.leaders.iter().position(|l| l.index == to).unwrap_or(0);
            let scale = system.conversion(&connection.to).map(|c| c.scale);
            this.leaders[leader]
                .fed
                .push((input_vr, feed, output, scale));
        }
        for feed in &mut this.feeds {
            for k in 1..=feed.order {
                for &vr in &feed.output_vrs {
                    feed.request_vrs.push(vr);
                    feed.orders.push(k as i32);
                }
            }
            feed.derivatives = vec![0.0; feed.request_vrs.len()];
        }
        for leader in &mut this.leaders {
            // Order-major, as every derivative request: the inputs of one order in a row, so a
            // block of consecutive references stays one run for the FMU.
            leader.fed_top = leader
                .fed
                .iter()
                .map(|&(_, feed, _, _)| this.feeds[feed].order)
                .max()
                .unwrap_or(0);
            for k in 1..=leader.fed_top {
                for &(vr, feed, _, _) in &leader.fed {
                    if k <= this.feeds[feed].order {
                        leader.fed_vrs.push(vr);
                        leader.fed_orders.push(k as i32);
                    }
                }
            }
            leader.fed_values = vec![0.0; leader.fed_vrs.len()];
        }
        let mut widest = 0;
        for leader in &mut this.leaders {
            for k in 1..=leader.order {
                for &vr in &leader.output_vrs {
                    leader.request_vrs.push(vr);
                    leader.orders.push(k as i32);
                }
            }
            leader.derivatives = vec![0.0; leader.request_vrs.len()];
            leader.values = vec![0.0; leader.output_vrs.len()];
            widest = widest.max(leader.order);
        }
        this.taylor = vec![0.0; widest + 1];
        this.shifted = vec![0.0; widest + 1];
        this.weights = vec![0.0; widest + 1];
        Ok(this)
    }
}

/// The weights `w[m] = (-h)^m / m!` of [`shift_taylor`] for `m` in `0..w.len()`, built as the
/// running product `w[m] = w[m - 1] (-h / m)`: once per communication step for every input.
pub(crate) fn shift_weights(h: f64, w: &mut [f64]) {
    let mut factor = 1.0;
    for (m, wm) in w.iter_mut().enumerate() {
        if m > 0 {
            factor *= -h / m as f64;
        }
        *wm = factor;
    }
}

/// `p^(j)(t - h)` for `j` in `0..out.len()` from the Taylor coefficients `c[k] = p^(k)(t)`, exact
/// for a polynomial of degree < `c.len()`: `p^(j)(t - h) = sum_{k >= j} c[k] (-h)^(k-j) / (k-j)!`,
/// with the weights `w` of [`shift_weights`] (at least `c.len()` of them).
pub(crate) fn shift_taylor(c: &[f64], w: &[f64], out: &mut [f64]) {
    for (j, o) in out.iter_mut().enumerate() {
        let mut sum = 0.0;
        for (ck, wm) in c.iter().skip(j).zip(w) {
            sum += ck * wm;
        }
        *o = sum;
    }
}

impl Simulation {
    /// One step of [`Algorithm::Interpolated`] (see the module documentation).
    fn interpolated_step(&mut self, t: f64, h: f64, recorded: bool) -> Result<(), FmuError> {
        let mut ip = std::mem::take(&mut self.interpolation);
        let result = self.interpolated_step_with(&mut ip, t, h, recorded);
        self.interpolation = ip;
        result
    }

    fn interpolated_step_with(
        &mut self,
        ip: &mut Interpolation,
        t: f64,
        h: f64,
        recorded: bool,
    ) -> Result<(), FmuError> {
        let is_leader = |i: usize, ip: &Interpolation| ip.leaders.iter().any(|l| l.index == i);
        let count = self.instances.len();
        if !ip.fed {
            self.feed_leaders(ip)?;
        }
        for l in 0..ip.leaders.len() {
            let index = ip.leaders[l].index;
            // Its connected outputs are read after its new inputs below (the values before them
            // go to the followers as `values`).
            self.do_step(index, t, h)?;
            let started = self.clock();
            let leader = &mut ip.leaders[l];
            let instance = &mut self.instances[index];
            if !leader.output_vrs.is_empty() {
                instance.get_real(&leader.output_vrs, &mut leader.values)?;
                instance.get_real_output_derivatives(
                    &leader.request_vrs,
                    &leader.orders,
                    &mut leader.derivatives,
                )?;
            }
            self.timings.components[index].exchange_s += since(started);
        }
        for f in 0..ip.followers.len() {
            let index = ip.followers[f].index;
            let started = self.clock();
            let Interpolation {
                leaders,
                followers,
                taylor,
                shifted,
                weights,
                ..
            } = &mut *ip;
            let follower = &mut followers[f];
            let weights = &mut weights[..=follower.order];
            shift_weights(h, weights);
            let n = follower.inputs.len();
            for (x_index, x) in follower.inputs.iter().enumerate() {
                let leader = &leaders[x.leader];
                let width = leader.output_vrs.len();
                let c = &mut taylor[..=follower.order];
                c[0] = leader.values[x.output];
                for (k, ck) in c.iter_mut().enumerate().skip(1) {
                    *ck = leader.derivatives[(k - 1) * width + x.output];
                }
                if follower.order == 0 {
                    follower.values[x_index] = x.conversion.map_or(c[0], |k| k.apply(c[0]));
                    continue;
                }
                let shifted = &mut shifted[..=follower.order];
                shift_taylor(c, weights, shifted);
                for (k, value) in shifted.iter().enumerate().skip(1) {
                    follower.derivatives[(k - 1) * n + x_index] =
                        x.conversion.map_or(*value, |c| c.scale * value);
                }
            }
            let instance = &mut self.instances[index];
            if follower.order > 0 {
                // The values at t_n are already set (the leaders' outputs at t_n, through which
                // the polynomial passes): only the derivatives change.
                instance.set_real_input_derivatives(
                    &follower.derivative_vrs,
                    &follower.derivative_orders,
                    &follower.derivatives,
                )?;
            } else {
                instance.set_real(&follower.value_vrs, &follower.values)?;
            }
            self.timings.components[index].exchange_s += since(started);
        }
        for i in 0..count {
            if !is_leader(i, ip) {
                self.do_step(i, t, h)?;
                self.read_outputs(i, false)?;
            }
        }
        // Everyone's inputs at t_{n+1}, the leaders' first (their outputs feed through), and the
        // outputs of that exchanged state, recorded and used by the next step.
        for l in 0..ip.leaders.len() {
            let index = ip.leaders[l].index;
            self.write_inputs(index)?;
            self.read_outputs(index, recorded)?;
        }
        self.feed_leaders(ip)?;
        for i in 0..count {
            if !is_leader(i, ip) {
                self.write_inputs(i)?;
                if recorded {
                    // outputs that depend on the new inputs (a model updates them on fmi2SetReal)
                    self.refresh_outputs(i)?;
                }
            }
        }
        Ok(())
    }

    /// The followers' output derivatives at the current point into the leaders' inputs.
    fn feed_leaders(&mut self, ip: &mut Interpolation) -> Result<(), FmuError> {
        for feed in &mut ip.feeds {
            let started = self.clock();
            self.instances[feed.index].get_real_output_derivatives(
                &feed.request_vrs,
                &feed.orders,
                &mut feed.derivatives,
            )?;
            self.timings.components[feed.index].exchange_s += since(started);
        }
        for leader in &mut ip.leaders {
            if leader.fed.is_empty() {
                continue;
            }
            let started = self.clock();
            let mut j = 0;
            for k in 0..leader.fed_top {
                for &(_, f, output, scale) in &leader.fed {
                    let feed = &ip.feeds[f];
                    if k >= feed.order {
                        continue;
                    }
                    let derivative = feed.derivatives[k * feed.output_vrs.len() + output];
                    // A unit conversion scales the derivatives (its offset drops out).
                    leader.fed_values[j] = scale.map_or(derivative, |s| s * derivative);
                    j += 1;
                }
            }
            self.instances[leader.index].set_real_input_derivatives(
                &leader.fed_vrs,
                &leader.fed_orders,
                &leader.fed_values,
            )?;
            self.timings.components[leader.index].exchange_s += since(started);
        }
        ip.fed = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shifted_taylor_coefficients_are_the_polynomials_derivatives_a_step_earlier() {
        // p(t) = 3 - 2 t + 5 t^2 - t^3 + 0.5 t^4 about t = 0; its derivatives at t and t - h.
        let p = |t: f64, j: usize| -> f64 {
            let c = [3.0, -2.0, 5.0, -1.0, 0.5];
            let mut sum = 0.0;
            for (k, ck) in c.iter().enumerate().skip(j) {
                // d^j/dt^j t^k = k! / (k - j)! t^(k - j)
                let falling: f64 = ((k - j + 1)..=k).map(|i| i as f64).product();
                sum += ck * falling * t.powi((k - j) as i32);
            }
            sum
        };
        let (t, h) = (0.7, 0.25);
        let c: Vec<f64> = (0..5).map(|j| p(t, j)).collect();
        let mut w = [0.0; 5];
        shift_weights(h, &mut w);
        let mut out = [0.0; 5];
        shift_taylor(&c, &w, &mut out);
        for (j, got) in out.iter().enumerate() {
            let want = p(t - h, j);
            assert!(
                (got - want).abs() < 1e-12 * want.abs().max(1.0),
                "order {j}: {got} {want}"
            );
        }
        // fewer outputs than coefficients: the low orders only
        let mut low = [0.0; 2];
        shift_taylor(&c, &w, &mut low);
        assert_eq!(low, [out[0], out[1]]);
    }

    #[test]
    fn communication_points_cover_the_interval() {
        let c = RunConfig::new(1.0, 0.1, Algorithm::Jacobi);
        let p = c.communication_points().unwrap();
        assert_eq!(p.len(), 11);
        assert_eq!(p[10], 1.0);
        assert!((p[3] - 0.3).abs() < 1e-15);
        let c = RunConfig::new(1.0, 0.3, Algorithm::Jacobi);
        let p = c.communication_points().unwrap();
        assert_eq!(p.len(), 5);
        assert!((p[4] - p[3] - 0.1).abs() < 1e-12, "last step shortened");
        assert!(
            RunConfig::new(1.0, 0.0, Algorithm::Jacobi)
                .communication_points()
                .is_err()
        );
        assert!(
            RunConfig::new(-1.0, 0.1, Algorithm::Jacobi)
                .communication_points()
                .is_err()
        );
        assert_eq!(
            "gauss-seidel".parse::<Algorithm>().unwrap(),
            Algorithm::GaussSeidel
        );
        assert!("gs".parse::<Algorithm>().is_err());
    }
}
