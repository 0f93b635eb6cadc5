//! The LocomotiveTrack parameters, each declared once in [`PARAMETERS`] (name, value reference,
//! unit, range, description, the field of [`LocomotiveTrackParams`] it sets), and the
//! [`Scenario`] they describe.

use serde::{Deserialize, Serialize};

use super::variables::*;
use crate::InputError;
use crate::contact::ContactParams;
use crate::fmi::Variable;
use crate::fmi::parameter::{self, Parameter};
use crate::simulate::scenario::{Model, Scenario};
use crate::track::TrackParams;
use crate::vehicle::VehicleParams;
use crate::vehicle::traction::train_resistance_n;
use crate::{fmu_integer, fmu_real};

/// The parameters of the FMU (start values = the documented defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LocomotiveTrackParams {
    /// Initial speed (m/s). Default 100 km/h = 27.78 m/s.
    pub speed_m_s: f64,
    /// Target speed of the traction controller (m/s). Default 100 km/h.
    pub target_speed_m_s: f64,
    /// Resistance of the trailing train at the coupler (N). Default 69.12 kN: 40 % of the rated
    /// power of the four motors at 100 km/h (the default of `locogear simulate`).
    pub train_resistance_n: f64,
    /// Length of a full track (m), or 0 (the default) for the moving track window that travels
    /// with the vehicle and runs any distance ([`crate::track::TrackWindow`]). A full track is
    /// rounded up to `2^a 3^b` sleeper spans; the run stops when the leading wheelset reaches its
    /// far end margin.
    pub track_length_m: f64,
    /// Rail modes per sleeper, in (0, 1]. Default 1.
    pub mode_ratio: f64,
    /// Start position of the rearmost wheelset on the line, and on a full track the track kept
    /// beyond the vehicle at each end (m); a full-track run stops when the leading wheelset
    /// reaches the far margin. Default 20 m.
    pub end_margin_m: f64,
    /// Internal integration step (s). Default 2e-5 s (the reference step).
    pub step_s: f64,
    /// American irregularity class 1-6, 0 for a smooth rail. Default 6.
    pub irregularity_class: i32,
    /// Seed of the irregularity. Default 2019.
    pub irregularity_seed: i32,
    /// The locomotive (masses, inertias, suspensions, geometry, wheel radius). Default: the
    /// reference locomotive (docs/model.md section 5.4).
    #[serde(default)]
    pub vehicle: VehicleParams,
    /// The track (its `mode_ratio` and `end_margin_m` come from the fields above). Default: the
    /// reference track (docs/model.md section 6.1).
    #[serde(default)]
    pub track: TrackParams,
    /// The wheel-rail contact (its wheel radius is the vehicle's). Default: docs/model.md
    /// section 6.2.
    #[serde(default)]
    pub contact: ContactParams,
    /// Wheel-rail contacts lumped into one wheelset, 1 or 2 (`contact.contacts_per_wheelset`,
    /// an FMI Integer). Default 2.
    #[serde(default = "default_contacts_per_wheelset")]
    pub contacts_per_wheelset: i32,
    /// `drive.reaction_from_input`, 0 or 1 (an FMI Integer): 1 takes the motor-torque reaction on
    /// each housing from the input `drive[k].airgap_torque` (an external motor model's air-gap
    /// torque), 0 (the default) from the torque command `drive[k].motor_torque`
    /// (docs/model.md section 13.4).
    #[serde(default)]
    pub reaction_from_input: i32,
}

fn default_contacts_per_wheelset() -> i32 {
    ContactParams::default().contacts_per_wheelset as i32
}

impl Default for LocomotiveTrackParams {
    fn default() -> Self {
        let s = Scenario::default();
        Self {
            speed_m_s: s.speed_m_s(),
            target_speed_m_s: s.speed_m_s(),
            train_resistance_n: train_resistance_n(&s.traction, s.speed_m_s()),
            track_length_m: 0.0,
            mode_ratio: s.track.mode_ratio,
            end_margin_m: s.track.end_margin_m,
            step_s: s.step_s,
            irregularity_class: i32::from(s.irregularity.class),
            irregularity_seed: s.irregularity.seed as i32,
            vehicle: s.vehicle.clone(),
            track: s.track.clone(),
            contact: s.contact.clone(),
            contacts_per_wheelset: s.contact.contacts_per_wheelset as i32,
            reaction_from_input: 0,
        }
    }
}

