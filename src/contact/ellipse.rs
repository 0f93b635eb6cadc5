//! Hertz contact ellipse of two elastic bodies with given principal relative curvatures.
//!
//! Theory (Johnson, *Contact Mechanics*, 1985, section 4.2; Timoshenko & Goodier, *Theory of
//! Elasticity*, section 140): with the initial gap `h = A x^2 + B y^2` between the surfaces
//! (`A = (1/R_1x + 1/R_2x)/2`, `B = (1/R_1y + 1/R_2y)/2`) the contact area under the normal load `P`
//! is an ellipse; with `a >= b` its semi-axes, `e^2 = 1 - b^2/a^2`, and the smaller curvature sum
//! `A_s = min(A, B)` lying along the major axis, `B_s = max(A, B)`:
//!
//! - shape:  `B_s / A_s = [E(e)/(1 - e^2) - K(e)] / [K(e) - E(e)]`
//! - size:   `a^3 = 3 P [K(e) - E(e)] / (2 pi E* e^2 A_s)`,  `b = a sqrt(1 - e^2)`
//! - normal approach: `delta = 3 P K(e) / (2 pi a E*)`
//!
//! where `1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2`. For `A = B` these reduce to the circular
//! Hertz contact `a^3 = 3 P R / (4 E*)`, `delta = a^2 / R` with `1/R = 2A`.
//!
//! Since the shape does not depend on the load and the semi-axes scale as `P^(1/3)`, the geometry is
//! solved once ([`EllipseShape::new`]) and scaled at each call: one `cbrt` per evaluation.

use std::f64::consts::PI;

use super::elliptic::elliptic_ke;

/// Relative curvature ratios closer to 1 than this are treated as exactly circular (the shape
/// equation loses precision as `e -> 0` because `K - E` cancels).
const CIRCULAR_TOLERANCE: f64 = 1e-9;

/// Load-independent shape of a Hertz contact ellipse, in the rolling (x) and lateral (y) directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EllipseShape {
    /// Semi-axis along x divided by `P^(1/3)`, in m/N^(1/3).
    pub semi_axis_x_per_cbrt_n: f64,
    /// Semi-axis along y divided by `P^(1/3)`, in m/N^(1/3).
    pub semi_axis_y_per_cbrt_n: f64,
    /// Normal approach of distant points divided by `P^(2/3)`, in m/N^(2/3).
    pub approach_per_n23: f64,
    /// Squared eccentricity `e^2 = 1 - (minor/major)^2`, dimensionless.
    pub eccentricity_squared: f64,
}

/// Semi-axes of the contact ellipse at one load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactEllipse {
    /// Semi-axis in the rolling direction x, Kalker's `a`, in m.
    pub a_m: f64,
    /// Semi-axis in the lateral direction y, Kalker's `b`, in m.
    pub b_m: f64,
}

impl EllipseShape {
    /// Solve the Hertz shape for the curvature sums `curvature_sum_x = 1/R_1x + 1/R_2x` and
    /// `curvature_sum_y` (1/m, both > 0; a flat or conical direction contributes 0) and the
    /// contact modulus `e_star_pa = E*` (Pa).
    ///
    /// Returns `None` when an input is not finite and positive.
    pub(crate) fn new(curvature_sum_x: f64, curvature_sum_y: f64, e_star_pa: f64) -> Option<Self> {
        let valid = |v: f64| v.is_finite() && v > 0.0;
        if !(valid(curvature_sum_x) && valid(curvature_sum_y) && valid(e_star_pa)) {
            return None;
        }
        let (a_coef, b_coef) = (0.5 * curvature_sum_x, 0.5 * curvature_sum_y);
        let (a_small, b_large) = (a_coef.min(b_coef), a_coef.max(b_coef));
        let ratio = b_large / a_small;
        let (m, k_minus_e_over_m, k) = if ratio - 1.0 < CIRCULAR_TOLERANCE {
            // Limits for e -> 0: (K - E)/e^2 -> pi/4, K -> pi/2.
            (0.0, PI / 4.0, PI / 2.0)
        } else {
            let m = solve_eccentricity_squared(ratio);
            let (k, e) = elliptic_ke(m);
            (m, (k - e) / m, k)
        };
        let major = (3.0 * k_minus_e_over_m / (2.0 * PI * e_star_pa * a_small)).cbrt();
        let minor = major * (1.0 - m).sqrt();
        let approach = 3.0 * k / (2.0 * PI * major * e_star_pa);
        let (ax, by) = if a_coef <= b_coef {
            (major, minor)
        } else {
            (minor, major)
        };
        Some(Self {
            semi_axis_x_per_cbrt_n: ax,
            semi_axis_y_per_cbrt_n: by,
            approach_per_n23: approach,
            eccentricity_squared: m,
        })
    }

