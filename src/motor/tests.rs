//! The motor against closed forms (`docs/model.md` section 13).

use std::f64::consts::TAU;

use super::*;

fn motor(f: impl FnOnce(&mut MotorParams)) -> TractionMotor {
    let mut p = MotorParams::default();
    f(&mut p);
    TractionMotor::new(p).unwrap()
}

#[test]
fn the_reference_motor_has_8625_n_m_up_to_60_km_h() {
    // docs/model.md section 5.3: 8.63 kN m per motor up to 60 km/h (P / omega_b with
    // omega_b = 60/3.6 / 0.625 * 120/23 = 139.13 rad/s).
    let p = MotorParams::default();
    assert!((p.base_speed_rad_s - 139.130_434_782_608_7).abs() < 1e-9);
    assert!(
        (p.max_torque_nm() - 8625.0).abs() < 1e-9,
        "{}",
        p.max_torque_nm()
    );
    // Same curve as the locomotive's speed controller clamps to (crate::vehicle).
    let loco = crate::vehicle::TractionCharacteristic::new(
        &crate::vehicle::TractionParams::default(),
        0.625,
        120.0 / 23.0,
    );
    for w in [0.0, 50.0, 139.0, 200.0, 400.0, -300.0] {
        assert!(
            (p.torque_limit_nm(w) - loco.max_torque_nm(w)).abs() < 1e-9,
            "{w}"
        );
    }
}

#[test]
fn the_lag_follows_the_exponential_exactly_whatever_the_step() {
    // tau T' = T_d - T from T(0) = 0: T(t) = T_d (1 - e^(-t/tau)).
    let target = 5000.0;
    let omega = 100.0;
    for dt in [1e-5, 1e-4, 1.3e-3] {
        let mut m = motor(|_| {});
        let tau = m.params().time_constant_s;
        let mut t = 0.0;
        for _ in 0..(0.03 / dt) as usize {
            m.step(target, omega, dt);
            t += dt;
            let exact = target * (1.0 - (-t / tau).exp());
            assert!(
                (m.torque_nm() - exact).abs() < 1e-9 * target,
                "dt {dt} t {t}"
            );
        }
    }
    // One long step and many short ones reach the same state (angle included).
    let (mut a, mut b) = (motor(|_| {}), motor(|_| {}));
    a.step(target, omega, 0.01);
    for _ in 0..1000 {
        b.step(target, omega, 1e-5);
    }
    assert!((a.torque_nm() - b.torque_nm()).abs() < 1e-9);
    assert!((a.stator_angle_rad() - b.stator_angle_rad()).abs() < 1e-9);
}

#[test]
fn the_demand_is_clamped_to_constant_torque_then_constant_power() {
    let mut m = motor(|p| p.ripple_6_fraction = 0.0);
    let p = m.params().clone();
    // Below the base speed: T_max = P / omega_b.
    m.seat(1e6, 0.5 * p.base_speed_rad_s);
    assert!((m.torque_nm() - p.max_torque_nm()).abs() < 1e-9);
    m.seat(-1e6, 0.0);
    assert!((m.torque_nm() + p.max_torque_nm()).abs() < 1e-9);
    // Above: the shaft power T omega_r is the rated power.
    for w in [1.5 * p.base_speed_rad_s, 3.0 * p.base_speed_rad_s] {
        m.seat(1e6, w);
        assert!((m.torque_nm() * w - p.rated_power_w).abs() < 1e-6 * p.rated_power_w);
        // The lag tends to the clamped demand, not to the demand.
        let mut n = motor(|_| {});
        for _ in 0..200 {
            n.step(1e6, w, 1e-3);
        }
        assert!((n.torque_nm() * w - p.rated_power_w).abs() < 1e-6 * p.rated_power_w);
    }
    // A demand inside the limit passes unchanged.
    m.seat(3000.0, 200.0);
    assert_eq!(m.torque_nm(), 3000.0);
}

#[test]
fn stator_frequency_and_power_follow_their_definitions() {
    let mut m = motor(|p| {
        p.ripple_6_fraction = 0.0;
        p.ripple_12_fraction = 0.0;
    });
    let w = 231.9;
    m.seat(4000.0, w);
    let o = m.outputs(w);
    // f_s = p omega_r / (2 pi) + f_sl T / T_max.
    let f_s = 2.0 * w / TAU + 1.5 * 4000.0 / 8625.0;
    assert!((o.stator_frequency_hz - f_s).abs() < 1e-9);
    assert!((o.power_w - 4000.0 * TAU * f_s / 2.0).abs() < 1e-6);
    assert_eq!(o.airgap_torque_nm, 4000.0);
}

#[test]
fn the_rates_are_the_derivatives_of_the_outputs() {
    // Central differences of the exact trajectory against the analytic rates.
    let mut m = motor(|_| {});
    let (w, demand) = (231.9, 6000.0);
    m.seat(1000.0, w);
    m.step(demand, w, 2e-3);
    let rates = m.rates(demand, w);
    let h = 1e-7;
    let mut fwd = m.clone();
    fwd.step(demand, w, h);
    // Backward: re-run from the same start to t - h.
    let mut back = motor(|_| {});
    back.seat(1000.0, w);
    back.step(demand, w, 2e-3 - h);
    let (a, b) = (fwd.outputs(w), back.outputs(w));
    let fd = |x: f64, y: f64| (x - y) / (2.0 * h);
    let check = |fd: f64, exact: f64| {
        assert!(
            (fd - exact).abs() < 1e-5 * exact.abs().max(1.0),
            "{fd} {exact}"
        )
    };
    check(
        fd(a.airgap_torque_nm, b.airgap_torque_nm),
        rates.airgap_torque_nm,
    );
    check(
        fd(a.stator_frequency_hz, b.stator_frequency_hz),
        rates.stator_frequency_hz,
    );
    check(fd(a.power_w, b.power_w), rates.power_w);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    for (p, field) in [
        (
            MotorParams {
                time_constant_s: 0.0,
                ..MotorParams::default()
            },
            "motor.time_constant_s",
        ),
        (
            MotorParams {
                pole_pairs: 0,
                ..MotorParams::default()
            },
            "motor.pole_pairs",
        ),
        (
            MotorParams {
                ripple_12_fraction: -0.1,
                ..MotorParams::default()
            },
            "motor.ripple_12_fraction",
        ),
    ] {
        assert_eq!(TractionMotor::new(p).unwrap_err().field, field);
    }
}
