//! The FMU importer against the C fixture FMU (tests/fixtures/c_fmu): loading, typed calls,
//! the variadic logger, FMU state, error reporting, and refusal of unsafe archives.

mod common;

use common::{Entry, compile_fixture, fixture_fmu, fixture_library, package_fmu};
use locogear::master::{
    ArchiveError, Causality, Fmu, FmuError, InstanceOptions, LibraryError, Status, UnpackLimits,
    Value, VarType,
};

const LOGGING: InstanceOptions = InstanceOptions {
    visible: false,
    logging_on: true,
    accept_warnings: false,
};

/// First-order lag with constant input, closed form: x(t) = xs + (x0 - xs) exp(-t/T),
/// xs = k u + b (the fixture's model, tests/fixtures/c_fmu/first_order.c).
fn lag(t: f64, x0: f64, xs: f64, time_constant: f64) -> f64 {
    xs + (x0 - xs) * (-t / time_constant).exp()
}

#[test]
fn parses_the_fixture_model_description() {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let md = fmu.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "FirstOrder");
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "first_order");
    assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    assert_eq!(md.variables.len(), 9);
    let t = md.variable("T").unwrap();
    assert_eq!(
        (t.class.causality, t.unit.as_deref()),
        (Causality::Parameter, Some("s"))
    );
    assert_eq!(t.start, Some(Value::Real(1.0)));
    assert_eq!(
        md.variable("label").unwrap().class.var_type,
        VarType::String
    );
    assert_eq!(md.log_categories.len(), 2);
    assert_eq!(md.default_experiment.unwrap().step_size_s, Some(0.01));
    assert_eq!(md.model_structure.outputs.len(), 2);
}

#[test]
fn runs_against_the_closed_form_and_formats_the_log() {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let mut c = fmu.instantiate("c1", LOGGING).unwrap();
    let (x0, tau, k, b, u) = (1.0, 0.5, 2.0, 0.3, 1.5);
    c.setup_experiment(None, 0.0, Some(2.0)).unwrap();
    c.set_real_by_name("x0", x0).unwrap();
    c.set_real_by_name("T", tau).unwrap();
    c.set_real_by_name("k", k).unwrap();
    c.set_value("b", &Value::Real(b)).unwrap();
    // '%' in an argument must be printed verbatim: the shim formats once, with the FMU's format.
    c.set_string_by_name("label", "load 100% %d").unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    let log = c.log();
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(
        log[0].message,
        "load 100% %d initialised: x0 = 1, T = 0.5 s, steps = 0"
    );
    assert_eq!(
        (log[0].instance.as_str(), log[0].category.as_str()),
        ("c1", "logStatusInfo")
    );
    assert_eq!(log[0].status, Status::Ok);

    c.set_real_by_name("u", u).unwrap();
    let h = 0.01;
    let xs = k * u + b;
    let mut worst = 0.0f64;
    for n in 0..200 {
        c.do_step(n as f64 * h, h).unwrap();
        let t = (n + 1) as f64 * h;
        worst = worst.max((c.get_real_by_name("y").unwrap() - lag(t, x0, xs, tau)).abs());
    }
    // Exact discretisation: only rounding remains (200 steps of a few ulps on values of order 3).
    assert!(
        worst < 1e-12,
        "max deviation from the closed form {worst:e}"
    );
    assert_eq!(c.get_integer_by_name("steps").unwrap(), 200);
    assert!(c.get_boolean_by_name("active").unwrap());
    assert_eq!(c.get_string_by_name("label").unwrap(), "load 100% %d");
    assert_eq!(c.get_value("steps").unwrap(), Value::Integer(200));
    c.terminate().unwrap();
}

fn initialised(fmu: &Fmu, name: &str) -> locogear::master::FmuInstance {
    let mut c = fmu.instantiate(name, InstanceOptions::default()).unwrap();
    c.setup_experiment(None, 0.0, None).unwrap();
    c.set_real_by_name("x0", 0.2).unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    c.set_real_by_name("u", 1.0).unwrap();
    c
}

#[test]
fn state_get_set_and_serialise_replay_bit_identically() {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let mut c = initialised(&fmu, "s");
    for n in 0..10 {
        c.do_step(n as f64 * 0.1, 0.1).unwrap();
    }
    let state = c.get_state().unwrap();
    let bytes = c.serialize_state(&state).unwrap();
    let run = |c: &mut locogear::master::FmuInstance| {
        for n in 10..20 {
            c.do_step(n as f64 * 0.1, 0.1).unwrap();
        }
        c.get_real_by_name("y").unwrap()
    };
    let first = run(&mut c);
    c.set_state(&state).unwrap();
    assert_eq!(run(&mut c).to_bits(), first.to_bits());
    let restored = c.deserialize_state(&bytes).unwrap();
    c.set_state(&restored).unwrap();
    assert_eq!(run(&mut c).to_bits(), first.to_bits());
    // Foreign bytes are refused by the FMU, and the error carries its log line.
    let err = c.deserialize_state(&[0u8; 7]).unwrap_err().to_string();
    assert!(
        err.contains("fmi2DeSerializeFMUstate") && err.contains("wrong size"),
        "{err}"
    );
    // A state of another instance is refused before reaching C.
    let other = initialised(&fmu, "other");
    drop(other);
    let mut d = initialised(&fmu, "d");
    assert!(matches!(
        d.set_state(&state),
        Err(FmuError::InvalidArgument { .. })
    ));
    c.reset().unwrap();
}

