//! The generic implementation of the 34 FMI 2.0 Co-Simulation functions for any [`FmuModel`].
//!
//! `src/fmi/exports.rs` forwards each `extern "C"` symbol to the function of the same name here.
//! Every function: checks the instance pointer, checks the state machine ([`FnId::allowed_in`]),
//! checks its pointer arguments, runs its body inside `catch_unwind` (a panic of the model becomes
//! `fmi2Error` with a log line, never an unwind into the host), and turns every failure into
//! `fmi2Error` + a message under `logStatusError` + the error state.
//!
//! # Safety (for every `unsafe fn` here)
//! The caller passes what the FMI 2.0 standard requires of a host: `c` is null or a component
//! returned by [`fmi2Instantiate`] of the same model and not yet freed, no two calls on one
//! instance run at the same time, and every non-null array pointer points to at least the
//! announced number of elements. Null pointers are detected and refused.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::any::Any;
use std::ffi::{CStr, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::null_mut;

use super::ffi::*;
use super::hash::guid;
use super::instance::{INSTANCE_MAGIC, Instance};
use super::limits::{MAX_STEP_NAME, non_finite_output, refuse_real};
use super::logging::{Category, Logger, ModelSink};
use super::model::{FmuModel, ModelError};
use super::serialize::{decode, encode};
use super::state_machine::{FnId, Phase};
use super::variables::{
    Causality, ResolvedVariable, VarType, Variable, VariableClass, class_settable, resolve,
};

/// The outcome of a function body: a status to return, or the reason of an fmi2Error.
type Outcome = Result<fmi2Status, String>;

/// Text of a panic payload.
fn panic_text(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The instance behind `c`, if `c` is non-null and carries the live-instance magic.
unsafe fn instance<'a, M: FmuModel>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: by the module contract a non-null `c` is a live Instance<M> from fmi2Instantiate,
    // and calls on one instance are never concurrent, so a unique reference is sound.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Move to the error state and say why.
fn fail<M: FmuModel>(inst: &mut Instance<M>, f: FnId, why: &str) -> fmi2Status {
    inst.logger
        .log(Category::Error, &format!("{}: {why}", f.name()));
    inst.phase = Phase::Error;
    fmi2Error
}

/// Run `body` for function `f` on the instance (None: null or stale pointer) with the state check, call logging and panic
/// boundary common to every function.
fn run<M: FmuModel>(
    inst: Option<&mut Instance<M>>,
    f: FnId,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    let Some(inst) = inst else {
        return fmi2Error;
    };
    if inst.logger.enabled(Category::Calls) {
        inst.logger
            .log(Category::Calls, &format!("{}({})", f.name(), args()));
    }
    if !f.allowed_in(inst.phase) {
        let why = format!(
            "illegal call sequence: not allowed in state {}",
            inst.phase.name()
        );
        return fail(inst, f, &why);
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(why)) => fail(inst, f, &why),
        Err(payload) => {
            let why = format!("panic in the model: {}", panic_text(payload.as_ref()));
            fail(inst, f, &why)
        }
    }
}

fn non_null<T>(p: *const T, name: &str) -> Result<(), String> {
    if p.is_null() {
        Err(format!("argument {name} is NULL"))
    } else {
        Ok(())
    }
}

/// `n` elements at `p` (empty for n == 0, where `p` may be null).
unsafe fn slice<'a, T>(p: *const T, n: usize, name: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    non_null(p, name)?;
    // SAFETY: non-null and, by the module contract, pointing to `n` elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, name: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    non_null(p, name)?;
    // SAFETY: non-null and, by the module contract, pointing to `n` writable elements that the
    // host does not access during the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A host string, lossily decoded (None for null).
unsafe fn host_str(p: fmi2String) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null fmi2String arguments are NUL-terminated C strings (FMI contract).
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Find the variable `vr` and check its type (inlined into every getter and setter: it runs once
/// per value reference of every call; the messages are built out of line).
#[inline]
fn variable<M: FmuModel>(
    inst: &Instance<M>,
    vr: fmi2ValueReference,
    kind: VarType,
) -> Result<&ResolvedVariable, String> {
    let Some(i) = inst.lookup.find(vr) else {
        return Err(unknown_reference(vr));
    };
    let v = &inst.vars[i];
    // Enumerations travel through the Integer functions (FMI 2.0.5 section 2.1.7).
    let integer_like = kind == VarType::Integer && v.var.class.var_type == VarType::Enumeration;
    if v.var.class.var_type != kind && !integer_like {
        return Err(wrong_type(&v.var, kind));
    }
    Ok(v)
}

/// The class of `vr` if it is a variable of type `kind`, from the lookup alone (the path of every
/// value of every fmi2Get/Set call); anything else (an unknown reference, another type, an
/// Enumeration through the Integer functions) goes through [`variable`], which says why.
#[inline(always)]
fn class_of<M: FmuModel>(
    inst: &Instance<M>,
    vr: fmi2ValueReference,
    kind: VarType,
) -> Result<VariableClass, String> {
    match inst.lookup.find_class(vr) {
        Some((_, class)) if class.var_type == kind => Ok(class),
        _ => variable(inst, vr, kind).map(|v| v.var.class),
    }
}

#[cold]
#[inline(never)]
fn unknown_reference(vr: fmi2ValueReference) -> String {
    format!("unknown value reference {vr}")
}

#[cold]
#[inline(never)]
fn wrong_type(v: &Variable, kind: VarType) -> String {
    format!(
        "variable {} (value reference {}) is {}, not {}",
        v.name,
        v.vr,
        v.class.var_type.name(),
        kind.name()
    )
}

/// Check that `vr` of type `kind` may be set now; the variable.
fn settable<M: FmuModel>(inst: &Instance<M>, vr: u32, kind: VarType) -> Result<&Variable, String> {
    let initializing = matches!(inst.phase, Phase::Instantiated | Phase::InitializationMode);
    if let Some((i, class)) = inst.lookup.find_class(vr)
        && class.var_type == kind
        && class_settable(class, initializing)
    {
        return Ok(&inst.vars[i].var);
    }
    let v = &variable(inst, vr, kind)?.var;
    if v.settable(initializing) {
        Ok(v)
    } else {
        Err(format!(
            "variable {} ({} {}) cannot be set in state {}",
            v.name,
            v.class.variability.name(),
            v.class.causality.name(),
            inst.phase.name()
        ))
    }
}

fn model_err(e: ModelError) -> String {
    e.to_string()
}

// ------------------------------------------------------------------ version, logging, lifetime

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn fmi2GetTypesPlatform() -> *const core::ffi::c_char {
    TYPES_PLATFORM.as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn fmi2GetVersion() -> *const core::ffi::c_char {
    FMI_VERSION.as_ptr()
}

/// `fmi2SetDebugLogging`: switch the debug categories (all when `n == 0`, else the listed ones);
/// an unknown category name gives `fmi2Warning`.
pub unsafe fn fmi2SetDebugLogging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let args = || format!("loggingOn={logging_on}, nCategories={n}");
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::SetDebugLogging, args, |inst| {
        // SAFETY: `categories` points to `n` strings (module contract).
        let names = unsafe { slice(categories, n, "categories") }?;
        let on = logging_on != fmi2False;
        inst.logger.set_all(false);
        if names.is_empty() {
            inst.logger.set_all(on);
            return Ok(fmi2OK);
        }
        let mut status = fmi2OK;
        for &p in names {
            // SAFETY: each element is a C string or null (refused).
            let name = unsafe { host_str(p) }.ok_or("a category name is NULL")?;
            match Category::from_name(&name) {
                Some(cat) => inst.logger.set(cat, on),
                None => {
                    status = fmi2Warning;
                    let known: Vec<_> = Category::ALL.iter().map(|c| c.name()).collect();
                    inst.logger.send(
                        Category::Warning,
                        &format!("fmi2SetDebugLogging: unknown log category {name:?} ignored (known: {})", known.join(", ")),
                    );
                }
            }
        }
        Ok(status)
    })
}

/// `fmi2Instantiate`: checks the instance name (non-empty), the interface type (Co-Simulation
/// only) and the GUID; `functions`, its logger and its stepFinished may be null.
pub unsafe fn fmi2Instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let callbacks = if functions.is_null() {
        None
    } else {
        // SAFETY: non-null `functions` points to an fmi2CallbackFunctions (FMI contract); it is
        // copied, so the host may free it after the call.
        Some(unsafe { *functions })
    };
    // SAFETY: C strings or null (FMI contract).
    let (name, given_guid) = unsafe { (host_str(instance_name), host_str(fmu_guid)) };
    let logger = Logger::new(
        callbacks.and_then(|f| f.logger),
        callbacks.map_or(null_mut(), |f| f.componentEnvironment),
        name.as_deref().unwrap_or("?"),
        logging_on != fmi2False,
    );
    let built = catch_unwind(AssertUnwindSafe(|| -> Result<Box<Instance<M>>, String> {
        let name = name.as_deref().unwrap_or("");
        if name.is_empty() {
            return Err("instanceName is NULL or empty".into());
        }
        if fmu_type != fmi2CoSimulation {
            return Err(format!(
                "fmuType = {fmu_type}: {} supports Co-Simulation only (fmi2CoSimulation = 1)",
                M::MODEL_IDENTIFIER
            ));
        }
        let expected = guid::<M>();
        match given_guid.as_deref() {
            Some(g) if g == expected => {}
            g => {
                return Err(format!(
                    "fmuGUID = {g:?} does not match {expected} of the modelDescription"
                ));
            }
        }
        let vars = resolve::<M>().map_err(|e| e.to_string())?;
        Ok(Box::new(Instance::new(
            Logger::new(
                callbacks.and_then(|f| f.logger),
                callbacks.map_or(null_mut(), |f| f.componentEnvironment),
                name,
                logging_on != fmi2False,
            ),
            vars,
            expected,
        )))
    }));
    let why = match built {
        Ok(Ok(inst)) => {
            inst.logger.log(
                Category::Calls,
                &format!(
                    "fmi2Instantiate: {} GUID {}",
                    M::MODEL_IDENTIFIER,
                    inst.guid
                ),
            );
            return Box::into_raw(inst).cast::<c_void>();
        }
        Ok(Err(why)) => why,
        Err(payload) => format!("panic: {}", panic_text(payload.as_ref())),
    };
    logger.log(Category::Error, &format!("fmi2Instantiate: {why}"));
    null_mut()
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still owns (null: no-op).
pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: fmi2Component) {
    // SAFETY: forwarded module contract.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return;
    };
    if !FnId::FreeInstance.allowed_in(inst.phase) {
        let why = format!("not allowed in state {}", inst.phase.name());
        fail(inst, FnId::FreeInstance, &why);
        return;
    }
    inst.logger.log(Category::Calls, "fmi2FreeInstance()");
    // SAFETY: `c` is a live Box<Instance<M>> from fmi2Instantiate; the host gives it up here.
    let boxed = unsafe { Box::from_raw(c as *mut Instance<M>) };
    // A panicking Drop of the model must not unwind into the host.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// `fmi2SetupExperiment`: start time and optional stop time (tolerance is not used: the model
