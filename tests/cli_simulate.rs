//! `locogear simulate` run as a process: a short run writes responses.csv (units in the header)
//! and summary.json (run figures); bad scenarios exit with code 2 and name the field.

use std::process::{Command, Output};

fn locogear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run locogear")
}

#[test]
fn a_short_run_writes_the_channels_with_units_and_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let out_s = out.to_str().unwrap();
    let r = locogear(&[
        "simulate",
        "--duration",
        "0.02",
        "--sample-rate",
        "1000",
        "--out",
        out_s,
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let csv = std::fs::read_to_string(out.join("responses.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time [s]");
    for needed in [
        "carbody.acc_z [m/s2]",
        "bogie[2].acc_pitch [rad/s2]",
        "wheelset[4].acc_z [m/s2]",
        "motor[1].acc_z [m/s2]",
        "wheel_rail[3].wheel_load [N]",
        "wheel_rail[1].creep_force [N]",
        "drive[1].mesh_force [N]",
        "drive[2].mesh_stiffness [N/m]",
        "drive[1].dte [m]",
        "drive[4].pinion_speed [rad/s]",
        "drive[1].motor_torque [N.m]",
        "vehicle.speed [m/s]",
        "vehicle.position [m]",
    ] {
        assert!(header.contains(&needed), "{needed} missing from {header:?}");
    }
    // 0.02 s at 1 kHz: samples at 0, 1, ..., 20 ms.
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 21);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert!(rows.iter().flatten().all(|x| x.is_finite()));
    let speed = header
        .iter()
        .position(|h| *h == "vehicle.speed [m/s]")
        .unwrap();
    // The default scenario runs at 100 km/h.
    assert!(
        (rows[20][speed] - 100.0 / 3.6).abs() < 0.05,
        "{}",
        rows[20][speed]
    );

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let run = &summary["run"];
    for key in [
        "simulated_s",
        "wall_s",
        "real_time_factor",
        "steps",
        "step_s",
        "dofs",
        "highest_circular_frequency_rad_s",
        "static_axle_loads_n",
        "static_wheel_loads_q_n",
        "initial_motor_torque_nm",
        "channels",
    ] {
        assert!(!run[key].is_null(), "summary run.{key} missing: {run}");
    }
    assert_eq!(run["steps"], 1000); // 0.02 s / 2e-5 s
    assert!(
        run["dofs"].as_u64().unwrap() > 37,
        "the Zhai track adds DOFs"
    );
    assert_eq!(summary["scenario"]["speed_kmh"], 100.0);
    assert!(summary["scenario"]["track"]["pad_stiffness_n_m"].is_number());
}

#[test]
fn bad_scenarios_exit_2_and_name_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("bad.toml");
    std::fs::write(
        &config,
        "duration_s = 0.01\n[track]\npad_stiffness_n_m = -1.0\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let cases: [(Vec<&str>, &str); 5] = [
        (
            vec!["--config", config.to_str().unwrap()],
            "track.pad_stiffness_n_m",
        ),
        (vec!["--duration", "-1"], "duration_s"),
        (vec!["--duration", "0.01", "--step", "5e-4"], "step_s"),
        (vec!["--duration", "0.01", "--speed", "1000"], "speed_kmh"),
        // 10,000 s at 100 km/h is 278 km of rail, past the 210 km an irregularity profile holds
        // (2^23 samples at 0.025 m): refused up front in the run's terms.
        (vec!["--duration", "10000"], "duration_s = 10000"),
    ];
    for (flags, field) in cases {
        let mut args = vec!["simulate", "--out", out.to_str().unwrap()];
        args.extend(flags.iter().copied());
        let r = locogear(&args);
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(field), "{args:?}: {stderr}");
        assert!(
            !out.join("responses.csv").exists(),
            "no output on bad input"
        );
    }
    let unknown = dir.path().join("unknown.toml");
    std::fs::write(&unknown, "[track]\nrail_colour = 3\n").unwrap();
    let r = locogear(&["simulate", "--config", unknown.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("rail_colour"));
}

