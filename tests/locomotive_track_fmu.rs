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
        .filter(|v| v.class.causality == Causality::Output && v.class.var_type == VarType::Real)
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

/// The reference locomotive's masses (docs/model.md section 5.4): car body, bogie frame,
/// wheelset, motor housing (kg).
const M_C: f64 = 59_364.0;
const M_B: f64 = 5_631.0;
const M_W: f64 = 1_844.0;
const M_M: f64 = 2_800.0;
/// Gravity of the model (`locogear::vehicle::params::GRAVITY_M_S2`).
const G: f64 = 9.81;

/// An instance initialised with the Real parameters `reals` (by name).
fn started(reals: &[(&str, f64)]) -> Harness<LocomotiveTrack> {
    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    for &(name, x) in reals {
        assert_eq!(h.set_real(&[vr(name)], &[x]), fmi2OK, "{name}");
    }
    assert_eq!(h.exit_init(), fmi2OK, "{:?}", h.log());
    h
}

/// Mean axle load of the four wheelsets (N): each wheelset's two wheel loads Q
/// (`wheel_rail[k].wheel_load`, one wheel; the default `contact.contacts_per_wheelset` = 2).
fn mean_axle_load(h: &mut Harness<LocomotiveTrack>) -> f64 {
    let names: Vec<u32> = (1..=4)
        .map(|k| vr(&format!("wheel_rail[{k}].wheel_load")))
        .collect();
    let (status, q) = h.get_real(&names);
    assert_eq!(status, fmi2OK);
    2.0 * q.iter().sum::<f64>() / 4.0
}

