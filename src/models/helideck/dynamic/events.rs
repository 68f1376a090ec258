//! Events inside a communication step (MODEL.md section 9, "Events"; docs/FMU.md "FMI 3.0"): the instant
//! the helicopter starts or stops sliding, lifts a wheel or puts it back, tips over, goes off the deck's
//! edge, or a lashing breaks, located to within [`EVENT_TOLERANCE_S`] so that an FMI 3.0 step may end
//! there.
//!
//! # The event
//! A state's *event bits* ([`Plant::event_bits`]) are its status, its slide and lift-off flags and its
//! broken lashings, exactly as [`Plant::report`] reports them. An event is a change of them.
//!
//! # Location
//! `f(tau)`: do the event bits of the state reached from the step's start `s0` by a communication step of
//! `tau` ([`Plant::advance`], `ceil(tau / dt_max)` equal internal steps) differ from those of `s0`?
//!
//! 1. The step runs on its own internal grid `tau_k = k h / n`, the event bits compared after each
//!    internal step: the first `k` at which they differ brackets the event in `(tau_(k-1), tau_k]`.
//! 2. The bracket is checked with `f` itself (`f(tau_(k-1))` false, `f(tau_k)` true; `tau_k` has the
//!    same `k` internal steps of `h / n`, to rounding), then halved until it is at most
//!    [`EVENT_TOLERANCE_S`] wide: each trial restores `s0` and re-integrates to the trial time.
//! 3. The step ends at the bracket's upper end `tau_e`, with the state `advance(s0, tau_e)`: exactly the
//!    state of a run whose communication points include the event time, so a master that continues from
//!    there continues as that run does, and the event bits have changed there (reported once: the next
//!    step starts with them).
//!
//! The cost: about `log2(dt / tolerance)` (14 for 2 ms) re-integrations of `k` internal steps each, only in
//! a step that holds an event; a step without one costs what [`Plant::advance`] costs plus one comparison
//! per internal step.

use super::{DynamicError, DynamicState, Plant};
use crate::models::helideck::codes::Code;

/// Width of the bracket an event is located in, s: the step ends at most this long after the first instant
/// the event bits change (issue 21 asks for 1e-6 s; a tenth of it keeps the reported time well inside).
pub const EVENT_TOLERANCE_S: f64 = 1e-7;

/// What a communication step may be stopped by, in the step's own time `tau` (0 at its start).
pub trait Observer {
    /// End the step at the first event located inside it.
    fn locate_events(&self) -> bool;
    /// Whether [`Observer::reached`] wants to be called.
    fn observes(&self) -> bool;
    /// The step reached `tau`: the end of an internal step (`event` false) or a located event (`event`
    /// true). `Some(tau_stop)` asks the step to end at `tau_stop` (at the earliest `tau`).
    fn reached(&mut self, tau: f64, event: bool) -> Option<f64>;
}

/// An importer that allows an early return at events (`true`) or not, and watches no internal step: what
/// a master without an intermediate-update callback asks of a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EarlyReturn(pub bool);

impl Observer for EarlyReturn {
    fn locate_events(&self) -> bool {
        self.0
    }
    fn observes(&self) -> bool {
        false
    }
    fn reached(&mut self, _tau: f64, _event: bool) -> Option<f64> {
        None
    }
}

/// How a watched step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ended {
    /// Time the step took, s (`h`, or less when it ended early).
    pub tau_s: f64,
    /// It ended at a located event.
    pub at_event: bool,
}

