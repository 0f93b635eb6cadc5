//! `LocomotiveTrack`: the locomotive on Zhai's track as an FMI 2.0 Co-Simulation model
//! ([`FmuModel`]) over [`ExternalDriveLocomotive`]`<`[`ZhaiTrack`]`>`: the bodies, the track, the contacts,
//! the irregularity and the traction controller; the four drive units run in other FMUs
//! (GearTransmission), coupled through the variables `drive[k].*`.
//!
//! Conventions (vehicle plane, x forward, z up, SI units):
//! - inputs `drive[k].gear_force_x/z`, `drive[k].gear_torque`, `drive[k].pinion_force_x/z`: the
//!   mesh loads of drive `k` exactly as [`DriveLoads`] (force on the gear centre = axle, torque on
//!   the wheelset in its rolling direction, force on the pinion centre = motor housing); held over
//!   each communication step (zero-order hold), or following the Taylor polynomials of the
//!   derivatives a master sets (canInterpolateInputs; docs/cosimulation.md);
//! - input `drive[k].airgap_torque`: an external motor model's air-gap torque (TractionMotor),
//!   the reaction on housing `k` when the Integer parameter `drive.reaction_from_input` is 1;
//!   ignored when it is 0 (the default, every result as before the input existed);
//! - outputs `drive[k].motor_torque` (the traction controller's command, applied over the next
//!   step; with `drive.reaction_from_input` = 0 its reaction acts on the motor housing here), `drive[k].gear_angle/gear_speed` (the
//!   wheelset spin), `drive[k].gear_center_*` and `drive[k].pinion_center_*`: **absolute**
//!   displacements and velocities from the unloaded geometry at `t = 0` (x includes the rigid
//!   travel `V t`), exactly the [`crate::drive::DriveInputs`] that
//!   [`crate::vehicle::Vehicle::drive_inputs`] gives the internal drive units of the monolithic
//!   solver, so both assemblies see identical numbers (the mesh uses only their differences);
//! - measured responses with the channel names of `locogear simulate`: accelerations at the
//!   current state and inputs (re-evaluated when the inputs are set), contact forces at the
//!   current state.
//!
//! Initialization Mode: the first output read there ([`FmuModel::update_initial_outputs`]) solves
//! the steady running state from the parameters set so far (`Run::start`, kept for
//! fmi2ExitInitializationMode unless a parameter changes), and the accelerations are those of the
//! drive loads set so far, so every output reads there what it reads right after initialisation.
//! The dependencies of the ModelStructure come from the same code: `super::variables`.

use serde::{Deserialize, Serialize};

use super::parameters::{LocomotiveTrackParams, PARAMETERS};
use super::variables::*;
use crate::InputError;
use crate::drive::{DriveInputs, LineOfAction};
use crate::fmi::derivatives::InputDerivatives;
use crate::fmi::model::each;
use crate::fmi::parameter;
use crate::fmi::{FmuModel, LogKind, ModelError, ModelInfo, ModelLog, VarType, Variable};
use crate::integrate::{StepError, Zhai};
use crate::simulate::assembly::{ExternalDriveLocomotive, SimError};
use crate::simulate::initial::steady_drive_loads;
use crate::simulate::scenario::Model;
use crate::simulate::standalone::{build_core, traction_command};
use crate::simulate::zhai_track::ZhaiTrack;
use crate::track::Track;
use crate::vehicle::dofs::{self, AXLES, BODY_DOFS, CARBODY, X};
use crate::vehicle::{DriveLoads, SpeedController, TractionCharacteristic};

impl LocomotiveTrackParams {
    /// Builds the assembly (without its initial state): vehicle, track, contacts, irregularity,
    /// coupler force.
    fn build(&self) -> Result<(ExternalDriveLocomotive<ZhaiTrack>, Model), SimError> {
        let s = self.model()?;
        // The range check of the parameter table makes track.length >= 0.
        let track = if self.track_length_m > 0.0 {
            let track = Track::new(s.track().clone(), self.track_length_m)
                .map_err(|e| InputError::new("track.length", self.track_length_m, e.limit))?;
            ZhaiTrack::new(track)
        } else {
            ZhaiTrack::window(s.track().clone(), s.wheel_span_m(), s.track().end_margin_m)?
        };
        let start = track.start_position_m();
        let mut core = build_core(&s, track, start, 0.0, 0.0).map_err(|e| match e {
            SimError::Input(i) if i.field == "duration_s" => SimError::Input(InputError::new(
                "track.length",
                self.track_length_m,
                "must hold the locomotive between the two end margins",
            )),
            other => other,
        })?;
        core.coupler_force_n = -self.train_resistance_n;
        Ok((ExternalDriveLocomotive::new(core), s))
    }
}

/// The running state after initialisation.
#[derive(Debug, Clone)]
struct Run {
    system: ExternalDriveLocomotive<ZhaiTrack>,
    saved: RunState,
    ratio: f64,
    characteristic: TractionCharacteristic,
    /// Car body track position at zero displacement (m).
    start_position_m: f64,
    /// Furthest position the leading wheelset may reach (m).
    end_position_m: f64,
    /// Per drive: its inputs at the current state (a cache of [`Run::drive_image`], cleared
    /// whenever the state changes; read in place: the outputs and their derivatives are read
    /// about 120 times a step, and each read copies one entry, not the whole table).
    images: std::cell::OnceCell<[DriveInputs; AXLES]>,
    /// Their derivatives of orders 1 and 2, cleared also when only the accelerations change (new
    /// inputs at the same state), which leaves the inputs themselves as they are.
    image_rates: std::cell::OnceCell<[[DriveInputs; 2]; AXLES]>,
}

