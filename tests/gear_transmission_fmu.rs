//! The GearTransmission FMU through the export layer (the in-process harness of src/fmi, the same
//! glue functions the exported C symbols forward to): the state machine as for the reference FMU,
//! FMU states and their serialisation bit-identical, threads, bad parameters, and the reported mesh
//! stiffness against the stiffness engine.

use locogear::fmi::ffi::*;
use locogear::fmi::{FmuModel, FnId, Phase};
use locogear::fmi_testing::harness::Harness;
use locogear::fmus::gear_transmission::{self as gt, GearTransmission};
use locogear::fmus::oscillator::Oscillator;
use locogear::gear::{CrackParams, GearPairParams, TableParams, TvmsTable};

/// Gear speed of the runs (rad/s): about 100 km/h on 0.625 m wheels (docs/model.md section 11: axle 7.07 Hz).
const OMEGA_G: f64 = 44.4;
/// Communication step of the runs (s).
const H: f64 = 1e-3;
/// Table resolution of these tests: the layer's behaviour does not need the defaults' 256 x 40.
const POINTS: i32 = 64;
const SLICES: i32 = 4;

fn small() -> Harness<GearTransmission> {
    let mut h = Harness::<GearTransmission>::new().expect("instantiate");
    assert_eq!(
        h.set_integer(&[gt::VR_POINTS_PER_MESH, gt::VR_SLICES], &[POINTS, SLICES]),
        fmi2OK
    );
    h
}

/// Drive any instance into phase `p` the same way.
fn drive_into<M: FmuModel>(h: &mut Harness<M>, p: Phase) {
    match p {
        Phase::Instantiated => {}
        Phase::InitializationMode => {
            assert_eq!(h.setup(0.0, None), fmi2OK);
            assert_eq!(h.enter_init(), fmi2OK);
        }
        Phase::StepComplete => assert_eq!(h.initialize(0.0), fmi2OK, "{:?}", h.log()),
        Phase::Terminated => {
            assert_eq!(h.initialize(0.0), fmi2OK);
            assert_eq!(h.terminate(), fmi2OK);
        }
        Phase::Error => {
            assert_eq!(h.initialize(0.0), fmi2OK);
            assert_eq!(h.do_step(0.0, -1.0), fmi2Error);
        }
        other => panic!("{} is not reached here", other.name()),
    }
    assert_eq!(h.phase(), p);
    h.clear_log();
}

#[test]
fn every_call_in_every_state_gives_the_status_and_state_of_the_reference_fmu() {
    // tests/fmi_layer.rs checks the Oscillator against the FMI 2.0.5 table of allowed calls
    // (section 4.2.4); the layer is generic, so the drive model must behave identically. StepFailed
    // is not reachable: the drive never stops by itself.
    let phases = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::Terminated,
        Phase::Error,
    ];
    let mut errors = 0;
    for p in phases {
        for f in FnId::ALL {
            let mut g = small();
            drive_into(&mut g, p);
            let mut o = Harness::<Oscillator>::new().unwrap();
            drive_into(&mut o, p);
            let (sg, so) = (g.call(f), o.call(f));
            // The drive supports input and output derivatives (the Oscillator does not): where
            // the state allows the call, an empty one succeeds and leaves the state alone.
            let derivatives = matches!(
                f,
                FnId::SetRealInputDerivatives | FnId::GetRealOutputDerivatives
            );
            if derivatives && f.allowed_in(p) {
                assert_eq!(
                    sg,
                    Some(fmi2OK),
                    "{} in {}: {:?}",
                    f.name(),
                    p.name(),
                    g.log()
                );
                assert_eq!(g.phase(), p, "{} in {}", f.name(), p.name());
                continue;
            }
            assert_eq!(sg, so, "{} in {}: {:?}", f.name(), p.name(), g.log());
            assert_eq!(g.phase(), o.phase(), "{} in {}", f.name(), p.name());
            errors += usize::from(sg == Some(fmi2Error));
        }
    }
    assert!(errors > 50, "the table refuses many calls ({errors})");
}

