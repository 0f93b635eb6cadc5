//! `TractionMotor`: the inverter-fed traction motor ([`crate::motor::TractionMotor`]) as an
//! FMI 2.0 Co-Simulation model ([`FmuModel`]).
//!
//! - Inputs `torque_demand` (N.m, LocomotiveTrack `drive[k].motor_torque`) and `rotor_speed`
//!   (rad/s, GearTransmission `pinion_speed`), held over each communication step.
//! - Outputs `airgap_torque` (into GearTransmission `motor_torque`), `stator_frequency`, `power`
//!   and `torque_limit` at the current state (`docs/model.md` section 13).
//! - A step is integrated exactly (the lag's exponential and the stator angle's integral, with the
//!   inputs held), so the model has no internal step: any communication step gives the same
//!   trajectory at its communication points.
//! - Output derivatives of order 1 (maxOutputDerivativeOrder = 1): the exact time derivatives of
//!   the outputs at the current state with the inputs held ([`crate::motor::TractionMotor::rates`]).
//!
//! # Start rule
//!
//! The lag starts in steady state, like the locomotive it drives: at the first fmi2DoStep with a
//! non-zero torque demand the mean torque is seated at the demand (clamped to the characteristic
//! at the rotor speed then present). A master that starts its connections at zero (fmpy's
//! `simulate_ssp`) thus gets the trajectory of one that set them before. Until that step the
//! outputs report the state seated on the current inputs, in Initialization Mode too.

use serde::{Deserialize, Serialize};

use super::parameters::{PARAMETERS, TractionMotorParams};
use super::variables::*;
use crate::fmi::model::{FmuModel, ModelError, ModelInfo, ModelLog};
use crate::fmi::parameter;
use crate::fmi::variables::Variable;
use crate::motor::{MotorOutputs, TractionMotor};

/// The TractionMotor model: parameters, inputs and the motor once initialised.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TractionMotorFmu {
    params: TractionMotorParams,
    /// Torque demand T* (N m) as the master set it.
    torque_demand_nm: f64,
    /// Rotor speed (rad/s) as the master set it.
    rotor_speed_rad_s: f64,
    /// The motor (None before initialisation ends).
    motor: Option<TractionMotor>,
    /// Whether the lag has been seated (see the start rule).
    seated: bool,
}

impl TractionMotorFmu {
    /// The motor as it reports now: seated on the current inputs until the first step with a
    /// non-zero demand. In Initialization Mode (no motor yet) the motor of the parameters set so
    /// far, seated likewise, so that a master exchanging there (locogear's, in dependency order)
    /// gets the air-gap torque the run starts from; None while the parameters are invalid (the
    /// end of initialisation reports why).
    fn reporting(&self) -> Option<TractionMotor> {
        let mut m = match &self.motor {
            Some(m) => m.clone(),
            None => TractionMotor::new(self.params.motor().ok()?).ok()?,
        };
        if !self.seated {
            m.seat(self.torque_demand_nm, self.rotor_speed_rad_s);
        }
        Some(m)
    }

    fn outputs(&self) -> MotorOutputs {
        match self.reporting() {
            Some(m) => m.outputs(self.rotor_speed_rad_s),
            None => MotorOutputs::default(),
        }
    }

    fn pick(o: MotorOutputs, vr: u32) -> Option<f64> {
        Some(match vr {
            VR_AIRGAP_TORQUE => o.airgap_torque_nm,
            VR_STATOR_FREQUENCY => o.stator_frequency_hz,
            VR_POWER => o.power_w,
            VR_TORQUE_LIMIT => o.torque_limit_nm,
            _ => return None,
        })
    }
}

impl FmuModel for TractionMotorFmu {
    const MODEL_IDENTIFIER: &'static str = "TractionMotor";
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    fn info() -> ModelInfo {
        ModelInfo {
            name: "TractionMotor",
            description: "Inverter-fed traction motor: rated characteristic, torque-control lag, 6th and 12th harmonic pulsating torque (locogear)",
            documentation_html: include_str!("documentation.html"),
            version: env!("CARGO_PKG_VERSION"),
            start_time_s: 0.0,
            stop_time_s: 0.1,
            step_size_s: 2e-5,
        }
    }

    fn variables() -> Vec<Variable> {
        let mut vars = io_variables();
        vars.extend(super::parameters::variables());
        vars
    }

    fn new() -> Self {
        Self {
            params: TractionMotorParams::default(),
            torque_demand_nm: 0.0,
            rotor_speed_rad_s: 0.0,
            motor: None,
            seated: false,
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match vr {
            VR_TORQUE_DEMAND => return Ok(self.torque_demand_nm),
            VR_ROTOR_SPEED => return Ok(self.rotor_speed_rad_s),
            _ => {}
        }
        if let Some(x) = Self::pick(self.outputs(), vr) {
            return Ok(x);
        }
        parameter::get_real(&PARAMETERS, &self.params, vr)
            .ok_or(ModelError::UnknownReference { kind: "Real", vr })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        match vr {
            VR_TORQUE_DEMAND => self.torque_demand_nm = value,
            VR_ROTOR_SPEED => self.rotor_speed_rad_s = value,
            _ => {
                if !parameter::set_real(&PARAMETERS, &mut self.params, vr, value) {
                    return Err(ModelError::UnknownReference { kind: "Real", vr });
                }
            }
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        parameter::get_integer(&PARAMETERS, &self.params, vr).ok_or(ModelError::UnknownReference {
            kind: "Integer",
            vr,
        })
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        if parameter::set_integer(&PARAMETERS, &mut self.params, vr, value) {
            Ok(())
        } else {
            Err(ModelError::UnknownReference {
                kind: "Integer",
                vr,
            })
        }
    }

    fn get_real_output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        if order != 1 {
            return Err(ModelError::Failed(format!(
                "output {vr}: no output derivative of order {order} (maxOutputDerivativeOrder=\"1\")"
            )));
        }
        let rates = match self.reporting() {
            Some(m) => m.rates(self.torque_demand_nm, self.rotor_speed_rad_s),
            None => MotorOutputs::default(),
        };
        Self::pick(rates, vr).ok_or(ModelError::UnknownReference { kind: "Real", vr })
    }

    fn exit_initialization_mode(&mut self, _log: &mut dyn ModelLog) -> Result<(), ModelError> {
        let motor = self.params.motor()?;
        self.motor = Some(
            TractionMotor::new(motor)
                .map_err(|e| parameter::rename_error(&PARAMETERS, &self.params, e))?,
        );
        self.seated = false;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut dyn ModelLog) -> Result<(), ModelError> {
        let (demand, speed) = (self.torque_demand_nm, self.rotor_speed_rad_s);
        let Some(motor) = self.motor.as_mut() else {
            return Err(ModelError::Failed(
                "the motor is not initialised".to_string(),
            ));
        };
        if !self.seated && demand != 0.0 {
            motor.seat(demand, speed);
            self.seated = true;
        }
        motor.step(demand, speed, h);
        Ok(())
    }
}
