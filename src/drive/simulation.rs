//! Time stepping of one drive unit on its own, with the gear motion given as inputs: the model
//! inside the GearTransmission FMU.
//!
//! Between two communication points the inputs are extrapolated linearly from their values and
//! rates at the last communication point ([`DriveInputs::extrapolated`]): the gear angle advances
//! with the gear speed and the centres with their velocities, while the motor torque is held. The
//! single DOF `theta_p` is integrated with Zhai's method ([`crate::integrate::Zhai`]) in sub-steps
//! of at most the internal step, so that the FMU lands exactly on `t + h`.

use std::cell::Cell;

use serde::{Deserialize, Serialize};

use super::mesh::MeshState;
use super::unit::{DriveInputs, DriveUnit, InputRates, MeshStiffness};
use crate::InputError;
use crate::integrate::{SecondOrderSystem, StepError, Zhai};

/// The equation of motion of the rotor-pinion with the inputs of the current communication step.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct PinionEquation<K> {
    unit: DriveUnit<K>,
    /// Inputs at the last communication point.
    inputs: DriveInputs,
    /// Time of the last communication point (s).
    inputs_time_s: f64,
    /// Derivatives of the inputs at the last communication point, if the master gave any.
    #[serde(default)]
    rates: InputRates,
    /// The last mesh computed, with the time and pinion state it is of (their bits): the
    /// acceleration at the end of a sub-step and the output recorded there are the same mesh.
    /// Forgotten with the inputs; not part of the state (a restored copy computes it again, to
    /// the same bits).
    #[serde(skip)]
    last: Cell<Option<([u64; 3], MeshState)>>,
}

impl<K: MeshStiffness> PinionEquation<K> {
    fn mesh_at(&self, t: f64, theta_p: f64, omega_p: f64) -> MeshState {
        let key = [t.to_bits(), theta_p.to_bits(), omega_p.to_bits()];
        if let Some((at, mesh)) = self.last.get()
            && at == key
        {
            return mesh;
        }
        let inputs = self
            .inputs
            .extrapolated_with(&self.rates, t - self.inputs_time_s);
        let mesh = self.unit.mesh(theta_p, omega_p, &inputs);
        self.last.set(Some((key, mesh)));
        mesh
    }
}

impl<K: MeshStiffness> SecondOrderSystem for PinionEquation<K> {
    type Error = std::convert::Infallible;

    fn dofs(&self) -> usize {
        1
    }

    fn accelerations(
        &mut self,
        t: f64,
        u: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), Self::Error> {
        let mesh = self.mesh_at(t, u[0], v[0]);
        a[0] = self
            .unit
            .pinion_acceleration(self.inputs.motor_torque_nm, &mesh);
        Ok(())
    }

    fn dof_name(&self, _index: usize) -> String {
        "pinion_angle".to_string()
    }
}

/// Relative difference below which a new sub-step counts as the previous one (rounding of the
/// master's communication points, about 1e-12 relative at t ~ 1 s and h ~ 1e-4 s; the position
/// error it leaves, at most this fraction of a sub-step of motion, is held by the mesh spring).
pub(crate) const SAME_STEP_REL: f64 = 1e-9;

/// Why a drive step failed.
#[derive(Debug, thiserror::Error)]
pub enum DriveStepError {
    /// The step size or state was refused.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The pinion state turned non-finite.
    #[error("drive integration failed: {0}")]
    Integration(String),
}

impl From<StepError<std::convert::Infallible>> for DriveStepError {
    fn from(e: StepError<std::convert::Infallible>) -> Self {
        match e {
            StepError::Input(i) => Self::Input(i),
            other => Self::Integration(other.to_string()),
        }
    }
}

/// One drive unit integrated in time with prescribed gear motion.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DriveSimulation<K> {
    equation: PinionEquation<K>,
    integrator: Zhai,
    max_step_s: f64,
}

impl<K: MeshStiffness> DriveSimulation<K> {
    /// Start at `t0` with `inputs`, the pinion at its static angle
    /// ([`DriveUnit::static_pinion_angle`]) and turning at the kinematic speed
    /// `omega_p = (r_b2 / r_b1) omega_g`; internal steps of at most `max_step_s`.
    pub fn new(
        unit: DriveUnit<K>,
        inputs: DriveInputs,
        t0: f64,
        max_step_s: f64,
    ) -> Result<Self, DriveStepError> {
        InputError::check_positive("drive.internal_step_s", max_step_s)?;
        let theta0 = unit.static_pinion_angle(&inputs);
        let omega0 = unit.ratio() * inputs.gear_speed_rad_s;
        let mut equation = PinionEquation {
            unit,
            inputs,
            inputs_time_s: t0,
            rates: InputRates::default(),
            last: Cell::new(None),
        };
        let integrator = Zhai::new(&mut equation, max_step_s, t0, &[theta0], &[omega0])?;
        Ok(Self {
            equation,
            integrator,
            max_step_s,
        })
    }

    /// The drive unit.
    pub fn unit(&self) -> &DriveUnit<K> {
        &self.equation.unit
    }

