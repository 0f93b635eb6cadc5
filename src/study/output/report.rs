//! `report.md`: the scenario and its cases, the figures, the most sensitive indicators per
//! channel, and the comparison with the paper's finding (M8A most sensitive; Chen, Zhai & Wang,
//! MSSP 115 (2019), abstract and conclusions).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::OutputError;
use super::figures::FigureSet;
use crate::study::config::MAX_CASES;
use crate::study::ranking::{IndicatorTrend, MONOTONE_RHO, chance_probability, most_sensitive};
use crate::study::{CrackGrowth, StudyResult};

/// Rows of the per-channel table of the most sensitive indicators.
pub(crate) const TOP_ROWS: usize = 6;

/// Degrees of freedom of the vehicle with its drives, without track (37).
const VEHICLE_DOFS: usize = crate::vehicle::dofs::VEHICLE_DOFS;

/// DOFs of the model that ran the cases (0 without cases).
fn dofs(r: &StudyResult) -> usize {
    r.results.first().map_or(0, |c| c.dofs)
}

/// The paper's most sensitive indicator.
pub(crate) const PAPER_INDICATOR: &str = "m8a";

/// Writes `report.md` next to the figures of `figs`.
pub(crate) fn write_report(
    result: &StudyResult,
    figs: &FigureSet,
    path: &Path,
) -> Result<PathBuf, OutputError> {
    std::fs::write(path, render(result, figs)).map_err(|e| OutputError::io(path, e))?;
    Ok(path.to_path_buf())
}

/// The report's Markdown text.
pub(crate) fn render(result: &StudyResult, figs: &FigureSet) -> String {
    let mut s = String::new();
    header(&mut s, result);
    cases(&mut s, result);
    figures(&mut s, figs);
    sensitivity(&mut s, result);
    paper(&mut s, result);
    s
}

fn header(s: &mut String, r: &StudyResult) {
    let c = &r.config;
    let (name, what) = match c.growth {
        CrackGrowth::Depth => (
            "D (depth)",
            format!(
                "through-width crack (uniform along the face), depth 0 to {} % of its limit \
                 h_c / sin(nu) = {:.3} mm",
                c.max_crack_pct, r.depth_limit_mm
            ),
        ),
        CrackGrowth::Width => (
            "W (width)",
            format!(
                "depth {} % of its limit ({:.3} mm of {:.3} mm) at the starting face, cracked \
                 length 0 to 100 % of the face width, {:?} profile",
                c.width_depth_pct,
                c.width_depth_pct / 100.0 * r.depth_limit_mm,
                r.depth_limit_mm,
                c.width_profile
            )
            .to_lowercase(),
        ),
    };
    let _ = writeln!(s, "# Crack-propagation study, scenario {name}\n");
    let _ = writeln!(
        s,
        "Pinion root crack of drive 1 at {} deg on tooth {}: {what}. {} cases in even steps, case 0 \
         healthy; every case runs the same scenario and irregularity seed, so the crack is the only \
         difference.\n",
        c.base.crack.angle_deg, c.base.crack.tooth, c.cases
    );
    let _ = writeln!(s, "| setting | value |\n|---|---|");
    let rows = [
        (
            "solver",
            match &c.system {
                Some(system) => format!("{} on {}", c.solver, system.display()),
                None => c.solver.to_string(),
            },
        ),
        ("speed", format!("{} km/h (constant)", c.speed_kmh)),
        ("simulated time per case", format!("{} s", c.duration_s)),
        ("transient skipped", format!("{} s", c.transient_s)),
        ("output rate", format!("{} Hz", c.base.sample_rate_hz)),
        (
            "track irregularity",
            format!(
                "American class {}, seed {}",
                c.base.irregularity.class, c.base.irregularity.seed
            ),
        ),
        (
            "tachometer",
            format!("`{}`", crate::study::config::TACHOMETER_CHANNEL),
        ),
        (
            "synchronous average",
            format!("{} points per revolution", c.analysis.asa.points_per_rev),
        ),
        (
            "model",
            format!(
                "{} DOFs ({})",
                dofs(r),
                if dofs(r) <= VEHICLE_DOFS {
                    "vehicle on a rigid track"
                } else {
                    "vehicle and track"
                }
            ),
        ),
        ("jobs (threads)", c.jobs.to_string()),
        ("wall time of the study", format!("{:.1} s", r.wall_s)),
    ];
    for (k, v) in rows {
        let _ = writeln!(s, "| {k} | {v} |");
    }
    s.push('\n');
}

