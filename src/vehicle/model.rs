//! Equations of motion of the locomotive bodies: `M q'' = Q_suspension(q, q') + Q_gravity +
//! Q_external`, with a diagonal mass matrix (every coordinate is a centre-of-gravity translation or a
//! rotation about it).
//!
//! External loads (from the track contact and the drive units):
//! - wheel-rail normal force `P` up on the wheelset centre, creep force `F_c` forward at the contact
//!   point `(0, -R)`: `m_w x'' += F_c`, `J_w phi'' += -R F_c`;
//! - mesh force `+F n` at the gear centre (wheelset) and `-F n` at the pinion centre (motor
//!   housing), gear torque `r_b2 F` on the wheelset spin: `J_w phi'' = r_b2 F - R F_c`;
//! - the stator reaction `-T_m` on the motor housing pitch (the pinion turns counter-clockwise,
//!   i.e. in the +pitch sense, when the wheel rolls forward, so the motor torque on the rotor is
//!   `+T_m` in pitch coordinates and its reaction `-T_m`);
//! - the train behind as a longitudinal force at the rear coupler of the car body.

use serde::{Deserialize, Serialize};

use super::dofs::{self, AXLES, BODY_DOFS, BOGIES, CARBODY, ROT, X, Z};
use super::kinematics::BodyPoint;
use super::params::{GRAVITY_M_S2, VehicleParams};
use super::suspension::{Connection, SLOTS, SuspensionSlots};
use crate::InputError;
use crate::drive::{DriveInputs, MeshState};

/// Orientation of the four traction motors and the gear centre distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorLayout {
    /// Angle of the line of centres (axle to pinion) of each drive from the forward x axis toward
    /// the upward z axis (rad); must equal the drive's `line_of_centres_deg`.
    pub line_of_centres_rad: [f64; AXLES],
    /// Gear centre distance `a = m (z1 + z2) / 2` (m): pinion centre from the axle.
    pub centre_distance_m: f64,
}

impl Default for MotorLayout {
    /// Motors inboard (toward the bogie centre): drives 1 and 3 have the pinion behind the axle
    /// (180 deg), drives 2 and 4 ahead (0 deg); reference centre distance 0.715 m.
    fn default() -> Self {
        let back = std::f64::consts::PI;
        Self {
            line_of_centres_rad: [back, 0.0, back, 0.0],
            centre_distance_m: 0.715,
        }
    }
}

/// Wheel-rail forces on one wheelset (both wheels together).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelRailLoad {
    /// Normal force of the rails on the wheelset, up (N).
    pub normal_n: f64,
    /// Longitudinal creep force of the rails on the wheelset at the contact, forward (N).
    pub creep_n: f64,
}

/// What one drive unit applies to the vehicle bodies (the inputs of the LocomotiveTrack FMU).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DriveLoads {
    /// Mesh force on the gear centre (wheelset), x (N): `F n_x`.
    pub gear_force_x_n: f64,
    /// Mesh force on the gear centre (wheelset), z (N): `F n_z`.
    pub gear_force_z_n: f64,
    /// Torque on the wheelset in its rolling direction (N m): `r_b2 F`.
    pub gear_torque_nm: f64,
    /// Mesh force on the pinion centre (motor housing), x (N): `-F n_x`.
    pub pinion_force_x_n: f64,
    /// Mesh force on the pinion centre (motor housing), z (N): `-F n_z`.
    pub pinion_force_z_n: f64,
    /// Motor air-gap torque on the rotor (N m); its reaction `-T_m` acts on the housing pitch.
    pub motor_torque_nm: f64,
}

impl DriveLoads {
    /// The loads of a drive from its mesh state and motor torque.
    pub(crate) fn from_mesh(mesh: &MeshState, motor_torque_nm: f64) -> Self {
        Self {
            gear_force_x_n: mesh.gear_force_x_n,
            gear_force_z_n: mesh.gear_force_z_n,
            gear_torque_nm: mesh.gear_torque_nm,
            pinion_force_x_n: mesh.pinion_force_x_n,
            pinion_force_z_n: mesh.pinion_force_z_n,
            motor_torque_nm,
        }
    }
}

/// All external loads on the vehicle bodies at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct VehicleLoads {
    /// Wheel-rail forces per wheelset.
    pub wheel_rail: [WheelRailLoad; AXLES],
    /// Drive loads per drive.
    pub drives: [DriveLoads; AXLES],
    /// Force of the trailing train on the car body at the coupler, forward (N); a train being
    /// hauled gives a negative value.
    pub coupler_force_n: f64,
}

