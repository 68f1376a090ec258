//! The one list of the 75 functions of the FMI 3.0 C API (fmi3Functions.h: common, Model Exchange,
//! Co-Simulation and Scheduled Execution): each one's C name, the Co-Simulation states it is allowed in (FMI
//! 3.0 sections 3.1 and 4.2's state machines, as bits of [`super::calls`]; a Model Exchange or Scheduled
//! Execution function carries the bit of its interface instead, and is refused as such) and its C
//! signature. Everything else that names the functions is made from it:
//!
//! - `fmi3_functions!(@list [export MODEL])`: the 75 unmangled exports of one model
//!   ([`crate::export_fmi3`]), each calling the generic function of the same name in [`super::exports`];
//! - `fmi3_functions!(@list [calls])`: [`super::calls::Function`], its names and allowed states;
//! - `fmi3_functions!(@list [loader])`: the importer's table of function pointers (`Api`, resolved by
//!   name) and `FUNCTION_NAMES` (tests/common/fmu3.rs, the tests' FMI 3.0 loader).
//!
//! The signatures name the types of [`super::types`], which each expansion site imports. Booleans that
//! arrive through pointers are `fmi3BooleanByte` (u8), never Rust `bool` (see [`super::types`]).

/// The list, and its three expansions (see the module documentation).
#[macro_export]
macro_rules! fmi3_functions {
    (@list $mode:tt) => {
        $crate::fmi3_functions! { @emit $mode
            // Inquire version numbers and set debug logging
            fmi3GetVersion [ANY] () -> *const ::std::ffi::c_char;
            fmi3SetDebugLogging [LIVE]
                (instance: fmi3Instance, loggingOn: fmi3Boolean, nCategories: usize, categories: *const fmi3String) -> fmi3Status;
            // Creation and destruction of FMU instances
            fmi3InstantiateModelExchange [START | MODEL_EXCHANGE]
                (instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean,
                 loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment,
                 logMessage: Option<fmi3LogMessageCallback>) -> fmi3Instance;
            fmi3InstantiateCoSimulation [START]
                (instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean,
                 loggingOn: fmi3Boolean, eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean,
                 requiredIntermediateVariables: *const fmi3ValueReference, nRequiredIntermediateVariables: usize,
                 instanceEnvironment: fmi3InstanceEnvironment, logMessage: Option<fmi3LogMessageCallback>,
                 intermediateUpdate: Option<fmi3IntermediateUpdateCallback>) -> fmi3Instance;
            fmi3InstantiateScheduledExecution [START | SCHEDULED_EXECUTION]
                (instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean,
                 loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment,
                 logMessage: Option<fmi3LogMessageCallback>, clockUpdate: Option<fmi3ClockUpdateCallback>,
                 lockPreemption: Option<fmi3LockPreemptionCallback>,
                 unlockPreemption: Option<fmi3UnlockPreemptionCallback>) -> fmi3Instance;
            fmi3FreeInstance [LIVE | FATAL] (instance: fmi3Instance) -> ();
            // Enter and exit initialization mode, enter event mode, terminate and reset
            fmi3EnterInitializationMode [INSTANTIATED]
                (instance: fmi3Instance, toleranceDefined: fmi3Boolean, tolerance: fmi3Float64, startTime: fmi3Float64,
                 stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64) -> fmi3Status;
            fmi3ExitInitializationMode [INITIALIZATION_MODE] (instance: fmi3Instance) -> fmi3Status;
            fmi3EnterEventMode [STEP_MODE] (instance: fmi3Instance) -> fmi3Status;
            fmi3Terminate [EVENT_MODE | STEP_MODE | RECONFIGURATION_MODE] (instance: fmi3Instance) -> fmi3Status;
            fmi3Reset [LIVE] (instance: fmi3Instance) -> fmi3Status;
            // Getting and setting variable values
            fmi3GetFloat32 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3Float32, nValues: usize) -> fmi3Status;
            fmi3GetFloat64 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3GetInt8 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3Int8, nValues: usize) -> fmi3Status;
            fmi3GetUInt8 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3UInt8, nValues: usize) -> fmi3Status;
            fmi3GetInt16 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3Int16, nValues: usize) -> fmi3Status;
            fmi3GetUInt16 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3UInt16, nValues: usize) -> fmi3Status;
            fmi3GetInt32 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3Int32, nValues: usize) -> fmi3Status;
            fmi3GetUInt32 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3UInt32, nValues: usize) -> fmi3Status;
            fmi3GetInt64 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3Int64, nValues: usize) -> fmi3Status;
            fmi3GetUInt64 [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3UInt64, nValues: usize) -> fmi3Status;
            fmi3GetBoolean [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3BooleanByte, nValues: usize) -> fmi3Status;
            fmi3GetString [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3String, nValues: usize) -> fmi3Status;
            fmi3GetBinary [READABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize) -> fmi3Status;
            fmi3GetClock [EVENT_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *mut fmi3BooleanByte) -> fmi3Status;
            fmi3SetFloat32 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3Float32, nValues: usize) -> fmi3Status;
            fmi3SetFloat64 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3SetInt8 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3Int8, nValues: usize) -> fmi3Status;
            fmi3SetUInt8 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3UInt8, nValues: usize) -> fmi3Status;
            fmi3SetInt16 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3Int16, nValues: usize) -> fmi3Status;
            fmi3SetUInt16 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3UInt16, nValues: usize) -> fmi3Status;
            fmi3SetInt32 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3Int32, nValues: usize) -> fmi3Status;
            fmi3SetUInt32 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3UInt32, nValues: usize) -> fmi3Status;
            fmi3SetInt64 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3Int64, nValues: usize) -> fmi3Status;
            fmi3SetUInt64 [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3UInt64, nValues: usize) -> fmi3Status;
            fmi3SetBoolean [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3BooleanByte, nValues: usize) -> fmi3Status;
            fmi3SetString [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3String, nValues: usize) -> fmi3Status;
            fmi3SetBinary [SETTABLE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 valueSizes: *const usize, values: *const fmi3Binary, nValues: usize) -> fmi3Status;
            fmi3SetClock [EVENT_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 values: *const fmi3BooleanByte) -> fmi3Status;
            // Getting variable dependency information
            fmi3GetNumberOfVariableDependencies [INFORMED]
                (instance: fmi3Instance, valueReference: fmi3ValueReference, nDependencies: *mut usize) -> fmi3Status;
            fmi3GetVariableDependencies [INFORMED]
                (instance: fmi3Instance, dependent: fmi3ValueReference, elementIndicesOfDependent: *mut usize,
                 independents: *mut fmi3ValueReference, elementIndicesOfIndependents: *mut usize,
                 dependencyKinds: *mut fmi3DependencyKind, nDependencies: usize) -> fmi3Status;
            // Getting and setting the internal FMU state
            fmi3GetFMUState [LIVE] (instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3SetFMUState [LIVE] (instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
            fmi3FreeFMUState [LIVE] (instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3SerializedFMUStateSize [LIVE]
                (instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status;
            fmi3SerializeFMUState [LIVE]
                (instance: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
            fmi3DeserializeFMUState [LIVE]
                (instance: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status;
            // Getting partial derivatives
            fmi3GetDirectionalDerivative [DERIVABLE]
                (instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize,
                 knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize,
                 sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status;
            fmi3GetAdjointDerivative [DERIVABLE]
                (instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize,
                 knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize,
                 sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status;
            // Entering and exiting the Configuration or Reconfiguration Mode
            fmi3EnterConfigurationMode [INSTANTIATED | EVENT_MODE | STEP_MODE] (instance: fmi3Instance) -> fmi3Status;
            fmi3ExitConfigurationMode [CONFIGURATION_MODE | RECONFIGURATION_MODE] (instance: fmi3Instance) -> fmi3Status;
            // Clock related functions
            fmi3GetIntervalDecimal [INITIALIZATION_MODE | EVENT_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            fmi3GetIntervalFraction [INITIALIZATION_MODE | EVENT_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            fmi3GetShiftDecimal [INITIALIZATION_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 shifts: *mut fmi3Float64) -> fmi3Status;
            fmi3GetShiftFraction [INITIALIZATION_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) -> fmi3Status;
            fmi3SetIntervalDecimal [INITIALIZATION_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 intervals: *const fmi3Float64) -> fmi3Status;
            fmi3SetIntervalFraction [INITIALIZATION_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
            fmi3SetShiftDecimal [INITIALIZATION_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 shifts: *const fmi3Float64) -> fmi3Status;
            fmi3SetShiftFraction [INITIALIZATION_MODE]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
            fmi3EvaluateDiscreteStates [EVENT_MODE] (instance: fmi3Instance) -> fmi3Status;
            fmi3UpdateDiscreteStates [EVENT_MODE]
                (instance: fmi3Instance, discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                 nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                 nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) -> fmi3Status;
            // Model Exchange
            fmi3EnterContinuousTimeMode [MODEL_EXCHANGE] (instance: fmi3Instance) -> fmi3Status;
            fmi3CompletedIntegratorStep [MODEL_EXCHANGE]
                (instance: fmi3Instance, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean,
                 terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
            fmi3SetTime [MODEL_EXCHANGE] (instance: fmi3Instance, time: fmi3Float64) -> fmi3Status;
            fmi3SetContinuousStates [MODEL_EXCHANGE]
                (instance: fmi3Instance, continuousStates: *const fmi3Float64, nContinuousStates: usize) -> fmi3Status;
            fmi3GetContinuousStateDerivatives [MODEL_EXCHANGE]
                (instance: fmi3Instance, derivatives: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
            fmi3GetEventIndicators [MODEL_EXCHANGE]
                (instance: fmi3Instance, eventIndicators: *mut fmi3Float64, nEventIndicators: usize) -> fmi3Status;
            fmi3GetContinuousStates [MODEL_EXCHANGE]
                (instance: fmi3Instance, continuousStates: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
            fmi3GetNominalsOfContinuousStates [MODEL_EXCHANGE]
                (instance: fmi3Instance, nominals: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
            fmi3GetNumberOfEventIndicators [MODEL_EXCHANGE]
                (instance: fmi3Instance, nEventIndicators: *mut usize) -> fmi3Status;
            fmi3GetNumberOfContinuousStates [MODEL_EXCHANGE]
                (instance: fmi3Instance, nContinuousStates: *mut usize) -> fmi3Status;
            // Co-Simulation
            fmi3EnterStepMode [EVENT_MODE] (instance: fmi3Instance) -> fmi3Status;
            fmi3GetOutputDerivatives [STEP_MODE | INTERMEDIATE_UPDATE_MODE | TERMINATED | ERROR]
                (instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                 orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3DoStep [STEP_MODE]
                (instance: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64,
                 noSetFMUStatePriorToCurrentPoint: fmi3Boolean, eventHandlingNeeded: *mut fmi3Boolean,
                 terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean,
                 lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status;
            // Scheduled Execution
            fmi3ActivateModelPartition [SCHEDULED_EXECUTION]
                (instance: fmi3Instance, clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> fmi3Status;
        }
    };

    (@emit [export $model:ty] $( $name:ident [$($allowed:tt)*] ( $($arg:ident : $ty:ty),* ) -> $ret:ty ; )*) => {
        $(
            #[unsafe(no_mangle)]
            #[allow(clippy::unused_unit, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the importer keeps the FMI 3.0 contract for these arguments; the generic
                // function checks every pointer before it forms a reference from it.
                unsafe { $crate::fmi::fmi3::exports::$name::<$model>($($arg),*) }
            }
        )*
    };

    (@emit [calls] $( $name:ident [$($allowed:tt)*] ( $($arg:ident : $ty:ty),* ) -> $ret:ty ; )*) => {
        /// Every function of the FMI 3.0 C API, by its C name.
        #[allow(non_camel_case_types)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Function {
            $($name,)*
        }

        impl Function {
            /// Every function, in the list's order.
            pub const ALL: [Function; [$(stringify!($name)),*].len()] = [$(Function::$name),*];

            /// The Co-Simulation states in which the standard allows the call, as bits (with the bit of
            /// another interface for its own functions).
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

        /// Names of the 75 functions every FMI 3.0 binary exports.
        pub const FUNCTION_NAMES: [&str; [$(stringify!($name)),*].len()] = [$(stringify!($name)),*];

        impl Api {
            /// Every function through `resolve` (the symbol's address of a name, or why not).
            ///
            /// # Safety
            /// Each address `resolve` returns must be the function of that name with the FMI 3.0 signature.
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
