//! Loading an FMU's shared library with `dlopen` and resolving its FMI 2.0 functions.

use std::ffi::{CStr, CString, c_void};
use std::path::{Path, PathBuf};

use super::fmi2::Fmi2Api;

/// Why a shared library could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LibraryError {
    /// dlopen failed (file missing, wrong architecture, unresolved dependencies...).
    #[error("cannot load {path}: {message}")]
    Open {
        /// The library path.
        path: PathBuf,
        /// dlerror()'s text.
        message: String,
    },
    /// A required FMI 2.0 function is not exported.
    #[error("{path} does not export the FMI 2.0 function {function}")]
    MissingFunction {
        /// The library path.
        path: PathBuf,
        /// The C name of the missing function.
        function: &'static str,
    },
}

/// An open shared library and its 34 FMI 2.0 functions. `dlclose` on drop.
pub(crate) struct Library {
    handle: *mut c_void,
    api: Fmi2Api,
    path: PathBuf,
}

fn last_dl_error() -> String {
    // SAFETY: dlerror returns null or a NUL-terminated string owned by libc, valid until the next
    // dl* call on this thread; it is copied at once.
    unsafe {
        let text = libc::dlerror();
        if text.is_null() {
            "unknown dlopen error".to_string()
        } else {
            CStr::from_ptr(text).to_string_lossy().into_owned()
        }
    }
}

impl Library {
    /// `dlopen(path, RTLD_NOW | RTLD_LOCAL)` and resolve every FMI 2.0 function.
    ///
    /// RTLD_LOCAL keeps the FMU's symbols out of the global namespace, so several FMUs that all
    /// export `fmi2DoStep` can be loaded side by side; RTLD_NOW reports unresolved dependencies
    /// here rather than in the middle of a run.
    pub(crate) fn open(path: &Path) -> Result<Self, LibraryError> {
        let open_err = |message: String| LibraryError::Open {
            path: path.to_path_buf(),
            message,
        };
        let c_path = CString::new(path.as_os_str().as_encoded_bytes())
            .map_err(|_| open_err("path contains a NUL byte".into()))?;
        // SAFETY: c_path is a valid NUL-terminated string. Loading runs the library's
        // initialisers: this is the trust an importer must place in an FMU binary.
        let handle = unsafe { libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(open_err(last_dl_error()));
        }
        let lookup = |name: &'static str| -> *mut c_void {
            let Ok(c_name) = CString::new(name) else {
                return std::ptr::null_mut();
            };
            // SAFETY: handle is a live dlopen handle and c_name a valid C string.
            unsafe { libc::dlsym(handle, c_name.as_ptr()) }
        };
        // SAFETY: the binary sits at binaries/linux64/<modelIdentifier>.so of an FMI 2.0 FMU,
        // whose exported fmi2* symbols are defined by the standard with these signatures.
        match unsafe { Fmi2Api::resolve(lookup) } {
            Ok(api) => Ok(Self {
                handle,
                api,
                path: path.to_path_buf(),
            }),
            Err(function) => {
                // SAFETY: handle is live and not used after this.
                unsafe { libc::dlclose(handle) };
                Err(LibraryError::MissingFunction {
                    path: path.to_path_buf(),
                    function,
                })
            }
        }
    }

    /// The resolved functions.
    pub(crate) fn api(&self) -> &Fmi2Api {
        &self.api
    }

    /// The path the library was loaded from.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: handle came from a successful dlopen and is closed once. Every instance created
        // from this library holds an Rc to it, so none is alive any more.
        unsafe { libc::dlclose(self.handle) };
    }
}
