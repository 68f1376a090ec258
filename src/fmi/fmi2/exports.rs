//! The 34 FMI 2.0 common and Co-Simulation functions, exported unmangled from the cdylib.
//!
//! Each is a few lines: check the pointers, check the call state against the function's allowed
//! states, run the instance method inside `catch_unwind`, and map its result to a status (a refusal
//! is logged, answered with fmi2Error and puts the instance into the Error state). No panic crosses
//! the boundary; no array is read or written beyond the count the importer passed.
#![allow(non_snake_case, non_upper_case_globals, clippy::missing_safety_doc)]

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::calls::{Function, WORDS};
use super::types::*;
use crate::fmi::core::boundary::{self, ArrayNames, marker, panic_text, text};
use crate::fmi::core::instance::{Answer, Instance, OK, Scalar, Wire, guid_matches};
use crate::fmi::core::log::{self, Logger, Sink, c_text};
use crate::fmi::core::model::FmiModel;
use crate::fmi::core::snapshot::{Snapshot, face_refusal, serialized_size};
use crate::fmi::core::state::CallState;
use crate::fmi::core::status::Status;

/// The core's status as FMI 2.0's.
pub fn fmi2_status(s: Status) -> fmi2Status {
    match s {
        Status::Ok => fmi2OK,
        Status::Warning => fmi2Warning,
        Status::Discard => fmi2Discard,
        Status::Error => fmi2Error,
        Status::Fatal => fmi2Fatal,
    }
}

/// FMI 2.0's Boolean is a C int: any non-zero value is true.
impl Wire<bool> for fmi2Boolean {
    fn into_core(self) -> bool {
        self != fmi2False
    }
    fn from_core(value: bool) -> fmi2Boolean {
        if value { fmi2True } else { fmi2False }
    }
}

/// The importer's `fmi2CallbackLogger`, with the environment and instance name it asked for.
struct Fmi2Sink {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: std::ffi::CString,
}

impl Sink for Fmi2Sink {
    fn send(&self, status: Status, category: &str, message: &str) {
        let category = c_text(category);
        let message = c_text(message);
        // SAFETY: the importer gave this function for exactly this use; every pointer is a valid
        // NUL-terminated string that lives across the call, and "%s" consumes exactly one of them.
        unsafe {
            (self.callback)(
                self.environment,
                self.instance_name.as_ptr(),
                fmi2_status(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// Sends a refusal through the importer's logger when there is no instance yet (fmi2Instantiate).
fn log_without_instance(
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: *const c_char,
    message: &str,
) {
    let category = c_text(log::STATUS_ERROR);
    let message = c_text(message);
    let fallback = c"";
    let name = if instance_name.is_null() { fallback.as_ptr() } else { instance_name };
    // SAFETY: as in Fmi2Sink::send; `instance_name` is the importer's own string or a static empty one.
    unsafe { callback(environment, name, fmi2Error, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) }
}

/// Last-resort report when there is no instance (hence no logger) to report through.
fn report_without_logger<M: FmiModel>(function: &str, message: &str) {
    eprintln!("{}: {function}: {message}", M::IDENTIFIER);
}

/// The guard every instance function runs through.
fn call<M: FmiModel>(
    c: fmi2Component,
    f: Function,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Answer,
) -> fmi2Status {
    if c.is_null() {
        report_without_logger::<M>(f.name(), "the instance (fmi2Component) is NULL; answered fmi2Error");
        return fmi2Error;
    }
    // SAFETY: a non-NULL fmi2Component is, by the FMI contract, a pointer fmi2Instantiate returned and
    // fmi2FreeInstance has not yet freed; its marker is read before any reference to it is formed.
    if unsafe { marker(c) } != M::INSTANCE_MAGIC {
        report_without_logger::<M>(
            f.name(),
            &format!("the instance pointer is not a live {} instance; answered fmi2Error", M::IDENTIFIER),
        );
        return fmi2Error;
    }
    // SAFETY: a live instance of this model (its marker says so): made by Box::into_raw in fmi2Instantiate.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if inst.log.calls_enabled() {
            inst.log.call(&format!("{}({})", f.name(), args()));
        }
        if !f.allows(inst.core.state) {
            let msg = format!(
                "{}: illegal call sequence: not allowed in state {} (allowed in: {}); the instance is now in the Error state",
                f.name(),
                WORDS.state(inst.core.state),
                f.allowed_names()
            );
            inst.core.state = CallState::Error;
            inst.log.error(&msg);
            return fmi2Error;
        }
        match body(inst) {
            Ok(status) => fmi2_status(status),
            Err(msg) => {
                inst.core.state = CallState::Error;
                inst.log.error(&format!("{}: {msg}; the instance is now in the Error state", f.name()));
                fmi2Error
            }
        }
    }));
    match outcome {
        Ok(status) => status,
        Err(p) => {
            let text = panic_text(p.as_ref());
            // The instance was not changed by the interrupted call (updates commit last).
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.core.state = CallState::Error;
                inst.log.error(&format!(
                    "{}: internal fault caught at the C boundary: {text}; the instance is now in the Error state",
                    f.name()
                ));
            }));
            fmi2Error
        }
    }
}

