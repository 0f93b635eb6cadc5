//! Condition indicators of a synchronous average and its derived signals.
//!
//! Time-domain statistics follow the review of Lebold et al. (2000, see [`super::derived`]) and
//! the NASA papers that defined them: Stewart (1977, FM0, FM4), Martin (1989, M6A, M8A), Swansson
//! (1980, energy ratio), Zakrajsek, Townsend & Decker (1993, NA4) and Zakrajsek, Handschuh &
//! Decker (1994, NB4). Frequency-domain statistics of the order spectrum are the set p12..p24 of
//! Lei, He & Zi, "A new approach to intelligent fault diagnosis of rotating machinery", Expert
//! Systems with Applications 35 (2008) 1593-1600, Table 2, with the shaft order as frequency.
//!
//! Degenerate inputs (a constant signal, an empty band) give NaN, which JSON writes as `null`.

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::derived::{DerivedSignals, OrderSets};
use super::spectrum::{OrderFft, keep_order_bins, zero_order_bins};
use crate::InputError;

/// Root mean square `sqrt(sum x^2 / N)`.
pub(crate) fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Arithmetic mean.
pub fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// Normalised central moment of order `p`:
/// `N^(p/2 - 1) sum (x - m)^p / (sum (x - m)^2)^(p/2)`.
///
/// `p = 4` is the (non-excess) kurtosis and FM4 (Stewart 1977), `p = 6` M6A and `p = 8` M8A
/// (Martin 1989) when applied to the difference signal.
pub fn normalized_moment(x: &[f64], p: i32) -> f64 {
    let m = mean(x);
    let n = x.len() as f64;
    let (mut s2, mut sp) = (0.0, 0.0);
    for &v in x {
        let d = v - m;
        let d2 = d * d;
        s2 += d2;
        sp += d2.powi(p / 2) * if p % 2 == 1 { d } else { 1.0 };
    }
    let half = f64::from(p) / 2.0;
    n.powf(half - 1.0) * sp / s2.powf(half)
}

/// Kurtosis (non-excess) `N sum (x - m)^4 / (sum (x - m)^2)^2`: 1.5 for a sine, 3 for Gaussian noise.
pub fn kurtosis(x: &[f64]) -> f64 {
    normalized_moment(x, 4)
}

/// Crest factor `max |x| / RMS(x)`: `sqrt 2` for a sine.
pub fn crest_factor(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |a, v| a.max(v.abs())) / rms(x)
}

/// Peak-to-peak `max x - min x`.
pub(crate) fn peak_to_peak(x: &[f64]) -> f64 {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    hi - lo
}

/// FM0 (Stewart 1977): peak-to-peak of the average over the sum of the mesh-harmonic amplitudes,
/// `PP(a) / sum_h A_{h z}`.
pub(crate) fn fm0(average: &[f64], mesh_amplitudes: &[f64]) -> f64 {
    peak_to_peak(average) / mesh_amplitudes.iter().sum::<f64>()
}

/// Energy ratio (Swansson 1980): `RMS(d) / RMS(r)` of the difference and regular signals.
pub(crate) fn energy_ratio(difference: &[f64], regular: &[f64]) -> f64 {
    rms(difference) / rms(regular)
}

/// Sideband level factor (Lebold et al. 2000): sum of the first-order sideband amplitudes about
/// the mesh fundamental over the standard deviation of the average,
/// `(A_{z-1} + A_{z+1}) / std(a)` (the RMS of the average about its mean).
pub(crate) fn sideband_level_factor(sideband_amplitudes: &[f64], average: &[f64]) -> f64 {
    let m = mean(average);
    let std =
        (average.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / average.len() as f64).sqrt();
    sideband_amplitudes.iter().sum::<f64>() / std
}

