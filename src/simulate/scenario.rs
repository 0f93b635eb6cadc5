//! A simulation scenario (`locogear simulate --config FILE.toml`): vehicle, track, contact,
//! irregularity, gear pair, crack, drives, traction, speed, duration, step and output rate.
//! Every table and field is optional; the defaults are the reference locomotive at 100 km/h on a
//! class 6 track for 10 s. Unknown keys are rejected.
//!
//! The file keeps one flat shape for users; inside, [`Scenario::validate`] splits it once into
//! the [`Model`] (what the LocomotiveTrack FMU also builds, with no run) and the
//! [`RunSettings`] (duration, step, output rate), each checked once.

use serde::{Deserialize, Serialize};

use crate::InputError;
use crate::contact::ContactParams;
use crate::drive::DriveParams;
use crate::gear::{CrackParams, CrackedPair, GearPairParams, PairGeometry, TableParams};
use crate::irregularity::IrregularityParams;
use crate::track::TrackParams;
use crate::vehicle::dofs::AXLES;
use crate::vehicle::{MotorLayout, SpeedProfile, TractionParams, VehicleParams};

/// Reference integration step (s): 2e-5 s resolves the 849 Hz mesh frequency with 59 steps per
/// period and keeps `omega dt` of the stiffest mode (wheel on rail, about 6e3 rad/s; rail's highest
/// kept mode about 9e3 rad/s) near 0.2, ten times inside Zhai's limit of 2.
pub const REFERENCE_STEP_S: f64 = 2e-5;

/// Default output rate of `simulate` and `cosim` (Hz): the anti-alias decimator keeps up to
/// `0.4 x 10 kHz = 4 kHz`, the mesh frequency (849 Hz at 100 km/h) and its harmonics and
/// first-order sidebands up to the fourth (3.43 kHz at 100 km/h); the third with its sidebands
/// up to 155 km/h. See [`Scenario::output_rate_warning`].
pub const DEFAULT_SAMPLE_RATE_HZ: f64 = 10_000.0;

/// Mesh harmonics the output rate must keep (with their first-order sidebands) before
/// [`Scenario::output_rate_warning`] warns: three (docs/model.md section 11.5).
pub(crate) const KEPT_MESH_HARMONICS: f64 = 3.0;

/// Largest target acceleration of a speed profile \[m/s^2\]: 0.6 m/s^2 of the 90 t reference
/// locomotive is about 55 kN of tractive effort on top of the 69 kN train pull at 100 km/h; much
/// more reverses the mesh torque within a period.
pub(crate) const MAX_PROFILE_ACCELERATION_M_S2: f64 = 0.6;

/// The whole scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Target (and initial) speed (km/h). Default 100.
    pub speed_kmh: f64,
    /// Simulated time (s). Default 10.
    pub duration_s: f64,
    /// Target speed over time around `speed_kmh` (the standalone solver's traction controller
    /// follows it). Default constant.
    pub speed_profile: SpeedProfile,
    /// Integration step (s). Default [`REFERENCE_STEP_S`].
    pub step_s: f64,
    /// Output sample rate (Hz). Default [`DEFAULT_SAMPLE_RATE_HZ`] (10 kHz: passband to 4 kHz,
    /// above the third mesh harmonic, 2.55 kHz at 100 km/h). `1 / (sample_rate_hz step_s)` must
    /// be a whole number `M` (else refused, naming the nearest possible rates); the integration's
    /// samples are low-pass filtered and decimated by `M` ([`crate::signal::decimate`]), never
    /// simply kept every `M`-th step.
    pub sample_rate_hz: f64,
    /// Locomotive bodies and suspension.
    pub vehicle: VehicleParams,
    /// Traction characteristic, controller and train.
    pub traction: TractionParams,
    /// Zhai's ballasted track (per rail): by default a window travelling with the vehicle
    /// ([`crate::track::TrackWindow`]); with `model = "full"` as long as the run
    /// ([`crate::track::Track::for_run`]: speed x duration plus the vehicle and the end margins).
    pub track: TrackParams,
    /// Wheel-rail contact.
    pub contact: ContactParams,
    /// Rail irregularity.
    pub irregularity: IrregularityParams,
    /// Gear pair (all four drives).
    pub gear: GearPairParams,
    /// Mesh stiffness table resolution.
    pub table: TableParams,
    /// Pinion crack of drive 1 (depth 0 = healthy); drives 2 to 4 are healthy.
    pub crack: CrackParams,
    /// The four drive units, leading first. Default: reference drives with the motors inboard,
    /// line of centres 180, 0, 180, 0 deg.
    pub drives: Vec<DriveParams>,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            speed_kmh: 100.0,
            duration_s: 10.0,
            speed_profile: SpeedProfile::default(),
            step_s: REFERENCE_STEP_S,
            sample_rate_hz: DEFAULT_SAMPLE_RATE_HZ,
            vehicle: VehicleParams::default(),
            traction: TractionParams::default(),
            track: TrackParams::default(),
            contact: ContactParams::default(),
            irregularity: IrregularityParams::default(),
            gear: GearPairParams::default(),
            table: TableParams::default(),
            crack: CrackParams::default(),
            drives: default_drives(),
        }
    }
}