/// FMI 2.0's names of the get and set functions' array arguments.
const NAMES: ArrayNames = ArrayNames { refs: "vr", count: "nvr", values: "value" };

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

// -------------------------------------------------------------------------------------------------
// Inquiry, instantiation, logging

pub unsafe fn fmi2GetTypesPlatform<M: FmiModel>() -> *const c_char {
    c"default".as_ptr()
}

pub unsafe fn fmi2GetVersion<M: FmiModel>() -> *const c_char {
    c"2.0".as_ptr()
}

/// Creates an instance: checks the interface type and the callbacks, lets the model read its resources
/// (helideck: `<resources>/aircraft.toml` for an FMU packaged for another aircraft, else
/// `<resources>/sh2f.toml`) and build its variable table, and checks the GUID against the model's. Any
/// refusal returns NULL with the reason logged (on stderr when there is no logger).
pub unsafe fn fmi2Instantiate<M: FmiModel>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| -> fmi2Component {
        const F: &str = "fmi2Instantiate";
        if functions.is_null() {
            report_without_logger::<M>(F, "the callback functions pointer is NULL; no instance created");
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL, points to the importer's fmi2CallbackFunctions; copied at once.
        let cb = unsafe { *functions };
        let Some(logger) = cb.logger else {
            report_without_logger::<M>(
                F,
                "the callback functions have no logger (FMI 2.0 requires one); no instance created",
            );
            return std::ptr::null_mut();
        };
        let env = cb.componentEnvironment;
        let refuse = |why: String| -> fmi2Component {
            log_without_instance(logger, env, instanceName, &format!("{F}: {why}; no instance created"));
            std::ptr::null_mut()
        };
        let name = match text(instanceName) {
            Some(n) if !n.is_empty() => n,
            _ => return refuse("instanceName is NULL or empty".into()),
        };
        if fmuType != fmi2CoSimulation {
            let what =
                if fmuType == fmi2ModelExchange { "Model Exchange".to_string() } else { format!("fmuType {fmuType}") };
            return refuse(format!("{what} is not provided: {} is a Co-Simulation FMU only", M::IDENTIFIER));
        }
        let Some(guid) = text(fmuGUID) else {
            return refuse("fmuGUID is NULL (the modelDescription.xml guid of this FMU is required)".into());
        };
        let location = text(fmuResourceLocation);
        let model = match M::instantiate(location.as_deref()) {
            Ok(m) => m,
            Err(e) => return refuse(e),
        };
        if !guid_matches(&guid, model.guid()) {
            return refuse(format!("GUID \"{guid}\" does not match \"{}\", {}", model.guid(), model.guid_origin()));
        }
        let logging_on = loggingOn != fmi2False;
        let sink = Fmi2Sink { callback: logger, environment: env, instance_name: c_text(&name) };
        let log = Logger::new(Some(Box::new(sink)), M::LOG_CATEGORIES, logging_on);
        let inst = match Instance::new(log, logging_on, model, &WORDS) {
            Ok(i) => i,
            Err(e) => return refuse(e),
        };
        if inst.log.events_enabled() {
            inst.log.event(&inst.model.instantiated_event());
        }
        Box::into_raw(Box::new(inst)) as fmi2Component
    }));
    made.unwrap_or_else(|p| {
        report_without_logger::<M>(
            "fmi2Instantiate",
            &format!("internal fault caught at the C boundary: {}", panic_text(p.as_ref())),
        );
        std::ptr::null_mut()
    })
}

