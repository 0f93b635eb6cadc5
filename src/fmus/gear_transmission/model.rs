//! `GearTransmission`: one traction drive unit (rotor + pinion, the mesh with the cracked-tooth
//! TVMS, backlash and damping) as an FMI 2.0 Co-Simulation model (`docs/model.md` sections 4 and 9).
//!
//! The model wraps [`DriveSimulation`] over the [`TvmsTable`] of [`crate::gear`] and knows nothing
//! of C: the export layer of [`crate::fmi`] turns it into an FMU. Variables are SI (m, rad, Pa,
//! kg.m2); the parameters are stored in the library's own structs
//! ([`GearTransmissionParams`]: [`crate::gear::GearPairParams`], [`crate::gear::CrackParams`],
//! [`crate::drive::DriveParams`], which use mm and deg) and converted on get/set by the table of
//! [`super::parameters`], so the defaults are exactly the reference drive of the library.
//!
//! # Inputs, outputs and their time behaviour
//!
//! - Inputs are the [`DriveInputs`] (x forward, z up; gear angle positive rolling forward).
//!   Inside a communication step they are extrapolated linearly from the values at its start
//!   (angles and centre positions advance with their speeds, the torque is held). At the end of a
//!   step the extrapolated values become the *current inputs* until the master sets new ones;
//!   fmi2GetReal on an input returns the value the master set.
//! - Outputs are computed from the current pinion state and the current inputs (direct
//!   feedthrough of the gear and centre motions into the mesh force: see the ModelStructure).
//! - Derivatives (docs/cosimulation.md): a master may set input derivatives of orders 1 and 2
//!   (canInterpolateInputs); inside the next step each input then follows
//!   `x + x' tau + x'' tau^2 / 2` (a position without a first derivative advances with its
//!   velocity input). Output derivatives (maxOutputDerivativeOrder = 8) are those, at the end of
//!   the last step, of the polynomial through the outputs at its internal sub-steps.
//!
//! # Start rule
//!
//! The pinion starts at the *first fmi2DoStep*, not at the end of initialisation: it is seated at
//! the static angle ([`crate::drive::DriveUnit::static_pinion_angle`], the mesh carrying the motor
//! torque with the mean stiffness) and the kinematic speed `omega_p = (r_b2 / r_b1) omega_g` of the
//! inputs present at that moment. A master that sets its inputs only after initialisation (or
//! starts its connections at zero, as fmpy's `simulate_ssp` does) thus gets the trajectory of a
//! master that set them before, without a backlash impact. Steps whose inputs are all exactly zero
//! (no master connected yet) leave the drive idle and unloaded; it is seated at the first step with
//! non-zero inputs. Until then the outputs report this seated state for the current inputs, and so
//! they do in Initialization Mode: the first output read there builds the TVMS table and the drive
//! unit from the parameters set so far ([`FmuModel::update_initial_outputs`]; a later parameter
//! change rebuilds it), so a master that reads the outputs before fmi2ExitInitializationMode gets
//! exactly the values it reads after it (the start of every locogear run).

use serde::{Deserialize, Serialize};

use super::parameters::{GearTransmissionParams, PARAMETERS, to_fmu};
use super::variables::*;
use crate::InputError;
use crate::drive::{
    DriveInputs, DriveSimulation, DriveStepError, DriveUnit, InputRates, MeshState,
};
use crate::fmi::derivatives::SubstepHistory;
use crate::fmi::model::{FmuModel, LogKind, ModelError, ModelInfo, ModelLog, each};
use crate::fmi::parameter;
use crate::fmi::variables::Variable;
use crate::gear::{PairGeometry, TvmsTable};

/// Where the instance is in its life.
#[derive(Debug, Clone, Serialize, Deserialize)]
enum Stage {
    /// Parameters may change; no table yet.
    Configuring,
    /// Initialization Mode after a master read an output: the drive unit built from the
    /// parameters so far (the outputs report its seated state for the current inputs). A
    /// parameter set afterwards drops it; fmi2ExitInitializationMode keeps it.
    Initializing(Box<DriveUnit<TvmsTable>>),
    /// Initialised: the drive unit exists, the pinion is not seated yet (first step pending).
    Ready {
        unit: Box<DriveUnit<TvmsTable>>,
        inputs_at_init: DriveInputs,
    },
    /// Stepping.
    Running(Box<DriveSimulation<TvmsTable>>),
}

