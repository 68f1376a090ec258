//! The 75 functions of the FMI 3.0 C API, exported unmangled from the cdylib beside FMI 2.0's 34: FMI 3.0
//! Co-Simulation over the same core, everything else refused with fmi3Error (NULL from an instantiation)
//! and the reason logged.
//!
//! Each is a few lines: check the pointers, check the call state against the function's allowed states,
//! run the instance method inside `catch_unwind`, and map its result to a status (a refusal is logged,
//! answered with fmi3Error and puts the instance into the Error state). No panic crosses the boundary; no
//! array is read or written beyond the count the importer passed.
//!
//! What this face refuses, and why (the model description says the same):
//!
//! - Model Exchange and Scheduled Execution: instantiation returns NULL; their functions are refused as
//!   functions of an interface this FMU does not provide.
//! - Clocks, intervals and shifts: no Clock variables. Configuration Mode: no structural parameters.
//! - Float32, Int8, UInt8, Int16, UInt16, UInt32, Int64, UInt64, Binary and String: no variables of these
//!   types (the message names the value reference and its actual type).
//! - Arrays: every variable is a scalar, so `nValues` must equal `nValueReferences`.
//! - Directional, adjoint and output derivatives, fmi3EvaluateDiscreteStates, the variable-dependency
//!   inquiries (the dependencies are in modelDescription.xml's ModelStructure).
//!
//! # The instance handle, and calls from inside the intermediate-update callback
//!
//! fmi3DoStep calls the importer's `intermediateUpdate` callback while the step runs (at the end of
//! internal steps, at located events), and the importer may call back into the FMU from it (the standard's
//! Intermediate Update Mode). The core's [`Instance`] is then mutably borrowed by the running step, so a
//! second `&mut Instance` formed by the inner call would alias it: undefined behaviour, whatever the inner
//! call does. So an `fmi3Instance` does not point to the core's instance: it points to a face-owned
//! [`Handle`] (`repr(C)`, marker first) that holds a `busy` flag, the settings of the instantiation and,
//! in a separate allocation, the core's instance. Every call reads the marker through the raw pointer,
//! forms only a *shared* reference to the handle, and swaps `busy` to true before it forms the one
//! `&mut Instance` (through the raw pointer the handle keeps), back to false after. A call that finds
//! `busy` set (a call back from the callback, or from the importer's logger, or from another thread
//! breaking the FMI contract) never touches the instance: it is refused with fmi3Error, logged through
//! the importer's logger copy the handle keeps (stderr without one), and the running call continues unchanged.
//! The FMU declares no intermediate variables (`intermediateVariableGetAllowed` and
//! `intermediateVariableSetRequested` are always false), so the standard allows no such call anyway.
#![allow(non_snake_case, non_upper_case_globals, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use super::calls::{Function, WORDS};
use super::description::TIME_VALUE_REFERENCE;
use super::types::*;
use crate::fmi::core::boundary::{self, ArrayNames, marker, panic_text, text};
use crate::fmi::core::instance::{Answer, Instance, OK, Scalar, Wire, guid_matches};
use crate::fmi::core::log::{self, Logger, Sink, c_text};
use crate::fmi::core::model::FmiModel;
use crate::fmi::core::snapshot::{Snapshot, face_refusal, serialized_size};
use crate::fmi::core::state::CallState;
use crate::fmi::core::status::Status;
use crate::fmi::core::step::StepWatch;
use crate::fmi::core::uri;

/// The core's status as FMI 3.0's.
pub fn fmi3_status(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3OK,
        Status::Warning => fmi3Warning,
        Status::Discard => fmi3Discard,
        Status::Error => fmi3Error,
        Status::Fatal => fmi3Fatal,
    }
}

/// An fmi3Boolean in the importer's memory is a byte: any non-zero value is true (see [`super::types`]).
impl Wire<bool> for fmi3BooleanByte {
    fn into_core(self) -> bool {
        self != 0
    }
    fn from_core(value: bool) -> fmi3BooleanByte {
        u8::from(value)
    }
}

/// Mixed into a model's markers for this face's objects, so an FMI 2.0 instance or FMU state of the same
/// binary is refused by this face (and the other way round) before anything else of it is read.
const FACE_MARK: u64 = u64::from_le_bytes(*b"fmi3face");

fn handle_magic<M: FmiModel>() -> u64 {
    M::INSTANCE_MAGIC ^ FACE_MARK
}

fn state_magic<M: FmiModel>() -> u64 {
    M::SNAPSHOT_MAGIC ^ FACE_MARK
}

/// What the importer gave at fmi3InstantiateCoSimulation, kept beside (not inside) the core's instance.
pub struct Face {
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub intermediate: Option<fmi3IntermediateUpdateCallback>,
    pub log_message: Option<fmi3LogMessageCallback>,
    pub environment: fmi3InstanceEnvironment,
    /// Whether the importer's logger gets the debug categories (logEvents, logCalls); warnings and errors
    /// reach it always, as the FMI 2.0 face sends them. Shared with the logger's sink.
    pub logging: Arc<AtomicBool>,
    pub logging_on_at_start: bool,
}

/// What an `fmi3Instance` points to (module documentation). `repr(C)` with the marker first: checking a
/// foreign pointer reads its first 8 bytes only.
#[repr(C)]
pub struct Handle<M: FmiModel> {
    magic: u64,
    /// A call is running on this instance: every other call is refused without touching it.
    busy: AtomicBool,
    pub face: Face,
    /// The core's instance, made by `Box::into_raw`; a `&mut` to it exists only while `busy` is set.
    instance: *mut Instance<M>,
}

/// The importer's `fmi3LogMessageCallback`, with its environment; stderr while logging is off.
struct Fmi3Sink {
    callback: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
    logging: Arc<AtomicBool>,
    identifier: &'static str,
    instance_name: String,
}

impl Sink for Fmi3Sink {
    fn send(&self, status: Status, category: &str, message: &str) {
        match self.callback {
            // warnings and errors always (the logStatusWarning and logStatusError categories say so), the
            // debug categories while logging is on
            Some(callback) if status >= Status::Warning || self.logging.load(Ordering::Relaxed) => {
                let category = c_text(category);
                let message = c_text(message);
                // SAFETY: the importer gave this function for exactly this use; both strings are valid and
                // NUL-terminated across the call (FMI 3.0's logger is not variadic: no format is read).
                unsafe { callback(self.environment, fmi3_status(status), category.as_ptr(), message.as_ptr()) }
            }
            _ if status >= Status::Warning => {
                eprintln!("{} ({}): [{category}] {message}", self.identifier, self.instance_name)
            }
            _ => {}
        }
    }
}

