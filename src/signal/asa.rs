//! Angular synchronous averaging (ASA), also called time synchronous averaging in the angle
//! domain (McFadden, "A revised model for the extraction of periodic waveforms by time domain
//! averaging", MSSP 1 (1987) 83-95; Bechhoefer & Kingsley, "A review of time synchronous average
//! algorithms", PHM Society 2009).
//!
//! For each complete shaft revolution `k` (angles `2 pi k <= theta < 2 pi (k + 1)`) the signal is
//! resampled at `M` equally spaced shaft angles `theta_kj = 2 pi (k + j / M)`, `j = 0..M`, and the
//! average over the `R` revolutions is
//!
//! ```text
//! a_j = (1 / R) sum_k x(t(theta_kj))
//! ```
//!
//! Components locked to the shaft angle add coherently; random noise falls as `1 / sqrt(R)` and a
//! non-synchronous sinusoid at least as fast (McFadden 1987, eq. 8: its comb-filter response).
//! Revolutions start at absolute angles `2 pi k`, so the averaged waveform is in the shaft's own
//! frame (sample 0 = shaft angle 0) whatever the record start.
//!
//! The time of each angle point comes from the tachometer: either the simulated (unwrapped) shaft
//! angle sampled with the signal ([`asa_from_angle`]), inverted by linear interpolation between
//! samples, or one pulse per revolution ([`asa_from_pulses`]), interpolated with a monotone cubic.
//! The signal value between samples comes from the chosen [`Interpolation`].

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Default number of angle points per revolution: a power of two for the FFT of the order
/// spectrum, 1024 so that a 23-tooth pinion's mesh order (23) and its harmonics up to order 512
/// are resolved and a pinion at 37 Hz is upsampled from a 10 kHz record (1024 x 37 Hz = 38 kHz).
pub const DEFAULT_POINTS_PER_REV: usize = 1024;

/// How the signal is evaluated between its samples.
///
/// Costs per output point: `Linear` 2 multiply-adds, `Cubic` 4, `Lanczos` `2 a / c` (16 for the
/// default `a = 8` when upsampling) plus a table look-up per tap. Accuracy on a sinusoid at
/// `f / fs`: linear interpolation attenuates by about `(2 pi f / fs)^2 / 12` on average (2.4 % at
/// the 849 Hz mesh frequency sampled at 10 kHz), the Keys cubic by `O((2 pi f / fs)^4)`
/// (about 0.3 % there), the Lanczos kernel with `a = 8` stays within 1.2e-3 up to `f / fs = 0.3`
/// (0.7 % at 0.35, 2.3 % at 0.4; worst case over the fractional offset). Hence the
/// band-limited kernel is the default: the condition indicators are ratios of small differences
/// of the averaged waveform and must not be biased by interpolation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Straight line between the two neighbouring samples.
    Linear,
    /// Keys cubic convolution with `a = -1/2` (Catmull-Rom; Keys, IEEE Trans. ASSP 29 (1981)
    /// 1153-1160), 4 taps, third-order accurate.
    Cubic,
    /// Band-limited interpolation with the Lanczos-windowed sinc
    /// `L(x) = sinc(x) sinc(x / a)` for `|x| < a` (Duchon, J. Appl. Meteor. 18 (1979) 1016-1022),
    /// normalised so that its weights sum to one. When a revolution spans more input samples `S`
    /// than it has angle points `M` (downsampling) the kernel is stretched to the output band,
    /// `c L(c x)` with `c = M / S`, so that orders above `M / 2` do not alias
    /// (Smith, "Digital audio resampling", bandlimited interpolation).
    Lanczos {
        /// Half-width `a` of the kernel in input samples (taps = 2 a).
        half_width: usize,
    },
}

impl Default for Interpolation {
    fn default() -> Self {
        Interpolation::Lanczos { half_width: 8 }
    }
}

/// Largest angle points per revolution: 2^16, far finer than any gear mesh needs (the reference
/// gear's 120 teeth leave 546 points per tooth), and one record of it per revolution stays small.
pub(crate) const MAX_POINTS_PER_REV: usize = 1 << 16;

