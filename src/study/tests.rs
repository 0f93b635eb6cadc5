//! Scenario construction, input checks and the rank statistics (no simulation here; the study
//! runs are in tests/study.rs).

use super::cases::{build_cases, depth_limit_mm};
use super::config::{CrackGrowth, StudyConfig};
use super::ranking::spearman;
use super::{Solver, StudyError};
use crate::gear::{CrackProfile, PairGeometry, crack};
use crate::signal::{FrequencyStats, Indicators};
use crate::simulate::Scenario;

fn depth_study(cases: usize, max_pct: f64) -> StudyConfig {
    StudyConfig {
        cases,
        max_crack_pct: max_pct,
        ..StudyConfig::default()
    }
}

#[test]
fn depth_cases_are_even_steps_up_to_the_requested_share_of_the_limit() {
    // The limit is h_c / sin(nu) (Chen & Shao 2011), computed by gear::crack::max_depth_mm.
    let cfg = depth_study(5, 80.0);
    let cases = build_cases(&cfg).unwrap();
    let limit = crack::max_depth_mm(
        &PairGeometry::new(&cfg.base.gear).unwrap(),
        cfg.base.crack.angle_deg,
    );
    assert_eq!(depth_limit_mm(&cfg).unwrap(), limit);
    assert_eq!(cases.len(), 5);
    assert!(cases[0].is_healthy());
    assert_eq!(cases[0].crack.depth_mm, 0.0);
    assert_eq!((cases[0].depth_pct, cases[0].length_pct), (0.0, 0.0));
    let last = cases.last().unwrap();
    assert!((last.depth_mm - 0.8 * limit).abs() < 1e-12 * limit);
    assert!((last.depth_pct - 80.0).abs() < 1e-12);
    let step = last.depth_mm / 4.0;
    for (i, c) in cases.iter().enumerate() {
        assert_eq!(c.index, i);
        assert!(
            (c.depth_mm - i as f64 * step).abs() < 1e-12 * limit,
            "case {i}"
        );
        if i > 0 {
            // through-width: uniform over the whole face
            assert_eq!(c.crack.length_pct, 100.0);
            assert_eq!(c.crack.profile, CrackProfile::Uniform);
            assert_eq!(c.length_pct, 100.0);
        }
        assert_eq!(c.crack.angle_deg, cfg.base.crack.angle_deg);
        assert_eq!(c.size_pct(CrackGrowth::Depth), c.depth_pct);
    }
}

#[test]
fn width_cases_run_the_length_from_0_to_100_percent_at_a_fixed_depth() {
    let cfg = StudyConfig {
        growth: CrackGrowth::Width,
        cases: 5,
        width_depth_pct: 50.0,
        ..StudyConfig::default()
    };
    let cases = build_cases(&cfg).unwrap();
    let limit = depth_limit_mm(&cfg).unwrap();
    let lengths: Vec<f64> = cases.iter().map(|c| c.length_pct).collect();
    assert_eq!(lengths, vec![0.0, 25.0, 50.0, 75.0, 100.0]);
    assert!(cases[0].is_healthy());
    for c in &cases[1..] {
        assert!((c.depth_mm - 0.5 * limit).abs() < 1e-12 * limit);
        assert_eq!(c.crack.length_pct, c.length_pct);
        assert_eq!(c.crack.profile, CrackProfile::Parabolic);
        assert_eq!(c.size_pct(CrackGrowth::Width), c.length_pct);
    }
}

fn input_field(cfg: &StudyConfig) -> String {
    match build_cases(cfg) {
        Err(e) => e.field,
        Ok(_) => panic!("accepted {cfg:?}"),
    }
}

