//! Order spectrum of a one-revolution waveform (rustfft) and order-bin filtering.
//!
//! A waveform of `M` points over one shaft revolution has the DFT
//! `X_k = sum_j a_j exp(-2 pi i j k / M)`; bin `k` is shaft order `k` (k cycles per revolution).
//! For a real waveform `X_{M-k} = conj(X_k)`, so order `k` (0 < k < M/2) lives in the two bins
//! `k` and `M - k`; orders 0 and `M/2` have one bin each. The single-sided amplitude of order `k`
//! is `A_0 = |X_0| / M`, `A_k = 2 |X_k| / M` (0 < k < M/2), `A_{M/2} = |X_{M/2}| / M`, so that
//! `c cos(k theta + phi)` has `A_k = c` (Randall, "Vibration-based condition monitoring", 2011, ch. 3).

use std::sync::Arc;

use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};

use crate::InputError;

/// Forward and inverse FFT plans for waveforms of one length `M`.
pub struct OrderFft {
    len: usize,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
}

impl std::fmt::Debug for OrderFft {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "OrderFft {{ len: {} }}", self.len)
    }
}

impl OrderFft {
    /// Plans the transforms for waveforms of `len` points (even, >= 4).
    pub fn new(len: usize) -> Result<Self, InputError> {
        if len < 4 || len % 2 != 0 {
            return Err(InputError::new(
                "spectrum.len",
                len,
                "must be even and >= 4",
            ));
        }
        let mut planner = FftPlanner::new();
        Ok(Self {
            len,
            forward: planner.plan_fft_forward(len),
            inverse: planner.plan_fft_inverse(len),
        })
    }

    /// Number of points `M` per waveform.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Always false (a plan has at least 4 points); present for API symmetry with `len`.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Highest order represented, `M / 2` (the Nyquist order).
    pub(crate) fn nyquist_order(&self) -> usize {
        self.len / 2
    }

    /// Unnormalised DFT `X_k` of the real waveform `x` (length `M`).
    pub fn forward(&self, x: &[f64]) -> Result<Vec<Complex64>, InputError> {
        self.check_len(x.len())?;
        let mut buf: Vec<Complex64> = x.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        self.forward.process(&mut buf);
        Ok(buf)
    }

    /// Inverse DFT divided by `M`, real part (the input must be conjugate-symmetric, as every
    /// spectrum filtered by [`zero_order_bins`] or [`keep_order_bins`] is).
    pub(crate) fn inverse_real(&self, mut spec: Vec<Complex64>) -> Result<Vec<f64>, InputError> {
        self.check_len(spec.len())?;
        self.inverse.process(&mut spec);
        let scale = 1.0 / self.len as f64;
        Ok(spec.iter().map(|c| c.re * scale).collect())
    }

    /// Complex inverse DFT divided by `M` (for analytic signals).
    pub(crate) fn inverse_complex(
        &self,
        mut spec: Vec<Complex64>,
    ) -> Result<Vec<Complex64>, InputError> {
        self.check_len(spec.len())?;
        self.inverse.process(&mut spec);
        let scale = 1.0 / self.len as f64;
        spec.iter_mut().for_each(|c| *c *= scale);
        Ok(spec)
    }

    /// Single-sided order amplitudes `A_0..=A_{M/2}` of `x` (see the module doc).
    pub fn amplitudes(&self, x: &[f64]) -> Result<Vec<f64>, InputError> {
        Ok(order_amplitudes(&self.forward(x)?))
    }

    /// `x` with the given shaft orders removed (both bins of each order zeroed), back in the
    /// angle domain.
    pub fn zero_orders(&self, x: &[f64], orders: &[usize]) -> Result<Vec<f64>, InputError> {
        let mut spec = self.forward(x)?;
        zero_order_bins(&mut spec, orders)?;
        self.inverse_real(spec)
    }

    fn check_len(&self, n: usize) -> Result<(), InputError> {
        if n == self.len {
            Ok(())
        } else {
            Err(InputError::new(
                "spectrum.input.len",
                n,
                format!("must equal the planned length {}", self.len),
            ))
        }
    }
}

/// Single-sided amplitudes `A_0..=A_{M/2}` from a full DFT of length `M` (module doc formula).
pub fn order_amplitudes(spec: &[Complex64]) -> Vec<f64> {
    let m = spec.len();
    let half = m / 2;
    (0..=half)
        .map(|k| {
            let factor = if k == 0 || 2 * k == m { 1.0 } else { 2.0 };
            factor * spec[k].norm() / m as f64
        })
        .collect()
}

/// The DFT bins that carry shaft order `k` in a spectrum of length `m`: `k` and `m - k`
/// (one bin for `k = 0` and `k = m/2`).
pub(crate) fn order_bins(k: usize, m: usize) -> Result<(usize, Option<usize>), InputError> {
    if 2 * k > m {
        return Err(InputError::new(
            "spectrum.order",
            k,
            format!("must be <= the Nyquist order {}", m / 2),
        ));
    }
    let mirror = (k != 0 && 2 * k != m).then_some(m - k);
    Ok((k, mirror))
}