/// Kurtosis of the Teager-Kaiser energy operator `e_j = a_j^2 - a_{j-1} a_{j+1}` of the average
/// (circular, the average is periodic; Ma, "Energy operator and other demodulation approaches to
/// gear defect detection", 49th MFPT meeting, 1995; Lebold et al. 2000).
pub(crate) fn energy_operator_kurtosis(average: &[f64]) -> f64 {
    let n = average.len();
    let eo: Vec<f64> = (0..n)
        .map(|j| {
            let prev = average[(j + n - 1) % n];
            let next = average[(j + 1) % n];
            average[j] * average[j] - prev * next
        })
        .collect();
    kurtosis(&eo)
}

/// Normalised fourth moment of the current record against the running mean variance of a run's
/// records (NA4 of Zakrajsek, Townsend & Decker, NASA TM-105950, 1993):
///
/// ```text
/// NA4_m = N sum_i (r_mi - mean r_m)^4 / [ (1/m) sum_{j=1..m} sum_i (r_ji - mean r_j)^2 ]^2
/// ```
///
/// Returns `NA4_m` for every `m = 1..=records.len()`; `NA4_1` is the first record's kurtosis.
/// Applied to residual records it is NA4, to envelope records NB4.
pub fn running_normalized_kurtosis<R: AsRef<[f64]>>(records: &[R]) -> Vec<f64> {
    let mut var_sum = 0.0;
    records
        .iter()
        .enumerate()
        .map(|(idx, rec)| {
            let r = rec.as_ref();
            let m = mean(r);
            let (s2, s4) = r.iter().fold((0.0, 0.0), |(s2, s4), v| {
                let d2 = (v - m) * (v - m);
                (s2 + d2, s4 + d2 * d2)
            });
            var_sum += s2;
            let mean_s2 = var_sum / (idx + 1) as f64;
            r.len() as f64 * s4 / (mean_s2 * mean_s2)
        })
        .collect()
}

/// [`band_envelope`] from the record's DFT `spec`.
pub(crate) fn band_envelope_of_spectrum(
    fft: &OrderFft,
    mut spec: Vec<Complex64>,
    band: &[usize],
) -> Result<Vec<f64>, InputError> {
    keep_order_bins(&mut spec, band)?;
    let m = spec.len();
    for (k, c) in spec.iter_mut().enumerate() {
        if 2 * k > m {
            *c = Complex64::new(0.0, 0.0);
        } else if k != 0 && 2 * k != m {
            *c *= 2.0;
        }
    }
    Ok(fft
        .inverse_complex(spec)?
        .iter()
        .map(|c| c.norm())
        .collect())
}

/// Frequency-domain statistics p12..p24 of Lei, He & Zi (2008) of a spectrum `s_k` at
/// frequencies `f_k`, `k = 1..K` (here: order amplitudes at orders 1..=M/2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrequencyStats {
    /// p12 `sum s_k / K`: mean spectral amplitude ("mean frequency" in some papers).
    pub spectrum_mean: f64,
    /// p13 `sum (s_k - p12)^2 / (K - 1)`: variance of the spectral amplitudes.
    pub spectrum_variance: f64,
    /// p14 `sum (s_k - p12)^3 / (K p13^(3/2))`: skewness of the spectral amplitudes.
    pub spectrum_skewness: f64,
    /// p15 `sum (s_k - p12)^4 / (K p13^2)`: kurtosis of the spectral amplitudes.
    pub spectrum_kurtosis: f64,
    /// p16 `sum f_k s_k / sum s_k`: frequency centre [order].
    pub frequency_center: f64,
    /// p17 `sqrt(sum (f_k - p16)^2 s_k / K)`: standard deviation of frequency.
    pub frequency_std: f64,
    /// p18 `sqrt(sum f_k^2 s_k / sum s_k)`: root mean square frequency [order].
    pub rms_frequency: f64,
    /// p19 `sqrt(sum f_k^4 s_k / sum f_k^2 s_k)` [order].
    pub frequency_p19: f64,
    /// p20 `sum f_k^2 s_k / sqrt(sum s_k sum f_k^4 s_k)` [-].
    pub frequency_p20: f64,
    /// p21 `p17 / p16`: coefficient of variability of frequency.
    pub frequency_p21: f64,
    /// p22 `sum (f_k - p16)^3 s_k / (K p17^3)`: frequency skewness.
    pub frequency_p22: f64,
    /// p23 `sum (f_k - p16)^4 s_k / (K p17^4)`: frequency kurtosis.
    pub frequency_p23: f64,
    /// p24 `sum sqrt|f_k - p16| s_k / (K sqrt p17)`.
    pub frequency_p24: f64,
}

