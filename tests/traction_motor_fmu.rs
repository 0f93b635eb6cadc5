//! The TractionMotor FMU through the in-process FMI harness (the same calls as its C exports)
//! against the closed forms of `docs/model.md` section 13: the lag's step response, the
//! characteristic's torque and power limits, the inverter ripple's frequency and amplitude (FFT),
//! the output derivatives, the start rule and the refusal of bad parameters and inputs.

use std::f64::consts::TAU;

use locogear::fmi::ffi::{fmi2Error, fmi2OK};
use locogear::fmi_testing::harness::Harness;
use locogear::fmus::traction_motor::*;
use locogear::signal::spectrum::OrderFft;

/// Reference motor (docs/model.md section 13.3): 1.2 MW, base speed 60 km/h on the 0.625 m wheel
/// through 120/23, so T_max = P / omega_b = 8625 N.m; 2 pole pairs; 1.5 Hz slip at T_max.
const P_W: f64 = 1.2e6;
const T_MAX: f64 = 8625.0;
const OMEGA_BASE: f64 = 60.0 / 3.6 / 0.625 * (120.0 / 23.0);
/// Rotor speed at 100 km/h: 100/3.6 / 0.625 * 120/23 = 231.88 rad/s.
const OMEGA_100: f64 = 100.0 / 3.6 / 0.625 * (120.0 / 23.0);
/// Torque per motor at 100 km/h with the default train (tests/locomotive_track_fmu.rs: 2070 N.m).
const T_100: f64 = 2070.0;

const OUTS: [u32; 4] = [
    VR_AIRGAP_TORQUE,
    VR_STATOR_FREQUENCY,
    VR_POWER,
    VR_TORQUE_LIMIT,
];

/// An initialised instance with `reals` set before initialisation.
fn started(reals: &[(u32, f64)]) -> Harness<TractionMotorFmu> {
    let mut h = Harness::<TractionMotorFmu>::new().unwrap();
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    for &(vr, x) in reals {
        assert_eq!(h.set_real(&[vr], &[x]), fmi2OK, "{vr}");
    }
    assert_eq!(h.exit_init(), fmi2OK, "{:?}", h.log());
    h
}

fn no_ripple() -> Vec<(u32, f64)> {
    vec![(VR_RIPPLE_6, 0.0), (VR_RIPPLE_12, 0.0)]
}

fn outputs(h: &mut Harness<TractionMotorFmu>) -> [f64; 4] {
    let (s, v) = h.get_real(&OUTS);
    assert_eq!(s, fmi2OK);
    [v[0], v[1], v[2], v[3]]
}

fn set_inputs(h: &mut Harness<TractionMotorFmu>, demand: f64, speed: f64) {
    assert_eq!(
        h.set_real(&[VR_TORQUE_DEMAND, VR_ROTOR_SPEED], &[demand, speed]),
        fmi2OK
    );
}

/// `n` communication steps of `dt` from the instance's current time.
fn steps(h: &mut Harness<TractionMotorFmu>, n: usize, dt: f64) {
    for _ in 0..n {
        let t = h.time();
        assert_eq!(h.do_step(t, dt), fmi2OK, "{:?}", h.log());
    }
}

#[test]
fn the_step_response_is_the_first_order_lag_in_closed_form() {
    // tau T' = T_d - T from T(0) = T0: T(t) = T_d + (T0 - T_d) e^(-t/tau), sampled at every
    // communication point; two time constants, two communication steps.
    for (tau, dt) in [(5e-3, 2e-5), (2e-3, 1e-4)] {
        let mut reals = no_ripple();
        reals.push((VR_TIME_CONSTANT, tau));
        let mut h = started(&reals);
        let (t0_nm, td_nm, speed) = (1000.0, 5000.0, 200.0);
        // The first step seats the lag at T0 (start rule), then the demand jumps to T_d.
        set_inputs(&mut h, t0_nm, speed);
        assert_eq!(h.do_step(0.0, dt), fmi2OK);
        assert_eq!(outputs(&mut h)[0], t0_nm);
        set_inputs(&mut h, td_nm, speed);
        let mut worst: f64 = 0.0;
        for i in 1..(5.0 * tau / dt) as usize {
            assert_eq!(h.do_step(i as f64 * dt, dt), fmi2OK);
            let t = i as f64 * dt;
            let exact = td_nm + (t0_nm - td_nm) * (-t / tau).exp();
            worst = worst.max((outputs(&mut h)[0] - exact).abs());
        }
        assert!(worst < 1e-9 * td_nm, "tau {tau}: worst error {worst} N.m");
    }
}

