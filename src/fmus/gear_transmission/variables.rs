//! The GearTransmission variables: value references by block (inputs 0..=10, outputs
//! 100..=109, Real parameters 200.., Integer parameters 300..), names, units and descriptions of
//! the inputs and outputs. The parameters are declared in [`super::parameters`].

use crate::fmi::variables::Variable;

// Inputs 0..=10: the `DriveInputs`, SI.

/// Value reference of input `motor_torque` (N.m).
pub const VR_MOTOR_TORQUE: u32 = 0;
/// Value reference of input `gear_angle` (rad).
pub const VR_GEAR_ANGLE: u32 = 1;
/// Value reference of input `gear_speed` (rad/s).
pub const VR_GEAR_SPEED: u32 = 2;
/// Value reference of input `gear_center_x` (m).
pub const VR_GEAR_CENTER_X: u32 = 3;
/// Value reference of input `gear_center_z` (m).
pub const VR_GEAR_CENTER_Z: u32 = 4;
/// Value reference of input `gear_center_vx` (m/s).
pub const VR_GEAR_CENTER_VX: u32 = 5;
/// Value reference of input `gear_center_vz` (m/s).
pub const VR_GEAR_CENTER_VZ: u32 = 6;
/// Value reference of input `pinion_center_x` (m).
pub const VR_PINION_CENTER_X: u32 = 7;
/// Value reference of input `pinion_center_z` (m).
pub const VR_PINION_CENTER_Z: u32 = 8;
/// Value reference of input `pinion_center_vx` (m/s).
pub const VR_PINION_CENTER_VX: u32 = 9;
/// Value reference of input `pinion_center_vz` (m/s).
pub const VR_PINION_CENTER_VZ: u32 = 10;

// Outputs 100..=109.

/// Value reference of output `gear_force_x` (N).
pub const VR_GEAR_FORCE_X: u32 = 100;
/// Value reference of output `gear_force_z` (N).
pub(crate) const VR_GEAR_FORCE_Z: u32 = 101;
/// Value reference of output `gear_torque` (N.m).
pub(crate) const VR_GEAR_TORQUE: u32 = 102;
/// Value reference of output `pinion_force_x` (N).
pub(crate) const VR_PINION_FORCE_X: u32 = 103;
/// Value reference of output `pinion_force_z` (N).
pub(crate) const VR_PINION_FORCE_Z: u32 = 104;
/// Value reference of output `mesh_force` (N).
pub const VR_MESH_FORCE: u32 = 105;
/// Value reference of output `mesh_stiffness` (N/m).
pub(crate) const VR_MESH_STIFFNESS: u32 = 106;
/// Value reference of output `dte` (m).
pub(crate) const VR_DTE: u32 = 107;
/// Value reference of output `pinion_angle` (rad).
pub const VR_PINION_ANGLE: u32 = 108;
/// Value reference of output `pinion_speed` (rad/s).
pub const VR_PINION_SPEED: u32 = 109;
/// Every output, in value-reference order (the order of [`OUTPUT_NAMES`]).
pub const OUTPUT_VRS: [u32; 10] = [
    VR_GEAR_FORCE_X,
    VR_GEAR_FORCE_Z,
    VR_GEAR_TORQUE,
    VR_PINION_FORCE_X,
    VR_PINION_FORCE_Z,
    VR_MESH_FORCE,
    VR_MESH_STIFFNESS,
    VR_DTE,
    VR_PINION_ANGLE,
    VR_PINION_SPEED,
];
// The model reads output `vr` at index `vr - VR_GEAR_FORCE_X`: the outputs are contiguous.
const _: () = {
    let mut i = 0;
    while i < OUTPUT_VRS.len() {
        assert!(OUTPUT_VRS[i] == VR_GEAR_FORCE_X + i as u32);
        i += 1;
    }
};

// Parameters: gear pair 200..=210 (Real) and 300..=301 (Integer), crack 220..=222 and
// 302..=303, drive 230..=234, TVMS table 304..=305, solver 240. The table of
// `super::parameters` declares each once.

