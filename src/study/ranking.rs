//! Evolution of every indicator against crack size, normalised by its healthy value, and the
//! ranking by sensitivity.
//!
//! Sensitivity of an indicator on a channel:
//! - ratio `R = I(largest crack) / I(healthy)`, and its log size `S = |ln |R||` (a halving counts
//!   as much as a doubling);
//! - monotonicity: Spearman's rank correlation `rho` between crack size and the indicator over all
//!   cases (Spearman 1904; ties get their mean rank), +1 for a strictly increasing trend, -1 for a
//!   strictly decreasing one.
//!
//! An indicator's trend counts as monotone when `|rho| >= MONOTONE_RHO`. The ranking lists the
//! monotone indicators first, each group by `S` descending; the most sensitive indicator of a
//! channel is the first row (Chen, Zhai & Wang 2019 rank the same way: the largest, steady change
//! along the propagation).

use serde::Serialize;

use super::case::CaseResult;
use super::config::CrackGrowth;

/// Smallest `|rho|` of a monotone trend: 0.8 admits one swapped neighbour pair among 6 or more
/// cases and demands a perfect order for 3 to 5 cases.
pub(crate) const MONOTONE_RHO: f64 = 0.8;

/// One indicator of one channel across the cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IndicatorTrend {
    /// Channel name.
    pub channel: String,
    /// Indicator name (as in [`crate::signal::Indicators::named_values`]).
    pub indicator: &'static str,
    /// Crack size of every case \[% of the depth limit (D) or of the face width (W)\].
    pub size_pct: Vec<f64>,
    /// The indicator in every case.
    pub values: Vec<f64>,
    /// `values / values[0]` (the healthy case).
    pub normalised: Vec<f64>,
    /// `R`: largest crack over healthy.
    pub ratio: f64,
    /// `S = |ln |R||`; NaN when R is zero or not finite.
    pub log_sensitivity: f64,
    /// Spearman rank correlation with crack size.
    pub spearman: f64,
    /// `|rho| >= MONOTONE_RHO`.
    pub monotone: bool,
}

/// The trends of every indicator of every channel, channels in study order, each channel's
/// indicators ranked (see the module docs). `results` are the cases in index order.
pub(crate) fn rank(results: &[CaseResult], growth: CrackGrowth) -> Vec<IndicatorTrend> {
    let Some(first) = results.first() else {
        return Vec::new();
    };
    let sizes: Vec<f64> = results.iter().map(|r| r.case.size_pct(growth)).collect();
    let mut out = Vec::new();
    for (c, ch) in first.channels.iter().enumerate() {
        let names = ch.indicators.named_values();
        let mut trends: Vec<IndicatorTrend> = names
            .iter()
            .enumerate()
            .map(|(i, (name, _))| {
                let values: Vec<f64> = results
                    .iter()
                    .map(|r| r.channels[c].indicators.named_values()[i].1)
                    .collect();
                trend(&ch.channel, name, &sizes, values)
            })
            .collect();
        trends.sort_by(|a, b| {
            b.monotone
                .cmp(&a.monotone)
                .then(nan_last(b.log_sensitivity).total_cmp(&nan_last(a.log_sensitivity)))
        });
        out.extend(trends);
    }
    out
}

/// NaN sorts below every number.
fn nan_last(x: f64) -> f64 {
    if x.is_nan() { f64::NEG_INFINITY } else { x }
}

/// The trend of one indicator.
fn trend(
    channel: &str,
    indicator: &'static str,
    sizes: &[f64],
    values: Vec<f64>,
) -> IndicatorTrend {
    let healthy = values[0];
    let normalised: Vec<f64> = values.iter().map(|v| v / healthy).collect();
    let ratio = *normalised.last().unwrap_or(&f64::NAN);
    let log_sensitivity = if ratio.is_finite() && ratio != 0.0 {
        ratio.abs().ln().abs()
    } else {
        f64::NAN
    };
    let spearman = spearman(sizes, &values);
    IndicatorTrend {
        channel: channel.to_string(),
        indicator,
        size_pct: sizes.to_vec(),
        values,
        normalised,
        ratio,
        log_sensitivity,
        spearman,
        monotone: spearman.abs() >= MONOTONE_RHO,
    }
}

