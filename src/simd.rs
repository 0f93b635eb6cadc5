//! Run-time choice of the vector width of the hot loops (track, integrator, mode shapes), and
//! the two elementary functions of the step that the baseline x86-64 computes without a library
//! call: a floor ([`floor`]) and a sine and cosine for the moderate arguments of the rail mode
//! shapes ([`sin_cos`]).
//!
//! The binaries and the FMU libraries are built for the baseline x86-64 (SSE2, two `f64` per
//! instruction) so that they run on any x86-64 processor. The loops that dominate a time step
//! (the track's spring forces, the integrator's update and finiteness check, the rail mode
//! shapes under the wheels and their projections) are compiled a second time for AVX2 (four
//! `f64` per instruction) with the `multiversion` crate, which selects the version once per
//! function at its first call from the processor's CPUID (`is_x86_feature_detected!`, cached in
//! an atomic). Other processors and architectures run the baseline version.
//!
//! **The same bits either way.** Rust never contracts `a * b + c` into a fused multiply-add,
//! and none of these loops reorders a sum (a reduction runs in explicit partial sums, the same
//! lanes in both versions), so every entry is the same sequence of roundings in both versions:
//! a run gives bit-identical responses on a processor with AVX2 and on one without. The unit
//! tests `vector_kernel_tests` check each kernel against its formula written per entry, to the
//! bit, on whichever version the test machine runs; `locogear simulate` wrote the same
//! responses.csv byte for byte before and after the kernels were multiversioned.
//!
//! The cache of the choice is the one process-wide state: written once with a value that only
//! depends on the processor, it is the same for every FMU instance (like the standard library's
//! own feature-detection cache), so instances stay independent.

/// The widest vector extension the multiversioned loops use on this processor: `"avx2"` or
/// `"baseline"` (SSE2 on x86-64, the architecture's default elsewhere).
pub fn active_level() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("avx")
        {
            return "avx2";
        }
    }
    "baseline"
}

/// `x.floor()` without the library call: the baseline x86-64 has no rounding instruction
/// (`roundsd` is SSE4.1), so `f64::floor` compiles to a call into libm, which the table look-ups
/// of the step (mesh stiffness, rail irregularity) make several times per step. For `|x| <
/// 2^52` the truncation `t = x as i64 as f64` is exact and `floor x = t - 1` if `t > x`, else `t`,
/// with the sign of `x` (so `-0.0` stays `-0.0`); larger magnitudes, infinities and NaN are
/// returned as they are, as `floor` does. Equal to `f64::floor` bit for bit (tested).
#[inline(always)]
pub fn floor(x: f64) -> f64 {
    // 2^52: from here on every f64 is a whole number.
    const WHOLE_FROM: f64 = 4_503_599_627_370_496.0;
    if x.abs() < WHOLE_FROM {
        let t = x as i64 as f64;
        let below = if t > x { t - 1.0 } else { t };
        below.copysign(x)
    } else {
        x
    }
}

/// `(sin x, cos x)` with an error below one ulp plus `1e-21` absolute, for `|x| < 1e5`, in
/// about a third of the instructions of the library's `sin_cos` (which the rail mode shapes
/// under the wheels call eight times a step); other arguments (and NaN) go to the library.
///
/// Method (Cody and Waite's reduction, then the minimax kernels of Sun's fdlibm `k_sin.c` and
/// `k_cos.c`, whose coefficients are used here; docs/model.md section 6.1):
/// - `n = round(x 2 / pi)`, rounded by adding and subtracting `1.5 2^52`; the quadrant `n mod 4`
///   is the low bits of the sum;
/// - `r = x - n P1 - n P2` with `P1` the first 33 bits of `pi / 2` (so `n P1` and the first
///   difference are exact for `|n| < 2^20`) and `P2` the next 53, carried as a head `r` and a
///   tail `t` (an exact two-sum): the reduced argument is off by at most `|n| 2^-87 +
///   ulp(n P2) < 1e-21` absolute;
/// - `sin r = r + r^3 (S1 + r^2 (S2 + ... S6 r^8))` and `cos r = 1 - r^2 / 2 + r^4 (C1 + ... C6
///   r^10)` on `|r| <= pi / 4`, each with the first-order correction of the tail;
/// - the quadrant rotates the pair: `(s, c)`, `(c, -s)`, `(-s, -c)`, `(-c, s)`.
///
/// The constants are fdlibm's, written in their shortest round-trip decimal form (the same f64).
/// Scalar code without fused multiply-adds: the same bits on every x86-64 (tested against the
/// library's `sin_cos` to 2 ulp over `|x| < 1e5`).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < SIN_COS_REDUCED_BELOW {
        let (r, tail, quadrant) = reduce_by_half_pi(x);
        rotate_to_quadrant(kernel_sin(r, tail), kernel_cos(r, tail), quadrant)
    } else {
        x.sin_cos() // beyond the reduction's range, infinities and NaN
    }
}

