//! The coupled locomotive-track system, as two thin assemblies over one core.
//!
//! [`VehicleTrackCore`] is the core: the vehicle bodies, a track, the four Hertz/creep contacts and the
//! rail irregularity; it evaluates all accelerations for given drive loads. Over it:
//! - [`ExternalDriveLocomotive`]: drive loads are inputs (the LocomotiveTrack FMU; the drive units run elsewhere),
//!   state `[bodies 33 | track]`;
//! - [`MonolithicLocomotive`]: the four drive units inside (the monolithic solver), state
//!   `[bodies 33 | pinions 4 | track]`, motor torques as inputs set by the traction controller.
//!
//! Contact (Zhai's convention, all downward): compression `dz = z_w - z_r(x_w) - z_0(x_w)` with the
//! wheel moving down by `-u_z` (the vehicle's z is up), `z_r` the rail under the wheel and `z_0`
//! the irregularity at the wheel's own track position `x_w = x_0 + u_x`.

use std::time::Instant;

use super::track_model::TrackModel;
use crate::InputError;
use crate::contact::{ContactModel, WheelRailForces};
use crate::drive::{DriveUnit, MeshState, MeshStiffness};
use crate::integrate::{SecondOrderSystem, StepError, Zhai};
use crate::irregularity::IrregularityProfile;
use crate::vehicle::dofs::{self, AXLES, BODY_DOFS, ROT, X, Z};
use crate::vehicle::{DriveLoads, Vehicle, VehicleLoads, WheelRailLoad};

/// Why a simulation stopped.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A scenario or model input is invalid.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The state turned NaN or infinite.
    #[error("state turned non-finite at t = {time_s} s: {quantity} of {dof} = {value}")]
    NonFinite {
        /// Time (s).
        time_s: f64,
        /// Name of the first offending DOF, e.g. `motor[2].z`.
        dof: String,
        /// `displacement`, `velocity` or `acceleration`.
        quantity: &'static str,
        /// The value.
        value: f64,
    },
    /// The static equilibrium iteration did not settle.
    #[error("static equilibrium did not converge: {0}")]
    Statics(String),
    /// The recorded responses could not be written (a streamed `responses.csv`).
    #[error("cannot write the responses: {0}")]
    Output(#[from] std::io::Error),
}

/// Wall time spent per part of the model (filled only when profiling is switched on with
/// [`VehicleTrackCore::set_profiling`]; the timers cost about 0.1 us per evaluation).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct PartTimes {
    /// Track: rail under the wheels and track accelerations (s).
    pub track_s: f64,
    /// Contacts and irregularity (s).
    pub contact_s: f64,
    /// Vehicle bodies (s).
    pub vehicle_s: f64,
    /// Drive units (s).
    pub drives_s: f64,
    /// Evaluations of the accelerations.
    pub evaluations: u64,
}

/// Time since `t0` (s), restarting `t0`.
fn lap(t0: &mut Option<Instant>) -> f64 {
    match t0 {
        Some(t) => {
            let now = Instant::now();
            let d = (now - *t).as_secs_f64();
            *t = now;
            d
        }
        None => 0.0,
    }
}

/// The last evaluation of the contacts (for the output channels).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactSnapshot {
    /// Forces per wheelset.
    pub forces: [WheelRailForces; AXLES],
    /// Track position of each wheelset (m).
    pub wheel_x_m: [f64; AXLES],
    /// Contact compression per wheelset (m).
    pub compression_m: [f64; AXLES],
}

/// Vehicle + track + contacts + irregularity, with the drive loads given.
#[derive(Debug, Clone)]
pub struct VehicleTrackCore<T> {
    vehicle: Vehicle,
    track: T,
    contact: ContactModel,
    profile: IrregularityProfile,
    wheel_origin_m: [f64; AXLES],
    /// Force of the trailing train at the coupler, forward (N).
    pub coupler_force_n: f64,
    last: ContactSnapshot,
    timers: Option<PartTimes>,
}

