//! `locogear cosim`: an `.ssp` system run by locogear's co-simulation master. A system with the
//! locomotive (components `LocomotiveTrack` and `drive1`..`drive4`) writes the standalone solver's
//! channels (the locomotive view); any other system, or any run with `--record` or `--set`, writes
//! the chosen `component.variable` columns (default: every output) as the run produces them.

use std::io::{BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};

use crate::cli::BadInput;
use crate::cli::interrupt::Interrupt;
use crate::cli::limits::UnpackArgs;
use crate::cli::simulate::LazyCsv;
use locogear::cosim::locomotive_ssp::{GEAR_FMU, LOCOMOTIVE_FMU};
use locogear::cosim::{
    COMPARED_CHANNELS, ComponentIo, CosimControl, CosimError, CosimOptions, CosimRun, SameOutput,
    SystemRunOptions, run_cosim_into_with_points, run_cosim_recording_io,
};
use locogear::master::{Algorithm, InitialInputs, Value};
use locogear::simulate::channels::push_number;
use locogear::simulate::{ChannelSink, Channels, DiscardChannels};

/// The system package in the repository, written by tools/build-fmus.
const SYSTEM_SSP: &str = "systems/locomotive.ssp";
/// The environment variable naming a folder with the installed FMUs (and maybe the system).
const FMU_DIR_VAR: &str = "LOCOGEAR_FMU_DIR";
/// The FMU files the system is built from (tools/build-fmus writes them to target/fmu).
const LOCOMOTIVE_FILE: &str = "LocomotiveTrack.fmu";
/// See [`LOCOMOTIVE_FILE`].
const GEAR_FILE: &str = "GearTransmission.fmu";
/// Default communication step of a system with the locomotive (s): its internal step.
const LOCOMOTIVE_STEP_S: f64 = 2e-5;

/// Arguments of `locogear cosim`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The system package. Without it: ./systems/locomotive.ssp, else $LOCOGEAR_FMU_DIR/locomotive.ssp,
    /// else one built on the fly from $LOCOGEAR_FMU_DIR/{LocomotiveTrack,GearTransmission}.fmu,
    /// else systems/locomotive.ssp (or target/fmu/*.fmu) next to the executable or in the
    /// folders above it.
    #[arg(long, value_name = "FILE")]
    ssp: Option<PathBuf>,
    /// Communication step (s); the FMUs sub-step internally at the scenario step. Default: 2e-5 s
    /// for the locomotive, else the smallest DefaultExperiment stepSize of the system's FMUs.
    #[arg(long)]
    step: Option<f64>,
    /// Algorithm: interpolated (the drives step first, LocomotiveTrack follows their mesh forces
    /// sub-step by sub-step through their output derivatives: the accurate one, see
    /// docs/cosimulation.md), jacobi or gauss-seidel (zero-order hold; LocomotiveTrack first,
    /// then drive1..drive4).
    #[arg(long, default_value = "interpolated")]
    algorithm: String,
    /// Start convention: exchanged (the connected inputs are exchanged in Initialization Mode in
    /// dependency order and the first step gets them from the outputs after initialisation) or
    /// zero (fmpy's simulate_ssp: no exchange in Initialization Mode, every connected input 0 for
    /// the first step; jacobi and gauss-seidel only). See docs/cosimulation.md.
    #[arg(long, default_value = "exchanged", value_name = "exchanged|zero")]
    initial_inputs: String,
    /// Stop time (s). Default: the SSD's DefaultExperiment stopTime, else 1 s.
    #[arg(long)]
    stop: Option<f64>,
    /// Crack depth on drive 1's pinion (mm), overriding the package's parameter set.
    #[arg(long, allow_hyphen_values = true)]
    crack_depth: Option<f64>,
    /// Output sample rate (Hz) of responses.csv. For the locomotive system the outputs at every
    /// communication point are low-pass filtered (FIR, >= 60 dB above rate / 2, flat to 0.4 x
    /// rate) and decimated; 1 / (rate x step) must be a whole number (else refused, naming the
    /// nearest rates). Default for the locomotive: 10 kHz, which keeps the mesh and its harmonics
    /// up to the fourth at 100 km/h (a warning says when a rate cannot keep the third with its
    /// sidebands); for another system: every communication point.
    #[arg(long)]
    sample_rate: Option<f64>,
    /// Channels written to responses.csv for the locomotive system, comma separated: names,
    /// aliases or globs, as for `locogear simulate --channels`. Default: every channel.
    #[arg(long, value_name = "NAMES", value_delimiter = ',')]
    channels: Vec<String>,
    /// Record these variables (`component.variable`, e.g. `drive1.mesh_force`) as the columns of
    /// responses.csv instead of the default (the locomotive's channels, else every output).
    #[arg(long, num_args = 1.., value_name = "COMPONENT.VARIABLE")]
    record: Vec<String>,
    /// Set a start value or parameter before initialisation, overriding the package's bindings
    /// (`component.variable=value`: a finite number, true/false, or text). Repeatable.
    #[arg(long, value_name = "COMPONENT.VARIABLE=VALUE")]
    set: Vec<String>,
    /// Output folder for responses.csv and summary.json (every command's default is `<command>-out`).
    #[arg(long, value_name = "DIR", default_value = "cosim-out")]
    out: PathBuf,
    /// Also write, per component, `<name>.inputs.csv` (connected inputs as set before the step
    /// starting at each communication point), `<name>.outputs.csv` (outputs at each point) and
    /// `<name>.start.json` (start values set by the master) into this folder, for replaying a
    /// component alone. Needs --sample-rate = 1 / --step.
    #[arg(long, value_name = "DIR")]
    record_fmu_io: Option<PathBuf>,
    #[command(flatten)]
    unpack: UnpackArgs,
    /// Also run the standalone solver on the same scenario and write, into summary.json
    /// (`comparison`) and on stdout, e = rms(co - standalone) / rms(standalone) beside the RMS
    /// difference over the second half of the run, for motor[1].acc_z, wheelset[1].acc_z and
    /// drive[1].mesh_force.
    #[arg(long)]
    compare: bool,
}

