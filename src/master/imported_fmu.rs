//! The safe importer API: [`Fmu`] (an unpacked, loaded FMU) and [`FmuInstance`] (one
//! co-simulation slave made from it).
//!
//! Resources are released in the order FMI requires: each instance is freed with
//! `fmi2FreeInstance` (its saved states first), then, when the last instance and the last [`Fmu`]
//! handle are gone, the library is closed with `dlclose`, then the temporary folder is deleted.

use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::rc::Rc;

use super::archive::{self, ArchiveError, UnpackBudget, UnpackLimits};
use super::fmi2::{self, CallbackFunctions, Status};
use super::library::{Library, LibraryError};
use super::logger::{LogChannel, LogRecord, LogSink, c_logger};
use super::model_description::{ModelDescription, ModelDescriptionError, ScalarVariable};
use crate::fmi2_schema::{Value, VarType};

/// Log lines quoted in an error message.
const LOG_LINES_IN_ERRORS: usize = 5;

/// Why an FMU could not be loaded or a call on it failed.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The archive was refused or could not be unpacked.
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    /// The archive has no modelDescription.xml at its root.
    #[error("{fmu}: no modelDescription.xml at the root of the archive")]
    MissingModelDescription {
        /// The FMU file.
        fmu: PathBuf,
    },
    /// modelDescription.xml could not be read (the source names the file and what is wrong).
    #[error("{fmu}")]
    ModelDescription {
        /// The FMU file.
        fmu: PathBuf,
        /// The parse error.
        source: ModelDescriptionError,
    },
    /// fmiVersion is not 2.x.
    #[error("{fmu}: fmiVersion = {found:?}: this importer supports FMI 2.0 only")]
    UnsupportedFmiVersion {
        /// The FMU file.
        fmu: PathBuf,
        /// The fmiVersion found.
        found: String,
    },
    /// The FMU has no CoSimulation element.
    #[error("{fmu}: not a Co-Simulation FMU (no <CoSimulation> element)")]
    NotCoSimulation {
        /// The FMU file.
        fmu: PathBuf,
    },
    /// The archive has no binary for this platform.
    #[error("{fmu}: no binary {expected} for this platform in the archive")]
    MissingBinary {
        /// The FMU file.
        fmu: PathBuf,
        /// Path inside the archive that was expected.
        expected: String,
    },
    /// The binary's real path (symbolic links resolved) is not inside the unpacked folder.
    #[error(
        "{fmu}: the binary {expected} resolves to {resolved}, outside the unpacked FMU; refused"
    )]
    LibraryOutsidePackage {
        /// The FMU file.
        fmu: PathBuf,
        /// Path inside the archive.
        expected: String,
        /// Where it resolves to.
        resolved: PathBuf,
    },
    /// The shared library could not be loaded or lacks a function.
    #[error(transparent)]
    Library(#[from] LibraryError),
    /// fmi2Instantiate returned null.
    #[error("{component}: fmi2Instantiate returned NULL{}", log_suffix(.log))]
    InstantiateFailed {
        /// Instance name.
        component: String,
        /// The last log lines of the instance.
        log: Vec<String>,
    },
    /// An FMI call returned a status other than fmi2OK.
    #[error("{component}: {call} returned {status}{}", log_suffix(.log))]
    Call {
        /// Instance name.
        component: String,
        /// C name of the function.
        call: &'static str,
        /// Status returned.
        status: Status,
        /// The last log lines of the instance.
        log: Vec<String>,
    },
    /// No variable of that name.
    #[error("{component}: no variable named {variable:?}")]
    UnknownVariable {
        /// Instance (or FMU model) name.
        component: String,
        /// Requested name.
        variable: String,
    },
    /// A variable was accessed with the wrong type.
    #[error("{component}: variable {variable:?} is {found}, not {expected}")]
    WrongType {
        /// Instance name.
        component: String,
        /// Variable name.
        variable: String,
        /// The type the caller used.
        expected: VarType,
        /// The type declared in modelDescription.xml.
        found: VarType,
    },
    /// An argument cannot be passed to C (length mismatch, NUL byte, foreign state).
    #[error("{component}: {call}: {what}")]
    InvalidArgument {
        /// Instance name.
        component: String,
        /// C name of the function.
        call: &'static str,
        /// What is wrong.
        what: String,
    },
}

