//! The [`Zhai`] integrator and the [`SecondOrderSystem`] trait it integrates.

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Parameters of Zhai's method after the first step (Zhai 1996 recommends 1/2 for both).
const PSI: f64 = 0.5;
/// See [`PSI`].
const PHI: f64 = 0.5;

/// A model written as `u'' = a(t, u, u')`: everything the integrator needs to know about it.
pub trait SecondOrderSystem {
    /// Error the model may raise while evaluating its accelerations (use
    /// [`std::convert::Infallible`] if it cannot fail).
    type Error: std::error::Error + Send + Sync + 'static;

    /// Number of degrees of freedom (length of `u`, `v` and `a`).
    fn dofs(&self) -> usize;

    /// Write the accelerations at time `t` \[s\], displacements `u` and velocities `v` into `a`.
    /// All three slices have length [`dofs`](Self::dofs).
    fn accelerations(
        &mut self,
        t: f64,
        u: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), Self::Error>;

    /// Human-readable name of DOF `index`, used in error messages (e.g. `wheelset[2].z`).
    fn dof_name(&self, index: usize) -> String {
        format!("dof {index}")
    }
}

/// Why a step failed.
#[derive(Debug, thiserror::Error)]
pub enum StepError<E: std::error::Error + Send + Sync + 'static> {
    /// The model refused to evaluate its accelerations.
    #[error("model evaluation failed at t = {time_s} s")]
    Model {
        /// Time of the failed evaluation \[s\].
        time_s: f64,
        /// The model's error.
        #[source]
        source: E,
    },
    /// A displacement, velocity or acceleration became NaN or infinite (the step is too large for
    /// the model, or the model diverged physically).
    #[error(
        "state turned non-finite at t = {time_s} s: {quantity} of {dof_name} (DOF index {dof}) = {value}"
    )]
    NonFinite {
        /// Time at which the non-finite value appeared \[s\].
        time_s: f64,
        /// Index of the first offending DOF.
        dof: usize,
        /// Name of that DOF ([`SecondOrderSystem::dof_name`]).
        dof_name: String,
        /// `displacement`, `velocity` or `acceleration`.
        quantity: &'static str,
        /// The offending value.
        value: f64,
    },
    /// Initial state or step size are unusable.
    #[error(transparent)]
    Input(#[from] InputError),
}

/// Zhai's explicit two-step integrator with a constant step; owns the state of one system.
///
/// The state (`t`, `u`, `v`, `a`, `a-`, first-step flag) is serde-serialisable so that an FMU can
/// save and restore it (FMI get/set FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Zhai {
    dt: f64,
    t: f64,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    a_prev: Vec<f64>,
    /// True until the first step is taken: that step uses `psi = phi = 0`.
    first_step: bool,
    steps: u64,
}

impl Zhai {
    /// Start at time `t0` \[s\] from `u0`, `v0`, with constant step `dt` \[s\]; evaluates the initial
    /// accelerations. Fails on a non-positive step, wrong lengths or a non-finite initial state.
    pub fn new<S: SecondOrderSystem>(
        system: &mut S,
        dt: f64,
        t0: f64,
        u0: &[f64],
        v0: &[f64],
    ) -> Result<Self, StepError<S::Error>> {
        InputError::check_positive("step_s", dt)?;
        let n = system.dofs();
        let mut me = Self {
            dt,
            t: t0,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            a_prev: vec![0.0; n],
            first_step: true,
            steps: 0,
        };
        me.restart(system, t0, u0, v0)?;
        Ok(me)
    }

    /// Reset to a new state (e.g. after an event or an FMU input jump): the next step is a first
    /// step again (`psi = phi = 0`), since the old `a-` does not belong to the new state.
    pub(crate) fn restart<S: SecondOrderSystem>(
        &mut self,
        system: &mut S,
        t: f64,
        u: &[f64],
        v: &[f64],
    ) -> Result<(), StepError<S::Error>> {
        let n = self.u.len();
        for (field, len) in [("initial u", u.len()), ("initial v", v.len())] {
            if len != n {
                return Err(
                    InputError::new(field, len, format!("length must equal dofs = {n}")).into(),
                );
            }
        }
        if !t.is_finite() {
            return Err(InputError::new("start time", t, "must be finite").into());
        }
        self.t = t;
        self.u.copy_from_slice(u);
        self.v.copy_from_slice(v);
        system
            .accelerations(t, &self.u, &self.v, &mut self.a)
            .map_err(|source| StepError::Model { time_s: t, source })?;
        self.a_prev.copy_from_slice(&self.a);
        self.first_step = true;
        self.check_finite(system)
    }