pub unsafe fn fmi2FreeInstance<M: FmiModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let mut ok = false;
    call::<M>(c, Function::fmi2FreeInstance, String::new, |inst| {
        inst.log.event("freed");
        inst.retire();
        ok = true;
        OK
    });
    if ok {
        // SAFETY: a live instance made by Box::into_raw in fmi2Instantiate, now retired; the
        // importer may not use the pointer after this call.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance<M>) }));
    }
}

pub unsafe fn fmi2SetDebugLogging<M: FmiModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2SetDebugLogging,
        || format!("loggingOn = {loggingOn}, nCategories = {nCategories}"),
        |inst| {
            let (cats, _) = unsafe { arrays(categories, nCategories, categories)? };
            let mut names = Vec::with_capacity(cats.len());
            for (i, p) in cats.iter().enumerate() {
                names.push(text(*p).ok_or_else(|| format!("categories[{i}] is NULL"))?);
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            match inst.log.set(loggingOn != fmi2False, &refs) {
                Ok(()) => OK,
                Err(unknown) => {
                    let declared: Vec<&str> = M::LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    inst.log.warning(&format!(
                        "fmi2SetDebugLogging: unknown log categories {:?} ignored (declared: {})",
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

pub unsafe fn fmi2SetupExperiment<M: FmiModel>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2SetupExperiment,
        || {
            format!(
                "toleranceDefined = {toleranceDefined}, tolerance = {tolerance}, startTime = {startTime}, stopTimeDefined = {stopTimeDefined}, stopTime = {stopTime}"
            )
        },
        |inst| {
            let tol = (toleranceDefined != fmi2False).then_some(tolerance);
            let stop = (stopTimeDefined != fmi2False).then_some(stopTime);
            inst.setup_experiment(tol, startTime, stop)
        },
    )
}

pub unsafe fn fmi2EnterInitializationMode<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, Function::fmi2EnterInitializationMode, String::new, |inst| inst.enter_initialization_mode())
}

pub unsafe fn fmi2ExitInitializationMode<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, Function::fmi2ExitInitializationMode, String::new, |inst| inst.exit_initialization_mode())
}

pub unsafe fn fmi2Terminate<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, Function::fmi2Terminate, String::new, |inst| inst.terminate())
}

pub unsafe fn fmi2Reset<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, Function::fmi2Reset, String::new, |inst| inst.reset())
}

// -------------------------------------------------------------------------------------------------
// Variable access

unsafe fn get<M: FmiModel, T: Scalar, C: Wire<T>>(
    c: fmi2Component,
    f: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut C,
) -> fmi2Status {
    call::<M>(
        c,
        f,
        || format!("nvr = {nvr}"),
        |inst| {
            let (vrs, out) = unsafe { arrays_mut(vr, nvr, value)? };
            inst.get::<T, C>(vrs, out)
        },
    )
}

unsafe fn set<M: FmiModel, T: Scalar, C: Wire<T>>(
    c: fmi2Component,
    f: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const C,
) -> fmi2Status {
    call::<M>(
        c,
        f,
        || format!("nvr = {nvr}"),
        |inst| {
            let (vrs, values) = unsafe { arrays(vr, nvr, value)? };
            inst.set::<T, C>(vrs, values)
        },
    )
}

pub unsafe fn fmi2GetReal<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { get::<M, f64, fmi2Real>(c, Function::fmi2GetReal, vr, nvr, value) }
}

pub unsafe fn fmi2GetInteger<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { get::<M, i32, fmi2Integer>(c, Function::fmi2GetInteger, vr, nvr, value) }
}

pub unsafe fn fmi2GetBoolean<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { get::<M, bool, fmi2Boolean>(c, Function::fmi2GetBoolean, vr, nvr, value) }
}

/// The models have no String variables: any value reference is unknown.
pub unsafe fn fmi2GetString<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetString,
        || format!("nvr = {nvr}"),
        |inst| {
            let (vrs, _) = unsafe { arrays_mut(vr, nvr, value)? };
            match vrs.first() {
                None => OK,
                Some(v) => Err(no_string(inst, *v)),
            }
        },
    )
}

