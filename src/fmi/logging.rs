//! Messages to the host's logger, filtered by log category.
//!
//! Categories (declared in modelDescription.xml/LogCategories):
//! - `logStatusError`: why a call returned `fmi2Error` (always sent, whatever the debug-logging
//!   settings: the host needs the reason of a failure);
//! - `logStatusWarning`: warnings of the layer and the model;
//! - `logCalls`: one line per fmi2 function call with its arguments;
//! - `logModel`: information messages of the model.
//!
//! `fmi2Instantiate(loggingOn)` and `fmi2SetDebugLogging(loggingOn, n, categories)` switch the
//! three debug categories: all of them when `n == 0`, else only the listed ones.
//! The host logger is always called with the format `"%s"` and the message as its argument, so a
//! `%` in a message is never interpreted.

use std::ffi::CString;

use super::ffi::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Error, fmi2OK, fmi2Status, fmi2Warning,
};
use super::model::{LogKind, ModelLog};

/// A log category of the layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Category {
    /// Errors (always logged).
    Error,
    /// Warnings.
    Warning,
    /// Function calls.
    Calls,
    /// Model information.
    Model,
}

impl Category {
    /// Every category, in modelDescription order.
    pub(crate) const ALL: [Category; 4] = [
        Category::Error,
        Category::Warning,
        Category::Calls,
        Category::Model,
    ];

    /// Name as declared in LogCategories.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Category::Error => "logStatusError",
            Category::Warning => "logStatusWarning",
            Category::Calls => "logCalls",
            Category::Model => "logModel",
        }
    }

    /// Description in LogCategories.
    #[cfg(feature = "tools")]
    pub(crate) fn description(self) -> &'static str {
        match self {
            Category::Error => "Why a call returned fmi2Error (always logged)",
            Category::Warning => "Warnings of the FMU and its model",
            Category::Calls => "Every fmi2 function call with its arguments",
            Category::Model => "Information messages of the model",
        }
    }

    fn status(self) -> fmi2Status {
        match self {
            Category::Error => fmi2Error,
            Category::Warning => fmi2Warning,
            Category::Calls | Category::Model => fmi2OK,
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The category of this name, if it is one of ours.
    pub(crate) fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }
}

const DEBUG_CATEGORIES: u8 = (1 << 1) | (1 << 2) | (1 << 3);

/// The host logger of one instance and its category filter.
pub(crate) struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: u8,
}

// SAFETY: the environment pointer is only handed back to the host's own logger; the FMI standard
// lets an instance be used from any thread as long as calls are not concurrent, which `&mut`
// access through the instance guarantees on our side.
unsafe impl Send for Logger {}

impl Logger {
    /// Wrap the host's callback.
    pub(crate) fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut l = Self {
            callback,
            env,
            instance_name: to_cstring(instance_name),
            enabled: Category::Error.bit(),
        };
        l.set_all(logging_on);
        l
    }

    /// Switch every debug category on or off.
    pub(crate) fn set_all(&mut self, on: bool) {
        self.enabled = Category::Error.bit() | if on { DEBUG_CATEGORIES } else { 0 };
    }

    /// Switch one category (the error category cannot be switched off).
    pub(crate) fn set(&mut self, c: Category, on: bool) {
        if on {
            self.enabled |= c.bit();
        } else if c != Category::Error {
            self.enabled &= !c.bit();
        }
    }

    /// Whether messages of `c` are sent.
    pub(crate) fn enabled(&self, c: Category) -> bool {
        self.callback.is_some() && self.enabled & c.bit() != 0
    }

    /// Send `message` under category `c` if it is enabled.
    pub fn log(&self, c: Category, message: &str) {
        if self.enabled(c) {
            self.send(c, message);
        }
    }

    /// Send `message` under category `c` whatever the filter (for feedback on the host's own
    /// logging request, e.g. an unknown category name).
    pub(crate) fn send(&self, c: Category, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let msg = to_cstring(message);
        let cat = to_cstring(c.name());
        // SAFETY: the callback is the host's logger given to fmi2Instantiate with the C signature
        // of fmi2CallbackLogger; every pointer passed is a valid NUL-terminated string that
        // outlives the call, and the format "%s" consumes exactly the one string argument.
        unsafe {
            callback(
                self.env,
                self.instance_name.as_ptr(),
                c.status(),
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}

/// A C string of `s`, with interior NUL bytes replaced so that nothing is cut off silently.
pub(crate) fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{2400}")).unwrap_or_default()
}

/// The sink handed to the model: forwards to the instance's logger.
pub(crate) struct ModelSink<'a>(pub &'a Logger);

impl ModelLog for ModelSink<'_> {
    fn enabled(&self, kind: LogKind) -> bool {
        self.0.enabled(category_of(kind))
    }
    fn log(&mut self, kind: LogKind, message: &str) {
        self.0.log(category_of(kind), message);
    }
}

fn category_of(kind: LogKind) -> Category {
    match kind {
        LogKind::Info => Category::Model,
        LogKind::Warning => Category::Warning,
    }
}
