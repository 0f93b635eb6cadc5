//! Traction: the motor characteristic, the speed controller, and the trailing train.
//!
//! Characteristic (the usual one of an inverter-fed asynchronous traction motor): constant torque
//! `T_max = P / omega_base` up to the base speed, then constant power `T = P / omega`
//! (`omega` the rotor speed, `omega_base = v_base z2 / (z1 R)`). A PI speed controller on the
//! filtered motor speed holds the target speed; its tractive effort is shared equally by the
//! four motors and clamped by the characteristic. The train behind is a steady resistance at the
//! coupler; by default [`TractionParams::train_power_fraction`] of the rated power at the target
//! speed, so the motors carry a real torque in steady running.

use serde::{Deserialize, Serialize};

use super::dofs::AXLES;
use crate::InputError;

/// Traction parameters (the `[traction]` table of a scenario). The controller holds the ground
/// speed (car body speed, as from a radar sensor).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TractionParams {
    /// Rated power per motor (W). Default 1.2e6 (docs/model.md section 5).
    pub rated_power_per_motor_w: f64,
    /// Base speed, end of the constant-torque range (km/h). Default 60 (docs/model.md section 5).
    pub base_speed_kmh: f64,
    /// Steady pull of the trailing train as a fraction of the rated power of the four motors at the
    /// target speed, `F_train = f 4 P / V`. Default 0.4: 69 kN at 100 km/h, a heavy train on level
    /// track (about 8 % adhesion use on the reference axle load).
    pub train_power_fraction: f64,
    /// Proportional gain of the speed controller, total tractive effort per speed error
    /// (N per m/s). Default 4.5e4: about the locomotive mass over 2 s.
    pub speed_gain_n_per_m_s: f64,
    /// Integral time of the speed controller (s). Default 5.
    pub integral_time_s: f64,
    /// Time constant of the first-order filter on the measured motor speed (s). Default 0.05: it
    /// keeps the mesh-frequency speed ripple out of the torque command.
    pub speed_filter_s: f64,
}

impl Default for TractionParams {
    fn default() -> Self {
        Self {
            rated_power_per_motor_w: 1.2e6,
            base_speed_kmh: 60.0,
            train_power_fraction: 0.4,
            speed_gain_n_per_m_s: 4.5e4,
            integral_time_s: 5.0,
            speed_filter_s: 0.05,
        }
    }
}

impl TractionParams {
    /// Checks every field; errors are prefixed `traction.`.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_positive(
            "traction.rated_power_per_motor_w",
            self.rated_power_per_motor_w,
        )?;
        InputError::check_positive("traction.base_speed_kmh", self.base_speed_kmh)?;
        InputError::check_range(
            "traction.train_power_fraction",
            self.train_power_fraction,
            0.0,
            1.0,
        )?;
        InputError::check_non_negative("traction.speed_gain_n_per_m_s", self.speed_gain_n_per_m_s)?;
        InputError::check_positive("traction.integral_time_s", self.integral_time_s)?;
        InputError::check_positive("traction.speed_filter_s", self.speed_filter_s)?;
        Ok(())
    }
}

/// Constant torque to the base speed, constant power above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionCharacteristic {
    /// Rated power per motor (W).
    pub rated_power_w: f64,
    /// Rotor speed at the base speed (rad/s).
    pub base_rotor_speed_rad_s: f64,
}

impl TractionCharacteristic {
    /// From the parameters, the wheel radius `R` (m) and the gear ratio `z2 / z1`.
    pub(crate) fn new(params: &TractionParams, wheel_radius_m: f64, gear_ratio: f64) -> Self {
        Self {
            rated_power_w: params.rated_power_per_motor_w,
            base_rotor_speed_rad_s: params.base_speed_kmh / 3.6 / wheel_radius_m * gear_ratio,
        }
    }

    /// Largest torque per motor (N m) at rotor speed `omega` (rad/s):
    /// `min(P / omega_base, P / |omega|)`.
    pub(crate) fn max_torque_nm(&self, rotor_speed_rad_s: f64) -> f64 {
        let omega = rotor_speed_rad_s.abs().max(self.base_rotor_speed_rad_s);
        self.rated_power_w / omega
    }
}