/// The locomotive bodies: geometry, masses, suspension connections.
#[derive(Debug, Clone)]
pub struct Vehicle {
    params: VehicleParams,
    layout: MotorLayout,
    mass: [f64; BODY_DOFS],
    connections: Vec<Connection>,
    /// `connections` laid out for the force loop (built once).
    suspension: SuspensionSlots,
    /// Weight of each body coordinate (N; zero but for the vertical ones), padded to the loop's
    /// arrays.
    gravity_slots: [f64; SLOTS],
    pinion_point: [BodyPoint; AXLES],
    coupler_point: BodyPoint,
}

impl Vehicle {
    /// Builds the bodies and connections from the parameters and the motor layout.
    pub(crate) fn new(params: VehicleParams, layout: MotorLayout) -> Result<Self, InputError> {
        params.validate()?;
        InputError::check_positive("gear.centre_distance_m", layout.centre_distance_m)?;
        if layout.centre_distance_m >= params.nose_from_axle_m {
            return Err(InputError::new(
                "vehicle.nose_from_axle_m",
                params.nose_from_axle_m,
                format!(
                    "must exceed the gear centre distance {} m",
                    layout.centre_distance_m
                ),
            ));
        }
        for (k, g) in layout.line_of_centres_rad.iter().enumerate() {
            if !g.is_finite() {
                return Err(InputError::new(
                    format!("drives[{}].line_of_centres_deg", k + 1),
                    g.to_degrees(),
                    "must be finite",
                ));
            }
        }
        let mass = Self::mass_vector(&params);
        let mut gravity = [0.0; BODY_DOFS];
        // Every body starts at a multiple of 3, so `i % 3 == Z` picks the vertical coordinates.
        for (i, g) in gravity.iter_mut().enumerate() {
            if i % 3 == Z {
                *g = -mass[i] * GRAVITY_M_S2;
            }
        }
        let connections = Self::build_connections(&params, &layout);
        let suspension = SuspensionSlots::new(&connections);
        let mut gravity_slots = [0.0; SLOTS];
        gravity_slots[..BODY_DOFS].copy_from_slice(&gravity);
        let pinion_point = std::array::from_fn(|k| {
            let (s, c) = layout.line_of_centres_rad[k].sin_cos();
            let r = layout.centre_distance_m - params.motor_cg_from_axle_m;
            BodyPoint::on_pitching(dofs::motor(k), r * c, r * s)
        });
        let coupler_point = BodyPoint::on_pitching(
            CARBODY,
            -params.coupler_behind_cg_m,
            params.coupler_height_m - params.carbody_cg_height_m,
        );
        Ok(Self {
            params,
            layout,
            mass,
            connections,
            suspension,
            gravity_slots,
            pinion_point,
            coupler_point,
        })
    }

    fn mass_vector(p: &VehicleParams) -> [f64; BODY_DOFS] {
        let mut m = [0.0; BODY_DOFS];
        let mut set = |base: usize, mass: f64, rot: f64| {
            m[base + X] = mass;
            m[base + Z] = mass;
            m[base + ROT] = rot;
        };
        set(CARBODY, p.carbody_mass_kg, p.carbody_pitch_inertia_kgm2);
        for j in 0..BOGIES {
            set(dofs::bogie(j), p.bogie_mass_kg, p.bogie_pitch_inertia_kgm2);
        }
        for k in 0..AXLES {
            set(
                dofs::wheelset(k),
                p.wheelset_mass_kg,
                p.wheelset_spin_inertia_kgm2,
            );
            set(dofs::motor(k), p.motor_mass_kg, p.motor_pitch_inertia_kgm2);
        }
        m
    }

