//! `locogear analyze` on a small synthetic response CSV written by the test.

use std::f64::consts::TAU;
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

const FS_HZ: f64 = 10_000.0;

/// Writes `responses.csv`: 2 s at 10 kHz, pinion at 37 Hz (constant speed), motor acceleration =
/// mesh order 23 + a pure order-7 sine (the only content outside the regular orders).
fn write_csv(path: &Path, duration_s: f64) {
    let mut text = String::from(
        "time [s],motor[1].acc_z [m/s2],drive[1].pinion_angle [rad],vehicle.speed [m/s]\n",
    );
    let n = (duration_s * FS_HZ) as usize;
    for i in 0..n {
        let t = i as f64 / FS_HZ;
        let theta = TAU * 37.0 * t + 0.3;
        let acc = 2.0 * (23.0 * theta).cos() + 0.5 * (7.0 * theta).sin();
        writeln!(text, "{t},{acc},{theta},27.78").unwrap();
    }
    std::fs::write(path, text).unwrap();
}

fn locogear() -> Command {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
}

#[test]
fn analyze_writes_indicators_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("responses.csv");
    write_csv(&csv, 2.0);
    let out = dir.path().join("out");
    let status = locogear()
        .args(["analyze", "--in"])
        .arg(&csv)
        .args([
            "--channel",
            "motor[1].acc_z",
            "--shaft",
            "pinion",
            "--drive",
            "1",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    for f in [
        "indicators.json",
        "indicators.csv",
        "asa.png",
        "difference.png",
        "order_spectrum.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("indicators.json")).unwrap())
            .unwrap();
    assert_eq!(json["teeth"], 23);
    assert_eq!(json["unit"], "m/s2");
    assert!((json["mean_shaft_hz"].as_f64().unwrap() - 37.0).abs() < 1e-6);
    // The difference signal is the order-7 sine alone: M6A = E[sin^6]/E[sin^2]^3 = 2.5 and
    // M8A = 4.375 (closed forms).
    let ind = &json["indicators"];
    let m6a = ind["m6a"].as_f64().unwrap();
    let m8a = ind["m8a"].as_f64().unwrap();
    assert!((m6a - 2.5).abs() < 0.01, "M6A {m6a}");
    assert!((m8a - 4.375).abs() < 0.02, "M8A {m8a}");
    // CSV: a header and one row with the same number of cells, FM4 of the order-7 sine = 1.5.
    let text = std::fs::read_to_string(out.join("indicators.csv")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2);
    let header: Vec<&str> = lines[0].split(',').collect();
    let row: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(header.len(), row.len());
    let fm4: f64 = row[header.iter().position(|h| *h == "fm4").unwrap()]
        .parse()
        .unwrap();
    assert!((fm4 - 1.5).abs() < 0.01, "FM4 {fm4}");
}

#[test]
fn missing_channel_exits_2_and_names_it() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("responses.csv");
    write_csv(&csv, 0.1);
    let output = locogear()
        .args(["analyze", "--in"])
        .arg(&csv)
        .args(["--channel", "wheelset[3].acc_z", "--out"])
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(err.contains("wheelset[3].acc_z"), "{err}");
    assert!(
        err.contains("motor[1].acc_z"),
        "available channels listed: {err}"
    );
}

#[test]
fn too_short_a_record_and_bad_numbers_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("responses.csv");
    // 0.02 s is less than one revolution at 37 Hz (27 ms).
    write_csv(&csv, 0.02);
    let run = |csv: &Path| {
        locogear()
            .args(["analyze", "--in"])
            .arg(csv)
            .args(["--channel", "motor[1].acc_z", "--out"])
            .arg(dir.path().join("out"))
            .output()
            .unwrap()
    };
    let output = run(&csv);
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("revolution"));
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "time [s],motor[1].acc_z [m/s2],drive[1].pinion_angle [rad]\n0,1,0\n0.0001,abc,0.02\n",
    )
    .unwrap();
    let output = run(&bad);
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(err.contains("abc") && err.contains("line 3"), "{err}");
}

