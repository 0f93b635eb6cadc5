//! The host side of the FMI 2.0 logger: the C shim (`logger_shim.c`) formats the variadic
//! message and calls [`forward`] with the finished string; the record lands in the instance's
//! [`LogSink`], which the master and the tests read.

use std::collections::VecDeque;
use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::{Arc, Mutex};

use super::fmi2::{CallbackLogger, Status};

/// Bytes of the shim's formatting buffer (terminating NUL included); longer messages are cut.
/// Keep equal to `LOCOGEAR_LOG_BUFFER` in logger_shim.c.
pub const LOG_BUFFER_BYTES: usize = 4096;

/// Records kept per instance; older ones are dropped first (a long run must not grow unbounded).
pub(crate) const MAX_LOG_RECORDS: usize = 10_000;

unsafe extern "C" {
    /// The variadic logger implemented in C (src/master/logger_shim.c).
    fn locogear_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// The logger to put into `fmi2CallbackFunctions`.
pub(crate) fn c_logger() -> CallbackLogger {
    locogear_fmi2_logger
}

/// One message an FMU sent to the logger.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// instanceName as the FMU passed it.
    pub instance: String,
    /// Status the FMU attached.
    pub status: Status,
    /// Log category.
    pub category: String,
    /// The formatted message.
    pub message: String,
    /// The message was longer than [`LOG_BUFFER_BYTES`] - 1 bytes and was cut.
    pub truncated: bool,
}

impl std::fmt::Display for LogRecord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "[{}] {} {}: {}",
            self.status, self.instance, self.category, self.message
        )
    }
}

/// The messages of one instance, shared between the FMU's callback and the importer.
#[derive(Debug, Default, Clone)]
pub struct LogSink {
    records: Arc<Mutex<VecDeque<LogRecord>>>,
}

impl LogSink {
    fn lock(&self) -> std::sync::MutexGuard<'_, VecDeque<LogRecord>> {
        lock_records(&self.records)
    }

    /// Append one record, dropping the oldest past [`MAX_LOG_RECORDS`].
    pub fn push(&self, record: LogRecord) {
        push_record(&self.records, record);
    }

    /// A copy of every record kept.
    pub fn records(&self) -> Vec<LogRecord> {
        self.lock().iter().cloned().collect()
    }

    /// The last `n` records as display lines.
    pub(crate) fn last_lines(&self, n: usize) -> Vec<String> {
        let records = self.lock();
        let skip = records.len().saturating_sub(n);
        records.iter().skip(skip).map(ToString::to_string).collect()
    }
}

/// The non-variadic callback the C shim calls with a finished message.
pub(crate) type ForwardFn = extern "C" fn(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    truncated: c_int,
);

/// The component environment handed to the FMU. Layout shared with `struct locogear_log_env` in
/// logger_shim.c.
#[repr(C)]
pub(crate) struct LogEnv {
    forward: ForwardFn,
    ctx: *mut c_void,
}

/// Owns the environment pointer given to one FMU instance and a reference to the sink it writes
/// to. It must outlive the instance (the FMU may log in fmi2FreeInstance), so
/// [`super::FmuInstance`] drops it last.
pub(crate) struct LogChannel {
    /// From `Box::into_raw`; freed in `Drop`. Its `ctx` is an `Arc::into_raw` of the sink's
    /// records, released in `Drop` too.
    env: *mut LogEnv,
    sink: LogSink,
}

impl LogChannel {
    /// A channel writing into `sink`.
    pub(crate) fn new(sink: LogSink) -> Self {
        let ctx = Arc::into_raw(Arc::clone(&sink.records))
            .cast_mut()
            .cast::<c_void>();
        let env = Box::into_raw(Box::new(LogEnv { forward, ctx }));
        Self { env, sink }
    }

    /// The `fmi2ComponentEnvironment` pointer (stable until the channel is dropped).
    pub(crate) fn env_ptr(&self) -> *mut c_void {
        self.env.cast::<c_void>()
    }

