//! `indicators.csv` (one row per case and channel) and `ranking.csv` (one row per channel and
//! indicator).

use std::path::{Path, PathBuf};

use super::OutputError;
use crate::study::StudyResult;

/// Columns of `indicators.csv` before the indicators.
pub(crate) const INDICATOR_KEY_COLUMNS: [&str; 7] = [
    "case",
    "crack_depth [mm]",
    "crack_depth [% of limit]",
    "crack_length [% of face width]",
    "channel",
    "revolutions",
    "shaft_frequency [Hz]",
];

/// Columns of `ranking.csv`.
pub(crate) const RANKING_COLUMNS: [&str; 9] = [
    "channel",
    "rank",
    "indicator",
    "healthy",
    "largest_crack",
    "sensitivity_ratio [-]",
    "log_sensitivity [-]",
    "spearman_rho [-]",
    "monotone",
];

/// Writes `indicators.csv`: the key columns, then every indicator by its name (dimensionless but
/// for `rms` and `peak_to_peak`, in the channel's unit).
pub(crate) fn write_indicators(result: &StudyResult, path: &Path) -> Result<PathBuf, OutputError> {
    let err = |e| OutputError::csv(path, e);
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    let Some(first) = result.results.first().and_then(|r| r.channels.first()) else {
        return Ok(path.to_path_buf());
    };
    let mut header: Vec<&str> = INDICATOR_KEY_COLUMNS.to_vec();
    header.extend(first.indicators.named_values().iter().map(|(n, _)| *n));
    w.write_record(&header).map_err(err)?;
    for r in &result.results {
        for ch in &r.channels {
            let mut row = vec![
                r.case.index.to_string(),
                format!("{:.6}", r.case.depth_mm),
                format!("{:.4}", r.case.depth_pct),
                format!("{:.4}", r.case.length_pct),
                ch.channel.clone(),
                ch.revolutions.to_string(),
                format!("{:.6}", ch.shaft_hz),
            ];
            row.extend(
                ch.indicators
                    .named_values()
                    .iter()
                    .map(|(_, v)| format!("{v:e}")),
            );
            w.write_record(&row).map_err(err)?;
        }
    }
    w.flush().map_err(|e| OutputError::io(path, e))?;
    Ok(path.to_path_buf())
}

/// Meaning of the key columns of `indicators.csv` (their units are in their names).
const INDICATOR_KEY_LEGEND: [(&str, &str, &str); 7] = [
    ("case", "-", "case number, 0 = healthy"),
    (
        "crack_depth [mm]",
        "mm",
        "pinion root crack depth q0 at the deepest face",
    ),
    (
        "crack_depth [% of limit]",
        "%",
        "q0 in % of the depth limit h_c / sin(nu)",
    ),
    (
        "crack_length [% of face width]",
        "%",
        "cracked length along the face width",
    ),
    (
        "channel",
        "-",
        "analysed channel (its unit is in responses.csv)",
    ),
    (
        "revolutions",
        "-",
        "pinion revolutions in the synchronous average",
    ),
    (
        "shaft_frequency [Hz]",
        "Hz",
        "mean pinion rotation frequency",
    ),
];

/// Writes `indicators_units.csv` beside `indicators.csv`: `column, unit, description` for every
/// column (the indicators' units from [`crate::signal::indicators::indicator_legend`], for the
/// channels' common unit, or written as powers of `signal unit` when the channels differ).
pub(crate) fn write_indicator_units(
    result: &StudyResult,
    path: &Path,
) -> Result<PathBuf, OutputError> {
    let err = |e| OutputError::csv(path, e);
    let mut units: Vec<&str> = result
        .results
        .iter()
        .flat_map(|r| r.channels.iter().map(|c| c.unit.as_str()))
        .collect();
    units.sort_unstable();
    units.dedup();
    let unit = if units.len() == 1 { units[0] } else { "" };
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    w.write_record(["column", "unit", "description"])
        .map_err(err)?;
    for (column, unit, text) in INDICATOR_KEY_LEGEND {
        w.write_record([column, unit, text]).map_err(err)?;
    }
    for row in crate::signal::indicators::indicator_unit_rows(unit) {
        w.write_record(&row).map_err(err)?;
    }
    w.flush().map_err(|e| OutputError::io(path, e))?;
    Ok(path.to_path_buf())
}

/// Writes `ranking.csv`: per channel, every indicator in ranking order (see
/// [`crate::study::ranking`]).
pub(crate) fn write_ranking(result: &StudyResult, path: &Path) -> Result<PathBuf, OutputError> {
    let err = |e| OutputError::csv(path, e);
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    w.write_record(RANKING_COLUMNS).map_err(err)?;
    for channel in &result.config.channels {
        for (i, t) in result.channel_trends(channel).enumerate() {
            w.write_record([
                t.channel.clone(),
                (i + 1).to_string(),
                t.indicator.to_string(),
                format!("{:e}", t.values[0]),
                format!("{:e}", t.values.last().copied().unwrap_or(f64::NAN)),
                format!("{:.6}", t.ratio),
                format!("{:.6}", t.log_sensitivity),
                format!("{:.4}", t.spearman),
                t.monotone.to_string(),
            ])
            .map_err(err)?;
        }
    }
    w.flush().map_err(|e| OutputError::io(path, e))?;
    Ok(path.to_path_buf())
}
