//! The inverter-fed traction motor between the locomotive's torque demand and the gear drive
//! (`docs/model.md` section 13): the rated traction characteristic, the closed-loop torque
//! control as a first-order lag, and the inverter's pulsating torque at 6 and 12 times the stator
//! frequency. It knows nothing of FMI; the TractionMotor FMU (`crate::fmus::traction_motor`)
//! wraps it.
//!
//! Equations (`docs/model.md` section 13), with `omega_r` the rotor speed (rad/s), `T*` the torque
//! demand (N m), `T` the mean air-gap torque (the lag's state) and `theta_s` the stator's electrical
//! angle (rad):
//!
//! - characteristic: `T_lim(omega_r) = P / max(|omega_r|, omega_b)` (constant torque
//!   `T_max = P / omega_b` up to the base speed, constant power `P` above);
//! - torque control: `tau T' = clamp(T*, -T_lim, T_lim) - T`, integrated exactly over a step with
//!   the demand and the rotor speed held;
//! - stator frequency: `f_s = p omega_r / (2 pi) + f_sl T / T_max` (the slip frequency grows with
//!   the torque, `f_sl` at the maximum torque: the constant-flux region of an induction motor);
//!   `theta_s' = 2 pi f_s`;
//! - air-gap torque: `T_e = T (1 + a_6 sin(6 theta_s) + a_12 sin(12 theta_s))`;
//! - air-gap power: `P_ag = T_e 2 pi f_s / p` (the power the stator delivers across the gap,
//!   stator losses neglected; the shaft receives `T_e omega_r`).

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Motor parameters in SI units (the `motor.` fields of errors). Defaults: the reference
/// locomotive's motors (`docs/model.md` section 13.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotorParams {
    /// Rated power P (W). Default 1.2e6: 1,200 kW per motor, the rating of the HXD1-type Bo-Bo
    /// locomotives (9.6 MW over 8 motors) and of `crate::vehicle::TractionParams`.
    pub rated_power_w: f64,
    /// Base rotor speed `omega_b`, end of the constant-torque range (rad/s). Default 139.13 rad/s:
    /// 60 km/h (`docs/model.md` section 5.4) on the 0.625 m wheel through the 120/23 gear.
    pub base_speed_rad_s: f64,
    /// Time constant `tau` of the closed-loop torque control (s). Default 5e-3: a torque
    /// bandwidth of about 30 Hz, usual for field-oriented control of IGBT traction inverters.
    pub time_constant_s: f64,
    /// Slip frequency `f_sl` at the maximum torque (Hz). Default 1.5 Hz: about 2 % slip at the
    /// stator frequency of 100 km/h, usual for a large traction induction motor.
    pub slip_frequency_hz: f64,
    /// Amplitude `a_6` of the torque pulsation at 6 `f_s`, as a fraction of the mean torque.
    /// Default 0.03.
    pub ripple_6_fraction: f64,
    /// Amplitude `a_12` of the torque pulsation at 12 `f_s`, as a fraction of the mean torque.
    /// Default 0.015.
    pub ripple_12_fraction: f64,
    /// Pole pairs p. Default 2 (a four-pole motor).
    pub pole_pairs: u32,
}

/// The reference base rotor speed (rad/s): 60 km/h on the 0.625 m wheel through the 120/23 gear
/// (`docs/model.md` sections 3.6 and 5.4).
pub(crate) const REFERENCE_BASE_SPEED_RAD_S: f64 = 60.0 / 3.6 / 0.625 * (120.0 / 23.0);

impl Default for MotorParams {
    fn default() -> Self {
        Self {
            rated_power_w: 1.2e6,
            base_speed_rad_s: REFERENCE_BASE_SPEED_RAD_S,
            time_constant_s: 5e-3,
            slip_frequency_hz: 1.5,
            ripple_6_fraction: 0.03,
            ripple_12_fraction: 0.015,
            pole_pairs: 2,
        }
    }
}

