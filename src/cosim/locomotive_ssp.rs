//! The locomotive co-simulation system as an SSP 1.0 structure: one LocomotiveTrack FMU and four
//! GearTransmission FMUs (`drive1`..`drive4`), connected as docs/model.md section 9 says
//! ([`locomotive_system`], `systems/locomotive.ssp`), and the same with a TractionMotor FMU
//! (`motor1`..`motor4`) between each drive's torque command and its gear drive
//! ([`locomotive_motors_system`], `systems/locomotive-motors.ssp`, docs/model.md section 13.4).

use crate::drive::DriveParams;
use crate::fmus::gear_transmission as gt;
use crate::master::ssp::{
    Component, Connection, Connector, ConnectorType, Parameter, ParameterBinding, SspSystem,
    SystemStructure,
};
use crate::master::{Value, VarType};
use crate::simulate::Scenario;

/// Instance name of the locomotive–track component (listed first: the Gauss–Seidel order steps
/// the vehicle before the drives).
pub const LOCOMOTIVE: &str = "LocomotiveTrack";
/// Package path of the LocomotiveTrack FMU inside the `.ssp`.
pub const LOCOMOTIVE_FMU: &str = "resources/LocomotiveTrack.fmu";
/// Package path of the GearTransmission FMU inside the `.ssp`.
pub const GEAR_FMU: &str = "resources/GearTransmission.fmu";
/// Package path of the TractionMotor FMU inside the motors' `.ssp`.
pub const MOTOR_FMU: &str = "resources/TractionMotor.fmu";
/// Number of drive units.
pub const DRIVES: usize = 4;

/// Variables that LocomotiveTrack's drive `k` sends to GearTransmission: all eleven inputs of
/// the drive FMU (same name on both sides, `drive[k].` prefixed on the locomotive side).
pub(crate) const TO_DRIVE: [&str; 11] = gt::INPUT_NAMES;

/// Variables that GearTransmission sends back to LocomotiveTrack's drive `k`.
pub(crate) const FROM_DRIVE: [&str; 5] = [
    "gear_force_x",
    "gear_force_z",
    "gear_torque",
    "pinion_force_x",
    "pinion_force_z",
];

/// Instance name of drive `k` (1-based).
pub fn drive_name(k: usize) -> String {
    format!("drive{k}")
}

/// Instance name of drive `k`'s traction motor (1-based) in the motors' system.
pub(crate) fn motor_name(k: usize) -> String {
    format!("motor{k}")
}

/// Outputs of a TractionMotor exposed as connectors of the motors' system (the air-gap torque
/// feeds its drive and LocomotiveTrack; the stator frequency and power are there to be recorded,
/// e.g. by fmpy's simulate_ssp, which records connectors only).
pub(crate) const MOTOR_OUTPUTS: [&str; 3] = ["airgap_torque", "stator_frequency", "power"];

/// Name of drive `k`'s variable `var` on the locomotive side, e.g. `drive[1].gear_torque`.
pub(crate) fn locomotive_drive_var(k: usize, var: &str) -> String {
    format!("drive[{k}].{var}")
}

fn real_connector(name: String, kind: &str) -> Connector {
    Connector {
        name,
        kind: kind.to_string(),
        connector_type: Some(ConnectorType {
            var_type: VarType::Real,
            unit: None,
        }),
    }
}

fn real_parameter(name: &str, value: f64, unit: &str) -> Parameter {
    Parameter {
        name: name.to_string(),
        value: Value::Real(value),
        unit: Some(unit.to_string()),
    }
}

/// GearTransmission Real parameter `vr` for a value in the library's unit (converted by the
/// FMU's own parameter table).
fn gear_parameter(vr: u32, library_value: f64) -> Parameter {
    let (name, value, unit) = gt::parameters::fmu_start(vr, library_value);
    real_parameter(name, value, unit)
}

fn drive_component(
    k: usize,
    drive: &DriveParams,
    crack_depth_m: f64,
    step_s: f64,
    motors: bool,
) -> Component {
    let mut connectors: Vec<Connector> = TO_DRIVE
        .iter()
        .map(|v| real_connector(v.to_string(), "input"))
        .collect();
    connectors.extend(
        FROM_DRIVE
            .iter()
            .map(|v| real_connector(v.to_string(), "output")),
    );
    if motors {
        connectors.push(real_connector("pinion_speed".to_string(), "output"));
    }
    let mut parameters = vec![
        gear_parameter(gt::VR_LINE_OF_CENTRES, drive.line_of_centres_deg),
        gear_parameter(gt::VR_INTERNAL_STEP, step_s),
    ];
    if k == 1 {
        parameters.push(real_parameter(
            gt::parameter_name(gt::VR_CRACK_DEPTH),
            crack_depth_m,
            "m",
        ));
    }
    Component {
        name: drive_name(k),
        source: GEAR_FMU.to_string(),
        component_type: None,
        connectors,
        parameter_bindings: vec![ParameterBinding {
            parameters,
            ..Default::default()
        }],
    }
}