/// The parameters in modelDescription order: the run and line (1..=9), then the vehicle
/// (10..=39), the track (40..=54), the wheel-rail contact (60..=65) and the drive coupling (66), each in the order of its
/// library struct (docs/model.md sections 5.4, 6.1 and 6.2 give the reference values).
pub static PARAMETERS: [Parameter<LocomotiveTrackParams>; 61] = [
    fmu_real! { name: "speed", vr: VR_SPEED, unit: "m/s", scale: One, min: Some(1.0 / 3.6),
    max: Some(400.0 / 3.6), library: [], field: speed_m_s,
    text: "Initial speed (default 27.78 m/s = 100 km/h)" },
    fmu_real! { name: "traction.target_speed", vr: VR_TARGET_SPEED, unit: "m/s", scale: One,
    min: Some(0.0), max: Some(400.0 / 3.6), library: [], field: target_speed_m_s,
    text: "Target speed of the speed controller (default 27.78 m/s = 100 km/h)" },
    fmu_real! { name: "traction.train_resistance", vr: VR_RESISTANCE, unit: "N", scale: One,
    min: Some(0.0), max: Some(1e6), library: [], field: train_resistance_n,
    text: "Resistance of the trailing train at the coupler (default 69.12 kN: 40 % of 4 x 1.2 MW at 100 km/h)" },
    fmu_real! { name: "track.length", vr: VR_TRACK_LENGTH, unit: "m", scale: One, min: Some(0.0),
    max: Some(100_000.0), library: [], field: track_length_m,
    text: "Full track only: its length, rounded up to 2^a 3^b sleeper spans; 0 (default) runs on the moving track window, any distance" },
    fmu_real! { name: "track.mode_ratio", vr: VR_MODE_RATIO, unit: "", scale: One, min: Some(1e-3),
    max: Some(1.0), library: ["track.mode_ratio"], field: mode_ratio,
    text: "Rail modes kept per sleeper (default 1: up to the pinned-pinned frequency, 1.44 kHz)" },
    fmu_real! { name: "track.end_margin", vr: VR_END_MARGIN, unit: "m", scale: One, min: Some(0.0),
    max: Some(100_000.0), library: ["track.end_margin_m"], field: end_margin_m,
    text: "Line position of the rearmost wheelset at the start; on a full track also the track beyond the vehicle at each end, the run stopping when the leading wheelset reaches the far one (default 20 m)" },
    fmu_real! { name: "solver.step", vr: VR_STEP, unit: "s", scale: One, min: Some(1e-7),
    max: Some(1e-3), library: ["step_s"], field: step_s,
    text: "Internal step of Zhai's method (default 2e-5 s)" },
    fmu_integer! { name: "irregularity.class", vr: VR_CLASS, min: Some(0.0), max: Some(6.0),
    library: [], field: irregularity_class,
    text: "American vertical irregularity class 1 (worst) to 6, 0 for a smooth rail (default 6)" },
    fmu_integer! { name: "irregularity.seed", vr: VR_SEED, min: Some(0.0),
    max: Some(i32::MAX as f64), library: [], field: irregularity_seed,
    text: "Seed of the irregularity's random phases, >= 0 (default 2019)" },
    fmu_real! { name: "vehicle.carbody_mass", vr: VR_VEHICLE, unit: "kg", scale: One,
    min: Some(1000.0), max: Some(500000.0), library: ["vehicle.carbody_mass_kg"], field: vehicle.carbody_mass_kg,
    text: "Car body mass (default 59,364 kg)" },
    fmu_real! { name: "vehicle.carbody_pitch_inertia", vr: VR_VEHICLE + 1, unit: "kg.m2", scale: One,
    min: Some(1000.0), max: Some(100000000.0), library: ["vehicle.carbody_pitch_inertia_kgm2"], field: vehicle.carbody_pitch_inertia_kgm2,
    text: "Car body pitch inertia about its centre of gravity (default 1.723e6 kg.m2)" },
    fmu_real! { name: "vehicle.bogie_mass", vr: VR_VEHICLE + 2, unit: "kg", scale: One,
    min: Some(100.0), max: Some(100000.0), library: ["vehicle.bogie_mass_kg"], field: vehicle.bogie_mass_kg,
    text: "Bogie frame mass (default 5,631 kg)" },
    fmu_real! { name: "vehicle.bogie_pitch_inertia", vr: VR_VEHICLE + 3, unit: "kg.m2", scale: One,
    min: Some(10.0), max: Some(1000000.0), library: ["vehicle.bogie_pitch_inertia_kgm2"], field: vehicle.bogie_pitch_inertia_kgm2,
    text: "Bogie frame pitch inertia (default 9,487 kg.m2)" },
    fmu_real! { name: "vehicle.wheelset_mass", vr: VR_VEHICLE + 4, unit: "kg", scale: One,
    min: Some(100.0), max: Some(20000.0), library: ["vehicle.wheelset_mass_kg"], field: vehicle.wheelset_mass_kg,
    text: "Wheelset mass, gear included (default 1,844 kg)" },
    fmu_real! { name: "vehicle.wheelset_spin_inertia", vr: VR_VEHICLE + 5, unit: "kg.m2", scale: One,
    min: Some(1.0), max: Some(10000.0), library: ["vehicle.wheelset_spin_inertia_kgm2"], field: vehicle.wheelset_spin_inertia_kgm2,
    text: "Wheelset spin inertia, gear included (default 120 kg.m2)" },
    fmu_real! { name: "vehicle.motor_mass", vr: VR_VEHICLE + 6, unit: "kg", scale: One,
    min: Some(10.0), max: Some(20000.0), library: ["vehicle.motor_mass_kg"], field: vehicle.motor_mass_kg,
    text: "Traction motor housing mass, rotor included (default 2,800 kg)" },
    fmu_real! { name: "vehicle.motor_pitch_inertia", vr: VR_VEHICLE + 7, unit: "kg.m2", scale: One,
    min: Some(1.0), max: Some(10000.0), library: ["vehicle.motor_pitch_inertia_kgm2"], field: vehicle.motor_pitch_inertia_kgm2,
    text: "Motor housing pitch inertia about its centre of gravity (default 300 kg.m2)" },
    fmu_real! { name: "vehicle.half_bogie_spacing", vr: VR_VEHICLE + 8, unit: "m", scale: One,
    min: Some(0.5), max: Some(20.0), library: ["vehicle.half_bogie_spacing_m"], field: vehicle.half_bogie_spacing_m,
    text: "Half distance between the bogie centres l_c (default 5.73 m)" },
    fmu_real! { name: "vehicle.half_wheelbase", vr: VR_VEHICLE + 9, unit: "m", scale: One,
    min: Some(0.3), max: Some(5.0), library: ["vehicle.half_wheelbase_m"], field: vehicle.half_wheelbase_m,
    text: "Half wheelbase of a bogie l_w (default 1.50 m)" },
    fmu_real! { name: "vehicle.wheel_radius", vr: VR_WHEEL_RADIUS, unit: "m", scale: One,
    min: Some(0.1), max: Some(2.0), library: ["vehicle.wheel_radius_m", "contact.wheel_radius_m"], field: vehicle.wheel_radius_m,
    text: "Wheel rolling radius R, of the bodies and of the contact (default 0.625 m)" },
    fmu_real! { name: "vehicle.primary_vertical_stiffness", vr: VR_VEHICLE + 11, unit: "N/m", scale: One,
    min: Some(10000.0), max: Some(10000000000.0), library: ["vehicle.primary_vertical_stiffness_n_m"], field: vehicle.primary_vertical_stiffness_n_m,
    text: "Primary vertical stiffness per wheelset (default 4.8e6 N/m)" },
    fmu_real! { name: "vehicle.primary_vertical_damping", vr: VR_VEHICLE + 12, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["vehicle.primary_vertical_damping_n_s_m"], field: vehicle.primary_vertical_damping_n_s_m,
    text: "Primary vertical damping per wheelset (default 6.0e4 N.s/m)" },
    fmu_real! { name: "vehicle.primary_longitudinal_stiffness", vr: VR_VEHICLE + 13, unit: "N/m", scale: One,
    min: Some(10000.0), max: Some(10000000000.0), library: ["vehicle.primary_longitudinal_stiffness_n_m"], field: vehicle.primary_longitudinal_stiffness_n_m,
    text: "Primary longitudinal (axle-box positioning) stiffness per wheelset (default 2.0e7 N/m)" },
    fmu_real! { name: "vehicle.primary_longitudinal_damping", vr: VR_VEHICLE + 14, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["vehicle.primary_longitudinal_damping_n_s_m"], field: vehicle.primary_longitudinal_damping_n_s_m,
    text: "Primary longitudinal damping per wheelset (default 2.0e4 N.s/m)" },
    fmu_real! { name: "vehicle.secondary_vertical_stiffness", vr: VR_VEHICLE + 15, unit: "N/m", scale: One,
    min: Some(10000.0), max: Some(10000000000.0), library: ["vehicle.secondary_vertical_stiffness_n_m"], field: vehicle.secondary_vertical_stiffness_n_m,
    text: "Secondary vertical stiffness per bogie (default 1.77e6 N/m)" },
    fmu_real! { name: "vehicle.secondary_vertical_damping", vr: VR_VEHICLE + 16, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["vehicle.secondary_vertical_damping_n_s_m"], field: vehicle.secondary_vertical_damping_n_s_m,
    text: "Secondary vertical damping per bogie (default 9.0e4 N.s/m)" },
    fmu_real! { name: "vehicle.secondary_longitudinal_stiffness", vr: VR_VEHICLE + 17, unit: "N/m", scale: One,
    min: Some(10000.0), max: Some(10000000000.0), library: ["vehicle.secondary_longitudinal_stiffness_n_m"], field: vehicle.secondary_longitudinal_stiffness_n_m,
    text: "Secondary longitudinal (traction rod) stiffness per bogie (default 1.0e7 N/m)" },
    fmu_real! { name: "vehicle.secondary_longitudinal_damping", vr: VR_VEHICLE + 18, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["vehicle.secondary_longitudinal_damping_n_s_m"], field: vehicle.secondary_longitudinal_damping_n_s_m,
    text: "Secondary longitudinal (traction rod bush) damping per bogie (default 5.0e4 N.s/m)" },
    fmu_real! { name: "vehicle.nose_stiffness", vr: VR_VEHICLE + 19, unit: "N/m", scale: One,
    min: Some(10000.0), max: Some(10000000000.0), library: ["vehicle.nose_stiffness_n_m"], field: vehicle.nose_stiffness_n_m,
    text: "Motor nose (suspension link) vertical stiffness (default 5.0e6 N/m)" },
    fmu_real! { name: "vehicle.nose_damping", vr: VR_VEHICLE + 20, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["vehicle.nose_damping_n_s_m"], field: vehicle.nose_damping_n_s_m,
    text: "Motor nose damping (default 2.0e4 N.s/m)" },
    fmu_real! { name: "vehicle.bearing_stiffness", vr: VR_VEHICLE + 21, unit: "N/m", scale: One,
    min: Some(100000.0), max: Some(100000000000.0), library: ["vehicle.bearing_stiffness_n_m"], field: vehicle.bearing_stiffness_n_m,
    text: "Motor suspension bearing stiffness at the axle, x and z (default 1.0e9 N/m)" },
    fmu_real! { name: "vehicle.bearing_damping", vr: VR_VEHICLE + 22, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["vehicle.bearing_damping_n_s_m"], field: vehicle.bearing_damping_n_s_m,
    text: "Motor suspension bearing damping, x and z (default 2.0e4 N.s/m)" },
    fmu_real! { name: "vehicle.carbody_cg_height", vr: VR_VEHICLE + 23, unit: "m", scale: One,
    min: Some(0.1), max: Some(5.0), library: ["vehicle.carbody_cg_height_m"], field: vehicle.carbody_cg_height_m,
    text: "Height of the car body centre of gravity above the rail (default 1.95 m)" },
    fmu_real! { name: "vehicle.bogie_cg_height", vr: VR_VEHICLE + 24, unit: "m", scale: One,
    min: Some(0.1), max: Some(3.0), library: ["vehicle.bogie_cg_height_m"], field: vehicle.bogie_cg_height_m,
    text: "Height of the bogie frame centre of gravity above the rail (default 0.80 m)" },
    fmu_real! { name: "vehicle.traction_rod_height", vr: VR_VEHICLE + 25, unit: "m", scale: One,
    min: Some(0.05), max: Some(3.0), library: ["vehicle.traction_rod_height_m"], field: vehicle.traction_rod_height_m,
    text: "Height of the traction rods above the rail (default 0.60 m)" },
    fmu_real! { name: "vehicle.coupler_height", vr: VR_VEHICLE + 26, unit: "m", scale: One,
    min: Some(0.1), max: Some(3.0), library: ["vehicle.coupler_height_m"], field: vehicle.coupler_height_m,
    text: "Height of the coupler above the rail (default 0.88 m)" },
    fmu_real! { name: "vehicle.coupler_behind_cg", vr: VR_VEHICLE + 27, unit: "m", scale: One,
    min: Some(0.1), max: Some(30.0), library: ["vehicle.coupler_behind_cg_m"], field: vehicle.coupler_behind_cg_m,
    text: "Distance of the rear coupler behind the car body centre of gravity (default 10.5 m)" },
    fmu_real! { name: "vehicle.motor_cg_from_axle", vr: VR_VEHICLE + 28, unit: "m", scale: One,
    min: Some(0.01), max: Some(3.0), library: ["vehicle.motor_cg_from_axle_m"], field: vehicle.motor_cg_from_axle_m,
    text: "Motor centre of gravity from the axle along the line of centres (default 0.40 m)" },
    fmu_real! { name: "vehicle.nose_from_axle", vr: VR_VEHICLE + 29, unit: "m", scale: One,
    min: Some(0.01), max: Some(5.0), library: ["vehicle.nose_from_axle_m"], field: vehicle.nose_from_axle_m,
    text: "Motor nose from the axle along the line of centres; beyond the gear centre distance, below the wheelbase (default 0.95 m)" },
    fmu_real! { name: "track.rail_youngs_modulus", vr: VR_TRACK, unit: "Pa", scale: One,
    min: Some(10000000000.0), max: Some(1000000000000.0), library: ["track.rail_youngs_modulus_pa"], field: track.rail_youngs_modulus_pa,
    text: "Young's modulus of the rail steel (default 2.059e11 Pa)" },
    fmu_real! { name: "track.rail_second_moment", vr: VR_TRACK + 1, unit: "m4", scale: One,
    min: Some(1e-07), max: Some(0.001), library: ["track.rail_second_moment_m4"], field: track.rail_second_moment_m4,
    text: "Second moment of area of the rail section (default 3.217e-5 m4, 60 kg/m rail)" },
    fmu_real! { name: "track.rail_mass_per_length", vr: VR_TRACK + 2, unit: "kg/m", scale: One,
    min: Some(10.0), max: Some(200.0), library: ["track.rail_mass_per_length_kg_m"], field: track.rail_mass_per_length_kg_m,
    text: "Rail mass per unit length (default 60.64 kg/m)" },
    fmu_real! { name: "track.sleeper_spacing", vr: VR_TRACK + 3, unit: "m", scale: One,
    min: Some(0.3), max: Some(1.5), library: ["track.sleeper_spacing_m"], field: track.sleeper_spacing_m,
    text: "Sleeper spacing (default 0.6 m)" },
    fmu_real! { name: "track.sleeper_mass", vr: VR_TRACK + 4, unit: "kg", scale: One,
    min: Some(10.0), max: Some(1000.0), library: ["track.sleeper_mass_kg"], field: track.sleeper_mass_kg,
    text: "Sleeper mass carried by one rail, half a sleeper (default 125.5 kg)" },
    fmu_real! { name: "track.pad_stiffness", vr: VR_TRACK + 5, unit: "N/m", scale: One,
    min: Some(1000000.0), max: Some(10000000000.0), library: ["track.pad_stiffness_n_m"], field: track.pad_stiffness_n_m,
    text: "Rail pad and fastening vertical stiffness (default 6.5e7 N/m)" },
    fmu_real! { name: "track.pad_damping", vr: VR_TRACK + 6, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["track.pad_damping_n_s_m"], field: track.pad_damping_n_s_m,
    text: "Rail pad vertical damping (default 7.5e4 N.s/m)" },
    fmu_real! { name: "track.ballast_mass", vr: VR_TRACK + 7, unit: "kg", scale: One,
    min: Some(10.0), max: Some(5000.0), library: ["track.ballast_mass_kg"], field: track.ballast_mass_kg,
    text: "Vibrating ballast mass under one sleeper end (default 531.4 kg)" },
    fmu_real! { name: "track.ballast_stiffness", vr: VR_TRACK + 8, unit: "N/m", scale: One,
    min: Some(1000000.0), max: Some(10000000000.0), library: ["track.ballast_stiffness_n_m"], field: track.ballast_stiffness_n_m,
    text: "Ballast vertical stiffness (default 1.3775e8 N/m)" },
    fmu_real! { name: "track.ballast_damping", vr: VR_TRACK + 9, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["track.ballast_damping_n_s_m"], field: track.ballast_damping_n_s_m,
    text: "Ballast vertical damping (default 5.88e4 N.s/m)" },
    fmu_real! { name: "track.ballast_shear_stiffness", vr: VR_TRACK + 10, unit: "N/m", scale: One,
    min: Some(0.0), max: Some(10000000000.0), library: ["track.ballast_shear_stiffness_n_m"], field: track.ballast_shear_stiffness_n_m,
    text: "Shear stiffness between neighbouring ballast blocks, 0 for none (default 7.84e7 N/m)" },
    fmu_real! { name: "track.ballast_shear_damping", vr: VR_TRACK + 11, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["track.ballast_shear_damping_n_s_m"], field: track.ballast_shear_damping_n_s_m,
    text: "Shear damping between neighbouring ballast blocks (default 8.0e4 N.s/m)" },
    fmu_real! { name: "track.subgrade_stiffness", vr: VR_TRACK + 12, unit: "N/m", scale: One,
    min: Some(1000000.0), max: Some(10000000000.0), library: ["track.subgrade_stiffness_n_m"], field: track.subgrade_stiffness_n_m,
    text: "Subgrade stiffness under one ballast block (default 7.75e7 N/m)" },
    fmu_real! { name: "track.subgrade_damping", vr: VR_TRACK + 13, unit: "N.s/m", scale: One,
    min: Some(0.0), max: Some(10000000.0), library: ["track.subgrade_damping_n_s_m"], field: track.subgrade_damping_n_s_m,
    text: "Subgrade damping under one ballast block (default 3.115e4 N.s/m)" },
    fmu_real! { name: "track.window_attenuation", vr: VR_TRACK + 14, unit: "1", scale: One,
    min: Some(1e-12), max: Some(0.5), library: ["track.window_attenuation"], field: track.window_attenuation,
    text: "Moving window only: amplitude left of a rail wave after its round trip to the window's end, which sets the window's margins (default 1e-3)" },
    fmu_real! { name: "contact.rail_head_transverse_radius", vr: VR_CONTACT, unit: "m", scale: One,
    min: Some(0.01), max: Some(10.0), library: ["contact.rail_head_transverse_radius_m"], field: contact.rail_head_transverse_radius_m,
    text: "Transverse radius of the rail head crown (default 0.3 m)" },
    fmu_real! { name: "contact.youngs_modulus", vr: VR_CONTACT + 1, unit: "Pa", scale: One,
    min: Some(10000000000.0), max: Some(1000000000000.0), library: ["contact.young_modulus_pa"], field: contact.young_modulus_pa,
    text: "Young's modulus of wheel and rail steel in the Hertz contact (default 2.059e11 Pa)" },
    fmu_real! { name: "contact.poisson_ratio", vr: VR_CONTACT + 2, unit: "1", scale: One,
    min: Some(0.0), max: Some(0.5), library: ["contact.poisson_ratio"], field: contact.poisson_ratio,
    text: "Poisson's ratio of wheel and rail steel (default 0.3)" },
    fmu_real! { name: "contact.adhesion_coefficient", vr: VR_CONTACT + 3, unit: "1", scale: One,
    min: Some(0.0), max: Some(1.0), library: ["contact.adhesion_coefficient"], field: contact.adhesion_coefficient,
    text: "Adhesion coefficient mu of the creep force limit mu N (default 0.3, dry rail)" },
    fmu_real! { name: "contact.creep_reference_speed", vr: VR_CONTACT + 4, unit: "m/s", scale: One,
    min: Some(0.001), max: Some(10.0), library: ["contact.creep_reference_speed_m_s"], field: contact.creep_reference_speed_m_s,
    text: "Speed that regularises the creepage denominator near standstill (default 1 m/s)" },
    fmu_integer! { name: "contact.contacts_per_wheelset", vr: VR_CONTACTS_PER_WHEELSET,
    min: Some(1.0), max: Some(2.0), library: ["contact.contacts_per_wheelset"],
    field: contacts_per_wheelset,
    text: "Wheel-rail contacts lumped into one wheelset: 2 (both wheels, default) or 1 (half vehicle)" },
    fmu_integer! { name: "drive.reaction_from_input", vr: VR_REACTION_FROM_INPUT,
    min: Some(0.0), max: Some(1.0), library: [], field: reaction_from_input,
    text: "Motor-torque reaction on each housing: 0 (default) from the torque command drive[k].motor_torque (a GearTransmission driven by that command); 1 from the input drive[k].airgap_torque (the air-gap torque of an external motor model such as TractionMotor, with its lag and ripple)" },
];

