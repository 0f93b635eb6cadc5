//! The PNG figures of a study (via [`crate::plot`]):
//! - `tvms.png`: the mesh stiffness of every case over a revolution, and zoomed on the cracked
//!   tooth's engagement;
//! - `spectra_<channel>.png`: order spectrum of the average and of its difference signal, healthy
//!   against the largest crack;
//! - `indicators_<channel>.png`: every indicator normalised by its healthy value against crack
//!   size, in five panels (average statistics, difference-signal moments, record and band
//!   indicators, two panels of order-spectrum statistics).

use std::path::{Path, PathBuf};

use super::{OutputError, channel_slug};
use crate::plot::{Panel, Series, save_png};
use crate::signal::OrderSets;
use crate::study::case::{CaseResult, analysis_config};
use crate::study::ranking::IndicatorTrend;
use crate::study::{CrackGrowth, StudyResult};

/// Figure width \[px\].
const WIDTH: u32 = 1200;
/// Height of one panel \[px\].
const PANEL_HEIGHT: u32 = 420;

/// Indicator panels: title and the indicators drawn in it.
const INDICATOR_PANELS: [(&str, &[&str]); 5] = [
    (
        "Statistics of the synchronous average",
        &["rms", "kurtosis", "crest_factor", "peak_to_peak", "fm0"],
    ),
    ("Difference-signal moments", &["fm4", "m6a", "m8a"]),
    (
        "Record, band and energy indicators",
        &[
            "na4",
            "nb4",
            "energy_ratio",
            "sideband_level_factor",
            "energy_operator_kurtosis",
        ],
    ),
    (
        "Order-spectrum statistics p12-p18",
        &[
            "spectrum_mean",
            "spectrum_variance",
            "spectrum_skewness",
            "spectrum_kurtosis",
            "frequency_center",
            "frequency_std",
            "rms_frequency",
        ],
    ),
    (
        "Order-spectrum statistics p19-p24",
        &[
            "frequency_p19",
            "frequency_p20",
            "frequency_p21",
            "frequency_p22",
            "frequency_p23",
            "frequency_p24",
        ],
    ),
];

/// The figure files written.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct FigureSet {
    /// `tvms.png`.
    pub tvms: PathBuf,
    /// `(channel, spectra_<channel>.png)`.
    pub spectra: Vec<(String, PathBuf)>,
    /// `(channel, indicators_<channel>.png)`.
    pub indicators: Vec<(String, PathBuf)>,
}

impl FigureSet {
    /// Every file.
    pub fn all(&self) -> Vec<PathBuf> {
        let mut v = vec![self.tvms.clone()];
        v.extend(self.spectra.iter().map(|(_, p)| p.clone()));
        v.extend(self.indicators.iter().map(|(_, p)| p.clone()));
        v
    }
}

/// Writes every figure into `dir`.
pub(crate) fn write_figures(result: &StudyResult, dir: &Path) -> Result<FigureSet, OutputError> {
    let tvms = dir.join("tvms.png");
    save_png(&tvms, &tvms_panels(result), WIDTH, PANEL_HEIGHT)?;
    let mut set = FigureSet {
        tvms,
        ..FigureSet::default()
    };
    for (c, channel) in result.config.channels.iter().enumerate() {
        let slug = channel_slug(channel);
        let path = dir.join(format!("spectra_{slug}.png"));
        save_png(&path, &spectrum_panels(result, c), WIDTH, PANEL_HEIGHT)?;
        set.spectra.push((channel.clone(), path));
        let panels = indicator_panels(result, channel);
        if !panels.is_empty() {
            let path = dir.join(format!("indicators_{slug}.png"));
            save_png(&path, &panels, WIDTH, PANEL_HEIGHT)?;
            set.indicators.push((channel.clone(), path));
        }
    }
    Ok(set)
}

/// Legend text of a case.
pub(crate) fn case_label(r: &CaseResult, growth: CrackGrowth) -> String {
    if r.case.is_healthy() {
        return format!("case {}: healthy", r.case.index);
    }
    match growth {
        CrackGrowth::Depth => format!(
            "case {}: q = {:.2} mm ({:.0} %)",
            r.case.index, r.case.depth_mm, r.case.depth_pct
        ),
        CrackGrowth::Width => format!(
            "case {}: L_c = {:.0} % (q0 = {:.2} mm)",
            r.case.index, r.case.length_pct, r.case.depth_mm
        ),
    }
}

/// TVMS over the revolution and around the cracked tooth's engagement (one mesh period either
/// side), angles from the start of that engagement.
fn tvms_panels(result: &StudyResult) -> Vec<Panel> {
    let growth = result.config.growth;
    let mut full = Panel::new(
        "Time-varying mesh stiffness over one pinion revolution",
        "pinion angle [deg]",
        "mesh stiffness [N/m]",
    );
    let mut zoom = Panel::new(
        "Around the cracked tooth's engagement",
        "pinion angle from the cracked tooth's first contact [deg]",
        "mesh stiffness [N/m]",
    );
    for r in &result.results {
        let t = &r.tvms;
        let label = case_label(r, growth);
        let deg: Vec<f64> = t.angle_rad.iter().map(|a| a.to_degrees()).collect();
        full.series
            .push(Series::from_xy(&label, &deg, &t.stiffness_n_m));
        let start = t.cracked_tooth_engagement.start_rad;
        let width = t.cracked_tooth_engagement.end_rad - start;
        let tau = std::f64::consts::TAU;
        let mut pts: Vec<(f64, f64)> = t
            .angle_rad
            .iter()
            .zip(&t.stiffness_n_m)
            .filter_map(|(&a, &k)| {
                let rel = (a - start + t.mesh_period_rad).rem_euclid(tau) - t.mesh_period_rad;
                (rel < width + t.mesh_period_rad).then_some((rel.to_degrees(), k))
            })
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        zoom.series.push(Series::new(label, pts));
    }
    vec![full, zoom]
}