fn locomotive_component(step_s: f64, motors: bool) -> Component {
    let mut connectors = Vec::new();
    for k in 1..=DRIVES {
        connectors.extend(
            TO_DRIVE
                .iter()
                .map(|v| real_connector(locomotive_drive_var(k, v), "output")),
        );
        connectors.extend(
            FROM_DRIVE
                .iter()
                .map(|v| real_connector(locomotive_drive_var(k, v), "input")),
        );
        if motors {
            connectors.push(real_connector(
                locomotive_drive_var(k, "airgap_torque"),
                "input",
            ));
        }
    }
    let mut parameters = vec![real_parameter("solver.step", step_s, "s")];
    if motors {
        // The housing reaction from the motors' air-gap torque (docs/model.md section 13.4).
        parameters.push(Parameter {
            name: "drive.reaction_from_input".to_string(),
            value: Value::Integer(1),
            unit: None,
        });
    }
    Component {
        name: LOCOMOTIVE.to_string(),
        source: LOCOMOTIVE_FMU.to_string(),
        component_type: None,
        connectors,
        parameter_bindings: vec![ParameterBinding {
            parameters,
            ..Default::default()
        }],
    }
}

fn motor_component(k: usize) -> Component {
    let mut connectors = vec![
        real_connector("torque_demand".to_string(), "input"),
        real_connector("rotor_speed".to_string(), "input"),
    ];
    connectors.extend(
        MOTOR_OUTPUTS
            .iter()
            .map(|v| real_connector(v.to_string(), "output")),
    );
    Component {
        name: motor_name(k),
        source: MOTOR_FMU.to_string(),
        component_type: None,
        connectors,
        // The TractionMotor's defaults (docs/model.md section 13.3).
        parameter_bindings: Vec::new(),
    }
}

fn link(from: (&str, &str), to: (&str, &str)) -> Connection {
    Connection {
        start_element: Some(from.0.to_string()),
        start_connector: from.1.to_string(),
        end_element: Some(to.0.to_string()),
        end_connector: to.1.to_string(),
    }
}

/// The connections: LocomotiveTrack <-> drive `k` as docs/model.md section 9 says; with `motors`
/// the torque command goes to motor `k` (`torque_demand`), which gets the pinion speed of drive
/// `k` (`rotor_speed`) and gives its air-gap torque to drive `k` (`motor_torque`) and to
/// LocomotiveTrack (`drive[k].airgap_torque`, the housing reaction).
fn connections(motors: bool) -> Vec<Connection> {
    let mut out = Vec::new();
    for k in 1..=DRIVES {
        let (loco, drive, motor) = (LOCOMOTIVE, drive_name(k), motor_name(k));
        for v in TO_DRIVE {
            let command = locomotive_drive_var(k, v);
            if motors && v == "motor_torque" {
                out.push(link((loco, &command), (&motor, "torque_demand")));
                out.push(link((&drive, "pinion_speed"), (&motor, "rotor_speed")));
                out.push(link((&motor, "airgap_torque"), (&drive, "motor_torque")));
                out.push(link(
                    (&motor, "airgap_torque"),
                    (loco, &locomotive_drive_var(k, "airgap_torque")),
                ));
                continue;
            }
            out.push(link((loco, &command), (&drive, v)));
        }
        for v in FROM_DRIVE {
            out.push(Connection {
                start_element: Some(drive_name(k)),
                start_connector: v.to_string(),
                end_element: Some(LOCOMOTIVE.to_string()),
                end_connector: locomotive_drive_var(k, v),
            });
        }
    }
    out
}

/// The system of the reference scenario with a crack of `crack_depth_m` on drive 1: the drive
/// orientations (line of centres) and the internal step are taken from `scenario`, so that the
/// co-simulation runs the same model as `locogear simulate`.
pub fn locomotive_system(scenario: &Scenario, crack_depth_m: f64) -> SystemStructure {
    system(scenario, crack_depth_m, false)
}

/// The 9-component system: [`locomotive_system`] with a TractionMotor (`motor1`..`motor4`, its
/// default parameters) between each drive's torque command and its GearTransmission, and
/// LocomotiveTrack's housing reactions taken from the motors' air-gap torques
/// (`drive.reaction_from_input` = 1; docs/model.md section 13.4).
pub fn locomotive_motors_system(scenario: &Scenario, crack_depth_m: f64) -> SystemStructure {
    system(scenario, crack_depth_m, true)
}

