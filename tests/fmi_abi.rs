//! The FMU through its real C ABI: the cdylib loaded with dlopen, every call made as an importer
//! makes it. Physics (the level-deck load split, slide before lift-off on a roll ramp, outputs equal
//! to the model's for the same inputs), the FMI semantics of INTERFACE.md, and every row of docs/FMU.md's
//! misuse table (status answered, message logged, the process alive, nothing stored).

mod common;

use common::fmu::{Instance, LogBook, callbacks, file_uri};
use common::{instance, library, resources_dir, resources_uri};
use helideck::fmi::fmi2::types::*;
use helideck::models::helideck::fmu::variables::{self, VARIABLES, VarType, vr};
use helideck::models::helideck::{Aircraft, Config, DeckState, STANDARD_GRAVITY, assess, limit_angles};
use std::ffi::{CStr, CString, c_char};
use std::ptr::{null, null_mut};

fn real_vrs() -> Vec<u32> {
    VARIABLES.iter().filter(|v| v.ty == VarType::Real).map(|v| v.vr).collect()
}
fn int_vrs() -> Vec<u32> {
    VARIABLES.iter().filter(|v| v.ty == VarType::Integer).map(|v| v.vr).collect()
}
fn bool_vrs() -> Vec<u32> {
    VARIABLES.iter().filter(|v| v.ty == VarType::Boolean).map(|v| v.vr).collect()
}

/// Every variable's value, as bits, for bit-exact comparisons.
fn snapshot(inst: &Instance) -> (Vec<u64>, Vec<i32>, Vec<bool>) {
    let (s1, r) = inst.get_real(&real_vrs());
    let (s2, i) = inst.get_integer(&int_vrs());
    let (s3, b) = inst.get_boolean(&bool_vrs());
    assert_eq!((s1, s2, s3), (fmi2OK, fmi2OK, fmi2OK), "{}", inst.last_message());
    (r.iter().map(|x| x.to_bits()).collect(), i, b)
}

/// Limit search off: for tests about other things, to keep them quick in debug builds and valgrind.
fn without_limits(inst: Instance<'static>) -> Instance<'static> {
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    inst
}

fn ready(name: &str) -> Instance<'static> {
    let inst = instance(name);
    assert_eq!(inst.initialize(), fmi2OK, "{}", inst.last_message());
    inst
}

fn assert_refused(inst: &Instance, status: fmi2Status, needles: &[&str]) {
    assert_eq!(status, fmi2Error, "expected fmi2Error; log: {:?}", inst.messages());
    let last = inst.last_message();
    for n in needles {
        assert!(last.contains(n), "message {last:?} should name {n:?}");
    }
    let rec = inst.messages().last().cloned().expect("a message");
    assert_eq!(rec.status, fmi2Error);
    assert_eq!(rec.category, "logStatusError");
}

fn weight(inst: &Instance) -> f64 {
    inst.real(vr::AIRCRAFT_MASS) * STANDARD_GRAVITY
}

fn normal_loads(inst: &Instance) -> [f64; 3] {
    [
        inst.real(vr::GEAR_RIGHT_NORMAL_FORCE),
        inst.real(vr::GEAR_LEFT_NORMAL_FORCE),
        inst.real(vr::GEAR_TAIL_NORMAL_FORCE),
    ]
}

// -------------------------------------------------------------------------------------------------
// Binary and physics

#[test]
fn binary_exports_all_34_functions_and_reports_fmi_2_0() {
    let lib = library(); // dlsym of every one of the 34 names succeeded
    assert_eq!(common::fmu::FUNCTION_NAMES.len(), 34);
    let v = unsafe { CStr::from_ptr((lib.api.fmi2GetVersion)()) };
    let p = unsafe { CStr::from_ptr((lib.api.fmi2GetTypesPlatform)()) };
    assert_eq!((v.to_str().unwrap(), p.to_str().unwrap()), ("2.0", "default"));
}

#[test]
fn level_deck_wheel_loads_balance_the_weight_with_the_tail_carrying_0_2065() {
    let inst = ready("level");
    assert_eq!(inst.do_step(0.0, 1.0 / 3.0), fmi2OK);
    let [right, left, tail] = normal_loads(&inst);
    let w = weight(&inst);
    assert!((right - left).abs() <= 1e-9 * w, "left {left} = right {right}");
    assert!(((right + left + tail) - w).abs() <= 1e-6 * w, "sum {} = weight {w}", right + left + tail);
    assert!((tail / w - 0.2065).abs() < 5e-4, "tail share {}", tail / w);
    for v in [
        vr::GEAR_RIGHT_SIDE_FORCE,
        vr::GEAR_LEFT_SIDE_FORCE,
        vr::GEAR_TAIL_SIDE_FORCE,
        vr::GEAR_RIGHT_DRAG_FORCE,
        vr::HELO_ROLL,
    ] {
        assert!(inst.real(v).abs() < 1e-6, "vr {v} on a level calm deck: {}", inst.real(v));
    }
    assert_eq!((inst.integer(vr::STATUS), inst.integer(vr::LIFTOFF_WHEEL)), (0, 0));
    assert_eq!((inst.real(vr::SLIDE_MARGIN), inst.real(vr::LIFTOFF_MARGIN)), (1.0, 1.0));
}

#[test]
fn on_a_roll_ramp_it_slides_before_the_left_wheel_lifts_where_the_limit_outputs_said() {
    let inst = ready("ramp");
    let h = 1.0 / 3.0;
    let rate = 40f64.to_radians() / 120.0;
    let predicted = (inst.real(vr::LIMIT_SLIDE_ROLL), inst.real(vr::LIMIT_LIFTOFF_ROLL));
    let (mut slide_at, mut lift_at, mut wheel) = (None, None, 0);
    let mut prev_roll = 0.0;
    for k in 0..360 {
        let roll = rate * (k as f64) * h;
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[roll]), fmi2OK);
        assert_eq!(inst.do_step(k as f64 * h, h), fmi2OK);
        if slide_at.is_none() && inst.boolean(vr::SLIDE_ACTIVE) {
            slide_at = Some((prev_roll, roll));
        }
        if lift_at.is_none() && inst.boolean(vr::LIFTOFF_ACTIVE) {
            lift_at = Some((prev_roll, roll));
            wheel = inst.integer(vr::LIFTOFF_WHEEL);
            assert!(inst.integer(vr::STATUS) >= 2, "tipping once a wheel is off");
            assert_eq!(inst.real(vr::GEAR_LEFT_NORMAL_FORCE), 0.0, "the lifted wheel carries nothing");
        }
        prev_roll = roll;
    }
    let (s0, s1) = slide_at.expect("slides within 40 deg on a worn deck");
    let (l0, l1) = lift_at.expect("a wheel lifts within 40 deg");
    assert!(s1 < l1, "slides (at {s1}) before a wheel lifts (at {l1})");
    assert_eq!(wheel, 2, "starboard side down lifts the left main wheel");
    assert!(
        s0 < predicted.0 && predicted.0 <= s1,
        "slide onset between {s0} and {s1}; limit.slideRoll said {}",
        predicted.0
    );
    assert!(
        l0 < predicted.1 && predicted.1 <= l1,
        "lift-off between {l0} and {l1}; limit.liftoffRoll said {}",
        predicted.1
    );
    // the built-in case's known thresholds (no wind): about 19.3 and 30.6 deg
    assert!(
        (predicted.0.to_degrees() - 19.29).abs() < 0.05 && (predicted.1.to_degrees() - 30.55).abs() < 0.05,
        "{predicted:?}"
    );
}

