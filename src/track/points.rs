//! Rail mode shapes at the wheels, computed once per evaluation of a coupled model.

use super::Track;
use super::model::RAIL_SHARE;
use super::sines::{dot, fill_sines};
use crate::InputError;

/// The sampled mode shapes `Z_k(x_j)`, `k = 1..N_M`, at a few points (the wheels).
///
/// A coupled model evaluates the rail state under each wheel (Hertz contact) and then projects
/// the contact forces onto the modes at the same positions; sampling the shapes once
/// ([`Track::locate`]) makes both a vectorised dot product or update per wheel.
#[derive(Debug, Clone)]
pub struct RailPoints {
    n_modes: usize,
    /// Length of the track that made the points [m] (points belong to one track).
    track_length_m: f64,
    x_m: Vec<f64>,
    /// `shapes[j * n_modes + k - 1] = Z_k(x_j)` \[kg^-0.5\].
    shapes: Vec<f64>,
}

impl RailPoints {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.x_m.len()
    }
    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.x_m.is_empty()
    }
    fn shape(&self, j: usize) -> &[f64] {
        &self.shapes[j * self.n_modes..(j + 1) * self.n_modes]
    }
    /// The four sampled shapes of four points (`None` for another count).
    fn four_shapes(&self) -> Option<[&[f64]; 4]> {
        (self.len() == 4).then(|| std::array::from_fn(|j| self.shape(j)))
    }
}

impl Track {
    /// Storage for `count` points (allocate once, outside the time loop).
    pub fn rail_points(&self, count: usize) -> RailPoints {
        RailPoints {
            n_modes: self.mode_count(),
            track_length_m: self.length_m(),
            x_m: vec![f64::NAN; count],
            shapes: vec![0.0; count * self.mode_count()],
        }
    }

    /// Sample the mode shapes at `x_m` (one position per point, \[m\]); fails for a position off the
    /// track (the run is longer than the track) or a count different from the storage.
    pub fn locate(&self, points: &mut RailPoints, x_m: &[f64]) -> Result<(), InputError> {
        if x_m.len() != points.len() || !self.owns(points) {
            return Err(InputError::new(
                "rail points",
                x_m.len(),
                format!("must be {} positions on this track", points.len()),
            ));
        }
        for &x in x_m {
            self.phase(x)?; // all positions checked before any is changed
        }
        for (j, &x) in x_m.iter().enumerate() {
            let theta = self.phase(x)?;
            let n = points.n_modes;
            fill_sines(
                theta,
                self.shape_scale,
                &mut points.shapes[j * n..(j + 1) * n],
            );
            points.x_m[j] = x;
        }
        Ok(())
    }

    /// Rail displacement and velocity `(z_r, dz_r/dt)` \[m, m/s\] at located point `j`.
    pub fn rail_state_at(
        &self,
        points: &RailPoints,
        j: usize,
        u: &[f64],
        v: &[f64],
    ) -> Result<(f64, f64), InputError> {
        self.check_points(points, j)?;
        self.check_state_len("u", u)?;
        self.check_state_len("v", v)?;
        let (shape, nm) = (points.shape(j), self.mode_count());
        Ok((dot(shape, &u[..nm]), dot(shape, &v[..nm])))
    }

    /// Rail displacement `z_r` \[m\] at located point `j` (the displacement of
    /// [`rail_state_at`](Track::rail_state_at) without the velocity's pass over the modes).
    pub fn rail_displacement_at(
        &self,
        points: &RailPoints,
        j: usize,
        u: &[f64],
    ) -> Result<f64, InputError> {
        self.check_points(points, j)?;
        self.check_state_len("u", u)?;
        Ok(dot(points.shape(j), &u[..self.mode_count()]))
    }