fn log_suffix(log: &[String]) -> String {
    if log.is_empty() {
        String::new()
    } else {
        format!("; last log lines: {}", log.join(" | "))
    }
}

/// Contents of a loaded FMU. Field order is drop order: library before folder.
struct FmuInner {
    library: Library,
    model_description: ModelDescription,
    source: PathBuf,
    dir: tempfile::TempDir,
}

/// An FMI 2.0 Co-Simulation FMU: unpacked into a private temporary folder, modelDescription.xml
/// parsed, shared library loaded. Cheap to clone (shared handle); every instance keeps it alive.
#[derive(Clone)]
pub struct Fmu {
    inner: Rc<FmuInner>,
}

/// Options of [`Fmu::instantiate`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct InstanceOptions {
    /// `visible` argument of fmi2Instantiate.
    pub visible: bool,
    /// `loggingOn` argument of fmi2Instantiate (FMUs log errors regardless).
    pub logging_on: bool,
    /// Treat fmi2Warning as success (the warning stays in the log). Off by default: every
    /// status other than fmi2OK is an error.
    pub accept_warnings: bool,
}

/// The platform folder and library suffix of FMI 2.0 binaries for this build.
fn platform_binary(model_identifier: &str) -> String {
    format!("binaries/linux64/{model_identifier}.so")
}

/// `binary` with every symbolic link resolved, when that lies inside `root` (also resolved);
/// otherwise `Err` with where it leads.
fn resolved_inside(root: &Path, binary: &Path) -> Result<PathBuf, PathBuf> {
    let resolved = std::fs::canonicalize(binary).map_err(|_| binary.to_path_buf())?;
    match std::fs::canonicalize(root) {
        Ok(root) if resolved.starts_with(&root) => Ok(resolved),
        _ => Err(resolved),
    }
}

/// `file://` URI of a folder, percent-encoding everything but unreserved characters and '/'.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in path.as_os_str().as_encoded_bytes() {
        if byte.is_ascii_alphanumeric() || b"-._~/".contains(byte) {
            uri.push(char::from(*byte));
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    uri
}

impl Fmu {
    /// Load an FMU with the default [`UnpackLimits`].
    pub fn load(path: &Path) -> Result<Self, FmuError> {
        Self::load_with(path, &UnpackLimits::default())
    }

    /// Unpack `path` (with `limits`), parse its modelDescription.xml and load
    /// `binaries/linux64/<modelIdentifier>.so`.
    pub fn load_with(path: &Path, limits: &UnpackLimits) -> Result<Self, FmuError> {
        Self::load_in(path, path, &UnpackBudget::new(*limits))
    }

    /// As [`Fmu::load_with`], counting the unpacked bytes against `budget` (shared with the other
    /// archives of the command); errors name the FMU `shown`.
    ///
    /// The modelIdentifier is a C identifier (checked by [`ModelDescription::parse`]) and the
    /// binary's canonical path must lie inside the unpacked folder: nothing outside the FMU is
    /// ever opened with `dlopen`.
    pub fn load_in(path: &Path, shown: &Path, budget: &UnpackBudget) -> Result<Self, FmuError> {
        let fmu = shown.to_path_buf();
        let dir = archive::unpack_with(path, shown, budget)?;
        let xml = std::fs::read(dir.path().join("modelDescription.xml"))
            .map_err(|_| FmuError::MissingModelDescription { fmu: fmu.clone() })?;
        let xml = String::from_utf8_lossy(&xml);
        let model_description =
            ModelDescription::parse(&xml).map_err(|source| FmuError::ModelDescription {
                fmu: fmu.clone(),
                source,
            })?;
        if !model_description.fmi_version.starts_with("2.") {
            return Err(FmuError::UnsupportedFmiVersion {
                fmu,
                found: model_description.fmi_version,
            });
        }
        let Some(cs) = &model_description.co_simulation else {
            return Err(FmuError::NotCoSimulation { fmu });
        };
        let expected = platform_binary(&cs.model_identifier);
        let binary = dir.path().join(&expected);
        if !binary.is_file() {
            return Err(FmuError::MissingBinary { fmu, expected });
        }
        let binary = resolved_inside(dir.path(), &binary).map_err(|resolved| {
            FmuError::LibraryOutsidePackage {
                fmu: fmu.clone(),
                expected: expected.clone(),
                resolved,
            }
        })?;
        let library = Library::open(&binary)?;
        Ok(Self {
            inner: Rc::new(FmuInner {
                library,
                model_description,
                source: path.to_path_buf(),
                dir,
            }),
        })
    }