/// The inputs are the value references `0..INPUTS`, in the order of [`DriveInputs::to_array`]
/// (checked by a test).
const INPUTS: usize = 11;

/// The GearTransmission model: parameters, inputs and the drive simulation.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearTransmission {
    /// The parameters (see [`super::parameters::PARAMETERS`]).
    params: GearTransmissionParams,
    /// Inputs as the master set them.
    inputs: DriveInputs,
    /// Inputs at the FMU time (set values, extrapolated over the steps since).
    current: DriveInputs,
    stage: Stage,
    /// The outputs at the internal sub-steps of the last step, for fmi2GetRealOutputDerivatives.
    #[serde(default)]
    history: SubstepHistory,
    /// Input derivatives for the next step (fmi2SetRealInputDerivatives).
    #[serde(default)]
    rates: InputRates,
    /// The outputs of the current state and inputs, once asked for (a cache: not serialised,
    /// cleared by every change of state or inputs).
    #[serde(skip)]
    outputs: std::cell::Cell<Option<[f64; 10]>>,
}

impl GearTransmission {
    /// The drive unit once initialised (None before the end of initialisation).
    pub fn unit(&self) -> Option<&DriveUnit<TvmsTable>> {
        match &self.stage {
            Stage::Configuring => None,
            Stage::Initializing(unit) | Stage::Ready { unit, .. } => Some(unit),
            Stage::Running(sim) => Some(sim.unit()),
        }
    }

    /// Pinion angle (rad) and speed (rad/s) now; before the first step (and in Initialization
    /// Mode once the outputs were asked for) the seated values for the current inputs (see the
    /// module docs); None before.
    pub fn pinion(&self) -> Option<(f64, f64)> {
        match &self.stage {
            Stage::Configuring => None,
            Stage::Initializing(unit) | Stage::Ready { unit, .. } => Some((
                unit.static_pinion_angle(&self.current),
                unit.ratio() * self.current.gear_speed_rad_s,
            )),
            Stage::Running(sim) => Some(sim.pinion()),
        }
    }

    /// The mesh now, from the pinion state and the current inputs.
    pub fn mesh(&self) -> Option<MeshState> {
        let (theta, omega) = self.pinion()?;
        Some(self.unit()?.mesh(theta, omega, &self.current))
    }

    /// All ten outputs in value-reference order (zeros while no drive unit is built).
    fn compute_outputs(&self) -> [f64; 10] {
        let (Some(unit), Some((theta, omega))) = (self.unit(), self.pinion()) else {
            return [0.0; 10];
        };
        let m = unit.mesh(theta, omega, &self.current);
        [
            m.gear_force_x_n,
            m.gear_force_z_n,
            m.gear_torque_nm,
            m.pinion_force_x_n,
            m.pinion_force_z_n,
            m.force_n,
            m.stiffness_n_m,
            m.dte_m,
            theta,
            omega,
        ]
    }

    /// Output `vr`: computed once per state and inputs (a master reads them one by one).
    fn output(&self, vr: u32) -> f64 {
        self.all_outputs()[(vr - VR_GEAR_FORCE_X) as usize]
    }

    /// The ten outputs, computed once per state and inputs.
    fn all_outputs(&self) -> [f64; 10] {
        self.outputs.get().unwrap_or_else(|| {
            let all = self.compute_outputs();
            self.outputs.set(Some(all));
            all
        })
    }

    /// Where in the ten outputs the `n` consecutive value references from `first` start, if
    /// they are all outputs.
    fn output_run(first: u32, n: usize) -> Option<usize> {
        let at = first.checked_sub(VR_GEAR_FORCE_X)? as usize;
        (at + n <= 10).then_some(at)
    }

