//! C types of the FMI 2.0 interface as the importer sees them (fmi2TypesPlatform.h,
//! fmi2FunctionTypes.h of the FMI 2.0.x standard) and the table of the 34 functions.

use std::ffi::{c_char, c_void};

// The C types are spelled once, in the export layer's `ffi` module; the importer uses the same
// definitions under shorter names.
pub use crate::fmi::ffi::{
    fmi2Boolean as Boolean, fmi2Byte as Byte, fmi2CoSimulation as FMI2_CO_SIMULATION,
    fmi2Component as Component, fmi2ComponentEnvironment as ComponentEnvironment,
    fmi2FMUstate as FmuStatePtr, fmi2False as FMI2_FALSE, fmi2Integer as Integer, fmi2Real as Real,
    fmi2Status as RawStatus, fmi2StatusKind as StatusKind, fmi2String as FmiString,
    fmi2True as FMI2_TRUE, fmi2Type as FmiType, fmi2ValueReference as ValueReference,
};

/// An `fmi2Status` value returned by an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// fmi2OK
    Ok,
    /// fmi2Warning
    Warning,
    /// fmi2Discard
    Discard,
    /// fmi2Error
    Error,
    /// fmi2Fatal
    Fatal,
    /// fmi2Pending
    Pending,
    /// A value outside the enum (a broken FMU).
    Unknown(i32),
}

impl Status {
    /// Decode the C value.
    pub(crate) fn from_raw(raw: RawStatus) -> Self {
        match raw {
            0 => Self::Ok,
            1 => Self::Warning,
            2 => Self::Discard,
            3 => Self::Error,
            4 => Self::Fatal,
            5 => Self::Pending,
            other => Self::Unknown(other),
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Ok => f.write_str("fmi2OK"),
            Self::Warning => f.write_str("fmi2Warning"),
            Self::Discard => f.write_str("fmi2Discard"),
            Self::Error => f.write_str("fmi2Error"),
            Self::Fatal => f.write_str("fmi2Fatal"),
            Self::Pending => f.write_str("fmi2Pending"),
            Self::Unknown(v) => write!(f, "fmi2Status({v})"),
        }
    }
}

/// `fmi2CallbackLogger`: variadic in C; only the C shim implements it.
pub(crate) type CallbackLogger =
    unsafe extern "C" fn(ComponentEnvironment, FmiString, RawStatus, FmiString, FmiString, ...);