    /// The sink.
    pub(crate) fn sink(&self) -> &LogSink {
        &self.sink
    }
}

impl Drop for LogChannel {
    fn drop(&mut self) {
        // SAFETY: `env` came from Box::into_raw in `new` and is freed only here; its `ctx` came
        // from Arc::into_raw of a `Mutex<VecDeque<LogRecord>>` and is released exactly once here.
        unsafe {
            let env = Box::from_raw(self.env);
            drop(Arc::from_raw(
                env.ctx.cast_const().cast::<Mutex<VecDeque<LogRecord>>>(),
            ));
        }
    }
}

/// Copy a C string the FMU passed (null becomes "").
///
/// # Safety
/// `ptr` is null or points to a NUL-terminated string valid for the duration of the call.
unsafe fn owned(ptr: *const c_char) -> String {
    if ptr.is_null() {
        String::new()
    } else {
        // SAFETY: non-null and NUL-terminated by the caller's contract.
        unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned()
    }
}

extern "C" fn forward(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    truncated: c_int,
) {
    if ctx.is_null() {
        return;
    }
    // SAFETY: ctx is the Arc'd record store of the `LogChannel` that created this environment;
    // the channel holds that strong count until after the FMU instance is freed, so it is alive
    // whenever the FMU can log. Only a shared reference is formed; the Mutex synchronises.
    let records = unsafe { &*ctx.cast_const().cast::<Mutex<VecDeque<LogRecord>>>() };
    // SAFETY: the shim passes the FMU's instance and category strings (null or NUL-terminated,
    // valid during the logger call per FMI 2.0) and its own NUL-terminated buffer.
    let (instance, category, message) =
        unsafe { (owned(instance), owned(category), owned(message)) };
    push_record(
        records,
        LogRecord {
            instance,
            status: Status::from_raw(status),
            category,
            message,
            truncated: truncated != 0,
        },
    );
}

fn lock_records(
    records: &Mutex<VecDeque<LogRecord>>,
) -> std::sync::MutexGuard<'_, VecDeque<LogRecord>> {
    // A poisoned lock only means another thread panicked while pushing; the data is fine.
    records.lock().unwrap_or_else(|p| p.into_inner())
}

fn push_record(records: &Mutex<VecDeque<LogRecord>>, record: LogRecord) {
    let mut records = lock_records(records);
    if records.len() == MAX_LOG_RECORDS {
        records.pop_front();
    }
    records.push_back(record);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Calls the C shim directly with printf formats: vsnprintf's output is the reference.
    #[test]
    fn shim_formats_and_truncates() {
        let sink = LogSink::default();
        let channel = LogChannel::new(sink.clone());
        let long = "x".repeat(3 * LOG_BUFFER_BYTES);
        let long_c = std::ffi::CString::new(long).unwrap();
        // SAFETY: every pointer is a valid NUL-terminated string and the variadic arguments match
        // the format (%d int, %s char*, %g double).
        unsafe {
            locogear_fmi2_logger(
                channel.env_ptr(),
                c"inst".as_ptr(),
                1,
                c"logAll".as_ptr(),
                c"n=%d s=%s g=%g".as_ptr(),
                42 as c_int,
                c"abc".as_ptr(),
                0.25f64,
            );
            locogear_fmi2_logger(
                channel.env_ptr(),
                std::ptr::null(),
                0,
                std::ptr::null(),
                c"%s".as_ptr(),
                long_c.as_ptr(),
            );
        }
        let records = sink.records();
        assert_eq!(records[0].message, "n=42 s=abc g=0.25");
        assert_eq!(
            (records[0].status, records[0].truncated),
            (Status::Warning, false)
        );
        assert_eq!(records[0].instance, "inst");
        assert_eq!(records[1].message.len(), LOG_BUFFER_BYTES - 1);
        assert!(records[1].truncated);
        assert_eq!(records[1].instance, "");
        drop(channel);
    }
}