impl FrequencyStats {
    /// Statistics of `s[k]` at frequencies `f[k]` (equal lengths, K >= 2).
    pub(crate) fn compute(f: &[f64], s: &[f64]) -> Self {
        let k = s.len() as f64;
        let p12 = mean(s);
        let central = |p: i32| s.iter().map(|v| (v - p12).powi(p)).sum::<f64>();
        let p13 = central(2) / (k - 1.0);
        let p14 = central(3) / (k * p13.powf(1.5));
        let p15 = central(4) / (k * p13 * p13);
        let weighted =
            |g: &dyn Fn(f64) -> f64| f.iter().zip(s).map(|(&fi, &si)| g(fi) * si).sum::<f64>();
        let s_sum = s.iter().sum::<f64>();
        let p16 = weighted(&|fi| fi) / s_sum;
        let p17 = (weighted(&|fi| (fi - p16).powi(2)) / k).sqrt();
        let m2 = weighted(&|fi| fi * fi);
        let m4 = weighted(&|fi| fi.powi(4));
        Self {
            spectrum_mean: p12,
            spectrum_variance: p13,
            spectrum_skewness: p14,
            spectrum_kurtosis: p15,
            frequency_center: p16,
            frequency_std: p17,
            rms_frequency: (m2 / s_sum).sqrt(),
            frequency_p19: (m4 / m2).sqrt(),
            frequency_p20: m2 / (s_sum * m4).sqrt(),
            frequency_p21: p17 / p16,
            frequency_p22: weighted(&|fi| (fi - p16).powi(3)) / (k * p17.powi(3)),
            frequency_p23: weighted(&|fi| (fi - p16).powi(4)) / (k * p17.powi(4)),
            frequency_p24: weighted(&|fi| (fi - p16).abs().sqrt()) / (k * p17.sqrt()),
        }
    }
}

/// Settings of the record-based indicators NA4 and NB4.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IndicatorConfig {
    /// Revolutions averaged into one NA4/NB4 record [-] (default 1: each revolution is a record).
    pub record_revolutions: usize,
    /// Half-width of the NB4 band around the mesh fundamental [orders]; `None` = `z / 2`
    /// (orders `z - z/2 ..= z + z/2`, clipped to `1..=M/2`).
    pub nb4_half_band_orders: Option<usize>,
}

impl Default for IndicatorConfig {
    fn default() -> Self {
        Self {
            record_revolutions: 1,
            nb4_half_band_orders: None,
        }
    }
}

/// Every condition indicator of one channel, computed by [`Indicators::compute`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Indicators {
    /// RMS of the average [signal unit].
    pub rms: f64,
    /// Kurtosis (non-excess) of the average [-].
    pub kurtosis: f64,
    /// Crest factor of the average [-].
    pub crest_factor: f64,
    /// Peak-to-peak of the average [signal unit].
    pub peak_to_peak: f64,
    /// FM0, zero-order figure of merit [-].
    pub fm0: f64,
    /// FM4, kurtosis of the difference signal [-].
    pub fm4: f64,
    /// M6A, sixth normalised moment of the difference signal [-].
    pub m6a: f64,
    /// M8A, eighth normalised moment of the difference signal [-].
    pub m8a: f64,
    /// NA4 of the last record of the run [-].
    pub na4: f64,
    /// NB4 of the last record of the run [-].
    pub nb4: f64,
    /// Energy ratio RMS(difference) / RMS(regular) [-].
    pub energy_ratio: f64,
    /// Sideband level factor [-].
    pub sideband_level_factor: f64,
    /// Kurtosis of the energy operator of the average [-].
    pub energy_operator_kurtosis: f64,
    /// Frequency-domain statistics of the order spectrum (orders 1..=M/2).
    #[serde(flatten)]
    pub frequency: FrequencyStats,
}

