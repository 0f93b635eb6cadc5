//! `locogear plot` on a short simulated run: the figures are written and the marked mesh
//! frequency, harmonics and sidebands are those of the run's own pinion speed; the spectrum's
//! largest line near the mesh is the mesh frequency.

use std::path::Path;
use std::process::{Command, Output};

fn locogear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run locogear")
}

/// Column `name` (header cell `name [unit]`) of a response CSV.
fn column(path: &Path, name: &str) -> Vec<f64> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let i = r
        .headers()
        .unwrap()
        .iter()
        .position(|h| h.split(" [").next() == Some(name))
        .unwrap();
    r.records()
        .map(|rec| rec.unwrap()[i].parse().unwrap())
        .collect()
}

#[test]
fn plot_marks_the_mesh_frequency_of_the_run_and_its_sidebands() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let r = locogear(&[
        "simulate",
        "--duration",
        "0.6",
        "--sample-rate",
        "10000",
        "--out",
        run.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let csv = run.join("responses.csv");
    let plot = dir.path().join("plot");
    let r = locogear(&[
        "plot",
        "--in",
        csv.to_str().unwrap(),
        "--channel",
        "motor[1].acc_z,axlebox[1].acc_z",
        "--start",
        "0.1",
        "--out",
        plot.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(plot.join("plot.json")).unwrap()).unwrap();
    // The pinion frequency from the run itself: the mean pinion speed from t = 0.1 s.
    let time = column(&csv, "time");
    let speed = column(&csv, "drive[1].pinion_speed");
    let late: Vec<f64> = time
        .iter()
        .zip(&speed)
        .filter(|(t, _)| **t >= 0.1)
        .map(|(_, w)| *w)
        .collect();
    let pinion_hz = late.iter().sum::<f64>() / late.len() as f64 / std::f64::consts::TAU;
    let f = |key: &str| summary[key].as_f64().unwrap();
    assert!((f("pinion_hz") - pinion_hz).abs() <= 1e-12 * pinion_hz);
    let mesh = f("mesh_hz");
    assert!((mesh - 23.0 * pinion_hz).abs() <= 1e-12 * mesh);
    // docs/model.md section 11: 848.8 Hz at 100 km/h (z2 V / (2 pi R) = 120 x 27.78 / 3.927 m).
    assert!((mesh / 848.8 - 1.0).abs() < 0.005, "mesh {mesh} Hz");
    let list = |key: &str| -> Vec<f64> {
        summary[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    // Three harmonics below 3.5 mesh orders, two sidebands either side of each.
    let harmonics = list("mesh_harmonics_hz");
    assert_eq!(harmonics.len(), 3);
    for (k, h) in harmonics.iter().enumerate() {
        assert!((h - (k + 1) as f64 * mesh).abs() <= 1e-9 * mesh);
    }
    let sidebands = list("sidebands_hz");
    assert_eq!(sidebands.len(), 12);
    for k in 1..=3 {
        for j in [-2.0, -1.0, 1.0, 2.0] {
            let want = k as f64 * mesh + j * pinion_hz;
            assert!(
                sidebands.iter().any(|s| (s - want).abs() <= 1e-9 * mesh),
                "sideband {want} Hz missing from {sidebands:?}"
            );
        }
    }
    // The spectra show the mesh: the largest line between 0.5 and 1.5 f_mesh is within one
    // resolution bin of it, on the motor and (through its alias) the axle box.
    let resolution = f("resolution_hz");
    assert!((resolution - 1.0 / 0.5).abs() < 0.01, "{resolution}");
    let channels = summary["channels"].as_array().unwrap();
    assert_eq!(channels.len(), 2);
    for c in channels {
        let peak = c["peak_near_mesh_hz"].as_f64().unwrap();
        assert!(
            (peak - mesh).abs() <= resolution,
            "{}: peak {peak} Hz, mesh {mesh} Hz",
            c["channel"]
        );
        let png = std::fs::read(plot.join(c["figure"].as_str().unwrap())).unwrap();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    }
    // An unknown channel is refused with exit code 2 and the list of those in the file.
    let r = locogear(&[
        "plot",
        "--in",
        csv.to_str().unwrap(),
        "--channel",
        "motor[9].acc_z",
        "--out",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("motor[9].acc_z") && err.contains("motor[1].acc_z"),
        "{err}"
    );
}
