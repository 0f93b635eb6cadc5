//! The outputs of a replicated study: `detection.csv`, `roc_<channel>.png`,
//! `spread_<channel>.png` (each indicator's replica mean and spread band against crack size,
//! with its threshold) and the detection section appended to `report.md`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::report::{PAPER_INDICATOR, display_name};
use super::{OutputError, channel_slug};
use crate::plot::{Panel, Series, save_png};
use crate::study::detection::{DETECTABLE_PD, IndicatorDetection, roc_curve};
use crate::study::ranking::most_sensitive;
use crate::study::{CrackGrowth, ReplicatedStudy};

/// The indicators of the figures and of the closing summary (the paper's four).
pub(crate) const MAIN_INDICATORS: [&str; 4] = ["fm4", "m6a", "m8a", "na4"];

/// Writes every replica output into `dir`, appends the detection section to `dir/report.md`
/// and returns the files written.
pub fn write_detection(study: &ReplicatedStudy, dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
    let mut files = vec![write_csv(study, &dir.join("detection.csv"))?];
    for channel in &study.config.channels {
        let slug = channel_slug(channel);
        let roc = dir.join(format!("roc_{slug}.png"));
        save_png(&roc, &roc_panels(study, channel), 1000, 330)?;
        files.push(roc);
        let spread = dir.join(format!("spread_{slug}.png"));
        save_png(&spread, &spread_panels(study, channel), 1000, 330)?;
        files.push(spread);
    }
    let report = dir.join("report.md");
    let mut text = std::fs::read_to_string(&report).unwrap_or_default();
    text.push_str(&render_section(study));
    std::fs::write(&report, text).map_err(|e| OutputError::io(&report, e))?;
    Ok(files)
}

/// The size the study varies of case `c` \[%\].
fn size(study: &ReplicatedStudy, c: usize) -> f64 {
    study.cases()[c].size_pct(study.config.growth)
}

fn size_label(growth: CrackGrowth) -> &'static str {
    match growth {
        CrackGrowth::Depth => "crack depth [% of the limit h_c / sin(nu)]",
        CrackGrowth::Width => "crack length [% of the face width]",
    }
}