impl Indicators {
    /// All indicators from the average `asa_average`, its order amplitudes `amplitudes`
    /// (`A_0..=A_{M/2}`), its derived signals, and the run's per-revolution `records`.
    pub(crate) fn compute<R: AsRef<[f64]>>(
        fft: &OrderFft,
        asa_average: &[f64],
        amplitudes: &[f64],
        derived: &DerivedSignals,
        sets: &OrderSets,
        records: &[R],
        cfg: &IndicatorConfig,
    ) -> Result<Self, InputError> {
        let mesh_amps: Vec<f64> = sets.mesh.iter().map(|&o| amplitudes[o]).collect();
        let sb_amps: Vec<f64> = sets
            .fundamental_sidebands()
            .iter()
            .map(|&o| amplitudes[o])
            .collect();
        let (na4, nb4) = record_kurtoses(fft, sets, records, cfg)?;
        let orders: Vec<f64> = (1..amplitudes.len()).map(|k| k as f64).collect();
        Ok(Self {
            rms: rms(asa_average),
            kurtosis: kurtosis(asa_average),
            crest_factor: crest_factor(asa_average),
            peak_to_peak: peak_to_peak(asa_average),
            fm0: fm0(asa_average, &mesh_amps),
            fm4: normalized_moment(&derived.difference, 4),
            m6a: normalized_moment(&derived.difference, 6),
            m8a: normalized_moment(&derived.difference, 8),
            na4,
            nb4,
            energy_ratio: energy_ratio(&derived.difference, &derived.regular),
            sideband_level_factor: sideband_level_factor(&sb_amps, asa_average),
            energy_operator_kurtosis: energy_operator_kurtosis(asa_average),
            frequency: FrequencyStats::compute(&orders, &amplitudes[1..]),
        })
    }

    /// `(name, value)` of every indicator, in the JSON field order (CSV columns).
    pub fn named_values(&self) -> Vec<(&'static str, f64)> {
        let f = &self.frequency;
        vec![
            ("rms", self.rms),
            ("kurtosis", self.kurtosis),
            ("crest_factor", self.crest_factor),
            ("peak_to_peak", self.peak_to_peak),
            ("fm0", self.fm0),
            ("fm4", self.fm4),
            ("m6a", self.m6a),
            ("m8a", self.m8a),
            ("na4", self.na4),
            ("nb4", self.nb4),
            ("energy_ratio", self.energy_ratio),
            ("sideband_level_factor", self.sideband_level_factor),
            ("energy_operator_kurtosis", self.energy_operator_kurtosis),
            ("spectrum_mean", f.spectrum_mean),
            ("spectrum_variance", f.spectrum_variance),
            ("spectrum_skewness", f.spectrum_skewness),
            ("spectrum_kurtosis", f.spectrum_kurtosis),
            ("frequency_center", f.frequency_center),
            ("frequency_std", f.frequency_std),
            ("rms_frequency", f.rms_frequency),
            ("frequency_p19", f.frequency_p19),
            ("frequency_p20", f.frequency_p20),
            ("frequency_p21", f.frequency_p21),
            ("frequency_p22", f.frequency_p22),
            ("frequency_p23", f.frequency_p23),
            ("frequency_p24", f.frequency_p24),
        ]
    }
}

