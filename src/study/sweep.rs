//! Running every case of a study on a local thread pool and ranking the indicators.

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use rayon::prelude::*;

use super::StudyError;
use super::case::{CaseResult, run_case};
use super::cases::{StudyCase, build_cases, depth_limit_mm};
use super::config::StudyConfig;
use super::ranking::{IndicatorTrend, rank};

/// Everything a study produced.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyResult {
    /// The settings it ran with.
    pub config: StudyConfig,
    /// The cases, healthy first.
    pub cases: Vec<StudyCase>,
    /// The depth limit h_c / sin(nu) \[mm\].
    pub depth_limit_mm: f64,
    /// One result per case, in case order.
    pub results: Vec<CaseResult>,
    /// Every indicator's trend, per channel in study order, each channel ranked
    /// (see [`super::ranking`]).
    pub trends: Vec<IndicatorTrend>,
    /// Wall time of the whole study \[s\].
    pub wall_s: f64,
}

impl StudyResult {
    /// The trends of one channel, ranked.
    pub(crate) fn channel_trends<'a>(
        &'a self,
        channel: &'a str,
    ) -> impl Iterator<Item = &'a IndicatorTrend> + 'a {
        self.trends.iter().filter(move |t| t.channel == channel)
    }
}

/// Runs the study: every case in parallel on a pool of `cfg.jobs` threads (its own pool, not
/// rayon's global one), then the ranking. `progress` receives the completed fraction of all runs
/// (0 to 1) from the worker threads.
pub fn run_study(
    cfg: &StudyConfig,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<StudyResult, StudyError> {
    let cases = build_cases(cfg)?;
    let solver = cfg.runner()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(cfg.jobs)
        .thread_name(|i| format!("study-{i}"))
        .build()
        .map_err(|e| StudyError::Pool(e.to_string()))?;
    let done: Vec<AtomicU64> = cases.iter().map(|_| AtomicU64::new(0)).collect();
    let report = |case: usize, fraction: f64| {
        done[case].store(fraction.to_bits(), Ordering::Relaxed);
        let total: f64 = done
            .iter()
            .map(|d| f64::from_bits(d.load(Ordering::Relaxed)))
            .sum();
        progress(total / done.len() as f64);
    };
    let start = Instant::now();
    let results: Vec<CaseResult> = pool.install(|| {
        cases
            .par_iter()
            .map(|case| {
                let r = run_case(cfg, case, solver.as_ref(), &mut |f| report(case.index, f));
                report(case.index, 1.0);
                r
            })
            .collect::<Result<_, _>>()
    })?;
    collect(cfg, results, start.elapsed().as_secs_f64())
}

/// Assembles a study from the results of its cases, however they were run (this process's pool in
/// [`run_study`], or one [`run_case`] per task of a distributed scheduler): checks that `results`
/// holds exactly the cases of `cfg` in order, then ranks the indicators. `wall_s` is the wall time
/// of the whole study \[s\].
pub fn collect(
    cfg: &StudyConfig,
    results: Vec<CaseResult>,
    wall_s: f64,
) -> Result<StudyResult, StudyError> {
    let cases = build_cases(cfg)?;
    let depth_limit_mm = depth_limit_mm(cfg)?;
    if results.len() != cases.len() {
        return Err(crate::InputError::new(
            "results",
            format!("{} case results", results.len()),
            format!("must hold the {} cases of the study", cases.len()),
        )
        .into());
    }
    if let Some((r, c)) = results.iter().zip(&cases).find(|(r, c)| r.case != **c) {
        return Err(crate::InputError::new(
            "results",
            format!("case {} at position {}", r.case.index, c.index),
            "must be the study's cases in order, each run with this study's settings",
        )
        .into());
    }
    let trends = rank(&results, cfg.growth);
    Ok(StudyResult {
        config: cfg.clone(),
        cases,
        depth_limit_mm,
        results,
        trends,
        wall_s,
    })
}