    fn input_field(inputs: &mut DriveInputs, vr: u32) -> Option<&mut f64> {
        Some(match vr {
            VR_MOTOR_TORQUE => &mut inputs.motor_torque_nm,
            VR_GEAR_ANGLE => &mut inputs.gear_angle_rad,
            VR_GEAR_SPEED => &mut inputs.gear_speed_rad_s,
            VR_GEAR_CENTER_X => &mut inputs.gear_center_x_m,
            VR_GEAR_CENTER_Z => &mut inputs.gear_center_z_m,
            VR_GEAR_CENTER_VX => &mut inputs.gear_center_vx_m_s,
            VR_GEAR_CENTER_VZ => &mut inputs.gear_center_vz_m_s,
            VR_PINION_CENTER_X => &mut inputs.pinion_center_x_m,
            VR_PINION_CENTER_Z => &mut inputs.pinion_center_z_m,
            VR_PINION_CENTER_VX => &mut inputs.pinion_center_vx_m_s,
            VR_PINION_CENTER_VZ => &mut inputs.pinion_center_vz_m_s,
            _ => return None,
        })
    }

    /// Build the TVMS table and the drive unit from the parameters.
    fn build_unit(&self) -> Result<DriveUnit<TvmsTable>, InputError> {
        let (gear, crack, table) = self.params.library()?;
        self.params.drive.validate()?;
        let tvms = TvmsTable::build(&gear, &crack, &table)?;
        let g: &PairGeometry = tvms.geometry();
        let (rb1, rb2, alpha) = (
            g.pinion.base_radius_m,
            g.gear.base_radius_m,
            g.pressure_angle_rad,
        );
        DriveUnit::new(self.params.drive.clone(), tvms, rb1, rb2, alpha)
    }

    /// A parameter changed: a drive unit built in Initialization Mode no longer matches it.
    fn parameter_changed(&mut self) {
        if matches!(self.stage, Stage::Initializing(_)) {
            self.stage = Stage::Configuring;
        }
    }

    /// A library error renamed to the FMU parameter it comes from, with the FMU value and unit.
    fn fmu_error(&self, e: InputError) -> ModelError {
        parameter::rename_error(&PARAMETERS, &self.params, e)
    }
}

/// The documentation/index.html text of the FMU (what it computes, conventions, start rule).
const DOCUMENTATION: &str = include_str!("documentation.html");

/// Output derivatives (docs/cosimulation.md): the outputs at every internal sub-step of the last
/// communication step, and the derivatives at its end of the polynomial through them.
impl GearTransmission {
    /// Highest output derivative order: the polynomial through up to 9 sub-step values, exact at
    /// every sub-step for communication steps of up to 8 internal steps.
    pub(crate) const OUTPUT_DERIVATIVE_ORDER: u32 = 8;

    /// The ten outputs of `sim` now.
    fn outputs_of(sim: &DriveSimulation<TvmsTable>) -> [f64; 10] {
        let m = sim.mesh();
        let (theta, omega) = sim.pinion();
        [
            m.gear_force_x_n,
            m.gear_force_z_n,
            m.gear_torque_nm,
            m.pinion_force_x_n,
            m.pinion_force_z_n,
            m.force_n,
            m.stiffness_n_m,
            m.dte_m,
            theta,
            omega,
        ]
    }

    /// Advance `sim` by `h`, recording the outputs at the start and after every sub-step.
    fn advance_recording(
        history: &mut SubstepHistory,
        sim: &mut DriveSimulation<TvmsTable>,
        h: f64,
    ) -> Result<(), DriveStepError> {
        history.start(sim.time_s(), &Self::outputs_of(sim));
        sim.advance_observed(h, |s| history.push(s.time_s(), &Self::outputs_of(s)))
    }

    /// fmi2SetRealInputDerivatives: derivative `order` (1 or 2) of input `vr` for the next step.
    #[inline]
    fn set_input_rate(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        let i = vr as usize;
        if i >= self.rates.d.len() {
            return Err(ModelError::UnknownReference { kind: "Real", vr });
        }
        if !(1..=2).contains(&order) || !value.is_finite() {
            return Err(ModelError::Input(InputError::new(
                format!("derivative of order {order} of input {vr}"),
                value,
                "orders 1 and 2, finite values",
            )));
        }
        self.rates.d[i][order as usize - 1] = value;
        if order == 1 {
            self.rates.first_given |= 1 << i;
        }
        Ok(())
    }

