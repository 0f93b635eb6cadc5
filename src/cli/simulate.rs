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
    let mut size_warning = csv_size_warning(s.duration_s, s.sample_rate_hz, columns.len());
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
            for warning in [rate_warning.take(), size_warning.take()]
                .into_iter()
                .flatten()
            {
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

/// Bytes per CSV cell, about: Ryu's shortest digits of an acceleration or force with its
/// separator (measured: 33.04 GB for the 30,000,001 rows of 66 columns of a 3,000 s default run).
const CSV_BYTES_PER_CELL: f64 = 16.7;

/// Estimated size above which [`csv_size_warning`] speaks (bytes).
const CSV_WARN_BYTES: f64 = 1e9;

/// A warning when `responses.csv` of `duration_s` at `rate_hz` with `columns` channels (plus the
/// time) will be large, with the estimate and how to make it smaller; None below 1 GB.
pub(crate) fn csv_size_warning(duration_s: f64, rate_hz: f64, columns: usize) -> Option<String> {
    let rows = (duration_s * rate_hz).floor() + 1.0;
    let bytes = rows * (columns + 1) as f64 * CSV_BYTES_PER_CELL;
    (bytes > CSV_WARN_BYTES).then(|| {
        format!(
            "responses.csv will be about {:.1} GB ({rows:.0} rows of {} columns at {rate_hz} Hz); \
             --channels or a lower --sample-rate makes it smaller",
            bytes / 1e9,
            columns + 1
        )
    })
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_large_responses_csv_is_announced_with_its_size_and_the_remedy() {
        // The 3,000 s default run (65 channels and the time at 10 kHz) wrote 33.04 GB, measured
        // 2026-12-17.
        let channels = locogear::simulate::channels::channel_specs().len();
        assert_eq!(channels, 65);
        let w = csv_size_warning(3000.0, 10_000.0, channels).expect("a 33 GB file is announced");
        assert!(w.contains("about 33.1 GB"), "{w}");
        assert!(w.contains("30000001 rows of 66 columns"), "{w}");
        assert!(w.contains("--channels"), "{w}");
        // The default 10 s run (0.11 GB) and a long run of one channel (1.0e9 bytes at 3,000 s,
        // just at the threshold; 0.5 GB at 1,500 s) are not.
        assert_eq!(csv_size_warning(10.0, 10_000.0, channels), None);
        assert_eq!(csv_size_warning(1500.0, 10_000.0, 1), None);
    }
}