    /// Current time (s).
    pub fn time_s(&self) -> f64 {
        self.integrator.time()
    }

    /// Pinion angle (rad) and speed (rad/s).
    pub fn pinion(&self) -> (f64, f64) {
        (self.integrator.u()[0], self.integrator.v()[0])
    }

    /// The inputs of the current communication step.
    pub fn inputs(&self) -> &DriveInputs {
        &self.equation.inputs
    }

    /// The mesh at the current time and state, with the inputs extrapolated to now.
    pub fn mesh(&self) -> MeshState {
        let (theta, omega) = self.pinion();
        self.equation.mesh_at(self.time_s(), theta, omega)
    }

    /// New inputs at the current time (a communication point). The current acceleration is
    /// re-evaluated with them; the previous one is kept for the two-step formula, as the
    /// monolithic solver does.
    pub fn set_inputs(&mut self, inputs: DriveInputs) -> Result<(), DriveStepError> {
        self.set_inputs_with_rates(inputs, InputRates::default())
    }

    /// [`DriveSimulation::set_inputs`] with the inputs' derivatives: inside the next step the
    /// inputs follow [`DriveInputs::extrapolated_with`].
    pub(crate) fn set_inputs_with_rates(
        &mut self,
        inputs: DriveInputs,
        rates: InputRates,
    ) -> Result<(), DriveStepError> {
        self.equation.rates = rates;
        self.equation.inputs = inputs;
        self.equation.inputs_time_s = self.time_s();
        self.equation.last.set(None);
        self.integrator.refresh_accelerations(&mut self.equation)?;
        Ok(())
    }

    /// Advance by `h` seconds exactly, in `ceil(h / max_step)` equal sub-steps. A sub-step that
    /// differs from the previous one restarts the two-step method (its `a-` belongs to another
    /// step size); one that differs by rounding only (relative [`SAME_STEP_REL`], as when a master
    /// computes `h = t_{n+1} - t_n` from `t_n = n dt`) keeps the previous one, the clock still
    /// landing exactly on `t + h`.
    pub fn advance(&mut self, h: f64) -> Result<(), DriveStepError> {
        self.advance_observed(h, |_| {})
    }

