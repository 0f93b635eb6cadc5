//! `locogear analyze`: angular synchronous average and condition indicators of one channel of a
//! response CSV, simulated (`locogear simulate`/`cosim`: header cells `name [unit]`, first column
//! `time [s]`, the drive's pinion or gear angle as tachometer) or measured (any time column by
//! `--time-column`, a once-per-revolution tachometer as pulse times by `--pulses`). The input
//! format is documented in README section "Fault features of one channel".

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::Context;
use locogear::plot::{Panel, Series, save_png};
use locogear::signal::{
    Analysis, AnalysisConfig, AsaConfig, DerivedConfig, analyze_angle, analyze_pulses,
};
use serde::Serialize;

use super::BadInput;

/// Teeth of the reference pinion and gear (docs/model.md section 3; used when `--teeth` is absent).
const PINION_TEETH: usize = 23;
const GEAR_TEETH: usize = 120;

/// Relative deviation of a time step from the mean step that still counts as uniform sampling
/// (covers time columns printed with a few significant digits).
const UNIFORM_STEP_TOLERANCE: f64 = 0.05;

/// Fewest revolutions in the average before `analyze` warns: the synchronous average lowers
/// content that is not synchronous with the shaft (noise, the other shafts' orders) by
/// `1 / sqrt(N)` in amplitude (McFadden, "A revised model for the extraction of periodic waveforms
/// by time domain averaging", Mech. Syst. Signal Process. 1 (1987) 83-95), so 20 revolutions give
/// 13 dB; fewer leave the indicators of the difference signal dominated by what was not averaged
/// out (1 s on the gear shaft at 100 km/h is 7 revolutions).
pub const MIN_REVOLUTIONS: usize = 20;

/// The shaft whose angle is the tachometer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Shaft {
    /// Motor-side pinion (`drive[K].pinion_angle`, 23 teeth by default).
    Pinion,
    /// Axle gear (`drive[K].gear_angle`, 120 teeth by default).
    Gear,
}

/// Arguments of `locogear analyze`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Response CSV: a header line of `name [unit]` cells (the unit optional), one row per
    /// sample, uniformly sampled; written by `simulate`/`cosim` or measured.
    #[arg(long = "in", value_name = "CSV")]
    pub input: PathBuf,
    /// Channel to analyse, e.g. `motor[1].acc_z` (or an alias: `axlebox[1].acc_z` for
    /// `wheelset[1].acc_z`).
    #[arg(long)]
    pub channel: String,
    /// Shaft whose angle is the tachometer and whose teeth set the mesh order.
    #[arg(long, value_enum, default_value = "pinion")]
    pub shaft: Shaft,
    /// Drive unit K (1..=4) whose angle channel `drive[K].<shaft>_angle` is the tachometer; a
    /// channel of another drive (`motor[J].acc_z`, J != K) is refused. Not used with --pulses.
    #[arg(long, default_value_t = 1)]
    pub drive: u32,
    /// Teeth on the shaft's gear (default: 23 for the pinion, 120 for the gear; 1 to 1000).
    #[arg(long, value_parser = crate::cli::limits::count_in(1, 1000))]
    pub teeth: Option<usize>,
    /// Angle points per revolution (a power of two, 8 to 65536).
    #[arg(long, default_value_t = locogear::signal::asa::DEFAULT_POINTS_PER_REV)]
    pub points_per_rev: usize,
    /// Time column of the CSV (any position; unit s, ms or us from its header cell, s when
    /// absent).
    #[arg(long, value_name = "NAME", default_value = "time")]
    pub time_column: String,
    /// Leave out the samples before this time (s, on the time column's clock): the start-up
    /// transient of a run (about 0.2 s for `simulate`) or of a measurement.
    #[arg(
        long,
        visible_alias = "transient",
        value_name = "S",
        allow_hyphen_values = true
    )]
    pub start: Option<f64>,
    /// Tachometer as once-per-revolution pulse times (s, on the time column's clock) of the
    /// `--shaft`: a file with one time per line, or a CSV (header line allowed) whose column
    /// `--pulse-column` (default: its first) holds them; empty cells are skipped, so the column
    /// may be one of the --in CSV itself. Replaces the simulated angle channel.
    #[arg(long, value_name = "FILE")]
    pub pulses: Option<PathBuf>,
    /// Column of the --pulses CSV holding the pulse times (by header name).
    #[arg(long, value_name = "NAME", requires = "pulses")]
    pub pulse_column: Option<String>,
    /// Output directory (created if needed; every command's default is `<command>-out`).
    #[arg(long, value_name = "DIR", default_value = "analyze-out")]
    pub out: PathBuf,
}