/// The FMU is a faithful wrapper: for the same inputs, every output is the model's, bit for bit.
#[test]
fn outputs_are_the_models_assessment_and_limit_angles_for_the_same_inputs() {
    let inst = ready("wrapper");
    let deck = DeckState {
        roll_rad: 0.21,
        pitch_rad: -0.03,
        roll_rate_radps: 0.05,
        pitch_rate_radps: -0.01,
        roll_accel_radps2: 0.1,
        pitch_accel_radps2: 0.02,
        accel_deck_mps2: nalgebra::Vector3::new(0.3, -0.9, 0.4),
        wind_speed_mps: 17.0,
        wind_direction_rad: 1.2,
        rotor_thrust_n: 5000.0,
    };
    let inputs = [
        (vr::SHIP_ROLL, deck.roll_rad),
        (vr::SHIP_PITCH, deck.pitch_rad),
        (vr::SHIP_ROLL_RATE, deck.roll_rate_radps),
        (vr::SHIP_PITCH_RATE, deck.pitch_rate_radps),
        (vr::SHIP_ROLL_ACCEL, deck.roll_accel_radps2),
        (vr::SHIP_PITCH_ACCEL, deck.pitch_accel_radps2),
        (vr::SHIP_ACCEL_X, 0.3),
        (vr::SHIP_ACCEL_Y, -0.9),
        (vr::SHIP_ACCEL_Z, 0.4),
        (vr::WIND_SPEED, deck.wind_speed_mps),
        (vr::WIND_DIRECTION, deck.wind_direction_rad),
        (vr::ROTOR_THRUST, deck.rotor_thrust_n),
        (vr::DECK_FRICTION, 0.4),
        (vr::AIRCRAFT_HEADING, 0.1),
    ];
    let (vrs, vals): (Vec<u32>, Vec<f64>) = inputs.iter().copied().unzip();
    assert_eq!(inst.set_real(&vrs, &vals), fmi2OK);
    assert_eq!(inst.do_step(0.0, 0.5), fmi2OK);
    let ac = Aircraft::sh2f();
    let cfg = Config { friction: 0.4, heading_rad: 0.1, ..Config::reference(ac.friction_efficiency) };
    let a = assess(&ac, &cfg, &deck);
    let l = limit_angles(&ac, &cfg, &deck, None);
    let expect = [
        (vr::GEAR_RIGHT_NORMAL_FORCE, a.gear_force_n[0].z),
        (vr::GEAR_LEFT_NORMAL_FORCE, a.gear_force_n[1].z),
        (vr::GEAR_TAIL_NORMAL_FORCE, a.gear_force_n[2].z),
        (vr::GEAR_RIGHT_SIDE_FORCE, a.gear_force_n[0].y),
        (vr::GEAR_TAIL_SIDE_FORCE, a.gear_force_n[2].y),
        (vr::GEAR_LEFT_DRAG_FORCE, a.gear_force_n[1].x),
        (vr::HELO_ROLL, a.rotation_rad.x),
        (vr::HELO_YAW, a.rotation_rad.z),
        (vr::HELO_Z, a.displacement_m.z),
        (vr::SLIDE_MARGIN, a.margins.slide),
        (vr::LIFTOFF_MARGIN, a.margins.liftoff),
        (vr::LIMIT_SLIDE_ROLL, l.slide_roll_rad),
        (vr::LIMIT_LIFTOFF_ROLL, l.liftoff_roll_rad),
    ];
    for (v, want) in expect {
        assert_eq!(inst.real(v).to_bits(), want.to_bits(), "vr {v}: FMU {} model {want}", inst.real(v));
    }
    assert_eq!(inst.integer(vr::STATUS), a.status as i32);
    assert_eq!(inst.boolean(vr::SLIDE_ACTIVE), a.slide_active);
}

