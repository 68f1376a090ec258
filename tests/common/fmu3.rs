//! A minimal FMI 3.0 Co-Simulation importer for the tests, the twin of src/tools/fmu.rs's FMI 2.0 one: loads
//! an FMU binary with `dlopen`, resolves its 75 FMI 3.0 functions (from the one list the FMU's exports are
//! made from, `helideck::fmi3_functions!`) and drives instances through the C ABI, as a co-simulation
//! master does. The log callback and the intermediate-update callback record into a [`Book`] the importer
//! owns and hands the FMU as `instanceEnvironment`.
#![allow(dead_code, non_snake_case)]

use helideck::fmi::fmi3::types::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::Path;
use std::sync::Mutex;

helideck::fmi3_functions!(@list [loader]);

/// A loaded FMU binary, its FMI 3.0 functions. Never unloaded (as src/tools/fmu.rs's).
pub struct Library {
    pub api: Api,
}

impl Library {
    /// dlopen + dlsym of all 75 functions (src/tools/fmu.rs's loader); names the first that is missing.
    pub fn load(path: &Path) -> Result<Library, String> {
        let symbols = super::fmu::Symbols::open(path)?;
        // SAFETY: each symbol is the FMU's exported function of that name, whose signature the FMI 3.0
        // headers fix and the list repeats.
        let api = unsafe { Api::resolve(|name| symbols.resolve(name))? };
        Ok(Library { api })
    }
}

/// One message the FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub status: fmi3Status,
    pub category: String,
    pub message: String,
}

/// One intermediate update the FMU made: (time, intermediateStepFinished, canReturnEarly).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Update {
    pub time: f64,
    pub step_finished: bool,
    pub can_return_early: bool,
}

/// What the callbacks record, owned by the importer and handed to the FMU as the environment.
#[derive(Default)]
pub struct Book {
    pub records: Mutex<Vec<Record>>,
    pub updates: Mutex<Vec<Update>>,
    /// Ask for an early return at this time from every intermediate update that allows it.
    pub early_return_at: Mutex<Option<f64>>,
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() { String::new() } else { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() }
}

pub unsafe extern "C" fn record_log(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the Book this importer passed; it outlives the instance.
    let book = unsafe { &*(env as *const Book) };
    if let Ok(mut r) = book.records.lock() {
        r.push(Record { status, category: lossy(category), message: lossy(message) });
    }
}

pub unsafe extern "C" fn record_update(
    env: fmi3InstanceEnvironment,
    time: fmi3Float64,
    _set_requested: fmi3Boolean,
    _get_allowed: fmi3Boolean,
    step_finished: fmi3Boolean,
    can_return_early: fmi3Boolean,
    early_return_requested: *mut fmi3BooleanByte,
    early_return_time: *mut fmi3Float64,
) {
    // SAFETY: env is the Book this importer passed; the out-pointers are the FMU's, valid for the call.
    let book = unsafe { &*(env as *const Book) };
    if let Ok(mut u) = book.updates.lock() {
        u.push(Update { time, step_finished, can_return_early });
    }
    if let (true, Ok(Some(at))) = (can_return_early, book.early_return_at.lock().map(|a| *a)) {
        unsafe {
            *early_return_requested = 1;
            *early_return_time = at;
        }
    }
}

/// How to instantiate.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub intermediate_update: bool,
}

impl Default for Options {
    fn default() -> Options {
        Options { logging_on: true, event_mode_used: false, early_return_allowed: false, intermediate_update: false }
    }
}

/// What fmi3DoStep answered.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    pub status: fmi3Status,
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// One live instance; freed on drop.
pub struct Instance<'a> {
    pub api: &'a Api,
    pub c: fmi3Instance,
    pub book: Box<Book>,
}

unsafe impl Send for Instance<'_> {}

