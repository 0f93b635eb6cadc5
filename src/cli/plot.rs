//! `locogear plot`: time signals and spectra in Hz of channels of a response CSV (header cells
//! `name [unit]`, first column `time [s]`), with the mesh frequency of a drive and its sidebands
//! marked; the frequencies are computed from the drive's pinion speed in the same file.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::Context;
use locogear::plot::{AxisFormat, Panel, Series, amplitude_db, mesh_marks, save_png};
use locogear::signal::spectrum::amplitude_spectrum_hz;
use serde::Serialize;

use super::BadInput;
use super::analyze::split_header;

/// Teeth of the reference pinion (docs/model.md section 3; used when `--teeth` is absent).
const PINION_TEETH: usize = 23;
/// Lowest level drawn in the spectra \[dB re the largest line\].
const DB_FLOOR: f64 = -80.0;
/// Mesh harmonics marked (the third at 100 km/h is 2.55 kHz).
const HARMONICS: usize = 3;
/// Sidebands marked either side of each harmonic, at multiples of the pinion frequency.
const SIDEBANDS: usize = 2;

/// Arguments of `locogear plot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Response CSV (e.g. simulate-out/responses.csv).
    #[arg(long = "in", value_name = "CSV")]
    pub input: PathBuf,
    /// Channels to plot (repeat the flag or separate by commas; aliases such as
    /// `axlebox[1].acc_z` accepted).
    #[arg(
        long,
        value_name = "NAME",
        value_delimiter = ',',
        default_value = "motor[1].acc_z"
    )]
    pub channel: Vec<String>,
    /// Drive K (1..=4) whose mesh frequency is marked: z1 times the mean of
    /// `drive[K].pinion_speed` / 2 pi over the plotted time.
    #[arg(long, default_value_t = 1)]
    pub drive: u32,
    /// Pinion teeth z1 (1 to 1000).
    #[arg(long, default_value_t = PINION_TEETH, value_parser = crate::cli::limits::count_in(1, 1000))]
    pub teeth: usize,
    /// Start of the plotted time [s] (skips the start transient; 0 plots everything).
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    pub start: f64,
    /// Highest frequency drawn [Hz] (default: the Nyquist frequency, at most 3.5 mesh orders).
    #[arg(long, value_name = "HZ")]
    pub max_frequency: Option<f64>,
    /// Output folder: `<channel>.png` per channel and `plot.json` (every command's default is
    /// `<command>-out`).
    #[arg(long, value_name = "DIR", default_value = "plot-out")]
    pub out: PathBuf,
}

/// What `plot.json` holds: the frequencies marked and, per channel, its figure and its largest
/// spectral line near the mesh frequency.
#[derive(Debug, Serialize)]
struct PlotSummary {
    input: String,
    drive: u32,
    teeth: usize,
    start_s: f64,
    sample_rate_hz: f64,
    /// Mean pinion rotation frequency over the plotted time [Hz].
    pinion_hz: f64,
    /// Mesh frequency z1 f_pinion [Hz].
    mesh_hz: f64,
    /// Mesh harmonics k f_mesh marked [Hz].
    mesh_harmonics_hz: Vec<f64>,
    /// Sidebands k f_mesh +- j f_pinion marked [Hz].
    sidebands_hz: Vec<f64>,
    /// Frequency resolution of the spectra [Hz].
    resolution_hz: f64,
    channels: Vec<ChannelPlot>,
}

#[derive(Debug, Serialize)]
struct ChannelPlot {
    channel: String,
    unit: String,
    figure: String,
    /// Frequency of the largest line between half and 1.5 times the mesh frequency [Hz].
    peak_near_mesh_hz: f64,
}

/// The columns of a response CSV that the command reads.
struct Columns {
    time: Vec<f64>,
    data: Vec<Vec<f64>>,
    units: Vec<String>,
}