/// Sends a refusal when there is no instance (instantiation): through the importer's logger if it gave one
/// and logging is on, else on stderr.
fn log_without_instance<M: FmiModel>(
    callback: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
    logging_on: bool,
    message: &str,
) {
    let _ = logging_on; // an error is always sent (logStatusError)
    match callback {
        Some(callback) => {
            let category = c_text(log::STATUS_ERROR);
            let message = c_text(message);
            // SAFETY: as in Fmi3Sink::send.
            unsafe { callback(environment, fmi3Error, category.as_ptr(), message.as_ptr()) }
        }
        _ => report_without_logger::<M>(message),
    }
}

/// Last-resort report when there is no instance (hence no logger) to report through.
fn report_without_logger<M: FmiModel>(message: &str) {
    eprintln!("{}: {message}", M::IDENTIFIER);
}

/// The handle an `fmi3Instance` points to, or `None` (reported on stderr) for NULL or a foreign pointer.
///
/// # Safety
/// A non-NULL `instance` is, by the FMI contract, a pointer an instantiation returned and fmi3FreeInstance
/// has not yet freed; its marker is read before any reference to it is formed.
unsafe fn handle<'a, M: FmiModel>(instance: fmi3Instance, f: Function) -> Option<&'a Handle<M>> {
    if instance.is_null() {
        report_without_logger::<M>(&format!("{}: the instance (fmi3Instance) is NULL; answered fmi3Error", f.name()));
        return None;
    }
    // SAFETY: see above.
    let mark = unsafe { marker(instance) };
    if mark != handle_magic::<M>() {
        let what = if mark == M::INSTANCE_MAGIC {
            "an FMI 2.0 instance (fmi2Instantiate) of this FMU, not an FMI 3.0 one".to_string()
        } else {
            format!("not a live {} FMI 3.0 instance", M::IDENTIFIER)
        };
        report_without_logger::<M>(&format!("{}: the instance pointer is {what}; answered fmi3Error", f.name()));
        return None;
    }
    // SAFETY: a live handle of this model and face (its marker says so), made by Box::into_raw in
    // fmi3InstantiateCoSimulation. Only shared references to it are ever formed while it lives.
    Some(unsafe { &*(instance as *const Handle<M>) })
}

/// The refusal of a call made while another runs on the instance (module documentation).
fn refuse_reentrant<M: FmiModel>(h: &Handle<M>, f: Function) -> fmi3Status {
    let message = format!(
        "{}: called while another call runs on this instance (from inside the intermediate-update callback of \
         fmi3DoStep, Intermediate Update Mode, or from the logger): this FMU declares no intermediate variables, \
         so no call into the instance is allowed there; refused, the instance is unchanged",
        f.name()
    );
    let on = h.face.logging.load(Ordering::Relaxed);
    log_without_instance::<M>(h.face.log_message, h.face.environment, on, &message);
    fmi3Error
}

/// The guard every instance function runs through.
fn call<M: FmiModel>(
    instance: fmi3Instance,
    f: Function,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>, &Face) -> Answer,
) -> fmi3Status {
    // SAFETY: see `handle`.
    let Some(h) = (unsafe { handle::<M>(instance, f) }) else {
        return fmi3Error;
    };
    if h.busy.swap(true, Ordering::Acquire) {
        return refuse_reentrant(h, f);
    }
    // SAFETY: `busy` was false and is now ours: no other reference to the core's instance exists until we
    // clear it (every other path to it goes through this guard), and the handle owns the allocation.
    let inst = unsafe { &mut *h.instance };
    let status = guarded(inst, f, args, |inst| body(inst, &h.face));
    h.busy.store(false, Ordering::Release);
    status
}

/// The state check, the body, the panic guard and the status of one call on the core's instance.
fn guarded<M: FmiModel>(
    inst: &mut Instance<M>,
    f: Function,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Answer,
) -> fmi3Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if inst.log.calls_enabled() {
            inst.log.call(&format!("{}({})", f.name(), args()));
        }
        let refusal = if let Some(interface) = f.foreign_interface() {
            Some(format!(
                "{}: a {interface} function: {} provides FMI 3.0 Co-Simulation only (its modelDescription.xml has no {interface} element)",
                f.name(),
                M::IDENTIFIER
            ))
        } else if !f.allows(inst.core.state) {
            Some(format!(
                "{}: illegal call sequence: not allowed in state {} (allowed in: {})",
                f.name(),
                WORDS.state(inst.core.state),
                f.allowed_names()
            ))
        } else {
            None
        };
        if let Some(msg) = refusal {
            inst.core.state = CallState::Error;
            inst.log.error(&format!("{msg}; the instance is now in the Error state"));
            return fmi3Error;
        }
        match body(inst) {
            Ok(status) => fmi3_status(status),
            Err(msg) => {
                inst.core.state = CallState::Error;
                inst.log.error(&format!("{}: {msg}; the instance is now in the Error state", f.name()));
                fmi3Error
            }
        }
    }));
    outcome.unwrap_or_else(|p| {
        let text = panic_text(p.as_ref());
        // The instance was not changed by the interrupted call (updates commit last).
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.core.state = CallState::Error;
            inst.log.error(&format!(
                "{}: internal fault caught at the C boundary: {text}; the instance is now in the Error state",
                f.name()
            ));
        }));
        fmi3Error
    })
}

/// Every variable of this FMU is a scalar: one value per value reference.
fn scalars(n_value_references: usize, n_values: usize) -> Result<(), String> {
    if n_values != n_value_references {
        return Err(format!(
            "nValues = {n_values} but nValueReferences = {n_value_references}: every variable of this FMU is a \
             scalar (no arrays), so each value reference has exactly one value"
        ));
    }
    Ok(())
}

/// FMI 3.0's names of the get and set functions' array arguments.
const NAMES: ArrayNames = ArrayNames { refs: "valueReferences", count: "nValueReferences", values: "values" };

/// # Safety
/// As [`boundary::arrays`].
unsafe fn arrays<'a, A, B>(vr: *const A, n: usize, values: *const B) -> Result<(&'a [A], &'a [B]), String> {
    unsafe { boundary::arrays(NAMES, vr, n, values) }
}

/// # Safety
/// As [`boundary::arrays_mut`].
unsafe fn arrays_mut<'a, A, B>(vr: *const A, n: usize, values: *mut B) -> Result<(&'a [A], &'a mut [B]), String> {
    unsafe { boundary::arrays_mut(NAMES, vr, n, values) }
}

/// Writes through an out-pointer the importer passed, checked non-NULL by the caller.
///
/// # Safety
/// `p` is non-NULL and points to a writable `T` (the FMI contract).
unsafe fn put<T>(p: *mut T, value: T) {
    // SAFETY: see above; `write` drops nothing (the importer's memory may hold any bytes).
    unsafe { p.write(value) }
}

// -------------------------------------------------------------------------------------------------
// Inquiry, instantiation, logging

pub unsafe fn fmi3GetVersion<M: FmiModel>() -> *const c_char {
    c"3.0".as_ptr()
}