/// The drive a channel of the standalone solver belongs to: `K` of `motor[K].`, `wheelset[K].`,
/// `wheel_rail[K].` and `drive[K].` (the per-drive channels, docs/model.md section 9).
fn channel_drive(channel: &str) -> Option<u32> {
    ["motor[", "wheelset[", "axlebox[", "wheel_rail[", "drive["]
        .iter()
        .find_map(|prefix| channel.strip_prefix(prefix))
        .and_then(|rest| rest.split_once("]."))
        .and_then(|(k, _)| k.parse().ok())
}

/// The tachometer of a run.
enum Tacho {
    /// A simulated angle channel.
    Angle(String),
    /// Pulse times from a file (and its column).
    Pulses {
        path: PathBuf,
        column: Option<String>,
    },
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    if !(1..=4).contains(&args.drive) {
        return Err(
            locogear::InputError::new("--drive", args.drive, "must be within 1..=4").into(),
        );
    }
    if let Some(start) = args.start
        && !start.is_finite()
    {
        return Err(locogear::InputError::new("--start", start, "must be finite").into());
    }
    // Checked once the CSV is read, so that a channel it lacks is named first.
    let mut mismatch = None;
    let tacho = match &args.pulses {
        Some(path) => Tacho::Pulses {
            path: path.clone(),
            column: args.pulse_column.clone(),
        },
        None => {
            if let Some(k) = channel_drive(&args.channel)
                && k != args.drive
            {
                mismatch = Some(BadInput(format!(
                    "--channel {} belongs to drive {k} but --drive is {}: the tachometer would be \
                     drive {}'s {} angle, whose speed differs from drive {k}'s by the creepage and \
                     the motor's motion; use --drive {k}",
                    args.channel,
                    args.drive,
                    args.drive,
                    shaft_name(args.shaft)
                )));
            }
            Tacho::Angle(format!(
                "drive[{}].{}_angle",
                args.drive,
                shaft_name(args.shaft)
            ))
        }
    };
    let teeth = args.teeth.unwrap_or(match args.shaft {
        Shaft::Pinion => PINION_TEETH,
        Shaft::Gear => GEAR_TEETH,
    });
    let cfg = AnalysisConfig {
        asa: AsaConfig {
            points_per_rev: args.points_per_rev,
            ..AsaConfig::default()
        },
        derived: DerivedConfig {
            teeth,
            ..DerivedConfig::default()
        },
        ..AnalysisConfig::default()
    };
    // The settings first: a bad --points-per-rev is refused before the CSV is read.
    cfg.asa.validate()?;
    let angle_column = match &tacho {
        Tacho::Angle(name) => Some(name.as_str()),
        Tacho::Pulses { .. } => None,
    };
    let data = read_channels(
        &args.input,
        &args.time_column,
        &args.channel,
        angle_column,
        args.start,
    )?;
    if let Some(e) = mismatch {
        return Err(e.into());
    }
    let context = || format!("analysing {} of {}", args.channel, args.input.display());
    let (analysis, tachometer) = match &tacho {
        Tacho::Angle(name) => (
            analyze_angle(&data.signal, &data.angle, data.sample_interval_s, &cfg)
                .with_context(context)?,
            name.clone(),
        ),
        Tacho::Pulses { path, column } => {
            let pulses = read_pulses(path, column.as_deref())?;
            let analysis = analyze_pulses(
                &data.signal,
                data.start_time_s,
                data.sample_interval_s,
                &pulses,
                &cfg,
            )
            .with_context(context)?;
            let shown = match column {
                Some(c) => format!("pulses {} [{c}]", path.display()),
                None => format!("pulses {}", path.display()),
            };
            (analysis, shown)
        }
    };
    let mut warnings = Vec::new();
    if analysis.asa.revolutions < MIN_REVOLUTIONS {
        warnings.push(format!(
            "the average holds {} revolutions of the {} only, fewer than {MIN_REVOLUTIONS}: what \
             is not synchronous with the shaft is lowered by 1 / sqrt({}) = {:.2} only (20 \
             revolutions: 0.22); record longer",
            analysis.asa.revolutions,
            shaft_name(args.shaft),
            analysis.asa.revolutions,
            1.0 / (analysis.asa.revolutions as f64).sqrt()
        ));
    }
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let summary = Summary {
        input: args.input.display().to_string(),
        channel: args.channel.clone(),
        unit: data.unit.clone(),
        tachometer,
        shaft: args.shaft,
        drive: args.pulses.is_none().then_some(args.drive),
        teeth,
        start_time_s: data.start_time_s,
        sample_interval_s: data.sample_interval_s,
        revolutions: analysis.asa.revolutions,
        points_per_rev: analysis.asa.points_per_rev,
        mean_shaft_hz: 1.0 / analysis.asa.mean_revolution_s,
        warnings,
        indicators: analysis.indicators,
    };
    write_json(&args.out.join("indicators.json"), &summary)?;
    write_csv(&args.out.join("indicators.csv"), &summary)?;
    write_units_csv(&args.out.join("indicators_units.csv"), &summary.unit)?;
    write_plots(&args.out, &summary, &analysis)?;
    println!(
        "{}: {} revolutions at {:.2} Hz, FM4 {:.3}, M6A {:.3}, M8A {:.3}, NA4 {:.3} -> {}",
        summary.channel,
        summary.revolutions,
        summary.mean_shaft_hz,
        summary.indicators.fm4,
        summary.indicators.m6a,
        summary.indicators.m8a,
        summary.indicators.na4,
        args.out.display()
    );
    Ok(())
}