/// The system to run: a package found on disk, or one written into a private temporary folder
/// (deleted with it) from the FMUs found.
pub(crate) struct SystemPackage {
    /// The package to run.
    pub(crate) path: PathBuf,
    _built_in: Option<tempfile::TempDir>,
}

/// The folders above the executable (its own first, at most three up), where a build tree or an
/// installation keeps `systems/` and `target/fmu/`.
fn executable_folders() -> Vec<PathBuf> {
    let Ok(exe) = std::env::current_exe().and_then(std::fs::canonicalize) else {
        return Vec::new();
    };
    exe.ancestors()
        .skip(1)
        .take(4)
        .map(Path::to_path_buf)
        .collect()
}

/// Writes the locomotive system of the two FMUs in `fmu_dir` into a new temporary folder.
fn build_system(fmu_dir: &Path) -> anyhow::Result<SystemPackage> {
    let loco = fmu_dir.join(LOCOMOTIVE_FILE);
    let gear = fmu_dir.join(GEAR_FILE);
    let dir = tempfile::Builder::new()
        .prefix("locogear-system-")
        .tempdir()
        .context("creating a temporary folder for the system package")?;
    let path = dir.path().join("locomotive.ssp");
    let ssd = locogear::cosim::locomotive_system(
        &locogear::simulate::Scenario::default(),
        locogear::fmus::gear_transmission::to_fmu(
            locogear::fmus::gear_transmission::VR_CRACK_DEPTH,
            super::fmu_files::DEFAULT_SYSTEM_CRACK_MM,
        ),
    );
    locogear::master::ssp::write_ssp(&path, &ssd, &[(LOCOMOTIVE_FMU, &loco), (GEAR_FMU, &gear)])?;
    eprintln!(
        "note: running the locomotive system built from {} and {}",
        loco.display(),
        gear.display()
    );
    Ok(SystemPackage {
        path,
        _built_in: Some(dir),
    })
}

fn has_fmus(dir: &Path) -> bool {
    dir.join(LOCOMOTIVE_FILE).is_file() && dir.join(GEAR_FILE).is_file()
}