    /// [`accelerations`](Track::accelerations) with the wheel forces at located points:
    /// `forces_n[j]` is the lumped force of wheelset `j` on both rails \[N\] (positive down).
    pub fn accelerations_at(
        &mut self,
        u: &[f64],
        v: &[f64],
        points: &RailPoints,
        forces_n: &[f64],
        a: &mut [f64],
    ) -> Result<(), InputError> {
        self.check_state_len("u", u)?;
        self.check_state_len("v", v)?;
        self.check_state_len("a", a)?;
        if forces_n.len() != points.len() {
            return Err(InputError::new(
                "wheel forces",
                forces_n.len(),
                format!("must be one per located point ({})", points.len()),
            ));
        }
        self.check_points(points, 0)?;
        self.internal_forces(u, v, a, true);
        let nm = self.mode_count();
        if let ([f0, f1, f2, f3], Some([s0, s1, s2, s3])) = (forces_n, points.four_shapes()) {
            // Four wheelsets (the locomotive): one pass over the modes, the terms added in the
            // order of the general loop below (the same sums, bit for bit).
            let w = [f0, f1, f2, f3].map(|f| RAIL_SHARE * f);
            add_four_point_loads(&mut a[..nm], w, [s0, s1, s2, s3]);
            return Ok(());
        }
        for (j, &force) in forces_n.iter().enumerate() {
            let w = RAIL_SHARE * force;
            for (ak, zk) in a[..nm].iter_mut().zip(points.shape(j)) {
                *ak += w * zk;
            }
        }
        Ok(())
    }

    /// Rail displacements `z_r` \[m\] at all located points into `z_out` (one per point): the
    /// displacements of [`rail_displacement_at`](Track::rail_displacement_at) with the checks
    /// made once.
    pub(crate) fn rail_displacements_at(
        &self,
        points: &RailPoints,
        u: &[f64],
        z_out: &mut [f64],
    ) -> Result<(), InputError> {
        self.check_points(points, 0)?;
        self.check_state_len("u", u)?;
        if z_out.len() != points.len() {
            return Err(InputError::new(
                "rail displacements",
                z_out.len(),
                format!("must be one per located point ({})", points.len()),
            ));
        }
        let q = &u[..self.mode_count()];
        for (z, shape) in z_out
            .iter_mut()
            .zip(points.shapes.chunks_exact(points.n_modes))
        {
            *z = dot(shape, q);
        }
        Ok(())
    }

    fn owns(&self, points: &RailPoints) -> bool {
        points.n_modes == self.mode_count() && points.track_length_m == self.length_m()
    }

    fn check_points(&self, points: &RailPoints, j: usize) -> Result<(), InputError> {
        if !self.owns(points) {
            return Err(InputError::new(
                "rail points",
                points.n_modes,
                format!(
                    "were made for another track (must have {} modes)",
                    self.mode_count()
                ),
            ));
        }
        if points.x_m.iter().any(|x| x.is_nan()) {
            return Err(InputError::new(
                "rail points",
                "not located",
                "call Track::locate first",
            ));
        }
        if j >= points.len().max(1) {
            return Err(InputError::new(
                "rail point index",
                j,
                format!("must be below {}", points.len()),
            ));
        }
        Ok(())
    }
}

/// `a_k += w_0 Z_0k + w_1 Z_1k + w_2 Z_2k + w_3 Z_3k`: four point loads projected on the modes in
/// one pass, the terms added in wheel order. Compiled also for AVX2 ([`crate::simd`]).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn add_four_point_loads(a: &mut [f64], w: [f64; 4], [s0, s1, s2, s3]: [&[f64]; 4]) {
    let shapes = s0.iter().zip(s1).zip(s2.iter().zip(s3));
    for (ak, ((z0, z1), (z2, z3))) in a.iter_mut().zip(shapes) {
        *ak = *ak + w[0] * z0 + w[1] * z1 + w[2] * z2 + w[3] * z3;
    }
}

#[cfg(test)]
mod vector_kernel_tests {
    use super::*;

    /// The four-load projection (built also for AVX2, crate::simd) against the sum written per
    /// mode, in wheel order: equal to the bit.
    #[test]
    fn four_point_loads_are_the_scalar_sum_bit_for_bit() {
        let n = 71;
        let v = |seed: u64| crate::simd::scattered_values(n, seed, 3);
        let (a0, s) = (v(1), [v(2), v(3), v(4), v(5)]);
        let w = [1.1e5, -3.3e4, 7.7e5, 2.2e3];
        let mut a = a0.clone();
        add_four_point_loads(&mut a, w, [&s[0], &s[1], &s[2], &s[3]]);
        for k in 0..n {
            let e = a0[k] + w[0] * s[0][k] + w[1] * s[1][k] + w[2] * s[2][k] + w[3] * s[3][k];
            assert_eq!(a[k].to_bits(), e.to_bits(), "mode {k}");
        }
    }
}
