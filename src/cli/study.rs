//! `locogear study`: a crack-propagation study (docs/model.md section 12): every case run in parallel,
//! then `indicators.csv`, `ranking.csv`, the figures and `report.md` in the output folder.
//! Without arguments: the short default depth study (5 cases, 3 s each at 100 km/h).

use std::io::{IsTerminal, Write};
use std::path::PathBuf;

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use locogear::study::output::summary;
use locogear::study::{
    CrackGrowth, ReplicatedStudy, Solver, StudyConfig, StudyError, StudyFlags, StudyProgress,
    run_replicated_until,
};
use locogear::vehicle::SpeedProfileKind;

use super::BadInput;
use super::interrupt::Interrupt;

/// Arguments of `locogear study`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Crack growth: `depth` (through-width crack, depth 0 to --max-crack % of its limit) or
    /// `width` (depth --width-depth % of its limit, length 0 to 100 % of the face width).
    #[arg(long, value_name = "depth|width", default_value = "depth")]
    pub scenario: CrackGrowth,
    /// Cases including the healthy case 0 (2 to 100).
    #[arg(long, value_name = "N", default_value_t = 5)]
    pub cases: usize,
    /// Depth scenario: largest depth in % of the limit h_c / sin(nu) (default 80).
    #[arg(long, value_name = "PCT", allow_hyphen_values = true)]
    pub max_crack: Option<f64>,
    /// Width scenario: the fixed depth in % of the limit (default 50).
    #[arg(long, value_name = "PCT", allow_hyphen_values = true)]
    pub width_depth: Option<f64>,
    /// Simulated time of every case (s), including the skipped transient.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 3.0,
        allow_hyphen_values = true
    )]
    pub duration: f64,
    /// Constant speed (km/h).
    #[arg(
        long,
        value_name = "KMH",
        default_value_t = 100.0,
        allow_hyphen_values = true
    )]
    pub speed: f64,
    /// Initial transient skipped before the analysis (s).
    #[arg(long, value_name = "S", default_value_t = locogear::study::config::DEFAULT_TRANSIENT_S, allow_hyphen_values = true)]
    pub transient: f64,
    /// Worker threads (default: the available cores). More than the available cores is capped
    /// to them with a warning; 0 is refused.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Model that runs the cases: `standalone` (monolithic) or `cosim` (FMU co-simulation).
    #[arg(long, value_name = "standalone|cosim", default_value = "standalone")]
    pub solver: Solver,
    /// Run the cases by co-simulation of this system package (implies `--solver cosim`): any
    /// `.ssp` that contains the locomotive (components LocomotiveTrack and drive1..drive4), e.g.
    /// systems/locomotive-motors.ssp with the traction motors.
    #[arg(long, value_name = "FILE.ssp")]
    pub system: Option<PathBuf>,
    /// Seed of the class 6 irregularity shared by every case.
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Replicas per case, differing only in their irregularity and sensor-noise seeds.
    #[arg(long, value_name = "R", default_value_t = 8)]
    pub replicas: usize,
    /// False-alarm probability of the detection threshold.
    #[arg(
        long,
        value_name = "P",
        default_value_t = 0.01,
        allow_hyphen_values = true
    )]
    pub pfa: f64,
    /// Measurement chain: `realistic` (accelerometer, 25.6 kHz DAQ, 64-pulse tachometer at their
    /// documented defaults) or `off` (the simulated signals and pinion angle).
    #[arg(
        long,
        value_enum,
        value_name = "realistic|off",
        default_value = "realistic"
    )]
    pub chain: ChainChoice,
    /// Accelerometer noise density ((m/s^2)/sqrt(Hz)); with --chain realistic.
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub noise_density: Option<f64>,
    /// Accelerometer signal-to-noise ratio in its band (dB) instead of the density.
    #[arg(long, value_name = "DB", allow_hyphen_values = true)]
    pub snr: Option<f64>,
    /// Tachometer pulses per motor-shaft revolution.
    #[arg(long, value_name = "N")]
    pub tacho_pulses: Option<usize>,
    /// Target speed profile: `constant`, `ramp` (by --speed-change % over the run) or `sine`
    /// (+- --speed-change % with period --speed-period).
    #[arg(long, value_name = "constant|ramp|sine", default_value = "constant")]
    pub speed_profile: SpeedProfileKind,
    /// Speed change of the profile (% of --speed).
    #[arg(
        long,
        value_name = "PCT",
        default_value_t = 2.0,
        allow_hyphen_values = true
    )]
    pub speed_change: f64,
    /// Period of the sine profile (s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 8.0,
        allow_hyphen_values = true
    )]
    pub speed_period: f64,
    /// `paper`: both scenarios (depth 0 to 80 % of the limit in 9 cases, width 0 to 100 % at
    /// half the limit depth in 11 cases), PAPER_REPLICAS replicas each, into DIR/depth and
    /// DIR/width (overrides --scenario, --cases, --replicas).
    #[arg(long, value_enum, value_name = "paper")]
    pub preset: Option<Preset>,
    /// Keep each case's simulated responses (replica 0: the study channels and the tachometer)
    /// as DIR/responses/case_<i>/responses.csv, for `locogear analyze` and `locogear plot`;
    /// 3 s at the 50 kHz recording rate of the measurement chain is about 15 MB per case.
    #[arg(long)]
    pub keep_responses: bool,
    /// Output folder (every command's default is `<command>-out`).
    #[arg(long, value_name = "DIR", default_value = "study-out")]
    pub out: PathBuf,
}

