//! Which model runs a case. A second solver plugs in as one more [`Solver`] variant, one
//! [`CaseSolver`] implementation and one match arm in [`Solver::runner`].

use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::StudyError;
use crate::simulate::channels::{SelectedChannels, channel_specs, select_channels};
use crate::simulate::{Channels, RunResult, RunSummary, Scenario, run_scenario_into};

/// The solver of the study's runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Solver {
    /// The monolithic locomotive-track model ([`crate::simulate::run_scenario`]).
    #[default]
    Standalone,
    /// The FMU co-simulation (LocomotiveTrack + four GearTransmission FMUs of
    /// [`COSIM_SSP`] under locogear's master, its default (interpolated) algorithm,
    /// communication step = the scenario's step).
    Cosim,
}

impl FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "standalone" => Ok(Self::Standalone),
            "cosim" => Ok(Self::Cosim),
            other => Err(format!("unknown solver '{other}' (standalone, cosim)")),
        }
    }
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Standalone => "standalone",
            Self::Cosim => "cosim",
        })
    }
}

/// The columns (indices into [`channel_specs`], in that order) that `names` select: channel
/// names, their aliases or globs ([`select_channels`]). A name that selects nothing adds nothing
/// (the analysis then says which channel is missing, as it would of a full run).
pub(crate) fn kept_columns(names: &[String]) -> Vec<usize> {
    let all: Vec<String> = channel_specs().into_iter().map(|(n, _)| n).collect();
    let mut keep = vec![false; all.len()];
    for name in names {
        if let Ok(columns) = select_channels(&all, std::slice::from_ref(name)) {
            for c in columns {
                keep[c] = true;
            }
        }
    }
    (0..all.len()).filter(|&c| keep[c]).collect()
}

/// Empty channels of the columns `keep` of [`channel_specs`], in that order.
fn kept_channels(keep: &[usize]) -> Channels {
    let specs = channel_specs();
    Channels {
        names: keep.iter().map(|&c| specs[c].0.clone()).collect(),
        units: keep.iter().map(|&c| specs[c].1).collect(),
        time_s: Vec::new(),
        data: vec![Vec::new(); keep.len()],
    }
}

/// A check that stops a study when it turns true ([`super::replicas::run_replicated_until`]).
pub type Cancelled<'a> = &'a (dyn Fn() -> bool + Sync);

/// Never cancels.
pub(crate) fn never() -> bool {
    false
}

/// Runs one scenario to its channels. `progress` receives the completed fraction (0 to 1).
pub trait CaseSolver: Sync {
    /// Simulates `scenario`, keeping in memory only the columns `keep` of [`channel_specs`]
    /// ([`kept_columns`]: what the indicators analyse); the other channels are computed and
    /// dropped row by row, so a long case holds a few columns, not every channel. A solver that
    /// holds outside resources (the co-simulation's FMU instances and temporary folders) checks
    /// `cancelled` as it runs and returns [`StudyError::Cancelled`] once it is true, freed.
    fn run(
        &self,
        scenario: &Scenario,
        keep: &[usize],
        progress: &mut dyn FnMut(f64),
        cancelled: Cancelled<'_>,
    ) -> Result<RunResult, StudyError>;
}

/// The monolithic model of [`crate::simulate`].
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StandaloneSolver;

impl CaseSolver for StandaloneSolver {
    /// Runs to the end whatever `cancelled` says: the monolithic model holds nothing outside
    /// the process (the study checks before each case).
    fn run(
        &self,
        scenario: &Scenario,
        keep: &[usize],
        progress: &mut dyn FnMut(f64),
        _cancelled: Cancelled<'_>,
    ) -> Result<RunResult, StudyError> {
        let mut sink = SelectedChannels::new(kept_channels(keep), keep.to_vec());
        let summary = run_scenario_into(scenario, progress, &mut sink)?;
        Ok(RunResult {
            channels: sink.inner,
            summary,
        })
    }
}

/// The system package the co-simulation solver runs (written by `tools/build-fmus`).
pub(crate) const COSIM_SSP: &str = "systems/locomotive.ssp";

/// The co-simulation of [`crate::cosim`] on the system package at `ssp`.
#[derive(Debug, Clone)]
pub(crate) struct CosimSolver {
    /// The system package.
    pub ssp: std::path::PathBuf,
}

