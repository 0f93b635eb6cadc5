//! The drive unit: parameters, inputs, and the equations of the rotor-pinion degree of freedom.

use serde::{Deserialize, Serialize};

use super::geometry::LineOfAction;
use super::mesh::{MeshState, mesh_force};
use crate::InputError;

/// Mesh stiffness as a function of the pinion angle, e.g. the TVMS table of [`crate::gear`].
pub trait MeshStiffness {
    /// Stiffness (N/m) at the pinion angle (rad, any real value; periodic over a revolution).
    fn stiffness_at(&self, pinion_angle_rad: f64) -> f64;
    /// Mean stiffness over a revolution (N/m), used for the mesh damping coefficient.
    fn mean_stiffness(&self) -> f64;
}

/// A constant mesh stiffness: the averaged-stiffness model, used in tests and linear analyses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ConstantStiffness(pub f64);

impl MeshStiffness for ConstantStiffness {
    fn stiffness_at(&self, _pinion_angle_rad: f64) -> f64 {
        self.0
    }
    fn mean_stiffness(&self) -> f64 {
        self.0
    }
}

/// The TVMS table of [`crate::gear`]: both measure the pinion angle positive in the driving
/// direction with the same origin (start of engagement of pinion tooth 0).
impl MeshStiffness for crate::gear::TvmsTable {
    #[inline]
    fn stiffness_at(&self, pinion_angle_rad: f64) -> f64 {
        self.stiffness(pinion_angle_rad)
    }
    fn mean_stiffness(&self) -> f64 {
        self.mean()
    }
}

/// Dynamic parameters of one drive unit (the gear pair itself is described in [`crate::gear`]).
///
/// Defaults are the reference drive of docs/model.md section 4 (representative values of the research
/// group's published models; the paper's own table is not available).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DriveParams {
    /// Rotor inertia including the pinion, `I_r` (kg m^2). Default 12.
    pub rotor_inertia_kgm2: f64,
    /// Inertia on the gear side used for the mesh damping, `I_g` (kg m^2): the wheelset spin inertia
    /// with the gear. Default 120.
    pub gear_side_inertia_kgm2: f64,
    /// Mesh damping ratio `zeta` in `c_m = 2 zeta sqrt(k_mean m_e)`. Default 0.07.
    pub mesh_damping_ratio: f64,
    /// Total backlash along the line of action, `2 b` (m). Default 0.1 mm.
    pub backlash_m: f64,
    /// Angle of the line of centres from the forward x axis towards the upward z axis (deg):
    /// 0 puts the pinion (motor) ahead of the axle, level with it. Default 0.
    pub line_of_centres_deg: f64,
}

impl Default for DriveParams {
    fn default() -> Self {
        Self {
            rotor_inertia_kgm2: 12.0,
            gear_side_inertia_kgm2: 120.0,
            mesh_damping_ratio: 0.07,
            backlash_m: 1.0e-4,
            line_of_centres_deg: 0.0,
        }
    }
}

impl DriveParams {
    /// Checks every field; the error names the field, the value and the limit.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_positive("drive.rotor_inertia_kgm2", self.rotor_inertia_kgm2)?;
        InputError::check_positive("drive.gear_side_inertia_kgm2", self.gear_side_inertia_kgm2)?;
        InputError::check_range(
            "drive.mesh_damping_ratio",
            self.mesh_damping_ratio,
            0.0,
            1.0,
        )?;
        InputError::check_range("drive.backlash_m", self.backlash_m, 0.0, 2.0e-3)?;
        InputError::check_range(
            "drive.line_of_centres_deg",
            self.line_of_centres_deg,
            -360.0,
            360.0,
        )?;
        Ok(())
    }
}

