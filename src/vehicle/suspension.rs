//! Linear spring-damper connections between two body points, in x and z separately.

use super::kinematics::BodyPoint;

/// A linear spring-damper between point `a` and point `b`, with independent longitudinal and
/// vertical stiffness and damping. The springs are at their free length in the unloaded geometry
/// (all coordinates are displacements from it), so the force on `a` is
/// `-(k (d_a - d_b) + c (v_a - v_b))` per direction and the opposite acts on `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Connection {
    /// First point.
    pub a: BodyPoint,
    /// Second point.
    pub b: BodyPoint,
    /// Longitudinal stiffness (N/m).
    pub kx: f64,
    /// Longitudinal damping (N s/m).
    pub cx: f64,
    /// Vertical stiffness (N/m).
    pub kz: f64,
    /// Vertical damping (N s/m).
    pub cz: f64,
}

impl Connection {
    /// Force `(F_x, F_z)` of the connection on point `a` at displacements `u`, velocities `v`.
    #[inline]
    pub(crate) fn force_on_a(&self, u: &[f64], v: &[f64]) -> (f64, f64) {
        let (ax, az) = self.a.motion(u);
        let (bx, bz) = self.b.motion(u);
        let (avx, avz) = self.a.motion(v);
        let (bvx, bvz) = self.b.motion(v);
        (
            -(self.kx * (ax - bx) + self.cx * (avx - bvx)),
            -(self.kz * (az - bz) + self.cz * (avz - bvz)),
        )
    }

    /// Adds the connection's generalised forces on both bodies to `f`.
    #[inline]
    pub(crate) fn add_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) {
        let (fx, fz) = self.force_on_a(u, v);
        self.a.apply(fx, fz, f);
        self.b.apply(-fx, -fz, f);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_and_opposite_forces_and_no_force_in_rigid_translation() {
        let c = Connection {
            a: BodyPoint::on_pitching(0, 1.0, -0.5),
            b: BodyPoint::on_pitching(3, -0.2, 0.3),
            kx: 1e6,
            cx: 1e3,
            kz: 2e6,
            cz: 2e3,
        };
        // Rigid translation of both bodies: no force.
        let u = [0.1, -0.2, 0.0, 0.1, -0.2, 0.0];
        let mut f = [0.0; 6];
        c.add_forces(&u, &u, &mut f);
        assert!(f.iter().all(|x| x.abs() < 1e-9), "{f:?}");
        // Relative vertical displacement of a: restoring force on a, opposite on b.
        let u = [0.0, 1e-3, 0.0, 0.0, 0.0, 0.0];
        let mut f = [0.0; 6];
        c.add_forces(&u, &[0.0; 6], &mut f);
        assert!((f[1] + 2e3).abs() < 1e-9 && (f[4] - 2e3).abs() < 1e-9);
        assert!((f[2] - 1.0 * -2e3).abs() < 1e-9);
    }
}
