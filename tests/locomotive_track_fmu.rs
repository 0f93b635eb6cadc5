//! The LocomotiveTrack FMU through the in-process FMI harness (the same calls as its C exports):
//! initialisation with the defaults, a start with all inputs zero, state capture and
//! serialisation, parameter errors, the end of the track.

use locogear::fmi::FmuModel;
use locogear::fmi::ffi::{fmi2Discard, fmi2Error, fmi2OK};
use locogear::fmi::{Causality, VarType};
use locogear::fmi_testing::harness::Harness;
use locogear::fmus::locomotive_track::LocomotiveTrack;
use locogear::fmus::locomotive_track::{VR_CLASS, VR_SPEED, VR_TRACK_LENGTH};

/// Value references of every Real output.
fn outputs() -> Vec<u32> {
    LocomotiveTrack::variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Output && v.kind == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

fn vr(name: &str) -> u32 {
    LocomotiveTrack::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// Steps `steps` communication steps of `h` from `t0`, returning every output after each.
fn run(h: &mut Harness<LocomotiveTrack>, t0: f64, steps: usize, dt: f64) -> Vec<Vec<f64>> {
    let outs = outputs();
    (0..steps)
        .map(|i| {
            assert_eq!(h.do_step(t0 + i as f64 * dt, dt), fmi2OK, "{:?}", h.log());
            let (status, values) = h.get_real(&outs);
            assert_eq!(status, fmi2OK);
            values
        })
        .collect()
}

#[test]
fn rides_through_a_start_with_all_inputs_zero() {
    // fmpy's simulate_ssp starts every connection at zero: no mesh loads on the bodies.
    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.initialize(0.0), fmi2OK, "{:?}", h.log());
    // The outputs at the start are those of the initial state (wheels loaded).
    // Wheel load Q: half the axle load of about 219 kN.
    let (_, p0) = h.get_real(&[vr("wheel_rail[4].wheel_load")]);
    assert!(
        (0.75e5..1.5e5).contains(&p0[0]),
        "initial wheel load {}",
        p0[0]
    );
    let rows = run(&mut h, 0.0, 50, 1e-3);
    assert!(rows.iter().flatten().all(|x| x.is_finite()));
    let (_, v) = h.get_real(&[vr("vehicle.speed"), vr("wheel_rail[1].wheel_load")]);
    // Still running at about 100 km/h, the wheels on the rail (axle load about 219 kN, wheel
    // load Q about 110 kN).
    assert!((v[0] - 100.0 / 3.6).abs() < 0.05, "speed {}", v[0]);
    assert!((0.75e5..1.5e5).contains(&v[1]), "wheel load {}", v[1]);
    // The motor torque command carries the train: 69.12 kN x R / (4 z2/z1) = 2070 N.m.
    let (_, t) = h.get_real(&[vr("drive[1].motor_torque")]);
    let expected = 69_120.0 * 0.625 / (4.0 * 120.0 / 23.0);
    assert!(
        (t[0] - expected).abs() < 0.2 * expected,
        "{} vs {expected}",
        t[0]
    );
}

#[test]
fn state_restore_and_serialisation_are_bit_identical() {
    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.initialize(0.0), fmi2OK);
    // Nonzero inputs, so the held loads are part of the state.
    let inputs = [vr("drive[2].gear_torque"), vr("drive[3].gear_force_z")];
    assert_eq!(h.set_real(&inputs, &[9.0e3, -1.2e4]), fmi2OK);
    run(&mut h, 0.0, 5, 1e-3);
    let (_, state) = h.get_state();
    let (_, bytes) = h.serialize(&state);
    let reference = run(&mut h, 5e-3, 5, 1e-3);
    assert_eq!(h.set_state(&state), fmi2OK);
    assert_eq!(run(&mut h, 5e-3, 5, 1e-3), reference, "fmi2SetFMUstate");
    // A fresh instance restored from the serialised bytes (the model is rebuilt from its
    // parameters) continues identically.
    let mut other = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(other.initialize(0.0), fmi2OK);
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, fmi2OK, "{:?}", other.log());
    assert_eq!(other.set_state(&restored), fmi2OK, "{:?}", other.log());
    assert_eq!(
        run(&mut other, 5e-3, 5, 1e-3),
        reference,
        "deserialised state"
    );
}

