//! The co-simulation master on two coupled first-order lags (the C fixture FMU) against the
//! closed-form solution of the coupled linear system.

mod common;

use common::fixture_fmu;
use locogear::master::{Algorithm, Fmu, MasterError, RunConfig, System, Value, VarRef};
use nalgebra::{Matrix2, Vector2};

/// Parameters of the two lags: x_a' = (k_a x_b + b_a - x_a)/T_a, x_b' = (k_b x_a + b_b - x_b)/T_b.
struct Pair {
    t: [f64; 2],
    k: [f64; 2],
    b: [f64; 2],
    x0: [f64; 2],
}

const PAIR: Pair = Pair {
    t: [0.5, 0.8],
    k: [-1.0, 0.9],
    b: [1.0, 0.0],
    x0: [0.0, 0.5],
};

/// Closed form of the linear system z' = M z + f: z(t) = z_ss + exp(M t) (z0 - z_ss),
/// z_ss = -M^-1 f.
fn exact(p: &Pair, t: f64) -> Vector2<f64> {
    let m = Matrix2::new(
        -1.0 / p.t[0],
        p.k[0] / p.t[0],
        p.k[1] / p.t[1],
        -1.0 / p.t[1],
    );
    let f = Vector2::new(p.b[0] / p.t[0], p.b[1] / p.t[1]);
    let z_ss = -m.try_inverse().unwrap() * f;
    let z0 = Vector2::new(p.x0[0], p.x0[1]);
    z_ss + (m * t).exp() * (z0 - z_ss)
}

fn system(p: &Pair, coupled: bool) -> System {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let mut sys = System::new();
    for (i, name) in ["a", "b"].into_iter().enumerate() {
        sys.add_component(name, &fmu).unwrap();
        for (var, value) in [("T", p.t[i]), ("k", p.k[i]), ("b", p.b[i]), ("x0", p.x0[i])] {
            sys.set_start(VarRef::new(name, var), Value::Real(value))
                .unwrap();
        }
    }
    if coupled {
        sys.connect(VarRef::new("a", "y"), VarRef::new("b", "u"))
            .unwrap();
        sys.connect(VarRef::new("b", "y"), VarRef::new("a", "u"))
            .unwrap();
    }
    sys
}

/// Largest deviation of both outputs from the closed form over the communication points.
fn max_error(algorithm: Algorithm, step_s: f64) -> f64 {
    let result = system(&PAIR, true)
        .run(&RunConfig::new(4.0, step_s, algorithm))
        .unwrap();
    let rec = &result.recording;
    let (ya, yb) = (rec.get("a", "y").unwrap(), rec.get("b", "y").unwrap());
    rec.time_s
        .iter()
        .enumerate()
        .map(|(n, &t)| {
            let z = exact(&PAIR, t);
            (ya[n] - z[0]).abs().max((yb[n] - z[1]).abs())
        })
        .fold(0.0, f64::max)
}

#[test]
fn uncoupled_instances_match_the_closed_form_exactly() {
    // Without coupling each lag sees u = 0: x(t) = b + (x0 - b) exp(-t/T).
    let result = system(&PAIR, false)
        .run(&RunConfig::new(2.0, 0.05, Algorithm::Jacobi))
        .unwrap();
    let rec = &result.recording;
    assert_eq!(rec.time_s.len(), 41);
    for (name, i) in [("a", 0), ("b", 1)] {
        let y = rec.get(name, "y").unwrap();
        for (n, &t) in rec.time_s.iter().enumerate() {
            let x = PAIR.b[i] + (PAIR.x0[i] - PAIR.b[i]) * (-t / PAIR.t[i]).exp();
            assert!(
                (y[n] - x).abs() < 1e-13,
                "{name} at t = {t}: {} vs {x}",
                y[n]
            );
        }
        assert_eq!(rec.get(name, "steps").unwrap()[40], 40.0);
    }
    let timings = &result.timings;
    assert_eq!(timings.components.len(), 2);
    assert!(
        timings
            .components
            .iter()
            .all(|c| c.steps == 40 && c.do_step_s > 0.0)
    );
    assert!(timings.master_s >= 0.0 && timings.master_s <= timings.stepping_s);
    assert!((0.0..=1.0).contains(&timings.master_share()));
}

/// Zero-order-hold coupling makes both orders first-order in the communication step H
/// (Arnold, Clauss & Schierz, "Error analysis and error estimates for co-simulation in FMI for
/// model exchange and co-simulation V2.0", Archive of Mechanical Engineering 60 (2013) 75-94):
/// halving H halves the global error once H is in the asymptotic range.
fn check_first_order(algorithm: Algorithm) -> Vec<f64> {
    let steps = [0.04, 0.02, 0.01, 0.005];
    let errors: Vec<f64> = steps.iter().map(|&h| max_error(algorithm, h)).collect();
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (1.8..=2.2).contains(&ratio),
            "{algorithm}: error ratio {ratio:.3} for a halved step (errors {errors:?})"
        );
    }
    // Converges to the closed form: error/H stays bounded (first-order constant of order 1).
    assert!(errors[3] / steps[3] < 1.0, "{algorithm}: errors {errors:?}");
    errors
}

