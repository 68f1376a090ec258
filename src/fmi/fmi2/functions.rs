//! The one list of the 34 FMI 2.0 common and Co-Simulation functions (FMI 2.0.4 sections 2.1 and 4):
//! each one's C name, the call states it is allowed in (section 4.2.4's table, as bits of
//! [`super::calls`]) and its C signature. Everything else that names the functions is made from it:
//!
//! - `fmi2_functions!(@list [export MODEL])`: the 34 unmangled exports of one model
//!   ([`crate::export_fmi2`]), each calling the generic function of the same name in [`super::exports`];
//! - `fmi2_functions!(@list [calls])`: [`super::calls::Function`], its names and allowed states;
//! - `fmi2_functions!(@list [loader])`: the importer's table of function pointers (`Api`, resolved by
//!   name) and `FUNCTION_NAMES` (src/tools/fmu.rs, the command line's and the tests' loader).
//!
//! The signatures name the types of [`super::types`], which each expansion site imports.

/// The list, and its three expansions (see the module documentation).
#[macro_export]
macro_rules! fmi2_functions {
    (@list $mode:tt) => {
        $crate::fmi2_functions! { @emit $mode
            fmi2GetTypesPlatform [ANY] () -> *const ::std::ffi::c_char;
            fmi2GetVersion [ANY] () -> *const ::std::ffi::c_char;
            fmi2SetDebugLogging [LIVE | STEP_IN_PROGRESS]
                (c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status;
            fmi2Instantiate [START_AND_END]
                (instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, fmuResourceLocation: fmi2String,
                 functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component;
            fmi2FreeInstance [LIVE | FATAL] (c: fmi2Component) -> ();
            fmi2SetupExperiment [INSTANTIATED]
                (c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real,
                 stopTimeDefined: fmi2Boolean, stopTime: fmi2Real) -> fmi2Status;
            fmi2EnterInitializationMode [INSTANTIATED] (c: fmi2Component) -> fmi2Status;
            fmi2ExitInitializationMode [INITIALIZATION_MODE] (c: fmi2Component) -> fmi2Status;
            fmi2Terminate [STEP_COMPLETE | STEP_FAILED] (c: fmi2Component) -> fmi2Status;
            fmi2Reset [LIVE] (c: fmi2Component) -> fmi2Status;
            fmi2GetReal [READABLE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status;
            fmi2GetInteger [READABLE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status;
            fmi2GetBoolean [READABLE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status;
            fmi2GetString [READABLE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status;
            fmi2SetReal [INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status;
            fmi2SetInteger [INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status;
            fmi2SetBoolean [INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status;
            fmi2SetString [INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status;
            fmi2GetFMUstate [LIVE] (c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
            fmi2SetFMUstate [LIVE] (c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status;
            fmi2FreeFMUstate [LIVE] (c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
            fmi2SerializedFMUstateSize [LIVE] (c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status;
            fmi2SerializeFMUstate [LIVE]
                (c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status;
            fmi2DeSerializeFMUstate [LIVE]
                (c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
            fmi2GetDirectionalDerivative [READABLE]
                (c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: usize,
                 vKnown_ref: *const fmi2ValueReference, nKnown: usize, dvKnown: *const fmi2Real,
                 dvUnknown: *mut fmi2Real) -> fmi2Status;
            fmi2SetRealInputDerivatives [INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer,
                 value: *const fmi2Real) -> fmi2Status;
            fmi2GetRealOutputDerivatives [STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR]
                (c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer,
                 value: *mut fmi2Real) -> fmi2Status;
            fmi2DoStep [STEP_COMPLETE]
                (c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real,
                 noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status;
            fmi2CancelStep [STEP_IN_PROGRESS] (c: fmi2Component) -> fmi2Status;
            fmi2GetStatus [STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED]
                (c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status;
            fmi2GetRealStatus [STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED]
                (c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status;
            fmi2GetIntegerStatus [STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED]
                (c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status;
            fmi2GetBooleanStatus [STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED]
                (c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status;
            fmi2GetStringStatus [STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED]
                (c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status;
        }
    };

    (@emit [export $model:ty] $( $name:ident [$($allowed:tt)*] ( $($arg:ident : $ty:ty),* ) -> $ret:ty ; )*) => {
        $(
            #[unsafe(no_mangle)]
            #[allow(clippy::unused_unit)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the importer keeps the FMI 2.0 contract for these arguments; the generic
                // function checks every pointer before it forms a reference from it.
                unsafe { $crate::fmi::fmi2::exports::$name::<$model>($($arg),*) }
            }
        )*
    };

    (@emit [calls] $( $name:ident [$($allowed:tt)*] ( $($arg:ident : $ty:ty),* ) -> $ret:ty ; )*) => {
        /// Every FMI 2.0 common and Co-Simulation function, by its C name.
        #[allow(non_camel_case_types)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Function {
            $($name,)*
        }

        impl Function {
            /// Every function, in the list's order.
            pub const ALL: [Function; [$(stringify!($name)),*].len()] = [$(Function::$name),*];

            /// The states in which the standard allows the call (FMI 2.0.4 section 4.2.4), as bits.
            pub fn allowed(self) -> u16 {
                match self {
                    $(Function::$name => $($allowed)*,)*
                }
            }

            /// The C name, for messages.
            pub fn name(self) -> &'static str {
                match self {
                    $(Function::$name => stringify!($name),)*
                }
            }
        }
    };

    (@emit [loader] $( $name:ident [$($allowed:tt)*] ( $($arg:ident : $ty:ty),* ) -> $ret:ty ; )*) => {
        /// The FMU's functions, resolved by name.
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $name: unsafe extern "C" fn($($ty),*) -> $ret,)*
        }

        /// Names of the 34 functions every FMI 2.0 Co-Simulation binary exports.
        pub const FUNCTION_NAMES: [&str; [$(stringify!($name)),*].len()] = [$(stringify!($name)),*];

        impl Api {
            /// Every function through `resolve` (the symbol's address of a name, or why not).
            ///
            /// # Safety
            /// Each address `resolve` returns must be the function of that name with the FMI 2.0 signature.
            pub unsafe fn resolve(
                resolve: impl Fn(&str) -> Result<*mut ::std::ffi::c_void, String>,
            ) -> Result<Api, String> {
                Ok(Api {
                    $($name: {
                        let p = resolve(stringify!($name))?;
                        // SAFETY: a non-NULL code address of this function (the caller's promise).
                        unsafe {
                            ::std::mem::transmute::<*mut ::std::ffi::c_void, unsafe extern "C" fn($($ty),*) -> $ret>(p)
                        }
                    },)*
                })
            }
        }
    };
}
