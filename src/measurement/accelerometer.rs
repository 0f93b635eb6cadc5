//! The accelerometer: its mounted resonance, its broadband electronic noise and its output
//! low-pass, applied to the simulated (true) acceleration of the body it sits on.
//!
//! Stages, in signal order (each optional):
//! 1. mounted resonance: the base-excited seismic mass, `H_r(s) = w_r^2 / (s^2 + (w_r / Q) s +
//!    w_r^2)`, which lifts the response towards `f_r` (+2.5 dB at `f_r / 2` for `Q = 20`) — the
//!    usual datasheet model of an accelerometer's frequency response (e.g. Serridge & Licht,
//!    "Piezoelectric accelerometer and vibration preamplifier handbook", Brüel & Kjær 1987, ch. 3);
//! 2. broadband noise: white Gaussian noise of one-sided density `n` \[(m/s^2)/sqrt(Hz)\], i.e.
//!    standard deviation `n sqrt(fs / 2)` per sample at the record's rate `fs`, or, with `snr_db`,
//!    of the density that puts `SNR` dB between the signal RMS and the noise RMS in the low-pass
//!    band (its equivalent noise bandwidth);
//! 3. output low-pass: a Butterworth low-pass of even order at `low_pass_hz` (the sensor's
//!    specified frequency range, e.g. 10 kHz).

use serde::{Deserialize, Serialize};

use super::filter::{Biquad, Cascade, rename_field};
use crate::InputError;
use crate::signal::indicators::rms;
use crate::signal::synthetic::GaussianNoise;

/// Default noise density \[(m/s^2)/sqrt(Hz)\]: 5e-3, about 0.5 mg/sqrt(Hz). A good IEPE
/// accelerometer alone reaches 10 to 50 ug/sqrt(Hz) (Brüel & Kjær and PCB datasheets); on a
/// locomotive bogie the measured floor is one to two orders above that from cable, connector and
/// DAQ noise and the traction converter's electromagnetic interference, and from the vibration of
/// everything the model leaves out (brake rigging, cooling fans, the other axles' gears). The
/// value puts the noise RMS over a 10 kHz band at 0.5 m/s^2.
pub(crate) const DEFAULT_NOISE_DENSITY: f64 = 5e-3;

/// Default mounted resonance \[Hz\]: 20 kHz, a stud-mounted industrial accelerometer (below the
/// 25 kHz Nyquist frequency of a model sampled at its 2e-5 s step).
pub(crate) const DEFAULT_RESONANCE_HZ: f64 = 20_000.0;

/// Default quality factor of the mounted resonance \[-\].
pub(crate) const DEFAULT_RESONANCE_Q: f64 = 20.0;

/// Default output low-pass \[Hz\]: the 10 kHz upper frequency limit of the sensor.
pub(crate) const DEFAULT_LOW_PASS_HZ: f64 = 10_000.0;

/// The accelerometer stage (the `[measurement.accelerometer]` table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AccelerometerParams {
    /// One-sided broadband noise density \[(m/s^2)/sqrt(Hz)\], >= 0. Default
    /// [`DEFAULT_NOISE_DENSITY`]. Ignored when `snr_db` is set.
    pub noise_density_m_s2_per_sqrt_hz: f64,
    /// Signal-to-noise ratio in the low-pass band \[dB\] instead of the density. Default none.
    pub snr_db: Option<f64>,
    /// Mounted resonance \[Hz\] (none = ideal). Default [`DEFAULT_RESONANCE_HZ`].
    pub resonance_hz: Option<f64>,
    /// Quality factor of the resonance \[-\], > 0.5. Default [`DEFAULT_RESONANCE_Q`].
    pub resonance_q: f64,
    /// Output low-pass -3 dB frequency \[Hz\] (none = no low-pass). Default [`DEFAULT_LOW_PASS_HZ`].
    pub low_pass_hz: Option<f64>,
    /// Order of the Butterworth output low-pass (even, 2 to 16). Default 2.
    pub low_pass_order: usize,
}