#[test]
fn errors_name_component_call_status_and_log() {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let mut c = initialised(&fmu, "drive1");
    let err = c.do_step(5.0, 0.01).unwrap_err();
    let FmuError::Call {
        component,
        call,
        status,
        log,
    } = &err
    else {
        panic!("{err}")
    };
    assert_eq!(
        (component.as_str(), *call, *status),
        ("drive1", "fmi2DoStep", Status::Error)
    );
    assert!(
        log[0].contains("communication point 5 with step 0.01, but the FMU is at 0"),
        "{log:?}"
    );
    let text = err.to_string();
    assert!(text.contains("drive1") && text.contains("fmi2DoStep") && text.contains("fmi2Error"));
    assert!(matches!(
        c.get_real_by_name("nope"),
        Err(FmuError::UnknownVariable { .. })
    ));
    assert!(matches!(
        c.get_real_by_name("steps"),
        Err(FmuError::WrongType {
            expected: VarType::Real,
            found: VarType::Integer,
            ..
        })
    ));
    // The fixture fixes parameters after initialisation: fmi2SetReal fails with a named log.
    let err = c.set_real_by_name("T", 2.0).unwrap_err().to_string();
    assert!(
        err.contains("fmi2SetReal") && err.contains("fixed after initialisation"),
        "{err}"
    );
    assert!(matches!(
        c.set_real(&[0, 1], &[1.0]),
        Err(FmuError::InvalidArgument { .. })
    ));
}

#[test]
fn releases_instance_library_and_folder_in_order() {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let dir = fmu.unpacked_dir().to_path_buf();
    assert!(dir.join("binaries/linux64/first_order.so").is_file());
    let mut c = initialised(&fmu, "late");
    let state = c.get_state().unwrap();
    drop(fmu);
    // The instance keeps the library and the folder alive.
    assert!(dir.is_dir());
    c.do_step(0.0, 0.5).unwrap();
    drop(c);
    assert!(dir.is_dir(), "a saved state still holds the instance");
    drop(state);
    assert!(!dir.exists(), "folder {dir:?} not removed");
}

fn refusal(name: &str, extra: &[Entry<'_>], limits: &UnpackLimits) -> FmuError {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    package_fmu(&path, Some(fixture_library()), extra);
    match Fmu::load_with(&path, limits) {
        Ok(_) => panic!("{name} was loaded"),
        Err(e) => e,
    }
}

#[test]
fn refuses_parent_components() {
    let err = refusal(
        "dotdot.fmu",
        &[Entry::File("resources/../../evil.txt", b"x".to_vec())],
        &UnpackLimits::default(),
    );
    assert!(
        matches!(err, FmuError::Archive(ArchiveError::ParentComponent { .. })),
        "{err}"
    );
}

#[test]
fn refuses_absolute_paths() {
    let err = refusal(
        "abs.fmu",
        &[Entry::File("/tmp/locogear-evil.txt", b"x".to_vec())],
        &UnpackLimits::default(),
    );
    assert!(
        matches!(err, FmuError::Archive(ArchiveError::AbsolutePath { .. })),
        "{err}"
    );
    assert!(!std::path::Path::new("/tmp/locogear-evil.txt").exists());
}

#[test]
fn refuses_symlinks() {
    let err = refusal(
        "link.fmu",
        &[Entry::Symlink("resources/passwd", "/etc/passwd")],
        &UnpackLimits::default(),
    );
    assert!(
        matches!(err, FmuError::Archive(ArchiveError::Symlink { .. })),
        "{err}"
    );
}

#[test]
fn refuses_archives_that_expand_past_the_limit() {
    // 8 MiB of 4-bit noise deflate about 2:1, well inside the ratio limit (1000:1): with a 4 MiB
    // limit the archive must be stopped by the byte budget.
    let limits = UnpackLimits {
        max_total_bytes: 4 << 20,
        ..UnpackLimits::default()
    };
    let err = refusal(
        "bomb.fmu",
        &[Entry::File("resources/zeros.bin", noise(8 << 20))],
        &limits,
    );
    let FmuError::Archive(ArchiveError::TooLarge {
        entry, limit_bytes, ..
    }) = &err
    else {
        panic!("{err}")
    };
    assert_eq!(
        (entry.as_str(), *limit_bytes),
        ("resources/zeros.bin", 4 << 20)
    );
    // The same archive is fine under the default limit.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.fmu");
    package_fmu(
        &path,
        Some(fixture_library()),
        &[Entry::File("resources/zeros.bin", noise(8 << 20))],
    );
    Fmu::load(&path).unwrap();
}

/// Bytes of 4 bits of entropy each (a 64-bit LCG with Knuth's MMIX constants).
fn noise(len: usize) -> Vec<u8> {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    (0..len)
        .map(|_| {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (x >> 60) as u8
        })
        .collect()
}

#[test]
fn refuses_a_missing_binary() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("nobin.fmu");
    package_fmu(&path, None, &[]);
    let err = Fmu::load(&path).err().unwrap();
    let FmuError::MissingBinary { expected, .. } = &err else {
        panic!("{err}")
    };
    assert_eq!(expected, "binaries/linux64/first_order.so");
}

#[test]
fn refuses_a_missing_function_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let lib = dir.path().join("broken.so");
    compile_fixture(&lib, &["OMIT_FUNCTION_GET_STRING_STATUS"]);
    let path = dir.path().join("broken.fmu");
    package_fmu(&path, Some(&lib), &[]);
    let err = Fmu::load(&path).err().unwrap();
    let FmuError::Library(LibraryError::MissingFunction { function, .. }) = &err else {
        panic!("{err}")
    };
    assert_eq!(*function, "fmi2GetStringStatus");
    assert!(err.to_string().contains("fmi2GetStringStatus"));
}
