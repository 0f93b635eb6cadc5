//! Run-time choice of the vector width of the hot loops (track, integrator, mode shapes), and a
//! floor that the baseline x86-64 computes without a library call ([`floor`]).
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