/// Model Exchange is not provided: NULL, the reason logged.
pub unsafe fn fmi3InstantiateModelExchange<M: FmiModel>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_without_instance::<M>(
            logMessage,
            instanceEnvironment,
            loggingOn,
            &format!(
                "fmi3InstantiateModelExchange: Model Exchange is not provided: {} is an FMI 3.0 Co-Simulation FMU only \
                 (use fmi3InstantiateCoSimulation); no instance created",
                M::IDENTIFIER
            ),
        )
    }));
    std::ptr::null_mut()
}

/// Scheduled Execution is not provided: NULL, the reason logged.
pub unsafe fn fmi3InstantiateScheduledExecution<M: FmiModel>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _clockUpdate: Option<fmi3ClockUpdateCallback>,
    _lockPreemption: Option<fmi3LockPreemptionCallback>,
    _unlockPreemption: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_without_instance::<M>(
            logMessage,
            instanceEnvironment,
            loggingOn,
            &format!(
                "fmi3InstantiateScheduledExecution: Scheduled Execution is not provided: {} is an FMI 3.0 Co-Simulation \
                 FMU only, without clocks (use fmi3InstantiateCoSimulation); no instance created",
                M::IDENTIFIER
            ),
        )
    }));
    std::ptr::null_mut()
}

/// Creates a Co-Simulation instance: checks the name and the instantiation token (the model's GUID, as
/// fmi2Instantiate checks it), lets the model read its resources (FMI 3.0 passes the resources folder's
/// native path, turned into the file URI the model reads, [`uri::path_uri`]) and keeps the importer's
/// choices (`eventModeUsed`, `earlyReturnAllowed`, the callbacks). Any refusal returns NULL with the reason
/// logged (on stderr when there is no logger or logging is off).
pub unsafe fn fmi3InstantiateCoSimulation<M: FmiModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let refuse = |why: String| -> fmi3Instance {
        log_without_instance::<M>(
            logMessage,
            instanceEnvironment,
            loggingOn,
            &format!("{F}: {why}; no instance created"),
        );
        std::ptr::null_mut()
    };
    let made = catch_unwind(AssertUnwindSafe(|| -> fmi3Instance {
        let name = match text(instanceName) {
            Some(n) if !n.trim().is_empty() => n,
            _ => return refuse("instanceName is NULL, empty or blank".into()),
        };
        let Some(token) = text(instantiationToken) else {
            return refuse(
                "instantiationToken is NULL (the modelDescription.xml instantiationToken is required)".into(),
            );
        };
        if nRequiredIntermediateVariables > 0 {
            let first = if requiredIntermediateVariables.is_null() {
                "a NULL array".to_string()
            } else {
                // SAFETY: non-NULL, with at least one element (nRequiredIntermediateVariables > 0).
                format!("value reference {}", unsafe { *requiredIntermediateVariables })
            };
            return refuse(format!(
                "requiredIntermediateVariables names {nRequiredIntermediateVariables} variables (first: {first}), but \
                 this FMU declares no variable with intermediateUpdate=\"true\""
            ));
        }
        let location = match text(resourcePath) {
            None => None,
            Some(path) => match uri::path_uri(&path) {
                Ok(u) => Some(u),
                Err(e) => return refuse(e),
            },
        };
        let model = match M::instantiate(location.as_deref()) {
            Ok(m) => m,
            Err(e) => return refuse(e.replace("fmuResourceLocation", "resourcePath")),
        };
        if !guid_matches(&token, model.guid()) {
            return refuse(format!(
                "instantiationToken \"{token}\" does not match \"{}\", {}",
                model.guid(),
                model.guid_origin()
            ));
        }
        let logging = Arc::new(AtomicBool::new(loggingOn));
        let sink = Fmi3Sink {
            callback: logMessage,
            environment: instanceEnvironment,
            logging: Arc::clone(&logging),
            identifier: M::IDENTIFIER,
            instance_name: name,
        };
        let log = Logger::new(Some(Box::new(sink)), M::LOG_CATEGORIES, loggingOn);
        let inst = match Instance::new(log, loggingOn, model, &WORDS) {
            Ok(i) => i,
            Err(e) => return refuse(e),
        };
        if inst.log.events_enabled() {
            inst.log.event(&inst.model.instantiated_event());
            inst.log.event(&format!(
                "FMI 3.0 Co-Simulation: eventModeUsed = {eventModeUsed}, earlyReturnAllowed = {earlyReturnAllowed}, \
                 intermediate updates {}",
                if intermediateUpdate.is_some() { "given" } else { "none" }
            ));
        }
        let face = Face {
            event_mode_used: eventModeUsed,
            early_return_allowed: earlyReturnAllowed,
            intermediate: intermediateUpdate,
            log_message: logMessage,
            environment: instanceEnvironment,
            logging,
            logging_on_at_start: loggingOn,
        };
        let handle = Handle {
            magic: handle_magic::<M>(),
            busy: AtomicBool::new(false),
            face,
            instance: Box::into_raw(Box::new(inst)),
        };
        Box::into_raw(Box::new(handle)) as fmi3Instance
    }));
    made.unwrap_or_else(|p| {
        report_without_logger::<M>(&format!(
            "{F}: internal fault caught at the C boundary: {}",
            panic_text(p.as_ref())
        ));
        std::ptr::null_mut()
    })
}

pub unsafe fn fmi3FreeInstance<M: FmiModel>(instance: fmi3Instance) {
    if instance.is_null() {
        return;
    }
    let mut ok = false;
    call::<M>(instance, Function::fmi3FreeInstance, String::new, |inst, _| {
        inst.log.event("freed");
        inst.retire();
        ok = true;
        OK
    });
    if ok {
        let _ = catch_unwind(|| {
            // SAFETY: a live handle made by Box::into_raw in fmi3InstantiateCoSimulation, not busy (the guard
            // returned), its instance retired; the importer may not use the pointer after this call. The
            // marker is cleared before the memory is freed.
            let handle = unsafe { Box::from_raw(instance as *mut Handle<M>) };
            let mut handle = handle;
            handle.magic = 0;
            // SAFETY: the instance the handle owns, made by Box::into_raw, freed exactly once here.
            drop(unsafe { Box::from_raw(handle.instance) });
        });
    }
}

pub unsafe fn fmi3SetDebugLogging<M: FmiModel>(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3SetDebugLogging,
        || format!("loggingOn = {loggingOn}, nCategories = {nCategories}"),
        |inst, face| {
            let (cats, _) = unsafe { arrays(categories, nCategories, categories)? };
            let mut names = Vec::with_capacity(cats.len());
            for (i, p) in cats.iter().enumerate() {
                names.push(text(*p).ok_or_else(|| format!("categories[{i}] is NULL"))?);
            }
            // FMI 3.0: loggingOn = false with no categories turns all logging off (the logger is then not
            // called at all); any call that turns categories on turns the logger on.
            if loggingOn {
                face.logging.store(true, Ordering::Relaxed);
            } else if names.is_empty() {
                face.logging.store(false, Ordering::Relaxed);
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            match inst.log.set(loggingOn, &refs) {
                Ok(()) => OK,
                Err(unknown) => {
                    let declared: Vec<&str> = M::LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    inst.log.warning(&format!(
                        "fmi3SetDebugLogging: unknown log categories {:?} ignored (declared: {})",
                        unknown.0,
                        declared.join(", ")
                    ));
                    Ok(Status::Warning)
                }
            }
        },
    )
}