/// Settings of the angular synchronous average.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AsaConfig {
    /// Angle points per revolution `M` [-] (a power of two; default 1024).
    pub points_per_rev: usize,
    /// Interpolation of the signal between samples (default Lanczos, a = 8).
    pub interpolation: Interpolation,
}

impl Default for AsaConfig {
    fn default() -> Self {
        Self {
            points_per_rev: DEFAULT_POINTS_PER_REV,
            interpolation: Interpolation::default(),
        }
    }
}

impl AsaConfig {
    /// Checks the settings: `M` a power of two within 8..=[`MAX_POINTS_PER_REV`], Lanczos
    /// half-width within 1..=64.
    pub fn validate(&self) -> Result<(), InputError> {
        let m = self.points_per_rev;
        if !(8..=MAX_POINTS_PER_REV).contains(&m) || !m.is_power_of_two() {
            return Err(InputError::new(
                "asa.points_per_rev",
                m,
                format!("must be a power of two within 8..={MAX_POINTS_PER_REV}"),
            ));
        }
        if let Interpolation::Lanczos { half_width } = self.interpolation
            && !(1..=64).contains(&half_width)
        {
            return Err(InputError::new(
                "asa.interpolation.half_width",
                half_width,
                "must be within 1..=64 samples",
            ));
        }
        Ok(())
    }
}

/// Result of an angular synchronous average.
#[derive(Debug, Clone, PartialEq)]
pub struct Asa {
    /// Angle points per revolution `M`.
    pub points_per_rev: usize,
    /// The averaged waveform `a_j`, `j = 0..M`, at shaft angles `2 pi j / M`.
    pub average: Vec<f64>,
    /// Number of revolutions `R` averaged.
    pub revolutions: usize,
    /// Index `k` of the first revolution averaged (it starts at shaft angle `2 pi k`).
    pub first_revolution: i64,
    /// Mean duration of the averaged revolutions [s].
    pub mean_revolution_s: f64,
    /// The per-revolution resampled records, `R` blocks of `M` values, revolution after revolution.
    records: Vec<f64>,
}

impl Asa {
    /// Builds an average from per-revolution records (`records.len()` a multiple of `M`,
    /// at least one record); the revolution duration is unknown and set to NaN.
    pub fn from_records(points_per_rev: usize, records: Vec<f64>) -> Result<Self, InputError> {
        if points_per_rev == 0 || records.is_empty() || records.len() % points_per_rev != 0 {
            return Err(InputError::new(
                "asa.records",
                records.len(),
                format!("must be a non-zero multiple of points_per_rev = {points_per_rev}"),
            ));
        }
        let revolutions = records.len() / points_per_rev;
        let mut average = vec![0.0; points_per_rev];
        for rec in records.chunks_exact(points_per_rev) {
            for (a, &v) in average.iter_mut().zip(rec) {
                *a += v;
            }
        }
        average.iter_mut().for_each(|a| *a /= revolutions as f64);
        Ok(Self {
            points_per_rev,
            average,
            revolutions,
            first_revolution: 0,
            mean_revolution_s: f64::NAN,
            records,
        })
    }

    /// The per-revolution records, each of `M` values.
    pub fn records(&self) -> std::slice::ChunksExact<'_, f64> {
        self.records.chunks_exact(self.points_per_rev)
    }

    /// Record `i` (revolution `first_revolution + i`), if it exists.
    pub fn record(&self, i: usize) -> Option<&[f64]> {
        self.records().nth(i)
    }

    /// Shaft angle of averaged point `j` [rad].
    pub fn angle_rad(&self, j: usize) -> f64 {
        std::f64::consts::TAU * j as f64 / self.points_per_rev as f64
    }
}

