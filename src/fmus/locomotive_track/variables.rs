//! The LocomotiveTrack variables and their value references, by block: parameters 1..=9 (run and
//! line), 10..=39 (vehicle), 40..=54 (track), 60..=65 (contact), 66 (drive coupling); drive
//! `k` (1-based) from `100 k`: its inputs at `+0..+5`, its outputs at `+10..+20`, the measured
//! responses of wheelset/motor `k` at `+30..+35`; the body responses from 1000.

use crate::fmi::Variable;
use crate::vehicle::dofs::{self, AXLES, BODY_DOFS, CARBODY, ROT, X, Z};
use crate::vehicle::{MotorLayout, Vehicle, VehicleLoads, VehicleParams};

// Parameters 1..=65 (declared in `super::parameters`).

/// Value reference of the initial speed (m/s).
pub const VR_SPEED: u32 = 1;
/// Value reference of the controller's target speed (m/s).
pub const VR_TARGET_SPEED: u32 = 2;
/// Value reference of the train resistance at the coupler (N).
pub(crate) const VR_RESISTANCE: u32 = 3;
/// Value reference of the track length (m).
pub const VR_TRACK_LENGTH: u32 = 4;
/// Value reference of the rail mode ratio (-).
pub const VR_MODE_RATIO: u32 = 5;
/// Value reference of the internal step (s).
pub(crate) const VR_STEP: u32 = 6;
/// Value reference of the irregularity class (Integer).
pub const VR_CLASS: u32 = 7;
/// Value reference of the irregularity seed (Integer).
pub(crate) const VR_SEED: u32 = 8;
/// Value reference of the end margin of the track (m).
pub(crate) const VR_END_MARGIN: u32 = 9;

/// First value reference of the vehicle parameters `vehicle.*` (10..=39, in the order of
/// [`crate::vehicle::VehicleParams`]).
pub(crate) const VR_VEHICLE: u32 = 10;
/// Value reference of `vehicle.wheel_radius`.
pub(crate) const VR_WHEEL_RADIUS: u32 = VR_VEHICLE + 10;
/// First value reference of the track parameters `track.*` (40..=54, in the order of
/// [`crate::track::TrackParams`]; `track.mode_ratio` and `track.end_margin` keep 5 and 9).
pub(crate) const VR_TRACK: u32 = 40;
/// First value reference of the contact parameters `contact.*` (60..=64, in the order of
/// [`crate::contact::ContactParams`]; the wheel radius is `vehicle.wheel_radius`).
pub(crate) const VR_CONTACT: u32 = 60;
/// Value reference of `contact.contacts_per_wheelset` (Integer).
pub(crate) const VR_CONTACTS_PER_WHEELSET: u32 = 65;
/// Value reference of `drive.reaction_from_input` (Integer 0 or 1): whether the motor-torque
/// reaction on each housing is the input `drive[k].airgap_torque` (1) or the torque command
/// `drive[k].motor_torque` (0, the default; docs/model.md section 13.4).
pub(crate) const VR_REACTION_FROM_INPUT: u32 = 66;

// Drive blocks from 100.