// -------------------------------------------------------------------------------------------------
// Life cycle

/// fmi3EnterInitializationMode = FMI 2.0's fmi2SetupExperiment + fmi2EnterInitializationMode.
pub unsafe fn fmi3EnterInitializationMode<M: FmiModel>(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3EnterInitializationMode,
        || {
            format!(
                "toleranceDefined = {toleranceDefined}, tolerance = {tolerance}, startTime = {startTime}, stopTimeDefined = {stopTimeDefined}, stopTime = {stopTime}"
            )
        },
        |inst, _| {
            let tol = toleranceDefined.then_some(tolerance);
            let stop = stopTimeDefined.then_some(stopTime);
            let setup = inst.setup_experiment(tol, startTime, stop)?;
            inst.enter_initialization_mode().map(|s| s.max(setup))
        },
    )
}

/// To Event Mode when the importer said `eventModeUsed`, else to Step Mode (FMI 3.0 section 3.1).
pub unsafe fn fmi3ExitInitializationMode<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    call::<M>(instance, Function::fmi3ExitInitializationMode, String::new, |inst, face| {
        let status = inst.exit_initialization_mode()?;
        if face.event_mode_used {
            inst.core.state = CallState::Event;
            inst.log.event("entered Event Mode (eventModeUsed): fmi3EnterStepMode to start stepping");
        }
        Ok(status)
    })
}

/// Step Mode -> Event Mode, only when the importer said `eventModeUsed` at instantiation.
pub unsafe fn fmi3EnterEventMode<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    call::<M>(instance, Function::fmi3EnterEventMode, String::new, |inst, face| {
        if !face.event_mode_used {
            return Err("Event Mode must not be entered: the instance was made with eventModeUsed = false \
                        (FMI 3.0 section 4.2.1)"
                .into());
        }
        inst.core.state = CallState::Event;
        inst.log.event(&format!("entered Event Mode at t = {} s", inst.core.time));
        OK
    })
}

pub unsafe fn fmi3Terminate<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    call::<M>(instance, Function::fmi3Terminate, String::new, |inst, _| inst.terminate())
}

pub unsafe fn fmi3Reset<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    call::<M>(instance, Function::fmi3Reset, String::new, |inst, face| {
        face.logging.store(face.logging_on_at_start, Ordering::Relaxed);
        inst.reset()
    })
}

// -------------------------------------------------------------------------------------------------
// Variable access: Float64, Int32 and Boolean through the core; every other type refused

unsafe fn get<M: FmiModel, T: Scalar, C: Wire<T>>(
    instance: fmi3Instance,
    f: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut C,
    n_values: usize,
) -> fmi3Status {
    call::<M>(
        instance,
        f,
        || format!("nValueReferences = {nvr}, nValues = {n_values}"),
        |inst, _| {
            scalars(nvr, n_values)?;
            let (vrs, out) = unsafe { arrays_mut(vr, nvr, values)? };
            inst.get::<T, C>(vrs, out)
        },
    )
}

unsafe fn set<M: FmiModel, T: Scalar, C: Wire<T>>(
    instance: fmi3Instance,
    f: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const C,
    n_values: usize,
) -> fmi3Status {
    call::<M>(
        instance,
        f,
        || format!("nValueReferences = {nvr}, nValues = {n_values}"),
        |inst, _| {
            scalars(nvr, n_values)?;
            let (vrs, vals) = unsafe { arrays(vr, nvr, values)? };
            inst.set::<T, C>(vrs, vals)
        },
    )
}

/// Why value reference `vr` cannot be read or written as `ty`: unknown, or of another type.
fn no_such_type<M: FmiModel>(inst: &Instance<M>, vr: u32, ty: &str, verb: &str) -> String {
    match inst.model.lookup(vr) {
        Some(var) => {
            let actual = WORDS.ty(var.ty);
            format!(
                "value reference {vr} ({}) is a {actual} variable, not {ty}: this FMU has no {ty} variables \
                 (use fmi3{verb}{actual})",
                var.name
            )
        }
        None => format!("value reference {vr} is not a variable of this FMU (it has no {ty} variables)"),
    }
}

/// The functions of a type this FMU has no variable of: the arrays are checked, then the first value
/// reference refused naming its actual type (none is OK, as an empty get or set is).
unsafe fn absent<M: FmiModel, B>(
    instance: fmi3Instance,
    f: Function,
    ty: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const B,
    n_values: usize,
) -> fmi3Status {
    let verb = if f.name().starts_with("fmi3Get") { "Get" } else { "Set" };
    call::<M>(
        instance,
        f,
        || format!("nValueReferences = {nvr}, nValues = {n_values}"),
        |inst, _| {
            scalars(nvr, n_values)?;
            let (vrs, _) = unsafe { arrays(vr, nvr, values)? };
            match vrs.first() {
                None => OK,
                Some(v) => Err(no_such_type(inst, *v, ty, verb)),
            }
        },
    )
}

/// Clocks: this FMU declares none.
unsafe fn no_clock<M: FmiModel, B>(
    instance: fmi3Instance,
    f: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const B,
) -> fmi3Status {
    call::<M>(
        instance,
        f,
        || format!("nValueReferences = {nvr}"),
        |inst, _| {
            let (vrs, _) = unsafe { arrays(vr, nvr, values)? };
            match vrs.first() {
                None => OK,
                Some(v) => Err(format!("clocks are not provided: {}", no_such_type(inst, *v, "Clock", "Get"))),
            }
        },
    )
}

macro_rules! absent_types {
    ($( $get:ident $set:ident $c:ty, $ty:literal; )*) => {
        $(
            pub unsafe fn $get<M: FmiModel>(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut $c,
                nValues: usize,
            ) -> fmi3Status {
                unsafe {
                    absent::<M, $c>(instance, Function::$get, $ty, valueReferences, nValueReferences, values, nValues)
                }
            }

            pub unsafe fn $set<M: FmiModel>(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const $c,
                nValues: usize,
            ) -> fmi3Status {
                unsafe {
                    absent::<M, $c>(instance, Function::$set, $ty, valueReferences, nValueReferences, values, nValues)
                }
            }
        )*
    };
}

