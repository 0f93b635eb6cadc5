//! A generated vertical rail profile, stored on a fine grid and interpolated cheaply.
//!
//! Synthesis (random-phase harmonic series evaluated by an inverse FFT): on a periodic grid of
//! `N = 2^p` samples spaced `dx` (period `L = N dx`), harmonic `k` has the spatial frequency
//! `Omega_k = k dOmega`, `dOmega = 2 pi / L`, and
//! `z_0(x) = sum_k A_k cos(Omega_k x + phi_k)` with `phi_k` uniform in `[0, 2 pi)` from the seed and
//! `A_k = sqrt(2 sigma_k^2)`, `sigma_k^2 = int S_v dOmega` over the bin `[Omega_k - dOmega/2,
//! Omega_k + dOmega/2]` clipped to the band. With the one-sided PSD this gives the variance
//! `A_k^2 / 2 = sigma_k^2` per harmonic, so the profile's mean square over one period equals the
//! integral of `S_v` over the band exactly (up to the bin quadrature, a few 1e-9). The slope `d z_0/dx` is
//! synthesised from the same coefficients (spectral derivative), not by differencing.
//!
//! Sign: `z_0` is positive **downward** (a dip of the rail surface), the convention of
//! [`crate::contact`]: put it straight into `dz = z_w - z_r - z_0`. The wheel's vertical velocity
//! input is `d z_0/dt = slope(x) * v`.
//!
//! Between samples a cubic Hermite interpolant through the stored values and slopes gives an
//! elevation that is C1 and a slope that is continuous (no jumps in the wheel velocity input).
//! Positions are taken modulo the period (>= the requested length), so wheels behind the origin or
//! past the end see a continuous, periodic profile.

use std::f64::consts::TAU;

use rustfft::num_complex::Complex64;

use super::dft::inverse_fft_in_place;
use super::params::IrregularityParams;
use super::rng::Xoshiro256StarStar;
use super::spectrum::{band_variance_simpson, class_roughness};
use crate::InputError;

/// Most samples a profile may hold (2^23, 128 MiB for elevation and slope).
pub(crate) const MAX_SAMPLES: usize = 1 << 23;

/// Simpson half-panels per frequency bin (8 panels: relative error below 3e-9 on the lowest bin).
const SIMPSON_HALF_PANELS: usize = 4;

/// A rail vertical profile `z_0(x)` (m, positive downward) with its slope, ready for evaluation at
/// every integration step.
#[derive(Debug, Clone, PartialEq)]
pub struct IrregularityProfile {
    spacing_m: f64,
    inv_spacing: f64,
    period_m: f64,
    /// `z_0` at `x = j dx`, m (empty for a smooth rail).
    elevation: Vec<f64>,
    /// `d z_0 / dx` at `x = j dx`, - (empty for a smooth rail).
    slope: Vec<f64>,
}

impl IrregularityProfile {
    /// A perfectly smooth rail: elevation and slope 0 everywhere.
    pub(crate) fn none() -> Self {
        Self {
            spacing_m: 1.0,
            inv_spacing: 1.0,
            period_m: f64::INFINITY,
            elevation: Vec::new(),
            slope: Vec::new(),
        }
    }

    /// Longest length of line a profile of `params` can cover (m): [`MAX_SAMPLES`] samples at
    /// its spacing (about 210 km at the default 0.025 m).
    pub(crate) fn longest_length_m(params: &IrregularityParams) -> f64 {
        MAX_SAMPLES as f64 * params.sample_spacing_m
    }

