//! The TractionMotor variables and their value references, by block (the convention of
//! `src/fmus/mod.rs`): inputs from 0, outputs from 100, Real parameters from 200, Integer
//! parameters from 300. The parameters are declared in [`super::parameters`].

use crate::fmi::Variable;

// Inputs 0..=1.

/// Value reference of input `torque_demand` (N.m): LocomotiveTrack `drive[k].motor_torque`.
pub const VR_TORQUE_DEMAND: u32 = 0;
/// Value reference of input `rotor_speed` (rad/s): GearTransmission `pinion_speed`.
pub const VR_ROTOR_SPEED: u32 = 1;

// Outputs 100..=103.

/// Value reference of output `airgap_torque` (N.m): into GearTransmission `motor_torque`.
pub const VR_AIRGAP_TORQUE: u32 = 100;
/// Value reference of output `stator_frequency` (Hz).
pub const VR_STATOR_FREQUENCY: u32 = 101;
/// Value reference of output `power` (W).
pub const VR_POWER: u32 = 102;
/// Value reference of output `torque_limit` (N.m).
pub const VR_TORQUE_LIMIT: u32 = 103;

// Real parameters 200..=205.

/// `motor.rated_power` (W).
pub const VR_RATED_POWER: u32 = 200;
/// `motor.base_speed` (rad/s).
pub const VR_BASE_SPEED: u32 = 201;
/// `control.time_constant` (s).
pub const VR_TIME_CONSTANT: u32 = 202;
/// `motor.slip_frequency` (Hz).
pub const VR_SLIP_FREQUENCY: u32 = 203;
/// `inverter.ripple_6` (1).
pub const VR_RIPPLE_6: u32 = 204;
/// `inverter.ripple_12` (1).
pub const VR_RIPPLE_12: u32 = 205;

// Integer parameters 300.

/// `motor.pole_pairs` (Integer).
pub const VR_POLE_PAIRS: u32 = 300;

/// The inputs and outputs of the variable table. Before the first step the outputs report the
/// state seated on the current demand (see the model's start rule), so every output depends on
/// both inputs; afterwards only `stator_frequency`, `power` and `torque_limit` see the rotor speed
/// directly (declaring the superset is the safe choice of FMI 2.0 section 2.2.8).
pub fn io_variables() -> Vec<Variable> {
    let both: &[&str] = &["torque_demand", "rotor_speed"];
    vec![
        Variable::input("torque_demand", VR_TORQUE_DEMAND)
            .unit("N.m")
            .describe("Torque demand T* (LocomotiveTrack drive[k].motor_torque)"),
        Variable::input("rotor_speed", VR_ROTOR_SPEED)
            .unit("rad/s")
            .describe("Rotor speed omega_r (GearTransmission pinion_speed)"),
        Variable::output("airgap_torque", VR_AIRGAP_TORQUE)
            .unit("N.m")
            .describe("Air-gap torque T_e = T (1 + a6 sin 6 theta_s + a12 sin 12 theta_s), into GearTransmission motor_torque")
            .depends_on(both),
        Variable::output("stator_frequency", VR_STATOR_FREQUENCY)
            .unit("Hz")
            .describe("Stator (electrical) frequency f_s = p omega_r / (2 pi) + f_sl T / T_max")
            .depends_on(both),
        Variable::output("power", VR_POWER)
            .unit("W")
            .describe("Air-gap power T_e 2 pi f_s / p (electrical power across the gap, stator losses neglected)")
            .depends_on(both),
        Variable::output("torque_limit", VR_TORQUE_LIMIT)
            .unit("N.m")
            .describe("Torque limit of the characteristic P / max(|omega_r|, omega_b) at the rotor speed")
            .depends_on(&["rotor_speed"]),
    ]
}
