//! The [`Track`]: state layout, equations of motion and rail response at the wheels.

use std::f64::consts::PI;
use std::ops::Range;

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::TrackParams;
use super::dst::Dst1;
use super::sines::{add_sines, sine_series, sine_series_pair};
use crate::InputError;

/// Share of a lumped wheelset load carried by the one modelled rail (the two rails are identical
/// and deflect alike in the planar model).
pub const RAIL_SHARE: f64 = 0.5;

/// Largest number of sleepers accepted (600 km of track at 0.6 m): guards memory.
const MAX_SLEEPERS: usize = 1_000_000;

/// Smallest `2^a 3^b >= spans` with `a >= 1`: an even FFT-friendly number of sleeper spans (the
/// DST-I then costs one complex FFT of half that length, made of radix-2/3 butterflies). At most
/// 12.5 % longer than asked (e.g. 500 spans become 512).
fn fast_span_count(spans: usize) -> usize {
    let mut best = usize::MAX;
    let mut p2 = 2usize;
    while p2 < 2 * spans.max(1) {
        let mut m = p2;
        while m < spans {
            m *= 3;
        }
        best = best.min(m);
        p2 *= 2;
    }
    best
}

/// Spring and damper constants of [`Track::internal_forces`], each pair `[stiffness, damping]`
/// (N/m, N s/m), the shear pair already divided by the ballast mass when accelerations are asked.
struct SpringCoefficients {
    pad: [f64; 2],
    ballast: [f64; 2],
    subgrade: [f64; 2],
    shear: [f64; 2],
    /// `[1 / m_s, 1 / m_b]`, or `[1, 1]` for forces.
    inv_mass: [f64; 2],
    /// The mode-shape scale of the rail.
    scale: f64,
}

/// `mix_i = (k_p q_i + c_p dq_i) + i (k_p z_s,i + c_p dz_s,i)`, the rail part zero beyond the
/// modes: the two pad-force sequences whose DST-Is [`Track::internal_forces`] takes at once.
/// Compiled also for AVX2 ([`crate::simd`]).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn fill_pad_mix(
    mix: &mut [Complex64],
    q: &[f64],
    dq: &[f64],
    zs: &[f64],
    dzs: &[f64],
    [kp, cp]: [f64; 2],
) {
    let nm = q.len();
    let (modal_part, beyond) = mix.split_at_mut(nm);
    for ((m, &qk), (&vk, (&z, &vz))) in modal_part
        .iter_mut()
        .zip(q)
        .zip(dq.iter().zip(zs.iter().zip(dzs)))
    {
        *m = Complex64::new(kp * qk + cp * vk, kp * z + cp * vz);
    }
    for ((m, &z), &vz) in beyond.iter_mut().zip(&zs[nm..]).zip(&dzs[nm..]) {
        *m = Complex64::new(0.0, kp * z + cp * vz);
    }
}

/// Sleeper and ballast rows of [`Track::internal_forces`]: the pad force
/// `F_rs = scale DST(rail)_i - s_i`, the ballast spring `F_sb`, the subgrade `F_bf` and the
/// ballast shear. `states = [z_s, dz_s, z_b, dz_b]`. Compiled also for AVX2 ([`crate::simd`]).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn sleeper_ballast_forces(
    c: &SpringCoefficients,
    [zs, dzs, zb, dzb]: [&[f64]; 4],
    pad_dst: &[Complex64],
    pad_mix: &[Complex64],
    out_s: &mut [f64],
    out_b: &mut [f64],
) {
    let ([kb, cb], [kf, cf], [inv_ms, inv_mb]) = (c.ballast, c.subgrade, c.inv_mass);
    let scale = c.scale;
    let sleepers = zs.iter().zip(dzs).zip(zb.iter().zip(dzb));
    let pads = pad_dst.iter().zip(pad_mix);
    for ((((&zs, &vs), (&zb, &vb)), (r, s)), (a_s, a_b)) in sleepers
        .zip(pads)
        .zip(out_s.iter_mut().zip(out_b.iter_mut()))
    {
        let f_rs = scale * r.re - s.im;
        let f_sb = kb * (zs - zb) + cb * (vs - vb);
        let f_bf = kf * zb + cf * vb;
        *a_s = (f_rs - f_sb) * inv_ms;
        *a_b = (f_sb - f_bf) * inv_mb;
    }
    let [kw, cw] = c.shear;
    if kw != 0.0 || cw != 0.0 {
        add_shear(zb, dzb, kw, cw, out_b);
    }
}

