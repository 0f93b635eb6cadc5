//! The crack-propagation study end to end: in memory on a small depth study (library), and the
//! `locogear study` command on a tiny one (files, exit codes).

use std::path::Path;
use std::process::Command;

use locogear::study::output::write_all;
use locogear::study::{StudyConfig, run_study};

fn csv_rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| rec.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn small_depth_study_shows_the_crack_in_the_motor_moments_and_ranks_every_indicator() {
    // 3 depth cases up to 80 % of the limit, 1.5 s at 100 km/h (about 48 pinion revolutions after
    // the 0.2 s transient), one irregularity seed: the crack is the only difference between cases.
    let cfg = StudyConfig {
        cases: 3,
        max_crack_pct: 80.0,
        duration_s: 1.5,
        transient_s: 0.2,
        speed_kmh: 100.0,
        jobs: 2,
        ..StudyConfig::default()
    };
    let result = run_study(&cfg, &|_| {}).unwrap();
    assert_eq!(result.results.len(), 3);
    for r in &result.results {
        assert_eq!(r.channels.len(), cfg.channels.len());
    }
    // The crack's once-per-revolution impulse makes the difference signal of the cracked drive's
    // motor more impulsive: FM4 (Stewart 1977), M6A and M8A (Martin 1989) grow with the crack
    // (docs/model.md section 11; Chen, Zhai & Wang 2019).
    let motor = cfg
        .channels
        .iter()
        .position(|c| c == "motor[1].acc_z")
        .unwrap();
    let (h, l) = (
        &result.results[0].channels[motor].indicators,
        &result.results[2].channels[motor].indicators,
    );
    assert!(l.fm4 > h.fm4, "FM4 {} -> {}", h.fm4, l.fm4);
    assert!(l.m6a > h.m6a, "M6A {} -> {}", h.m6a, l.m6a);
    assert!(l.m8a > h.m8a, "M8A {} -> {}", h.m8a, l.m8a);

    let dir = tempfile::tempdir().unwrap();
    write_all(&result, dir.path()).unwrap();
    let (header, rows) = csv_rows(&dir.path().join("indicators.csv"));
    // 7 key columns, then one column per indicator
    let n = header.len() - 7;
    for name in ["kurtosis", "fm4", "m6a", "m8a", "na4", "spectrum_kurtosis"] {
        assert!(
            header[7..].iter().any(|h| h == name),
            "{name} in {header:?}"
        );
    }
    assert_eq!(
        rows.len(),
        3 * cfg.channels.len(),
        "one row per case and channel"
    );
    for case in 0..3 {
        for ch in &cfg.channels {
            let hits = rows
                .iter()
                .filter(|r| r[0] == case.to_string() && &r[4] == ch)
                .count();
            assert_eq!(hits, 1, "case {case}, {ch}");
        }
    }
    let (header, rows) = csv_rows(&dir.path().join("ranking.csv"));
    assert_eq!(header[0], "channel");
    assert_eq!(
        rows.len(),
        cfg.channels.len() * n,
        "every indicator of every channel"
    );
    for ch in &cfg.channels {
        let mut names: Vec<&str> = rows
            .iter()
            .filter(|r| &r[0] == ch)
            .map(|r| r[2].as_str())
            .collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), n, "{ch}");
    }
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    for ch in &cfg.channels {
        let section = report.split(&format!("### `{ch}`")).nth(1).unwrap();
        assert!(
            section.trim_start().starts_with("Most sensitive: **"),
            "{ch}: {section}"
        );
    }
}

fn locogear() -> Command {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
}