    /// Generate the profile of `params` covering at least `length_m` of track (m).
    ///
    /// The period is the next power-of-two number of samples above `max(length_m, 4 *
    /// max_wavelength_m)`, so the longest wave fits at least four times. Class 0 gives
    /// [`IrregularityProfile::none`]. Errors: invalid parameters, or a non-positive length or one
    /// needing more than [`MAX_SAMPLES`] samples.
    pub fn generate(params: &IrregularityParams, length_m: f64) -> Result<Self, InputError> {
        params.validate()?;
        InputError::check_positive("irregularity profile length_m", length_m)?;
        if params.class == 0 {
            return Ok(Self::none());
        }
        let dx = params.sample_spacing_m;
        let needed = (length_m.max(4.0 * params.max_wavelength_m) / dx).ceil();
        if needed > MAX_SAMPLES as f64 {
            return Err(InputError::new(
                "irregularity profile length_m",
                length_m,
                format!("needs {needed} samples at sample_spacing_m = {dx}; at most {MAX_SAMPLES}"),
            ));
        }
        let n = (needed as usize).max(2).next_power_of_two();
        let coefficients = spectral_coefficients(params, n);
        let mut data = coefficients.clone();
        inverse_fft_in_place(&mut data);
        let elevation: Vec<f64> = data.iter().map(|c| c.re).collect();
        let d_omega = TAU / (n as f64 * dx);
        for (k, c) in coefficients.iter().enumerate() {
            // d/dx of C e^{i Omega x} is i Omega C e^{i Omega x}.
            let omega = k as f64 * d_omega;
            data[k] = Complex64::new(-omega * c.im, omega * c.re);
        }
        inverse_fft_in_place(&mut data);
        let slope: Vec<f64> = data.iter().map(|c| c.re).collect();
        Ok(Self {
            spacing_m: dx,
            inv_spacing: 1.0 / dx,
            period_m: n as f64 * dx,
            elevation,
            slope,
        })
    }

    /// Irregularity `z_0(x)` (m, positive downward = dip of the rail) at the track position `x_m`.
    #[inline]
    pub(crate) fn elevation_m(&self, x_m: f64) -> f64 {
        self.sample(x_m).0
    }

    /// Slope `d z_0 / dx` (-) at `x_m`; the wheel's vertical input velocity is `slope * v`.
    #[inline]
    pub fn slope(&self, x_m: f64) -> f64 {
        self.sample(x_m).1
    }

    /// `(z_0, d z_0/dx)` at `x_m` with one grid look-up (cubic Hermite on values and slopes).
    #[inline]
    pub fn sample(&self, x_m: f64) -> (f64, f64) {
        let n = self.elevation.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        let u = x_m * self.inv_spacing;
        let cell = crate::simd::floor(u);
        let t = u - cell;
        // n is a power of two: masking the two's-complement index is the Euclidean modulo.
        let i = (cell as i64 as usize) & (n - 1);
        let j = (i + 1) & (n - 1);
        let (z0, z1) = (self.elevation[i], self.elevation[j]);
        let (s0, s1) = (
            self.slope[i] * self.spacing_m,
            self.slope[j] * self.spacing_m,
        );
        let t2 = t * t;
        let t3 = t2 * t;
        let z = (2.0 * t3 - 3.0 * t2 + 1.0) * z0
            + (t3 - 2.0 * t2 + t) * s0
            + (3.0 * t2 - 2.0 * t3) * z1
            + (t3 - t2) * s1;
        let dz_dt = (6.0 * t2 - 6.0 * t) * (z0 - z1)
            + (3.0 * t2 - 4.0 * t + 1.0) * s0
            + (3.0 * t2 - 2.0 * t) * s1;
        (z, dz_dt * self.inv_spacing)
    }

    /// True for a smooth rail (class 0).
    pub fn is_none(&self) -> bool {
        self.elevation.is_empty()
    }

    /// Period of the profile (m); infinite for a smooth rail.
    pub fn period_m(&self) -> f64 {
        self.period_m
    }

    /// Grid spacing (m).
    pub fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    /// Stored samples `z_0(j dx)` (m), `j = 0 .. N`.
    pub fn elevation_samples_m(&self) -> &[f64] {
        &self.elevation
    }

    /// Stored slopes `d z_0/dx (j dx)` (-).
    pub fn slope_samples(&self) -> &[f64] {
        &self.slope
    }

    /// Root mean square of the stored samples over one period (m); 0 for a smooth rail.
    pub fn rms_m(&self) -> f64 {
        if self.elevation.is_empty() {
            return 0.0;
        }
        let sum: f64 = self.elevation.iter().map(|z| z * z).sum();
        (sum / self.elevation.len() as f64).sqrt()
    }
}

