//! Random sequences of FMI calls with random values through the real C ABI (proptest), against a
//! shadow of the FMI 2.0 call-state machine. Asserts for every call: the process survives (a panic
//! crossing the boundary would abort it), the status is legal (fmi2OK, fmi2Warning or fmi2Error;
//! never Discard, Fatal or Pending), a call the standard forbids in the present state is refused,
//! every Real read back is finite, and after every step the outputs are consistent (status and
//! flags in range, `slide.active` exactly `slide.margin <= 0`).
//!
//! Both models over the generic FMI layer are fuzzed (helideck with its slide/lift-off consistency checks,
//! shipmotion with the model-independent ones), each with its own variable table.
//!
//! Size: `HELIDECK_FUZZ_CALLS` calls per model (default 100,000, what CI runs); e.g.
//! `HELIDECK_FUZZ_CALLS=2000000 cargo test --release --test fmi_fuzz -- --nocapture` by hand.

#![allow(non_upper_case_globals)]

mod common;

use common::fmu::Instance;
use helideck::fmi::fmi2::types::*;
use helideck::models::helideck::fmu::variables::{self, VARIABLES, VarType, vr};
use helideck::models::shipmotion::fmu as shipmotion;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Calls per generated sequence, at most; with the reads after each step a sequence makes about
/// [`MEAN_CALLS`] calls.
const CALLS_PER_CASE: usize = 200;
const MEAN_CALLS: usize = 360;

#[derive(Debug, Clone)]
enum Call {
    SetReal(Vec<(u32, f64)>),
    SetInteger(Vec<(u32, i32)>),
    SetBoolean(Vec<(u32, i32)>),
    GetReal(Vec<u32>),
    GetInteger(Vec<u32>),
    GetBoolean(Vec<u32>),
    GetString(Vec<u32>),
    /// (offset of t from the expected point, in ulps or absolute; step size)
    DoStep(TimeOffset, f64),
    Setup(f64, Option<f64>),
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    SaveState,
    RestoreState(usize),
    FreeState(usize),
    /// serialize saved state i, damage the bytes (0 = none), deserialize, restore
    RoundTrip(usize, Damage),
    DebugLogging(bool, Vec<&'static str>),
    NullArrays(u8, usize),
    Status(u8, i32),
    Derivative(u8),
    CancelStep,
}

#[derive(Debug, Clone, Copy)]
enum TimeOffset {
    Exact,
    Ulps(i32),
    Seconds(f64),
}

#[derive(Debug, Clone, Copy)]
enum Damage {
    None,
    Truncate(usize),
    Flip(usize),
    Extend,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -2.0..2.0f64,
        2 => -1e4..1e4f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::MAX),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(1e300),
        1 => (0.0..1.0f64).prop_map(|x| x * 6000.0), // masses around the real one
    ]
}

/// The model under test: its variables (value reference, type) and how to make an instance.
struct Subject {
    name: &'static str,
    variables: Vec<(u32, VarType)>,
    make: fn(&str) -> Instance<'static>,
    /// Calls a sequence makes on average with the reads after each step (sizes the run).
    mean_calls: usize,
    /// helideck's own checks (status, flags and margins) after each step, and its quicker set-up.
    helideck: bool,
}

impl Subject {
    fn helideck() -> Subject {
        Subject {
            name: "helideck",
            variables: VARIABLES.iter().map(|v| (v.vr, v.ty)).collect(),
            make: common::instance,
            mean_calls: MEAN_CALLS,
            helideck: true,
        }
    }

    fn shipmotion() -> Subject {
        Subject {
            name: "shipmotion",
            variables: shipmotion::VARIABLES.iter().map(|v| (v.vr, v.ty)).collect(),
            make: common::ship_instance,
            // fewer reads after a step (no helideck flags and margins to check)
            mean_calls: 270,
            helideck: false,
        }
    }

    fn of_type(&self, t: VarType) -> Vec<u32> {
        self.variables.iter().filter(|v| v.1 == t).map(|v| v.0).collect()
    }
}

fn reference(n: u32) -> impl Strategy<Value = u32> {
    prop_oneof![8 => 0..n, 1 => any::<u32>(), 1 => Just(u32::MAX)]
}

