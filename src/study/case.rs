//! One case of a study: its TVMS, a run of the coupled model, and the synchronous average and
//! indicators of every study channel with the cracked drive's pinion angle as tachometer.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::StudyError;
use super::cases::StudyCase;
use super::config::{StudyConfig, TACHOMETER_CHANNEL};
use super::solver::CaseSolver;
use crate::gear::{AngleRange, TvmsTable};
use crate::signal::{Analysis, AnalysisConfig, Indicators, analyze_angle};
use crate::simulate::{ChannelSink as _, Channels, Scenario};

/// The mesh stiffness of a case over one pinion revolution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TvmsCurve {
    /// Pinion angle of every table point \[rad\] (0 = start of engagement of tooth 0).
    pub angle_rad: Vec<f64>,
    /// Mesh stiffness \[N/m\].
    pub stiffness_n_m: Vec<f64>,
    /// Pinion angles over which the cracked tooth is in contact.
    pub cracked_tooth_engagement: AngleRange,
    /// One mesh period 2 pi / z1 \[rad\].
    pub mesh_period_rad: f64,
}

/// The analysis of one channel of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChannelResult {
    /// Channel name, e.g. `motor[1].acc_z`.
    pub channel: String,
    /// Unit of the channel.
    pub unit: String,
    /// Pinion revolutions averaged.
    pub revolutions: usize,
    /// Mean pinion rotation frequency over the analysed revolutions \[Hz\].
    pub shaft_hz: f64,
    /// Single-sided order amplitudes `A_0..=A_{M/2}` of the synchronous average \[unit\].
    pub order_amplitudes: Vec<f64>,
    /// Every condition indicator.
    pub indicators: Indicators,
}

/// Everything one case produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// The case and its crack.
    pub case: StudyCase,
    /// Its mesh stiffness over a revolution.
    pub tvms: TvmsCurve,
    /// One analysis per study channel, in the order of `StudyConfig::channels`.
    pub channels: Vec<ChannelResult>,
    /// Degrees of freedom of the model that ran it (37 = the vehicle on a rigid track).
    pub dofs: usize,
    /// Simulated seconds per wall second of its time loop.
    pub real_time_factor: f64,
    /// Wall time of the case (TVMS, run, analysis) \[s\].
    pub wall_s: f64,
}

/// The scenario of a case: the base with the study's speed, duration and the case's crack.
/// With a measurement chain the run is recorded at every integration step (the chain's
/// "analogue" input).
pub fn case_scenario(cfg: &StudyConfig, case: &StudyCase) -> Scenario {
    let mut s = Scenario {
        speed_kmh: cfg.speed_kmh,
        duration_s: cfg.duration_s,
        crack: case.crack,
        ..cfg.base.clone()
    };
    if !cfg.measurement.is_off() {
        s.sample_rate_hz = 1.0 / s.step_s;
    }
    s
}

/// The analysis settings of the study with the mesh order set to the pinion's teeth.
pub fn analysis_config(cfg: &StudyConfig) -> AnalysisConfig {
    let mut a = cfg.analysis;
    a.derived.teeth = cfg.base.gear.pinion_teeth as usize;
    a
}

/// Runs one case. `progress` receives the run's completed fraction.
pub fn run_case(
    cfg: &StudyConfig,
    case: &StudyCase,
    solver: &dyn CaseSolver,
    progress: &mut dyn FnMut(f64),
) -> Result<CaseResult, StudyError> {
    run_case_until(cfg, case, solver, progress, &super::solver::never)
}

