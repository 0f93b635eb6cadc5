//! Any SSP 1.0 system of FMI 2.0 Co-Simulation FMUs run by locogear's master: the general run
//! behind `locogear cosim --ssp FILE`. The locomotive's channels ([`super::run`]) are one view on
//! it: a choice of recorded variables renamed to the standalone solver's channel names.
//!
//! The package is read by [`crate::master::ssp::SspPackage`] (components, several instances of
//! one FMU, connections with unit checks and conversions, parameter bindings inline and from
//! `.ssv` files); start values given here override the package's bindings. The recorded
//! variables ([`Column`]) are `component.variable` names, by default every numeric output of
//! every component in SSD order, and each recorded row is handed to a
//! [`ChannelSink`] as soon as the master has computed it.

use std::path::{Path, PathBuf};

use super::run::{CosimControl, CosimError};
use crate::InputError;
use crate::master::ssp::{SspError, SspPackage};
use crate::master::{
    Algorithm, Causality, InitialInputs, MasterError, Recording, RunConfig, RunResult, Simulation,
    System, UnpackBudget, Value, VarRef, VarType,
};
use crate::simulate::ChannelSink;

/// One recorded variable and the name of its column.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Column name (`component.variable` in the general run; the channel name in a view).
    pub name: String,
    /// The variable.
    pub var: VarRef,
    /// Its unit as the FMU declares it (`-` when none).
    pub unit: String,
}

/// What a general run runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemRunOptions {
    /// The `.ssp` package.
    pub ssp: PathBuf,
    /// Communication step, s; `None`: the smallest DefaultExperiment stepSize of the FMUs.
    pub step_s: Option<f64>,
    /// Stop time, s; `None`: the SSD's DefaultExperiment stopTime, else 1 s.
    pub stop_s: Option<f64>,
    /// Exchange order.
    pub algorithm: Algorithm,
    /// Output sample rate, Hz; `None`: every communication point.
    pub sample_rate_hz: Option<f64>,
    /// Variables to record (`component.variable`); empty: every numeric output.
    pub record: Vec<String>,
    /// Start values (`component.variable`, value) set after the package's bindings.
    pub start_values: Vec<(String, Value)>,
    /// What the connected inputs hold at the first step (the master's start convention).
    pub initial_inputs: InitialInputs,
}

/// Figures of a general run.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemRunSummary {
    /// The columns written, in order.
    pub columns: Vec<Column>,
    /// Communication step used, s.
    pub step_s: f64,
    /// Stop time used, s.
    pub stop_s: f64,
    /// The Gauss–Seidel order used (component names), also for the other algorithms.
    pub order: Vec<String>,
    /// Master timings (per component, master share).
    pub result: RunResult,
}

pub(crate) fn ssp_err(source: SspError) -> CosimError {
    CosimError::Ssp(Box::new(source))
}

pub(crate) fn master_err(e: MasterError) -> CosimError {
    CosimError::Master(Box::new(e))
}

/// Unpack `ssp` within `budget` and build its [`System`].
pub fn open_system(ssp: &Path, budget: &UnpackBudget) -> Result<(SspPackage, System), CosimError> {
    let package = SspPackage::open_with(ssp, budget).map_err(ssp_err)?;
    let system = package.load_system().map_err(ssp_err)?;
    Ok((package, system))
}

/// `component.variable` as a [`VarRef`] of `system` (the longest component name that matches, so
/// that a component name may contain dots), checked to exist: an unknown component or variable is
/// an [`InputError`] naming it (exit code 2 at the CLI).
pub(crate) fn resolve(system: &System, name: &str) -> Result<VarRef, CosimError> {
    let mut names = system.component_names();
    names.sort_by_key(|n| std::cmp::Reverse(n.len()));
    let var = names
        .iter()
        .find_map(|component| {
            name.strip_prefix(component)
                .and_then(|rest| rest.strip_prefix('.'))
                .map(|variable| VarRef::new(*component, variable))
        })
        .ok_or_else(|| {
            InputError::new(
                "variable",
                name,
                format!(
                    "must be component.variable with one of the components {}",
                    system.component_names().join(", ")
                ),
            )
        })?;
    if system.start_type(&var).is_none() {
        // A name the user gave (--record, --set): bad input, not a failure of the run.
        return Err(InputError::new(
            "variable",
            name,
            format!(
                "component {:?} has no variable {:?}",
                var.component, var.variable
            ),
        )
        .into());
    }
    Ok(var)
}