/// The parameters' variable-table entries.
pub fn variables() -> Vec<Variable> {
    PARAMETERS.iter().map(Parameter::variable).collect()
}

impl LocomotiveTrackParams {
    /// The model these parameters describe (the reference locomotive otherwise), validated: the
    /// ranges of [`PARAMETERS`], then the model's own checks (named as FMU parameters). The FMU
    /// has no run settings (the master steps it), only its internal step `solver.step`.
    pub fn model(&self) -> Result<Model, InputError> {
        parameter::check_ranges(&PARAMETERS, self)?;
        let mut s = Scenario {
            speed_kmh: self.speed_m_s * 3.6,
            ..Scenario::default()
        };
        // The range checks make the class 0..=6 and the seed non-negative.
        s.irregularity.class = self.irregularity_class as u8;
        s.irregularity.seed = self.irregularity_seed as u64;
        s.vehicle = self.vehicle.clone();
        s.track = TrackParams {
            mode_ratio: self.mode_ratio,
            end_margin_m: self.end_margin_m,
            ..self.track.clone()
        };
        s.contact = ContactParams {
            wheel_radius_m: self.vehicle.wheel_radius_m,
            // The range check makes it 1 or 2.
            contacts_per_wheelset: self.contacts_per_wheelset as u32,
            ..self.contact.clone()
        };
        Model::new(&s).map_err(|e| parameter::rename(&PARAMETERS, self, e))
    }
}