/// Rail rows of [`Track::internal_forces`]: `a_q = -omega_k^2 q_k - (P (k_p q_k + c_p dq_k) -
/// scale DST(s)_k)` with the self-projection `P = scale^2 (N_s + 1) / 2`;
/// `[P, scale] = projection`. Compiled also for AVX2 ([`crate::simd`]).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn rail_modal_forces(
    out_q: &mut [f64],
    modal_stiffness: &[f64],
    q: &[f64],
    pad_mix: &[Complex64],
    pad_dst: &[Complex64],
    [self_projection, scale]: [f64; 2],
) {
    let rail = out_q.iter_mut().zip(modal_stiffness).zip(q);
    for (((a_q, &w2), &qk), (m, proj)) in rail.zip(pad_mix.iter().zip(pad_dst)) {
        *a_q = -w2 * qk - (self_projection * m.re - scale * proj.im);
    }
}

/// `out_i -= k (2 z_i - z_{i-1} - z_{i+1}) + c (2 v_i - v_{i-1} - v_{i+1})`, with fixed (zero)
/// neighbours beyond both ends: the shear coupling of the ballast blocks.
#[inline(always)]
fn add_shear(z: &[f64], v: &[f64], k: f64, c: f64, out: &mut [f64]) {
    let n = z.len();
    let at = |x: &[f64], i: usize| if i < n { x[i] } else { 0.0 };
    let ends: &[usize] = if n > 1 { &[0, n - 1] } else { &[0] };
    for &i in ends {
        let (zl, vl) = if i > 0 {
            (z[i - 1], v[i - 1])
        } else {
            (0.0, 0.0)
        };
        out[i] -= k * (2.0 * z[i] - zl - at(z, i + 1)) + c * (2.0 * v[i] - vl - at(v, i + 1));
    }
    if n > 2 {
        // Shifted slices rather than `windows(3)`: contiguous loads, so the loop vectorises.
        let zs = z.iter().zip(&z[1..]).zip(&z[2..]);
        let vs = v.iter().zip(&v[1..]).zip(&v[2..]);
        for (o, (((&zl, &zc), &zr), ((&vl, &vc), &vr))) in out[1..n - 1].iter_mut().zip(zs.zip(vs))
        {
            *o -= k * (2.0 * zc - zl - zr) + c * (2.0 * vc - vl - vr);
        }
    }
}

/// Vertical force of one wheelset on the track.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelLoad {
    /// Position along the track \[m\], `0 <= x_m <= length`.
    pub x_m: f64,
    /// Force of the wheelset on **both rails together** (lumped planar load) \[N\], positive
    /// pressing the rails down. Each rail receives half of it.
    pub force_n: f64,
}

/// Zhai's vertical track: modal rail on discrete sleepers, ballast blocks, subgrade.
///
/// State vector (the track's slice of a global `u`, `v` or `a`), vertical displacements positive
/// **downward**, measured from the unloaded equilibrium (self-weight of the track not included):
/// - `[0, N_M)`: rail modal coordinates `q_k`, `k = 1..N_M` (unit modal mass, \[kg^0.5 m\]);
/// - `[N_M, N_M + N_s)`: sleeper displacements `z_s,i` \[m\], sleeper `i` at `x_i = i l_s`;
/// - `[N_M + N_s, N_M + 2 N_s)`: ballast block displacements `z_b,i` \[m\].
#[derive(Debug, Clone)]
pub struct Track {
    params: TrackParams,
    n_sleepers: usize,
    n_modes: usize,
    length_m: f64,
    /// `sqrt(2 / (m_r l))`: amplitude of every mode shape.
    pub(super) shape_scale: f64,
    /// `omega_k^2 = (EI / m_r) (k pi / l)^4`, the free rail modal stiffnesses \[1/s^2\].
    modal_stiffness: Vec<f64>,
    dst: Dst1,
    /// Scratch, both DST inputs packed as `re + i im` (entry `i < N_s`): re `k_p q_k + c_p dq_k`
    /// (rail modes, zero beyond `N_M`), im `k_p z_s,i + c_p dz_s,i` (sleepers).
    mix: Vec<Complex64>,
    /// Scratch: DST of `mix`: re `(k_p z_r(x_i) + c_p dz_r(x_i)) / scale` at the sleepers, im
    /// the projection of the sleepers' part of the pad forces on the modes.
    mix_dst: Vec<Complex64>,
}

