//! The FMI 3.0 face through its real C ABI, beside FMI 2.0's in the same binary (the twin of
//! tests/fmi_abi.rs): the cdylib loaded with dlopen through the tests' FMI 3.0 loader (tests/common/fmu3.rs),
//! every call made as an importer makes it. The same call sequence through both faces of one .so gives
//! every output bit for bit; the misuse table of docs/FMU.md holds with fmi3 statuses; the FMI 3.0 state
//! machine (Event Mode when the importer uses it, refused when not); FMU states of one face refused by the
//! other with the reason; what FMI 3.0 adds and this FMU does not provide (Model Exchange, Scheduled
//! Execution, clocks, arrays, other types) refused with the reason; the shipmotion binary through FMI 3.0.

mod common;

use common::fmu3::{Instance as Instance3, Library as Library3, Options};
use common::{instance, library_path, resources_dir, ship_instance, shipmotion_library_path};
use helideck::fmi::fmi2::types::{fmi2Error, fmi2OK};
use helideck::fmi::fmi3::types::*;
use helideck::models::helideck::fmu::variables::{VARIABLES, VarType, vr};
use std::ffi::{CString, c_void};
use std::ptr::{null, null_mut};
use std::sync::OnceLock;

fn library3() -> &'static Library3 {
    static LIB: OnceLock<Library3> = OnceLock::new();
    LIB.get_or_init(|| Library3::load(&library_path()).unwrap_or_else(|e| panic!("{e}")))
}

fn ship_library3() -> &'static Library3 {
    static LIB: OnceLock<Library3> = OnceLock::new();
    LIB.get_or_init(|| Library3::load(&shipmotion_library_path()).unwrap_or_else(|e| panic!("{e}")))
}

/// FMI 3.0's resourcePath: the folder's absolute path with a trailing separator (it holds a space).
fn resource_path() -> String {
    format!("{}/", resources_dir().display())
}

fn instance3(name: &str, o: Options) -> Instance3<'static> {
    Instance3::new(library3(), name, helideck::models::helideck::fmu::GUID, Some(&resource_path()), o)
        .unwrap_or_else(|e| panic!("fmi3InstantiateCoSimulation: {e}"))
}

fn ready3(name: &str, o: Options) -> Instance3<'static> {
    let inst = instance3(name, o);
    assert_eq!(inst.initialize(), fmi3OK, "{}", inst.last_message());
    inst
}

fn vrs(ty: VarType) -> Vec<u32> {
    VARIABLES.iter().filter(|v| v.ty == ty).map(|v| v.vr).collect()
}

/// Every variable's value through FMI 3.0, as bits.
fn values3(inst: &Instance3) -> (Vec<u64>, Vec<i32>, Vec<bool>) {
    let (s1, r) = inst.get_float64(&vrs(VarType::Real));
    let (s2, i) = inst.get_int32(&vrs(VarType::Integer));
    let (s3, b) = inst.get_boolean(&vrs(VarType::Boolean));
    assert_eq!((s1, s2, s3), (fmi3OK, fmi3OK, fmi3OK), "{}", inst.last_message());
    (r.iter().map(|x| x.to_bits()).collect(), i, b)
}

/// Every variable's value through FMI 2.0, as bits.
fn values2(inst: &common::fmu::Instance) -> (Vec<u64>, Vec<i32>, Vec<bool>) {
    let (s1, r) = inst.get_real(&vrs(VarType::Real));
    let (s2, i) = inst.get_integer(&vrs(VarType::Integer));
    let (s3, b) = inst.get_boolean(&vrs(VarType::Boolean));
    assert_eq!((s1, s2, s3), (fmi2OK, fmi2OK, fmi2OK), "{}", inst.last_message());
    (r.iter().map(|x| x.to_bits()).collect(), i, b)
}

fn assert_refused(inst: &Instance3, status: fmi3Status, needles: &[&str]) {
    assert_eq!(status, fmi3Error, "expected fmi3Error; log: {:?}", inst.messages());
    let rec = inst.messages().last().cloned().expect("a message");
    for n in needles {
        assert!(rec.message.contains(n), "message {:?} should name {n:?}", rec.message);
    }
    assert_eq!(rec.status, fmi3Error);
    assert_eq!(rec.category, "logStatusError");
}

// -------------------------------------------------------------------------------------------------
// The binary