/// How the unit of an indicator follows from the unit `[x]` of the analysed signal: `[x]^power`
/// times a shaft order (cycles per revolution of the tachometer shaft) to `order_power`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct IndicatorUnit {
    /// Power of the signal unit (0 for a dimensionless indicator; 0.5 for p17's `sqrt s_k`).
    pub signal_power: f64,
    /// Power of the shaft order.
    pub order_power: i32,
}

impl IndicatorUnit {
    /// The unit as text for a signal in `signal_unit` (e.g. `m/s2`): `-` when dimensionless,
    /// `m/s2`, `(m/s2)^2`, `order`, `order (m/s2)^0.5`.
    pub(crate) fn text(&self, signal_unit: &str) -> String {
        let x = if signal_unit.is_empty() {
            "signal unit"
        } else {
            signal_unit
        };
        let signal = if self.signal_power == 0.0 {
            String::new()
        } else if self.signal_power == 1.0 {
            x.to_string()
        } else {
            format!("({x})^{}", self.signal_power)
        };
        let order = match self.order_power {
            0 => String::new(),
            1 => "order".to_string(),
            p => format!("order^{p}"),
        };
        match (order.is_empty(), signal.is_empty()) {
            (true, true) => "-".to_string(),
            (false, true) => order,
            (true, false) => signal,
            (false, false) => format!("{order} {signal}"),
        }
    }
}

/// Unit and meaning of every column of [`Indicators::named_values`], in that order: `(name,
/// unit, description)`. The spectral statistics of Lei, He & Zi (2008) take the order
/// amplitudes `s_k` (signal unit) at the orders `f_k`; several of them are not dimensionless
/// (p17 has `sqrt s`, so p21..p24 carry powers of the signal unit and change with it).
pub(crate) fn indicator_legend() -> Vec<(&'static str, IndicatorUnit, &'static str)> {
    let u = |signal_power: f64, order_power: i32| IndicatorUnit {
        signal_power,
        order_power,
    };
    vec![
        ("rms", u(1.0, 0), "RMS of the synchronous average"),
        (
            "kurtosis",
            u(0.0, 0),
            "kurtosis (non-excess) of the average",
        ),
        ("crest_factor", u(0.0, 0), "max |average| / RMS(average)"),
        ("peak_to_peak", u(1.0, 0), "max - min of the average"),
        (
            "fm0",
            u(0.0, 0),
            "FM0: peak-to-peak / sum of the mesh-harmonic amplitudes (Stewart 1977)",
        ),
        (
            "fm4",
            u(0.0, 0),
            "FM4: kurtosis of the difference signal (Stewart 1977)",
        ),
        (
            "m6a",
            u(0.0, 0),
            "M6A: sixth normalised moment of the difference signal (Martin 1989)",
        ),
        (
            "m8a",
            u(0.0, 0),
            "M8A: eighth normalised moment of the difference signal (Martin 1989)",
        ),
        (
            "na4",
            u(0.0, 0),
            "NA4: residual kurtosis over the run's mean residual variance (Zakrajsek et al. 1993)",
        ),
        (
            "nb4",
            u(0.0, 0),
            "NB4: NA4 of the mesh-band envelope (Zakrajsek et al. 1993)",
        ),
        (
            "energy_ratio",
            u(0.0, 0),
            "RMS(difference) / RMS(regular) (Swansson 1980)",
        ),
        (
            "sideband_level_factor",
            u(0.0, 0),
            "(A_{z-1} + A_{z+1}) / std(average) (Lebold et al. 2000)",
        ),
        (
            "energy_operator_kurtosis",
            u(0.0, 0),
            "kurtosis of the Teager-Kaiser energy operator of the average",
        ),
        (
            "spectrum_mean",
            u(1.0, 0),
            "p12: mean order amplitude sum s_k / K",
        ),
        (
            "spectrum_variance",
            u(2.0, 0),
            "p13: variance of the order amplitudes",
        ),
        (
            "spectrum_skewness",
            u(0.0, 0),
            "p14: skewness of the order amplitudes",
        ),
        (
            "spectrum_kurtosis",
            u(0.0, 0),
            "p15: kurtosis of the order amplitudes",
        ),
        (
            "frequency_center",
            u(0.0, 1),
            "p16: frequency centre sum f_k s_k / sum s_k",
        ),
        (
            "frequency_std",
            u(0.5, 1),
            "p17: sqrt(sum (f_k - p16)^2 s_k / K), spread of frequency",
        ),
        (
            "rms_frequency",
            u(0.0, 1),
            "p18: RMS frequency sqrt(sum f_k^2 s_k / sum s_k)",
        ),
        (
            "frequency_p19",
            u(0.0, 1),
            "p19: sqrt(sum f_k^4 s_k / sum f_k^2 s_k), fourth-to-second moment frequency",
        ),
        (
            "frequency_p20",
            u(0.0, 0),
            "p20: sum f_k^2 s_k / sqrt(sum s_k sum f_k^4 s_k), spectral concentration",
        ),
        (
            "frequency_p21",
            u(0.5, 0),
            "p21: p17 / p16, coefficient of variability of frequency",
        ),
        (
            "frequency_p22",
            u(-0.5, 0),
            "p22: sum (f_k - p16)^3 s_k / (K p17^3), frequency skewness",
        ),
        (
            "frequency_p23",
            u(-1.0, 0),
            "p23: sum (f_k - p16)^4 s_k / (K p17^4), frequency kurtosis",
        ),
        (
            "frequency_p24",
            u(0.75, 0),
            "p24: sum sqrt|f_k - p16| s_k / (K sqrt p17), square-root spread of frequency",
        ),
    ]
}

