//! The 9-component system `systems/locomotive-motors.ssp` (issue 13 item 4; docs/model.md section
//! 13.4): LocomotiveTrack + 4 TractionMotor + 4 GearTransmission under `locogear cosim --ssp`, and
//! a crack study on it (`locogear study --system`). Needs tools/build-fmus (it writes both
//! systems). The agreement with fmpy's simulate_ssp is checked in tests/python/test_ssp.py.
//!
//! - With the motor's time constant at its lower limit (1e-6 s, docs/model.md section 13.2) and no
//!   ripple, each motor passes the demand on within a communication step, so the 9-component
//!   system must reproduce the 5-component one (the demand feeds the drive directly) on drive 1's
//!   channels: e = rms(a - b) / rms(b) <= 0.1 % point by point (issue 13).
//! - With the default ripple, motor[1].acc_x has a line at 6 f_s, within one frequency bin of
//!   f_s = p omega_r / (2 pi) + f_sl T / T_max (docs/model.md section 13.1).

use std::path::{Path, PathBuf};
use std::process::Command;

/// The drive-1 channels compared (LocomotiveTrack's wheelset/motor 1 responses and drive 1's
/// mesh force; the general run's `component.variable` names).
const DRIVE1: [&str; 6] = [
    "LocomotiveTrack.wheelset[1].acc_z",
    "LocomotiveTrack.wheelset[1].acc_x",
    "LocomotiveTrack.motor[1].acc_z",
    "LocomotiveTrack.motor[1].acc_x",
    "LocomotiveTrack.wheel_rail[1].wheel_load",
    "drive1.mesh_force",
];

fn system(name: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("systems")
        .join(name);
    assert!(
        path.is_file(),
        "{} missing: run tools/build-fmus first",
        path.display()
    );
    path
}

fn locogear() -> Command {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
}

/// `locogear cosim --ssp ssp args --out out`: the columns of responses.csv by name (units cut).
fn cosim(ssp: &Path, out: &Path, args: &[String]) -> Vec<(String, Vec<f64>)> {
    let run = locogear()
        .args(["cosim", "--ssp"])
        .arg(ssp)
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(out.join("responses.csv")).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.split(" [").next().unwrap_or(h).to_string())
        .collect();
    let mut columns: Vec<(String, Vec<f64>)> = names.into_iter().map(|n| (n, Vec::new())).collect();
    for line in lines {
        for ((_, c), x) in columns.iter_mut().zip(line.split(',')) {
            c.push(x.parse().unwrap());
        }
    }
    columns
}

fn column<'a>(columns: &'a [(String, Vec<f64>)], name: &str) -> &'a [f64] {
    &columns
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} not recorded"))
        .1
}

fn rms(x: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = x.fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    (sum / n.max(1) as f64).sqrt()
}

/// `--set motor{k}.<name>=<value>` for the four motors.
fn every_motor(name: &str, value: f64) -> Vec<String> {
    (1..=4)
        .flat_map(|k| ["--set".to_string(), format!("motor{k}.{name}={value}")])
        .collect()
}