impl MotorParams {
    /// Checks every field; errors are named `motor.<field>`.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_positive("motor.rated_power_w", self.rated_power_w)?;
        InputError::check_positive("motor.base_speed_rad_s", self.base_speed_rad_s)?;
        InputError::check_positive("motor.time_constant_s", self.time_constant_s)?;
        InputError::check_non_negative("motor.slip_frequency_hz", self.slip_frequency_hz)?;
        InputError::check_range("motor.ripple_6_fraction", self.ripple_6_fraction, 0.0, 1.0)?;
        InputError::check_range(
            "motor.ripple_12_fraction",
            self.ripple_12_fraction,
            0.0,
            1.0,
        )?;
        if self.pole_pairs == 0 {
            return Err(InputError::new("motor.pole_pairs", 0, "must be >= 1"));
        }
        Ok(())
    }

    /// Maximum torque `T_max = P / omega_b` (N m): 8,625 N m for the reference motor.
    pub(crate) fn max_torque_nm(&self) -> f64 {
        self.rated_power_w / self.base_speed_rad_s
    }

    /// Torque limit `T_lim = P / max(|omega_r|, omega_b)` (N m) at rotor speed `omega_r` (rad/s).
    pub(crate) fn torque_limit_nm(&self, rotor_speed_rad_s: f64) -> f64 {
        self.rated_power_w / rotor_speed_rad_s.abs().max(self.base_speed_rad_s)
    }

    /// The demand clamped to the characteristic, `clamp(T*, -T_lim, T_lim)` (N m).
    pub(crate) fn clamped_demand_nm(&self, demand_nm: f64, rotor_speed_rad_s: f64) -> f64 {
        let limit = self.torque_limit_nm(rotor_speed_rad_s);
        demand_nm.clamp(-limit, limit)
    }

    /// Stator frequency `f_s = p omega_r / (2 pi) + f_sl T / T_max` (Hz) at rotor speed `omega_r`
    /// and mean torque `T`.
    pub(crate) fn stator_frequency_hz(&self, rotor_speed_rad_s: f64, torque_nm: f64) -> f64 {
        f64::from(self.pole_pairs) * rotor_speed_rad_s / TAU
            + self.slip_frequency_hz * torque_nm / self.max_torque_nm()
    }

    /// The relative pulsation `r(theta_s) = a_6 sin(6 theta_s) + a_12 sin(12 theta_s)` and its
    /// derivative with respect to `theta_s`.
    fn ripple(&self, stator_angle_rad: f64) -> (f64, f64) {
        let (s6, c6) = (6.0 * stator_angle_rad).sin_cos();
        let (s12, c12) = (12.0 * stator_angle_rad).sin_cos();
        (
            self.ripple_6_fraction * s6 + self.ripple_12_fraction * s12,
            6.0 * self.ripple_6_fraction * c6 + 12.0 * self.ripple_12_fraction * c12,
        )
    }
}

/// The motor's outputs at one instant (or their time derivatives, [`TractionMotor::rates`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotorOutputs {
    /// Air-gap torque `T_e` (N m), into the gear drive's rotor.
    pub airgap_torque_nm: f64,
    /// Stator (electrical) frequency `f_s` (Hz).
    pub stator_frequency_hz: f64,
    /// Air-gap power `P_ag = T_e 2 pi f_s / p` (W).
    pub power_w: f64,
    /// Torque limit of the characteristic at the rotor speed (N m).
    pub torque_limit_nm: f64,
}

/// The motor's state: the lag's mean torque and the stator angle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TractionMotor {
    params: MotorParams,
    /// Mean air-gap torque `T`, the lag's state (N m).
    torque_nm: f64,
    /// Stator electrical angle `theta_s`, kept in `[0, 2 pi)` (rad).
    stator_angle_rad: f64,
}

