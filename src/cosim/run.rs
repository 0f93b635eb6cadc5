//! Running the locomotive system of an `.ssp` with locogear's master, and turning the recording
//! into the channels of the standalone solver (same names, same units): a view on the general
//! run of [`super::general`] (the same package loading, stepping loop and cancellation), whose
//! recorded variables are the sources of the channels ([`locomotive_view`]).

use std::path::PathBuf;
use std::time::Instant;

use serde::Serialize;

use super::general::{Column, master_err, open_system};
use super::locomotive_ssp::{LOCOMOTIVE, drive_name};
use crate::InputError;
use crate::drive::simulation::SAME_STEP_REL;
use crate::fmi::model::FmuModel;
use crate::fmus::gear_transmission as gt;
use crate::fmus::locomotive_track as lt;
use crate::master::ssp::SspError;
use crate::master::{
    Algorithm, Channel, InitialInputs, MasterError, Recording, RunConfig, System, Timings,
    UnpackBudget, Value, VarRef,
};
use crate::signal::decimate::Decimator;
use crate::simulate::channels::channel_specs;
use crate::simulate::scenario::decimation_factor;
use crate::simulate::standalone::RunningStats;
use crate::simulate::{
    ChannelSink, ChannelStats, Channels, DiscardChannels, Scenario, run_track_length_m,
};
use crate::track::TrackModelKind;
use crate::vehicle::traction::train_resistance_n;

/// What `locogear cosim` runs.
#[derive(Debug, Clone, PartialEq)]
pub struct CosimOptions {
    /// The system package (SystemStructure.ssd + FMUs).
    pub ssp: PathBuf,
    /// Communication step (s).
    pub step_s: f64,
    /// Exchange order.
    pub algorithm: Algorithm,
    /// Stop time (s).
    pub stop_s: f64,
    /// Crack depth on drive 1 (mm), overriding the package's parameter set when given.
    pub crack_depth_mm: Option<f64>,
    /// The scenario the system stands for: its speed (and the train resistance that follows from
    /// it), irregularity class and seed, and the crack's length and profile on drive 1 are given to
    /// the FMUs; with `[track] model = "full"` also the track length `locogear simulate` builds
    /// for `stop_s` (the default moving window needs none).
    pub scenario: Scenario,
    /// Output sample rate (Hz): the outputs at every communication point are low-pass filtered
    /// and decimated by n = 1 / (rate step) ([`crate::signal::decimate`]), which must be a whole
    /// number (else the run is refused, naming the nearest possible rates).
    pub sample_rate_hz: f64,
    /// What the connected inputs hold at the first step (the master's start convention).
    pub initial_inputs: InitialInputs,
}

/// What bounds a co-simulation from outside: the unpack budget of its archives and a
/// cancellation check.
#[derive(Clone)]
pub struct CosimControl<'a> {
    /// The bytes the package and its FMUs may unpack to, together (clones share the count).
    pub unpack: UnpackBudget,
    /// Checked before every communication step: `true` stops the run with
    /// [`CosimError::Cancelled`] (its FMU instances freed, its folders deleted).
    pub cancelled: &'a (dyn Fn() -> bool + Sync),
}

fn never() -> bool {
    false
}

impl Default for CosimControl<'static> {
    /// A fresh default budget ([`crate::master::UnpackLimits::default`]) and no cancellation.
    fn default() -> Self {
        Self {
            unpack: UnpackBudget::default(),
            cancelled: &never,
        }
    }
}

/// Why a co-simulation failed.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    /// Bad option.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The package could not be read or assembled (the error names the package or component).
    #[error(transparent)]
    Ssp(Box<SspError>),
    /// A component call failed (the error names component, call and status).
    #[error(transparent)]
    Master(Box<MasterError>),
    /// The reference scenario behind the system could not be built.
    #[error("reference scenario: {0}")]
    Scenario(String),
    /// The cancellation check of [`CosimControl`] asked to stop.
    #[error("co-simulation stopped at t = {at_s} s on request")]
    Cancelled {
        /// Communication point reached (s).
        at_s: f64,
    },
    /// A channel of the standalone solver is an output of no component.
    #[error("channel {0} is not an output of LocomotiveTrack nor of a drive's GearTransmission")]
    MissingChannel(String),
    /// The recorded rows could not be written.
    #[error("cannot write the recorded rows: {0}")]
    Output(String),
}