/// Base value reference of drive `k` (0-based): `100 (k + 1)`; inputs at `+0..+5`, outputs at
/// `+10..+21`, measured responses of wheelset/motor `k` at `+30..+36`.
pub const fn drive_vr(k: usize) -> u32 {
    100 * (k as u32 + 1)
}
/// The first value reference of the drive blocks, `drive_vr(0)`: every parameter lies below it
/// (the model's getters and setters try the parameter table only there).
pub(crate) const FIRST_BLOCK_VR: u32 = drive_vr(0);
/// Inputs of each drive block (`drive[k].<name>`, at `drive_vr(k) + i`): the five mesh loads of
/// a GearTransmission, then the air-gap torque of an external motor model.
pub(crate) const IN_NAMES: [&str; 6] = [
    "gear_force_x",
    "gear_force_z",
    "gear_torque",
    "pinion_force_x",
    "pinion_force_z",
    "airgap_torque",
];
/// Index in [`IN_NAMES`] (and offset from `drive_vr(k)`) of `drive[k].airgap_torque`: the motor's
/// air-gap torque T_e (N.m), whose reaction -T_e acts on the housing when
/// `drive.reaction_from_input` = 1 (ignored otherwise).
pub(crate) const IN_AIRGAP_TORQUE: u32 = 5;
/// Outputs of each drive block (name, unit, description; at `drive_vr(k) + 10 + i`).
pub(crate) const OUT_NAMES: [(&str, &str, &str); 11] = [
    (
        "motor_torque",
        "N.m",
        "Motor air-gap torque command (its reaction acts on the housing)",
    ),
    (
        "gear_angle",
        "rad",
        "Gear (wheelset) angle, positive rolling forward",
    ),
    ("gear_speed", "rad/s", "Gear (wheelset) spin speed"),
    (
        "gear_center_x",
        "m",
        "Gear centre (axle) displacement x, absolute incl. travel",
    ),
    (
        "gear_center_z",
        "m",
        "Gear centre (axle) displacement z (up)",
    ),
    ("gear_center_vx", "m/s", "Gear centre velocity x"),
    ("gear_center_vz", "m/s", "Gear centre velocity z"),
    (
        "pinion_center_x",
        "m",
        "Pinion centre (motor housing) displacement x, absolute incl. travel",
    ),
    ("pinion_center_z", "m", "Pinion centre displacement z (up)"),
    ("pinion_center_vx", "m/s", "Pinion centre velocity x"),
    ("pinion_center_vz", "m/s", "Pinion centre velocity z"),
];
/// Measured responses of wheelset/motor `k` (`{k}` is replaced; at `drive_vr(k) + 30 + i`).
pub(crate) const AXLE_NAMES: [(&str, &str); 6] = [
    ("wheelset[{k}].acc_z", "m/s2"),
    ("wheelset[{k}].acc_x", "m/s2"),
    ("motor[{k}].acc_z", "m/s2"),
    ("motor[{k}].acc_x", "m/s2"),
    ("wheel_rail[{k}].wheel_load", "N"),
    ("wheel_rail[{k}].creep_force", "N"),
];
// Body responses from 1000.

/// Value reference of `carbody.acc_z`; `carbody.acc_x`, `carbody.acc_pitch` follow, then
/// `bogie[j].acc_z`, `bogie[j].acc_pitch` at `1010 + 10 (j - 1)`, `vehicle.speed` 1030,
/// `vehicle.position` 1031.
pub(crate) const VR_CARBODY: u32 = 1000;
/// Value reference of `bogie[1].acc_z`.
pub(crate) const VR_BOGIE: u32 = 1010;
/// Value reference of `vehicle.speed`.
pub(crate) const VR_VEHICLE_SPEED: u32 = 1030;
/// Value reference of `vehicle.position`.
pub(crate) const VR_VEHICLE_POSITION: u32 = 1031;

/// The body DOF whose acceleration output `vr` reports (`carbody.acc_*`, `bogie[j].acc_*`,
/// `wheelset[k].acc_*`, `motor[k].acc_*`), None for the other outputs. The model reads its
/// accelerations through this table, and the ModelStructure is derived from it.
pub(crate) fn acceleration_dof(vr: u32) -> Option<usize> {
    if (VR_CARBODY..VR_CARBODY + 3).contains(&vr) {
        return Some(CARBODY + [Z, X, ROT][(vr - VR_CARBODY) as usize]);
    }
    for j in 0..dofs::BOGIES {
        let base = VR_BOGIE + 10 * j as u32;
        if vr == base {
            return Some(dofs::bogie(j) + Z);
        }
        if vr == base + 1 {
            return Some(dofs::bogie(j) + ROT);
        }
    }
    let k = (vr / 100).checked_sub(1)? as usize;
    if k >= AXLES {
        return None;
    }
    Some(match vr - drive_vr(k) {
        30 => dofs::wheelset(k) + Z,
        31 => dofs::wheelset(k) + X,
        32 => dofs::motor(k) + Z,
        33 => dofs::motor(k) + X,
        _ => return None,
    })
}