impl Track {
    /// A track of at least `length_m` \[m\]: `N_s + 1` sleeper spans, the smallest number of the
    /// form `2^a 3^b` (`a >= 1`, fast FFT sizes) not below `length / l_s`; sleepers at
    /// `x_i = i l_s` and rail length `l = (N_s + 1) l_s`, so that the projections are exact DST-Is.
    /// Keeps `N_M = ceil(mode_ratio N_s)` rail modes.
    pub fn new(params: TrackParams, length_m: f64) -> Result<Self, InputError> {
        params.validate()?;
        let ls = params.sleeper_spacing_m;
        if !(length_m.is_finite() && length_m >= 2.0 * ls) {
            return Err(InputError::new(
                "track length [m]",
                length_m,
                format!("must be at least two sleeper spacings ({} m)", 2.0 * ls),
            ));
        }
        let spans = (length_m / ls * (1.0 - 1e-12)).ceil();
        if spans > MAX_SLEEPERS as f64 {
            return Err(InputError::new(
                "track length [m]",
                length_m,
                format!("must be at most {} m", MAX_SLEEPERS as f64 * ls),
            ));
        }
        let n_sleepers = fast_span_count(spans as usize) - 1;
        let n_modes =
            ((params.mode_ratio * n_sleepers as f64).ceil() as usize).clamp(1, n_sleepers);
        let length_m = (n_sleepers + 1) as f64 * ls;
        let m_r = params.rail_mass_per_length_kg_m;
        let ei_over_m = params.bending_stiffness_n_m2() / m_r;
        let modal_stiffness = (1..=n_modes)
            .map(|k| ei_over_m * (k as f64 * PI / length_m).powi(4))
            .collect();
        Ok(Self {
            params,
            n_sleepers,
            n_modes,
            length_m,
            shape_scale: (2.0 / (m_r * length_m)).sqrt(),
            modal_stiffness,
            dst: Dst1::new(n_sleepers),
            mix: vec![Complex64::new(0.0, 0.0); n_sleepers],
            mix_dst: vec![Complex64::new(0.0, 0.0); n_sleepers],
        })
    }

    /// A track long enough for a run: the vehicle (first to last wheelset, `vehicle_length_m`)
    /// travels `distance_m` with `end_margin_m` of track kept behind and ahead of it. Start the
    /// rearmost wheelset at [`start_position_m`](Self::start_position_m).
    pub fn for_run(
        params: TrackParams,
        vehicle_length_m: f64,
        distance_m: f64,
    ) -> Result<Self, InputError> {
        InputError::check_non_negative("vehicle length [m]", vehicle_length_m)?;
        InputError::check_non_negative("run distance [m]", distance_m)?;
        let margin = params.end_margin_m;
        Self::new(params, vehicle_length_m + distance_m + 2.0 * margin)
    }

    /// Where the rearmost wheelset starts in a track made by [`for_run`](Self::for_run) \[m\].
    pub fn start_position_m(&self) -> f64 {
        self.params.end_margin_m
    }

    /// The parameters the track was built with.
    pub(crate) fn params(&self) -> &TrackParams {
        &self.params
    }
    /// Rail (model) length `l` \[m\].
    pub fn length_m(&self) -> f64 {
        self.length_m
    }
    /// Number of sleepers `N_s`.
    pub fn sleeper_count(&self) -> usize {
        self.n_sleepers
    }
    /// Number of rail modes `N_M`.
    pub fn mode_count(&self) -> usize {
        self.n_modes
    }
    /// Degrees of freedom `N_M + 2 N_s`.
    pub fn dofs(&self) -> usize {
        self.n_modes + 2 * self.n_sleepers
    }
    /// Indices of the rail modal coordinates in the track's state slice.
    pub fn rail_modes(&self) -> Range<usize> {
        0..self.n_modes
    }
    /// Indices of the sleeper displacements in the track's state slice.
    pub fn sleepers(&self) -> Range<usize> {
        self.n_modes..self.n_modes + self.n_sleepers
    }
    /// Indices of the ballast block displacements in the track's state slice.
    pub fn ballast_blocks(&self) -> Range<usize> {
        self.n_modes + self.n_sleepers..self.dofs()
    }
    /// Position of sleeper `i` (1-based, `1..=N_s`) \[m\]: `i l_s`.
    pub fn sleeper_position_m(&self, i: usize) -> f64 {
        i as f64 * self.params.sleeper_spacing_m
    }