/// The package of `--ssp`, or the one the search of [`Args::ssp`] finds.
pub(crate) fn system_package(ssp: Option<&Path>) -> anyhow::Result<SystemPackage> {
    let found = |path: PathBuf| SystemPackage {
        path,
        _built_in: None,
    };
    if let Some(path) = ssp {
        if path.is_dir() {
            return Err(BadInput(format!(
                "--ssp {}: is a directory, not an .ssp file",
                path.display()
            ))
            .into());
        }
        if !path.is_file() {
            return Err(BadInput(format!(
                "--ssp {}: no such file (tools/build-fmus writes {SYSTEM_SSP})",
                path.display()
            ))
            .into());
        }
        return Ok(found(path.to_path_buf()));
    }
    let mut looked = vec![format!("./{SYSTEM_SSP}")];
    if Path::new(SYSTEM_SSP).is_file() {
        return Ok(found(PathBuf::from(SYSTEM_SSP)));
    }
    match std::env::var_os(FMU_DIR_VAR) {
        Some(dir) => {
            let dir = PathBuf::from(dir);
            let ssp = dir.join("locomotive.ssp");
            if ssp.is_file() {
                return Ok(found(ssp));
            }
            if has_fmus(&dir) {
                return build_system(&dir);
            }
            looked.push(format!(
                "${FMU_DIR_VAR}={}: neither locomotive.ssp nor {LOCOMOTIVE_FILE} and {GEAR_FILE}",
                dir.display()
            ));
        }
        None => looked.push(format!("${FMU_DIR_VAR} (not set)")),
    }
    for dir in executable_folders() {
        let ssp = dir.join(SYSTEM_SSP);
        if ssp.is_file() {
            return Ok(found(ssp));
        }
        let fmus = dir.join("target/fmu");
        if has_fmus(&fmus) {
            return build_system(&fmus);
        }
        looked.push(format!("{} and {}", ssp.display(), fmus.display()));
    }
    Err(BadInput(format!(
        "no locomotive system found (looked for {}). Pass --ssp FILE, or set {FMU_DIR_VAR} to the \
         folder holding {LOCOMOTIVE_FILE} and {GEAR_FILE} (the system is then built from them), or \
         run tools/build-fmus in the repository, which writes {SYSTEM_SSP}",
        looked.join("; ")
    ))
    .into())
}

fn write_series_csv(
    path: &Path,
    time_s: &[f64],
    columns: &[(String, Vec<f64>)],
) -> anyhow::Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut w = BufWriter::new(file);
    write!(w, "time")?;
    for (name, _) in columns {
        write!(w, ",{name}")?;
    }
    writeln!(w)?;
    let mut line = String::new();
    for (i, &t) in time_s.iter().enumerate() {
        // Shortest round-trip numbers, as responses.csv (the fmpy replay compares them exactly).
        line.clear();
        push_number(&mut line, t);
        for (_, values) in columns {
            line.push(',');
            push_number(&mut line, values[i]);
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    w.flush()?;
    Ok(())
}

fn json_value(value: &Value) -> serde_json::Value {
    match value {
        Value::Real(x) => serde_json::json!(x),
        Value::Integer(i) => serde_json::json!(i),
        Value::Boolean(b) => serde_json::json!(b),
        Value::String(s) => serde_json::json!(s),
    }
}

fn write_component_io(dir: &Path, all: &[ComponentIo]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    for c in all {
        write_series_csv(
            &dir.join(format!("{}.inputs.csv", c.name)),
            &c.time_s,
            &c.inputs,
        )?;
        write_series_csv(
            &dir.join(format!("{}.outputs.csv", c.name)),
            &c.time_s,
            &c.outputs,
        )?;
        let start: serde_json::Map<String, serde_json::Value> = c
            .start_values
            .iter()
            .map(|(name, value)| (name.clone(), json_value(value)))
            .collect();
        std::fs::write(
            dir.join(format!("{}.start.json", c.name)),
            serde_json::to_string_pretty(&start)?,
        )?;
    }
    Ok(())
}

/// Every row of `c` (all the channels, in memory anyway: a replay run) into `sink`, then
/// finishes it.
fn push_channels(c: &Channels, sink: &mut dyn ChannelSink) -> Result<(), CosimError> {
    let failed = |e: std::io::Error| CosimError::Output(e.to_string());
    let mut row = Vec::with_capacity(c.data.len());
    for (i, &t) in c.time_s.iter().enumerate() {
        row.clear();
        row.extend(c.data.iter().map(|column| column[i]));
        sink.push(t, &row).map_err(failed)?;
    }
    sink.finish().map_err(failed)
}

/// Unwraps the errors the CLI classifies (bad input, refused packages, a signal) so that they
/// head the chain.
fn cosim_error(e: CosimError, interrupt: &Interrupt) -> anyhow::Error {
    match e {
        CosimError::Input(input) => anyhow::Error::new(input),
        CosimError::Ssp(ssp) => anyhow::Error::new(*ssp),
        CosimError::Cancelled { .. } => match interrupt.check() {
            Err(stopped) => anyhow::Error::new(stopped),
            Ok(()) => anyhow::Error::new(e),
        },
        other => anyhow::Error::new(other),
    }
}

/// Whether the package's SystemStructure.ssd has the locomotive's components (LocomotiveTrack and
/// drive1..drive4); reads the SSD only, unpacking nothing else. A package it cannot read counts
/// as no locomotive: the importer then opens it under its unpack budget and says why it is
/// refused, in one place and in its own words.
fn has_locomotive(path: &Path) -> bool {
    use std::io::Read;
    let Ok(file) = std::fs::File::open(path) else {
        return false;
    };
    let Ok(mut zip) = zip::ZipArchive::new(std::io::BufReader::new(file)) else {
        return false;
    };
    let Ok(mut entry) = zip.by_name("SystemStructure.ssd") else {
        return false;
    };
    let mut xml = String::new();
    // The SSD is text of a few hundred kB at most; the unpack budget bounds the real read.
    if (&mut entry)
        .take(64 << 20)
        .read_to_string(&mut xml)
        .is_err()
    {
        return false;
    }
    let Ok(ssd) = locogear::master::ssp::read_ssd(&xml) else {
        return false;
    };
    let names: Vec<&str> = ssd
        .system
        .components
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    names.contains(&locogear::cosim::locomotive_ssp::LOCOMOTIVE)
        && (1..=locogear::cosim::locomotive_ssp::DRIVES)
            .all(|k| names.contains(&locogear::cosim::locomotive_ssp::drive_name(k).as_str()))
}

/// `component.variable=value`: true/false as Boolean, a whole number as Integer (set as a Real
/// on a Real variable), another number as Real, anything else as String. NaN and the
/// infinities (`nan`, `inf`, ...) are refused: no FMU parameter takes them, and as text they
/// would only meet the Real variable with a type error.
fn parse_set(text: &str) -> anyhow::Result<(String, Value)> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| BadInput(format!("--set {text:?}: must be component.variable=value")))?;
    let value = value.trim();
    let parsed = match value {
        "true" => Value::Boolean(true),
        "false" => Value::Boolean(false),
        _ => match (value.parse::<i32>(), value.parse::<f64>()) {
            (Ok(i), _) => Value::Integer(i),
            (_, Ok(x)) if x.is_finite() => Value::Real(x),
            (_, Ok(x)) => {
                return Err(BadInput(format!(
                    "--set {}={value}: {x} is not a finite number (NaN and infinities are refused)",
                    name.trim()
                ))
                .into());
            }
            _ => Value::String(value.to_string()),
        },
    };
    Ok((name.trim().to_string(), parsed))
}

