//! How a step may end before `t + h` (FMI 3.0's early return and intermediate update), in version-neutral
//! words. The FMI 2 face asks for none of it ([`NoWatch`]); the FMI 3 face passes what the importer
//! allowed and the callback it gave.
//!
//! - An *event* is a change of the model's discrete state ([`super::model::FmiModel::discrete_code`]).
//! - With [`StepWatch::early_return_allowed`], a model that can locate its events inside a step ends the
//!   step at the first one; the others end every step at `t + h` and report an event there.
//! - [`StepWatch::intermediate`] is called at the end of each internal step and at each located event;
//!   it may ask the step to end at a time within it.

/// What the importer allows a step to do, and how it is told of the step's progress.
pub trait StepWatch {
    /// End the step at the first event located inside it (FMI 3.0 `earlyReturnAllowed`).
    fn early_return_allowed(&self) -> bool;
    /// Whether [`StepWatch::intermediate`] should be called (the importer gave an intermediate-update
    /// callback): a model skips the per-internal-step calls otherwise.
    fn wants_intermediate(&self) -> bool;
    /// The importer is told that the model reached `time` inside the step: at the end of an internal step
    /// (`event` false) or at a located event (`event` true). `Some(t_stop)`: the importer asks the step to
    /// end at `t_stop` (a model ends it at `max(t_stop, time)`, at the latest at the step's end).
    fn intermediate(&mut self, time: f64, event: bool) -> Option<f64>;
}

/// The FMI 2 face's watch: every step runs to its end, and no one is told of its progress.
pub struct NoWatch;

impl StepWatch for NoWatch {
    fn early_return_allowed(&self) -> bool {
        false
    }
    fn wants_intermediate(&self) -> bool {
        false
    }
    fn intermediate(&mut self, _time: f64, _event: bool) -> Option<f64> {
        None
    }
}

/// How a step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepEnd {
    /// The time the step ended at: `t + h`, or earlier (`early`).
    pub end: f64,
    /// The step ended before `t + h` (at a located event, or where the importer asked).
    pub early: bool,
    /// The model's discrete state differs at `end` from the step's start (an event happened in the step;
    /// with an early return at an event, exactly at `end`).
    pub event: bool,
}

/// The part of `h` a model's step took when it ended early at time `end` from `t`: `(t + tau) - t` rounded
/// as the importer's next step will see it, so that a run restarted at `end` continues exactly as one
/// whose communication points include `end`.
pub fn taken(t: f64, tau: f64) -> f64 {
    (t + tau) - t
}