/// `--jobs`, capped at the available cores (with a warning on stderr); the default is all cores.
fn jobs(requested: Option<usize>) -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match requested {
        None => cores,
        Some(n) if n > cores => {
            eprintln!(
                "warning: --jobs {n} is more than the {cores} available cores; using {cores}"
            );
            cores
        }
        Some(n) => n,
    }
}

/// The measurement chain of the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ChainChoice {
    /// Every stage at its documented default.
    Realistic,
    /// No chain.
    Off,
}

/// Paper-scale presets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Preset {
    /// Both scenarios at paper scale.
    Paper,
}

/// Replicas of every case of `--preset paper`.
pub const PAPER_REPLICAS: usize = 12;

/// The library's flags of the command line (`--jobs` already capped to the cores).
pub fn flags(args: &Args) -> StudyFlags {
    StudyFlags {
        scenario: args.scenario,
        cases: args.cases,
        max_crack: args.max_crack,
        width_depth: args.width_depth,
        duration: args.duration,
        speed: args.speed,
        transient: args.transient,
        jobs: Some(jobs(args.jobs)),
        solver: args.solver,
        seed: args.seed,
        replicas: args.replicas,
        pfa: args.pfa,
        realistic_chain: args.chain == ChainChoice::Realistic,
        noise_density: args.noise_density,
        snr: args.snr,
        tacho_pulses: args.tacho_pulses,
        speed_profile: args.speed_profile,
        speed_change: args.speed_change,
        speed_period: args.speed_period,
    }
}

/// The study settings of the flags ([`StudyFlags::config`], shared with the Python package).
pub fn config(args: &Args) -> anyhow::Result<StudyConfig> {
    let mut cfg = flags(args).config().map_err(|e| BadInput(e.0))?;
    if let Some(system) = &args.system {
        cfg.solver = Solver::Cosim;
        cfg.system = Some(system.clone());
    }
    Ok(cfg)
}

/// The studies of the command: one, or both scenarios of the paper preset with their folders.
pub fn plan(args: &Args) -> anyhow::Result<Vec<(StudyConfig, PathBuf)>> {
    let cfg = config(args)?;
    Ok(match args.preset {
        None => vec![(cfg, args.out.clone())],
        Some(Preset::Paper) => {
            let depth = StudyConfig {
                growth: CrackGrowth::Depth,
                cases: 9,
                max_crack_pct: 80.0,
                ..cfg.clone()
            };
            let width = StudyConfig {
                growth: CrackGrowth::Width,
                cases: 11,
                width_depth_pct: 50.0,
                ..cfg
            };
            [(depth, "depth"), (width, "width")]
                .into_iter()
                .map(|(mut c, dir)| {
                    c.detection.replicas = PAPER_REPLICAS;
                    (c, args.out.join(dir))
                })
                .collect()
        }
    }
    .into_iter()
    .map(|(mut c, dir)| {
        if args.keep_responses {
            c.keep_responses = Some(dir.join("responses"));
        }
        (c, dir)
    })
    .collect())
}