/// [`run_case`] that stops with [`StudyError::Cancelled`] when `cancelled` is true before the
/// case starts or, for a solver that checks it ([`CaseSolver::run`]), while it runs.
pub fn run_case_until(
    cfg: &StudyConfig,
    case: &StudyCase,
    solver: &dyn CaseSolver,
    progress: &mut dyn FnMut(f64),
    cancelled: super::solver::Cancelled<'_>,
) -> Result<CaseResult, StudyError> {
    if cancelled() {
        return Err(StudyError::Cancelled { case: case.index });
    }
    let start = Instant::now();
    let scenario = case_scenario(cfg, case);
    let table = TvmsTable::build(&scenario.gear, &case.crack, &scenario.table)
        .map_err(|source| StudyError::case(case.index, source))?;
    let tvms = TvmsCurve {
        angle_rad: (0..table.values().len()).map(|i| table.angle(i)).collect(),
        stiffness_n_m: table.values().to_vec(),
        cracked_tooth_engagement: table.cracked_tooth_engagement(),
        mesh_period_rad: table.mesh_period_rad(),
    };
    // Only what the indicators (and --keep-responses) use stays in memory: the study channels
    // and the tachometer.
    let keep = super::solver::kept_columns(&wanted_channels(cfg));
    let run = solver
        .run(&scenario, &keep, progress, cancelled)
        .map_err(|e| e.in_case(case.index))?;
    if let Some(dir) = &cfg.keep_responses {
        keep_responses(cfg, case.index, &run.channels, dir)?;
    }
    let channels = if cfg.measurement.is_off() {
        analyse_channels(cfg, case.index, &run.channels)?
    } else {
        super::measured::analyse_measured(cfg, case.index, &run.channels)?
    };
    Ok(CaseResult {
        case: *case,
        tvms,
        channels,
        dofs: run.summary.dofs,
        real_time_factor: run.summary.real_time_factor,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

/// The channels a case analyses: the study channels and the tachometer.
fn wanted_channels(cfg: &StudyConfig) -> Vec<String> {
    let mut wanted: Vec<String> = cfg.channels.clone();
    if !wanted.iter().any(|c| c == TACHOMETER_CHANNEL) {
        wanted.push(TACHOMETER_CHANNEL.to_string());
    }
    wanted
}

/// Writes `dir/case_<case>/responses.csv`: the study channels and the tachometer of `run`
/// ([`StudyConfig::keep_responses`]).
fn keep_responses(
    cfg: &StudyConfig,
    case: usize,
    run: &Channels,
    dir: &std::path::Path,
) -> Result<(), StudyError> {
    let path = dir.join(format!("case_{case}")).join("responses.csv");
    let err = |source| StudyError::KeepResponses {
        case,
        path: path.display().to_string(),
        source,
    };
    let columns = crate::simulate::channels::select_channels(&run.names, &wanted_channels(cfg))?;
    let kept = run.select(&columns);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(err)?;
    }
    let file = std::fs::File::create(&path).map_err(err)?;
    let mut w =
        crate::simulate::CsvChannelWriter::new(file, &kept.names, &kept.units).map_err(err)?;
    let mut row = Vec::with_capacity(kept.data.len());
    for (i, &t) in kept.time_s.iter().enumerate() {
        row.clear();
        row.extend(kept.data.iter().map(|column| column[i]));
        w.push(t, &row).map_err(err)?;
    }
    w.finish().map_err(err)
}

/// ASA and indicators of every study channel after the transient.
fn analyse_channels(
    cfg: &StudyConfig,
    case: usize,
    run: &Channels,
) -> Result<Vec<ChannelResult>, StudyError> {
    let first = run.time_s.partition_point(|&t| t < cfg.transient_s);
    let n = run.time_s.len();
    if n < first + 2 {
        return Err(StudyError::case(
            case,
            crate::InputError::new(
                "transient_s",
                cfg.transient_s,
                format!("leaves {} samples of the run to analyse", n - first.min(n)),
            ),
        ));
    }
    let dt = (run.time_s[n - 1] - run.time_s[first]) / (n - 1 - first) as f64;
    let angle = &channel(run, TACHOMETER_CHANNEL)?[first..];
    let acfg = analysis_config(cfg);
    cfg.channels
        .iter()
        .map(|name| {
            let signal = &channel(run, name)?[first..];
            let a =
                analyze_angle(signal, angle, dt, &acfg).map_err(|source| StudyError::Analysis {
                    case,
                    channel: name.clone(),
                    source,
                })?;
            Ok(channel_result(run, name, a))
        })
        .collect()
}

/// The result of channel `name` of `run` from its analysis (the unit from the run's channels).
pub(super) fn channel_result(run: &Channels, name: &str, a: Analysis) -> ChannelResult {
    let unit = run
        .names
        .iter()
        .position(|c| c == name)
        .map(|i| run.units[i].to_string())
        .unwrap_or_default();
    ChannelResult {
        channel: name.to_string(),
        unit,
        revolutions: a.asa.revolutions,
        shaft_hz: 1.0 / a.asa.mean_revolution_s,
        order_amplitudes: a.order_amplitudes,
        indicators: a.indicators,
    }
}

/// The samples of channel `name` or [`StudyError::MissingChannel`].
pub(super) fn channel<'a>(run: &'a Channels, name: &str) -> Result<&'a [f64], StudyError> {
    run.get(name)
        .ok_or_else(|| StudyError::MissingChannel(name.to_string()))
}