/// integrates with its own fixed internal step).
pub unsafe fn fmi2SetupExperiment<M: FmuModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let args = || {
        format!(
            "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
        )
    };
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::SetupExperiment, args, |inst| {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time}: must be finite"));
        }
        let stop = (stop_time_defined != fmi2False).then_some(stop_time);
        if let Some(s) = stop
            && !(s.is_finite() && s >= start_time)
        {
            return Err(format!(
                "stopTime = {s}: must be finite and >= startTime = {start_time}"
            ));
        }
        inst.time = start_time;
        inst.stop_time = stop;
        Ok(fmi2OK)
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn fmi2EnterInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::EnterInitializationMode, String::new, |inst| {
        inst.phase = Phase::InitializationMode;
        Ok(fmi2OK)
    })
}

/// Check every Real parameter (finite, within its declared `[min, max]`) and every Integer
/// parameter with a declared range; the message gives only the finite bounds.
fn check_ranges<M: FmuModel>(inst: &Instance<M>) -> Result<(), ModelError> {
    for r in &inst.vars {
        let v = &r.var;
        if v.class.causality != Causality::Parameter {
            continue;
        }
        let x = match v.class.var_type {
            // Through the instance: the layer's own parameters are Reals too.
            VarType::Real => inst.get_real(v.vr)?,
            VarType::Integer | VarType::Enumeration if v.range.is_declared() => {
                f64::from(inst.model.get_integer(v.vr)?)
            }
            _ => continue,
        };
        let unit = v.unit.as_deref().unwrap_or("");
        v.range.check(&v.name, x, unit)?;
    }
    Ok(())
}

