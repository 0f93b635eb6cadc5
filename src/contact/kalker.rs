//! Kalker's longitudinal creepage coefficient `C11` of the linear theory of rolling contact.
//!
//! Source: J. J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*, Kluwer 1990,
//! Table E.3 (the same values as his 1967 thesis, *On the rolling contact of two elastic bodies in
//! the presence of dry friction*, TH Delft, Table 3). Kalker's `a` is the semi-axis of the contact
//! ellipse in the rolling direction, `b` the lateral one. The table gives `C11` at `g = 0.1 .. 1.0`
//! in steps of 0.1, for `a/b = g` (ellipse long across the rail) and for `b/a = g` (ellipse long
//! along the rail, the usual wheel-on-rail case), and Poisson's ratios 0, 1/4 and 1/2.
//!
//! Interpolation: linear in `g` between rows; in Poisson's ratio, quadratic through the three
//! columns applied to `1/C11` (Kalker's coefficients behave like `1/(1 - nu)`, e.g. the slender
//! limit `C11 -> pi^2 / (4 (1 - nu))`, which a parabola in `1/C` reproduces exactly).

/// Poisson's ratios of the table columns.
const NU_COLUMNS: [f64; 3] = [0.0, 0.25, 0.5];

/// `C11` for `a/b = 0.1, 0.2, .. 1.0` (rows) at `nu = 0, 1/4, 1/2` (columns). Kalker 1990, Table E.3.
const C11_A_OVER_B: [[f64; 3]; 10] = [
    [2.51, 3.31, 4.85],
    [2.59, 3.37, 4.81],
    [2.68, 3.44, 4.80],
    [2.78, 3.53, 4.82],
    [2.88, 3.62, 4.83],
    [2.98, 3.72, 4.91],
    [3.09, 3.81, 4.97],
    [3.19, 3.91, 5.05],
    [3.29, 4.01, 5.12],
    [3.40, 4.12, 5.20],
];

/// `C11` for `b/a = 0.1, 0.2, .. 1.0` (rows) at `nu = 0, 1/4, 1/2` (columns). Kalker 1990, Table E.3.
const C11_B_OVER_A: [[f64; 3]; 10] = [
    [10.7, 11.7, 12.9],
    [6.96, 7.78, 8.82],
    [5.57, 6.34, 7.34],
    [4.84, 5.57, 6.57],
    [4.37, 5.10, 6.11],
    [4.06, 4.78, 5.80],
    [3.82, 4.54, 5.58],
    [3.65, 4.36, 5.42],
    [3.51, 4.22, 5.30],
    [3.40, 4.12, 5.20],
];

/// Smallest axis ratio covered by the table.
pub(crate) const MIN_AXIS_RATIO: f64 = 0.1;

/// Kalker's `C11` for the contact ellipse with rolling-direction semi-axis `a` and lateral semi-axis
/// `b` (any common unit; only the ratio matters) and Poisson's ratio `poisson` (common to both
/// bodies).
///
/// Returns `None` outside the table: `min(a/b, b/a) < 0.1`, `poisson` outside `[0, 0.5]`, or
/// non-finite / non-positive axes.
pub fn kalker_c11(a: f64, b: f64, poisson: f64) -> Option<f64> {
    if !(a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0) {
        return None;
    }
    if !(0.0..=0.5).contains(&poisson) {
        return None;
    }
    let (g, table) = if a <= b {
        (a / b, &C11_A_OVER_B)
    } else {
        (b / a, &C11_B_OVER_A)
    };
    // Tolerate rounding just below 0.1 (e.g. 0.1 computed as 0.09999999999999999).
    if g < MIN_AXIS_RATIO * (1.0 - 1e-12) {
        return None;
    }
    let position = ((g - MIN_AXIS_RATIO) / 0.1).clamp(0.0, 9.0);
    let row = (position.floor() as usize).min(8);
    let w = position - row as f64;
    let at_nu = |r: usize| interpolate_in_poisson(&table[r], poisson);
    Some((1.0 - w) * at_nu(row) + w * at_nu(row + 1))
}

/// Quadratic Lagrange interpolation of `1/C` through the columns `nu = 0, 1/4, 1/2`.
fn interpolate_in_poisson(columns: &[f64; 3], nu: f64) -> f64 {
    let [n0, n1, n2] = NU_COLUMNS;
    let l0 = (nu - n1) * (nu - n2) / ((n0 - n1) * (n0 - n2));
    let l1 = (nu - n0) * (nu - n2) / ((n1 - n0) * (n1 - n2));
    let l2 = (nu - n0) * (nu - n1) / ((n2 - n0) * (n2 - n1));
    1.0 / (l0 / columns[0] + l1 / columns[1] + l2 / columns[2])
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn reproduces_the_table_nodes() {
        // Kalker 1990 Table E.3 entries, e.g. the circle at nu = 1/4: C11 = 4.12.
        assert!((kalker_c11(1.0, 1.0, 0.25).unwrap() - 4.12).abs() < 1e-12);
        assert!((kalker_c11(1.0, 2.0, 0.0).unwrap() - 2.88).abs() < 1e-12);
        assert!((kalker_c11(5.0, 1.0, 0.5).unwrap() - 8.82).abs() < 1e-12);
        assert!((kalker_c11(10.0, 1.0, 0.25).unwrap() - 11.7).abs() < 1e-12);
        assert!((kalker_c11(1.0, 10.0, 0.25).unwrap() - 3.31).abs() < 1e-12);
    }

    #[test]
    fn both_branches_meet_at_the_circle() {
        for &nu in &[0.0, 0.1, 0.28, 0.3, 0.5] {
            let below = kalker_c11(1.0, 1.0 + 1e-9, nu).unwrap();
            let above = kalker_c11(1.0 + 1e-9, 1.0, nu).unwrap();
            assert!((below - above).abs() < 1e-6, "nu {nu}: {below} vs {above}");
        }
    }

    #[test]
    fn slender_branch_approaches_kalkers_asymptote() {
        // Kalker (1990, app. E) asymptote for a/b -> 0: C11 = pi^2 / (4 (1 - nu)). The table starts
        // at a/b = 0.1, where the asymptote holds to O(a/b); the other branch (b/a = 0.1) is ~3.5
        // times larger, so this also checks the orientation of the two tables.
        for &nu in &[0.0, 0.25, 0.5] {
            let table = kalker_c11(0.1, 1.0, nu).unwrap();
            let asymptote = PI * PI / (4.0 * (1.0 - nu));
            assert!(
                (table / asymptote - 1.0).abs() < 0.03,
                "nu {nu}: {table} vs {asymptote}"
            );
        }
    }

    #[test]
    fn interpolation_stays_between_neighbours() {
        // Between rows and between columns the interpolant lies inside the bracketing entries.
        let c = kalker_c11(1.0, 0.62, 0.3).unwrap(); // b/a = 0.62 at nu = 0.3
        let lo = C11_B_OVER_A[5][1].min(C11_B_OVER_A[6][1]);
        let hi = C11_B_OVER_A[5][2].max(C11_B_OVER_A[6][2]);
        assert!(c > lo && c < hi, "{c}");
    }

    #[test]
    fn outside_the_table_is_none() {
        assert!(kalker_c11(1.0, 20.0, 0.3).is_none());
        assert!(kalker_c11(1.0, 1.0, 0.6).is_none());
        assert!(kalker_c11(0.0, 1.0, 0.3).is_none());
    }
}
