//! Running a scenario in memory: build, initial state, time loop with the traction controller,
//! channel recording, summary.

use std::time::Instant;

use serde::Serialize;

use super::assembly::{MonolithicLocomotive, SimError, VehicleTrackCore};
use super::channels::{ChannelSink, Channels, sample_row};
use super::scenario::{Model, RunSettings, Scenario, ValidatedScenario};
use super::track_model::TrackModel;
use super::zhai_track::ZhaiTrack;
use crate::InputError;
use crate::contact::ContactModel;
use crate::drive::{DriveUnit, MeshStiffness};
use crate::gear::TvmsTable;
use crate::integrate::{StepError, Zhai, check_step};
use crate::irregularity::IrregularityProfile;
use crate::signal::decimate::Decimator;
use crate::vehicle::dofs::{self, AXLES, BODY_DOFS, ROT};
use crate::vehicle::traction::train_resistance_n;
use crate::vehicle::{SpeedController, TractionCharacteristic, Vehicle, VehicleLoads};

/// Statistics of one channel over the run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelStats {
    /// Channel name.
    pub name: String,
    /// Unit.
    pub unit: &'static str,
    /// Largest absolute value.
    pub max_abs: f64,
    /// Root mean square.
    pub rms: f64,
    /// Mean.
    pub mean: f64,
}

/// Figures of a run.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct RunSummary {
    /// Simulated time (s).
    pub simulated_s: f64,
    /// Wall time of the time loop (s).
    pub wall_s: f64,
    /// Simulated seconds per wall second.
    pub real_time_factor: f64,
    /// Integration steps.
    pub steps: u64,
    /// Integration step (s).
    pub step_s: f64,
    /// Degrees of freedom (37 vehicle + track).
    pub dofs: usize,
    /// Highest circular frequency bound used for the step check (rad/s).
    pub highest_circular_frequency_rad_s: f64,
    /// Static axle loads at the start, per wheelset (N): the weight each wheelset puts on the
    /// rails (211-227 kN for the reference locomotive; called `static_wheel_loads_n` before
    /// issue 14).
    pub static_axle_loads_n: [f64; AXLES],
    /// Static wheel loads Q at the start, per wheelset (N): the axle load over the wheelset's
    /// wheels (contacts), the load of one wheel.
    pub static_wheel_loads_q_n: [f64; AXLES],
    /// Steady motor torque at the start (N m).
    pub initial_motor_torque_nm: f64,
    /// Statistics of the main channels (accelerations, forces, DTE, torque).
    pub channels: Vec<ChannelStats>,
}

/// Channels and figures of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// The recorded channels.
    pub channels: Channels,
    /// The figures.
    pub summary: RunSummary,
}

/// The Zhai track of a scenario ([`ZhaiTrack::for_run`]): by default a window that travels with
/// the vehicle (`[track] model = "window"`), or (`model = "full"`) a full track long enough for
/// the vehicle to run `speed x duration` with the end margins.
pub(crate) fn scenario_track(s: &ValidatedScenario) -> Result<ZhaiTrack, InputError> {
    let model = s.model();
    ZhaiTrack::for_run(model.track().clone(), model.wheel_span_m(), s.distance_m()).map_err(|e| {
        if e.field == "track length [m]" {
            InputError::new(
                "duration_s",
                s.run().duration_s(),
                format!("the run needs too long a track: {} {}", e.value, e.limit),
            )
        } else {
            e
        }
    })
}

/// Length of the full track ([`crate::track::TrackModelKind::Full`]) that [`scenario_track`] builds for `s`
/// before rounding (m): the wheel span, the run's distance and both end margins. A co-simulation
/// of a full-track scenario gives the LocomotiveTrack FMU this `track.length` so that both
/// solvers run on the same rail and sleepers; the default moving window needs no length.
pub fn run_track_length_m(s: &Scenario) -> Result<f64, SimError> {
    let v = s.validate()?;
    Ok(full_track_length_m(v.model(), v.distance_m()))
}

/// The wheel span, a run of `distance_m` and both end margins of `model` (m).
fn full_track_length_m(model: &Model, distance_m: f64) -> f64 {
    model.wheel_span_m() + distance_m + 2.0 * model.track().end_margin_m
}