/// The general run: the chosen columns (default every output) streamed to responses.csv.
fn run_general(
    args: &Args,
    algorithm: Algorithm,
    initial_inputs: InitialInputs,
    ssp: &Path,
    with_locomotive: bool,
    interrupt: &Interrupt,
) -> anyhow::Result<()> {
    for (given, flag) in [
        (args.crack_depth.is_some(), "--crack-depth"),
        (args.compare, "--compare"),
        (args.record_fmu_io.is_some(), "--record-fmu-io"),
    ] {
        if given {
            return Err(BadInput(format!(
                "{flag} needs the locomotive system (components LocomotiveTrack and \
                 drive1..drive4) and the locomotive's channels (no --record or --set); {} is \
                 run as a general system",
                ssp.display()
            ))
            .into());
        }
    }
    let options = SystemRunOptions {
        ssp: ssp.to_path_buf(),
        // A system with the locomotive steps at the locomotive's default step either way.
        step_s: args.step.or(with_locomotive.then_some(LOCOMOTIVE_STEP_S)),
        stop_s: args.stop,
        algorithm,
        sample_rate_hz: args.sample_rate,
        record: args.record.clone(),
        initial_inputs,
        start_values: args
            .set
            .iter()
            .map(|s| parse_set(s))
            .collect::<anyhow::Result<_>>()?,
    };
    let cancelled = || interrupt.is_set();
    let control = CosimControl {
        unpack: args.unpack.budget(),
        cancelled: &cancelled,
    };
    // The package is opened (and refused, if it must be) before anything is written to --out.
    let prepared = locogear::cosim::general::prepare(&options, &control)
        .map_err(|e| cosim_error(e, interrupt))?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let path = args.out.join("responses.csv");
    let file =
        std::fs::File::create(&path).with_context(|| format!("cannot write {}", path.display()))?;
    let names: Vec<String> = prepared.columns.iter().map(|c| c.name.clone()).collect();
    let units: Vec<&str> = prepared.columns.iter().map(|c| c.unit.as_str()).collect();
    let mut sink = locogear::simulate::CsvChannelWriter::new(file, &names, &units)
        .with_context(|| format!("cannot write {}", path.display()))?;
    let summary = prepared
        .run(&control, &mut sink, &mut |_| {})
        .map_err(|e| cosim_error(e, interrupt))?;
    interrupt.check()?;
    let timings = &summary.result.timings;
    let json = serde_json::json!({
        "system": ssp.display().to_string(),
        "simulated_s": summary.stop_s,
        "communication_step_s": summary.step_s,
        "algorithm": algorithm.to_string(),
        "initial_inputs": initial_inputs.to_string(),
        "gauss_seidel_order": summary.order,
        "columns": summary.columns.iter().map(|c| serde_json::json!({"name": c.name, "unit": c.unit})).collect::<Vec<_>>(),
        "initialization_s": timings.initialization_s,
        "stepping_s": timings.stepping_s,
        "master_share": timings.master_share(),
        "component_do_step_s": timings.components.iter().map(|c| (c.name.clone(), c.do_step_s)).collect::<Vec<_>>(),
        "component_exchange_s": timings.components.iter().map(|c| (c.name.clone(), c.exchange_s)).collect::<Vec<_>>(),
    });
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    println!(
        "co-simulated {} components for {} s, step {} s, {} (order {}), {} columns, master \
         share {:.1} %; wrote {}",
        timings.components.len(),
        summary.stop_s,
        summary.step_s,
        algorithm,
        summary.order.join(", "),
        summary.columns.len(),
        100.0 * timings.master_share(),
        args.out.display()
    );
    Ok(())
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let algorithm: Algorithm = args.algorithm.parse().map_err(|_| {
        BadInput(format!(
            "--algorithm {:?}: must be interpolated, jacobi or gauss-seidel",
            args.algorithm
        ))
    })?;
    let initial_inputs: InitialInputs = args.initial_inputs.parse().map_err(|_| {
        BadInput(format!(
            "--initial-inputs {:?}: must be exchanged or zero",
            args.initial_inputs
        ))
    })?;
    if initial_inputs == InitialInputs::Zero && algorithm == Algorithm::Interpolated {
        return Err(BadInput(
            "--initial-inputs zero needs --algorithm jacobi or gauss-seidel (the interpolated \
             algorithm passes the outputs' polynomials, which a zero start does not have)"
                .to_string(),
        )
        .into());
    }
    let columns = crate::cli::simulate::selected_columns(&args.channels)?;
    // Installed before anything is unpacked, so that no folder can outlive a signal.
    let interrupt = Interrupt::install()?;
    let system = system_package(args.ssp.as_deref())?;
    let with_locomotive = has_locomotive(&system.path);
    if !(with_locomotive && args.record.is_empty() && args.set.is_empty()) {
        return run_general(
            &args,
            algorithm,
            initial_inputs,
            &system.path,
            with_locomotive,
            &interrupt,
        );
    }
    let stop_s = args.stop.unwrap_or(1.0);
    let sample_rate = args
        .sample_rate
        .unwrap_or(locogear::simulate::scenario::DEFAULT_SAMPLE_RATE_HZ);
    let rated = locogear::simulate::Scenario {
        step_s: args.step.unwrap_or(LOCOMOTIVE_STEP_S),
        sample_rate_hz: sample_rate,
        duration_s: stop_s,
        ..locogear::simulate::Scenario::default()
    };
    if let Some(warning) = rated.output_rate_warning() {
        eprintln!("warning: {warning}");
    }
    if let Some(warning) =
        crate::cli::simulate::csv_size_warning(stop_s, sample_rate, columns.len())
    {
        eprintln!("warning: {warning}");
    }
    let options = CosimOptions {
        ssp: system.path.clone(),
        step_s: args.step.unwrap_or(LOCOMOTIVE_STEP_S),
        algorithm,
        stop_s,
        crack_depth_mm: args.crack_depth,
        sample_rate_hz: sample_rate,
        initial_inputs,
        scenario: locogear::simulate::Scenario::default(),
    };
    let bar = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(1000);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {percent:>3}% co-simulated, eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    } else {
        ProgressBar::hidden()
    };
    let mut progress = |f: f64| bar.set_position((f * 1000.0) as u64);
    let cancelled = || interrupt.is_set();
    let control = CosimControl {
        unpack: args.unpack.budget(),
        cancelled: &cancelled,
    };
    // responses.csv is streamed as the run produces it (made at the first row, removed if the run
    // fails): the memory does not grow with the duration. --compare also keeps the compared
    // channels' values at the communication points, through the output path the standalone run
    // gets too (cosim::SameOutput), so that e compares the solvers, not two grids or filters.
    let path = args.out.join("responses.csv");
    let mut csv = LazyCsv::new(path.clone(), columns);
    let mut compared_points = if args.compare {
        locogear::cosim::internal_steps_per(options.step_s, &options.scenario)?;
        let factor = locogear::simulate::scenario::decimation_factor(
            "cosim.sample_rate_hz",
            options.sample_rate_hz,
            options.step_s,
        )?;
        Some(SameOutput::new(&COMPARED_CHANNELS, 1, factor)?)
    } else {
        None
    };
    let result = match &args.record_fmu_io {
        None => {
            let mut discard = DiscardChannels;
            let points: &mut dyn ChannelSink = match &mut compared_points {
                Some(p) => p,
                None => &mut discard,
            };
            run_cosim_into_with_points(&options, &control, &mut progress, &mut csv, points)
                .map(|r| (r, Vec::new()))
        }
        // The replay's run is recorded at every communication point (1 / step): its channels
        // are the points, already in memory.
        Some(_) => run_cosim_recording_io(&options, &control, &mut progress).and_then(|(r, io)| {
            push_channels(&r.channels, &mut csv)?;
            if let Some(p) = &mut compared_points {
                push_channels(&r.channels, p)?;
            }
            let run = CosimRun {
                timings: r.timings,
                summary: r.summary,
                scenario: r.scenario,
            };
            Ok((run, io))
        }),
    }
    .map_err(|e| cosim_error(e, &interrupt));
    bar.finish_and_clear();
    if result.is_err() && csv.created() {
        drop(csv);
        let _ = std::fs::remove_file(&path);
    }
    let (result, io) = result?;
    drop(system);
    interrupt.check()?;
    if let Some(dir) = &args.record_fmu_io {
        write_component_io(dir, &io)?;
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    // The same shape as `locogear simulate`'s summary.json: the scenario, then the run.
    let mut summary = serde_json::json!({
        "scenario": result.scenario,
        "run": result.summary,
    });
    if let Some(points) = compared_points {
        let (standalone, _) = locogear::cosim::standalone_same_output(
            &result.scenario,
            options.step_s,
            points.decimator_factor(),
            &COMPARED_CHANNELS,
        )?;
        let compared = locogear::cosim::compare_channels(
            &points.channels,
            &standalone,
            &COMPARED_CHANNELS,
            0.5 * stop_s,
        )?;
        for c in &compared {
            println!(
                "{:<20} e = {:.3e}, rms difference {:.4e} of rms {:.4e}, |RMS(co) - RMS(standalone)| / RMS(standalone) = {:.3e}",
                c.channel, c.e, c.rms_difference, c.rms_reference, c.rms_relative_difference
            );
        }
        summary["comparison"] = serde_json::to_value(&compared)?;
    }
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    let s = &result.summary;
    println!(
        "co-simulated {:.3} s in {:.2} s wall (real-time factor {:.2}), step {} s, {}, master share {:.1} %; wrote {}",
        s.simulated_s,
        s.wall_s,
        s.real_time_factor,
        s.communication_step_s,
        s.algorithm,
        100.0 * s.master_share,
        args.out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_values_take_their_type_and_refuse_non_finite_numbers() {
        assert_eq!(
            parse_set("drive1.crack.depth = 0.005").unwrap(),
            ("drive1.crack.depth".to_string(), Value::Real(0.005))
        );
        assert_eq!(parse_set("a.n=3").unwrap().1, Value::Integer(3));
        assert_eq!(parse_set("a.b=true").unwrap().1, Value::Boolean(true));
        assert_eq!(
            parse_set("a.s=ballast").unwrap().1,
            Value::String("ballast".into())
        );
        for bad in ["nan", "NaN", "inf", "-infinity"] {
            let e = parse_set(&format!("drive1.crack.depth={bad}")).unwrap_err();
            assert!(e.is::<BadInput>(), "{bad}: exit code 2");
            let text = e.to_string();
            assert!(text.contains("drive1.crack.depth"), "{text}");
            assert!(text.contains("not a finite number"), "{text}");
        }
        assert!(parse_set("no equals sign").unwrap_err().is::<BadInput>());
    }
}