#[test]
fn the_characteristic_limits_the_torque_then_the_power() {
    let mut h = started(&no_ripple());
    // Below the base speed the limit is T_max = P / omega_b = 8625 N.m.
    assert!((P_W / OMEGA_BASE - T_MAX).abs() < 1e-9);
    let speed = 0.7 * OMEGA_BASE;
    set_inputs(&mut h, 2e4, speed);
    steps(&mut h, 200, 1e-3);
    let o = outputs(&mut h);
    assert!((o[0] - T_MAX).abs() < 1e-9 * T_MAX, "torque {}", o[0]);
    assert!((o[3] - T_MAX).abs() < 1e-9 * T_MAX, "limit {}", o[3]);
    // Above it the shaft power T omega_r is the rated power 1.2 MW (a negative demand too).
    for (demand, speed) in [
        (2e4, 1.5 * OMEGA_BASE),
        (-2e4, OMEGA_100),
        (2e4, 3.0 * OMEGA_BASE),
    ] {
        set_inputs(&mut h, demand, speed);
        steps(&mut h, 200, 1e-3);
        let o = outputs(&mut h);
        let power = o[0] * speed;
        assert!(
            (power.abs() - P_W).abs() < 1e-6 * P_W && power.signum() == demand.signum(),
            "speed {speed}: shaft power {power} W"
        );
        assert!((o[3] * speed - P_W).abs() < 1e-6 * P_W);
        // Air-gap power = shaft power + rotor loss: T_e 2 pi f_s / p with f_s from the output.
        assert!((o[2] - o[0] * TAU * o[1] / 2.0).abs() < 1e-6 * P_W);
    }
}

#[test]
fn the_ripple_is_at_6_and_12_times_the_stator_frequency_with_its_amplitudes() {
    // At 100 km/h with 2070 N.m: f_s = p omega_r / (2 pi) + f_sl T / T_max
    // = 2 x 231.88 / (2 pi) + 1.5 x 2070 / 8625 = 74.17 Hz, so 6 f_s = 445.0 Hz and
    // 12 f_s = 890.0 Hz. The record is 4096 samples over 40 periods of 6 f_s, so the lines
    // fall on bins 40 and 80; their single-sided amplitudes are a6 T and a12 T (defaults 3 %
    // and 1.5 %, docs/model.md section 13.3).
    let f_s = 2.0 * OMEGA_100 / TAU + 1.5 * T_100 / T_MAX;
    let n = 4096;
    let periods = 40;
    let dt = periods as f64 / (6.0 * f_s * n as f64);
    let mut h = started(&[]);
    set_inputs(&mut h, T_100, OMEGA_100);
    let mut torque = Vec::with_capacity(n);
    for i in 0..n {
        assert_eq!(h.do_step(i as f64 * dt, dt), fmi2OK);
        let o = outputs(&mut h);
        assert!((o[1] - f_s).abs() < 1e-9, "stator frequency {} Hz", o[1]);
        torque.push(o[0]);
    }
    let a = OrderFft::new(n).unwrap().amplitudes(&torque).unwrap();
    let peak = (1..a.len()).max_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap();
    let bin_hz = 1.0 / (n as f64 * dt);
    assert_eq!(
        peak,
        periods,
        "line at {} Hz, bin {bin_hz} Hz",
        peak as f64 * bin_hz
    );
    assert!((peak as f64 * bin_hz - 6.0 * f_s).abs() < bin_hz);
    assert!((a[0] - T_100).abs() < 1e-9 * T_100, "mean {}", a[0]);
    assert!(
        (a[periods] - 0.03 * T_100).abs() < 1e-6 * T_100,
        "a6 T = {}",
        a[periods]
    );
    assert!((a[2 * periods] - 0.015 * T_100).abs() < 1e-6 * T_100);
    // Nothing else: the rest of the spectrum is rounding.
    let rest = (1..a.len())
        .filter(|&k| k != periods && k != 2 * periods)
        .map(|k| a[k])
        .fold(0.0, f64::max);
    assert!(rest < 1e-9 * T_100, "largest other line {rest}");
}