/// Shortest length of line the rail irregularity covers before it repeats (m): 1.5 km, made
/// 2^16 samples (1638.4 m) at the default 0.025 m spacing. Every run up to that length sees the
/// same rail for the same seed, whatever its duration, solver (`simulate`, `cosim`, the
/// LocomotiveTrack FMU, which does not know the run's length) or track model; a longer `simulate`
/// run gets a profile covering its whole length ([`irregularity_length_m`]), while the FMU's
/// repeats (periodic and continuous across the period).
pub(crate) const IRREGULARITY_LENGTH_M: f64 = 1500.0;

/// Length of line the irregularity of `model` covers for a run of `distance_m` (m): the full
/// track of the run ([`run_track_length_m`]), at least [`IRREGULARITY_LENGTH_M`].
pub fn irregularity_length_m(model: &Model, distance_m: f64) -> f64 {
    full_track_length_m(model, distance_m).max(IRREGULARITY_LENGTH_M)
}

/// The four drive units of a model (drive 1 carries the crack, 2 to 4 are healthy): the
/// healthy and the cracked TVMS tables are built once, from the model's one geometry.
pub(crate) fn build_drive_units(model: &Model) -> Result<[DriveUnit<TvmsTable>; AXLES], SimError> {
    let geometry = model.geometry();
    let (healthy, cracked) = model.pair().healthy_and_cracked();
    let (rb1, rb2) = (geometry.pinion.base_radius_m, geometry.gear.base_radius_m);
    let alpha = geometry.pressure_angle_rad;
    let drives = model.drives();
    let [u1, u2, u3, u4] = std::array::from_fn(|k| {
        let table = if k == 0 { &cracked } else { &healthy };
        DriveUnit::new(drives[k].clone(), table.clone(), rb1, rb2, alpha)
    });
    Ok([u1?, u2?, u3?, u4?])
}

/// The vehicle of a model (its motors laid out along the drives' lines of centres).
pub(crate) fn build_vehicle(model: &Model) -> Result<Vehicle, SimError> {
    Ok(Vehicle::new(model.vehicle().clone(), model.motor_layout())?)
}

/// The core (bodies, `track`, contacts, irregularity) of a model, its rearmost wheelset at
/// `rear_wheel_start_m` on the track and its coupler force set to the train resistance at the
/// target speed. Fails (naming `duration_s`) if a run of `duration_s` at the model's speed does
/// not fit on the track (the run covers `distance_m`, `speed x duration` at constant speed, more
/// or less along a speed profile); `duration_s = distance_m = 0` asks only that the locomotive
/// fits.
pub(crate) fn build_core<T: TrackModel>(
    model: &Model,
    track: T,
    rear_wheel_start_m: f64,
    duration_s: f64,
    distance_m: f64,
) -> Result<VehicleTrackCore<T>, SimError> {
    let vehicle = build_vehicle(model)?;
    let contact = ContactModel::new(model.contact())?;
    let wheel_span = model.wheel_span_m();
    let distance = distance_m;
    let needed = rear_wheel_start_m + wheel_span + distance;
    if needed > track.length_m() {
        return Err(InputError::new(
            "duration_s",
            duration_s,
            format!(
                "the run is longer than the track: it needs {needed:.1} m but the track is {:.1} m                  long",
                track.length_m()
            ),
        )
        .into());
    }
    let irregularity = model.irregularity();
    let irregularity_m = irregularity_length_m(model, distance);
    let longest_m = IrregularityProfile::longest_length_m(irregularity);
    if irregularity.class != 0 && irregularity_m > longest_m {
        // Said in the run's terms: the profile's sample count means little to the user.
        return Err(InputError::new(
            "duration_s",
            duration_s,
            format!(
                "the run covers {distance:.0} m and needs {irregularity_m:.0} m of rail \
                 irregularity, more than the {longest_m:.0} m a profile holds (2^23 samples at \
                 irregularity.sample_spacing_m = {} m): shorten the run, lower the speed or \
                 coarsen the spacing",
                irregularity.sample_spacing_m
            ),
        )
        .into());
    }
    let profile = IrregularityProfile::generate(irregularity, irregularity_m)?;
    let mut core = VehicleTrackCore::new(vehicle, track, contact, profile, rear_wheel_start_m);
    core.coupler_force_n = -train_resistance_n(model.traction(), model.speed_m_s());
    Ok(core)
}

