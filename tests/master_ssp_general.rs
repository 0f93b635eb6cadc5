//! The general SSP master (issue 13 item 1): any system of FMUs under `locogear cosim --ssp`,
//! several instances of one FMU, connections with unit checks and conversions, parameter
//! bindings inline and from `.ssv` files, `--record`, the Gauss–Seidel order derived from the
//! declared output dependencies, `fmu-info` on an `.ssp`, and one clear error for each bad
//! element. Built from the Oscillator FMU (target/fmu/Oscillator.fmu, tools/build-fmus) and the C
//! fixture lag (tests/fixtures/c_fmu). The agreement with fmpy's simulate_ssp is checked in
//! tests/python/test_ssp.py.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::fixture_fmu;
use locogear::master::model_description::{BaseUnit, UnitDefinition};
use locogear::master::ssp::{
    self, Component, Connection, Connector, ConnectorType, Parameter, ParameterBinding, SspPackage,
    SspSystem, SystemStructure,
};
use locogear::master::{Algorithm, Fmu, RunConfig, System, Value, VarRef, VarType};

const OSC: &str = "resources/Oscillator.fmu";
const LAG: &str = "resources/FirstOrder.fmu";

fn oscillator_fmu() -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/Oscillator.fmu");
    assert!(
        path.is_file(),
        "{} missing: run tools/build-fmus first",
        path.display()
    );
    path
}

fn connector(name: &str, kind: &str, unit: Option<&str>) -> Connector {
    Connector {
        name: name.into(),
        kind: kind.into(),
        connector_type: Some(ConnectorType {
            var_type: VarType::Real,
            unit: unit.map(String::from),
        }),
    }
}

fn real(name: &str, value: f64) -> Parameter {
    Parameter {
        name: name.into(),
        value: Value::Real(value),
        unit: None,
    }
}

fn binding(parameters: Vec<Parameter>) -> Vec<ParameterBinding> {
    vec![ParameterBinding {
        parameters,
        ..ParameterBinding::default()
    }]
}

fn component(
    name: &str,
    source: &str,
    connectors: Vec<Connector>,
    parameters: Vec<ParameterBinding>,
) -> Component {
    Component {
        name: name.into(),
        source: source.into(),
        component_type: Some(ssp::FMU_TYPE.into()),
        connectors,
        parameter_bindings: parameters,
    }
}

fn link(from: (&str, &str), to: (&str, &str)) -> Connection {
    Connection {
        start_element: Some(from.0.into()),
        start_connector: from.1.into(),
        end_element: Some(to.0.into()),
        end_connector: to.1.into(),
    }
}

fn structure(components: Vec<Component>, connections: Vec<Connection>) -> SystemStructure {
    SystemStructure {
        name: "general".into(),
        version: "1.0".into(),
        system: SspSystem {
            name: "root".into(),
            components,
            connections,
            ..SspSystem::default()
        },
        start_time_s: Some(0.0),
        stop_time_s: Some(1.0),
        units: vec![],
    }
}

/// km/h: 1 km/h = 1000 m / 3600 s (the SI definitions of the kilometre and the hour).
fn km_per_h() -> UnitDefinition {
    UnitDefinition {
        name: "km/h".into(),
        base_unit: Some(BaseUnit {
            exponents: [0, 1, -1, 0, 0, 0, 0, 0],
            factor: 1000.0 / 3600.0,
            offset: 0.0,
        }),
        display_units: Vec::new(),
    }
}

fn write(dir: &Path, name: &str, ssd: &SystemStructure, extra: &[(&str, &Path)]) -> PathBuf {
    let path = dir.join(name);
    let osc = oscillator_fmu();
    let mut files: Vec<(&str, &Path)> = vec![(OSC, osc.as_path()), (LAG, fixture_fmu())];
    files.extend_from_slice(extra);
    ssp::write_ssp(&path, ssd, &files).unwrap();
    path
}

fn oscillator(name: &str, x0: f64) -> Component {
    component(
        name,
        OSC,
        vec![
            connector("body.position", "output", Some("m")),
            connector("body.velocity", "output", Some("m/s")),
        ],
        binding(vec![real("initial.position", x0)]),
    )
}

/// The lag y' = (k u + b - y) / T with its parameters in a binding.
fn lag(name: &str, u_unit: Option<&str>, k: f64) -> Component {
    component(
        name,
        LAG,
        vec![
            connector("u", "input", u_unit),
            connector("y", "output", None),
        ],
        binding(vec![real("T", 0.05), real("k", k)]),
    )
}