/// ASA with the shaft angle sampled together with the signal as tachometer.
///
/// `signal[i]` and `angle_rad[i]` are taken at `t_i = i * sample_interval_s`; the angle is the
/// unwrapped shaft angle [rad] and must increase strictly. Each angle point's (fractional) sample
/// position is found by linear interpolation of the angle between the two samples that bracket it:
/// its angle error is at most `theta'' dt^2 / 8` (e.g. 1e-7 rad for a +-5 % speed swing at 1 Hz on a
/// 37 Hz pinion sampled at 10 kHz), far below what the averaging resolves.
pub fn asa_from_angle(
    signal: &[f64],
    angle_rad: &[f64],
    sample_interval_s: f64,
    cfg: &AsaConfig,
) -> Result<Asa, InputError> {
    cfg.validate()?;
    check_signal(signal, sample_interval_s)?;
    if angle_rad.len() != signal.len() {
        return Err(InputError::new(
            "asa.angle_rad.len",
            angle_rad.len(),
            format!("must equal the signal length {}", signal.len()),
        ));
    }
    check_strictly_increasing("asa.angle_rad", angle_rad)?;
    let positions = angle_point_positions(angle_rad, cfg.points_per_rev);
    average_revolutions(signal, sample_interval_s, positions, cfg)
}

/// ASA with one tachometer pulse per revolution (measured data).
///
/// `pulse_times_s` are the pulse instants [s] on the signal's clock (`signal[i]` is at
/// `start_time_s + i * sample_interval_s`), strictly increasing, one per revolution; pulse `p`
/// marks shaft angle `2 pi p`. The time of each angle point is interpolated between pulses with a
/// monotone piecewise cubic Hermite interpolant of `t(theta)` (PCHIP, slopes by the harmonic mean of
/// Fritsch & Butland, SIAM J. Sci. Stat. Comput. 5 (1984) 300-304), which follows a smoothly
/// varying speed to third order and never runs backwards.
pub fn asa_from_pulses(
    signal: &[f64],
    start_time_s: f64,
    sample_interval_s: f64,
    pulse_times_s: &[f64],
    cfg: &AsaConfig,
) -> Result<Asa, InputError> {
    cfg.validate()?;
    check_signal(signal, sample_interval_s)?;
    if !start_time_s.is_finite() {
        return Err(InputError::new(
            "asa.start_time_s",
            start_time_s,
            "must be finite",
        ));
    }
    if pulse_times_s.len() < 2 {
        return Err(InputError::new(
            "asa.pulse_times_s.len",
            pulse_times_s.len(),
            "must be >= 2 (one complete revolution)",
        ));
    }
    check_strictly_increasing("asa.pulse_times_s", pulse_times_s)?;
    let m = cfg.points_per_rev;
    let slopes = pchip_slopes(pulse_times_s);
    let mut positions = Vec::with_capacity((pulse_times_s.len() - 1) * m);
    for p in 0..pulse_times_s.len() - 1 {
        let (t0, t1) = (pulse_times_s[p], pulse_times_s[p + 1]);
        for j in 0..m {
            let s = j as f64 / m as f64;
            let t = hermite(t0, t1, slopes[p], slopes[p + 1], s);
            positions.push((t - start_time_s) / sample_interval_s);
        }
    }
    let positions = AnglePositions {
        first_revolution: 0,
        positions,
    };
    average_revolutions(signal, sample_interval_s, positions, cfg)
}

