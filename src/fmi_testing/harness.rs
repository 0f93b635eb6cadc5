//! A safe in-process host for one FMU instance: drives the very functions the exported C symbols
//! forward to ([`crate::fmi::glue`]) with valid pointers it owns, and records the log. Used by the
//! layer's tests and by `locogear bench fmi`; an FMU crate's exports are the same calls.

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_void};
use std::marker::PhantomData;
use std::ptr::{null, null_mut};

use crate::fmi::ffi::*;
use crate::fmi::glue as g;
use crate::fmi::hash::guid;
use crate::fmi::instance::{INSTANCE_MAGIC, Instance};
use crate::fmi::model::FmuModel;
use crate::fmi::state_machine::{FnId, Phase};
use crate::fmi::variables::{Causality, VarType};

/// One message the instance sent to the host logger.
#[derive(Clone, Debug, PartialEq)]
pub struct LogRecord {
    /// fmi2Status of the message.
    pub status: fmi2Status,
    /// Category name.
    pub category: String,
    /// Text (the `%s` argument).
    pub message: String,
    /// Format string the logger was called with (always `%s`).
    pub format: String,
}

type Records = RefCell<Vec<LogRecord>>;

/// The logger callback. It reads the message as the first variadic argument after the format.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    let text = |p: fmi2String| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the layer passes NUL-terminated strings that live for the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: `env` is the Records box of the Harness that registered this callback and outlives
    // the instance.
    let records = unsafe { &*(env as *const Records) };
    records.borrow_mut().push(LogRecord {
        status,
        category: text(category),
        message: text(message),
        format: text(format),
    });
}

/// [`record`] as an `fmi2CallbackLogger`.
fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        fmi2String,
    );
    let f: Fixed = record;
    // SAFETY: on the System V x86-64 and AAPCS64 (Linux) calling conventions a variadic call
    // passes its first six integer/pointer arguments in the same registers as a call with six
    // fixed ones, and the layer always calls the logger with exactly one variadic pointer
    // argument after the "%s" format; so reading it as a sixth fixed parameter is the same call.
    // (fmpy's ctypes logger relies on the same convention.)
    Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(f)
    })
}

/// A stored FMU state handed out by the instance.
#[derive(Debug)]
pub struct State(fmi2FMUstate);

/// Options of [`Harness::instantiate`].
#[derive(Clone, Debug)]
pub struct Instantiation {
    /// Instance name (None: pass NULL).
    pub name: Option<String>,
    /// fmuType.
    pub fmu_type: fmi2Type,
    /// GUID (None: the model's).
    pub guid: Option<String>,
    /// Pass a callback table at all.
    pub callbacks: bool,
    /// Pass a logger in it.
    pub logger: bool,
    /// loggingOn.
    pub logging_on: bool,
}

impl Default for Instantiation {
    fn default() -> Self {
        Self {
            name: Some("harness".into()),
            fmu_type: fmi2CoSimulation,
            guid: None,
            callbacks: true,
            logger: true,
            logging_on: false,
        }
    }
}

/// A host driving one instance of `M`.
pub struct Harness<M: FmuModel> {
    c: fmi2Component,
    records: Box<Records>,
    _m: PhantomData<M>,
}

impl<M: FmuModel> Harness<M> {
    /// Instantiate with `opts`; on failure returns what the instance logged.
    pub fn instantiate(opts: &Instantiation) -> Result<Self, Vec<LogRecord>> {
        let records: Box<Records> = Box::default();
        let callbacks = fmi2CallbackFunctions {
            logger: if opts.logger { logger() } else { None },
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*records as *const Records).cast_mut().cast::<c_void>(),
        };
        let name = opts
            .name
            .as_deref()
            .map(|n| CString::new(n).unwrap_or_default());
        let guid = CString::new(opts.guid.clone().unwrap_or_else(guid::<M>)).unwrap_or_default();
        // SAFETY: every pointer is either null or valid for the call (the strings and the
        // callback table live until it returns; the table is copied by the instance).
        let c = unsafe {
            g::fmi2Instantiate::<M>(
                name.as_ref().map_or(null(), |n| n.as_ptr()),
                opts.fmu_type,
                guid.as_ptr(),
                null(),
                if opts.callbacks { &callbacks } else { null() },
                fmi2False,
                opts.logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(records.into_inner());
        }
        Ok(Self {
            c,
            records,
            _m: PhantomData,
        })
    }

