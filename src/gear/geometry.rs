//! Involute spur gear pair geometry: radii, centre distance, base pitch, contact ratio, the path of
//! contact along the line of action, and the validation of the input parameters.
//!
//! Standard (zero profile shift) teeth cut by a rack with addendum ha* m, dedendum hf* m and tip
//! radius rho_f* m. Formulas: r = m z / 2, r_b = r cos(alpha0), r_a = r + ha* m, r_f = r - hf* m,
//! a = m (z1 + z2) / 2, p_b = pi m cos(alpha0), and the closed-form contact ratio
//! eps = [sqrt(ra1^2 - rb1^2) + sqrt(ra2^2 - rb2^2) - a sin(alpha0)] / (pi m cos(alpha0))
//! (ISO 21771 / any gear text, e.g. Niemann & Winter, Maschinenelemente II).

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Minimum rim under the root circle, in units of the whole tooth depth (ha* + hf*) m: the bore
/// radius may be at most r_f - 1.2 (ha* + hf*) m. 1.2 is AGMA 2001's backup ratio below which the rim
/// itself deflects; the solid-blank fillet-foundation fit of Sainsot et al. does not hold there.
pub(crate) const MIN_RIM_PER_TOOTH_DEPTH: f64 = 1.2;

/// Parameters of the pinion–gear pair. Defaults are the reference traction gear of docs/model.md section 3
/// (representative values; the paper's own parameter table is not available).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GearPairParams {
    /// Teeth of the pinion (motor side) z1 \[-\]. Reference 23.
    pub pinion_teeth: u32,
    /// Teeth of the gear (axle side) z2 \[-\]. Reference 120.
    pub gear_teeth: u32,
    /// Module m \[mm\]. Reference 10.
    pub module_mm: f64,
    /// Pressure angle alpha0 \[deg\]. Reference 20.
    pub pressure_angle_deg: f64,
    /// Addendum coefficient ha* \[-\] (addendum = ha* m). Reference 1.0.
    pub addendum_coeff: f64,
    /// Dedendum coefficient hf* \[-\] (dedendum = hf* m), must equal ha* + c*. Reference 1.25.
    pub dedendum_coeff: f64,
    /// Tip clearance coefficient c* \[-\]. Reference 0.25.
    pub clearance_coeff: f64,
    /// Root fillet radius coefficient rho_f* \[-\] (cutter tip radius rho_f* m). Reference 0.38.
    pub fillet_radius_coeff: f64,
    /// Face width L \[mm\]. Reference 125.
    pub face_width_mm: f64,
    /// Young's modulus E \[GPa\] (both wheels). Reference 206.
    pub youngs_modulus_gpa: f64,
    /// Poisson's ratio nu \[-\]. Reference 0.3.
    pub poisson_ratio: f64,
    /// Bore (hub) radius of the pinion \[mm\]. Reference 45.
    pub pinion_bore_radius_mm: f64,
    /// Bore (hub) radius of the gear \[mm\]. Reference 110.
    pub gear_bore_radius_mm: f64,
}

impl Default for GearPairParams {
    fn default() -> Self {
        Self {
            pinion_teeth: 23,
            gear_teeth: 120,
            module_mm: 10.0,
            pressure_angle_deg: 20.0,
            addendum_coeff: 1.0,
            dedendum_coeff: 1.25,
            clearance_coeff: 0.25,
            fillet_radius_coeff: 0.38,
            face_width_mm: 125.0,
            youngs_modulus_gpa: 206.0,
            poisson_ratio: 0.3,
            pinion_bore_radius_mm: 45.0,
            gear_bore_radius_mm: 110.0,
        }
    }
}

/// Involute function inv(a) = tan a - a.
pub(crate) fn involute(angle_rad: f64) -> f64 {
    angle_rad.tan() - angle_rad
}