/// ASA with a tachometer of `pulses_per_rev` pulses per shaft revolution (an encoder or a toothed
/// speed-sensor wheel, measured data).
///
/// `pulse_times_s` are the pulse instants \[s\] on the signal's clock (`signal[i]` is at
/// `start_time_s + i * sample_interval_s`), strictly increasing; pulse `p` of the slice marks the
/// shaft angle `2 pi (first_pulse + p) / N`, so revolution `k` starts at the pulse of absolute
/// index `k N` (the index pulse of the encoder). The time of each angle point comes from the same
/// monotone PCHIP interpolant of `t(theta)` through all pulses as [`asa_from_pulses`] (which is the
/// case `N = 1`, `first_pulse = 0`): with `N` pulses per revolution the speed may vary within a
/// revolution and the interpolant still follows it to third order in the pulse spacing.
pub fn asa_from_pulse_train(
    signal: &[f64],
    start_time_s: f64,
    sample_interval_s: f64,
    pulse_times_s: &[f64],
    pulses_per_rev: usize,
    first_pulse: i64,
    cfg: &AsaConfig,
) -> Result<Asa, InputError> {
    cfg.validate()?;
    check_signal(signal, sample_interval_s)?;
    if !start_time_s.is_finite() {
        return Err(InputError::new(
            "asa.start_time_s",
            start_time_s,
            "must be finite",
        ));
    }
    if pulses_per_rev == 0 {
        return Err(InputError::new(
            "asa.pulses_per_rev",
            0,
            "must be >= 1 pulse per revolution",
        ));
    }
    if pulse_times_s.len() < pulses_per_rev + 1 {
        return Err(InputError::new(
            "asa.pulse_times_s.len",
            pulse_times_s.len(),
            format!(
                "must be >= pulses_per_rev + 1 = {} (one complete revolution)",
                pulses_per_rev + 1
            ),
        ));
    }
    check_strictly_increasing("asa.pulse_times_s", pulse_times_s)?;
    let (m, n) = (cfg.points_per_rev, pulses_per_rev as i64);
    let slopes = pchip_slopes(pulse_times_s);
    let last = first_pulse + pulse_times_s.len() as i64 - 1; // absolute index of the last pulse
    let k0 = first_pulse.div_euclid(n) + i64::from(first_pulse.rem_euclid(n) != 0);
    let k_end = (last - n).div_euclid(n); // last revolution whose closing pulse is recorded
    let revs = (k_end - k0 + 1).max(0) as usize;
    let mut positions = Vec::with_capacity(revs * m);
    for k in k0..=k_end {
        for j in 0..m {
            // Pulse coordinate of the angle point, relative to the first pulse of the slice.
            let u = (k * n - first_pulse) as f64 + (j * pulses_per_rev) as f64 / m as f64;
            let p = (u.floor() as usize).min(pulse_times_s.len() - 2);
            let s = u - p as f64;
            let t = hermite(
                pulse_times_s[p],
                pulse_times_s[p + 1],
                slopes[p],
                slopes[p + 1],
                s,
            );
            positions.push((t - start_time_s) / sample_interval_s);
        }
    }
    let positions = AnglePositions {
        first_revolution: k0,
        positions,
    };
    average_revolutions(signal, sample_interval_s, positions, cfg)
}

/// Fractional sample positions of the angle points of every complete revolution in the record.
struct AnglePositions {
    first_revolution: i64,
    /// `M` positions per candidate revolution, revolution after revolution.
    positions: Vec<f64>,
}

fn angle_point_positions(angle_rad: &[f64], m: usize) -> AnglePositions {
    let tau = std::f64::consts::TAU;
    let (first, last) = (angle_rad[0], angle_rad[angle_rad.len() - 1]);
    let k0 = (first / tau).ceil() as i64;
    let k_end = (last / tau).floor() as i64; // revolutions k0..k_end are complete
    let revs = (k_end - k0).max(0) as usize;
    let mut positions = Vec::with_capacity(revs * m);
    let mut i = 0usize; // cursor: angle_rad[i] <= target < angle_rad[i + 1]
    for k in k0..k_end {
        for j in 0..m {
            let target = tau * (k as f64 + j as f64 / m as f64);
            while i + 2 < angle_rad.len() && angle_rad[i + 1] <= target {
                i += 1;
            }
            let (a0, a1) = (angle_rad[i], angle_rad[i + 1]);
            positions.push(i as f64 + (target - a0) / (a1 - a0));
        }
    }
    AnglePositions {
        first_revolution: k0,
        positions,
    }
}

/// Resamples every revolution whose interpolation taps all lie inside the record, and averages.
fn average_revolutions(
    signal: &[f64],
    sample_interval_s: f64,
    angle: AnglePositions,
    cfg: &AsaConfig,
) -> Result<Asa, InputError> {
    let m = cfg.points_per_rev;
    let kernel = Kernel::new(cfg.interpolation);
    let last_sample = (signal.len() - 1) as f64;
    let mut records = Vec::with_capacity(angle.positions.len());
    let mut first_used = None;
    let mut duration_samples = 0.0;
    for (r, pos) in angle.positions.chunks_exact(m).enumerate() {
        // Samples per revolution, from the first point of this and (extrapolated) of the next.
        let span = (pos[m - 1] - pos[0]) * m as f64 / (m - 1) as f64;
        let cutoff = (m as f64 / span).min(1.0);
        let reach = kernel.reach(cutoff);
        if pos[0] - reach < 0.0 || pos[m - 1] + reach > last_sample {
            continue;
        }
        first_used.get_or_insert(r);
        duration_samples += span;
        records.extend(pos.iter().map(|&u| kernel.eval(signal, u, cutoff)));
    }
    let Some(first) = first_used else {
        return Err(InputError::new(
            "asa.signal",
            format!("{} samples", signal.len()),
            "must cover at least one complete shaft revolution (plus the interpolation margin)",
        ));
    };
    let mut asa = Asa::from_records(m, records)?;
    asa.first_revolution = angle.first_revolution + first as i64;
    asa.mean_revolution_s = duration_samples / asa.revolutions as f64 * sample_interval_s;
    Ok(asa)
}

