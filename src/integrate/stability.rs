//! Stability of Zhai's method on the oscillator `u'' + 2 zeta omega u' + omega^2 u = 0`.
//!
//! With `W = omega dt` and the scaled state `x_n = (u_n, dt v_n, dt^2 a_{n-1})`, one step is
//! `x_{n+1} = A x_n` with, writing `alpha = (-W^2, -2 zeta W, 0)` for the row giving `dt^2 a_n`,
//!
//! ```text
//! row u : (1, 1, -psi) + (1/2 + psi) alpha
//! row v : (0, 1, -phi) + (1 + phi)   alpha
//! row a-: alpha
//! ```
//!
//! For `psi = phi = 1/2`, `zeta = 0`: `det(lambda I - A) = lambda (lambda^2 - (2 - W^2) lambda + 1)`.
//! The two non-zero roots have product 1, so they lie on the unit circle while `|2 - W^2| <= 2`
//! and one leaves it (a real root below -1) as soon as `W > 2`; at `W = 2` the double root -1
//! grows linearly. Hence the exact limit `omega dt < 2` ([`STABILITY_LIMIT`]). (Eliminating v shows
//! why: the displacements then obey the central-difference recurrence
//! `u_{n+1} - 2 u_n + u_{n-1} = dt^2 a_n`, whose limit is the same.) Damping lowers the limit
//! markedly, about `2 - 4 zeta` for small `zeta`: [`stability_limit`] finds it numerically from the
//! spectral radius (1.960, 1.810, 1.640, 1.354 for `zeta` = 0.01, 0.05, 0.1, 0.2). [`check_step`]
//! uses the undamped limit; a model with heavily damped stiff modes should keep a margin.

use nalgebra::Matrix3;

use crate::InputError;

/// Exact stability limit of `omega dt` for Zhai's method with `psi = phi = 1/2` on the undamped
/// oscillator (derivation in the module documentation): stable for `omega dt < 2`.
pub const STABILITY_LIMIT: f64 = 2.0;

/// Amplification matrix of one step on the damped oscillator (module documentation), for
/// `omega_dt = omega dt`, damping ratio `zeta` and the method parameters `psi`, `phi`.
pub(crate) fn amplification_matrix(omega_dt: f64, zeta: f64, psi: f64, phi: f64) -> Matrix3<f64> {
    let w = omega_dt;
    let alpha = [-w * w, -2.0 * zeta * w, 0.0];
    let row = |base: [f64; 3], c: f64| {
        [
            base[0] + c * alpha[0],
            base[1] + c * alpha[1],
            base[2] + c * alpha[2],
        ]
    };
    let ru = row([1.0, 1.0, -psi], 0.5 + psi);
    let rv = row([0.0, 1.0, -phi], 1.0 + phi);
    Matrix3::new(
        ru[0], ru[1], ru[2], rv[0], rv[1], rv[2], alpha[0], alpha[1], alpha[2],
    )
}

/// Spectral radius (largest eigenvalue modulus) of [`amplification_matrix`] for
/// `psi = phi = 1/2`: above 1 the step amplifies the oscillation (unstable).
pub(crate) fn spectral_radius(omega_dt: f64, zeta: f64) -> f64 {
    amplification_matrix(omega_dt, zeta, 0.5, 0.5)
        .complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

/// Largest stable `omega dt` for damping ratio `zeta` in [0, 1], `psi = phi = 1/2`: 2 for
/// `zeta = 0` (closed form), otherwise the first `omega dt` where [`spectral_radius`] exceeds 1,
/// found by bisection to 1e-10.
pub fn stability_limit(zeta: f64) -> Result<f64, InputError> {
    InputError::check_range("damping ratio", zeta, 0.0, 1.0)?;
    if zeta == 0.0 {
        return Ok(STABILITY_LIMIT);
    }
    let unstable = |w: f64| spectral_radius(w, zeta) > 1.0 + 1e-12;
    // Scan from below so the bisection brackets the first crossing.
    let (mut lo, mut hi) = (0.0, 0.0);
    for i in 1..=400 {
        let w = i as f64 * 0.01;
        if unstable(w) {
            hi = w;
            break;
        }
        lo = w;
    }
    while hi - lo > 1e-10 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) { hi = mid } else { lo = mid }
    }
    Ok(lo)
}

/// Refuse a step `dt` \[s\] too large for a model whose highest circular frequency is
/// `omega_max` \[rad/s\]: requires `omega_max dt < 2` ([`STABILITY_LIMIT`]). `field` names the step
/// in the error (e.g. `simulation.step_s`).
pub fn check_step(field: &str, dt: f64, omega_max: f64) -> Result<(), InputError> {
    InputError::check_positive(field, dt)?;
    InputError::check_non_negative("highest circular frequency [rad/s]", omega_max)?;
    if omega_max * dt < STABILITY_LIMIT {
        return Ok(());
    }
    let dt_max = STABILITY_LIMIT / omega_max;
    Err(InputError::new(
        field,
        format!("{dt} s"),
        format!(
            "must be below {dt_max:.4e} s: Zhai's method is stable only for omega dt < {STABILITY_LIMIT}, \
             and the stiffest mode of the model has omega = {omega_max:.1} rad/s ({:.1} Hz), \
             so omega dt = {:.3}",
            omega_max / std::f64::consts::TAU,
            omega_max * dt
        ),
    ))
}
