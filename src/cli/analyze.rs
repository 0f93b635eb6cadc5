//! `locogear analyze`: angular synchronous average and condition indicators of one channel of a
//! response CSV (header cells `name [unit]`, first column `time [s]`), with the drive's simulated
//! pinion or gear angle as tachometer.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::Context;
use locogear::plot::{Panel, Series, save_png};
use locogear::signal::{Analysis, AnalysisConfig, AsaConfig, DerivedConfig, analyze_angle};
use serde::Serialize;

use super::BadInput;

/// Teeth of the reference pinion and gear (docs/model.md section 3; used when `--teeth` is absent).
const PINION_TEETH: usize = 23;
const GEAR_TEETH: usize = 120;

/// Relative deviation of a time step from the mean step that still counts as uniform sampling
/// (covers time columns printed with a few significant digits).
const UNIFORM_STEP_TOLERANCE: f64 = 0.05;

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
    /// Response CSV written by a simulation (e.g. DIR/responses.csv).
    #[arg(long = "in", value_name = "CSV")]
    pub input: PathBuf,
    /// Channel to analyse, e.g. `motor[1].acc_z` (or an alias: `axlebox[1].acc_z` for
    /// `wheelset[1].acc_z`).
    #[arg(long)]
    pub channel: String,
    /// Shaft whose angle is the tachometer and whose teeth set the mesh order.
    #[arg(long, value_enum, default_value = "pinion")]
    pub shaft: Shaft,
    /// Drive unit K (1..=4) whose angle channel is the tachometer.
    #[arg(long, default_value_t = 1)]
    pub drive: u32,
    /// Teeth on the shaft's gear (default: 23 for the pinion, 120 for the gear; 1 to 1000).
    #[arg(long, value_parser = crate::cli::limits::count_in(1, 1000))]
    pub teeth: Option<usize>,
    /// Angle points per revolution (a power of two, 8 to 65536).
    #[arg(long, default_value_t = locogear::signal::asa::DEFAULT_POINTS_PER_REV)]
    pub points_per_rev: usize,
    /// Output directory (created if needed; every command's default is `<command>-out`).
    #[arg(long, value_name = "DIR", default_value = "analyze-out")]
    pub out: PathBuf,
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    if !(1..=4).contains(&args.drive) {
        return Err(
            locogear::InputError::new("--drive", args.drive, "must be within 1..=4").into(),
        );
    }
    let tacho = format!(
        "drive[{}].{}_angle",
        args.drive,
        match args.shaft {
            Shaft::Pinion => "pinion",
            Shaft::Gear => "gear",
        }
    );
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
    let data = read_channels(&args.input, &args.channel, &tacho)?;
    let analysis = analyze_angle(&data.signal, &data.angle, data.sample_interval_s, &cfg)
        .with_context(|| format!("analysing {} of {}", args.channel, args.input.display()))?;
    fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let summary = Summary {
        input: args.input.display().to_string(),
        channel: args.channel.clone(),
        unit: data.unit.clone(),
        tachometer: tacho,
        shaft: args.shaft,
        drive: args.drive,
        teeth,
        sample_interval_s: data.sample_interval_s,
        revolutions: analysis.asa.revolutions,
        points_per_rev: analysis.asa.points_per_rev,
        mean_shaft_hz: 1.0 / analysis.asa.mean_revolution_s,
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

/// What `indicators.json` holds.
#[derive(Serialize)]
struct Summary {
    input: String,
    channel: String,
    unit: String,
    tachometer: String,
    shaft: Shaft,
    drive: u32,
    teeth: usize,
    sample_interval_s: f64,
    revolutions: usize,
    points_per_rev: usize,
    mean_shaft_hz: f64,
    indicators: locogear::signal::Indicators,
}

/// The two columns of interest and the sampling interval.
struct Channels {
    signal: Vec<f64>,
    angle: Vec<f64>,
    unit: String,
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

fn read_channels(path: &Path, channel: &str, tacho: &str) -> anyhow::Result<Channels> {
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
            "{}: the first column must be `time [s]`, found `{}`",
            path.display(),
            headers.first().map(|(n, _)| n.as_str()).unwrap_or("")
        ))
        .into());
    }
    let column = |name: &str| {
        // The name as written, else the channel it is an alias of (`axlebox[1].acc_z`).
        let canonical = locogear::simulate::channels::canonical_channel_name(name);
        let find = |wanted: &str| headers.iter().position(|(n, _)| n == wanted);
        find(name).or_else(|| find(&canonical)).ok_or_else(|| {
            let available: Vec<&str> = headers[1..].iter().map(|(n, _)| n.as_str()).collect();
            BadInput(format!(
                "{}: no channel `{name}`; available channels: {}",
                path.display(),
                available.join(", ")
            ))
        })
    };
    let (ci, ai) = (column(channel)?, column(tacho)?);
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
        time.push(cell(0)?);
        signal.push(cell(ci)?);
        angle.push(cell(ai)?);
    }
    let sample_interval_s = uniform_step(&time, path)?;
    Ok(Channels {
        signal,
        angle,
        unit: headers[ci].1.clone(),
        sample_interval_s,
    })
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
            "{}: line {}: time step {} s differs from the mean step {dt} s by more than {} %; \
             the analysis needs uniform sampling",
            path.display(),
            i + 3,
            time[i + 1] - time[i],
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
    let shaft = match s.shaft {
        Shaft::Pinion => "pinion",
        Shaft::Gear => "gear",
    };
    let mut row = vec![
        s.channel.clone(),
        shaft.to_string(),
        s.drive.to_string(),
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
