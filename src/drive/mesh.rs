//! The mesh law: backlash, dynamic transmission error and mesh force.

/// Backlash non-linearity with half gap `b` (m):
///
/// `f(d) = d - b` for `d > b`, `0` for `|d| <= b`, `d + b` for `d < -b`
/// (Kahraman & Singh, J. Sound Vib. 142 (1990); docs/model.md section 4). The total backlash along the
/// line of action is `2 b`.
pub fn backlash(d: f64, half_gap_m: f64) -> f64 {
    if d > half_gap_m {
        d - half_gap_m
    } else if d < -half_gap_m {
        d + half_gap_m
    } else {
        0.0
    }
}

/// The mesh at one instant: what the drive unit reports and applies.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeshState {
    /// Dynamic transmission error `delta` along the line of action (m).
    pub dte_m: f64,
    /// Its rate `delta'` (m/s).
    pub dte_rate_m_s: f64,
    /// Mesh stiffness `k(theta_p)` at the current pinion angle (N/m).
    pub stiffness_n_m: f64,
    /// Mesh force `F = k f(delta) + c_m delta'` along the line of action (N), positive on the drive
    /// flank.
    pub force_n: f64,
    /// Force on the gear centre, x component (N): `F n_x`.
    pub gear_force_x_n: f64,
    /// Force on the gear centre, z component (N): `F n_z`.
    pub gear_force_z_n: f64,
    /// Torque on the wheelset in its rolling direction (N m): `r_b2 F`.
    pub gear_torque_nm: f64,
    /// Force on the pinion centre (motor housing), x component (N): `-F n_x`.
    pub pinion_force_x_n: f64,
    /// Force on the pinion centre (motor housing), z component (N): `-F n_z`.
    pub pinion_force_z_n: f64,
}

/// Mesh force `F = k f(delta) + c_m delta'` (docs/model.md section 4).
///
/// The damping acts whenever the flanks are in contact, i.e. outside the backlash gap, as in the
/// usual lumped models; inside the gap there is no force at all.
pub(crate) fn mesh_force(
    stiffness_n_m: f64,
    damping_n_s_m: f64,
    dte_m: f64,
    dte_rate_m_s: f64,
    half_gap_m: f64,
) -> f64 {
    let elastic = backlash(dte_m, half_gap_m);
    if elastic == 0.0 {
        0.0
    } else {
        stiffness_n_m * elastic + damping_n_s_m * dte_rate_m_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backlash_is_a_dead_zone_of_width_two_b() {
        let b = 5e-5;
        assert_eq!(backlash(0.0, b), 0.0);
        assert_eq!(backlash(b, b), 0.0);
        assert_eq!(backlash(-b, b), 0.0);
        assert!((backlash(3e-4, b) - 2.5e-4).abs() < 1e-18);
        assert!((backlash(-3e-4, b) + 2.5e-4).abs() < 1e-18);
        // odd and continuous
        for d in [-1e-3, -6e-5, -5e-5, 1e-6, 5.0001e-5, 2e-3] {
            assert_eq!(backlash(d, b), -backlash(-d, b));
        }
        assert_eq!(backlash(1e-3, 0.0), 1e-3);
    }

    #[test]
    fn no_force_inside_the_gap_even_with_relative_velocity() {
        assert_eq!(mesh_force(1e9, 1e5, 1e-5, 1.0, 5e-5), 0.0);
        let f = mesh_force(1e9, 1e5, 1e-4, 0.01, 5e-5);
        assert!((f - (1e9 * 5e-5 + 1e5 * 0.01)).abs() < 1e-6);
    }
}