/// Order spectra of channel `c`, healthy against the largest crack, up to the lower of the
/// sampling Nyquist order and half a mesh order past the third mesh harmonic.
fn spectrum_panels(result: &StudyResult, c: usize) -> Vec<Panel> {
    let (Some(healthy), Some(largest)) = (result.results.first(), result.results.last()) else {
        return Vec::new();
    };
    let (h, l) = (&healthy.channels[c], &largest.channels[c]);
    let acfg = analysis_config(&result.config);
    let teeth = acfg.derived.teeth;
    let nyquist = result.config.base.sample_rate_hz / 2.0 / h.shaft_hz;
    let last =
        ((nyquist.floor() as usize).min(3 * teeth + teeth / 2)).min(h.order_amplitudes.len() - 1);
    let removed = OrderSets::new(&acfg.derived, acfg.asa.points_per_rev)
        .map(|s| s.difference_removed())
        .unwrap_or_default();
    let growth = result.config.growth;
    // Amplitudes in dB re the largest healthy order of the plotted range (as vibration analysts
    // read spectra), stems from the floor DB_FLOOR; removed orders are left out.
    let reference = (1..=last)
        .map(|k| h.order_amplitudes[k])
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let stems = |amps: &[f64], skip: &[usize]| -> Vec<(f64, f64)> {
        let db = locogear_db(&amps[..=last], reference);
        (1..=last)
            .filter(|k| !skip.contains(k))
            .flat_map(|k| {
                let x = k as f64;
                [(x - 0.2, DB_FLOOR), (x, db[k]), (x + 0.2, DB_FLOOR)]
            })
            .collect()
    };
    // Markers: the mesh orders k z and their first sidebands k z +- 1 (shaft order 1), as
    // dashed vertical lines (the same marks as `locogear plot`'s spectra in Hz).
    let (mesh_orders, sideband_orders) =
        crate::plot::mesh_marks(teeth as f64, 1.0, 3, 1, last as f64);
    let y_label = "amplitude [dB re largest healthy order]";
    let full = Panel::new(
        format!(
            "{}: order spectrum of the average (mesh order {teeth})",
            h.channel
        ),
        "pinion order [-]",
        y_label,
    )
    .with(Series::new(
        case_label(healthy, growth),
        stems(&h.order_amplitudes, &[]),
    ))
    .with(Series::new(
        case_label(largest, growth),
        stems(&l.order_amplitudes, &[]),
    ))
    .with(Series::vertical_marks("mesh orders k z", &mesh_orders))
    .with(Series::vertical_marks(
        "sidebands k z +- 1",
        &sideband_orders,
    ));
    let diff = Panel::new(
        format!(
            "{}: spectrum of the difference signal (regular orders and first sidebands removed)",
            h.channel
        ),
        "pinion order [-]",
        y_label,
    )
    .with(Series::new(
        case_label(healthy, growth),
        stems(&h.order_amplitudes, &removed),
    ))
    .with(Series::new(
        case_label(largest, growth),
        stems(&l.order_amplitudes, &removed),
    ))
    .with(Series::vertical_marks("mesh orders k z", &mesh_orders))
    .with(Series::vertical_marks(
        "sidebands k z +- 1",
        &sideband_orders,
    ));
    vec![full, diff]
}

/// Order amplitudes in dB re `reference`, floored at [`DB_FLOOR`] ([`crate::plot::amplitude_db`]).
fn locogear_db(amplitudes: &[f64], reference: f64) -> Vec<f64> {
    crate::plot::amplitude_db(amplitudes, reference, DB_FLOOR)
}

/// Lowest level drawn in the spectra \[dB\].
const DB_FLOOR: f64 = -100.0;

/// The normalised trends of `channel`, five panels; series with no finite value are left out.
fn indicator_panels(result: &StudyResult, channel: &str) -> Vec<Panel> {
    let x_label = match result.config.growth {
        CrackGrowth::Depth => "crack depth [% of the limit h_c / sin(nu)]",
        CrackGrowth::Width => "crack length [% of the face width]",
    };
    let trends: Vec<&IndicatorTrend> = result.channel_trends(channel).collect();
    INDICATOR_PANELS
        .iter()
        .filter_map(|(title, names)| {
            let mut panel = Panel::new(
                format!("{channel}: {title}"),
                x_label,
                "indicator / healthy value [-]",
            );
            for name in *names {
                let Some(t) = trends.iter().find(|t| t.indicator == *name) else {
                    continue;
                };
                if t.normalised.iter().any(|v| v.is_finite()) {
                    panel
                        .series
                        .push(Series::from_xy(*name, &t.size_pct, &t.normalised).with_markers());
                }
            }
            (!panel.series.is_empty()).then_some(panel)
        })
        .collect()
}
