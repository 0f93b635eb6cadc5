//! Compiles tests/c_program.c against fmu/include/locogear_fmi2.h (the cbindgen header) and the
//! fmi2Functions.h shipped with fmpy, links the FMU's shared library, runs it, and checks the result against the
//! closed-form oscillator response.

#[path = "../../c_program_support.rs"]
mod c_program_support;

use locogear::fmi::hash::guid;
use locogear::fmus::oscillator::Oscillator;

/// Closed-form response of m x'' + c x' + k x = F0 from (x0, 0), underdamped (e.g. Rao,
/// Mechanical Vibrations, sec. 4.6): x = F0/k + e^(-zeta w t)(A cos wd t + B sin wd t).
fn closed_form(m: f64, k: f64, c: f64, f0: f64, x0: f64, t: f64) -> (f64, f64) {
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let a = x0 - f0 / k;
    let b = zeta * w * a / wd;
    let e = (-zeta * w * t).exp();
    let (s, co) = (wd * t).sin_cos();
    (
        f0 / k + e * (a * co + b * s),
        e * ((b * wd - zeta * w * a) * co - (a * wd + zeta * w * b) * s),
    )
}

#[test]
fn a_c_program_with_both_headers_runs_the_fmu() {
    let (fields, stderr) = c_program_support::build_and_run(
        env!("CARGO_MANIFEST_DIR"),
        concat!(env!("CARGO_MANIFEST_DIR"), "/../include"),
        "oscillator_fmu",
        "OSCILLATOR_GUID",
        &guid::<Oscillator>(),
    );
    let (x, v) = closed_form(1.0, 100.0, 2.0, 1.0, 0.0, 1.0);
    // Classical RK4 (1 ms sub-steps) errs in phase by (w dt)^5 / 120 per step: after T = 1 s at
    // most w T (w dt)^4 / 120 times the free-vibration amplitude |x0 - F0/k| = 0.01 m; the
    // velocity error is w times that.
    let (w, dt) = (10.0_f64, 1e-3_f64);
    let bound = w * 1.0 * (w * dt).powi(4) / 120.0 * 0.01;
    assert!(
        (fields[0] - x).abs() < bound,
        "x(1) = {} vs closed form {x}",
        fields[0]
    );
    assert!(
        (fields[1] - v).abs() < w * bound,
        "v(1) = {} vs closed form {v}",
        fields[1]
    );
    // The only logged message: the refused early fmi2DoStep, printed through "%s".
    assert_eq!(fields[2], 1.0, "{stderr}");
    assert!(
        stderr.contains("fmi2DoStep") && stderr.contains("instantiated"),
        "{stderr}"
    );
    assert!(!stderr.contains("logger called with format"), "{stderr}");
}