/// Builds the monolithic locomotive of a scenario (validated here, once) on its Zhai track, the
/// rearmost wheelset at the track's start position. Returns the model and the track position of
/// the car body at zero displacement.
pub fn build_locomotive(
    s: &Scenario,
) -> Result<(MonolithicLocomotive<ZhaiTrack, TvmsTable>, f64), SimError> {
    build_validated(&s.validate()?)
}

/// [`build_locomotive`] of a validated scenario.
pub(crate) fn build_validated(
    s: &ValidatedScenario,
) -> Result<(MonolithicLocomotive<ZhaiTrack, TvmsTable>, f64), SimError> {
    let track = scenario_track(s)?;
    let start = track.start_position_m();
    assemble(s, track, start)
}

/// [`build_locomotive`] on another track (e.g. [`RigidTrack`](super::RigidTrack) for checks of the vehicle alone).
pub fn build_locomotive_on<T: TrackModel>(
    s: &Scenario,
    track: T,
    rear_wheel_start_m: f64,
) -> Result<(MonolithicLocomotive<T, TvmsTable>, f64), SimError> {
    assemble(&s.validate()?, track, rear_wheel_start_m)
}

/// The locomotive of a validated scenario on `track`: drive units, then the core.
fn assemble<T: TrackModel>(
    s: &ValidatedScenario,
    track: T,
    rear_wheel_start_m: f64,
) -> Result<(MonolithicLocomotive<T, TvmsTable>, f64), SimError> {
    let model = s.model();
    let units = build_drive_units(model)?;
    let core = build_core(
        model,
        track,
        rear_wheel_start_m,
        s.run().duration_s(),
        s.distance_m(),
    )?;
    let rear_to_cg = -model.vehicle().wheelset_offset_m(AXLES - 1);
    Ok((
        MonolithicLocomotive::new(core, units),
        rear_wheel_start_m + rear_to_cg,
    ))
}

