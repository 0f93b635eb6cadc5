//! The wheel-rail contact model used at every integration step: precomputed constants, cheap calls.

use super::creep::{longitudinal_creepage, shen_hedrick_elkins};
use super::ellipse::{ContactEllipse, EllipseShape};
use super::hertz::{
    conical_tread_hertz_constant, hertz_compression_m, hertz_force_n, hertz_stiffness_at_load,
};
use super::kalker::kalker_c11;
use super::params::ContactParams;
use crate::InputError;

/// Normal and creep force of one wheelset (all its lumped contacts) at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelRailForces {
    /// Normal force on the wheelset from the rails, pointing up, N (`>= 0`; 0 = loss of contact).
    pub normal_n: f64,
    /// Longitudinal creep force on the wheelset from the rails, +x forward, N (traction > 0).
    pub creep_n: f64,
    /// Longitudinal creepage `xi` (-), negative in traction.
    pub creepage: f64,
}

/// Wheel-rail contact with all load-independent quantities precomputed.
///
/// Built once from [`ContactParams`]; every method is allocation-free, branch-light and takes a few
/// floating-point operations (no transcendental function except one `sqrt`/`cbrt`), so it can be
/// called for 4 wheelsets at every step of dt = 1e-5 s.
///
/// Methods without `wheelset_` act on **one** wheel-rail contact; the `wheelset_` methods act on
/// the `contacts_per_wheelset` contacts lumped in one wheelset of the planar model, which share the
/// same compression `dz` and creepage, so forces and stiffnesses add and a total load is shared
/// equally.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactModel {
    hertz_g: f64,
    shape: EllipseShape,
    c11: f64,
    f11_per_n23: f64,
    mu: f64,
    reference_speed_m_s: f64,
    wheel_radius_m: f64,
    contacts: f64,
}

impl ContactModel {
    /// Validate the parameters and precompute the Hertz constant, the contact-ellipse shape and
    /// Kalker's coefficient.
    ///
    /// Fails with an [`InputError`] on an invalid field, or when the radii give a contact ellipse
    /// more slender than Kalker's table covers (axis ratio below 0.1).
    pub fn new(params: &ContactParams) -> Result<Self, InputError> {
        params.validate()?;
        let curvature_x = 1.0 / params.wheel_radius_m; // rail straight along x
        let curvature_y = 1.0 / params.rail_head_transverse_radius_m; // conical tread: flat across
        let shape = EllipseShape::new(curvature_x, curvature_y, params.contact_modulus_pa())
            .ok_or_else(|| {
                InputError::new(
                    "contact.rail_head_transverse_radius_m",
                    params.rail_head_transverse_radius_m,
                    "gives no valid Hertz contact ellipse",
                )
            })?;
        let c11 = kalker_c11(
            shape.semi_axis_x_per_cbrt_n,
            shape.semi_axis_y_per_cbrt_n,
            params.poisson_ratio,
        )
        .ok_or_else(|| {
            InputError::new(
                "contact.rail_head_transverse_radius_m",
                params.rail_head_transverse_radius_m,
                format!(
                    "with wheel_radius_m = {} gives a contact ellipse with axis ratio below \
                     0.1, outside Kalker's table",
                    params.wheel_radius_m
                ),
            )
        })?;
        let ab_per_n23 = shape.semi_axis_x_per_cbrt_n * shape.semi_axis_y_per_cbrt_n;
        Ok(Self {
            hertz_g: conical_tread_hertz_constant(params.wheel_radius_m),
            shape,
            c11,
            f11_per_n23: params.shear_modulus_pa() * ab_per_n23 * c11,
            mu: params.adhesion_coefficient,
            reference_speed_m_s: params.creep_reference_speed_m_s,
            wheel_radius_m: params.wheel_radius_m,
            contacts: f64::from(params.contacts_per_wheelset),
        })
    }

    /// Kalker's `C11` for the contact ellipse of these radii (-; load independent).
    pub fn kalker_c11(&self) -> f64 {
        self.c11
    }

    /// Normal force of one contact `P = (dz/G)^(3/2)` (N), 0 for `dz_m <= 0` (loss of contact).
    /// `dz_m = z_w - z_r - z_0` (m), displacements positive downward (see [`super::hertz`]).
    #[inline]
    pub fn normal_force_n(&self, dz_m: f64) -> f64 {
        hertz_force_n(dz_m, self.hertz_g)
    }

    /// Linearised normal stiffness of one contact at the static load `load_n`:
    /// `k = 1.5 P^(1/3) / G` (N/m).
    #[inline]
    pub(crate) fn normal_stiffness_n_per_m(&self, load_n: f64) -> f64 {
        hertz_stiffness_at_load(load_n, self.hertz_g)
    }

    /// Static compression of one contact under `load_n`: `dz = G P^(2/3)` (m).
    #[inline]
    pub(crate) fn static_compression_m(&self, load_n: f64) -> f64 {
        hertz_compression_m(load_n, self.hertz_g)
    }

