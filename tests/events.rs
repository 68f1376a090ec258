//! Events located inside a communication step (src/models/helideck/dynamic/events.rs, docs/FMU.md "FMI 3.0"),
//! through the model room: the dynamic mode's step ended at the first change of status, slide, lift-off or
//! a broken lashing, against runs with fine communication steps, and the continuation after an early return
//! against a run whose communication points include the event time.

mod common;

use helideck::models::helideck::dynamic::{EVENT_TOLERANCE_S, EarlyReturn, Ended, Observer, Plant};
use helideck::models::helideck::{Aircraft, Config, DeckEdges, DeckState, DynamicParams, DynamicReport, DynamicState};

/// A master over the model: `deck(t)` held over each step, steps to the next point of a grid of `grid` s,
/// or to the event where one ends the step early.
struct Master<'a> {
    ac: &'a Aircraft,
    cfg: Config,
    step_s: f64,
    state: DynamicState,
    t: f64,
}

impl<'a> Master<'a> {
    fn new(ac: &'a Aircraft, cfg: Config, deck: &DeckState, step_s: f64) -> Master<'a> {
        let params = DynamicParams { step_s, sink_rate_mps: 0.0 };
        let state = Plant::new(ac, &cfg, deck).start(ac, &cfg, deck, &params);
        Master { ac, cfg, step_s, state, t: 0.0 }
    }

    /// One step of `h` from the present time, ended early at an event when `early`.
    fn step(&mut self, deck: &DeckState, h: f64, early: bool) -> (DynamicReport, Ended) {
        let plant = Plant::new(self.ac, &self.cfg, deck).with_edges(DeckEdges::FRIGATE);
        let t = self.t;
        let ended = plant
            .advance_until(&mut self.state, h, self.step_s, |tau| (t + tau) - t, &mut EarlyReturn(early))
            .expect("a step");
        self.t = if ended.tau_s < h { t + ended.tau_s } else { t + h };
        (plant.report(self.ac, &self.state), ended)
    }

    fn bits(&self, deck: &DeckState) -> u64 {
        Plant::new(self.ac, &self.cfg, deck).with_edges(DeckEdges::FRIGATE).event_bits(&self.state)
    }
}

fn wet_deck(ac: &Aircraft) -> Config {
    Config { friction: 0.3, ..Config::reference(ac.friction_efficiency) }
}

/// The deck rolling starboard down at `rate` deg/s, the angle held over each `hold`-s interval at its value
/// at the interval's end (as a master with `hold`-s communication steps sets it).
fn ramp(rate_deg_s: f64, hold: f64) -> impl Fn(f64) -> DeckState {
    move |t: f64| {
        let j = (t / hold + 1e-9).floor();
        let rate = rate_deg_s.to_radians();
        DeckState { roll_rad: rate * hold * (j + 1.0), roll_rate_radps: rate, ..Default::default() }
    }
}

/// One located event: where the step started (time, state), where it ended, the event bits before and after.
#[derive(Debug, Clone, Copy)]
struct Event {
    t0: f64,
    s0: DynamicState,
    t: f64,
    before: u64,
    after: u64,
}

/// A run that returns early at every event, with communication points on a `grid`-s grid otherwise; every
/// step's (start, size) and every event.
struct EarlyRun {
    steps: Vec<(f64, f64)>,
    events: Vec<Event>,
    end: DynamicState,
}

fn early_run(
    ac: &Aircraft,
    cfg: Config,
    deck: &dyn Fn(f64) -> DeckState,
    grid: f64,
    step_s: f64,
    until: f64,
) -> EarlyRun {
    let mut a = Master::new(ac, cfg, &deck(0.0), step_s);
    let mut run = EarlyRun { steps: Vec::new(), events: Vec::new(), end: a.state };
    while a.t < until - 1e-9 && !a.state.tipped {
        let next = ((a.t / grid + 1e-9).floor() + 1.0) * grid;
        let d = deck(a.t);
        let (t0, s0, before) = (a.t, a.state, a.bits(&d));
        let (_, e) = a.step(&d, next - a.t, true);
        run.steps.push((t0, e.tau_s));
        if e.at_event {
            run.events.push(Event { t0, s0, t: a.t, before, after: a.bits(&d) });
        } else {
            assert_eq!(a.bits(&d), before, "a step that ran to its end at {} s changed the event bits", a.t);
        }
    }
    run.end = a.state;
    run
}

/// The event-bit changes of a run with fixed communication steps of `h` (the FMI 2.0 way): (step end,
/// before, after).
fn fine_changes(
    ac: &Aircraft,
    cfg: Config,
    deck: &dyn Fn(f64) -> DeckState,
    h: f64,
    step_s: f64,
    until: f64,
) -> Vec<(f64, u64, u64)> {
    let mut b = Master::new(ac, cfg, &deck(0.0), step_s);
    let mut out = Vec::new();
    let mut k = 0u64;
    while b.t < until - 1e-9 && !b.state.tipped {
        let d = deck(b.t);
        let before = b.bits(&d);
        k += 1;
        let end = k as f64 * h;
        b.step(&d, end - b.t, false);
        b.t = end;
        let after = b.bits(&d);
        if after != before {
            out.push((b.t, before, after));
        }
    }
    out
}

/// Each event is where the step ended, located to the tolerance: from the step's start, a step to the
/// reported time shows the new bits, one `2 x EVENT_TOLERANCE_S` shorter the old ones.
fn assert_located(ac: &Aircraft, cfg: &Config, deck: &dyn Fn(f64) -> DeckState, step_s: f64, events: &[Event]) {
    for e in events {
        let plant = Plant::new(ac, cfg, &deck(e.t0)).with_edges(DeckEdges::FRIGATE);
        let at = |tau: f64| {
            let mut s = e.s0;
            plant.advance(&mut s, tau, step_s).expect("a step");
            plant.event_bits(&s)
        };
        assert_eq!(at(e.t - e.t0), e.after, "the event at {} s", e.t);
        assert_eq!(at(e.t - e.t0 - 2.0 * EVENT_TOLERANCE_S), e.before, "just before the event at {} s", e.t);
    }
}

/// The early-return times against a fine run's changes: the same changes in the same order, the first early
/// return inside the fine step in which the fine run saw it (to `slack` s). Later ones are compared to one
/// fine step more: after the first early return the two runs integrate on different internal grids (the
/// rest of a communication step cut into equal steps), whose second-order errors differ by about 1e-5 s
/// of event time (measured: up to 9e-5 s after 30 events of sea state 6 at 1 ms internal steps).
fn assert_matches_fine(events: &[Event], fine: &[(f64, u64, u64)], h_fine: f64, slack: f64) {
    let early: Vec<(u64, u64)> = events.iter().map(|e| (e.before, e.after)).collect();
    let seen: Vec<(u64, u64)> = fine.iter().map(|(_, b, a)| (*b, *a)).collect();
    assert_eq!(early, seen, "the early returns' changes against the {h_fine}-s run's");
    for (i, (e, (t, _, _))) in events.iter().zip(fine).enumerate() {
        let slack = if i == 0 { slack } else { slack + h_fine };
        assert!(
            e.t > t - h_fine - slack && e.t <= t + slack,
            "early return at {} s, the {h_fine}-s run saw the change in ({}, {t}] s",
            e.t,
            t - h_fine
        );
    }
}

#[test]
fn a_slide_onset_on_a_1_deg_per_s_roll_is_returned_at_within_1e_5_s_of_a_1e_4_s_run() {
    let ac = Aircraft::sh2f();
    let cfg = wet_deck(&ac);
    let deck = ramp(1.0, 0.1);
    let step_s = helideck::models::helideck::dynamic::DEFAULT_STEP_S;
    let run = early_run(&ac, cfg, &deck, 0.1, step_s, 20.0);
    let fine = fine_changes(&ac, cfg, &deck, 1e-4, step_s, 20.0);
    eprintln!("early returns {:?}", run.events.iter().map(|e| (e.t, e.after)).collect::<Vec<_>>());
    eprintln!("1e-4 s run's changes {fine:?}");
    let onset = run.events.first().expect("the ramp slides the helicopter");
    assert_eq!(onset.after & 0x100, 0x100, "the first event is the slide onset");
    assert!(onset.t > 5.0 && onset.t < 20.0, "onset at {} s", onset.t);
    assert_located(&ac, &cfg, &deck, step_s, &run.events);
    assert_matches_fine(&run.events, &fine, 1e-4, 1e-5);
}

#[test]
fn an_event_is_reported_once_and_the_run_continues_as_one_whose_communication_points_include_it() {
    let ac = Aircraft::sh2f();
    let cfg = wet_deck(&ac);
    let deck = ramp(1.0, 0.1);
    let step_s = 0.002;
    let run = early_run(&ac, cfg, &deck, 0.1, step_s, 20.0);
    assert!(run.events.len() >= 2, "slide onset and more: {:?}", run.events.len());
    for w in run.events.windows(2) {
        assert!(w[1].t - w[0].t > 1e-6, "two returns at one instant: {} and {} s", w[0].t, w[1].t);
        assert_eq!(w[1].before, w[0].after, "the next step starts with the bits the event left");
    }
    // The same communication points, the FMI 2.0 way (no early return).
    let mut b = Master::new(&ac, cfg, &deck(0.0), step_s);
    for (t0, h) in &run.steps {
        assert_eq!(b.t.to_bits(), t0.to_bits(), "communication points");
        let (_, e) = b.step(&deck(*t0), *h, false);
        assert_eq!(e.tau_s, *h);
    }
    let (x, y) = (run.end, b.state);
    let rel = (x.displacement_m - y.displacement_m).norm() / y.displacement_m.norm().max(1e-9);
    assert!(rel <= 1e-9, "final displacement {} vs {} m", x.displacement_m, y.displacement_m);
    assert_eq!(x, y, "the final states, bit for bit");
}

#[test]
fn a_tip_over_is_located_as_the_slide_onset_is() {
    let ac = Aircraft::sh2f();
    let cfg = Config { friction: 2.0, ..Config::reference(ac.friction_efficiency) };
    let deck = ramp(1.0, 0.1);
    let step_s = 1e-4;
    let run = early_run(&ac, cfg, &deck, 0.1, step_s, 60.0);
    let statuses: Vec<u64> = run.events.iter().map(|e| e.after & 0xff).collect();
    assert!(statuses.contains(&4), "tipped over (status 4) among {statuses:?}");
    assert!(run.events.iter().any(|e| e.after & 0x200 != 0), "a wheel lifted first");
    assert_located(&ac, &cfg, &deck, step_s, &run.events);
    let fine = fine_changes(&ac, cfg, &deck, 1e-4, step_s, 60.0);
    assert_matches_fine(&run.events, &fine, 1e-4, 1e-5);
}

#[test]
fn a_lashing_break_is_located_as_the_slide_onset_is() {
    // The SH-2F with 1,000-lbf chains instead of 10,000-lbf ones: one breaks on the ramp.
    let text = include_str!("../src/models/helideck/data/sh2f.toml").replace("44482.22", "4448.222");
    let ac = Aircraft::from_toml_str(&text).expect("the weak-chain SH-2F");
    let cfg = Config { friction: 0.3, lashed: true, ..Config::reference(ac.friction_efficiency) };
    let deck = ramp(1.0, 0.1);
    let step_s = 1e-4;
    let run = early_run(&ac, cfg, &deck, 0.1, step_s, 40.0);
    let breaks: Vec<&Event> = run.events.iter().filter(|e| (e.after >> 16) != (e.before >> 16)).collect();
    assert!(!breaks.is_empty(), "a chain breaks: events {:?}", run.events.iter().map(|e| e.after).collect::<Vec<_>>());
    assert_located(&ac, &cfg, &deck, step_s, &run.events);
    let fine = fine_changes(&ac, cfg, &deck, 1e-4, step_s, 40.0);
    assert_matches_fine(&run.events, &fine, 1e-4, 1e-5);
}

#[test]
fn with_1_s_steps_the_early_returns_over_60_s_of_sea_state_6_are_the_flag_changes_of_a_1e_3_s_run() {
    let ac = Aircraft::sh2f();
    let cfg = wet_deck(&ac);
    let record = common::beam_sea_record(6, 61.0, 0.1);
    // the deck as a master with 1-s communication steps sets it: held over each second
    let deck = move |t: f64| record[((t + 1e-9).floor() as usize) * 10];
    let step_s = 0.001;
    let run = early_run(&ac, cfg, &deck, 1.0, step_s, 60.0);
    let fine = fine_changes(&ac, cfg, &deck, 1e-3, step_s, 60.0);
    eprintln!("sea state 6, 60 s: {} early returns, {} changes in the 1e-3-s run", run.events.len(), fine.len());
    assert!(run.events.len() >= 10, "the record slides the helicopter on and off: {}", run.events.len());
    assert_eq!(run.events.len(), fine.len(), "early returns against flag changes");
    assert_matches_fine(&run.events, &fine, 1e-3, 1e-5);
}

#[test]
fn without_early_return_a_watched_step_is_the_plain_step_bit_for_bit() {
    let ac = Aircraft::sh2f();
    let cfg = wet_deck(&ac);
    let deck = ramp(1.0, 0.1);
    let mut a = Master::new(&ac, cfg, &deck(0.0), 0.002);
    let mut b = Master::new(&ac, cfg, &deck(0.0), 0.002);
    for k in 0..200 {
        let d = deck(k as f64 * 0.1);
        let (_, e) = a.step(&d, 0.1, false);
        assert_eq!(e.tau_s, 0.1);
        let plant = Plant::new(&ac, &cfg, &d).with_edges(DeckEdges::FRIGATE);
        plant.advance(&mut b.state, 0.1, 0.002).expect("a step");
        assert_eq!(a.state, b.state, "step {k}");
    }
}

/// An importer's intermediate-update callback: records every call, and asks once for the step to end at
/// `stop` (earlyReturnTime) when it is first called at or after `ask_at`.
struct Callback {
    calls: Vec<(f64, bool)>,
    ask_at: f64,
    stop: f64,
    early: bool,
    asked: bool,
}

impl Observer for Callback {
    fn locate_events(&self) -> bool {
        self.early
    }
    fn observes(&self) -> bool {
        true
    }
    fn reached(&mut self, tau: f64, event: bool) -> Option<f64> {
        self.calls.push((tau, event));
        let ask = tau >= self.ask_at && !self.asked;
        self.asked |= ask;
        ask.then_some(self.stop)
    }
}

#[test]
fn an_intermediate_update_is_called_after_every_internal_step_and_an_early_return_request_cuts_the_step() {
    let ac = Aircraft::sh2f();
    let cfg = wet_deck(&ac);
    let deck = DeckState { roll_rad: 5f64.to_radians(), ..Default::default() };
    let plant = Plant::new(&ac, &cfg, &deck).with_edges(DeckEdges::FRIGATE);
    let params = DynamicParams::default();
    let s0 = plant.start(&ac, &cfg, &deck, &params);
    let t = 3.0;
    // a whole 0.1-s step: one call per internal step (50 of 2 ms), none at an event (none happens)
    let mut cb = Callback { calls: Vec::new(), ask_at: f64::INFINITY, stop: 0.0, early: true, asked: false };
    let mut st = s0;
    let e = plant.advance_until(&mut st, 0.1, params.step_s, |tau| (t + tau) - t, &mut cb).expect("a step");
    assert_eq!(e.tau_s, 0.1);
    assert_eq!(cb.calls.len(), 50);
    assert!(cb.calls.iter().enumerate().all(|(k, c)| !c.1 && (c.0 - (k + 1) as f64 * 0.002).abs() < 1e-12));
    let mut plain = s0;
    plant.advance(&mut plain, 0.1, params.step_s).expect("a step");
    assert_eq!(st, plain, "a watched step that runs to its end is the plain step");
    // asked at 0.02 s for an end at 0.0437 s: the step ends there, as a step of 0.0437 s would
    let mut cb = Callback { calls: Vec::new(), ask_at: 0.02, stop: 0.0437, early: true, asked: false };
    let mut st = s0;
    let e = plant.advance_until(&mut st, 0.1, params.step_s, |tau| (t + tau) - t, &mut cb).expect("a step");
    let cut = (t + 0.0437) - t;
    assert_eq!(e.tau_s, cut);
    assert!(!e.at_event);
    let mut short = s0;
    plant.advance(&mut short, cut, params.step_s).expect("a step");
    assert_eq!(st, short, "the cut step is the step to the requested time");
    assert!(cb.calls.iter().all(|c| c.0 <= 0.0437 + 0.002), "no call past the requested end: {:?}", cb.calls.last());
}

#[test]
fn on_the_nh90_with_its_castoring_nose_gear_the_events_are_located_as_on_the_sh2f() {
    let ac = Aircraft::from_toml_str(helideck::models::helideck::NH90_TOML).expect("the shipped NH90");
    let cfg = Config { friction: 0.3, ..Config::reference(ac.friction_efficiency) };
    let deck = ramp(1.0, 0.1);
    let step_s = 1e-4;
    let run = early_run(&ac, cfg, &deck, 0.1, step_s, 30.0);
    assert!(run.events.iter().any(|e| e.after & 0x100 != 0), "it slides: {:?}", run.events.len());
    assert_located(&ac, &cfg, &deck, step_s, &run.events);
    let fine = fine_changes(&ac, cfg, &deck, 1e-4, step_s, 30.0);
    assert_matches_fine(&run.events, &fine, 1e-4, 1e-5);
}