#[test]
fn bad_study_settings_name_their_field() {
    assert_eq!(input_field(&depth_study(1, 80.0)), "cases");
    assert_eq!(input_field(&depth_study(5, 100.0)), "max_crack_pct");
    assert_eq!(input_field(&depth_study(5, 0.0)), "max_crack_pct");
    assert_eq!(input_field(&depth_study(5, f64::NAN)), "max_crack_pct");
    let zero_duration = StudyConfig {
        duration_s: 0.0,
        ..StudyConfig::default()
    };
    assert_eq!(input_field(&zero_duration), "duration_s");
    let no_jobs = StudyConfig {
        jobs: 0,
        ..StudyConfig::default()
    };
    assert_eq!(input_field(&no_jobs), "jobs");
    let long_transient = StudyConfig {
        duration_s: 1.0,
        transient_s: 1.0,
        ..StudyConfig::default()
    };
    assert_eq!(input_field(&long_transient), "transient_s");
    let unknown_channel = StudyConfig {
        channels: vec!["motor[9].acc_z".into()],
        ..StudyConfig::default()
    };
    let e = build_cases(&unknown_channel).unwrap_err();
    assert_eq!(e.field, "channels");
    assert!(e.to_string().contains("motor[9].acc_z"), "{e}");
    let deep = StudyConfig {
        growth: CrackGrowth::Width,
        width_depth_pct: 120.0,
        ..StudyConfig::default()
    };
    assert_eq!(input_field(&deep), "width_depth_pct");
}

#[test]
fn the_cosim_solver_without_its_package_is_refused_clearly() {
    // A system the user names that is not there: the path, and no build hint (it would not help).
    let missing = std::path::Path::new("/nonexistent/locomotive.ssp");
    let e = Solver::Cosim.runner_at(missing).err().expect("refused");
    assert!(matches!(e, StudyError::SolverUnavailable(_)), "{e:?}");
    assert!(e.is_bad_input());
    assert!(e.to_string().contains("/nonexistent/locomotive.ssp"), "{e}");
    assert!(e.to_string().contains("no such file"), "{e}");
    assert!(!e.to_string().contains("tools/build-fmus"), "{e}");
    // The repository's package before tools/build-fmus has run (tests run from the repository
    // root, where it may exist: then the runner is built instead).
    match Solver::Cosim.runner_at(std::path::Path::new(super::solver::COSIM_SSP)) {
        Err(e) => assert!(e.to_string().contains("tools/build-fmus"), "{e}"),
        Ok(_) => assert!(std::path::Path::new(super::solver::COSIM_SSP).is_file()),
    }
}

#[test]
fn spearman_matches_hand_computed_rank_correlations() {
    // Spearman (1904): rho = 1 - 6 sum d^2 / (n (n^2 - 1)) without ties.
    let x = [0.0, 1.0, 2.0, 3.0, 4.0];
    assert_eq!(spearman(&x, &[1.0, 2.0, 4.0, 8.0, 16.0]), 1.0);
    assert_eq!(spearman(&x, &[5.0, 4.0, 3.0, 2.0, 1.0]), -1.0);
    // ranks of y: 1 3 2 4 5 -> d = 0 1 1 0 0, rho = 1 - 6 * 2 / 120 = 0.9
    let rho = spearman(&x, &[1.0, 3.0, 2.0, 4.0, 5.0]);
    assert!((rho - 0.9).abs() < 1e-12, "{rho}");
    // ties take the mean rank: y ranks 1, 2.5, 2.5 -> Pearson of (1 2 3) and (1 2.5 2.5)
    let rho = spearman(&[0.0, 1.0, 2.0], &[1.0, 2.0, 2.0]);
    assert!((rho - 3f64.sqrt() / 2.0).abs() < 1e-12, "{rho}");
    assert!(spearman(&x, &[1.0; 5]).is_nan());
    assert!(spearman(&x, &[1.0, f64::NAN, 2.0, 3.0, 4.0]).is_nan());
}

