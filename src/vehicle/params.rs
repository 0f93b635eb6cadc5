//! Parameters of the Bo-Bo locomotive (the `[vehicle]` table of a scenario).
//!
//! Masses, inertias, suspension values and the main dimensions are the reference values of
//! docs/model.md section 5: representative values of the research group's published locomotive models
//! (Zhai and co-workers), not the table of Chen, Zhai & Wang (2019), which is not available.
//! What the sources leave open is chosen as a railway engineer would, and documented field by field:
//! the longitudinal stiffnesses, the dampings not given, and the heights of the connection points
//! (they decide how traction transfers load between the axles).

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Standard gravity (m/s^2).
pub(crate) const GRAVITY_M_S2: f64 = 9.81;

/// The locomotive in the vertical-longitudinal plane, both sides lumped (stiffnesses and dampings
/// are per wheelset or per bogie, both sides together).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleParams {
    /// Car body mass (kg). Default 59,364.
    pub carbody_mass_kg: f64,
    /// Car body pitch inertia about its centre of gravity (kg m^2). Default 1.723e6.
    pub carbody_pitch_inertia_kgm2: f64,
    /// Bogie frame mass (kg). Default 5,631.
    pub bogie_mass_kg: f64,
    /// Bogie frame pitch inertia (kg m^2). Default 9,487.
    pub bogie_pitch_inertia_kgm2: f64,
    /// Wheelset mass, gear included (kg). Default 1,844.
    pub wheelset_mass_kg: f64,
    /// Wheelset spin inertia, gear included (kg m^2). Default 120.
    pub wheelset_spin_inertia_kgm2: f64,
    /// Traction motor housing mass, rotor included (kg). Default 2,800.
    pub motor_mass_kg: f64,
    /// Motor housing pitch inertia about its centre of gravity (kg m^2). Default 300.
    pub motor_pitch_inertia_kgm2: f64,
    /// Half distance between the bogie centres, `l_c` (m). Default 5.73.
    pub half_bogie_spacing_m: f64,
    /// Half wheelbase of a bogie, `l_w` (m). Default 1.50.
    pub half_wheelbase_m: f64,
    /// Wheel rolling radius `R` (m). Default 0.625.
    pub wheel_radius_m: f64,
    /// Primary vertical stiffness per wheelset (N/m). Default 4.8e6.
    pub primary_vertical_stiffness_n_m: f64,
    /// Primary vertical damping per wheelset (N s/m). Default 6.0e4.
    pub primary_vertical_damping_n_s_m: f64,
    /// Primary longitudinal (axle box positioning) stiffness per wheelset (N/m). Default 2e7:
    /// rubber-bushed axle box links, about four times the primary vertical stiffness as usual.
    pub primary_longitudinal_stiffness_n_m: f64,
    /// Primary longitudinal damping per wheelset (N s/m). Default 2e4 (rubber hysteresis).
    pub primary_longitudinal_damping_n_s_m: f64,
    /// Secondary vertical stiffness per bogie (N/m). Default 1.77e6.
    pub secondary_vertical_stiffness_n_m: f64,
    /// Secondary vertical damping per bogie (N s/m). Default 9.0e4.
    pub secondary_vertical_damping_n_s_m: f64,
    /// Secondary longitudinal (traction rod) stiffness per bogie (N/m). Default 1e7.
    pub secondary_longitudinal_stiffness_n_m: f64,
    /// Secondary longitudinal (traction rod bush) damping per bogie (N s/m). Default 5e4.
    pub secondary_longitudinal_damping_n_s_m: f64,
    /// Motor nose (suspension link) vertical stiffness (N/m). Default 5e6.
    pub nose_stiffness_n_m: f64,
    /// Motor nose damping (N s/m). Default 2e4.
    pub nose_damping_n_s_m: f64,
    /// Motor suspension bearing stiffness at the axle, x and z (N/m). Default 1e9.
    pub bearing_stiffness_n_m: f64,
    /// Motor suspension bearing damping, x and z (N s/m). Default 2e4 (a small structural damping:
    /// about 1 % of critical on the 100 Hz-range bearing modes).
    pub bearing_damping_n_s_m: f64,
    /// Height of the car body centre of gravity above the rail (m). Default 1.95.
    pub carbody_cg_height_m: f64,
    /// Height of the bogie frame centre of gravity above the rail (m). Default 0.80 (the axle
    /// centre, at the wheel radius, lies 0.175 m below it).
    pub bogie_cg_height_m: f64,
    /// Height of the traction rods (car body to bogie, at each bogie centre) above the rail (m).
    /// Default 0.60: a low traction rod, as on modern Bo-Bo locomotives, to limit the load transfer.
    pub traction_rod_height_m: f64,
    /// Height of the coupler above the rail (m). Default 0.88.
    pub coupler_height_m: f64,
    /// Distance of the (rear) coupler behind the car body centre of gravity (m). Default 10.5.
    pub coupler_behind_cg_m: f64,
    /// Distance of the motor centre of gravity from the axle along the line of centres (m).
    /// Default 0.40.
    pub motor_cg_from_axle_m: f64,
    /// Distance of the motor nose (link to the bogie frame) from the axle along the line of
    /// centres (m). Default 0.95; it must exceed the gear centre distance (0.715 m for the
    /// reference pair).
    pub nose_from_axle_m: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            carbody_mass_kg: 59_364.0,
            carbody_pitch_inertia_kgm2: 1.723e6,
            bogie_mass_kg: 5_631.0,
            bogie_pitch_inertia_kgm2: 9_487.0,
            wheelset_mass_kg: 1_844.0,
            wheelset_spin_inertia_kgm2: 120.0,
            motor_mass_kg: 2_800.0,
            motor_pitch_inertia_kgm2: 300.0,
            half_bogie_spacing_m: 5.73,
            half_wheelbase_m: 1.50,
            wheel_radius_m: 0.625,
            primary_vertical_stiffness_n_m: 4.8e6,
            primary_vertical_damping_n_s_m: 6.0e4,
            primary_longitudinal_stiffness_n_m: 2.0e7,
            primary_longitudinal_damping_n_s_m: 2.0e4,
            secondary_vertical_stiffness_n_m: 1.77e6,
            secondary_vertical_damping_n_s_m: 9.0e4,
            secondary_longitudinal_stiffness_n_m: 1.0e7,
            secondary_longitudinal_damping_n_s_m: 5.0e4,
            nose_stiffness_n_m: 5.0e6,
            nose_damping_n_s_m: 2.0e4,
            bearing_stiffness_n_m: 1.0e9,
            bearing_damping_n_s_m: 2.0e4,
            carbody_cg_height_m: 1.95,
            bogie_cg_height_m: 0.80,
            traction_rod_height_m: 0.60,
            coupler_height_m: 0.88,
            coupler_behind_cg_m: 10.5,
            motor_cg_from_axle_m: 0.40,
            nose_from_axle_m: 0.95,
        }
    }
}