fn typed_reference(of_type: Vec<u32>, n: u32) -> BoxedStrategy<u32> {
    if of_type.is_empty() {
        return reference(n).boxed();
    }
    prop_oneof![6 => proptest::sample::select(of_type), 1 => reference(n)].boxed()
}

fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => Just(1.0 / 3.0),
        4 => 1e-3..10.0f64,
        1 => Just(0.0),
        1 => Just(-1.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(1e9),
        1 => Just(1e-12),
    ]
}

fn offset() -> impl Strategy<Value = TimeOffset> {
    prop_oneof![8 => Just(TimeOffset::Exact), 2 => (-4..=4i32).prop_map(TimeOffset::Ulps), 1 => (-10.0..10.0f64).prop_map(TimeOffset::Seconds)]
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![4 => Just(Damage::None), 1 => (0..400usize).prop_map(Damage::Truncate), 1 => (0..400usize).prop_map(Damage::Flip), 1 => Just(Damage::Extend)]
}

fn call(subject: &Subject) -> impl Strategy<Value = Call> + use<> {
    let n = subject.variables.iter().map(|v| v.0 + 1).max().unwrap_or(1);
    let typed_reference = |t: VarType| typed_reference(subject.of_type(t), n);
    let reference = || reference(n);
    let categories = proptest::sample::subsequence(
        vec!["logEvents", "logCalls", "logStatusError", "logStatusWarning", "logBogus"],
        0..3,
    );
    prop_oneof![
        10 => proptest::collection::vec((typed_reference(VarType::Real), value()), 0..4).prop_map(Call::SetReal),
        2 => proptest::collection::vec((typed_reference(VarType::Integer), -2..6i32), 0..3).prop_map(Call::SetInteger),
        2 => proptest::collection::vec((typed_reference(VarType::Boolean), -1..3i32), 0..3).prop_map(Call::SetBoolean),
        4 => proptest::collection::vec(typed_reference(VarType::Real), 0..6).prop_map(Call::GetReal),
        2 => proptest::collection::vec(typed_reference(VarType::Integer), 0..4).prop_map(Call::GetInteger),
        2 => proptest::collection::vec(typed_reference(VarType::Boolean), 0..4).prop_map(Call::GetBoolean),
        1 => proptest::collection::vec(reference(), 0..2).prop_map(Call::GetString),
        12 => (offset(), step_size()).prop_map(|(o, h)| Call::DoStep(o, h)),
        2 => (value(), proptest::option::of(value())).prop_map(|(s, e)| Call::Setup(s, e)),
        3 => Just(Call::EnterInit),
        3 => Just(Call::ExitInit),
        1 => Just(Call::Terminate),
        2 => Just(Call::Reset),
        2 => Just(Call::SaveState),
        2 => (0..4usize).prop_map(Call::RestoreState),
        1 => (0..4usize).prop_map(Call::FreeState),
        2 => (0..4usize, damage()).prop_map(|(i, d)| Call::RoundTrip(i, d)),
        1 => (any::<bool>(), categories).prop_map(|(on, c)| Call::DebugLogging(on, c)),
        1 => (0..8u8, 1..5usize).prop_map(|(f, n)| Call::NullArrays(f, n)),
        1 => (0..5u8, -1..5i32).prop_map(|(f, k)| Call::Status(f, k)),
        1 => (0..3u8).prop_map(Call::Derivative),
        1 => Just(Call::CancelStep),
    ]
}

/// The FMI 2.0 Co-Simulation states as the importer tracks them.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Shadow {
    Instantiated,
    Init,
    Stepping,
    Terminated,
    Error,
}

struct Harness<'a> {
    inst: Instance<'a>,
    subject: &'a Subject,
    shadow: Shadow,
    /// Communication point the FMU expects next, as the importer tracks it.
    time: f64,
    /// Saved states and the shadow state and time each was saved in.
    states: Vec<(fmi2FMUstate, Shadow, f64)>,
    calls: usize,
    steps_ok: usize,
    errors: usize,
}