fn check_signal(signal: &[f64], sample_interval_s: f64) -> Result<(), InputError> {
    InputError::check_positive("asa.sample_interval_s", sample_interval_s)?;
    if signal.len() < 2 {
        return Err(InputError::new(
            "asa.signal.len",
            signal.len(),
            "must be >= 2 samples",
        ));
    }
    if let Some(i) = signal.iter().position(|v| !v.is_finite()) {
        return Err(InputError::new(
            format!("asa.signal[{i}]"),
            signal[i],
            "must be finite",
        ));
    }
    Ok(())
}

fn check_strictly_increasing(field: &str, v: &[f64]) -> Result<(), InputError> {
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(InputError::new(
            format!("{field}[{i}]"),
            v[i],
            "must be finite",
        ));
    }
    if let Some(i) = v.windows(2).position(|w| w[1] <= w[0]) {
        return Err(InputError::new(
            format!("{field}[{}]", i + 1),
            v[i + 1],
            format!(
                "must increase strictly (previous value {}); the tachometer must be monotonic",
                v[i]
            ),
        ));
    }
    Ok(())
}

/// PCHIP slopes `dt/dp` at unit-spaced knots `p` (Fritsch-Butland harmonic mean inside,
/// shape-preserving three-point formula at the ends).
fn pchip_slopes(t: &[f64]) -> Vec<f64> {
    let n = t.len();
    let d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let mut s = vec![0.0; n];
    if n == 2 {
        s.fill(d[0]);
        return s;
    }
    for i in 1..n - 1 {
        s[i] = 2.0 / (1.0 / d[i - 1] + 1.0 / d[i]);
    }
    let end = |d0: f64, d1: f64| ((3.0 * d0 - d1) / 2.0).clamp(0.0, 3.0 * d0);
    s[0] = end(d[0], d[1]);
    s[n - 1] = end(d[n - 2], d[n - 3]);
    s
}