/// Reference drives, motors inboard (pinion toward the bogie centre).
pub(crate) fn default_drives() -> Vec<DriveParams> {
    [180.0, 0.0, 180.0, 0.0]
        .iter()
        .map(|&deg| DriveParams {
            line_of_centres_deg: deg,
            ..DriveParams::default()
        })
        .collect()
}

impl Scenario {
    /// Parses a TOML scenario (unknown keys are errors).
    pub fn from_toml(text: &str) -> Result<Self, toml::de::Error> {
        toml::from_str(text)
    }

    /// Checks the scenario once, at the edge: its run settings ([`RunSettings`]), its speed
    /// profile against them, and its model ([`Model`]: every sub-table, the drive count, the gear
    /// pair with its crack and the table); the error names the field, the value and the limit.
    /// The result is the only way into the builders of [`super::standalone`].
    pub fn validate(&self) -> Result<ValidatedScenario, InputError> {
        let speed_m_s = check_speed_kmh(self.speed_kmh)?;
        let run = RunSettings::new(self.duration_s, self.step_s, self.sample_rate_hz)?;
        self.check_speed_profile()?;
        let model = Model::checked(self, speed_m_s)?;
        Ok(ValidatedScenario {
            model,
            run,
            distance_m: self.distance_m(),
        })
    }

    /// Checks the speed profile and the peak acceleration it asks for over the run.
    fn check_speed_profile(&self) -> Result<(), InputError> {
        self.speed_profile.validate()?;
        let peak = self
            .speed_profile
            .peak_acceleration_m_s2(self.speed_m_s(), self.duration_s);
        if peak > MAX_PROFILE_ACCELERATION_M_S2 {
            return Err(InputError::new(
                "speed_profile.change_pct",
                self.speed_profile.change_pct,
                format!(
                    "asks for a peak acceleration of {peak:.2} m/s^2; at most \
                     {MAX_PROFILE_ACCELERATION_M_S2} m/s^2 (adhesion; beyond it the traction \
                     torque reverses the gear mesh every period)"
                ),
            ));
        }
        Ok(())
    }