    /// [`DriveSimulation::advance`], calling `on_substep` after each sub-step (the clock already
    /// exactly on `t + h` after the last).
    pub(crate) fn advance_observed(
        &mut self,
        h: f64,
        mut on_substep: impl FnMut(&Self),
    ) -> Result<(), DriveStepError> {
        InputError::check_positive("communication step h", h)?;
        // A step longer than a whole number of internal steps by rounding only (relative
        // SAME_STEP_REL: a master's h = t_{n+1} - t_n is off by an ulp of t, 1e-11 of 2e-5 s
        // past t = 1 s) takes that number of sub-steps, not one more.
        let n = (h / self.max_step_s * (1.0 - SAME_STEP_REL))
            .ceil()
            .max(1.0);
        let dt = h / n;
        let t_end = self.time_s() + h;
        if (dt - self.integrator.step_size()).abs() > SAME_STEP_REL * dt {
            self.integrator.set_step_size(&mut self.equation, dt)?;
        }
        let n = n as u64;
        for i in 0..n {
            self.integrator.step(&mut self.equation)?;
            if i + 1 == n {
                // Land exactly on t + h despite rounding in the sum of sub-steps.
                self.integrator.set_time(t_end);
            }
            on_substep(self);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drive::{ConstantStiffness, DriveParams};

    fn unit(k: f64) -> DriveUnit<ConstantStiffness> {
        let a = 20f64.to_radians();
        let rb1 = 0.5 * 0.010 * 23.0 * a.cos();
        let rb2 = 0.5 * 0.010 * 120.0 * a.cos();
        DriveUnit::new(DriveParams::default(), ConstantStiffness(k), rb1, rb2, a).unwrap()
    }

    #[test]
    fn the_mesh_is_that_of_the_current_inputs_and_state() {
        // The equation keeps its last mesh for the output read at the same state; new inputs at
        // the same time and state must not be answered from it.
        let inputs = DriveInputs {
            motor_torque_nm: 2_000.0,
            gear_speed_rad_s: 44.4,
            ..Default::default()
        };
        let u = unit(1.5e9);
        let mut sim = DriveSimulation::new(u.clone(), inputs, 0.0, 1e-5).unwrap();
        sim.advance(1e-4).unwrap();
        let (theta, omega) = sim.pinion();
        let at = |inputs: &DriveInputs, t: f64| {
            u.mesh(
                theta,
                omega,
                &inputs.extrapolated_with(&InputRates::default(), t),
            )
        };
        assert_eq!(sim.mesh(), at(&inputs, 1e-4));
        let moved = DriveInputs {
            gear_angle_rad: 44.4 * 1e-4 + 2e-6,
            gear_center_z_m: 1e-5,
            ..inputs
        };
        sim.set_inputs(moved).unwrap();
        assert_eq!(sim.mesh(), at(&moved, 0.0));
        assert_ne!(sim.mesh().force_n, at(&inputs, 1e-4).force_n);
    }

    #[test]
    fn steady_rolling_with_torque_stays_in_static_balance() {
        // Constant gear speed and constant torque, started at the static angle and kinematic speed:
        // the exact solution is steady rolling with r_b1 F = T_m; the integrator must keep it.
        let inputs = DriveInputs {
            motor_torque_nm: 2_000.0,
            gear_speed_rad_s: 44.4,
            ..Default::default()
        };
        let mut sim = DriveSimulation::new(unit(1.5e9), inputs, 0.0, 1e-5).unwrap();
        for _ in 0..100 {
            sim.advance(1e-3).unwrap();
        }
        assert!((sim.time_s() - 0.1).abs() < 1e-15);
        let (rb1, _) = sim.unit().base_radii_m();
        let torque = rb1 * sim.mesh().force_n;
        assert!((torque - 2_000.0).abs() < 1e-3 * 2_000.0, "{torque}");
        let (_, omega) = sim.pinion();
        assert!((omega - 44.4 * sim.unit().ratio()).abs() < 1e-6 * omega);
    }

    #[test]
    fn free_rotor_oscillation_has_the_torsional_frequency() {
        // Gear held still, no torque, no backlash, no damping: the rotor oscillates about the
        // static angle at omega = r_b1 sqrt(k / I_r) (single-DOF torsional mode).
        let params = DriveParams {
            backlash_m: 0.0,
            mesh_damping_ratio: 0.0,
            ..Default::default()
        };
        let a = 20f64.to_radians();
        let (rb1, rb2) = (0.5 * 0.010 * 23.0 * a.cos(), 0.5 * 0.010 * 120.0 * a.cos());
        let k = 1.5e9;
        let unit = DriveUnit::new(params, ConstantStiffness(k), rb1, rb2, a).unwrap();
        let omega = rb1 * (k / 12.0).sqrt();
        let inputs = DriveInputs {
            motor_torque_nm: 1_000.0,
            ..Default::default()
        };
        let mut sim = DriveSimulation::new(unit, inputs, 0.0, 1e-6).unwrap();
        // Drop the torque: oscillation about zero with amplitude theta0.
        let theta0 = sim.pinion().0;
        sim.set_inputs(DriveInputs::default()).unwrap();
        let period = std::f64::consts::TAU / omega;
        let mut t = 0.0;
        let mut worst: f64 = 0.0;
        while t < 3.0 * period {
            sim.advance(1e-5).unwrap();
            t += 1e-5;
            let expected = theta0 * (omega * sim.time_s()).cos();
            worst = worst.max((sim.pinion().0 - expected).abs());
        }
        assert!(worst < 1e-3 * theta0.abs(), "worst {worst:e} of {theta0:e}");
    }

    #[test]
    fn steps_that_differ_by_rounding_keep_the_two_step_method_going() {
        let mut sim = DriveSimulation::new(unit(1.5e9), DriveInputs::default(), 0.0, 2e-5).unwrap();
        sim.advance(1e-4).unwrap();
        let dt = sim.integrator.step_size();
        // h as a master computes it from t_n = n dt: off by an ulp of t.
        let h = 3.0 * 1e-4 - 2.0 * 1e-4;
        assert_ne!(h, 1e-4);
        sim.advance(h).unwrap();
        assert_eq!(sim.integrator.step_size(), dt);
        assert_ne!(h / 5.0, dt, "the rounding shows in the sub-step");
        sim.advance(1.5e-4).unwrap();
        assert_ne!(
            sim.integrator.step_size(),
            dt,
            "a real change of step is taken"
        );
    }

    #[test]
    fn a_step_of_one_internal_step_past_one_second_takes_one_sub_step() {
        // Past t = 1 s the ulp of t (2.2e-16) is 1.1e-11 of a 2e-5 s step: a master's
        // h = t_{n+1} - t_n may exceed the internal step by that much, which must not split the
        // step in two (it used to, restarting the two-step method at every such step).
        let dt = 2e-5;
        let mut sim = DriveSimulation::new(unit(1.5e9), DriveInputs::default(), 1.0, dt).unwrap();
        let (t0, t1) = (50_000.0 * dt, 50_001.0 * dt);
        let h = t1 - t0;
        assert!(h > dt, "{h:e} is rounded up past {dt:e}");
        sim.advance(dt).unwrap();
        let before = sim.integrator.steps_taken();
        sim.advance(h).unwrap();
        assert_eq!(sim.integrator.steps_taken(), before + 1);
    }

    #[test]
    fn advance_lands_exactly_and_refuses_bad_steps() {
        let mut sim =
            DriveSimulation::new(unit(1.5e9), DriveInputs::default(), 0.25, 1e-5).unwrap();
        sim.advance(3.3e-5).unwrap();
        assert_eq!(sim.time_s(), 0.25 + 3.3e-5);
        assert!(sim.advance(0.0).is_err());
        assert!(sim.advance(f64::NAN).is_err());
        assert!(DriveSimulation::new(unit(1.5e9), DriveInputs::default(), 0.0, -1.0).is_err());
    }
}