    /// The semi-axes at the normal load `load_n` (N); zero axes for a non-positive load.
    pub fn at_load(&self, load_n: f64) -> ContactEllipse {
        let s = load_n.max(0.0).cbrt();
        ContactEllipse {
            a_m: self.semi_axis_x_per_cbrt_n * s,
            b_m: self.semi_axis_y_per_cbrt_n * s,
        }
    }
}

/// `B/A` as a function of `m = e^2` (strictly increasing from 1 at m = 0 to infinity at m = 1).
fn curvature_ratio(m: f64) -> f64 {
    let (k, e) = elliptic_ke(m);
    (e / (1.0 - m) - k) / (k - e)
}

/// Invert [`curvature_ratio`] by bisection on `m` (monotone, so bisection always converges; done
/// once per model, so 200 halvings cost nothing).
fn solve_eccentricity_squared(ratio: f64) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if curvature_ratio(mid) > ratio {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    const E_STAR: f64 = 1.131e11;

    #[test]
    fn equal_curvatures_give_the_circular_hertz_contact() {
        // Hertz circle (Johnson 1985, eq. 4.22-4.23): a = (3 P R / (4 E*))^(1/3), delta = a^2 / R,
        // with 1/R = 1/R_1 + 1/R_2 the relative curvature.
        let (r1, r2) = (0.625, 0.3);
        let sum = 1.0 / r1 + 1.0 / r2;
        let shape = EllipseShape::new(sum, sum, E_STAR).unwrap();
        let load = 1.1e5;
        let r_eff = 1.0 / sum;
        let a_ref = (3.0 * load * r_eff / (4.0 * E_STAR)).cbrt();
        let ell = shape.at_load(load);
        assert!(
            (ell.a_m / a_ref - 1.0).abs() < 1e-12,
            "{} vs {a_ref}",
            ell.a_m
        );
        assert!((ell.b_m / a_ref - 1.0).abs() < 1e-12);
        let delta = shape.approach_per_n23 * load.powf(2.0 / 3.0);
        assert!((delta / (a_ref * a_ref / r_eff) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn nearly_circular_is_continuous_with_the_circle() {
        let circle = EllipseShape::new(2.0, 2.0, E_STAR).unwrap();
        let near = EllipseShape::new(2.0, 2.0 * (1.0 + 1e-6), E_STAR).unwrap();
        let rel = near.semi_axis_x_per_cbrt_n / circle.semi_axis_x_per_cbrt_n - 1.0;
        assert!(rel.abs() < 1e-5, "{rel}");
        let rel = near.approach_per_n23 / circle.approach_per_n23 - 1.0;
        assert!(rel.abs() < 1e-5, "{rel}");
    }

    #[test]
    fn matches_timoshenko_goodier_hertz_coefficients() {
        // Timoshenko & Goodier, Theory of Elasticity (3rd ed., section 140, table of m and n):
        // a = m (3 P / (4 E* (A + B)))^(1/3), b = n (same), with cos(theta) = (B - A)/(A + B).
        // Printed to 3-4 digits; allow 0.3 % for the rounding of the table.
        let table = [
            (30.0, 2.731, 0.493),
            (40.0, 2.136, 0.567),
            (50.0, 1.754, 0.641),
            (60.0, 1.486, 0.717),
            (80.0, 1.128, 0.893),
            (90.0, 1.0, 1.0),
        ];
        for (theta_deg, m_ref, n_ref) in table {
            let c = f64::cos(f64::to_radians(theta_deg));
            let (a_coef, b_coef) = (1.0 - c, 1.0 + c); // A + B = 2, (B - A)/(A + B) = c
            let shape = EllipseShape::new(2.0 * a_coef, 2.0 * b_coef, E_STAR).unwrap();
            let scale = (3.0 / (4.0 * E_STAR * (a_coef + b_coef))).cbrt();
            let m = shape.semi_axis_x_per_cbrt_n / scale;
            let n = shape.semi_axis_y_per_cbrt_n / scale;
            assert!((m / m_ref - 1.0).abs() < 3e-3, "theta {theta_deg}: m = {m}");
            assert!((n / n_ref - 1.0).abs() < 3e-3, "theta {theta_deg}: n = {n}");
        }
    }

    #[test]
    fn swapping_axes_swaps_the_semi_axes() {
        let s1 = EllipseShape::new(1.6, 3.333, E_STAR).unwrap();
        let s2 = EllipseShape::new(3.333, 1.6, E_STAR).unwrap();
        assert!(s1.semi_axis_x_per_cbrt_n > s1.semi_axis_y_per_cbrt_n);
        assert!((s1.semi_axis_x_per_cbrt_n - s2.semi_axis_y_per_cbrt_n).abs() < 1e-15);
        assert!((s1.approach_per_n23 - s2.approach_per_n23).abs() < 1e-20);
    }

    #[test]
    fn rejects_non_positive_inputs() {
        assert!(EllipseShape::new(0.0, 1.0, E_STAR).is_none());
        assert!(EllipseShape::new(1.0, f64::NAN, E_STAR).is_none());
        assert!(EllipseShape::new(1.0, 1.0, -1.0).is_none());
    }
}