/// Cubic Hermite between values `y0`, `y1` with slopes `m0`, `m1` per unit step, at `s` in [0, 1].
fn hermite(y0: f64, y1: f64, m0: f64, m1: f64, s: f64) -> f64 {
    let s2 = s * s;
    let s3 = s2 * s;
    (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * m1
}

/// Table resolution of the Lanczos kernel (points per input sample); linear interpolation in the
/// table adds an error below `pi^2 / (3 * 8 * 1024^2)` = 4e-7 per tap.
const TABLE_PER_SAMPLE: usize = 1024;

/// Fractional offsets tabulated in the polyphase table of the upsampling path; linear blending of
/// two neighbouring rows adds an error below `pi^2 / (3 * 8 * 256^2)` = 6e-6 per tap.
const PHASES: usize = 256;

/// The interpolation kernel, with the Lanczos kernel tabulated once: as a function of distance
/// (for the stretched, anti-aliasing kernel) and as normalised polyphase rows (for `c = 1`).
struct Kernel {
    kind: Interpolation,
    half_width: f64,
    table: Vec<f64>,
    /// `PHASES + 1` rows of `2 a` weights; row `p` is for fractional offset `p / PHASES`, tap `k`
    /// multiplies sample `i0 + 1 - a + k`. Each row sums to one.
    polyphase: Vec<f64>,
    taps: usize,
}

impl Kernel {
    fn new(kind: Interpolation) -> Self {
        let mut kernel = Self {
            kind,
            half_width: 1.0,
            table: Vec::new(),
            polyphase: Vec::new(),
            taps: 2,
        };
        match kind {
            Interpolation::Linear => {}
            Interpolation::Cubic => {
                kernel.half_width = 2.0;
                kernel.taps = 4;
            }
            Interpolation::Lanczos { half_width } => {
                let a = half_width as f64;
                let len = half_width * TABLE_PER_SAMPLE + 2;
                kernel.half_width = a;
                kernel.taps = 2 * half_width;
                kernel.table = (0..len)
                    .map(|i| lanczos(i as f64 / TABLE_PER_SAMPLE as f64, a))
                    .collect();
                for p in 0..=PHASES {
                    let frac = p as f64 / PHASES as f64;
                    let row: Vec<f64> = (0..kernel.taps)
                        .map(|k| lanczos(frac + a - 1.0 - k as f64, a))
                        .collect();
                    let sum: f64 = row.iter().sum();
                    kernel.polyphase.extend(row.iter().map(|w| w / sum));
                }
            }
        }
        kernel
    }

    /// How far (in samples) the taps reach on either side of the evaluation point.
    fn reach(&self, cutoff: f64) -> f64 {
        match self.kind {
            Interpolation::Lanczos { .. } => self.half_width / cutoff + 1.0,
            _ => self.half_width,
        }
    }

    /// Signal value at fractional sample position `u` (all taps inside the record).
    fn eval(&self, x: &[f64], u: f64, cutoff: f64) -> f64 {
        let i0 = u.floor();
        let f = u - i0;
        let i0 = i0 as usize;
        match self.kind {
            Interpolation::Linear => {
                let next = x.get(i0 + 1).copied().unwrap_or(x[i0]);
                x[i0] + f * (next - x[i0])
            }
            Interpolation::Cubic => keys_cubic(x, i0, f),
            Interpolation::Lanczos { .. } if cutoff >= 1.0 => self.polyphase_eval(x, i0, f),
            Interpolation::Lanczos { .. } => self.stretched_eval(x, u, cutoff),
        }
    }

    /// Upsampling path: blend of the two polyphase rows around the fractional offset `f`.
    fn polyphase_eval(&self, x: &[f64], i0: usize, f: f64) -> f64 {
        let pos = f * PHASES as f64;
        let p = (pos as usize).min(PHASES - 1);
        let alpha = pos - p as f64;
        let t = self.taps;
        let (w0, w1) = (
            &self.polyphase[p * t..(p + 1) * t],
            &self.polyphase[(p + 1) * t..(p + 2) * t],
        );
        let start = i0 + 1 - t / 2;
        let xs = &x[start..start + t];
        let (mut a0, mut a1) = (0.0, 0.0);
        for k in 0..t {
            a0 += w0[k] * xs[k];
            a1 += w1[k] * xs[k];
        }
        a0 + alpha * (a1 - a0)
    }

    /// Downsampling path: the kernel `c L(c x)` evaluated from the distance table, normalised.
    fn stretched_eval(&self, x: &[f64], u: f64, cutoff: f64) -> f64 {
        let reach = self.half_width / cutoff;
        let lo = (u - reach).ceil().max(0.0) as usize;
        let hi = ((u + reach).floor() as usize).min(x.len() - 1);
        let scale = cutoff * TABLE_PER_SAMPLE as f64;
        let (mut acc, mut wsum) = (0.0, 0.0);
        for (i, &xi) in x.iter().enumerate().take(hi + 1).skip(lo) {
            let pos = (u - i as f64).abs() * scale;
            let k = pos as usize;
            if k + 1 >= self.table.len() {
                continue;
            }
            let frac = pos - k as f64;
            let w = self.table[k] + frac * (self.table[k + 1] - self.table[k]);
            acc += w * xi;
            wsum += w;
        }
        acc / wsum
    }
}

/// `L(x) = sinc(x) sinc(x / a)` for `|x| < a`, else 0, with `sinc(x) = sin(pi x) / (pi x)`.
fn lanczos(x: f64, a: f64) -> f64 {
    if x.abs() >= a {
        return 0.0;
    }
    sinc(x) * sinc(x / a)
}

fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-12 {
        1.0
    } else {
        let px = std::f64::consts::PI * x;
        px.sin() / px
    }
}