impl TractionMotor {
    /// A motor at rest (no torque, stator angle 0) with validated parameters.
    pub(crate) fn new(params: MotorParams) -> Result<Self, InputError> {
        params.validate()?;
        Ok(Self {
            params,
            torque_nm: 0.0,
            stator_angle_rad: 0.0,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &MotorParams {
        &self.params
    }

    /// Mean air-gap torque `T` (N m).
    pub fn torque_nm(&self) -> f64 {
        self.torque_nm
    }

    /// Stator electrical angle (rad, in `[0, 2 pi)`).
    pub fn stator_angle_rad(&self) -> f64 {
        self.stator_angle_rad
    }

    /// Steady state for the demand `T*` at rotor speed `omega_r`: `T = clamp(T*, -T_lim, T_lim)`.
    pub(crate) fn seat(&mut self, demand_nm: f64, rotor_speed_rad_s: f64) {
        self.torque_nm = self.params.clamped_demand_nm(demand_nm, rotor_speed_rad_s);
    }

    /// Advances by `dt` (s) with the demand and the rotor speed held, exactly:
    /// `T(dt) = T_d + (T(0) - T_d) e^(-dt/tau)` with `T_d` the clamped demand, and
    /// `theta_s(dt) = theta_s(0) + p omega_r dt + 2 pi f_sl / T_max (T_d dt + (T(0) - T_d) tau (1 - e^(-dt/tau)))`.
    pub fn step(&mut self, demand_nm: f64, rotor_speed_rad_s: f64, dt: f64) {
        let p = &self.params;
        let target = p.clamped_demand_nm(demand_nm, rotor_speed_rad_s);
        let tau = p.time_constant_s;
        let decay = (-dt / tau).exp();
        // 1 - e^(-dt/tau), accurate for dt << tau.
        let grown = -(-dt / tau).exp_m1();
        let start = self.torque_nm;
        let torque_integral = target * dt + (start - target) * tau * grown;
        let angle = self.stator_angle_rad
            + f64::from(p.pole_pairs) * rotor_speed_rad_s * dt
            + TAU * p.slip_frequency_hz / p.max_torque_nm() * torque_integral;
        self.torque_nm = target + (start - target) * decay;
        self.stator_angle_rad = angle.rem_euclid(TAU);
    }

    /// The outputs now at rotor speed `omega_r`.
    pub fn outputs(&self, rotor_speed_rad_s: f64) -> MotorOutputs {
        let p = &self.params;
        let (r, _) = p.ripple(self.stator_angle_rad);
        let torque = self.torque_nm * (1.0 + r);
        let f_s = p.stator_frequency_hz(rotor_speed_rad_s, self.torque_nm);
        MotorOutputs {
            airgap_torque_nm: torque,
            stator_frequency_hz: f_s,
            power_w: torque * TAU * f_s / f64::from(p.pole_pairs),
            torque_limit_nm: p.torque_limit_nm(rotor_speed_rad_s),
        }
    }

    /// The time derivatives of [`TractionMotor::outputs`] now, with the demand and the rotor speed
    /// held: `T' = (T_d - T) / tau`, `T_e' = T' (1 + r) + T r'(theta_s) 2 pi f_s`,
    /// `f_s' = f_sl T' / T_max`, `P_ag' = 2 pi (T_e' f_s + T_e f_s') / p`, `T_lim' = 0`.
    pub(crate) fn rates(&self, demand_nm: f64, rotor_speed_rad_s: f64) -> MotorOutputs {
        let p = &self.params;
        let target = p.clamped_demand_nm(demand_nm, rotor_speed_rad_s);
        let torque_rate = (target - self.torque_nm) / p.time_constant_s;
        let (r, dr) = p.ripple(self.stator_angle_rad);
        let f_s = p.stator_frequency_hz(rotor_speed_rad_s, self.torque_nm);
        let airgap = self.torque_nm * (1.0 + r);
        let airgap_rate = torque_rate * (1.0 + r) + self.torque_nm * dr * TAU * f_s;
        let f_rate = p.slip_frequency_hz * torque_rate / p.max_torque_nm();
        MotorOutputs {
            airgap_torque_nm: airgap_rate,
            stator_frequency_hz: f_rate,
            power_w: TAU * (airgap_rate * f_s + airgap * f_rate) / f64::from(p.pole_pairs),
            torque_limit_nm: 0.0,
        }
    }
}

#[cfg(test)]
mod tests;