/// In Initialization Mode, before a getter that reads an output of `vrs`: the range check of the
/// parameters (as at `fmi2ExitInitializationMode`), then [`FmuModel::update_initial_outputs`], so
/// the outputs read are those the model will start from. Getters of parameters and inputs only,
/// and every getter in the other states, build nothing.
fn prepare_initial_outputs<M: FmuModel>(inst: &mut Instance<M>, vrs: &[u32]) -> Result<(), String> {
    if inst.phase != Phase::InitializationMode {
        return Ok(());
    }
    let reads_output = vrs.iter().any(|&r| {
        inst.lookup
            .find(r)
            .is_some_and(|i| inst.vars[i].var.class.causality == Causality::Output)
    });
    if !reads_output {
        return Ok(());
    }
    check_ranges(inst).map_err(model_err)?;
    let mut sink = ModelSink(&inst.logger);
    inst.model
        .update_initial_outputs(&mut sink)
        .map_err(model_err)
}

/// `fmi2ExitInitializationMode`: range check of the parameters, then the model's own checks and
/// set-up; a failure names the parameter.
pub unsafe fn fmi2ExitInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::ExitInitializationMode, String::new, |inst| {
        check_ranges(inst).map_err(model_err)?;
        let mut sink = ModelSink(&inst.logger);
        inst.model
            .exit_initialization_mode(&mut sink)
            .map_err(model_err)?;
        inst.phase = Phase::StepComplete;
        Ok(fmi2OK)
    })
}