impl Default for AccelerometerParams {
    fn default() -> Self {
        Self {
            noise_density_m_s2_per_sqrt_hz: DEFAULT_NOISE_DENSITY,
            snr_db: None,
            resonance_hz: Some(DEFAULT_RESONANCE_HZ),
            resonance_q: DEFAULT_RESONANCE_Q,
            low_pass_hz: Some(DEFAULT_LOW_PASS_HZ),
            low_pass_order: 2,
        }
    }
}

impl AccelerometerParams {
    /// Checks the fields (frequencies against the record's rate when measuring).
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_non_negative(
            "measurement.accelerometer.noise_density_m_s2_per_sqrt_hz",
            self.noise_density_m_s2_per_sqrt_hz,
        )?;
        if let Some(snr) = self.snr_db {
            InputError::check_range("measurement.accelerometer.snr_db", snr, -40.0, 200.0)?;
        }
        if self.resonance_q.is_nan() || self.resonance_q <= 0.5 {
            return Err(InputError::new(
                "measurement.accelerometer.resonance_q",
                self.resonance_q,
                "must be > 0.5 (an under-damped mounted resonance)",
            ));
        }
        Ok(())
    }

    /// The output low-pass at the record's rate `fs_hz`, if any.
    pub(crate) fn low_pass(&self, fs_hz: f64) -> Result<Option<Cascade>, InputError> {
        self.low_pass_hz
            .map(|fc| {
                Cascade::butterworth(self.low_pass_order, fc, fs_hz)
                    .map_err(|e| rename_field(e, "measurement.accelerometer.low_pass"))
            })
            .transpose()
    }

    /// Equivalent noise bandwidth of the output low-pass at the record's rate \[Hz\]:
    /// `int_0^{fs/2} |H(f)|^2 df` of the digital filter (midpoint rule on 4096 intervals), or
    /// `fs / 2` without one.
    pub(crate) fn noise_bandwidth_hz(&self, fs_hz: f64) -> Result<f64, InputError> {
        Ok(match self.low_pass(fs_hz)? {
            Some(lp) => {
                let n = 4096;
                let df = 0.5 * fs_hz / n as f64;
                (0..n)
                    .map(|i| lp.gain((i as f64 + 0.5) * df, fs_hz).powi(2) * df)
                    .sum()
            }
            None => 0.5 * fs_hz,
        })
    }

    /// The measured signal: `x` (the true acceleration sampled at `fs_hz`) through the resonance,
    /// plus noise from `seed`, through the low-pass. Filters start from rest at sample 0.
    pub(crate) fn measure(&self, x: &[f64], fs_hz: f64, seed: u64) -> Result<Vec<f64>, InputError> {
        self.validate()?;
        let mut y = x.to_vec();
        if let Some(fr) = self.resonance_hz {
            Biquad::low_pass(fr, self.resonance_q, fs_hz)
                .map_err(|e| rename_field(e, "measurement.accelerometer.resonance"))?
                .apply(&mut y);
        }
        let density = match self.snr_db {
            Some(snr) => rms(&y) / 10f64.powf(snr / 20.0) / self.noise_bandwidth_hz(fs_hz)?.sqrt(),
            None => self.noise_density_m_s2_per_sqrt_hz,
        };
        add_white_noise(&mut y, density, fs_hz, seed);
        if let Some(lp) = self.low_pass(fs_hz)? {
            lp.apply(&mut y);
        }
        Ok(y)
    }
}

/// Adds white Gaussian noise of one-sided density `density` \[unit/sqrt(Hz)\] to a record sampled
/// at `fs_hz`: per-sample standard deviation `density sqrt(fs / 2)` (the variance spread evenly
/// over 0 to fs / 2). Nothing is drawn when the density is zero.
pub(crate) fn add_white_noise(x: &mut [f64], density: f64, fs_hz: f64, seed: u64) {
    if density == 0.0 {
        return;
    }
    let sigma = density * (0.5 * fs_hz).sqrt();
    let mut noise = GaussianNoise::new(seed);
    for v in x.iter_mut() {
        *v += sigma * noise.sample();
    }
}
