//! Longitudinal creepage and the Shen-Hedrick-Elkins saturation of Kalker's linear creep force.
//!
//! Sign convention: x points in the running direction; the wheelset spin `omega` is positive when
//! it rolls forward (`omega = v / R` in free rolling). The longitudinal creepage is
//! `xi = (v_x - omega R) / v`: negative when the wheel spins faster than it rolls (traction),
//! positive when it lags (braking). The creep force **on the wheel** (from the rail), positive in +x,
//! is `F = -f11 xi` in the linear theory, so traction gives a positive force pushing the vehicle
//! forward; the rail receives `-F`. On the wheelset spin the force acts at the contact, a distance
//! `R` below the axle, so the spin equation reads `J omega' = T_drive - F R`.
//!
//! Saturation (Shen, Hedrick & Elkins, "A comparison of alternative creep force models for rail
//! vehicle dynamic analysis", Proc. 8th IAVSD Symposium, 1983): with `F` the linear force and
//! `x = |F| / (mu N)`, `F' = mu N (x - x^2/3 + x^3/27) sign(F)` for `x <= 3`, else `mu N sign(F)`.
//! The cubic reaches `mu N` at `x = 3` with zero slope, so the curve is C1 and never exceeds `mu N`.

/// Regularised longitudinal creepage `xi = (v_x - omega R) / sqrt(v_x^2 + v_ref^2)` (dimensionless).
///
/// `v_x_m_s`: forward speed of the wheel centre (m/s); `omega_rad_s`: spin, positive rolling forward
/// (rad/s); `rolling_radius_m`: R (m); `reference_speed_m_s`: `v_ref > 0` (m/s). The denominator is
/// the speed `|v_x|` smoothed below `v_ref`, so the creepage is finite at standstill (it behaves as
/// a slip velocity divided by `v_ref`) and differs from the textbook `(v_x - omega R)/v_x` by the
/// relative amount `v_ref^2 / (2 v_x^2)` at speed (6.5e-4 for 1 m/s at 100 km/h).
#[inline]
pub fn longitudinal_creepage(
    v_x_m_s: f64,
    omega_rad_s: f64,
    rolling_radius_m: f64,
    reference_speed_m_s: f64,
) -> f64 {
    let slip = v_x_m_s - omega_rad_s * rolling_radius_m;
    // A plain square root, not `hypot`: speeds are far from overflow, and `hypot` is a library
    // call of ~50 instructions on every wheelset's contact at every evaluation.
    slip / (v_x_m_s * v_x_m_s + reference_speed_m_s * reference_speed_m_s).sqrt()
}

/// Shen-Hedrick-Elkins saturation of the linear creep force `linear_force_n` (N) with the adhesion
/// limit `mu_n = mu N` (N). Returns the saturated force (N, same sign as the linear force, magnitude
/// `<= mu N`); 0 when `mu_n <= 0` (no normal load: loss of contact).
#[inline]
pub fn shen_hedrick_elkins(linear_force_n: f64, mu_n: f64) -> f64 {
    if mu_n <= 0.0 {
        return 0.0;
    }
    let x = linear_force_n.abs() / mu_n;
    let magnitude = if x <= 3.0 {
        mu_n * (x - x * x / 3.0 + x * x * x / 27.0)
    } else {
        mu_n
    };
    magnitude.copysign(linear_force_n)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MU_N: f64 = 0.3 * 1.1e5;

    /// The SHE law written independently from the paper's form F'/(mu N) = 1 - (1 - x/3)^3, x <= 3.
    fn she_reference(f: f64, mu_n: f64) -> f64 {
        let x = f.abs() / mu_n;
        let ratio = if x <= 3.0 {
            1.0 - (1.0 - x / 3.0).powi(3)
        } else {
            1.0
        };
        mu_n * ratio * f.signum()
    }

    #[test]
    fn follows_shen_hedrick_elkins_on_a_grid() {
        for i in -400..=400 {
            let f = i as f64 * 0.01 * MU_N; // x from -4 to 4
            let got = shen_hedrick_elkins(f, MU_N);
            let reference = she_reference(f, MU_N);
            assert!(
                (got - reference).abs() <= 1e-12 * MU_N,
                "x {}: {got} vs {reference}",
                f / MU_N
            );
            assert!(got.abs() <= MU_N, "exceeds mu N at x = {}", f / MU_N);
        }
    }

    #[test]
    fn is_odd_continuous_at_three_and_linear_at_small_force() {
        for &f in &[1.0, 1e3, 2e4, 9e4, 2e5] {
            assert_eq!(shen_hedrick_elkins(-f, MU_N), -shen_hedrick_elkins(f, MU_N));
        }
        let below = shen_hedrick_elkins(3.0 * MU_N * (1.0 - 1e-9), MU_N);
        let above = shen_hedrick_elkins(3.0 * MU_N * (1.0 + 1e-9), MU_N);
        assert!((below - MU_N).abs() < 1e-9 * MU_N && above == MU_N);
        // Slope 1 at the origin: F'(F) = F (1 - x/3 + ...) so F'/F -> 1 with error x/3.
        let f = 1e-6 * MU_N;
        let ratio = shen_hedrick_elkins(f, MU_N) / f;
        assert!((ratio - 1.0).abs() < 1e-6, "{ratio}");
    }

    #[test]
    fn no_load_means_no_creep_force() {
        assert_eq!(shen_hedrick_elkins(5e4, 0.0), 0.0);
        assert_eq!(shen_hedrick_elkins(5e4, -3.0), 0.0);
    }

    #[test]
    fn creepage_sign_and_regularisation() {
        let r = 0.625;
        let v = 100.0 / 3.6;
        // Free rolling: zero creepage.
        assert!(longitudinal_creepage(v, v / r, r, 1.0).abs() < 1e-15);
        // Traction: wheel spins 0.2 % fast, creepage ~ -2e-3 (textbook (v - omega R)/v).
        let xi = longitudinal_creepage(v, 1.002 * v / r, r, 1.0);
        let textbook = (v - 1.002 * v) / v;
        assert!(xi < 0.0);
        assert!(
            (xi / textbook - 1.0).abs() < 1.0 / (2.0 * v * v) + 1e-12,
            "{xi}"
        );
        // Standstill: finite, slip velocity over v_ref.
        let xi0 = longitudinal_creepage(0.0, 0.1, r, 1.0);
        assert!((xi0 + 0.1 * r).abs() < 1e-15);
        assert!(longitudinal_creepage(0.0, 0.0, r, 1e-3).abs() < 1e-300);
    }
}