/// What of the running state is not rebuilt from the parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct RunState {
    zhai: Zhai,
    controller: SpeedController,
    /// Torque command for the next internal step (N m), the `motor_torque` outputs.
    pending_torque_nm: f64,
    /// Torque applied over the last internal step (N m): its reaction is in the held loads.
    applied_torque_nm: f64,
    /// Whether the inputs changed since the last evaluation of the accelerations.
    inputs_changed: bool,
    /// Whole sleeper spans the track window advanced (0 on a full track).
    #[serde(default)]
    window_shifts: u64,
}

/// The LocomotiveTrack FMU model (see the module documentation).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct LocomotiveTrack {
    /// Parameters.
    pub params: LocomotiveTrackParams,
    /// Drive loads of drives 1..4 (inputs; their `motor_torque_nm` is set from the command).
    pub inputs: [DriveLoads; AXLES],
    /// Derivatives of the drive-load inputs for the next step (fmi2SetRealInputDerivatives).
    input_derivatives: InputDerivatives,
    /// The inputs `drive[k].airgap_torque` (N m): an external motor's air-gap torque, the
    /// reaction on housing `k` when `drive.reaction_from_input` = 1.
    airgap_nm: [f64; AXLES],
    /// Derivatives of the `drive[k].airgap_torque` inputs for the next step.
    airgap_derivatives: InputDerivatives,
    run: Option<Run>,
    /// `run` was built in Initialization Mode for the outputs read there
    /// ([`FmuModel::update_initial_outputs`]): a parameter change drops it, the end of
    /// initialisation keeps it.
    preview: bool,
}

/// Serialised form: the parameters, inputs and integrator/controller state; the assembly is
/// rebuilt (deterministically) from the parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    params: LocomotiveTrackParams,
    inputs: [DriveLoads; AXLES],
    #[serde(default = "LocomotiveTrack::no_input_derivatives")]
    input_derivatives: InputDerivatives,
    #[serde(default)]
    airgap_nm: [f64; AXLES],
    #[serde(default = "LocomotiveTrack::no_airgap_derivatives")]
    airgap_derivatives: InputDerivatives,
    run: Option<RunState>,
    #[serde(default)]
    preview: bool,
}

impl From<LocomotiveTrack> for Saved {
    fn from(m: LocomotiveTrack) -> Self {
        Saved {
            params: m.params,
            inputs: m.inputs,
            input_derivatives: m.input_derivatives,
            airgap_nm: m.airgap_nm,
            airgap_derivatives: m.airgap_derivatives,
            run: m.run.map(|r| r.saved),
            preview: m.preview,
        }
    }
}

impl TryFrom<Saved> for LocomotiveTrack {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        let run = match s.run {
            None => None,
            Some(saved) => {
                let mut run = Run::assemble(&s.params, saved).map_err(|e| e.to_string())?;
                let shifts = run.saved.window_shifts;
                run.system.core.track_mut().set_window_shifts(shifts);
                run.system.drive_loads = s.inputs;
                for (d, airgap) in run.system.drive_loads.iter_mut().zip(s.airgap_nm) {
                    d.motor_torque_nm = if s.params.reaction_from_input == 1 {
                        airgap
                    } else {
                        run.saved.applied_torque_nm
                    };
                }
                // One evaluation at the saved state restores the contact snapshot (it depends on
                // the state only); the integrator's accelerations are kept as saved.
                let z = &run.saved.zhai;
                let mut scratch = vec![0.0; z.u().len()];
                run.system
                    .accelerations(z.u(), z.v(), &mut scratch)
                    .map_err(|e| e.to_string())?;
                Some(run)
            }
        };
        Ok(Self {
            params: s.params,
            inputs: s.inputs,
            input_derivatives: s.input_derivatives,
            airgap_nm: s.airgap_nm,
            airgap_derivatives: s.airgap_derivatives,
            run,
            preview: s.preview,
        })
    }
}

fn step_failure(e: StepError<SimError>) -> ModelError {
    match e {
        StepError::Model { time_s, source } => ModelError::Failed(format!(
            "model evaluation failed at t = {time_s} s: {source}"
        )),
        StepError::Input(i) => ModelError::Input(i),
        other => ModelError::Failed(other.to_string()),
    }
}

fn sim_failure(e: SimError) -> ModelError {
    match e {
        SimError::Input(i) => ModelError::Input(i),
        other => ModelError::Failed(other.to_string()),
    }
}

impl Run {
    /// The assembly with a given integrator/controller state.
    fn assemble(params: &LocomotiveTrackParams, saved: RunState) -> Result<Self, SimError> {
        let (system, s) = params.build()?;
        Self::from_parts(params, system, &s, saved)
    }

    /// The running state over a built assembly.
    fn from_parts(
        params: &LocomotiveTrackParams,
        system: ExternalDriveLocomotive<ZhaiTrack>,
        s: &Model,
        saved: RunState,
    ) -> Result<Self, SimError> {
        let geometry = s.geometry();
        let ratio = geometry.gear.base_radius_m / geometry.pinion.base_radius_m;
        let characteristic =
            TractionCharacteristic::new(s.traction(), s.vehicle().wheel_radius_m, ratio);
        let origin = system.core.wheel_origin_m();
        let start_position_m = origin[AXLES - 1] - s.vehicle().wheelset_offset_m(AXLES - 1);
        let track = system.core.track();
        let end_position_m = if track.window_frame().is_some() {
            f64::INFINITY
        } else {
            track.track().length_m() - params.end_margin_m
        };
        Ok(Self {
            system,
            saved,
            ratio,
            characteristic,
            start_position_m,
            end_position_m,
            images: std::cell::OnceCell::new(),
            image_rates: std::cell::OnceCell::new(),
        })
    }