    /// Name of track DOF `index` for messages: `track.rail_mode[k]`, `track.sleeper[i]`,
    /// `track.ballast[i]` (1-based like the equations).
    pub(crate) fn dof_name(&self, index: usize) -> String {
        let (nm, ns) = (self.n_modes, self.n_sleepers);
        match index {
            i if i < nm => format!("track.rail_mode[{}]", i + 1),
            i if i < nm + ns => format!("track.sleeper[{}]", i - nm + 1),
            i if i < nm + 2 * ns => format!("track.ballast[{}]", i - nm - ns + 1),
            i => format!("track dof {i} (out of range)"),
        }
    }

    /// Natural frequency of free rail mode `k` (1-based) on its end supports only \[Hz\]:
    /// `(k pi / l)^2 sqrt(EI / m_r) / (2 pi)`.
    pub fn rail_mode_frequency_hz(&self, k: usize) -> f64 {
        let ei_over_m =
            self.params.bending_stiffness_n_m2() / self.params.rail_mass_per_length_kg_m;
        (k as f64 * PI / self.length_m).powi(2) * ei_over_m.sqrt() / (2.0 * PI)
    }

    /// Mode-shape phase `theta = pi x / l` of a point, or the error for a point off the track.
    pub(super) fn phase(&self, x_m: f64) -> Result<f64, InputError> {
        if x_m.is_finite() && (0.0..=self.length_m).contains(&x_m) {
            Ok(PI * x_m / self.length_m)
        } else {
            Err(InputError::new(
                "wheel position x_m [m]",
                x_m,
                format!(
                    "must be within the track [0, {}] m: the run is longer than the track",
                    self.length_m
                ),
            ))
        }
    }

    /// Rail displacement `z_r(x) = sum_k Z_k(x) q_k` \[m\] (downward) from the track's slice `u`.
    pub fn rail_displacement(&self, u: &[f64], x_m: f64) -> Result<f64, InputError> {
        self.check_state_len("u", u)?;
        Ok(self.shape_scale * sine_series(self.phase(x_m)?, &u[..self.n_modes]))
    }

    /// Rail displacement and velocity at `x_m` in one pass over the modes: `(z_r, dz_r/dt)`.
    pub fn rail_state(&self, u: &[f64], v: &[f64], x_m: f64) -> Result<(f64, f64), InputError> {
        self.check_state_len("u", u)?;
        self.check_state_len("v", v)?;
        let nm = self.n_modes;
        let (z, dz) = sine_series_pair(self.phase(x_m)?, &u[..nm], &v[..nm]);
        Ok((self.shape_scale * z, self.shape_scale * dz))
    }

    /// Accelerations of the track DOFs into `a` (the track's slice of the global vector) from its
    /// slices `u`, `v` and the wheel loads:
    ///
    /// ```text
    /// q_k''   = -omega_k^2 q_k - sum_i F_rs,i Z_k(x_i) + sum_j (P_j / 2) Z_k(x_wj)
    /// m_s z_s,i'' = F_rs,i - F_sb,i
    /// m_b z_b,i'' = F_sb,i - F_bf,i - k_w (2 z_b,i - z_b,i-1 - z_b,i+1) - c_w (same on velocities)
    /// F_rs,i = k_p (z_r(x_i) - z_s,i) + c_p (dz_r(x_i) - dz_s,i)
    /// F_sb,i = k_b (z_s,i - z_b,i) + c_b (dz_s,i - dz_b,i),  F_bf,i = k_f z_b,i + c_f dz_b,i
    /// ```
    ///
    /// (Zhai, Vehicle-Track Coupled Dynamics; blocks beyond the ends are fixed). The pad forces
    /// at all sleepers and their projection `sum_i F_rs,i Z_k(x_i)` on all modes take two DST-Is
    /// computed by FFT (see the comments in the code). Fails (before writing
    /// anything) if a load lies off the track or a slice has the wrong length.
    pub fn accelerations(
        &mut self,
        u: &[f64],
        v: &[f64],
        loads: &[WheelLoad],
        a: &mut [f64],
    ) -> Result<(), InputError> {
        self.check_state_len("u", u)?;
        self.check_state_len("v", v)?;
        self.check_state_len("a", a)?;
        for load in loads {
            self.phase(load.x_m)?;
        }
        self.internal_forces(u, v, a, true);
        self.add_wheel_loads(loads, a)
    }