fn legal(s: fmi2Status) -> bool {
    matches!(s, fmi2OK | fmi2Warning | fmi2Error)
}

impl Harness<'_> {
    fn check(&mut self, s: fmi2Status, allowed: bool, what: &Call) -> Result<fmi2Status, TestCaseError> {
        self.calls += 1;
        prop_assert!(legal(s), "{what:?}: illegal status {s}");
        if !allowed {
            prop_assert_eq!(s, fmi2Error, "{:?} in {:?} must be refused", what, self.shadow);
        }
        if s == fmi2Error {
            self.errors += 1;
            prop_assert!(!self.inst.last_message().is_empty(), "{what:?}: an error without a message");
            self.shadow = Shadow::Error;
        }
        Ok(s)
    }

    fn readable(&self) -> bool {
        !matches!(self.shadow, Shadow::Instantiated)
    }

    fn all_finite(&mut self, what: &Call) -> Result<(), TestCaseError> {
        let reals = self.subject.of_type(VarType::Real);
        let (s, values) = self.inst.get_real(&reals);
        self.calls += 1;
        prop_assert_eq!(s, fmi2OK, "{:?}: reading every Real: {}", what, self.inst.last_message());
        for (v, x) in reals.iter().zip(&values) {
            prop_assert!(x.is_finite(), "{:?}: vr {} reads {}", what, v, x);
        }
        if !self.subject.helideck {
            return Ok(());
        }
        let (s, ints) = self.inst.get_integer(&[vr::STATUS, vr::LIFTOFF_WHEEL]);
        let (s2, flags) = self.inst.get_boolean(&[vr::SLIDE_ACTIVE, vr::LIFTOFF_ACTIVE]);
        self.calls += 2;
        prop_assert_eq!((s, s2), (fmi2OK, fmi2OK));
        prop_assert!((0..=3).contains(&ints[0]) && (0..=3).contains(&ints[1]), "{:?}: status/wheel {:?}", what, ints);
        let slide_margin = values[variables::slot::SLIDE_MARGIN];
        let liftoff_margin = values[variables::slot::LIFTOFF_MARGIN];
        prop_assert_eq!(flags[0], slide_margin <= 0.0, "slide.active is exactly slide.margin <= 0 ({})", slide_margin);
        prop_assert_eq!(
            flags[1],
            liftoff_margin <= 0.0,
            "liftoff.active is exactly liftoff.margin <= 0 ({})",
            liftoff_margin
        );
        Ok(())
    }

    fn apply(&mut self, c: &Call) -> Result<(), TestCaseError> {
        let api = *self.inst.api;
        let settable = matches!(self.shadow, Shadow::Instantiated | Shadow::Init | Shadow::Stepping);
        match c {
            Call::SetReal(pairs) => {
                let (v, x): (Vec<u32>, Vec<f64>) = pairs.iter().copied().unzip();
                let s = self.inst.set_real(&v, &x);
                self.check(s, settable, c)?;
            }
            Call::SetInteger(pairs) => {
                let (v, x): (Vec<u32>, Vec<i32>) = pairs.iter().copied().unzip();
                let s = self.inst.set_integer(&v, &x);
                self.check(s, settable, c)?;
            }
            Call::SetBoolean(pairs) => {
                let (v, x): (Vec<u32>, Vec<i32>) = pairs.iter().copied().unzip();
                let s = unsafe { (api.fmi2SetBoolean)(self.inst.c, v.as_ptr(), v.len(), x.as_ptr()) };
                self.check(s, settable, c)?;
            }
            Call::GetReal(v) => {
                let (s, x) = self.inst.get_real(v);
                let s = self.check(s, self.readable(), c)?;
                if s == fmi2OK {
                    prop_assert!(x.iter().all(|x| x.is_finite()), "{c:?}: {x:?}");
                }
            }
            Call::GetInteger(v) => {
                let (s, _) = self.inst.get_integer(v);
                self.check(s, self.readable(), c)?;
            }
            Call::GetBoolean(v) => {
                let (s, _) = self.inst.get_boolean(v);
                self.check(s, self.readable(), c)?;
            }
            Call::GetString(v) => {
                let mut out = vec![null(); v.len()];
                let s = unsafe { (api.fmi2GetString)(self.inst.c, v.as_ptr(), v.len(), out.as_mut_ptr()) };
                let s = self.check(s, self.readable(), c)?;
                prop_assert!(v.is_empty() || s == fmi2Error, "the models have no String variables");
            }
            Call::DoStep(o, h) => {
                let t = match o {
                    TimeOffset::Exact => self.time,
                    TimeOffset::Ulps(n) => {
                        let a = self.time.abs();
                        let ulp = if a == 0.0 { f64::from_bits(1) } else { f64::from_bits(a.to_bits() + 1) - a };
                        self.time + f64::from(*n) * ulp
                    }
                    TimeOffset::Seconds(d) => self.time + d,
                };
                let s = self.inst.do_step(t, *h);
                let s = self.check(s, self.shadow == Shadow::Stepping, c)?;
                if s == fmi2OK {
                    prop_assert!(h.is_finite() && *h > 0.0, "{c:?}: accepted a bad step size");
                    self.time = t + h;
                    self.steps_ok += 1;
                    self.all_finite(c)?;
                }
            }
            Call::Setup(start, stop) => {
                let s = unsafe {
                    (api.fmi2SetupExperiment)(
                        self.inst.c,
                        0,
                        0.0,
                        *start,
                        i32::from(stop.is_some()),
                        stop.unwrap_or(0.0),
                    )
                };
                if self.check(s, self.shadow == Shadow::Instantiated, c)? == fmi2OK {
                    self.time = *start;
                }
            }
            Call::EnterInit => {
                if self.check(self.inst.enter_init(), self.shadow == Shadow::Instantiated, c)? == fmi2OK {
                    self.shadow = Shadow::Init;
                    self.all_finite(c)?;
                }
            }
            Call::ExitInit => {
                if self.check(self.inst.exit_init(), self.shadow == Shadow::Init, c)? == fmi2OK {
                    self.shadow = Shadow::Stepping;
                    self.all_finite(c)?;
                }
            }
            Call::Terminate => {
                if self.check(self.inst.terminate(), self.shadow == Shadow::Stepping, c)? == fmi2OK {
                    self.shadow = Shadow::Terminated;
                }
            }
            Call::Reset => {
                let s = self.check(self.inst.reset(), true, c)?;
                prop_assert_eq!(s, fmi2OK, "fmi2Reset is allowed in every state: {}", self.inst.last_message());
                self.shadow = Shadow::Instantiated;
                self.time = 0.0;
            }
            Call::SaveState => {
                let (s, st) = self.inst.get_state();
                if self.check(s, true, c)? == fmi2OK {
                    self.states.push((st, self.shadow, self.time));
                } else {
                    prop_assert!(st.is_null());
                }
            }
            Call::RestoreState(i) => {
                if let Some(&(st, shadow, time)) = self.states.get(*i) {
                    if self.check(self.inst.set_state(st), true, c)? == fmi2OK {
                        self.shadow = shadow;
                        self.time = time;
                    }
                }
            }
            Call::FreeState(i) => {
                if *i < self.states.len() {
                    let (mut st, ..) = self.states.remove(*i);
                    self.check(self.inst.free_state(&mut st), true, c)?;
                    prop_assert!(st.is_null());
                }
            }
            Call::RoundTrip(i, d) => {
                let Some(&(st, shadow, time)) = self.states.get(*i) else { return Ok(()) };
                let bytes = match self.inst.serialize(st) {
                    Ok(b) => b,
                    Err(s) => {
                        self.check(s, true, c)?;
                        return Ok(());
                    }
                };
                self.calls += 2;
                let damaged = match *d {
                    Damage::None => bytes.clone(),
                    Damage::Truncate(n) => bytes[..n.min(bytes.len().saturating_sub(1))].to_vec(),
                    Damage::Flip(n) => {
                        let mut b = bytes.clone();
                        let k = n % b.len();
                        b[k] ^= 0x40;
                        b
                    }
                    Damage::Extend => [bytes.clone(), vec![7]].concat(),
                };
                let (s, mut restored) = self.inst.deserialize(&damaged);
                let s = self.check(s, true, c)?;
                if matches!(d, Damage::None) {
                    prop_assert_eq!(s, fmi2OK, "an intact state deserializes: {}", self.inst.last_message());
                } else {
                    prop_assert_eq!(s, fmi2Error, "damaged bytes {:?} are refused", d);
                }
                if s == fmi2OK {
                    if self.check(self.inst.set_state(restored), true, c)? == fmi2OK {
                        self.shadow = shadow;
                        self.time = time;
                    }
                    let s = self.inst.free_state(&mut restored);
                    self.check(s, true, c)?;
                }
            }
            Call::DebugLogging(on, cats) => {
                let owned: Vec<CString> = cats.iter().map(|c| CString::new(*c).unwrap()).collect();
                let ptrs: Vec<_> = owned.iter().map(|c| c.as_ptr()).collect();
                let s = unsafe { (api.fmi2SetDebugLogging)(self.inst.c, i32::from(*on), ptrs.len(), ptrs.as_ptr()) };
                let s = self.check(s, true, c)?;
                prop_assert_eq!(s == fmi2Warning, cats.contains(&"logBogus"), "an unknown category warns");
            }
            Call::NullArrays(f, n) => {
                let n = *n;
                let s = unsafe {
                    match f {
                        0 => (api.fmi2GetReal)(self.inst.c, null(), n, null_mut()),
                        1 => (api.fmi2SetReal)(self.inst.c, null(), n, null()),
                        2 => (api.fmi2GetInteger)(self.inst.c, [0u32; 8].as_ptr(), n, null_mut()),
                        3 => (api.fmi2SetInteger)(self.inst.c, null(), n, [0i32; 8].as_ptr()),
                        4 => (api.fmi2GetBoolean)(self.inst.c, null(), n, null_mut()),
                        5 => (api.fmi2SetBoolean)(self.inst.c, [0u32; 8].as_ptr(), n, null()),
                        6 => (api.fmi2SetDebugLogging)(self.inst.c, 1, n, null()),
                        _ => (api.fmi2DeSerializeFMUstate)(self.inst.c, null(), n, &mut null_mut()),
                    }
                };
                self.check(s, true, c)?;
                prop_assert_eq!(s, fmi2Error);
            }
            Call::Status(f, kind) => {
                let allowed = matches!(self.shadow, Shadow::Stepping | Shadow::Terminated);
                let (mut st, mut r, mut i, mut b, mut p) = (0, 0.0, 0, 0, null());
                let s = unsafe {
                    match f {
                        0 => (api.fmi2GetStatus)(self.inst.c, *kind, &mut st),
                        1 => (api.fmi2GetRealStatus)(self.inst.c, *kind, &mut r),
                        2 => (api.fmi2GetIntegerStatus)(self.inst.c, *kind, &mut i),
                        3 => (api.fmi2GetBooleanStatus)(self.inst.c, *kind, &mut b),
                        _ => (api.fmi2GetStringStatus)(self.inst.c, *kind, &mut p),
                    }
                };
                let s = self.check(s, allowed, c)?;
                if s == fmi2OK && *f == 1 {
                    prop_assert_eq!(r, self.time, "fmi2LastSuccessfulTime is the present communication point");
                }
            }
            Call::Derivative(f) => {
                let (v, dv) = ([vr::SHIP_ROLL], [1.0]);
                let mut out = [0.0];
                let s = unsafe {
                    match f {
                        0 => (api.fmi2GetDirectionalDerivative)(
                            self.inst.c,
                            v.as_ptr(),
                            1,
                            v.as_ptr(),
                            1,
                            dv.as_ptr(),
                            out.as_mut_ptr(),
                        ),
                        1 => (api.fmi2SetRealInputDerivatives)(self.inst.c, v.as_ptr(), 1, [1].as_ptr(), dv.as_ptr()),
                        _ => (api.fmi2GetRealOutputDerivatives)(
                            self.inst.c,
                            v.as_ptr(),
                            1,
                            [1].as_ptr(),
                            out.as_mut_ptr(),
                        ),
                    }
                };
                self.check(s, false, c)?;
            }
            Call::CancelStep => {
                let s = unsafe { (api.fmi2CancelStep)(self.inst.c) };
                self.check(s, false, c)?;
            }
        }
        Ok(())
    }
}