/// Coefficients `C_k = A_k e^{i phi_k}` (m) for `k = 0 .. n` on the grid of `n` samples spaced
/// `params.sample_spacing_m`; zero outside the band. Phases are drawn in increasing `k`.
pub(crate) fn spectral_coefficients(params: &IrregularityParams, n: usize) -> Vec<Complex64> {
    let mut c = vec![Complex64::new(0.0, 0.0); n];
    if class_roughness(params.class).is_none() {
        return c;
    }
    let d_omega = TAU / (n as f64 * params.sample_spacing_m);
    let lo = TAU / params.max_wavelength_m;
    let hi = TAU / params.min_wavelength_m;
    let mut rng = Xoshiro256StarStar::from_seed(params.seed);
    let k_first = ((lo / d_omega - 0.5).ceil().max(1.0)) as usize;
    let k_last = ((hi / d_omega + 0.5).floor() as usize).min(n / 2 - 1);
    for (k, ck) in c.iter_mut().enumerate().take(k_last + 1).skip(k_first) {
        let centre = k as f64 * d_omega;
        let bin_lo = (centre - 0.5 * d_omega).max(lo);
        let bin_hi = (centre + 0.5 * d_omega).min(hi);
        let variance = band_variance_simpson(params.class, bin_lo, bin_hi, SIMPSON_HALF_PANELS);
        let amplitude = (2.0 * variance).sqrt();
        let (cos_phi, sin_phi) = rng.next_unit_phasor();
        *ck = Complex64::new(amplitude * cos_phi, amplitude * sin_phi);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::irregularity::spectrum::american_vertical_psd;
    use rustfft::FftPlanner;

    /// Closed-form variance of the American vertical spectrum of `class` over `[lo, hi]` (m^2):
    /// S = k A [1/W^2 - 1/(W^2 + Wc^2)] integrates to k A [-1/W - atan(W/Wc)/Wc].
    fn band_variance(class: u8, lo: f64, hi: f64) -> f64 {
        let a = 1e-4 * 0.25 * [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339][class as usize - 1];
        let wc = 0.8245;
        let f = |w: f64| -1.0 / w - (w / wc).atan() / wc;
        a * (f(hi) - f(lo))
    }

    /// Closed-form mean square slope over `[lo, hi]`: int W^2 S dW = k A Wc [atan(W/Wc)].
    fn band_slope_variance(class: u8, lo: f64, hi: f64) -> f64 {
        let a = 1e-4 * 0.25 * [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339][class as usize - 1];
        let wc = 0.8245;
        a * wc * ((hi / wc).atan() - (lo / wc).atan())
    }

    /// Welch estimate of the one-sided PSD (m^2/(rad/m)) with a periodic Hann window, segments of
    /// `m` samples and 50 % overlap; returns (bin spacing in rad/m, PSD per bin k = 0 .. m/2).
    fn welch(z: &[f64], dx: f64, m: usize) -> (f64, Vec<f64>) {
        let fft = FftPlanner::new().plan_fft_forward(m);
        let window: Vec<f64> = (0..m)
            .map(|j| 0.5 * (1.0 - (TAU * j as f64 / m as f64).cos()))
            .collect();
        let w2: f64 = window.iter().map(|w| w * w).sum();
        let mut acc = vec![0.0; m / 2 + 1];
        let mut segments = 0;
        let mut start = 0;
        let mut buf = vec![Complex64::new(0.0, 0.0); m];
        while start + m <= z.len() {
            for j in 0..m {
                buf[j] = Complex64::new(z[start + j] * window[j], 0.0);
            }
            fft.process(&mut buf);
            for (a, x) in acc.iter_mut().zip(&buf) {
                *a += x.norm_sqr();
            }
            segments += 1;
            start += m / 2;
        }
        // Two-sided PSD per cycle/m is dx |X|^2 / sum(w^2); one-sided doubles it, per rad/m
        // divides by 2 pi.
        let scale = 2.0 * dx / (w2 * TAU * segments as f64);
        (
            TAU / (m as f64 * dx),
            acc.iter().map(|a| a * scale).collect(),
        )
    }

    fn band_power(d_omega: f64, psd: &[f64], lo: f64, hi: f64) -> f64 {
        psd.iter()
            .enumerate()
            .filter(|(k, _)| {
                let w = *k as f64 * d_omega;
                w >= lo && w < hi
            })
            .map(|(_, s)| s * d_omega)
            .sum()
    }

    #[test]
    fn welch_psd_matches_the_class_formula_per_octave_and_vanishes_outside_the_band() {
        // 20 km of class 6 (docs/model.md section 7): octave-band powers of a Welch estimate (63 Hann segments of
        // 819 m) against the closed-form integral of S_v, within 30 % (issue 4); outside the
        // 0.5..50 m band less than 1 % of what the formula would put there.
        let params = IrregularityParams::default();
        let profile = IrregularityProfile::generate(&params, 20_000.0).unwrap();
        let dx = params.sample_spacing_m;
        let (d_omega, psd) = welch(profile.elevation_samples_m(), dx, 1 << 15);
        let lo = TAU / params.max_wavelength_m;
        let hi = TAU / params.min_wavelength_m;
        let mut octave_lo = lo;
        let mut octaves = 0;
        while 2.0 * octave_lo <= hi {
            let measured = band_power(d_omega, &psd, octave_lo, 2.0 * octave_lo);
            let expected = band_variance(6, octave_lo, 2.0 * octave_lo);
            let ratio = measured / expected;
            println!("octave from {octave_lo:.4} rad/m: measured/formula = {ratio:.4}");
            assert!(
                (ratio - 1.0).abs() < 0.3,
                "octave from {octave_lo} rad/m: ratio {ratio}"
            );
            octave_lo *= 2.0;
            octaves += 1;
        }
        assert_eq!(octaves, 6);
        for (a, b) in [(lo / 4.0, lo / 2.0), (2.0 * hi, 4.0 * hi)] {
            let measured = band_power(d_omega, &psd, a, b);
            let formula = band_variance(6, a, b);
            println!(
                "outside [{a:.4}, {b:.4}] rad/m: measured/formula = {:.2e}",
                measured / formula
            );
            assert!(
                measured < 0.01 * formula,
                "[{a}, {b}]: {measured} vs {formula}"
            );
        }
        // Spot check of the PSD level itself at Omega_c (bins averaged over +-5 %).
        let (a, b) = (0.8245 * 0.95, 0.8245 * 1.05);
        let mean_psd = band_power(d_omega, &psd, a, b) / (b - a);
        let ratio = mean_psd / american_vertical_psd(6, 0.8245);
        println!(
            "PSD at Omega_c: measured/formula = {ratio:.4}; RMS {:.4} mm",
            1e3 * profile.rms_m()
        );
        assert!((ratio - 1.0).abs() < 0.3, "PSD at Omega_c: ratio {ratio}");
    }

    #[test]
    fn mean_square_over_a_period_equals_the_band_integral() {
        // Parseval: one-sided PSD integrated over the band (closed form) = mean square of z_0,
        // exact up to the bin quadrature (3e-9) and rounding, so the tolerance is 1e-6, not "a few
        // percent". The slope puts Omega_k^2 sigma_k^2 in harmonic k: a midpoint rule for
        // int Omega^2 S dOmega with bins of dOmega = 2 pi / 819.2 m = 7.7e-3 rad/m, whose relative
        // error is O((dOmega / Omega)^2) ~ 1e-4 at the low end of the band: tolerance 1e-3.
        for class in [1u8, 4, 6] {
            let params = IrregularityParams {
                class,
                seed: 99,
                ..Default::default()
            };
            let p = IrregularityProfile::generate(&params, 500.0).unwrap();
            let lo = TAU / params.max_wavelength_m;
            let hi = TAU / params.min_wavelength_m;
            let ms = p.rms_m().powi(2);
            let expected = band_variance(class, lo, hi);
            assert!(
                (ms / expected - 1.0).abs() < 1e-6,
                "class {class}: {ms} vs {expected}"
            );
            let n = p.slope_samples().len() as f64;
            let ms_slope: f64 = p.slope_samples().iter().map(|s| s * s).sum::<f64>() / n;
            let expected = band_slope_variance(class, lo, hi);
            let rel = ms_slope / expected - 1.0;
            assert!(
                rel.abs() < 1e-3,
                "slope class {class}: {ms_slope} vs {expected}"
            );
        }
    }

    #[test]
    fn same_seed_same_bits_other_seed_other_profile() {
        let a = IrregularityParams {
            seed: 5,
            ..Default::default()
        };
        let p1 = IrregularityProfile::generate(&a, 300.0).unwrap();
        let p2 = IrregularityProfile::generate(&a, 300.0).unwrap();
        let bits = |p: &IrregularityProfile| -> Vec<u64> {
            p.elevation_samples_m()
                .iter()
                .map(|z| z.to_bits())
                .collect()
        };
        assert_eq!(bits(&p1), bits(&p2));
        let b = IrregularityParams {
            seed: 6,
            ..Default::default()
        };
        let p3 = IrregularityProfile::generate(&b, 300.0).unwrap();
        let differing = bits(&p1)
            .iter()
            .zip(bits(&p3))
            .filter(|(x, y)| *x != y)
            .count();
        assert!(differing > p1.elevation_samples_m().len() * 9 / 10);
    }

    #[test]
    fn interpolation_matches_the_direct_harmonic_sum() {
        // Evaluate sum_k A_k cos(Omega_k x + phi_k) directly (libm cos) at off-grid points and
        // compare with the FFT synthesis + Hermite interpolation. Hermite error on the shortest wave
        // (20 samples) is ~ (2 pi / 20)^4 / 384 = 2.5e-5 of its amplitude.
        let params = IrregularityParams {
            class: 3,
            seed: 17,
            ..Default::default()
        };
        let p = IrregularityProfile::generate(&params, 200.0).unwrap();
        let n = p.elevation_samples_m().len();
        let coeffs = spectral_coefficients(&params, n);
        let d_omega = TAU / p.period_m();
        let rms = p.rms_m();
        let slope_rms = {
            let s = p.slope_samples();
            (s.iter().map(|v| v * v).sum::<f64>() / s.len() as f64).sqrt()
        };
        for &x in &[0.0, 0.0123, 3.3333, 17.77, 123.456, 199.99] {
            let (mut z, mut s) = (0.0, 0.0);
            for (k, c) in coeffs.iter().enumerate() {
                let w = k as f64 * d_omega;
                let (sin, cos) = (w * x).sin_cos();
                z += c.re * cos - c.im * sin;
                s += -w * (c.re * sin + c.im * cos);
            }
            let (zi, si) = p.sample(x);
            assert!((zi - z).abs() < 1e-4 * rms, "x {x}: {zi} vs {z}");
            assert!(
                (si - s).abs() < 2e-3 * slope_rms,
                "x {x}: slope {si} vs {s}"
            );
        }
    }

    #[test]
    fn slope_is_the_derivative_and_the_profile_is_periodic() {
        let p = IrregularityProfile::generate(&IrregularityParams::default(), 300.0).unwrap();
        let h = 1e-4;
        for &x in &[1.01, 57.3, 250.0, -12.34] {
            let numeric = (p.elevation_m(x + h) - p.elevation_m(x - h)) / (2.0 * h);
            let s = p.slope(x);
            assert!(
                (numeric - s).abs() < 1e-6 * s.abs().max(1e-4),
                "x {x}: {numeric} vs {s}"
            );
        }
        // Continuity across a grid node and the periodic wrap.
        let node = 40.0 * p.spacing_m();
        let (a, b) = (p.sample(node - 1e-9), p.sample(node + 1e-9));
        // Over 2e-9 m the elevation moves by slope * 2e-9 (< 1e-11 m for slopes below 5e-3).
        assert!(
            (a.0 - b.0).abs() < 1e-11 && (a.1 - b.1).abs() < 1e-8,
            "{a:?} {b:?}"
        );
        let period = p.period_m();
        assert!(period >= 300.0);
        assert!((p.elevation_m(12.5) - p.elevation_m(12.5 + period)).abs() < 1e-12);
        assert!((p.elevation_m(-0.01) - p.elevation_m(period - 0.01)).abs() < 1e-12);
    }

    #[test]
    fn class_zero_is_a_smooth_rail_and_bad_lengths_are_rejected() {
        let p = IrregularityProfile::generate(&IrregularityParams::none(), 1000.0).unwrap();
        assert!(p.is_none());
        assert_eq!(p.sample(12.3), (0.0, 0.0));
        assert_eq!(p.rms_m(), 0.0);
        let params = IrregularityParams::default();
        for bad in [0.0, -5.0, f64::NAN, 1e9] {
            let msg = IrregularityProfile::generate(&params, bad)
                .unwrap_err()
                .to_string();
            assert!(msg.contains("length_m"), "{msg}");
        }
    }
}