    /// Target speed (m/s).
    pub(crate) fn speed_m_s(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// Target speed at time `t` (m/s) along the speed profile.
    pub(crate) fn target_speed_m_s(&self, t: f64) -> f64 {
        self.speed_profile
            .speed_m_s(self.speed_m_s(), self.duration_s, t)
    }

    /// Distance run in `duration_s` at the target speed (m); `speed x duration` at constant speed.
    pub(crate) fn distance_m(&self) -> f64 {
        self.speed_profile
            .distance_m(self.speed_m_s(), self.duration_s)
    }

    /// Highest target speed over the run (m/s): `speed_kmh`, or the top of the speed profile
    /// (sampled at 1000 points).
    pub(crate) fn top_speed_m_s(&self) -> f64 {
        (0..=1000)
            .map(|i| self.target_speed_m_s(self.duration_s * f64::from(i) / 1000.0))
            .fold(self.speed_m_s(), f64::max)
    }

    /// Mesh frequency at `speed_m_s` (Hz): `f_m = z_gear v / (2 pi R)`, the axle gear's teeth
    /// passing per second (docs/model.md section 4; 849 Hz at 100 km/h with 120 teeth and
    /// R = 0.625 m).
    pub(crate) fn mesh_frequency_hz(&self, speed_m_s: f64) -> f64 {
        f64::from(self.gear.gear_teeth) * speed_m_s
            / (2.0 * std::f64::consts::PI * self.vehicle.wheel_radius_m)
    }

    /// A warning when the output rate cannot keep the mesh: the anti-alias decimator passes up to
    /// `0.4 sample_rate_hz` ([`crate::signal::decimate::PASSBAND_FRACTION`]), and the output
    /// should hold the [`KEPT_MESH_HARMONICS`] first mesh harmonics with their first-order
    /// sidebands (pinion shaft orders) at the top speed, `f = (3 + 1 / z_pinion) f_m`; `None`
    /// when it does. The lowest rate that does is named (a whole number of steps per sample).
    pub fn output_rate_warning(&self) -> Option<String> {
        let v = self.top_speed_m_s();
        let f_mesh = self.mesh_frequency_hz(v);
        let needed_hz =
            (KEPT_MESH_HARMONICS + 1.0 / f64::from(self.gear.pinion_teeth.max(1))) * f_mesh;
        let passband = crate::signal::decimate::PASSBAND_FRACTION;
        let kept_hz = passband * self.sample_rate_hz;
        if kept_hz >= needed_hz {
            return None;
        }
        let steps = (1.0 / (self.step_s * needed_hz / passband))
            .floor()
            .max(1.0);
        Some(format!(
            "the output rate {} Hz keeps frequencies up to {kept_hz:.0} Hz only, but at {:.1} km/h \
             the mesh frequency is {f_mesh:.1} Hz and its third harmonic with sidebands reaches \
             {needed_hz:.0} Hz: they are filtered out (not aliased); use a rate of at least {} Hz \
             (sample_rate_hz = 1 / ({steps} x step))",
            self.sample_rate_hz,
            3.6 * v,
            rounded_rate_hz(1.0 / (steps * self.step_s))
        ))
    }
}

/// A rate `1 / (n step)` for a message, to 12 significant digits: 1 / 8e-5 is 12499.999999999998
/// in floating point, and the user is told 12500.
fn rounded_rate_hz(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(11 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_suggested_rate_reads_as_the_whole_number_it_is() {
        // At 8e-5 s and 2,500 Hz the mesh's third harmonic with sidebands (2.6 kHz at
        // 100 km/h) needs one step per sample: 1 / 8e-5 s.
        let s = Scenario {
            step_s: 8e-5,
            sample_rate_hz: 2_500.0,
            ..Scenario::default()
        };
        let warning = s
            .output_rate_warning()
            .expect("2500 Hz cannot keep the mesh");
        assert!(
            warning.contains("at least 12500 Hz (sample_rate_hz = 1 / (1 x step))"),
            "{warning}"
        );
        assert_eq!(rounded_rate_hz(1.0 / 8e-5), 12_500.0);
        assert_eq!(rounded_rate_hz(1.0 / 3e-5), 33_333.3333333);
    }
}

/// Range of the integration step (s): [`STEP_MIN_S`, `STEP_MAX_S`].
pub(crate) const STEP_MIN_S: f64 = 1e-7;
/// Upper end of the integration step range (s); the step check against the model's highest
/// frequency ([`crate::integrate::check_step`]) is usually the tighter limit.
pub(crate) const STEP_MAX_S: f64 = 1e-3;

/// Checks the target speed (km/h, within [1, 400]) and returns it in m/s.
fn check_speed_kmh(speed_kmh: f64) -> Result<f64, InputError> {
    InputError::check_range("speed_kmh", speed_kmh, 1.0, 400.0)?;
    Ok(speed_kmh / 3.6)
}

/// How long and how finely a scenario runs, checked: built only by [`RunSettings::new`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    duration_s: f64,
    step_s: f64,
    sample_rate_hz: f64,
}

impl RunSettings {
    /// Checks the simulated time (s, positive), the integration step (s, within
    /// [[`STEP_MIN_S`], [`STEP_MAX_S`]]) and the output rate (Hz, positive and at most one
    /// sample per step); the error names the [`Scenario`] field.
    pub(crate) fn new(
        duration_s: f64,
        step_s: f64,
        sample_rate_hz: f64,
    ) -> Result<Self, InputError> {
        InputError::check_positive("duration_s", duration_s)?;
        InputError::check_range("step_s", step_s, STEP_MIN_S, STEP_MAX_S)?;
        InputError::check_positive("sample_rate_hz", sample_rate_hz)?;
        if sample_rate_hz * step_s > 1.0 + 1e-9 {
            return Err(InputError::new(
                "sample_rate_hz",
                sample_rate_hz,
                format!("must be at most 1 / step_s = {} Hz", 1.0 / step_s),
            ));
        }
        decimation_factor("sample_rate_hz", sample_rate_hz, step_s)?;
        Ok(Self {
            duration_s,
            step_s,
            sample_rate_hz,
        })
    }

