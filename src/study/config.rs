//! What a crack-propagation study runs: the scenario (depth or width), the case count, the crack
//! range, the run settings and the channels analysed. Defaults are the short default depth study
//! of `locogear study` (docs/model.md section 12).

use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::detection::DetectionConfig;
use super::solver::Solver;
use crate::InputError;
use crate::gear::CrackProfile;
use crate::measurement::MeasurementChain;
use crate::signal::AnalysisConfig;
use crate::simulate::Scenario;

/// Default largest depth of scenario D \[% of the depth limit h_c / sin(nu)\] (docs/model.md section 12: "q
/// from 0 to about 80 % of its limit").
pub(crate) const DEFAULT_MAX_CRACK_PCT: f64 = 80.0;
/// Most cases of one study (each is a whole simulation).
pub(crate) const MAX_CASES: usize = 100;
/// Most worker threads of one study (the CLI caps `--jobs` at the available cores).
pub(crate) const MAX_JOBS: usize = 256;

/// Default fixed depth of scenario W \[% of the depth limit\]: half way to the limit, deep enough
/// for a clear stiffness loss when the crack runs through the face, and well inside the model's
/// range.
pub(crate) const DEFAULT_WIDTH_DEPTH_PCT: f64 = 50.0;

/// Default initial transient skipped before the analysis \[s\]: 0.25 s is nine pinion revolutions
/// at 100 km/h and two periods of the slowest wheelset-on-track (P2, about 40 Hz) motion excited
/// when the irregularity starts; the steady-running initial state leaves only this start-up.
pub const DEFAULT_TRANSIENT_S: f64 = 0.25;

/// Default output rate of the study runs \[Hz\]: 10 kHz keeps the first three mesh harmonics (849,
/// 1698, 2547 Hz at 100 km/h) below Nyquist, so the regular signal removes them.
pub(crate) const DEFAULT_SAMPLE_RATE_HZ: f64 = 10_000.0;

/// Default channels: axle box (wheelset) and motor accelerations of the cracked drive 1,
/// vertical and longitudinal.
pub(crate) const DEFAULT_CHANNELS: [&str; 4] = [
    "wheelset[1].acc_z",
    "motor[1].acc_z",
    "wheelset[1].acc_x",
    "motor[1].acc_x",
];

/// Tachometer: the simulated angle of the cracked drive's pinion (docs/model.md section 11).
pub const TACHOMETER_CHANNEL: &str = "drive[1].pinion_angle";

/// The direction the crack grows in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CrackGrowth {
    /// Scenario D: through-width crack (uniform profile), depth 0 to `max_crack_pct` % of its limit.
    #[default]
    Depth,
    /// Scenario W: depth `width_depth_pct` % of its limit at the starting face, cracked length
    /// 0 to 100 % of the face width with the `width_profile` taper.
    Width,
}

impl FromStr for CrackGrowth {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "depth" => Ok(Self::Depth),
            "width" => Ok(Self::Width),
            other => Err(format!("unknown study scenario '{other}' (depth, width)")),
        }
    }
}

impl std::fmt::Display for CrackGrowth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Depth => "depth",
            Self::Width => "width",
        })
    }
}

/// A crack-propagation study. Every case copies `base` and changes only its crack, so all cases
/// share the speed, the track and the irregularity seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StudyConfig {
    /// Crack growth direction. Default depth.
    pub growth: CrackGrowth,
    /// Number of cases including the healthy case 0 \[-\], 2 to [`MAX_CASES`]. Default 5.
    pub cases: usize,
    /// Scenario D: largest depth \[% of the limit h_c / sin(nu)\], in (0, 100). Default 80.
    pub max_crack_pct: f64,
    /// Scenario W: fixed depth at the starting face \[% of the limit\], in (0, 100). Default 50.
    pub width_depth_pct: f64,
    /// Scenario W: depth profile along the face width. Default parabolic (Chen & Shao 2011:
    /// q(z) = q0 sqrt(1 - z / L_c)); at 100 % length the crack still tapers to zero at the far face.
    pub width_profile: CrackProfile,
    /// Simulated time of every case \[s\] (including the skipped transient). Default 3 (about 100 pinion revolutions after the transient at 100 km/h).
    pub duration_s: f64,
    /// Constant running speed \[km/h\]. Default 100.
    pub speed_kmh: f64,
    /// Initial transient skipped before the analysis \[s\], in [0, duration_s). Default 0.25.
    pub transient_s: f64,
    /// Worker threads of the study's own pool \[-\], 1 to [`MAX_JOBS`]. Default 2.
    pub jobs: usize,
    /// Which model runs the cases. Default standalone.
    pub solver: Solver,
    /// The system package the `cosim` solver runs (any `.ssp` that contains the locomotive:
    /// LocomotiveTrack and drive1..drive4, e.g. `systems/locomotive-motors.ssp`). Default: none,
    /// `systems/locomotive.ssp`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub system: Option<std::path::PathBuf>,
    /// Channels analysed (each needs at least two pinion revolutions after the transient).
    pub channels: Vec<String>,
    /// Synchronous averaging and indicator settings; `derived.teeth` is set to the pinion's teeth.
    pub analysis: AnalysisConfig,
    /// Measurement chain between the simulated channels and the analysis (accelerometer, DAQ,
    /// tachometer). Default off: the simulated signals with the simulated pinion angle.
    pub measurement: MeasurementChain,
    /// Replicas per case and the false-alarm probability of the detection threshold
    /// ([`super::detection`]). Default 1 replica ([`super::run_study`] runs replica 0 only;
    /// [`super::replicas::run_replicated`] runs them all).
    pub detection: DetectionConfig,
    /// Folder where each case's simulated responses are kept, as
    /// `case_<i>/responses.csv` (replica 0 only; `time [s]`, the study channels and the
    /// tachometer `drive[1].pinion_angle` at the recording rate, the columns of `locogear
    /// simulate`, so `locogear analyze` reads them). Default none: the responses are discarded
    /// after the analysis.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub keep_responses: Option<std::path::PathBuf>,
    /// The scenario every case starts from (vehicle, track irregularity class 6 and its seed,
    /// gear, table, drives). Its speed, duration and crack are overwritten per case. Default: the
    /// reference scenario at a 10 kHz output rate.
    pub base: Scenario,
}