/// Rows `[column, unit, description]` of the units sidecar of an `indicators.csv`
/// (`indicators_units.csv`): for every indicator of [`indicator_legend`], its unit for a signal
/// in `signal_unit`.
pub fn indicator_unit_rows(signal_unit: &str) -> Vec<[String; 3]> {
    indicator_legend()
        .into_iter()
        .map(|(name, unit, text)| [name.to_string(), unit.text(signal_unit), text.to_string()])
        .collect()
}

/// NA4 and NB4 of the last record: records are block averages of `record_revolutions`
/// revolutions; NA4 uses their residuals, NB4 their envelopes in the band around the mesh order.
fn record_kurtoses<R: AsRef<[f64]>>(
    fft: &OrderFft,
    sets: &OrderSets,
    revolutions: &[R],
    cfg: &IndicatorConfig,
) -> Result<(f64, f64), InputError> {
    let records = block_averages(revolutions, cfg.record_revolutions)?;
    let band = nb4_band(sets.mesh[0], cfg.nb4_half_band_orders, fft.nyquist_order());
    let removed = sets.residual_removed();
    let mut residuals = Vec::with_capacity(records.len());
    let mut envelopes = Vec::with_capacity(records.len());
    for rec in &records {
        // One forward transform per record serves both the residual and the envelope.
        let spec = fft.forward(rec)?;
        let mut residual = spec.clone();
        zero_order_bins(&mut residual, &removed)?;
        residuals.push(fft.inverse_real(residual)?);
        envelopes.push(band_envelope_of_spectrum(fft, spec, &band)?);
    }
    let last = |v: Vec<f64>| v.last().copied().unwrap_or(f64::NAN);
    Ok((
        last(running_normalized_kurtosis(&residuals)),
        last(running_normalized_kurtosis(&envelopes)),
    ))
}

/// Orders of the NB4 band `z - w ..= z + w`, clipped to `1..=nyquist`.
pub(crate) fn nb4_band(mesh_order: usize, half_band: Option<usize>, nyquist: usize) -> Vec<usize> {
    let w = half_band.unwrap_or(mesh_order / 2);
    (mesh_order.saturating_sub(w).max(1)..=(mesh_order + w).min(nyquist)).collect()
}