/// `gear.module` (m).
pub(crate) const VR_MODULE: u32 = 200;
/// `gear.pressure_angle` (rad).
pub(crate) const VR_PRESSURE_ANGLE: u32 = 201;
/// `gear.addendum_coeff` (1).
pub const VR_ADDENDUM_COEFF: u32 = 202;
/// `gear.dedendum_coeff` (1).
pub const VR_DEDENDUM_COEFF: u32 = 203;
/// `gear.clearance_coeff` (1).
pub const VR_CLEARANCE_COEFF: u32 = 204;
/// `gear.fillet_radius_coeff` (1).
pub(crate) const VR_FILLET_RADIUS_COEFF: u32 = 205;
/// `gear.face_width` (m).
pub(crate) const VR_FACE_WIDTH: u32 = 206;
/// `gear.youngs_modulus` (Pa).
pub(crate) const VR_YOUNGS_MODULUS: u32 = 207;
/// `gear.poisson_ratio` (1).
pub(crate) const VR_POISSON_RATIO: u32 = 208;
/// `gear.pinion_bore_radius` (m).
pub(crate) const VR_PINION_BORE_RADIUS: u32 = 209;
/// `gear.gear_bore_radius` (m).
pub(crate) const VR_GEAR_BORE_RADIUS: u32 = 210;
/// `crack.depth` (m).
pub const VR_CRACK_DEPTH: u32 = 220;
/// `crack.angle` (rad).
pub const VR_CRACK_ANGLE: u32 = 221;
/// `crack.length` (fraction of the face width).
pub const VR_CRACK_LENGTH: u32 = 222;
/// `rotor_inertia` (kg.m2).
pub const VR_ROTOR_INERTIA: u32 = 230;
/// `gear_side_inertia` (kg.m2).
pub(crate) const VR_GEAR_SIDE_INERTIA: u32 = 231;
/// `mesh_damping_ratio` (1).
pub const VR_MESH_DAMPING_RATIO: u32 = 232;
/// `backlash` (m).
pub(crate) const VR_BACKLASH: u32 = 233;
/// `line_of_centres` (rad).
pub(crate) const VR_LINE_OF_CENTRES: u32 = 234;
/// `internal_step` (s).
pub const VR_INTERNAL_STEP: u32 = 240;
/// Integer `gear.pinion_teeth`.
pub(crate) const VR_PINION_TEETH: u32 = 300;
/// Integer `gear.gear_teeth`.
pub const VR_GEAR_TEETH: u32 = 301;
/// Integer `crack.profile` (code of [`super::parameters::crack_profile_code`]).
pub const VR_CRACK_PROFILE: u32 = 302;
/// Integer `crack.tooth`.
pub const VR_CRACK_TOOTH: u32 = 303;
/// Integer `table.points_per_mesh`.
pub const VR_POINTS_PER_MESH: u32 = 304;
/// Integer `table.slices`.
pub const VR_SLICES: u32 = 305;

/// The input names in value-reference order 0..=10.
pub(crate) const INPUT_NAMES: [&str; 11] = [
    "motor_torque",
    "gear_angle",
    "gear_speed",
    "gear_center_x",
    "gear_center_z",
    "gear_center_vx",
    "gear_center_vz",
    "pinion_center_x",
    "pinion_center_z",
    "pinion_center_vx",
    "pinion_center_vz",
];

/// The output names in value-reference order 100..=109 (the columns of `locogear drive`).
pub const OUTPUT_NAMES: [&str; 10] = [
    "gear_force_x",
    "gear_force_z",
    "gear_torque",
    "pinion_force_x",
    "pinion_force_z",
    "mesh_force",
    "mesh_stiffness",
    "dte",
    "pinion_angle",
    "pinion_speed",
];

/// Units of [`OUTPUT_NAMES`].
pub const OUTPUT_UNITS: [&str; 10] = ["N", "N", "N.m", "N", "N", "N", "N/m", "m", "rad", "rad/s"];

/// The eleven inputs (DriveInputs, SI).
pub fn inputs() -> Vec<Variable> {
    let described = [
        (
            "N.m",
            "Motor air-gap torque on the rotor, positive driving forward",
        ),
        ("rad", "Gear (wheelset) angle, positive rolling forward"),
        ("rad/s", "Gear (wheelset) spin speed"),
        ("m", "Gear centre (axle) displacement x (forward)"),
        ("m", "Gear centre displacement z (up)"),
        ("m/s", "Gear centre velocity x"),
        ("m/s", "Gear centre velocity z"),
        (
            "m",
            "Pinion centre (motor housing at the pinion) displacement x",
        ),
        ("m", "Pinion centre displacement z"),
        ("m/s", "Pinion centre velocity x"),
        ("m/s", "Pinion centre velocity z"),
    ];
    INPUT_NAMES
        .iter()
        .zip(described)
        .enumerate()
        .map(|(i, (name, (unit, text)))| Variable::input(name, i as u32).unit(unit).describe(text))
        .collect()
}

/// Inputs the seated pinion angle reads ([`crate::drive::DriveUnit::static_pinion_angle`]): the
/// motor torque, the gear angle and the centre positions.
const SEATING_INPUTS: [u32; 6] = [
    VR_MOTOR_TORQUE,
    VR_GEAR_ANGLE,
    VR_GEAR_CENTER_X,
    VR_GEAR_CENTER_Z,
    VR_PINION_CENTER_X,
    VR_PINION_CENTER_Z,
];

/// Parameters the seated pinion angle reads: the TVMS table (gear, crack, table: its mean
/// stiffness and the base radii), the backlash and the line of centres (the line of action);
/// not the inertias and the damping ratio (they enter the mesh force only through the mesh
/// damping) nor the internal step (stepping only).
fn seating_parameter(vr: u32) -> bool {
    !matches!(
        vr,
        VR_ROTOR_INERTIA | VR_GEAR_SIDE_INERTIA | VR_MESH_DAMPING_RATIO | VR_INTERNAL_STEP
    )
}