/// The most sensitive indicator of `channel`: the first row of its ranking, if any row has a
/// finite sensitivity.
pub(crate) fn most_sensitive<'a>(
    trends: &'a [IndicatorTrend],
    channel: &str,
) -> Option<&'a IndicatorTrend> {
    trends
        .iter()
        .find(|t| t.channel == channel && t.log_sensitivity.is_finite())
}

/// Probability that `|rho| >= rho_min` arises by chance for `n` cases when the indicator has no
/// trend (its ranks a random permutation, no ties): the two-sided p-value of Spearman's rho from
/// its exact permutation distribution, `rho = 1 - 6 D / (n (n^2 - 1))` with `D = sum d_i^2`,
/// counted over all `n!` rank orders for `n <= 10` (Kendall, *Rank Correlation Methods*, 1948,
/// ch. 4; Zar, "Significance testing of the Spearman rank correlation coefficient", J. Am. Stat.
/// Assoc. 67 (1972) 578-580), and for larger `n` the normal approximation
/// `2 (1 - Phi(rho_min sqrt(n - 1)))`. At 3 cases a perfect order (`rho = 1`) comes by chance
/// with probability 1/3 and `|rho| >= 0.8` is the same event; at 5 cases `rho = 1` has
/// `p = 2/120 = 0.017`, `|rho| >= 0.8` has `p = 16/120 = 0.13`.
pub(crate) fn chance_probability(n: usize, rho_min: f64) -> f64 {
    if n < 2 || rho_min <= 0.0 {
        return 1.0;
    }
    let nf = n as f64;
    if n > 10 {
        return 2.0 * (1.0 - super::detection::normal_cdf(rho_min * (nf - 1.0).sqrt()));
    }
    // rho >= r  <=>  D <= (1 - r) n (n^2 - 1) / 6; the distribution is symmetric about 0, so
    // P(|rho| >= r) = 2 P(rho >= r) for r > 0.
    let low = ((1.0 - rho_min) * nf * (nf * nf - 1.0) / 6.0 + 1e-9).floor() as i64;
    fn count(n: usize, pos: usize, used: u32, d: i64, low: i64) -> u64 {
        if d > low {
            return 0;
        }
        if pos == n {
            return 1;
        }
        (0..n)
            .filter(|r| used & (1 << r) == 0)
            .map(|r| {
                let diff = r as i64 - pos as i64;
                count(n, pos + 1, used | (1 << r), d + diff * diff, low)
            })
            .sum()
    }
    let total: f64 = (1..=n).map(|k| k as f64).product();
    (2.0 * count(n, 0, 0, 0, low) as f64 / total).min(1.0)
}

/// Spearman's rank correlation: Pearson's correlation of the (mean-tied) ranks. NaN when either
/// side is constant or any value is NaN.
pub(crate) fn spearman(x: &[f64], y: &[f64]) -> f64 {
    if x.len() != y.len() || x.len() < 2 || x.iter().chain(y).any(|v| v.is_nan()) {
        return f64::NAN;
    }
    pearson(&ranks(x), &ranks(y))
}

/// Ranks 1..=n, ties sharing their mean rank.
fn ranks(x: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..x.len()).collect();
    order.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
    let mut r = vec![0.0; x.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && x[order[j + 1]] == x[order[i]] {
            j += 1;
        }
        let mean_rank = (i + j) as f64 / 2.0 + 1.0;
        for &k in &order[i..=j] {
            r[k] = mean_rank;
        }
        i = j + 1;
    }
    r
}

/// Pearson's correlation coefficient; NaN when either side is constant.
fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    if sxx == 0.0 || syy == 0.0 {
        return f64::NAN;
    }
    sxy / (sxx * syy).sqrt()
}