    /// Primary and secondary suspensions, traction rods, motor bearings and noses.
    fn build_connections(p: &VehicleParams, layout: &MotorLayout) -> Vec<Connection> {
        let mut list = Vec::new();
        let axle_below_bogie = p.wheel_radius_m - p.bogie_cg_height_m;
        for k in 0..AXLES {
            let j = dofs::bogie_of(k);
            let rx_in_bogie = p.wheelset_offset_m(k) - p.bogie_offset_m(j);
            let wheelset = BodyPoint::wheelset_centre(dofs::wheelset(k));
            // Primary suspension and axle box positioning, at the axle centre height.
            list.push(Connection {
                a: wheelset,
                b: BodyPoint::on_pitching(dofs::bogie(j), rx_in_bogie, axle_below_bogie),
                kx: p.primary_longitudinal_stiffness_n_m,
                cx: p.primary_longitudinal_damping_n_s_m,
                kz: p.primary_vertical_stiffness_n_m,
                cz: p.primary_vertical_damping_n_s_m,
            });
            // Motor: suspension bearings at the axle centre, nose link to the frame.
            let (s, c) = layout.line_of_centres_rad[k].sin_cos();
            let d_cg = p.motor_cg_from_axle_m;
            list.push(Connection {
                a: BodyPoint::on_pitching(dofs::motor(k), -d_cg * c, -d_cg * s),
                b: wheelset,
                kx: p.bearing_stiffness_n_m,
                cx: p.bearing_damping_n_s_m,
                kz: p.bearing_stiffness_n_m,
                cz: p.bearing_damping_n_s_m,
            });
            let d_n = p.nose_from_axle_m;
            list.push(Connection {
                a: BodyPoint::on_pitching(dofs::motor(k), (d_n - d_cg) * c, (d_n - d_cg) * s),
                b: BodyPoint::on_pitching(
                    dofs::bogie(j),
                    rx_in_bogie + d_n * c,
                    axle_below_bogie + d_n * s,
                ),
                kx: 0.0,
                cx: 0.0,
                kz: p.nose_stiffness_n_m,
                cz: p.nose_damping_n_s_m,
            });
        }
        for j in 0..BOGIES {
            let rx = p.bogie_offset_m(j);
            // Secondary vertical suspension at the bogie centre (its height does not matter for a
            // vertical spring in the small-rotation kinematics).
            list.push(Connection {
                a: BodyPoint::on_pitching(CARBODY, rx, 0.0),
                b: BodyPoint::on_pitching(dofs::bogie(j), 0.0, 0.0),
                kx: 0.0,
                cx: 0.0,
                kz: p.secondary_vertical_stiffness_n_m,
                cz: p.secondary_vertical_damping_n_s_m,
            });
            // Traction rod at its height: this lever arm makes traction transfer load.
            list.push(Connection {
                a: BodyPoint::on_pitching(
                    CARBODY,
                    rx,
                    p.traction_rod_height_m - p.carbody_cg_height_m,
                ),
                b: BodyPoint::on_pitching(
                    dofs::bogie(j),
                    0.0,
                    p.traction_rod_height_m - p.bogie_cg_height_m,
                ),
                kx: p.secondary_longitudinal_stiffness_n_m,
                cx: p.secondary_longitudinal_damping_n_s_m,
                kz: 0.0,
                cz: 0.0,
            });
        }
        list
    }

    /// The parameters.
    pub(crate) fn params(&self) -> &VehicleParams {
        &self.params
    }

    /// The motor layout.
    pub fn layout(&self) -> &MotorLayout {
        &self.layout
    }

    /// Mass or inertia of each body coordinate (kg or kg m^2).
    pub(crate) fn masses(&self) -> &[f64; BODY_DOFS] {
        &self.mass
    }