#[test]
fn aircraft_mass_override_scales_the_wheel_loads() {
    let inst = instance("mass");
    assert_eq!(inst.set_real(&[vr::AIRCRAFT_MASS], &[5000.0]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    let sum: f64 = normal_loads(&inst).iter().sum();
    assert!((sum - 5000.0 * STANDARD_GRAVITY).abs() < 1e-6 * sum, "sum {sum}");
}

// -------------------------------------------------------------------------------------------------
// Semantics

#[test]
fn initialization_mode_computes_outputs_on_demand_and_after_it_only_do_step_changes_them() {
    let inst = instance("semantics");
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.enter_init(), fmi2OK);
    let level = inst.real(vr::GEAR_RIGHT_NORMAL_FORCE);
    assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[0.2]), fmi2OK);
    let rolled = inst.real(vr::GEAR_RIGHT_NORMAL_FORCE);
    assert!(rolled > level, "Initialization Mode: outputs follow the inputs on demand ({level} -> {rolled})");
    assert_eq!(inst.exit_init(), fmi2OK);
    assert_eq!(inst.real(vr::GEAR_RIGHT_NORMAL_FORCE), rolled);
    assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[0.0]), fmi2OK);
    assert_eq!(inst.real(vr::GEAR_RIGHT_NORMAL_FORCE), rolled, "a set between steps changes no output");
    assert_eq!(inst.real(vr::SHIP_ROLL), 0.0, "but the input reads back");
    assert_eq!(inst.do_step(0.0, 0.25), fmi2OK);
    assert_eq!(inst.real(vr::GEAR_RIGHT_NORMAL_FORCE), level, "the step's outputs are the equilibrium for its inputs");
    // tunable parameter between steps: takes effect at the next step
    assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[0.25]), fmi2OK);
    assert_eq!(inst.do_step(0.25, 0.25), fmi2OK);
    let m_worn = inst.real(vr::SLIDE_MARGIN);
    assert_eq!(inst.set_real(&[vr::DECK_FRICTION], &[0.9]), fmi2OK);
    assert_eq!(inst.real(vr::SLIDE_MARGIN), m_worn);
    assert_eq!(inst.do_step(0.5, 0.25), fmi2OK);
    assert!(inst.real(vr::SLIDE_MARGIN) > m_worn, "more friction, more margin");
    // variable step size and a Boolean tunable
    assert_eq!(inst.set_boolean(&[vr::TAIL_WHEEL_LOCKED], &[false]), fmi2OK);
    assert_eq!(inst.do_step(0.75, 0.01), fmi2OK);
    assert_eq!(inst.real(vr::GEAR_TAIL_SIDE_FORCE), 0.0, "a castoring tail wheel carries no side force");
    let mut t = 0.0;
    assert_eq!(unsafe { (inst.api.fmi2GetRealStatus)(inst.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
    assert!((t - 0.76).abs() < 1e-15);
}

#[test]
fn output_limits_switch_the_limit_outputs_and_their_validity() {
    let inst = ready("limits");
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    assert!(inst.boolean(vr::LIMIT_VALID));
    assert!(inst.real(vr::LIMIT_SLIDE_ROLL) > 0.0);
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.do_step(1.0, 1.0), fmi2OK);
    assert!(!inst.boolean(vr::LIMIT_VALID));
    assert_eq!((inst.real(vr::LIMIT_SLIDE_ROLL), inst.real(vr::LIMIT_LIFTOFF_ROLL)), (0.0, 0.0));
}

#[test]
fn differentiate_angles_derives_the_rates_from_successive_rolls() {
    // a roll ramp at a steady rate: from the second step on, the derived rate is that rate and the
    // derived acceleration 0, so the outputs equal an instance told the rate explicitly
    let derived = instance("differentiated");
    assert_eq!(derived.set_boolean(&[vr::SHIP_DIFFERENTIATE_ANGLES], &[true]), fmi2OK);
    let told = instance("told");
    // a far spot makes rates matter: the centripetal load of omega x (omega x r)
    for inst in [&derived, &told] {
        assert_eq!(inst.set_real(&[vr::SPOT_Y, vr::SPOT_Z], &[6.0, 8.0]), fmi2OK);
        assert_eq!(inst.initialize(), fmi2OK);
    }
    let rate = 0.2;
    let h = 0.5;
    for k in 0..4 {
        let roll = rate * h * k as f64;
        assert_eq!(derived.set_real(&[vr::SHIP_ROLL, vr::SHIP_ROLL_RATE], &[roll, 1.9]), fmi2OK, "rate input ignored");
        let told_rate = if k == 0 { 0.0 } else { rate };
        assert_eq!(told.set_real(&[vr::SHIP_ROLL, vr::SHIP_ROLL_RATE], &[roll, told_rate]), fmi2OK);
        assert_eq!(derived.do_step(k as f64 * h, h), fmi2OK);
        assert_eq!(told.do_step(k as f64 * h, h), fmi2OK);
        let (a, b) = (derived.real(vr::HELO_Y), told.real(vr::HELO_Y));
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-9), "step {k}: derived {a} vs told {b}");
    }
    // the rate changes the answer, so the comparison above can fail
    let with_rate = told.real(vr::HELO_Y);
    assert_eq!(told.set_real(&[vr::SHIP_ROLL, vr::SHIP_ROLL_RATE], &[rate * h * 3.0, 0.0]), fmi2OK);
    assert_eq!(told.do_step(4.0 * h, h), fmi2OK);
    assert!((told.real(vr::HELO_Y) - with_rate).abs() > 1e-9, "rate 0.2 rad/s moves the c.g. at a far spot");
}

// -------------------------------------------------------------------------------------------------
// Call sequence