absent_types! {
    fmi3GetFloat32 fmi3SetFloat32 fmi3Float32, "Float32";
    fmi3GetInt8 fmi3SetInt8 fmi3Int8, "Int8";
    fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8, "UInt8";
    fmi3GetInt16 fmi3SetInt16 fmi3Int16, "Int16";
    fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16, "UInt16";
    fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32, "UInt32";
    fmi3GetInt64 fmi3SetInt64 fmi3Int64, "Int64";
    fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64, "UInt64";
    fmi3GetString fmi3SetString fmi3String, "String";
}

/// Float64 values through the core, and the independent variable `time` ([`TIME_VALUE_REFERENCE`], FMI 3.0's
/// own: no FMI 2.0 twin, not in the core's table): the present communication point.
pub unsafe fn fmi3GetFloat64<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the count is checked against nValues and the pointer against NULL before it is read.
    let asks_time = nValueReferences > 0
        && nValueReferences == nValues
        && !valueReferences.is_null()
        && !values.is_null()
        && nValueReferences <= isize::MAX as usize / 8
        && unsafe { std::slice::from_raw_parts(valueReferences, nValueReferences) }.contains(&TIME_VALUE_REFERENCE);
    if asks_time {
        return call::<M>(
            instance,
            Function::fmi3GetFloat64,
            || format!("nValueReferences = {nValueReferences}, nValues = {nValues} (time among them)"),
            |inst, _| {
                let (vrs, out) = unsafe { arrays_mut(valueReferences, nValueReferences, values)? };
                let mut status = Status::Ok;
                for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
                    if *vr == TIME_VALUE_REFERENCE {
                        *slot = inst.core.time;
                    } else {
                        status =
                            status.max(inst.get::<f64, f64>(std::slice::from_ref(vr), std::slice::from_mut(slot))?);
                    }
                }
                Ok(status)
            },
        );
    }
    unsafe {
        get::<M, f64, fmi3Float64>(
            instance,
            Function::fmi3GetFloat64,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

pub unsafe fn fmi3SetFloat64<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: as in fmi3GetFloat64.
    let sets_time = nValueReferences > 0
        && !valueReferences.is_null()
        && nValueReferences <= isize::MAX as usize / 8
        && unsafe { std::slice::from_raw_parts(valueReferences, nValueReferences) }.contains(&TIME_VALUE_REFERENCE);
    if sets_time {
        return call::<M>(instance, Function::fmi3SetFloat64, String::new, |_, _| {
            Err(format!(
                "value reference {TIME_VALUE_REFERENCE} (time, independent Float64) cannot be set: time advances only in \
                 fmi3DoStep; nothing was set"
            ))
        });
    }
    unsafe {
        set::<M, f64, fmi3Float64>(
            instance,
            Function::fmi3SetFloat64,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

pub unsafe fn fmi3GetInt32<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        get::<M, i32, fmi3Int32>(instance, Function::fmi3GetInt32, valueReferences, nValueReferences, values, nValues)
    }
}

pub unsafe fn fmi3SetInt32<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        set::<M, i32, fmi3Int32>(instance, Function::fmi3SetInt32, valueReferences, nValueReferences, values, nValues)
    }
}

pub unsafe fn fmi3GetBoolean<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3BooleanByte,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        get::<M, bool, fmi3BooleanByte>(
            instance,
            Function::fmi3GetBoolean,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

pub unsafe fn fmi3SetBoolean<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3BooleanByte,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        set::<M, bool, fmi3BooleanByte>(
            instance,
            Function::fmi3SetBoolean,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

pub unsafe fn fmi3GetBinary<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        absent::<M, fmi3Binary>(
            instance,
            Function::fmi3GetBinary,
            "Binary",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

pub unsafe fn fmi3SetBinary<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        absent::<M, fmi3Binary>(
            instance,
            Function::fmi3SetBinary,
            "Binary",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

pub unsafe fn fmi3GetClock<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3BooleanByte,
) -> fmi3Status {
    unsafe {
        no_clock::<M, fmi3BooleanByte>(instance, Function::fmi3GetClock, valueReferences, nValueReferences, values)
    }
}

pub unsafe fn fmi3SetClock<M: FmiModel>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3BooleanByte,
) -> fmi3Status {
    unsafe {
        no_clock::<M, fmi3BooleanByte>(instance, Function::fmi3SetClock, valueReferences, nValueReferences, values)
    }
}

// -------------------------------------------------------------------------------------------------
// Variable dependencies: in the model description

const DEPENDENCIES: &str = "not provided: the variable dependencies are declared in modelDescription.xml's \
                            ModelStructure (Output and InitialUnknown elements)";

pub unsafe fn fmi3GetNumberOfVariableDependencies<M: FmiModel>(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3GetNumberOfVariableDependencies,
        || format!("valueReference = {valueReference}"),
        |_, _| Err(DEPENDENCIES.into()),
    )
}

pub unsafe fn fmi3GetVariableDependencies<M: FmiModel>(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3GetVariableDependencies,
        || format!("dependent = {dependent}, nDependencies = {nDependencies}"),
        |_, _| Err(DEPENDENCIES.into()),
    )
}

// -------------------------------------------------------------------------------------------------
// FMU state

/// # Safety
/// A non-NULL `s` must be an fmi3FMUState: the marker check refuses most other pointers.
unsafe fn snapshot<'a, M: FmiModel>(s: fmi3FMUState) -> Result<&'a mut Snapshot<M>, String> {
    if s.is_null() {
        return Err("FMUState is NULL".into());
    }
    // SAFETY: see above: the marker is read through the raw pointer, before any reference is formed.
    let mark = unsafe { marker(s) };
    if mark == M::SNAPSHOT_MAGIC {
        return Err("FMUState is an FMI 2.0 state of this FMU (fmi2GetFMUstate); this is FMI 3.0".into());
    }
    if mark != state_magic::<M>() {
        return Err(format!("FMUState does not point to a live {} FMU state (freed, or another FMU's)", M::IDENTIFIER));
    }
    // SAFETY: a live FMU state of this model and face (its marker says so), made by Box::into_raw here.
    Ok(unsafe { &mut *(s as *mut Snapshot<M>) })
}

/// A state of this face, for the importer: its own marker, so the FMI 2.0 face refuses it.
fn boxed_state<M: FmiModel>(mut snap: Snapshot<M>) -> fmi3FMUState {
    snap.magic = state_magic::<M>();
    Box::into_raw(Box::new(snap)) as fmi3FMUState
}

/// Stores `snap` where the importer's `*FMUState` says: a new state for NULL, else the state it names (FMI
/// 3.0: a non-NULL `*FMUState` is a state this FMU returned earlier, to be overwritten).
///
/// # Safety
/// `slot` is non-NULL and points to the importer's fmi3FMUState variable.
unsafe fn store_state<M: FmiModel>(slot: *mut fmi3FMUState, snap: Snapshot<M>) -> Result<(), String> {
    // SAFETY: see above.
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        *slot = boxed_state(snap);
    } else {
        let old = unsafe { snapshot::<M>(*slot)? };
        *old = Snapshot { magic: old.magic, ..snap };
    }
    Ok(())
}

