//! Detection statistics over replicas: the healthy distribution of every indicator, a threshold
//! at a false-alarm probability, the detection probability of every crack size, the smallest
//! detectable crack and the ROC area.
//!
//! Per indicator and channel, with `R` healthy replicas `x_1..x_R` (mean `m`, sample standard
//! deviation `s`) and the alarm direction `d` (+1 when the indicator grows with the crack, i.e.
//! the largest crack's mean exceeds the healthy mean, else -1):
//!
//! - **threshold** (Gaussian prediction bound): `thr = m + d t_{R-1, 1-Pfa} s sqrt(1 + 1/R)`.
//!   For Gaussian healthy values the probability that a new healthy replica crosses it is
//!   exactly `Pfa` on average over the estimate (the Student-t prediction interval; Hahn &
//!   Meeker, "Statistical intervals", Wiley 1991, section 4.6), so the small-R penalty is in the
//!   threshold, not hidden. Its standard error is `s sqrt(1/R + z^2 / (2 (R - 1)))` (`z` the
//!   normal quantile of `1 - Pfa`; the delta method on `m + z s`). At R = 8 and Pfa = 1 %:
//!   `t = 3.00` instead of `z = 2.33`, standard error 0.96 s. The Gaussian shape itself is an
//!   assumption: with fewer than about 100 / Pfa replicas no order statistic reaches the 1 %
//!   tail.
//! - **detection probability** of a crack case: from the Gaussian fit of its replicas (mean
//!   `m_c`, deviation `s_c`), `Pd = Phi(d (m_c - thr) / s_c)`; the empirical share of replicas
//!   beyond the threshold is reported beside it (at R = 8 it moves in steps of 1/8).
//! - **smallest detectable crack**: the smallest case with `Pd >= 0.9` from which every larger
//!   case also has `Pd >= 0.9`.
//! - **AUC**: the Mann-Whitney estimate `P(d X_crack > d X_healthy)` (ties count half) over all
//!   replica pairs (Hanley & McNeil, Radiology 143 (1982) 29-36).

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Default false-alarm probability of the threshold.
pub(crate) const DEFAULT_FALSE_ALARM_PROBABILITY: f64 = 0.01;

/// Detection probability that makes a crack "detectable".
pub(crate) const DETECTABLE_PD: f64 = 0.9;

/// Replica settings of a study (the `[detection]` table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DetectionConfig {
    /// Replicas per case, differing only in their seeds (irregularity, sensor noise), 1 to 1000.
    /// Default 1 (the library default; `locogear study` runs 8).
    pub replicas: usize,
    /// False-alarm probability of the threshold, in (0, 0.5). Default 0.01.
    pub false_alarm_probability: f64,
}

impl Default for DetectionConfig {
    fn default() -> Self {
        Self {
            replicas: 1,
            false_alarm_probability: DEFAULT_FALSE_ALARM_PROBABILITY,
        }
    }
}

impl DetectionConfig {
    /// Checks the fields.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        if !(1..=1000).contains(&self.replicas) {
            return Err(InputError::new(
                "detection.replicas",
                self.replicas,
                "must be within 1..=1000",
            ));
        }
        let p = self.false_alarm_probability;
        if !(p > 0.0 && p < 0.5) {
            return Err(InputError::new(
                "detection.false_alarm_probability",
                p,
                "must be within (0, 0.5)",
            ));
        }
        Ok(())
    }
}

/// Mean and sample standard deviation (`n - 1` denominator; 0 for one value).
pub(crate) fn mean_sd(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    if x.len() < 2 {
        return (m, 0.0);
    }
    let v = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, v.sqrt())
}

/// Standard normal distribution function `Phi(x) = erfc(-x / sqrt 2) / 2`, with the complementary
/// error function of Numerical Recipes' Chebyshev fit (fractional error < 1.2e-7 everywhere;
/// Press et al., "Numerical Recipes", 2nd ed., section 6.2).
pub(crate) fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