    /// The parsed modelDescription.xml.
    pub fn model_description(&self) -> &ModelDescription {
        &self.inner.model_description
    }

    /// The .fmu file it was loaded from.
    pub fn source(&self) -> &Path {
        &self.inner.source
    }

    /// The private folder the archive was unpacked into (deleted when the FMU is dropped).
    pub fn unpacked_dir(&self) -> &Path {
        self.inner.dir.path()
    }

    /// The loaded shared library's path.
    pub fn library_path(&self) -> &Path {
        self.inner.library.path()
    }

    /// Create one co-simulation instance called `instance_name` (fmi2Instantiate with the GUID
    /// of the modelDescription and `file://<folder>/resources` as resource location).
    pub fn instantiate(
        &self,
        instance_name: &str,
        options: InstanceOptions,
    ) -> Result<FmuInstance, FmuError> {
        let invalid = |what: &str| FmuError::InvalidArgument {
            component: instance_name.to_string(),
            call: "fmi2Instantiate",
            what: what.to_string(),
        };
        let name_c = CString::new(instance_name).map_err(|_| invalid("name contains NUL"))?;
        let guid_c = CString::new(self.model_description().guid.as_str())
            .map_err(|_| invalid("guid contains NUL"))?;
        let resources = file_uri(&self.unpacked_dir().join("resources"));
        let resources_c = CString::new(resources).map_err(|_| invalid("path contains NUL"))?;
        let channel = LogChannel::new(LogSink::default());
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(c_logger()),
            allocate_memory: Some(libc::calloc),
            free_memory: Some(libc::free),
            step_finished: None,
            component_environment: channel.env_ptr(),
        });
        let api = self.inner.library.api();
        // SAFETY: all strings are valid NUL-terminated C strings that outlive the call; the
        // callbacks struct and the environment it points to are boxed and kept in the instance
        // until after fmi2FreeInstance, as FMI 2.0 requires of the importer.
        let component = unsafe {
            (api.instantiate)(
                name_c.as_ptr(),
                fmi2::FMI2_CO_SIMULATION,
                guid_c.as_ptr(),
                resources_c.as_ptr(),
                &*callbacks,
                fmi_bool(options.visible),
                fmi_bool(options.logging_on),
            )
        };
        if component.is_null() {
            return Err(FmuError::InstantiateFailed {
                component: instance_name.to_string(),
                log: channel.sink().last_lines(LOG_LINES_IN_ERRORS),
            });
        }
        Ok(FmuInstance {
            core: Rc::new(InstanceCore {
                component,
                name: instance_name.to_string(),
                accept_warnings: options.accept_warnings,
                _name_c: name_c,
                _callbacks: callbacks,
                channel,
                fmu: self.clone(),
            }),
        })
    }
}

fn fmi_bool(value: bool) -> fmi2::Boolean {
    if value {
        fmi2::FMI2_TRUE
    } else {
        fmi2::FMI2_FALSE
    }
}

/// The FMU instance and everything it points to. Dropping it frees the instance first; the field
/// order then drops the callbacks, the log channel and last the FMU handle (library, folder).
struct InstanceCore {
    component: fmi2::Component,
    name: String,
    accept_warnings: bool,
    _name_c: CString,
    /// Read by the FMU through the pointer passed to fmi2Instantiate; kept until after free.
    _callbacks: Box<CallbackFunctions>,
    channel: LogChannel,
    fmu: Fmu,
}

impl Drop for InstanceCore {
    fn drop(&mut self) {
        // SAFETY: component came from a successful fmi2Instantiate of this library (kept alive
        // by self.fmu) and is freed once; the callbacks and log environment are still alive.
        unsafe { (self.fmu.inner.library.api().free_instance)(self.component) };
    }
}

/// A saved FMU state (fmi2GetFMUstate). Freed with fmi2FreeFMUstate on drop; keeps its instance
/// alive until then.
pub struct FmuState {
    core: Rc<InstanceCore>,
    ptr: fmi2::FmuStatePtr,
}