fn no_string<M: FmiModel>(inst: &Instance<M>, vr: u32) -> String {
    match inst.model.lookup(vr) {
        Some(var) => format!(
            "value reference {vr} ({}) is a {} variable, not a String (this FMU has none)",
            var.name,
            var.ty.name()
        ),
        None => format!("value reference {vr} is not a variable of this FMU (it has no String variables)"),
    }
}

pub unsafe fn fmi2SetReal<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { set::<M, f64, fmi2Real>(c, Function::fmi2SetReal, vr, nvr, value) }
}

pub unsafe fn fmi2SetInteger<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe { set::<M, i32, fmi2Integer>(c, Function::fmi2SetInteger, vr, nvr, value) }
}

pub unsafe fn fmi2SetBoolean<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe { set::<M, bool, fmi2Boolean>(c, Function::fmi2SetBoolean, vr, nvr, value) }
}

pub unsafe fn fmi2SetString<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2SetString,
        || format!("nvr = {nvr}"),
        |inst| {
            let (vrs, _) = unsafe { arrays(vr, nvr, value)? };
            match vrs.first() {
                None => OK,
                Some(v) => Err(no_string(inst, *v)),
            }
        },
    )
}

// -------------------------------------------------------------------------------------------------
// FMU state

/// # Safety
/// A non-NULL `s` must be an fmi2FMUstate: the marker check refuses most other pointers.
unsafe fn snapshot<'a, M: FmiModel>(s: fmi2FMUstate) -> Result<&'a mut Snapshot<M>, String> {
    if s.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: see above: the marker is read through the raw pointer, before any reference is formed.
    if unsafe { marker(s) } != M::SNAPSHOT_MAGIC {
        return Err(format!("FMUstate does not point to a live {} FMU state (freed, or another FMU's)", M::IDENTIFIER));
    }
    // SAFETY: a live FMU state of this model (its marker says so), made by Box::into_raw here.
    Ok(unsafe { &mut *(s as *mut Snapshot<M>) })
}

pub unsafe fn fmi2GetFMUstate<M: FmiModel>(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    call::<M>(c, Function::fmi2GetFMUstate, String::new, |inst| {
        if FMUstate.is_null() {
            return Err("the FMUstate pointer is NULL".into());
        }
        let snap = Snapshot::<M>::of_face(inst.core, inst.model.memory(), inst.model.digest(), &WORDS);
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
        } else {
            // FMI 2.0: a non-NULL *FMUstate is a state this FMU returned earlier, to be reused.
            *unsafe { snapshot::<M>(*slot)? } = snap;
        }
        inst.log.event(&format!("FMU state saved at t = {} s", inst.core.time));
        OK
    })
}

pub unsafe fn fmi2SetFMUstate<M: FmiModel>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call::<M>(c, Function::fmi2SetFMUstate, String::new, |inst| {
        let snap = unsafe { snapshot::<M>(FMUstate)? };
        if snap.digest != inst.model.digest() {
            return Err(format!("the FMU state was made with other {}", M::RESOURCE_WORDS));
        }
        let (core, memory) = (snap.core, snap.memory);
        inst.restore(&core, &memory)
    })
}

pub unsafe fn fmi2FreeFMUstate<M: FmiModel>(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    call::<M>(c, Function::fmi2FreeFMUstate, String::new, |_| {
        if FMUstate.is_null() {
            return Err("the FMUstate pointer is NULL".into());
        }
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            return OK;
        }
        let snap = unsafe { snapshot::<M>(*slot)? };
        snap.magic = 0;
        // SAFETY: a live snapshot made by Box::into_raw in fmi2GetFMUstate or fmi2DeSerializeFMUstate.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
        *slot = std::ptr::null_mut();
        OK
    })
}

pub unsafe fn fmi2SerializedFMUstateSize<M: FmiModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    call::<M>(c, Function::fmi2SerializedFMUstateSize, String::new, |_| {
        unsafe { snapshot::<M>(FMUstate)? };
        if size.is_null() {
            return Err("the size pointer is NULL".into());
        }
        // SAFETY: non-NULL pointer to the importer's size_t.
        unsafe { *size = serialized_size::<M>() };
        OK
    })
}

