//! Small, fully specified pseudo-random generator, so a seed gives the same profile on every machine.
//!
//! xoshiro256** (Blackman & Vigna, "Scrambled linear pseudorandom number generators", ACM TOMS 47,
//! 2021) seeded by SplitMix64 (Steele, Lea & Flood, OOPSLA 2014), as its authors recommend. Only
//! integer operations and one exact integer-to-float conversion: the stream is identical on every
//! platform and compiler. No thread-local or OS randomness.

/// SplitMix64: a 64-bit counter passed through a bijective mixer; used to expand a seed.
#[derive(Debug, Clone)]
pub(crate) struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// Generator starting from `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// Next 64-bit output.
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// xoshiro256**: 256-bit state, period 2^256 - 1, passes BigCrush.
#[derive(Debug, Clone)]
pub(crate) struct Xoshiro256StarStar {
    s: [u64; 4],
}

impl Xoshiro256StarStar {
    /// Generator whose state is four SplitMix64 outputs of `seed` (never all zero).
    pub(crate) fn from_seed(seed: u64) -> Self {
        let mut sm = SplitMix64::new(seed);
        Self {
            s: [sm.next_u64(), sm.next_u64(), sm.next_u64(), sm.next_u64()],
        }
    }

    /// Next 64-bit output.
    pub(crate) fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform double in `[0, 1)` from the top 53 bits (exact conversion).
    pub(crate) fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniformly distributed point on the unit circle `(cos phi, sin phi)` without calling any
    /// transcendental function: rejection sampling in the unit disk, then normalisation (only
    /// IEEE-exact `+ - * / sqrt`, hence bit-reproducible).
    pub(crate) fn next_unit_phasor(&mut self) -> (f64, f64) {
        loop {
            let u = 2.0 * self.next_f64() - 1.0;
            let v = 2.0 * self.next_f64() - 1.0;
            let r2 = u * u + v * v;
            if r2 > 1e-12 && r2 <= 1.0 {
                let r = r2.sqrt();
                return (u / r, v / r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_matches_the_reference_stream() {
        // Reference outputs of SplitMix64 for seed 0 (Vigna's splitmix64.c; also the stream of
        // Java's SplittableRandom mixer): 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, 0x06c45d188009454f.
        let mut sm = SplitMix64::new(0);
        assert_eq!(sm.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(sm.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(sm.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn uniform_and_phasors_have_the_right_moments() {
        let mut rng = Xoshiro256StarStar::from_seed(42);
        let n = 200_000;
        let (mut sum, mut sum2) = (0.0, 0.0);
        for _ in 0..n {
            let u = rng.next_f64();
            assert!((0.0..1.0).contains(&u));
            sum += u;
            sum2 += u * u;
        }
        // Mean 1/2 and E[u^2] = 1/3; standard errors 6.5e-4 and 6.7e-4 for n = 2e5 (5 sigma bounds).
        assert!((sum / n as f64 - 0.5).abs() < 3.3e-3);
        assert!((sum2 / n as f64 - 1.0 / 3.0).abs() < 3e-3); // E[u^2] = 1/3
        let (mut c, mut s, mut c2) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let (x, y) = rng.next_unit_phasor();
            assert!((x * x + y * y - 1.0).abs() < 1e-15);
            c += x;
            s += y;
            c2 += x * x;
        }
        // Uniform phase: E[cos] = E[sin] = 0 (sd 1.6e-3), E[cos^2] = 1/2 (sd 7.9e-4); 5 sigma.
        assert!((c / n as f64).abs() < 8e-3 && (s / n as f64).abs() < 8e-3);
        assert!((c2 / n as f64 - 0.5).abs() < 4e-3);
    }

    #[test]
    fn same_seed_same_stream_different_seed_different_stream() {
        let mut a = Xoshiro256StarStar::from_seed(7);
        let mut b = Xoshiro256StarStar::from_seed(7);
        let mut c = Xoshiro256StarStar::from_seed(8);
        let xs: Vec<u64> = (0..16).map(|_| a.next_u64()).collect();
        let ys: Vec<u64> = (0..16).map(|_| b.next_u64()).collect();
        let zs: Vec<u64> = (0..16).map(|_| c.next_u64()).collect();
        assert_eq!(xs, ys);
        assert_ne!(xs, zs);
    }
}