fn cases(s: &mut String, r: &StudyResult) {
    let _ = writeln!(s, "## Cases\n");
    let _ = writeln!(
        s,
        "| case | depth [mm] | depth [% of limit] | length [% of face] | mean TVMS [N/m] | min TVMS [N/m] | revolutions | real-time factor | wall [s] |\n|---|---|---|---|---|---|---|---|---|"
    );
    for c in &r.results {
        let k = &c.tvms.stiffness_n_m;
        let mean = k.iter().sum::<f64>() / k.len().max(1) as f64;
        let min = k.iter().copied().fold(f64::INFINITY, f64::min);
        let revs = c.channels.first().map_or(0, |ch| ch.revolutions);
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.1} | {:.1} | {mean:.4e} | {min:.4e} | {revs} | {:.2} | {:.2} |",
            c.case.index,
            c.case.depth_mm,
            c.case.depth_pct,
            c.case.length_pct,
            c.real_time_factor,
            c.wall_s
        );
    }
    s.push('\n');
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default()
}

fn figures(s: &mut String, f: &FigureSet) {
    let _ = writeln!(s, "## Figures\n");
    let _ = writeln!(
        s,
        "- Mesh stiffness of every case: ![TVMS]({})",
        file_name(&f.tvms)
    );
    for (ch, p) in &f.spectra {
        let _ = writeln!(
            s,
            "- `{ch}`, order spectra healthy against the largest crack: ![spectra]({})",
            file_name(p)
        );
    }
    for (ch, p) in &f.indicators {
        let _ = writeln!(
            s,
            "- `{ch}`, every indicator over its healthy value against crack size: ![indicators]({})",
            file_name(p)
        );
    }
    let _ = writeln!(
        s,
        "\nData: `indicators.csv` (one row per case and channel), `ranking.csv` (every indicator \
         of every channel, ranked).\n"
    );
}

fn sensitivity(s: &mut String, r: &StudyResult) {
    let _ = writeln!(s, "## Most sensitive indicators\n");
    let _ = writeln!(
        s,
        "Sensitivity ratio R = value at the largest crack / healthy value; monotonicity = \
         Spearman's rank correlation rho of the indicator with crack size over all cases. \
         Indicators with |rho| >= {MONOTONE_RHO} (a monotone trend) rank first, each group by \
         |ln |R|| (a halving counts as a doubling).\n"
    );
    let n = r.config.cases;
    let chance = chance_probability(n, MONOTONE_RHO);
    let _ = writeln!(
        s,
        "With {n} cases an indicator without any trend reaches |rho| >= {MONOTONE_RHO} by chance \
         with probability p = {chance:.3} (exact permutation distribution of Spearman's rho), \
         and a perfect order |rho| = 1 with p = {:.3}{}\n",
        chance_probability(n, 1.0),
        if chance > 0.05 {
            format!(
                ": at this case count a monotone ranking alone does not show a trend (p > 0.05); \
                 {} cases bring p below 0.05",
                (n..=MAX_CASES)
                    .find(|&m| chance_probability(m, MONOTONE_RHO) <= 0.05)
                    .unwrap_or(MAX_CASES)
            )
        } else {
            ".".to_string()
        }
    );
    for channel in &r.config.channels {
        let top: Vec<&IndicatorTrend> = r.channel_trends(channel).take(TOP_ROWS).collect();
        let _ = writeln!(s, "### `{channel}`\n");
        match most_sensitive(&r.trends, channel) {
            Some(t) => {
                let _ = writeln!(
                    s,
                    "Most sensitive: **{}** (R = {:.3}, rho = {:.2}).\n",
                    display_name(t.indicator),
                    t.ratio,
                    t.spearman
                );
            }
            None => {
                let _ = writeln!(s, "Most sensitive: none (no finite ratio).\n");
            }
        }
        if let Some(t) = r
            .channel_trends(channel)
            .find(|t| is_spectrum_statistic(t.indicator) && t.log_sensitivity.is_finite())
        {
            let _ = writeln!(
                s,
                "Among the order-spectrum statistics alone (Lei, He & Zi 2008, p12-p24): {} \
                 (R = {:.3}, rho = {:.2}).\n",
                t.indicator, t.ratio, t.spearman
            );
        }
        let _ = writeln!(
            s,
            "| rank | indicator | healthy | largest crack | R | rho |\n|---|---|---|---|---|---|"
        );
        for (i, t) in top.iter().enumerate() {
            let _ = writeln!(
                s,
                "| {} | {} | {:.4e} | {:.4e} | {:.3} | {:.2} |",
                i + 1,
                display_name(t.indicator),
                t.values[0],
                t.values.last().copied().unwrap_or(f64::NAN),
                t.ratio,
                t.spearman
            );
        }
        s.push('\n');
    }
}