/// Bad input (settings, unavailable solver) keeps exit code 2.
fn study_error(e: StudyError) -> anyhow::Error {
    match e {
        StudyError::Input(input) => anyhow::Error::new(input),
        e if e.is_bad_input() => anyhow::Error::new(BadInput(locogear::error::chain_message(&e))),
        e => anyhow::Error::new(e),
    }
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let plan = plan(&args)?;
    for (_, out) in &plan {
        if out.exists() && !out.is_dir() {
            return Err(BadInput(format!(
                "--out {}: exists and is not a directory",
                out.display()
            ))
            .into());
        }
    }
    // The co-simulation unpacks FMUs into temporary folders: a signal then stops the study at
    // the next communication step so that they are deleted (exit 130 / 143). The monolithic
    // solver holds nothing outside the process, so the signals keep their default there.
    let interrupt = plan
        .iter()
        .any(|(cfg, _)| cfg.solver == Solver::Cosim)
        .then(Interrupt::install)
        .transpose()?;
    let cancelled = || interrupt.as_ref().is_some_and(Interrupt::is_set);
    let start = std::time::Instant::now();
    let mut done = Vec::new();
    for (i, (cfg, out)) in plan.iter().enumerate() {
        let label = format!("study {} ({}/{})", cfg.growth, i + 1, plan.len());
        let result = run_with_progress(cfg, &label, &cancelled).map_err(|e| {
            match (e.downcast_ref::<StudyError>(), &interrupt) {
                (Some(StudyError::Cancelled { .. }), Some(interrupt)) => match interrupt.check() {
                    Err(stopped) => anyhow::Error::new(stopped),
                    Ok(()) => e,
                },
                _ => e,
            }
        })?;
        // The error names the file and the cause.
        locogear::study::output::write_all(&result.replicas[0], out)?;
        if cfg.detection.replicas > 1 {
            locogear::study::output::detection::write_detection(&result, out)
                .with_context(|| format!("writing the detection outputs to {}", out.display()))?;
        }
        match print_summary(&result, out) {
            // A closed pipe (e.g. `| head -1`) is not a failure of the study.
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return Err(e.into()),
            _ => {}
        }
        done.push(result);
    }
    if plan.len() > 1 {
        let mut out = std::io::stdout().lock();
        let _ = writeln!(
            out,
            "preset paper: {} studies, total wall time {:.1} s",
            plan.len(),
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

/// Runs one study with a progress bar on a terminal, else a line per completed run on stderr.
fn run_with_progress(
    cfg: &StudyConfig,
    label: &str,
    cancelled: &(dyn Fn() -> bool + Sync),
) -> anyhow::Result<ReplicatedStudy> {
    let tty = std::io::stderr().is_terminal();
    let bar = if tty {
        let bar = ProgressBar::new(1000);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {percent:>3}% {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    } else {
        ProgressBar::hidden()
    };
    let last_line = std::sync::atomic::AtomicUsize::new(0);
    let progress = |p: &StudyProgress| {
        let eta = p.eta_s();
        let eta = if eta.is_finite() {
            format!("{eta:.0} s")
        } else {
            "?".into()
        };
        let msg = format!(
            "{label}: {}/{} runs ({} cases x {} replicas), about {eta} left",
            p.runs_done, p.runs_total, p.cases, p.replicas
        );
        if tty {
            bar.set_position((p.fraction * 1000.0) as u64);
            bar.set_message(msg);
        } else if last_line.fetch_max(p.runs_done, std::sync::atomic::Ordering::Relaxed)
            < p.runs_done
        {
            eprintln!("{msg}");
        }
    };
    let result = run_replicated_until(cfg, &progress, cancelled).map_err(study_error);
    bar.finish_and_clear();
    result
}

/// The summary of the study ([`summary`], shared with the Python package) on stdout.
fn print_summary(r: &ReplicatedStudy, dir: &std::path::Path) -> std::io::Result<()> {
    std::io::stdout()
        .lock()
        .write_all(summary(r, dir).as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        args: Args,
    }

    /// The CLI's defaults are the library's (which the Python package uses).
    #[test]
    fn default_flags_are_the_librarys() {
        let args = Cli::parse_from(["study"]).args;
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let ours = flags(&args);
        assert_eq!(ours.jobs, Some(cores));
        assert_eq!(StudyFlags { jobs: None, ..ours }, StudyFlags::default());
    }
}