    /// `a[rail modes] += sum_j (P_j / 2) Z_k(x_wj)`: the generalised forces of the loads.
    pub(super) fn add_wheel_loads(
        &self,
        loads: &[WheelLoad],
        a: &mut [f64],
    ) -> Result<(), InputError> {
        for load in loads {
            let theta = self.phase(load.x_m)?;
            add_sines(
                theta,
                RAIL_SHARE * load.force_n * self.shape_scale,
                &mut a[..self.n_modes],
            );
        }
        Ok(())
    }

    /// Generalised internal forces `-(K u + C v)` into `out` (modal for the rail); divided by the
    /// masses (i.e. accelerations) if `per_mass`. Slices must have length `dofs()`.
    pub(super) fn internal_forces(
        &mut self,
        u: &[f64],
        v: &[f64],
        out: &mut [f64],
        per_mass: bool,
    ) {
        let (nm, ns) = (self.n_modes, self.n_sleepers);
        let (q, rest) = u.split_at(nm);
        let (zs, zb) = rest.split_at(ns);
        let (dq, rest) = v.split_at(nm);
        let (dzs, dzb) = rest.split_at(ns);
        let (out_q, rest) = out.split_at_mut(nm);
        let (out_s, out_b) = rest.split_at_mut(ns);

        let p = &self.params;
        let (kp, cp, kb, cb) = (
            p.pad_stiffness_n_m,
            p.pad_damping_n_s_m,
            p.ballast_stiffness_n_m,
            p.ballast_damping_n_s_m,
        );
        let (kf, cf, kw, cw) = (
            p.subgrade_stiffness_n_m,
            p.subgrade_damping_n_s_m,
            p.ballast_shear_stiffness_n_m,
            p.ballast_shear_damping_n_s_m,
        );
        let (inv_ms, inv_mb) = if per_mass {
            (1.0 / p.sleeper_mass_kg, 1.0 / p.ballast_mass_kg)
        } else {
            (1.0, 1.0)
        };
        let coefficients = SpringCoefficients {
            pad: [kp, cp],
            ballast: [kb, cb],
            subgrade: [kf, cf],
            shear: [kw * inv_mb, cw * inv_mb],
            inv_mass: [inv_ms, inv_mb],
            scale: self.shape_scale,
        };
        // The pad force is linear in the rail and sleeper states, F_rs,i = r_i - s_i with
        // r_i = k_p z_r(x_i) + c_p dz_r(x_i) = scale DST(k_p q + c_p dq)_i, s_i = k_p z_s,i + c_p dz_s,i;
        // and by the discrete orthogonality of the sines (sum_i Z_k(x_i) Z_l(x_i) = delta_kl
        // scale^2 (N_s + 1) / 2 for k, l <= N_s) its projection is
        // sum_i F_rs,i Z_k(x_i) = scale^2 (N_s + 1)/2 (k_p q_k + c_p dq_k) - scale DST(s)_k.
        // Two independent DST-Is per evaluation, done as one transform of `mix = modal + i sleeper`.
        fill_pad_mix(&mut self.mix, q, dq, zs, dzs, coefficients.pad);
        self.dst.transform_complex(&self.mix, &mut self.mix_dst);
        sleeper_ballast_forces(
            &coefficients,
            [zs, dzs, zb, dzb],
            &self.mix_dst,
            &self.mix,
            out_s,
            out_b,
        );
        let self_projection = coefficients.scale * coefficients.scale * (ns + 1) as f64 / 2.0;
        rail_modal_forces(
            out_q,
            &self.modal_stiffness,
            q,
            &self.mix,
            &self.mix_dst,
            [self_projection, coefficients.scale],
        );
    }