    /// Hertz contact ellipse of one contact under `load_n` (N): Kalker's `a` (rolling direction)
    /// and `b` (lateral), m.
    pub fn ellipse(&self, load_n: f64) -> ContactEllipse {
        self.shape.at_load(load_n)
    }

    /// Kalker's longitudinal creep coefficient of one contact `f11 = G_shear a b C11` (N) under
    /// the normal load `load_n` (N); scales as `load^(2/3)`.
    #[inline]
    pub(crate) fn creep_coefficient_n(&self, load_n: f64) -> f64 {
        self.f11_per_n23 * load_n.max(0.0).cbrt().powi(2)
    }

    /// Longitudinal creepage `xi = (v_x - omega R) / sqrt(v_x^2 + v_ref^2)` (-) of a wheel with
    /// forward speed `v_x_m_s` (m/s) and spin `omega_rad_s` (rad/s, positive rolling forward).
    #[inline]
    pub(crate) fn creepage(&self, v_x_m_s: f64, omega_rad_s: f64) -> f64 {
        longitudinal_creepage(
            v_x_m_s,
            omega_rad_s,
            self.wheel_radius_m,
            self.reference_speed_m_s,
        )
    }

    /// Saturated creep force on one wheel (N, +x forward; positive in traction where `xi < 0`):
    /// Shen-Hedrick-Elkins applied to Kalker's `-f11 xi` with the limit `mu N`; 0 for `load_n <= 0`.
    #[inline]
    pub(crate) fn creep_force_n(&self, load_n: f64, creepage: f64) -> f64 {
        let linear = -self.creep_coefficient_n(load_n) * creepage;
        shen_hedrick_elkins(linear, self.mu * load_n)
    }

    /// Adhesion coefficient mu (-).
    pub(crate) fn adhesion_coefficient(&self) -> f64 {
        self.mu
    }

    /// Wheel rolling radius R (m).
    pub(crate) fn wheel_radius_m(&self) -> f64 {
        self.wheel_radius_m
    }

    /// Number of contacts lumped in one wheelset.
    pub(crate) fn contacts_per_wheelset(&self) -> f64 {
        self.contacts
    }

    /// Normal force on one wheelset (all its contacts) at the common compression `dz_m` (N).
    #[inline]
    pub fn wheelset_normal_force_n(&self, dz_m: f64) -> f64 {
        self.contacts * self.normal_force_n(dz_m)
    }

    /// Linearised normal stiffness of one wheelset carrying the total static load
    /// `wheelset_load_n` (N/m): the contacts in parallel, each at `load / contacts`.
    pub(crate) fn wheelset_normal_stiffness_n_per_m(&self, wheelset_load_n: f64) -> f64 {
        self.contacts * self.normal_stiffness_n_per_m(wheelset_load_n / self.contacts)
    }

    /// Static compression of the contacts of one wheelset carrying `wheelset_load_n` (m).
    pub fn wheelset_static_compression_m(&self, wheelset_load_n: f64) -> f64 {
        self.static_compression_m(wheelset_load_n / self.contacts)
    }

    /// Saturated creep force on one wheelset (N, +x forward) for the total normal force
    /// `wheelset_load_n` (N) and the creepage `creepage` (-).
    #[inline]
    pub(crate) fn wheelset_creep_force_n(&self, wheelset_load_n: f64, creepage: f64) -> f64 {
        self.contacts * self.creep_force_n(wheelset_load_n / self.contacts, creepage)
    }

