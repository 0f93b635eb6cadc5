//! Guards the export layer applies to every model, whatever its variable table says:
//!
//! - **Non-finite Reals are refused.** `fmi2SetReal` with a NaN or an infinity on any Real input
//!   or parameter returns `fmi2Error`, names the variable, and writes none of the values of the
//!   call (the model never sees it). After `fmi2DoStep` the layer reads every Real output of the
//!   model; a non-finite one turns the step into `fmi2Error` naming the output, so a step never
//!   reports `fmi2OK` with a NaN output.
//! - **Communication steps are bounded.** The layer adds one tunable Real parameter to every
//!   model, [`MAX_STEP_NAME`] (s, default [`FmuModel::MAX_COMMUNICATION_STEP_S`], value reference
//!   [`MAX_STEP_VR`]); `fmi2DoStep` with a longer `communicationStepSize` returns `fmi2Error` at
//!   once with a log line naming the limit, before the model runs a single internal step.
//!
//! Like every other `fmi2Error` of the layer, both refusals move the instance to the error
//! state: FMI 2.0 (section 2.1.3, status `fmi2Error`) says the simulation cannot be continued
//! with the instance, except by restoring a state captured earlier with `fmi2SetFMUstate`, or
//! with `fmi2Reset`. Because the refused values were never written, a state restored that way
//! (or the instance after `fmi2Reset`) continues exactly as if the bad call had not happened.

use super::model::FmuModel;
use super::variables::{Causality, ResolvedVariable, VarType, Variable};
use crate::fmi2_schema::Value;

/// Name of the layer's step-limit parameter.
pub const MAX_STEP_NAME: &str = "max_communication_step";

/// Value reference of [`MAX_STEP_NAME`]: far above the models' own references (which number
/// from 0 to a few thousand), so no model table collides with it.
pub const MAX_STEP_VR: u32 = 2_000_000_000;

/// The declaration of the step-limit parameter of model `M`, with its start value.
pub(crate) fn max_step_variable<M: FmuModel>() -> ResolvedVariable {
    let mut var = Variable::tunable_parameter(MAX_STEP_NAME, MAX_STEP_VR)
        .unit("s")
        .describe(
            "Longest communication step fmi2DoStep accepts; a longer one is refused with fmi2Error \
             (bounds the wall time of one call)",
        );
    var.range.min = Some(0.0);
    ResolvedVariable {
        var,
        start: Some(Value::Real(M::MAX_COMMUNICATION_STEP_S)),
    }
}

/// Why a Real value cannot be written to `v` (None: it can). Every Real input and parameter must
/// be finite (the start values and ranges of the tables are finite, and a NaN input poisons the
/// model's state for good); the step limit must also be >= 0.
pub(crate) fn refuse_real(v: &Variable, x: f64) -> Option<String> {
    if v.class.var_type != VarType::Real || (x.is_finite() && (v.vr != MAX_STEP_VR || x >= 0.0)) {
        // An accepted value (every input of every step): nothing formatted, nothing allocated.
        return None;
    }
    let unit = v
        .unit
        .as_deref()
        .map(|u| format!(" {u}"))
        .unwrap_or_default();
    if !x.is_finite() {
        return Some(format!(
            "{} {} = {x}{unit}: must be finite (value refused, nothing was set)",
            v.class.causality.name(),
            v.name
        ));
    }
    if v.vr == MAX_STEP_VR && x < 0.0 {
        return Some(format!(
            "{} = {x}{unit}: must be >= 0 (value refused, nothing was set)",
            v.name
        ));
    }
    None
}

/// The positions in `vars` of the Real outputs (what [`non_finite_output`] reads after every
/// step: found once, not by a pass over the whole table at each step).
pub(crate) fn real_outputs(vars: &[ResolvedVariable]) -> Vec<usize> {
    vars.iter()
        .enumerate()
        .filter(|(_, r)| {
            r.var.class.causality == Causality::Output && r.var.class.var_type == VarType::Real
        })
        .map(|(i, _)| i)
        .collect()
}

/// The first non-finite of the Real outputs at `outputs` (positions in `vars`, from
/// [`real_outputs`]) according to `read`, as (name, value).
pub(crate) fn non_finite_output(
    vars: &[ResolvedVariable],
    outputs: &[usize],
    mut read: impl FnMut(u32) -> Option<f64>,
) -> Option<(String, f64)> {
    outputs.iter().find_map(|&i| {
        let r = &vars[i];
        let x = read(r.var.vr)?;
        (!x.is_finite()).then(|| (r.var.name.clone(), x))
    })
}