    pub(super) fn check_state_len(&self, name: &str, x: &[f64]) -> Result<(), InputError> {
        if x.len() == self.dofs() {
            Ok(())
        } else {
            Err(InputError::new(
                format!("track state slice {name} length"),
                x.len(),
                format!("must equal the track DOF count {}", self.dofs()),
            ))
        }
    }

    /// Free rail modal stiffnesses `omega_k^2` \[1/s^2\].
    pub(super) fn modal_stiffness(&self) -> &[f64] {
        &self.modal_stiffness
    }
}

#[cfg(test)]
mod vector_kernel_tests {
    use super::*;

    fn values(n: usize, seed: u64) -> Vec<f64> {
        crate::simd::scattered_values(n, seed, 5)
    }

    /// The kernels of `internal_forces` (built also for AVX2, crate::simd) against the same
    /// formulas written per entry: equal to the bit, whichever version the processor runs.
    #[test]
    fn spring_kernels_are_the_scalar_formulas_bit_for_bit() {
        let (nm, ns) = (61, 71);
        let (q, dq) = (values(nm, 1), values(nm, 2));
        let (zs, dzs, zb, dzb) = (values(ns, 3), values(ns, 4), values(ns, 5), values(ns, 6));
        let [kp, cp] = [6.5e7, 7.5e4];
        let mut mix = vec![Complex64::new(f64::NAN, f64::NAN); ns];
        fill_pad_mix(&mut mix, &q, &dq, &zs, &dzs, [kp, cp]);
        for i in 0..ns {
            let re = if i < nm { kp * q[i] + cp * dq[i] } else { 0.0 };
            let im = kp * zs[i] + cp * dzs[i];
            assert_eq!(
                (mix[i].re.to_bits(), mix[i].im.to_bits()),
                (re.to_bits(), im.to_bits())
            );
        }
        let dst: Vec<Complex64> = values(ns, 7)
            .iter()
            .zip(values(ns, 8))
            .map(|(&a, b)| Complex64::new(a, b))
            .collect();
        let c = SpringCoefficients {
            pad: [kp, cp],
            ballast: [1.2e8, 5.9e4],
            subgrade: [6.5e7, 3.1e4],
            shear: [7.8e7 / 683.0, 8.0e4 / 683.0],
            inv_mass: [1.0 / 125.5, 1.0 / 683.0],
            scale: 0.0625,
        };
        let (mut out_s, mut out_b) = (vec![0.0; ns], vec![0.0; ns]);
        sleeper_ballast_forces(
            &c,
            [&zs, &dzs, &zb, &dzb],
            &dst,
            &mix,
            &mut out_s,
            &mut out_b,
        );
        let at = |x: &[f64], i: isize| {
            if (0..ns as isize).contains(&i) {
                x[i as usize]
            } else {
                0.0
            }
        };
        for i in 0..ns {
            let f_rs = c.scale * dst[i].re - mix[i].im;
            let f_sb = c.ballast[0] * (zs[i] - zb[i]) + c.ballast[1] * (dzs[i] - dzb[i]);
            let f_bf = c.subgrade[0] * zb[i] + c.subgrade[1] * dzb[i];
            let j = i as isize;
            let shear = c.shear[0] * (2.0 * zb[i] - at(&zb, j - 1) - at(&zb, j + 1))
                + c.shear[1] * (2.0 * dzb[i] - at(&dzb, j - 1) - at(&dzb, j + 1));
            let b = (f_sb - f_bf) * c.inv_mass[1] - shear;
            assert_eq!(
                out_s[i].to_bits(),
                ((f_rs - f_sb) * c.inv_mass[0]).to_bits(),
                "s {i}"
            );
            assert_eq!(
                out_b[i].to_bits(),
                b.to_bits(),
                "b {i} ({})",
                crate::simd::active_level()
            );
        }
        let w2 = values(nm, 9);
        let mut out_q = vec![0.0; nm];
        rail_modal_forces(&mut out_q, &w2, &q, &mix, &dst, [2.3, c.scale]);
        for k in 0..nm {
            let e = -w2[k] * q[k] - (2.3 * mix[k].re - c.scale * dst[k].im);
            assert_eq!(out_q[k].to_bits(), e.to_bits(), "q {k}");
        }
    }
}