/// Half tooth angle theta_f at the root circle, to the points where the fillets meet it.
///
/// The generating rack's tip carries a flat land of width
/// w = pi m / 2 - 2 hf* m tan(a) - 2 rho_f* m tan(pi/4 - a/2) (tip line width minus the two tip
/// rounds, each tangent to flank and tip line); rolling on the pitch circle it cuts the bottom of the
/// tooth space over the angle w / r. The tooth foot spans the rest of the angular pitch:
/// theta_f = pi / z - w / (2 r). With a full round rack tip (w = 0) the fillets of neighbouring
/// teeth meet mid-space and theta_f = pi / z.
fn root_half_angle(p: &GearPairParams, z: f64, r: f64) -> f64 {
    let m = p.module_mm * 1e-3;
    let a = p.pressure_angle_deg.to_radians();
    let land = PI * m / 2.0
        - 2.0 * p.dedendum_coeff * m * a.tan()
        - 2.0 * p.fillet_radius_coeff * m * (PI / 4.0 - a / 2.0).tan();
    PI / z - land.max(0.0) / (2.0 * r)
}

/// Derived geometry of one wheel (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelGeometry {
    /// Number of teeth z.
    pub teeth: u32,
    /// Pitch radius r = m z / 2 \[m\].
    pub pitch_radius_m: f64,
    /// Base radius r_b = r cos(alpha0) \[m\].
    pub base_radius_m: f64,
    /// Tip radius r_a = r + ha* m \[m\].
    pub tip_radius_m: f64,
    /// Root radius r_f = r - hf* m \[m\].
    pub root_radius_m: f64,
    /// Bore radius r_int \[m\].
    pub bore_radius_m: f64,
    /// Base half tooth angle alpha2 = pi/(2z) + inv(alpha0) \[rad\].
    pub base_half_angle_rad: f64,
    /// Half tooth angle at the root circle theta_f \[rad\] (Sainsot's theta_f): pi/z minus half the angle cut by the rack tip land.
    pub root_half_angle_rad: f64,
    /// Half tooth thickness at the tip, measured from the tooth centre line \[m\].
    pub tip_half_thickness_m: f64,
    /// Distance along the line of action from this wheel's base tangent point to its involute form
    /// point (where the rack-generated involute starts above the fillet) \[m\].
    pub form_roll_length_m: f64,
}

impl WheelGeometry {
    fn new(p: &GearPairParams, teeth: u32, bore_mm: f64) -> Self {
        let m = p.module_mm * 1e-3;
        let alpha = p.pressure_angle_deg.to_radians();
        let z = f64::from(teeth);
        let r = 0.5 * m * z;
        let rb = r * alpha.cos();
        let ra = r + p.addendum_coeff * m;
        let rf = r - p.dedendum_coeff * m;
        let alpha2 = PI / (2.0 * z) + involute(alpha);
        let root_half_angle_rad = root_half_angle(p, z, r);
        let tip_pressure = (rb / ra).clamp(-1.0, 1.0).acos();
        let tip_half_angle = alpha2 - involute(tip_pressure);
        // Straight-flank depth of the rack below the pitch line: hf* - rho* (1 - sin alpha0).
        let rack_flank = (p.dedendum_coeff - p.fillet_radius_coeff * (1.0 - alpha.sin())) * m;
        Self {
            teeth,
            pitch_radius_m: r,
            base_radius_m: rb,
            tip_radius_m: ra,
            root_radius_m: rf,
            bore_radius_m: bore_mm * 1e-3,
            base_half_angle_rad: alpha2,
            root_half_angle_rad,
            tip_half_thickness_m: ra * tip_half_angle.sin(),
            form_roll_length_m: r * alpha.sin() - rack_flank / alpha.sin(),
        }
    }

    /// Roll length of the tip, sqrt(r_a^2 - r_b^2) \[m\].
    pub(crate) fn tip_roll_length_m(&self) -> f64 {
        (self.tip_radius_m.powi(2) - self.base_radius_m.powi(2)).sqrt()
    }
}

/// A stretch of the path of contact, measured from the start of a tooth pair's engagement \[m\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct PathSpan {
    /// Start \[m\].
    pub start_m: f64,
    /// End \[m\].
    pub end_m: f64,
}