impl Default for StudyConfig {
    fn default() -> Self {
        Self {
            growth: CrackGrowth::Depth,
            cases: 5,
            max_crack_pct: DEFAULT_MAX_CRACK_PCT,
            width_depth_pct: DEFAULT_WIDTH_DEPTH_PCT,
            width_profile: CrackProfile::Parabolic,
            duration_s: 3.0,
            speed_kmh: 100.0,
            transient_s: DEFAULT_TRANSIENT_S,
            jobs: 2,
            solver: Solver::Standalone,
            system: None,
            channels: DEFAULT_CHANNELS.iter().map(|s| s.to_string()).collect(),
            analysis: AnalysisConfig::default(),
            measurement: MeasurementChain::default(),
            detection: DetectionConfig::default(),
            keep_responses: None,
            base: Scenario {
                sample_rate_hz: DEFAULT_SAMPLE_RATE_HZ,
                ..Scenario::default()
            },
        }
    }
}

impl StudyConfig {
    /// Checks the study settings (the base scenario is checked when each case is built); the error
    /// names the field, the value and the limit.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        if !(2..=MAX_CASES).contains(&self.cases) {
            return Err(InputError::new(
                "cases",
                self.cases,
                format!("must be within 2..={MAX_CASES} (the healthy case and at least one crack)"),
            ));
        }
        if !(1..=MAX_JOBS).contains(&self.jobs) {
            return Err(InputError::new(
                "jobs",
                self.jobs,
                format!("must be within 1..={MAX_JOBS} worker threads"),
            ));
        }
        open_percent("max_crack_pct", self.max_crack_pct)?;
        open_percent("width_depth_pct", self.width_depth_pct)?;
        InputError::check_positive("duration_s", self.duration_s)?;
        InputError::check_range("speed_kmh", self.speed_kmh, 1.0, 400.0)?;
        InputError::check_non_negative("transient_s", self.transient_s)?;
        if self.transient_s >= self.duration_s {
            return Err(InputError::new(
                "transient_s",
                self.transient_s,
                format!(
                    "must be below duration_s = {} s (something must be left to analyse)",
                    self.duration_s
                ),
            ));
        }
        if self.channels.is_empty() {
            return Err(InputError::new(
                "channels",
                "[]",
                "must name at least one channel",
            ));
        }
        let known = crate::simulate::channels::channel_specs();
        for name in &self.channels {
            if !known.iter().any(|(n, _)| n == name) {
                return Err(InputError::new(
                    "channels",
                    name,
                    "must be a recorded channel, e.g. motor[1].acc_z or wheelset[1].acc_z",
                ));
            }
        }
        self.measurement.validate()?;
        self.detection.validate()?;
        if self.solver == Solver::Cosim
            && self.base.speed_profile.kind != crate::vehicle::SpeedProfileKind::Constant
        {
            return Err(InputError::new(
                "base.speed_profile.kind",
                self.base.speed_profile.kind,
                "must be constant with the cosim solver (the LocomotiveTrack FMU holds a constant \
                 target speed)",
            ));
        }
        self.analysis.asa.validate()
    }
}

/// Fails unless `0 < value < 100` (a percentage of the depth limit, which is exclusive).
fn open_percent(field: &str, value: f64) -> Result<(), InputError> {
    if value.is_finite() && value > 0.0 && value < 100.0 {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            format!("{value} %"),
            "must be within (0, 100) % of the depth limit h_c / sin(nu) (at 100 % the crack \
             reaches the tooth centre line)",
        ))
    }
}
