//! A small radix-2 inverse FFT written with IEEE-exact operations only, for bit-reproducible
//! profile synthesis.
//!
//! rustfft picks SIMD kernels (AVX/FMA, SSE, NEON) at run time, so its rounding can differ between
//! machines; the platform `sin`/`cos` may differ in the last bit too. Here the twiddle factors come
//! from half-angle recursions (`cos(t/2) = sqrt((1 + cos t)/2)`, `sin(t/2) = sin t / (2 cos(t/2))`)
//! and products of them, and the butterflies use `+ - *` only; Rust never fuses multiply-adds on
//! its own, so the result is the same bit pattern on every IEEE-754 machine.

use rustfft::num_complex::Complex64;

/// `e^{+i 2 pi k / n}` for `k = 0 .. n/2` (`n` a power of two >= 2), error a few ulps.
fn twiddles(n: usize) -> Vec<Complex64> {
    let levels = n.trailing_zeros() as usize;
    // base[p] = e^{i 2 pi / 2^p}: p = 1 is -1, p = 2 is i, then half angles.
    let mut base = vec![Complex64::new(1.0, 0.0); levels + 1];
    if levels >= 1 {
        base[1] = Complex64::new(-1.0, 0.0);
    }
    if levels >= 2 {
        base[2] = Complex64::new(0.0, 1.0);
    }
    for p in 3..=levels {
        let prev = base[p - 1];
        let c = (0.5 * (1.0 + prev.re)).sqrt();
        base[p] = Complex64::new(c, prev.im / (2.0 * c));
    }
    let half = n / 2;
    let mut table = vec![Complex64::new(1.0, 0.0); half.max(1)];
    // table[k + 2^b] = table[k] * e^{i 2 pi 2^b / n}, and 2 pi 2^b / n = 2 pi / 2^(levels - b).
    let mut step = 1;
    let mut b = 0;
    while step < half {
        let w = base[levels - b];
        for k in 0..step {
            table[k + step] = table[k] * w;
        }
        step *= 2;
        b += 1;
    }
    table
}

/// In-place unnormalised inverse DFT `x_j <- sum_k x_k e^{+i 2 pi j k / n}`.
///
/// `data.len()` must be a power of two (checked by the caller; other lengths are left untouched and
/// `false` is returned).
pub(crate) fn inverse_fft_in_place(data: &mut [Complex64]) -> bool {
    let n = data.len();
    if n < 2 {
        return true;
    }
    if !n.is_power_of_two() {
        return false;
    }
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            data.swap(i, j);
        }
    }
    let table = twiddles(n);
    let mut len = 2;
    while len <= n {
        let stride = n / len;
        for start in (0..n).step_by(len) {
            for j in 0..len / 2 {
                let w = table[j * stride];
                let a = data[start + j];
                let b = data[start + j + len / 2] * w;
                data[start + j] = a + b;
                data[start + j + len / 2] = a - b;
            }
        }
        len *= 2;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::irregularity::rng::Xoshiro256StarStar;
    use rustfft::FftPlanner;

    #[test]
    fn matches_rustfft_inverse() {
        // Independent implementation: rustfft's inverse transform (also unnormalised).
        let mut rng = Xoshiro256StarStar::from_seed(3);
        for &n in &[2usize, 4, 8, 64, 1024, 65_536] {
            let input: Vec<Complex64> = (0..n)
                .map(|_| Complex64::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5))
                .collect();
            let mut mine = input.clone();
            assert!(inverse_fft_in_place(&mut mine));
            let mut theirs = input.clone();
            FftPlanner::new().plan_fft_inverse(n).process(&mut theirs);
            let scale = (n as f64).sqrt();
            let err = mine
                .iter()
                .zip(&theirs)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max);
            assert!(
                err < 1e-13 * scale * (n as f64).log2().max(1.0),
                "n {n}: {err}"
            );
        }
    }

    #[test]
    fn twiddles_are_on_the_unit_circle_at_the_right_angles() {
        let n = 1 << 16;
        let t = twiddles(n);
        for k in [0, 1, 7, 1000, n / 8, n / 4, n / 2 - 1] {
            let angle = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            assert!((t[k].re - angle.cos()).abs() < 1e-14, "k {k}");
            assert!((t[k].im - angle.sin()).abs() < 1e-14, "k {k}");
        }
    }

    #[test]
    fn rejects_non_power_of_two() {
        let mut d = vec![Complex64::new(1.0, 0.0); 6];
        assert!(!inverse_fft_in_place(&mut d));
    }
}
