//! A minimal FMI 2.0 Co-Simulation importer: loads an FMU binary with `dlopen`, resolves its 34
//! functions and drives instances through the C ABI, as a co-simulation master does. The default
//! scenario of `helideck` runs the packaged FMU through it, and the ABI tests and benchmarks include
//! this file (`#[path]`), so there is one loader.
//!
//! Self-contained on purpose (std, libc and `helideck::fmi::fmi2::types` only).
//!
//! The logger it hands the FMU is declared with six fixed arguments `(env, instance, status,
//! category, format, arg)`: the FMU's logger type is variadic, and on Linux x86_64 and aarch64 a
//! variadic call passes these the same way as a fixed one. helideck always logs as `("%s", message)`;
//! a format other than `"%s"` is recorded verbatim.
#![allow(dead_code, non_snake_case)]

use helideck::fmi::fmi2::types::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::Path;
use std::sync::Mutex;

// The FMU's functions (`Api`, resolved by name) and `FUNCTION_NAMES`, from the one list of the 34
// functions that the FMU's exports are made from.
helideck::fmi2_functions!(@list [loader]);

/// The `cargo build` arguments that build into the profile folder `target/<profile>` this program (or test)
/// runs from: none for `debug`, `--release`, else `--profile <profile>`.
pub fn profile_args(profile: &str) -> Vec<String> {
    match profile {
        "debug" => Vec::new(),
        "release" => vec!["--release".to_string()],
        other => vec!["--profile".to_string(), other.to_string()],
    }
}

/// A loaded FMU binary. Never unloaded: a Rust cdylib registers thread-local destructors, and
/// unloading it while threads live is unsafe.
pub struct Library {
    pub api: Api,
}

fn dl_error() -> String {
    // SAFETY: dlerror returns NULL or a C string valid until the next dl* call on this thread.
    let e = unsafe { libc::dlerror() };
    if e.is_null() {
        "unknown dlopen error".into()
    } else {
        unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
    }
}

/// A binary loaded with dlopen (never unloaded, as [`Library`]) and its symbols by name: the one loader of
/// both FMI faces' importers (this file's FMI 2.0 one, the tests' FMI 3.0 one).
pub struct Symbols<'a> {
    handle: *mut c_void,
    path: &'a Path,
}

impl<'a> Symbols<'a> {
    /// dlopen(path, RTLD_NOW | RTLD_LOCAL), or why not.
    pub fn open(path: &'a Path) -> Result<Symbols<'a>, String> {
        let c_path = CString::new(path.as_os_str().as_encoded_bytes())
            .map_err(|_| format!("{}: NUL in path", path.display()))?;
        // SAFETY: loading a shared library runs its initialisers; that is what an importer does.
        let handle = unsafe { libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(format!("cannot load {}: {}", path.display(), dl_error()));
        }
        Ok(Symbols { handle, path })
    }

    /// The address of an exported symbol, or which is missing.
    pub fn resolve(&self, name: &str) -> Result<*mut c_void, String> {
        let c_name = CString::new(name).map_err(|_| format!("NUL in symbol name {name:?}"))?;
        // SAFETY: handle is a live library handle (never closed).
        let p = unsafe { libc::dlsym(self.handle, c_name.as_ptr()) };
        if p.is_null() { Err(format!("{} does not export {name}", self.path.display())) } else { Ok(p) }
    }
}

impl Library {
    /// dlopen + dlsym of all 34 functions; names the first that is missing.
    pub fn load(path: &Path) -> Result<Library, String> {
        let symbols = Symbols::open(path)?;
        // SAFETY: each symbol is the FMU's exported function of that name, whose signature the FMI 2.0
        // headers fix and the list repeats.
        let api = unsafe { Api::resolve(|name| symbols.resolve(name))? };
        Ok(Library { api })
    }
}

/// One message the FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Where an instance's logger writes: owned by the importer, handed to the FMU as the environment.
#[derive(Default)]
pub struct LogBook {
    pub records: Mutex<Vec<Record>>,
    /// Also print each message to stderr.
    pub echo: bool,
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() { String::new() } else { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() }
}

/// The logger given to the FMU (see the module note on its fixed arguments).
pub unsafe extern "C" fn record_log(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogBook this importer passed as componentEnvironment; it outlives the instance.
    let book = unsafe { &*(env as *const LogBook) };
    let fmt = lossy(format);
    let message = if fmt == "%s" { lossy(arg) } else { fmt };
    let record = Record { status, category: lossy(category), message };
    if book.echo {
        eprintln!("[{}] {}: {}", status_name(record.status), record.category, record.message);
    }
    if let Ok(mut r) = book.records.lock() {
        r.push(record);
    }
}

/// The callbacks struct pointing at [`record_log`]; memory callbacks are not given (the FMU
/// declares canNotUseMemoryManagementFunctions).
pub fn callbacks(book: &LogBook) -> fmi2CallbackFunctions {
    // SAFETY: record_log's fixed-argument signature is call-compatible with the variadic logger type
    // on the supported platforms (module note).
    let logger: fmi2CallbackLogger = unsafe {
        std::mem::transmute::<unsafe extern "C" fn(_, _, _, _, _, *const c_char), fmi2CallbackLogger>(record_log)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: book as *const LogBook as *mut c_void,
    }
}

/// `file://` URI of a folder, percent-escaping everything but unreserved characters and `/`.
pub fn file_uri(dir: &Path) -> String {
    let mut s = String::from("file://");
    for &b in dir.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

/// One live instance; freed on drop.
pub struct Instance<'a> {
    pub api: &'a Api,
    pub c: fmi2Component,
    pub log: Box<LogBook>,
    name: CString,
}

// An instance is used by one thread at a time (the FMI contract); the FMU keeps no globals.
unsafe impl Send for Instance<'_> {}

impl<'a> Instance<'a> {
    /// fmi2Instantiate for Co-Simulation; the error is the FMU's logged reason.
    pub fn new(
        lib: &'a Library,
        name: &str,
        guid: &str,
        resource_uri: &str,
        logging_on: bool,
    ) -> Result<Instance<'a>, String> {
        let log = Box::new(LogBook::default());
        let name = CString::new(name).map_err(|_| "NUL in instance name".to_string())?;
        let guid = CString::new(guid).map_err(|_| "NUL in GUID".to_string())?;
        let uri = CString::new(resource_uri).map_err(|_| "NUL in resource URI".to_string())?;
        let cb = callbacks(&log);
        // SAFETY: every pointer is valid for the call; the log book outlives the instance.
        let c = unsafe {
            (lib.api.fmi2Instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &cb,
                fmi2False,
                c_int::from(logging_on),
            )
        };
        if c.is_null() {
            let why = log
                .records
                .lock()
                .map(|r| r.iter().map(|m| m.message.clone()).collect::<Vec<_>>().join("; "))
                .unwrap_or_default();
            return Err(if why.is_empty() { "fmi2Instantiate returned NULL".into() } else { why });
        }
        Ok(Instance { api: &lib.api, c, log, name })
    }