/// `fmi2Terminate`.
pub unsafe fn fmi2Terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::Terminate, String::new, |inst| {
        inst.phase = Phase::Terminated;
        Ok(fmi2OK)
    })
}

/// `fmi2Reset`: back to the instantiated state with the defaults.
pub unsafe fn fmi2Reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::Reset, String::new, |inst| {
        inst.reset();
        Ok(fmi2OK)
    })
}

// ------------------------------------------------------------------------- getters and setters

/// Shared body of the four getters.
unsafe fn get<M: FmuModel, T>(
    c: fmi2Component,
    f: FnId,
    kind: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    read: impl Fn(&mut Instance<M>, u32) -> Result<T, ModelError>,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        f,
        || format!("nvr={nvr}"),
        |inst| {
            // SAFETY: `vr` and `value` point to `nvr` elements (module contract).
            let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
            prepare_initial_outputs(inst, vrs)?;
            for (&r, o) in vrs.iter().zip(out.iter_mut()) {
                class_of(inst, r, kind)?;
                *o = read(inst, r).map_err(model_err)?;
            }
            Ok(fmi2OK)
        },
    )
}

/// Shared body of the four setters. Every reference and value is checked (`refuse` says why a
/// value cannot be written to a variable) before the first one is written, so a refused call
/// leaves the instance as it was.
unsafe fn set<M: FmuModel, T: Copy>(
    c: fmi2Component,
    f: FnId,
    kind: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    refuse: impl Fn(&Variable, T) -> Option<String>,
    write: impl Fn(&mut Instance<M>, u32, T) -> Result<(), ModelError>,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        f,
        || format!("nvr={nvr}"),
        |inst| {
            // SAFETY: `vr` and `value` point to `nvr` elements (module contract).
            let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
            for (&r, &v) in vrs.iter().zip(vals) {
                if let Some(why) = refuse(settable(inst, r, kind)?, v) {
                    return Err(why);
                }
            }
            for (&r, &v) in vrs.iter().zip(vals) {
                write(inst, r, v).map_err(model_err)?;
            }
            if kind == VarType::Real && nvr > 0 {
                inst.model.real_inputs_set().map_err(model_err)?;
            }
            Ok(fmi2OK)
        },
    )
}

/// `fmi2GetReal`.
pub unsafe fn fmi2GetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetReal,
        || format!("nvr={nvr}"),
        |inst| {
            // SAFETY: `vr` and `value` point to `nvr` elements (module contract).
            let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
            prepare_initial_outputs(inst, vrs)?;
            let mut i = 0;
            while i < vrs.len() {
                let r = vrs[i];
                match inst.lookup.run(&vrs[i..]) {
                    // Consecutive Real variables of one class: one model call for the run.
                    Some((class, n)) if n > 1 && class.var_type == VarType::Real => {
                        inst.model
                            .get_real_run(r, &mut out[i..i + n])
                            .map_err(model_err)?;
                        i += n;
                    }
                    _ => {
                        class_of(inst, r, VarType::Real)?;
                        out[i] = inst.get_real(r).map_err(model_err)?;
                        i += 1;
                    }
                }
            }
            Ok(fmi2OK)
        },
    )
}

/// `fmi2GetInteger`.
pub unsafe fn fmi2GetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded module contract.
    unsafe {
        get::<M, i32>(
            c,
            FnId::GetInteger,
            VarType::Integer,
            vr,
            nvr,
            value,
            |i, r| i.model.get_integer(r),
        )
    }
}

/// `fmi2GetBoolean`.
pub unsafe fn fmi2GetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded module contract.
    unsafe {
        get::<M, fmi2Boolean>(
            c,
            FnId::GetBoolean,
            VarType::Boolean,
            vr,
            nvr,
            value,
            |i, r| {
                Ok(if i.model.get_boolean(r)? {
                    fmi2True
                } else {
                    fmi2False
                })
            },
        )
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next fmi2GetString call.
pub unsafe fn fmi2GetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetString,
        || format!("nvr={nvr}"),
        |inst| {
            // SAFETY: `vr` and `value` point to `nvr` elements (module contract).
            let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
            prepare_initial_outputs(inst, vrs)?;
            let mut strings = Vec::with_capacity(nvr);
            for &r in vrs {
                variable(inst, r, VarType::String)?;
                strings.push(super::logging::to_cstring(
                    &inst.model.get_string(r).map_err(model_err)?,
                ));
            }
            for (o, s) in out.iter_mut().zip(&strings) {
                *o = s.as_ptr();
            }
            inst.strings = strings;
            Ok(fmi2OK)
        },
    )
}