impl<T: TrackModel> VehicleTrackCore<T> {
    /// Couples the parts; the rearmost wheelset starts at track position `rear_wheel_start_m`.
    pub(crate) fn new(
        vehicle: Vehicle,
        track: T,
        contact: ContactModel,
        profile: IrregularityProfile,
        rear_wheel_start_m: f64,
    ) -> Self {
        let from_rear = vehicle.wheelset_positions_from_rear_m();
        Self {
            vehicle,
            track,
            contact,
            profile,
            wheel_origin_m: std::array::from_fn(|k| rear_wheel_start_m + from_rear[k]),
            coupler_force_n: 0.0,
            last: ContactSnapshot::default(),
            timers: None,
        }
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }
    /// The track.
    pub fn track(&self) -> &T {
        &self.track
    }
    /// The contact model.
    pub fn contact(&self) -> &ContactModel {
        &self.contact
    }
    /// The contacts at the last evaluation.
    pub(crate) fn last_contact(&self) -> &ContactSnapshot {
        &self.last
    }
    /// The contacts at the last evaluation, writable (for tests that corrupt them).
    #[cfg(test)]
    pub(crate) fn last_contact_mut(&mut self) -> &mut ContactSnapshot {
        &mut self.last
    }
    /// Track position of wheelset `k` at zero displacement (m).
    pub(crate) fn wheel_origin_m(&self) -> &[f64; AXLES] {
        &self.wheel_origin_m
    }

    /// Switches the per-part timers on (zeroed) or off.
    pub fn set_profiling(&mut self, on: bool) {
        self.timers = on.then(PartTimes::default);
    }

    /// The timers, if profiling is on.
    pub fn timers(&self) -> Option<&PartTimes> {
        self.timers.as_ref()
    }

    /// Body plus track DOFs.
    pub fn dofs(&self) -> usize {
        BODY_DOFS + self.track.dofs()
    }

    /// Accelerations of bodies and track for the drive loads `drives`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate(
        &mut self,
        body_u: &[f64],
        body_v: &[f64],
        track_u: &[f64],
        track_v: &[f64],
        drives: &[DriveLoads; AXLES],
        body_a: &mut [f64],
        track_a: &mut [f64],
    ) -> Result<(), SimError> {
        let x_m: [f64; AXLES] =
            std::array::from_fn(|k| self.wheel_origin_m[k] + body_u[dofs::wheelset(k) + X]);
        let mut t0 = self.timers.map(|_| Instant::now());
        let mut rail_z = [0.0; AXLES];
        self.track
            .rail_displacements(track_u, track_v, &x_m, &mut rail_z)?;
        let mut track_s = lap(&mut t0);
        let mut loads = VehicleLoads {
            drives: *drives,
            coupler_force_n: self.coupler_force_n,
            ..Default::default()
        };
        let mut track_forces = [0.0; AXLES];
        for k in 0..AXLES {
            let w = dofs::wheelset(k);
            let dz = -body_u[w + Z] - rail_z[k] - self.profile.elevation_m(x_m[k]);
            let f = self
                .contact
                .wheelset_forces(dz, body_v[w + X], body_v[w + ROT]);
            loads.wheel_rail[k] = WheelRailLoad {
                normal_n: f.normal_n,
                creep_n: f.creep_n,
            };
            track_forces[k] = f.normal_n;
            self.last.forces[k] = f;
            self.last.compression_m[k] = dz;
        }
        self.last.wheel_x_m = x_m;
        let contact_s = lap(&mut t0);
        self.track
            .accelerations(track_u, track_v, &track_forces, track_a)?;
        track_s += lap(&mut t0);
        self.vehicle.accelerations(body_u, body_v, &loads, body_a);
        if let Some(p) = &mut self.timers {
            p.track_s += track_s;
            p.contact_s += contact_s;
            p.vehicle_s += lap(&mut t0);
            p.evaluations += 1;
        }
        Ok(())
    }

    /// Body accelerations for new drive loads at the state of the last [`evaluate`](Self::evaluate).
    ///
    /// The wheel-rail forces and the track accelerations depend on the state only, not on the drive
    /// loads, so a change of drive loads at a communication point needs only the vehicle equations
    /// again: the result equals a full evaluation bit for bit at a fraction of its cost (the track
    /// is three quarters of an evaluation).
    pub(crate) fn reevaluate_bodies(
        &mut self,
        body_u: &[f64],
        body_v: &[f64],
        drives: &[DriveLoads; AXLES],
        body_a: &mut [f64],
    ) {
        let loads = VehicleLoads {
            drives: *drives,
            coupler_force_n: self.coupler_force_n,
            wheel_rail: std::array::from_fn(|k| WheelRailLoad {
                normal_n: self.last.forces[k].normal_n,
                creep_n: self.last.forces[k].creep_n,
            }),
        };
        self.vehicle.accelerations(body_u, body_v, &loads, body_a);
    }

    /// Name of DOF `i` of the `[bodies | track]` layout.
    pub(crate) fn dof_name(&self, i: usize) -> String {
        if i < BODY_DOFS {
            dofs::dof_name(i)
        } else {
            self.track.dof_name(i - BODY_DOFS)
        }
    }

    /// Mutable access to the track (static solves).
    pub(crate) fn track_mut(&mut self) -> &mut T {
        &mut self.track
    }

    /// The irregularity profile.
    pub(crate) fn profile(&self) -> &IrregularityProfile {
        &self.profile
    }

    /// Advance a travelling track window if the rearmost wheelset (from the body displacements
    /// in `z.u()[..BODY_DOFS]`) has run one sleeper span beyond its range: shifts the track's
    /// slices `track_start..` of all four state vectors of `z` and returns the spans (0 if none
    /// were due, nothing changed). The caller then re-evaluates `z`'s accelerations.
    fn shift_track_window(&mut self, z: &mut Zhai, track_start: usize) -> usize {
        let rear = AXLES - 1;
        let x_rear = self.wheel_origin_m[rear] + z.u()[dofs::wheelset(rear) + X];
        let spans = self.track.window_spans_due(x_rear);
        if spans > 0 {
            let [u, v, a, ap] = z.state_mut();
            self.track.shift_window(
                spans,
                [
                    &mut u[track_start..],
                    &mut v[track_start..],
                    &mut a[track_start..],
                    &mut ap[track_start..],
                ],
            );
        }
        spans
    }
}