/// What the rest of the vehicle gives the drive unit at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DriveInputs {
    /// Motor air-gap torque on the rotor (N m), positive driving forward.
    pub motor_torque_nm: f64,
    /// Gear (wheelset) angle (rad), positive rolling forward.
    pub gear_angle_rad: f64,
    /// Gear (wheelset) spin speed (rad/s).
    pub gear_speed_rad_s: f64,
    /// Gear centre (axle) displacement x (m).
    pub gear_center_x_m: f64,
    /// Gear centre displacement z (m).
    pub gear_center_z_m: f64,
    /// Gear centre velocity x (m/s).
    pub gear_center_vx_m_s: f64,
    /// Gear centre velocity z (m/s).
    pub gear_center_vz_m_s: f64,
    /// Pinion centre (motor housing at the pinion) displacement x (m).
    pub pinion_center_x_m: f64,
    /// Pinion centre displacement z (m).
    pub pinion_center_z_m: f64,
    /// Pinion centre velocity x (m/s).
    pub pinion_center_vx_m_s: f64,
    /// Pinion centre velocity z (m/s).
    pub pinion_center_vz_m_s: f64,
}

impl DriveInputs {
    /// The inputs `dt` seconds later, with the positions advanced by their velocities and the
    /// rest held: how a co-simulation slave extrapolates its inputs inside a communication step.
    pub(crate) fn extrapolated(&self, dt: f64) -> Self {
        Self {
            gear_angle_rad: self.gear_angle_rad + self.gear_speed_rad_s * dt,
            gear_center_x_m: self.gear_center_x_m + self.gear_center_vx_m_s * dt,
            gear_center_z_m: self.gear_center_z_m + self.gear_center_vz_m_s * dt,
            pinion_center_x_m: self.pinion_center_x_m + self.pinion_center_vx_m_s * dt,
            pinion_center_z_m: self.pinion_center_z_m + self.pinion_center_vz_m_s * dt,
            ..*self
        }
    }
}

/// Time derivatives of the eleven inputs at a communication point (fmi2SetRealInputDerivatives
/// on GearTransmission), in the field order of [`DriveInputs`] (motor torque, gear angle, gear
/// speed, gear centre x, z, vx, vz, pinion centre x, z, vx, vz).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputRates {
    /// `d[i][k - 1]`: derivative of order k (1 or 2) of input i (0 when not given).
    pub d: [[f64; 2]; 11],
    /// Bit i: the first derivative of input i was given. A position input (gear angle, centre
    /// x or z) without one advances with its velocity input.
    pub first_given: u16,
}

impl InputRates {
    /// Whether any derivative is given.
    pub(crate) fn is_set(&self) -> bool {
        self.first_given != 0 || self.d.iter().any(|r| r[1] != 0.0)
    }
}

/// The position inputs and their velocity inputs, as indices into the field order.
const POSITION_VELOCITY: [(usize, usize); 5] = [(1, 2), (3, 5), (4, 6), (7, 9), (8, 10)];

impl DriveInputs {
    /// The fields in order (see [`InputRates`]).
    pub fn to_array(&self) -> [f64; 11] {
        [
            self.motor_torque_nm,
            self.gear_angle_rad,
            self.gear_speed_rad_s,
            self.gear_center_x_m,
            self.gear_center_z_m,
            self.gear_center_vx_m_s,
            self.gear_center_vz_m_s,
            self.pinion_center_x_m,
            self.pinion_center_z_m,
            self.pinion_center_vx_m_s,
            self.pinion_center_vz_m_s,
        ]
    }

    /// The inputs from their fields in order.
    pub(crate) fn from_array(x: [f64; 11]) -> Self {
        Self {
            motor_torque_nm: x[0],
            gear_angle_rad: x[1],
            gear_speed_rad_s: x[2],
            gear_center_x_m: x[3],
            gear_center_z_m: x[4],
            gear_center_vx_m_s: x[5],
            gear_center_vz_m_s: x[6],
            pinion_center_x_m: x[7],
            pinion_center_z_m: x[8],
            pinion_center_vx_m_s: x[9],
            pinion_center_vz_m_s: x[10],
        }
    }

    /// The inputs `dt` seconds later along their Taylor polynomials of degree 2,
    /// `x + x' dt + x'' dt^2 / 2`, with the derivatives `rates` (a position's first derivative,
    /// when not given, is its velocity input). With no rates this is [`Self::extrapolated`].
    pub(crate) fn extrapolated_with(&self, rates: &InputRates, dt: f64) -> Self {
        if !rates.is_set() {
            return self.extrapolated(dt);
        }
        let x = self.to_array();
        let mut first: [f64; 11] = std::array::from_fn(|i| rates.d[i][0]);
        for (p, v) in POSITION_VELOCITY {
            if rates.first_given & (1 << p) == 0 {
                first[p] = x[v];
            }
        }
        Self::from_array(std::array::from_fn(|i| {
            x[i] + first[i] * dt + 0.5 * rates.d[i][1] * dt * dt
        }))
    }
}