fn read_columns(path: &Path, names: &[String]) -> anyhow::Result<Columns> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| BadInput(format!("cannot read {}: {e}", path.display())))?;
    let headers: Vec<(String, String)> = reader
        .headers()
        .map_err(|e| BadInput(format!("{}: bad header: {e}", path.display())))?
        .iter()
        .map(split_header)
        .collect();
    if headers.first().map(|(n, _)| n.as_str()) != Some("time") {
        return Err(BadInput(format!(
            "{}: the first column must be `time [s]`",
            path.display()
        ))
        .into());
    }
    let index: Vec<usize> = names
        .iter()
        .map(|name| {
            let canonical = locogear::simulate::channels::canonical_channel_name(name);
            let find = |w: &str| headers.iter().position(|(n, _)| n == w);
            find(name).or_else(|| find(&canonical)).ok_or_else(|| {
                let available: Vec<&str> = headers[1..].iter().map(|(n, _)| n.as_str()).collect();
                BadInput(format!(
                    "{}: no channel `{name}`; available channels: {}",
                    path.display(),
                    available.join(", ")
                ))
            })
        })
        .collect::<Result<_, _>>()?;
    let mut time = Vec::new();
    let mut data = vec![Vec::new(); index.len()];
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|e| BadInput(format!("{}: {e}", path.display())))?;
        let cell = |i: usize| -> anyhow::Result<f64> {
            let text = record.get(i).unwrap_or("");
            text.parse::<f64>().map_err(|_| {
                BadInput(format!(
                    "{}: line {}, column `{}`: `{text}` is not a number",
                    path.display(),
                    row + 2,
                    headers[i].0
                ))
                .into()
            })
        };
        time.push(cell(0)?);
        for (column, &i) in data.iter_mut().zip(&index) {
            column.push(cell(i)?);
        }
    }
    let units = index.iter().map(|&i| headers[i].1.clone()).collect();
    Ok(Columns { time, data, units })
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    if !(1..=4).contains(&args.drive) {
        return Err(
            locogear::InputError::new("--drive", args.drive, "must be within 1..=4").into(),
        );
    }
    if !(args.start.is_finite() && args.start >= 0.0) {
        return Err(locogear::InputError::new("--start", args.start, "must be >= 0 s").into());
    }
    let speed = format!("drive[{}].pinion_speed", args.drive);
    let mut names = args.channel.clone();
    names.push(speed.clone());
    let cols = read_columns(&args.input, &names)?;
    let first = cols.time.partition_point(|&t| t < args.start);
    let n = cols.time.len() - first;
    if n < 8 {
        return Err(BadInput(format!(
            "{}: {n} samples from --start {} s; need at least 8",
            args.input.display(),
            args.start
        ))
        .into());
    }
    let time = &cols.time[first..];
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    let pinion = cols.data[names.len() - 1][first..].iter().sum::<f64>() / n as f64;
    let pinion_hz = pinion.abs() / std::f64::consts::TAU;
    let mesh_hz = args.teeth as f64 * pinion_hz;
    let nyquist = 0.5 / dt;
    let f_max = args
        .max_frequency
        .unwrap_or((3.5 * mesh_hz).min(nyquist))
        .min(nyquist);
    if f_max.is_nan() || f_max <= 0.0 {
        return Err(locogear::InputError::new(
            "--max-frequency",
            f_max,
            "must be > 0 Hz (and the pinion must turn for the default)",
        )
        .into());
    }
    let (harmonics, sidebands) = mesh_marks(mesh_hz, pinion_hz, HARMONICS, SIDEBANDS, f_max);
    fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let mut channels = Vec::new();
    let mut resolution_hz = f64::NAN;
    for (c, name) in args.channel.iter().enumerate() {
        let x = &cols.data[c][first..];
        let unit = if cols.units[c].is_empty() {
            "-".to_string()
        } else {
            cols.units[c].clone()
        };
        let (freqs, amps) = amplitude_spectrum_hz(x, dt)?;
        resolution_hz = freqs.get(1).copied().unwrap_or(f64::NAN);
        let last = freqs.partition_point(|&f| f <= f_max);
        let reference = amps[1..last].iter().copied().fold(0.0, f64::max);
        let db = amplitude_db(&amps[..last], reference, DB_FLOOR);
        let peak_near_mesh_hz = freqs[..last]
            .iter()
            .zip(&amps[..last])
            .filter(|(f, _)| (0.5 * mesh_hz..=1.5 * mesh_hz).contains(*f))
            .fold((f64::NAN, f64::NEG_INFINITY), |best, (&f, &a)| {
                if a > best.1 { (f, a) } else { best }
            })
            .0;
        let time_panel = Panel::new(
            format!("{name}: time signal from {} s", time[0]),
            "time [s]",
            format!("{name} [{unit}]"),
        )
        .with(Series::from_xy(name.as_str(), time, x));
        let spectrum = Panel::new(
            format!(
                "{name}: amplitude spectrum (Hann, {:.3} Hz resolution); mesh {:.1} Hz of drive {}",
                freqs[1], mesh_hz, args.drive
            ),
            "frequency [Hz]",
            format!(
                "amplitude [dB re {} {unit}]",
                AxisFormat::for_range(0.0, reference).tick(reference)
            ),
        )
        .with(Series::from_xy(name.as_str(), &freqs[1..last], &db[1..]))
        .with(Series::vertical_marks(
            "mesh harmonics k f_mesh",
            &harmonics,
        ))
        .with(Series::vertical_marks(
            format!("sidebands k f_mesh +- j f_pinion (j <= {SIDEBANDS})"),
            &sidebands,
        ));
        let file = format!("{}.png", locogear::study::output::channel_slug(name));
        save_png(&args.out.join(&file), &[time_panel, spectrum], 1400, 450)?;
        channels.push(ChannelPlot {
            channel: name.clone(),
            unit,
            figure: file,
            peak_near_mesh_hz,
        });
    }
    let summary = PlotSummary {
        input: args.input.display().to_string(),
        drive: args.drive,
        teeth: args.teeth,
        start_s: time[0],
        sample_rate_hz: 1.0 / dt,
        pinion_hz,
        mesh_hz,
        mesh_harmonics_hz: harmonics,
        sidebands_hz: sidebands,
        resolution_hz,
        channels,
    };
    fs::write(
        args.out.join("plot.json"),
        serde_json::to_string_pretty(&summary)? + "\n",
    )?;
    println!(
        "pinion {:.3} Hz, mesh {:.2} Hz (drive {}); wrote {} figure(s) and plot.json to {}",
        pinion_hz,
        mesh_hz,
        args.drive,
        summary.channels.len(),
        args.out.display()
    );
    Ok(())
}