fn system(scenario: &Scenario, crack_depth_m: f64, motors: bool) -> SystemStructure {
    let mut components = vec![locomotive_component(scenario.step_s, motors)];
    for (i, drive) in scenario.drives.iter().enumerate() {
        // Each motor before its drive: the loop motor <-> drive (rotor speed, air-gap torque) is
        // opened at the first of them in SSD order, so Gauss-Seidel follows the torque's path,
        // LocomotiveTrack, motor k, drive k (docs/model.md section 13.4).
        if motors {
            components.push(motor_component(i + 1));
        }
        components.push(drive_component(
            i + 1,
            drive,
            crack_depth_m,
            scenario.step_s,
            motors,
        ));
    }
    let name = if motors {
        "locomotive-motors"
    } else {
        "locomotive"
    };
    SystemStructure {
        name: name.to_string(),
        version: "1.0".to_string(),
        system: SspSystem {
            name: name.to_string(),
            components,
            connections: connections(motors),
            ..Default::default()
        },
        start_time_s: Some(0.0),
        stop_time_s: Some(1.0),
        units: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_drive_is_wired_both_ways_once() {
        let ssd = locomotive_system(&Scenario::default(), 0.005);
        let sys = &ssd.system;
        assert_eq!(sys.components.len(), 1 + DRIVES);
        assert_eq!(sys.components[0].name, LOCOMOTIVE);
        assert_eq!(
            sys.connections.len(),
            DRIVES * (TO_DRIVE.len() + FROM_DRIVE.len())
        );
        // each input connector has exactly one incoming connection
        for c in &sys.components {
            for input in c.connectors.iter().filter(|x| x.kind == "input") {
                let n = sys
                    .connections
                    .iter()
                    .filter(|x| {
                        x.end_element.as_deref() == Some(c.name.as_str())
                            && x.end_connector == input.name
                    })
                    .count();
                assert_eq!(n, 1, "{}.{}", c.name, input.name);
            }
        }
        let crack: Vec<_> = sys
            .components
            .iter()
            .filter(|c| {
                c.parameter_bindings[0]
                    .parameters
                    .iter()
                    .any(|p| p.name == "crack.depth")
            })
            .map(|c| c.name.clone())
            .collect();
        assert_eq!(crack, vec!["drive1".to_string()]);
    }

    #[test]
    fn the_motors_system_puts_a_motor_in_every_torque_path_and_wires_each_input_once() {
        let ssd = locomotive_motors_system(&Scenario::default(), 0.0);
        let sys = &ssd.system;
        assert_eq!(sys.components.len(), 1 + 2 * DRIVES);
        let incoming = |element: &str, connector: &str| -> Vec<String> {
            sys.connections
                .iter()
                .filter(|x| {
                    x.end_element.as_deref() == Some(element) && x.end_connector == connector
                })
                .map(|x| {
                    format!(
                        "{}.{}",
                        x.start_element.as_deref().unwrap_or(""),
                        x.start_connector
                    )
                })
                .collect()
        };
        for c in &sys.components {
            for input in c.connectors.iter().filter(|x| x.kind == "input") {
                assert_eq!(
                    incoming(&c.name, &input.name).len(),
                    1,
                    "{}.{}",
                    c.name,
                    input.name
                );
            }
        }
        for k in 1..=DRIVES {
            let (drive, motor) = (drive_name(k), motor_name(k));
            assert_eq!(
                incoming(&motor, "torque_demand"),
                vec![format!("LocomotiveTrack.drive[{k}].motor_torque")]
            );
            assert_eq!(
                incoming(&motor, "rotor_speed"),
                vec![format!("{drive}.pinion_speed")]
            );
            assert_eq!(
                incoming(&drive, "motor_torque"),
                vec![format!("{motor}.airgap_torque")]
            );
            assert_eq!(
                incoming(LOCOMOTIVE, &format!("drive[{k}].airgap_torque")),
                vec![format!("{motor}.airgap_torque")]
            );
        }
        // every LocomotiveTrack <-> drive connection of the 5-component system but the command
        let plain = locomotive_system(&Scenario::default(), 0.0);
        for c in &plain.system.connections {
            // the only connection that ends at a drive's motor_torque is the command
            assert_eq!(
                sys.connections.contains(c),
                c.end_connector != "motor_torque",
                "{c:?}"
            );
        }
        let loco = &sys.components[0].parameter_bindings[0].parameters;
        assert!(
            loco.iter()
                .any(|p| p.name == "drive.reaction_from_input" && p.value == Value::Integer(1))
        );
    }

    #[test]
    fn written_structure_reads_back_identically() {
        let ssd = locomotive_system(&Scenario::default(), 0.002);
        let xml = crate::master::ssp::write_ssd(&ssd);
        let back = crate::master::ssp::read_ssd(&xml).unwrap();
        assert_eq!(back.system.connections, ssd.system.connections);
        assert_eq!(back.system.components.len(), ssd.system.components.len());
    }
}