/// Runs `analyze` with `args` and returns the output (exit status, stderr) and the parsed
/// `indicators.json` when it succeeded.
fn analyze(args: &[&str], out: &Path) -> (std::process::Output, Option<serde_json::Value>) {
    let output = locogear()
        .arg("analyze")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let json = output.status.success().then(|| {
        serde_json::from_str(&std::fs::read_to_string(out.join("indicators.json")).unwrap())
            .unwrap()
    });
    (output, json)
}

/// The order-7 sine's closed forms (see `analyze_writes_indicators_and_figures`).
fn assert_order_7_sine(json: &serde_json::Value) {
    let ind = &json["indicators"];
    let m6a = ind["m6a"].as_f64().unwrap();
    let m8a = ind["m8a"].as_f64().unwrap();
    assert!((m6a - 2.5).abs() < 0.01, "M6A {m6a}");
    assert!((m8a - 4.375).abs() < 0.02, "M8A {m8a}");
}

#[test]
fn start_leaves_out_a_transient() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("responses.csv");
    // 2 s as in `write_csv`, the first 0.5 s with a decaying 1234.5 Hz burst on top (not
    // synchronous with the shaft, like a start-up transient).
    let mut text = String::from("time [s],motor[1].acc_z [m/s2],drive[1].pinion_angle [rad]\n");
    for i in 0..20_000 {
        let t = i as f64 / FS_HZ;
        let theta = TAU * 37.0 * t + 0.3;
        let mut acc = 2.0 * (23.0 * theta).cos() + 0.5 * (7.0 * theta).sin();
        if t < 0.5 {
            acc += 50.0 * (-t / 0.1).exp() * (TAU * 1234.5 * t).sin();
        }
        writeln!(text, "{t},{acc},{theta}").unwrap();
    }
    std::fs::write(&csv, text).unwrap();
    let args = ["--in", csv.to_str().unwrap(), "--channel", "motor[1].acc_z"];
    let (output, json) = analyze(&args, &dir.path().join("all"));
    assert!(output.status.success());
    let m8a_all = json.unwrap()["indicators"]["m8a"].as_f64().unwrap();
    eprintln!("M8A with the transient {m8a_all}");
    assert!(
        (m8a_all - 4.375).abs() > 0.5,
        "the transient spoils the average: M8A {m8a_all}"
    );
    for flag in ["--start", "--transient"] {
        let mut with_start = args.to_vec();
        with_start.extend([flag, "0.5"]);
        let (output, json) = analyze(&with_start, &dir.path().join("cut"));
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let json = json.unwrap();
        assert_order_7_sine(&json);
        assert!((json["start_time_s"].as_f64().unwrap() - 0.5).abs() < 1e-9);
        assert_eq!(json["warnings"].as_array().unwrap().len(), 0);
    }
    let mut late = args.to_vec();
    late.extend(["--start", "5"]);
    let (output, _) = analyze(&late, &dir.path().join("late"));
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("--start 5"));
}

#[test]
fn too_few_revolutions_warn() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("responses.csv");
    // 0.3 s at 37 Hz: 11 revolutions, fewer than the 20 the warning asks for.
    write_csv(&csv, 0.3);
    let args = ["--in", csv.to_str().unwrap(), "--channel", "motor[1].acc_z"];
    let (output, json) = analyze(&args, &dir.path().join("out"));
    assert!(output.status.success());
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("warning") && err.contains("fewer than 20"),
        "{err}"
    );
    let json = json.unwrap();
    let revolutions = json["revolutions"].as_u64().unwrap();
    assert!((9..20).contains(&revolutions), "{revolutions}");
    assert_eq!(json["warnings"].as_array().unwrap().len(), 1);
}

#[test]
fn a_channel_of_another_drive_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("responses.csv");
    std::fs::write(
        &csv,
        "time [s],motor[2].acc_z [m/s2],drive[1].pinion_angle [rad],drive[2].pinion_angle [rad]\n\
         0,1,0,0\n0.0001,1,0.02,0.02\n",
    )
    .unwrap();
    let (output, _) = analyze(
        &[
            "--in",
            csv.to_str().unwrap(),
            "--channel",
            "motor[2].acc_z",
            "--drive",
            "1",
        ],
        &dir.path().join("out"),
    );
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("drive 2") && err.contains("--drive 2"),
        "{err}"
    );
}

