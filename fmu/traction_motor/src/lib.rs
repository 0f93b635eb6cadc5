//! The `TractionMotor` FMU: the inverter-fed traction motor between the locomotive's torque demand
//! and the gear drive; the model is [`locogear::fmus::traction_motor`]. Like every FMU crate it only
//! names its model and pulls in the shared exports (see fmu/README.md).
// The FMI names are camelCase; the safety contract of the exports is the FMI standard, documented
// once in src/fmi/exports.rs and locogear::fmi::glue.
#![allow(non_snake_case, clippy::missing_safety_doc)]

type Model = locogear::fmus::traction_motor::Model;
include!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../src/fmi/exports.rs"
));