    /// Advance one step `dt` in place (no allocation).
    ///
    /// `u+ = u + v dt + (1/2 + psi) a dt^2 - psi a- dt^2`, `v+ = v + (1 + phi) a dt - phi a- dt`,
    /// `a+ = accelerations(t + dt, u+, v+)`; `psi = phi = 1/2`, or 0 on the first step.
    pub fn step<S: SecondOrderSystem>(
        &mut self,
        system: &mut S,
    ) -> Result<(), StepError<S::Error>> {
        let (psi, phi) = if self.first_step {
            (0.0, 0.0)
        } else {
            (PSI, PHI)
        };
        let dt = self.dt;
        let (ca, cap) = ((0.5 + psi) * dt * dt, psi * dt * dt);
        let (cv, cvp) = ((1.0 + phi) * dt, phi * dt);
        advance_state(
            &mut self.u,
            &mut self.v,
            &self.a,
            &self.a_prev,
            [dt, ca, cap, cv, cvp],
        );
        // The current a becomes a-; the old a- buffer receives a+.
        std::mem::swap(&mut self.a, &mut self.a_prev);
        let t_next = self.t + dt;
        system
            .accelerations(t_next, &self.u, &self.v, &mut self.a)
            .map_err(|source| StepError::Model {
                time_s: t_next,
                source,
            })?;
        self.t = t_next;
        self.steps += 1;
        self.first_step = false;
        self.check_finite(system)
    }

    /// Re-evaluate the current acceleration `a` at the current state, keeping `a-`: for a model
    /// whose external inputs changed at this instant (a co-simulation communication point), so the
    /// two-step formula goes on as in a monolithic run.
    pub(crate) fn refresh_accelerations<S: SecondOrderSystem>(
        &mut self,
        system: &mut S,
    ) -> Result<(), StepError<S::Error>> {
        system
            .accelerations(self.t, &self.u, &self.v, &mut self.a)
            .map_err(|source| StepError::Model {
                time_s: self.t,
                source,
            })?;
        if self.first_step {
            self.a_prev.copy_from_slice(&self.a);
        }
        self.check_finite(system)
    }

    /// Let the model update the current acceleration in place, `update(system, u, v, a)`, keeping `a-`:
    /// a cheaper [`refresh_accelerations`](Self::refresh_accelerations) for a model that knows
    /// which part of `a` its changed inputs touch. The result is checked for finiteness.
    pub(crate) fn update_accelerations<S: SecondOrderSystem>(
        &mut self,
        system: &mut S,
        update: impl FnOnce(&mut S, &[f64], &[f64], &mut [f64]),
    ) -> Result<(), StepError<S::Error>> {
        update(system, &self.u, &self.v, &mut self.a);
        if self.first_step {
            self.a_prev.copy_from_slice(&self.a);
        }
        self.check_finite(system)
    }

    /// Change the step size. The old `a-` belongs to another step, so the next step is a first
    /// step again (`psi = phi = 0`); the current acceleration is re-evaluated.
    pub(crate) fn set_step_size<S: SecondOrderSystem>(
        &mut self,
        system: &mut S,
        dt: f64,
    ) -> Result<(), StepError<S::Error>> {
        InputError::check_positive("step_s", dt)?;
        self.dt = dt;
        self.first_step = true;
        self.refresh_accelerations(system)
    }

    /// Set the clock to `t` \[s\] without touching the state: to land exactly on a communication
    /// point after sub-steps whose sum differs from it by rounding only.
    pub(crate) fn set_time(&mut self, t: f64) {
        self.t = t;
    }

    /// Step until the time reaches `t_end` [s] (within half a step); returns the steps taken.
    pub fn run_until<S: SecondOrderSystem>(
        &mut self,
        system: &mut S,
        t_end: f64,
    ) -> Result<u64, StepError<S::Error>> {
        let start = self.steps;
        while self.t + 0.5 * self.dt < t_end {
            self.step(system)?;
        }
        Ok(self.steps - start)
    }

    /// Find the first non-finite entry of u, v, a; a cheap vectorised test first.
    fn check_finite<S: SecondOrderSystem>(&self, system: &S) -> Result<(), StepError<S::Error>> {
        if maybe_all_finite(&self.u, &self.v, &self.a) {
            return Ok(());
        }
        for (quantity, values) in [
            ("displacement", &self.u),
            ("velocity", &self.v),
            ("acceleration", &self.a),
        ] {
            if let Some(dof) = values.iter().position(|x| !x.is_finite()) {
                return Err(StepError::NonFinite {
                    time_s: self.t,
                    dof,
                    dof_name: system.dof_name(dof),
                    quantity,
                    value: values[dof],
                });
            }
        }
        Ok(())
    }