fn locogear() -> Command {
    Command::new(env!("CARGO_BIN_EXE_locogear"))
}

/// Runs `locogear cosim` with `args` and returns the header and the rows of responses.csv.
fn cosim_csv(ssp: &Path, args: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let out = ssp.with_extension("out");
    let status = locogear()
        .args(["cosim", "--ssp"])
        .arg(ssp)
        .args(args)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let text = std::fs::read_to_string(out.join("responses.csv")).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn cosim_refused(ssp: &Path, args: &[&str]) -> String {
    let out = locogear()
        .args(["cosim", "--ssp"])
        .arg(ssp)
        .args(args)
        .arg("--out")
        .arg(ssp.with_extension("refused"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn a_one_component_system_runs_and_records_every_output_or_the_chosen_ones() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = structure(vec![oscillator("osc", 0.1)], vec![]);
    let path = write(dir.path(), "one.ssp", &ssd, &[]);
    let (header, rows) = cosim_csv(&path, &["--algorithm", "jacobi", "--step", "0.01"]);
    assert_eq!(
        header,
        [
            "time [s]",
            "osc.body.position [m]",
            "osc.body.velocity [m/s]",
            "osc.body.acceleration [m/s2]"
        ]
    );
    // Stop time from the SSD (1 s), every communication point.
    assert_eq!(rows.len(), 101);
    // The same system built by hand with the library gives the same numbers, to the last bit.
    let fmu = Fmu::load(&oscillator_fmu()).unwrap();
    let mut by_hand = System::new();
    by_hand.add_component("osc", &fmu).unwrap();
    by_hand
        .set_start(VarRef::new("osc", "initial.position"), Value::Real(0.1))
        .unwrap();
    let rec = by_hand
        .run(&RunConfig::new(1.0, 0.01, Algorithm::Jacobi))
        .unwrap()
        .recording;
    let x = rec.get("osc", "body.position").unwrap();
    for (row, x) in rows.iter().zip(x) {
        assert_eq!(row[1], *x);
    }
    // Undamped-ish oscillation from 0.1 m: the run is not trivial.
    assert!(x.iter().any(|v| *v < -0.05), "{x:?}");
    let (header, rows) = cosim_csv(
        &path,
        &[
            "--algorithm",
            "jacobi",
            "--step",
            "0.01",
            "--record",
            "osc.body.velocity",
            "--sample-rate",
            "50",
        ],
    );
    assert_eq!(header, ["time [s]", "osc.body.velocity [m/s]"]);
    assert_eq!(rows.len(), 51);
}

#[test]
fn two_instances_of_one_fmu_with_ssv_and_set_start_values() {
    let dir = tempfile::tempdir().unwrap();
    // Instance b's initial position from an .ssv file in the package, a's from the CLI.
    let ssv = dir.path().join("b.ssv");
    std::fs::write(
        &ssv,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="b">
  <ssv:Parameters>
    <ssv:Parameter name="initial.position"><ssv:Real value="0.2"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#,
    )
    .unwrap();
    let mut b = oscillator("b", 0.0);
    b.parameter_bindings = vec![ParameterBinding {
        source: Some("resources/b.ssv".into()),
        ..ParameterBinding::default()
    }];
    let ssd = structure(vec![oscillator("a", 0.0), b], vec![]);
    let path = write(dir.path(), "two.ssp", &ssd, &[("resources/b.ssv", &ssv)]);
    let (header, rows) = cosim_csv(
        &path,
        &[
            "--algorithm",
            "jacobi",
            "--step",
            "0.01",
            "--set",
            "a.initial.position=0.2",
            "--record",
            "a.body.position",
            "b.body.position",
        ],
    );
    assert_eq!(
        header,
        ["time [s]", "a.body.position [m]", "b.body.position [m]"]
    );
    // The same initial position through the two paths: the same motion.
    assert_eq!(rows[0][1], 0.2);
    for row in &rows {
        assert_eq!(row[1], row[2]);
    }
}

#[test]
fn a_km_per_h_connection_is_converted_and_a_newton_one_refused() {
    let dir = tempfile::tempdir().unwrap();
    // The lag's input declared in km/h by its SSD connector (the fixture FMU declares no unit),
    // fed the oscillator's velocity in m/s: the master multiplies by 3.6.
    let mut ssd = structure(
        vec![oscillator("osc", 0.1), lag("lag", Some("km/h"), 1.0)],
        vec![link(("osc", "body.velocity"), ("lag", "u"))],
    );
    ssd.units = vec![km_per_h()];
    let path = write(dir.path(), "kmh.ssp", &ssd, &[]);
    let system = SspPackage::open(&path).unwrap().load_system().unwrap();
    let conversion = system.conversion(&VarRef::new("lag", "u")).unwrap();
    assert!((conversion.scale - 3.6).abs() < 1e-12 && conversion.offset == 0.0);
    let config = RunConfig::new(1.0, 0.01, Algorithm::Jacobi);
    let converted = system.run(&config).unwrap().recording;
    // Reference: no unit on the connector and the lag's gain k = 3.6 instead.
    let plain = structure(
        vec![oscillator("osc", 0.1), lag("lag", None, 3.6)],
        vec![link(("osc", "body.velocity"), ("lag", "u"))],
    );
    let plain_path = write(dir.path(), "plain.ssp", &plain, &[]);
    let reference = SspPackage::open(&plain_path)
        .unwrap()
        .load_system()
        .unwrap()
        .run(&config)
        .unwrap()
        .recording;
    let (a, b) = (
        converted.get("lag", "y").unwrap(),
        reference.get("lag", "y").unwrap(),
    );
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(scale > 0.1, "the lag must move: {scale}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-12 * scale, "{x} vs {y}");
    }
    // The interpolated algorithm converts the exchanged values too.
    let interpolated = RunConfig::new(1.0, 0.01, Algorithm::Interpolated);
    let (a, b) = (
        system.run(&interpolated).unwrap().recording,
        SspPackage::open(&plain_path)
            .unwrap()
            .load_system()
            .unwrap()
            .run(&interpolated)
            .unwrap()
            .recording,
    );
    for (x, y) in a
        .get("lag", "y")
        .unwrap()
        .iter()
        .zip(b.get("lag", "y").unwrap())
    {
        assert!((x - y).abs() <= 1e-12 * scale, "interpolated: {x} vs {y}");
    }
    // m/s into the force input of a second oscillator (N, both declared by the FMU): refused,
    // naming the connection and both units.
    let bad = structure(
        vec![oscillator("a", 0.1), oscillator("b", 0.0)],
        vec![link(("a", "body.velocity"), ("b", "force"))],
    );
    let bad_path = write(dir.path(), "bad.ssp", &bad, &[]);
    let err = SspPackage::open(&bad_path)
        .unwrap()
        .load_system()
        .unwrap_err();
    let text = format!("{:#}", anyhow::Error::new(err));
    assert!(
        text.contains("a.body.velocity -> b.force")
            && text.contains("\"m/s\"")
            && text.contains("\"N\"")
            && text.contains("kg m s-2"),
        "{text}"
    );
    let cli = cosim_refused(&bad_path, &["--algorithm", "jacobi", "--step", "0.01"]);
    assert!(cli.contains("a.body.velocity -> b.force"), "{cli}");
}

fn load_error(dir: &Path, name: &str, ssd: &SystemStructure) -> String {
    let path = write(dir, name, ssd, &[]);
    let err = SspPackage::open(&path).unwrap().load_system().unwrap_err();
    format!("{:#}", anyhow::Error::new(err))
}

#[test]
fn each_bad_element_gives_one_clear_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let good = || {
        structure(
            vec![oscillator("osc", 0.1), lag("lag", None, 1.0)],
            vec![link(("osc", "body.position"), ("lag", "u"))],
        )
    };
    // A connection to a component that is not in the system.
    let mut missing = good();
    missing.system.connections[0].end_element = Some("nolag".into());
    let e = load_error(dir.path(), "missing.ssp", &missing);
    assert!(
        e.contains("osc.body.position -> nolag.u") && e.contains("no component named \"nolag\""),
        "{e}"
    );
    // A dangling connection: its end names no variable of the component.
    let mut dangling = good();
    dangling.system.connections[0].end_connector = "w".into();
    let e = load_error(dir.path(), "dangling.ssp", &dangling);
    assert!(
        e.contains("osc.body.position -> lag.w") && e.contains("no variable \"w\""),
        "{e}"
    );
    // A connector the FMU does not have.
    let mut connector_only = good();
    connector_only.system.components[1]
        .connectors
        .push(connector("v", "input", None));
    let e = load_error(dir.path(), "connector.ssp", &connector_only);
    assert!(
        e.contains("component \"lag\"") && e.contains("connector \"v\""),
        "{e}"
    );
    // An unknown parameter binding, in a component's binding and in the system's.
    let mut unknown = good();
    unknown.system.components[1].parameter_bindings[0]
        .parameters
        .push(real("Tx", 1.0));
    let e = load_error(dir.path(), "unknown.ssp", &unknown);
    assert!(
        e.contains("component \"lag\"") && e.contains("\"Tx\""),
        "{e}"
    );
    let mut system_level = good();
    system_level.system.parameter_bindings = binding(vec![real("nosuch.T", 1.0)]);
    let e = load_error(dir.path(), "system.ssp", &system_level);
    assert!(e.contains("\"nosuch.T\"") && e.contains("osc, lag"), "{e}");
    // Incompatible units: the oscillator's position (m) into an input declared in km/h.
    let mut units = good();
    units.units = vec![km_per_h()];
    units.system.components[1].connectors[0] = connector("u", "input", Some("km/h"));
    let e = load_error(dir.path(), "units.ssp", &units);
    assert!(
        e.contains("osc.body.position -> lag.u") && e.contains("\"km/h\""),
        "{e}"
    );
}

#[test]
fn gauss_seidel_steps_in_data_flow_order_derived_from_the_dependencies() {
    let dir = tempfile::tempdir().unwrap();
    // Listed lag first; the oscillator feeds it and its position has no direct feedthrough
    // (ModelStructure dependencies=""), so the oscillator steps first.
    let ssd = structure(
        vec![lag("lag", None, 1.0), oscillator("osc", 0.1)],
        vec![link(("osc", "body.position"), ("lag", "u"))],
    );
    let path = write(dir.path(), "order.ssp", &ssd, &[]);
    let system = SspPackage::open(&path).unwrap().load_system().unwrap();
    assert_eq!(system.gauss_seidel_order(), ["osc", "lag"]);
    let config = RunConfig::new(1.0, 0.01, Algorithm::GaussSeidel);
    let derived = system.run(&config).unwrap().recording;
    let mut given = system.clone();
    given
        .set_gauss_seidel_order(&["osc".to_string(), "lag".to_string()])
        .unwrap();
    let mut listed = system.clone();
    listed
        .set_gauss_seidel_order(&["lag".to_string(), "osc".to_string()])
        .unwrap();
    let a = derived.get("lag", "y").unwrap().to_vec();
    assert_eq!(
        a,
        given
            .run(&config)
            .unwrap()
            .recording
            .get("lag", "y")
            .unwrap()
    );
    // In SSD order the lag would see the oscillator one step late: a different result.
    let late = listed.run(&config).unwrap().recording;
    assert_ne!(a, late.get("lag", "y").unwrap());
    // The lag sees the position at the end of each step: after the step from t_n, with the
    // input held at x(t_{n+1}), y(t_{n+1}) = x + (y(t_n) - x) exp(-h / T) (the fixture
    // integrates its lag exactly, tests/fixtures/c_fmu/first_order.c; k = 1, b = 0, T = 0.05 s).
    let x = derived.get("osc", "body.position").unwrap();
    for n in 0..x.len() - 1 {
        let expected = x[n + 1] + (a[n] - x[n + 1]) * (-0.01f64 / 0.05).exp();
        assert!((a[n + 1] - expected).abs() < 1e-12, "step {n}");
    }
    let bad = system
        .clone()
        .set_gauss_seidel_order(&["osc".to_string()])
        .unwrap_err()
        .to_string();
    assert!(bad.contains("1 of the 2"), "{bad}");
}

#[test]
fn fmu_info_lists_components_connections_and_unconnected_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let mut ssd = structure(
        vec![oscillator("osc", 0.1), lag("lag", Some("km/h"), 1.0)],
        vec![link(("osc", "body.velocity"), ("lag", "u"))],
    );
    ssd.units = vec![km_per_h()];
    let path = write(dir.path(), "info.ssp", &ssd, &[]);
    let out = locogear().arg("fmu-info").arg(&path).output().unwrap();
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    for needed in [
        "all 2 components load (1 connections)",
        "Oscillator",
        "FirstOrder",
        "osc.body.velocity [m/s] -> lag.u [-]",
        "converted: x 3.",
        "osc.force = 0",
        "Gauss-Seidel order: osc, lag",
    ] {
        assert!(text.contains(needed), "{needed:?} missing from:\n{text}");
    }
    assert!(!text.contains("lag.u = "), "lag.u is connected:\n{text}");
}

#[test]
fn study_system_refuses_a_system_without_the_locomotive() {
    // (A crack study on systems/locomotive.ssp through --system takes minutes on a loaded machine:
    // it is run by hand, see the issue's report; here the refusal, which names what is missing.)
    let dir = tempfile::tempdir().unwrap();
    let ssd = structure(vec![oscillator("osc", 0.1)], vec![]);
    let path = write(dir.path(), "no-loco.ssp", &ssd, &[]);
    let out = locogear()
        .args(["study", "--system"])
        .arg(&path)
        .args([
            "--cases",
            "2",
            "--duration",
            "0.4",
            "--transient",
            "0.1",
            "--out",
        ])
        .arg(dir.path().join("study"))
        .output()
        .unwrap();
    assert!(!out.status.success(), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("LocomotiveTrack") && err.contains("cosim"),
        "{err}"
    );
}

#[test]
fn the_zero_start_convention_changes_the_first_step_as_fmpy_defines_it() {
    // osc (x(0) = 0.1 m) -> lag u; the lag x' = (k u + b - x) / T from x(0) = 0 with k = 2,
    // b = 0.5, T = 0.05 s, stepped exactly (tests/fixtures/c_fmu/first_order.c):
    // x(h) = xs + (x(0) - xs) e^(-h/T), xs = k u + b with u held over the step.
    let dir = tempfile::tempdir().unwrap();
    let mut l = lag("lag", None, 2.0);
    l.parameter_bindings[0].parameters.push(real("b", 0.5));
    let ssd = structure(
        vec![oscillator("osc", 0.1), l],
        vec![link(("osc", "body.position"), ("lag", "u"))],
    );
    let path = write(dir.path(), "start.ssp", &ssd, &[]);
    let (h, t, k, b): (f64, f64, f64, f64) = (0.01, 0.05, 2.0, 0.5);
    let after_one_step = |u: f64| {
        let xs = k * u + b;
        xs + (0.0 - xs) * (-h / t).exp()
    };
    let run = |convention: &str| {
        let (_, rows) = cosim_csv(
            &path,
            &[
                "--algorithm",
                "jacobi",
                "--step",
                "0.01",
                "--stop",
                "0.05",
                "--initial-inputs",
                convention,
                "--record",
                "osc.body.position",
                "lag.y",
            ],
        );
        rows
    };
    let exchanged = run("exchanged");
    let zero = run("zero");
    // Exchanged: the first step holds u = osc's position at t = 0 (0.1 m); zero: u = 0.
    assert_eq!(exchanged[0][1], 0.1);
    assert!(
        (exchanged[1][2] - after_one_step(0.1)).abs() < 1e-12,
        "{exchanged:?}"
    );
    assert!((zero[1][2] - after_one_step(0.0)).abs() < 1e-12, "{zero:?}");
    assert!(
        (exchanged[1][2] - zero[1][2]).abs() > 0.03,
        "the conventions must differ"
    );
    // From the second step on both take u from the outputs: the oscillator (not fed) moves the
    // same, and the lag's second step starts from its own first-step value.
    for (a, z) in exchanged.iter().zip(&zero) {
        assert_eq!(a[1], z[1]);
    }
    let u1 = zero[1][1];
    let xs = k * u1 + b;
    let second = xs + (zero[1][2] - xs) * (-h / t).exp();
    assert!((zero[2][2] - second).abs() < 1e-12, "{zero:?}");
    // The interpolated algorithm has no zero start: refused, naming the option.
    let err = cosim_refused(&path, &["--initial-inputs", "zero"]);
    assert!(
        err.contains("--initial-inputs") && err.contains("jacobi"),
        "{err}"
    );
    let err = cosim_refused(
        &path,
        &["--algorithm", "jacobi", "--initial-inputs", "none"],
    );
    assert!(
        err.contains("--initial-inputs") && err.contains("none"),
        "{err}"
    );
}

#[test]
fn record_of_an_unknown_variable_is_a_usage_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = structure(vec![oscillator("osc", 0.1)], vec![]);
    let path = write(dir.path(), "one.ssp", &ssd, &[]);
    for (name, named) in [
        ("osc.body.colour", "body.colour"),
        ("nobody.body.position", "nobody.body.position"),
    ] {
        let err = cosim_refused(&path, &["--record", name]);
        assert!(err.contains(named), "{name}: {err}");
    }
}