/// Sets both bins of every listed order to zero (the waveform stays real).
pub(crate) fn zero_order_bins(spec: &mut [Complex64], orders: &[usize]) -> Result<(), InputError> {
    let m = spec.len();
    for &k in orders {
        let (b, mirror) = order_bins(k, m)?;
        spec[b] = Complex64::new(0.0, 0.0);
        if let Some(b2) = mirror {
            spec[b2] = Complex64::new(0.0, 0.0);
        }
    }
    Ok(())
}

/// Zeroes every bin except both bins of the listed orders.
pub(crate) fn keep_order_bins(spec: &mut [Complex64], orders: &[usize]) -> Result<(), InputError> {
    let m = spec.len();
    let mut keep = vec![false; m];
    for &k in orders {
        let (b, mirror) = order_bins(k, m)?;
        keep[b] = true;
        if let Some(b2) = mirror {
            keep[b2] = true;
        }
    }
    for (c, &k) in spec.iter_mut().zip(&keep) {
        if !k {
            *c = Complex64::new(0.0, 0.0);
        }
    }
    Ok(())
}

/// Single-sided amplitude spectrum of a uniformly sampled time signal `x` (interval `dt_s`):
/// frequencies `k / (N dt)` \[Hz\] and amplitudes in the unit of `x`, `k = 0..=N/2` (`N` the
/// even number of samples used: the last one is dropped when `x` has an odd length). The mean is
/// removed and a Hann window `w_j = (1 - cos(2 pi j / N)) / 2` applied, with its coherent gain
/// (1/2) divided out, so that a sine of amplitude `c` on a bin reads `c` (Randall 2011,
/// sec. 3.6). What `locogear plot` draws in dB.
pub fn amplitude_spectrum_hz(x: &[f64], dt_s: f64) -> Result<(Vec<f64>, Vec<f64>), InputError> {
    InputError::check_positive("spectrum.dt_s", dt_s)?;
    let n = x.len() - x.len() % 2;
    let fft = OrderFft::new(n)?;
    let mean = x[..n].iter().sum::<f64>() / n as f64;
    let tau = std::f64::consts::TAU;
    let windowed: Vec<f64> = x[..n]
        .iter()
        .enumerate()
        .map(|(j, &v)| (v - mean) * 0.5 * (1.0 - (tau * j as f64 / n as f64).cos()))
        .collect();
    let amplitudes: Vec<f64> = fft.amplitudes(&windowed)?.iter().map(|a| 2.0 * a).collect();
    let df = 1.0 / (n as f64 * dt_s);
    let freqs = (0..amplitudes.len()).map(|k| k as f64 * df).collect();
    Ok((freqs, amplitudes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosine_amplitude_lands_on_its_order() {
        // c cos(k theta + phi) has single-sided amplitude c at order k (module doc formula).
        let m = 256;
        let fft = OrderFft::new(m).unwrap();
        let x: Vec<f64> = (0..m)
            .map(|j| {
                let th = std::f64::consts::TAU * j as f64 / m as f64;
                0.5 + 2.0 * (7.0 * th + 0.3).cos() + 0.25 * (128.0 * th).cos()
            })
            .collect();
        let a = fft.amplitudes(&x).unwrap();
        assert_eq!(a.len(), 129);
        assert!((a[0] - 0.5).abs() < 1e-12);
        assert!((a[7] - 2.0).abs() < 1e-12);
        assert!((a[128] - 0.25).abs() < 1e-12);
        let others: f64 = a
            .iter()
            .enumerate()
            .filter(|(k, _)| ![0, 7, 128].contains(k))
            .map(|(_, v)| v.abs())
            .fold(0.0, f64::max);
        assert!(others < 1e-12);
        assert!(fft.zero_orders(&x, &[129]).is_err());
        assert!(fft.forward(&x[..10]).is_err());
    }

    #[test]
    fn the_hann_spectrum_reads_a_tone_amplitude_on_its_bin() {
        // 2.5 sin(2 pi 125 t) + 0.5 at 1 kHz for 1.024 s: 125 Hz is bin 128 (df = 1/1.024 s).
        let (dt, n) = (1e-3, 1024);
        let f0 = 128.0 / (n as f64 * dt);
        let x: Vec<f64> = (0..n)
            .map(|j| 0.5 + 2.5 * (std::f64::consts::TAU * f0 * j as f64 * dt).sin())
            .collect();
        let (f, a) = amplitude_spectrum_hz(&x, dt).unwrap();
        assert_eq!(f.len(), n / 2 + 1);
        assert!((f[128] - f0).abs() < 1e-12);
        assert!((a[128] - 2.5).abs() < 1e-9, "{}", a[128]);
        // The Hann window leaks into the two neighbours only, at half the amplitude each.
        assert!((a[127] - 1.25).abs() < 1e-9 && (a[129] - 1.25).abs() < 1e-9);
        assert!(a[0] < 1e-9, "mean removed: {}", a[0]);
        assert!(a[140] < 1e-9);
        assert!(amplitude_spectrum_hz(&x, 0.0).is_err());
    }
}