#[test]
fn every_vehicle_track_and_contact_value_is_a_parameter_with_unit_range_and_description() {
    // Issue 13 item 2: the masses, inertias, suspensions, geometry and wheel radius of the
    // vehicle, the track and the contact, each with its unit, range and description, starting at
    // the library's reference values.
    let vars = LocomotiveTrack::variables();
    let parameters: Vec<_> = vars
        .iter()
        .filter(|v| v.class.causality == Causality::Parameter)
        .collect();
    for prefix in ["vehicle.", "track.", "contact."] {
        assert!(parameters.iter().any(|v| v.name.starts_with(prefix)));
    }
    for v in &parameters {
        assert!(!v.description.is_empty(), "{} has no description", v.name);
        assert!(
            v.range.min.is_some() && v.range.max.is_some(),
            "{} has no range",
            v.name
        );
        // The physical blocks (10..=65; a dimensionless one has unit "1").
        if v.class.var_type == VarType::Real && (10..=65).contains(&v.vr) {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
    }
    // Every field of VehicleParams, of TrackParams but mode_ratio and end_margin_m (VR 5, 9) and
    // the model kind, of ContactParams but the wheel radius (the vehicle's).
    assert_eq!(
        parameters
            .iter()
            .filter(|v| (10..=65).contains(&v.vr))
            .count(),
        30 + 15 + 6
    );
    let vehicle = locogear::vehicle::VehicleParams::default();
    let track = locogear::track::TrackParams::default();
    let contact = locogear::contact::ContactParams::default();
    let mut h = started(&[]);
    for (name, library) in [
        ("vehicle.carbody_mass", vehicle.carbody_mass_kg),
        (
            "vehicle.motor_pitch_inertia",
            vehicle.motor_pitch_inertia_kgm2,
        ),
        ("vehicle.wheel_radius", vehicle.wheel_radius_m),
        ("vehicle.nose_from_axle", vehicle.nose_from_axle_m),
        ("vehicle.bearing_damping", vehicle.bearing_damping_n_s_m),
        ("track.subgrade_damping", track.subgrade_damping_n_s_m),
        ("track.rail_second_moment", track.rail_second_moment_m4),
        ("contact.adhesion_coefficient", contact.adhesion_coefficient),
        (
            "contact.creep_reference_speed",
            contact.creep_reference_speed_m_s,
        ),
    ] {
        let (status, x) = h.get_real(&[vr(name)]);
        assert_eq!(status, fmi2OK);
        assert_eq!(x[0], library, "{name}");
    }
}

#[test]
fn a_heavier_car_body_loads_the_wheels_by_the_closed_form() {
    // Vertical equilibrium of the whole locomotive (docs/model.md section 5.4): the four
    // wheel-rail normal forces carry the weight, (m_c/4 + m_b/2 + m_w + m_m) g per wheelset on
    // average (218.8 kN for the reference; traction moves load between the axles, not the total).
    let mut h = started(&[]);
    let reference = (M_C / 4.0 + M_B / 2.0 + M_W + M_M) * G;
    assert!((reference - 218_767.905).abs() < 1e-3);
    let p = mean_axle_load(&mut h);
    assert!(
        (p - reference).abs() < 1e-6 * reference,
        "{p} vs {reference}"
    );
    let mut h = started(&[("vehicle.carbody_mass", 1.5 * M_C)]);
    let heavier = (1.5 * M_C / 4.0 + M_B / 2.0 + M_W + M_M) * G;
    let p = mean_axle_load(&mut h);
    assert!((p - heavier).abs() < 1e-6 * heavier, "{p} vs {heavier}");
}

/// Least-squares frequency of the sinusoid `A cos(2 pi f t) + B sin(2 pi f t) + C` that best fits
/// `x(t)`, searched over `[lo, hi]` Hz in steps of `step` Hz (the maximum-likelihood estimate of
/// one tone; other tones far from it bias it little).
fn fitted_frequency_hz(t: &[f64], x: &[f64], lo: f64, hi: f64, step: f64) -> f64 {
    let residual = |f: f64| {
        let w = std::f64::consts::TAU * f;
        // Normal equations of the 3-parameter fit.
        let mut a = [[0.0; 3]; 3];
        let mut b = [0.0; 3];
        for (&ti, &xi) in t.iter().zip(x) {
            let row = [(w * ti).cos(), (w * ti).sin(), 1.0];
            for i in 0..3 {
                b[i] += row[i] * xi;
                for j in 0..3 {
                    a[i][j] += row[i] * row[j];
                }
            }
        }
        let c = solve3(a, b);
        t.iter()
            .zip(x)
            .map(|(&ti, &xi)| {
                let fit = c[0] * (w * ti).cos() + c[1] * (w * ti).sin() + c[2];
                (xi - fit).powi(2)
            })
            .sum::<f64>()
    };
    let n = ((hi - lo) / step) as usize;
    (0..=n)
        .map(|i| lo + i as f64 * step)
        .min_by(|&f, &g| residual(f).total_cmp(&residual(g)))
        .unwrap()
}

/// Solves the 3x3 system `a c = b` (Cramer's rule).
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> [f64; 3] {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    std::array::from_fn(|k| {
        let mut m = a;
        for i in 0..3 {
            m[i][k] = b[i];
        }
        det(m) / d
    })
}

#[test]
fn a_heavier_car_body_on_a_stiffer_secondary_bounces_at_the_closed_form_frequency() {
    // Car body bounce with the wheelsets held by the (much stiffer) track: the symmetric
    // two-degree-of-freedom bounce model (e.g. Zhai, Vehicle-Track Coupled Dynamics, 2020, the
    // vertical vehicle model; Garg & Dukkipati, Dynamics of Railway Vehicle Systems, 1984, ch. 5):
    // car body m_c on the secondary springs K_s = 2 k_s over the bogie frames, which sit on the
    // primary springs K_p = 4 k_p. Each motor housing hangs on its axle (bearing) and on the frame
    // (nose link): at frequencies well below its own pitch mode (12 Hz) it pivots about the axle
    // and follows the frame, adding its pitch inertia about the axle J_m + m_m e^2 (e = 0.40 m,
    // the centre of gravity from the axle) reflected at the nose (d = 0.95 m), so the frames carry
    // M_b = 2 m_b + 4 (J_m + m_m e^2) / d^2 = 14,577 kg. The lower root of
    // m_c M_b w^4 - (K_s M_b + (K_s + K_p) m_c) w^2 + K_s K_p = 0 is the bounce frequency. The
    // track's own compliance (about 1e9 N/m for the four wheelsets together, against K_p = 1.9e7)
    // lowers it by about 0.3 %.
    //
    // Through the FMU: car body mass x 1.5, secondary stiffness x 2, the secondary and primary
    // vertical dampers off so the bounce rings; smooth rail, no train, and a step of 10 kN up on
    // each motor housing (the four pinion forces: 75 % of it reaches the frames through the noses)
    // starts the oscillation, symmetric fore and aft, so the car body does not pitch.
    let (m_c, k_s) = (1.5 * M_C, 2.0 * 1.77e6);
    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    for (name, x) in [
        ("vehicle.carbody_mass", m_c),
        ("vehicle.secondary_vertical_stiffness", k_s),
        ("vehicle.secondary_vertical_damping", 0.0),
        ("vehicle.primary_vertical_damping", 0.0),
        ("traction.train_resistance", 0.0),
    ] {
        assert_eq!(h.set_real(&[vr(name)], &[x]), fmi2OK, "{name}");
    }
    assert_eq!(h.set_integer(&[VR_CLASS], &[0]), fmi2OK);
    assert_eq!(h.exit_init(), fmi2OK, "{:?}", h.log());
    let push: Vec<u32> = (1..=4)
        .map(|k| vr(&format!("drive[{k}].pinion_force_z")))
        .collect();
    assert_eq!(h.set_real(&push, &[1e4; 4]), fmi2OK);
    let dt = 2e-3;
    let acc = vr("carbody.acc_z");
    let pitch = vr("carbody.acc_pitch");
    let (mut t, mut x, mut worst_pitch) = (Vec::new(), Vec::new(), 0.0_f64);
    for i in 0..1500 {
        assert_eq!(h.do_step(i as f64 * dt, dt), fmi2OK, "{:?}", h.log());
        let (_, a) = h.get_real(&[acc, pitch]);
        t.push((i + 1) as f64 * dt);
        x.push(a[0]);
        worst_pitch = worst_pitch.max(a[1].abs());
    }
    let big = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(big > 1e-3, "the car body hardly moves: {big} m/s2");
    let measured = fitted_frequency_hz(&t, &x, 0.6, 2.4, 1e-3);
    let (m_b, k_p) = (
        2.0 * M_B + 4.0 * (300.0 + M_M * 0.4 * 0.4) / (0.95 * 0.95),
        4.0 * 4.8e6,
    );
    let big_k_s = 2.0 * k_s;
    let (a, b, c) = (
        m_c * m_b,
        -(big_k_s * m_b + (big_k_s + k_p) * m_c),
        big_k_s * k_p,
    );
    let w2 = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let expected = w2.sqrt() / std::f64::consts::TAU;
    println!(
        "bounce {measured:.4} Hz, closed form {expected:.4} Hz (single mass sqrt(K_s/m_c): {:.4} Hz), peak pitch {worst_pitch:.2e} rad/s2",
        (big_k_s / m_c).sqrt() / std::f64::consts::TAU
    );
    assert!((expected - 1.2056).abs() < 1e-3, "{expected}");
    assert!(
        (measured - expected).abs() < 0.01 * expected,
        "bounce at {measured} Hz, closed form {expected} Hz"
    );
}