/// Student's t distribution function with `nu >= 1` degrees of freedom, by the closed finite
/// series of Abramowitz & Stegun 26.7.3 / 26.7.4 in `theta = atan(t / sqrt(nu))`.
pub(crate) fn student_t_cdf(t: f64, nu: usize) -> f64 {
    let theta = (t.abs() / (nu as f64).sqrt()).atan();
    let (s, c) = theta.sin_cos();
    let a = if nu % 2 == 1 {
        let mut sum = 0.0;
        if nu > 1 {
            let mut term = c;
            sum = term;
            let mut k = 3;
            while k < nu {
                term *= c * c * (k - 1) as f64 / k as f64;
                sum += term;
                k += 2;
            }
        }
        2.0 / std::f64::consts::PI * (theta + s * sum)
    } else {
        let mut term = 1.0;
        let mut sum = 1.0;
        let mut k = 2;
        while k < nu {
            term *= c * c * (k - 1) as f64 / k as f64;
            sum += term;
            k += 2;
        }
        s * sum
    };
    if t >= 0.0 {
        0.5 + 0.5 * a
    } else {
        0.5 - 0.5 * a
    }
}

/// The `p` quantile of a continuous increasing distribution function, by bisection on [-60, 60].
fn quantile(cdf: impl Fn(f64) -> f64, p: f64) -> f64 {
    let (mut lo, mut hi) = (-60.0, 60.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if cdf(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Standard normal quantile.
pub(crate) fn normal_quantile(p: f64) -> f64 {
    quantile(normal_cdf, p)
}

/// Student t quantile with `nu` degrees of freedom.
pub(crate) fn student_t_quantile(p: f64, nu: usize) -> f64 {
    quantile(|t| student_t_cdf(t, nu), p)
}

/// The alarm threshold of one indicator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Threshold {
    /// Alarm direction `d` (+1: alarm above, -1: alarm below).
    pub direction: f64,
    /// Healthy mean.
    pub healthy_mean: f64,
    /// Healthy sample standard deviation.
    pub healthy_sd: f64,
    /// The threshold (NaN with fewer than 2 healthy replicas).
    pub value: f64,
    /// Its standard error (NaN with fewer than 2 healthy replicas).
    pub standard_error: f64,
}

/// The prediction-bound threshold of the module docs.
pub(crate) fn threshold(healthy: &[f64], direction: f64, pfa: f64) -> Threshold {
    let (m, s) = mean_sd(healthy);
    let n = healthy.len();
    let (value, standard_error) = if n < 2 {
        (f64::NAN, f64::NAN)
    } else {
        let t = student_t_quantile(1.0 - pfa, n - 1);
        let z = normal_quantile(1.0 - pfa);
        (
            m + direction * t * s * (1.0 + 1.0 / n as f64).sqrt(),
            s * (1.0 / n as f64 + z * z / (2.0 * (n - 1) as f64)).sqrt(),
        )
    };
    Threshold {
        direction,
        healthy_mean: m,
        healthy_sd: s,
        value,
        standard_error,
    }
}

/// Gaussian-fit detection probability `Phi(d (m_c - thr) / s_c)` of the values `x` (a step at
/// the threshold when they do not scatter).
pub(crate) fn detection_probability(x: &[f64], thr: &Threshold) -> f64 {
    let (m, s) = mean_sd(x);
    let margin = thr.direction * (m - thr.value);
    if thr.value.is_nan() || m.is_nan() {
        f64::NAN
    } else if s > 0.0 {
        normal_cdf(margin / s)
    } else if margin > 0.0 {
        1.0
    } else {
        0.0
    }
}

/// Share of the values beyond the threshold in the alarm direction.
pub(crate) fn empirical_detection(x: &[f64], thr: &Threshold) -> f64 {
    x.iter()
        .filter(|&&v| thr.direction * (v - thr.value) > 0.0)
        .count() as f64
        / x.len() as f64
}

/// Mann-Whitney AUC `P(d X > d H) + P(X = H) / 2` over all pairs.
pub(crate) fn auc(healthy: &[f64], cracked: &[f64], direction: f64) -> f64 {
    let mut wins = 0.0;
    for &h in healthy {
        for &c in cracked {
            let d = direction * (c - h);
            wins += if d > 0.0 {
                1.0
            } else if d == 0.0 {
                0.5
            } else {
                0.0
            };
        }
    }
    wins / (healthy.len() * cracked.len()) as f64
}

/// Empirical ROC curve `(Pfa, Pd)` from (0, 0) to (1, 1), one point per distinct threshold.
pub(crate) fn roc_curve(healthy: &[f64], cracked: &[f64], direction: f64) -> Vec<(f64, f64)> {
    let mut all: Vec<f64> = healthy
        .iter()
        .chain(cracked)
        .map(|v| direction * v)
        .collect();
    all.sort_by(|a, b| b.total_cmp(a));
    all.dedup();
    let mut pts = vec![(0.0, 0.0)];
    for t in all {
        let fa =
            healthy.iter().filter(|&&h| direction * h >= t).count() as f64 / healthy.len() as f64;
        let pd =
            cracked.iter().filter(|&&c| direction * c >= t).count() as f64 / cracked.len() as f64;
        pts.push((fa, pd));
    }
    pts.push((1.0, 1.0));
    pts
}

/// Detection statistics of one indicator on one channel over the cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IndicatorDetection {
    /// Channel name.
    pub channel: String,
    /// Indicator name.
    pub indicator: &'static str,
    /// The threshold (from case 0, healthy).
    pub threshold: Threshold,
    /// Mean over the replicas of every case.
    pub mean: Vec<f64>,
    /// Sample standard deviation over the replicas of every case.
    pub sd: Vec<f64>,
    /// Gaussian-fit detection probability of every case (case 0: the false-alarm probability of
    /// the fit).
    pub pd: Vec<f64>,
    /// Empirical share of replicas beyond the threshold in every case.
    pub pd_empirical: Vec<f64>,
    /// AUC of every case against the healthy case (0.5 for case 0).
    pub auc: Vec<f64>,
    /// Index of the smallest detectable case, if any.
    pub smallest_case: Option<usize>,
}

/// The statistics of one indicator from `values[case][replica]` (case 0 healthy).
pub(crate) fn indicator_detection(
    channel: &str,
    indicator: &'static str,
    values: &[Vec<f64>],
    pfa: f64,
) -> IndicatorDetection {
    let healthy = &values[0];
    let (m0, _) = mean_sd(healthy);
    let (ml, _) = mean_sd(&values[values.len() - 1]);
    let direction = if ml >= m0 { 1.0 } else { -1.0 };
    let thr = threshold(healthy, direction, pfa);
    let stats: Vec<(f64, f64)> = values.iter().map(|v| mean_sd(v)).collect();
    let pd: Vec<f64> = values
        .iter()
        .map(|v| detection_probability(v, &thr))
        .collect();
    let smallest_case = (1..values.len()).find(|&c| pd[c..].iter().all(|&p| p >= DETECTABLE_PD));
    IndicatorDetection {
        channel: channel.to_string(),
        indicator,
        threshold: thr,
        mean: stats.iter().map(|s| s.0).collect(),
        sd: stats.iter().map(|s| s.1).collect(),
        pd_empirical: values
            .iter()
            .map(|v| empirical_detection(v, &thr))
            .collect(),
        auc: values.iter().map(|v| auc(healthy, v, direction)).collect(),
        pd,
        smallest_case,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::synthetic::GaussianNoise;

    #[test]
    fn distribution_functions_match_tabulated_values() {
        // Abramowitz & Stegun table 26.1: Phi(1.96) = 0.975002; table 26.10: t_{0.99, 7} = 2.998,
        // t_{0.99, 1} = 31.821, t_{0.975, 30} = 2.042.
        assert!((normal_cdf(1.96) - 0.975_002).abs() < 1e-6);
        assert!((normal_quantile(0.99) - 2.326_348).abs() < 1e-5);
        assert!((student_t_quantile(0.99, 7) - 2.998).abs() < 1e-3);
        assert!((student_t_quantile(0.99, 1) - 31.821).abs() < 1e-2);
        assert!((student_t_quantile(0.975, 30) - 2.042).abs() < 1e-3);
    }

    #[test]
    fn two_gaussians_of_known_separation_give_the_analytic_pd_and_auc() {
        // Healthy N(0, 1), cracked N(delta, 1), R = 4000 each. With the threshold thr the true
        // detection probability is 1 - Phi(thr - delta) and the AUC is Phi(delta / sqrt 2)
        // (binormal ROC, Hanley & McNeil 1982). Sampling errors: the threshold's standard error
        // 0.028 moves Pd by phi(.) x 0.028 < 0.012; the AUC's is below 0.005 (Hanley & McNeil
        // eq. 1); asserted within 3 of them.
        let r = 4000;
        let pfa = 0.01;
        for (seed, delta) in [(1u64, 1.0), (2, 2.5), (3, 4.0)] {
            let mut g = GaussianNoise::new(seed);
            let healthy: Vec<f64> = (0..r).map(|_| g.sample()).collect();
            let cracked: Vec<f64> = (0..r).map(|_| delta + g.sample()).collect();
            let d = indicator_detection("x", "FM4", &[healthy.clone(), cracked.clone()], pfa);
            let thr = d.threshold.value;
            let z = normal_quantile(1.0 - pfa);
            assert!(
                (thr - z).abs() < 3.0 * d.threshold.standard_error,
                "threshold {thr}"
            );
            let pd_true = 1.0 - normal_cdf(thr - delta);
            assert!(
                (d.pd[1] - pd_true).abs() < 0.02,
                "delta {delta}: Pd {} vs {pd_true}",
                d.pd[1]
            );
            assert!(
                (d.pd_empirical[1] - pd_true).abs() < 0.025,
                "delta {delta}: empirical Pd"
            );
            let analytic_pd = 1.0 - normal_cdf(z - delta);
            assert!((d.pd[1] - analytic_pd).abs() < 0.04, "delta {delta}");
            let auc_true = normal_cdf(delta / std::f64::consts::SQRT_2);
            assert!(
                (d.auc[1] - auc_true).abs() < 0.015,
                "delta {delta}: AUC {}",
                d.auc[1]
            );
            // The empirical false-alarm share of fresh healthy draws is near Pfa.
            let fresh: Vec<f64> = (0..r).map(|_| g.sample()).collect();
            assert!((empirical_detection(&fresh, &d.threshold) - pfa).abs() < 0.008);
        }
    }

    #[test]
    fn the_prediction_bound_keeps_the_false_alarm_rate_at_small_r() {
        // Over many R = 8 healthy sets the mean share of fresh healthy values above the bound is
        // Pfa (exact for Gaussian data); the plug-in m + z s would give about 3 %.
        let (r, pfa, sets) = (8, 0.01, 4000);
        let mut g = GaussianNoise::new(9);
        let mut fa = 0.0;
        for _ in 0..sets {
            let h: Vec<f64> = (0..r).map(|_| g.sample()).collect();
            let thr = threshold(&h, 1.0, pfa);
            fa += 1.0 - normal_cdf(thr.value);
        }
        let mean_fa = fa / sets as f64;
        assert!(
            (mean_fa - pfa).abs() < 0.0015,
            "mean false-alarm probability {mean_fa}"
        );
    }

    #[test]
    fn smallest_detectable_case_needs_every_larger_case_detected() {
        let v = |m: f64| vec![m - 0.1, m, m + 0.1];
        let d = indicator_detection("x", "FM4", &[v(0.0), v(5.0), v(0.2), v(5.0), v(6.0)], 0.01);
        assert_eq!(d.smallest_case, Some(3));
        assert_eq!(d.auc[0], 0.5);
        assert_eq!(d.auc[4], 1.0);
        let down = indicator_detection("x", "FM4", &[v(0.0), v(-5.0)], 0.01);
        assert_eq!(down.threshold.direction, -1.0);
        assert_eq!(down.smallest_case, Some(1));
    }
}
