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
    let cases: [(Vec<&str>, &str); 4] = [
        (
            vec!["--config", config.to_str().unwrap()],
            "track.pad_stiffness_n_m",
        ),
        (vec!["--duration", "-1"], "duration_s"),
        (vec!["--duration", "0.01", "--step", "5e-4"], "step_s"),
        (vec!["--duration", "0.01", "--speed", "1000"], "speed_kmh"),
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
