//! `locogear stiffness` run as a process: outputs, example config, and exit code 2 on bad input.

use std::path::Path;
use std::process::{Command, Output};

use locogear::gear::{CrackParams, CrackProfile, GearPairParams, TableParams, TvmsTable};

fn locogear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run locogear")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = locogear(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON summary")
}

#[test]
fn json_summary_has_exactly_the_documented_keys_and_consistent_values() {
    let v = json(&["stiffness", "--format", "json", "--points", "64"]);
    let obj = v.as_object().unwrap();
    let mut keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    keys.sort();
    let mut expected = vec![
        "contact_ratio",
        "healthy_mean",
        "healthy_min",
        "healthy_max",
        "cracked_mean",
        "cracked_min",
        "cracked_max",
        "reduction_single_contact_pct",
        "reduction_mean_pct",
    ];
    expected.sort();
    assert_eq!(keys, expected);
    let f = |k: &str| obj[k].as_f64().unwrap();
    // The demo run (no config) has a 5 mm crack: the mean drops, the single-contact zone most.
    assert!(f("cracked_mean") < f("healthy_mean"));
    let red = 100.0 * (1.0 - f("cracked_mean") / f("healthy_mean"));
    assert!((f("reduction_mean_pct") - red).abs() < 1e-9);
    assert!(f("reduction_single_contact_pct") > f("reduction_mean_pct"));
    // Same numbers as the library with the same inputs.
    let crack = CrackParams {
        depth_mm: 5.0,
        ..CrackParams::default()
    };
    let tp = TableParams {
        points_per_mesh: 64,
        ..TableParams::default()
    };
    let t = TvmsTable::build(&GearPairParams::default(), &crack, &tp).unwrap();
    assert_eq!(f("cracked_mean"), t.mean());
    assert_eq!(f("contact_ratio"), t.geometry().contact_ratio);
}

#[test]
fn csv_and_png_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("k.csv");
    let png = dir.path().join("k.png");
    let out = locogear(&[
        "stiffness",
        "--points",
        "64",
        "--crack-depth",
        "3",
        "--crack-profile",
        "linear",
        "--crack-length",
        "50",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "pinion_angle [rad],healthy_stiffness [N/m],cracked_stiffness [N/m],pairs_in_contact [-]"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 23 * 64);
    let crack = CrackParams {
        depth_mm: 3.0,
        profile: CrackProfile::Linear,
        length_pct: 50.0,
        ..CrackParams::default()
    };
    let tp = TableParams {
        points_per_mesh: 64,
        ..TableParams::default()
    };
    let t = TvmsTable::build(&GearPairParams::default(), &crack, &tp).unwrap();
    let h = TvmsTable::healthy(&GearPairParams::default(), &tp).unwrap();
    // Shortest round-trip numbers: the CSV gives back the tables' values exactly.
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], t.angle(i));
        assert_eq!(r[1], h.values()[i]);
        assert_eq!(r[2], t.values()[i]);
        assert_eq!(r[3] as u8, t.pairs_at_points()[i]);
    }
    // The crack lowers the stiffness somewhere and raises it nowhere.
    assert!(rows.iter().any(|r| r[2] < r[1]));
    assert!(rows.iter().all(|r| r[2] <= r[1]));
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");
}

#[test]
fn example_config_loads_and_flags_override_it() {
    assert!(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/stiffness.toml")
            .exists()
    );
    let base = [
        "stiffness",
        "--config",
        "examples/stiffness.toml",
        "--format",
        "json",
    ];
    let from_file = json(&[&base[..], &["--points", "64"]].concat());
    let healthy = json(&[&base[..], &["--points", "64", "--crack-depth", "0"]].concat());
    assert!(from_file["cracked_mean"].as_f64() < healthy["cracked_mean"].as_f64());
    assert_eq!(healthy["cracked_mean"], healthy["healthy_mean"]);
}

fn assert_bad_input(args: &[&str], needles: &[&str]) {
    let out = locogear(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{n}' missing in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_input_exits_with_2_and_names_field_value_and_limit() {
    // Crack past the centre line: h_c / sin 45 deg = 12.700 mm for the reference pinion.
    assert_bad_input(
        &["stiffness", "--crack-depth", "13"],
        &["crack.depth_mm", "13 mm", "12.700 mm"],
    );
    assert_bad_input(
        &["stiffness", "--crack-depth", "-1"],
        &["crack.depth_mm", "-1", ">= 0"],
    );
    assert_bad_input(
        &["stiffness", "--crack-depth", "NaN"],
        &["crack.depth_mm", "NaN"],
    );
    assert_bad_input(
        &["stiffness", "--crack-angle", "0"],
        &["crack.angle_deg", "(0, 90]"],
    );
    assert_bad_input(
        &["stiffness", "--crack-length", "150"],
        &["crack.length_pct", "150"],
    );
    assert_bad_input(
        &["stiffness", "--slices", "0"],
        &["table.slices", "[1, 10000]"],
    );
    assert_bad_input(&["stiffness", "--points", "2"], &["table.points_per_mesh"]);
    // Issue 14 item 7: a table too coarse for the stated accuracy (7 points moved the mean by
    // 6 %) is refused, naming the field, the value and the limit.
    assert_bad_input(
        &["stiffness", "--points", "7"],
        &["table.points_per_mesh", "7", "[64, 100000]"],
    );
    assert_bad_input(
        &["stiffness", "--points", "63"],
        &["table.points_per_mesh", "63", "[64, 100000]"],
    );
    assert_bad_input(&["stiffness", "--crack-profile", "wavy"], &["wavy"]);
    assert_bad_input(
        &["stiffness", "--config", "no/such/file.toml"],
        &["cannot read config"],
    );
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("[gear]\nmodul_mm = 3\n", vec!["modul_mm"]),
        (
            "[gear]\nface_width_mm = 0\n",
            vec!["gear.face_width_mm", "> 0"],
        ),
        (
            "[gear]\npinion_teeth = 12\n",
            vec!["gear.pinion_teeth", "12", "17.10"],
        ),
        (
            "[gear]\npinion_bore_radius_mm = 90\n",
            vec!["gear.pinion_bore_radius_mm", "90", "75.500 mm"],
        ),
        (
            "[gear]\nyoungs_modulus_gpa = -206\n",
            vec!["gear.youngs_modulus_gpa"],
        ),
        ("[crack]\ntooth = 30\n", vec!["crack.tooth", "30", "< 23"]),
    ];
    for (i, (toml, needles)) in cases.iter().enumerate() {
        let path = dir.path().join(format!("bad{i}.toml"));
        std::fs::write(&path, toml).unwrap();
        assert_bad_input(&["stiffness", "--config", path.to_str().unwrap()], needles);
    }
}