/// Where one tooth pair shares the load (double contact) or carries it alone (single contact),
/// as distances along the line of action from the pair's start of engagement (1 <= eps < 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct ContactZones {
    /// Double contact at entry, with the preceding pair: [0, (eps - 1) p_b).
    pub entry_double: PathSpan,
    /// Single contact: [(eps - 1) p_b, p_b).
    pub single: PathSpan,
    /// Double contact at exit, with the following pair: [p_b, eps p_b).
    pub exit_double: PathSpan,
}

/// Geometry of the meshing pair in SI units, validated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PairGeometry {
    /// The pinion (the wheel that may carry the crack).
    pub pinion: WheelGeometry,
    /// The gear.
    pub gear: WheelGeometry,
    /// Module \[m\].
    pub module_m: f64,
    /// Pressure angle \[rad\].
    pub pressure_angle_rad: f64,
    /// Centre distance a = m (z1 + z2)/2 \[m\].
    pub centre_distance_m: f64,
    /// Base pitch p_b = pi m cos(alpha0) \[m\].
    pub base_pitch_m: f64,
    /// Transverse contact ratio eps (closed form, see the module docs).
    pub contact_ratio: f64,
    /// Distance from the pinion's base tangent point T1 to the start of contact A (where the gear
    /// tip meets the pinion flank) \[m\]: a sin(alpha0) - sqrt(ra2^2 - rb2^2).
    pub path_start_m: f64,
    /// Length of the path of contact A..E, eps p_b \[m\].
    pub path_length_m: f64,
    /// Face width L \[m\].
    pub face_width_m: f64,
    /// Young's modulus \[Pa\].
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio \[-\].
    pub poisson_ratio: f64,
}

fn check_teeth(field: &str, teeth: u32, p: &GearPairParams) -> Result<(), InputError> {
    let alpha = p.pressure_angle_deg.to_radians();
    let flank = p.dedendum_coeff - p.fillet_radius_coeff * (1.0 - alpha.sin());
    let z_min = 2.0 * flank / alpha.sin().powi(2);
    if f64::from(teeth) < z_min {
        return Err(InputError::new(
            field,
            teeth,
            format!(
                "must be >= {z_min:.2} at {} deg (2 (hf* - rho_f* (1 - sin a)) / sin^2 a): \
                 fewer teeth are undercut by the generating rack",
                p.pressure_angle_deg
            ),
        ));
    }
    Ok(())
}

fn check_coefficients(p: &GearPairParams) -> Result<(), InputError> {
    for (field, v) in [
        ("gear.module_mm", p.module_mm),
        ("gear.addendum_coeff", p.addendum_coeff),
        ("gear.dedendum_coeff", p.dedendum_coeff),
        ("gear.face_width_mm", p.face_width_mm),
        ("gear.youngs_modulus_gpa", p.youngs_modulus_gpa),
        ("gear.pinion_bore_radius_mm", p.pinion_bore_radius_mm),
        ("gear.gear_bore_radius_mm", p.gear_bore_radius_mm),
    ] {
        InputError::check_positive(field, v)?;
    }
    InputError::check_non_negative("gear.clearance_coeff", p.clearance_coeff)?;
    InputError::check_non_negative("gear.fillet_radius_coeff", p.fillet_radius_coeff)?;
    let a = p.pressure_angle_deg;
    if !(a.is_finite() && a > 0.0 && a < 45.0) {
        return Err(InputError::new(
            "gear.pressure_angle_deg",
            a,
            "must be within (0, 45) deg",
        ));
    }
    let nu = p.poisson_ratio;
    if !(nu.is_finite() && (0.0..0.5).contains(&nu)) {
        return Err(InputError::new(
            "gear.poisson_ratio",
            nu,
            "must be within [0, 0.5)",
        ));
    }
    let hf = p.addendum_coeff + p.clearance_coeff;
    if (p.dedendum_coeff - hf).abs() > 1e-9 {
        return Err(InputError::new(
            "gear.dedendum_coeff",
            p.dedendum_coeff,
            format!("must equal addendum_coeff + clearance_coeff = {hf}"),
        ));
    }
    let rho_max = p.clearance_coeff / (1.0 - a.to_radians().sin());
    // 0.001 of slack: this limit is usually quoted rounded (0.38 for c* = 0.25 at 20 deg, exactly
    // 0.37995).
    if p.fillet_radius_coeff > rho_max + 1e-3 {
        return Err(InputError::new(
            "gear.fillet_radius_coeff",
            p.fillet_radius_coeff,
            format!(
                "must be <= c* / (1 - sin a) = {rho_max:.4} (full round rack tip, +0.001 rounding)"
            ),
        ));
    }
    Ok(())
}

