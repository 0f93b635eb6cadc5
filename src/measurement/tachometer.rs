//! The tachometer: `N` pulses per revolution of the motor shaft (a toothed speed-sensor wheel or
//! an encoder on the rotor, which carries the pinion), each time-stamped with a random timing
//! error.
//!
//! Pulse `p` marks the shaft angle `2 pi p / N`; its ideal time is where the simulated shaft
//! angle crosses that value, found by linear interpolation between the two recorded samples that
//! bracket it (angle error at most `theta'' dt^2 / 8`); the measured time adds Gaussian jitter of
//! standard deviation `sigma_t` (edge detection and time-stamping noise). Pulse `p = k N` is the
//! index pulse of revolution `k`.

use serde::{Deserialize, Serialize};

use crate::InputError;
use crate::signal::synthetic::GaussianNoise;

/// Default pulses per revolution: 64, a common toothed wheel of traction-motor speed sensors.
pub(crate) const DEFAULT_PULSES_PER_REV: usize = 64;

/// Default timing jitter \[s\]: 2 us standard deviation (edge noise of a magnetoresistive speed
/// sensor at a few hundred hertz pulse rate, time-stamped by the DAQ's counter). At the 849 Hz mesh
/// frequency it is a phase error of 0.01 rad.
pub(crate) const DEFAULT_JITTER_S: f64 = 2e-6;

/// The tachometer stage (the `[measurement.tachometer]` table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TachometerParams {
    /// Pulses per motor-shaft revolution `N`, 1 to 4096. Default [`DEFAULT_PULSES_PER_REV`].
    pub pulses_per_rev: usize,
    /// Standard deviation of the pulse timing error \[s\], >= 0. Default [`DEFAULT_JITTER_S`].
    pub jitter_s: f64,
}

impl Default for TachometerParams {
    fn default() -> Self {
        Self {
            pulses_per_rev: DEFAULT_PULSES_PER_REV,
            jitter_s: DEFAULT_JITTER_S,
        }
    }
}

/// Measured pulse instants of a shaft.
#[derive(Debug, Clone, PartialEq)]
pub struct PulseTrain {
    /// Pulse times \[s\], strictly increasing.
    pub times_s: Vec<f64>,
    /// Pulses per revolution `N`.
    pub pulses_per_rev: usize,
    /// Absolute index of the first pulse (it marks the angle `2 pi first_pulse / N`).
    pub first_pulse: i64,
}

impl TachometerParams {
    /// Checks the fields.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        if !(1..=4096).contains(&self.pulses_per_rev) {
            return Err(InputError::new(
                "measurement.tachometer.pulses_per_rev",
                self.pulses_per_rev,
                "must be within 1..=4096",
            ));
        }
        InputError::check_range("measurement.tachometer.jitter_s", self.jitter_s, 0.0, 1e-3)
    }

    /// The pulses of the shaft whose unwrapped angle `angle_rad[i]` (strictly increasing) is
    /// sampled at `time_s[i]`, with jitter drawn from `seed`. Fails if the jitter would reorder
    /// pulses (it must stay below a tenth of the shortest pulse interval).
    pub(crate) fn pulses(
        &self,
        time_s: &[f64],
        angle_rad: &[f64],
        seed: u64,
    ) -> Result<PulseTrain, InputError> {
        self.validate()?;
        if time_s.len() != angle_rad.len() || time_s.len() < 2 {
            return Err(InputError::new(
                "measurement.tachometer.angle",
                angle_rad.len(),
                format!(
                    "must have as many samples as the time base ({}), at least 2",
                    time_s.len()
                ),
            ));
        }
        let n = self.pulses_per_rev as f64;
        let step = std::f64::consts::TAU / n;
        let first = (angle_rad[0] / step).ceil() as i64;
        let last = (angle_rad[angle_rad.len() - 1] / step).floor() as i64;
        let mut times = Vec::with_capacity((last - first + 1).max(0) as usize);
        let mut i = 0usize;
        for p in first..=last {
            let target = p as f64 * step;
            while i + 2 < angle_rad.len() && angle_rad[i + 1] <= target {
                i += 1;
            }
            let (a0, a1) = (angle_rad[i], angle_rad[i + 1]);
            if a1 <= a0 {
                return Err(InputError::new(
                    format!("measurement.tachometer.angle[{}]", i + 1),
                    a1,
                    "must increase strictly (the shaft must turn forward)",
                ));
            }
            let s = (target - a0) / (a1 - a0);
            times.push(time_s[i] + s * (time_s[i + 1] - time_s[i]));
        }
        let shortest = times
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        if self.jitter_s > 0.1 * shortest {
            return Err(InputError::new(
                "measurement.tachometer.jitter_s",
                self.jitter_s,
                format!("must be below a tenth of the shortest pulse interval ({shortest:e} s)"),
            ));
        }
        if self.jitter_s > 0.0 {
            let mut noise = GaussianNoise::new(seed);
            for t in times.iter_mut() {
                *t += self.jitter_s * noise.sample();
            }
        }
        Ok(PulseTrain {
            times_s: times,
            pulses_per_rev: self.pulses_per_rev,
            first_pulse: first,
        })
    }
}