#[test]
fn calls_out_of_sequence_are_illegal_and_leave_only_reading_restoring_and_reset() {
    let inst = instance("sequence");
    assert_refused(&inst, inst.do_step(0.0, 1.0), &["fmi2DoStep", "illegal call sequence", "Instantiated"]);
    assert_eq!(inst.reset(), fmi2OK, "fmi2Reset recovers");
    let (s, _) = inst.get_real(&[vr::SHIP_ROLL]);
    assert_refused(&inst, s, &["fmi2GetReal", "illegal call sequence", "Instantiated"]);
    assert_eq!(inst.reset(), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    let before = snapshot(&inst);
    assert_refused(&inst, inst.setup(0.0), &["fmi2SetupExperiment", "illegal call sequence", "Step Complete"]);
    // now in the Error state: reading works and shows the previous outputs; stepping and setting do not
    assert_eq!(snapshot(&inst), before);
    assert_refused(&inst, inst.do_step(1.0, 1.0), &["illegal call sequence", "Error"]);
    assert_refused(&inst, inst.set_real(&[vr::SHIP_ROLL], &[0.1]), &["illegal call sequence"]);
    assert_eq!(inst.reset(), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    assert_eq!(inst.terminate(), fmi2OK);
    assert_eq!(snapshot(&inst), before, "outputs readable after fmi2Terminate");
    assert_refused(&inst, inst.do_step(1.0, 1.0), &["fmi2DoStep", "illegal call sequence", "Terminated"]);
    assert_refused(&inst, inst.terminate(), &["fmi2Terminate", "illegal call sequence"]);
    let other = ready("exit twice");
    assert_refused(&other, other.exit_init(), &["fmi2ExitInitializationMode", "illegal call sequence"]);
    let other = ready("enter twice");
    assert_refused(&other, other.enter_init(), &["fmi2EnterInitializationMode", "illegal call sequence"]);
}

#[test]
fn cancel_step_derivatives_and_status_queries_answer_as_the_capability_flags_say() {
    let inst = ready("status");
    assert_eq!(inst.do_step(0.0, 2.0), fmi2OK);
    let (mut st, mut t, mut b, mut s): (fmi2Status, f64, fmi2Boolean, fmi2String) = (-1, -1.0, -1, null());
    unsafe {
        assert_eq!((inst.api.fmi2GetStatus)(inst.c, fmi2DoStepStatus, &mut st), fmi2OK);
        assert_eq!((inst.api.fmi2GetRealStatus)(inst.c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!((inst.api.fmi2GetBooleanStatus)(inst.c, fmi2Terminated, &mut b), fmi2OK);
        assert_eq!((inst.api.fmi2GetStringStatus)(inst.c, fmi2PendingStatus, &mut s), fmi2OK);
        assert!(!CStr::from_ptr(s).to_bytes().is_empty());
    }
    assert_eq!((st, t, b), (fmi2OK, 2.0, fmi2False));
    type Probe = Box<dyn Fn(&Instance) -> fmi2Status>;
    let refusals: [(&str, Probe); 6] = [
        (
            "fmi2GetIntegerStatus",
            Box::new(|x: &Instance| unsafe { (x.api.fmi2GetIntegerStatus)(x.c, fmi2DoStepStatus, &mut 0) }),
        ),
        ("fmi2GetRealStatus", Box::new(|x: &Instance| unsafe { (x.api.fmi2GetRealStatus)(x.c, 77, &mut 0.0) })),
        ("fmi2CancelStep", Box::new(|x: &Instance| unsafe { (x.api.fmi2CancelStep)(x.c) })),
        (
            "fmi2GetDirectionalDerivative",
            Box::new(|x: &Instance| unsafe {
                let (u, k, dv) = ([vr::HELO_ROLL], [vr::SHIP_ROLL], [1.0]);
                let mut out = [0.0];
                (x.api.fmi2GetDirectionalDerivative)(x.c, u.as_ptr(), 1, k.as_ptr(), 1, dv.as_ptr(), out.as_mut_ptr())
            }),
        ),
        (
            "fmi2SetRealInputDerivatives",
            Box::new(|x: &Instance| unsafe {
                (x.api.fmi2SetRealInputDerivatives)(x.c, [vr::SHIP_ROLL].as_ptr(), 1, [1].as_ptr(), [0.1].as_ptr())
            }),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            Box::new(|x: &Instance| unsafe {
                let mut out = [0.0];
                (x.api.fmi2GetRealOutputDerivatives)(x.c, [vr::HELO_ROLL].as_ptr(), 1, [1].as_ptr(), out.as_mut_ptr())
            }),
        ),
    ];
    for (name, f) in refusals {
        let fresh = ready(name);
        assert_eq!(fresh.do_step(0.0, 1.0), fmi2OK);
        assert_refused(&fresh, f(&fresh), &[name]);
    }
}

#[test]
fn debug_logging_categories_are_honoured_and_an_unknown_one_is_a_warning() {
    let inst = ready("logging");
    let cats = [CString::new("logCalls").unwrap()];
    let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(unsafe { (inst.api.fmi2SetDebugLogging)(inst.c, fmi2True, 1, ptrs.as_ptr()) }, fmi2OK);
    inst.clear_messages();
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    assert!(
        inst.messages().iter().any(|m| m.category == "logCalls" && m.message.contains("fmi2DoStep(t = 0, h = 1")),
        "{:?}",
        inst.messages()
    );
    assert_eq!(unsafe { (inst.api.fmi2SetDebugLogging)(inst.c, fmi2False, 0, null()) }, fmi2OK);
    assert_eq!(unsafe { (inst.api.fmi2SetDebugLogging)(inst.c, fmi2False, 1, ptrs.as_ptr()) }, fmi2OK);
    inst.clear_messages();
    assert_eq!(inst.do_step(1.0, 1.0), fmi2OK);
    assert!(inst.messages().is_empty(), "logging off: {:?}", inst.messages());
    let bad = [CString::new("logNoSuchThing").unwrap()];
    let bad_ptrs: Vec<*const c_char> = bad.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(unsafe { (inst.api.fmi2SetDebugLogging)(inst.c, fmi2True, 1, bad_ptrs.as_ptr()) }, fmi2Warning);
    assert!(inst.last_message().contains("logNoSuchThing"));
    assert_eq!(inst.do_step(2.0, 1.0), fmi2OK, "a warning leaves the instance usable");
    // errors are sent with logging off
    assert_eq!(unsafe { (inst.api.fmi2SetDebugLogging)(inst.c, fmi2False, 0, null()) }, fmi2OK);
    assert_refused(&inst, inst.set_real(&[4_000_000], &[1.0]), &["4000000"]);
}

// -------------------------------------------------------------------------------------------------
// Instantiation

fn instantiate_raw(
    name: *const c_char,
    kind: fmi2Type,
    guid: *const c_char,
    uri: *const c_char,
    cb: *const fmi2CallbackFunctions,
) -> fmi2Component {
    unsafe { (library().api.fmi2Instantiate)(name, kind, guid, uri, cb, fmi2False, fmi2True) }
}

fn refusal_reason(kind: fmi2Type, guid: &str, uri: Option<&str>, name: &str) -> String {
    let book = LogBook::default();
    let cb = callbacks(&book);
    let (n, g) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
    let u = uri.map(|u| CString::new(u).unwrap());
    let c = instantiate_raw(n.as_ptr(), kind, g.as_ptr(), u.as_ref().map_or(null(), |u| u.as_ptr()), &cb);
    assert!(c.is_null(), "instantiation should be refused");
    let r = book.records.lock().unwrap();
    assert_eq!(r.len(), 1, "one reason logged: {r:?}");
    assert_eq!(r[0].status, fmi2Error);
    r[0].message.clone()
}

#[test]
fn instantiation_refuses_a_wrong_guid_model_exchange_and_missing_callbacks_with_the_reason() {
    let guid = helideck::models::helideck::fmu::GUID;
    let uri = resources_uri();
    let why = refusal_reason(fmi2CoSimulation, "00000000-0000-0000-0000-000000000000", Some(&uri), "g");
    assert!(why.contains("GUID") && why.contains(guid), "{why}");
    assert!(refusal_reason(fmi2ModelExchange, guid, Some(&uri), "me").contains("Model Exchange"));
    assert!(refusal_reason(7, guid, Some(&uri), "seven").contains("fmuType 7"));
    assert!(refusal_reason(fmi2CoSimulation, guid, Some(&uri), "").contains("instanceName"));
    assert!(refusal_reason(fmi2CoSimulation, guid, None, "no uri").contains("fmuResourceLocation"));
    let (n, g, u) = (CString::new("x").unwrap(), CString::new(guid).unwrap(), CString::new(uri.clone()).unwrap());
    assert!(instantiate_raw(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), u.as_ptr(), null()).is_null(), "NULL callbacks");
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    assert!(instantiate_raw(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), u.as_ptr(), &no_logger).is_null(), "no logger");
    // braces around the GUID, as some importers write it, are accepted
    assert!(Instance::new(library(), "braces", &format!("{{{guid}}}"), &uri, false).is_ok());
}

#[test]
fn resource_location_forms_all_find_the_aircraft_file() {
    let dir = resources_dir(); // its name holds a space: percent escapes are exercised
    let path = dir.to_str().unwrap().to_string();
    assert!(path.contains(' '));
    let escaped = file_uri(&dir);
    let bare = escaped.trim_start_matches("file://").to_string();
    for uri in [
        escaped.clone(),
        format!("{escaped}/"),
        format!("file:{bare}"),
        format!("file:///{bare}"),
        format!("file://localhost{bare}"),
        format!("FILE://{bare}/"),
        path.clone(),
    ] {
        let inst = Instance::new(library(), "uri", helideck::models::helideck::fmu::GUID, &uri, false)
            .unwrap_or_else(|e| panic!("{uri}: {e}"));
        assert_eq!(inst.initialize(), fmi2OK, "{uri}");
    }
    assert!(file_uri(&dir).contains("%20"));
    let guid = helideck::models::helideck::fmu::GUID;
    let why = refusal_reason(fmi2CoSimulation, guid, Some("file:///nonexistent/helideck/resources"), "missing");
    assert!(why.contains("sh2f.toml") && why.contains("/nonexistent/helideck/resources"), "{why}");
    assert!(refusal_reason(fmi2CoSimulation, guid, Some("http://example.org/resources"), "http").contains("scheme"));
    assert!(refusal_reason(fmi2CoSimulation, guid, Some("file://otherhost/resources"), "host").contains("host"));
}

#[test]
fn a_malformed_aircraft_file_is_refused_naming_the_field() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad resources");
    std::fs::create_dir_all(&dir).unwrap();
    let bad = helideck::models::helideck::SH2F_TOML.replacen("value = 56937.24", "value = -5.0", 1);
    assert_ne!(bad, helideck::models::helideck::SH2F_TOML, "the weight line is where the test expects it");
    std::fs::write(dir.join("sh2f.toml"), bad).unwrap();
    let why =
        refusal_reason(fmi2CoSimulation, helideck::models::helideck::fmu::GUID, Some(&file_uri(&dir)), "bad weight");
    assert!(why.contains("weight"), "{why}");
    std::fs::write(dir.join("sh2f.toml"), "this is = not [toml").unwrap();
    let why =
        refusal_reason(fmi2CoSimulation, helideck::models::helideck::fmu::GUID, Some(&file_uri(&dir)), "bad syntax");
    assert!(why.contains("sh2f.toml"), "{why}");
}

// -------------------------------------------------------------------------------------------------
// FMU state

fn drive(inst: &Instance, from: usize, to: usize) {
    for k in from..to {
        let t = k as f64 * 0.25;
        let roll = 0.3 * (0.7 * t).sin();
        let wind = 10.0 + 5.0 * (0.3 * t).cos();
        assert_eq!(
            inst.set_real(
                &[vr::SHIP_ROLL, vr::SHIP_PITCH, vr::WIND_SPEED, vr::WIND_DIRECTION],
                &[roll, 0.05 * t.cos(), wind, 1.3]
            ),
            fmi2OK
        );
        assert_eq!(inst.do_step(t, 0.25), fmi2OK, "{}", inst.last_message());
    }
}

#[test]
fn a_saved_state_restores_bit_for_bit_in_the_same_and_in_a_fresh_instance() {
    let a = instance("original");
    assert_eq!(a.set_boolean(&[vr::SHIP_DIFFERENTIATE_ANGLES], &[true]), fmi2OK);
    assert_eq!(a.initialize(), fmi2OK);
    drive(&a, 0, 10);
    let (s, mut state) = a.get_state();
    assert_eq!(s, fmi2OK);
    let bytes = a.serialize(state).expect("serializes");
    assert_eq!(bytes.len(), helideck::models::helideck::fmu::SERIALIZED_STATE_SIZE);
    drive(&a, 10, 20);
    let continued = snapshot(&a);
    // back in the same instance
    assert_eq!(a.set_state(state), fmi2OK);
    drive(&a, 10, 20);
    assert_eq!(snapshot(&a), continued, "restored in place");
    assert_eq!(a.free_state(&mut state), fmi2OK);
    assert!(state.is_null());
    // in a fresh instance, from the bytes
    let b = instance("fresh");
    let (s, mut restored) = b.deserialize(&bytes);
    assert_eq!(s, fmi2OK, "{}", b.last_message());
    assert_eq!(b.set_state(restored), fmi2OK);
    drive(&b, 10, 20);
    assert_eq!(snapshot(&b), continued, "restored in a fresh instance");
    assert_eq!(b.free_state(&mut restored), fmi2OK);
    // restoring recovers from the Error state
    let (_, mut good) = b.get_state();
    assert_refused(&b, b.do_step(123.0, 1.0), &["does not continue"]);
    assert_eq!(b.set_state(good), fmi2OK);
    drive(&b, 20, 21);
    assert_eq!(b.free_state(&mut good), fmi2OK);
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = fnv1a(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

#[test]
fn truncated_random_corrupted_and_foreign_serialized_states_are_refused() {
    let a = ready("source");
    drive(&a, 0, 3);
    let (_, mut st) = a.get_state();
    let good = a.serialize(st).unwrap();
    assert_eq!(a.free_state(&mut st), fmi2OK);
    let mut seed = 0x1234_5678_9abc_def0u64;
    let mut random = vec![0u8; good.len()];
    for b in &mut random {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        *b = seed as u8;
    }
    let next = helideck::models::helideck::fmu::STATE_FORMAT_VERSION + 1;
    let mut version_next = good.clone();
    version_next[8..12].copy_from_slice(&next.to_le_bytes());
    let version_text = format!("version {next}");
    let mut other_guid = good.clone();
    other_guid[12..48].copy_from_slice(b"00000000-0000-0000-0000-000000000000");
    let mut flipped = good.clone();
    flipped[100] ^= 1;
    let mut nan_input = good.clone();
    // the first Real value (ship.roll) sits after the fixed-size fields: locate it by its bits
    let roll_bits = a.real(vr::SHIP_ROLL).to_bits().to_le_bytes();
    let at = nan_input.windows(8).position(|w| w == roll_bits).expect("ship.roll in the bytes");
    nan_input[at..at + 8].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", good[..good.len() - 9].to_vec(), "truncated"),
        ("half", good[..good.len() / 2].to_vec(), "bytes"),
        ("padded", [good.clone(), vec![0]].concat(), "padded"),
        ("random", random, "not a helideck FMU state"),
        ("empty", Vec::new(), "not a helideck FMU state"),
        ("corrupted", flipped, "checksum"),
        ("next version", reseal(version_next), version_text.as_str()),
        ("other FMU", reseal(other_guid), "another FMU"),
        ("NaN inside a valid checksum", reseal(nan_input), "ship.roll"),
    ];
    for (what, bytes, needle) in cases {
        let b = instance(what);
        let (s, st) = b.deserialize(&bytes);
        assert_refused(&b, s, &["fmi2DeSerializeFMUstate", needle]);
        assert!(st.is_null(), "{what}: no state made");
    }
    // a state made with other aircraft data (another file is another FMU: its GUID follows the file's bytes)
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("other aircraft");
    std::fs::create_dir_all(&dir).unwrap();
    let copy = format!("# a copy with a different comment\n{}", helideck::models::helideck::SH2F_TOML);
    std::fs::write(dir.join("sh2f.toml"), &copy).unwrap();
    let other_guid = helideck::models::helideck::fmu::guid_for(copy.as_bytes());
    let other = Instance::new(library(), "other data", &other_guid, &file_uri(&dir), true).expect("a valid file");
    let (s, st) = other.deserialize(&good);
    assert_refused(&other, s, &["other aircraft data"]);
    assert!(st.is_null());
    // wrong sizes and NULL pointers
    let b = instance("sizes");
    let (_, mut st) = b.get_state();
    let mut small = vec![0u8; 8];
    assert_refused(
        &b,
        unsafe { (b.api.fmi2SerializeFMUstate)(b.c, st, small.as_mut_ptr() as *mut fmi2Byte, small.len()) },
        &["size = 8"],
    );
    assert_eq!(b.reset(), fmi2OK);
    assert_refused(&b, b.set_state(null_mut()), &["fmi2SetFMUstate", "NULL"]);
    assert_eq!(b.reset(), fmi2OK);
    let mut junk = [0u64; 64];
    assert_refused(&b, b.set_state(junk.as_mut_ptr() as fmi2FMUstate), &["not point to a live helideck FMU state"]);
    assert_eq!(b.reset(), fmi2OK);
    assert_refused(&b, unsafe { (b.api.fmi2GetFMUstate)(b.c, null_mut()) }, &["NULL"]);
    assert_eq!(b.reset(), fmi2OK);
    let mut foreign = junk.as_mut_ptr() as fmi2FMUstate;
    assert_refused(&b, b.free_state(&mut foreign), &["fmi2FreeFMUstate", "not point to a live helideck FMU state"]);
    assert_eq!(b.reset(), fmi2OK);
    let mut n = 0usize;
    assert_refused(
        &b,
        unsafe { (b.api.fmi2SerializedFMUstateSize)(b.c, null_mut(), &mut n) },
        &["fmi2SerializedFMUstateSize", "NULL"],
    );
    assert_eq!(b.reset(), fmi2OK);
    assert_eq!(b.free_state(&mut st), fmi2OK);
    assert_eq!(b.free_state(&mut st), fmi2OK, "freeing a NULL state is a no-op");
}

// -------------------------------------------------------------------------------------------------
// Misuse of variable access

#[test]
fn a_null_instance_is_refused_by_every_function() {
    null_instance_refused_by(&library().api);
}

/// The same generic layer answers for the second model: every function of the shipmotion binary too.
#[test]
fn a_null_instance_is_refused_by_every_function_of_the_shipmotion_binary_too() {
    null_instance_refused_by(&common::shipmotion_library().api);
}

fn null_instance_refused_by(api: &common::fmu::Api) {
    let c = null_mut();
    let (mut r, mut i, mut b, mut s, mut st, mut n) = (0.0, 0, 0, null(), null_mut(), 0usize);
    let v = [0u32];
    unsafe {
        let statuses = [
            (api.fmi2SetDebugLogging)(c, 1, 0, null()),
            (api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            (api.fmi2EnterInitializationMode)(c),
            (api.fmi2ExitInitializationMode)(c),
            (api.fmi2Terminate)(c),
            (api.fmi2Reset)(c),
            (api.fmi2GetReal)(c, v.as_ptr(), 1, &mut r),
            (api.fmi2GetInteger)(c, v.as_ptr(), 1, &mut i),
            (api.fmi2GetBoolean)(c, v.as_ptr(), 1, &mut b),
            (api.fmi2GetString)(c, v.as_ptr(), 1, &mut s),
            (api.fmi2SetReal)(c, v.as_ptr(), 1, &r),
            (api.fmi2SetInteger)(c, v.as_ptr(), 1, &i),
            (api.fmi2SetBoolean)(c, v.as_ptr(), 1, &b),
            (api.fmi2SetString)(c, v.as_ptr(), 1, &s),
            (api.fmi2GetFMUstate)(c, &mut st),
            (api.fmi2SetFMUstate)(c, st),
            (api.fmi2FreeFMUstate)(c, &mut st),
            (api.fmi2SerializedFMUstateSize)(c, st, &mut n),
            (api.fmi2SerializeFMUstate)(c, st, null_mut(), 0),
            (api.fmi2DeSerializeFMUstate)(c, null(), 0, &mut st),
            (api.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            (api.fmi2SetRealInputDerivatives)(c, null(), 0, null(), null()),
            (api.fmi2GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()),
            (api.fmi2DoStep)(c, 0.0, 1.0, 1),
            (api.fmi2CancelStep)(c),
            (api.fmi2GetStatus)(c, fmi2DoStepStatus, &mut i),
            (api.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut r),
            (api.fmi2GetIntegerStatus)(c, fmi2DoStepStatus, &mut i),
            (api.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut b),
            (api.fmi2GetStringStatus)(c, fmi2PendingStatus, &mut s),
        ];
        assert!(statuses.iter().all(|&s| s == fmi2Error), "{statuses:?}");
        (api.fmi2FreeInstance)(c); // a no-op, not a crash
    }
}

#[test]
fn null_arrays_unknown_references_and_mismatched_types_are_refused_without_writing_outside() {
    let inst = ready("arrays");
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    let api = inst.api;
    let mut out = [0.0; 3];
    let v = [vr::SHIP_ROLL, vr::STATUS];
    // NULL arrays with a count
    assert_refused(
        &inst,
        unsafe { (api.fmi2GetReal)(inst.c, null(), 2, out.as_mut_ptr()) },
        &["fmi2GetReal", "vr[] is NULL but nvr = 2"],
    );
    let i = ready("get null values");
    assert_refused(&i, unsafe { (api.fmi2GetReal)(i.c, v.as_ptr(), 2, null_mut()) }, &["value[] is NULL but nvr = 2"]);
    let i = ready("set null values");
    assert_refused(
        &i,
        unsafe { (api.fmi2SetReal)(i.c, v.as_ptr(), 1, null()) },
        &["fmi2SetReal", "value[] is NULL but nvr = 1"],
    );
    let i = ready("boolean null vr");
    assert_refused(
        &i,
        unsafe { (api.fmi2GetBoolean)(i.c, null(), 1, [0].as_mut_ptr()) },
        &["fmi2GetBoolean", "vr[] is NULL"],
    );
    let i = ready("set debug logging null");
    assert_refused(&i, unsafe { (api.fmi2SetDebugLogging)(i.c, 1, 3, null()) }, &["fmi2SetDebugLogging", "NULL"]);
    // NULL arrays with a zero count are fine
    let fresh = ready("zero");
    assert_eq!(unsafe { (api.fmi2GetReal)(fresh.c, null(), 0, null_mut()) }, fmi2OK);
    assert_eq!(unsafe { (api.fmi2SetInteger)(fresh.c, null(), 0, null()) }, fmi2OK);
    assert_eq!(unsafe { (api.fmi2GetString)(fresh.c, null(), 0, null_mut()) }, fmi2OK);
    // nvr = 2 never touches out[2]
    out[2] = 12345.0;
    let two = [vr::SHIP_ROLL, vr::GEAR_LEFT_NORMAL_FORCE];
    assert_eq!(unsafe { (api.fmi2GetReal)(fresh.c, two.as_ptr(), 2, out.as_mut_ptr()) }, fmi2OK);
    assert_eq!(out[2], 12345.0);
    let bad = [vr::SHIP_ROLL, 9999];
    assert_refused(
        &fresh,
        unsafe { (api.fmi2GetReal)(fresh.c, bad.as_ptr(), 2, out.as_mut_ptr()) },
        &["fmi2GetReal", "value reference 9999"],
    );
    assert_eq!(out[2], 12345.0);
    // the wrong type for a reference
    let t = ready("types");
    let (s, _) = t.get_real(&[vr::STATUS]);
    assert_refused(&t, s, &["fmi2GetReal", &format!("value reference {}", vr::STATUS), "status", "Integer"]);
    let t = ready("types 2");
    assert_refused(&t, t.set_integer(&[vr::DECK_FRICTION], &[1]), &["fmi2SetInteger", "deck.friction", "Real"]);
    let t = ready("strings");
    let mut sv: fmi2String = null();
    assert_refused(
        &t,
        unsafe { (api.fmi2GetString)(t.c, [vr::SHIP_ROLL].as_ptr(), 1, &mut sv) },
        &["fmi2GetString", "not a String"],
    );
}

#[test]
fn sets_on_outputs_and_on_fixed_parameters_after_initialization_are_refused_and_not_stored() {
    let inst = ready("outputs");
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    let load = inst.real(vr::GEAR_RIGHT_NORMAL_FORCE);
    assert_refused(
        &inst,
        inst.set_real(&[vr::GEAR_RIGHT_NORMAL_FORCE], &[1.0]),
        &["fmi2SetReal", "gear.right.normalForce", "output"],
    );
    assert_eq!(inst.real(vr::GEAR_RIGHT_NORMAL_FORCE), load);
    for (name, v) in [("aircraft.mass", vr::AIRCRAFT_MASS), ("spot.x", vr::SPOT_X)] {
        let i = ready(name);
        let before = i.real(v);
        assert_refused(
            &i,
            i.set_real(&[v], &[before + 1.0]),
            &[name, "fixed parameter", "before fmi2ExitInitializationMode"],
        );
        assert_eq!(i.real(v), before, "{name} not stored");
    }
    let i = ready("differentiate");
    assert_refused(
        &i,
        i.set_boolean(&[vr::SHIP_DIFFERENTIATE_ANGLES], &[true]),
        &["ship.differentiateAngles", "fixed"],
    );
    assert!(!i.boolean(vr::SHIP_DIFFERENTIATE_ANGLES));
    // in Initialization Mode fixed parameters are still settable
    let i = instance("fixed in init");
    assert_eq!(i.setup(0.0), fmi2OK);
    assert_eq!(i.enter_init(), fmi2OK);
    assert_eq!(i.set_real(&[vr::SPOT_X], &[2.0]), fmi2OK);
}

#[test]
fn non_finite_inputs_and_out_of_range_parameters_are_refused_naming_the_variable_and_value() {
    let cases: [(&str, u32, f64); 14] = [
        ("ship.roll", vr::SHIP_ROLL, f64::NAN),
        ("ship.pitch", vr::SHIP_PITCH, f64::INFINITY),
        ("ship.accelY", vr::SHIP_ACCEL_Y, f64::NEG_INFINITY),
        ("ship.rollRate", vr::SHIP_ROLL_RATE, f64::NAN),
        ("wind.speed", vr::WIND_SPEED, -1.0),
        ("wind.direction", vr::WIND_DIRECTION, f64::NAN),
        ("rotor.thrust", vr::ROTOR_THRUST, f64::INFINITY),
        ("deck.friction", vr::DECK_FRICTION, -0.1),
        ("deck.frictionEfficiency", vr::DECK_FRICTION_EFFICIENCY, 0.0),
        ("deck.frictionEfficiency", vr::DECK_FRICTION_EFFICIENCY, 1.5),
        ("aircraft.heading", vr::AIRCRAFT_HEADING, f64::NAN),
        ("rotor.bladeAzimuth", vr::ROTOR_BLADE_AZIMUTH, f64::INFINITY),
        ("aircraft.mass", vr::AIRCRAFT_MASS, 0.0),
        ("aircraft.mass", vr::AIRCRAFT_MASS, -5.0),
    ];
    for (name, v, bad) in cases {
        // fixed parameters are checked in Initialization Mode (the last time they can be set), the
        // rest after a step
        let inst = instance(name);
        let stepping = v != vr::AIRCRAFT_MASS;
        assert_eq!(inst.setup(0.0).max(inst.enter_init()), fmi2OK);
        if stepping {
            assert_eq!(inst.exit_init(), fmi2OK);
            assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
        }
        let before = inst.real(v).to_bits();
        let outputs = if stepping { Some(snapshot(&inst)) } else { None };
        let shown = format!("{name} = {bad}");
        assert_refused(&inst, inst.set_real(&[v], &[bad]), &["fmi2SetReal", &shown]);
        assert_eq!(inst.real(v).to_bits(), before, "{name}: refused value not stored");
        if stepping {
            assert_eq!(Some(snapshot(&inst)), outputs, "{name}: previous outputs readable");
        }
    }
    for code in [0, 4, -1] {
        let inst = ready("rotor");
        assert_refused(&inst, inst.set_integer(&[vr::ROTOR_STATE], &[code]), &["rotor.state", &code.to_string()]);
        assert_eq!(inst.integer(vr::ROTOR_STATE), 1);
    }
    // a batch with one refused value stores none of them
    let inst = ready("batch");
    assert_refused(&inst, inst.set_real(&[vr::SHIP_ROLL, vr::SHIP_PITCH], &[0.2, f64::NAN]), &["ship.pitch"]);
    assert_eq!((inst.real(vr::SHIP_ROLL), inst.real(vr::SHIP_PITCH)), (0.0, 0.0));
}

// -------------------------------------------------------------------------------------------------
// Steps

#[test]
fn bad_step_sizes_and_communication_points_are_refused_and_ulp_drift_accepted() {
    for (t, h, needle) in [
        (0.0, 0.0, "communicationStepSize = 0"),
        (0.0, -1.0, "communicationStepSize = -1"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (0.0, f64::INFINITY, "communicationStepSize = inf"),
        (f64::NAN, 1.0, "currentCommunicationPoint = NaN"),
        (0.5, 1.0, "does not continue"),
    ] {
        let inst = ready("bad step");
        assert_refused(&inst, inst.do_step(t, h), &["fmi2DoStep", needle]);
    }
    // a master that computes t = n h drifts by ulps from the FMU's previous t + h: accepted, as is an
    // explicit drift of a few ulps; a master that accumulates t += h matches exactly
    let (by_product, by_sum) = (without_limits(ready("t = n h")), without_limits(ready("t += h")));
    let h = 0.1;
    let mut t_sum = 0.0;
    for n in 0..2000 {
        assert_eq!(by_product.do_step(n as f64 * h, h), fmi2OK, "n = {n}: {}", by_product.last_message());
        assert_eq!(by_sum.do_step(t_sum, h), fmi2OK, "n = {n}: {}", by_sum.last_message());
        t_sum += h;
    }
    let next = 2000.0 * h;
    let ulp = f64::from_bits(next.to_bits() + 1) - next;
    assert_eq!(by_product.do_step(next + 4.0 * ulp, h), fmi2OK, "{}", by_product.last_message());
    assert_refused(&by_sum, by_sum.do_step(t_sum + 1e-9, h), &["does not continue", "expected"]);
    // after terminate
    let inst = ready("terminated");
    assert_eq!(inst.do_step(0.0, 1.0), fmi2OK);
    assert_eq!(inst.terminate(), fmi2OK);
    assert_refused(&inst, inst.do_step(1.0, 1.0), &["illegal call sequence", "Terminated"]);
}

#[test]
fn physically_extreme_valid_conditions_give_finite_outputs_and_the_right_status() {
    let w = Aircraft::sh2f().weight_n;
    // (case, inputs, step, lowest and highest status that is right)
    type Case<'a> = (&'a str, &'a [(u32, f64)], f64, (i32, i32));
    let cases: [Case; 6] = [
        ("roll 89 deg", &[(vr::SHIP_ROLL, 89f64.to_radians())], 1.0, (2, 3)),
        ("roll -89 deg", &[(vr::SHIP_ROLL, -89f64.to_radians())], 1.0, (2, 3)),
        (
            "200 m/s beam wind",
            &[(vr::WIND_SPEED, 200.0), (vr::WIND_DIRECTION, std::f64::consts::FRAC_PI_2)],
            1.0,
            (2, 3),
        ),
        ("thrust twice the weight", &[(vr::ROTOR_THRUST, 2.0 * w)], 1.0, (3, 3)),
        ("deck falling at 2 g", &[(vr::SHIP_ACCEL_Z, -2.0 * STANDARD_GRAVITY)], 1.0, (3, 3)),
        ("a step of 1e9 s", &[(vr::SHIP_ROLL, 0.1)], 1e9, (0, 0)),
    ];
    for (what, inputs, h, (lo, hi)) in cases {
        let inst = ready(what);
        let (vrs, vals): (Vec<u32>, Vec<f64>) = inputs.iter().copied().unzip();
        assert_eq!(inst.set_real(&vrs, &vals), fmi2OK);
        assert_eq!(inst.do_step(0.0, h), fmi2OK, "{what}: {}", inst.last_message());
        let (_, reals) = inst.get_real(&real_vrs());
        assert!(reals.iter().all(|x| x.is_finite()), "{what}: {reals:?}");
        assert!(normal_loads(&inst).iter().all(|&n| n >= 0.0), "{what}");
        let status = inst.integer(vr::STATUS);
        assert!((lo..=hi).contains(&status), "{what}: status {status}");
        if status == 3 {
            assert_eq!(normal_loads(&inst), [0.0; 3], "{what}: airborne wheels carry nothing");
        }
    }
    // ship.differentiateAngles with a step too short for the angle change: refused, outputs kept
    let inst = instance("tiny step");
    assert_eq!(inst.set_boolean(&[vr::SHIP_DIFFERENTIATE_ANGLES], &[true]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    let tiny = 1e-300;
    assert_eq!(inst.do_step(0.0, tiny), fmi2OK);
    assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[1.0]), fmi2OK);
    // a derived rate of 1e300 rad/s lies outside ship.rollRate's declared range (+-2 rad/s): refused
    let before = snapshot(&inst);
    assert_refused(&inst, inst.do_step(tiny, tiny), &["ship.differentiateAngles", "ship.rollRate"]);
    let after = snapshot(&inst);
    assert_eq!(
        (&after.0[variables::slot::GEAR_RIGHT_NORMAL_FORCE], &after.1),
        (&before.0[variables::slot::GEAR_RIGHT_NORMAL_FORCE], &before.1)
    );
}

// -------------------------------------------------------------------------------------------------
// Many instances, threads

fn run_case(inst: &Instance, roll: f64, steps: usize) -> Vec<(Vec<u64>, Vec<i32>, Vec<bool>)> {
    assert_eq!(inst.initialize(), fmi2OK);
    (0..steps)
        .map(|k| {
            let t = k as f64 * 0.2;
            assert_eq!(
                inst.set_real(
                    &[vr::SHIP_ROLL, vr::WIND_SPEED, vr::WIND_DIRECTION],
                    &[roll * (t + 1.0).sin(), 12.0, 1.0]
                ),
                fmi2OK
            );
            assert_eq!(inst.do_step(t, 0.2), fmi2OK);
            snapshot(inst)
        })
        .collect()
}

#[test]
#[allow(clippy::needless_range_loop)]
fn hundreds_of_live_instances_give_the_results_of_one_alone() {
    let rolls: Vec<f64> = (0..300).map(|i| 0.002 * i as f64).collect();
    let alone: Vec<_> = rolls.iter().map(|&r| run_case(&without_limits(instance("alone")), r, 2)).collect();
    let many: Vec<Instance> =
        rolls.iter().enumerate().map(|(i, _)| without_limits(instance(&format!("many-{i}")))).collect();
    for inst in &many {
        assert_eq!(inst.initialize(), fmi2OK);
    }
    for k in 0..2 {
        let t = k as f64 * 0.2;
        for (inst, &roll) in many.iter().zip(&rolls) {
            assert_eq!(
                inst.set_real(
                    &[vr::SHIP_ROLL, vr::WIND_SPEED, vr::WIND_DIRECTION],
                    &[roll * (t + 1.0).sin(), 12.0, 1.0]
                ),
                fmi2OK
            );
            assert_eq!(inst.do_step(t, 0.2), fmi2OK);
        }
        for (i, inst) in many.iter().enumerate() {
            assert_eq!(snapshot(inst), alone[i][k], "instance {i} step {k}");
        }
    }
    assert_eq!(many.len(), 300);
}

#[test]
fn instances_stepped_concurrently_in_threads_equal_the_single_threaded_results() {
    let rolls: Vec<f64> = (0..8).map(|i| 0.1 * i as f64 - 0.4).collect();
    let sequential: Vec<_> = rolls.iter().map(|&r| run_case(&instance("sequential"), r, 40)).collect();
    let concurrent: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = rolls.iter().map(|&r| s.spawn(move || run_case(&instance("thread"), r, 40))).collect();
        handles.into_iter().map(|h| h.join().expect("thread")).collect()
    });
    assert_eq!(concurrent, sequential);
    let status = variables::slot::STATUS;
    assert!(
        sequential.iter().any(|run| run.iter().any(|(_, ints, _)| ints[status] > 0)),
        "some case leaves secure, so the comparison covers it"
    );
}