    /// Current time \[s\].
    pub fn time(&self) -> f64 {
        self.t
    }
    /// Step size \[s\].
    pub(crate) fn step_size(&self) -> f64 {
        self.dt
    }
    /// Steps taken since construction.
    pub fn steps_taken(&self) -> u64 {
        self.steps
    }
    /// Whether the next step is a first step (`psi = phi = 0`).
    pub fn is_first_step(&self) -> bool {
        self.first_step
    }
    /// Displacements at the current time.
    pub fn u(&self) -> &[f64] {
        &self.u
    }
    /// Velocities at the current time.
    pub fn v(&self) -> &[f64] {
        &self.v
    }
    /// Accelerations at the current time (from the model at the current `u`, `v`).
    pub fn a(&self) -> &[f64] {
        &self.a
    }
    /// The state vectors `[u, v, a, a-]` for a change of coordinates of the system (e.g. a track
    /// window that advances): apply the same linear map to all four, then
    /// [`refresh_accelerations`](Self::refresh_accelerations) so that `a` is the model's at the
    /// new state; the two-step history `a-` goes on in the new coordinates.
    pub(crate) fn state_mut(&mut self) -> [&mut [f64]; 4] {
        [&mut self.u, &mut self.v, &mut self.a, &mut self.a_prev]
    }
    /// Accelerations of the previous step (`a-`).
    pub(crate) fn a_prev(&self) -> &[f64] {
        &self.a_prev
    }
}

/// Zhai's update of the displacements and velocities from the accelerations of this step (`a`)
/// and the last (`a_prev`), with `c = [dt, (1/2 + psi) dt^2, psi dt^2, (1 + phi) dt, phi dt]`:
/// `u += v dt + c1 a - c2 a_prev`, `v += c3 a - c4 a_prev` (docs/model.md section 8).
///
/// Compiled also for AVX2 and chosen at run time ([`crate::simd`]); each entry is the same
/// sequence of roundings in every version.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn advance_state(u: &mut [f64], v: &mut [f64], a: &[f64], a_prev: &[f64], c: [f64; 5]) {
    let [dt, ca, cap, cv, cvp] = c;
    let n = u.len().min(v.len()).min(a.len()).min(a_prev.len());
    let (u, v, a, a_prev) = (&mut u[..n], &mut v[..n], &a[..n], &a_prev[..n]);
    for i in 0..n {
        u[i] += v[i] * dt + ca * a[i] - cap * a_prev[i];
        v[i] += cv * a[i] - cvp * a_prev[i];
    }
}

/// Whether every entry of `u`, `v` and `a` is finite, or possibly not: a sum with an infinite
/// or NaN term is infinite or NaN, so a finite sum proves every term finite; a non-finite sum of
/// finite terms (an overflow, above 1e308) only sends the caller to its entry-by-entry search,
/// which then finds nothing. One addition per entry, into eight independent partial sums (the
/// loop vectorises and its chain is one addition per eight entries of the three). Compiled also
/// for AVX2 ([`crate::simd`]): the same partial sums in the same order.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn maybe_all_finite(u: &[f64], v: &[f64], a: &[f64]) -> bool {
    let mut acc = [0.0f64; 8];
    let mut tail = 0.0;
    for x in [u, v, a] {
        let chunks = x.chunks_exact(8);
        tail += chunks.remainder().iter().sum::<f64>();
        for c in chunks {
            for j in 0..8 {
                acc[j] += c[j];
            }
        }
    }
    (acc.iter().sum::<f64>() + tail).is_finite()
}

#[cfg(test)]
mod vector_kernel_tests {
    use super::*;

    fn values(n: usize, seed: u64) -> Vec<f64> {
        crate::simd::scattered_values(n, seed, 6)
    }

    #[test]
    fn advance_state_is_the_scalar_update_bit_for_bit() {
        // Reference: the update written out per entry, in the order of docs/model.md section 8.
        let n = 251;
        let (u0, v0, a, ap) = (values(n, 1), values(n, 2), values(n, 3), values(n, 4));
        let dt = 2e-5;
        let c = [dt, dt * dt, 0.5 * dt * dt, 1.5 * dt, 0.5 * dt];
        let (mut u, mut v) = (u0.clone(), v0.clone());
        advance_state(&mut u, &mut v, &a, &ap, c);
        for i in 0..n {
            let ue = u0[i] + (v0[i] * c[0] + c[1] * a[i] - c[2] * ap[i]);
            let ve = v0[i] + (c[3] * a[i] - c[4] * ap[i]);
            assert_eq!(
                u[i].to_bits(),
                ue.to_bits(),
                "u[{i}] ({})",
                crate::simd::active_level()
            );
            assert_eq!(v[i].to_bits(), ve.to_bits(), "v[{i}]");
        }
    }

    #[test]
    fn finiteness_check_sees_one_bad_entry_anywhere() {
        let n = 251;
        let (u, v, a) = (values(n, 5), values(n, 6), values(n, 7));
        assert!(maybe_all_finite(&u, &v, &a));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in [0, 7, 8, 249, 250] {
                let mut x = a.clone();
                x[i] = bad;
                assert!(!maybe_all_finite(&u, &v, &x), "{bad} at a[{i}]");
                assert!(!maybe_all_finite(&x, &v, &a), "{bad} at u[{i}]");
            }
        }
    }
}