/// `fmi2SetReal`: a non-finite value is refused ([`super::limits`]).
pub unsafe fn fmi2SetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::SetReal,
        || format!("nvr={nvr}"),
        |inst| {
            // SAFETY: `vr` and `value` point to `nvr` elements (module contract).
            let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
            let initializing =
                matches!(inst.phase, Phase::Instantiated | Phase::InitializationMode);
            // Every reference and value checked before the first is written (as `set`): a run
            // of settable Reals of one class with finite values passes at once, anything else
            // goes through `settable` and `refuse_real`, which say why.
            let mut i = 0;
            while i < vrs.len() {
                match inst.lookup.run(&vrs[i..]) {
                    Some((class, n))
                        if n > 1
                            && class.var_type == VarType::Real
                            && class_settable(class, initializing)
                            && vals[i..i + n].iter().all(|x| x.is_finite()) =>
                    {
                        i += n;
                    }
                    _ => {
                        if let Some(why) =
                            refuse_real(settable(inst, vrs[i], VarType::Real)?, vals[i])
                        {
                            return Err(why);
                        }
                        i += 1;
                    }
                }
            }
            let mut i = 0;
            while i < vrs.len() {
                let r = vrs[i];
                match inst.lookup.run(&vrs[i..]) {
                    Some((class, n)) if n > 1 && class.var_type == VarType::Real => {
                        inst.model
                            .set_real_run(r, &vals[i..i + n])
                            .map_err(model_err)?;
                        i += n;
                    }
                    _ => {
                        inst.set_real(r, vals[i]).map_err(model_err)?;
                        i += 1;
                    }
                }
            }
            if nvr > 0 {
                inst.model.real_inputs_set().map_err(model_err)?;
            }
            Ok(fmi2OK)
        },
    )
}

/// `fmi2SetInteger`.
pub unsafe fn fmi2SetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded module contract.
    unsafe {
        set::<M, i32>(
            c,
            FnId::SetInteger,
            VarType::Integer,
            vr,
            nvr,
            value,
            |_, _| None,
            |i, r, v| i.model.set_integer(r, v),
        )
    }
}

/// `fmi2SetBoolean`.
pub unsafe fn fmi2SetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded module contract.
    unsafe {
        set::<M, fmi2Boolean>(
            c,
            FnId::SetBoolean,
            VarType::Boolean,
            vr,
            nvr,
            value,
            |_, _| None,
            |i, r, v| i.model.set_boolean(r, v != fmi2False),
        )
    }
}

/// `fmi2SetString`.
pub unsafe fn fmi2SetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let write = |i: &mut Instance<M>, r: u32, v: fmi2String| {
        // SAFETY: each element is a C string or null (refused).
        let s = unsafe { host_str(v) }.ok_or_else(|| {
            ModelError::Failed(format!("string value for value reference {r} is NULL"))
        })?;
        i.model.set_string(r, &s)
    };
    let refuse = |_: &Variable, _| None;
    // SAFETY: forwarded module contract.
    unsafe {
        set::<M, fmi2String>(
            c,
            FnId::SetString,
            VarType::String,
            vr,
            nvr,
            value,
            refuse,
            write,
        )
    }
}

// --------------------------------------------------------------------------------- FMU states

/// `fmi2GetFMUstate`: a copy of the instance's state; reuses `*state` if it is one of ours.
pub unsafe fn fmi2GetFMUstate<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::GetFMUstate, String::new, |inst| {
        non_null(state, "FMUstate")?;
        // SAFETY: non-null pointer to the host's fmi2FMUstate variable.
        let slot = unsafe { &mut *state };
        let snap = inst.snapshot();
        if slot.is_null() {
            *slot = inst.store_state(snap).cast();
        } else {
            *inst
                .state_mut(*slot)
                .ok_or("*FMUstate is not a state of this instance")? = snap;
        }
        Ok(fmi2OK)
    })
}

/// `fmi2SetFMUstate`: restore a state captured by this instance.
pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::SetFMUstate, String::new, |inst| {
        non_null(state, "FMUstate")?;
        let snap = inst
            .state(state)
            .ok_or("FMUstate is not a state of this instance")?
            .clone();
        inst.restore(&snap);
        Ok(fmi2OK)
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (NULL: nothing to do).
pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::FreeFMUstate, String::new, |inst| {
        non_null(state, "FMUstate")?;
        // SAFETY: non-null pointer to the host's fmi2FMUstate variable (module contract).
        let slot = unsafe { &mut *state };
        if slot.is_null() {
            return Ok(fmi2OK);
        }
        if !inst.free_state(*slot) {
            return Err("*FMUstate is not a state of this instance".into());
        }
        *slot = null_mut();
        Ok(fmi2OK)
    })
}

