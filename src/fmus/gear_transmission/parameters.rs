//! The GearTransmission parameters, each declared once in [`PARAMETERS`]: FMU name, value
//! reference, SI unit and its factor from the library's unit (mm, deg, GPa, %), range, description
//! and the library field it sets. The variable table, get/set, the range checks, the
//! modelDescription `min`/`max` and the renaming of library errors all come from it, and so do
//! the FMU values the co-simulation and the CLI write ([`to_fmu`], [`crack_profile_code`]).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

use serde::{Deserialize, Serialize};

use super::variables::*;
use crate::InputError;
use crate::fmi::parameter::{self, Parameter};
use crate::fmi::variables::{EnumerationItem, EnumerationType};
use crate::fmus::DEFAULT_INTERNAL_STEP_S;
use crate::gear::{CrackParams, CrackProfile, GearPairParams, MIN_POINTS_PER_MESH, TableParams};
use crate::{fmu_integer, fmu_real};

/// The Integer parameters as the master set them (checked when initialisation ends).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntegerParams {
    /// `gear.pinion_teeth`.
    pub pinion_teeth: i32,
    /// `gear.gear_teeth`.
    pub gear_teeth: i32,
    /// `crack.profile` ([`crack_profile_code`]).
    pub crack_profile: i32,
    /// `crack.tooth`.
    pub crack_tooth: i32,
    /// `table.points_per_mesh`.
    pub points_per_mesh: i32,
    /// `table.slices`.
    pub slices: i32,
}

/// Every parameter of the FMU, in the library's own structs and units (mm, deg, GPa, %): the
/// defaults are exactly the library's reference drive.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GearTransmissionParams {
    /// Gear pair (its tooth counts come from [`GearTransmissionParams::integers`]).
    pub gear: GearPairParams,
    /// Crack (its profile and tooth come from the integers).
    pub crack: CrackParams,
    /// Drive unit.
    pub drive: crate::drive::DriveParams,
    /// Gauss–Legendre nodes of the TVMS table (not an FMU parameter: the library default).
    pub table_quadrature_points: usize,
    /// Longest internal step, s.
    pub internal_step_s: f64,
    /// The Integer parameters as set.
    pub integers: IntegerParams,
}

impl Default for GearTransmissionParams {
    fn default() -> Self {
        let gear = GearPairParams::default();
        let crack = CrackParams::default();
        let table = TableParams::default();
        Self {
            integers: IntegerParams {
                pinion_teeth: gear.pinion_teeth as i32,
                gear_teeth: gear.gear_teeth as i32,
                crack_profile: crack_profile_code(crack.profile),
                crack_tooth: crack.tooth as i32,
                points_per_mesh: table.points_per_mesh as i32,
                slices: table.slices as i32,
            },
            gear,
            crack,
            drive: crate::drive::DriveParams::default(),
            table_quadrature_points: table.quadrature_points,
            internal_step_s: DEFAULT_INTERNAL_STEP_S,
        }
    }
}

/// FMU code of a crack profile (parameter `crack.profile`): 0 uniform, 1 parabolic, 2 linear.
pub fn crack_profile_code(profile: CrackProfile) -> i32 {
    match profile {
        CrackProfile::Uniform => 0,
        CrackProfile::Parabolic => 1,
        CrackProfile::Linear => 2,
    }
}

/// The crack profile of an FMU code (None outside 0..=2).
pub(crate) fn crack_profile_of_code(code: i32) -> Option<CrackProfile> {
    match code {
        0 => Some(CrackProfile::Uniform),
        1 => Some(CrackProfile::Parabolic),
        2 => Some(CrackProfile::Linear),
        _ => None,
    }
}

