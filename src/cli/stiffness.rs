//! `locogear stiffness`: time-varying mesh stiffness of the healthy and the cracked pair.
//!
//! Without `--config` it runs on the embedded reference gear (docs/model.md section 3) with a demo crack of
//! [`DEMO_CRACK_DEPTH_MM`] mm at 45 deg, through the whole face width (uniform), on pinion tooth 0.
//! With `--config FILE.toml` the file is authoritative (omitted keys take the library defaults,
//! i.e. no crack unless `[crack] depth_mm` is given). Flags override either.

use std::path::{Path, PathBuf};

use anyhow::Context;
use locogear::gear::{CrackParams, CrackProfile, GearPairParams, TableParams, TvmsTable};
use locogear::plot::{Panel, Series, save_png};
use serde::{Deserialize, Serialize};

use super::BadInput;

/// Crack depth [mm] of the demo run (no `--config`): about 40 % of the admissible depth of the
/// reference pinion at 45 deg (12.7 mm), a well developed but not yet critical crack.
pub const DEMO_CRACK_DEPTH_MM: f64 = 5.0;

/// Contents of a `locogear stiffness --config` file (see examples/stiffness.toml).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StiffnessConfig {
    /// The gear pair (defaults: the reference traction gear).
    pub gear: GearPairParams,
    /// The pinion root crack (default: none).
    pub crack: CrackParams,
    /// Table resolution.
    pub table: TableParams,
}

/// Output format of the summary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Human-readable lines with units.
    Text,
    /// One JSON object (stiffness in N/m).
    Json,
}

/// Arguments of `locogear stiffness`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// TOML configuration ([gear], [crack], [table]); without it: reference gear + 5 mm demo crack.
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,
    /// Crack depth q0 at the deepest face [mm] (0 = healthy).
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    pub crack_depth: Option<f64>,
    /// Crack angle nu to the tooth centre line [deg].
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub crack_angle: Option<f64>,
    /// Cracked length along the face width [% of the face width].
    #[arg(long, value_name = "PCT", allow_hyphen_values = true)]
    pub crack_length: Option<f64>,
    /// Depth profile along the face width: uniform, parabolic or linear.
    #[arg(long, value_name = "PROFILE")]
    pub crack_profile: Option<CrackProfile>,
    /// Index of the cracked pinion tooth (0 engages at pinion angle 0).
    #[arg(long, value_name = "N")]
    pub crack_tooth: Option<usize>,
    /// Strips across the face width (1 to 10000).
    #[arg(long, value_name = "N")]
    pub slices: Option<usize>,
    /// Table points per mesh period (64 to 100000, and pinion teeth x points at most 10000000;
    /// 64 keeps the mean stiffness within 1 % of the converged table).
    #[arg(long, value_name = "N")]
    pub points: Option<usize>,
    /// Write the table as CSV: pinion angle, healthy and cracked stiffness, pairs in contact.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Draw healthy vs cracked TVMS (cracked tooth's engagement and whole revolution) as PNG.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Summary format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// The summary printed by the command (JSON keys as documented in the README).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Transverse contact ratio.
    pub contact_ratio: f64,
    /// Healthy mean stiffness over the revolution [N/m].
    pub healthy_mean: f64,
    /// Healthy minimum [N/m].
    pub healthy_min: f64,
    /// Healthy maximum [N/m].
    pub healthy_max: f64,
    /// Cracked mean over the revolution [N/m].
    pub cracked_mean: f64,
    /// Cracked minimum [N/m].
    pub cracked_min: f64,
    /// Cracked maximum [N/m].
    pub cracked_max: f64,
    /// Reduction of the mean over the cracked tooth's single-contact zone [%].
    pub reduction_single_contact_pct: f64,
    /// Reduction of the mean over the revolution [%].
    pub reduction_mean_pct: f64,
}

impl Summary {
    /// Compares the cracked table with the healthy one.
    pub fn new(healthy: &TvmsTable, cracked: &TvmsTable) -> Self {
        let zone = cracked.cracked_tooth_single_contact();
        let reduction = |h: f64, c: f64| 100.0 * (1.0 - c / h);
        Self {
            contact_ratio: cracked.geometry().contact_ratio,
            healthy_mean: healthy.mean(),
            healthy_min: healthy.min(),
            healthy_max: healthy.max(),
            cracked_mean: cracked.mean(),
            cracked_min: cracked.min(),
            cracked_max: cracked.max(),
            reduction_single_contact_pct: reduction(
                healthy.mean_over(zone),
                cracked.mean_over(zone),
            ),
            reduction_mean_pct: reduction(healthy.mean(), cracked.mean()),
        }
    }