#[test]
fn the_chance_of_a_monotone_trend_follows_the_permutation_distribution() {
    use super::ranking::chance_probability;
    // Counted by hand: 3 cases, rho in {1, 0.5, -0.5, -1}, |rho| >= 0.8 for 2 of the 6 orders;
    // 5 cases, |rho| = 1 for 2 of 120, |rho| >= 0.8 (sum d^2 <= 4) for 2 x 8 of 120 (the
    // identity, 4 adjacent swaps, 3 pairs of disjoint adjacent swaps, and their reversals).
    assert!((chance_probability(3, 0.8) - 1.0 / 3.0).abs() < 1e-12);
    assert!((chance_probability(5, 1.0) - 2.0 / 120.0).abs() < 1e-12);
    assert!((chance_probability(5, 0.8) - 16.0 / 120.0).abs() < 1e-12);
    // Zar (1972), Table 1: the two-sided 5 % critical rho is 0.886 at n = 6 and 0.648 at
    // n = 10, so p(0.886) and p(0.648) are at most 0.05 and p just below them above it.
    assert!(chance_probability(6, 0.886) <= 0.05);
    assert!(chance_probability(6, 0.8) > 0.05);
    assert!(chance_probability(10, 0.648) <= 0.05);
    assert!(chance_probability(10, 0.6) > 0.05);
    // Large n: the normal approximation, decreasing with n.
    assert!(chance_probability(20, 0.8) < chance_probability(10, 0.8));
    assert_eq!(chance_probability(5, 0.0), 1.0);
}

#[test]
fn every_case_runs_the_base_scenario_with_only_its_crack_changed() {
    use super::case::case_scenario;
    let mut cfg = StudyConfig::default();
    cfg.base.irregularity.seed = 77;
    let cases = build_cases(&cfg).unwrap();
    let reference = Scenario {
        speed_kmh: cfg.speed_kmh,
        duration_s: cfg.duration_s,
        ..cfg.base.clone()
    };
    for c in &cases {
        let s = case_scenario(&cfg, c);
        assert_eq!(s.crack, c.crack);
        assert_eq!(s.irregularity.seed, 77);
        assert_eq!(
            Scenario {
                crack: reference.crack,
                ..s
            },
            reference,
            "case {}",
            c.index
        );
    }
}

/// Indicators all equal to `v`.
fn flat_indicators(v: f64) -> Indicators {
    Indicators {
        rms: v,
        kurtosis: v,
        crest_factor: v,
        peak_to_peak: v,
        fm0: v,
        fm4: v,
        m6a: v,
        m8a: v,
        na4: v,
        nb4: v,
        energy_ratio: v,
        sideband_level_factor: v,
        energy_operator_kurtosis: v,
        frequency: FrequencyStats {
            spectrum_mean: v,
            spectrum_variance: v,
            spectrum_skewness: v,
            spectrum_kurtosis: v,
            frequency_center: v,
            frequency_std: v,
            rms_frequency: v,
            frequency_p19: v,
            frequency_p20: v,
            frequency_p21: v,
            frequency_p22: v,
            frequency_p23: v,
            frequency_p24: v,
        },
    }
}

