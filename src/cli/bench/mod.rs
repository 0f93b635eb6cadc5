//! `locogear bench <area>`: speed figures (medians over repeated runs), printed, never asserted.
//!
//! One file per benchmarked area; the timing helpers here are shared so every area reports wall
//! time and, where Linux exposes it, this thread's CPU time (meaningful when the cores are shared).

use std::time::Instant;

mod contact;
mod cosim;
mod fmi;
mod master;
mod signal;
mod simulate;
mod stiffness;
mod track;

/// Arguments of `locogear bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The area to measure.
    #[command(subcommand)]
    pub what: BenchWhat,
}

/// The benchmarked areas.
#[derive(Debug, clap::Subcommand)]
pub enum BenchWhat {
    /// Overhead of fmi2DoStep around a step with no internal work (goal: < 1 us per call).
    Fmi {
        /// Repeated runs (the median is reported; 1 to 1000).
        #[arg(long, default_value_t = 21, value_parser = crate::cli::limits::count_in(1, 1000))]
        runs: usize,
        /// fmi2DoStep calls per run (1 to 100000000).
        #[arg(long, default_value_t = 200_000, value_parser = crate::cli::limits::count_in(1, 100_000_000))]
        calls: usize,
    },
    /// Co-simulation (Rust master + FMUs of systems/locomotive.ssp) against the standalone
    /// solver on the default scenario: e = rms(co - standalone) / rms(standalone) on three
    /// channels and wall time, per algorithm and communication step (goal: e < 1 %, wall within
    /// 1.3 times standalone, for the default algorithm at 2e-5 and 8e-5 s).
    Cosim {
        /// The system package built by tools/build-fmus (default: found as `locogear cosim`
        /// finds it: ./systems/locomotive.ssp, $LOCOGEAR_FMU_DIR, then beside the executable).
        #[arg(long)]
        ssp: Option<std::path::PathBuf>,
        /// Simulated seconds of the default scenario.
        #[arg(long, default_value_t = 2.0)]
        duration: f64,
        /// Crack depth on drive 1 (mm).
        #[arg(long, default_value_t = 5.0)]
        crack_depth: f64,
        /// Communication steps (s), comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "2e-5,8e-5")]
        steps: Vec<f64>,
        /// Algorithms, comma-separated (default: all).
        #[arg(long, value_delimiter = ',')]
        algorithms: Vec<String>,
        /// Output rate of both runs (Hz); 1 / (rate step) must be whole for every step.
        #[arg(long, default_value_t = 2500.0)]
        sample_rate: f64,
        /// Alternating timed runs of the standalone solver and of each co-simulation, 1 to 100
        /// (the medians and the median of the paired ratios are printed).
        #[arg(long, default_value_t = 3, value_parser = crate::cli::limits::count_in(1, 100))]
        repeats: usize,
    },
    /// Cost of the general SSP master per component step (`locogear cosim --ssp FILE --record
    /// ...`) against the locomotive view (`locogear cosim` on the locomotive), alternating runs,
    /// medians and their ratio (goal: general within 1.05 times), plus the 9-component system.
    Master {
        /// The 5-component system.
        #[arg(long, default_value = "systems/locomotive.ssp")]
        ssp: std::path::PathBuf,
        /// The 9-component system.
        #[arg(long, default_value = "systems/locomotive-motors.ssp")]
        motors_ssp: std::path::PathBuf,
        /// Simulated seconds per run.
        #[arg(long, default_value_t = 0.2)]
        duration: f64,
        /// Alternating runs of each path (1 to 100; the median is printed).
        #[arg(long, default_value_t = 3, value_parser = crate::cli::limits::count_in(1, 100))]
        repeats: usize,
        /// Algorithm.
        #[arg(long, default_value = "jacobi")]
        algorithm: String,
    },
    /// Wheel-rail contact forces per call and irregularity look-up / generation.
    Contact,
    /// Build time of the full cracked TVMS table and cost of one lookup.
    Stiffness(stiffness::StiffnessBench),
    /// Track acceleration evaluation and a full Zhai step of the loaded track.
    Track(track::Args),
    /// ASA plus all indicators on 10 s of one channel at 10 kHz, pinion at ~37 Hz (goal < 50 ms).
    Signal {
        /// Timed repetitions (1 to 1000).
        #[arg(long, default_value_t = 21, value_parser = crate::cli::limits::count_in(1, 1000))]
        repeats: usize,
    },
    /// Real-time factor of the default simulate scenario on one core for runs of several
    /// durations (default 1 s, 60 s and 600 s), DOFs, time per step, peak memory, and where the
    /// time goes (goal RTF >= 5 at every duration).
    Simulate {
        /// Timed repetitions per duration, 1 to 1000 (the median is printed).
        #[arg(long, default_value_t = 1, value_parser = crate::cli::limits::count_in(1, 1000))]
        repeats: usize,
        /// Simulated seconds of each run, comma-separated.
        #[arg(long, value_delimiter = ',', default_values_t = [1.0, 60.0, 600.0])]
        durations: Vec<f64>,
    },
}