fn is_png(path: &Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

/// `--keep-responses`: each case's responses (study channels and tachometer) are kept, and
/// their numbers round-trip, so analysing them again gives the study's indicators exactly.
fn kept_responses_reproduce_the_indicators(out: &Path) {
    let (_, rows) = csv_rows(&out.join("indicators.csv"));
    let (units_header, units) = csv_rows(&out.join("indicators_units.csv"));
    assert_eq!(units_header, ["column", "unit", "description"]);
    let unit_of = |c: &str| units.iter().find(|r| r[0] == c).map(|r| r[1].clone());
    assert_eq!(unit_of("rms").as_deref(), Some("m/s2"));
    assert_eq!(unit_of("fm4").as_deref(), Some("-"));
    assert_eq!(unit_of("frequency_center").as_deref(), Some("order"));
    assert_eq!(unit_of("shaft_frequency [Hz]").as_deref(), Some("Hz"));
    let (header, _) = csv_rows(&out.join("indicators.csv"));
    for column in &header {
        assert!(unit_of(column).is_some(), "no unit for {column}");
    }
    for case in 0..2 {
        let path = out.join(format!("responses/case_{case}/responses.csv"));
        let (names, data) = csv_rows(&path);
        assert_eq!(
            names,
            [
                "time [s]",
                "wheelset[1].acc_z [m/s2]",
                "wheelset[1].acc_x [m/s2]",
                "motor[1].acc_z [m/s2]",
                "motor[1].acc_x [m/s2]",
                "drive[1].pinion_angle [rad]"
            ]
        );
        // 0.6 s at the study's 10 kHz, both ends included.
        assert_eq!(data.len(), 6001);
        let column =
            |i: usize| -> Vec<f64> { data.iter().map(|r| r[i].parse().unwrap()).collect() };
        let (time, motor, angle) = (column(0), column(3), column(5));
        let first = time.partition_point(|&t| t < 0.1);
        let n = time.len();
        let dt = (time[n - 1] - time[first]) / (n - 1 - first) as f64;
        let mut cfg = locogear::signal::AnalysisConfig::default();
        cfg.derived.teeth = 23;
        let a =
            locogear::signal::analyze_angle(&motor[first..], &angle[first..], dt, &cfg).unwrap();
        let row = rows
            .iter()
            .find(|r| r[0] == case.to_string() && r[4] == "motor[1].acc_z")
            .unwrap();
        let fm4_column = header.iter().position(|h| h == "fm4").unwrap();
        let m8a_column = header.iter().position(|h| h == "m8a").unwrap();
        assert_eq!(
            row[fm4_column].parse::<f64>().unwrap(),
            a.indicators.fm4,
            "case {case}"
        );
        assert_eq!(
            row[m8a_column].parse::<f64>().unwrap(),
            a.indicators.m8a,
            "case {case}"
        );
    }
}

#[test]
fn study_command_writes_tables_figures_and_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let o = locogear()
        .args([
            "study",
            "--cases",
            "2",
            "--duration",
            "0.6",
            "--transient",
            "0.1",
            "--jobs",
            "2",
            "--replicas",
            "1",
            "--chain",
            "off",
            "--keep-responses",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        stdout.contains("2 cases") && stdout.contains("2 jobs"),
        "{stdout}"
    );
    kept_responses_reproduce_the_indicators(&out);
    assert!(stdout.contains("wall time"), "{stdout}");
    let (header, rows) = csv_rows(&out.join("indicators.csv"));
    assert_eq!(
        &header[..5],
        [
            "case",
            "crack_depth [mm]",
            "crack_depth [% of limit]",
            "crack_length [% of face width]",
            "channel"
        ]
    );
    assert!(header.iter().any(|h| h == "m8a"));
    assert_eq!(rows.len(), 2 * 4);
    let (header, _) = csv_rows(&out.join("ranking.csv"));
    assert!(header.iter().any(|h| h == "sensitivity_ratio [-]"));
    assert!(header.iter().any(|h| h == "spearman_rho [-]"));
    let pngs: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "png"))
        .collect();
    // tvms + (spectra + indicators) for each of the 4 channels
    assert_eq!(pngs.len(), 1 + 2 * 4, "{pngs:?}");
    assert!(pngs.iter().all(|p| is_png(p)), "{pngs:?}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("M8A"));
    assert!(report.contains("tvms.png"));
}

#[test]
fn bad_study_flags_exit_2_naming_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 6] = [
        (&["--cases", "1"], "cases"),
        (&["--max-crack", "100"], "max_crack_pct"),
        (&["--duration", "0"], "duration_s"),
        (&["--jobs", "0"], "jobs"),
        (&["--solver", "nonsense"], "nonsense"),
        (&["--scenario", "width", "--max-crack", "50"], "--max-crack"),
    ];
    for (flags, needle) in cases {
        let o = locogear()
            .arg("study")
            .args(flags)
            .arg("--out")
            .arg(dir.path())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flags:?}: {stderr}");
        assert!(stderr.contains(needle), "{flags:?}: {stderr}");
    }
}

#[test]
fn results_do_not_depend_on_the_number_of_jobs() {
    // Cases share nothing mutable: one thread or two must give bit-identical indicators.
    let cfg = |jobs| StudyConfig {
        cases: 2,
        duration_s: 0.5,
        transient_s: 0.1,
        jobs,
        ..StudyConfig::default()
    };
    let (one, two) = (
        run_study(&cfg(1), &|_| {}).unwrap(),
        run_study(&cfg(2), &|_| {}).unwrap(),
    );
    for (a, b) in one.results.iter().zip(&two.results) {
        for (ca, cb) in a.channels.iter().zip(&b.channels) {
            let bits = |c: &locogear::study::ChannelResult| -> Vec<u64> {
                c.indicators
                    .named_values()
                    .iter()
                    .map(|(_, v)| v.to_bits())
                    .collect()
            };
            assert_eq!(bits(ca), bits(cb), "case {}, {}", a.case.index, ca.channel);
        }
    }
}