fn run_args(algorithm: &str, stop_s: f64, record: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = ["--algorithm", algorithm, "--stop"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    args.push(stop_s.to_string());
    args.push("--record".into());
    args.extend(record.iter().map(|s| s.to_string()));
    args
}

#[test]
fn without_lag_and_ripple_the_motors_system_reproduces_the_five_component_one() {
    let dir = tempfile::tempdir().unwrap();
    let stop_s = 0.1;
    // Gauss-Seidel in the torque's order (LocomotiveTrack, motor k, drive k): each drive gets the
    // demand of the same communication point through its motor, as it gets it directly in the
    // 5-component system (under Jacobi the motor would add one communication step of delay).
    let args = run_args("gauss-seidel", stop_s, &DRIVE1);
    let five = cosim(&system("locomotive.ssp"), &dir.path().join("five"), &args);
    let mut nine_args = args.clone();
    // The lower limit of control.time_constant (docs/model.md section 13.2) and no ripple.
    nine_args.extend(every_motor("control.time_constant", 1e-6));
    nine_args.extend(every_motor("inverter.ripple_6", 0.0));
    nine_args.extend(every_motor("inverter.ripple_12", 0.0));
    let nine = cosim(
        &system("locomotive-motors.ssp"),
        &dir.path().join("nine"),
        &nine_args,
    );
    let order = std::fs::read_to_string(dir.path().join("nine/summary.json")).unwrap();
    assert!(
        order.contains(
            r#""LocomotiveTrack",
    "motor1",
    "drive1""#
        ),
        "{order}"
    );
    let steps = (stop_s / 2e-5).round() as usize;
    assert_eq!(column(&five, "time").len(), steps + 1);
    assert_eq!(column(&five, "time"), column(&nine, "time"));
    for name in DRIVE1 {
        let (a, b) = (column(&nine, name), column(&five, name));
        let e = rms(a.iter().zip(b).map(|(x, y)| x - y)) / rms(b.iter().copied());
        println!("{name}: e = {e:.3e} (rms {:.4e})", rms(b.iter().copied()));
        assert!(rms(b.iter().copied()) > 0.0, "{name} is trivial");
        assert!(e <= 1e-3, "{name}: e = {e:.3e} > 0.1 %");
    }
    // Not trivially equal: the motors are in the torque path (a one-step lag of the demand).
    let a = column(&nine, "drive1.mesh_force");
    let b = column(&five, "drive1.mesh_force");
    assert!(
        a.iter().zip(b).any(|(x, y)| x != y),
        "the two systems ran the same model"
    );
}

#[test]
fn the_inverter_ripple_puts_a_line_at_six_times_the_stator_frequency_on_motor_1() {
    let dir = tempfile::tempdir().unwrap();
    // 0.3 s at the 2e-5 s step: bins of 1 / 0.3 s = 3.3 Hz.
    let stop_s = 0.3;
    let record = [
        "LocomotiveTrack.motor[1].acc_x",
        "motor1.stator_frequency",
        "LocomotiveTrack.vehicle.speed",
    ];
    let motors = system("locomotive-motors.ssp");
    let on = cosim(
        &motors,
        &dir.path().join("on"),
        &run_args("jacobi", stop_s, &record),
    );
    let mut off_args = run_args("jacobi", stop_s, &record);
    off_args.extend(every_motor("inverter.ripple_6", 0.0));
    off_args.extend(every_motor("inverter.ripple_12", 0.0));
    let off = cosim(&motors, &dir.path().join("off"), &off_args);

    // The prediction (docs/model.md section 13.1): at 100 km/h (27.78 m/s) on the 0.625 m wheel
    // through the 120/23 gear (sections 3.6 and 5.4) omega_r = V / R * 120 / 23; the mean torque
    // T = F R / (4 * 120 / 23) of the default train F = 69.12 kN (40 % of 4 x 1.2 MW at
    // 100 km/h, section 5.4); p = 2, f_sl = 1.5 Hz, T_max = 1.2 MW / 139.13 rad/s (section 13.3).
    let speed = 100.0 / 3.6;
    let ratio = 120.0 / 23.0;
    let omega_r = speed / 0.625 * ratio;
    let torque = 0.4 * 4.0 * 1.2e6 / speed * 0.625 / (4.0 * ratio);
    let t_max = 1.2e6 / (60.0 / 3.6 / 0.625 * ratio);
    let f_s = 2.0 * omega_r / std::f64::consts::TAU + 1.5 * torque / t_max;
    let predicted = 6.0 * f_s;
    assert!(
        (predicted - 445.0).abs() < 1.0,
        "docs/model.md: 445 Hz, got {predicted}"
    );
    // The motor's own stator frequency agrees with the prediction (the speed is held).
    let fs_run = column(&on, "motor1.stator_frequency");
    let fs_mean = fs_run.iter().sum::<f64>() / fs_run.len() as f64;
    assert!(
        (fs_mean - f_s).abs() < 0.005 * f_s,
        "stator frequency {fs_mean} Hz, predicted {f_s} Hz"
    );

    let dt = 2e-5;
    let spectrum = |columns: &[(String, Vec<f64>)]| {
        // Past the first 0.02 s (the start from steady running settles).
        let x = &column(columns, "LocomotiveTrack.motor[1].acc_x")[1000..];
        locogear::signal::spectrum::amplitude_spectrum_hz(x, dt).unwrap()
    };
    let (freqs, a_on) = spectrum(&on);
    let (_, a_off) = spectrum(&off);
    let df = freqs[1];
    // The largest line of the ripple run between 0.8 and 1.2 times the prediction.
    let band: Vec<usize> = (0..freqs.len())
        .filter(|&i| freqs[i] > 0.8 * predicted && freqs[i] < 1.2 * predicted)
        .collect();
    let peak = *band
        .iter()
        .max_by(|&&i, &&j| a_on[i].total_cmp(&a_on[j]))
        .unwrap();
    println!(
        "predicted 6 f_s = {predicted:.2} Hz, line at {:.2} Hz (bin {df:.2} Hz): {:.3e} m/s2 with \
         ripple, {:.3e} without",
        freqs[peak], a_on[peak], a_off[peak]
    );
    assert!(
        (freqs[peak] - predicted).abs() <= df,
        "line at {} Hz, predicted {predicted} Hz, bin {df} Hz",
        freqs[peak]
    );
    // The line is the ripple's: the run without ripple has none there.
    assert!(
        a_on[peak] > 5.0 * a_off[peak],
        "{} with ripple, {} without",
        a_on[peak],
        a_off[peak]
    );
}

#[test]
fn a_crack_study_runs_on_the_motors_system_and_names_its_cases() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let run = locogear()
        .args(["study", "--system"])
        .arg(system("locomotive-motors.ssp"))
        .args([
            "--cases",
            "2",
            "--duration",
            "0.25",
            "--transient",
            "0.05",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("locomotive-motors.ssp"), "{report}");
}
