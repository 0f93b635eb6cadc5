//! Second-order IIR sections (biquads) designed from analogue prototypes by the bilinear
//! transform with frequency pre-warping (Oppenheim & Schafer, "Discrete-Time Signal Processing",
//! 3rd ed., section 7.2), and their exact frequency response.
//!
//! The analogue prototype of every section is the second-order low-pass
//!
//! ```text
//! H(s) = w0^2 / (s^2 + (w0 / Q) s + w0^2)
//! ```
//!
//! (a mounted accelerometer's resonance for large `Q`, one pole pair of a Butterworth low-pass
//! for `Q_k = 1 / (2 cos((2k - 1) pi / (2 n)))`, `k = 1..n/2`). With `K = tan(pi f0 / fs)` the
//! digital section is `H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2)` with
//! `b0 = K^2 / D`, `b1 = 2 b0`, `b2 = b0`, `a1 = 2 (K^2 - 1) / D`, `a2 = (1 - K / Q + K^2) / D`,
//! `D = 1 + K / Q + K^2`: the response at `f0` equals the prototype's exactly, elsewhere the
//! frequency axis is warped by `f_analogue = fs / pi tan(pi f / fs)`.

use std::f64::consts::PI;

use crate::InputError;

/// One second-order section, transposed direct form II.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// The second-order low-pass `w0^2 / (s^2 + (w0 / Q) s + w0^2)` at corner / resonance
    /// frequency `f0_hz` and quality factor `q`, sampled at `fs_hz`. Needs `0 < f0 < fs / 2`.
    pub(crate) fn low_pass(f0_hz: f64, q: f64, fs_hz: f64) -> Result<Self, InputError> {
        InputError::check_positive("filter.q", q)?;
        InputError::check_positive("filter.sample_rate_hz", fs_hz)?;
        if !(f0_hz > 0.0 && f0_hz < 0.5 * fs_hz) {
            return Err(InputError::new(
                "filter.frequency_hz",
                f0_hz,
                format!(
                    "must be within (0, {}) Hz, below the Nyquist frequency of the {fs_hz} Hz record",
                    0.5 * fs_hz
                ),
            ));
        }
        let k = (PI * f0_hz / fs_hz).tan();
        let d = 1.0 + k / q + k * k;
        let b0 = k * k / d;
        Ok(Self {
            b: [b0, 2.0 * b0, b0],
            a: [2.0 * (k * k - 1.0) / d, (1.0 - k / q + k * k) / d],
        })
    }

    /// Complex response `H(e^{j 2 pi f / fs})` as (real, imaginary).
    pub fn response(&self, f_hz: f64, fs_hz: f64) -> (f64, f64) {
        let w = 2.0 * PI * f_hz / fs_hz;
        let (c1, s1, c2, s2) = (w.cos(), -w.sin(), (2.0 * w).cos(), -(2.0 * w).sin());
        let (nr, ni) = (
            self.b[0] + self.b[1] * c1 + self.b[2] * c2,
            self.b[1] * s1 + self.b[2] * s2,
        );
        let (dr, di) = (
            1.0 + self.a[0] * c1 + self.a[1] * c2,
            self.a[0] * s1 + self.a[1] * s2,
        );
        let den = dr * dr + di * di;
        ((nr * dr + ni * di) / den, (ni * dr - nr * di) / den)
    }

    /// Filters `x` in place from rest.
    pub(crate) fn apply(&self, x: &mut [f64]) {
        let (mut z1, mut z2) = (0.0, 0.0);
        for v in x.iter_mut() {
            let input = *v;
            let y = self.b[0] * input + z1;
            z1 = self.b[1] * input - self.a[0] * y + z2;
            z2 = self.b[2] * input - self.a[1] * y;
            *v = y;
        }
    }
}

/// A cascade of second-order sections.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Cascade {
    /// The sections, applied in order.
    pub sections: Vec<Biquad>,
}

impl Cascade {
    /// Butterworth low-pass of even order `order` (2 to 16) at the -3 dB frequency `fc_hz`.
    pub(crate) fn butterworth(order: usize, fc_hz: f64, fs_hz: f64) -> Result<Self, InputError> {
        if order == 0 || order % 2 != 0 || order > 16 {
            return Err(InputError::new(
                "filter.order",
                order,
                "must be an even number within 2..=16",
            ));
        }
        let sections = (1..=order / 2)
            .map(|k| {
                let q = 1.0 / (2.0 * ((2 * k - 1) as f64 * PI / (2 * order) as f64).cos());
                Biquad::low_pass(fc_hz, q, fs_hz)
            })
            .collect::<Result<_, _>>()?;
        Ok(Self { sections })
    }

    /// Magnitude of the response at `f_hz`.
    pub fn gain(&self, f_hz: f64, fs_hz: f64) -> f64 {
        self.sections
            .iter()
            .map(|s| {
                let (re, im) = s.response(f_hz, fs_hz);
                re.hypot(im)
            })
            .product()
    }

    /// Filters `x` in place from rest, section after section.
    pub(crate) fn apply(&self, x: &mut [f64]) {
        for s in &self.sections {
            s.apply(x);
        }
    }
}

/// The error of a filter design with its `filter.*` field renamed to the stage's own field
/// `prefix_hz`, `prefix_q` or `prefix_order`.
pub(crate) fn rename_field(e: InputError, prefix: &str) -> InputError {
    let field = match e.field.as_str() {
        "filter.frequency_hz" => format!("{prefix}_hz"),
        "filter.q" => format!("{prefix}_q"),
        "filter.order" => format!("{prefix}_order"),
        other => other.to_string(),
    };
    InputError { field, ..e }
}
