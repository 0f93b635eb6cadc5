//! Crack-propagation studies (docs/model.md section 12): the pinion root crack of drive 1 grows in
//! depth (scenario D) or along the face width (scenario W) over even steps; every case runs the
//! coupled model on the same track and irregularity seed, so the crack is the only difference.
//! Each case's channels are synchronously averaged with the cracked pinion's simulated angle as
//! tachometer and every indicator of [`crate::signal`] is computed; the indicators' evolution,
//! normalised by the healthy case, ranks them by sensitivity.
//!
//! - [`config`]: [`StudyConfig`] (scenario, cases, crack range, run settings, channels);
//! - [`flags`]: the flags of `locogear study` as settings ([`StudyFlags`]);
//! - [`cases`]: the crack of every case;
//! - [`solver`]: which model runs a case ([`Solver`], [`CaseSolver`]);
//! - [`case`]: one case (TVMS, run, analysis);
//! - [`sweep`]: all cases on a local thread pool ([`run_study`]), or the results of cases run
//!   elsewhere assembled into a study ([`collect`]);
//! - [`measured`]: a case's channels through the measurement chain and the tachometer ASA;
//! - [`replicas`]: every case `R` times with other seeds ([`run_replicated`]), or the runs of
//!   the replicas made elsewhere assembled with their statistics ([`collect_replicated`]);
//! - [`detection`]: thresholds, detection probability, smallest detectable crack, ROC AUC;
//! - [`ranking`]: normalised trends, sensitivity ratio, Spearman monotonicity, ranking;
//! - [`output`]: `indicators.csv`, `ranking.csv`, the figures and `report.md`.
//!
//! ```no_run
//! use locogear::study::{StudyConfig, run_study};
//! let result = run_study(&StudyConfig::default(), &|_fraction| {}).unwrap();
//! println!("{} cases in {:.1} s", result.cases.len(), result.wall_s);
//! ```

pub mod case;
pub mod cases;
pub mod config;
pub mod detection;
pub mod flags;
pub mod measured;
pub mod output;
pub mod ranking;
pub mod replicas;
pub mod solver;
pub mod sweep;

pub use case::{CaseResult, ChannelResult, TvmsCurve};
pub use cases::{StudyCase, build_cases};
pub use config::{CrackGrowth, StudyConfig};
pub use flags::{FlagError, StudyFlags};
pub use ranking::IndicatorTrend;
pub use replicas::{
    ReplicatedStudy, StudyProgress, collect_replicated, run_replicated, run_replicated_until,
};
pub use solver::{CaseSolver, Solver};
pub use sweep::{StudyResult, collect, run_study};

use crate::InputError;
use crate::simulate::SimError;

/// Why a study failed.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A study setting is invalid.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The requested solver is not built yet.
    #[error("{0}")]
    SolverUnavailable(String),
    /// A case's co-simulation failed while running (an FMU call failed during a step, or the
    /// rows could not be written): not the user's input, unlike [`StudyError::SolverUnavailable`].
    #[error("case {case}: co-simulation failed: {message}")]
    Cosim {
        /// Case number.
        case: usize,
        /// The failure, with its causes (component, call, status, the FMU's last log lines).
        message: String,
    },
    /// A case's run failed (the source says why).
    #[error("case {case}")]
    Sim {
        /// Case number.
        case: usize,
        /// The simulation error.
        source: SimError,
    },
    /// A case's input (crack, table) was refused (the source says why).
    #[error("case {case}")]
    CaseInput {
        /// Case number.
        case: usize,
        /// The input error.
        source: InputError,
    },
    /// A channel could not be analysed.
    #[error("case {case}, channel {channel}")]
    Analysis {
        /// Case number.
        case: usize,
        /// Channel name.
        channel: String,
        /// The analysis error.
        source: InputError,
    },
    /// The run did not record a channel the study needs.
    #[error("the run has no channel '{0}'")]
    MissingChannel(String),
    /// The study's cancellation check turned true ([`replicas::run_replicated_until`]): the
    /// running co-simulations stopped at their next communication step, their FMU instances
    /// freed and their temporary folders deleted; no case after it was started.
    #[error("cancelled during case {case}")]
    Cancelled {
        /// The case that was running or about to start.
        case: usize,
    },
    /// The thread pool could not be built.
    #[error("cannot build the study thread pool: {0}")]
    Pool(String),
    /// A case's responses could not be kept ([`StudyConfig::keep_responses`]).
    #[error("case {case}: cannot write its responses to {path}")]
    KeepResponses {
        /// Case number.
        case: usize,
        /// The file being written.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl From<SimError> for StudyError {
    fn from(e: SimError) -> Self {
        Self::Sim { case: 0, source: e }
    }
}

impl StudyError {
    /// An input error of case `case`.
    pub(crate) fn case(case: usize, source: InputError) -> Self {
        Self::CaseInput { case, source }
    }

    /// The same error attributed to case `case` (a solver does not know its case number).
    pub(crate) fn in_case(self, case: usize) -> Self {
        match self {
            Self::Sim { source, .. } => Self::Sim { case, source },
            Self::CaseInput { source, .. } => Self::CaseInput { case, source },
            Self::Cancelled { .. } => Self::Cancelled { case },
            Self::Cosim { message, .. } => Self::Cosim { case, message },
            other => other,
        }
    }

    /// Whether the error is the user's input (the CLI exits with code 2).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            Self::Input(_)
                | Self::SolverUnavailable(_)
                | Self::CaseInput { .. }
                | Self::Sim {
                    source: SimError::Input(_),
                    ..
                }
        )
    }
}

#[cfg(test)]
mod tests;
