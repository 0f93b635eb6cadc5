//! Every case of a study `R` times, the replicas differing only in their seeds: replica `r` adds
//! `r` to the irregularity seed and to the measurement chain's seed (replica 0 is the study of
//! [`super::run_study`] itself). All `R x cases` runs share one local thread pool; then every
//! indicator's detection statistics ([`super::detection`]) over the replicas.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;

use super::StudyError;
use super::case::{CaseResult, run_case_until};
use super::cases::{StudyCase, build_cases};
use super::config::StudyConfig;
use super::detection::{IndicatorDetection, indicator_detection};
use super::sweep::{StudyResult, collect};

/// Where a replicated study is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StudyProgress {
    /// Runs (case x replica) completed.
    pub runs_done: usize,
    /// Runs in all.
    pub runs_total: usize,
    /// Cases per replica.
    pub cases: usize,
    /// Replicas.
    pub replicas: usize,
    /// Completed fraction of all runs, counting the running ones' progress (0 to 1).
    pub fraction: f64,
    /// Wall time since the start \[s\].
    pub elapsed_s: f64,
}

impl StudyProgress {
    /// Estimated wall time left \[s\], from the elapsed time and the completed fraction (NaN
    /// before anything is done).
    pub fn eta_s(&self) -> f64 {
        if self.fraction > 0.0 {
            self.elapsed_s * (1.0 - self.fraction) / self.fraction
        } else {
            f64::NAN
        }
    }
}

/// A replicated study.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplicatedStudy {
    /// The settings.
    pub config: StudyConfig,
    /// One study per replica, replica 0 first (its ranking is the sensitivity ranking of one
    /// seed, as [`super::run_study`] gives it).
    pub replicas: Vec<StudyResult>,
    /// Detection statistics per channel (study order) and indicator.
    pub detection: Vec<IndicatorDetection>,
    /// Wall time of all runs \[s\].
    pub wall_s: f64,
}

impl ReplicatedStudy {
    /// The detection statistics of one channel and indicator.
    pub fn find(&self, channel: &str, indicator: &str) -> Option<&IndicatorDetection> {
        self.detection
            .iter()
            .find(|d| d.channel == channel && d.indicator == indicator)
    }

    /// The cases (shared by every replica).
    pub fn cases(&self) -> &[StudyCase] {
        &self.replicas[0].cases
    }
}

/// The settings of replica `r`: irregularity and measurement seeds plus `r`.
pub fn replica_config(cfg: &StudyConfig, r: usize) -> StudyConfig {
    let mut c = cfg.clone();
    c.base.irregularity.seed = cfg.base.irregularity.seed.wrapping_add(r as u64);
    c.measurement.seed = cfg.measurement.seed.wrapping_add(r as u64);
    c
}

/// Runs every case of every replica, then the statistics. `progress` is called from the worker
/// threads a few hundred times per run.
pub fn run_replicated(
    cfg: &StudyConfig,
    progress: &(dyn Fn(&StudyProgress) + Sync),
) -> Result<ReplicatedStudy, StudyError> {
    run_replicated_until(cfg, progress, &super::solver::never)
}