/// Averages consecutive blocks of `block` records (a trailing partial block is dropped).
fn block_averages<R: AsRef<[f64]>>(
    records: &[R],
    block: usize,
) -> Result<Vec<Vec<f64>>, InputError> {
    if block == 0 {
        return Err(InputError::new(
            "indicators.record_revolutions",
            0,
            "must be >= 1",
        ));
    }
    if records.len() < block {
        return Err(InputError::new(
            "indicators.record_revolutions",
            block,
            format!("must not exceed the {} revolutions averaged", records.len()),
        ));
    }
    Ok(records
        .chunks_exact(block)
        .map(|chunk| {
            let n = chunk[0].as_ref().len();
            let mut avg = vec![0.0; n];
            for r in chunk {
                avg.iter_mut().zip(r.as_ref()).for_each(|(a, v)| *a += v);
            }
            avg.iter_mut().for_each(|a| *a /= block as f64);
            avg
        })
        .collect())
}

#[cfg(test)]
mod legend_tests {
    use super::*;

    fn frequency_values(f: &FrequencyStats) -> Vec<(&'static str, f64)> {
        let i = Indicators {
            rms: 0.0,
            kurtosis: 0.0,
            crest_factor: 0.0,
            peak_to_peak: 0.0,
            fm0: 0.0,
            fm4: 0.0,
            m6a: 0.0,
            m8a: 0.0,
            na4: 0.0,
            nb4: 0.0,
            energy_ratio: 0.0,
            sideband_level_factor: 0.0,
            energy_operator_kurtosis: 0.0,
            frequency: *f,
        };
        i.named_values()
    }

    #[test]
    fn the_legend_names_every_column_and_its_units_follow_the_definitions() {
        let f: Vec<f64> = (1..=64).map(f64::from).collect();
        let s: Vec<f64> = f
            .iter()
            .map(|&k| 1.0 + 0.5 * (0.3 * k).sin() + if k % 23.0 == 0.0 { 4.0 } else { 0.0 })
            .collect();
        let base = frequency_values(&FrequencyStats::compute(&f, &s));
        let legend = indicator_legend();
        let names: Vec<&str> = legend.iter().map(|(n, _, _)| *n).collect();
        let columns: Vec<&str> = base.iter().map(|(n, _)| *n).collect();
        assert_eq!(names, columns);
        // Scaling the amplitudes by c scales each statistic by c^signal_power; scaling the
        // orders by b (amplitudes fixed) scales it by b^order_power: the units are the
        // definitions', not guesses.
        let (c, b) = (3.0, 2.0);
        let scaled_s: Vec<f64> = s.iter().map(|x| c * x).collect();
        let scaled_f: Vec<f64> = f.iter().map(|x| b * x).collect();
        let by_amplitude = frequency_values(&FrequencyStats::compute(&f, &scaled_s));
        let by_order = frequency_values(&FrequencyStats::compute(&scaled_f, &s));
        for (i, (name, unit, _)) in legend.iter().enumerate().skip(13) {
            let want = base[i].1 * c.powf(unit.signal_power);
            assert!(
                (by_amplitude[i].1 - want).abs() <= 1e-9 * want.abs(),
                "{name}: x{c} amplitude gives {} not {want}",
                by_amplitude[i].1
            );
            let want = base[i].1 * b.powi(unit.order_power);
            assert!(
                (by_order[i].1 - want).abs() <= 1e-9 * want.abs(),
                "{name}: x{b} orders gives {} not {want}",
                by_order[i].1
            );
        }
        let unit = |n: &str| legend.iter().find(|(m, _, _)| *m == n).unwrap().1;
        assert_eq!(unit("rms").text("m/s2"), "m/s2");
        assert_eq!(unit("fm4").text("m/s2"), "-");
        assert_eq!(unit("frequency_center").text("m/s2"), "order");
        assert_eq!(unit("frequency_std").text("m/s2"), "order (m/s2)^0.5");
        assert_eq!(unit("spectrum_variance").text("N"), "(N)^2");
    }
}