pub unsafe fn fmi2SerializeFMUstate<M: FmiModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2SerializeFMUstate,
        || format!("size = {size}"),
        |inst| {
            let snap = unsafe { snapshot::<M>(FMUstate)? };
            let expected = serialized_size::<M>();
            if size != expected {
                return Err(format!(
                    "size = {size}, but this FMU's states serialize to {expected} bytes (fmi2SerializedFMUstateSize)"
                ));
            }
            if serializedState.is_null() {
                return Err(format!("serializedState is NULL but size = {size}"));
            }
            let bytes = snap.serialize(inst.model.guid());
            // SAFETY: the importer provides `size` writable bytes; exactly that many are written.
            unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), serializedState as *mut u8, expected) };
            OK
        },
    )
}

pub unsafe fn fmi2DeSerializeFMUstate<M: FmiModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2DeSerializeFMUstate,
        || format!("size = {size}"),
        |inst| {
            if FMUstate.is_null() {
                return Err("the FMUstate pointer is NULL".into());
            }
            if serializedState.is_null() && size > 0 {
                return Err(format!("serializedState is NULL but size = {size}"));
            }
            let (_, bytes) = unsafe { arrays(serializedState, size, serializedState as *const u8)? };
            let snap =
                Snapshot::deserialize(bytes, &inst.model).map_err(|e| format!("serialized state refused: {e}"))?;
            if let Some(why) = face_refusal(snap.tag, &WORDS, &crate::fmi::FACES) {
                return Err(format!("serialized state refused: {why}"));
            }
            if snap.digest != inst.model.digest() {
                return Err(format!("serialized state refused: it was made with other {}", M::RESOURCE_WORDS));
            }
            inst.admissible(&snap.core, &snap.memory).map_err(|e| format!("serialized state refused: {e}"))?;
            // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
            let slot = unsafe { &mut *FMUstate };
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                *unsafe { snapshot::<M>(*slot)? } = snap;
            }
            OK
        },
    )
}

// -------------------------------------------------------------------------------------------------
// Derivatives: not provided (the model description says so); refused with the reason.

pub unsafe fn fmi2GetDirectionalDerivative<M: FmiModel>(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetDirectionalDerivative,
        || format!("nUnknown = {nUnknown}, nKnown = {nKnown}"),
        |_| Err("not provided: the model description declares providesDirectionalDerivative=\"false\"".into()),
    )
}

pub unsafe fn fmi2SetRealInputDerivatives<M: FmiModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2SetRealInputDerivatives,
        || format!("nvr = {nvr}"),
        |_| {
            Err("not provided: the model description declares canInterpolateInputs=\"false\" (inputs hold over each step)".into())
        },
    )
}

pub unsafe fn fmi2GetRealOutputDerivatives<M: FmiModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetRealOutputDerivatives,
        || format!("nvr = {nvr}"),
        |_| Err("not provided: the model description declares maxOutputDerivativeOrder=\"0\"".into()),
    )
}

// -------------------------------------------------------------------------------------------------
// Stepping and status

pub unsafe fn fmi2DoStep<M: FmiModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2DoStep,
        || {
            format!(
                "t = {currentCommunicationPoint}, h = {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"
            )
        },
        |inst| inst.do_step(currentCommunicationPoint, communicationStepSize),
    )
}

/// Steps never run asynchronously, so there is never a step to cancel: always an illegal call.
pub unsafe fn fmi2CancelStep<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, Function::fmi2CancelStep, String::new, |_| {
        Err("no asynchronous step is running (fmi2DoStep never returns fmi2Pending)".into())
    })
}

fn kind_name(s: fmi2StatusKind) -> String {
    match s {
        fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        fmi2PendingStatus => "fmi2PendingStatus".into(),
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        fmi2Terminated => "fmi2Terminated".into(),
        other => format!("status kind {other} (not an fmi2StatusKind)"),
    }
}

fn wrong_kind(s: fmi2StatusKind, wanted: &str) -> String {
    format!("{} is not answered here ({wanted})", kind_name(s))
}

/// fmi2DoStepStatus: every step completes within fmi2DoStep, so the answer is the last step's
/// status, fmi2OK (a failed step leaves the instance in the Error state, where this is not allowed).
pub unsafe fn fmi2GetStatus<M: FmiModel>(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetStatus,
        || kind_name(s),
        |_| {
            if s != fmi2DoStepStatus {
                return Err(wrong_kind(s, "fmi2GetStatus answers fmi2DoStepStatus"));
            }
            if value.is_null() {
                return Err("value is NULL".into());
            }
            unsafe { *value = fmi2OK };
            OK
        },
    )
}

