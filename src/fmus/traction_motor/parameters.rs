//! The TractionMotor parameters, each declared once in [`PARAMETERS`] (FMU name, value reference,
//! SI unit, range, description, the field of [`TractionMotorParams`] it sets). The defaults are
//! those of [`crate::motor::MotorParams`] (`docs/model.md` section 13.3).

use serde::{Deserialize, Serialize};

use super::variables::*;
use crate::InputError;
use crate::fmi::Variable;
use crate::fmi::parameter::{self, Parameter};
use crate::motor::MotorParams;
use crate::{fmu_integer, fmu_real};

/// The parameters of the FMU: the motor's, with its pole pairs as the master set them (an FMI
/// Integer, checked when initialisation ends).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TractionMotorParams {
    /// The motor (its `pole_pairs` comes from [`TractionMotorParams::pole_pairs`]).
    pub motor: MotorParams,
    /// `motor.pole_pairs` as set.
    pub pole_pairs: i32,
}

impl Default for TractionMotorParams {
    fn default() -> Self {
        let motor = MotorParams::default();
        Self {
            pole_pairs: motor.pole_pairs as i32,
            motor,
        }
    }
}

/// The parameters in modelDescription order.
pub static PARAMETERS: [Parameter<TractionMotorParams>; 7] = [
    fmu_real! { name: "motor.rated_power", vr: VR_RATED_POWER, unit: "W", scale: One,
    min: Some(1e3), max: Some(2e7), library: ["motor.rated_power_w"], field: motor.rated_power_w,
    text: "Rated power P per motor: constant power above the base speed (default 1.2 MW)" },
    fmu_real! { name: "motor.base_speed", vr: VR_BASE_SPEED, unit: "rad/s", scale: One,
    min: Some(1.0), max: Some(2000.0), library: ["motor.base_speed_rad_s"],
    field: motor.base_speed_rad_s,
    text: "Base rotor speed omega_b, end of the constant-torque range T_max = P / omega_b (default 139.13 rad/s: 60 km/h; T_max = 8625 N.m)" },
    fmu_real! { name: "control.time_constant", vr: VR_TIME_CONSTANT, unit: "s", scale: One,
    min: Some(1e-6), max: Some(1.0), library: ["motor.time_constant_s"],
    field: motor.time_constant_s,
    text: "Time constant tau of the closed-loop torque control, a first-order lag (default 5e-3 s; lower limit 1e-6 s)" },
    fmu_real! { name: "motor.slip_frequency", vr: VR_SLIP_FREQUENCY, unit: "Hz", scale: One,
    min: Some(0.0), max: Some(20.0), library: ["motor.slip_frequency_hz"],
    field: motor.slip_frequency_hz,
    text: "Slip frequency f_sl at the maximum torque; f_sl T / T_max at torque T (default 1.5 Hz)" },
    fmu_real! { name: "inverter.ripple_6", vr: VR_RIPPLE_6, unit: "1", scale: One,
    min: Some(0.0), max: Some(0.5), library: ["motor.ripple_6_fraction"],
    field: motor.ripple_6_fraction,
    text: "Amplitude a6 of the pulsating torque at 6 f_s, a fraction of the mean torque (default 0.03)" },
    fmu_real! { name: "inverter.ripple_12", vr: VR_RIPPLE_12, unit: "1", scale: One,
    min: Some(0.0), max: Some(0.5), library: ["motor.ripple_12_fraction"],
    field: motor.ripple_12_fraction,
    text: "Amplitude a12 of the pulsating torque at 12 f_s, a fraction of the mean torque (default 0.015)" },
    fmu_integer! { name: "motor.pole_pairs", vr: VR_POLE_PAIRS, min: Some(1.0), max: Some(12.0),
    library: ["motor.pole_pairs"], field: pole_pairs,
    text: "Pole pairs p (default 2, a four-pole motor)" },
];

/// The parameters' variable-table entries.
pub fn variables() -> Vec<Variable> {
    PARAMETERS.iter().map(Parameter::variable).collect()
}

impl TractionMotorParams {
    /// The motor's parameters, validated: the ranges of [`PARAMETERS`], then the library's own
    /// checks (named as FMU parameters).
    pub(crate) fn motor(&self) -> Result<MotorParams, InputError> {
        parameter::check_ranges(&PARAMETERS, self)?;
        let mut m = self.motor.clone();
        // The range check makes the pole pairs 1..=12.
        m.pole_pairs = self.pole_pairs as u32;
        m.validate()
            .map_err(|e| parameter::rename(&PARAMETERS, self, e))?;
        Ok(m)
    }
}