/// The LocomotiveTrack assembly: drive loads are inputs. State `[bodies 33 | track]`.
#[derive(Debug, Clone)]
pub struct ExternalDriveLocomotive<T> {
    /// The core.
    pub core: VehicleTrackCore<T>,
    /// Loads of the four drives, held over a step (inputs).
    pub drive_loads: [DriveLoads; AXLES],
}

impl<T: TrackModel> ExternalDriveLocomotive<T> {
    /// Wraps a core with zero drive loads.
    pub(crate) fn new(core: VehicleTrackCore<T>) -> Self {
        Self {
            core,
            drive_loads: [DriveLoads::default(); AXLES],
        }
    }

    /// Number of DOFs.
    pub fn dofs(&self) -> usize {
        self.core.dofs()
    }

    /// Accelerations of the whole state `[bodies | track]`.
    pub fn accelerations(&mut self, u: &[f64], v: &[f64], a: &mut [f64]) -> Result<(), SimError> {
        let (bu, tu) = u.split_at(BODY_DOFS);
        let (bv, tv) = v.split_at(BODY_DOFS);
        let (ba, ta) = a.split_at_mut(BODY_DOFS);
        self.core
            .evaluate(bu, bv, tu, tv, &self.drive_loads, ba, ta)
    }

    /// Accelerations after the drive loads changed, at the state of the last evaluation (see
    /// [`VehicleTrackCore::reevaluate_bodies`]): the track part of `a` is kept.
    pub(crate) fn refresh_drive_loads(&mut self, u: &[f64], v: &[f64], a: &mut [f64]) {
        let (ba, _) = a.split_at_mut(BODY_DOFS);
        self.core
            .reevaluate_bodies(&u[..BODY_DOFS], &v[..BODY_DOFS], &self.drive_loads, ba);
    }

    /// Name of DOF `i`.
    pub(crate) fn dof_name(&self, i: usize) -> String {
        self.core.dof_name(i)
    }

    /// After a step of `z`: advance a travelling track window if it is due (see
    /// [`MonolithicLocomotive::advance_track_window`]). Returns whether it advanced.
    pub(crate) fn advance_track_window(
        &mut self,
        z: &mut Zhai,
    ) -> Result<bool, StepError<SimError>> {
        if self.core.shift_track_window(z, BODY_DOFS) == 0 {
            return Ok(false);
        }
        z.refresh_accelerations(self)?;
        Ok(true)
    }
}

/// Index of the first track DOF in the [`MonolithicLocomotive`] state.
pub(crate) const LOCOMOTIVE_TRACK_START: usize = BODY_DOFS + AXLES;

/// The monolithic locomotive: core plus four drive units. State `[bodies 33 | pinions 4 | track]`.
#[derive(Debug, Clone)]
pub struct MonolithicLocomotive<T, K> {
    /// The core.
    pub core: VehicleTrackCore<T>,
    /// The drive units (drive k on wheelset k).
    pub drives: [DriveUnit<K>; AXLES],
    /// Motor air-gap torques (N m), held over a step (set by the traction controller).
    pub motor_torque_nm: [f64; AXLES],
    last_mesh: [MeshState; AXLES],
}