/// The drive-load inputs (`drive[k].<IN_NAMES[i]>`) whose value enters the acceleration of body
/// DOF `dof` at once, taken from the vehicle's own load code: a unit load on each input through
/// [`Vehicle::add_external_forces`] of the reference vehicle, kept where it gives DOF `dof` a
/// non-zero generalised force. Since `q'' = M^-1 Q` with a diagonal mass matrix
/// ([`Vehicle::accelerations`]), these are exactly the inputs the acceleration of `dof` depends
/// on between two steps (LocomotiveTrack re-evaluates its accelerations when its inputs are set);
/// the state outputs (positions, velocities, the contact forces, the motor torque command)
/// depend on none.
fn load_inputs_of_dof(vehicle: &Vehicle, dof: usize) -> Vec<String> {
    let mut names = Vec::new();
    for k in 0..AXLES {
        for (i, name) in IN_NAMES.iter().enumerate() {
            let mut loads = VehicleLoads::default();
            let d = &mut loads.drives[k];
            *[
                &mut d.gear_force_x_n,
                &mut d.gear_force_z_n,
                &mut d.gear_torque_nm,
                &mut d.pinion_force_x_n,
                &mut d.pinion_force_z_n,
                // the air-gap torque input sets the motor torque whose reaction the housing takes
                &mut d.motor_torque_nm,
            ][i] = 1.0;
            let mut f = [0.0; BODY_DOFS];
            vehicle.add_external_forces(&loads, &mut f);
            if f[dof] != 0.0 {
                names.push(format!("drive[{}].{name}", k + 1));
            }
        }
    }
    names
}

/// Which part of the initial state (the steady running solve of `Run::start` in
/// [`super::model`]) an output is read from, and so which parameters it depends on in
/// Initialization Mode.
#[derive(Clone, Copy, PartialEq, Eq)]
enum InitialSource {
    /// The motor torque command: the speed controller started from the steady state, which reads
    /// the speed, the target speed, the train resistance, the internal step and the wheel radius
    /// (the steady traction torque `F_res r_w / (4 i)`; the gear ratio is no parameter here).
    TorqueCommand,
    /// A body's rolling velocity: every body starts at the set speed.
    RollingVelocity,
    /// A vertical velocity or the gear angle: zero at the start, whatever the parameters.
    Zero,
    /// The rest (displacements, spin speeds, wheel loads, creep forces, accelerations): the
    /// static and steady solve, which reads every parameter of the vehicle, the track, the
    /// contact, the irregularity and the traction but the target speed and the internal step.
    SteadySolve,
}

impl InitialSource {
    /// The source of the output called `name`.
    fn of(name: &str) -> Self {
        let field = name.rsplit('.').next().unwrap_or(name);
        match field {
            "motor_torque" => Self::TorqueCommand,
            "gear_center_vx" | "pinion_center_vx" => Self::RollingVelocity,
            _ if name == "vehicle.speed" => Self::RollingVelocity,
            "gear_center_vz" | "pinion_center_vz" | "gear_angle" => Self::Zero,
            _ => Self::SteadySolve,
        }
    }

    /// Whether the output reads parameter `vr` in Initialization Mode.
    fn reads(self, vr: u32) -> bool {
        match self {
            Self::TorqueCommand => matches!(
                vr,
                VR_SPEED | VR_TARGET_SPEED | VR_RESISTANCE | VR_STEP | VR_WHEEL_RADIUS
            ),
            Self::RollingVelocity => vr == VR_SPEED,
            Self::Zero => false,
            Self::SteadySolve => !matches!(vr, VR_TARGET_SPEED | VR_STEP),
        }
    }
}

/// The parameters output `name` reads in Initialization Mode ([`InitialSource`]).
fn initial_parameters(name: &str) -> Vec<String> {
    let source = InitialSource::of(name);
    super::parameters::PARAMETERS
        .iter()
        .filter(|p| source.reads(p.vr))
        .map(|p| p.name.to_string())
        .collect()
}