fn shaft_name(shaft: Shaft) -> &'static str {
    match shaft {
        Shaft::Pinion => "pinion",
        Shaft::Gear => "gear",
    }
}

/// What `indicators.json` holds.
#[derive(Serialize)]
struct Summary {
    input: String,
    channel: String,
    unit: String,
    tachometer: String,
    shaft: Shaft,
    /// The drive whose angle was the tachometer (absent with pulses).
    #[serde(skip_serializing_if = "Option::is_none")]
    drive: Option<u32>,
    teeth: usize,
    /// Time of the first sample analysed (s).
    start_time_s: f64,
    sample_interval_s: f64,
    revolutions: usize,
    points_per_rev: usize,
    mean_shaft_hz: f64,
    /// What the analysis warned about (also on stderr).
    warnings: Vec<String>,
    indicators: locogear::signal::Indicators,
}

/// The columns of interest and the sampling.
struct Channels {
    signal: Vec<f64>,
    /// Empty with a pulse tachometer.
    angle: Vec<f64>,
    unit: String,
    start_time_s: f64,
    sample_interval_s: f64,
}

/// Splits a header cell `name [unit]` into name and unit (unit empty when absent).
pub(crate) fn split_header(cell: &str) -> (String, String) {
    let cell = cell.trim();
    match (cell.rfind('['), cell.ends_with(']')) {
        (Some(i), true) => (
            cell[..i].trim().to_string(),
            cell[i + 1..cell.len() - 1].trim().to_string(),
        ),
        _ => (cell.to_string(), String::new()),
    }
}

/// Seconds per unit of a time column.
fn time_scale(path: &Path, name: &str, unit: &str) -> anyhow::Result<f64> {
    match unit {
        "" | "s" => Ok(1.0),
        "ms" => Ok(1e-3),
        "us" | "µs" => Ok(1e-6),
        other => Err(BadInput(format!(
            "{}: time column `{name}` has unit `{other}`; must be s, ms or us",
            path.display()
        ))
        .into()),
    }
}

