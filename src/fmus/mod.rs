//! The FMUs locogear builds, one folder each, and [`all`]: the one list of them that the
//! `locogear fmu` commands, `tools/build-fmus` (through `locogear fmu list`), the modelDescription
//! generator and the tests read.
//!
//! Every folder `src/fmus/<name>/` holds one model: `model.rs` (the [`crate::fmi::FmuModel`]
//! implementation over the library's physics), `variables.rs` (its value references),
//! `parameters.rs` (GearTransmission, LocomotiveTrack and TractionMotor: the one table of their parameters,
//! [`crate::fmi::parameter`]) and `documentation.html` (the FMU's documentation text); its
//! `mod.rs` names the model `Model`. The thin cdylib crate `fmu/<name>/` only says
//! `type Model = locogear::fmus::<name>::Model;` and includes the shared exports.
//!
//! Value references, per model: inputs from 0, outputs from 100, Real parameters from 200,
//! Integer parameters from 300 (GearTransmission and TractionMotor; the Oscillator and LocomotiveTrack keep their
//! own documented blocks, see their `variables.rs`).
//!
//! Adding an FMU: a folder here, one line in [`all`], its crate under `fmu/` and in the workspace
//! members (see `fmu/README.md`).

pub mod gear_transmission;
pub mod locomotive_track;
pub mod oscillator;
pub mod traction_motor;

#[cfg(feature = "tools")]
use crate::fmi::FmuModel;
#[cfg(feature = "tools")]
use crate::fmi::registry::{RegisteredModel, entry};

/// Internal integration step the FMUs default to: the locomotive solver's reference step, so
/// that a co-simulation with the defaults integrates every part with the step of the monolithic
/// solver. The models take it as a default value of their parameter and never import it
/// themselves.
pub(crate) const DEFAULT_INTERNAL_STEP_S: f64 = crate::simulate::scenario::REFERENCE_STEP_S;

/// One FMU of locogear: its model's generators and the cargo package that builds its binary.
#[cfg(feature = "tools")]
#[derive(Clone, Copy)]
pub struct Fmu {
    /// The model's generators (identifier, modelDescription, documentation, GUID).
    pub model: RegisteredModel,
    /// The cdylib crate under `fmu/` (its `[lib] name` is this name with `-` replaced by `_`).
    pub cargo_package: &'static str,
}

#[cfg(feature = "tools")]
impl Fmu {
    /// The entry of model `M` built by `cargo_package`.
    pub fn of<M: FmuModel>(cargo_package: &'static str) -> Self {
        Self {
            model: entry::<M>(),
            cargo_package,
        }
    }

    /// Model identifier.
    pub fn id(&self) -> &'static str {
        self.model.id
    }

    /// File name of the built shared library, e.g. `libgear_transmission_fmu.so`.
    pub fn library_file(&self) -> String {
        format!("lib{}.so", self.cargo_package.replace('-', "_"))
    }
}

/// Every FMU of locogear, one line each (in build order).
#[cfg(feature = "tools")]
pub fn all() -> Vec<Fmu> {
    vec![
        Fmu::of::<oscillator::Model>("oscillator-fmu"),
        Fmu::of::<gear_transmission::Model>("gear-transmission-fmu"),
        Fmu::of::<locomotive_track::Model>("locomotive-track-fmu"),
        Fmu::of::<traction_motor::Model>("traction-motor-fmu"),
    ]
}

/// The FMU with model identifier `id`.
#[cfg(feature = "tools")]
pub fn find(id: &str) -> Option<Fmu> {
    all().into_iter().find(|f| f.id() == id)
}
