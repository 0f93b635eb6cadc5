//! Configuration of the rail irregularity (`[irregularity]` table of a scenario).

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Rail vertical-profile irregularity: American class, seed and wavelength band. Unknown keys are
/// rejected; every field has a default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IrregularityParams {
    /// FRA / American track class 1 (worst) to 6 (best), or 0 for a perfectly smooth rail.
    /// Default 6 (the reference scenario of issue 4).
    pub class: u8,
    /// Seed of the random phases (any integer 0 ..= 2^63 - 1 in TOML). The same seed gives the same
    /// profile, bit for bit, on every machine. Default 2019.
    pub seed: u64,
    /// Shortest wavelength generated (m). Default 0.5 m: 56 Hz at 100 km/h, so the profile excites
    /// the car body (about 1 Hz), bogie (5-10 Hz) and wheelset-on-track P2 (30-60 Hz) modes; shorter
    /// waves (corrugation, welds) are outside the American spectrum, which was fitted to
    /// long-wave geometry measurements.
    pub min_wavelength_m: f64,
    /// Longest wavelength generated (m). Default 50 m: 0.56 Hz at 100 km/h, below the car-body
    /// bounce and pitch (about 1 Hz); longer waves only move the whole vehicle quasi-statically.
    pub max_wavelength_m: f64,
    /// Spacing of the stored profile samples (m). Default 0.025 m (20 samples per shortest wave;
    /// cubic Hermite interpolation between them is then exact to about 3e-5 of the shortest wave's
    /// amplitude). Must be at most `min_wavelength_m / 8`.
    pub sample_spacing_m: f64,
}

impl Default for IrregularityParams {
    fn default() -> Self {
        Self {
            class: 6,
            seed: 2019,
            min_wavelength_m: 0.5,
            max_wavelength_m: 50.0,
            sample_spacing_m: 0.025,
        }
    }
}

impl IrregularityParams {
    /// A perfectly smooth rail (class 0).
    pub fn none() -> Self {
        Self {
            class: 0,
            ..Self::default()
        }
    }

    /// Check every field; errors name the field (prefixed `irregularity.`), value and limit.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        if self.class > 6 {
            return Err(InputError::new(
                "irregularity.class",
                self.class,
                "must be 0 (none) or an American class 1..=6",
            ));
        }
        InputError::check_positive("irregularity.min_wavelength_m", self.min_wavelength_m)?;
        InputError::check_positive("irregularity.max_wavelength_m", self.max_wavelength_m)?;
        if self.max_wavelength_m <= self.min_wavelength_m {
            return Err(InputError::new(
                "irregularity.max_wavelength_m",
                self.max_wavelength_m,
                format!("must be > min_wavelength_m = {} m", self.min_wavelength_m),
            ));
        }
        InputError::check_positive("irregularity.sample_spacing_m", self.sample_spacing_m)?;
        if self.sample_spacing_m > self.min_wavelength_m / 8.0 {
            return Err(InputError::new(
                "irregularity.sample_spacing_m",
                self.sample_spacing_m,
                format!(
                    "must be <= min_wavelength_m / 8 = {} m",
                    self.min_wavelength_m / 8.0
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_round_trip() {
        let p = IrregularityParams::default();
        p.validate().unwrap();
        let back: IrregularityParams = toml::from_str(&toml::to_string(&p).unwrap()).unwrap();
        assert_eq!(back, p);
        let q: IrregularityParams = toml::from_str("class = 3\nseed = 11").unwrap();
        assert_eq!((q.class, q.seed, q.max_wavelength_m), (3, 11, 50.0));
        IrregularityParams::none().validate().unwrap();
    }

    #[test]
    fn bad_input_is_rejected_with_the_field_name() {
        assert!(toml::from_str::<IrregularityParams>("grade = 3").is_err());
        let cases = [
            (
                IrregularityParams {
                    class: 7,
                    ..Default::default()
                },
                "class",
            ),
            (
                IrregularityParams {
                    max_wavelength_m: 0.4,
                    ..Default::default()
                },
                "max_wavelength_m",
            ),
            (
                IrregularityParams {
                    sample_spacing_m: 0.1,
                    ..Default::default()
                },
                "sample_spacing_m",
            ),
            (
                IrregularityParams {
                    min_wavelength_m: f64::INFINITY,
                    ..Default::default()
                },
                "min_wavelength_m",
            ),
        ];
        for (p, field) in cases {
            let msg = p.validate().unwrap_err().to_string();
            assert!(msg.contains(field), "{msg}");
        }
    }
}
