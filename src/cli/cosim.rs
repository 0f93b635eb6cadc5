//! `locogear cosim`: the locomotive system of an `.ssp` run by locogear's co-simulation master.

use std::io::{BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};

use crate::cli::BadInput;
use crate::cli::interrupt::Interrupt;
use crate::cli::limits::UnpackArgs;
use crate::cli::simulate::write_channels_csv;
use locogear::cosim::system::{GEAR_FMU, LOCOMOTIVE_FMU};
use locogear::cosim::{
    ComponentIo, CosimControl, CosimError, CosimOptions, run_cosim_recording_io, run_cosim_with,
};
use locogear::master::{Algorithm, Value};

/// The system package in the repository, written by tools/build-fmus.
const SYSTEM_SSP: &str = "systems/locomotive.ssp";
/// The environment variable naming a folder with the installed FMUs (and maybe the system).
const FMU_DIR_VAR: &str = "LOCOGEAR_FMU_DIR";
/// The FMU files the system is built from (tools/build-fmus writes them to target/fmu).
const LOCOMOTIVE_FILE: &str = "LocomotiveTrack.fmu";
/// See [`LOCOMOTIVE_FILE`].
const GEAR_FILE: &str = "GearTransmission.fmu";

/// Arguments of `locogear cosim`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The system package. Without it: ./systems/locomotive.ssp, else $LOCOGEAR_FMU_DIR/locomotive.ssp,
    /// else one built on the fly from $LOCOGEAR_FMU_DIR/{LocomotiveTrack,GearTransmission}.fmu,
    /// else systems/locomotive.ssp (or target/fmu/*.fmu) next to the executable or in the
    /// folders above it.
    #[arg(long, value_name = "FILE")]
    ssp: Option<PathBuf>,
    /// Communication step (s); the FMUs sub-step internally at the scenario step.
    #[arg(long, default_value_t = 2e-5)]
    step: f64,
    /// Algorithm: interpolated (the drives step first, LocomotiveTrack follows their mesh forces
    /// sub-step by sub-step through their output derivatives: the accurate one, see
    /// docs/cosimulation.md), jacobi or gauss-seidel (zero-order hold; LocomotiveTrack first,
    /// then drive1..drive4).
    #[arg(long, default_value = "interpolated")]
    algorithm: String,
    /// Stop time (s).
    #[arg(long, default_value_t = 1.0)]
    stop: f64,
    /// Crack depth on drive 1's pinion (mm), overriding the package's parameter set.
    #[arg(long, allow_hyphen_values = true)]
    crack_depth: Option<f64>,
    /// Output sample rate (Hz) of responses.csv: the outputs at every communication point are
    /// low-pass filtered (FIR, >= 60 dB above rate / 2, flat to 0.4 x rate) and decimated;
    /// 1 / (rate x step) must be a whole number (else refused, naming the nearest rates). The
    /// default keeps the mesh and its harmonics up to the fourth at 100 km/h; a warning says
    /// when a rate cannot keep the third with its sidebands.
    #[arg(long, default_value_t = locogear::simulate::scenario::DEFAULT_SAMPLE_RATE_HZ)]
    sample_rate: f64,
    /// Output folder for responses.csv and summary.json.
    #[arg(long, default_value = "out/cosim")]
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
struct SystemPackage {
    path: PathBuf,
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
fn system_package(ssp: Option<&Path>) -> anyhow::Result<SystemPackage> {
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
    for (i, t) in time_s.iter().enumerate() {
        write!(w, "{t}")?;
        for (_, values) in columns {
            write!(w, ",{}", values[i])?;
        }
        writeln!(w)?;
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

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let algorithm: Algorithm = args.algorithm.parse().map_err(|_| {
        BadInput(format!(
            "--algorithm {:?}: must be interpolated, jacobi or gauss-seidel",
            args.algorithm
        ))
    })?;
    let rated = locogear::simulate::Scenario {
        step_s: args.step,
        sample_rate_hz: args.sample_rate,
        duration_s: args.stop,
        ..locogear::simulate::Scenario::default()
    };
    if let Some(warning) = rated.output_rate_warning() {
        eprintln!("warning: {warning}");
    }
    // Installed before anything is unpacked, so that no folder can outlive a signal.
    let interrupt = Interrupt::install()?;
    let system = system_package(args.ssp.as_deref())?;
    let options = CosimOptions {
        ssp: system.path.clone(),
        step_s: args.step,
        algorithm,
        stop_s: args.stop,
        crack_depth_mm: args.crack_depth,
        sample_rate_hz: args.sample_rate,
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
    let result = match &args.record_fmu_io {
        None => run_cosim_with(&options, &control, &mut progress).map(|r| (r, Vec::new())),
        Some(_) => run_cosim_recording_io(&options, &control, &mut progress),
    }
    .map_err(|e| cosim_error(e, &interrupt));
    bar.finish_and_clear();
    let (result, io) = result?;
    drop(system);
    interrupt.check()?;
    if let Some(dir) = &args.record_fmu_io {
        write_component_io(dir, &io)?;
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    write_channels_csv(&args.out.join("responses.csv"), &result.channels)?;
    let mut summary = serde_json::to_value(&result.summary)?;
    if args.compare {
        let mut scenario = options.scenario.clone();
        scenario.duration_s = args.stop;
        scenario.sample_rate_hz = args.sample_rate;
        if let Some(mm) = args.crack_depth {
            scenario.crack.depth_mm = mm;
        }
        let standalone = locogear::simulate::run_scenario(&scenario, &mut |_| {})?;
        let compared = locogear::cosim::compare_channels(
            &result.channels,
            &standalone.channels,
            &locogear::cosim::COMPARED_CHANNELS,
            0.5 * args.stop,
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