/// Channels, timings and figures of one co-simulation.
#[derive(Debug, Clone)]
pub struct CosimResult {
    /// The channels of [`channel_specs`], recorded at the output rate.
    pub channels: Channels,
    /// Master and per-component wall times.
    pub timings: Timings,
    /// Figures for `summary.json`.
    pub summary: CosimSummary,
    /// The scenario the run stands for, as `locogear simulate` would write it in its
    /// `summary.json`: [`CosimOptions::scenario`] with the stop time as duration, the output
    /// rate, and drive 1's crack depth as the FMU ran it (the package's parameter set, or
    /// [`CosimOptions::crack_depth_mm`]).
    pub scenario: Scenario,
}

/// Figures of a co-simulation run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CosimSummary {
    /// Simulated time (s).
    pub simulated_s: f64,
    /// Wall time of the whole run including instantiation and initialisation (s).
    pub wall_s: f64,
    /// Simulated seconds per wall second.
    pub real_time_factor: f64,
    /// Communication step (s).
    pub communication_step_s: f64,
    /// `jacobi` or `gauss-seidel`.
    pub algorithm: String,
    /// Wall time in each component's fmi2DoStep (s), by instance name.
    pub component_do_step_s: Vec<(String, f64)>,
    /// The master's own share of the stepping time (exchange bookkeeping, recording), 0..1.
    pub master_share: f64,
    /// Statistics of the main channels.
    pub channels: Vec<ChannelStats>,
}

fn boxed(e: MasterError) -> CosimError {
    master_err(e)
}

/// Where channel `name` of the standalone solver comes from: LocomotiveTrack's output of the same
/// name, or for `drive[k].x` the output `x` of GearTransmission instance `drive{k}`.
fn channel_source(system: &System, name: &str) -> Result<VarRef, CosimError> {
    let direct = VarRef::new(LOCOMOTIVE, name);
    if system.start_type(&direct).is_some() {
        return Ok(direct);
    }
    let drive_var = name
        .strip_prefix("drive[")
        .and_then(|rest| rest.split_once("]."))
        .and_then(|(k, var)| {
            k.parse::<usize>()
                .ok()
                .map(|k| VarRef::new(drive_name(k), var))
        });
    match drive_var {
        Some(var) if system.start_type(&var).is_some() => Ok(var),
        _ => Err(CosimError::MissingChannel(name.to_string())),
    }
}

/// The locomotive view of `system`: the columns of the standalone solver's channels
/// ([`channel_specs`], same names and units), each the output of LocomotiveTrack of the same name
/// or, for `drive[k].x`, the output `x` of the component `drive{k}`; `None` when the system has
/// no component `LocomotiveTrack` or a channel has no source (then the general columns apply).
pub fn locomotive_view(system: &System) -> Option<Vec<Column>> {
    if !system.component_names().contains(&LOCOMOTIVE) {
        return None;
    }
    channel_specs()
        .into_iter()
        .map(|(name, unit)| {
            channel_source(system, &name).ok().map(|var| Column {
                name,
                var,
                unit: unit.to_string(),
            })
        })
        .collect()
}

/// Start values that make the FMUs run `options.scenario`: its speed, train, irregularity and
/// drive 1's crack (the defaults for the reference scenario), and for a full-track scenario the
/// track length `locogear simulate --duration stop` builds.
fn scenario_start_values(options: &CosimOptions) -> Result<Vec<(VarRef, Value)>, CosimError> {
    let s = Scenario {
        duration_s: options.stop_s,
        ..options.scenario.clone()
    };
    let speed = s.speed_m_s();
    let loco = |name: &str, v: Value| (VarRef::new(LOCOMOTIVE, name), v);
    let drive1 = |name: &str, v: Value| (VarRef::new(drive_name(1), name), v);
    let drive1_real = |vr: u32, library_value: f64| {
        drive1(
            gt::parameter_name(vr),
            Value::Real(gt::to_fmu(vr, library_value)),
        )
    };
    let seed = i32::try_from(s.irregularity.seed).map_err(|_| {
        InputError::new(
            "irregularity.seed",
            s.irregularity.seed,
            "must fit the FMU's Integer (at most 2147483647) for the co-simulation",
        )
    })?;
    let mut values = vec![
        loco("speed", Value::Real(speed)),
        loco("traction.target_speed", Value::Real(speed)),
        loco(
            "traction.train_resistance",
            Value::Real(train_resistance_n(&s.traction, speed)),
        ),
        loco(
            "irregularity.class",
            Value::Integer(i32::from(s.irregularity.class)),
        ),
        loco("irregularity.seed", Value::Integer(seed)),
        drive1_real(gt::VR_CRACK_LENGTH, s.crack.length_pct),
        drive1_real(gt::VR_CRACK_ANGLE, s.crack.angle_deg),
        drive1(
            gt::parameter_name(gt::VR_CRACK_PROFILE),
            Value::Integer(gt::crack_profile_code(s.crack.profile)),
        ),
    ];
    // The default moving track window needs no length (the packaged .ssp is self-contained); a
    // full-track scenario gets the length `locogear simulate` builds for the same duration.
    if s.track.model == TrackModelKind::Full {
        let track_length =
            run_track_length_m(&s).map_err(|e| CosimError::Scenario(e.to_string()))?;
        values.push(loco("track.length", Value::Real(track_length)));
    }
    Ok(values)
}