/// The columns of `names` (`component.variable`), or of every numeric output of every component
/// (SSD order, then modelDescription order) when `names` is empty.
pub(crate) fn columns(system: &System, names: &[String]) -> Result<Vec<Column>, CosimError> {
    let column = |var: VarRef| {
        let unit = system
            .unit_of(&var)
            .map_or_else(|| "-".to_string(), |u| u.name);
        Column {
            name: var.to_string(),
            var,
            unit,
        }
    };
    if !names.is_empty() {
        return names
            .iter()
            .map(|n| resolve(system, n).map(column))
            .collect();
    }
    let mut all = Vec::new();
    for component in system.component_names() {
        let Some(fmu) = system.fmu(component) else {
            continue;
        };
        for v in &fmu.model_description().variables {
            if v.class.causality == Causality::Output && v.class.var_type != VarType::String {
                all.push(column(VarRef::new(component, v.name.clone())));
            }
        }
    }
    Ok(all)
}

/// Every communication point, or every n-th for `sample_rate_hz` (1 / (rate step) must be whole).
pub(crate) fn run_config(
    stop_s: f64,
    step_s: f64,
    algorithm: Algorithm,
    sample_rate_hz: Option<f64>,
) -> Result<RunConfig, InputError> {
    InputError::check_positive("cosim.step_s", step_s)?;
    InputError::check_positive("cosim.stop_s", stop_s)?;
    let mut config = RunConfig::new(stop_s, step_s, algorithm);
    let Some(rate) = sample_rate_hz else {
        return Ok(config);
    };
    InputError::check_positive("cosim.sample_rate_hz", rate)?;
    if rate * step_s > 1.0 + 1e-9 {
        return Err(InputError::new(
            "cosim.sample_rate_hz",
            rate,
            format!("must be at most 1 / step = {} Hz", 1.0 / step_s),
        ));
    }
    // Samples only at communication points: 1 / (rate step) must be whole, else the rate written
    // would not be the rate asked for (8e-5 s at 5 kHz would sample every 2.4e-4 s).
    let per_sample = 1.0 / (rate * step_s);
    let every = per_sample.round().max(1.0);
    if (per_sample - every).abs() > 1e-6 * every {
        return Err(InputError::new(
            "cosim.sample_rate_hz",
            rate,
            format!(
                "must be 1 / (n step) for a whole n: the step {step_s} s gives {per_sample} steps \
                 per sample (nearest rates {} Hz and {} Hz)",
                1.0 / (per_sample.floor().max(1.0) * step_s),
                1.0 / (per_sample.ceil() * step_s)
            ),
        ));
    }
    config.record_every = every as usize;
    Ok(config)
}

/// Steps `sim` to the end under `control`, reporting progress (0..1) and handing every new
/// recorded row to `on_row` (the recording then holds that row as its last sample; the rows
/// handed over are dropped from it), the initial one included.
pub(crate) fn step_through(
    mut sim: Simulation,
    control: &CosimControl<'_>,
    progress: &mut dyn FnMut(f64),
    on_row: &mut dyn FnMut(&Recording) -> Result<(), CosimError>,
) -> Result<RunResult, CosimError> {
    let steps = sim.step_count().max(1) as f64;
    let mut done = 0.0;
    // Each row is handed over, then dropped from the recording, so that a run of any length
    // holds one row (issue 12 item 3); the recording of the result is empty.
    let mut scratch = Vec::new();
    let mut hand_over = |sim: &mut Simulation| -> Result<(), CosimError> {
        if !sim.recording().time_s.is_empty() {
            on_row(sim.recording())?;
            let _ = sim.drain_recording(&mut scratch, |_, _| Ok::<(), ()>(()));
        }
        Ok(())
    };
    hand_over(&mut sim)?;
    loop {
        if (control.cancelled)() {
            return Err(CosimError::Cancelled { at_s: sim.time_s() });
        }
        if !sim.step().map_err(master_err)? {
            break;
        }
        hand_over(&mut sim)?;
        done += 1.0;
        progress(done / steps);
    }
    sim.finish().map_err(master_err)
}