#[test]
fn out_of_range_parameters_fail_initialisation_naming_them() {
    for (set, name) in [
        (
            &(|h: &mut Harness<LocomotiveTrack>| h.set_real(&[VR_SPEED], &[500.0]))
                as &dyn Fn(&mut Harness<LocomotiveTrack>) -> _,
            "speed",
        ),
        (
            &|h: &mut Harness<LocomotiveTrack>| h.set_integer(&[VR_CLASS], &[9]),
            "irregularity.class",
        ),
        (
            &|h: &mut Harness<LocomotiveTrack>| h.set_real(&[VR_TRACK_LENGTH], &[30.0]),
            "track.length",
        ),
    ] {
        let mut h = Harness::<LocomotiveTrack>::new().unwrap();
        assert_eq!(h.setup(0.0, None), fmi2OK);
        assert_eq!(h.enter_init(), fmi2OK);
        assert_eq!(set(&mut h), fmi2OK, "{name}");
        assert_eq!(h.exit_init(), fmi2Error, "{name}");
        let log = h.log();
        assert!(
            log.iter()
                .any(|r| r.status == fmi2Error && r.message.contains(name)),
            "{name}: {log:?}"
        );
    }
}

#[test]
fn a_run_past_the_end_of_the_track_is_discarded_at_the_end() {
    // 60 m of track (64.8 m after rounding to 108 sleeper spans): the leading wheelset starts
    // 20 m + 14.46 m in and must stop 20 m before the end, i.e. after 10.3 m, 0.37 s at 100 km/h.
    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.set_debug_logging(true, &["logStatusWarning"]), fmi2OK);
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    assert_eq!(h.set_real(&[VR_TRACK_LENGTH], &[60.0]), fmi2OK);
    assert_eq!(h.exit_init(), fmi2OK, "{:?}", h.log());
    assert_eq!(h.do_step(0.0, 1.0), fmi2Discard);
    let (_, t) = h.last_successful_time();
    let expected = (64.8 - 40.0 - 14.46) / (100.0 / 3.6);
    assert!(
        (t - expected).abs() < 0.01,
        "stopped at {t} s, expected {expected} s"
    );
    assert!(
        h.log()
            .iter()
            .any(|r| r.message.contains("end of the track")),
        "{:?}",
        h.log()
    );
    let (_, x) = h.get_real(&[vr("vehicle.position")]);
    assert!(x[0].is_finite());
}

#[test]
fn runs_past_2_km_on_the_moving_window_without_discard() {
    // No track.length: the track is a window travelling with the vehicle, so no end is ever
    // reached. A 2 km run at 100 km/h would be 72 s of simulated time; the window does not know
    // the absolute position except through its origin (a count of sleeper spans) and the
    // irregularity look-up, so the run starts with the rearmost wheelset at 1985 m on the line
    // (`track.end_margin`, its start position) at 400 km/h and crosses 2 km after 0.14 s, the
    // window advancing one 0.6 m span every 5.4 ms (37 times in 0.2 s). Halfway, the state is
    // serialised: a fresh instance restored from it (with the window's advance count) continues
    // identically.
    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    let v = 400.0 / 3.6;
    assert_eq!(
        h.set_real(
            &[
                VR_SPEED,
                vr("traction.target_speed"),
                vr("track.end_margin")
            ],
            &[v, v, 1985.0]
        ),
        fmi2OK
    );
    assert_eq!(h.exit_init(), fmi2OK, "{:?}", h.log());
    let (_, x0) = h.get_real(&[vr("vehicle.position")]);
    run(&mut h, 0.0, 100, 1e-3);
    let (_, state) = h.get_state();
    let (_, bytes) = h.serialize(&state);
    let rest = run(&mut h, 0.1, 100, 1e-3);
    assert!(rest.iter().flatten().all(|x| x.is_finite()));
    let (_, end) = h.get_real(&[
        vr("vehicle.position"),
        vr("vehicle.speed"),
        vr("wheel_rail[4].wheel_load"),
    ]);
    println!(
        "car body from {:.2} m to {:.2} m at {:.2} m/s",
        x0[0], end[0], end[1]
    );
    // The car body is 7.23 m ahead of the rearmost wheelset (half the span).
    assert!(
        end[0] - 7.23 > 2000.0,
        "rear wheelset at {} m",
        end[0] - 7.23
    );
    assert!(
        (end[0] - x0[0] - 0.2 * v).abs() < 0.5,
        "travelled {}",
        end[0] - x0[0]
    );
    assert!((end[1] - v).abs() < 0.5, "speed {}", end[1]);
    assert!((0.5e5..2e5).contains(&end[2]), "wheel load {}", end[2]);
    let mut other = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(other.setup(0.0, None), fmi2OK);
    assert_eq!(other.enter_init(), fmi2OK);
    assert_eq!(
        other.set_real(
            &[
                VR_SPEED,
                vr("traction.target_speed"),
                vr("track.end_margin")
            ],
            &[v, v, 1985.0]
        ),
        fmi2OK
    );
    assert_eq!(other.exit_init(), fmi2OK);
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, fmi2OK, "{:?}", other.log());
    assert_eq!(other.set_state(&restored), fmi2OK);
    assert_eq!(
        run(&mut other, 0.1, 100, 1e-3),
        rest,
        "restored after window shifts"
    );
}