impl<'a> Instance<'a> {
    /// fmi3InstantiateCoSimulation; the error is the FMU's logged reason.
    pub fn new(
        lib: &'a Library,
        name: &str,
        token: &str,
        resource_path: Option<&str>,
        o: Options,
    ) -> Result<Instance<'a>, String> {
        let book = Box::new(Book::default());
        let name = CString::new(name).map_err(|_| "NUL in instance name".to_string())?;
        let token = CString::new(token).map_err(|_| "NUL in token".to_string())?;
        let path = resource_path.map(|p| CString::new(p).expect("no NUL"));
        let env = &*book as *const Book as *mut c_void;
        // SAFETY: every pointer is valid for the call; the book outlives the instance.
        let c = unsafe {
            (lib.api.fmi3InstantiateCoSimulation)(
                name.as_ptr(),
                token.as_ptr(),
                path.as_ref().map_or(std::ptr::null(), |p| p.as_ptr()),
                false,
                o.logging_on,
                o.event_mode_used,
                o.early_return_allowed,
                std::ptr::null(),
                0,
                env,
                Some(record_log),
                if o.intermediate_update { Some(record_update) } else { None },
            )
        };
        if c.is_null() {
            let why = book.records.lock().map(|r| r.iter().map(|m| m.message.clone()).collect::<Vec<_>>().join("; "));
            return Err(why.unwrap_or_default());
        }
        Ok(Instance { api: &lib.api, c, book })
    }

    pub fn messages(&self) -> Vec<Record> {
        self.book.records.lock().map(|r| r.clone()).unwrap_or_default()
    }
    pub fn last_message(&self) -> String {
        self.book.records.lock().ok().and_then(|r| r.last().map(|m| m.message.clone())).unwrap_or_default()
    }
    pub fn updates(&self) -> Vec<Update> {
        self.book.updates.lock().map(|u| u.clone()).unwrap_or_default()
    }

    pub fn enter_init(&self, start: f64) -> fmi3Status {
        unsafe { (self.api.fmi3EnterInitializationMode)(self.c, false, 0.0, start, false, 0.0) }
    }
    pub fn exit_init(&self) -> fmi3Status {
        unsafe { (self.api.fmi3ExitInitializationMode)(self.c) }
    }
    /// EnterInitializationMode(start 0) + ExitInitializationMode.
    pub fn initialize(&self) -> fmi3Status {
        self.enter_init(0.0).max(self.exit_init())
    }
    pub fn do_step(&self, t: f64, h: f64) -> Step {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let status =
            unsafe { (self.api.fmi3DoStep)(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        Step {
            status,
            event_handling_needed: event,
            terminate_simulation: terminate,
            early_return: early,
            last_successful_time: last,
        }
    }
    pub fn enter_event_mode(&self) -> fmi3Status {
        unsafe { (self.api.fmi3EnterEventMode)(self.c) }
    }
    pub fn enter_step_mode(&self) -> fmi3Status {
        unsafe { (self.api.fmi3EnterStepMode)(self.c) }
    }
    /// fmi3UpdateDiscreteStates: the status and the five flags.
    pub fn update_discrete_states(&self) -> (fmi3Status, [bool; 5]) {
        let mut f = [true; 5];
        let mut next = f64::NAN;
        let [a, b, c, d, e] = &mut f;
        let s = unsafe { (self.api.fmi3UpdateDiscreteStates)(self.c, a, b, c, d, e, &mut next) };
        (s, f)
    }
    pub fn terminate(&self) -> fmi3Status {
        unsafe { (self.api.fmi3Terminate)(self.c) }
    }
    pub fn reset(&self) -> fmi3Status {
        unsafe { (self.api.fmi3Reset)(self.c) }
    }
    pub fn set_float64(&self, vr: &[u32], v: &[f64]) -> fmi3Status {
        unsafe { (self.api.fmi3SetFloat64)(self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len()) }
    }
    pub fn set_int32(&self, vr: &[u32], v: &[i32]) -> fmi3Status {
        unsafe { (self.api.fmi3SetInt32)(self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len()) }
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> fmi3Status {
        let bytes: Vec<u8> = v.iter().map(|&b| u8::from(b)).collect();
        unsafe { (self.api.fmi3SetBoolean)(self.c, vr.as_ptr(), vr.len(), bytes.as_ptr(), bytes.len()) }
    }
    pub fn get_float64(&self, vr: &[u32]) -> (fmi3Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        let s = unsafe { (self.api.fmi3GetFloat64)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
        (s, v)
    }
    pub fn get_int32(&self, vr: &[u32]) -> (fmi3Status, Vec<i32>) {
        let mut v = vec![i32::MIN; vr.len()];
        let s = unsafe { (self.api.fmi3GetInt32)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
        (s, v)
    }
    pub fn get_boolean(&self, vr: &[u32]) -> (fmi3Status, Vec<bool>) {
        let mut v = vec![0xA5u8; vr.len()];
        let s = unsafe { (self.api.fmi3GetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
        assert!(s != fmi3OK || v.iter().all(|&b| b <= 1), "an fmi3Boolean written as 0 or 1: {v:?}");
        (s, v.iter().map(|&b| b != 0).collect())
    }
    pub fn float64(&self, vr: u32) -> f64 {
        let (s, v) = self.get_float64(&[vr]);
        assert_eq!(s, fmi3OK, "fmi3GetFloat64({vr}): {}", self.last_message());
        v[0]
    }
    pub fn boolean(&self, vr: u32) -> bool {
        let (s, v) = self.get_boolean(&[vr]);
        assert_eq!(s, fmi3OK, "fmi3GetBoolean({vr}): {}", self.last_message());
        v[0]
    }
    pub fn get_state(&self) -> (fmi3Status, fmi3FMUState) {
        let mut st: fmi3FMUState = std::ptr::null_mut();
        let s = unsafe { (self.api.fmi3GetFMUState)(self.c, &mut st) };
        (s, st)
    }
    pub fn set_state(&self, st: fmi3FMUState) -> fmi3Status {
        unsafe { (self.api.fmi3SetFMUState)(self.c, st) }
    }
    pub fn free_state(&self, st: &mut fmi3FMUState) -> fmi3Status {
        unsafe { (self.api.fmi3FreeFMUState)(self.c, st) }
    }
    /// Serialized bytes of a state (size query + serialize).
    pub fn serialize(&self, st: fmi3FMUState) -> Result<Vec<u8>, fmi3Status> {
        let mut n = 0usize;
        let s = unsafe { (self.api.fmi3SerializedFMUStateSize)(self.c, st, &mut n) };
        if s != fmi3OK {
            return Err(s);
        }
        let mut b = vec![0u8; n];
        let s = unsafe { (self.api.fmi3SerializeFMUState)(self.c, st, b.as_mut_ptr(), n) };
        if s != fmi3OK { Err(s) } else { Ok(b) }
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
        let mut st: fmi3FMUState = std::ptr::null_mut();
        let s = unsafe { (self.api.fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut st) };
        (s, st)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance pointer came from fmi3InstantiateCoSimulation and is freed exactly once here.
        unsafe { (self.api.fmi3FreeInstance)(self.c) };
    }
}