/// The communication step of `options`, or the smallest DefaultExperiment stepSize its FMUs
/// declare.
fn step_of(system: &System, options: &SystemRunOptions) -> Result<f64, CosimError> {
    if let Some(step) = options.step_s {
        return Ok(step);
    }
    system
        .component_names()
        .into_iter()
        .filter_map(|c| system.fmu(c))
        .filter_map(|fmu| {
            fmu.model_description()
                .default_experiment
                .as_ref()?
                .step_size_s
        })
        .fold(None, |min: Option<f64>, s| {
            Some(min.map_or(s, |m| m.min(s)))
        })
        .ok_or_else(|| {
            InputError::new(
                "cosim.step_s",
                "none",
                "must be given: no FMU of the system declares a DefaultExperiment stepSize",
            )
            .into()
        })
}

/// A general run with its package loaded, start values set and columns chosen, ready to step
/// ([`prepare`], then [`PreparedRun::run`]).
#[derive(Debug)]
pub struct PreparedRun {
    /// Kept so that the unpacked package outlives the run.
    _package: SspPackage,
    system: System,
    config: RunConfig,
    /// The columns that will be written, in order.
    pub columns: Vec<Column>,
}

/// Load `options.ssp`, set the start values, choose the columns and the time grid.
pub fn prepare(
    options: &SystemRunOptions,
    control: &CosimControl<'_>,
) -> Result<PreparedRun, CosimError> {
    let (package, mut system) = open_system(&options.ssp, &control.unpack)?;
    for (name, value) in &options.start_values {
        let var = resolve(&system, name)?;
        let value = match (value, system.start_type(&var)) {
            (Value::Integer(i), Some(VarType::Real)) => Value::Real(f64::from(*i)),
            _ => value.clone(),
        };
        system.set_start(var, value).map_err(master_err)?;
    }
    let columns = columns(&system, &options.record)?;
    for c in &columns {
        system.record(c.var.clone()).map_err(master_err)?;
    }
    let step_s = step_of(&system, options)?;
    let stop_s = options.stop_s.or(package.ssd.stop_time_s).unwrap_or(1.0);
    let mut config = run_config(stop_s, step_s, options.algorithm, options.sample_rate_hz)?;
    config.initial_inputs = options.initial_inputs;
    Ok(PreparedRun {
        _package: package,
        system,
        config,
        columns,
    })
}

impl PreparedRun {
    /// Instantiate, initialise and step the system, handing each recorded row (the columns in
    /// order) to `sink` as soon as it is computed.
    pub fn run(
        self,
        control: &CosimControl<'_>,
        sink: &mut dyn ChannelSink,
        progress: &mut dyn FnMut(f64),
    ) -> Result<SystemRunSummary, CosimError> {
        let sim = self.system.start(&self.config).map_err(master_err)?;
        // Column c is the recording's channel of its variable (a variable listed twice is
        // recorded once).
        let slots: Vec<usize> = self
            .columns
            .iter()
            .map(|c| {
                sim.recording()
                    .channels
                    .iter()
                    .position(|ch| ch.var == c.var)
                    .unwrap_or(0)
            })
            .collect();
        let mut row = vec![0.0; self.columns.len()];
        let mut write = |recording: &Recording| -> Result<(), CosimError> {
            let last = recording.time_s.len() - 1;
            for (value, &slot) in row.iter_mut().zip(&slots) {
                *value = recording.channels[slot].values[last];
            }
            sink.push(recording.time_s[last], &row)
                .map_err(|e| CosimError::Output(e.to_string()))
        };
        let result = step_through(sim, control, progress, &mut write)?;
        sink.finish()
            .map_err(|e| CosimError::Output(e.to_string()))?;
        Ok(SystemRunSummary {
            order: self
                .system
                .gauss_seidel_order()
                .into_iter()
                .map(String::from)
                .collect(),
            columns: self.columns,
            step_s: self.config.step_s,
            stop_s: self.config.stop_time_s,
            result,
        })
    }
}

/// Runs the system of `options.ssp` and streams the recorded rows to `sink`
/// ([`prepare`] and [`PreparedRun::run`]).
pub fn run_system(
    options: &SystemRunOptions,
    control: &CosimControl<'_>,
    sink: &mut dyn ChannelSink,
    progress: &mut dyn FnMut(f64),
) -> Result<SystemRunSummary, CosimError> {
    prepare(options, control)?.run(control, sink, progress)
}
