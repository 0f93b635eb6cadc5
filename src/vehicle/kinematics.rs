//! Rigid-body points of the planar bodies (small rotations).
//!
//! A point at offset `(r_x, r_z)` from the centre of gravity of a body with displacement
//! `(x, z)` and pitch `beta` (counter-clockwise from x toward z) moves by
//! `(x - beta r_z, z + beta r_x)`; a force `(F_x, F_z)` applied there gives the body the moment
//! `r_x F_z - r_z F_x` in the pitch sense. Wheelsets have no pitch (their rotation is the spin,
//! which does not move their centre), so their points carry no rotation index.

/// A point fixed on one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPoint {
    /// Index of the body's x coordinate (its z coordinate follows).
    pub base: usize,
    /// Whether the body's third coordinate is a pitch that moves the point.
    pub pitches: bool,
    /// Offset from the centre of gravity, forward (m).
    pub rx: f64,
    /// Offset from the centre of gravity, upward (m).
    pub rz: f64,
}

impl BodyPoint {
    /// A point on a body with a pitch coordinate (car body, bogie, motor).
    pub(crate) fn on_pitching(base: usize, rx: f64, rz: f64) -> Self {
        Self {
            base,
            pitches: true,
            rx,
            rz,
        }
    }

    /// The centre of a wheelset (no pitch).
    pub(crate) fn wheelset_centre(base: usize) -> Self {
        Self {
            base,
            pitches: false,
            rx: 0.0,
            rz: 0.0,
        }
    }

    /// Displacement `(x - beta r_z, z + beta r_x)` of the point from the coordinates `q`
    /// (displacements or, by linearity, velocities).
    #[inline]
    pub(crate) fn motion(&self, q: &[f64]) -> (f64, f64) {
        let (x, z) = (q[self.base], q[self.base + 1]);
        if self.pitches {
            let beta = q[self.base + 2];
            (x - beta * self.rz, z + beta * self.rx)
        } else {
            (x, z)
        }
    }

    /// Adds the generalised forces of a force `(fx, fz)` at the point to `f`: the force on the
    /// body and, for a pitching body, the moment `r_x F_z - r_z F_x`.
    #[inline]
    pub(crate) fn apply(&self, fx: f64, fz: f64, f: &mut [f64]) {
        f[self.base] += fx;
        f[self.base + 1] += fz;
        if self.pitches {
            f[self.base + 2] += self.rx * fz - self.rz * fx;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn virtual_work_of_the_point_force_matches_the_generalised_forces() {
        // The generalised forces are the transpose of the point kinematics: F . du = Q . dq
        // for any dq (principle of virtual work).
        let p = BodyPoint::on_pitching(0, 0.7, -1.3);
        let dq = [1e-3, -2e-3, 3e-4];
        let (dx, dz) = p.motion(&dq);
        let mut q = [0.0; 3];
        p.apply(120.0, -45.0, &mut q);
        let work_point = 120.0 * dx - 45.0 * dz;
        let work_generalised: f64 = q.iter().zip(&dq).map(|(a, b)| a * b).sum();
        assert!((work_point - work_generalised).abs() < 1e-15);
    }

    #[test]
    fn pitch_moves_a_forward_point_up() {
        let p = BodyPoint::on_pitching(0, 2.0, 0.0);
        assert_eq!(p.motion(&[0.0, 0.0, 0.01]), (0.0, 0.02));
        let c = BodyPoint::wheelset_centre(0);
        assert_eq!(c.motion(&[1.0, 2.0, 3.0]), (1.0, 2.0));
    }
}