fn run_config(o: &CosimOptions) -> Result<RunConfig, InputError> {
    InputError::check_positive("cosim.step_s", o.step_s)?;
    InputError::check_positive("cosim.stop_s", o.stop_s)?;
    InputError::check_positive("cosim.sample_rate_hz", o.sample_rate_hz)?;
    if o.sample_rate_hz * o.step_s > 1.0 + 1e-9 {
        return Err(InputError::new(
            "cosim.sample_rate_hz",
            o.sample_rate_hz,
            format!("must be at most 1 / step = {} Hz", 1.0 / o.step_s),
        ));
    }
    // The output is decimated from the communication points: 1 / (rate step) must be whole,
    // else the rate written would not be the rate asked for (8e-5 s at 5 kHz would sample every
    // 2.4e-4 s). The same rule and message as `simulate` ([`decimation_factor`]).
    decimation_factor("cosim.sample_rate_hz", o.sample_rate_hz, o.step_s)?;
    // Every communication point is recorded and streamed through the decimator.
    let mut config = RunConfig::new(o.stop_s, o.step_s, o.algorithm);
    config.record_every = 1;
    config.initial_inputs = o.initial_inputs;
    Ok(config)
}

/// One component's exchanged values at every communication point t_0..t_N, for replaying the
/// component alone (e.g. under fmpy's `simulate_fmu`).
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentIo {
    /// Instance name.
    pub name: String,
    /// Start values and parameters the master set on this instance (package bindings and the
    /// overrides of [`CosimOptions`]).
    pub start_values: Vec<(String, Value)>,
    /// Communication points (s).
    pub time_s: Vec<f64>,
    /// Connected inputs by variable name: entry n is the value set before the step that starts at
    /// t_n (the last entry, after the final step, is the value the next step would get).
    pub inputs: Vec<(String, Vec<f64>)>,
    /// Connected and measured outputs by variable name: entry n is the value at t_n.
    pub outputs: Vec<(String, Vec<f64>)>,
}