fn check_wheel(name: &str, w: &WheelGeometry, p: &GearPairParams) -> Result<(), InputError> {
    if w.tip_half_thickness_m <= 0.0 {
        return Err(InputError::new(
            format!("gear.{name}_teeth"),
            w.teeth,
            format!(
                "tooth is pointed (tip thickness {:.3} mm <= 0): use more teeth or a smaller addendum_coeff",
                2e3 * w.tip_half_thickness_m
            ),
        ));
    }
    let depth = (p.addendum_coeff + p.dedendum_coeff) * p.module_mm * 1e-3;
    let max_bore = w.root_radius_m - MIN_RIM_PER_TOOTH_DEPTH * depth;
    if w.bore_radius_m > max_bore {
        return Err(InputError::new(
            format!("gear.{name}_bore_radius_mm"),
            w.bore_radius_m * 1e3,
            format!(
                "must be <= {:.3} mm (root radius {:.3} mm minus a minimum rim of {MIN_RIM_PER_TOOTH_DEPTH} tooth depths)",
                max_bore * 1e3,
                w.root_radius_m * 1e3
            ),
        ));
    }
    Ok(())
}

impl PairGeometry {
    /// Validates `p` and derives the pair geometry.
    ///
    /// Refused (with field, value and limit): non-finite or non-positive sizes, a pressure angle
    /// outside (0, 45) deg, Poisson's ratio outside [0, 0.5), hf* != ha* + c*, a fillet radius larger
    /// than c*/(1 - sin a) (the cutter's tip round would cut the working flank), teeth fewer than the rack undercut limit
    /// 2 (hf* - rho_f* (1 - sin a)) / sin^2 a, a pointed tip, a bore larger than the root radius minus
    /// [`MIN_RIM_PER_TOOTH_DEPTH`] tooth depths, contact below a wheel's involute form point (fillet
    /// interference), and a contact ratio outside [1, 2).
    pub fn new(p: &GearPairParams) -> Result<Self, InputError> {
        check_coefficients(p)?;
        check_teeth("gear.pinion_teeth", p.pinion_teeth, p)?;
        check_teeth("gear.gear_teeth", p.gear_teeth, p)?;
        let pinion = WheelGeometry::new(p, p.pinion_teeth, p.pinion_bore_radius_mm);
        let gear = WheelGeometry::new(p, p.gear_teeth, p.gear_bore_radius_mm);
        check_wheel("pinion", &pinion, p)?;
        check_wheel("gear", &gear, p)?;
        let m = p.module_mm * 1e-3;
        let alpha = p.pressure_angle_deg.to_radians();
        let centre_distance_m = 0.5 * m * f64::from(p.pinion_teeth + p.gear_teeth);
        let line = centre_distance_m * alpha.sin();
        let base_pitch_m = PI * m * alpha.cos();
        let path_start_m = line - gear.tip_roll_length_m();
        let path_length_m = pinion.tip_roll_length_m() + gear.tip_roll_length_m() - line;
        let geometry = Self {
            pinion,
            gear,
            module_m: m,
            pressure_angle_rad: alpha,
            centre_distance_m,
            base_pitch_m,
            contact_ratio: path_length_m / base_pitch_m,
            path_start_m,
            path_length_m,
            face_width_m: p.face_width_mm * 1e-3,
            youngs_modulus_pa: p.youngs_modulus_gpa * 1e9,
            poisson_ratio: p.poisson_ratio,
        };
        geometry.check_path()?;
        Ok(geometry)
    }