    /// Simulated time (s).
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// Integration step (s).
    pub fn step_s(&self) -> f64 {
        self.step_s
    }

    /// Output sample rate (Hz).
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// Integration steps per output sample, `M = 1 / (sample_rate_hz step_s)` (whole).
    pub(crate) fn decimation_factor(&self) -> usize {
        (1.0 / (self.sample_rate_hz * self.step_s)).round() as usize
    }
}

/// The whole number of steps of `step_s` per output sample at `rate_hz`, or an error naming
/// `field`, the rate and the nearest possible rates: the output is written at the rate asked for
/// or not at all (the `simulate` and `cosim` outputs share this rule). At most
/// [`crate::signal::decimate::MAX_FACTOR`] steps per sample.
pub fn decimation_factor(field: &str, rate_hz: f64, step_s: f64) -> Result<usize, InputError> {
    let per_sample = 1.0 / (rate_hz * step_s);
    let whole = per_sample.round().max(1.0);
    if (per_sample - whole).abs() > 1e-6 * whole {
        let (below, above) = (per_sample.ceil(), per_sample.floor().max(1.0));
        return Err(InputError::new(
            field,
            rate_hz,
            format!(
                "must be 1 / (n x step) for a whole n: the step {step_s} s gives {per_sample:.4} \
                 steps per sample; the nearest possible rates are {:.2} Hz (n = {below}) and \
                 {:.2} Hz (n = {above})",
                1.0 / (below * step_s),
                1.0 / (above * step_s)
            ),
        ));
    }
    let max = crate::signal::decimate::MAX_FACTOR;
    if whole as usize > max {
        return Err(InputError::new(
            field,
            rate_hz,
            format!(
                "must be at least 1 / ({max} x step) = {} Hz: the anti-alias decimator takes at \
                 most {max} steps per sample",
                1.0 / (max as f64 * step_s)
            ),
        ));
    }
    Ok(whole as usize)
}

/// The model part of a scenario (everything but the run settings), checked once and with the
/// gear pair's geometry built once: vehicle, traction, track, contact, irregularity, the four
/// drives and the gear pair with drive 1's crack and the table resolution ([`CrackedPair`]).
/// Built only by [`Model::new`] (or [`Scenario::validate`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    speed_m_s: f64,
    vehicle: VehicleParams,
    traction: TractionParams,
    track: TrackParams,
    contact: ContactParams,
    irregularity: IrregularityParams,
    drives: [DriveParams; AXLES],
    pair: CrackedPair,
}

