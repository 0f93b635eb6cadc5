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

/// The force law written per connection: the reference of [`SuspensionSlots`] in the tests.
#[cfg(test)]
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

/// Length of the padded coordinate arrays of [`SuspensionSlots`]: the body coordinates, then
/// [`ZERO_SLOT`], the rest unused. A power of two, so that an index masked with `SLOTS - 1` is
/// in bounds by construction and the loop carries no bounds checks.
pub(crate) const SLOTS: usize = 64;

/// Slot standing for the pitch of a point on a body without one (a wheelset centre): zero in the
/// coordinate copies, scratch in the force array (never copied out).
pub(crate) const ZERO_SLOT: usize = super::dofs::BODY_DOFS;

const SLOT_MASK: usize = SLOTS - 1;

/// A [`BodyPoint`] as three slots of the padded arrays: the pitch of a point on a wheelset is the
/// [`ZERO_SLOT`] with zero offsets, so every point takes the same branch-free formula.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PointSlots {
    x: usize,
    z: usize,
    pitch: usize,
    rx: f64,
    rz: f64,
}

impl PointSlots {
    fn of(p: &BodyPoint) -> Self {
        if p.pitches {
            Self {
                x: p.base,
                z: p.base + 1,
                pitch: p.base + 2,
                rx: p.rx,
                rz: p.rz,
            }
        } else {
            Self {
                x: p.base,
                z: p.base + 1,
                pitch: ZERO_SLOT,
                rx: 0.0,
                rz: 0.0,
            }
        }
    }

    /// [`BodyPoint::motion`]: `(x - beta r_z, z + beta r_x)`.
    #[inline(always)]
    fn motion(&self, q: &[f64; SLOTS]) -> (f64, f64) {
        let beta = q[self.pitch & SLOT_MASK];
        (
            q[self.x & SLOT_MASK] - beta * self.rz,
            q[self.z & SLOT_MASK] + beta * self.rx,
        )
    }

    /// [`BodyPoint::apply`]: the force and the moment `r_x F_z - r_z F_x`.
    #[inline(always)]
    fn apply(&self, fx: f64, fz: f64, f: &mut [f64; SLOTS]) {
        f[self.x & SLOT_MASK] += fx;
        f[self.z & SLOT_MASK] += fz;
        f[self.pitch & SLOT_MASK] += self.rx * fz - self.rz * fx;
    }
}

/// The connections of a vehicle laid out for its force loop, built once: each point as slots of
/// padded coordinate arrays ([`SLOTS`]), so that the loop over the connections has neither the
/// pitch branch nor bounds checks. The same products and sums in the same order as
/// [`Connection::add_forces`] (only the sign of an exact zero may differ, where a wheelset point
/// adds `0` instead of nothing).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SuspensionSlots {
    springs: Vec<([PointSlots; 2], [f64; 4])>,
}

impl SuspensionSlots {
    /// Lays out `connections` (every body index below [`ZERO_SLOT`]).
    pub(crate) fn new(connections: &[Connection]) -> Self {
        let springs = connections
            .iter()
            .map(|c| {
                let last = |p: &BodyPoint| p.base + if p.pitches { 2 } else { 1 };
                debug_assert!(last(&c.a) < ZERO_SLOT && last(&c.b) < ZERO_SLOT);
                (
                    [PointSlots::of(&c.a), PointSlots::of(&c.b)],
                    [c.kx, c.cx, c.kz, c.cz],
                )
            })
            .collect();
        Self { springs }
    }

    /// Adds the generalised forces of every connection to `f` at displacements `u` and
    /// velocities `v` (all padded; `u[ZERO_SLOT] = v[ZERO_SLOT] = 0`).
    pub(crate) fn add_forces(&self, u: &[f64; SLOTS], v: &[f64; SLOTS], f: &mut [f64; SLOTS]) {
        for ([a, b], [kx, cx, kz, cz]) in &self.springs {
            let ((ax, az), (bx, bz)) = (a.motion(u), b.motion(u));
            let ((avx, avz), (bvx, bvz)) = (a.motion(v), b.motion(v));
            let fx = -(kx * (ax - bx) + cx * (avx - bvx));
            let fz = -(kz * (az - bz) + cz * (avz - bvz));
            a.apply(fx, fz, f);
            b.apply(-fx, -fz, f);
        }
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

    #[test]
    fn slotted_loop_gives_the_connection_forces_bit_for_bit() {
        // A wheelset centre (no pitch, offsets ignored) against pitching points: the slotted
        // loop must give what each Connection adds, entry by entry, to the bit.
        let connections = [
            Connection {
                a: BodyPoint {
                    base: 9,
                    pitches: false,
                    rx: 0.4,
                    rz: -0.2,
                },
                b: BodyPoint::on_pitching(3, 1.35, -0.3),
                kx: 3.1e7,
                cx: 2.0e4,
                kz: 1.2e6,
                cz: 1.1e4,
            },
            Connection {
                a: BodyPoint::on_pitching(21, -0.52, 0.17),
                b: BodyPoint::on_pitching(30, 0.9, 0.05),
                kx: 1e9,
                cx: 1e4,
                kz: 7e8,
                cz: 3e3,
            },
        ];
        let n = ZERO_SLOT;
        let u: Vec<f64> = (0..n)
            .map(|i| ((i * 37 % 11) as f64 - 5.0) * 1.3e-3)
            .collect();
        let v: Vec<f64> = (0..n)
            .map(|i| ((i * 17 % 13) as f64 - 6.0) * 0.21)
            .collect();
        let mut expected: Vec<f64> = (0..n).map(|i| i as f64 * 10.5 - 70.0).collect();
        let mut padded_f = [0.0; SLOTS];
        padded_f[..n].copy_from_slice(&expected);
        for c in &connections {
            c.add_forces(&u, &v, &mut expected);
        }
        let (mut pu, mut pv) = ([0.0; SLOTS], [0.0; SLOTS]);
        pu[..n].copy_from_slice(&u);
        pv[..n].copy_from_slice(&v);
        SuspensionSlots::new(&connections).add_forces(&pu, &pv, &mut padded_f);
        for i in 0..n {
            assert_eq!(padded_f[i].to_bits(), expected[i].to_bits(), "f[{i}]");
        }
    }
}