#[test]
fn the_output_derivatives_are_the_slopes_of_the_trajectory() {
    let mut h = started(&[]);
    set_inputs(&mut h, 1000.0, OMEGA_100);
    assert_eq!(h.do_step(0.0, 1e-3), fmi2OK);
    set_inputs(&mut h, 6000.0, OMEGA_100);
    assert_eq!(h.do_step(1e-3, 1e-3), fmi2OK);
    let (s, d) = h.get_real_output_derivatives(&OUTS, &[1; 4]);
    assert_eq!(s, fmi2OK);
    let before = outputs(&mut h);
    let (state_status, state) = h.get_state();
    assert_eq!(state_status, fmi2OK);
    // Central difference over +-dt of the exact trajectory (inputs held).
    let dt = 1e-7;
    assert_eq!(h.do_step(2e-3, dt), fmi2OK);
    let after = outputs(&mut h);
    assert_eq!(h.set_state(&state), fmi2OK);
    assert_eq!(outputs(&mut h), before);
    for i in 0..3 {
        let slope = (after[i] - before[i]) / dt;
        assert!(
            (slope - d[i]).abs() < 1e-3 * d[i].abs().max(1.0),
            "output {i}: slope {slope}, derivative {}",
            d[i]
        );
    }
    assert_eq!(d[3], 0.0, "the limit moves only with the rotor speed");
    let (s, _) = h.get_real_output_derivatives(&[VR_AIRGAP_TORQUE], &[2]);
    assert_eq!(s, fmi2Error, "maxOutputDerivativeOrder is 1");
    h.free_state(state);
}

#[test]
fn a_start_with_zero_inputs_waits_then_seats_without_a_transient() {
    // fmpy's simulate_ssp starts every connection at zero.
    let mut h = started(&no_ripple());
    for i in 0..5 {
        assert_eq!(h.do_step(i as f64 * 1e-4, 1e-4), fmi2OK);
        assert_eq!(outputs(&mut h)[0], 0.0);
    }
    set_inputs(&mut h, T_100, OMEGA_100);
    // Before the step the outputs already report the seated state, after it no lag transient.
    assert_eq!(outputs(&mut h)[0], T_100);
    assert_eq!(h.do_step(5e-4, 1e-4), fmi2OK);
    assert_eq!(outputs(&mut h)[0], T_100);
}

#[test]
fn bad_parameters_and_inputs_are_refused_naming_them() {
    for (name, set) in [
        ("control.time_constant", (VR_TIME_CONSTANT, 0.0)),
        ("inverter.ripple_6", (VR_RIPPLE_6, 0.9)),
        ("motor.rated_power", (VR_RATED_POWER, -1.0)),
    ] {
        let mut h = Harness::<TractionMotorFmu>::new().unwrap();
        assert_eq!(h.setup(0.0, None), fmi2OK);
        assert_eq!(h.enter_init(), fmi2OK);
        assert_eq!(h.set_real(&[set.0], &[set.1]), fmi2OK);
        assert_eq!(h.exit_init(), fmi2Error, "{name}");
        assert!(
            h.log()
                .iter()
                .any(|r| r.status == fmi2Error && r.message.contains(name)),
            "{name}: {:?}",
            h.log()
        );
    }
    let mut h = Harness::<TractionMotorFmu>::new().unwrap();
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    assert_eq!(h.set_integer(&[VR_POLE_PAIRS], &[0]), fmi2OK);
    assert_eq!(h.exit_init(), fmi2Error);
    assert!(
        h.log()
            .iter()
            .any(|r| r.message.contains("motor.pole_pairs"))
    );
    // A non-finite input is refused at once by the export layer.
    let mut h = started(&[]);
    assert_eq!(h.set_real(&[VR_TORQUE_DEMAND], &[f64::NAN]), fmi2Error);
    assert!(
        h.log()
            .iter()
            .any(|r| r.message.contains("torque_demand") && r.message.contains("NaN")),
        "{:?}",
        h.log()
    );
}
