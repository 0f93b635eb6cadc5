//! Reproducible synthetic signals for tests and benchmarks: a shaft with a sinusoidally
//! fluctuating speed, and Gaussian noise from a seeded generator.

use std::f64::consts::TAU;

/// Shaft speed `omega(t) = omega_0 (1 + delta sin(2 pi f_m t))`, angle `theta(0) = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedProfile {
    /// Mean shaft frequency `omega_0 / 2 pi` [Hz].
    pub mean_hz: f64,
    /// Relative amplitude `delta` of the speed swing [-] (0.05 = +-5 %).
    pub depth: f64,
    /// Frequency `f_m` of the speed swing [Hz].
    pub modulation_hz: f64,
}

impl SpeedProfile {
    /// Unwrapped angle
    /// `theta(t) = omega_0 t + omega_0 delta / (2 pi f_m) (1 - cos(2 pi f_m t))` [rad],
    /// the integral of the speed.
    pub fn angle_rad(&self, t: f64) -> f64 {
        let w0 = TAU * self.mean_hz;
        let wm = TAU * self.modulation_hz;
        w0 * t + w0 * self.depth / wm * (1.0 - (wm * t).cos())
    }

    /// Shaft speed [rad/s].
    pub(crate) fn speed_rad_s(&self, t: f64) -> f64 {
        TAU * self.mean_hz * (1.0 + self.depth * (TAU * self.modulation_hz * t).sin())
    }

    /// Time at which the angle reaches `theta` [s], by Newton's method (the angle increases
    /// strictly for `depth < 1`).
    pub fn time_of_angle(&self, theta: f64) -> f64 {
        let mut t = theta / (TAU * self.mean_hz);
        for _ in 0..50 {
            let step = (self.angle_rad(t) - theta) / self.speed_rad_s(t);
            t -= step;
            if step.abs() < 1e-15 * t.abs().max(1.0) {
                break;
            }
        }
        t
    }
}

/// Standard normal deviates: SplitMix64 (Steele, Lea & Flood, OOPSLA 2014) feeding the
/// Box-Muller transform (Box & Muller, Ann. Math. Stat. 29 (1958) 610-611).
#[derive(Debug, Clone)]
pub struct GaussianNoise {
    state: u64,
    spare: Option<f64>,
}

impl GaussianNoise {
    /// A generator from a seed (same seed, same sequence).
    pub fn new(seed: u64) -> Self {
        Self {
            state: seed,
            spare: None,
        }
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform deviate in (0, 1].
    fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    /// One standard normal deviate.
    pub fn sample(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let phi = TAU * self.uniform();
        self.spare = Some(r * phi.sin());
        r * phi.cos()
    }
}