fn state_bytes<M: FmuModel>(inst: &Instance<M>, state: fmi2FMUstate) -> Result<Vec<u8>, String> {
    non_null(state, "FMUstate")?;
    let snap = inst
        .state(state)
        .ok_or("FMUstate is not a state of this instance")?;
    encode(snap, M::MODEL_IDENTIFIER, &inst.guid)
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::SerializedFMUstateSize, String::new, |inst| {
        non_null(size, "size")?;
        let n = state_bytes(inst, state)?.len();
        // SAFETY: non-null pointer to the host's size_t (module contract).
        unsafe { *size = n };
        Ok(fmi2OK)
    })
}

/// `fmi2SerializeFMUstate`: `size` must be the value of fmi2SerializedFMUstateSize.
pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::SerializeFMUstate,
        || format!("size={size}"),
        |inst| {
            non_null(bytes, "serializedState")?;
            let data = state_bytes(inst, state)?;
            if size != data.len() {
                return Err(format!(
                    "size = {size}, but the serialized state has {} bytes (fmi2SerializedFMUstateSize)",
                    data.len()
                ));
            }
            // SAFETY: `bytes` points to `size` writable bytes (module contract).
            let out = unsafe { slice_mut(bytes.cast::<u8>(), size, "serializedState") }?;
            out.copy_from_slice(&data);
            Ok(fmi2OK)
        },
    )
}

/// `fmi2DeSerializeFMUstate`: checks magic, version, model, GUID, length and checksum.
pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::DeSerializeFMUstate,
        || format!("size={size}"),
        |inst| {
            non_null(state, "FMUstate")?;
            non_null(bytes, "serializedState")?;
            // SAFETY: `bytes` points to `size` bytes (module contract).
            let data = unsafe { slice(bytes.cast::<u8>(), size, "serializedState") }?;
            let snap =
                decode::<M>(data, M::MODEL_IDENTIFIER, &inst.guid).map_err(|e| e.to_string())?;
            if matches!(
                snap.phase,
                Phase::StepInProgress | Phase::StepCanceled | Phase::Fatal
            ) {
                return Err(format!(
                    "serialized state has impossible state {}",
                    snap.phase.name()
                ));
            }
            // SAFETY: non-null pointer to the host's fmi2FMUstate variable (module contract).
            let slot = unsafe { &mut *state };
            match inst.state_mut(*slot) {
                Some(existing) => *existing = snap,
                None => *slot = inst.store_state(snap).cast(),
            }
            Ok(fmi2OK)
        },
    )
}

// ---------------------------------------------------------------- unsupported and CS functions

fn unsupported(what: &str) -> Outcome {
    Err(format!("not supported by this FMU ({what})"))
}

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative="false").
pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: fmi2Component,
    _u: *const fmi2ValueReference,
    _nu: usize,
    _k: *const fmi2ValueReference,
    _nk: usize,
    _dk: *const fmi2Real,
    _du: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::GetDirectionalDerivative, String::new, |_| {
        unsupported("providesDirectionalDerivative=\"false\"")
    })
}

/// `fmi2SetRealInputDerivatives`: with canInterpolateInputs, derivative `order[i]` (>= 1) of
/// Real input `vr[i]` goes to [`FmuModel::set_real_input_derivative`]; otherwise refused.
pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::SetRealInputDerivatives,
        || format!("nvr={n}"),
        |inst| {
            if !M::CAN_INTERPOLATE_INPUTS {
                return unsupported("canInterpolateInputs=\"false\"");
            }
            // SAFETY: `vr`, `order` and `value` point to `n` elements (module contract).
            let (vrs, orders, values) = unsafe {
                (
                    slice(vr, n, "vr")?,
                    slice(order, n, "order")?,
                    slice(value, n, "value")?,
                )
            };
            let mut i = 0;
            while i < vrs.len() {
                let (r, k) = (vrs[i], orders[i]);
                let run = derivative_run(inst, &vrs[i..], &orders[i..], Causality::Input, u32::MAX);
                if let Some(n) = run {
                    let x = &values[i..i + n];
                    let set = inst.model.set_real_input_derivative_run(r, k as u32, x);
                    set.map_err(model_err)?;
                    i += n;
                } else {
                    derivative_variable(inst, r, Causality::Input, k)?;
                    let set = inst.model.set_real_input_derivative(r, k as u32, values[i]);
                    set.map_err(model_err)?;
                    i += 1;
                }
            }
            Ok(fmi2OK)
        },
    )
}