/// Upper bound of the highest circular frequency (rad/s) of the coupled model, for the step
/// check. In mass-normalised coordinates the stiffness is a sum of symmetric parts, and the
/// largest eigenvalue of a sum is at most the sum of the largest eigenvalues (Weyl):
///
/// `omega_max^2 <= max(lambda_suspension, lambda_track) + lambda_mesh + lambda_contact`,
///
/// - `lambda_suspension`: Gershgorin discs of `M^-1 K` of the vehicle suspension (stiffness
///   columns from the force function); the vehicle and the track share no spring, so their
///   block-diagonal union has the larger of the two;
/// - `lambda_track`: [`TrackModel::highest_circular_frequency`] squared;
/// - `lambda_mesh`: each mesh spring is rank one, `k_max |c|^2` with
///   `|c|^2 = r_b1^2/I_r + r_b2^2/J_w + 1/m_w + 1/m_m + l_p^2/J_m` (`l_p` the lever of the pinion
///   centre about the motor's centre of gravity along the line of action); the drives share no
///   coordinate, so the largest drive counts;
/// - `lambda_contact`: the linearised Hertz springs `k_j` (static loads) between each wheelset mass
///   and the rail under it: `sum_j k_j c_j c_j^T` with `c_j = [e_j / sqrt(m_w); -sqrt(s) z_j]`
///   (the modelled rail takes the share `s` of the load, so its modal masses weigh `1/s` [`crate::track::RAIL_SHARE`]), whose nonzero
///   eigenvalues are those of the 4x4 matrix `sqrt(k_i k_j) (delta_ij / m_w + s G_ij)`, `G` the
///   rail-shape Gram matrix at the wheels ([`TrackModel::rail_shape_gram`]): the Hertz spring
///   against the rail's modal mass.
pub(crate) fn highest_circular_frequency<T: TrackModel, K: MeshStiffness>(
    loco: &MonolithicLocomotive<T, K>,
    wheel_loads_n: &[f64; AXLES],
    mesh_stiffness_max_n_m: f64,
) -> Result<f64, InputError> {
    let vehicle = loco.core.vehicle();
    let zero = [0.0; BODY_DOFS];
    let loads = VehicleLoads::default();
    let mut f0 = [0.0; BODY_DOFS];
    vehicle.forces(&zero, &zero, &loads, &mut f0);
    let mut row_sum = [0.0; BODY_DOFS];
    let mut f1 = [0.0; BODY_DOFS];
    for j in 0..BODY_DOFS {
        let mut unit = zero;
        unit[j] = 1.0;
        vehicle.forces(&unit, &zero, &loads, &mut f1);
        for i in 0..BODY_DOFS {
            row_sum[i] += (f0[i] - f1[i]).abs();
        }
    }
    let m = vehicle.masses();
    let suspension = (0..BODY_DOFS)
        .map(|i| row_sum[i] / m[i])
        .fold(0.0, f64::max);
    let track = loco.core.track().highest_circular_frequency().powi(2);

    let p = vehicle.params();
    let mut mesh: f64 = 0.0;
    for (k, unit) in loco.drives.iter().enumerate() {
        let (rb1, rb2) = unit.base_radii_m();
        let n = unit.line_of_action();
        let mut pitch = zero;
        pitch[dofs::motor(k) + ROT] = 1.0;
        let (dx, dz) = vehicle.pinion_centre(k, &pitch);
        let lever = n.project(dx, dz);
        let flex = rb1 * rb1 / unit.params().rotor_inertia_kgm2
            + rb2 * rb2 / p.wheelset_spin_inertia_kgm2
            + 1.0 / p.motor_mass_kg
            + lever * lever / p.motor_pitch_inertia_kgm2
            + 1.0 / p.wheelset_mass_kg;
        mesh = mesh.max(mesh_stiffness_max_n_m * flex);
    }

    let x_m = *loco.core.wheel_origin_m();
    let gram = loco.core.track().rail_shape_gram(&x_m)?;
    let contact = loco.core.contact();
    let k: [f64; AXLES] =
        std::array::from_fn(|j| contact.wheelset_normal_stiffness_n_per_m(wheel_loads_n[j]));
    let share = crate::track::RAIL_SHARE;
    let wheel_rail = nalgebra::Matrix4::from_fn(|i, j| {
        let own = if i == j {
            1.0 / p.wheelset_mass_kg
        } else {
            0.0
        };
        (k[i] * k[j]).sqrt() * (own + share * gram[i][j])
    });
    let contact_max = nalgebra::SymmetricEigen::new(wheel_rail)
        .eigenvalues
        .max()
        .max(0.0);
    Ok((suspension.max(track) + mesh + contact_max).sqrt())
}

/// The integrator's error as a simulation error (time and DOF kept).
fn step_error(e: StepError<SimError>) -> SimError {
    match e {
        StepError::Model { time_s, source } => match source {
            SimError::Input(err) => SimError::Input(InputError::new(
                err.field,
                err.value,
                format!("{} (at t = {time_s} s)", err.limit),
            )),
            other => other,
        },
        StepError::NonFinite {
            time_s,
            dof_name,
            quantity,
            value,
            ..
        } => SimError::NonFinite {
            time_s,
            dof: dof_name,
            quantity,
            value,
        },
        StepError::Input(err) => SimError::Input(err),
    }
}

/// The traction controller's torque command per motor for the next step from the velocities `v`
/// (body layout first): it holds the ground speed (car body speed, as from a radar), not the
/// wheel speed, which exceeds it by the traction creepage; the characteristic limits the torque
/// at the rotor speed the wheelset spins give through the gear ratio (the mean over the four,
/// kinematically; the same in the monolithic run and in the LocomotiveTrack FMU, which does not
/// see the rotors).
pub(crate) fn traction_command(
    controller: &mut SpeedController,
    characteristic: &TractionCharacteristic,
    gear_ratio: f64,
    dt: f64,
    target_m_s: f64,
    v: &[f64],
) -> f64 {
    let rotor_speed =
        gear_ratio * (0..AXLES).map(|k| v[dofs::wheelset(k) + ROT]).sum::<f64>() / AXLES as f64;
    let limit = characteristic.max_torque_nm(rotor_speed);
    controller.update(dt, target_m_s, v[dofs::CARBODY + dofs::X], limit)
}