impl Drop for FmuState {
    fn drop(&mut self) {
        // SAFETY: ptr was produced for this component by fmi2GetFMUstate or
        // fmi2DeSerializeFMUstate and is freed once; the instance is alive (we hold an Rc).
        unsafe {
            (self.core.fmu.inner.library.api().free_fmu_state)(self.core.component, &mut self.ptr)
        };
    }
}

/// One co-simulation slave. All calls return `Err` naming the instance, the C function and the
/// status, with the last log lines, when the FMU does not answer fmi2OK.
pub struct FmuInstance {
    core: Rc<InstanceCore>,
}

impl FmuInstance {
    /// Instance name.
    pub fn name(&self) -> &str {
        &self.core.name
    }

    /// The FMU this instance was made from.
    pub fn fmu(&self) -> &Fmu {
        &self.core.fmu
    }

    /// Every log record kept so far (oldest first).
    pub fn log(&self) -> Vec<LogRecord> {
        self.core.channel.sink().records()
    }

    /// The variable called `name` in the modelDescription.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmuError> {
        self.core
            .fmu
            .model_description()
            .variable(name)
            .ok_or_else(|| FmuError::UnknownVariable {
                component: self.core.name.clone(),
                variable: name.to_string(),
            })
    }

    fn api(&self) -> &fmi2::Fmi2Api {
        self.core.fmu.inner.library.api()
    }

    fn check(&self, call: &'static str, raw: fmi2::RawStatus) -> Result<(), FmuError> {
        let status = Status::from_raw(raw);
        if status == Status::Ok || (status == Status::Warning && self.core.accept_warnings) {
            return Ok(());
        }
        Err(FmuError::Call {
            component: self.core.name.clone(),
            call,
            status,
            log: self.core.channel.sink().last_lines(LOG_LINES_IN_ERRORS),
        })
    }

    fn invalid(&self, call: &'static str, what: impl Into<String>) -> FmuError {
        FmuError::InvalidArgument {
            component: self.core.name.clone(),
            call,
            what: what.into(),
        }
    }

    fn check_lengths(&self, call: &'static str, vrs: usize, values: usize) -> Result<(), FmuError> {
        if vrs == values {
            Ok(())
        } else {
            Err(self.invalid(call, format!("{vrs} value references but {values} values")))
        }
    }

    /// fmi2SetDebugLogging for the given categories (all categories when empty).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), FmuError> {
        let call = "fmi2SetDebugLogging";
        let owned = categories
            .iter()
            .map(|c| CString::new(*c).map_err(|_| self.invalid(call, "category contains NUL")))
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<fmi2::FmiString> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: component is live; ptrs holds ptrs.len() valid C strings that outlive the call.
        let raw = unsafe {
            (self.api().set_debug_logging)(
                self.core.component,
                fmi_bool(on),
                ptrs.len(),
                ptrs.as_ptr(),
            )
        };
        self.check(call, raw)
    }

    /// fmi2SetupExperiment: optional tolerance, start time, optional stop time (s).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time_s: f64,
        stop_time_s: Option<f64>,
    ) -> Result<(), FmuError> {
        // SAFETY: component is live; scalar arguments only.
        let raw = unsafe {
            (self.api().setup_experiment)(
                self.core.component,
                fmi_bool(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time_s,
                fmi_bool(stop_time_s.is_some()),
                stop_time_s.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", raw)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        // SAFETY: component is live.
        let raw = unsafe { (self.api().enter_initialization_mode)(self.core.component) };
        self.check("fmi2EnterInitializationMode", raw)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        // SAFETY: component is live.
        let raw = unsafe { (self.api().exit_initialization_mode)(self.core.component) };
        self.check("fmi2ExitInitializationMode", raw)
    }

    /// fmi2DoStep from `current_time_s` over `step_s` (noSetFMUStatePriorToCurrentPoint = true:
    /// this master never rolls back).
    pub fn do_step(&mut self, current_time_s: f64, step_s: f64) -> Result<(), FmuError> {
        // SAFETY: component is live; scalar arguments only.
        let raw = unsafe {
            (self.api().do_step)(self.core.component, current_time_s, step_s, fmi2::FMI2_TRUE)
        };
        self.check("fmi2DoStep", raw)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        // SAFETY: component is live.
        let raw = unsafe { (self.api().terminate)(self.core.component) };
        self.check("fmi2Terminate", raw)
    }

    /// fmi2Reset.
    pub fn reset(&mut self) -> Result<(), FmuError> {
        // SAFETY: component is live.
        let raw = unsafe { (self.api().reset)(self.core.component) };
        self.check("fmi2Reset", raw)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        self.check_lengths("fmi2SetReal", vrs.len(), values.len())?;
        // SAFETY: component is live; both arrays have vrs.len() elements.
        let raw = unsafe {
            (self.api().set_real)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetReal", raw)
    }

    /// fmi2GetReal into `out` (same length as `vrs`).
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        self.check_lengths("fmi2GetReal", vrs.len(), out.len())?;
        // SAFETY: component is live; both arrays have vrs.len() elements, out is writable.
        let raw = unsafe {
            (self.api().get_real)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", raw)
    }

    /// fmi2SetInteger.
    pub(crate) fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        self.check_lengths("fmi2SetInteger", vrs.len(), values.len())?;
        // SAFETY: component is live; both arrays have vrs.len() elements.
        let raw = unsafe {
            (self.api().set_integer)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetInteger", raw)
    }

    /// fmi2GetInteger into `out`.
    pub(crate) fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        self.check_lengths("fmi2GetInteger", vrs.len(), out.len())?;
        // SAFETY: component is live; both arrays have vrs.len() elements, out is writable.
        let raw = unsafe {
            (self.api().get_integer)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
            )
        };
        self.check("fmi2GetInteger", raw)
    }

    /// fmi2SetBoolean.
    pub(crate) fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        self.check_lengths("fmi2SetBoolean", vrs.len(), values.len())?;
        let raw_values: Vec<fmi2::Boolean> = values.iter().map(|v| fmi_bool(*v)).collect();
        // SAFETY: component is live; both arrays have vrs.len() elements.
        let raw = unsafe {
            (self.api().set_boolean)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                raw_values.as_ptr(),
            )
        };
        self.check("fmi2SetBoolean", raw)
    }

    /// fmi2GetBoolean into `out`.
    pub(crate) fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        self.check_lengths("fmi2GetBoolean", vrs.len(), out.len())?;
        let mut raw_values = vec![fmi2::FMI2_FALSE; vrs.len()];
        // SAFETY: component is live; both arrays have vrs.len() elements, raw_values is writable.
        let raw = unsafe {
            (self.api().get_boolean)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                raw_values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetBoolean", raw)?;
        for (o, r) in out.iter_mut().zip(raw_values) {
            *o = r != fmi2::FMI2_FALSE;
        }
        Ok(())
    }

    /// fmi2SetString.
    pub(crate) fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmuError> {
        let call = "fmi2SetString";
        self.check_lengths(call, vrs.len(), values.len())?;
        let owned = values
            .iter()
            .map(|v| CString::new(*v).map_err(|_| self.invalid(call, "value contains NUL")))
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<fmi2::FmiString> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: component is live; ptrs holds vrs.len() valid C strings that outlive the call
        // (the FMU copies them, FMI 2.0 section 2.1.7).
        let raw = unsafe {
            (self.api().set_string)(self.core.component, vrs.as_ptr(), vrs.len(), ptrs.as_ptr())
        };
        self.check(call, raw)
    }

    /// fmi2GetString (the strings are copied at once: the FMU's buffers live only until its
    /// next call).
    pub(crate) fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, FmuError> {
        let mut ptrs: Vec<fmi2::FmiString> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: component is live; both arrays have vrs.len() elements, ptrs is writable.
        let raw = unsafe {
            (self.api().get_string)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                ptrs.as_mut_ptr(),
            )
        };
        self.check("fmi2GetString", raw)?;
        Ok(ptrs
            .into_iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: after fmi2OK each entry points to a NUL-terminated string owned by
                    // the FMU, valid until the next call on this instance; copied here.
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect())
    }

    fn typed_variable(&self, name: &str, expected: VarType) -> Result<u32, FmuError> {
        let variable = self.variable(name)?;
        let compatible = variable.class.var_type == expected
            || (expected == VarType::Integer && variable.class.var_type == VarType::Enumeration);
        if compatible {
            Ok(variable.value_reference)
        } else {
            Err(FmuError::WrongType {
                component: self.core.name.clone(),
                variable: name.to_string(),
                expected,
                found: variable.class.var_type,
            })
        }
    }

    /// Set one variable by name, with the type its value carries.
    pub fn set_value(&mut self, name: &str, value: &Value) -> Result<(), FmuError> {
        let vr = [self.typed_variable(name, value.var_type())?];
        match value {
            Value::Real(v) => self.set_real(&vr, &[*v]),
            Value::Integer(v) => self.set_integer(&vr, &[*v]),
            Value::Boolean(v) => self.set_boolean(&vr, &[*v]),
            Value::String(v) => self.set_string(&vr, &[v.as_str()]),
        }
    }

    /// Get one variable by name, with its declared type.
    pub fn get_value(&mut self, name: &str) -> Result<Value, FmuError> {
        let variable = self.variable(name)?;
        let (vr, var_type) = ([variable.value_reference], variable.class.var_type);
        self.get_value_by_ref(vr[0], var_type)
    }

    /// Get one variable by value reference and type.
    pub(crate) fn get_value_by_ref(
        &mut self,
        vr: u32,
        var_type: VarType,
    ) -> Result<Value, FmuError> {
        let vrs = [vr];
        Ok(match var_type {
            VarType::Real => {
                let mut out = [0.0];
                self.get_real(&vrs, &mut out)?;
                Value::Real(out[0])
            }
            VarType::Integer | VarType::Enumeration => {
                let mut out = [0];
                self.get_integer(&vrs, &mut out)?;
                Value::Integer(out[0])
            }
            VarType::Boolean => {
                let mut out = [false];
                self.get_boolean(&vrs, &mut out)?;
                Value::Boolean(out[0])
            }
            VarType::String => Value::String(self.get_string(&vrs)?.remove(0)),
        })
    }

    /// Set a Real variable by name.
    pub fn set_real_by_name(&mut self, name: &str, value: f64) -> Result<(), FmuError> {
        let vr = self.typed_variable(name, VarType::Real)?;
        self.set_real(&[vr], &[value])
    }

    /// Get a Real variable by name.
    pub fn get_real_by_name(&mut self, name: &str) -> Result<f64, FmuError> {
        let vr = self.typed_variable(name, VarType::Real)?;
        let mut out = [0.0];
        self.get_real(&[vr], &mut out)?;
        Ok(out[0])
    }

    /// Get an Integer (or Enumeration) variable by name.
    pub fn get_integer_by_name(&mut self, name: &str) -> Result<i32, FmuError> {
        let vr = self.typed_variable(name, VarType::Integer)?;
        let mut out = [0];
        self.get_integer(&[vr], &mut out)?;
        Ok(out[0])
    }

    /// Get a Boolean variable by name.
    pub fn get_boolean_by_name(&mut self, name: &str) -> Result<bool, FmuError> {
        let vr = self.typed_variable(name, VarType::Boolean)?;
        let mut out = [false];
        self.get_boolean(&[vr], &mut out)?;
        Ok(out[0])
    }

    /// Set a String variable by name.
    pub fn set_string_by_name(&mut self, name: &str, value: &str) -> Result<(), FmuError> {
        let vr = self.typed_variable(name, VarType::String)?;
        self.set_string(&[vr], &[value])
    }

    /// Get a String variable by name.
    pub fn get_string_by_name(&mut self, name: &str) -> Result<String, FmuError> {
        let vr = self.typed_variable(name, VarType::String)?;
        Ok(self.get_string(&[vr])?.remove(0))
    }

    /// fmi2GetFMUstate: a snapshot of the instance.
    pub fn get_state(&mut self) -> Result<FmuState, FmuError> {
        let mut ptr: fmi2::FmuStatePtr = std::ptr::null_mut();
        // SAFETY: component is live; ptr is a writable slot (null asks for a new state).
        let raw = unsafe { (self.api().get_fmu_state)(self.core.component, &mut ptr) };
        self.check("fmi2GetFMUstate", raw)?;
        Ok(FmuState {
            core: Rc::clone(&self.core),
            ptr,
        })
    }

    fn own_state(&self, call: &'static str, state: &FmuState) -> Result<(), FmuError> {
        if Rc::ptr_eq(&state.core, &self.core) {
            Ok(())
        } else {
            Err(self.invalid(
                call,
                format!("the state belongs to instance {:?}", state.core.name),
            ))
        }
    }

    /// fmi2SetFMUstate: restore a snapshot taken from this instance.
    pub fn set_state(&mut self, state: &FmuState) -> Result<(), FmuError> {
        self.own_state("fmi2SetFMUstate", state)?;
        // SAFETY: component is live and state.ptr is one of its states, not yet freed.
        let raw = unsafe { (self.api().set_fmu_state)(self.core.component, state.ptr) };
        self.check("fmi2SetFMUstate", raw)
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, FmuError> {
        self.own_state("fmi2SerializeFMUstate", state)?;
        let mut size = 0usize;
        // SAFETY: component is live, state.ptr is its state, size is writable.
        let raw = unsafe {
            (self.api().serialized_fmu_state_size)(self.core.component, state.ptr, &mut size)
        };
        self.check("fmi2SerializedFMUstateSize", raw)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: bytes has exactly `size` writable bytes, as the FMU asked for.
        let raw = unsafe {
            (self.api().serialize_fmu_state)(
                self.core.component,
                state.ptr,
                bytes.as_mut_ptr().cast::<fmi2::Byte>(),
                size,
            )
        };
        self.check("fmi2SerializeFMUstate", raw)?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate: a state of this instance from bytes made by
    /// [`FmuInstance::serialize_state`].
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, FmuError> {
        let mut ptr: fmi2::FmuStatePtr = std::ptr::null_mut();
        // SAFETY: component is live; bytes is readable for bytes.len() bytes; ptr is writable.
        let raw = unsafe {
            (self.api().deserialize_fmu_state)(
                self.core.component,
                bytes.as_ptr().cast::<fmi2::Byte>(),
                bytes.len(),
                &mut ptr,
            )
        };
        self.check("fmi2DeSerializeFMUstate", raw)?;
        Ok(FmuState {
            core: Rc::clone(&self.core),
            ptr,
        })
    }
}

/// Input and output derivatives (FMI 2.0.4 section 4.2.1: canInterpolateInputs,
/// maxOutputDerivativeOrder).
impl FmuInstance {
    /// fmi2SetRealInputDerivatives: derivative `orders[i]` (>= 1) of input `vrs[i]` at the
    /// current communication point is `values[i]`.
    pub(crate) fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), FmuError> {
        self.check_lengths("fmi2SetRealInputDerivatives", vrs.len(), orders.len())?;
        self.check_lengths("fmi2SetRealInputDerivatives", vrs.len(), values.len())?;
        // SAFETY: component is live; the three arrays have vrs.len() elements.
        let raw = unsafe {
            (self.api().set_real_input_derivatives)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetRealInputDerivatives", raw)
    }

    /// fmi2GetRealOutputDerivatives into `out`: derivative `orders[i]` (>= 1) of output `vrs[i]`
    /// at the current communication point.
    pub(crate) fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), FmuError> {
        self.check_lengths("fmi2GetRealOutputDerivatives", vrs.len(), orders.len())?;
        self.check_lengths("fmi2GetRealOutputDerivatives", vrs.len(), out.len())?;
        // SAFETY: component is live; the three arrays have vrs.len() elements, out is writable.
        let raw = unsafe {
            (self.api().get_real_output_derivatives)(
                self.core.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        self.check("fmi2GetRealOutputDerivatives", raw)
    }
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("source", &self.inner.source)
            .field("model_name", &self.inner.model_description.model_name)
            .finish()
    }
}

impl std::fmt::Debug for FmuInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuInstance")
            .field("name", &self.core.name)
            .field("fmu", &self.core.fmu)
            .finish()
    }
}

impl std::fmt::Debug for FmuState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuState")
            .field("instance", &self.core.name)
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_binary_must_resolve_inside_the_unpacked_folder() {
        let root = tempfile::tempdir().unwrap();
        let outside = tempfile::tempdir().unwrap();
        let real = root.path().join("inside.so");
        std::fs::write(&real, b"x").unwrap();
        let foreign = outside.path().join("evil.so");
        std::fs::write(&foreign, b"x").unwrap();
        let link = root.path().join("link.so");
        std::os::unix::fs::symlink(&foreign, &link).unwrap();
        assert_eq!(
            resolved_inside(root.path(), &real).unwrap(),
            std::fs::canonicalize(&real).unwrap()
        );
        assert_eq!(
            resolved_inside(root.path(), &link).unwrap_err(),
            std::fs::canonicalize(&foreign).unwrap()
        );
        let dotted = root
            .path()
            .join("../")
            .join(outside.path().file_name().unwrap());
        let dotted = dotted.join("evil.so");
        assert!(resolved_inside(root.path(), &dotted).is_err());
    }
}