    fn print_text(&self, config: &StiffnessConfig) {
        let c = &config.crack;
        println!(
            "gear pair z1/z2 = {}/{}, m = {} mm, face {} mm",
            config.gear.pinion_teeth,
            config.gear.gear_teeth,
            config.gear.module_mm,
            config.gear.face_width_mm
        );
        println!(
            "crack: depth {} mm, angle {} deg, length {} %, {:?}, tooth {}, {} slices",
            c.depth_mm, c.angle_deg, c.length_pct, c.profile, c.tooth, config.table.slices
        );
        println!("contact ratio                  {:.4}", self.contact_ratio);
        let row = |name: &str, mean: f64, min: f64, max: f64| {
            println!("{name:<8} mean/min/max [N/m]   {mean:.4e} / {min:.4e} / {max:.4e}");
        };
        row(
            "healthy",
            self.healthy_mean,
            self.healthy_min,
            self.healthy_max,
        );
        row(
            "cracked",
            self.cracked_mean,
            self.cracked_min,
            self.cracked_max,
        );
        println!(
            "reduction, single-contact zone {:.3} %",
            self.reduction_single_contact_pct
        );
        println!(
            "reduction, revolution mean     {:.3} %",
            self.reduction_mean_pct
        );
    }
}

fn load_config(args: &Args) -> anyhow::Result<StiffnessConfig> {
    let mut config = match &args.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| BadInput(format!("cannot read config {}: {e}", path.display())))?;
            toml::from_str(&text).with_context(|| format!("in config {}", path.display()))?
        }
        None => StiffnessConfig {
            crack: CrackParams {
                depth_mm: DEMO_CRACK_DEPTH_MM,
                ..CrackParams::default()
            },
            ..StiffnessConfig::default()
        },
    };
    let c = &mut config.crack;
    c.depth_mm = args.crack_depth.unwrap_or(c.depth_mm);
    c.angle_deg = args.crack_angle.unwrap_or(c.angle_deg);
    c.length_pct = args.crack_length.unwrap_or(c.length_pct);
    c.profile = args.crack_profile.unwrap_or(c.profile);
    c.tooth = args.crack_tooth.unwrap_or(c.tooth);
    let t = &mut config.table;
    t.slices = args.slices.unwrap_or(t.slices);
    t.points_per_mesh = args.points.unwrap_or(t.points_per_mesh);
    Ok(config)
}

/// Columns of `stiffness --out`: one row per table point, the healthy and the cracked table side
/// by side (same angles), numbers as their shortest round-trip text.
pub const CSV_COLUMNS: [&str; 4] = [
    "pinion_angle [rad]",
    "healthy_stiffness [N/m]",
    "cracked_stiffness [N/m]",
    "pairs_in_contact [-]",
];

fn write_csv(path: &Path, healthy: &TvmsTable, cracked: &TvmsTable) -> anyhow::Result<()> {
    use locogear::simulate::channels::number_text;
    let mut w = csv::Writer::from_path(path)
        .with_context(|| format!("cannot create {}", path.display()))?;
    w.write_record(CSV_COLUMNS)?;
    for (i, ((k_h, k_c), pairs)) in healthy
        .values()
        .iter()
        .zip(cracked.values())
        .zip(cracked.pairs_at_points())
        .enumerate()
    {
        w.write_record([
            number_text(cracked.angle(i)),
            number_text(*k_h),
            number_text(*k_c),
            pairs.to_string(),
        ])?;
    }
    w.flush()?;
    Ok(())
}

fn series_deg(label: &str, table: &TvmsTable, from_rad: f64, to_rad: f64) -> Series {
    let n = table.values().len();
    let step = table.mesh_period_rad() / table.points_per_mesh() as f64;
    let first = (from_rad / step).floor() as i64;
    let last = (to_rad / step).ceil() as i64;
    let points = (first..=last)
        .map(|i| {
            let theta = i as f64 * step;
            let k = table.values()[i.rem_euclid(n as i64) as usize];
            (theta.to_degrees(), k)
        })
        .collect();
    Series::new(label, points)
}

fn write_plot(path: &Path, healthy: &TvmsTable, cracked: &TvmsTable) -> anyhow::Result<()> {
    let eng = cracked.cracked_tooth_engagement();
    let margin = 0.5 * cracked.mesh_period_rad();
    let (a, b) = (eng.start_rad - margin, eng.end_rad + margin);
    let y = "mesh stiffness [N/m]";
    let x = "pinion angle [deg]";
    let tau = std::f64::consts::TAU;
    let zoom = Panel::new(
        format!("cracked tooth {} engagement", cracked.cracked_tooth()),
        x,
        y,
    )
    .with(series_deg("healthy", healthy, a, b))
    .with(series_deg("cracked", cracked, a, b));
    let whole = Panel::new("one pinion revolution", x, y)
        .with(series_deg("healthy", healthy, 0.0, tau))
        .with(series_deg("cracked", cracked, 0.0, tau));
    save_png(path, &[zoom, whole], 1200, 450)?;
    Ok(())
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let config = load_config(&args)?;
    let cracked = TvmsTable::build(&config.gear, &config.crack, &config.table)?;
    let healthy = TvmsTable::healthy(&config.gear, &config.table)?;
    let summary = Summary::new(&healthy, &cracked);
    match args.format {
        Format::Text => summary.print_text(&config),
        Format::Json => println!("{}", serde_json::to_string_pretty(&summary)?),
    }
    let text = args.format == Format::Text;
    if let Some(path) = &args.out {
        write_csv(path, &healthy, &cracked)?;
        if text {
            println!("wrote {}", path.display());
        }
    }
    if let Some(path) = &args.plot {
        write_plot(path, &healthy, &cracked)?;
        if text {
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
