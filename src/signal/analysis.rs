//! One call from a channel and its tachometer to the average, derived signals and indicators.

use serde::{Deserialize, Serialize};

use super::asa::{Asa, AsaConfig, asa_from_angle, asa_from_pulses};
use super::derived::{DerivedConfig, DerivedSignals, OrderSets, derived_signals};
use super::indicators::{IndicatorConfig, Indicators};
use super::spectrum::{OrderFft, order_amplitudes};
use crate::InputError;

/// Everything the analysis needs besides the data.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AnalysisConfig {
    /// Synchronous averaging.
    pub asa: AsaConfig,
    /// Order sets of the derived signals (teeth, harmonics, sidebands).
    pub derived: DerivedConfig,
    /// Record settings of NA4 / NB4.
    pub indicators: IndicatorConfig,
}

/// The result of analysing one channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The synchronous average and its per-revolution records.
    pub asa: Asa,
    /// Single-sided order amplitudes `A_0..=A_{M/2}` of the average.
    pub order_amplitudes: Vec<f64>,
    /// The order sets used.
    pub orders: OrderSets,
    /// Regular, residual and difference signals.
    pub derived: DerivedSignals,
    /// All condition indicators.
    pub indicators: Indicators,
}

/// Analyses `signal` with the sampled shaft angle `angle_rad` as tachometer (see
/// [`asa_from_angle`]).
///
/// A pinion of 23 teeth turning at 37 Hz, sampled at 10 kHz for 32 revolutions: the mesh
/// vibration (order 23) is synchronous with the shaft and survives the average; a vibration at
/// the non-integer order 7.25 (from another shaft) averages out; a short impulse once per
/// revolution, as a cracked tooth gives (docs/model.md section 11), raises FM4 far above the
/// 3 of a Gaussian difference signal.
///
/// ```
/// use locogear::signal::{AnalysisConfig, analyze_angle};
/// use std::f64::consts::TAU;
/// let (f_shaft_hz, dt) = (37.0, 1e-4);
/// let n = (32.0 / f_shaft_hz / dt) as usize;
/// let angle: Vec<f64> = (0..n).map(|i| TAU * f_shaft_hz * i as f64 * dt).collect();
/// let impulse = |th: f64| (-((th % TAU - 1.0) / 0.02).powi(2)).exp(); // at 1 rad, 0.02 rad wide
/// let signal = |with_crack: bool| -> Vec<f64> {
///     angle
///         .iter()
///         .map(|&th| {
///             (23.0 * th).sin()
///                 + 0.5 * (7.25 * th).sin()
///                 + if with_crack { 0.3 * impulse(th) } else { 0.0 }
///         })
///         .collect()
/// };
/// let cfg = AnalysisConfig::default(); // 1024 points per revolution, 23 teeth
/// let healthy = analyze_angle(&signal(false), &angle, dt, &cfg).unwrap();
/// assert!((healthy.order_amplitudes[23] - 1.0).abs() < 0.01);
/// assert!(healthy.order_amplitudes[7] < 0.05); // the 0.5 of order 7.25 is averaged out
/// assert!((healthy.indicators.kurtosis - 1.5).abs() < 0.05); // a sine's kurtosis is 3/2
///
/// let cracked = analyze_angle(&signal(true), &angle, dt, &cfg).unwrap();
/// assert!(cracked.indicators.fm4 > 10.0, "FM4 {}", cracked.indicators.fm4);
/// ```
pub fn analyze_angle(
    signal: &[f64],
    angle_rad: &[f64],
    sample_interval_s: f64,
    cfg: &AnalysisConfig,
) -> Result<Analysis, InputError> {
    let asa = asa_from_angle(signal, angle_rad, sample_interval_s, &cfg.asa)?;
    analyze_asa(asa, cfg)
}

/// Analyses `signal` with one tachometer pulse per revolution (see [`asa_from_pulses`]).
pub fn analyze_pulses(
    signal: &[f64],
    start_time_s: f64,
    sample_interval_s: f64,
    pulse_times_s: &[f64],
    cfg: &AnalysisConfig,
) -> Result<Analysis, InputError> {
    let asa = asa_from_pulses(
        signal,
        start_time_s,
        sample_interval_s,
        pulse_times_s,
        &cfg.asa,
    )?;
    analyze_asa(asa, cfg)
}

/// Order spectrum, derived signals and indicators of an existing average.
pub fn analyze_asa(asa: Asa, cfg: &AnalysisConfig) -> Result<Analysis, InputError> {
    let fft = OrderFft::new(asa.points_per_rev)?;
    let orders = OrderSets::new(&cfg.derived, asa.points_per_rev)?;
    let spec = fft.forward(&asa.average)?;
    let amplitudes = order_amplitudes(&spec);
    let derived = derived_signals(&fft, &spec, &orders)?;
    let records: Vec<&[f64]> = asa.records().collect();
    let indicators = Indicators::compute(
        &fft,
        &asa.average,
        &amplitudes,
        &derived,
        &orders,
        &records,
        &cfg.indicators,
    )?;
    Ok(Analysis {
        asa,
        order_amplitudes: amplitudes,
        orders,
        derived,
        indicators,
    })
}