pub unsafe fn fmi3GetFMUState<M: FmiModel>(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    call::<M>(instance, Function::fmi3GetFMUState, String::new, |inst, _| {
        if FMUState.is_null() {
            return Err("the FMUState pointer is NULL".into());
        }
        let snap = Snapshot::<M>::of_face(inst.core, inst.model.memory(), inst.model.digest(), &WORDS);
        unsafe { store_state(FMUState, snap)? };
        inst.log.event(&format!("FMU state saved at t = {} s", inst.core.time));
        OK
    })
}

pub unsafe fn fmi3SetFMUState<M: FmiModel>(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    call::<M>(instance, Function::fmi3SetFMUState, String::new, |inst, _| {
        let snap = unsafe { snapshot::<M>(FMUState)? };
        if snap.digest != inst.model.digest() {
            return Err(format!("the FMU state was made with other {}", M::RESOURCE_WORDS));
        }
        let (core, memory) = (snap.core, snap.memory);
        inst.restore(&core, &memory)
    })
}

pub unsafe fn fmi3FreeFMUState<M: FmiModel>(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    call::<M>(instance, Function::fmi3FreeFMUState, String::new, |_, _| {
        if FMUState.is_null() {
            return Err("the FMUState pointer is NULL".into());
        }
        // SAFETY: non-NULL pointer to the importer's fmi3FMUState variable.
        let slot = unsafe { &mut *FMUState };
        if slot.is_null() {
            return OK;
        }
        let snap = unsafe { snapshot::<M>(*slot)? };
        snap.magic = 0;
        // SAFETY: a live snapshot made by Box::into_raw in boxed_state.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
        *slot = std::ptr::null_mut();
        OK
    })
}

pub unsafe fn fmi3SerializedFMUStateSize<M: FmiModel>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    call::<M>(instance, Function::fmi3SerializedFMUStateSize, String::new, |_, _| {
        unsafe { snapshot::<M>(FMUState)? };
        if size.is_null() {
            return Err("the size pointer is NULL".into());
        }
        unsafe { put(size, serialized_size::<M>()) };
        OK
    })
}

pub unsafe fn fmi3SerializeFMUState<M: FmiModel>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3SerializeFMUState,
        || format!("size = {size}"),
        |inst, _| {
            let snap = unsafe { snapshot::<M>(FMUState)? };
            let expected = serialized_size::<M>();
            if size != expected {
                return Err(format!(
                    "size = {size}, but this FMU's states serialize to {expected} bytes (fmi3SerializedFMUStateSize)"
                ));
            }
            if serializedState.is_null() {
                return Err(format!("serializedState is NULL but size = {size}"));
            }
            let bytes = snap.serialize(inst.model.guid());
            // SAFETY: the importer provides `size` writable bytes; exactly that many are written.
            unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), serializedState, expected) };
            OK
        },
    )
}

pub unsafe fn fmi3DeserializeFMUState<M: FmiModel>(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3DeserializeFMUState,
        || format!("size = {size}"),
        |inst, _| {
            if FMUState.is_null() {
                return Err("the FMUState pointer is NULL".into());
            }
            if serializedState.is_null() && size > 0 {
                return Err(format!("serializedState is NULL but size = {size}"));
            }
            let (_, bytes) = unsafe { arrays(serializedState, size, serializedState)? };
            let snap =
                Snapshot::deserialize(bytes, &inst.model).map_err(|e| format!("serialized state refused: {e}"))?;
            if let Some(why) = face_refusal(snap.tag, &WORDS, &crate::fmi::FACES) {
                return Err(format!("serialized state refused: {why}"));
            }
            if snap.digest != inst.model.digest() {
                return Err(format!("serialized state refused: it was made with other {}", M::RESOURCE_WORDS));
            }
            inst.admissible(&snap.core, &snap.memory).map_err(|e| format!("serialized state refused: {e}"))?;
            unsafe { store_state(FMUState, snap) }?;
            OK
        },
    )
}

// -------------------------------------------------------------------------------------------------
// Not provided: derivatives, configuration, clocks' intervals and shifts, discrete-state evaluation

fn refused<M: FmiModel>(instance: fmi3Instance, f: Function, why: &'static str) -> fmi3Status {
    call::<M>(instance, f, String::new, |_, _| Err(why.into()))
}

const NO_CLOCKS: &str = "not provided: this FMU declares no Clock variables";

pub unsafe fn fmi3GetDirectionalDerivative<M: FmiModel>(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    refused::<M>(
        instance,
        Function::fmi3GetDirectionalDerivative,
        "not provided: the model description declares providesDirectionalDerivatives=\"false\"",
    )
}

pub unsafe fn fmi3GetAdjointDerivative<M: FmiModel>(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    refused::<M>(
        instance,
        Function::fmi3GetAdjointDerivative,
        "not provided: the model description declares providesAdjointDerivatives=\"false\"",
    )
}

pub unsafe fn fmi3EnterConfigurationMode<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    refused::<M>(
        instance,
        Function::fmi3EnterConfigurationMode,
        "not provided: this FMU has no structural parameters, so there is nothing to configure",
    )
}

pub unsafe fn fmi3ExitConfigurationMode<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    refused::<M>(instance, Function::fmi3ExitConfigurationMode, "Configuration Mode is never entered")
}

pub unsafe fn fmi3GetIntervalDecimal<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetIntervalDecimal, NO_CLOCKS)
}

pub unsafe fn fmi3GetIntervalFraction<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetIntervalFraction, NO_CLOCKS)
}

pub unsafe fn fmi3GetShiftDecimal<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *mut fmi3Float64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetShiftDecimal, NO_CLOCKS)
}

pub unsafe fn fmi3GetShiftFraction<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetShiftFraction, NO_CLOCKS)
}

pub unsafe fn fmi3SetIntervalDecimal<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *const fmi3Float64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3SetIntervalDecimal, NO_CLOCKS)
}

pub unsafe fn fmi3SetIntervalFraction<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3SetIntervalFraction, NO_CLOCKS)
}

pub unsafe fn fmi3SetShiftDecimal<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *const fmi3Float64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3SetShiftDecimal, NO_CLOCKS)
}

pub unsafe fn fmi3SetShiftFraction<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3SetShiftFraction, NO_CLOCKS)
}

pub unsafe fn fmi3EvaluateDiscreteStates<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    refused::<M>(
        instance,
        Function::fmi3EvaluateDiscreteStates,
        "not provided: the model description declares providesEvaluateDiscreteStates=\"false\"",
    )
}

