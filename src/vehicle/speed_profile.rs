//! The target speed over time that the traction controller follows (the `[speed_profile]` table
//! of a scenario): constant (the default), a linear ramp, or a slow sinusoidal variation of a few
//! percent. It exercises the synchronous average at varying speed, as on a real line.
//!
//! With `v0` the scenario's speed, `c = change_pct / 100`, `T` the duration and `P` the period:
//! - constant: `v(t) = v0`;
//! - ramp: `v(t) = v0 (1 + c t / T)` (from `v0` to `v0 (1 + c)` at the end of the run);
//! - sine: `v(t) = v0 (1 + c sin(2 pi t / P))`.
//!
//! The controller gets the target and, as feed-forward, the force `M_eff dv/dt` that accelerates
//! the locomotive's bodies (the trailing train is a steady pull without inertia,
//! docs/model.md section 5); its PI part corrects the rest.

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use crate::InputError;

/// The shape of the target speed over time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpeedProfileKind {
    /// Constant target speed.
    #[default]
    Constant,
    /// Linear change by `change_pct` over the run.
    Ramp,
    /// Sinusoidal variation of amplitude `change_pct` and period `period_s`.
    Sine,
}

impl std::str::FromStr for SpeedProfileKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "constant" => Ok(Self::Constant),
            "ramp" => Ok(Self::Ramp),
            "sine" => Ok(Self::Sine),
            other => Err(format!(
                "unknown speed profile '{other}' (constant, ramp, sine)"
            )),
        }
    }
}

impl std::fmt::Display for SpeedProfileKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Constant => "constant",
            Self::Ramp => "ramp",
            Self::Sine => "sine",
        })
    }
}

/// The target speed profile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpeedProfile {
    /// Shape. Default constant.
    pub kind: SpeedProfileKind,
    /// Ramp: change over the run; sine: amplitude \[% of the scenario speed\], within +-20.
    /// Default 2.
    pub change_pct: f64,
    /// Sine: period \[s\], >= 0.5. Default 8 (2 % at 100 km/h: peak acceleration 0.44 m/s^2).
    pub period_s: f64,
}

impl Default for SpeedProfile {
    fn default() -> Self {
        Self {
            kind: SpeedProfileKind::Constant,
            change_pct: 2.0,
            period_s: 8.0,
        }
    }
}

impl SpeedProfile {
    /// Checks the fields (errors prefixed `speed_profile.`).
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_range("speed_profile.change_pct", self.change_pct, -20.0, 20.0)?;
        if self.kind == SpeedProfileKind::Sine
            && !(self.period_s >= 0.5 && self.period_s.is_finite())
        {
            return Err(InputError::new(
                "speed_profile.period_s",
                self.period_s,
                "must be >= 0.5 s (a slow variation the locomotive can follow)",
            ));
        }
        Ok(())
    }

    /// Largest target acceleration \[m/s^2\] over the run.
    pub(crate) fn peak_acceleration_m_s2(&self, v0_m_s: f64, duration_s: f64) -> f64 {
        let c = (self.change_pct / 100.0).abs();
        match self.kind {
            SpeedProfileKind::Constant => 0.0,
            SpeedProfileKind::Ramp => v0_m_s * c / duration_s,
            SpeedProfileKind::Sine => v0_m_s * c * TAU / self.period_s,
        }
    }

    /// Target speed at time `t` \[m/s\] for the scenario speed `v0_m_s` and duration `duration_s`.
    pub(crate) fn speed_m_s(&self, v0_m_s: f64, duration_s: f64, t: f64) -> f64 {
        let c = self.change_pct / 100.0;
        match self.kind {
            SpeedProfileKind::Constant => v0_m_s,
            SpeedProfileKind::Ramp => v0_m_s * (1.0 + c * t / duration_s),
            SpeedProfileKind::Sine => v0_m_s * (1.0 + c * (TAU * t / self.period_s).sin()),
        }
    }

    /// Target acceleration `dv/dt` at time `t` \[m/s^2\].
    pub(crate) fn acceleration_m_s2(&self, v0_m_s: f64, duration_s: f64, t: f64) -> f64 {
        let c = self.change_pct / 100.0;
        match self.kind {
            SpeedProfileKind::Constant => 0.0,
            SpeedProfileKind::Ramp => v0_m_s * c / duration_s,
            SpeedProfileKind::Sine => {
                v0_m_s * c * TAU / self.period_s * (TAU * t / self.period_s).cos()
            }
        }
    }

    /// Distance covered in `duration_s` at the target speed \[m\] (the integral of
    /// [`Self::speed_m_s`]; `v0 T` for the constant profile, computed as that product).
    pub(crate) fn distance_m(&self, v0_m_s: f64, duration_s: f64) -> f64 {
        let c = self.change_pct / 100.0;
        match self.kind {
            SpeedProfileKind::Constant => v0_m_s * duration_s,
            SpeedProfileKind::Ramp => v0_m_s * duration_s * (1.0 + 0.5 * c),
            SpeedProfileKind::Sine => {
                let w = TAU / self.period_s;
                v0_m_s * (duration_s + c / w * (1.0 - (w * duration_s).cos()))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_the_integral_of_the_speed_and_acceleration_its_derivative() {
        for kind in [
            SpeedProfileKind::Constant,
            SpeedProfileKind::Ramp,
            SpeedProfileKind::Sine,
        ] {
            let p = SpeedProfile {
                kind,
                change_pct: 3.0,
                period_s: 1.3,
            };
            let (v0, t_end) = (27.8, 3.0);
            let n = 30_000;
            let h = t_end / n as f64;
            // Simpson's rule, error ~ h^4 v'''' (1e-12 here).
            let integral: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * p.speed_m_s(v0, t_end, i as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0;
            assert!((integral - p.distance_m(v0, t_end)).abs() < 1e-9, "{kind}");
            let t = 0.77;
            let fd = (p.speed_m_s(v0, t_end, t + 1e-6) - p.speed_m_s(v0, t_end, t - 1e-6)) / 2e-6;
            assert!(
                (fd - p.acceleration_m_s2(v0, t_end, t)).abs() < 1e-6,
                "{kind}"
            );
        }
        assert!(SpeedProfile::default().validate().is_ok());
        let bad = SpeedProfile {
            kind: SpeedProfileKind::Sine,
            period_s: 0.1,
            ..SpeedProfile::default()
        };
        assert_eq!(bad.validate().unwrap_err().field, "speed_profile.period_s");
    }
}