/// One drive unit with its mesh stiffness `K`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DriveUnit<K> {
    params: DriveParams,
    stiffness: K,
    base_radius_pinion_m: f64,
    base_radius_gear_m: f64,
    line_of_action: LineOfAction,
    damping_n_s_m: f64,
}

impl<K: MeshStiffness> DriveUnit<K> {
    /// A drive unit from its parameters, its mesh stiffness, the base radii `r_b1`, `r_b2` (m) and
    /// the working pressure angle (rad).
    ///
    /// The mesh damping is `c_m = 2 zeta sqrt(k_mean m_e)` with the equivalent mass
    /// `m_e = I_r I_g / (I_r r_b2^2 + I_g r_b1^2)` (docs/model.md section 4).
    pub fn new(
        params: DriveParams,
        stiffness: K,
        base_radius_pinion_m: f64,
        base_radius_gear_m: f64,
        pressure_angle_rad: f64,
    ) -> Result<Self, InputError> {
        params.validate()?;
        InputError::check_positive("gear.base_radius_pinion_m", base_radius_pinion_m)?;
        InputError::check_positive("gear.base_radius_gear_m", base_radius_gear_m)?;
        InputError::check_positive("gear.mean_mesh_stiffness_n_m", stiffness.mean_stiffness())?;
        let line_of_action =
            LineOfAction::new(params.line_of_centres_deg.to_radians(), pressure_angle_rad)?;
        let (ir, ig) = (params.rotor_inertia_kgm2, params.gear_side_inertia_kgm2);
        let equivalent_mass =
            ir * ig / (ir * base_radius_gear_m.powi(2) + ig * base_radius_pinion_m.powi(2));
        let damping_n_s_m =
            2.0 * params.mesh_damping_ratio * (stiffness.mean_stiffness() * equivalent_mass).sqrt();
        Ok(Self {
            params,
            stiffness,
            base_radius_pinion_m,
            base_radius_gear_m,
            line_of_action,
            damping_n_s_m,
        })
    }

    /// The parameters it was built with.
    pub(crate) fn params(&self) -> &DriveParams {
        &self.params
    }

    /// The mesh stiffness model.
    pub fn stiffness(&self) -> &K {
        &self.stiffness
    }

    /// Mesh damping coefficient `c_m` (N s/m).
    pub(crate) fn damping_n_s_m(&self) -> f64 {
        self.damping_n_s_m
    }

    /// Base radii `(r_b1, r_b2)` (m).
    pub fn base_radii_m(&self) -> (f64, f64) {
        (self.base_radius_pinion_m, self.base_radius_gear_m)
    }

    /// Line of action `n` in the vehicle plane.
    pub(crate) fn line_of_action(&self) -> LineOfAction {
        self.line_of_action
    }

    /// Speed ratio `r_b2 / r_b1` (= z2 / z1): pinion speed per gear speed.
    pub(crate) fn ratio(&self) -> f64 {
        self.base_radius_gear_m / self.base_radius_pinion_m
    }

    /// Half gap `b` of the backlash law (m).
    pub(crate) fn half_gap_m(&self) -> f64 {
        0.5 * self.params.backlash_m
    }

