//! Fault features of the gear vibration (docs/model.md section 11).
//!
//! - [`asa`]: angular synchronous averaging with the shaft angle or one pulse per revolution as
//!   tachometer;
//! - [`spectrum`]: order spectrum of the average (rustfft) and order-bin filtering;
//! - [`derived`]: regular, residual and difference signals;
//! - [`indicators`]: RMS, kurtosis, crest factor, FM0, FM4, M6A, M8A, NA4, NB4, energy ratio,
//!   sideband level factor, and the frequency-domain statistics of the order spectrum;
//! - [`analysis`]: one call from in-memory arrays to all of it ([`analyze_angle`]);
//! - [`synthetic`]: reproducible test signals (speed fluctuation, Gaussian noise);
//! - [`decimate`]: the anti-alias FIR decimator of the `simulate` and `cosim` outputs
//!   (docs/model.md section 11.5).

pub mod analysis;
pub mod asa;
pub mod decimate;
pub mod derived;
pub mod indicators;
pub mod spectrum;
pub mod synthetic;

pub use analysis::{Analysis, AnalysisConfig, analyze_angle, analyze_asa, analyze_pulses};
pub use asa::{
    Asa, AsaConfig, Interpolation, asa_from_angle, asa_from_pulse_train, asa_from_pulses,
};
pub use derived::{DerivedConfig, DerivedSignals, OrderSets};
pub use indicators::{FrequencyStats, IndicatorConfig, Indicators};