#[test]
fn one_binary_exports_both_faces_and_fmi3_get_version_is_3_0() {
    for path in [library_path(), shipmotion_library_path()] {
        let lib = Library3::load(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(common::fmu3::FUNCTION_NAMES.len(), 75);
        let v = unsafe { std::ffi::CStr::from_ptr((lib.api.fmi3GetVersion)()) };
        assert_eq!(v.to_str().unwrap(), "3.0");
        common::fmu::Library::load(&path).unwrap_or_else(|e| panic!("the FMI 2.0 face of the same binary: {e}"));
    }
}

// -------------------------------------------------------------------------------------------------
// The same behaviour through both faces

/// A quasi-steady run through both faces of the same .so with the same call sequence: inputs and
/// parameters set, a roll ramp through the slide onset and the lift-off at 0.1 s steps; every output
/// equal bit for bit after every step.
#[test]
fn a_quasi_steady_roll_ramp_gives_every_output_bit_for_bit_through_both_faces() {
    let two = instance("ramp2");
    let three = instance3("ramp3", Options::default());
    let set_both = |vr: u32, x: f64| {
        assert_eq!(two.set_real(&[vr], &[x]), fmi2OK, "{}", two.last_message());
        assert_eq!(three.set_float64(&[vr], &[x]), fmi3OK, "{}", three.last_message());
    };
    set_both(vr::WIND_SPEED, 12.0);
    set_both(vr::WIND_DIRECTION, 0.4);
    set_both(vr::DECK_FRICTION, 0.45);
    assert_eq!(two.set_integer(&[vr::ROTOR_STATE], &[2]), fmi2OK);
    assert_eq!(three.set_int32(&[vr::ROTOR_STATE], &[2]), fmi3OK);
    assert_eq!(two.set_boolean(&[vr::TAIL_WHEEL_LOCKED], &[true]), fmi2OK);
    assert_eq!(three.set_boolean(&[vr::TAIL_WHEEL_LOCKED], &[true]), fmi3OK);
    assert_eq!(two.setup(0.0).max(two.enter_init()), fmi2OK);
    assert_eq!(three.enter_init(0.0), fmi3OK);
    assert_eq!(values2(&two), values3(&three), "Initialization Mode");
    assert_eq!(two.exit_init(), fmi2OK);
    assert_eq!(three.exit_init(), fmi3OK);
    assert_eq!(values2(&two), values3(&three), "after initialization");
    let (h, rate) = (0.1, 1f64.to_radians());
    let (mut slid, mut lifted) = (false, false);
    for k in 0..400 {
        let t = k as f64 * h;
        set_both(vr::SHIP_ROLL, rate * (t + h));
        set_both(vr::SHIP_ROLL_RATE, rate);
        assert_eq!(two.do_step(t, h), fmi2OK, "{}", two.last_message());
        let s = three.do_step(t, h);
        assert_eq!(s.status, fmi3OK, "{}", three.last_message());
        assert!(!s.early_return && !s.event_handling_needed && !s.terminate_simulation, "{s:?}");
        assert_eq!(s.last_successful_time.to_bits(), (t + h).to_bits());
        assert_eq!(values2(&two), values3(&three), "after the step at t = {t}");
        slid |= three.boolean(vr::SLIDE_ACTIVE);
        lifted |= three.boolean(vr::LIFTOFF_ACTIVE);
    }
    assert!(slid && lifted, "the ramp passes the slide onset and the lift-off");
    assert_eq!(two.terminate(), fmi2OK);
    assert_eq!(three.terminate(), fmi3OK);
    assert_eq!(values2(&two), values3(&three), "Terminated");
}

#[test]
fn the_shipmotion_binary_instantiates_and_steps_through_fmi3_as_through_fmi2() {
    use helideck::models::shipmotion::fmu::{GUID, vr as ship};
    let two = ship_instance("ship2");
    let three = Instance3::new(ship_library3(), "ship3", GUID, Some(&resource_path()), Options::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let none = Instance3::new(ship_library3(), "ship3-null", GUID, None, Options::default())
        .unwrap_or_else(|e| panic!("shipmotion needs no resources: {e}"));
    drop(none);
    assert_eq!(two.initialize(), fmi2OK, "{}", two.last_message());
    assert_eq!(three.initialize(), fmi3OK, "{}", three.last_message());
    let outs = [ship::SHIP_ROLL, ship::SHIP_PITCH, ship::SHIP_ACCEL_Z];
    for k in 0..50 {
        let t = k as f64 * 0.1;
        assert_eq!(two.do_step(t, 0.1), fmi2OK);
        let s = three.do_step(t, 0.1);
        assert_eq!(
            (s.status, s.early_return, s.event_handling_needed),
            (fmi3OK, false, false),
            "{}",
            three.last_message()
        );
        let (a, b) = (two.get_real(&outs).1, three.get_float64(&outs).1);
        assert_eq!(
            a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }
    assert!(three.float64(ship::SHIP_ROLL) != 0.0, "the ship moves");
}

// -------------------------------------------------------------------------------------------------
// The FMI 3.0 state machine

#[test]
fn with_event_mode_used_initialization_ends_in_event_mode_and_its_transitions_work() {
    let o = Options { event_mode_used: true, ..Options::default() };
    let inst = ready3("events", o);
    assert_refused(&inst, inst.do_step(0.0, 0.1).status, &["fmi3DoStep", "illegal call sequence", "Event Mode"]);
    assert_eq!(inst.reset(), fmi3OK);
    assert_eq!(inst.initialize(), fmi3OK);
    assert_eq!(inst.update_discrete_states(), (fmi3OK, [false; 5]));
    assert_eq!(inst.enter_step_mode(), fmi3OK, "{}", inst.last_message());
    // a roll ramp: the step whose end changes a flag (slide.active at about 19 deg) asks for Event Mode
    let (h, rate) = (0.1, 1f64.to_radians());
    let mut events = Vec::new();
    for k in 0..300 {
        let t = k as f64 * h;
        assert_eq!(inst.set_float64(&[vr::SHIP_ROLL], &[rate * (t + h)]), fmi3OK);
        let before = inst.boolean(vr::SLIDE_ACTIVE);
        let s = inst.do_step(t, h);
        assert_eq!(s.status, fmi3OK, "{}", inst.last_message());
        assert!(!s.early_return, "quasi-steady: events fall on communication points");
        assert_eq!(s.last_successful_time.to_bits(), (t + h).to_bits());
        if inst.boolean(vr::SLIDE_ACTIVE) != before {
            assert!(s.event_handling_needed, "slide.active changed in the step ending at {}", t + h);
        }
        if s.event_handling_needed {
            events.push(t + h);
            assert_eq!(inst.enter_event_mode(), fmi3OK, "{}", inst.last_message());
            assert_eq!(inst.update_discrete_states(), (fmi3OK, [false; 5]));
            assert_eq!(inst.set_float64(&[vr::WIND_SPEED], &[0.0]), fmi3OK, "inputs may be set in Event Mode");
            assert_eq!(inst.enter_step_mode(), fmi3OK);
        }
    }
    assert!(!events.is_empty(), "the ramp passes the slide onset");
    assert!(events[0] > 18f64.to_radians() / rate && events[0] < 21f64.to_radians() / rate, "{events:?}");
    assert_eq!(inst.enter_event_mode(), fmi3OK);
    assert_eq!(inst.terminate(), fmi3OK, "Terminate from Event Mode");
}

#[test]
fn without_event_mode_used_event_mode_is_refused_and_no_step_asks_for_it() {
    let inst = ready3("no events", Options::default());
    let (h, rate) = (0.1, 1f64.to_radians());
    for k in 0..250 {
        let t = k as f64 * h;
        assert_eq!(inst.set_float64(&[vr::SHIP_ROLL], &[rate * (t + h)]), fmi3OK);
        let s = inst.do_step(t, h);
        assert_eq!(s.status, fmi3OK);
        assert!(!s.event_handling_needed && !s.early_return, "{s:?}");
    }
    assert!(inst.boolean(vr::SLIDE_ACTIVE));
    assert_refused(&inst, inst.update_discrete_states().0, &["illegal call sequence", "Step Mode"]);
    let inst = ready3("no events 2", Options::default());
    assert_refused(&inst, inst.enter_event_mode(), &["fmi3EnterEventMode", "eventModeUsed = false"]);
    let inst = ready3("no events 3", Options::default());
    assert_refused(&inst, inst.enter_step_mode(), &["fmi3EnterStepMode", "illegal call sequence", "Step Mode"]);
}

#[test]
fn the_intermediate_update_callback_is_told_only_times_inside_the_step_and_steps_still_end_at_t_plus_h() {
    let o = Options { early_return_allowed: true, intermediate_update: true, ..Options::default() };
    let inst = ready3("updates", o);
    let (h, rate) = (0.1, 1f64.to_radians());
    let mut t = 0.0;
    while t < 25.0 {
        assert_eq!(inst.set_float64(&[vr::SHIP_ROLL], &[rate * (t + h)]), fmi3OK);
        let before = inst.updates().len();
        let s = inst.do_step(t, h);
        assert_eq!(s.status, fmi3OK, "{}", inst.last_message());
        for u in &inst.updates()[before..] {
            assert!(u.time >= t && u.time <= t + h, "{u:?} outside [{t}, {}]", t + h);
        }
        assert!(!s.early_return, "quasi-steady: no early return");
        t = s.last_successful_time;
    }
}

#[test]
fn calls_out_of_sequence_are_illegal_and_the_error_state_leaves_reading_restoring_and_reset() {
    let inst = instance3("sequence", Options::default());
    assert_refused(&inst, inst.do_step(0.0, 0.1).status, &["fmi3DoStep", "illegal call sequence", "Instantiated"]);
    let (s, _) = inst.get_float64(&[vr::SHIP_ROLL]);
    assert_eq!(s, fmi3OK, "Get* in the Error state");
    assert_refused(&inst, inst.exit_init(), &["illegal call sequence", "Error"]);
    assert_eq!(inst.reset(), fmi3OK);
    assert_eq!(inst.initialize(), fmi3OK);
    assert_eq!(inst.terminate(), fmi3OK);
    assert_refused(&inst, inst.terminate(), &["fmi3Terminate", "illegal call sequence", "Terminated"]);
}

// -------------------------------------------------------------------------------------------------
// Instantiation

fn logged_reason(f: impl FnOnce(*mut c_void) -> fmi3Instance) -> String {
    let book = Box::new(common::fmu3::Book::default());
    let c = f(&*book as *const _ as *mut c_void);
    assert!(c.is_null(), "NULL expected");
    book.records.lock().unwrap().iter().map(|r| r.message.clone()).collect::<Vec<_>>().join("; ")
}

#[test]
fn model_exchange_scheduled_execution_a_wrong_token_and_intermediate_variables_are_refused_with_the_reason() {
    let api = &library3().api;
    let name = CString::new("x").unwrap();
    let token = CString::new(helideck::models::helideck::fmu::GUID).unwrap();
    let path = CString::new(resource_path()).unwrap();
    let log = Some(common::fmu3::record_log as fmi3LogMessageCallback);
    let me = logged_reason(|env| unsafe {
        (api.fmi3InstantiateModelExchange)(name.as_ptr(), token.as_ptr(), path.as_ptr(), false, true, env, log)
    });
    assert!(me.contains("Model Exchange is not provided"), "{me}");
    let se = logged_reason(|env| unsafe {
        (api.fmi3InstantiateScheduledExecution)(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            false,
            true,
            env,
            log,
            None,
            None,
            None,
        )
    });
    assert!(se.contains("Scheduled Execution is not provided"), "{se}");
    let wrong = CString::new("00000000-0000-0000-0000-000000000000").unwrap();
    let cs = |token: *const i8, path: *const i8, n: usize, vrs: *const u32| {
        logged_reason(|env| unsafe {
            (api.fmi3InstantiateCoSimulation)(
                name.as_ptr(),
                token,
                path,
                false,
                true,
                false,
                false,
                vrs,
                n,
                env,
                log,
                None,
            )
        })
    };
    let w = cs(wrong.as_ptr(), path.as_ptr(), 0, null());
    assert!(w.contains("instantiationToken") && w.contains(helideck::models::helideck::fmu::GUID), "{w}");
    assert!(cs(null(), path.as_ptr(), 0, null()).contains("instantiationToken is NULL"));
    let v = [vr::SHIP_ROLL];
    let iv = cs(token.as_ptr(), path.as_ptr(), 1, v.as_ptr());
    assert!(iv.contains("intermediateUpdate") && iv.contains("value reference 0"), "{iv}");
    let rel = CString::new("resources/").unwrap();
    assert!(cs(token.as_ptr(), rel.as_ptr(), 0, null()).contains("not an absolute path"));
    let nothing = cs(token.as_ptr(), null(), 0, null());
    assert!(nothing.contains("resourcePath is NULL"), "{nothing}");
    // a file: URI, as FMI 2.0 gives, is accepted as well as the native path
    let uri = common::fmu::file_uri(&resources_dir());
    Instance3::new(library3(), "uri", helideck::models::helideck::fmu::GUID, Some(&uri), Options::default())
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn with_logging_off_no_debug_message_is_sent_but_a_refusal_still_gives_its_reason() {
    let inst = instance3("quiet", Options { logging_on: false, ..Options::default() });
    assert!(inst.messages().is_empty(), "no logEvents message with loggingOn = false: {:?}", inst.messages());
    assert_eq!(inst.do_step(0.0, 0.1).status, fmi3Error);
    let m = inst.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!((m[0].status, m[0].category.as_str()), (fmi3Error, "logStatusError"));
    assert!(m[0].message.contains("fmi3DoStep") && m[0].message.contains("Instantiated"), "{:?}", m[0]);
}

// -------------------------------------------------------------------------------------------------
// Misuse of variable access

#[test]
fn wrong_types_unknown_references_arrays_and_null_pointers_are_refused_naming_what() {
    let inst = ready3("access", Options::default());
    let (s, _) = inst.get_float64(&[vr::ROTOR_STATE]);
    assert_refused(&inst, s, &["fmi3GetFloat64", "rotor.state", "Int32", "fmi3Get/SetInt32"]);
    let inst = ready3("access", Options::default());
    let (s, _) = inst.get_float64(&[9999]);
    assert_refused(&inst, s, &["value reference 9999", "not a variable"]);
    let inst = ready3("access", Options::default());
    assert_refused(
        &inst,
        inst.set_float64(&[vr::SHIP_ROLL], &[2.0]),
        &["ship.roll", "outside its declared range", "previous value 0"],
    );
    assert_eq!(inst.float64(vr::SHIP_ROLL), 0.0, "nothing stored");
    // every type this FMU has no variable of, named with the variable's own type
    let inst = ready3("types", Options::default());
    let mut x32 = 0f32;
    let s = unsafe { (inst.api.fmi3GetFloat32)(inst.c, [vr::SHIP_ROLL].as_ptr(), 1, &mut x32, 1) };
    assert_refused(&inst, s, &["value reference 0", "ship.roll", "Float64", "not Float32", "fmi3GetFloat64"]);
    type Setter = fn(&Instance3) -> fmi3Status;
    let setters: [(&str, Setter); 3] = [
        ("Int8", |i| unsafe { (i.api.fmi3SetInt8)(i.c, [vr::ROTOR_STATE].as_ptr(), 1, [1i8].as_ptr(), 1) }),
        ("UInt64", |i| unsafe { (i.api.fmi3SetUInt64)(i.c, [vr::ROTOR_STATE].as_ptr(), 1, [1u64].as_ptr(), 1) }),
        ("String", |i| unsafe { (i.api.fmi3SetString)(i.c, [vr::ROTOR_STATE].as_ptr(), 1, [null()].as_ptr(), 1) }),
    ];
    for (name, set) in setters {
        let inst = ready3("types", Options::default());
        assert_refused(&inst, set(&inst), &["rotor.state", "Int32", &format!("not {name}")]);
    }
    let mut bin: fmi3Binary = null();
    let mut size = 0usize;
    let s = unsafe { (inst.api.fmi3GetBinary)(inst.c, [vr::TAIL_WHEEL_LOCKED].as_ptr(), 1, &mut size, &mut bin, 1) };
    assert_refused(&inst, s, &["tailWheel.locked", "Boolean", "not Binary"]);
    let mut clock = 0u8;
    let s = unsafe { (inst.api.fmi3GetClock)(inst.c, [vr::SHIP_ROLL].as_ptr(), 1, &mut clock) };
    assert_eq!(s, fmi3Error, "clocks: only in Event Mode, and there are none");
    // arrays: nValues must equal nValueReferences
    let inst = ready3("arrays", Options::default());
    let mut two = [0.0; 2];
    let s = unsafe { (inst.api.fmi3GetFloat64)(inst.c, [vr::SHIP_ROLL].as_ptr(), 1, two.as_mut_ptr(), 2) };
    assert_refused(&inst, s, &["nValues = 2", "nValueReferences = 1", "scalar"]);
    // NULL arrays with a count, and the empty call
    let inst = ready3("nulls", Options::default());
    let s = unsafe { (inst.api.fmi3GetFloat64)(inst.c, null(), 1, two.as_mut_ptr(), 1) };
    assert_refused(&inst, s, &["valueReferences[] is NULL"]);
    let inst = ready3("nulls", Options::default());
    let s = unsafe { (inst.api.fmi3SetFloat64)(inst.c, [vr::SHIP_ROLL].as_ptr(), 1, null(), 1) };
    assert_refused(&inst, s, &["values[] is NULL"]);
    let inst = ready3("nulls", Options::default());
    assert_eq!(unsafe { (inst.api.fmi3GetFloat64)(inst.c, null(), 0, null_mut(), 0) }, fmi3OK);
    // a Boolean byte other than 0 or 1 is C truth, never undefined behaviour
    let inst = instance3("truth", Options::default());
    let s = unsafe { (inst.api.fmi3SetBoolean)(inst.c, [vr::TAIL_WHEEL_LOCKED].as_ptr(), 1, [0x80u8].as_ptr(), 1) };
    assert_eq!(s, fmi3OK);
    assert_eq!(inst.enter_init(0.0), fmi3OK);
    assert!(inst.boolean(vr::TAIL_WHEEL_LOCKED));
}

#[test]
fn do_step_with_a_null_out_pointer_takes_no_step() {
    let inst = ready3("dostep nulls", Options::default());
    let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
    let s = unsafe { (inst.api.fmi3DoStep)(inst.c, 0.0, 0.1, true, &mut a, &mut b, null_mut(), &mut t) };
    assert_refused(&inst, s, &["earlyReturn pointer is NULL", "no step taken"]);
    let inst = ready3("dostep nulls 2", Options::default());
    let s = unsafe { (inst.api.fmi3DoStep)(inst.c, 0.0, 0.1, true, &mut a, &mut b, &mut c, null_mut()) };
    assert_refused(&inst, s, &["lastSuccessfulTime pointer is NULL"]);
    let inst = ready3("dostep bad h", Options::default());
    assert_refused(&inst, inst.do_step(0.0, -1.0).status, &["communicationStepSize = -1"]);
    let inst = ready3("dostep bad t", Options::default());
    assert_refused(&inst, inst.do_step(5.0, 0.1).status, &["does not continue"]);
}

#[test]
fn a_null_instance_is_refused_by_every_function_of_both_binaries() {
    for lib in [library3(), ship_library3()] {
        let a = &lib.api;
        let c = null_mut();
        let mut x = 0.0;
        let (mut f1, mut f2, mut f3) = (false, false, false);
        unsafe {
            assert_eq!((a.fmi3SetDebugLogging)(c, true, 0, null()), fmi3Error);
            assert_eq!((a.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, false, 0.0), fmi3Error);
            assert_eq!((a.fmi3ExitInitializationMode)(c), fmi3Error);
            assert_eq!((a.fmi3EnterEventMode)(c), fmi3Error);
            assert_eq!((a.fmi3Terminate)(c), fmi3Error);
            assert_eq!((a.fmi3Reset)(c), fmi3Error);
            assert_eq!((a.fmi3GetFloat64)(c, null(), 0, null_mut(), 0), fmi3Error);
            assert_eq!((a.fmi3SetInt32)(c, null(), 0, null(), 0), fmi3Error);
            assert_eq!((a.fmi3GetBoolean)(c, null(), 0, null_mut(), 0), fmi3Error);
            assert_eq!((a.fmi3GetFMUState)(c, null_mut()), fmi3Error);
            assert_eq!((a.fmi3SetFMUState)(c, null_mut()), fmi3Error);
            assert_eq!((a.fmi3DeserializeFMUState)(c, null(), 0, null_mut()), fmi3Error);
            assert_eq!((a.fmi3EnterStepMode)(c), fmi3Error);
            assert_eq!((a.fmi3DoStep)(c, 0.0, 0.1, true, &mut f1, &mut f2, &mut f3, &mut x), fmi3Error);
            assert_eq!((a.fmi3SetTime)(c, 0.0), fmi3Error);
            assert_eq!((a.fmi3ActivateModelPartition)(c, 0, 0.0), fmi3Error);
            (a.fmi3FreeInstance)(c);
        }
    }
}

#[test]
fn model_exchange_clock_configuration_and_derivative_functions_are_refused_with_the_reason() {
    let inst = ready3("me", Options::default());
    assert_refused(&inst, unsafe { (inst.api.fmi3SetTime)(inst.c, 0.0) }, &["fmi3SetTime", "Model Exchange function"]);
    let inst = ready3("se", Options::default());
    assert_refused(
        &inst,
        unsafe { (inst.api.fmi3ActivateModelPartition)(inst.c, 0, 0.0) },
        &["Scheduled Execution function"],
    );
    let inst = instance3("config", Options::default());
    assert_refused(&inst, unsafe { (inst.api.fmi3EnterConfigurationMode)(inst.c) }, &["structural parameters"]);
    let inst = ready3("derivatives", Options::default());
    let s = unsafe { (inst.api.fmi3GetDirectionalDerivative)(inst.c, null(), 0, null(), 0, null(), 0, null_mut(), 0) };
    assert_refused(&inst, s, &["providesDirectionalDerivatives"]);
    let inst = ready3("output derivatives", Options::default());
    let s = unsafe { (inst.api.fmi3GetOutputDerivatives)(inst.c, null(), 0, null(), null_mut(), 0) };
    assert_refused(&inst, s, &["maxOutputDerivativeOrder"]);
    let inst = ready3("dependencies", Options::default());
    let mut n = 0usize;
    let s = unsafe { (inst.api.fmi3GetNumberOfVariableDependencies)(inst.c, vr::SLIDE_ACTIVE, &mut n) };
    assert_refused(&inst, s, &["ModelStructure"]);
    let o = Options { event_mode_used: true, ..Options::default() };
    let inst = ready3("evaluate", o);
    assert_refused(
        &inst,
        unsafe { (inst.api.fmi3EvaluateDiscreteStates)(inst.c) },
        &["providesEvaluateDiscreteStates"],
    );
}

// -------------------------------------------------------------------------------------------------
// FMU states

#[test]
fn a_saved_state_restores_bit_for_bit_in_the_same_and_in_a_fresh_instance() {
    let inst = ready3("state", Options::default());
    let drive = |inst: &Instance3, from: usize, to: usize| {
        for k in from..to {
            let t = k as f64 * 0.1;
            assert_eq!(inst.set_float64(&[vr::SHIP_ROLL], &[0.004 * k as f64]), fmi3OK);
            assert_eq!(inst.do_step(t, 0.1).status, fmi3OK);
        }
    };
    drive(&inst, 0, 20);
    let (s, mut st) = inst.get_state();
    assert_eq!(s, fmi3OK);
    let bytes = inst.serialize(st).expect("serialize");
    assert_eq!(bytes.len(), helideck::models::helideck::fmu::SERIALIZED_STATE_SIZE);
    assert_eq!(&bytes[48..52], b"FMI3", "the face's tag after the GUID");
    drive(&inst, 20, 40);
    let after = values3(&inst);
    assert_eq!(inst.set_state(st), fmi3OK);
    drive(&inst, 20, 40);
    assert_eq!(values3(&inst), after, "the same instance, restored");
    let fresh = instance3("fresh", Options::default());
    let (s, mut st2) = fresh.deserialize(&bytes);
    assert_eq!(s, fmi3OK, "{}", fresh.last_message());
    assert_eq!(fresh.set_state(st2), fmi3OK);
    drive(&fresh, 20, 40);
    assert_eq!(values3(&fresh), after, "a fresh instance, deserialized");
    assert_eq!(inst.free_state(&mut st), fmi3OK);
    assert!(st.is_null());
    assert_eq!(fresh.free_state(&mut st2), fmi3OK);
}

#[test]
fn a_state_of_one_face_is_refused_by_the_other_with_the_reason() {
    // serialized through FMI 2.0, deserialized through FMI 3.0
    let two = instance("face2");
    assert_eq!(two.initialize(), fmi2OK);
    let (_, mut st2) = two.get_state();
    let bytes2 = two.serialize(st2).expect("serialize");
    assert_eq!(&bytes2[48..52], b"FMI2");
    let three_a = ready3("face3", Options::default());
    let (s, _) = three_a.deserialize(&bytes2);
    assert_refused(&three_a, s, &["serialized by the FMI 2.0 face (fmi2SerializeFMUstate)", "this is FMI 3.0"]);
    // and back
    let three_b = ready3("face3b", Options::default());
    let (_, mut st3) = three_b.get_state();
    let bytes3 = three_b.serialize(st3).expect("serialize");
    let (s, _) = two.deserialize(&bytes3);
    assert_eq!(s, fmi2Error);
    let m = two.last_message();
    assert!(
        m.contains("serialized by the FMI 3.0 face (fmi3SerializeFMUState)") && m.contains("this is FMI 2.0"),
        "{m}"
    );
    // an FMU state pointer of the other face: refused before anything of it is read
    let three_c = ready3("face3c", Options::default());
    assert_refused(&three_c, three_c.set_state(st2), &["FMI 2.0 state", "fmi2GetFMUstate"]);
    let two_b = instance("face2b");
    assert_eq!(two_b.initialize(), fmi2OK);
    assert_eq!(two_b.set_state(st3), fmi2Error);
    // an instance pointer of the other face
    assert_eq!(unsafe { (library3().api.fmi3Terminate)(two_b.c) }, fmi3Error);
    // each state freed by its own face (the instances that refused them are in the Error state)
    assert_eq!(two.free_state(&mut st2), fmi2OK);
    assert_eq!(three_b.free_state(&mut st3), fmi3OK);
}

// -------------------------------------------------------------------------------------------------
// Early return (the dynamic mode locates its events inside a step)

#[test]
fn in_the_dynamic_mode_a_step_returns_early_at_the_first_event_and_the_next_starts_there() {
    let o =
        Options { early_return_allowed: true, event_mode_used: true, intermediate_update: true, ..Options::default() };
    let inst = instance3("early", o);
    assert_eq!(inst.set_int32(&[vr::MODEL_MODE], &[2]), fmi3OK, "{}", inst.last_message());
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi3OK);
    assert_eq!(inst.initialize(), fmi3OK, "{}", inst.last_message());
    assert_eq!(inst.enter_step_mode(), fmi3OK);
    let (h, rate) = (0.1, 1f64.to_radians());
    let (mut t, mut early) = (0.0, None);
    while t < 30.0 && early.is_none() {
        assert_eq!(inst.set_float64(&[vr::SHIP_ROLL, vr::SHIP_ROLL_RATE], &[rate * (t + h), rate]), fmi3OK);
        let before = inst.updates().len();
        let s = inst.do_step(t, h);
        assert_eq!(s.status, fmi3OK, "{}", inst.last_message());
        for u in &inst.updates()[before..] {
            assert!(u.time >= t && u.time <= t + h && u.can_return_early, "{u:?}");
        }
        if s.early_return {
            assert!(s.last_successful_time > t && s.last_successful_time < t + h, "{s:?}");
            assert!(s.event_handling_needed, "an event at the early return, with eventModeUsed");
            early = Some(s.last_successful_time);
        }
        if s.event_handling_needed {
            assert_eq!(inst.enter_event_mode(), fmi3OK);
            assert_eq!(inst.update_discrete_states(), (fmi3OK, [false; 5]));
            assert_eq!(inst.enter_step_mode(), fmi3OK);
        }
        t = s.last_successful_time;
    }
    let te = early.expect("an early return on the ramp");
    eprintln!("first early return at t = {te} s");
    // the next step starts where the last one ended
    let s = inst.do_step(te, h);
    assert_eq!(s.status, fmi3OK, "{}", inst.last_message());
    assert!(s.last_successful_time > te);
}

#[test]
fn time_reads_the_communication_point_and_cannot_be_set() {
    use helideck::fmi::fmi3::description::TIME_VALUE_REFERENCE as TIME;
    let inst = ready3("time", Options::default());
    assert_eq!(inst.get_float64(&[TIME]), (fmi3OK, vec![0.0]));
    for k in 0..3 {
        assert_eq!(inst.do_step(k as f64 * 0.25, 0.25).status, fmi3OK);
    }
    // time among other value references, in the order asked
    let (s, v) = inst.get_float64(&[vr::SHIP_ROLL, TIME, vr::SHIP_ROLL]);
    assert_eq!((s, v[1]), (fmi3OK, 0.75));
    assert_eq!(v[0], v[2]);
    assert_eq!(inst.set_float64(&[TIME], &[3.0]), fmi3Error);
    assert!(
        inst.last_message().contains("time") && inst.last_message().contains("cannot be set"),
        "{}",
        inst.last_message()
    );
}
