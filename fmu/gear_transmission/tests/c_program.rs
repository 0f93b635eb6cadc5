//! Compiles tests/c_program.c against fmu/include/locogear_fmi2.h (the cbindgen header) and the
//! fmi2Functions.h shipped with fmpy, links the GearTransmission shared library, runs a short simulation from C and
//! checks a physical result: in steady rolling the mesh transmits the motor torque.

#[path = "../../c_program_support.rs"]
mod c_program_support;

use locogear::fmi::hash::guid;
use locogear::fmus::gear_transmission::GearTransmission;
use locogear::gear::{GearPairParams, PairGeometry};

#[test]
fn a_c_program_with_both_headers_runs_the_fmu() {
    let (fields, stderr) = c_program_support::build_and_run(
        env!("CARGO_MANIFEST_DIR"),
        concat!(env!("CARGO_MANIFEST_DIR"), "/../include"),
        "gear_transmission_fmu",
        "GEAR_TRANSMISSION_GUID",
        &guid::<GearTransmission>(),
    );
    let (mean_force, pinion_speed, crack_messages, bad_format) =
        (fields[0], fields[1], fields[2], fields[3]);
    // Steady rolling (docs/model.md section 4): with the gear turning at constant speed the rotor neither
    // gains nor loses speed on average, so I_r theta_p'' = T_m - r_b1 F averages to zero and the
    // mean mesh force is T_m / r_b1 (r_b1 = m z1 cos(alpha) / 2 = 0.10806 m).
    let g = PairGeometry::new(&GearPairParams::default()).unwrap();
    let rb1 = g.pinion.base_radius_m;
    let torque = rb1 * mean_force;
    println!("r_b1 F = {torque} N.m, pinion speed {pinion_speed} rad/s");
    assert!(
        (torque - 2_000.0).abs() < 0.01 * 2_000.0,
        "r_b1 F = {torque} N.m for 2000 N.m"
    );
    // Kinematic ratio: the pinion turns z2 / z1 times faster than the gear.
    let ratio = 120.0 / 23.0;
    assert!(
        (pinion_speed - 44.4 * ratio).abs() < 0.01 * 44.4 * ratio,
        "pinion speed {pinion_speed} rad/s"
    );
    assert!(
        crack_messages >= 1.0,
        "the refusal names crack.depth:\n{stderr}"
    );
    assert_eq!(bad_format, 0.0, "logger always called with \"%s\"");
}