    /// Instantiate with the defaults (the model's GUID, a logger, debug logging off).
    pub fn new() -> Result<Self, Vec<LogRecord>> {
        Self::instantiate(&Instantiation::default())
    }

    fn inst(&self) -> &Instance<M> {
        // SAFETY: `c` is the live instance this harness created and frees only in Drop.
        unsafe { &*(self.c as *const Instance<M>) }
    }

    /// Current state-machine state.
    pub fn phase(&self) -> Phase {
        self.inst().phase
    }

    /// Current FMU time, s.
    pub fn time(&self) -> f64 {
        self.inst().time
    }

    /// Number of FMU states the instance holds.
    pub fn stored_states(&self) -> usize {
        self.inst().states.len()
    }

    /// The messages logged so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.records.borrow().clone()
    }

    /// Forget the messages logged so far.
    pub fn clear_log(&self) {
        self.records.borrow_mut().clear();
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> fmi2Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap_or_default())
            .collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `ptrs` holds `len` valid strings for the call.
        unsafe { g::fmi2SetDebugLogging::<M>(self.c, on as fmi2Boolean, ptrs.len(), ptrs.as_ptr()) }
    }

    /// fmi2SetupExperiment (no tolerance).
    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        // SAFETY: live instance, no pointer arguments.
        unsafe {
            g::fmi2SetupExperiment::<M>(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_init(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { g::fmi2EnterInitializationMode::<M>(self.c) }
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_init(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { g::fmi2ExitInitializationMode::<M>(self.c) }
    }

    /// Setup from `start` (no stop time), enter and exit initialisation; the worst status.
    pub fn initialize(&mut self, start: f64) -> fmi2Status {
        self.setup(start, None)
            .max(self.enter_init())
            .max(self.exit_init())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { g::fmi2Terminate::<M>(self.c) }
    }

    /// fmi2Reset.
    pub fn reset(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { g::fmi2Reset::<M>(self.c) }
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, tc: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance, no pointer arguments.
        unsafe { g::fmi2DoStep::<M>(self.c, tc, h, fmi2False) }
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s = unsafe { g::fmi2GetReal::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        let n = vrs.len().min(values.len());
        // SAFETY: both arrays hold at least `n` elements.
        unsafe { g::fmi2SetReal::<M>(self.c, vrs.as_ptr(), n, values.as_ptr()) }
    }

    /// fmi2GetRealOutputDerivatives: derivative `orders[i]` of output `vrs[i]`.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
    ) -> (fmi2Status, Vec<f64>) {
        let n = vrs.len().min(orders.len());
        let mut out = vec![0.0; n];
        // SAFETY: the three arrays hold at least `n` elements.
        let s = unsafe {
            g::fmi2GetRealOutputDerivatives::<M>(
                self.c,
                vrs.as_ptr(),
                n,
                orders.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }

    /// fmi2SetRealInputDerivatives: derivative `orders[i]` of input `vrs[i]` is `values[i]`.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> fmi2Status {
        let n = vrs.len().min(orders.len()).min(values.len());
        // SAFETY: the three arrays hold at least `n` elements.
        unsafe {
            g::fmi2SetRealInputDerivatives::<M>(
                self.c,
                vrs.as_ptr(),
                n,
                orders.as_ptr(),
                values.as_ptr(),
            )
        }
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![0; vrs.len()];
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s =
            unsafe { g::fmi2GetInteger::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        let n = vrs.len().min(values.len());
        // SAFETY: both arrays hold at least `n` elements.
        unsafe { g::fmi2SetInteger::<M>(self.c, vrs.as_ptr(), n, values.as_ptr()) }
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&mut self) -> (fmi2Status, State) {
        let mut p: fmi2FMUstate = null_mut();
        // SAFETY: `p` is a valid fmi2FMUstate slot.
        let s = unsafe { g::fmi2GetFMUstate::<M>(self.c, &mut p) };
        (s, State(p))
    }

    /// fmi2GetFMUstate into an existing state.
    pub fn update_state(&mut self, state: &mut State) -> fmi2Status {
        // SAFETY: `state.0` is a valid fmi2FMUstate slot.
        unsafe { g::fmi2GetFMUstate::<M>(self.c, &mut state.0) }
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&mut self, state: &State) -> fmi2Status {
        // SAFETY: live instance; the state pointer is checked against the instance's own.
        unsafe { g::fmi2SetFMUstate::<M>(self.c, state.0) }
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&mut self, mut state: State) -> fmi2Status {
        // SAFETY: `state.0` is a valid fmi2FMUstate slot.
        unsafe { g::fmi2FreeFMUstate::<M>(self.c, &mut state.0) }
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize(&mut self, state: &State) -> (fmi2Status, Vec<u8>) {
        let mut size = 0usize;
        // SAFETY: `size` is a valid size_t slot.
        let s = unsafe { g::fmi2SerializedFMUstateSize::<M>(self.c, state.0, &mut size) };
        if s != fmi2OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        // SAFETY: `bytes` holds `size` writable bytes.
        let s = unsafe {
            g::fmi2SerializeFMUstate::<M>(
                self.c,
                state.0,
                bytes.as_mut_ptr().cast::<c_char>(),
                size,
            )
        };
        (s, bytes)
    }

    /// fmi2DeSerializeFMUstate into a new state.
    pub fn deserialize(&mut self, bytes: &[u8]) -> (fmi2Status, State) {
        let mut p: fmi2FMUstate = null_mut();
        // SAFETY: `bytes` holds `len` bytes and `p` is a valid slot.
        let s = unsafe {
            g::fmi2DeSerializeFMUstate::<M>(
                self.c,
                bytes.as_ptr().cast::<c_char>(),
                bytes.len(),
                &mut p,
            )
        };
        (s, State(p))
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        // SAFETY: `t` is a valid fmi2Real slot.
        let s = unsafe { g::fmi2GetRealStatus::<M>(self.c, fmi2LastSuccessfulTime, &mut t) };
        (s, t)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn terminated(&mut self) -> (fmi2Status, bool) {
        let mut b = fmi2False;
        // SAFETY: `b` is a valid fmi2Boolean slot.
        let s = unsafe { g::fmi2GetBooleanStatus::<M>(self.c, fmi2Terminated, &mut b) };
        (s, b != fmi2False)
    }

    fn first(&self, pick: impl Fn(&crate::fmi::variables::Variable) -> bool) -> Vec<u32> {
        self.inst()
            .vars
            .iter()
            .find(|r| pick(&r.var))
            .map(|r| r.var.vr)
            .into_iter()
            .collect()
    }

    /// Call `f` with valid arguments (a variable of the right type where the model has one,
    /// else none; a fresh FMU state where one is needed). None for fmi2Instantiate and
    /// fmi2FreeInstance, which the harness owns.
    pub fn call(&mut self, f: FnId) -> Option<fmi2Status> {
        let c = self.c;
        let real_out = self.first(|v| v.class.var_type == VarType::Real);
        let real_in = self
            .first(|v| v.class.var_type == VarType::Real && v.class.causality == Causality::Input);
        let int_any = self.first(|v| v.class.var_type == VarType::Integer);
        let bool_any = self.first(|v| v.class.var_type == VarType::Boolean);
        let str_any = self.first(|v| v.class.var_type == VarType::String);
        let t = self.time();
        let (mut r, mut i, mut b, mut s) =
            ([0.0f64; 1], [0i32; 1], [0i32; 1], [null::<c_char>(); 1]);
        let empty = c"";
        // SAFETY: every array passed holds at least the announced number of elements (0 or 1),
        // every slot pointer points to a local that outlives the call.
        let status = unsafe {
            match f {
                FnId::Instantiate | FnId::FreeInstance => return None,
                FnId::GetTypesPlatform => {
                    g::fmi2GetTypesPlatform();
                    fmi2OK
                }
                FnId::GetVersion => {
                    g::fmi2GetVersion();
                    fmi2OK
                }
                FnId::SetDebugLogging => g::fmi2SetDebugLogging::<M>(c, fmi2False, 0, null()),
                FnId::SetupExperiment => {
                    g::fmi2SetupExperiment::<M>(c, fmi2False, 0.0, t, fmi2False, 0.0)
                }
                FnId::EnterInitializationMode => g::fmi2EnterInitializationMode::<M>(c),
                FnId::ExitInitializationMode => g::fmi2ExitInitializationMode::<M>(c),
                FnId::Terminate => g::fmi2Terminate::<M>(c),
                FnId::Reset => g::fmi2Reset::<M>(c),
                FnId::GetReal => {
                    g::fmi2GetReal::<M>(c, real_out.as_ptr(), real_out.len(), r.as_mut_ptr())
                }
                FnId::GetInteger => {
                    g::fmi2GetInteger::<M>(c, int_any.as_ptr(), int_any.len(), i.as_mut_ptr())
                }
                FnId::GetBoolean => {
                    g::fmi2GetBoolean::<M>(c, bool_any.as_ptr(), bool_any.len(), b.as_mut_ptr())
                }
                FnId::GetString => {
                    g::fmi2GetString::<M>(c, str_any.as_ptr(), str_any.len(), s.as_mut_ptr())
                }
                FnId::SetReal => {
                    g::fmi2SetReal::<M>(c, real_in.as_ptr(), real_in.len(), r.as_ptr())
                }
                FnId::SetInteger => g::fmi2SetInteger::<M>(c, null(), 0, i.as_ptr()),
                FnId::SetBoolean => g::fmi2SetBoolean::<M>(c, null(), 0, b.as_ptr()),
                FnId::SetString => {
                    s[0] = empty.as_ptr();
                    g::fmi2SetString::<M>(c, null(), 0, s.as_ptr())
                }
                FnId::GetFMUstate => self.get_state().0,
                FnId::SetFMUstate => self.with_state(|h, st| h.set_state(st)),
                FnId::FreeFMUstate => {
                    let (s0, st) = self.get_state();
                    if s0 != fmi2OK {
                        s0
                    } else {
                        self.free_state(st)
                    }
                }
                FnId::SerializedFMUstateSize | FnId::SerializeFMUstate => {
                    self.with_state(|h, st| h.serialize(st).0)
                }
                FnId::DeSerializeFMUstate => self.with_state(|h, st| {
                    let (s1, bytes) = h.serialize(st);
                    if s1 != fmi2OK {
                        s1
                    } else {
                        h.deserialize(&bytes).0
                    }
                }),
                FnId::GetDirectionalDerivative => g::fmi2GetDirectionalDerivative::<M>(
                    c,
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    null_mut(),
                ),
                FnId::SetRealInputDerivatives => {
                    g::fmi2SetRealInputDerivatives::<M>(c, null(), 0, null(), null())
                }
                FnId::GetRealOutputDerivatives => {
                    g::fmi2GetRealOutputDerivatives::<M>(c, null(), 0, null(), null_mut())
                }
                FnId::DoStep => g::fmi2DoStep::<M>(c, t, 1e-3, fmi2False),
                FnId::CancelStep => g::fmi2CancelStep::<M>(c),
                FnId::GetStatus => {
                    let mut v = fmi2OK;
                    g::fmi2GetStatus::<M>(c, fmi2DoStepStatus, &mut v)
                }
                FnId::GetRealStatus => {
                    g::fmi2GetRealStatus::<M>(c, fmi2LastSuccessfulTime, r.as_mut_ptr())
                }
                FnId::GetIntegerStatus => {
                    g::fmi2GetIntegerStatus::<M>(c, fmi2DoStepStatus, i.as_mut_ptr())
                }
                FnId::GetBooleanStatus => {
                    g::fmi2GetBooleanStatus::<M>(c, fmi2Terminated, b.as_mut_ptr())
                }
                FnId::GetStringStatus => {
                    g::fmi2GetStringStatus::<M>(c, fmi2PendingStatus, s.as_mut_ptr())
                }
            }
        };
        Some(status)
    }

    /// Get a state, run `f` on it (if the get succeeded).
    fn with_state(&mut self, f: impl FnOnce(&mut Self, &State) -> fmi2Status) -> fmi2Status {
        let (s, st) = self.get_state();
        if s != fmi2OK { s } else { f(self, &st) }
    }

    /// Call `f` with a NULL where it takes a pointer argument (an array with n = 1, an output
    /// slot or a state); None when it takes no pointer besides the instance.
    pub fn call_with_null(&mut self, f: FnId) -> Option<fmi2Status> {
        let c = self.c;
        let vr = self.first(|v| v.class.var_type == VarType::Real);
        let mut r = [0.0f64; 1];
        let (st_status, st) = match f {
            FnId::SerializedFMUstateSize | FnId::SerializeFMUstate => self.get_state(),
            _ => (fmi2OK, State(null_mut())),
        };
        if st_status != fmi2OK {
            return Some(st_status);
        }
        // SAFETY: the null pointers are the point of the test and are refused by the layer; the
        // other pointers are valid for the call.
        let s = unsafe {
            match f {
                FnId::SetDebugLogging => g::fmi2SetDebugLogging::<M>(c, fmi2True, 1, null()),
                FnId::GetReal => g::fmi2GetReal::<M>(c, vr.as_ptr(), 1, null_mut()),
                FnId::SetReal => g::fmi2SetReal::<M>(c, null(), 1, r.as_ptr()),
                FnId::GetInteger => g::fmi2GetInteger::<M>(c, null(), 1, null_mut()),
                FnId::GetBoolean => g::fmi2GetBoolean::<M>(c, null(), 1, null_mut()),
                FnId::GetString => g::fmi2GetString::<M>(c, null(), 1, null_mut()),
                FnId::SetInteger => g::fmi2SetInteger::<M>(c, null(), 1, null()),
                FnId::SetBoolean => g::fmi2SetBoolean::<M>(c, null(), 1, null()),
                FnId::SetString => g::fmi2SetString::<M>(c, null(), 1, null()),
                FnId::GetFMUstate => g::fmi2GetFMUstate::<M>(c, null_mut()),
                FnId::SetFMUstate => g::fmi2SetFMUstate::<M>(c, null_mut()),
                FnId::FreeFMUstate => g::fmi2FreeFMUstate::<M>(c, null_mut()),
                FnId::SerializedFMUstateSize => {
                    g::fmi2SerializedFMUstateSize::<M>(c, st.0, null_mut())
                }
                FnId::SerializeFMUstate => g::fmi2SerializeFMUstate::<M>(c, st.0, null_mut(), 16),
                FnId::DeSerializeFMUstate => {
                    g::fmi2DeSerializeFMUstate::<M>(c, null(), 16, &mut null_mut())
                }
                FnId::GetStatus => g::fmi2GetStatus::<M>(c, fmi2DoStepStatus, null_mut()),
                FnId::GetRealStatus => {
                    g::fmi2GetRealStatus::<M>(c, fmi2LastSuccessfulTime, null_mut())
                }
                FnId::GetIntegerStatus => {
                    g::fmi2GetIntegerStatus::<M>(c, fmi2DoStepStatus, null_mut())
                }
                FnId::GetBooleanStatus => {
                    g::fmi2GetBooleanStatus::<M>(c, fmi2Terminated, null_mut())
                }
                FnId::GetStringStatus => {
                    g::fmi2GetStringStatus::<M>(c, fmi2PendingStatus, null_mut())
                }
                _ => return None,
            }
        };
        let _ = &mut r;
        Some(s)
    }
}

/// Call `f` with a NULL instance (None for the functions that take none).
pub fn call_on_null_instance<M: FmuModel>(f: FnId) -> Option<fmi2Status> {
    let c = null_mut();
    let mut r = [0.0f64; 1];
    let vr = [0u32; 1];
    // SAFETY: a NULL instance is refused before any other argument is read.
    let s = unsafe {
        match f {
            FnId::GetTypesPlatform | FnId::GetVersion | FnId::Instantiate => return None,
            FnId::FreeInstance => {
                g::fmi2FreeInstance::<M>(c);
                return Some(fmi2OK);
            }
            FnId::SetDebugLogging => g::fmi2SetDebugLogging::<M>(c, fmi2True, 0, null()),
            FnId::SetupExperiment => g::fmi2SetupExperiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            FnId::EnterInitializationMode => g::fmi2EnterInitializationMode::<M>(c),
            FnId::ExitInitializationMode => g::fmi2ExitInitializationMode::<M>(c),
            FnId::Terminate => g::fmi2Terminate::<M>(c),
            FnId::Reset => g::fmi2Reset::<M>(c),
            FnId::GetReal => g::fmi2GetReal::<M>(c, vr.as_ptr(), 1, r.as_mut_ptr()),
            FnId::SetReal => g::fmi2SetReal::<M>(c, vr.as_ptr(), 1, r.as_ptr()),
            FnId::DoStep => g::fmi2DoStep::<M>(c, 0.0, 1.0, 0),
            FnId::CancelStep => g::fmi2CancelStep::<M>(c),
            FnId::GetFMUstate => g::fmi2GetFMUstate::<M>(c, &mut null_mut()),
            FnId::GetRealStatus => {
                g::fmi2GetRealStatus::<M>(c, fmi2LastSuccessfulTime, r.as_mut_ptr())
            }
            _ => return None,
        }
    };
    Some(s)
}

impl<M: FmuModel> Drop for Harness<M> {
    fn drop(&mut self) {
        if self.inst().magic == INSTANCE_MAGIC {
            // SAFETY: `c` is the live instance this harness created; it is not used afterwards.
            unsafe { g::fmi2FreeInstance::<M>(self.c) }
        }
    }
}