fn paper(s: &mut String, r: &StudyResult) {
    let _ = writeln!(s, "## Beside the paper\n");
    let _ = writeln!(
        s,
        "Chen, Zhai & Wang (MSSP 115, 2019) found M8A (printed \"M&A\") the most sensitive of \
         their statistical indicators to the propagation of the tooth root crack.\n"
    );
    for channel in &r.config.channels {
        let best = most_sensitive(&r.trends, channel);
        let pos = r
            .channel_trends(channel)
            .position(|t| t.indicator == PAPER_INDICATOR);
        let m8a = r
            .channel_trends(channel)
            .find(|t| t.indicator == PAPER_INDICATOR);
        let verdict = match (best, m8a, pos) {
            (Some(b), _, _) if b.indicator == PAPER_INDICATOR => {
                "agrees: M8A is the most sensitive".to_string()
            }
            (Some(b), Some(m), Some(p)) => format!(
                "differs: {} leads, M8A ranks {} (R = {:.3}, rho = {:.2})",
                display_name(b.indicator),
                p + 1,
                m.ratio,
                m.spearman
            ),
            _ => "cannot compare (no finite ranking)".to_string(),
        };
        let _ = writeln!(s, "- `{channel}`: {verdict}.");
    }
    let _ = writeln!(
        s,
        "\nWhy the rankings may differ or agree: M8A = N^3 sum d^8 / (sum d^2)^4 weights the \
         largest excursions of the difference signal with the eighth power, FM4 with the fourth \
         and M6A with the sixth, so once the crack's once-per-revolution impulse stands out of the \
         difference signal the three rise together and M8A by far the most: a ranking by the \
         ratio to the healthy value favours it by construction. Where the impulse is buried (the \
         axle box sees the wheel-rail excitation of the irregularity first) the high moments \
         scatter from run to run and a steadier low-order indicator can lead. Differences from \
         the paper: representative parameters (the paper's table is not available); a short run \
         ({} s per case, {} revolutions per average); the model here has {} DOFs{}; and the \
         paper's abstract places its statistical indicators in the frequency domain, while \
         FM4/M6A/M8A here are the classical moments of the difference signal of the synchronous \
         average (Stewart 1977; Martin 1989), next to the order-spectrum statistics of Lei, He & \
         Zi (2008). The comparison is of the ranking, not of the values.",
        r.config.duration_s,
        r.results
            .first()
            .and_then(|c| c.channels.first())
            .map_or(0, |ch| ch.revolutions),
        dofs(r),
        if dofs(r) <= VEHICLE_DOFS {
            " (vehicle on a rigid track; the paper couples Zhai's ballasted track)"
        } else {
            ""
        }
    );
}

/// Whether `indicator` is one of the order-spectrum statistics (the frequency-domain set).
pub(crate) fn is_spectrum_statistic(indicator: &str) -> bool {
    indicator.starts_with("spectrum_")
        || indicator.starts_with("frequency_")
        || indicator == "rms_frequency"
}

/// Indicator name as printed: `m8a` -> `M8A`, `spectrum_kurtosis` stays as is.
pub(crate) fn display_name(indicator: &str) -> String {
    match indicator {
        "fm0" | "fm4" | "m6a" | "m8a" | "na4" | "nb4" | "rms" => indicator.to_uppercase(),
        other => other.to_string(),
    }
}