/// Event Mode: the model's discrete state changed inside the last step and is already consistent at its
/// end, so there is nothing further to update, nothing to terminate and no next event time.
pub unsafe fn fmi3UpdateDiscreteStates<M: FmiModel>(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    call::<M>(instance, Function::fmi3UpdateDiscreteStates, String::new, |_, _| {
        let flags = [
            (discreteStatesNeedUpdate, "discreteStatesNeedUpdate"),
            (terminateSimulation, "terminateSimulation"),
            (nominalsOfContinuousStatesChanged, "nominalsOfContinuousStatesChanged"),
            (valuesOfContinuousStatesChanged, "valuesOfContinuousStatesChanged"),
            (nextEventTimeDefined, "nextEventTimeDefined"),
        ];
        if let Some((_, name)) = flags.iter().find(|(p, _)| p.is_null()) {
            return Err(format!("the {name} pointer is NULL"));
        }
        if nextEventTime.is_null() {
            return Err("the nextEventTime pointer is NULL".into());
        }
        for (p, _) in flags {
            // SAFETY: checked non-NULL above; the importer's fmi3Boolean.
            unsafe { put(p, false) };
        }
        OK
    })
}

// -------------------------------------------------------------------------------------------------
// Model Exchange and Scheduled Execution: the guard refuses them (their interface bit)

const ME: &str = "a Model Exchange function";

pub unsafe fn fmi3EnterContinuousTimeMode<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    refused::<M>(instance, Function::fmi3EnterContinuousTimeMode, ME)
}

pub unsafe fn fmi3CompletedIntegratorStep<M: FmiModel>(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    _enterEventMode: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3CompletedIntegratorStep, ME)
}

pub unsafe fn fmi3SetTime<M: FmiModel>(instance: fmi3Instance, _time: fmi3Float64) -> fmi3Status {
    refused::<M>(instance, Function::fmi3SetTime, ME)
}

pub unsafe fn fmi3SetContinuousStates<M: FmiModel>(
    instance: fmi3Instance,
    _continuousStates: *const fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3SetContinuousStates, ME)
}

pub unsafe fn fmi3GetContinuousStateDerivatives<M: FmiModel>(
    instance: fmi3Instance,
    _derivatives: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetContinuousStateDerivatives, ME)
}

pub unsafe fn fmi3GetEventIndicators<M: FmiModel>(
    instance: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    _nEventIndicators: usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetEventIndicators, ME)
}

pub unsafe fn fmi3GetContinuousStates<M: FmiModel>(
    instance: fmi3Instance,
    _continuousStates: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetContinuousStates, ME)
}

pub unsafe fn fmi3GetNominalsOfContinuousStates<M: FmiModel>(
    instance: fmi3Instance,
    _nominals: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetNominalsOfContinuousStates, ME)
}

pub unsafe fn fmi3GetNumberOfEventIndicators<M: FmiModel>(
    instance: fmi3Instance,
    _nEventIndicators: *mut usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetNumberOfEventIndicators, ME)
}

pub unsafe fn fmi3GetNumberOfContinuousStates<M: FmiModel>(
    instance: fmi3Instance,
    _nContinuousStates: *mut usize,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3GetNumberOfContinuousStates, ME)
}

pub unsafe fn fmi3ActivateModelPartition<M: FmiModel>(
    instance: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> fmi3Status {
    refused::<M>(instance, Function::fmi3ActivateModelPartition, "a Scheduled Execution function")
}

// -------------------------------------------------------------------------------------------------
// Co-Simulation: stepping

/// Event Mode -> Step Mode.
pub unsafe fn fmi3EnterStepMode<M: FmiModel>(instance: fmi3Instance) -> fmi3Status {
    call::<M>(instance, Function::fmi3EnterStepMode, String::new, |inst, _| {
        inst.core.state = CallState::Stepping;
        inst.log.event(&format!("entered Step Mode at t = {} s", inst.core.time));
        OK
    })
}

pub unsafe fn fmi3GetOutputDerivatives<M: FmiModel>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    refused::<M>(
        instance,
        Function::fmi3GetOutputDerivatives,
        "not provided: the model description declares maxOutputDerivativeOrder=\"0\"",
    )
}

/// The step's watch ([`StepWatch`]): what the importer allowed at instantiation and its intermediate-update
/// callback. Called while the step holds the instance (`busy`): the callback may call back into the FMU,
/// which the guard refuses without touching the instance (module documentation).
pub struct Watch<'a> {
    face: &'a Face,
    /// The model may end a step early, and the importer allows it: `canReturnEarly` of the callback.
    can_return_early: bool,
}

impl<'a> Watch<'a> {
    pub fn new<M: FmiModel>(face: &'a Face) -> Watch<'a> {
        Watch { face, can_return_early: M::RETURNS_EARLY && face.early_return_allowed }
    }
}

impl StepWatch for Watch<'_> {
    fn early_return_allowed(&self) -> bool {
        self.face.early_return_allowed
    }

    fn wants_intermediate(&self) -> bool {
        self.face.intermediate.is_some()
    }

    /// `intermediateUpdate(time)`: no intermediate variable may be set or read (the FMU declares none);
    /// `intermediateStepFinished` at the end of an internal step (an accepted solver step), false at a
    /// located event (the model reports it before it settles there); an early return the importer asks for
    /// is passed on only when the step may end early (`canReturnEarly`).
    fn intermediate(&mut self, time: f64, event: bool) -> Option<f64> {
        let callback = self.face.intermediate?;
        let mut requested: fmi3BooleanByte = 0;
        let mut return_time = time;
        // SAFETY: the importer's callback, given for this; both out-variables are ours and live across the
        // call (the Boolean one a byte: any value the importer writes is read as C truth).
        unsafe {
            callback(
                self.face.environment,
                time,
                false,
                false,
                !event,
                self.can_return_early,
                &mut requested,
                &mut return_time,
            )
        };
        (self.can_return_early && requested != 0 && return_time.is_finite()).then_some(return_time)
    }
}

/// A step, maybe ending early ([`Instance::do_step_watched`]): the four out-pointers are checked before
/// anything else and hold the step's end, `earlyReturn`, `eventHandlingNeeded` (an event in the step, only
/// when the importer uses Event Mode) and `terminateSimulation` (never: the FMU does not ask to stop).
pub unsafe fn fmi3DoStep<M: FmiModel>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    call::<M>(
        instance,
        Function::fmi3DoStep,
        || {
            format!(
                "t = {currentCommunicationPoint}, h = {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"
            )
        },
        |inst, face| {
            let outs = [
                (eventHandlingNeeded.is_null(), "eventHandlingNeeded"),
                (terminateSimulation.is_null(), "terminateSimulation"),
                (earlyReturn.is_null(), "earlyReturn"),
                (lastSuccessfulTime.is_null(), "lastSuccessfulTime"),
            ];
            if let Some((_, name)) = outs.iter().find(|(null, _)| *null) {
                return Err(format!("the {name} pointer is NULL; no step taken"));
            }
            // SAFETY (every `put` below): the four pointers are non-NULL (checked above) and point to the
            // importer's variables. Defined even if the step is refused: no early return, no event, the
            // time the instance stays at.
            unsafe {
                put(eventHandlingNeeded, false);
                put(terminateSimulation, false);
                put(earlyReturn, false);
                put(lastSuccessfulTime, inst.core.time);
            }
            let mut watch = Watch::new::<M>(face);
            let (status, end) = inst.do_step_watched(currentCommunicationPoint, communicationStepSize, &mut watch)?;
            unsafe {
                put(eventHandlingNeeded, end.event && face.event_mode_used);
                put(earlyReturn, end.early);
                put(lastSuccessfulTime, end.end);
            }
            if end.early && inst.log.events_enabled() {
                inst.log.event(&format!(
                    "fmi3DoStep returned early at t = {} s ({} of the step of {communicationStepSize} s){}",
                    end.end,
                    end.end - currentCommunicationPoint,
                    if end.event { ", at an event" } else { "" }
                ));
            }
            Ok(status)
        },
    )
}