/// The mass the tractive effort accelerates along a speed profile (kg): every body's mass plus
/// the wheelsets' spin inertia `J / R^2` (the rotors' share is left to the PI controller).
fn moving_mass_kg(s: &Scenario) -> f64 {
    let v = &s.vehicle;
    let r = v.wheel_radius_m;
    v.carbody_mass_kg
        + 2.0 * v.bogie_mass_kg
        + AXLES as f64
            * (v.wheelset_mass_kg + v.motor_mass_kg + v.wheelset_spin_inertia_kgm2 / (r * r))
}

/// Runs a scenario in memory. `progress` receives the completed fraction (0 to 1) a few hundred
/// times per run.
///
/// A short run of the reference locomotive (docs/model.md sections 5 to 9) at 100 km/h, with a
/// 5 mm crack on the pinion of drive 1:
///
/// ```
/// use locogear::simulate::{Scenario, run_scenario};
/// let mut s = Scenario { duration_s: 0.02, ..Default::default() };
/// s.crack.depth_mm = 5.0;
/// let r = run_scenario(&s, &mut |_fraction| {}).unwrap();
/// // Decimated to the 10 kHz default output rate.
/// let t = &r.channels.time_s;
/// assert!(t.windows(2).all(|w| ((w[1] - w[0]) - 1e-4).abs() < 1e-9));
/// // The traction controller holds the speed: 100 km/h = 27.78 m/s.
/// let speed = r.channels.get("vehicle.speed").unwrap();
/// assert!(speed.iter().all(|v| (v - 100.0 / 3.6).abs() < 0.01));
/// // The wheels carry the locomotive's weight (static equilibrium at the start).
/// let v = &s.vehicle;
/// let weight_n = 9.81
///     * (v.carbody_mass_kg + 2.0 * v.bogie_mass_kg + 4.0 * (v.wheelset_mass_kg + v.motor_mass_kg));
/// let carried: f64 = r.summary.static_axle_loads_n.iter().sum();
/// assert!((carried / weight_n - 1.0).abs() < 0.01, "{carried} N of {weight_n} N");
/// // The pinion meshes: its stiffness swings between single and double tooth contact.
/// let k = r.channels.get("drive[1].mesh_stiffness").unwrap();
/// let (lo, hi) = k.iter().fold((f64::MAX, 0.0f64), |(lo, hi), &x| (lo.min(x), hi.max(x)));
/// assert!(hi > 1.2 * lo);
/// ```
pub fn run_scenario(s: &Scenario, progress: &mut dyn FnMut(f64)) -> Result<RunResult, SimError> {
    let (mut loco, start_position) = build_validated(&s.validate()?)?;
    run_locomotive(s, &mut loco, start_position, progress, |_, _| None)
}

/// Runs a scenario, handing every output row to `sink` as it is produced (e.g. a
/// [`CsvChannelWriter`](super::channels::CsvChannelWriter): the memory does not grow with the
/// duration); returns the figures (their channel statistics computed on the way).
pub fn run_scenario_into(
    s: &Scenario,
    progress: &mut dyn FnMut(f64),
    sink: &mut dyn ChannelSink,
) -> Result<RunSummary, SimError> {
    let (mut loco, start_position) = build_locomotive(s)?;
    run_locomotive_into(s, &mut loco, start_position, progress, |_, _| None, sink)
}

/// The time loop over a built model, recording in memory. `perturb(t, u)` sees the
/// displacements after every step and may return new ones to go on from (tests use it to force
/// a failure); pass `|_, _| None` otherwise (the displacements are then not copied).
pub(crate) fn run_locomotive<T: TrackModel, K: MeshStiffness>(
    s: &Scenario,
    loco: &mut MonolithicLocomotive<T, K>,
    start_position_m: f64,
    progress: &mut dyn FnMut(f64),
    perturb: impl FnMut(f64, &[f64]) -> Option<Vec<f64>>,
) -> Result<RunResult, SimError> {
    let steps = (s.duration_s / s.step_s).round() as u64;
    let every =
        RunSettings::new(s.duration_s, s.step_s, s.sample_rate_hz)?.decimation_factor() as u64;
    let mut channels = Channels::with_capacity((steps / every + 1) as usize);
    let summary = run_locomotive_into(s, loco, start_position_m, progress, perturb, &mut channels)?;
    Ok(RunResult { channels, summary })
}

