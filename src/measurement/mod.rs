//! The measurement chain between the simulated vibration and the condition indicators: the
//! accelerometer, the data acquisition and the tachometer of a condition-monitoring system
//! (docs/model.md section 11 takes the simulated signals; this module makes them look measured).
//!
//! - [`filter`]: second-order sections by the bilinear transform, Butterworth cascades;
//! - [`accelerometer`]: mounted resonance, broadband noise (density or SNR), output low-pass;
//! - [`daq`]: anti-aliasing filter, sampling at the DAQ rate, quantisation;
//! - [`tachometer`]: `N` pulses per motor-shaft revolution with timing jitter.
//!
//! Every stage is optional: a [`MeasurementChain`] with no stage leaves the simulated signals and
//! the simulated shaft angle untouched (the study then averages with the angle as before, bit for
//! bit). With any stage on, the study records its runs at every integration step (50 kHz at the
//! reference 2e-5 s step) as the "analogue" input of the chain.

pub mod accelerometer;
pub mod daq;
pub mod filter;
pub mod tachometer;

pub use accelerometer::AccelerometerParams;
pub use daq::DaqParams;
pub use tachometer::{PulseTrain, TachometerParams};

use serde::{Deserialize, Serialize};

use crate::InputError;

/// The stages of the measurement chain (the `[measurement]` table; a missing table = stage off).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasurementChain {
    /// Accelerometer on every vibration channel. Default off.
    pub accelerometer: Option<AccelerometerParams>,
    /// DAQ after the accelerometer. Default off (the record's own rate, no quantisation).
    pub daq: Option<DaqParams>,
    /// Tachometer pulses instead of the simulated shaft angle. Default off.
    pub tachometer: Option<TachometerParams>,
    /// Base seed of the sensor noise and the tachometer jitter (each channel and replica gets its
    /// own stream, [`stream_seed`]). Default 0.
    pub seed: u64,
}

impl MeasurementChain {
    /// Every stage at its documented default: the realistic chain of `locogear study`.
    pub fn realistic() -> Self {
        Self {
            accelerometer: Some(AccelerometerParams::default()),
            daq: Some(DaqParams::default()),
            tachometer: Some(TachometerParams::default()),
            seed: 0,
        }
    }

    /// Whether no stage is on.
    pub fn is_off(&self) -> bool {
        self.accelerometer.is_none() && self.daq.is_none() && self.tachometer.is_none()
    }

    /// Checks every stage that is on.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        if let Some(a) = &self.accelerometer {
            a.validate()?;
        }
        if let Some(d) = &self.daq {
            d.validate()?;
        }
        if let Some(t) = &self.tachometer {
            t.validate()?;
        }
        Ok(())
    }

    /// The rate of the measured signals for an input record at `fs_in_hz` \[Hz\].
    pub(crate) fn output_rate_hz(&self, fs_in_hz: f64) -> f64 {
        self.daq.map_or(fs_in_hz, |d| d.sample_rate_hz)
    }

    /// One vibration channel through the accelerometer and the DAQ: `x` is the true signal
    /// sampled at `fs_in_hz` from time 0; the result is sampled at [`Self::output_rate_hz`] from
    /// time 0. `seed` is the channel's noise stream.
    pub(crate) fn measure(
        &self,
        x: &[f64],
        fs_in_hz: f64,
        seed: u64,
    ) -> Result<Vec<f64>, InputError> {
        let sensed = match &self.accelerometer {
            Some(a) => a.measure(x, fs_in_hz, seed)?,
            None => x.to_vec(),
        };
        match &self.daq {
            Some(d) => d.acquire(&sensed, fs_in_hz),
            None => Ok(sensed),
        }
    }
}

/// An independent seed for stream `stream` of base seed `base` (SplitMix64 finaliser of
/// `base + (stream + 1) * golden ratio`; Steele, Lea & Flood 2014), so that every channel,
/// replica and the tachometer draw uncorrelated noise.
pub(crate) fn stream_seed(base: u64, stream: u64) -> u64 {
    let mut z = base.wrapping_add(stream.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests;