/// fmi2LastSuccessfulTime: the end of the last step (the start time before any step).
pub unsafe fn fmi2GetRealStatus<M: FmiModel>(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetRealStatus,
        || kind_name(s),
        |inst| {
            if s != fmi2LastSuccessfulTime {
                return Err(wrong_kind(s, "fmi2GetRealStatus answers fmi2LastSuccessfulTime"));
            }
            if value.is_null() {
                return Err("value is NULL".into());
            }
            unsafe { *value = inst.core.time };
            OK
        },
    )
}

/// FMI 2.0 defines no Integer status.
pub unsafe fn fmi2GetIntegerStatus<M: FmiModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetIntegerStatus,
        || kind_name(s),
        |_| Err(wrong_kind(s, "FMI 2.0 defines no Integer status")),
    )
}

/// fmi2Terminated: false; the FMU never asks to end a simulation.
pub unsafe fn fmi2GetBooleanStatus<M: FmiModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetBooleanStatus,
        || kind_name(s),
        |_| {
            if s != fmi2Terminated {
                return Err(wrong_kind(s, "fmi2GetBooleanStatus answers fmi2Terminated"));
            }
            if value.is_null() {
                return Err("value is NULL".into());
            }
            unsafe { *value = fmi2False };
            OK
        },
    )
}

/// fmi2PendingStatus: a fixed text, since no step is ever pending.
pub unsafe fn fmi2GetStringStatus<M: FmiModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    call::<M>(
        c,
        Function::fmi2GetStringStatus,
        || kind_name(s),
        |_| {
            if s != fmi2PendingStatus {
                return Err(wrong_kind(s, "fmi2GetStringStatus answers fmi2PendingStatus"));
            }
            if value.is_null() {
                return Err("value is NULL".into());
            }
            unsafe { *value = c"no step is pending: fmi2DoStep always completes before it returns".as_ptr() };
            OK
        },
    )
}

/// Exports the 34 FMI 2.0 Co-Simulation functions of one model from the crate that invokes it (a cdylib
/// exports exactly one model's functions: src/fmus/helideck for
/// [`crate::models::helideck::fmu::Helideck`], src/fmus/shipmotion for
/// [`crate::models::shipmotion::fmu::ShipMotion`]). Each is one line, made from the one list of the
/// functions ([`crate::fmi2_functions`]): the generic function of this module for `$model`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_exports {
            use $crate::fmi::fmi2::types::*;
            $crate::fmi2_functions!(@list [export $model]);
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::helideck::Aircraft;
    use crate::models::helideck::fmu::Helideck;

    fn boxed() -> fmi2Component {
        let log = Logger::new(None, Helideck::LOG_CATEGORIES, false);
        let model = Helideck::new(Aircraft::sh2f(), crate::models::helideck::fmu::Table::sh2f(), 0, "sh2f.toml".into());
        let inst = Instance::new(log, false, model, &WORDS).expect("instance");
        Box::into_raw(Box::new(inst)) as fmi2Component
    }

    #[test]
    fn a_panic_inside_a_call_is_caught_answered_fmi2error_and_leaves_the_instance_readable() {
        let c = boxed();
        assert_eq!(
            call::<Helideck>(c, Function::fmi2SetupExperiment, String::new, |_| panic!("injected fault")),
            fmi2Error
        );
        let inst = unsafe { &mut *(c as *mut Instance<Helideck>) };
        assert_eq!(inst.core.state, CallState::Error);
        let mut x = 0.0;
        let v = [crate::models::helideck::fmu::variables::vr::SHIP_ROLL];
        assert_eq!(
            unsafe { fmi2GetReal::<Helideck>(c, v.as_ptr(), 1, &mut x) },
            fmi2OK,
            "Get* still allowed in the Error state"
        );
        assert_eq!(unsafe { fmi2Reset::<Helideck>(c) }, fmi2OK);
        assert_eq!(inst.core.state, CallState::Instantiated);
        unsafe { fmi2FreeInstance::<Helideck>(c) };
    }
}
