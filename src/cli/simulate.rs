//! `locogear simulate`: the monolithic locomotive-track run of a scenario, to CSV and JSON.

use std::io::IsTerminal;
use std::path::PathBuf;

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use locogear::simulate::channels::SelectedChannels;
use locogear::simulate::{ChannelSink, CsvChannelWriter, Scenario, SimError, run_scenario_into};

use super::BadInput;

/// Arguments of `locogear simulate`.
#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML); every table and key optional, unknown keys rejected.
    /// Default: the reference locomotive at 100 km/h on a class 6 track for 10 s.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Target and initial speed (km/h).
    #[arg(long, value_name = "KMH", allow_hyphen_values = true)]
    speed: Option<f64>,
    /// Simulated time (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    /// American track class 1-6, 0 for a smooth rail.
    #[arg(long, value_name = "N")]
    irregularity_class: Option<u8>,
    /// Seed of the irregularity.
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// Pinion root crack depth of drive 1 (mm).
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    crack_depth: Option<f64>,
    /// Integration step (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    step: Option<f64>,
    /// Output sample rate (Hz), default 10000: the integration's samples are low-pass filtered
    /// (FIR, >= 60 dB above rate / 2, flat to 0.4 x rate) and decimated; 1 / (rate x step) must
    /// be a whole number (else refused, naming the nearest rates). A warning says when the rate
    /// cannot keep the third mesh harmonic with its sidebands at the run's speed.
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    sample_rate: Option<f64>,
    /// Channels written to responses.csv, comma separated: names (`motor[1].acc_z`), aliases
    /// (`axlebox[1].acc_z` for `wheelset[1].acc_z`) or globs with `*` and `?` (`'motor[*].acc_z'`);
    /// a name that matches nothing is refused with the list of valid ones. Default: every channel.
    #[arg(long, value_name = "NAMES", value_delimiter = ',')]
    channels: Vec<String>,
    /// Output folder for responses.csv and summary.json (every command's default is `<command>-out`).
    #[arg(long, value_name = "DIR", default_value = "simulate-out")]
    out: PathBuf,
}

/// The column indices (into [`locogear::simulate::channels::channel_specs`]) that `--channels`
/// selects, all without it.
pub fn selected_columns(patterns: &[String]) -> anyhow::Result<Vec<usize>> {
    let names: Vec<String> = locogear::simulate::channels::channel_specs()
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    if patterns.is_empty() {
        return Ok((0..names.len()).collect());
    }
    Ok(locogear::simulate::channels::select_channels(
        &names, patterns,
    )?)
}

/// The scenario of the file (or the defaults) with the flags applied.
fn scenario(args: &Args) -> anyhow::Result<Scenario> {
    let mut s = match &args.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read scenario {}", path.display()))
                .map_err(|e| BadInput(format!("{e:#}")))?;
            Scenario::from_toml(&text)
                .with_context(|| format!("bad scenario {}", path.display()))?
        }
        None => Scenario::default(),
    };
    if let Some(v) = args.speed {
        s.speed_kmh = v;
    }
    if let Some(v) = args.duration {
        s.duration_s = v;
    }
    if let Some(v) = args.irregularity_class {
        s.irregularity.class = v;
    }
    if let Some(v) = args.seed {
        s.irregularity.seed = v;
    }
    if let Some(v) = args.crack_depth {
        s.crack.depth_mm = v;
    }
    if let Some(v) = args.step {
        s.step_s = v;
    }
    if let Some(v) = args.sample_rate {
        s.sample_rate_hz = v;
    }
    Ok(s)
}

/// Bad input stays recognisable for the exit code (2); other failures exit 1.
fn sim_error(e: SimError) -> anyhow::Error {
    match e {
        SimError::Input(input) => anyhow::Error::new(input),
        other => anyhow::Error::new(other),
    }
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let s = scenario(&args)?;
    let columns = selected_columns(&args.channels)?;
    // Said when the run starts (its first progress report), so that bad input is the first
    // thing on stderr.
    let mut rate_warning = s.output_rate_warning();
    let bar = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(1000);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {percent:>3}% simulated, eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    } else {
        ProgressBar::hidden()
    };
    // responses.csv is streamed as the run produces it: the memory does not grow with the duration.
    // The folder and the file are made at the first row (bad input writes nothing) and the file is
    // removed if the run fails.
    let path = args.out.join("responses.csv");
    let mut sink = LazyCsv::new(path.clone(), columns);
    let result = run_scenario_into(
        &s,
        &mut |f| {
            if let Some(warning) = rate_warning.take() {
                bar.suspend(|| eprintln!("warning: {warning}"));
            }
            bar.set_position((f * 1000.0) as u64)
        },
        &mut sink,
    )
    .map_err(sim_error);
    bar.finish_and_clear();
    if result.is_err() && sink.created() {
        drop(sink);
        let _ = std::fs::remove_file(&path);
    }
    let run_summary = result?;
    let summary = serde_json::json!({ "scenario": s, "run": run_summary });
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    let sm = &run_summary;
    println!(
        "simulated {:.3} s in {:.2} s wall (real-time factor {:.2}), {} DOFs, step {} s; wrote {}",
        sm.simulated_s,
        sm.wall_s,
        sm.real_time_factor,
        sm.dofs,
        sm.step_s,
        args.out.display()
    );
    Ok(())
}

/// A `responses.csv` of the channels `columns`, created at the first row (shared with `cosim`).
pub(crate) struct LazyCsv {
    path: PathBuf,
    columns: Vec<usize>,
    writer: Option<SelectedChannels<CsvChannelWriter<std::fs::File>>>,
}

impl LazyCsv {
    /// Nothing is written until the first row.
    pub(crate) fn new(path: PathBuf, columns: Vec<usize>) -> Self {
        Self {
            path,
            columns,
            writer: None,
        }
    }

    /// Whether the file was created.
    pub(crate) fn created(&self) -> bool {
        self.writer.is_some()
    }
}

impl ChannelSink for LazyCsv {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        if self.writer.is_none() {
            if let Some(dir) = self.path.parent() {
                std::fs::create_dir_all(dir)?;
            }
            let file = std::fs::File::create(&self.path)?;
            let specs = locogear::simulate::channels::channel_specs();
            let names: Vec<String> = self.columns.iter().map(|&c| specs[c].0.clone()).collect();
            let units: Vec<&str> = self.columns.iter().map(|&c| specs[c].1).collect();
            self.writer = Some(SelectedChannels::new(
                CsvChannelWriter::new(file, &names, &units)?,
                self.columns.clone(),
            ));
        }
        match &mut self.writer {
            Some(w) => w.push(t, row),
            None => Ok(()),
        }
    }

    fn finish(&mut self) -> std::io::Result<()> {
        match &mut self.writer {
            Some(w) => w.finish(),
            None => Ok(()),
        }
    }
}
