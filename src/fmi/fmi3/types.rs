//! The C types of the FMI 3.0 headers (fmi3PlatformTypes.h, fmi3FunctionTypes.h), as the importer's side
//! lays them out on Linux x86_64 and aarch64 (and Windows x64).
//!
//! - Enumerations that arrive from C (`fmi3DependencyKind`, `fmi3IntervalQualifier`) are plain `c_int`: a
//!   value outside the enumeration must be refused with a message, not be undefined behaviour.
//! - `fmi3Boolean` is C99 `bool`, which Rust's `bool` matches in size, alignment and call ABI: by value it
//!   is `bool`. But a Rust `bool` holding any byte other than 0 or 1 is undefined behaviour, and memory the
//!   importer owns may hold any byte: Booleans that arrive *through pointers* (the values of
//!   fmi3SetBoolean, the `earlyReturnRequested` an intermediate update answers) are read as
//!   [`fmi3BooleanByte`], `u8`, non-zero taken as true (C's truth).
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99 `bool`, passed by value.
pub type fmi3Boolean = bool;
/// An `fmi3Boolean` in memory the importer owns (see the module documentation): any byte, non-zero = true.
pub type fmi3BooleanByte = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C99 `bool`, as [`fmi3Boolean`]; arrays of it are read as [`fmi3BooleanByte`].
pub type fmi3Clock = bool;

pub const fmi3True: fmi3Boolean = true;
pub const fmi3False: fmi3Boolean = false;

/// `fmi3Status`, as returned to the importer.
pub type fmi3Status = c_int;
pub const fmi3OK: fmi3Status = 0;
pub const fmi3Warning: fmi3Status = 1;
pub const fmi3Discard: fmi3Status = 2;
pub const fmi3Error: fmi3Status = 3;
pub const fmi3Fatal: fmi3Status = 4;

/// `fmi3DependencyKind` (fmi3GetVariableDependencies).
pub type fmi3DependencyKind = c_int;
pub const fmi3Independent: fmi3DependencyKind = 0;
pub const fmi3Constant: fmi3DependencyKind = 1;
pub const fmi3Fixed: fmi3DependencyKind = 2;
pub const fmi3Tunable: fmi3DependencyKind = 3;
pub const fmi3Discrete: fmi3DependencyKind = 4;
pub const fmi3Dependent: fmi3DependencyKind = 5;

/// `fmi3IntervalQualifier` (fmi3GetInterval*).
pub type fmi3IntervalQualifier = c_int;
pub const fmi3IntervalNotYetKnown: fmi3IntervalQualifier = 0;
pub const fmi3IntervalUnchanged: fmi3IntervalQualifier = 1;
pub const fmi3IntervalChanged: fmi3IntervalQualifier = 2;

/// `fmi3LogMessageCallback`: not variadic in FMI 3.0 (the message is the text itself, never a format).
pub type fmi3LogMessageCallback = unsafe extern "C" fn(
    instanceEnvironment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
);

/// `fmi3IntermediateUpdateCallback`: the FMU tells the importer it reached `intermediateUpdateTime` inside
/// fmi3DoStep; the importer may ask for an early return through the two out-pointers (the Boolean one read
/// as a byte: module documentation).
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    instanceEnvironment: fmi3InstanceEnvironment,
    intermediateUpdateTime: fmi3Float64,
    intermediateVariableSetRequested: fmi3Boolean,
    intermediateVariableGetAllowed: fmi3Boolean,
    intermediateStepFinished: fmi3Boolean,
    canReturnEarly: fmi3Boolean,
    earlyReturnRequested: *mut fmi3BooleanByte,
    earlyReturnTime: *mut fmi3Float64,
);

/// `fmi3ClockUpdateCallback` (Scheduled Execution; never called here).
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback`, `fmi3UnlockPreemptionCallback` (Scheduled Execution; never called here).
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

/// The text of an `fmi3Status`, for messages.
pub fn status_name(s: fmi3Status) -> &'static str {
    match s {
        fmi3OK => "fmi3OK",
        fmi3Warning => "fmi3Warning",
        fmi3Discard => "fmi3Discard",
        fmi3Error => "fmi3Error",
        fmi3Fatal => "fmi3Fatal",
        _ => "unknown status",
    }
}