    /// Initial state: steady running at the initial speed with the train resistance carried by
    /// the four motors, the track statically deflected under the wheels.
    fn start(params: &LocomotiveTrackParams) -> Result<Self, SimError> {
        let (mut system, s) = params.build()?;
        let geometry = s.geometry();
        let (rb1, rb2) = (geometry.pinion.base_radius_m, geometry.gear.base_radius_m);
        let ratio = rb2 / rb1;
        let radius = s.vehicle().wheel_radius_m;
        let torque_per_newton = radius / (AXLES as f64 * ratio);
        let torque = params.train_resistance_n * torque_per_newton;
        let mut lines = [LineOfAction { nx: 1.0, nz: 0.0 }; AXLES];
        for (k, line) in lines.iter_mut().enumerate() {
            *line = LineOfAction::new(
                s.drives()[k].line_of_centres_deg.to_radians(),
                geometry.pressure_angle_rad,
            )?;
        }
        let (loads, creep) = steady_drive_loads(&lines, rb1, rb2, radius, torque);
        let steady = system.core.steady_state(params.speed_m_s, &loads, &creep)?;
        let mut u = steady.body_u.to_vec();
        u.extend_from_slice(&steady.track_u);
        let mut v = steady.body_v.to_vec();
        v.resize(u.len(), 0.0);
        system.drive_loads = loads;
        let zhai = Zhai::new(&mut system, params.step_s, 0.0, &u, &v).map_err(|e| match e {
            StepError::Input(i) => SimError::Input(i),
            other => SimError::Statics(other.to_string()),
        })?;
        let mut controller = SpeedController::new(
            s.traction(),
            params.speed_m_s,
            params.train_resistance_n,
            torque_per_newton,
        );
        let characteristic = TractionCharacteristic::new(s.traction(), radius, ratio);
        let pending_torque_nm = traction_command(
            &mut controller,
            &characteristic,
            ratio,
            params.step_s,
            params.target_speed_m_s,
            zhai.v(),
        );
        let saved = RunState {
            zhai,
            controller,
            pending_torque_nm,
            applied_torque_nm: torque,
            inputs_changed: true,
            window_shifts: 0,
        };
        Self::from_parts(params, system, &s, saved)
    }

    /// Advances from `t` by `h` with sub-steps of at most the internal step, inputs held. The
    /// reaction on each motor housing is the torque command applied over the sub-step, or with
    /// `drive.reaction_from_input` = 1 the input `drive[k].airgap_torque` (`airgap`, held or
    /// following its derivatives like the mesh loads).
    fn advance(
        &mut self,
        params: &LocomotiveTrackParams,
        inputs: &[DriveLoads; AXLES],
        derivatives: &InputDerivatives,
        airgap: (&[f64; AXLES], &InputDerivatives),
        t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        let from_input = params.reaction_from_input == 1;
        let RunState {
            zhai,
            controller,
            pending_torque_nm,
            applied_torque_nm,
            inputs_changed,
            window_shifts,
        } = &mut self.saved;
        self.images = std::cell::OnceCell::new();
        self.image_rates = std::cell::OnceCell::new();
        let system = &mut self.system;
        for (d, input) in system.drive_loads.iter_mut().zip(inputs) {
            *d = DriveLoads {
                motor_torque_nm: d.motor_torque_nm,
                ..*input
            };
        }
        if *inputs_changed {
            // Only the body equations see the drive loads (exact; see VehicleTrackCore::reevaluate_bodies).
            zhai.update_accelerations(system, |sys, u, v, a| sys.refresh_drive_loads(u, v, a))
                .map_err(step_failure)?;
            *inputs_changed = false;
        }
        let n = (h / params.step_s * (1.0 - 1e-9)).ceil().max(1.0);
        let sub = h / n;
        // Keep the step (and the two-step history) unless the communication step is not a
        // multiple of it beyond rounding.
        if (sub - zhai.step_size()).abs() > 1e-9 * sub {
            zhai.set_step_size(system, sub).map_err(step_failure)?;
        }
        let t0 = zhai.time();
        for i in 0..n as u64 {
            let front = system.core.wheel_origin_m()[0] + zhai.u()[dofs::wheelset(0) + X];
            let next = front + zhai.v()[dofs::wheelset(0) + X] * zhai.step_size();
            if next > self.end_position_m {
                return Err(ModelError::Terminated {
                    at_s: t + (zhai.time() - t0),
                    reason: format!(
                        "the leading wheelset reaches the end of the track at x = {front:.2} m \
                         (track.length {} m less the end margin {} m); set a longer track.length",
                        params.track_length_m, params.end_margin_m
                    ),
                });
            }
            if derivatives.is_set() {
                // The loads at the end of this sub-step, where the step evaluates them.
                interpolated_loads(
                    &mut system.drive_loads,
                    inputs,
                    derivatives,
                    (i + 1) as f64 * sub,
                );
            }
            *applied_torque_nm = *pending_torque_nm;
            for (k, d) in system.drive_loads.iter_mut().enumerate() {
                d.motor_torque_nm = if !from_input {
                    *applied_torque_nm
                } else if airgap.1.is_set() {
                    airgap.1.value(k, airgap.0[k], (i + 1) as f64 * sub)
                } else {
                    airgap.0[k]
                };
            }
            zhai.step(system).map_err(step_failure)?;
            if system.advance_track_window(zhai).map_err(step_failure)? {
                *window_shifts = system.core.track().window_shifts();
            }
            *pending_torque_nm = traction_command(
                controller,
                &self.characteristic,
                self.ratio,
                zhai.step_size(),
                params.target_speed_m_s,
                zhai.v(),
            );
        }
        zhai.set_time(t0 + h);
        self.images = std::cell::OnceCell::new();
        self.image_rates = std::cell::OnceCell::new();
        Ok(())
    }