    /// The suspension connections.
    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }

    /// Generalised forces of suspension and gravity only, written (not added) into `f`.
    ///
    /// The connections' loop runs on padded copies of the coordinates ([`SuspensionSlots`]):
    /// the same sums as adding each [`Connection`] in turn, without branches or bounds checks.
    pub(crate) fn internal_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) {
        let (mut u_slots, mut v_slots) = ([0.0; SLOTS], [0.0; SLOTS]);
        u_slots[..BODY_DOFS].copy_from_slice(&u[..BODY_DOFS]);
        v_slots[..BODY_DOFS].copy_from_slice(&v[..BODY_DOFS]);
        let mut f_slots = self.gravity_slots;
        self.suspension.add_forces(&u_slots, &v_slots, &mut f_slots);
        f[..BODY_DOFS].copy_from_slice(&f_slots[..BODY_DOFS]);
    }

    /// Adds the generalised forces of the external loads to `f`.
    pub(crate) fn add_external_forces(&self, loads: &VehicleLoads, f: &mut [f64]) {
        let radius = self.params.wheel_radius_m;
        for k in 0..AXLES {
            let w = dofs::wheelset(k);
            let wr = &loads.wheel_rail[k];
            let d = &loads.drives[k];
            f[w + X] += wr.creep_n + d.gear_force_x_n;
            f[w + Z] += wr.normal_n + d.gear_force_z_n;
            f[w + ROT] += d.gear_torque_nm - radius * wr.creep_n;
            self.pinion_point[k].apply(d.pinion_force_x_n, d.pinion_force_z_n, f);
            f[dofs::motor(k) + ROT] -= d.motor_torque_nm;
        }
        self.coupler_point.apply(loads.coupler_force_n, 0.0, f);
    }

    /// Total generalised forces at `(u, v)` under `loads` into `f` (length [`BODY_DOFS`]).
    pub fn forces(&self, u: &[f64], v: &[f64], loads: &VehicleLoads, f: &mut [f64]) {
        self.internal_forces(u, v, f);
        self.add_external_forces(loads, f);
    }

    /// Accelerations `q'' = M^-1 Q` at `(u, v)` under `loads` into `a` (length [`BODY_DOFS`]).
    pub fn accelerations(&self, u: &[f64], v: &[f64], loads: &VehicleLoads, a: &mut [f64]) {
        self.forces(u, v, loads, a);
        for (a, m) in a[..BODY_DOFS].iter_mut().zip(&self.mass) {
            *a /= m;
        }
    }

    /// Pinion centre motion (displacement or, from velocities, velocity) of drive `k`.
    pub(crate) fn pinion_centre(&self, k: usize, q: &[f64]) -> (f64, f64) {
        self.pinion_point[k].motion(q)
    }

    /// What drive `k` needs from the bodies (gear angle and speed = wheelset spin, gear centre =
    /// axle centre, pinion centre on the motor housing), with the motor torque.
    pub(crate) fn drive_inputs(
        &self,
        k: usize,
        u: &[f64],
        v: &[f64],
        motor_torque_nm: f64,
    ) -> DriveInputs {
        let w = dofs::wheelset(k);
        let (px, pz) = self.pinion_centre(k, u);
        let (pvx, pvz) = self.pinion_centre(k, v);
        DriveInputs {
            motor_torque_nm,
            gear_angle_rad: u[w + ROT],
            gear_speed_rad_s: v[w + ROT],
            gear_center_x_m: u[w + X],
            gear_center_z_m: u[w + Z],
            gear_center_vx_m_s: v[w + X],
            gear_center_vz_m_s: v[w + Z],
            pinion_center_x_m: px,
            pinion_center_z_m: pz,
            pinion_center_vx_m_s: pvx,
            pinion_center_vz_m_s: pvz,
        }
    }

    /// Distance of each wheelset ahead of the rearmost one in the unloaded geometry (m).
    pub(crate) fn wheelset_positions_from_rear_m(&self) -> [f64; AXLES] {
        let rear = self.params.wheelset_offset_m(AXLES - 1);
        std::array::from_fn(|k| self.params.wheelset_offset_m(k) - rear)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> Vehicle {
        Vehicle::new(VehicleParams::default(), MotorLayout::default()).unwrap()
    }

    #[test]
    fn gravity_totals_the_locomotive_weight() {
        let v = reference();
        let mut f = [0.0; BODY_DOFS];
        v.internal_forces(&[0.0; BODY_DOFS], &[0.0; BODY_DOFS], &mut f);
        let total: f64 = f.iter().sum();
        let weight = VehicleParams::default().total_mass_kg() * GRAVITY_M_S2;
        assert!(
            (total + weight).abs() < 1e-6 * weight,
            "{total} vs {weight}"
        );
        // No gravity on the spins.
        for k in 0..AXLES {
            assert_eq!(f[dofs::wheelset(k) + ROT], 0.0);
        }
    }

    #[test]
    fn rigid_translation_of_the_whole_vehicle_loads_no_spring() {
        let v = reference();
        let mut u = [0.0; BODY_DOFS];
        for (i, q) in u.iter_mut().enumerate() {
            match i % 3 {
                X => *q = 3.0,
                Z => *q = -0.01,
                _ => {}
            }
        }
        let mut f0 = [0.0; BODY_DOFS];
        let mut f1 = [0.0; BODY_DOFS];
        v.internal_forces(&[0.0; BODY_DOFS], &[0.0; BODY_DOFS], &mut f0);
        v.internal_forces(&u, &[0.0; BODY_DOFS], &mut f1);
        for i in 0..BODY_DOFS {
            assert!((f1[i] - f0[i]).abs() < 1e-6, "{}", dofs::dof_name(i));
        }
    }

    #[test]
    fn drive_loads_are_internal_to_the_vehicle() {
        // Mesh forces and motor torques are internal: they change no total force. With the
        // wheelset on the rail, the spin balance r_b2 F = R F_c of steady traction leaves the
        // wheelset spin unloaded and moves the train forward by the creep forces alone.
        let v = reference();
        let mut loads = VehicleLoads::default();
        for d in &mut loads.drives {
            *d = DriveLoads {
                gear_force_x_n: 1e4,
                gear_force_z_n: -2e4,
                gear_torque_nm: 5e3,
                pinion_force_x_n: -1e4,
                pinion_force_z_n: 2e4,
                motor_torque_nm: 1e3,
            };
        }
        let mut f = [0.0; BODY_DOFS];
        v.add_external_forces(&loads, &mut f);
        let (fx, fz) = (0..BODY_DOFS).fold((0.0, 0.0), |(x, z), i| match i % 3 {
            X => (x + f[i], z),
            Z => (x, z + f[i]),
            _ => (x, z),
        });
        assert!(fx.abs() < 1e-9 && fz.abs() < 1e-9);
    }
}