impl Harness<'_> {
    /// What a master does after fmi2Error: restore a saved good state, else reset and initialize.
    fn recover(&mut self) -> Result<(), TestCaseError> {
        let good = self.states.iter().rposition(|(_, s, _)| matches!(s, Shadow::Stepping | Shadow::Init));
        if let Some(i) = good {
            self.apply(&Call::RestoreState(i))?;
            prop_assert_ne!(
                self.shadow,
                Shadow::Error,
                "restoring a saved state recovers: {}",
                self.inst.last_message()
            );
        } else {
            for c in [Call::Reset, Call::Setup(0.0, None), Call::EnterInit, Call::ExitInit] {
                self.apply(&c)?;
            }
            prop_assert_eq!(
                self.shadow,
                Shadow::Stepping,
                "reset and initialize recovers: {}",
                self.inst.last_message()
            );
        }
        Ok(())
    }
}

impl Drop for Harness<'_> {
    fn drop(&mut self) {
        for (st, ..) in &mut self.states {
            unsafe { (self.inst.api.fmi2FreeFMUstate)(self.inst.c, st) };
        }
    }
}

#[test]
fn random_fmi_call_sequences_never_panic_never_return_non_finite_values_and_answer_legal_statuses() {
    fuzz(&Subject::helideck());
}