#[test]
fn channels_select_the_columns_and_numbers_are_short_and_exact() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let r = locogear(&[
        "simulate",
        "--duration",
        "0.02",
        "--sample-rate",
        "1000",
        "--channels",
        "motor[*].acc_z,axlebox[1].acc_z,drive[1].dte",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let csv = std::fs::read_to_string(out.join("responses.csv")).unwrap();
    let mut lines = csv.lines();
    // In recording order, each once; the alias writes its channel.
    assert_eq!(
        lines.next().unwrap(),
        "time [s],wheelset[1].acc_z [m/s2],motor[1].acc_z [m/s2],drive[1].dte [m],\
         motor[2].acc_z [m/s2],motor[3].acc_z [m/s2],motor[4].acc_z [m/s2]"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 21);
    for row in &rows {
        for cell in row.split(',') {
            // Shortest round-trip text: at most 24 characters (sign, 17 digits, point,
            // exponent), and the text is the canonical one of the value it parses to.
            let x: f64 = cell.parse().unwrap();
            assert!(cell.len() <= 24, "{cell}");
            assert_eq!(locogear::simulate::channels::number_text(x), cell);
        }
    }
    // The DTE is tiny (metres): written in scientific form, not as 0.0000000...
    assert!(
        rows[5].split(',').nth(3).unwrap().contains('e'),
        "{}",
        rows[5]
    );
    let r = locogear(&[
        "simulate",
        "--duration",
        "0.02",
        "--channels",
        "motor[1].acc_y",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("motor[1].acc_y") && err.contains("wheelset[1].acc_z"),
        "{err}"
    );
}

/// Reads the `time [s]` column and the column whose header starts with `name` of a responses.csv.
fn column(path: &std::path::Path, name: &str) -> (Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let i = header
        .iter()
        .position(|h| h.starts_with(&format!("{name} [")))
        .unwrap_or_else(|| panic!("{name} not in {header:?}"));
    let (mut t, mut x) = (Vec::new(), Vec::new());
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        t.push(cells[0].parse().unwrap());
        x.push(cells[i].parse().unwrap());
    }
    (t, x)
}

/// Largest amplitude of a Hann-windowed single-frequency DFT of `x` (sampled at `fs`) within
/// `f_hz +- 20 Hz` (1 Hz grid), amplitude-corrected for the window (a sine of amplitude `c`
/// gives `c`).
fn peak_amplitude(x: &[f64], fs: f64, f_hz: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos())
        .collect();
    let gain: f64 = w.iter().sum::<f64>() / 2.0;
    (-20..=20)
        .map(|df| {
            let f = f_hz + f64::from(df);
            let (mut re, mut im) = (0.0, 0.0);
            for (i, (&v, &wi)) in x.iter().zip(&w).enumerate() {
                let p = std::f64::consts::TAU * f * i as f64 / fs;
                re += (v - mean) * wi * p.cos();
                im -= (v - mean) * wi * p.sin();
            }
            re.hypot(im) / gain
        })
        .fold(0.0, f64::max)
}