/// What a co-simulation error means for a study (the case number is set by the caller,
/// [`StudyError::in_case`]): a failure while stepping or writing is the run's
/// ([`StudyError::Cosim`], exit 1); a package, scenario or option the run could not start from is
/// an unavailable solver (exit 2).
pub(crate) fn cosim_study_error(e: crate::cosim::CosimError) -> StudyError {
    use crate::cosim::CosimError;
    match e {
        CosimError::Cancelled { .. } => StudyError::Cancelled { case: 0 },
        CosimError::Master(ref m) if matches!(**m, crate::master::MasterError::Step { .. }) => {
            StudyError::Cosim {
                case: 0,
                message: crate::error::chain_message(&e),
            }
        }
        CosimError::Output(_) => StudyError::Cosim {
            case: 0,
            message: crate::error::chain_message(&e),
        },
        e => StudyError::SolverUnavailable(format!(
            "cosim solver: {}",
            crate::error::chain_message(&e)
        )),
    }
}

impl CaseSolver for CosimSolver {
    fn run(
        &self,
        scenario: &Scenario,
        keep: &[usize],
        progress: &mut dyn FnMut(f64),
        cancelled: Cancelled<'_>,
    ) -> Result<RunResult, StudyError> {
        let options = crate::cosim::CosimOptions {
            ssp: self.ssp.clone(),
            step_s: scenario.step_s,
            algorithm: crate::master::Algorithm::default(),
            stop_s: scenario.duration_s,
            crack_depth_mm: Some(scenario.crack.depth_mm),
            sample_rate_hz: scenario.sample_rate_hz,
            initial_inputs: crate::master::InitialInputs::default(),
            scenario: scenario.clone(),
        };
        let mut sink = SelectedChannels::new(kept_channels(keep), keep.to_vec());
        let control = crate::cosim::CosimControl {
            cancelled,
            ..crate::cosim::CosimControl::default()
        };
        let r = crate::cosim::run_cosim_into(&options, &control, progress, &mut sink)
            .map_err(cosim_study_error)?;
        let summary = RunSummary {
            simulated_s: r.summary.simulated_s,
            wall_s: r.summary.wall_s,
            real_time_factor: r.summary.real_time_factor,
            steps: (scenario.duration_s / scenario.step_s).round() as u64,
            step_s: scenario.step_s,
            channels: r.summary.channels.clone(),
            ..RunSummary::default()
        };
        Ok(RunResult {
            channels: sink.inner,
            summary,
        })
    }
}

impl super::StudyConfig {
    /// The runner of the configured solver; the co-simulation runs `system`, else [`COSIM_SSP`].
    pub(crate) fn runner(&self) -> Result<Box<dyn CaseSolver>, StudyError> {
        match &self.system {
            Some(ssp) => self.solver.runner_at(ssp),
            None => self.solver.runner(),
        }
    }
}

impl Solver {
    /// The runner of this solver; the co-simulation runs [`COSIM_SSP`].
    pub fn runner(self) -> Result<Box<dyn CaseSolver>, StudyError> {
        self.runner_at(std::path::Path::new(COSIM_SSP))
    }

    /// The runner of this solver, the co-simulation on the package `ssp`, which must exist.
    pub(crate) fn runner_at(
        self,
        ssp: &std::path::Path,
    ) -> Result<Box<dyn CaseSolver>, StudyError> {
        match self {
            Self::Standalone => Ok(Box::new(StandaloneSolver)),
            // The repository's package is missing until tools/build-fmus writes it; any other
            // path is one the user gave (study.system or --system) and simply does not exist.
            Self::Cosim if !ssp.is_file() && ssp == std::path::Path::new(COSIM_SSP) => {
                Err(StudyError::SolverUnavailable(format!(
                    "cosim solver needs {}: run tools/build-fmus first (or use --solver \
                     standalone)",
                    ssp.display()
                )))
            }
            Self::Cosim if !ssp.is_file() => Err(StudyError::SolverUnavailable(format!(
                "system {}: no such file (give the path of an .ssp system package)",
                ssp.display()
            ))),
            Self::Cosim => Ok(Box::new(CosimSolver {
                ssp: ssp.to_path_buf(),
            })),
        }
    }
}