/// Running maxima, sums and sums of squares of the main channels ([`main_channel_stats`]):
/// the same numbers, summed in the same order, without keeping the samples (shared with the
/// co-simulation's output, [`crate::cosim::run_cosim_into`]). Every channel of a row is
/// accumulated (one contiguous pass that vectorises, instead of a gather of the main ones);
/// [`RunningStats::stats`] picks the main channels.
pub(crate) struct RunningStats {
    /// `(channel index, name, unit)` of the main channels.
    main: Vec<(usize, String, &'static str)>,
    max_abs: Vec<f64>,
    sum: Vec<f64>,
    sum_sq: Vec<f64>,
    count: u64,
}

impl RunningStats {
    /// No rows yet.
    pub(crate) fn new() -> Self {
        let specs = super::channels::channel_specs();
        let width = specs.len();
        let main: Vec<_> = specs
            .into_iter()
            .enumerate()
            .filter(|(_, (name, _))| is_main_channel(name))
            .map(|(i, (name, unit))| (i, name, unit))
            .collect();
        Self {
            main,
            max_abs: vec![0.0; width],
            sum: vec![0.0; width],
            sum_sq: vec![0.0; width],
            count: 0,
        }
    }

    /// Adds one row in [`super::channels::channel_specs`] order.
    pub(crate) fn add(&mut self, row: &[f64]) {
        let n = self.sum.len().min(row.len());
        let (max_abs, sum, sum_sq) = (
            &mut self.max_abs[..n],
            &mut self.sum[..n],
            &mut self.sum_sq[..n],
        );
        for (((m, s), q), &x) in max_abs.iter_mut().zip(sum).zip(sum_sq).zip(&row[..n]) {
            *m = m.max(x.abs());
            *s += x;
            *q += x * x;
        }
        self.count += 1;
    }

    /// The statistics of the rows added, as [`main_channel_stats`] of them.
    pub(crate) fn stats(self) -> Vec<ChannelStats> {
        let len = self.count.max(1) as f64;
        self.main
            .into_iter()
            .map(|(i, name, unit)| ChannelStats {
                name,
                unit,
                max_abs: self.max_abs[i],
                rms: (self.sum_sq[i] / len).sqrt(),
                mean: self.sum[i] / len,
            })
            .collect()
    }
}

/// The output path of a run: every integration step's row through the anti-alias decimator
/// ([`Decimator`], docs/model.md section 11.5) to the running statistics and the sink, so that
/// both see the rows at the output rate.
struct OutputPath<'a> {
    decimator: Decimator,
    stats: RunningStats,
    sink: &'a mut dyn ChannelSink,
}

impl OutputPath<'_> {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        let (stats, sink) = (&mut self.stats, &mut *self.sink);
        self.decimator.push(t, row, &mut |t, y| {
            stats.add(y);
            sink.push(t, y)
        })
    }

    fn finish(&mut self) -> std::io::Result<()> {
        let (stats, sink) = (&mut self.stats, &mut *self.sink);
        self.decimator.finish(&mut |t, y| {
            stats.add(y);
            sink.push(t, y)
        })
    }
}