    /// The accelerations at the current state with the drive loads `inputs` (motor torques
    /// kept): only the body equations see them (exact; see VehicleTrackCore::reevaluate_bodies).
    fn refresh(&mut self, inputs: &[DriveLoads; AXLES]) -> Result<(), ModelError> {
        let system = &mut self.system;
        for (d, input) in system.drive_loads.iter_mut().zip(inputs) {
            *d = DriveLoads {
                motor_torque_nm: d.motor_torque_nm,
                ..*input
            };
        }
        self.saved
            .zhai
            .update_accelerations(system, |sys, u, v, a| sys.refresh_drive_loads(u, v, a))
            .map_err(step_failure)?;
        self.saved.inputs_changed = false;
        // The state is the same: only the rates of the drive inputs move.
        self.image_rates = std::cell::OnceCell::new();
        Ok(())
    }

    /// Drive `k`'s inputs at the current state (`order` 0) and their first and second
    /// derivatives: [`crate::vehicle::Vehicle::drive_inputs`] is linear in the state, so the
    /// derivatives are its image of (v, a) and of (a, jerk), jerk = (a_n - a_{n-1}) / dt.
    fn drive_image(&self, k: usize, order: usize) -> DriveInputs {
        if order == 0 {
            self.images.get_or_init(|| self.compute_images())[k]
        } else {
            self.image_rates.get_or_init(|| self.compute_image_rates())[k][order - 1]
        }
    }

    /// Drive `k`'s connector outputs (`drive_vr(k) + 10..=+20`: the torque command, then the
    /// ten motions) in value-reference order, for `order` 0 (their values, as
    /// [`Run::output`]) or 1 and 2 (their derivatives, as [`Run::output_derivative`]: 0 for the
    /// command, held over each internal step).
    fn connector_block(&self, k: usize, order: usize) -> [f64; CONNECTOR_OUTPUTS] {
        let mut block = self.drive_image(k, order).to_array();
        block[0] = if order == 0 {
            self.saved.pending_torque_nm
        } else {
            0.0
        };
        block
    }

    /// The drive and the place in its connector block of the `n` consecutive value references
    /// from `first`, if they all lie in one drive's connector outputs.
    fn connector_run(first: u32, n: usize) -> Option<(usize, usize)> {
        let k = (first / 100).checked_sub(1)? as usize;
        if k >= AXLES {
            return None;
        }
        let local = (first - drive_vr(k)) as usize;
        (local >= CONNECTOR_FIRST && local + n <= CONNECTOR_FIRST + CONNECTOR_OUTPUTS)
            .then_some((k, local - CONNECTOR_FIRST))
    }

    /// Every drive's inputs (see [`Run::drive_image`]).
    fn compute_images(&self) -> [DriveInputs; AXLES] {
        let z = &self.saved.zhai;
        let vehicle = self.system.core.vehicle();
        let b = BODY_DOFS;
        std::array::from_fn(|j| vehicle.drive_inputs(j, &z.u()[..b], &z.v()[..b], 0.0))
    }

    /// Every drive's input rates of orders 1 and 2 (see [`Run::drive_image`]).
    fn compute_image_rates(&self) -> [[DriveInputs; 2]; AXLES] {
        let z = &self.saved.zhai;
        let (v, a, previous) = (z.v(), z.a(), z.a_prev());
        let dt = z.step_size();
        let jerk: [f64; BODY_DOFS] = std::array::from_fn(|i| (a[i] - previous[i]) / dt);
        let vehicle = self.system.core.vehicle();
        let b = BODY_DOFS;
        std::array::from_fn(|j| {
            [
                vehicle.drive_inputs(j, &v[..b], &a[..b], 0.0),
                vehicle.drive_inputs(j, &a[..b], &jerk, 0.0),
            ]
        })
    }

    /// See [`LocomotiveTrack::output_derivative`].
    fn output_derivative(&self, vr: u32, order: u32) -> Option<f64> {
        let z = &self.saved.zhai;
        let (v, a, previous) = (z.v(), z.a(), z.a_prev());
        let carbody_jerk = (a[CARBODY + X] - previous[CARBODY + X]) / z.step_size();
        match (vr, order) {
            (VR_VEHICLE_SPEED, 1) => return Some(a[CARBODY + X]),
            (VR_VEHICLE_SPEED, 2) => return Some(carbody_jerk),
            (VR_VEHICLE_POSITION, 1) => return Some(v[CARBODY + X]),
            (VR_VEHICLE_POSITION, 2) => return Some(a[CARBODY + X]),
            (_, 1 | 2) => {}
            _ => return None,
        }
        let k = (vr / 100).checked_sub(1)? as usize;
        if k >= AXLES {
            return None;
        }
        let d = self.drive_image(k, order as usize);
        Some(match vr - drive_vr(k) {
            10 => 0.0,
            11 => d.gear_angle_rad,
            12 => d.gear_speed_rad_s,
            13 => d.gear_center_x_m,
            14 => d.gear_center_z_m,
            15 => d.gear_center_vx_m_s,
            16 => d.gear_center_vz_m_s,
            17 => d.pinion_center_x_m,
            18 => d.pinion_center_z_m,
            19 => d.pinion_center_vx_m_s,
            20 => d.pinion_center_vz_m_s,
            _ => return None,
        })
    }

    /// Whether every output [`Run::output`] gives is finite, checked on the values the outputs
    /// are made of (the layer's check after each step, without decoding the 77 outputs one by
    /// one): the body DOFs' accelerations, the carbody's speed and position, the torque command,
    /// the drives' connector images and the wheelsets' wheel loads and creep forces.
    fn outputs_finite(&self) -> bool {
        let z = &self.saved.zhai;
        let contact = self.system.core.contact().contacts_per_wheelset();
        let images = self.images.get_or_init(|| self.compute_images());
        z.a()[..BODY_DOFS].iter().all(|x| x.is_finite())
            && z.v()[CARBODY + X].is_finite()
            && (self.start_position_m + z.u()[CARBODY + X]).is_finite()
            && self.saved.pending_torque_nm.is_finite()
            && images
                .iter()
                .all(|d| d.to_array().iter().all(|x| x.is_finite()))
            && self
                .system
                .core
                .last_contact()
                .forces
                .iter()
                .all(|f| (f.normal_n / contact).is_finite() && f.creep_n.is_finite())
    }

