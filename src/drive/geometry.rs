//! Orientation of the line of action of the traction gear pair in the vehicle plane.

use crate::InputError;

/// Unit vector `n` of the line of action, along which the pinion pushes the gear.
///
/// The gear centre is at the axle; the pinion centre lies in direction
/// `e_c = (cos gamma, sin gamma)` (angle `gamma` of the line of centres, measured from the
/// forward x axis towards the upward z axis). With the gear rolling forward (clockwise seen with x to
/// the right and z up), the gear flank at the pitch point moves along the tangent
/// `t = (sin gamma, -cos gamma)`. The force of the driving pinion on the gear is inclined by the
/// pressure angle `alpha` from that tangent and pushes the gear away from the pinion:
///
/// `n = cos(alpha) t - sin(alpha) e_c`.
///
/// The force on the gear centre is `+F n`, on the pinion centre `-F n`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LineOfAction {
    /// x component of `n` (forward).
    pub nx: f64,
    /// z component of `n` (upward).
    pub nz: f64,
}

impl LineOfAction {
    /// Line of action for a line of centres at `line_of_centres_rad` and pressure angle
    /// `pressure_angle_rad` (working pressure angle of the pair).
    pub(crate) fn new(
        line_of_centres_rad: f64,
        pressure_angle_rad: f64,
    ) -> Result<Self, InputError> {
        if !line_of_centres_rad.is_finite() {
            return Err(InputError::new(
                "drive.line_of_centres_deg",
                line_of_centres_rad.to_degrees(),
                "must be finite",
            ));
        }
        InputError::check_range(
            "gear.pressure_angle_deg",
            pressure_angle_rad.to_degrees(),
            1.0,
            45.0,
        )?;
        let (sg, cg) = line_of_centres_rad.sin_cos();
        let (sa, ca) = pressure_angle_rad.sin_cos();
        Ok(Self {
            nx: ca * sg - sa * cg,
            nz: -ca * cg - sa * sg,
        })
    }

    /// Projection `u . n` of a planar vector `(x, z)` on the line of action.
    pub(crate) fn project(&self, x: f64, z: f64) -> f64 {
        x * self.nx + z * self.nz
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horizontal_line_of_centres_pushes_gear_down_and_away() {
        // Pinion ahead of the axle (gamma = 0), 20 deg: the gear flank at the pitch point moves
        // down, so the driving force points down and back (away from the pinion).
        let n = LineOfAction::new(0.0, 20f64.to_radians()).unwrap();
        assert!((n.nx + 20f64.to_radians().sin()).abs() < 1e-15);
        assert!((n.nz + 20f64.to_radians().cos()).abs() < 1e-15);
        assert!((n.nx.hypot(n.nz) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn n_is_a_unit_vector_inclined_by_the_pressure_angle_to_the_tangent() {
        for gamma_deg in [-170.0, -30.0, 0.0, 45.0, 90.0, 180.0] {
            let g = f64::to_radians(gamma_deg);
            let a = 20f64.to_radians();
            let n = LineOfAction::new(g, a).unwrap();
            let (tx, tz) = (g.sin(), -g.cos());
            assert!((n.nx.hypot(n.nz) - 1.0).abs() < 1e-14);
            assert!((n.project(tx, tz) - a.cos()).abs() < 1e-14);
            // Component along the line of centres pushes away from the pinion.
            assert!((n.project(g.cos(), g.sin()) + a.sin()).abs() < 1e-14);
        }
    }

    #[test]
    fn bad_angles_are_refused() {
        assert!(LineOfAction::new(f64::NAN, 0.3).is_err());
        assert!(LineOfAction::new(0.0, 0.0).is_err());
    }
}