/// Runs the system of `options.ssp` and returns the standalone solver's channels (default
/// [`CosimControl`]).
pub fn run_cosim(
    options: &CosimOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<CosimResult, CosimError> {
    run_cosim_with(options, &CosimControl::default(), progress)
}

/// As [`run_cosim`], within `control`'s unpack budget and stopping when it says so.
pub fn run_cosim_with(
    options: &CosimOptions,
    control: &CosimControl<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<CosimResult, CosimError> {
    run(options, control, false, progress).map(|(result, _)| result)
}

/// As [`run_cosim_with`], and also every component's connected inputs and its outputs at every
/// communication point (needs `sample_rate_hz` = 1 / `step_s`).
pub fn run_cosim_recording_io(
    options: &CosimOptions,
    control: &CosimControl<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<(CosimResult, Vec<ComponentIo>), CosimError> {
    if options.algorithm == Algorithm::Interpolated {
        return Err(InputError::new(
            "cosim.algorithm",
            options.algorithm,
            "must be jacobi or gauss-seidel to record the FMU inputs and outputs (the \
             interpolated algorithm's inputs are polynomials, not the recorded outputs)",
        )
        .into());
    }
    if (options.sample_rate_hz * options.step_s - 1.0).abs() > 1e-9 {
        return Err(InputError::new(
            "cosim.sample_rate_hz",
            options.sample_rate_hz,
            format!(
                "must equal 1 / step = {} Hz to record the FMU inputs and outputs",
                1.0 / options.step_s
            ),
        )
        .into());
    }
    run(options, control, true, progress)
}

/// The variables a component exposes to the replay: outputs feeding a connection or a channel.
fn component_outputs(system: &System, sources: &[VarRef], name: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let connected = system.connections().iter().map(|c| &c.from);
    for var in connected.chain(sources) {
        if var.component == name && !out.contains(&var.variable) {
            out.push(var.variable.clone());
        }
    }
    out
}

fn series(recording: &Recording, var: &VarRef) -> Result<Vec<f64>, CosimError> {
    recording
        .get(&var.component, &var.variable)
        .map(<[f64]>::to_vec)
        .ok_or_else(|| CosimError::MissingChannel(format!("{}.{}", var.component, var.variable)))
}

/// Per-component inputs and outputs from a recording of every communication point. Jacobi sets
/// each input from its source's output at t_n; Gauss–Seidel from the output at t_{n+1} when the
/// source is stepped earlier in the order ([`System::gauss_seidel_order`]).
fn component_io(
    system: &System,
    sources: &[VarRef],
    recording: &Recording,
    algorithm: Algorithm,
    initial_inputs: InitialInputs,
) -> Result<Vec<ComponentIo>, CosimError> {
    let order = system.component_names();
    let stepped = system.gauss_seidel_order();
    let position = |name: &str| stepped.iter().position(|n| *n == name);
    let mut all = Vec::with_capacity(order.len());
    for name in &order {
        let mut inputs = Vec::new();
        for c in system
            .connections()
            .iter()
            .filter(|c| c.to.component == *name)
        {
            let mut values = series(recording, &c.from)?;
            let ahead =
                algorithm == Algorithm::GaussSeidel && position(&c.from.component) < position(name);
            if ahead && !values.is_empty() {
                values.remove(0);
                let last = values[values.len() - 1];
                values.push(last);
            }
            if initial_inputs == InitialInputs::Zero
                && let Some(first) = values.first_mut()
            {
                *first = 0.0;
            }
            inputs.push((c.to.variable.clone(), values));
        }
        let outputs = component_outputs(system, sources, name)
            .into_iter()
            .map(|v| {
                let values = series(recording, &VarRef::new(*name, v.as_str()))?;
                Ok((v, values))
            })
            .collect::<Result<Vec<_>, CosimError>>()?;
        let start_values = system
            .start_values()
            .iter()
            .filter(|(var, _)| var.component == *name)
            .map(|(var, value)| (var.variable.clone(), value.clone()))
            .collect();
        all.push(ComponentIo {
            name: name.to_string(),
            start_values,
            time_s: recording.time_s.clone(),
            inputs,
            outputs,
        });
    }
    Ok(all)
}

/// Timings and figures of a co-simulation whose rows went to a [`ChannelSink`]
/// ([`run_cosim_into`]).
#[derive(Debug, Clone)]
pub struct CosimRun {
    /// Master and per-component wall times.
    pub timings: Timings,
    /// Figures for `summary.json` (the channel statistics computed on the way).
    pub summary: CosimSummary,
    /// The scenario the run stands for (as [`CosimResult::scenario`]).
    pub scenario: Scenario,
}

/// As [`run_cosim_with`], handing every output row (the channels of [`channel_specs`], decimated
/// to `options.sample_rate_hz`) to `sink` as the run produces it, e.g. a
/// [`crate::simulate::CsvChannelWriter`]: the master's recording is drained after every
/// communication step ([`crate::master::Simulation::drain_recording`]) and the communication
/// points are not stored, so the memory does not grow with the duration.
pub fn run_cosim_into(
    options: &CosimOptions,
    control: &CosimControl<'_>,
    progress: &mut dyn FnMut(f64),
    sink: &mut dyn ChannelSink,
) -> Result<CosimRun, CosimError> {
    run_into(
        options,
        control,
        false,
        progress,
        sink,
        &mut DiscardChannels,
    )
    .map(|(run, _)| run)
}

/// As [`run_cosim_into`], and also every communication point's row, undecimated (the
/// instantaneous values at t_0..t_N), to `points`: what a point-by-point comparison with the
/// standalone solver feeds through one common output filter ([`super::compare::SameOutput`]).
pub fn run_cosim_into_with_points(
    options: &CosimOptions,
    control: &CosimControl<'_>,
    progress: &mut dyn FnMut(f64),
    sink: &mut dyn ChannelSink,
    points: &mut dyn ChannelSink,
) -> Result<CosimRun, CosimError> {
    run_into(options, control, false, progress, sink, points).map(|(run, _)| run)
}

/// The highest degree of the output polynomials of `system`'s leaders over a communication step
/// `step_s`, when every component that reports output derivatives is a GearTransmission (or the
/// LocomotiveTrack, a follower whose derivatives the limit leaves alone): a
/// drive's outputs follow the polynomial through its sub-step values (degree = sub-steps per
/// step, `ceil(step / internal_step)`, as the drive sub-steps; docs/cosimulation.md), so its
/// derivatives above that order are zero and the interpolated algorithm need not ask them. Each
/// drive's `internal_step` is the one the run sets (the last start value given for it, else its
/// modelDescription start). None (no limit) when a component is of another kind or a step
/// cannot be read.
pub fn output_polynomial_degree(system: &System, step_s: f64) -> Option<usize> {
    let internal_step = gt::parameter_name(gt::VR_INTERNAL_STEP);
    let mut degree = 1;
    for name in system.component_names() {
        let md = system.fmu(name)?.model_description();
        let cs = md.co_simulation.as_ref()?;
        if cs.max_output_derivative_order == 0 {
            continue;
        }
        if cs.model_identifier == <lt::Model as FmuModel>::MODEL_IDENTIFIER {
            // A follower: its derivatives (true rates of its states) are not limited.
            continue;
        }
        if cs.model_identifier != <gt::Model as FmuModel>::MODEL_IDENTIFIER {
            return None;
        }
        let var = VarRef::new(name, internal_step);
        let given = system
            .start_values()
            .iter()
            .rev()
            .find(|(v, _)| *v == var)
            .map(|(_, value)| value.clone());
        let start = given.or_else(|| {
            md.variables
                .iter()
                .find(|v| v.name == internal_step)
                .and_then(|v| v.start.clone())
        });
        let Some(Value::Real(h)) = start else {
            return None;
        };
        if !(h > 0.0 && h.is_finite()) {
            return None;
        }
        // As the drive counts its sub-steps (a step longer by rounding only takes no extra one).
        let substeps = (step_s / h * (1.0 - SAME_STEP_REL)).ceil().max(1.0) as usize;
        degree = degree.max(substeps);
    }
    Some(degree)
}

fn sink_error(e: std::io::Error) -> CosimError {
    CosimError::Output(e.to_string())
}

fn run(
    options: &CosimOptions,
    control: &CosimControl<'_>,
    record_io: bool,
    progress: &mut dyn FnMut(f64),
) -> Result<(CosimResult, Vec<ComponentIo>), CosimError> {
    let mut channels = Channels::with_capacity(0);
    let (run, io) = run_into(
        options,
        control,
        record_io,
        progress,
        &mut channels,
        &mut DiscardChannels,
    )?;
    let result = CosimResult {
        channels,
        timings: run.timings,
        summary: run.summary,
        scenario: run.scenario,
    };
    Ok((result, io))
}

fn run_into(
    options: &CosimOptions,
    control: &CosimControl<'_>,
    record_io: bool,
    progress: &mut dyn FnMut(f64),
    sink: &mut dyn ChannelSink,
    points: &mut dyn ChannelSink,
) -> Result<(CosimRun, Vec<ComponentIo>), CosimError> {
    let mut config = run_config(options)?;
    if let Some(mm) = options.crack_depth_mm {
        InputError::check_non_negative("cosim.crack_depth_mm", mm)?;
    }
    let started = Instant::now();
    let (_package, mut system) = open_system(&options.ssp, &control.unpack)?;
    for (var, value) in scenario_start_values(options)? {
        system.set_start(var, value).map_err(boxed)?;
    }
    if let Some(mm) = options.crack_depth_mm {
        system
            .set_start(
                VarRef::new(drive_name(1), gt::parameter_name(gt::VR_CRACK_DEPTH)),
                Value::Real(gt::to_fmu(gt::VR_CRACK_DEPTH, mm)),
            )
            .map_err(boxed)?;
    }
    let specs = channel_specs();
    let sources = specs
        .iter()
        .map(|(name, _)| channel_source(&system, name))
        .collect::<Result<Vec<_>, _>>()?;
    for var in &sources {
        system.record(var.clone()).map_err(boxed)?;
    }
    if record_io {
        let connected: Vec<VarRef> = system
            .connections()
            .iter()
            .map(|c| c.from.clone())
            .collect();
        for var in connected {
            system.record(var).map_err(boxed)?;
        }
    }
    let factor = decimation_factor(
        "cosim.sample_rate_hz",
        options.sample_rate_hz,
        options.step_s,
    )?;
    let mut decimator = Decimator::new(factor, sources.len())?;
    config.derivative_order_limit = output_polynomial_degree(&system, options.step_s);
    let mut sim = system.start(&config).map_err(boxed)?;
    // Where each channel is in the recorded row.
    let columns = sources
        .iter()
        .map(|var| {
            sim.recording()
                .channels
                .iter()
                .position(|c| c.var == *var)
                .ok_or_else(|| {
                    CosimError::MissingChannel(format!("{}.{}", var.component, var.variable))
                })
        })
        .collect::<Result<Vec<_>, _>>()?;
    // The FMU input/output replay needs every point of every exchanged variable (short runs at
    // 1 / step); otherwise nothing of the run is kept.
    let mut full = record_io.then(|| Recording {
        time_s: Vec::new(),
        channels: sim
            .recording()
            .channels
            .iter()
            .map(|c| Channel {
                values: Vec::new(),
                ..c.clone()
            })
            .collect(),
    });
    let mut stats = RunningStats::new();
    let mut row = vec![0.0; sources.len()];
    // One recorded point: to the replay's recording, to `points` as it is, and through the
    // decimator to the statistics and `sink`.
    let mut stream = |t: f64, values: &[f64]| -> std::io::Result<()> {
        if let Some(full) = &mut full {
            full.time_s.push(t);
            for (c, &x) in full.channels.iter_mut().zip(values) {
                c.values.push(x);
            }
        }
        for (x, &c) in row.iter_mut().zip(&columns) {
            *x = values[c];
        }
        points.push(t, &row)?;
        decimator.push(t, &row, &mut |t, y| {
            stats.add(y);
            sink.push(t, y)
        })
    };
    let steps = sim.step_count().max(1) as f64;
    let mut done = 0.0;
    let mut drained = Vec::with_capacity(columns.len());
    loop {
        // The point just recorded leaves the master at once: its recording holds one point.
        sim.drain_recording(&mut drained, &mut stream)
            .map_err(sink_error)?;
        if (control.cancelled)() {
            return Err(CosimError::Cancelled {
                at_s: done * options.step_s,
            });
        }
        if !sim.step().map_err(boxed)? {
            break;
        }
        done += 1.0;
        progress(done / steps);
    }
    sim.drain_recording(&mut drained, &mut stream)
        .map_err(sink_error)?;
    let result = sim.finish().map_err(boxed)?;
    decimator
        .finish(&mut |t, y| {
            stats.add(y);
            sink.push(t, y)
        })
        .map_err(sink_error)?;
    sink.finish().map_err(sink_error)?;
    points.finish().map_err(sink_error)?;
    let wall_s = started.elapsed().as_secs_f64();
    let io = match &full {
        Some(recording) => component_io(
            &system,
            &sources,
            recording,
            options.algorithm,
            options.initial_inputs,
        )?,
        None => Vec::new(),
    };
    let summary = CosimSummary {
        simulated_s: options.stop_s,
        wall_s,
        real_time_factor: options.stop_s / wall_s.max(1e-12),
        communication_step_s: options.step_s,
        algorithm: options.algorithm.to_string(),
        component_do_step_s: result
            .timings
            .components
            .iter()
            .map(|c| (c.name.clone(), c.do_step_s))
            .collect(),
        master_share: result.timings.master_share(),
        channels: stats.stats(),
    };
    let depth_var = VarRef::new(drive_name(1), gt::parameter_name(gt::VR_CRACK_DEPTH));
    let crack_depth_m = system
        .start_values()
        .iter()
        .rev()
        .find(|(var, _)| *var == depth_var)
        .map_or(0.0, |(_, value)| match value {
            Value::Real(x) => *x,
            _ => 0.0,
        });
    let mut scenario = Scenario {
        duration_s: options.stop_s,
        sample_rate_hz: options.sample_rate_hz,
        ..options.scenario.clone()
    };
    // The FMU's crack depth is in m (`crack.depth`), the scenario's in mm.
    scenario.crack.depth_mm = crack_depth_m / gt::to_fmu(gt::VR_CRACK_DEPTH, 1.0);
    let run = CosimRun {
        timings: result.timings,
        summary,
        scenario,
    };
    Ok((run, io))
}