    /// The value of output `vr`, if it is one. Decoded once: the drive block `k` and the place
    /// in it, or the body outputs above the blocks (this is on every communication step's path).
    fn output(&self, vr: u32) -> Option<f64> {
        let z = &self.saved.zhai;
        if vr >= VR_CARBODY {
            return match vr {
                VR_VEHICLE_SPEED => Some(z.v()[CARBODY + X]),
                VR_VEHICLE_POSITION => Some(self.start_position_m + z.u()[CARBODY + X]),
                _ => acceleration_dof(vr).map(|dof| z.a()[dof]),
            };
        }
        let k = (vr / 100).checked_sub(1)? as usize;
        if k >= AXLES {
            return None;
        }
        let local = vr - drive_vr(k);
        if (11..=20).contains(&local) {
            let inputs = &self.images.get_or_init(|| self.compute_images())[k];
            return Some(match local {
                11 => inputs.gear_angle_rad,
                12 => inputs.gear_speed_rad_s,
                13 => inputs.gear_center_x_m,
                14 => inputs.gear_center_z_m,
                15 => inputs.gear_center_vx_m_s,
                16 => inputs.gear_center_vz_m_s,
                17 => inputs.pinion_center_x_m,
                18 => inputs.pinion_center_z_m,
                19 => inputs.pinion_center_vx_m_s,
                _ => inputs.pinion_center_vz_m_s,
            });
        }
        Some(match local {
            10 => self.saved.pending_torque_nm,
            30..=33 => z.a()[acceleration_dof(vr)?],
            // Wheel load Q of one wheel: the wheelset's normal force over its contacts.
            34 => {
                self.system.core.last_contact().forces[k].normal_n
                    / self.system.core.contact().contacts_per_wheelset()
            }
            35 => self.system.core.last_contact().forces[k].creep_n,
            _ => return None,
        })
    }
}

fn input_field(loads: &mut DriveLoads, i: u32) -> Option<&mut f64> {
    Some(match i {
        0 => &mut loads.gear_force_x_n,
        1 => &mut loads.gear_force_z_n,
        2 => &mut loads.gear_torque_nm,
        3 => &mut loads.pinion_force_x_n,
        4 => &mut loads.pinion_force_z_n,
        _ => return None,
    })
}

/// The documentation/index.html text of the FMU.
const DOCUMENTATION: &str = include_str!("documentation.html");

/// Input derivatives of the drive loads (canInterpolateInputs; docs/cosimulation.md): inside a
/// step each load follows its Taylor polynomial from the communication point, evaluated at every
/// internal sub-step; at the end of the step the polynomial's value becomes the input and the
/// derivatives are forgotten (zero-order hold until the master sets new ones).
impl LocomotiveTrack {
    /// Highest input derivative order taken (as GearTransmission's maxOutputDerivativeOrder).
    pub(crate) const INPUT_DERIVATIVE_ORDER: usize = 8;

    fn no_input_derivatives() -> InputDerivatives {
        InputDerivatives::new(AXLES * LOAD_INPUTS, Self::INPUT_DERIVATIVE_ORDER)
    }

    fn no_airgap_derivatives() -> InputDerivatives {
        InputDerivatives::new(AXLES, Self::INPUT_DERIVATIVE_ORDER)
    }

    /// Derivative slot of drive-load input `vr`.
    fn load_slot(vr: u32) -> Option<usize> {
        let k = (vr / 100).checked_sub(1)? as usize;
        let local = vr.checked_sub(drive_vr(k.min(AXLES)))?;
        (k < AXLES && (local as usize) < LOAD_INPUTS).then_some(k * LOAD_INPUTS + local as usize)
    }

    /// The drive and the place among its load inputs of the `n` consecutive value references
    /// from `first`, if they all are load inputs of one drive.
    fn load_run(first: u32, n: usize) -> Option<(usize, usize)> {
        let k = (first / 100).checked_sub(1)? as usize;
        if k >= AXLES {
            return None;
        }
        let at = (first - drive_vr(k)) as usize;
        (at + n <= LOAD_INPUTS).then_some((k, at))
    }

    /// Drive of the air-gap torque input `vr`, if it is one.
    fn airgap_drive(vr: u32) -> Option<usize> {
        let k = (vr / 100).checked_sub(1)? as usize;
        (k < AXLES && vr == drive_vr(k) + IN_AIRGAP_TORQUE).then_some(k)
    }

    fn set_load_derivative(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        let (derivatives, slot) = match (Self::load_slot(vr), Self::airgap_drive(vr)) {
            (Some(slot), _) => (&mut self.input_derivatives, slot),
            (None, Some(k)) => (&mut self.airgap_derivatives, k),
            _ => return Err(ModelError::UnknownReference { kind: "Real", vr }),
        };
        derivatives
            .set(slot, order as usize, value)
            .map_err(|e| ModelError::Failed(format!("input {vr}: {e}")))
    }