/// The parameters in modelDescription order.
pub static PARAMETERS: [Parameter<GearTransmissionParams>; 26] = [
    fmu_real! { name: "gear.module", vr: VR_MODULE, unit: "m", scale: MilliToSi, min: Some(1e-4),
    max: Some(0.1), library: ["gear.module_mm"], field: gear.module_mm, text: "Module m" },
    fmu_real! { name: "gear.pressure_angle", vr: VR_PRESSURE_ANGLE, unit: "rad",
    scale: DegreesToRadians, min: Some(0.0), max: Some(FRAC_PI_4),
    library: ["gear.pressure_angle_deg"], field: gear.pressure_angle_deg,
    text: "Pressure angle alpha0 (reference 20 deg)" },
    fmu_real! { name: "gear.addendum_coeff", vr: VR_ADDENDUM_COEFF, unit: "1", scale: One,
    min: Some(0.0), max: None, library: ["gear.addendum_coeff"], field: gear.addendum_coeff,
    text: "Addendum coefficient ha* (addendum ha* m)" },
    fmu_real! { name: "gear.dedendum_coeff", vr: VR_DEDENDUM_COEFF, unit: "1", scale: One,
    min: Some(0.0), max: None, library: ["gear.dedendum_coeff"], field: gear.dedendum_coeff,
    text: "Dedendum coefficient hf* (must equal ha* + c*)" },
    fmu_real! { name: "gear.clearance_coeff", vr: VR_CLEARANCE_COEFF, unit: "1", scale: One,
    min: Some(0.0), max: None, library: ["gear.clearance_coeff"], field: gear.clearance_coeff,
    text: "Tip clearance coefficient c*" },
    fmu_real! { name: "gear.fillet_radius_coeff", vr: VR_FILLET_RADIUS_COEFF, unit: "1", scale: One,
    min: Some(0.0), max: None, library: ["gear.fillet_radius_coeff"],
    field: gear.fillet_radius_coeff, text: "Root fillet radius coefficient rho_f*" },
    fmu_real! { name: "gear.face_width", vr: VR_FACE_WIDTH, unit: "m", scale: MilliToSi,
    min: Some(1e-3), max: Some(1.0), library: ["gear.face_width_mm"], field: gear.face_width_mm,
    text: "Face width L" },
    fmu_real! { name: "gear.youngs_modulus", vr: VR_YOUNGS_MODULUS, unit: "Pa", scale: GigaToSi,
    min: Some(0.0), max: None, library: ["gear.youngs_modulus_gpa"],
    field: gear.youngs_modulus_gpa, text: "Young's modulus E of both wheels" },
    fmu_real! { name: "gear.poisson_ratio", vr: VR_POISSON_RATIO, unit: "1", scale: One,
    min: Some(0.0), max: Some(0.5), library: ["gear.poisson_ratio"], field: gear.poisson_ratio,
    text: "Poisson's ratio" },
    fmu_real! { name: "gear.pinion_bore_radius", vr: VR_PINION_BORE_RADIUS, unit: "m",
    scale: MilliToSi, min: Some(0.0), max: None, library: ["gear.pinion_bore_radius_mm"],
    field: gear.pinion_bore_radius_mm, text: "Bore (hub) radius of the pinion" },
    fmu_real! { name: "gear.gear_bore_radius", vr: VR_GEAR_BORE_RADIUS, unit: "m", scale: MilliToSi,
    min: Some(0.0), max: None, library: ["gear.gear_bore_radius_mm"],
    field: gear.gear_bore_radius_mm, text: "Bore (hub) radius of the gear" },
    fmu_integer! { name: "gear.pinion_teeth", vr: VR_PINION_TEETH, min: Some(1.0),
    max: Some(MAX_TEETH), library: [], field: integers.pinion_teeth,
    text: "Teeth of the pinion z1 (motor side)" },
    fmu_integer! { name: "gear.gear_teeth", vr: VR_GEAR_TEETH, min: Some(1.0), max: Some(MAX_TEETH),
    library: [], field: integers.gear_teeth, text: "Teeth of the gear z2 (axle side)" },
    fmu_real! { name: "crack.depth", vr: VR_CRACK_DEPTH, unit: "m", scale: MilliToSi,
    min: Some(0.0), max: Some(f64::INFINITY), library: ["crack.depth_mm"],
    field: crack.depth_mm,
    text: "Root crack depth q0 at the deepest face (0 = healthy); must stay below h_c / sin(nu)" },
    fmu_real! { name: "crack.angle", vr: VR_CRACK_ANGLE, unit: "rad", scale: DegreesToRadians,
    min: Some(0.0), max: Some(FRAC_PI_2), library: ["crack.angle_deg"], field: crack.angle_deg,
    text: "Angle nu between the crack and the tooth centre line, in (0, pi/2] (reference 45 deg)" },
    fmu_real! { name: "crack.length", vr: VR_CRACK_LENGTH, unit: "1", scale: PercentToFraction,
    min: Some(0.0), max: Some(1.0), library: ["crack.length_pct"], field: crack.length_pct,
    text: "Cracked length along the face width as a fraction of it, in (0, 1]" },
    fmu_integer! { name: "crack.profile", vr: VR_CRACK_PROFILE, min: Some(0.0), max: Some(2.0),
    library: [], field: integers.crack_profile,
    text: "Crack depth along the face width: 0 uniform, 1 parabolic q0 sqrt(1 - z/Lc), 2 linear q0 (1 - z/Lc)" },
    fmu_integer! { name: "crack.tooth", vr: VR_CRACK_TOOTH, min: Some(0.0),
    max: Some(MAX_TEETH - 1.0), library: ["crack.tooth"], field: integers.crack_tooth,
    text: "Index of the cracked pinion tooth, 0..z1-1 (tooth c engages at pinion angle 2 pi c / z1)" },
    fmu_real! { name: "rotor_inertia", vr: VR_ROTOR_INERTIA, unit: "kg.m2", scale: One,
    min: Some(0.0), max: None, library: ["drive.rotor_inertia_kgm2"],
    field: drive.rotor_inertia_kgm2, text: "Rotor inertia with the pinion I_r (> 0)" },
    fmu_real! { name: "gear_side_inertia", vr: VR_GEAR_SIDE_INERTIA, unit: "kg.m2", scale: One,
    min: Some(0.0), max: None, library: ["drive.gear_side_inertia_kgm2"],
    field: drive.gear_side_inertia_kgm2,
    text: "Gear-side inertia I_g (wheelset spin with the gear) for the mesh damping (> 0)" },
    fmu_real! { name: "mesh_damping_ratio", vr: VR_MESH_DAMPING_RATIO, unit: "1", scale: One,
    min: Some(0.0), max: Some(1.0), library: ["drive.mesh_damping_ratio"],
    field: drive.mesh_damping_ratio,
    text: "Mesh damping ratio zeta in c_m = 2 zeta sqrt(k_mean m_e)" },
    fmu_real! { name: "backlash", vr: VR_BACKLASH, unit: "m", scale: One, min: Some(0.0),
    max: Some(2e-3), library: ["drive.backlash_m"], field: drive.backlash_m,
    text: "Total backlash 2b along the line of action" },
    fmu_real! { name: "line_of_centres", vr: VR_LINE_OF_CENTRES, unit: "rad",
    scale: DegreesToRadians, min: Some(-TAU), max: Some(TAU),
    library: ["drive.line_of_centres_deg"], field: drive.line_of_centres_deg,
    text: "Angle of the line of centres from +x towards +z (0: motor ahead of the axle, level)" },
    fmu_integer! { name: "table.points_per_mesh", vr: VR_POINTS_PER_MESH, min: Some(MIN_POINTS_PER_MESH as f64),
    max: Some(100_000.0), library: [], field: integers.points_per_mesh,
    text: "TVMS table points per mesh period, in [64, 100000] (64 keeps the mean within 1 %)" },
    fmu_integer! { name: "table.slices", vr: VR_SLICES, min: Some(1.0), max: Some(10_000.0),
    library: [], field: integers.slices,
    text: "Strips across the face width for the crack, in [1, 10000]" },
    fmu_real! { name: "internal_step", vr: VR_INTERNAL_STEP, unit: "s", scale: One, min: Some(1e-8),
    max: Some(1e-3), library: ["drive.internal_step_s", "step_s"], field: internal_step_s,
    text: "Longest internal integration step (default: the locomotive solver's reference step)" },
];