/// `fmi2GetRealOutputDerivatives`: derivative `order[i]` (1..=maxOutputDerivativeOrder) of Real
/// output `vr[i]` from [`FmuModel::get_real_output_derivative`].
pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetRealOutputDerivatives,
        || format!("nvr={n}"),
        |inst| {
            if M::MAX_OUTPUT_DERIVATIVE_ORDER == 0 {
                return unsupported("maxOutputDerivativeOrder=\"0\"");
            }
            // SAFETY: `vr` and `order` point to `n` elements, `value` to `n` writable ones
            // (module contract).
            let (vrs, orders, out) = unsafe {
                (
                    slice(vr, n, "vr")?,
                    slice(order, n, "order")?,
                    slice_mut(value, n, "value")?,
                )
            };
            let top = M::MAX_OUTPUT_DERIVATIVE_ORDER;
            let mut i = 0;
            while i < vrs.len() {
                let (r, k) = (vrs[i], orders[i]);
                if let Some(n) =
                    derivative_run(inst, &vrs[i..], &orders[i..], Causality::Output, top)
                {
                    let x = &mut out[i..i + n];
                    let got = inst.model.get_real_output_derivative_run(r, k as u32, x);
                    got.map_err(model_err)?;
                    i += n;
                } else {
                    derivative_variable(inst, r, Causality::Output, k)?;
                    if k as u32 > top {
                        return Err(format!(
                            "order {k} of value reference {r}: beyond maxOutputDerivativeOrder = {top}"
                        ));
                    }
                    out[i] = inst
                        .model
                        .get_real_output_derivative(r, k as u32)
                        .map_err(model_err)?;
                    i += 1;
                }
            }
            Ok(fmi2OK)
        },
    )
}

/// Check that `vr` is a Real variable of `causality` and `order` >= 1.
#[inline(always)]
/// The run at the start of a derivative call's `vrs` and `orders` (at least two consecutive Real
/// variables of `causality` and of one class, all with the order `orders[0]`, which lies in
/// `1..=max_order`): how many; None when the first value is to take the checked one-by-one path.
fn derivative_run<M: FmuModel>(
    inst: &Instance<M>,
    vrs: &[u32],
    orders: &[fmi2Integer],
    causality: Causality,
    max_order: u32,
) -> Option<usize> {
    let k = orders[0];
    match inst.lookup.run(vrs) {
        Some((class, n))
            if n > 1
                && class.var_type == VarType::Real
                && class.causality == causality
                && k >= 1
                && k as u32 <= max_order =>
        {
            Some(orders[..n].iter().take_while(|&&o| o == k).count())
        }
        _ => None,
    }
}

fn derivative_variable<M: FmuModel>(
    inst: &Instance<M>,
    vr: u32,
    causality: Causality,
    order: fmi2Integer,
) -> Result<(), String> {
    match inst.lookup.find_class(vr) {
        Some((_, c)) if c.var_type == VarType::Real && c.causality == causality && order >= 1 => {
            Ok(())
        }
        _ => derivative_variable_error(inst, vr, causality, order),
    }
}

/// Why [`derivative_variable`] refused `vr` (Ok if nothing is wrong after all).
#[cold]
#[inline(never)]
fn derivative_variable_error<M: FmuModel>(
    inst: &Instance<M>,
    vr: u32,
    causality: Causality,
    order: fmi2Integer,
) -> Result<(), String> {
    let v = &variable(inst, vr, VarType::Real)?.var;
    if v.class.causality != causality {
        return Err(format!(
            "variable {} (value reference {vr}) is {}, not {}",
            v.name,
            v.class.causality.name(),
            causality.name()
        ));
    }
    if order < 1 {
        return Err(format!(
            "order {order} for {}: derivative orders start at 1",
            v.name
        ));
    }
    Ok(())
}

/// Tolerance when comparing the host's communication point with the FMU time: a few ulps of the
/// time (the host may compute t = n h where the FMU adds h) plus 1e-9 of the step.
pub(crate) fn time_tolerance(t: f64, tc: f64, h: f64) -> f64 {
    64.0 * f64::EPSILON * t.abs().max(tc.abs()) + 1e-9 * h
}