/// [`run_replicated`] that stops with [`StudyError::Cancelled`] once `cancelled` is true: no
/// case starts after that, and a running co-simulation stops at its next communication step
/// with its FMU instances freed and its temporary folders deleted (a monolithic case runs to
/// its end). The CLI passes its signal flag.
pub fn run_replicated_until(
    cfg: &StudyConfig,
    progress: &(dyn Fn(&StudyProgress) + Sync),
    cancelled: super::solver::Cancelled<'_>,
) -> Result<ReplicatedStudy, StudyError> {
    let cases = build_cases(cfg)?;
    let solver = cfg.runner()?;
    let replicas = cfg.detection.replicas;
    let mut configs: Vec<StudyConfig> = (0..replicas).map(|r| replica_config(cfg, r)).collect();
    // The kept responses are replica 0's (StudyConfig::keep_responses).
    for c in configs.iter_mut().skip(1) {
        c.keep_responses = None;
    }
    let runs: Vec<(usize, usize)> = (0..replicas)
        .flat_map(|r| (0..cases.len()).map(move |c| (r, c)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(cfg.jobs)
        .thread_name(|i| format!("study-{i}"))
        .build()
        .map_err(|e| StudyError::Pool(e.to_string()))?;
    let start = Instant::now();
    let done = AtomicUsize::new(0);
    let partial: Mutex<Vec<f64>> = Mutex::new(vec![0.0; runs.len()]);
    let report = |run: usize, f: f64, finished: bool| {
        let fraction = {
            let Ok(mut p) = partial.lock() else { return };
            p[run] = f;
            p.iter().sum::<f64>() / runs.len() as f64
        };
        let runs_done = if finished {
            done.fetch_add(1, Ordering::Relaxed) + 1
        } else {
            done.load(Ordering::Relaxed)
        };
        progress(&StudyProgress {
            runs_done,
            runs_total: runs.len(),
            cases: cases.len(),
            replicas,
            fraction,
            elapsed_s: start.elapsed().as_secs_f64(),
        });
    };
    let results: Vec<CaseResult> = pool.install(|| {
        runs.par_iter()
            .enumerate()
            .map(|(i, &(r, c))| {
                let out = run_case_until(
                    &configs[r],
                    &cases[c],
                    solver.as_ref(),
                    &mut |f| report(i, f, false),
                    cancelled,
                );
                report(i, 1.0, true);
                out
            })
            .collect::<Result<_, _>>()
    })?;
    let wall_s = start.elapsed().as_secs_f64();
    let mut per_replica: Vec<Vec<CaseResult>> = vec![Vec::new(); replicas];
    for ((r, _), res) in runs.iter().zip(results) {
        per_replica[*r].push(res);
    }
    collect_replicated(cfg, per_replica, wall_s)
}

/// Assembles a replicated study from its runs made elsewhere (e.g. one task per run on a
/// cluster): `runs[r]` holds the case results of replica `r` in case order, each run with
/// [`replica_config`]`(cfg, r)`; then the ranking of every replica and the detection statistics,
/// exactly as [`run_replicated`] (which ends here) gives them. `wall_s` \[s\] is the wall time
/// of all runs.
pub fn collect_replicated(
    cfg: &StudyConfig,
    runs: Vec<Vec<CaseResult>>,
    wall_s: f64,
) -> Result<ReplicatedStudy, StudyError> {
    if runs.is_empty() || runs.len() != cfg.detection.replicas {
        return Err(crate::InputError::new(
            "results",
            format!("{} replicas", runs.len()),
            format!(
                "must hold the {} replicas of the study",
                cfg.detection.replicas
            ),
        )
        .into());
    }
    let studies: Vec<StudyResult> = runs
        .into_iter()
        .enumerate()
        .map(|(r, results)| collect(&replica_config(cfg, r), results, wall_s))
        .collect::<Result<_, _>>()?;
    let detection = detection_of(&studies, cfg.detection.false_alarm_probability);
    Ok(ReplicatedStudy {
        config: cfg.clone(),
        replicas: studies,
        detection,
        wall_s,
    })
}

/// The statistics of every channel and indicator over the replicas.
pub(crate) fn detection_of(studies: &[StudyResult], pfa: f64) -> Vec<IndicatorDetection> {
    let first = &studies[0];
    let Some(case0) = first.results.first() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (c, ch) in case0.channels.iter().enumerate() {
        for (i, (name, _)) in ch.indicators.named_values().iter().enumerate() {
            let values: Vec<Vec<f64>> = (0..first.results.len())
                .map(|case| {
                    studies
                        .iter()
                        .map(|s| s.results[case].channels[c].indicators.named_values()[i].1)
                        .collect()
                })
                .collect();
            out.push(indicator_detection(&ch.channel, name, &values, pfa));
        }
    }
    out
}