#[test]
fn ranking_puts_monotone_trends_first_then_the_largest_log_ratio() {
    use super::case::{CaseResult, ChannelResult, TvmsCurve};
    use super::ranking::{MONOTONE_RHO, most_sensitive, rank};
    let cfg = depth_study(4, 60.0);
    let cases = build_cases(&cfg).unwrap();
    // fm4 doubles at every step (monotone, R = 8); m8a jumps to 20x and falls back to 10x (ranks
    // 1 4 3 2, d = 0 -2 0 2 -> rho = 1 - 6 * 8 / 60 = 0.2, not monotone); na4 halves
    // steadily (monotone, R = 1/8, |ln R| = ln 8 = fm4's); rms drops slightly (monotone, R = 0.9).
    let series: [(&str, [f64; 4]); 4] = [
        ("fm4", [1.0, 2.0, 4.0, 8.0]),
        ("m8a", [1.0, 20.0, 15.0, 10.0]),
        ("na4", [1.0, 0.5, 0.25, 0.125 * (1.0 - 1e-9)]),
        ("rms", [1.0, 0.97, 0.93, 0.9]),
    ];
    let results: Vec<CaseResult> = cases
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut ind = flat_indicators(1.0);
            for (name, v) in &series {
                match *name {
                    "fm4" => ind.fm4 = v[i],
                    "m8a" => ind.m8a = v[i],
                    "na4" => ind.na4 = v[i],
                    _ => ind.rms = v[i],
                }
            }
            CaseResult {
                case: *c,
                tvms: TvmsCurve {
                    angle_rad: vec![],
                    stiffness_n_m: vec![],
                    cracked_tooth_engagement: crate::gear::AngleRange {
                        start_rad: 0.0,
                        end_rad: 0.0,
                    },
                    mesh_period_rad: 0.0,
                },
                channels: vec![ChannelResult {
                    channel: "motor[1].acc_z".into(),
                    unit: "m/s2".into(),
                    revolutions: 10,
                    shaft_hz: 36.9,
                    order_amplitudes: vec![],
                    indicators: ind,
                }],
                dofs: 37,
                real_time_factor: 1.0,
                wall_s: 0.0,
            }
        })
        .collect();
    let trends = rank(&results, CrackGrowth::Depth);
    assert_eq!(trends.len(), flat_indicators(0.0).named_values().len());
    let order: Vec<&str> = trends.iter().take(3).map(|t| t.indicator).collect();
    // na4's |ln R| is a hair above ln 8, so it leads fm4; m8a (larger ratio, not monotone) and
    // the flat indicators (NaN rho) come after every monotone one.
    assert_eq!(order, ["na4", "fm4", "rms"]);
    let fm4 = &trends[1];
    assert_eq!(fm4.normalised, vec![1.0, 2.0, 4.0, 8.0]);
    assert_eq!(fm4.ratio, 8.0);
    assert_eq!(fm4.spearman, 1.0);
    let m8a = trends.iter().find(|t| t.indicator == "m8a").unwrap();
    assert!((m8a.spearman - 0.2).abs() < 1e-12, "{}", m8a.spearman);
    assert!(m8a.spearman < MONOTONE_RHO && !m8a.monotone);
    assert_eq!(trends[3].indicator, "m8a");
    assert_eq!(
        most_sensitive(&trends, "motor[1].acc_z").unwrap().indicator,
        "na4"
    );
    assert_eq!(trends[0].size_pct, vec![0.0, 20.0, 40.0, 60.0]);
}

#[test]
fn a_cosim_failure_while_stepping_is_the_runs_not_the_users() {
    use crate::cosim::CosimError;
    use crate::master::{FmuError, MasterError, Status};
    // A component call that fails at t = 1.2 s: exit 1 with the case, the component and the call,
    // not "solver unavailable" (exit 2), which says the user asked for something missing.
    let step = CosimError::Master(Box::new(MasterError::Step {
        time_s: 1.2,
        source: Box::new(FmuError::Call {
            component: "drive3".into(),
            call: "fmi2DoStep",
            status: Status::Error,
            log: vec!["output mesh_force = NaN".into()],
        }),
    }));
    let e = super::solver::cosim_study_error(step).in_case(4);
    assert!(matches!(e, StudyError::Cosim { case: 4, .. }), "{e:?}");
    assert!(!e.is_bad_input());
    let text = e.to_string();
    for part in ["case 4", "drive3", "fmi2DoStep", "t = 1.2 s"] {
        assert!(text.contains(part), "{part} missing from {text}");
    }
    let write = CosimError::Output("disk full".into());
    assert!(!super::solver::cosim_study_error(write).is_bad_input());
    // A refused option or package stays the user's.
    let input = CosimError::Input(crate::InputError::new("step_s", 3e-5, "not a multiple"));
    let e = super::solver::cosim_study_error(input);
    assert!(matches!(e, StudyError::SolverUnavailable(_)), "{e:?}");
    assert!(e.is_bad_input());
}