fn read_channels(
    path: &Path,
    time_column: &str,
    channel: &str,
    tacho: Option<&str>,
    start_s: Option<f64>,
) -> anyhow::Result<Channels> {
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
    let column = |name: &str, what: &str| {
        // The name as written, else the channel it is an alias of (`axlebox[1].acc_z`).
        let canonical = locogear::simulate::channels::canonical_channel_name(name);
        let find = |wanted: &str| headers.iter().position(|(n, _)| n == wanted);
        find(name).or_else(|| find(&canonical)).ok_or_else(|| {
            let available: Vec<&str> = headers.iter().map(|(n, _)| n.as_str()).collect();
            BadInput(format!(
                "{}: no {what} `{name}`; available columns: {}",
                path.display(),
                available.join(", ")
            ))
        })
    };
    let ti = column(time_column, "time column (--time-column)")?;
    let scale = time_scale(path, time_column, &headers[ti].1)?;
    let ci = column(channel, "channel")?;
    let ai = match tacho {
        Some(name) => Some(column(name, "tachometer angle channel (or give --pulses)")?),
        None => None,
    };
    let (mut time, mut signal, mut angle) = (Vec::new(), Vec::new(), Vec::new());
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|e| BadInput(format!("{}: {e}", path.display())))?;
        let line = row + 2;
        let cell = |i: usize| -> anyhow::Result<f64> {
            let text = record.get(i).unwrap_or("");
            text.parse::<f64>().map_err(|_| {
                BadInput(format!(
                    "{}: line {line}, column `{}`: `{text}` is not a number",
                    path.display(),
                    headers[i].0
                ))
                .into()
            })
        };
        let t = cell(ti)? * scale;
        if start_s.is_some_and(|start| t < start) {
            continue;
        }
        time.push(t);
        signal.push(cell(ci)?);
        if let Some(ai) = ai {
            angle.push(cell(ai)?);
        }
    }
    if let Some(start) = start_s
        && time.is_empty()
    {
        return Err(BadInput(format!(
            "--start {start} s: no sample of {} at or after it",
            path.display()
        ))
        .into());
    }
    let sample_interval_s = uniform_step(&time, path)?;
    Ok(Channels {
        signal,
        angle,
        unit: headers[ci].1.clone(),
        start_time_s: time[0],
        sample_interval_s,
    })
}

/// Pulse times (s) from `path`: the column `column` of a CSV with a header, or the first cell of
/// every line (a header line that is not a number is skipped); empty cells are skipped.
fn read_pulses(path: &Path, column: Option<&str>) -> anyhow::Result<Vec<f64>> {
    let text = fs::read_to_string(path)
        .map_err(|e| BadInput(format!("cannot read --pulses {}: {e}", path.display())))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let index = match column {
        Some(name) => {
            let header = lines.next().map(|(_, l)| l).unwrap_or("");
            header
                .split(',')
                .map(split_header)
                .position(|(n, _)| n == name)
                .ok_or_else(|| {
                    BadInput(format!(
                        "--pulses {}: no column `{name}` in its header `{header}`",
                        path.display()
                    ))
                })?
        }
        None => 0,
    };
    let mut pulses = Vec::new();
    for (i, line) in lines {
        let cell = line.split(',').nth(index).unwrap_or("").trim();
        if cell.is_empty() {
            continue;
        }
        match cell.parse::<f64>() {
            Ok(t) if t.is_finite() => pulses.push(t),
            _ if i == 0 && column.is_none() => continue,
            _ => {
                return Err(BadInput(format!(
                    "--pulses {}: line {}: `{cell}` is not a pulse time in s",
                    path.display(),
                    i + 1
                ))
                .into());
            }
        }
    }
    if let Some(i) = pulses.windows(2).position(|w| w[1] <= w[0]) {
        return Err(BadInput(format!(
            "--pulses {}: pulse times must increase, but pulse {} at {} s follows {} s",
            path.display(),
            i + 2,
            pulses[i + 1],
            pulses[i]
        ))
        .into());
    }
    if pulses.len() < 2 {
        return Err(BadInput(format!(
            "--pulses {}: {} pulse times; need at least 2 (one revolution)",
            path.display(),
            pulses.len()
        ))
        .into());
    }
    Ok(pulses)
}

/// The mean time step, after checking that every step is within the tolerance of it.
fn uniform_step(time: &[f64], path: &Path) -> anyhow::Result<f64> {
    if time.len() < 2 {
        return Err(BadInput(format!(
            "{}: {} data rows; need at least 2 (and one full shaft revolution)",
            path.display(),
            time.len()
        ))
        .into());
    }
    let dt = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(BadInput(format!("{}: time must increase", path.display())).into());
    }
    if let Some(i) = time
        .windows(2)
        .position(|w| ((w[1] - w[0]) / dt - 1.0).abs() > UNIFORM_STEP_TOLERANCE)
    {
        return Err(BadInput(format!(
            "{}: time step {} s at t = {} s differs from the mean step {dt} s by more than {} %; \
             the analysis needs uniform sampling (resample the record first)",
            path.display(),
            time[i + 1] - time[i],
            time[i],
            100.0 * UNIFORM_STEP_TOLERANCE
        ))
        .into());
    }
    Ok(dt)
}

