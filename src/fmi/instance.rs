//! One FMU instance: the model and everything the export layer keeps around it. All state lives
//! here (no globals), so instances are independent and may run on different threads.

use std::collections::HashSet;
use std::ffi::CString;

use super::limits::MAX_STEP_VR;
use super::logging::Logger;
use super::model::{FmuModel, ModelError};
use super::serialize::Snapshot;
use super::state_machine::Phase;
use super::variables::{Lookup, ResolvedVariable};

/// Marks a live instance (`"LGFMI2IN"`), so that a stray or freed component pointer is likely to
/// be recognised before it is used.
pub(crate) const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"LGFMI2IN");

/// An FMU instance of model `M`.
pub(crate) struct Instance<M: FmuModel> {
    /// [`INSTANCE_MAGIC`] while alive, 0 once freed.
    pub magic: u64,
    /// The model.
    pub model: M,
    /// State-machine state.
    pub phase: Phase,
    /// FMU time, s.
    pub time: f64,
    /// Stop time from fmi2SetupExperiment, s.
    pub stop_time: Option<f64>,
    /// The model stopped itself inside a step (fmi2Terminated status).
    pub terminated: bool,
    /// The layer's parameter `max_communication_step`, s ([`super::limits`]).
    pub max_step_s: f64,
    /// Host logger and category filter.
    pub logger: Logger,
    /// The resolved variable table.
    pub vars: Vec<ResolvedVariable>,
    /// Value-reference index into `vars`.
    pub lookup: Lookup,
    /// GUID of the model.
    pub guid: String,
    /// Addresses of the FMU states this instance handed out and not yet freed.
    pub states: HashSet<usize>,
    /// The strings returned by the last fmi2GetString (valid until the next call).
    pub strings: Vec<CString>,
    /// Positions in `vars` of the Real outputs, checked for finite values after every step.
    pub real_outputs: Vec<usize>,
}

impl<M: FmuModel> Instance<M> {
    /// A new instance in the instantiated state with the model's defaults.
    pub(crate) fn new(logger: Logger, vars: Vec<ResolvedVariable>, guid: String) -> Self {
        let lookup = Lookup::new(&vars);
        let real_outputs = super::limits::real_outputs(&vars);
        Self {
            magic: INSTANCE_MAGIC,
            model: M::new(),
            phase: Phase::Instantiated,
            time: 0.0,
            stop_time: None,
            terminated: false,
            max_step_s: M::MAX_COMMUNICATION_STEP_S,
            logger,
            vars,
            lookup,
            guid,
            states: HashSet::new(),
            strings: Vec::new(),
            real_outputs,
        }
    }

    /// Back to the instantiated state with the defaults (fmi2Reset). Stored FMU states stay valid.
    pub(crate) fn reset(&mut self) {
        self.model = M::new();
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.stop_time = None;
        self.terminated = false;
        self.max_step_s = M::MAX_COMMUNICATION_STEP_S;
        self.strings.clear();
    }

    /// Read a Real variable: the layer's own parameter or the model's.
    pub(crate) fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        if vr == MAX_STEP_VR {
            Ok(self.max_step_s)
        } else {
            self.model.get_real(vr)
        }
    }

    /// Write a Real variable: the layer's own parameter or the model's.
    pub(crate) fn set_real(&mut self, vr: u32, x: f64) -> Result<(), ModelError> {
        if vr == MAX_STEP_VR {
            self.max_step_s = x;
            Ok(())
        } else {
            self.model.set_real(vr, x)
        }
    }

    /// A snapshot of everything fmi2SetFMUstate restores.
    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            phase: self.phase,
            time: self.time,
            stop_time: self.stop_time,
            terminated: self.terminated,
            max_step_s: self.max_step_s,
        }
    }

    /// Restore a snapshot.
    pub(crate) fn restore(&mut self, s: &Snapshot<M>) {
        self.model = s.model.clone();
        self.phase = s.phase;
        self.time = s.time;
        self.stop_time = s.stop_time;
        self.terminated = s.terminated;
        self.max_step_s = s.max_step_s;
    }

    /// Take ownership of a new snapshot and hand out its address as an `fmi2FMUstate`.
    pub(crate) fn store_state(&mut self, s: Snapshot<M>) -> *mut Snapshot<M> {
        let p = Box::into_raw(Box::new(s));
        self.states.insert(p as usize);
        p
    }

    /// The snapshot behind `p` if this instance handed it out and it is not freed.
    pub fn state(&self, p: *const core::ffi::c_void) -> Option<&Snapshot<M>> {
        if !self.states.contains(&(p as usize)) {
            return None;
        }
        // SAFETY: `p` is in `states`, so it came from `store_state` (a leaked Box<Snapshot<M>>)
        // and has not been freed (freeing removes it from the set).
        Some(unsafe { &*(p as *const Snapshot<M>) })
    }

    /// Mutable access to a snapshot this instance owns.
    pub(crate) fn state_mut(&mut self, p: *mut core::ffi::c_void) -> Option<&mut Snapshot<M>> {
        if !self.states.contains(&(p as usize)) {
            return None;
        }
        // SAFETY: as in `state`; `&mut self` guarantees no other reference to it is live.
        Some(unsafe { &mut *(p as *mut Snapshot<M>) })
    }

    /// Free a snapshot this instance owns; false if it is not one of ours.
    pub(crate) fn free_state(&mut self, p: *mut core::ffi::c_void) -> bool {
        if !self.states.remove(&(p as usize)) {
            return false;
        }
        // SAFETY: `p` was in `states`: a Box<Snapshot<M>> leaked by `store_state`, freed only here.
        drop(unsafe { Box::from_raw(p as *mut Snapshot<M>) });
        true
    }
}

impl<M: FmuModel> Drop for Instance<M> {
    fn drop(&mut self) {
        self.magic = 0;
        for p in std::mem::take(&mut self.states) {
            // SAFETY: every address in `states` is a live Box<Snapshot<M>> from `store_state`.
            drop(unsafe { Box::from_raw(p as *mut Snapshot<M>) });
        }
    }
}
