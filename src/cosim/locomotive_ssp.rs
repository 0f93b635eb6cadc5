//! The locomotive co-simulation system as an SSP 1.0 structure: one LocomotiveTrack FMU and four
//! GearTransmission FMUs (`drive1`..`drive4`), connected as docs/model.md section 9 says.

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
/// Number of drive units.
pub const DRIVES: usize = 4;

/// Variables that LocomotiveTrack's drive `k` sends to GearTransmission: all eleven inputs of
/// the drive FMU (same name on both sides, `drive[k].` prefixed on the locomotive side).
pub const TO_DRIVE: [&str; 11] = gt::INPUT_NAMES;

/// Variables that GearTransmission sends back to LocomotiveTrack's drive `k`.
pub const FROM_DRIVE: [&str; 5] = [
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

/// Name of drive `k`'s variable `var` on the locomotive side, e.g. `drive[1].gear_torque`.
pub fn locomotive_drive_var(k: usize, var: &str) -> String {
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

fn drive_component(k: usize, drive: &DriveParams, crack_depth_m: f64, step_s: f64) -> Component {
    let mut connectors: Vec<Connector> = TO_DRIVE
        .iter()
        .map(|v| real_connector(v.to_string(), "input"))
        .collect();
    connectors.extend(
        FROM_DRIVE
            .iter()
            .map(|v| real_connector(v.to_string(), "output")),
    );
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

fn locomotive_component(step_s: f64) -> Component {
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
    }
    Component {
        name: LOCOMOTIVE.to_string(),
        source: LOCOMOTIVE_FMU.to_string(),
        component_type: None,
        connectors,
        parameter_bindings: vec![ParameterBinding {
            parameters: vec![real_parameter("solver.step", step_s, "s")],
            ..Default::default()
        }],
    }
}

fn connections() -> Vec<Connection> {
    let mut out = Vec::new();
    for k in 1..=DRIVES {
        for v in TO_DRIVE {
            out.push(Connection {
                start_element: Some(LOCOMOTIVE.to_string()),
                start_connector: locomotive_drive_var(k, v),
                end_element: Some(drive_name(k)),
                end_connector: v.to_string(),
            });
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
    let mut components = vec![locomotive_component(scenario.step_s)];
    for (i, drive) in scenario.drives.iter().enumerate() {
        components.push(drive_component(
            i + 1,
            drive,
            crack_depth_m,
            scenario.step_s,
        ));
    }
    SystemStructure {
        name: "locomotive".to_string(),
        version: "1.0".to_string(),
        system: SspSystem {
            name: "locomotive".to_string(),
            components,
            connections: connections(),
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
    fn written_structure_reads_back_identically() {
        let ssd = locomotive_system(&Scenario::default(), 0.002);
        let xml = crate::master::ssp::write_ssd(&ssd);
        let back = crate::master::ssp::read_ssd(&xml).unwrap();
        assert_eq!(back.system.connections, ssd.system.connections);
        assert_eq!(back.system.components.len(), ssd.system.components.len());
    }
}