/// Largest tooth count of either wheel the FMU accepts (far above any traction gear; the
/// library's undercut and pointed-tooth checks give the real lower limits).
pub(crate) const MAX_TEETH: f64 = 1000.0;

/// The FMU value (SI) of Real parameter `vr` for a value in the library's unit, e.g.
/// `to_fmu(VR_CRACK_DEPTH, 5.0)` = 0.005 m: the one conversion the FMU, the co-simulation's
/// start values and the CLI share. `vr` is one of the Real `VR_*` parameters (NaN otherwise,
/// which every range check refuses).
pub fn to_fmu(vr: u32, library_value: f64) -> f64 {
    parameter::find(&PARAMETERS, vr).map_or(f64::NAN, |q| q.scale.to_si(library_value))
}

/// FMU name of parameter `vr` (empty if it is not one).
pub fn parameter_name(vr: u32) -> &'static str {
    parameter::find(&PARAMETERS, vr).map_or("", |q| q.name)
}

impl GearTransmissionParams {
    /// The library structs from the parameters, after the range checks of [`PARAMETERS`] (the
    /// error names the FMU parameter, its value and the limit).
    pub fn library(&self) -> Result<(GearPairParams, CrackParams, TableParams), InputError> {
        parameter::check_ranges(&PARAMETERS, self)?;
        let i = self.integers;
        // The range checks above make every Integer non-negative and the profile code valid.
        let mut gear = self.gear.clone();
        gear.pinion_teeth = i.pinion_teeth as u32;
        gear.gear_teeth = i.gear_teeth as u32;
        let mut crack = self.crack;
        crack.profile = crack_profile_of_code(i.crack_profile).ok_or_else(|| {
            InputError::new(
                "crack.profile",
                i.crack_profile,
                "must be 0 (uniform), 1 (parabolic) or 2 (linear)",
            )
        })?;
        crack.tooth = i.crack_tooth as usize;
        let table = TableParams {
            points_per_mesh: i.points_per_mesh as usize,
            slices: i.slices as usize,
            quadrature_points: self.table_quadrature_points,
        };
        Ok((gear, crack, table))
    }
}

