//! The data acquisition: an anti-aliasing low-pass, sampling at the DAQ's rate and quantisation.
//!
//! 1. anti-aliasing: a Butterworth low-pass of even order at `anti_alias_fraction x sample_rate_hz`
//!    (default order 8 at 0.4 fs: 10.24 kHz at 25.6 kHz; -55 dB where the first alias folds back
//!    onto 10.4 kHz), run at the input record's rate;
//! 2. sampling: the filtered record is evaluated at `t_j = j / fs_daq` by band-limited
//!    interpolation with the normalised Lanczos kernel `sinc(x) sinc(x / a)`, `a = 16` (Duchon
//!    1979; a tone at up to 0.2 times the input rate keeps its value within 1e-3, see the
//!    test `daq_resampling_keeps_in_band_tones`);
//! 3. quantisation: `B` bits over `+-range`, `LSB = 2 range / 2^B`, rounding to the nearest level
//!    and clipping at the end codes; the rounding error of a signal that spans many levels is
//!    uniform in `+-LSB / 2`, RMS `LSB / sqrt(12)` (Widrow & Kollár, "Quantization noise",
//!    Cambridge 2008, ch. 4).

use serde::{Deserialize, Serialize};

use super::filter::{Cascade, rename_field};
use crate::InputError;

/// Default DAQ rate \[Hz\]: 25.6 kHz, a standard rate of vibration DAQs (2.56 x 10 kHz).
pub(crate) const DEFAULT_DAQ_RATE_HZ: f64 = 25_600.0;

/// Default input range \[m/s^2\]: +-50 g (a 100 mV/g sensor on a +-5 V input).
pub(crate) const DEFAULT_RANGE_M_S2: f64 = 50.0 * 9.80665;

/// Half-width of the resampling kernel \[input samples\].
const LANCZOS_A: usize = 16;

/// The DAQ stage (the `[measurement.daq]` table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DaqParams {
    /// Sampling rate \[Hz\]. Default [`DEFAULT_DAQ_RATE_HZ`].
    pub sample_rate_hz: f64,
    /// Anti-aliasing -3 dB frequency as a fraction of the sampling rate, in (0, 0.5). Default 0.4.
    pub anti_alias_fraction: f64,
    /// Order of the Butterworth anti-aliasing filter (even, 2 to 16; 0 = none). Default 8.
    pub anti_alias_order: usize,
    /// Converter resolution \[bits\], 2 to 32 (0 = no quantisation). Default 24.
    pub bits: u32,
    /// Input range `+-range` in the channel's unit (m/s^2 for accelerations), > 0. Default
    /// [`DEFAULT_RANGE_M_S2`].
    pub range: f64,
}

impl Default for DaqParams {
    fn default() -> Self {
        Self {
            sample_rate_hz: DEFAULT_DAQ_RATE_HZ,
            anti_alias_fraction: 0.4,
            anti_alias_order: 8,
            bits: 24,
            range: DEFAULT_RANGE_M_S2,
        }
    }
}

impl DaqParams {
    /// Checks the fields.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_range(
            "measurement.daq.sample_rate_hz",
            self.sample_rate_hz,
            100.0,
            1e7,
        )?;
        if !(self.anti_alias_fraction > 0.0 && self.anti_alias_fraction < 0.5) {
            return Err(InputError::new(
                "measurement.daq.anti_alias_fraction",
                self.anti_alias_fraction,
                "must be within (0, 0.5) of the sampling rate (below its Nyquist frequency)",
            ));
        }
        if self.bits != 0 && !(2..=32).contains(&self.bits) {
            return Err(InputError::new(
                "measurement.daq.bits",
                self.bits,
                "must be within 2..=32 (0 = no quantisation)",
            ));
        }
        InputError::check_positive("measurement.daq.range", self.range)
    }

    /// Quantisation step `2 range / 2^bits` (0 without quantisation).
    pub fn lsb(&self) -> f64 {
        if self.bits == 0 {
            0.0
        } else {
            2.0 * self.range / 2f64.powi(self.bits as i32)
        }
    }

    /// The anti-aliasing filter at the input rate `fs_in_hz`, if any.
    pub(crate) fn anti_alias(&self, fs_in_hz: f64) -> Result<Option<Cascade>, InputError> {
        if self.anti_alias_order == 0 {
            return Ok(None);
        }
        Cascade::butterworth(
            self.anti_alias_order,
            self.anti_alias_fraction * self.sample_rate_hz,
            fs_in_hz,
        )
        .map(Some)
        .map_err(|e| rename_field(e, "measurement.daq.anti_alias"))
    }

    /// Acquires `x` sampled at `fs_in_hz` (sample 0 at time 0): filtered, resampled at
    /// `j / sample_rate_hz` for every `j` whose kernel lies inside the record, quantised.
    pub(crate) fn acquire(&self, x: &[f64], fs_in_hz: f64) -> Result<Vec<f64>, InputError> {
        self.validate()?;
        let mut y = x.to_vec();
        if let Some(aa) = self.anti_alias(fs_in_hz)? {
            aa.apply(&mut y);
        }
        let mut out = resample(&y, fs_in_hz, self.sample_rate_hz);
        quantise(&mut out, self.bits, self.range);
        Ok(out)
    }
}

/// `x` (sampled at `fs_in`, sample 0 at time 0) evaluated at `j / fs_out`, `j = 0, 1, ...` while
/// the interpolation kernel stays inside the record (the first `a` input samples are not enough
/// history, so the first points are extrapolated with the kernel truncated and renormalised).
pub(crate) fn resample(x: &[f64], fs_in_hz: f64, fs_out_hz: f64) -> Vec<f64> {
    if x.is_empty() {
        return Vec::new();
    }
    let a = LANCZOS_A as f64;
    let last = (x.len() - 1) as f64;
    let ratio = fs_in_hz / fs_out_hz;
    let n_out = (last / ratio).floor() as usize + 1;
    (0..n_out)
        .map(|j| {
            let u = j as f64 * ratio;
            let i0 = u.floor() as i64;
            let frac = u - i0 as f64;
            if frac == 0.0 {
                return x[i0 as usize];
            }
            let (mut acc, mut wsum) = (0.0, 0.0);
            for k in (i0 + 1 - LANCZOS_A as i64)..=(i0 + LANCZOS_A as i64) {
                if k < 0 || k as f64 > last {
                    continue;
                }
                let d = u - k as f64;
                let w = sinc(d) * sinc(d / a);
                acc += w * x[k as usize];
                wsum += w;
            }
            acc / wsum
        })
        .collect()
}

fn sinc(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        let px = std::f64::consts::PI * x;
        px.sin() / px
    }
}

/// Rounds every value to the nearest of the `2^bits` levels `c LSB`,
/// `c = -2^(bits-1) ..= 2^(bits-1) - 1`, `LSB = 2 range / 2^bits`, clipping outside the range.
/// `bits = 0` leaves `x` unchanged.
pub(crate) fn quantise(x: &mut [f64], bits: u32, range: f64) {
    if bits == 0 {
        return;
    }
    let levels = 2f64.powi(bits as i32);
    let lsb = 2.0 * range / levels;
    let (lo, hi) = (-levels / 2.0, levels / 2.0 - 1.0);
    for v in x.iter_mut() {
        *v = (*v / lsb).round().clamp(lo, hi) * lsb;
    }
}