impl Model {
    /// Checks the model fields of `s` (its `duration_s`, `step_s` and `sample_rate_hz` are not
    /// read): the speed, every sub-table, exactly four drives, the contact's wheel radius against
    /// the vehicle's, then the gear pair with its crack and the table ([`CrackedPair::new`]).
    pub(crate) fn new(s: &Scenario) -> Result<Self, InputError> {
        Self::checked(s, check_speed_kmh(s.speed_kmh)?)
    }

    fn checked(s: &Scenario, speed_m_s: f64) -> Result<Self, InputError> {
        s.vehicle.validate()?;
        s.traction.validate()?;
        s.track.validate()?;
        s.contact.validate()?;
        s.irregularity.validate()?;
        let drives: [DriveParams; AXLES] = s.drives.clone().try_into().map_err(|_| {
            InputError::new(
                "drives",
                format!("{} entries", s.drives.len()),
                "must list exactly 4 drives",
            )
        })?;
        for d in &drives {
            d.validate()?;
        }
        if (s.contact.wheel_radius_m - s.vehicle.wheel_radius_m).abs() > 1e-12 {
            return Err(InputError::new(
                "contact.wheel_radius_m",
                s.contact.wheel_radius_m,
                format!(
                    "must equal vehicle.wheel_radius_m = {}",
                    s.vehicle.wheel_radius_m
                ),
            ));
        }
        let pair = CrackedPair::new(&s.gear, &s.crack, &s.table)?;
        Ok(Self {
            speed_m_s,
            vehicle: s.vehicle.clone(),
            traction: s.traction.clone(),
            track: s.track.clone(),
            contact: s.contact.clone(),
            irregularity: s.irregularity.clone(),
            drives,
            pair,
        })
    }

    /// Target (and initial) speed (m/s).
    pub(crate) fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// Locomotive bodies and suspension.
    pub fn vehicle(&self) -> &VehicleParams {
        &self.vehicle
    }

    /// Traction characteristic, controller and train.
    pub fn traction(&self) -> &TractionParams {
        &self.traction
    }

    /// Zhai's ballasted track (per rail).
    pub fn track(&self) -> &TrackParams {
        &self.track
    }

    /// Wheel-rail contact.
    pub fn contact(&self) -> &ContactParams {
        &self.contact
    }

    /// Rail irregularity.
    pub(crate) fn irregularity(&self) -> &IrregularityParams {
        &self.irregularity
    }

    /// The four drive units, leading first.
    pub(crate) fn drives(&self) -> &[DriveParams; AXLES] {
        &self.drives
    }

    /// The gear pair (all four drives) with drive 1's crack and the table resolution.
    pub fn pair(&self) -> &CrackedPair {
        &self.pair
    }

    /// The gear pair's geometry (built once).
    pub(crate) fn geometry(&self) -> &PairGeometry {
        self.pair.geometry()
    }

    /// Rearmost to leading wheelset (m), from the vehicle parameters.
    pub(crate) fn wheel_span_m(&self) -> f64 {
        self.vehicle.wheel_span_m()
    }

    /// The motors laid out along the drives' lines of centres at the gear centre distance.
    pub(crate) fn motor_layout(&self) -> MotorLayout {
        MotorLayout {
            line_of_centres_rad: std::array::from_fn(|k| {
                self.drives[k].line_of_centres_deg.to_radians()
            }),
            centre_distance_m: self.geometry().centre_distance_m,
        }
    }
}

/// A scenario that passed [`Scenario::validate`]: its model and its run settings.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidatedScenario {
    model: Model,
    run: RunSettings,
    /// Distance along the speed profile over the run (m).
    distance_m: f64,
}

impl ValidatedScenario {
    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The run settings.
    pub fn run(&self) -> &RunSettings {
        &self.run
    }

    /// Distance the vehicle runs (m): speed x duration at constant speed, the integral of the
    /// speed profile otherwise ([`Scenario::distance_m`]).
    pub fn distance_m(&self) -> f64 {
        self.distance_m
    }
}
