//! The files of a study: `indicators.csv`, `ranking.csv`, the PNG figures and `report.md`.
//!
//! - [`tables`]: the two CSV files;
//! - [`figures`]: TVMS of every case, order spectra healthy against the largest crack, the
//!   normalised indicator trends;
//! - [`report`]: the Markdown report that ties them together;
//! - [`detection`]: `detection.csv`, ROC and spread figures, the report's detectability section.

pub mod detection;
pub mod figures;
pub mod report;
pub mod tables;

use std::path::{Path, PathBuf};

use super::ranking::most_sensitive;
use super::{ReplicatedStudy, StudyResult};
use crate::plot::PlotError;
use detection::{MAIN_INDICATORS, smallest_text};
use report::display_name;

/// Why a study output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file could not be created or written (the source says why).
    #[error("cannot write {path}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The CSV writer failed (the source says why).
    #[error("cannot write {path}")]
    Csv {
        /// The file.
        path: String,
        /// The CSV error.
        source: csv::Error,
    },
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

impl OutputError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.display().to_string(),
            source,
        }
    }

    pub(crate) fn csv(path: &Path, source: csv::Error) -> Self {
        Self::Csv {
            path: path.display().to_string(),
            source,
        }
    }
}

/// Writes every output of `result` into `dir` (created if needed); returns the files written.
pub fn write_all(result: &StudyResult, dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
    std::fs::create_dir_all(dir).map_err(|e| OutputError::io(dir, e))?;
    let mut files = vec![
        tables::write_indicators(result, &dir.join("indicators.csv"))?,
        tables::write_indicator_units(result, &dir.join("indicators_units.csv"))?,
        tables::write_ranking(result, &dir.join("ranking.csv"))?,
    ];
    let figs = figures::write_figures(result, dir)?;
    files.push(report::write_report(result, &figs, &dir.join("report.md"))?);
    files.extend(figs.all());
    Ok(files)
}

/// A file-name-safe form of a channel name: `motor[1].acc_z` -> `motor1_acc_z`.
pub fn channel_slug(channel: &str) -> String {
    channel
        .chars()
        .filter_map(|c| match c {
            '[' | ']' => None,
            '.' => Some('_'),
            c if c.is_ascii_alphanumeric() || c == '_' => Some(c),
            _ => Some('_'),
        })
        .collect()
}

/// The lines `locogear study` prints after a study whose files are in `dir`: the wall time with
/// the cases, replicas and jobs, the most sensitive indicator per channel (replica 0), with
/// replicas the smallest detectable crack of the paper's indicators, and the files written.
pub fn summary(r: &ReplicatedStudy, dir: &Path) -> String {
    use std::fmt::Write;
    let c = &r.config;
    let mut out = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(
        out,
        "study {}: {} cases x {} replicas x {} s at {} km/h, {} jobs, {} solver: wall time {:.1} s",
        c.growth,
        c.cases,
        c.detection.replicas,
        c.duration_s,
        c.speed_kmh,
        c.jobs,
        c.solver,
        r.wall_s
    );
    for channel in &c.channels {
        if let Some(t) = most_sensitive(&r.replicas[0].trends, channel) {
            let _ = writeln!(
                out,
                "  {channel}: most sensitive {} (largest crack / healthy = {:.3}, rho = {:.2})",
                display_name(t.indicator),
                t.ratio,
                t.spearman
            );
        }
        if c.detection.replicas > 1 {
            let parts: Vec<String> = MAIN_INDICATORS
                .iter()
                .filter_map(|ind| r.find(channel, ind))
                .map(|d| format!("{} {}", display_name(d.indicator), smallest_text(r, d)))
                .collect();
            let _ = writeln!(out, "    smallest detectable crack: {}", parts.join("; "));
        }
    }
    let extra = if c.detection.replicas > 1 {
        ", detection.csv"
    } else {
        ""
    };
    let _ = writeln!(
        out,
        "wrote {}/report.md, indicators.csv, ranking.csv{extra} and the figures",
        dir.display()
    );
    out
}