/// [`sin_cos`] of two arguments at once, bit for bit the same values: the lanes run the same
/// operations side by side (no branch on the quadrant), which the baseline's two-wide vectors
/// do together; the seeds of the rail mode shapes need `e^{i theta}` and `e^{i 8 theta}`.
#[inline(always)]
pub fn sin_cos_pair(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let in_range = x[0].abs() < SIN_COS_REDUCED_BELOW && x[1].abs() < SIN_COS_REDUCED_BELOW;
    if !in_range {
        let (a, b) = (sin_cos(x[0]), sin_cos(x[1]));
        return ([a.0, b.0], [a.1, b.1]);
    }
    let (mut s, mut c) = ([0.0; 2], [0.0; 2]);
    for j in 0..2 {
        let (r, tail, quadrant) = reduce_by_half_pi(x[j]);
        (s[j], c[j]) = rotate_to_quadrant(kernel_sin(r, tail), kernel_cos(r, tail), quadrant);
    }
    (s, c)
}

/// Arguments below this use [`reduce_by_half_pi`] (`|n| < 2^17`); others go to the library.
const SIN_COS_REDUCED_BELOW: f64 = 1.0e5;

/// `x = n pi / 2 + r + tail` with `|r| <= pi / 4` and the quadrant `n mod 4` (for `|x| <`
/// [`SIN_COS_REDUCED_BELOW`]; see [`sin_cos`]).
#[inline(always)]
fn reduce_by_half_pi(x: f64) -> (f64, f64, u64) {
    /// `1.5 2^52`: adding and subtracting it rounds to a whole number, ties to even.
    const TO_INTEGER: f64 = 6_755_399_441_055_744.0;
    const P1: f64 = 1.5707963267341256;
    const P2: f64 = 6.077100506506192e-11;
    let shifted = x * std::f64::consts::FRAC_2_PI + TO_INTEGER;
    let quadrant = shifted.to_bits() & 3;
    let n = shifted - TO_INTEGER;
    let head = x - n * P1;
    let w = n * P2;
    let r = head - w;
    (r, (head - r) - w, quadrant)
}

/// `(sin, cos)` of `r + q pi / 2` from those of `r`: `(s, c)`, `(c, -s)`, `(-s, -c)`, `(-c, s)`
/// for `q = 0..3`, as bit operations (a swap mask and sign flips) so that lanes need no branch.
#[inline(always)]
fn rotate_to_quadrant(s: f64, c: f64, q: u64) -> (f64, f64) {
    let swap = 0u64.wrapping_sub(q & 1);
    let (s_bits, c_bits) = (s.to_bits(), c.to_bits());
    let sin_bits = (c_bits & swap) | (s_bits & !swap);
    let cos_bits = (s_bits & swap) | (c_bits & !swap);
    let (sin_sign, cos_sign) = ((q & 2) << 62, ((q + 1) & 2) << 62);
    (
        f64::from_bits(sin_bits ^ sin_sign),
        f64::from_bits(cos_bits ^ cos_sign),
    )
}

/// `sin(r + t)` for `|r| <= pi / 4`, `|t| <= ulp(r) / 2` (fdlibm `__kernel_sin`'s polynomial).
#[inline(always)]
fn kernel_sin(r: f64, t: f64) -> f64 {
    const S1: f64 = -0.16666666666666632;
    const S2: f64 = 0.00833333333332249;
    const S3: f64 = -0.0001984126982985795;
    const S4: f64 = 2.7557313707070068e-06;
    const S5: f64 = -2.5050760253406863e-08;
    const S6: f64 = 1.58969099521155e-10;
    let z = r * r;
    let w = z * z;
    let p = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * r;
    r - ((z * (0.5 * t - v * p) - t) - v * S1)
}

/// `cos(r + t)` for `|r| <= pi / 4`, `|t| <= ulp(r) / 2` (fdlibm `__kernel_cos`'s polynomial).
#[inline(always)]
fn kernel_cos(r: f64, t: f64) -> f64 {
    const C1: f64 = 0.0416666666666666;
    const C2: f64 = -0.001388888888887411;
    const C3: f64 = 2.480158728947673e-05;
    const C4: f64 = -2.7557314351390663e-07;
    const C5: f64 = 2.087572321298175e-09;
    const C6: f64 = -1.1359647557788195e-11;
    let z = r * r;
    let w = z * z;
    let p = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let half_z = 0.5 * z;
    let one_minus = 1.0 - half_z;
    one_minus + (((1.0 - one_minus) - half_z) + (z * p - r * t))
}