    /// Derivative `order` of output `vr` at the current time (0 before the first step).
    fn output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        if !(VR_GEAR_FORCE_X..VR_GEAR_FORCE_X + 10).contains(&vr) {
            return Err(ModelError::UnknownReference { kind: "Real", vr });
        }
        Ok(self.history.derivative(
            (vr - VR_GEAR_FORCE_X) as usize,
            order as usize,
            Self::OUTPUT_DERIVATIVE_ORDER as usize,
        ))
    }
}

impl FmuModel for GearTransmission {
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = Self::OUTPUT_DERIVATIVE_ORDER;
    const CAN_INTERPOLATE_INPUTS: bool = true;

    fn set_real_input_derivative(
        &mut self,
        vr: u32,
        order: u32,
        value: f64,
    ) -> Result<(), ModelError> {
        self.set_input_rate(vr, order, value)
    }

    fn real_outputs_finite(&self) -> Option<bool> {
        // The Real outputs are exactly the ten values of `compute_outputs`.
        Some((VR_GEAR_FORCE_X..=VR_PINION_SPEED).all(|vr| self.output(vr).is_finite()))
    }

    fn get_real_output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        self.output_derivative(vr, order)
    }

    fn get_real_output_derivative_run(
        &self,
        first: u32,
        order: u32,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        match Self::output_run(first, out.len()) {
            Some(column) => {
                let top = Self::OUTPUT_DERIVATIVE_ORDER as usize;
                self.history
                    .derivative_run(column, order as usize, top, out);
            }
            None => each::get_real_output_derivative(self, first, order, out)?,
        }
        Ok(())
    }

    fn get_real_run(&self, first: u32, out: &mut [f64]) -> Result<(), ModelError> {
        let (at, n) = (first as usize, out.len());
        if let Some(outputs) = Self::output_run(first, n) {
            // The ten outputs, computed once per state and inputs.
            out.copy_from_slice(&self.all_outputs()[outputs..outputs + n]);
        } else if at + n <= INPUTS {
            out.copy_from_slice(&self.inputs.to_array()[at..at + n]);
        } else {
            each::get_real(self, first, out)?;
        }
        Ok(())
    }

    fn set_real_run(&mut self, first: u32, values: &[f64]) -> Result<(), ModelError> {
        let (at, n) = (first as usize, values.len());
        if at + n > INPUTS {
            return each::set_real(self, first, values);
        }
        // As `set_real` input by input: the set values and the current inputs take them.
        self.outputs.set(None);
        let mut inputs = self.inputs.to_array();
        inputs[at..at + n].copy_from_slice(values);
        self.inputs = DriveInputs::from_array(inputs);
        let mut current = self.current.to_array();
        current[at..at + n].copy_from_slice(values);
        self.current = DriveInputs::from_array(current);
        Ok(())
    }

    const MODEL_IDENTIFIER: &'static str = "GearTransmission";

    fn info() -> ModelInfo {
        ModelInfo {
            name: "GearTransmission",
            description: "One locomotive traction drive unit: rotor and pinion meshing with the axle gear, cracked-tooth TVMS, backlash and mesh damping",
            documentation_html: DOCUMENTATION,
            version: env!("CARGO_PKG_VERSION"),
            start_time_s: 0.0,
            stop_time_s: 1.0,
            // 1e-4 s (10 kHz output at the communication points, Nyquist 5 kHz): the mesh
            // (849 Hz at 100 km/h) and its harmonics up to the fifth are resolved; 1e-3 s, which
            // fmpy takes as its output interval, showed the mesh at 152 Hz (docs/model.md 11.5).
            step_size_s: 1e-4,
        }
    }

    fn variables() -> Vec<Variable> {
        let mut v = inputs();
        v.extend(outputs());
        v.extend(super::parameters::variables());
        v
    }

    fn new() -> Self {
        Self {
            params: GearTransmissionParams::default(),
            inputs: DriveInputs::default(),
            current: DriveInputs::default(),
            stage: Stage::Configuring,
            history: SubstepHistory::default(),
            rates: InputRates::default(),
            outputs: std::cell::Cell::new(None),
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        // Outputs first: a master reads them every step (the input and output references are
        // disjoint, so the order of the two tests changes nothing else).
        if (VR_GEAR_FORCE_X..=VR_PINION_SPEED).contains(&vr) {
            return Ok(self.output(vr));
        }
        let mut inputs = self.inputs;
        if let Some(x) = Self::input_field(&mut inputs, vr) {
            return Ok(*x);
        }
        parameter::get_real(&PARAMETERS, &self.params, vr)
            .ok_or(ModelError::UnknownReference { kind: "Real", vr })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.outputs.set(None);
        if let Some(x) = Self::input_field(&mut self.inputs, vr) {
            *x = value;
            if let Some(c) = Self::input_field(&mut self.current, vr) {
                *c = value;
            }
            return Ok(());
        }
        let before = parameter::get_real(&PARAMETERS, &self.params, vr);
        if parameter::set_real(&PARAMETERS, &mut self.params, vr, value) {
            if before != parameter::get_real(&PARAMETERS, &self.params, vr) {
                self.parameter_changed();
            }
            Ok(())
        } else {
            Err(ModelError::UnknownReference { kind: "Real", vr })
        }
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        parameter::get_integer(&PARAMETERS, &self.params, vr).ok_or(ModelError::UnknownReference {
            kind: "Integer",
            vr,
        })
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        let before = parameter::get_integer(&PARAMETERS, &self.params, vr);
        if parameter::set_integer(&PARAMETERS, &mut self.params, vr, value) {
            if before != Some(value) {
                self.parameter_changed();
                self.outputs.set(None);
            }
            Ok(())
        } else {
            Err(ModelError::UnknownReference {
                kind: "Integer",
                vr,
            })
        }
    }

    fn update_initial_outputs(&mut self, _log: &mut dyn ModelLog) -> Result<(), ModelError> {
        if matches!(self.stage, Stage::Configuring) {
            let unit = self.build_unit().map_err(|e| self.fmu_error(e))?;
            self.stage = Stage::Initializing(Box::new(unit));
            self.outputs.set(None);
        }
        Ok(())
    }

    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> Result<(), ModelError> {
        let unit = match std::mem::replace(&mut self.stage, Stage::Configuring) {
            Stage::Initializing(unit) => *unit,
            _ => self.build_unit().map_err(|e| self.fmu_error(e))?,
        };
        if log.enabled(LogKind::Info) {
            let k = unit.stiffness();
            let g = k.geometry();
            log.log(
                LogKind::Info,
                &format!(
                    "TVMS table built: mean {:.4e} N/m, min {:.4e}, max {:.4e}; contact ratio {:.4}; \
                     crack {} m on pinion tooth {} (limit {:.4e} m at this angle); mesh damping {:.4e} N.s/m",
                    k.mean(),
                    k.min(),
                    k.max(),
                    g.contact_ratio,
                    to_fmu(VR_CRACK_DEPTH, self.params.crack.depth_mm),
                    k.cracked_tooth(),
                    to_fmu(VR_CRACK_DEPTH, crate::gear::crack::max_depth_mm(g, self.params.crack.angle_deg)),
                    unit.damping_n_s_m()
                ),
            );
        }
        self.current = self.inputs;
        self.outputs.set(None);
        self.stage = Stage::Ready {
            unit: Box::new(unit),
            inputs_at_init: self.inputs,
        };
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), ModelError> {
        let failed = |e: DriveStepError| ModelError::Failed(e.to_string());
        self.outputs.set(None);
        let stage = std::mem::replace(&mut self.stage, Stage::Configuring);
        let mut sim = match stage {
            Stage::Ready {
                unit,
                inputs_at_init,
            } if self.current == DriveInputs::default() => {
                // Every input exactly zero: no master has connected the drive yet (fmpy's
                // simulate_ssp starts all connections at zero for its first step). The drive
                // idles unloaded and is seated at the first step with real inputs.
                self.stage = Stage::Ready {
                    unit,
                    inputs_at_init,
                };
                return Ok(());
            }
            Stage::Configuring | Stage::Initializing(_) => {
                return Err(ModelError::Failed(
                    "do_step before the end of initialisation".into(),
                ));
            }
            Stage::Ready {
                unit,
                inputs_at_init,
            } => {
                if inputs_at_init != self.current && log.enabled(LogKind::Info) {
                    log.log(
                        LogKind::Info,
                        &format!(
                            "inputs changed between initialisation and the first step: the pinion \
                             is seated for the inputs at t = {t} s ({:?})",
                            self.current
                        ),
                    );
                }
                let mut sim = Box::new(
                    DriveSimulation::new(*unit, self.current, t, self.params.internal_step_s)
                        .map_err(failed)?,
                );
                if self.rates.is_set() {
                    sim.set_inputs_with_rates(self.current, self.rates)
                        .map_err(failed)?;
                }
                sim
            }
            Stage::Running(mut sim) => {
                sim.set_inputs_with_rates(self.current, self.rates)
                    .map_err(failed)?;
                sim
            }
        };
        Self::advance_recording(&mut self.history, &mut sim, h).map_err(failed)?;
        self.current = self.current.extrapolated_with(&self.rates, h);
        self.rates = InputRates::default();
        self.stage = Stage::Running(sim);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drive::DriveParams;
    use crate::fmi::VarType;
    use crate::fmi::model::{NullLog, VecLog};
    use crate::gear::{CrackParams, GearPairParams};

    fn small() -> GearTransmission {
        let mut m = GearTransmission::new();
        m.set_integer(VR_POINTS_PER_MESH, 64).unwrap();
        m.set_integer(VR_SLICES, 4).unwrap();
        m
    }

    #[test]
    fn runs_of_references_read_and_write_what_each_reference_does() {
        let mut m = small();
        m.exit_initialization_mode(&mut NullLog).unwrap();
        let reals: Vec<u32> = GearTransmission::variables()
            .iter()
            .filter(|v| v.class.var_type == VarType::Real)
            .map(|v| v.vr)
            .collect();
        // the inputs are 0..INPUTS in the order of DriveInputs::to_array
        for vr in 0..INPUTS as u32 {
            assert!(reals.contains(&vr), "input {vr}");
            let mut x = m.clone();
            x.set_real(vr, 1234.5).unwrap();
            assert_eq!(x.inputs.to_array()[vr as usize], 1234.5, "input {vr}");
        }
        let values: Vec<f64> = (0..INPUTS).map(|i| 0.01 * (i as f64 + 1.0)).collect();
        m.set_real_run(0, &values).unwrap();
        m.do_step(0.0, 1e-4, &mut NullLog).unwrap();
        for first in 0..INPUTS as u32 {
            for n in 1..=INPUTS - first as usize {
                let new: Vec<f64> = (0..n).map(|i| 0.02 * (first as f64 + i as f64)).collect();
                let (mut run, mut each) = (m.clone(), m.clone());
                run.set_real_run(first, &new).unwrap();
                for (vr, &x) in (first..).zip(&new) {
                    each.set_real(vr, x).unwrap();
                }
                assert_eq!(run.inputs, each.inputs, "inputs {first}..+{n}");
                assert_eq!(run.current, each.current, "current {first}..+{n}");
                for order in 1..=2 {
                    let (mut run, mut each) = (m.clone(), m.clone());
                    run.set_real_input_derivative_run(first, order, &new)
                        .unwrap();
                    for (vr, &x) in (first..).zip(&new) {
                        each.set_real_input_derivative(vr, order, x).unwrap();
                    }
                    assert_eq!(run.rates, each.rates, "order {order} of {first}..+{n}");
                }
            }
        }
        // every run of consecutive Real references reads what each of them reads
        for (i, &first) in reals.iter().enumerate() {
            let longest = reals[i..]
                .iter()
                .enumerate()
                .take_while(|&(j, &vr)| vr == first + j as u32)
                .count();
            for n in 1..=longest {
                let mut got = vec![0.0; n];
                m.get_real_run(first, &mut got).unwrap();
                let each: Vec<f64> = (first..first + n as u32)
                    .map(|vr| m.get_real(vr).unwrap())
                    .collect();
                assert_eq!(got, each, "{first}..+{n}");
            }
        }
        let mut outputs = [0.0; 10];
        m.get_real_run(VR_GEAR_FORCE_X, &mut outputs).unwrap();
        assert!(outputs.iter().any(|&x| x != 0.0), "{outputs:?}");
    }

    #[test]
    fn the_fast_finite_check_is_the_outputs_own() {
        let mut m = small();
        m.exit_initialization_mode(&mut NullLog).unwrap();
        m.do_step(0.0, 1e-4, &mut NullLog).unwrap();
        assert_eq!(m.real_outputs_finite(), Some(true));
        // A non-finite input (the layer refuses them; here set behind its back) reaches the mesh
        // force through the geometry: the check must see what the outputs show.
        m.set_real(VR_PINION_CENTER_Z, f64::NAN).unwrap();
        let outputs = (VR_GEAR_FORCE_X..=VR_PINION_SPEED).map(|vr| m.get_real(vr).unwrap());
        let scanned = outputs.clone().all(f64::is_finite);
        assert!(!scanned, "a NaN centre must show in some output");
        assert_eq!(m.real_outputs_finite(), Some(scanned));
    }

    #[test]
    fn defaults_round_trip_exactly_through_the_si_variables() {
        // Setting every parameter to the value it reports must leave the reference drive unchanged
        // (a master that writes all start values gets the library defaults bit for bit).
        let mut m = GearTransmission::new();
        for v in GearTransmission::variables() {
            if v.class.causality == crate::fmi::Causality::Output {
                continue;
            }
            match v.class.var_type {
                VarType::Real => m.set_real(v.vr, m.get_real(v.vr).unwrap()).unwrap(),
                VarType::Integer | VarType::Enumeration => {
                    m.set_integer(v.vr, m.get_integer(v.vr).unwrap()).unwrap()
                }
                _ => unreachable!(),
            }
        }
        assert_eq!(m.params.gear, GearPairParams::default());
        assert_eq!(m.params.crack, CrackParams::default());
        assert_eq!(m.params.drive, DriveParams::default());
        assert_eq!(m.get_real(VR_PRESSURE_ANGLE).unwrap(), 20f64.to_radians());
        assert_eq!(m.get_real(VR_MODULE).unwrap(), 0.010);
        assert_eq!(m.get_real(VR_INTERNAL_STEP).unwrap(), 2e-5);
    }

    #[test]
    fn a_crack_past_the_centre_line_names_the_fmu_parameter() {
        let mut m = small();
        m.set_real(VR_CRACK_DEPTH, 0.02).unwrap();
        let e = m.exit_initialization_mode(&mut NullLog).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("crack.depth = 0.02 m"), "{msg}");
        assert!(msg.contains("centre line"), "{msg}");
        let mut m = small();
        m.set_real(VR_ROTOR_INERTIA, -1.0).unwrap();
        let msg = m
            .exit_initialization_mode(&mut NullLog)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("rotor_inertia = -1 kg.m2"), "{msg}");
        let mut m = small();
        m.set_integer(VR_CRACK_PROFILE, 7).unwrap();
        let msg = m
            .exit_initialization_mode(&mut NullLog)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("crack.profile = 7"), "{msg}");
    }

    #[test]
    fn inputs_set_after_initialisation_give_the_same_run_as_inputs_set_before() {
        let inputs = [
            (VR_MOTOR_TORQUE, 3_000.0),
            (VR_GEAR_ANGLE, 0.3),
            (VR_GEAR_SPEED, 40.0),
        ];
        let run = |before: bool| {
            let mut m = small();
            if before {
                inputs
                    .iter()
                    .for_each(|&(vr, x)| m.set_real(vr, x).unwrap());
            }
            m.exit_initialization_mode(&mut NullLog).unwrap();
            if !before {
                inputs
                    .iter()
                    .for_each(|&(vr, x)| m.set_real(vr, x).unwrap());
            }
            let mut log = VecLog::default();
            let mut out = Vec::new();
            for i in 0..20 {
                m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
                out.push(m.get_real(VR_MESH_FORCE).unwrap().to_bits());
            }
            out
        };
        assert_eq!(run(true), run(false));
    }

    #[test]
    fn zero_inputs_roll_nothing_and_carry_no_force() {
        let mut m = small();
        m.exit_initialization_mode(&mut NullLog).unwrap();
        for i in 0..10 {
            m.do_step(i as f64 * 1e-3, 1e-3, &mut NullLog).unwrap();
        }
        // Seated at delta = 0 inside the backlash gap: no force, no motion.
        assert_eq!(m.get_real(VR_MESH_FORCE).unwrap(), 0.0);
        assert_eq!(m.get_real(VR_PINION_ANGLE).unwrap(), 0.0);
    }
}