    /// The mesh at pinion angle `theta_p` and speed `omega_p` with the given inputs:
    /// `delta = r_b1 theta_p - r_b2 theta_g + (u_p - u_g) . n`, `F = k f(delta) + c_m delta'`.
    pub fn mesh(&self, theta_p: f64, omega_p: f64, inputs: &DriveInputs) -> MeshState {
        let n = self.line_of_action;
        let (rb1, rb2) = (self.base_radius_pinion_m, self.base_radius_gear_m);
        let centre_offset = n.project(
            inputs.pinion_center_x_m - inputs.gear_center_x_m,
            inputs.pinion_center_z_m - inputs.gear_center_z_m,
        );
        let centre_rate = n.project(
            inputs.pinion_center_vx_m_s - inputs.gear_center_vx_m_s,
            inputs.pinion_center_vz_m_s - inputs.gear_center_vz_m_s,
        );
        let dte = rb1 * theta_p - rb2 * inputs.gear_angle_rad + centre_offset;
        let dte_rate = rb1 * omega_p - rb2 * inputs.gear_speed_rad_s + centre_rate;
        let k = self.stiffness.stiffness_at(theta_p);
        let force = mesh_force(k, self.damping_n_s_m, dte, dte_rate, self.half_gap_m());
        MeshState {
            dte_m: dte,
            dte_rate_m_s: dte_rate,
            stiffness_n_m: k,
            force_n: force,
            gear_force_x_n: force * n.nx,
            gear_force_z_n: force * n.nz,
            gear_torque_nm: rb2 * force,
            pinion_force_x_n: -force * n.nx,
            pinion_force_z_n: -force * n.nz,
        }
    }

    /// Pinion angular acceleration `theta_p'' = (T_m - r_b1 F) / I_r` (rad/s^2).
    pub(crate) fn pinion_acceleration(&self, motor_torque_nm: f64, mesh: &MeshState) -> f64 {
        (motor_torque_nm - self.base_radius_pinion_m * mesh.force_n)
            / self.params.rotor_inertia_kgm2
    }