/// Test inputs for the kernels' bit-for-bit checks: `n` entries of both signs spread over
/// `2 half_decades + 1` decades (`seed` picks the sequence), so that a reordered or fused
/// operation would change some last bit; use a length that is not a multiple of any vector width.
#[cfg(test)]
pub(crate) fn scattered_values(n: usize, seed: u64, half_decades: i32) -> Vec<f64> {
    let period = 2 * half_decades as u64 + 1;
    (0..n as u64)
        .map(|i| {
            let x = ((i * 2654435761 + seed * 40503) % 1000003) as f64 / 1000003.0 - 0.5;
            x * 10f64.powi((i % period) as i32 - half_decades)
        })
        .collect()
}

#[cfg(test)]
mod sin_cos_tests {
    /// Distance in units in the last place of `b` (the library's value), or, where `b` is
    /// below `1e-5` (a zero of sin or cos, where the reduced argument's `1e-21` absolute error
    /// dominates), the absolute difference over `1e-21`.
    fn error_units(a: f64, b: f64) -> f64 {
        if b.abs() < 1e-5 {
            return (a - b).abs() / 1e-21;
        }
        let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
        (a - b).abs() / ulp
    }

    #[test]
    fn sin_cos_is_the_library_sin_cos_within_two_ulp() {
        // Reference: the C library's sin and cos (glibc: below one ulp). Arguments: a dense sweep
        // of the mode-shape range [0, 8 pi], scattered values over 10 decades up to 1e5, and the
        // neighbours of multiples of pi / 2 (where the reduction cancels most).
        let mut xs: Vec<f64> = (0..200_001)
            .map(|i| i as f64 * 8.0 * std::f64::consts::PI / 2e5)
            .collect();
        xs.extend(
            super::scattered_values(100_001, 5, 5)
                .iter()
                .map(|x| 2.0 * x),
        );
        for k in -2000i32..2000 {
            let m = k as f64 * std::f64::consts::FRAC_PI_2;
            let mut x = m;
            for _ in 0..4 {
                xs.extend([x, -x]);
                x = f64::from_bits(x.to_bits() + 1);
            }
        }
        let mut worst = 0.0f64;
        for &x in &xs {
            let (s, c) = super::sin_cos(x);
            let (rs, rc) = x.sin_cos();
            let e = error_units(s, rs).max(error_units(c, rc));
            assert!(
                e <= 2.0,
                "sin_cos({x:e}) = ({s:e}, {c:e}), library ({rs:e}, {rc:e}): {e} units"
            );
            worst = worst.max(e);
        }
        assert!(
            worst > 0.0,
            "never differs from the library: the test would not see a bug"
        );
        for x in [
            1e5,
            -1e5,
            1e300,
            f64::INFINITY,
            f64::MIN_POSITIVE,
            0.0,
            -0.0,
        ] {
            let ((s, c), (rs, rc)) = (super::sin_cos(x), x.sin_cos());
            assert!(
                s.to_bits() == rs.to_bits() || error_units(s, rs) <= 2.0,
                "{x:e}"
            );
            assert!(
                c.to_bits() == rc.to_bits() || error_units(c, rc) <= 2.0,
                "{x:e}"
            );
        }
        assert!(super::sin_cos(f64::NAN).0.is_nan());
    }

    #[test]
    fn the_pair_is_two_sin_cos_bit_for_bit() {
        let xs = super::scattered_values(20_001, 9, 5);
        let wide = [1e5, f64::INFINITY, f64::NAN, -3.0];
        for pair in xs.chunks_exact(2).chain(wide.chunks_exact(2)) {
            let (s, c) = super::sin_cos_pair([pair[0], pair[1]]);
            for j in 0..2 {
                let (rs, rc) = super::sin_cos(pair[j]);
                assert_eq!(s[j].to_bits(), rs.to_bits(), "sin {:e}", pair[j]);
                assert_eq!(c[j].to_bits(), rc.to_bits(), "cos {:e}", pair[j]);
            }
        }
    }
}

#[cfg(test)]
mod floor_tests {
    #[test]
    fn floor_is_the_library_floor_bit_for_bit() {
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.0 - f64::EPSILON / 2.0,
            -(1.0 - f64::EPSILON / 2.0),
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
            4_503_599_627_370_496.0,
            -4_503_599_627_370_497.0,
            9.3e18,
            -9.3e18,
            1e300,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        xs.extend(super::scattered_values(4001, 3, 20));
        for x in xs {
            let (a, b) = (super::floor(x), x.floor());
            assert_eq!(a.to_bits(), b.to_bits(), "floor({x:e}): {a:e} vs {b:e}");
        }
        assert!(super::floor(f64::NAN).is_nan());
    }
}