fn write_json(path: &Path, summary: &Summary) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(summary)?;
    fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
}

fn write_csv(path: &Path, s: &Summary) -> anyhow::Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    let named = s.indicators.named_values();
    let mut header = vec!["channel", "shaft", "drive", "teeth", "revolutions"];
    header.extend(named.iter().map(|(n, _)| *n));
    w.write_record(&header)?;
    let shaft = shaft_name(s.shaft);
    let mut row = vec![
        s.channel.clone(),
        shaft.to_string(),
        s.drive.map_or(String::new(), |d| d.to_string()),
        s.teeth.to_string(),
        s.revolutions.to_string(),
    ];
    row.extend(named.iter().map(|(_, v)| format!("{v:e}")));
    w.write_record(&row)?;
    w.flush()?;
    Ok(())
}

/// `indicators_units.csv`: `column, unit, description` of every column of `indicators.csv`.
fn write_units_csv(path: &Path, signal_unit: &str) -> anyhow::Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    w.write_record(["column", "unit", "description"])?;
    for row in [
        ["channel", "-", "analysed channel"],
        ["shaft", "-", "tachometer shaft: pinion or gear"],
        ["drive", "-", "drive unit of the tachometer"],
        ["teeth", "-", "teeth on the shaft's gear: the mesh order"],
        [
            "revolutions",
            "-",
            "shaft revolutions in the synchronous average",
        ],
    ] {
        w.write_record(row)?;
    }
    for row in locogear::signal::indicators::indicator_unit_rows(signal_unit) {
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

fn write_plots(dir: &Path, s: &Summary, a: &Analysis) -> anyhow::Result<()> {
    let deg: Vec<f64> = (0..a.asa.points_per_rev)
        .map(|j| a.asa.angle_rad(j).to_degrees())
        .collect();
    let unit = if s.unit.is_empty() { "-" } else { &s.unit };
    let shaft = format!("{:?}", s.shaft).to_lowercase();
    let x_label = format!("{shaft} angle [deg]");
    let y_label = format!("{} [{unit}]", s.channel);
    let asa = Panel::new(
        format!("Synchronous average, {} revolutions", s.revolutions),
        &x_label,
        &y_label,
    )
    .with(Series::from_xy("average", &deg, &a.asa.average))
    .with(Series::from_xy("regular", &deg, &a.derived.regular));
    save_png(&dir.join("asa.png"), &[asa], 1200, 450)?;
    let diff = Panel::new("Difference and residual signals", &x_label, &y_label)
        .with(Series::from_xy("residual", &deg, &a.derived.residual))
        .with(Series::from_xy("difference", &deg, &a.derived.difference));
    save_png(&dir.join("difference.png"), &[diff], 1200, 450)?;
    // Stems: each order drawn as a narrow spike from zero (exactly vertical segments vanish in
    // the bitmap backend's thick-line drawing), up to one mesh harmonic beyond the last regular one.
    let last_order = (a.orders.mesh.last().copied().unwrap_or(s.teeth) + s.teeth)
        .min(a.order_amplitudes.len() - 1);
    let stems: Vec<(f64, f64)> = a.order_amplitudes[..=last_order]
        .iter()
        .enumerate()
        .skip(1)
        .flat_map(|(k, &amp)| {
            let k = k as f64;
            [(k - 0.2, 0.0), (k, amp), (k + 0.2, 0.0)]
        })
        .collect();
    let spectrum = Panel::new(
        format!("Order spectrum of the average (mesh order {})", s.teeth),
        format!("{shaft} order [-]"),
        format!("amplitude [{unit}]"),
    )
    .with(Series::new("amplitude", stems));
    save_png(&dir.join("order_spectrum.png"), &[spectrum], 1200, 450)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_cells_split_into_name_and_unit() {
        assert_eq!(
            split_header(" motor[1].acc_z [m/s2] "),
            ("motor[1].acc_z".into(), "m/s2".into())
        );
        assert_eq!(split_header("time [s]"), ("time".into(), "s".into()));
        assert_eq!(
            split_header("drive[2].dte"),
            ("drive[2].dte".into(), String::new())
        );
    }
}