/// Parameters the seating reads through the mean stiffness and the backlash alone (the pinion
/// angle and the DTE): the seating parameters but the cracked tooth's number, which moves the
/// crack around the pinion but not the mean of the table over a revolution.
fn mean_seating_parameter(vr: u32) -> bool {
    seating_parameter(vr) && vr != VR_CRACK_TOOTH
}

/// What each output depends on in Initialization Mode and right after it, where the pinion is
/// seated for the current inputs (module docs of [`super::model`]): the stiffness k(theta) on the
/// seating inputs and parameters, the pinion angle on the same but the cracked tooth's number
/// ([`mean_seating_parameter`]); the pinion speed `(r_b2 / r_b1) gear_speed = (z2 / z1)
/// gear_speed` on the gear speed and the two tooth counts (module and pressure angle cancel in
/// the ratio of the base radii); the DTE, which the seating makes the static deflection
/// `delta_0 = +-b + T_m / (r_b1 k_mean)`, on the motor torque and the mean-seating parameters but
/// the line of centres (the gear angle and the centre offset cancel); the mesh loads
/// `k(theta) f(delta_0) + c_m delta'` on every input but the gear speed (the seated pinion turns at
/// the kinematic ratio, so the gear speed cancels in `delta'`) and every parameter but the internal
/// step.
fn initial_dependencies(output: u32) -> Vec<&'static str> {
    let inputs = |keep: &dyn Fn(u32) -> bool| {
        INPUT_NAMES
            .iter()
            .enumerate()
            .filter(move |(i, _)| keep(*i as u32))
            .map(|(_, n)| *n)
            .collect::<Vec<_>>()
    };
    let parameters = |keep: &dyn Fn(u32) -> bool| {
        super::parameters::PARAMETERS
            .iter()
            .filter(|p| keep(p.vr))
            .map(|p| p.name)
            .collect::<Vec<_>>()
    };
    let (mut deps, params) = match output {
        VR_MESH_STIFFNESS => (
            inputs(&|vr| SEATING_INPUTS.contains(&vr)),
            parameters(&seating_parameter),
        ),
        VR_PINION_ANGLE => (
            inputs(&|vr| SEATING_INPUTS.contains(&vr)),
            parameters(&mean_seating_parameter),
        ),
        VR_PINION_SPEED => (
            inputs(&|vr| vr == VR_GEAR_SPEED),
            parameters(&|vr| matches!(vr, VR_PINION_TEETH | VR_GEAR_TEETH)),
        ),
        VR_DTE => (
            inputs(&|vr| vr == VR_MOTOR_TORQUE),
            parameters(&|vr| mean_seating_parameter(vr) && vr != VR_LINE_OF_CENTRES),
        ),
        _ => (
            inputs(&|vr| vr != VR_GEAR_SPEED),
            parameters(&|vr| vr != VR_INTERNAL_STEP),
        ),
    };
    deps.extend(params);
    deps
}

/// The ten outputs with their direct dependencies (the forces follow the gear and centre motions
/// instantly, the DTE their positions; stiffness, angle and speed are pinion state) and their
/// dependencies at initialisation ([`initial_dependencies`]).
pub fn outputs() -> Vec<Variable> {
    let kinematic = &INPUT_NAMES[1..];
    let positions: Vec<&str> = [
        VR_GEAR_ANGLE,
        VR_GEAR_CENTER_X,
        VR_GEAR_CENTER_Z,
        VR_PINION_CENTER_X,
        VR_PINION_CENTER_Z,
    ]
    .iter()
    .map(|&vr| INPUT_NAMES[vr as usize])
    .collect();
    let described = [
        ("Force of the pinion on the gear centre, x: F n_x", true),
        ("Force of the pinion on the gear centre, z: F n_z", true),
        (
            "Torque of the mesh on the wheelset in its rolling direction: r_b2 F",
            true,
        ),
        (
            "Force of the gear on the pinion centre (motor housing), x: -F n_x",
            true,
        ),
        (
            "Force of the gear on the pinion centre (motor housing), z: -F n_z",
            true,
        ),
        (
            "Mesh force along the line of action F = k f(delta) + c_m delta'",
            true,
        ),
        (
            "Time-varying mesh stiffness k at the current pinion angle",
            false,
        ),
        (
            "Dynamic transmission error delta along the line of action",
            true,
        ),
        (
            "Pinion (rotor) angle, 0 at the start of engagement of tooth 0",
            false,
        ),
        ("Pinion (rotor) speed", false),
    ];
    OUTPUT_NAMES
        .iter()
        .zip(OUTPUT_UNITS)
        .zip(described)
        .zip(OUTPUT_VRS)
        .map(|(((name, unit), (text, feedthrough)), vr)| {
            Variable::output(name, vr)
                .unit(unit)
                .describe(text)
                .depends_on(match (feedthrough, vr) {
                    (true, VR_DTE) => &positions,
                    (true, _) => kinematic,
                    (false, _) => &[],
                })
                .initially_depends_on(&initial_dependencies(vr))
        })
        .collect()
}