/// Run the benchmark.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.what {
        BenchWhat::Contact => contact::run(),
        BenchWhat::Cosim {
            ssp,
            duration,
            crack_depth,
            steps,
            algorithms,
            sample_rate,
            repeats,
        } => {
            let algorithms = if algorithms.is_empty() {
                locogear::master::Algorithm::ALL.to_vec()
            } else {
                algorithms
                    .iter()
                    .map(|a| a.parse())
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|e| crate::cli::BadInput(format!("--algorithms: {e}")))?
            };
            let system = crate::cli::cosim::system_package(ssp.as_deref())?;
            cosim::run(
                &system.path,
                duration,
                crack_depth,
                &steps,
                &algorithms,
                sample_rate,
                repeats,
            )
        }
        BenchWhat::Fmi { runs, calls } => fmi::run(runs, calls),
        BenchWhat::Master {
            ssp,
            motors_ssp,
            duration,
            repeats,
            algorithm,
        } => {
            let algorithm = algorithm
                .parse()
                .map_err(|e| crate::cli::BadInput(format!("--algorithm: {e}")))?;
            master::run(&ssp, &motors_ssp, duration, repeats, algorithm)
        }
        BenchWhat::Stiffness(b) => stiffness::run(&b),
        BenchWhat::Track(a) => track::run(a),
        BenchWhat::Signal { repeats } => signal::run(repeats.max(1)),
        BenchWhat::Simulate { repeats, durations } => simulate::run(repeats, &durations),
    }
}

/// Medians over repeated runs: wall time and, where available, the CPU time of this thread.
pub struct Timing {
    /// Median wall time (ms).
    pub wall_ms: f64,
    /// Median CPU time of the calling thread (ms), from `/proc/thread-self/schedstat`.
    pub cpu_ms: Option<f64>,
}

impl std::fmt::Display for Timing {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "median wall {:8.3} ms", self.wall_ms)?;
        if let Some(cpu) = self.cpu_ms {
            write!(f, ", median CPU {cpu:8.3} ms")?;
        }
        Ok(())
    }
}

/// `f()` with its wall time and this thread's CPU time (s; None where Linux does not expose it).
pub(crate) fn timed<T>(f: impl FnOnce() -> T) -> (T, f64, Option<f64>) {
    let c0 = thread_cpu_ns();
    let t0 = Instant::now();
    let out = f();
    let wall = t0.elapsed().as_secs_f64();
    let cpu = c0
        .zip(thread_cpu_ns())
        .map(|(a, b)| b.saturating_sub(a) as f64 * 1e-9);
    (out, wall, cpu)
}

fn thread_cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// Median of a non-empty sample (the middle element after sorting).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Times `repeats` (at least one) runs of `f`.
pub fn time_runs(repeats: usize, mut f: impl FnMut()) -> Timing {
    let repeats = repeats.max(1);
    let (mut wall, mut cpu) = (Vec::new(), Vec::new());
    for _ in 0..repeats {
        let c0 = thread_cpu_ns();
        let t0 = Instant::now();
        f();
        wall.push(t0.elapsed().as_secs_f64() * 1e3);
        if let (Some(a), Some(b)) = (c0, thread_cpu_ns()) {
            cpu.push(b.saturating_sub(a) as f64 * 1e-6);
        }
    }
    Timing {
        wall_ms: median(wall),
        cpu_ms: (cpu.len() == repeats).then(|| median(cpu)),
    }
}