/// Exports the 75 FMI 3.0 functions of one model from the crate that invokes it, beside the 34 FMI 2.0
/// ones of [`crate::export_fmi2`] (one binary, both faces: src/fmus/helideck, src/fmus/shipmotion). Each
/// is one line, made from the one list of the functions ([`crate::fmi3_functions`]): the generic function
/// of this module for `$model`.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi3_exports {
            use $crate::fmi::fmi3::types::*;
            $crate::fmi3_functions!(@list [export $model]);
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::helideck::Aircraft;
    use crate::models::helideck::fmu::Helideck;
    use crate::models::helideck::fmu::variables::vr;

    fn face(intermediate: Option<fmi3IntermediateUpdateCallback>, environment: *mut std::ffi::c_void) -> Face {
        Face {
            event_mode_used: false,
            early_return_allowed: true,
            intermediate,
            log_message: None,
            environment,
            logging: Arc::new(AtomicBool::new(false)),
            logging_on_at_start: false,
        }
    }

    fn boxed(face: Face) -> fmi3Instance {
        let log = Logger::new(None, Helideck::LOG_CATEGORIES, false);
        let model = Helideck::new(Aircraft::sh2f(), crate::models::helideck::fmu::Table::sh2f(), 0, "sh2f.toml".into());
        let inst = Instance::new(log, false, model, &WORDS).expect("instance");
        let h = Handle {
            magic: handle_magic::<Helideck>(),
            busy: AtomicBool::new(false),
            face,
            instance: Box::into_raw(Box::new(inst)),
        };
        Box::into_raw(Box::new(h)) as fmi3Instance
    }

    fn core_state(c: fmi3Instance) -> CallState {
        let h = unsafe { &*(c as *const Handle<Helideck>) };
        unsafe { (*h.instance).core.state }
    }

    #[test]
    fn a_panic_inside_a_call_is_caught_answered_fmi3error_and_leaves_the_instance_readable() {
        let c = boxed(face(None, std::ptr::null_mut()));
        assert_eq!(
            call::<Helideck>(c, Function::fmi3EnterInitializationMode, String::new, |_, _| panic!("injected fault")),
            fmi3Error
        );
        assert_eq!(core_state(c), CallState::Error);
        let mut x = 0.0;
        let v = [vr::SHIP_ROLL];
        assert_eq!(unsafe { fmi3GetFloat64::<Helideck>(c, v.as_ptr(), 1, &mut x, 1) }, fmi3OK, "Get* stays allowed");
        assert_eq!(unsafe { fmi3Reset::<Helideck>(c) }, fmi3OK);
        assert_eq!(core_state(c), CallState::Instantiated);
        unsafe { fmi3FreeInstance::<Helideck>(c) };
    }

    /// What the test callback saw: the handle to call back into and the status of that call.
    struct Inner {
        handle: fmi3Instance,
        status: Option<fmi3Status>,
        finished: Option<bool>,
        can_return_early: Option<bool>,
    }

    unsafe extern "C" fn call_back_in(
        env: fmi3InstanceEnvironment,
        time: f64,
        _set: bool,
        _get: bool,
        finished: bool,
        can_return_early: bool,
        requested: *mut fmi3BooleanByte,
        return_time: *mut f64,
    ) {
        let inner = unsafe { &mut *(env as *mut Inner) };
        let mut x = 0.0;
        let v = [vr::SHIP_ROLL];
        inner.status = Some(unsafe { fmi3GetFloat64::<Helideck>(inner.handle, v.as_ptr(), 1, &mut x, 1) });
        inner.finished = Some(finished);
        inner.can_return_early = Some(can_return_early);
        unsafe {
            *requested = 7; // C truth: any non-zero byte
            *return_time = time;
        }
    }

    #[test]
    fn a_call_back_into_the_fmu_from_the_intermediate_update_is_refused_without_touching_the_instance() {
        let mut inner = Inner { handle: std::ptr::null_mut(), status: None, finished: None, can_return_early: None };
        let c = boxed(face(Some(call_back_in), &mut inner as *mut Inner as *mut std::ffi::c_void));
        inner.handle = c;
        let h = unsafe { &*(c as *const Handle<Helideck>) };
        // as inside fmi3DoStep: the step holds the instance
        assert!(!h.busy.swap(true, Ordering::Acquire));
        let mut watch = Watch::new::<Helideck>(&h.face);
        let asked = watch.intermediate(0.25, false);
        assert_eq!(inner.status, Some(fmi3Error), "the inner call is refused");
        assert_eq!(inner.finished, Some(true), "the end of an internal step is a finished step");
        assert_eq!(inner.can_return_early, Some(Helideck::RETURNS_EARLY));
        assert_eq!(asked, Helideck::RETURNS_EARLY.then_some(0.25), "an early return only when the model can");
        h.busy.store(false, Ordering::Release);
        assert_eq!(core_state(c), CallState::Instantiated, "the refused call changed nothing");
        // outside the step the same call is an ordinary illegal one (Get before initialization)
        let mut x = 0.0;
        let v = [vr::SHIP_ROLL];
        assert_eq!(unsafe { fmi3GetFloat64::<Helideck>(c, v.as_ptr(), 1, &mut x, 1) }, fmi3Error);
        assert_eq!(core_state(c), CallState::Error);
        unsafe { fmi3FreeInstance::<Helideck>(c) };
    }

    #[test]
    fn an_fmi2_instance_pointer_is_refused_by_the_fmi3_face() {
        let log = Logger::new(None, Helideck::LOG_CATEGORIES, false);
        let model = Helideck::new(Aircraft::sh2f(), crate::models::helideck::fmu::Table::sh2f(), 0, "sh2f.toml".into());
        let inst = Box::into_raw(Box::new(
            Instance::new(log, false, model, &crate::fmi::fmi2::calls::WORDS).expect("instance"),
        ));
        assert_eq!(unsafe { fmi3Terminate::<Helideck>(inst as fmi3Instance) }, fmi3Error);
        assert_eq!(unsafe { (*inst).core.state }, CallState::Instantiated);
        drop(unsafe { Box::from_raw(inst) });
    }
}