/// The time loop over a built model, every output row handed to `sink` (see [`run_locomotive`]).
/// The rows are the integration's samples low-pass filtered and decimated to
/// `s.sample_rate_hz` (a whole number of steps per sample, checked by [`Scenario::validate`]).
pub fn run_locomotive_into<T: TrackModel, K: MeshStiffness>(
    s: &Scenario,
    loco: &mut MonolithicLocomotive<T, K>,
    start_position_m: f64,
    progress: &mut dyn FnMut(f64),
    mut perturb: impl FnMut(f64, &[f64]) -> Option<Vec<f64>>,
    sink: &mut dyn ChannelSink,
) -> Result<RunSummary, SimError> {
    let speed = s.speed_m_s();
    let radius = s.vehicle.wheel_radius_m;
    let ratio = loco.drives[0].ratio();
    let torque_per_newton = radius / (AXLES as f64 * ratio);
    let pull = -loco.core.coupler_force_n;
    let torque = pull * torque_per_newton;
    let init = loco.initial_state(speed, torque)?;
    let k_max = (0..4096)
        .map(|i| {
            loco.drives[0]
                .stiffness()
                .stiffness_at(i as f64 * std::f64::consts::TAU / 4096.0)
        })
        .fold(0.0, f64::max);
    let omega_max = highest_circular_frequency(loco, &init.wheel_loads_n, k_max)?;
    check_step("step_s", s.step_s, omega_max)?;
    let characteristic = TractionCharacteristic::new(&s.traction, radius, ratio);
    let mut controller = SpeedController::new(&s.traction, speed, pull, torque_per_newton);
    let steps = (s.duration_s / s.step_s).round() as u64;
    let every = RunSettings::new(s.duration_s, s.step_s, s.sample_rate_hz)?.decimation_factor();
    let n = loco.dofs();
    let mut z = Zhai::new(loco, s.step_s, 0.0, &init.u, &init.v).map_err(step_error)?;
    let width = super::channels::channel_specs().len();
    let mut output = OutputPath {
        decimator: Decimator::new(every, width)?,
        stats: RunningStats::new(),
        sink,
    };
    let mut row = Vec::with_capacity(width);
    let mut record =
        |t: f64, loco: &MonolithicLocomotive<T, K>, z: &Zhai| -> Result<(), SimError> {
            sample_row(loco, z.u(), z.v(), z.a(), start_position_m, &mut row);
            output.push(t, &row)?;
            Ok(())
        };
    record(0.0, loco, &z)?;
    let report_every = (steps / 200).max(1);
    let wall = Instant::now();
    let profiled = s.speed_profile.kind != crate::vehicle::SpeedProfileKind::Constant;
    let moving_mass_kg = moving_mass_kg(s);
    for step in 1..=steps {
        let t = step as f64 * s.step_s;
        let t_prev = (step - 1) as f64 * s.step_s;
        if profiled {
            let accel = s
                .speed_profile
                .acceleration_m_s2(speed, s.duration_s, t_prev);
            controller.set_feedforward_n(pull + moving_mass_kg * accel);
        }
        let command = traction_command(
            &mut controller,
            &characteristic,
            ratio,
            s.step_s,
            s.target_speed_m_s(t_prev),
            z.v(),
        );
        loco.motor_torque_nm = [command; AXLES];
        z.step(loco).map_err(step_error)?;
        loco.advance_track_window(&mut z).map_err(step_error)?;
        if let Some(u) = perturb(t, z.u()) {
            let v = z.v().to_vec();
            z.restart(loco, t, &u, &v).map_err(step_error)?;
        }
        record(t, loco, &z)?;
        if step % report_every == 0 {
            progress(step as f64 / steps as f64);
        }
    }
    output.finish()?;
    let wall_s = wall.elapsed().as_secs_f64();
    let simulated_s = steps as f64 * s.step_s;
    let summary = RunSummary {
        simulated_s,
        wall_s,
        real_time_factor: simulated_s / wall_s.max(1e-12),
        steps,
        step_s: s.step_s,
        dofs: n,
        highest_circular_frequency_rad_s: omega_max,
        static_axle_loads_n: init.wheel_loads_n,
        static_wheel_loads_q_n: init
            .wheel_loads_n
            .map(|p| p / loco.core.contact().contacts_per_wheelset()),
        initial_motor_torque_nm: init.motor_torque_nm,
        channels: output.stats.stats(),
    };
    output.sink.finish()?;
    Ok(summary)
}

/// Whether `name` is one of the main channels of the summary statistics.
fn is_main_channel(name: &str) -> bool {
    name.contains(".acc_")
        || name.ends_with("wheel_load")
        || name.ends_with("creep_force")
        || name.ends_with("mesh_force")
        || name.ends_with(".dte")
        || name.ends_with("motor_torque")
        || name == "vehicle.speed"
}

/// Maxima, RMS and means of the main channels (accelerations, contact and mesh forces, DTE,
/// motor torque, speed).
pub fn main_channel_stats(c: &Channels) -> Vec<ChannelStats> {
    let main = is_main_channel;
    c.names
        .iter()
        .zip(&c.units)
        .zip(&c.data)
        .filter(|((n, _), _)| main(n))
        .map(|((name, unit), x)| {
            let len = x.len().max(1) as f64;
            ChannelStats {
                name: name.clone(),
                unit,
                max_abs: x.iter().fold(0.0, |m: f64, v| m.max(v.abs())),
                rms: (x.iter().map(|v| v * v).sum::<f64>() / len).sqrt(),
                mean: x.iter().sum::<f64>() / len,
            }
        })
        .collect()
}