impl VehicleParams {
    /// Checks every field (finite, positive or non-negative as it must be); errors are prefixed
    /// `vehicle.` and name the value and the limit.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        let positive = [
            ("carbody_mass_kg", self.carbody_mass_kg),
            (
                "carbody_pitch_inertia_kgm2",
                self.carbody_pitch_inertia_kgm2,
            ),
            ("bogie_mass_kg", self.bogie_mass_kg),
            ("bogie_pitch_inertia_kgm2", self.bogie_pitch_inertia_kgm2),
            ("wheelset_mass_kg", self.wheelset_mass_kg),
            (
                "wheelset_spin_inertia_kgm2",
                self.wheelset_spin_inertia_kgm2,
            ),
            ("motor_mass_kg", self.motor_mass_kg),
            ("motor_pitch_inertia_kgm2", self.motor_pitch_inertia_kgm2),
            ("half_bogie_spacing_m", self.half_bogie_spacing_m),
            ("half_wheelbase_m", self.half_wheelbase_m),
            ("wheel_radius_m", self.wheel_radius_m),
            (
                "primary_vertical_stiffness_n_m",
                self.primary_vertical_stiffness_n_m,
            ),
            (
                "primary_longitudinal_stiffness_n_m",
                self.primary_longitudinal_stiffness_n_m,
            ),
            (
                "secondary_vertical_stiffness_n_m",
                self.secondary_vertical_stiffness_n_m,
            ),
            (
                "secondary_longitudinal_stiffness_n_m",
                self.secondary_longitudinal_stiffness_n_m,
            ),
            ("nose_stiffness_n_m", self.nose_stiffness_n_m),
            ("bearing_stiffness_n_m", self.bearing_stiffness_n_m),
            ("carbody_cg_height_m", self.carbody_cg_height_m),
            ("bogie_cg_height_m", self.bogie_cg_height_m),
            ("traction_rod_height_m", self.traction_rod_height_m),
            ("coupler_height_m", self.coupler_height_m),
            ("coupler_behind_cg_m", self.coupler_behind_cg_m),
            ("motor_cg_from_axle_m", self.motor_cg_from_axle_m),
            ("nose_from_axle_m", self.nose_from_axle_m),
        ];
        for (name, value) in positive {
            InputError::check_positive(&format!("vehicle.{name}"), value)?;
        }
        let non_negative = [
            (
                "primary_vertical_damping_n_s_m",
                self.primary_vertical_damping_n_s_m,
            ),
            (
                "primary_longitudinal_damping_n_s_m",
                self.primary_longitudinal_damping_n_s_m,
            ),
            (
                "secondary_vertical_damping_n_s_m",
                self.secondary_vertical_damping_n_s_m,
            ),
            (
                "secondary_longitudinal_damping_n_s_m",
                self.secondary_longitudinal_damping_n_s_m,
            ),
            ("nose_damping_n_s_m", self.nose_damping_n_s_m),
            ("bearing_damping_n_s_m", self.bearing_damping_n_s_m),
        ];
        for (name, value) in non_negative {
            InputError::check_non_negative(&format!("vehicle.{name}"), value)?;
        }
        if self.half_wheelbase_m >= self.half_bogie_spacing_m {
            return Err(InputError::new(
                "vehicle.half_wheelbase_m",
                self.half_wheelbase_m,
                format!(
                    "must be below vehicle.half_bogie_spacing_m = {} (bogies would overlap)",
                    self.half_bogie_spacing_m
                ),
            ));
        }
        if self.nose_from_axle_m >= 2.0 * self.half_wheelbase_m {
            return Err(InputError::new(
                "vehicle.nose_from_axle_m",
                self.nose_from_axle_m,
                format!(
                    "must be below the wheelbase {} m",
                    2.0 * self.half_wheelbase_m
                ),
            ));
        }
        Ok(())
    }

    /// Total mass of the locomotive (kg): car body, two bogies, four wheelsets, four motors.
    pub(crate) fn total_mass_kg(&self) -> f64 {
        self.carbody_mass_kg
            + 2.0 * self.bogie_mass_kg
            + 4.0 * (self.wheelset_mass_kg + self.motor_mass_kg)
    }

    /// Longitudinal position of wheelset `k` (0-based, 0 = leading) from the car body centre (m):
    /// `+l_c + l_w`, `+l_c - l_w`, `-l_c + l_w`, `-l_c - l_w`.
    pub(crate) fn wheelset_offset_m(&self, k: usize) -> f64 {
        let bogie = if k < 2 { 1.0 } else { -1.0 };
        let axle = if k % 2 == 0 { 1.0 } else { -1.0 };
        bogie * self.half_bogie_spacing_m + axle * self.half_wheelbase_m
    }

    /// Distance from the rearmost to the leading wheelset (m): `2 (l_c + l_w)`, the first of
    /// [`crate::vehicle::Vehicle::wheelset_positions_from_rear_m`], without building the vehicle.
    pub(crate) fn wheel_span_m(&self) -> f64 {
        self.wheelset_offset_m(0) - self.wheelset_offset_m(crate::vehicle::dofs::AXLES - 1)
    }

    /// Longitudinal position of bogie `j` (0 = front) from the car body centre (m): `+-l_c`.
    pub(crate) fn bogie_offset_m(&self, j: usize) -> f64 {
        if j == 0 {
            self.half_bogie_spacing_m
        } else {
            -self.half_bogie_spacing_m
        }
    }
}