/// `fmi2CallbackAllocateMemory`.
pub(crate) type CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub(crate) type CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`.
pub(crate) type StepFinished = unsafe extern "C" fn(ComponentEnvironment, RawStatus);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    /// Logger (the C shim).
    pub logger: Option<CallbackLogger>,
    /// calloc.
    pub allocate_memory: Option<CallbackAllocateMemory>,
    /// free.
    pub free_memory: Option<CallbackFreeMemory>,
    /// Null: the importer never runs asynchronous steps.
    pub step_finished: Option<StepFinished>,
    /// Points to the instance's [`crate::master::logger`] environment.
    pub component_environment: ComponentEnvironment,
}

/// Declares the function table: field name, exported C symbol and signature, once each.
macro_rules! fmi2_functions {
    ($( $field:ident = $symbol:literal : fn($($arg:ty),*) $(-> $ret:ty)? ; )*) => {
        /// The 34 FMI 2.0 functions (25 common, 9 co-simulation) resolved from one shared library.
        #[derive(Clone, Copy)]
        pub struct Fmi2Api {
            $(
                #[doc = concat!("`", $symbol, "`")]
                pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,
            )*
        }

        /// The C names of every function in [`Fmi2Api`], in table order.
        pub const FUNCTION_NAMES: &[&str] = &[$($symbol),*];

        impl Fmi2Api {
            /// Resolve every function with `lookup` (which returns the symbol address or null); the
            /// first missing one is returned as `Err(name)`.
            ///
            /// # Safety
            /// Each non-null address returned by `lookup` must be a function with the FMI 2.0
            /// signature of that name (the library claims to be an FMI 2.0 binary).
            pub unsafe fn resolve(
                mut lookup: impl FnMut(&'static str) -> *mut c_void,
            ) -> Result<Self, &'static str> {
                Ok(Self {
                    $(
                        $field: {
                            let address = lookup($symbol);
                            if address.is_null() {
                                return Err($symbol);
                            }
                            // SAFETY: the caller guarantees that a non-null address of this symbol
                            // is a function of this signature; fn pointers and data pointers have
                            // the same size on the platforms FMI binaries exist for.
                            unsafe {
                                std::mem::transmute::<
                                    *mut c_void,
                                    unsafe extern "C" fn($($arg),*) $(-> $ret)?,
                                >(address)
                            }
                        },
                    )*
                })
            }
        }
    };
}

fmi2_functions! {
    get_types_platform = "fmi2GetTypesPlatform": fn() -> *const c_char;
    get_version = "fmi2GetVersion": fn() -> *const c_char;
    set_debug_logging = "fmi2SetDebugLogging": fn(Component, Boolean, usize, *const FmiString) -> RawStatus;
    instantiate = "fmi2Instantiate": fn(FmiString, FmiType, FmiString, FmiString, *const CallbackFunctions, Boolean, Boolean) -> Component;
    free_instance = "fmi2FreeInstance": fn(Component);
    setup_experiment = "fmi2SetupExperiment": fn(Component, Boolean, Real, Real, Boolean, Real) -> RawStatus;
    enter_initialization_mode = "fmi2EnterInitializationMode": fn(Component) -> RawStatus;
    exit_initialization_mode = "fmi2ExitInitializationMode": fn(Component) -> RawStatus;
    terminate = "fmi2Terminate": fn(Component) -> RawStatus;
    reset = "fmi2Reset": fn(Component) -> RawStatus;
    get_real = "fmi2GetReal": fn(Component, *const ValueReference, usize, *mut Real) -> RawStatus;
    get_integer = "fmi2GetInteger": fn(Component, *const ValueReference, usize, *mut Integer) -> RawStatus;
    get_boolean = "fmi2GetBoolean": fn(Component, *const ValueReference, usize, *mut Boolean) -> RawStatus;
    get_string = "fmi2GetString": fn(Component, *const ValueReference, usize, *mut FmiString) -> RawStatus;
    set_real = "fmi2SetReal": fn(Component, *const ValueReference, usize, *const Real) -> RawStatus;
    set_integer = "fmi2SetInteger": fn(Component, *const ValueReference, usize, *const Integer) -> RawStatus;
    set_boolean = "fmi2SetBoolean": fn(Component, *const ValueReference, usize, *const Boolean) -> RawStatus;
    set_string = "fmi2SetString": fn(Component, *const ValueReference, usize, *const FmiString) -> RawStatus;
    get_fmu_state = "fmi2GetFMUstate": fn(Component, *mut FmuStatePtr) -> RawStatus;
    set_fmu_state = "fmi2SetFMUstate": fn(Component, FmuStatePtr) -> RawStatus;
    free_fmu_state = "fmi2FreeFMUstate": fn(Component, *mut FmuStatePtr) -> RawStatus;
    serialized_fmu_state_size = "fmi2SerializedFMUstateSize": fn(Component, FmuStatePtr, *mut usize) -> RawStatus;
    serialize_fmu_state = "fmi2SerializeFMUstate": fn(Component, FmuStatePtr, *mut Byte, usize) -> RawStatus;
    deserialize_fmu_state = "fmi2DeSerializeFMUstate": fn(Component, *const Byte, usize, *mut FmuStatePtr) -> RawStatus;
    get_directional_derivative = "fmi2GetDirectionalDerivative": fn(Component, *const ValueReference, usize, *const ValueReference, usize, *const Real, *mut Real) -> RawStatus;
    set_real_input_derivatives = "fmi2SetRealInputDerivatives": fn(Component, *const ValueReference, usize, *const Integer, *const Real) -> RawStatus;
    get_real_output_derivatives = "fmi2GetRealOutputDerivatives": fn(Component, *const ValueReference, usize, *const Integer, *mut Real) -> RawStatus;
    do_step = "fmi2DoStep": fn(Component, Real, Real, Boolean) -> RawStatus;
    cancel_step = "fmi2CancelStep": fn(Component) -> RawStatus;
    get_status = "fmi2GetStatus": fn(Component, StatusKind, *mut RawStatus) -> RawStatus;
    get_real_status = "fmi2GetRealStatus": fn(Component, StatusKind, *mut Real) -> RawStatus;
    get_integer_status = "fmi2GetIntegerStatus": fn(Component, StatusKind, *mut Integer) -> RawStatus;
    get_boolean_status = "fmi2GetBooleanStatus": fn(Component, StatusKind, *mut Boolean) -> RawStatus;
    get_string_status = "fmi2GetStringStatus": fn(Component, StatusKind, *mut FmiString) -> RawStatus;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FMI 2.0 defines 25 common and 9 co-simulation functions (FMI 2.0.4 sections 2.1 and 4.2).
    #[test]
    fn table_has_all_34_functions_once() {
        assert_eq!(FUNCTION_NAMES.len(), 34);
        let mut sorted = FUNCTION_NAMES.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), 34);
    }
}