/// The parameters' variable-table entries.
pub fn variables() -> Vec<crate::fmi::Variable> {
    PARAMETERS
        .iter()
        .map(|q| {
            let v = q.variable();
            if q.vr == VR_CRACK_PROFILE {
                v.enumeration(&CRACK_PROFILE_TYPE)
            } else {
                v
            }
        })
        .collect()
}

/// The Enumeration type of `crack.profile` (the codes of [`crack_profile_code`]; the variable is
/// read and written with the Integer functions, a master may show the names).
pub(crate) static CRACK_PROFILE_TYPE: EnumerationType = EnumerationType {
    name: "CrackProfile",
    description: "Crack depth along the face width (Chen & Shao 2011)",
    items: &[
        EnumerationItem {
            name: "uniform",
            value: 0,
            description: "q0 over the cracked length",
        },
        EnumerationItem {
            name: "parabolic",
            value: 1,
            description: "q0 sqrt(1 - z / Lc)",
        },
        EnumerationItem {
            name: "linear",
            value: 2,
            description: "q0 (1 - z / Lc)",
        },
    ],
};

/// FMU name, SI value and unit of Real parameter `vr` for a value in the library's unit (the
/// start value a master writes for it); `vr` is one of the Real `VR_*` parameters.
#[cfg(feature = "tools")]
pub(crate) fn fmu_start(vr: u32, library_value: f64) -> (&'static str, f64, &'static str) {
    (
        parameter_name(vr),
        to_fmu(vr, library_value),
        parameter_unit(vr),
    )
}

/// FMU unit of parameter `vr` (empty if it is not one).
pub fn parameter_unit(vr: u32) -> &'static str {
    parameter::find(&PARAMETERS, vr).map_or("", |q| q.unit)
}