    /// fmi2GetRealOutputDerivatives (orders 1 and 2) of the drive[k] connector outputs and of the
    /// vehicle speed and position, from the integrator's state: positions give their velocities and
    /// accelerations, velocities their accelerations and the jerk of the last internal step,
    /// (a_n - a_{n-1}) / dt; the motor torque command, held over each internal step, has none (0).
    /// The measured responses (accelerations, contact forces) have no derivatives.
    fn output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        let Some(run) = &self.run else {
            return Ok(0.0);
        };
        run.output_derivative(vr, order).ok_or_else(|| {
            ModelError::Failed(format!(
                "output {vr}: no derivative of order {order} (LocomotiveTrack gives the output \
                 derivatives of the drive[k] connector outputs and of vehicle.speed/position only)"
            ))
        })
    }

    /// After fmi2SetReal: new drive loads reach the accelerations (the measured outputs) now,
    /// not only at the next step.
    fn refresh_after_inputs(&mut self) -> Result<(), ModelError> {
        if let Some(run) = &mut self.run
            && run.saved.inputs_changed
        {
            run.refresh(&self.inputs)?;
        }
        Ok(())
    }

    /// A parameter changed: a state built in Initialization Mode no longer matches it.
    fn parameter_changed(&mut self) {
        if self.preview {
            self.run = None;
            self.preview = false;
        }
    }

    /// After a step of `h`: the interpolated loads become the inputs, the derivatives are spent.
    fn end_interpolation(&mut self, h: f64) {
        if self.input_derivatives.is_set() {
            let held = self.inputs;
            interpolated_loads(&mut self.inputs, &held, &self.input_derivatives, h);
            self.input_derivatives.clear();
        }
        if self.airgap_derivatives.is_set() {
            for (k, x) in self.airgap_nm.iter_mut().enumerate() {
                *x = self.airgap_derivatives.value(k, *x, h);
            }
            self.airgap_derivatives.clear();
        }
    }
}

/// Drive-load inputs per drive (gear force x/z, gear torque, pinion force x/z).
const LOAD_INPUTS: usize = 5;
/// Connector outputs per drive (torque command and ten motions, at `drive_vr(k) + 10..=+20`:
/// a GearTransmission's eleven inputs in their order).
const CONNECTOR_OUTPUTS: usize = 11;
/// Offset of the first connector output from `drive_vr(k)`.
const CONNECTOR_FIRST: usize = 10;

/// The five load inputs of `loads` in value-reference order (as [`input_field`]).
fn load_array(loads: &DriveLoads) -> [f64; LOAD_INPUTS] {
    [
        loads.gear_force_x_n,
        loads.gear_force_z_n,
        loads.gear_torque_nm,
        loads.pinion_force_x_n,
        loads.pinion_force_z_n,
    ]
}

/// Sets the five load inputs of `loads` from [`load_array`]'s order (the motor torque kept).
fn set_load_array(loads: &mut DriveLoads, x: [f64; LOAD_INPUTS]) {
    loads.gear_force_x_n = x[0];
    loads.gear_force_z_n = x[1];
    loads.gear_torque_nm = x[2];
    loads.pinion_force_x_n = x[3];
    loads.pinion_force_z_n = x[4];
}

/// `loads` (motor torques kept) = the inputs `inputs` at the communication point followed `tau`
/// seconds along their Taylor polynomials.
fn interpolated_loads(
    loads: &mut [DriveLoads; AXLES],
    inputs: &[DriveLoads; AXLES],
    derivatives: &InputDerivatives,
    tau: f64,
) {
    // The powers of tau once for the 20 loads (a division per order, not per load and order).
    let mut weights = [0.0; LocomotiveTrack::INPUT_DERIVATIVE_ORDER];
    let orders = derivatives.weights(tau, &mut weights);
    let weights = &weights[..orders];
    for (k, (load, input)) in loads.iter_mut().zip(inputs).enumerate() {
        let mut input = *input;
        for local in 0..LOAD_INPUTS {
            let x0 = *input_field(&mut input, local as u32).unwrap_or(&mut 0.0);
            if let Some(field) = input_field(load, local as u32) {
                *field = derivatives.value_with(k * LOAD_INPUTS + local, x0, weights);
            }
        }
    }
}

impl FmuModel for LocomotiveTrack {
    const MODEL_IDENTIFIER: &'static str = "LocomotiveTrack";
    const CAN_INTERPOLATE_INPUTS: bool = true;
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 2;