/// `fmi2DoStep`: advance from `tc` (must equal the FMU time within [`time_tolerance`]) to exactly
/// `tc + h` (0 < h <= `max_communication_step`, not past the stop time); a non-finite Real output
/// after the step turns it into `fmi2Error` ([`super::limits`]).
pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: fmi2Component,
    tc: fmi2Real,
    h: fmi2Real,
    no_set_prior: fmi2Boolean,
) -> fmi2Status {
    let args = || {
        format!(
            "currentCommunicationPoint={tc}, communicationStepSize={h}, noSetFMUStatePriorToCurrentPoint={no_set_prior}"
        )
    };
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::DoStep, args, |inst| {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communicationStepSize = {h}: must be finite and > 0"
            ));
        }
        if h > inst.max_step_s {
            return Err(format!(
                "communicationStepSize = {h} s is longer than {MAX_STEP_NAME} = {} s (parameter of this FMU: set it higher, or take shorter steps)",
                inst.max_step_s
            ));
        }
        let tol = time_tolerance(inst.time, tc, h);
        let gap = (tc - inst.time).abs();
        if gap.is_nan() || gap > tol {
            return Err(format!(
                "currentCommunicationPoint = {tc} s differs from the FMU time {} s (tolerance {tol:e} s)",
                inst.time
            ));
        }
        let target = tc + h;
        if let Some(stop) = inst.stop_time
            && target > stop + time_tolerance(stop, target, h)
        {
            return Err(format!(
                "a step to {target} s passes the stop time {stop} s"
            ));
        }
        let from = inst.time;
        let mut sink = ModelSink(&inst.logger);
        match inst.model.do_step(from, target - from, &mut sink) {
            Ok(()) => {
                inst.time = target;
                if inst.model.real_outputs_finite() == Some(true) {
                    return Ok(fmi2OK);
                }
                match non_finite_output(&inst.vars, &inst.real_outputs, |vr| {
                    inst.model.get_real(vr).ok()
                }) {
                    None => Ok(fmi2OK),
                    Some((name, x)) => Err(format!(
                        "output {name} = {x} after the step to {target} s: the model's state is not finite"
                    )),
                }
            }
            Err(ModelError::Terminated { at_s, reason }) => {
                inst.time = at_s;
                inst.terminated = true;
                inst.phase = Phase::StepFailed;
                inst.logger.log(
                    Category::Warning,
                    &format!("fmi2DoStep: stopped at {at_s} s: {reason}"),
                );
                Ok(fmi2Discard)
            }
            Err(e) => Err(e.to_string()),
        }
    })
}

/// `fmi2CancelStep`: only allowed while an asynchronous step runs, which never happens.
pub unsafe fn fmi2CancelStep<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(inst, FnId::CancelStep, String::new, |_| {
        unsupported("steps are synchronous")
    })
}

/// A status the FMU cannot give: fmi2Discard with a warning (FMI 2.0.5 section 4.2.3).
fn no_status<M: FmuModel>(inst: &Instance<M>, f: FnId, kind: fmi2StatusKind) -> Outcome {
    inst.logger.log(
        Category::Warning,
        &format!(
            "{}: status kind {kind} is not available (steps are synchronous)",
            f.name()
        ),
    );
    Ok(fmi2Discard)
}

/// `fmi2GetStatus`: no asynchronous step, so nothing to report (fmi2Discard).
pub unsafe fn fmi2GetStatus<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetStatus,
        || format!("s={kind}"),
        |inst| {
            non_null(value, "value")?;
            no_status(inst, FnId::GetStatus, kind)
        },
    )
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime is the FMU time.
pub unsafe fn fmi2GetRealStatus<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetRealStatus,
        || format!("s={kind}"),
        |inst| {
            non_null(value, "value")?;
            if kind != fmi2LastSuccessfulTime {
                return no_status(inst, FnId::GetRealStatus, kind);
            }
            // SAFETY: non-null pointer to the host's fmi2Real (module contract).
            unsafe { *value = inst.time };
            Ok(fmi2OK)
        },
    )
}

/// `fmi2GetIntegerStatus`: no Integer status exists (fmi2Discard).
pub unsafe fn fmi2GetIntegerStatus<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetIntegerStatus,
        || format!("s={kind}"),
        |inst| {
            non_null(value, "value")?;
            no_status(inst, FnId::GetIntegerStatus, kind)
        },
    )
}

/// `fmi2GetBooleanStatus`: fmi2Terminated tells whether the model stopped itself.
pub unsafe fn fmi2GetBooleanStatus<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetBooleanStatus,
        || format!("s={kind}"),
        |inst| {
            non_null(value, "value")?;
            if kind != fmi2Terminated {
                return no_status(inst, FnId::GetBooleanStatus, kind);
            }
            let flag = if inst.terminated { fmi2True } else { fmi2False };
            // SAFETY: non-null pointer to the host's fmi2Boolean (module contract).
            unsafe { *value = flag };
            Ok(fmi2OK)
        },
    )
}

/// `fmi2GetStringStatus`: no pending step, so no fmi2PendingStatus text (fmi2Discard).
pub unsafe fn fmi2GetStringStatus<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a live instance of M (module contract).
    let inst = unsafe { instance::<M>(c) };
    run(
        inst,
        FnId::GetStringStatus,
        || format!("s={kind}"),
        |inst| {
            non_null(value, "value")?;
            no_status(inst, FnId::GetStringStatus, kind)
        },
    )
}