/// The default output (10 kHz) is the 50 kHz integration output through the anti-alias
/// decimator, and the mesh stiffness's 7th harmonic (5.94 kHz at 100 km/h, above the 5 kHz
/// output Nyquist frequency) does not come back as an alias at 10 - 5.94 = 4.06 kHz: kept every
/// 5th sample it would, at its full amplitude.
#[test]
fn the_default_output_rate_is_decimated_without_aliasing() {
    let dir = tempfile::tempdir().unwrap();
    let default = dir.path().join("default");
    let full = dir.path().join("full");
    for (out, extra) in [(&default, vec![]), (&full, vec!["--sample-rate", "50000"])] {
        let mut args = vec![
            "simulate",
            "--duration",
            "0.3",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        let r = locogear(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    }
    let name = "drive[1].mesh_stiffness";
    let (t10, x10) = column(&default.join("responses.csv"), name);
    let (t50, x50) = column(&full.join("responses.csv"), name);
    assert_eq!(x50.len(), 15_001);
    assert_eq!(x10.len(), 3_001);
    assert!((t10[1] - 1e-4).abs() < 1e-12, "10 kHz: {}", t10[1]);
    assert!((t50[1] - 2e-5).abs() < 1e-12);
    // Point by point: the library's decimator over the 50 kHz rows gives the 10 kHz rows.
    let mut d = locogear::signal::decimate::Decimator::new(5, 1).unwrap();
    let mut y = Vec::new();
    let mut emit = |_t: f64, v: &[f64]| -> Result<(), ()> {
        y.push(v[0]);
        Ok(())
    };
    for (&t, &v) in t50.iter().zip(&x50) {
        d.push(t, &[v], &mut emit).unwrap();
    }
    d.finish(&mut emit).unwrap();
    assert_eq!(y.len(), x10.len());
    let e = (y
        .iter()
        .zip(&x10)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        / x10.iter().map(|b| b * b).sum::<f64>())
    .sqrt();
    assert!(e < 1e-12, "e = {e}");
    // Aliasing: the 7th mesh harmonic of the 50 kHz record against what the 10 kHz output
    // holds at its alias frequency, beyond what the 50 kHz record itself holds there.
    let mesh_hz = 120.0 * (100.0 / 3.6) / (std::f64::consts::TAU * 0.625);
    let (f7, alias) = (7.0 * mesh_hz, 10_000.0 - 7.0 * mesh_hz);
    let a7 = peak_amplitude(&x50[5000..], 50_000.0, f7);
    let at_alias_50 = peak_amplitude(&x50[5000..], 50_000.0, alias);
    let at_alias_10 = peak_amplitude(&x10[1000..], 10_000.0, alias);
    let kept: Vec<f64> = x50.iter().step_by(5).copied().collect();
    let at_alias_kept = peak_amplitude(&kept[1000..], 10_000.0, alias);
    assert!(a7 > 1e6, "the TVMS has a 7th mesh harmonic: {a7} N/m");
    assert!(
        at_alias_kept > 0.5 * a7,
        "keeping every 5th sample aliases it: {at_alias_kept} of {a7}"
    );
    assert!(
        at_alias_10 <= at_alias_50 + 1e-3 * a7,
        "alias at {alias:.0} Hz: {at_alias_10} N/m in the 10 kHz output, {at_alias_50} N/m in \
         the 50 kHz record, 7th harmonic {a7} N/m"
    );
}

/// Runs `analyze` on `motor[1].acc_z` of `csv` and returns (FM4, M8A).
fn fm4_m8a(csv: &std::path::Path, out: &std::path::Path) -> (f64, f64) {
    let r = locogear(&[
        "analyze",
        "--in",
        csv.to_str().unwrap(),
        "--channel",
        "motor[1].acc_z",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("indicators.json")).unwrap())
            .unwrap();
    let ind = &json["indicators"];
    (ind["fm4"].as_f64().unwrap(), ind["m8a"].as_f64().unwrap())
}

/// Writes `time`, `motor[1].acc_z` and `drive[1].pinion_angle` as a response CSV.
fn write_three(path: &std::path::Path, t: &[f64], acc: &[f64], angle: &[f64]) {
    use std::fmt::Write as _;
    let mut text = String::from("time [s],motor[1].acc_z [m/s2],drive[1].pinion_angle [rad]\n");
    for i in 0..t.len() {
        let _ = writeln!(text, "{},{},{}", t[i], acc[i], angle[i]);
    }
    std::fs::write(path, text).unwrap();
}

/// The README's route (`simulate --duration 1`, then `analyze --channel 'motor[1].acc_z'`, now at
/// the anti-aliased 10 kHz) against an independent unaliased reference of the same band: the
/// 50 kHz record (every integration step) with every DFT bin above 4.5 kHz (the middle of the
/// decimator's 4 to 5 kHz transition band) zeroed, analysed at 50 kHz. The 50 kHz record itself
/// is no reference of the same band: it keeps the mesh harmonics 6 to 22 (5.1 to 18.7 kHz), which
/// the difference signal does not remove (FM4 6.2 healthy). The old default (every 10th step,
/// 5 kHz; issue 14 measured FM4 5.19 and M8A 425 on an earlier model) gives FM4 4.42 and M8A 227
/// on this run against the reference's 3.67 and 174: the aliased route is checked to fail.
#[test]
fn the_readme_route_gives_the_indicators_of_an_unaliased_record_of_the_same_band() {
    use rustfft::{FftPlanner, num_complex::Complex64};
    let dir = tempfile::tempdir().unwrap();
    let default = dir.path().join("default");
    let full = dir.path().join("full");
    for (out, extra) in [(&default, vec![]), (&full, vec!["--sample-rate", "50000"])] {
        let mut args = vec![
            "simulate",
            "--duration",
            "1",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        let r = locogear(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        assert!(
            !String::from_utf8_lossy(&r.stderr).contains("warning"),
            "no rate warning at 100 km/h: {}",
            String::from_utf8_lossy(&r.stderr)
        );
    }
    let (fm4, m8a) = fm4_m8a(&default.join("responses.csv"), &dir.path().join("a10"));
    let (t, acc) = column(&full.join("responses.csv"), "motor[1].acc_z");
    let (_, angle) = column(&full.join("responses.csv"), "drive[1].pinion_angle");
    // Brick-wall low-pass by the DFT (the mean kept; the record is not periodic, but the
    // discontinuity at its ends is below 4.5 kHz's share of the analysis).
    let n = acc.len();
    let mut spectrum: Vec<Complex64> = acc.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(n).process(&mut spectrum);
    for (k, c) in spectrum.iter_mut().enumerate() {
        let f_hz = k.min(n - k) as f64 * 50_000.0 / n as f64;
        if f_hz > 4500.0 {
            *c = Complex64::new(0.0, 0.0);
        }
    }
    planner.plan_fft_inverse(n).process(&mut spectrum);
    let low: Vec<f64> = spectrum.iter().map(|c| c.re / n as f64).collect();
    let reference = dir.path().join("reference.csv");
    write_three(&reference, &t, &low, &angle);
    let (fm4_ref, m8a_ref) = fm4_m8a(&reference, &dir.path().join("aref"));
    eprintln!("FM4 {fm4} vs {fm4_ref}, M8A {m8a} vs {m8a_ref}");
    assert!((fm4 / fm4_ref - 1.0).abs() < 0.02, "FM4 {fm4} vs {fm4_ref}");
    // M8A (the eighth moment) moves with the band edge: the same reference with the edge at 4
    // or 5 kHz instead of 4.5 kHz gives 137 or 218 for 174 (measured on this run), so the
    // decimator's gradual transition band alone accounts for a few per cent.
    assert!((m8a / m8a_ref - 1.0).abs() < 0.05, "M8A {m8a} vs {m8a_ref}");
    // The band matched exactly: the 50 kHz record's DFT weighted by the magnitude of the
    // decimator's own low-pass (its taps for 50 kHz -> 10 kHz, evaluated by their DTFT; zero
    // phase, as the decimator compensates its delay) and analysed at 50 kHz. What is left between
    // the two routes is what the decimation itself adds: aliasing, and the ASA's interpolation at
    // 10 kHz rather than 50 kHz. Issue 14's limit, 2 %, holds for both indicators.
    let taps = locogear::signal::decimate::design_taps(5).unwrap();
    let mut matched: Vec<Complex64> = acc.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    planner.plan_fft_forward(n).process(&mut matched);
    for (k, c) in matched.iter_mut().enumerate() {
        let f = k.min(n - k) as f64 / n as f64;
        *c *= locogear::signal::decimate::magnitude(&taps, f);
    }
    planner.plan_fft_inverse(n).process(&mut matched);
    let band: Vec<f64> = matched.iter().map(|c| c.re / n as f64).collect();
    let same_band = dir.path().join("same_band.csv");
    write_three(&same_band, &t, &band, &angle);
    let (fm4_band, m8a_band) = fm4_m8a(&same_band, &dir.path().join("aband"));
    eprintln!("same band: FM4 {fm4_band}, M8A {m8a_band}");
    assert!(
        (fm4 / fm4_band - 1.0).abs() < 0.02,
        "FM4 {fm4} vs {fm4_band}"
    );
    assert!(
        (m8a / m8a_band - 1.0).abs() < 0.02,
        "M8A {m8a} vs {m8a_band}"
    );
    // Kept every 10th step (the old 5 kHz default), the same record aliases and fails both.
    let every_10th = |x: &[f64]| -> Vec<f64> { x.iter().step_by(10).copied().collect() };
    let aliased = dir.path().join("aliased.csv");
    write_three(
        &aliased,
        &every_10th(&t),
        &every_10th(&acc),
        &every_10th(&angle),
    );
    let (fm4_aliased, m8a_aliased) = fm4_m8a(&aliased, &dir.path().join("aalias"));
    eprintln!("aliased 5 kHz: FM4 {fm4_aliased}, M8A {m8a_aliased}");
    assert!((fm4_aliased / fm4_ref - 1.0).abs() > 0.1);
    assert!((m8a_aliased / m8a_ref - 1.0).abs() > 0.1);
}

/// A rate that is not a whole number of steps per sample is refused with the possible rates
/// (issue 14 item 7: 3000 Hz used to write 2941 Hz and record 3000), and a rate too low for the
/// mesh warns.
#[test]
fn output_rates_are_honoured_exactly_or_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let r = locogear(&[
        "simulate",
        "--duration",
        "0.01",
        "--sample-rate",
        "3000",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(
        err.contains("sample_rate_hz")
            && err.contains("3000")
            && err.contains("2941.18")
            && err.contains("3125.00"),
        "{err}"
    );
    assert!(!out.join("responses.csv").exists());
    // 2500 Hz (20 steps) keeps up to 1 kHz only: the 3rd mesh harmonic is filtered out, said so.
    let r = locogear(&[
        "simulate",
        "--duration",
        "0.01",
        "--sample-rate",
        "2500",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(r.status.success(), "{err}");
    assert!(err.contains("warning") && err.contains("2583"), "{err}");
    let (t, _) = column(&out.join("responses.csv"), "vehicle.speed");
    assert_eq!(t.len(), 26);
    assert!((t[25] - 0.01).abs() < 1e-12);
}

/// Issue 14 item 4: one default output folder convention, `<command>-out` in the working
/// directory, for every command that writes a folder; stated in each `--help`, and kept by a run
/// without `--out` (simulate, then analyze of what it wrote).
#[test]
fn every_command_writes_to_its_own_command_out_folder_by_default() {
    for command in ["simulate", "cosim", "analyze", "plot", "study"] {
        let help = locogear(&[command, "--help"]);
        let text = String::from_utf8_lossy(&help.stdout);
        assert!(
            text.contains(&format!("[default: {command}-out]")),
            "{command} --help: {text}"
        );
    }
    let cwd = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let r = std::process::Command::new(env!("CARGO_BIN_EXE_locogear"))
            .args(args)
            .current_dir(cwd.path())
            .output()
            .unwrap();
        assert!(
            r.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&r.stderr)
        );
    };
    run(&["simulate", "--duration", "0.4"]);
    assert!(cwd.path().join("simulate-out/responses.csv").is_file());
    assert!(cwd.path().join("simulate-out/summary.json").is_file());
    run(&[
        "analyze",
        "--in",
        "simulate-out/responses.csv",
        "--channel",
        "motor[1].acc_z",
    ]);
    assert!(cwd.path().join("analyze-out/indicators.json").is_file());
    let entries: Vec<String> = std::fs::read_dir(cwd.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let mut entries = entries;
    entries.sort();
    assert_eq!(entries, ["analyze-out", "simulate-out"]);
}