    /// Pinion angle at which the mesh statically carries the motor torque of `inputs`, with the mean
    /// stiffness: `delta_0 = +-b + T_m / (r_b1 k_mean)` (0 when there is no torque), solved for
    /// `theta_p`. Starting there avoids a backlash impact at the first step.
    pub(crate) fn static_pinion_angle(&self, inputs: &DriveInputs) -> f64 {
        let rb1 = self.base_radius_pinion_m;
        let torque = inputs.motor_torque_nm;
        let deflection = torque / (rb1 * self.stiffness.mean_stiffness());
        let delta0 = if torque > 0.0 {
            self.half_gap_m() + deflection
        } else if torque < 0.0 {
            -self.half_gap_m() + deflection
        } else {
            0.0
        };
        let n = self.line_of_action;
        let centre_offset = n.project(
            inputs.pinion_center_x_m - inputs.gear_center_x_m,
            inputs.pinion_center_z_m - inputs.gear_center_z_m,
        );
        (delta0 + self.base_radius_gear_m * inputs.gear_angle_rad - centre_offset) / rb1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference traction pair (docs/model.md section 3): m = 10 mm, z = 23/120, 20 deg.
    fn reference_unit(k: f64) -> DriveUnit<ConstantStiffness> {
        let a = 20f64.to_radians();
        let rb1 = 0.5 * 0.010 * 23.0 * a.cos();
        let rb2 = 0.5 * 0.010 * 120.0 * a.cos();
        DriveUnit::new(DriveParams::default(), ConstantStiffness(k), rb1, rb2, a).unwrap()
    }

    #[test]
    fn damping_follows_the_equivalent_mass_formula() {
        let unit = reference_unit(1.5e9);
        let (rb1, rb2) = unit.base_radii_m();
        let me = 12.0 * 120.0 / (12.0 * rb2 * rb2 + 120.0 * rb1 * rb1);
        let expected = 2.0 * 0.07 * (1.5e9 * me).sqrt();
        assert!((unit.damping_n_s_m() - expected).abs() < 1e-9 * expected);
        assert!((unit.ratio() - 120.0 / 23.0).abs() < 1e-12);
    }

    #[test]
    fn static_angle_balances_the_motor_torque() {
        let unit = reference_unit(1.5e9);
        let inputs = DriveInputs {
            motor_torque_nm: 5_000.0,
            gear_angle_rad: 0.7,
            pinion_center_x_m: 1e-3,
            gear_center_z_m: -2e-3,
            ..Default::default()
        };
        let theta = unit.static_pinion_angle(&inputs);
        let mesh = unit.mesh(theta, 0.0, &inputs);
        let (rb1, _) = unit.base_radii_m();
        assert!(
            (rb1 * mesh.force_n - 5_000.0).abs() < 1e-6,
            "{}",
            rb1 * mesh.force_n
        );
        assert!(unit.pinion_acceleration(5_000.0, &mesh).abs() < 1e-6);
    }

    #[test]
    fn forces_are_equal_and_opposite_and_torque_is_rb2_f() {
        let unit = reference_unit(1.2e9);
        let inputs = DriveInputs {
            gear_angle_rad: 0.1,
            gear_speed_rad_s: 44.4,
            ..Default::default()
        };
        // 1e-3 rad of pinion lead is 0.108 mm along the line of action: past the 0.05 mm half gap.
        let theta = unit.static_pinion_angle(&inputs) + 1e-3;
        let mesh = unit.mesh(theta, 44.4 * unit.ratio(), &inputs);
        assert!(mesh.force_n > 0.0);
        assert_eq!(mesh.gear_force_x_n, -mesh.pinion_force_x_n);
        assert_eq!(mesh.gear_force_z_n, -mesh.pinion_force_z_n);
        assert!(
            (mesh.gear_force_x_n.hypot(mesh.gear_force_z_n) - mesh.force_n).abs()
                < 1e-9 * mesh.force_n
        );
        let (_, rb2) = unit.base_radii_m();
        assert_eq!(mesh.gear_torque_nm, rb2 * mesh.force_n);
        // Rolling at the kinematic ratio: no DTE rate.
        assert!(mesh.dte_rate_m_s.abs() < 1e-12);
    }

    #[test]
    fn power_balance_of_the_ideal_mesh() {
        // Without centre motion the mesh is an ideal lever: power out of the pinion (r_b1 F w_p)
        // equals power into the wheelset (r_b2 F w_g) when rolling at the kinematic ratio.
        let unit = reference_unit(1.2e9);
        let wg = 40.0;
        let inputs = DriveInputs {
            gear_speed_rad_s: wg,
            ..Default::default()
        };
        let wp = wg * unit.ratio();
        let mesh = unit.mesh(1e-3, wp, &inputs);
        let (rb1, _) = unit.base_radii_m();
        let p_pinion = rb1 * mesh.force_n * wp;
        let p_gear = mesh.gear_torque_nm * wg;
        assert!((p_pinion - p_gear).abs() < 1e-9 * p_pinion.abs());
    }

    #[test]
    fn centre_motion_along_n_changes_the_dte() {
        let unit = reference_unit(1.2e9);
        let n = unit.line_of_action();
        let step = 1e-5;
        let base = DriveInputs::default();
        let moved = DriveInputs {
            pinion_center_x_m: step * n.nx,
            pinion_center_z_m: step * n.nz,
            ..base
        };
        let d0 = unit.mesh(0.0, 0.0, &base).dte_m;
        let d1 = unit.mesh(0.0, 0.0, &moved).dte_m;
        assert!((d1 - d0 - step).abs() < 1e-18);
        let gear_moved = DriveInputs {
            gear_center_x_m: step * n.nx,
            gear_center_z_m: step * n.nz,
            ..base
        };
        assert!((unit.mesh(0.0, 0.0, &gear_moved).dte_m - d0 + step).abs() < 1e-18);
    }

    #[test]
    fn extrapolation_advances_positions_only() {
        let i = DriveInputs {
            motor_torque_nm: 3.0,
            gear_angle_rad: 1.0,
            gear_speed_rad_s: 2.0,
            gear_center_z_m: 0.5,
            gear_center_vz_m_s: -1.0,
            ..Default::default()
        };
        let e = i.extrapolated(0.25);
        assert_eq!(e.gear_angle_rad, 1.5);
        assert_eq!(e.gear_center_z_m, 0.25);
        assert_eq!(e.motor_torque_nm, 3.0);
        assert_eq!(e.gear_speed_rad_s, 2.0);
    }

    #[test]
    fn bad_parameters_name_the_field() {
        let p = DriveParams {
            rotor_inertia_kgm2: -1.0,
            ..Default::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.field, "drive.rotor_inertia_kgm2");
        let p = DriveParams {
            backlash_m: f64::INFINITY,
            ..Default::default()
        };
        assert_eq!(p.validate().unwrap_err().field, "drive.backlash_m");
    }
}