#[test]
fn random_fmi_call_sequences_hold_the_same_promises_for_shipmotion() {
    fuzz(&Subject::shipmotion());
}

fn fuzz(subject: &Subject) {
    let total: usize = std::env::var("HELIDECK_FUZZ_CALLS").ok().and_then(|v| v.parse().ok()).unwrap_or(100_000);
    let cases = total.div_ceil(subject.mean_calls).max(1) as u32;
    let (calls, steps, errors) = (AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0));
    let mut runner = TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
    let strategy = proptest::collection::vec(call(subject), CALLS_PER_CASE / 2..CALLS_PER_CASE);
    let started = std::time::Instant::now();
    let result = runner.run(&strategy, |sequence| {
        let inst = (subject.make)("fuzz");
        let mut h = Harness {
            inst,
            subject,
            shadow: Shadow::Instantiated,
            time: 0.0,
            states: Vec::new(),
            calls: 1,
            steps_ok: 0,
            errors: 0,
        };
        // a quicker instance most of the time: the limit search dominates a step's cost
        if subject.helideck && sequence.len() % 4 != 0 {
            h.apply(&Call::SetBoolean(vec![(vr::OUTPUT_LIMITS, 0)]))?;
        }
        // start most sequences initialized, so stepping is exercised
        if sequence.len() % 3 != 0 {
            for c in [Call::Setup(0.0, None), Call::EnterInit, Call::ExitInit] {
                h.apply(&c)?;
            }
        }
        // after an error, a few calls in the Error state, then recovery as a master would
        let mut in_error = 0;
        for c in &sequence {
            h.apply(c)?;
            in_error = if h.shadow == Shadow::Error { in_error + 1 } else { 0 };
            if in_error >= 3 {
                h.recover()?;
                in_error = 0;
            }
        }
        calls.fetch_add(h.calls + 1, Ordering::Relaxed);
        steps.fetch_add(h.steps_ok, Ordering::Relaxed);
        errors.fetch_add(h.errors, Ordering::Relaxed);
        Ok(())
    });
    let n = calls.load(Ordering::Relaxed);
    println!(
        "fmi_fuzz {}: {n} FMI calls in {cases} sequences ({} steps taken, {} calls refused), {:.1} s",
        subject.name,
        steps.load(Ordering::Relaxed),
        errors.load(Ordering::Relaxed),
        started.elapsed().as_secs_f64()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(n >= total * 9 / 10, "ran {n} calls, asked for {total}");
    assert!(steps.load(Ordering::Relaxed) >= n / 100, "the sequences step the FMU, not only refuse calls");
}
