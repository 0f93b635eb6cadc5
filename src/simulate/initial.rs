//! The initial state: static equilibrium of vehicle, contacts and track in steady running.
//!
//! Fixed-point iteration on the wheel loads `P_k` (the vehicle is nearly statically determinate,
//! so it converges in a few passes): loads -> static track deflection under them and Hertz
//! compression `dz = G P^(2/3)` -> prescribed wheelset heights `z_k = -(z_r + z_0 + dz)` (the track
//! and the irregularity measure down, the vehicle up) -> linear static solve of the bodies
//! ([`Vehicle::static_solution`]) -> reaction loads, with the track loaded at the wheel positions
//! the bodies' static x displacements give, until the loads change by less than 1e-9 of the
//! weight and the positions by less than 1 nm. The run then starts at the target speed with the steady
//! traction torque: every x velocity equals the speed, the wheelset spins carry the creepage that
//! makes the creep force balance the gear torque, the pinions sit at the angle where the mesh
//! carries the motor torque ([`DriveUnit::static_pinion_angle`]) and turn at the kinematic ratio.

use super::assembly::{LOCOMOTIVE_TRACK_START, MonolithicLocomotive, SimError, VehicleTrackCore};
use super::track_model::TrackModel;
use crate::InputError;
use crate::drive::{LineOfAction, MeshStiffness};
use crate::vehicle::dofs::{self, AXLES, BODY_DOFS, ROT, X};
use crate::vehicle::params::GRAVITY_M_S2;
use crate::vehicle::{DriveLoads, VehicleLoads};

/// Largest number of load iterations.
const MAX_ITERATIONS: usize = 100;

/// Steady state of the `[bodies | track]` part.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// Body displacements.
    pub body_u: [f64; crate::vehicle::dofs::BODY_DOFS],
    /// Body velocities.
    pub body_v: [f64; crate::vehicle::dofs::BODY_DOFS],
    /// Track displacements (velocities are zero).
    pub track_u: Vec<f64>,
    /// Converged wheel loads (N, up on the wheelsets).
    pub wheel_loads_n: [f64; AXLES],
    /// Load iterations used.
    pub iterations: usize,
}

impl<T: TrackModel> VehicleTrackCore<T> {
    /// Static equilibrium in steady running at `speed_m_s` with the drive loads `drives` and the
    /// creep forces `creep_n` (they must balance the coupler force for a true steady state).
    pub(crate) fn steady_state(
        &mut self,
        speed_m_s: f64,
        drives: &[DriveLoads; AXLES],
        creep_n: &[f64; AXLES],
    ) -> Result<SteadyState, SimError> {
        let weight = self.vehicle().params().total_mass_kg() * GRAVITY_M_S2;
        let origin = *self.wheel_origin_m();
        let mut loads = VehicleLoads {
            drives: *drives,
            coupler_force_n: self.coupler_force_n,
            ..Default::default()
        };
        for (w, &creep) in loads.wheel_rail.iter_mut().zip(creep_n) {
            w.creep_n = creep;
        }
        let mut p = [weight / AXLES as f64; AXLES];
        // The wheels stand where the bodies' static x displacements put them.
        let mut x_m = origin;
        for iteration in 1..=MAX_ITERATIONS {
            let track_u = self.track_mut().static_state(&x_m, &p)?;
            let track_v = vec![0.0; track_u.len()];
            let mut rail_z = [0.0; AXLES];
            self.track_mut()
                .rail_displacements(&track_u, &track_v, &x_m, &mut rail_z)?;
            let heights = std::array::from_fn(|k| {
                let dz = self.contact().wheelset_static_compression_m(p[k]);
                -(rail_z[k] + self.profile().elevation_m(x_m[k]) + dz)
            });
            let sol = self.vehicle().static_solution(&heights, 0.0, &loads)?;
            let change = (0..AXLES)
                .map(|k| (sol.wheel_loads_n[k] - p[k]).abs())
                .fold(0.0, f64::max);
            let moved: [f64; AXLES] =
                std::array::from_fn(|k| origin[k] + sol.u[dofs::wheelset(k) + X]);
            let shift = (0..AXLES)
                .map(|k| (moved[k] - x_m[k]).abs())
                .fold(0.0, f64::max);
            p = sol.wheel_loads_n;
            x_m = moved;
            if let Some(k) = p.iter().position(|&load| load <= 0.0) {
                return Err(SimError::Statics(format!(
                    "wheelset {} lifts off the rail at rest (load {} N)",
                    k + 1,
                    p[k]
                )));
            }
            if change <= 1e-9 * weight && shift <= 1e-9 {
                let body_v = self.steady_velocities(speed_m_s, &p, creep_n)?;
                return Ok(SteadyState {
                    body_u: sol.u,
                    body_v,
                    track_u,
                    wheel_loads_n: p,
                    iterations: iteration,
                });
            }
        }
        Err(SimError::Statics(format!(
            "wheel loads still changing after {MAX_ITERATIONS} iterations"
        )))
    }