#[test]
fn cases_run_one_by_one_and_collected_give_the_study_of_run_study() {
    // What a distributed study does (python -m locogear.study): every case run on its own,
    // possibly elsewhere and in any order, then study::collect. It must be run_study's result to
    // the last bit (wall times aside), and collect must refuse results of other cases.
    use locogear::study::case::run_case;
    use locogear::study::collect;
    let cfg = StudyConfig {
        cases: 3,
        duration_s: 0.6,
        jobs: 1,
        ..StudyConfig::default()
    };
    let whole = run_study(&cfg, &|_| {}).unwrap();
    let solver = cfg.solver.runner().unwrap();
    let mut results: Vec<_> = whole
        .cases
        .iter()
        .rev()
        .map(|c| run_case(&cfg, c, solver.as_ref(), &mut |_| {}).unwrap())
        .collect();
    results.reverse();
    let strip = |mut r: locogear::study::CaseResult| {
        r.wall_s = 0.0;
        r.real_time_factor = 0.0;
        r
    };
    let collected = collect(&cfg, results.clone(), whole.wall_s).unwrap();
    assert_eq!(collected.cases, whole.cases);
    assert_eq!(collected.depth_limit_mm, whole.depth_limit_mm);
    assert_eq!(collected.trends, whole.trends);
    for (a, b) in collected.results.into_iter().zip(whole.results) {
        assert_eq!(strip(a), strip(b));
    }
    let err = collect(&cfg, results[..2].to_vec(), 0.0).unwrap_err();
    assert!(err.to_string().contains("results"), "{err}");
    results.swap(0, 1);
    let err = collect(&cfg, results, 0.0).unwrap_err();
    assert!(
        err.is_bad_input() && err.to_string().contains("in order"),
        "{err}"
    );
}

#[test]
fn the_cosim_solver_gives_the_standalone_indicators() {
    // issue 17: `study --solver cosim` (default interpolated algorithm, communication step = the
    // internal step, where it is the monolithic scheme up to rounding) gives the standalone
    // study's indicators within 2 % on the same cases. Needs systems/locomotive.ssp
    // (tools/build-fmus).
    let ssp = Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/locomotive.ssp");
    assert!(
        ssp.is_file(),
        "{} missing: run tools/build-fmus",
        ssp.display()
    );
    let standalone_cfg = StudyConfig {
        cases: 2,
        max_crack_pct: 60.0,
        duration_s: 0.8,
        transient_s: 0.2,
        speed_kmh: 100.0,
        jobs: 2,
        ..StudyConfig::default()
    };
    let cosim_cfg = StudyConfig {
        solver: locogear::study::Solver::Cosim,
        ..standalone_cfg.clone()
    };
    let standalone = run_study(&standalone_cfg, &|_| {}).unwrap();
    let cosim = run_study(&cosim_cfg, &|_| {}).unwrap();
    let mut worst: (f64, String) = (0.0, String::new());
    for (a, b) in standalone.results.iter().zip(&cosim.results) {
        for (ca, cb) in a.channels.iter().zip(&b.channels) {
            assert_eq!(ca.channel, cb.channel);
            let (x, y) = (&ca.indicators, &cb.indicators);
            let pairs = [
                ("rms", x.rms, y.rms),
                ("kurtosis", x.kurtosis, y.kurtosis),
                ("crest_factor", x.crest_factor, y.crest_factor),
                ("fm0", x.fm0, y.fm0),
                ("fm4", x.fm4, y.fm4),
                ("m6a", x.m6a, y.m6a),
                ("m8a", x.m8a, y.m8a),
                ("na4", x.na4, y.na4),
                ("nb4", x.nb4, y.nb4),
                ("energy_ratio", x.energy_ratio, y.energy_ratio),
            ];
            for (name, s, c) in pairs {
                let d = (c - s).abs() / s.abs().max(1e-12);
                if d > worst.0 {
                    worst = (d, format!("{} {name}: {s} vs {c}", ca.channel));
                }
                assert!(d < 0.02, "{} {name}: standalone {s}, cosim {c}", ca.channel);
            }
        }
    }
    println!(
        "largest relative indicator difference {:.3e} ({})",
        worst.0, worst.1
    );
}