    fn get_real_output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        self.output_derivative(vr, order)
    }

    fn real_inputs_set(&mut self) -> Result<(), ModelError> {
        self.refresh_after_inputs()
    }

    fn get_real_run(&self, first: u32, out: &mut [f64]) -> Result<(), ModelError> {
        // A drive's connector outputs, read every step as one run: copied from its image.
        if let Some(run) = &self.run
            && let Some((k, at)) = Run::connector_run(first, out.len())
        {
            out.copy_from_slice(&run.connector_block(k, 0)[at..at + out.len()]);
            return Ok(());
        }
        each::get_real(self, first, out)
    }

    fn set_real_run(&mut self, first: u32, values: &[f64]) -> Result<(), ModelError> {
        // A drive's five load inputs, set every step as one run.
        if let Some((k, at)) = Self::load_run(first, values.len()) {
            // As `set_real` input by input: a value equal to the held one (0.0 and -0.0
            // included) leaves it, and the accelerations, as they are.
            let mut loads = load_array(&self.inputs[k]);
            let mut changed = false;
            for (held, &x) in loads[at..].iter_mut().zip(values) {
                if *held != x {
                    *held = x;
                    changed = true;
                }
            }
            if changed {
                set_load_array(&mut self.inputs[k], loads);
                if let Some(run) = &mut self.run {
                    run.saved.inputs_changed = true;
                }
            }
            return Ok(());
        }
        each::set_real(self, first, values)
    }

    fn set_real_input_derivative_run(
        &mut self,
        first: u32,
        order: u32,
        values: &[f64],
    ) -> Result<(), ModelError> {
        if let Some((k, at)) = Self::load_run(first, values.len()) {
            for ((vr, slot), &x) in (first..).zip(k * LOAD_INPUTS + at..).zip(values) {
                self.input_derivatives
                    .set(slot, order as usize, x)
                    .map_err(|e| ModelError::Failed(format!("input {vr}: {e}")))?;
            }
            return Ok(());
        }
        each::set_real_input_derivative(self, first, order, values)
    }

    fn get_real_output_derivative_run(
        &self,
        first: u32,
        order: u32,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        if let Some(run) = &self.run
            && (1..=2).contains(&order)
            && let Some((k, at)) = Run::connector_run(first, out.len())
        {
            out.copy_from_slice(&run.connector_block(k, order as usize)[at..at + out.len()]);
            return Ok(());
        }
        each::get_real_output_derivative(self, first, order, out)
    }

    fn real_outputs_finite(&self) -> Option<bool> {
        // Before initialisation every output reads 0 (the layer's scan is cheap enough then).
        self.run.as_ref().map(Run::outputs_finite)
    }

    fn set_real_input_derivative(
        &mut self,
        vr: u32,
        order: u32,
        value: f64,
    ) -> Result<(), ModelError> {
        self.set_load_derivative(vr, order, value)
    }

    fn info() -> ModelInfo {
        ModelInfo {
            name: "LocomotiveTrack",
            description: "Bo-Bo locomotive on Zhai's ballasted track with rail irregularity; the four traction drives are external (drive[k] connectors)",
            documentation_html: DOCUMENTATION,
            version: env!("CARGO_PKG_VERSION"),
            start_time_s: 0.0,
            stop_time_s: 1.0,
            step_size_s: 1e-4,
        }
    }

    fn variables() -> Vec<Variable> {
        super::variables::variables()
    }

    fn new() -> Self {
        Self {
            params: LocomotiveTrackParams::default(),
            inputs: [DriveLoads::default(); AXLES],
            input_derivatives: Self::no_input_derivatives(),
            airgap_nm: [0.0; AXLES],
            airgap_derivatives: Self::no_airgap_derivatives(),
            run: None,
            preview: false,
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        // Every parameter lies below the drive blocks (variables.rs), so the outputs and inputs
        // read on every communication step skip the parameter table.
        if vr < FIRST_BLOCK_VR {
            return parameter::get_real(&PARAMETERS, &self.params, vr)
                .ok_or(ModelError::UnknownReference { kind: "Real", vr });
        }
        if let Some(k) = Self::airgap_drive(vr) {
            return Ok(self.airgap_nm[k]);
        }
        if let Some(k) = (vr / 100).checked_sub(1).map(|k| k as usize)
            && k < AXLES
            && vr - drive_vr(k) < 5
        {
            let mut loads = self.inputs[k];
            return Ok(*input_field(&mut loads, vr - drive_vr(k)).unwrap_or(&mut 0.0));
        }
        match &self.run {
            Some(run) => run.output(vr),
            None => Self::variables()
                .iter()
                .any(|v| v.vr == vr && v.class.var_type == VarType::Real)
                .then_some(0.0),
        }
        .ok_or(ModelError::UnknownReference { kind: "Real", vr })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        // Parameters lie below the drive blocks: the inputs set on every step skip the table.
        if vr < FIRST_BLOCK_VR {
            let before = parameter::get_real(&PARAMETERS, &self.params, vr);
            if !parameter::set_real(&PARAMETERS, &mut self.params, vr, value) {
                return Err(ModelError::UnknownReference { kind: "Real", vr });
            }
            if before != parameter::get_real(&PARAMETERS, &self.params, vr) {
                self.parameter_changed();
            }
            return Ok(());
        }
        if let Some(k) = Self::airgap_drive(vr) {
            // Read at the next step's sub-steps only (no output depends on it at once).
            self.airgap_nm[k] = value;
            return Ok(());
        }
        let k = (vr / 100).checked_sub(1).map(|k| k as usize);
        let field = k
            .filter(|&k| k < AXLES)
            .and_then(|k| input_field(&mut self.inputs[k], vr - drive_vr(k)))
            .ok_or(ModelError::UnknownReference { kind: "Real", vr })?;
        if *field != value {
            *field = value;
            if let Some(run) = &mut self.run {
                run.saved.inputs_changed = true;
            }
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        parameter::get_integer(&PARAMETERS, &self.params, vr).ok_or(ModelError::UnknownReference {
            kind: "Integer",
            vr,
        })
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        let before = parameter::get_integer(&PARAMETERS, &self.params, vr);
        if parameter::set_integer(&PARAMETERS, &mut self.params, vr, value) {
            if before != Some(value) {
                self.parameter_changed();
            }
            Ok(())
        } else {
            Err(ModelError::UnknownReference {
                kind: "Integer",
                vr,
            })
        }
    }

    fn update_initial_outputs(&mut self, _log: &mut dyn ModelLog) -> Result<(), ModelError> {
        if self.run.is_none() {
            self.run = Some(Run::start(&self.params).map_err(sim_failure)?);
            self.preview = true;
        }
        self.refresh_after_inputs()
    }

    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> Result<(), ModelError> {
        let run = match self.run.take() {
            Some(run) if self.preview => run,
            _ => Run::start(&self.params).map_err(sim_failure)?,
        };
        self.preview = false;
        if log.enabled(LogKind::Info) {
            let track = run.system.core.track().track();
            log.log(
                LogKind::Info,
                &format!(
                    "LocomotiveTrack: {} DOFs ({} track: {} sleepers, {} rail modes, {:.1} m)",
                    run.saved.zhai.u().len(),
                    track.dofs(),
                    track.sleeper_count(),
                    track.mode_count(),
                    track.length_m()
                ),
            );
        }
        self.run = Some(run);
        // The outputs (accelerations) of the inputs set so far, as in Initialization Mode.
        self.refresh_after_inputs()
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn ModelLog) -> Result<(), ModelError> {
        let Some(run) = &mut self.run else {
            return Err(ModelError::Failed("do_step before initialisation".into()));
        };
        run.advance(
            &self.params,
            &self.inputs,
            &self.input_derivatives,
            (&self.airgap_nm, &self.airgap_derivatives),
            t,
            h,
        )?;
        self.end_interpolation(h);
        Ok(())
    }
}

#[cfg(test)]
mod finite_output_tests {
    use super::*;
    use crate::fmi::Causality;
    use crate::fmi::model::NullLog;

    /// The layer's own check: every Real output read one by one.
    fn every_output_finite(m: &LocomotiveTrack) -> bool {
        LocomotiveTrack::variables()
            .iter()
            .filter(|v| v.class.causality == Causality::Output && v.class.var_type == VarType::Real)
            .all(|v| m.get_real(v.vr).unwrap().is_finite())
    }

    /// Makes one source of the outputs non-finite.
    type Poison = fn(&mut Run);

    fn stepped() -> LocomotiveTrack {
        let mut m = LocomotiveTrack::new();
        m.exit_initialization_mode(&mut NullLog).unwrap();
        m.do_step(0.0, 1e-4, &mut NullLog).unwrap();
        m
    }

    #[test]
    fn runs_of_outputs_read_what_each_output_reads() {
        let mut m = stepped();
        m.do_step(1e-4, 1e-4, &mut NullLog).unwrap();
        let real = |v: &Variable| v.class.var_type == VarType::Real;
        let vrs: Vec<u32> = LocomotiveTrack::variables()
            .iter()
            .filter(|v| real(v) && v.vr >= FIRST_BLOCK_VR)
            .map(|v| v.vr)
            .collect();
        let mut runs = 0;
        for (i, &first) in vrs.iter().enumerate() {
            // every run of consecutive references from `first`, up to 12 long
            let n_max = vrs[i..]
                .iter()
                .enumerate()
                .take_while(|&(j, &vr)| vr == first + j as u32)
                .count()
                .min(12);
            for n in 1..=n_max {
                let mut got = vec![0.0; n];
                m.get_real_run(first, &mut got).unwrap();
                let each: Vec<f64> = (first..first + n as u32)
                    .map(|vr| m.get_real(vr).unwrap())
                    .collect();
                assert_eq!(got, each, "values of {first}..+{n}");
                for order in 1..=2 {
                    let each: Result<Vec<f64>, _> = (first..first + n as u32)
                        .map(|vr| m.get_real_output_derivative(vr, order))
                        .collect();
                    let mut got = vec![0.0; n];
                    let run = m.get_real_output_derivative_run(first, order, &mut got);
                    match each {
                        Ok(each) => assert_eq!(got, each, "order {order} of {first}..+{n}"),
                        Err(e) => assert_eq!(run.unwrap_err().to_string(), e.to_string()),
                    }
                }
                runs += 1;
            }
        }
        // the four connector blocks of eleven at least
        assert!(runs > 4 * 66, "{runs} runs");
        // runs of load inputs: the same inputs, derivatives and refresh flag as one by one
        for k in 0..AXLES {
            for at in 0..LOAD_INPUTS {
                for n in 1..=LOAD_INPUTS - at {
                    let first = drive_vr(k) + at as u32;
                    // one value unchanged (-0.0 over 0.0 counts as unchanged), the rest new
                    let new: Vec<f64> = (0..n)
                        .map(|i| if i == 0 { -0.0 } else { 1e3 * (i + k) as f64 })
                        .collect();
                    let (mut run, mut each) = (stepped(), stepped());
                    run.set_real_run(first, &new).unwrap();
                    for (vr, &x) in (first..).zip(&new) {
                        each.set_real(vr, x).unwrap();
                    }
                    for vr in drive_vr(k)..drive_vr(k) + LOAD_INPUTS as u32 {
                        let (a, b) = (run.get_real(vr).unwrap(), each.get_real(vr).unwrap());
                        assert_eq!(a.to_bits(), b.to_bits(), "input {vr} after {first}..+{n}");
                    }
                    let flag = |m: &LocomotiveTrack| m.run.as_ref().unwrap().saved.inputs_changed;
                    assert_eq!(flag(&run), flag(&each), "{first}..+{n}");
                    for order in 1..=3 {
                        let (mut run, mut each) = (stepped(), stepped());
                        run.set_real_input_derivative_run(first, order, &new)
                            .unwrap();
                        for (vr, &x) in (first..).zip(&new) {
                            each.set_real_input_derivative(vr, order, x).unwrap();
                        }
                        assert_eq!(run.input_derivatives, each.input_derivatives);
                    }
                }
            }
        }
        // and their values are not all zero (a run that copied nothing would pass above)
        let mut block = [0.0; CONNECTOR_OUTPUTS];
        m.get_real_output_derivative_run(drive_vr(0) + 10, 1, &mut block)
            .unwrap();
        assert!(block.iter().any(|&x| x != 0.0), "{block:?}");
    }

    #[test]
    fn the_fast_finite_check_sees_every_source_of_the_outputs() {
        assert_eq!(LocomotiveTrack::new().real_outputs_finite(), None);
        let m = stepped();
        assert_eq!(m.real_outputs_finite(), Some(true));
        assert!(every_output_finite(&m));
        // Each source of the outputs made non-finite in turn: the fast check must say so (the
        // layer then scans the outputs and names the culprit), and the scan must agree.
        let poisons: [(&str, Poison); 6] = [
            ("torque command", |r| r.saved.pending_torque_nm = f64::NAN),
            ("car body position", |r| r.start_position_m = f64::INFINITY),
            ("a motor's acceleration", |r| {
                r.saved.zhai.state_mut()[2][dofs::motor(2) + X] = f64::NAN
            }),
            ("a wheelset's displacement (the drive images)", |r| {
                r.saved.zhai.state_mut()[0][dofs::wheelset(3) + X] = f64::NAN;
                r.images = std::cell::OnceCell::new();
            }),
            ("a wheel load", |r| {
                r.system.core.last_contact_mut().forces[1].normal_n = f64::NAN
            }),
            ("a creep force", |r| {
                r.system.core.last_contact_mut().forces[3].creep_n = f64::INFINITY
            }),
        ];
        for (what, poison) in poisons {
            let mut m = stepped();
            poison(m.run.as_mut().unwrap());
            assert_eq!(m.real_outputs_finite(), Some(false), "{what}");
            assert!(!every_output_finite(&m), "{what}: no output shows it");
        }
    }
}