    pub fn messages(&self) -> Vec<Record> {
        self.log.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    pub fn clear_messages(&self) {
        if let Ok(mut r) = self.log.records.lock() {
            r.clear();
        }
    }

    /// The last message logged, if any.
    pub fn last_message(&self) -> String {
        self.log.records.lock().ok().and_then(|r| r.last().map(|m| m.message.clone())).unwrap_or_default()
    }

    pub fn setup(&self, start: f64) -> fmi2Status {
        unsafe { (self.api.fmi2SetupExperiment)(self.c, fmi2False, 0.0, start, fmi2False, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (self.api.fmi2ExitInitializationMode)(self.c) }
    }
    /// SetupExperiment(start 0) + Enter/ExitInitializationMode.
    pub fn initialize(&self) -> fmi2Status {
        self.setup(0.0).max(self.enter_init()).max(self.exit_init())
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, fmi2True) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (self.api.fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { (self.api.fmi2Reset)(self.c) }
    }
    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        unsafe { (self.api.fmi2SetReal)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        unsafe { (self.api.fmi2SetInteger)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        let c: Vec<fmi2Boolean> = v.iter().map(|&b| c_int::from(b)).collect();
        unsafe { (self.api.fmi2SetBoolean)(self.c, vr.as_ptr(), vr.len(), c.as_ptr()) }
    }
    pub fn get_real(&self, vr: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        let s = unsafe { (self.api.fmi2GetReal)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_integer(&self, vr: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![i32::MIN; vr.len()];
        let s = unsafe { (self.api.fmi2GetInteger)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_boolean(&self, vr: &[u32]) -> (fmi2Status, Vec<bool>) {
        let mut v = vec![-1; vr.len()];
        let s = unsafe { (self.api.fmi2GetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v.iter().map(|&b| b != 0).collect())
    }
    /// One Real, panicking on a non-OK status (for tests and the default run).
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, fmi2OK, "fmi2GetReal({vr}): {}", self.last_message());
        v[0]
    }
    pub fn integer(&self, vr: u32) -> i32 {
        let (s, v) = self.get_integer(&[vr]);
        assert_eq!(s, fmi2OK, "fmi2GetInteger({vr}): {}", self.last_message());
        v[0]
    }
    pub fn boolean(&self, vr: u32) -> bool {
        let (s, v) = self.get_boolean(&[vr]);
        assert_eq!(s, fmi2OK, "fmi2GetBoolean({vr}): {}", self.last_message());
        v[0]
    }
    pub fn get_state(&self) -> (fmi2Status, fmi2FMUstate) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { (self.api.fmi2GetFMUstate)(self.c, &mut st) };
        (s, st)
    }
    pub fn set_state(&self, st: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.api.fmi2SetFMUstate)(self.c, st) }
    }
    pub fn free_state(&self, st: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (self.api.fmi2FreeFMUstate)(self.c, st) }
    }
    /// Serialized bytes of a state (size query + serialize).
    pub fn serialize(&self, st: fmi2FMUstate) -> Result<Vec<u8>, fmi2Status> {
        let mut n = 0usize;
        let s = unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, st, &mut n) };
        if s != fmi2OK {
            return Err(s);
        }
        let mut b = vec![0u8; n];
        let s = unsafe { (self.api.fmi2SerializeFMUstate)(self.c, st, b.as_mut_ptr() as *mut fmi2Byte, n) };
        if s != fmi2OK { Err(s) } else { Ok(b) }
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe {
            (self.api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut st)
        };
        (s, st)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance pointer came from fmi2Instantiate and is freed exactly once here.
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
        let _ = &self.name;
    }
}