    fn check_path(&self) -> Result<(), InputError> {
        let eps = self.contact_ratio;
        if !(1.0..2.0).contains(&eps) {
            return Err(InputError::new(
                "gear.contact_ratio",
                format!("{eps:.4}"),
                "must be within [1, 2) (below 1 the mesh loses contact; 2 or more is a \
                 high-contact-ratio pair this model does not cover): change teeth or addendum_coeff",
            ));
        }
        if self.path_start_m < self.pinion.form_roll_length_m {
            return Err(InputError::new(
                "gear.gear_teeth",
                self.gear.teeth,
                "the gear tip meets the pinion below its involute form point (fillet interference)",
            ));
        }
        let gear_exit = self.line_of_action_m() - self.path_end_m();
        if gear_exit < self.gear.form_roll_length_m {
            return Err(InputError::new(
                "gear.pinion_teeth",
                self.pinion.teeth,
                "the pinion tip meets the gear below its involute form point (fillet interference)",
            ));
        }
        Ok(())
    }

    /// Length of the line of action between the base tangent points, a sin(alpha0) \[m\].
    pub(crate) fn line_of_action_m(&self) -> f64 {
        self.centre_distance_m * self.pressure_angle_rad.sin()
    }

    /// Distance from T1 to the end of contact E (pinion tip) \[m\].
    pub(crate) fn path_end_m(&self) -> f64 {
        self.path_start_m + self.path_length_m
    }

    /// Single and double contact zones of one tooth pair along the path of contact.
    pub(crate) fn contact_zones(&self) -> ContactZones {
        let (pb, len) = (self.base_pitch_m, self.path_length_m);
        ContactZones {
            entry_double: PathSpan {
                start_m: 0.0,
                end_m: len - pb,
            },
            single: PathSpan {
                start_m: len - pb,
                end_m: pb,
            },
            exit_double: PathSpan {
                start_m: pb,
                end_m: len,
            },
        }
    }

    /// Load angle alpha1 of the pinion tooth (angle between the contact force and the normal to
    /// the tooth centre line) for contact at distance `d_m` from the start of its engagement:
    /// alpha1 = (path_start + d) / r_b1 - alpha2 (roll angle minus base half angle).
    pub(crate) fn pinion_load_angle(&self, d_m: f64) -> f64 {
        (self.path_start_m + d_m) / self.pinion.base_radius_m - self.pinion.base_half_angle_rad
    }

    /// Load angle alpha1 of the gear tooth meshing with it at the same contact point.
    pub(crate) fn gear_load_angle(&self, d_m: f64) -> f64 {
        (self.line_of_action_m() - self.path_start_m - d_m) / self.gear.base_radius_m
            - self.gear.base_half_angle_rad
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Independent closed-form contact ratio (see module docs), from the raw parameters.
    fn closed_form_eps(z1: f64, z2: f64, m: f64, alpha_deg: f64, ha: f64) -> f64 {
        let a0 = alpha_deg.to_radians();
        let (r1, r2) = (m * z1 / 2.0, m * z2 / 2.0);
        let (rb1, rb2) = (r1 * a0.cos(), r2 * a0.cos());
        let (ra1, ra2) = (r1 + ha * m, r2 + ha * m);
        let a = r1 + r2;
        ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - a * a0.sin())
            / (PI * m * a0.cos())
    }

    #[test]
    fn reference_gear_centre_distance_and_contact_ratio() {
        // docs/model.md section 3: centre distance 715 mm, contact ratio about 1.73.
        let g = PairGeometry::new(&GearPairParams::default()).unwrap();
        assert!((g.centre_distance_m - 0.715).abs() < 1e-12);
        let eps = closed_form_eps(23.0, 120.0, 10.0, 20.0, 1.0);
        assert!((g.contact_ratio - eps).abs() < 1e-12);
        assert!((g.contact_ratio - 1.73).abs() < 0.01, "{}", g.contact_ratio);
        let zones = g.contact_zones();
        assert!(zones.single.end_m > zones.single.start_m);
    }

    #[test]
    fn root_below_base_for_pinion_above_for_gear() {
        // r_f < r_b iff z < 2 hf* / (1 - cos a) = 41.4 at 20 deg, 1.25 dedendum.
        let g = PairGeometry::new(&GearPairParams::default()).unwrap();
        assert!(g.pinion.root_radius_m < g.pinion.base_radius_m);
        assert!(g.gear.root_radius_m > g.gear.base_radius_m);
    }
}