/// Measured data: a time column in ms under another name, a channel in g, and the tachometer as
/// once-per-revolution pulse times, from a file or from a column of the CSV itself (empty cells
/// after the last pulse). The average is the same as with the angle.
#[test]
fn measured_data_with_a_pulse_tachometer() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("measured.csv");
    let f_shaft = 37.0;
    // Pulse k at the angle 2 pi k of theta = 2 pi 37 t + 0.3.
    let pulses: Vec<f64> = (1..74)
        .map(|k| (TAU * k as f64 - 0.3) / (TAU * f_shaft))
        .collect();
    let mut text = String::from("acc [g],t [ms],tacho [s]\n");
    for i in 0..20_000 {
        let t = i as f64 / FS_HZ;
        let theta = TAU * f_shaft * t + 0.3;
        let acc = 2.0 * (23.0 * theta).cos() + 0.5 * (7.0 * theta).sin();
        let pulse = pulses.get(i).map_or(String::new(), |p| p.to_string());
        writeln!(text, "{acc},{},{pulse}", t * 1e3).unwrap();
    }
    std::fs::write(&csv, text).unwrap();
    let file = dir.path().join("pulses.txt");
    let lines: Vec<String> = pulses.iter().map(|p| p.to_string()).collect();
    std::fs::write(&file, format!("pulse time [s]\n{}\n", lines.join("\n"))).unwrap();
    let common = [
        "--in",
        csv.to_str().unwrap(),
        "--channel",
        "acc",
        "--time-column",
        "t",
    ];
    for extra in [
        vec!["--pulses", file.to_str().unwrap()],
        vec!["--pulses", csv.to_str().unwrap(), "--pulse-column", "tacho"],
    ] {
        let mut args = common.to_vec();
        args.extend(extra);
        let (output, json) = analyze(&args, &dir.path().join("out"));
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let json = json.unwrap();
        assert_order_7_sine(&json);
        assert_eq!(json["unit"], "g");
        assert!((json["mean_shaft_hz"].as_f64().unwrap() - f_shaft).abs() < 1e-6);
        assert!((json["sample_interval_s"].as_f64().unwrap() - 1e-4).abs() < 1e-12);
        assert!(json.get("drive").is_none());
        assert!(json["revolutions"].as_u64().unwrap() >= 70);
    }
    // Pulses that go backwards are refused, naming the pulse.
    std::fs::write(&file, "0.1\n0.2\n0.15\n").unwrap();
    let mut args = common.to_vec();
    args.extend(["--pulses", file.to_str().unwrap()]);
    let (output, _) = analyze(&args, &dir.path().join("out"));
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("pulse 3"));
}

#[test]
fn a_missing_time_column_and_non_uniform_sampling_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("gap.csv");
    let mut text = String::from("time [s],motor[1].acc_z [m/s2],drive[1].pinion_angle [rad]\n");
    for i in 0..2000 {
        // A gap of 10 samples at 0.1 s (a lost block of a logger).
        let j = if i < 1000 { i } else { i + 10 };
        let t = j as f64 / FS_HZ;
        writeln!(text, "{t},{},{}", (TAU * 860.0 * t).sin(), TAU * 37.0 * t).unwrap();
    }
    std::fs::write(&csv, text).unwrap();
    let (output, _) = analyze(
        &["--in", csv.to_str().unwrap(), "--channel", "motor[1].acc_z"],
        &dir.path().join("out"),
    );
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("uniform sampling") && err.contains("t = 0.0999"),
        "{err}"
    );
    let (output, _) = analyze(
        &[
            "--in",
            csv.to_str().unwrap(),
            "--channel",
            "motor[1].acc_z",
            "--time-column",
            "zeit",
        ],
        &dir.path().join("out"),
    );
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("zeit") && err.contains("--time-column"),
        "{err}"
    );
}