fn names(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// Sets the ModelStructure of output `v` (see [`load_inputs_of_dof`], [`initial_parameters`]).
fn with_dependencies(v: Variable, vehicle: &Vehicle) -> Variable {
    let inputs = acceleration_dof(v.vr)
        .map(|d| load_inputs_of_dof(vehicle, d))
        .unwrap_or_default();
    let mut initial = inputs.clone();
    initial.extend(initial_parameters(&v.name));
    v.depends_on(&names(&inputs))
        .initially_depends_on(&names(&initial))
}

/// The variable table: the parameters, then per drive its inputs, outputs and measured
/// responses, then the body responses.
pub fn variables() -> Vec<Variable> {
    // The reference vehicle, only for the structure of its load code (which input reaches which
    // body DOF: the same for every geometry).
    let vehicle = Vehicle::new(VehicleParams::default(), MotorLayout::default())
        .expect("the reference vehicle is valid");
    let mut vars = super::parameters::variables();
    for k in 0..AXLES {
        let base = drive_vr(k);
        for (i, name) in IN_NAMES.iter().enumerate() {
            let unit = if name.ends_with("torque") { "N.m" } else { "N" };
            vars.push(
                Variable::input(&format!("drive[{}].{name}", k + 1), base + i as u32)
                    .unit(unit)
                    .describe(match i {
                        0 => "Mesh force on the gear centre (axle), x",
                        1 => "Mesh force on the gear centre (axle), z",
                        2 => "Mesh torque on the wheelset, rolling direction",
                        3 => "Mesh force on the pinion centre (motor housing), x",
                        4 => "Mesh force on the pinion centre (motor housing), z",
                        _ => "Air-gap torque of an external motor model (TractionMotor airgap_torque); its reaction acts on the housing when drive.reaction_from_input = 1, else unused",
                    }),
            );
        }
        for (i, (name, unit, text)) in OUT_NAMES.iter().enumerate() {
            vars.push(with_dependencies(
                Variable::output(&format!("drive[{}].{name}", k + 1), base + 10 + i as u32)
                    .unit(unit)
                    .describe(text),
                &vehicle,
            ));
        }
        for (i, (name, unit)) in AXLE_NAMES.iter().enumerate() {
            vars.push(with_dependencies(
                Variable::output(
                    &name.replace("{k}", &(k + 1).to_string()),
                    base + 30 + i as u32,
                )
                .unit(unit)
                .describe(if i < 4 {
                    "Acceleration (at the current state and inputs)"
                } else {
                    "Wheel-rail force on the wheelset (both wheels)"
                }),
                &vehicle,
            ));
        }
    }
    let body = [
        ("carbody.acc_z", "m/s2", VR_CARBODY),
        ("carbody.acc_x", "m/s2", VR_CARBODY + 1),
        ("carbody.acc_pitch", "rad/s2", VR_CARBODY + 2),
        ("bogie[1].acc_z", "m/s2", VR_BOGIE),
        ("bogie[1].acc_pitch", "rad/s2", VR_BOGIE + 1),
        ("bogie[2].acc_z", "m/s2", VR_BOGIE + 10),
        ("bogie[2].acc_pitch", "rad/s2", VR_BOGIE + 11),
        ("vehicle.speed", "m/s", VR_VEHICLE_SPEED),
        ("vehicle.position", "m", VR_VEHICLE_POSITION),
    ];
    for (name, unit, vr) in body {
        let v = with_dependencies(
            Variable::output(name, vr).unit(unit).describe(match name {
                "vehicle.speed" => "Car body speed",
                "vehicle.position" => "Car body position along the track",
                _ => "Acceleration (at the current state and inputs)",
            }),
            &vehicle,
        );
        // Speeds read in km/h (the scenario's unit).
        vars.push(if unit == "m/s" {
            v.display_unit("km/h")
        } else {
            v
        });
    }
    vars
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_lies_below_the_drive_blocks() {
        // The getters and setters read the parameter table only below FIRST_BLOCK_VR.
        for p in super::super::parameters::PARAMETERS.iter() {
            assert!(
                p.vr < FIRST_BLOCK_VR,
                "{} has value reference {}",
                p.name,
                p.vr
            );
        }
    }
}