/// PI speed controller with conditional integration (no wind-up while clamped).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedController {
    gain: f64,
    integral_time_s: f64,
    filter_s: f64,
    /// Tractive effort fed forward (N): the steady train resistance.
    feedforward_n: f64,
    integral_n: f64,
    filtered_speed_m_s: f64,
    torque_per_newton: f64,
}

impl SpeedController {
    /// A controller starting in steady running at `speed_m_s` with the tractive effort
    /// `feedforward_n` (N); `torque_per_newton = R / (4 z2/z1)` converts the total tractive effort
    /// into the torque of one motor.
    pub(crate) fn new(
        params: &TractionParams,
        speed_m_s: f64,
        feedforward_n: f64,
        torque_per_newton: f64,
    ) -> Self {
        Self {
            gain: params.speed_gain_n_per_m_s,
            integral_time_s: params.integral_time_s,
            filter_s: params.speed_filter_s,
            feedforward_n,
            integral_n: 0.0,
            filtered_speed_m_s: speed_m_s,
            torque_per_newton,
        }
    }

    /// One controller period `dt` (s): filters the measured speed, returns the torque per motor
    /// (N m) `T = (F_ff + K_p e + K_p / T_i int e) R / (4 i)`, clamped to `+-max_torque_nm`.
    pub(crate) fn update(
        &mut self,
        dt: f64,
        target_m_s: f64,
        measured_m_s: f64,
        max_torque_nm: f64,
    ) -> f64 {
        let alpha = dt / (self.filter_s + dt);
        self.filtered_speed_m_s += alpha * (measured_m_s - self.filtered_speed_m_s);
        let error = target_m_s - self.filtered_speed_m_s;
        let force = |integral: f64| self.feedforward_n + self.gain * error + integral;
        let trial = self.integral_n + self.gain * error * dt / self.integral_time_s;
        let limit = max_torque_nm / self.torque_per_newton;
        if force(trial).abs() <= limit {
            self.integral_n = trial;
        }
        (force(self.integral_n) * self.torque_per_newton).clamp(-max_torque_nm, max_torque_nm)
    }

    /// Sets the tractive effort fed forward (N): the steady train resistance plus, with a speed
    /// profile, the force that accelerates the locomotive along it.
    pub(crate) fn set_feedforward_n(&mut self, feedforward_n: f64) {
        self.feedforward_n = feedforward_n;
    }

    /// The speed the controller currently sees (m/s).
    pub fn filtered_speed_m_s(&self) -> f64 {
        self.filtered_speed_m_s
    }
}

/// Steady pull of the trailing train (N, positive = resisting): `f 4 P / V`.
pub(crate) fn train_resistance_n(params: &TractionParams, speed_m_s: f64) -> f64 {
    params.train_power_fraction * AXLES as f64 * params.rated_power_per_motor_w / speed_m_s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn characteristic_is_constant_torque_then_constant_power() {
        // Reference: 1.2 MW, 60 km/h, R = 0.625 m, i = 120/23.
        let p = TractionParams::default();
        let ratio = 120.0 / 23.0;
        let c = TractionCharacteristic::new(&p, 0.625, ratio);
        let w_base = 60.0 / 3.6 / 0.625 * ratio;
        let t_max = 1.2e6 / w_base;
        assert!((c.max_torque_nm(0.0) - t_max).abs() < 1e-9);
        assert!((c.max_torque_nm(0.5 * w_base) - t_max).abs() < 1e-9);
        let w = 2.0 * w_base;
        assert!((c.max_torque_nm(w) * w - 1.2e6).abs() < 1e-6);
    }

    #[test]
    fn controller_holds_the_feedforward_at_target_and_pushes_when_slow() {
        let p = TractionParams::default();
        let tpn = 0.625 / (4.0 * 120.0 / 23.0);
        let mut c = SpeedController::new(&p, 27.0, 6e4, tpn);
        let t = c.update(1e-3, 27.0, 27.0, 1e5);
        assert!((t - 6e4 * tpn).abs() < 1e-9);
        let t_slow = c.update(1e-3, 27.0, 26.0, 1e5);
        assert!(t_slow > t);
        // Clamped and no wind-up.
        for _ in 0..10_000 {
            assert!(c.update(1e-3, 27.0, 0.0, 1000.0) <= 1000.0);
        }
        assert!(c.integral_n * tpn <= 1000.0 + 1e-9);
    }
}