/// Set the inputs of a prescribed rotation at time `t` (constant speed, torque `torque`).
fn set_inputs(h: &mut Harness<GearTransmission>, t: f64, torque: f64) {
    let vrs = [gt::VR_MOTOR_TORQUE, gt::VR_GEAR_ANGLE, gt::VR_GEAR_SPEED];
    assert_eq!(h.set_real(&vrs, &[torque, OMEGA_G * t, OMEGA_G]), fmi2OK);
}

const OUTPUTS: [u32; 10] = gt::OUTPUT_VRS;

/// `n` steps from the FMU's time; the bits of all outputs after each.
fn steps(h: &mut Harness<GearTransmission>, n: usize, torque: f64) -> Vec<Vec<u64>> {
    (0..n)
        .map(|_| {
            let t = h.time();
            set_inputs(h, t, torque);
            assert_eq!(h.do_step(t, H), fmi2OK, "{:?}", h.log());
            let (s, out) = h.get_real(&OUTPUTS);
            assert_eq!(s, fmi2OK);
            out.iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

fn started(torque: f64, crack_depth_m: f64) -> Harness<GearTransmission> {
    let mut h = small();
    assert_eq!(h.set_real(&[gt::VR_CRACK_DEPTH], &[crack_depth_m]), fmi2OK);
    set_inputs(&mut h, 0.0, torque);
    assert_eq!(h.initialize(0.0), fmi2OK, "{:?}", h.log());
    h
}

#[test]
fn get_state_step_set_state_step_is_bit_identical() {
    let mut h = started(2_000.0, 4e-3);
    steps(&mut h, 20, 2_000.0);
    let (s, state) = h.get_state();
    assert_eq!(s, fmi2OK);
    let t = h.time();
    let first = steps(&mut h, 30, 2_000.0);
    assert_eq!(h.set_state(&state), fmi2OK);
    assert_eq!(h.time(), t);
    assert_eq!(steps(&mut h, 30, 2_000.0), first);
    // The state before the first step (pinion not seated yet) restores too.
    let mut fresh = started(2_000.0, 4e-3);
    let (_, at_start) = fresh.get_state();
    let reference = steps(&mut fresh, 10, 2_000.0);
    assert_eq!(fresh.set_state(&at_start), fmi2OK);
    assert_eq!(steps(&mut fresh, 10, 2_000.0), reference);
    assert_eq!(h.free_state(state), fmi2OK);
    assert_eq!(fresh.free_state(at_start), fmi2OK);
}

#[test]
fn serialise_free_deserialise_step_is_bit_identical_in_another_instance() {
    let mut a = started(1_500.0, 3e-3);
    steps(&mut a, 15, 1_500.0);
    let (_, state) = a.get_state();
    let (s, bytes) = a.serialize(&state);
    assert_eq!(s, fmi2OK);
    assert_eq!(a.free_state(state), fmi2OK);
    let reference = steps(&mut a, 25, 1_500.0);
    let mut b = Harness::<GearTransmission>::new().unwrap();
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!(s, fmi2OK, "{:?}", b.log());
    assert_eq!(b.set_state(&restored), fmi2OK);
    assert_eq!(b.phase(), Phase::StepComplete);
    assert_eq!(steps(&mut b, 25, 1_500.0), reference);
}

#[test]
fn four_instances_on_four_threads_equal_four_sequential_runs() {
    let cases = [
        (2_000.0, 0.0),
        (-1_000.0, 2e-3),
        (500.0, 6e-3),
        (3_000.0, 9e-3),
    ];
    let run = |(torque, depth): (f64, f64)| {
        let mut h = started(torque, depth);
        steps(&mut h, 100, torque)
    };
    let sequential: Vec<_> = cases.iter().map(|c| run(*c)).collect();
    let threaded: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = cases.iter().map(|c| s.spawn(move || run(*c))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(threaded, sequential);
    assert_ne!(sequential[0], sequential[1], "the cases differ");
}

#[test]
fn inputs_set_only_after_initialisation_give_the_same_trajectory() {
    // The start rule: the pinion is seated at the first fmi2DoStep for the inputs then present.
    let before = {
        let mut h = started(2_500.0, 0.0);
        steps(&mut h, 50, 2_500.0)
    };
    let mut h = small();
    assert_eq!(h.set_debug_logging(true, &[]), fmi2OK);
    assert_eq!(h.initialize(0.0), fmi2OK);
    let after = steps(&mut h, 50, 2_500.0);
    assert_eq!(after, before);
    assert!(
        h.log().iter().any(|r| r.message.contains("seated")),
        "{:?}",
        h.log()
    );
}

#[test]
fn out_of_range_parameters_fail_initialisation_naming_them() {
    // Reference pinion: h_c / sin 45 deg = 12.7 mm is the deepest admissible crack
    // (crack::max_depth_mm); 15 mm is past the tooth centre line.
    let cases: [(u32, f64, &str); 3] = [
        (gt::VR_CRACK_DEPTH, 0.015, "crack.depth = 0.015 m"),
        (gt::VR_ROTOR_INERTIA, -12.0, "rotor_inertia = -12 kg.m2"),
        (gt::VR_INTERNAL_STEP, 0.0, "internal_step"),
    ];
    for (vr, value, needle) in cases {
        let mut h = small();
        assert_eq!(h.set_real(&[vr], &[value]), fmi2OK);
        assert_eq!(h.setup(0.0, None).max(h.enter_init()), fmi2OK);
        assert_eq!(h.exit_init(), fmi2Error);
        let msg = h.log().last().unwrap().message.clone();
        assert!(msg.contains(needle), "{needle}: {msg}");
    }
}

#[test]
fn declared_ranges_refuse_integers_and_name_only_finite_bounds() {
    // The parameter table's ranges reach the modelDescription and the checks: 100000 gear teeth
    // were accepted before they were declared; an angle out of range used to read
    // "[-inf, inf] rad".
    type Set = dyn Fn(&mut Harness<GearTransmission>) -> fmi2Status;
    let cases: [(&Set, &str); 3] = [
        (
            &|h| h.set_integer(&[gt::VR_GEAR_TEETH], &[100_000]),
            "gear.gear_teeth = 100000: must be within [1, 1000]",
        ),
        (
            &|h| h.set_real(&[gt::VR_MESH_DAMPING_RATIO], &[-1.0]),
            "mesh_damping_ratio = -1: must be within [0, 1]",
        ),
        // (A NaN is refused earlier, at fmi2SetReal: tests/fmu_guards.rs.)
        (
            &|h| h.set_real(&[gt::VR_CRACK_ANGLE], &[2.0]),
            "crack.angle = 2 rad: must be within [0, 1.5707963267948966] rad",
        ),
    ];
    for (set, needle) in cases {
        let mut h = small();
        assert_eq!(set(&mut h), fmi2OK, "{needle}");
        assert_eq!(h.setup(0.0, None).max(h.enter_init()), fmi2OK);
        assert_eq!(h.exit_init(), fmi2Error, "{needle}");
        let msg = h.log().last().unwrap().message.clone();
        assert!(msg.contains(needle), "{needle}: {msg}");
        assert!(!msg.contains("inf"), "{msg}");
    }
    let xml = (locogear::fmus::find("GearTransmission")
        .unwrap()
        .model
        .model_description)()
    .unwrap();
    assert!(
        xml.contains(r#"<Integer min="1" max="1000" start="120"/>"#),
        "gear teeth range"
    );
}

#[test]
fn the_reported_stiffness_is_the_stiffness_engines_table_at_the_reported_angle() {
    let depth_mm = 6.0;
    let mut h = started(2_000.0, depth_mm * 1e-3);
    let table = TvmsTable::build(
        &GearPairParams::default(),
        &CrackParams {
            depth_mm,
            ..Default::default()
        },
        &TableParams {
            points_per_mesh: POINTS as usize,
            slices: SLICES as usize,
            ..Default::default()
        },
    )
    .unwrap();
    let healthy = TvmsTable::healthy(
        &GearPairParams::default(),
        &TableParams {
            points_per_mesh: POINTS as usize,
            slices: SLICES as usize,
            ..Default::default()
        },
    )
    .unwrap();
    let mut lowest = f64::INFINITY;
    for row in steps(&mut h, 200, 2_000.0) {
        let (k, theta) = (f64::from_bits(row[6]), f64::from_bits(row[8]));
        assert_eq!(k, table.stiffness(theta));
        lowest = lowest.min(k);
    }
    // 200 ms at 232 rad/s is over 7 pinion revolutions, sampled every 13.3 deg of pinion rotation,
    // which spreads the 200 samples over the revolution about 2 deg apart: the cracked tooth's
    // single contact ((2 - eps) 360/23 = 4 deg wide) is sampled, where the stiffness lies below
    // anything the healthy pair reaches.
    assert!(lowest < healthy.min(), "{lowest:e} vs {:e}", healthy.min());
}

#[test]
fn output_derivatives_are_those_of_the_sub_step_polynomial() {
    // Steady rolling with torque: over a communication step of 5 internal steps the pinion angle
    // is smooth, so the first derivative of the polynomial through its sub-step values must be the
    // pinion speed output to the interpolation error and the torsional vibration the degree-5
    // polynomial does not resolve: within 1e-4 of it (the mesh ripple is about 1e-4 of the speed).
    let mut h = started(2_000.0, 0.0);
    let step = 5.0 * 2e-5;
    for _ in 0..20 {
        let t = h.time();
        set_inputs(&mut h, t, 2_000.0);
        assert_eq!(h.do_step(t, step), fmi2OK, "{:?}", h.log());
    }
    let (s, out) = h.get_real(&[gt::VR_PINION_ANGLE, gt::VR_PINION_SPEED]);
    assert_eq!(s, fmi2OK);
    let (status, d) = h.get_real_output_derivatives(&[gt::VR_PINION_ANGLE], &[1]);
    assert_eq!(status, fmi2OK, "{:?}", h.log());
    assert!(
        (d[0] - out[1]).abs() < 1e-4 * out[1].abs(),
        "d/dt pinion_angle {} against pinion_speed {}",
        d[0],
        out[1]
    );
    // Input derivatives of order 3 are refused (orders 1 and 2 are taken).
    assert_eq!(
        h.set_real_input_derivatives(&[gt::VR_GEAR_ANGLE], &[3], &[1.0]),
        fmi2Error
    );
    assert!(h.log().iter().any(|r| r.message.contains("orders 1 and 2")));
    assert_eq!(h.reset(), fmi2OK);
    let mut h = started(2_000.0, 0.0);
    // Order 9 is beyond maxOutputDerivativeOrder = 8: refused with a message.
    let (status, _) = h.get_real_output_derivatives(&[gt::VR_PINION_ANGLE], &[9]);
    assert_eq!(status, fmi2Error);
    assert!(
        h.log()
            .iter()
            .any(|r| r.message.contains("maxOutputDerivativeOrder"))
    );
}

/// The eleven inputs in value-reference order (0..=10) and the values of a rolling drive.
const INPUT_VRS: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

fn rolling_inputs(t: f64) -> [f64; 11] {
    let (x, z) = (1e-5 * (300.0 * t).sin(), 2e-5 * (500.0 * t).cos());
    [
        2000.0,
        OMEGA_G * t,
        OMEGA_G,
        x,
        z,
        3e-3,
        -1e-2,
        0.5 * x,
        0.7 * z,
        1e-3,
        4e-3,
    ]
}

/// Each value of `vrs` through its own fmi2GetReal call.
fn one_by_one(h: &mut Harness<GearTransmission>, vrs: &[u32]) -> Vec<u64> {
    vrs.iter()
        .map(|&vr| {
            let (s, x) = h.get_real(&[vr]);
            assert_eq!(s, fmi2OK, "{vr}");
            x[0].to_bits()
        })
        .collect()
}

#[test]
fn runs_of_consecutive_references_give_what_one_by_one_calls_give() {
    // The layer hands a run of consecutive references of one class to the model in one call
    // (FmuModel::get_real_run and the like); a master passing the same references in any
    // grouping must see the same values and the same run.
    let (mut runs, mut each) = (started(2000.0, 0.0), started(2000.0, 0.0));
    for n in 0..4 {
        let t = n as f64 * H;
        let u = rolling_inputs(t);
        assert_eq!(runs.set_real(&INPUT_VRS, &u), fmi2OK);
        for (&vr, &x) in INPUT_VRS.iter().zip(&u) {
            assert_eq!(each.set_real(&[vr], &[x]), fmi2OK);
        }
        // derivatives order-major (runs) against one call per value, interleaved
        let rates: Vec<f64> = (0..22)
            .map(|i| 1e-3 * (i as f64 - 7.0) * (n + 1) as f64)
            .collect();
        let vrs: Vec<u32> = INPUT_VRS.iter().chain(&INPUT_VRS).copied().collect();
        let orders: Vec<i32> = (0..22).map(|i| 1 + i / 11).collect();
        assert_eq!(
            runs.set_real_input_derivatives(&vrs, &orders, &rates),
            fmi2OK
        );
        for i in [
            3, 14, 0, 21, 1, 12, 2, 13, 4, 15, 5, 16, 6, 17, 7, 18, 8, 19, 9, 20, 10, 11,
        ] {
            let s = each.set_real_input_derivatives(&[vrs[i]], &[orders[i]], &[rates[i]]);
            assert_eq!(s, fmi2OK);
        }
        assert_eq!(runs.do_step(t, H), fmi2OK, "{:?}", runs.log());
        assert_eq!(each.do_step(t, H), fmi2OK, "{:?}", each.log());
        // a mixed request: all outputs, the inputs, a repeat and a reversed pair
        let mixed: Vec<u32> = OUTPUTS
            .iter()
            .chain(&INPUT_VRS)
            .chain(&[105, 104, 103, 0])
            .copied()
            .collect();
        let (s, together) = runs.get_real(&mixed);
        assert_eq!(s, fmi2OK);
        let together: Vec<u64> = together.iter().map(|x| x.to_bits()).collect();
        assert_eq!(together, one_by_one(&mut each, &mixed), "step {n}");
        let orders: Vec<i32> = (0..30).map(|i| 1 + i / 10).collect();
        let vrs: Vec<u32> = (0..30).map(|i| OUTPUTS[i % 10]).collect();
        let (s, together) = runs.get_real_output_derivatives(&vrs, &orders);
        assert_eq!(s, fmi2OK);
        for (i, x) in together.iter().enumerate() {
            let (s, alone) = each.get_real_output_derivatives(&[vrs[i]], &[orders[i]]);
            assert_eq!(s, fmi2OK);
            assert_eq!(
                x.to_bits(),
                alone[0].to_bits(),
                "order {} of {}",
                orders[i],
                vrs[i]
            );
        }
    }
    // the drive moved: the comparison above is not of zeros
    let (_, out) = runs.get_real(&OUTPUTS);
    assert!(out[5].abs() > 100.0, "mesh force {}", out[5]);
}

#[test]
fn a_bad_value_inside_a_run_is_named_and_nothing_of_the_call_is_set() {
    let mut h = started(2000.0, 0.0);
    let before = h.get_real(&INPUT_VRS).1;
    let mut u = rolling_inputs(0.0);
    u[4] = f64::NAN;
    assert_eq!(h.set_real(&INPUT_VRS, &u), fmi2Error);
    let message = h.log().last().unwrap().message.clone();
    assert!(
        message.contains("gear_center_z") && message.contains("NaN"),
        "{message}"
    );
    let after = h.get_real(&INPUT_VRS).1;
    assert_eq!(
        before.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        "a refused call writes nothing"
    );
    // an unknown reference right after a run of outputs is named
    let mut h = started(2000.0, 0.0);
    assert_eq!(h.do_step(0.0, H), fmi2OK);
    assert_eq!(h.get_real(&[100, 101, 102, 110]).0, fmi2Error);
    let message = h.log().last().unwrap().message.clone();
    assert!(message.contains("unknown value reference 110"), "{message}");
    // an order the model does not take, inside a run of inputs of that order
    let mut h = started(2000.0, 0.0);
    let s = h.set_real_input_derivatives(&[1, 2, 3], &[3, 3, 3], &[1.0, 2.0, 3.0]);
    assert_eq!(s, fmi2Error);
    let message = h.log().last().unwrap().message.clone();
    assert!(message.contains("order 3"), "{message}");
}