    /// Every x velocity at the speed; each wheelset spin at the rate whose creepage gives the
    /// creep force `creep_n[k]` under the load `loads[k]` (bisection on the spin rate).
    fn steady_velocities(
        &self,
        speed_m_s: f64,
        loads: &[f64; AXLES],
        creep_n: &[f64; AXLES],
    ) -> Result<[f64; BODY_DOFS], SimError> {
        let mut v = [0.0; BODY_DOFS];
        for (i, q) in v.iter_mut().enumerate() {
            if i % 3 == X {
                *q = speed_m_s;
            }
        }
        let contact = self.contact();
        let radius = contact.wheel_radius_m();
        for k in 0..AXLES {
            let limit = contact.adhesion_coefficient() * loads[k];
            if creep_n[k].abs() >= 0.999 * limit {
                return Err(InputError::new(
                    "traction.train_power_fraction",
                    format!("creep force {:.0} N on wheelset {}", creep_n[k], k + 1),
                    format!("must stay below the adhesion limit mu N = {limit:.0} N"),
                )
                .into());
            }
            let force = |omega: f64| {
                contact.wheelset_creep_force_n(loads[k], contact.creepage(speed_m_s, omega))
            };
            let span = 0.2 * speed_m_s.max(1.0) / radius;
            let (mut lo, mut hi) = (speed_m_s / radius - span, speed_m_s / radius + span);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if force(mid) < creep_n[k] {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            v[dofs::wheelset(k) + ROT] = 0.5 * (lo + hi);
        }
        Ok(v)
    }
}

/// Steady drive loads for the motor torque `torque_nm` on every drive, and the creep forces that
/// balance them: mesh force `F = T / r_b1` along each line of action `n` (`+F n` on the gear,
/// `-F n` on the pinion centre), gear torque `r_b2 F`, creep force `r_b2 F / R`.
pub(crate) fn steady_drive_loads(
    lines: &[LineOfAction; AXLES],
    rb1_m: f64,
    rb2_m: f64,
    wheel_radius_m: f64,
    torque_nm: f64,
) -> ([DriveLoads; AXLES], [f64; AXLES]) {
    let f = torque_nm / rb1_m;
    let loads: [DriveLoads; AXLES] = std::array::from_fn(|k| {
        let n = lines[k];
        DriveLoads {
            gear_force_x_n: f * n.nx,
            gear_force_z_n: f * n.nz,
            gear_torque_nm: rb2_m * f,
            pinion_force_x_n: -f * n.nx,
            pinion_force_z_n: -f * n.nz,
            motor_torque_nm: torque_nm,
        }
    });
    let creep = std::array::from_fn(|k| loads[k].gear_torque_nm / wheel_radius_m);
    (loads, creep)
}

/// Full initial state `(u, v)` of a [`MonolithicLocomotive`].
#[derive(Debug, Clone, PartialEq)]
pub struct LocomotiveInitial {
    /// Displacements `[bodies | pinions | track]`.
    pub u: Vec<f64>,
    /// Velocities.
    pub v: Vec<f64>,
    /// Static wheel loads (N).
    pub wheel_loads_n: [f64; AXLES],
    /// Steady motor torque (N m).
    pub motor_torque_nm: f64,
}

impl<T: TrackModel, K: MeshStiffness> MonolithicLocomotive<T, K> {
    /// Steady drive loads for the motor torque `torque_nm` on every drive
    /// ([`steady_drive_loads`]).
    pub(crate) fn steady_drive_loads(&self, torque_nm: f64) -> ([DriveLoads; AXLES], [f64; AXLES]) {
        let radius = self.core.contact().wheel_radius_m();
        let lines = std::array::from_fn(|k| self.drives[k].line_of_action());
        let (rb1, rb2) = self.drives[0].base_radii_m();
        steady_drive_loads(&lines, rb1, rb2, radius, torque_nm)
    }

    /// Steady running at `speed_m_s` with the motor torque `torque_nm` on every drive; also sets
    /// [`MonolithicLocomotive::motor_torque_nm`].
    pub(crate) fn initial_state(
        &mut self,
        speed_m_s: f64,
        torque_nm: f64,
    ) -> Result<LocomotiveInitial, SimError> {
        let (drive_loads, creep) = self.steady_drive_loads(torque_nm);
        let steady = self.core.steady_state(speed_m_s, &drive_loads, &creep)?;
        let n = self.dofs();
        let mut u = vec![0.0; n];
        let mut v = vec![0.0; n];
        u[..BODY_DOFS].copy_from_slice(&steady.body_u);
        v[..BODY_DOFS].copy_from_slice(&steady.body_v);
        u[LOCOMOTIVE_TRACK_START..].copy_from_slice(&steady.track_u);
        for k in 0..AXLES {
            let inputs =
                self.core
                    .vehicle()
                    .drive_inputs(k, &steady.body_u, &steady.body_v, torque_nm);
            u[dofs::pinion(k)] = self.drives[k].static_pinion_angle(&inputs);
            v[dofs::pinion(k)] = inputs.gear_speed_rad_s * self.drives[k].ratio();
        }
        self.motor_torque_nm = [torque_nm; AXLES];
        Ok(LocomotiveInitial {
            u,
            v,
            wheel_loads_n: steady.wheel_loads_n,
            motor_torque_nm: torque_nm,
        })
    }
}