impl<T: TrackModel, K: MeshStiffness> MonolithicLocomotive<T, K> {
    /// Assembles the core and the drive units.
    pub(crate) fn new(core: VehicleTrackCore<T>, drives: [DriveUnit<K>; AXLES]) -> Self {
        Self {
            core,
            drives,
            motor_torque_nm: [0.0; AXLES],
            last_mesh: [MeshState::default(); AXLES],
        }
    }

    /// Number of DOFs: 37 vehicle + track.
    pub fn dofs(&self) -> usize {
        self.core.dofs() + AXLES
    }

    /// Mesh states at the last evaluation.
    pub(crate) fn last_mesh(&self) -> &[MeshState; AXLES] {
        &self.last_mesh
    }

    /// Accelerations of the whole state `[bodies | pinions | track]`.
    pub fn accelerations(&mut self, u: &[f64], v: &[f64], a: &mut [f64]) -> Result<(), SimError> {
        let (bu, rest_u) = u.split_at(BODY_DOFS);
        let (pu, tu) = rest_u.split_at(AXLES);
        let (bv, rest_v) = v.split_at(BODY_DOFS);
        let (pv, tv) = rest_v.split_at(AXLES);
        let (ba, rest_a) = a.split_at_mut(BODY_DOFS);
        let (pa, ta) = rest_a.split_at_mut(AXLES);
        let mut t0 = self.core.timers.map(|_| Instant::now());
        let mut loads = [DriveLoads::default(); AXLES];
        for k in 0..AXLES {
            let torque = self.motor_torque_nm[k];
            let inputs = self.core.vehicle().drive_inputs(k, bu, bv, torque);
            let mesh = self.drives[k].mesh(pu[k], pv[k], &inputs);
            pa[k] = self.drives[k].pinion_acceleration(torque, &mesh);
            loads[k] = DriveLoads::from_mesh(&mesh, torque);
            self.last_mesh[k] = mesh;
        }
        if let Some(p) = &mut self.core.timers {
            p.drives_s += lap(&mut t0);
        }
        self.core.evaluate(bu, bv, tu, tv, &loads, ba, ta)
    }

    /// After a step of `z`: advance a travelling track window by whole sleeper spans if the
    /// rearmost wheelset has run past its range ([`crate::track::TrackWindow`]); the accelerations
    /// are then re-evaluated at the shifted state (the previous ones are shifted with it). Returns
    /// whether it advanced; a no-op for a fixed track.
    pub(crate) fn advance_track_window(
        &mut self,
        z: &mut Zhai,
    ) -> Result<bool, StepError<SimError>> {
        if self.core.shift_track_window(z, LOCOMOTIVE_TRACK_START) == 0 {
            return Ok(false);
        }
        z.refresh_accelerations(self)?;
        Ok(true)
    }

    /// Name of DOF `i`.
    pub(crate) fn dof_name(&self, i: usize) -> String {
        match i {
            0..BODY_DOFS => dofs::dof_name(i),
            BODY_DOFS..LOCOMOTIVE_TRACK_START => dofs::dof_name(i),
            _ => self.core.track.dof_name(i - LOCOMOTIVE_TRACK_START),
        }
    }
}

impl<T: TrackModel, K: MeshStiffness> SecondOrderSystem for MonolithicLocomotive<T, K> {
    type Error = SimError;
    fn dofs(&self) -> usize {
        MonolithicLocomotive::dofs(self)
    }
    fn accelerations(
        &mut self,
        _t: f64,
        u: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), SimError> {
        MonolithicLocomotive::accelerations(self, u, v, a)
    }
    fn dof_name(&self, index: usize) -> String {
        MonolithicLocomotive::dof_name(self, index)
    }
}

impl<T: TrackModel> SecondOrderSystem for ExternalDriveLocomotive<T> {
    type Error = SimError;
    fn dofs(&self) -> usize {
        ExternalDriveLocomotive::dofs(self)
    }
    fn accelerations(
        &mut self,
        _t: f64,
        u: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), SimError> {
        ExternalDriveLocomotive::accelerations(self, u, v, a)
    }
    fn dof_name(&self, index: usize) -> String {
        ExternalDriveLocomotive::dof_name(self, index)
    }
}
