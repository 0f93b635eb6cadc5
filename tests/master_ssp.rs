//! SSP packages: write an .ssp of two coupled fixture lags, read it back into a System and run
//! it; with fmpy, check that fmpy reads the file (schema-validated) and that its simulate_ssp
//! gives the same numbers as this master's Jacobi order.

mod common;

use common::{fixture_fmu, python, run_python};
use locogear::master::ssp::{
    self, Component, Connection, Connector, Parameter, ParameterBinding, SspPackage, SspSystem,
    SystemStructure,
};
use locogear::master::{Algorithm, Fmu, RunConfig, System, Value, VarRef};

fn connector(name: &str, kind: &str) -> Connector {
    Connector {
        name: name.into(),
        kind: kind.into(),
        connector_type: None,
    }
}

fn param(name: &str, value: Value) -> Parameter {
    Parameter {
        name: name.into(),
        value,
        unit: None,
    }
}

/// a.y -> b.u and b.y -> a.u; a's parameters in its own binding, b's in the system binding
/// (one as an SSV Integer for a Real variable).
fn structure(x0_a: f64) -> SystemStructure {
    let lag = |name: &str, bindings: Vec<ParameterBinding>| Component {
        name: name.into(),
        source: "resources/FirstOrder.fmu".into(),
        component_type: Some(ssp::FMU_TYPE.into()),
        connectors: vec![connector("u", "input"), connector("y", "output")],
        parameter_bindings: bindings,
    };
    let link = |from: &str, to: &str| Connection {
        start_element: Some(from.into()),
        start_connector: "y".into(),
        end_element: Some(to.into()),
        end_connector: "u".into(),
    };
    SystemStructure {
        name: "lags".into(),
        version: "1.0".into(),
        system: SspSystem {
            name: "root".into(),
            connectors: vec![],
            parameter_bindings: vec![ParameterBinding {
                parameters: vec![
                    param("b.T", Value::Real(0.8)),
                    param("b.k", Value::Real(0.9)),
                    param("b.x0", Value::Integer(0)),
                ],
                ..ParameterBinding::default()
            }],
            components: vec![
                lag(
                    "a",
                    vec![ParameterBinding {
                        parameters: vec![
                            param("T", Value::Real(0.5)),
                            param("k", Value::Real(-1.0)),
                            param("b", Value::Real(1.0)),
                            param("x0", Value::Real(x0_a)),
                        ],
                        ..ParameterBinding::default()
                    }],
                ),
                lag("b", vec![]),
            ],
            connections: vec![link("a", "b"), link("b", "a")],
        },
        start_time_s: Some(0.0),
        stop_time_s: Some(2.0),
        units: vec![],
    }
}

fn by_hand(x0_a: f64) -> System {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let mut sys = System::new();
    sys.add_component("a", &fmu).unwrap();
    sys.add_component("b", &fmu).unwrap();
    for (c, v, x) in [
        ("a", "T", 0.5),
        ("a", "k", -1.0),
        ("a", "b", 1.0),
        ("a", "x0", x0_a),
        ("b", "T", 0.8),
        ("b", "k", 0.9),
        ("b", "x0", 0.0),
    ] {
        sys.set_start(VarRef::new(c, v), Value::Real(x)).unwrap();
    }
    sys.connect(VarRef::new("a", "y"), VarRef::new("b", "u"))
        .unwrap();
    sys.connect(VarRef::new("b", "y"), VarRef::new("a", "u"))
        .unwrap();
    sys
}

fn write_package(dir: &std::path::Path, x0_a: f64) -> std::path::PathBuf {
    let path = dir.join("lags.ssp");
    ssp::write_ssp(
        &path,
        &structure(x0_a),
        &[("resources/FirstOrder.fmu", fixture_fmu())],
    )
    .unwrap();
    path
}

#[test]
fn ssp_package_round_trips_into_the_same_run() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_package(dir.path(), 0.3);
    let package = SspPackage::open(&path).unwrap();
    assert_eq!(package.ssd, structure(0.3));
    let system = package.load_system().unwrap();
    assert_eq!(system.component_names(), ["a", "b"]);
    assert_eq!(system.connections().len(), 2);
    let config = RunConfig::new(2.0, 0.01, Algorithm::GaussSeidel);
    let from_ssp = system.run(&config).unwrap().recording;
    let reference = by_hand(0.3).run(&config).unwrap().recording;
    assert_eq!(from_ssp.time_s, reference.time_s);
    for var in ["a", "b"] {
        assert_eq!(
            from_ssp.get(var, "y"),
            reference.get(var, "y"),
            "component {var}"
        );
    }
}

#[test]
fn fmpy_simulate_ssp_agrees_with_the_jacobi_master() {
    let Some(python) = python("fmpy_simulate_ssp_agrees_with_the_jacobi_master") else {
        return;
    };
    // fmpy starts every connection at 0 and ignores the SSD's parameter bindings (the script
    // passes them as its parameter_set): with x0 = 0 everywhere the initial outputs are 0 too,
    // so both masters do the same Jacobi exchange. fmpy's row at t_n holds the values after the
    // step from t_n; this master records them at t_(n+1).
    let dir = tempfile::tempdir().unwrap();
    let path = write_package(dir.path(), 0.0);
    let script = common::fixture_dir().join("../fmpy/simulate_ssp.py");
    let out = run_python(&python, &script, &[path.as_os_str()]);
    let fmpy_y: Vec<f64> = out
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.trim().parse().unwrap())
        .collect();
    let rec = SspPackage::open(&path)
        .unwrap()
        .load_system()
        .unwrap()
        .run(&RunConfig::new(2.0, 0.01, Algorithm::Jacobi))
        .unwrap()
        .recording;
    let ours = rec.get("a", "y").unwrap();
    assert_eq!(fmpy_y.len(), ours.len() - 1);
    for (n, y) in fmpy_y.iter().enumerate() {
        assert!(
            (y - ours[n + 1]).abs() <= 1e-12 * (1.0 + y.abs()),
            "row {n}: fmpy {y} vs {}",
            ours[n + 1]
        );
    }
    assert!(
        ours.iter().any(|y| y.abs() > 0.1),
        "the run must not be trivial"
    );
}