/// Keys cubic convolution (a = -1/2) at `i0 + f`, with edge samples repeated.
fn keys_cubic(x: &[f64], i0: usize, f: f64) -> f64 {
    let at = |k: isize| {
        let idx = (i0 as isize + k).clamp(0, x.len() as isize - 1) as usize;
        x[idx]
    };
    let (pm, p0, p1, p2) = (at(-1), at(0), at(1), at(2));
    // Catmull-Rom form of Keys' kernel with a = -1/2.
    p0 + 0.5
        * f
        * (p1 - pm + f * (2.0 * pm - 5.0 * p0 + 4.0 * p1 - p2 + f * (3.0 * (p0 - p1) + p2 - pm)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_input_with_errors() {
        let cfg = AsaConfig::default();
        let x = vec![0.0; 100];
        let short_angle: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        // Less than one revolution.
        let e = asa_from_angle(&x, &short_angle, 1e-3, &cfg).unwrap_err();
        assert!(e.to_string().contains("revolution"), "{e}");
        // Mismatched length.
        let e = asa_from_angle(&x, &short_angle[..50], 1e-3, &cfg).unwrap_err();
        assert_eq!(e.field, "asa.angle_rad.len");
        // Non-monotonic angle.
        let mut back = short_angle.clone();
        back[40] = back[38];
        let e = asa_from_angle(&x, &back, 1e-3, &cfg).unwrap_err();
        assert_eq!(e.field, "asa.angle_rad[40]");
        // Non-finite sample.
        let mut bad = x.clone();
        bad[7] = f64::NAN;
        let e = asa_from_angle(&bad, &short_angle, 1e-3, &cfg).unwrap_err();
        assert_eq!(e.field, "asa.signal[7]");
        // Bad configuration.
        let odd = AsaConfig {
            points_per_rev: 1000,
            ..cfg
        };
        assert!(asa_from_angle(&x, &short_angle, 1e-3, &odd).is_err());
        assert!(asa_from_pulses(&x, 0.0, 1e-3, &[0.01], &cfg).is_err());
        assert!(asa_from_pulses(&x, 0.0, 1e-3, &[0.02, 0.01], &cfg).is_err());
    }

    #[test]
    fn pchip_reproduces_a_straight_line_exactly() {
        // A cubic Hermite interpolant with exact slopes reproduces linear data (constant speed).
        let t: Vec<f64> = (0..6).map(|p| 0.5 + 0.027 * p as f64).collect();
        let s = pchip_slopes(&t);
        for (p, w) in t.windows(2).enumerate() {
            let mid = hermite(w[0], w[1], s[p], s[p + 1], 0.3);
            assert!((mid - (w[0] + 0.3 * 0.027)).abs() < 1e-15);
        }
    }

    #[test]
    fn kernels_reproduce_samples_at_integer_positions() {
        // Every interpolating kernel (L(0) = 1, L(n) = 0) returns the samples themselves.
        let x: Vec<f64> = (0..64).map(|i| (i as f64 * 0.37).sin()).collect();
        for kind in [
            Interpolation::Linear,
            Interpolation::Cubic,
            Interpolation::default(),
        ] {
            let k = Kernel::new(kind);
            for i in 20..40 {
                assert!((k.eval(&x, i as f64, 1.0) - x[i]).abs() < 1e-12, "{kind:?}");
            }
        }
    }

    #[test]
    fn polyphase_and_distance_tables_give_the_same_lanczos_value() {
        // Both paths evaluate the same normalised kernel; they differ only by table resolution.
        let x: Vec<f64> = (0..64)
            .map(|i| (i as f64 * 0.37).sin() + 0.01 * i as f64)
            .collect();
        let k = Kernel::new(Interpolation::default());
        for step in 0..200 {
            let u = 20.0 + step as f64 * 0.0517;
            let fast = k.polyphase_eval(&x, u.floor() as usize, u - u.floor());
            let slow = k.stretched_eval(&x, u, 1.0);
            assert!((fast - slow).abs() < 1e-5, "u = {u}: {fast} vs {slow}");
        }
    }
}