    /// Everything one wheelset needs at one step, from its contact compression `dz_m` (m,
    /// positive = compressed), forward speed `v_x_m_s` (m/s) and spin `omega_rad_s` (rad/s).
    ///
    /// Cost: two `sqrt` (Hertz, creepage), a few multiplications (uses
    /// `P^(2/3) = dz/G`, so no `cbrt`).
    #[inline]
    pub fn wheelset_forces(&self, dz_m: f64, v_x_m_s: f64, omega_rad_s: f64) -> WheelRailForces {
        let creepage = self.creepage(v_x_m_s, omega_rad_s);
        // Also catches NaN: a non-finite compression gives no force rather than NaN.
        if dz_m.is_nan() || dz_m <= 0.0 {
            return WheelRailForces {
                normal_n: 0.0,
                creep_n: 0.0,
                creepage,
            };
        }
        let load_n23 = dz_m / self.hertz_g; // P^(2/3) of one contact
        let load = load_n23 * load_n23.sqrt();
        let linear = -self.f11_per_n23 * load_n23 * creepage;
        let creep = shen_hedrick_elkins(linear, self.mu * load);
        WheelRailForces {
            normal_n: self.contacts * load,
            creep_n: self.contacts * creep,
            creepage,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference static wheelset load: (carbody/4 + bogie/2 + wheelset + motor) g, docs/model.md section 5.
    const AXLE_LOAD_N: f64 = (59_364.0 / 4.0 + 5_631.0 / 2.0 + 1_844.0 + 2_800.0) * 9.81;

    fn model() -> ContactModel {
        ContactModel::new(&ContactParams::default()).unwrap()
    }

    #[test]
    fn static_compression_carries_the_axle_load() {
        let m = model();
        let dz = m.wheelset_static_compression_m(AXLE_LOAD_N);
        let f = m.wheelset_normal_force_n(dz);
        assert!(
            (f / AXLE_LOAD_N - 1.0).abs() < 1e-13,
            "{f} vs {AXLE_LOAD_N}"
        );
        let forces = m.wheelset_forces(dz, 27.0, 27.0 / 0.625);
        assert!((forces.normal_n / AXLE_LOAD_N - 1.0).abs() < 1e-13);
        assert!(
            forces.creep_n.abs() < 1e-9,
            "free rolling: {}",
            forces.creep_n
        );
    }

    #[test]
    fn wheelset_stiffness_is_the_derivative_of_the_wheelset_force() {
        let m = model();
        let dz = m.wheelset_static_compression_m(AXLE_LOAD_N);
        let h = 1e-6 * dz;
        let numeric =
            (m.wheelset_normal_force_n(dz + h) - m.wheelset_normal_force_n(dz - h)) / (2.0 * h);
        let k = m.wheelset_normal_stiffness_n_per_m(AXLE_LOAD_N);
        assert!((k / numeric - 1.0).abs() < 1e-8, "{k} vs {numeric}");
    }

    #[test]
    fn step_forces_agree_with_the_separate_laws() {
        let m = model();
        let v = 100.0 / 3.6;
        for &(dz, slip) in &[(4e-5, 1.001), (1.1e-4, 0.995), (2e-4, 1.05), (-1e-5, 1.01)] {
            let omega = slip * v / 0.625;
            let f = m.wheelset_forces(dz, v, omega);
            let p = m.normal_force_n(dz);
            let xi = m.creepage(v, omega);
            assert_eq!(f.creepage, xi);
            assert!((f.normal_n - 2.0 * p).abs() <= 1e-12 * p.max(1.0));
            let creep = m.wheelset_creep_force_n(f.normal_n, xi);
            assert!(
                (f.creep_n - creep).abs() <= 1e-10 * creep.abs().max(1.0),
                "{f:?} {creep}"
            );
            assert!(f.creep_n.abs() <= 0.3 * f.normal_n * (1.0 + 1e-15));
        }
    }

    #[test]
    fn traction_pushes_forward_and_the_slope_is_kalkers() {
        let m = model();
        let load = AXLE_LOAD_N / 2.0;
        let v = 100.0 / 3.6;
        let xi = m.creepage(v, 1.000_01 * v / 0.625); // wheel spins faster: traction
        let f = m.creep_force_n(load, xi);
        assert!(xi < 0.0 && f > 0.0);
        let f11 = m.creep_coefficient_n(load);
        // At |xi| = 1e-5 the SHE correction x/3 is ~1e-3 of the force: F ~ -f11 xi (1 - x/3).
        let x = f11 * xi.abs() / (0.3 * load);
        assert!(
            (f / (-f11 * xi) - (1.0 - x / 3.0)).abs() < x * x,
            "{f} vs {}",
            -f11 * xi
        );
        // f11 = G a b C11 by hand from the ellipse.
        let e = m.ellipse(load);
        let g_shear = 2.059e11 / (2.0 * 1.3);
        assert!((f11 / (g_shear * e.a_m * e.b_m * m.kalker_c11()) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn loss_of_contact_gives_no_forces() {
        let m = model();
        let f = m.wheelset_forces(-1e-6, 27.0, 50.0);
        assert_eq!((f.normal_n, f.creep_n), (0.0, 0.0));
        assert_eq!(m.creep_force_n(0.0, -0.01), 0.0);
        assert_eq!(m.wheelset_forces(f64::NAN, 27.0, 43.2).normal_n, 0.0);
    }

    #[test]
    fn reference_ellipse_is_long_along_the_rail_and_kalker_c11_interpolated() {
        // Curvature sums 1/0.625 = 1.6 along x and 1/0.3 = 3.33 across: cos(theta) = (B - A)/(A + B)
        // = 0.351, theta = 69.4 deg, where Timoshenko & Goodier's table gives n/m = 0.80/1.28 = 0.62.
        // So a > b, b/a within Kalker's rows 0.6..0.7, and C11 inside the spread of those rows over
        // nu = 1/4..1/2 (Kalker 1990 Table E.3: 4.54..5.80).
        let m = model();
        let e = m.ellipse(AXLE_LOAD_N / 2.0);
        let ratio = e.b_m / e.a_m;
        assert!(ratio > 0.6 && ratio < 0.7, "b/a = {ratio}");
        let c = m.kalker_c11();
        assert!(c > 4.54 && c < 5.80, "C11 = {c}, b/a = {ratio}");
    }

    #[test]
    fn slender_geometry_is_rejected() {
        let p = ContactParams {
            rail_head_transverse_radius_m: 1e-4,
            ..Default::default()
        };
        let msg = ContactModel::new(&p).unwrap_err().to_string();
        assert!(msg.contains("rail_head_transverse_radius_m"), "{msg}");
    }
}