impl Plant<'_> {
    /// The event bits of a state: status code (bits 0-7), slide (bit 8), lift-off (bit 9), broken lashings
    /// (bits 16-31).
    pub fn event_bits(&self, st: &DynamicState) -> u64 {
        let (status, slide, liftoff) = self.verdict(st);
        event_code(status.code(), slide, liftoff, st.broken)
    }

    /// One communication step of `h` seconds from `st` as [`Plant::advance`], ended early at the first event
    /// (when `obs` locates events) or where `obs` asks. `snap(tau)` is the step's time as the importer will
    /// count it (`(t + tau) - t`): every end the step is cut at is snapped, so a run restarted there equals
    /// one whose communication points include it. A step that ends at `h` gives the bits of
    /// [`Plant::advance`].
    pub fn advance_until(
        &self,
        st: &mut DynamicState,
        h: f64,
        step_s: f64,
        snap: impl Fn(f64) -> f64,
        obs: &mut dyn Observer,
    ) -> Result<Ended, DynamicError> {
        let whole = Ended { tau_s: h, at_event: false };
        let (locate, observes) = (obs.locate_events(), obs.observes());
        if !locate && !observes {
            self.advance(st, h, step_s)?;
            return Ok(whole);
        }
        let s0 = *st;
        let bits0 = self.event_bits(&s0);
        let n = (h / step_s - 1e-9).ceil().max(1.0);
        let dt = h / n;
        let tau = |k: u64| if k as f64 >= n { h } else { k as f64 * dt };
        let mut event_at: Option<u64> = None;
        let mut request: Option<f64> = None;
        self.advance_observed(st, h, step_s, |s, k| {
            if locate && self.event_bits(s) != bits0 {
                event_at = Some(k);
                return true;
            }
            if let Some(r) = request {
                return tau(k) >= r;
            }
            if observes {
                if let Some(r) = obs.reached(tau(k), false) {
                    request = Some(r.max(tau(k)));
                    return tau(k) >= r;
                }
            }
            false
        })?;
        // The step ran on its own grid to a stop, or to its end.
        let f = |t: f64| -> Result<(DynamicState, bool), DynamicError> {
            let mut s = s0;
            self.advance(&mut s, t, step_s)?;
            let changed = self.event_bits(&s) != bits0;
            Ok((s, changed))
        };
        if let Some(k) = event_at {
            let (mut lo, mut hi) = (snap(tau(k - 1)), snap(tau(k)));
            let (mut at_hi, mut changed) = f(hi)?;
            let mut j = k;
            while !changed && hi < h {
                // rounding moved the change past tau_k: look on along the grid
                j += 1;
                lo = hi;
                hi = snap(tau(j));
                (at_hi, changed) = f(hi)?;
            }
            if !changed {
                // the change did not survive re-integration to the step's end: no event in this step
                *st = at_hi;
                return Ok(whole);
            }
            if lo > 0.0 && f(lo)?.1 {
                lo = 0.0;
            }
            while hi - lo > EVENT_TOLERANCE_S {
                let mid = snap(0.5 * (lo + hi));
                if mid <= lo || mid >= hi {
                    break;
                }
                let (s, c) = f(mid)?;
                if c {
                    (hi, at_hi) = (mid, s);
                } else {
                    lo = mid;
                }
            }
            if let Some(r) = request.filter(|r| *r < hi) {
                // the importer asked for an end before the event
                let r = snap(r);
                let (s, c) = f(r)?;
                *st = s;
                return Ok(Ended { tau_s: r, at_event: c });
            }
            if observes {
                obs.reached(hi, true);
            }
            *st = at_hi;
            return Ok(Ended { tau_s: hi, at_event: true });
        }
        match request {
            Some(r) if r < h => {
                let r = snap(r);
                let (s, c) = f(r)?;
                *st = s;
                Ok(Ended { tau_s: r, at_event: c })
            }
            _ => Ok(whole),
        }
    }
}

/// The event bits of a status code, slide and lift-off flags and broken-lashing mask ([`Plant::event_bits`];
/// the FMU computes the same from its outputs and memory).
pub fn event_code(status: i32, slide: bool, liftoff: bool, broken: u16) -> u64 {
    (status as u8 as u64) | (u64::from(slide) << 8) | (u64::from(liftoff) << 9) | (u64::from(broken) << 16)
}