#[test]
fn jacobi_converges_to_the_closed_form_at_first_order() {
    let errors = check_first_order(Algorithm::Jacobi);
    eprintln!("Jacobi max errors for H = 0.04, 0.02, 0.01, 0.005 s: {errors:?}");
}

#[test]
fn gauss_seidel_converges_to_the_closed_form_at_first_order() {
    let gs = check_first_order(Algorithm::GaussSeidel);
    let jacobi = max_error(Algorithm::Jacobi, 0.01);
    eprintln!(
        "Gauss-Seidel max errors for H = 0.04, 0.02, 0.01, 0.005 s: {gs:?}; Jacobi at 0.01: {jacobi:e}"
    );
    // Gauss–Seidel uses the fresh output of a for b's step: half the extrapolation lag.
    assert!(gs[2] < jacobi, "Gauss-Seidel {} vs Jacobi {jacobi}", gs[2]);
}

#[test]
fn configuration_errors_are_named() {
    let fmu = Fmu::load(fixture_fmu()).unwrap();
    let mut sys = System::new();
    sys.add_component("a", &fmu).unwrap();
    sys.add_component("b", &fmu).unwrap();
    assert!(matches!(
        sys.add_component("a", &fmu),
        Err(MasterError::DuplicateComponent(_))
    ));
    let err = sys
        .connect(VarRef::new("a", "T"), VarRef::new("b", "u"))
        .unwrap_err();
    assert!(
        err.to_string().contains("a.T") && err.to_string().contains("parameter"),
        "{err}"
    );
    let err = sys
        .connect(VarRef::new("a", "steps"), VarRef::new("b", "u"))
        .unwrap_err();
    assert!(matches!(err, MasterError::TypeMismatch { .. }), "{err}");
    assert!(matches!(
        sys.connect(VarRef::new("c", "y"), VarRef::new("b", "u")),
        Err(MasterError::UnknownComponent(_))
    ));
    sys.connect(VarRef::new("a", "y"), VarRef::new("b", "u"))
        .unwrap();
    assert!(matches!(
        sys.connect(VarRef::new("b", "y"), VarRef::new("b", "u")),
        Err(MasterError::InputConnectedTwice(_))
    ));
    assert!(
        sys.set_start(VarRef::new("a", "T"), Value::Integer(3))
            .is_err()
    );
    assert!(matches!(
        sys.record(VarRef::new("a", "label")),
        Err(MasterError::NotRecordable(_))
    ));
    // A bad parameter fails in fmi2ExitInitializationMode, named by component and call.
    sys.set_start(VarRef::new("b", "T"), Value::Real(-1.0))
        .unwrap();
    let err = sys
        .run(&RunConfig::new(1.0, 0.1, Algorithm::Jacobi))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("b: fmi2ExitInitializationMode returned fmi2Error")
            && err.contains("T must be > 0"),
        "{err}"
    );
    let err = sys
        .run(&RunConfig::new(1.0, -0.1, Algorithm::Jacobi))
        .unwrap_err()
        .to_string();
    assert!(err.contains("step_s"), "{err}");
}

#[test]
fn a_drained_recording_stays_one_point_long_and_streams_the_same_rows() {
    // Bounded memory (issue 12 item 3): draining after every step hands over exactly the points
    // a run held in memory records, in order and bit for bit, while the master's recording never
    // holds more than the one point just recorded, whatever the number of steps. A master that
    // kept its points would fail the length check.
    let config = {
        let mut c = RunConfig::new(4.0, 0.01, Algorithm::Jacobi);
        c.record_every = 3;
        c
    };
    let held = system(&PAIR, true).run(&config).unwrap().recording;
    let mut sim = system(&PAIR, true).start(&config).unwrap();
    let mut streamed: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut row = Vec::new();
    let mut longest = 0;
    loop {
        longest = longest.max(sim.recording().time_s.len());
        sim.drain_recording(&mut row, |t, values| {
            streamed.push((t, values.to_vec()));
            Ok::<(), ()>(())
        })
        .unwrap();
        assert!(sim.recording().time_s.is_empty());
        assert!(sim.recording().channels.iter().all(|c| c.values.is_empty()));
        if !sim.step().unwrap() {
            break;
        }
    }
    assert_eq!(longest, 1, "the recording held more than one point");
    // 400 steps, every third point recorded, plus t = 0 and the stop time.
    assert_eq!(held.time_s.len(), 1 + 133 + 1);
    assert_eq!(streamed.len(), held.time_s.len());
    for (n, (t, values)) in streamed.iter().enumerate() {
        assert_eq!(t.to_bits(), held.time_s[n].to_bits());
        for (c, x) in held.channels.iter().zip(values) {
            assert_eq!(x.to_bits(), c.values[n].to_bits(), "{} at t = {t}", c.var);
        }
    }
}