/// `detection.csv`: one row per channel and indicator.
fn write_csv(study: &ReplicatedStudy, path: &Path) -> Result<PathBuf, OutputError> {
    let mut w = csv::Writer::from_path(path).map_err(|e| OutputError::csv(path, e))?;
    let n = study.cases().len();
    let mut header: Vec<String> = [
        "channel",
        "indicator",
        "replicas",
        "false_alarm_probability",
        "direction",
        "healthy_mean",
        "healthy_sd",
        "threshold",
        "threshold_se",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for prefix in ["mean", "sd", "pd", "pd_empirical", "auc"] {
        header.extend((1..n).map(|c| format!("{prefix} [{:.1} %]", size(study, c))));
    }
    header.extend(
        [
            "smallest_detectable_depth [mm]",
            "smallest_detectable_depth [% of limit]",
            "smallest_detectable_length [% of face width]",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    w.write_record(&header)
        .map_err(|e| OutputError::csv(path, e))?;
    for d in &study.detection {
        let mut row = vec![
            d.channel.clone(),
            d.indicator.to_string(),
            study.config.detection.replicas.to_string(),
            study.config.detection.false_alarm_probability.to_string(),
            d.threshold.direction.to_string(),
            d.threshold.healthy_mean.to_string(),
            d.threshold.healthy_sd.to_string(),
            d.threshold.value.to_string(),
            d.threshold.standard_error.to_string(),
        ];
        for v in [&d.mean, &d.sd, &d.pd, &d.pd_empirical, &d.auc] {
            row.extend(v[1..].iter().map(|x| x.to_string()));
        }
        match d.smallest_case {
            Some(c) => {
                let case = &study.cases()[c];
                row.push(case.depth_mm.to_string());
                row.push(case.depth_pct.to_string());
                row.push(case.length_pct.to_string());
            }
            None => row.extend(["".to_string(), "".to_string(), "".to_string()]),
        }
        w.write_record(&row)
            .map_err(|e| OutputError::csv(path, e))?;
    }
    w.flush().map_err(|e| OutputError::io(path, e))?;
    Ok(path.to_path_buf())
}

/// The indicator values of every replica of case `c`.
fn replica_values(study: &ReplicatedStudy, channel: &str, indicator: &str, c: usize) -> Vec<f64> {
    study
        .replicas
        .iter()
        .filter_map(|s| {
            s.results[c]
                .channels
                .iter()
                .find(|ch| ch.channel == channel)
                .and_then(|ch| {
                    ch.indicators
                        .named_values()
                        .into_iter()
                        .find(|(n, _)| *n == indicator)
                        .map(|(_, v)| v)
                })
        })
        .collect()
}

/// One panel per main indicator: the empirical ROC of every crack case against the healthy one.
fn roc_panels(study: &ReplicatedStudy, channel: &str) -> Vec<Panel> {
    MAIN_INDICATORS
        .iter()
        .filter_map(|&ind| {
            let d = study.find(channel, ind)?;
            let healthy = replica_values(study, channel, ind, 0);
            let mut p = Panel::new(
                format!(
                    "{channel}: ROC of {} ({} replicas per case)",
                    display_name(ind),
                    study.config.detection.replicas
                ),
                "false-alarm probability [-]",
                "detection probability [-]",
            );
            for c in 1..study.cases().len() {
                let cracked = replica_values(study, channel, ind, c);
                p.series.push(Series::new(
                    format!("{:.0} %, AUC {:.2}", size(study, c), d.auc[c]),
                    roc_curve(&healthy, &cracked, d.threshold.direction),
                ));
            }
            p.series
                .push(Series::new("chance", vec![(0.0, 0.0), (1.0, 1.0)]));
            Some(p)
        })
        .collect()
}

/// One panel per main indicator: replica mean, the band mean +- one standard deviation (its
/// outline), the threshold.
fn spread_panels(study: &ReplicatedStudy, channel: &str) -> Vec<Panel> {
    let sizes: Vec<f64> = (0..study.cases().len()).map(|c| size(study, c)).collect();
    MAIN_INDICATORS
        .iter()
        .filter_map(|&ind| {
            let d = study.find(channel, ind)?;
            let mut band: Vec<(f64, f64)> = sizes
                .iter()
                .zip(d.mean.iter().zip(&d.sd))
                .map(|(&x, (m, s))| (x, m + s))
                .collect();
            band.extend(
                sizes
                    .iter()
                    .zip(d.mean.iter().zip(&d.sd))
                    .rev()
                    .map(|(&x, (m, s))| (x, m - s)),
            );
            if let Some(&p0) = band.first() {
                band.push(p0);
            }
            let mut p = Panel::new(
                format!(
                    "{channel}: {} over {} replicas",
                    display_name(ind),
                    study.config.detection.replicas
                ),
                size_label(study.config.growth),
                format!("{} [-]", display_name(ind)),
            )
            .with(Series::from_xy("replica mean", &sizes, &d.mean).with_markers())
            .with(Series::new("mean +- 1 sd (band outline)", band));
            if d.threshold.value.is_finite() {
                let last = sizes.last().copied().unwrap_or(0.0);
                p.series.push(Series::new(
                    format!(
                        "threshold (Pfa {} %)",
                        100.0 * study.config.detection.false_alarm_probability
                    ),
                    vec![(0.0, d.threshold.value), (last, d.threshold.value)],
                ));
            }
            Some(p)
        })
        .collect()
}

/// Smallest detectable crack of `d` as text.
pub(crate) fn smallest_text(study: &ReplicatedStudy, d: &IndicatorDetection) -> String {
    match d.smallest_case {
        Some(c) => {
            let case = &study.cases()[c];
            match study.config.growth {
                CrackGrowth::Depth => format!(
                    "{:.2} mm ({:.0} % of the limit)",
                    case.depth_mm, case.depth_pct
                ),
                CrackGrowth::Width => format!(
                    "{:.0} % of the face width at {:.2} mm",
                    case.length_pct, case.depth_mm
                ),
            }
        }
        None => "not detected".to_string(),
    }
}

/// Sort key: smallest detectable case first, undetected last by largest-crack AUC.
fn detect_key(d: &IndicatorDetection) -> (usize, f64) {
    (
        d.smallest_case.unwrap_or(usize::MAX),
        -d.auc.last().copied().unwrap_or(0.0),
    )
}

/// Whether the first place of the sensitivity ranking also detects first.
fn verdict(rows: &[&IndicatorDetection], best_sensitive: &str, best_detect: &str) -> String {
    if best_detect == best_sensitive {
        return "the two rankings agree on the first place".to_string();
    }
    let tied = rows.first().and_then(|f| {
        rows.iter()
            .find(|d| display_name(d.indicator) == best_sensitive)
            .map(|d| d.smallest_case == f.smallest_case)
    });
    if tied == Some(true) {
        format!("{best_sensitive} detects the same smallest crack (tied on the case grid)")
    } else {
        format!("they differ: {best_detect} detects a smaller crack than {best_sensitive}")
    }
}

/// The detection section of `report.md`.
pub(crate) fn render_section(study: &ReplicatedStudy) -> String {
    let c = &study.config;
    let mut s = String::new();
    let r = c.detection.replicas;
    let _ = writeln!(s, "\n## Detectability over {r} replicas\n");
    let chain = if c.measurement.is_off() {
        "no measurement chain (the simulated signals, the simulated pinion angle as tachometer)"
            .to_string()
    } else {
        let mut parts = Vec::new();
        if let Some(a) = &c.measurement.accelerometer {
            parts.push(match a.snr_db {
                Some(snr) => format!("accelerometer at {snr} dB SNR"),
                None => format!(
                    "accelerometer noise {} (m/s^2)/sqrt(Hz)",
                    a.noise_density_m_s2_per_sqrt_hz
                ),
            });
        }
        if let Some(d) = &c.measurement.daq {
            parts.push(format!("DAQ {} Hz, {} bits", d.sample_rate_hz, d.bits));
        }
        if let Some(t) = &c.measurement.tachometer {
            parts.push(format!(
                "tachometer {} pulses/rev, {:.1} us jitter",
                t.pulses_per_rev,
                t.jitter_s * 1e6
            ));
        }
        parts.join(", ")
    };
    let profile = match c.base.speed_profile.kind {
        crate::vehicle::SpeedProfileKind::Constant => "constant".to_string(),
        crate::vehicle::SpeedProfileKind::Ramp => {
            format!("ramp by {} %", c.base.speed_profile.change_pct)
        }
        crate::vehicle::SpeedProfileKind::Sine => format!(
            "sine +- {} %, period {} s",
            c.base.speed_profile.change_pct, c.base.speed_profile.period_s
        ),
    };
    let pfa = c.detection.false_alarm_probability;
    let z = crate::study::detection::normal_quantile(1.0 - pfa);
    let se_ratio = if r > 1 {
        (1.0 / r as f64 + z * z / (2.0 * (r - 1) as f64)).sqrt()
    } else {
        f64::NAN
    };
    let _ = writeln!(
        s,
        "Every case ran {r} times with the irregularity and sensor-noise seeds shifted by the \
         replica number; measurement chain: {chain}; speed profile: {profile}. Threshold per \
         indicator and channel: the Gaussian prediction bound `m + d t(R-1, 1-Pfa) s sqrt(1 + \
         1/R)` of the {r} healthy replicas at Pfa = {} %, an exact false-alarm rate for Gaussian \
         healthy values; at R = {r} its standard error is {se_ratio:.2} healthy standard \
         deviations (`detection.csv` column `threshold_se`). Detection probability: Gaussian fit \
         of each case's replicas (the empirical share beside it in `detection.csv`); smallest \
         detectable crack: Pd >= {:.0} % from that case on, resolved to the case grid. Ties are \
         ordered by the AUC at the largest crack. Figures: `roc_<channel>.png`, \
         `spread_<channel>.png`.\n",
        100.0 * pfa,
        100.0 * DETECTABLE_PD
    );
    for channel in &c.channels {
        let mut rows: Vec<&IndicatorDetection> = study
            .detection
            .iter()
            .filter(|d| &d.channel == channel)
            .collect();
        rows.sort_by(|a, b| {
            let (ka, kb) = (detect_key(a), detect_key(b));
            ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
        });
        let sensitive: Vec<&str> = study.replicas[0]
            .trends
            .iter()
            .filter(|t| &t.channel == channel)
            .map(|t| t.indicator)
            .collect();
        let _ = writeln!(s, "### {channel}\n");
        let _ = writeln!(
            s,
            "| detection rank | indicator | smallest detectable crack | AUC at the largest crack | sensitivity rank (replica 0) |\n|---|---|---|---|---|"
        );
        for (i, d) in rows.iter().take(8).enumerate() {
            let srank = sensitive
                .iter()
                .position(|n| *n == d.indicator)
                .map_or("-".to_string(), |p| (p + 1).to_string());
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.2} | {srank} |",
                i + 1,
                display_name(d.indicator),
                smallest_text(study, d),
                d.auc.last().copied().unwrap_or(f64::NAN)
            );
        }
        for ind in MAIN_INDICATORS {
            if rows.iter().take(8).any(|d| d.indicator == ind) {
                continue;
            }
            if let Some(d) = study.find(channel, ind) {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {:.2} | {} |",
                    rows.iter()
                        .position(|x| x.indicator == ind)
                        .map_or(0, |p| p + 1),
                    display_name(ind),
                    smallest_text(study, d),
                    d.auc.last().copied().unwrap_or(f64::NAN),
                    sensitive
                        .iter()
                        .position(|n| *n == ind)
                        .map_or(0, |p| p + 1)
                );
            }
        }
        let best_sensitive = most_sensitive(&study.replicas[0].trends, channel)
            .map(|t| display_name(t.indicator))
            .unwrap_or_default();
        let best_detect = rows
            .first()
            .map(|d| display_name(d.indicator))
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "\nMost sensitive (ratio largest crack / healthy, one seed): {best_sensitive}; earliest \
             detection at Pfa {} %: {best_detect}; the paper: {}; {}.\n",
            100.0 * c.detection.false_alarm_probability,
            display_name(PAPER_INDICATOR),
            verdict(&rows, &best_sensitive, &best_detect)
        );
    }
    let _ = writeln!(
        s,
        "Where and why the rankings differ: the sensitivity ratio divides the largest crack's \
         value by one healthy value of one seed, so it rewards the highest moments (M8A raises \
         the normalised difference signal to the eighth power: one impulse per revolution \
         multiplies it most) and ignores how much that healthy value scatters. The detection \
         ranking measures the change against the scatter of the healthy replicas at a fixed \
         false-alarm rate: an indicator with a modest ratio but a tight healthy spread (a \
         spectral statistic, the energy ratio) can cross its threshold at a smaller crack, and \
         the eighth power that makes M8A's ratio large also spreads its healthy values under \
         noise. Indicators detected at the same case are tied by the case grid; a finer grid \
         or more replicas separate them.\n"
    );
    s
}
