//! One FMU instance of any model over the generic layer: the call state, every variable's value, the
//! model (its configuration and equations, [`FmiModel`]), the importer's logger, and the FMI semantics of
//! INTERFACE.md on top of the model.
//!
//! - Instantiated / Initialization Mode: values may be set; from Initialization Mode on, outputs are
//!   computed on demand from the present inputs and parameters (a `dirty` flag avoids re-solving).
//! - After fmi2ExitInitializationMode, outputs change only in fmi2DoStep(t, h): the inputs set before
//!   the step hold over it, and the outputs after it are the model's answer for them.
//! - Every method returns `Err(message)` for a refusal; the C boundary logs it, answers fmi2Error and
//!   puts the instance into the Error state. A refused value is never stored, and every update is
//!   computed completely before it is committed, so an error leaves the previous values readable.
//!
//! Instances share nothing: no globals, so separate instances may run in separate threads.

use super::log::Logger;
use super::model::{FmiModel, TableVariable, ValueArrays};
use super::state::{CallState, Words};
use super::status::Status;
use super::step::{StepEnd, StepWatch};
use super::variable::{Causality, SetPhase, VarType};

/// Everything that determines the instance's future answers besides the model's memory: an FMU state
/// is a copy of this and of the model's [`FmiModel::Memory`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Core<V> {
    pub state: CallState,
    pub values: V,
    /// Outputs not yet computed for the present values (Instantiated / Initialization Mode only).
    pub dirty: bool,
    pub start_time: f64,
    /// The present communication point: where the next fmi2DoStep must start.
    pub time: f64,
    /// (t, h) of the last step taken.
    pub last_step: Option<(f64, f64)>,
}

impl<V> Core<V> {
    /// The core after fmi2Instantiate, with the table's start values.
    pub fn start(values: V) -> Core<V> {
        Core { state: CallState::Instantiated, values, dirty: true, start_time: 0.0, time: 0.0, last_step: None }
    }
}

/// `repr(C)` with the marker first: checking a foreign pointer reads its first 8 bytes only.
#[repr(C)]
pub struct Instance<M: FmiModel> {
    magic: u64,
    pub log: Logger,
    /// The face's standard's words for the messages.
    pub words: &'static Words,
    logging_on_at_start: bool,
    /// The model: its configuration (variable table, resources) and equations.
    pub model: M,
    pub core: Core<M::Values>,
    /// Where an evaluation writes before it is committed (so a step copies the values twice, in and out).
    spare: M::Values,
}

/// Result of a method: a status to return (OK, or Warning with its message logged) or a refusal message.
pub type Answer = Result<Status, String>;

/// A status a method answers besides its value.
pub const OK: Answer = Ok(Status::Ok);

/// FNV-1a, 64 bit: the digest of a resource file and the checksum of a serialized state.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// How a value of each type is kept in a model's [`ValueArrays`].
pub trait Scalar: Copy {
    const TYPE: VarType;
    fn store<V: ValueArrays>(self, values: &mut V, slot: usize);
    fn load<V: ValueArrays>(values: &V, slot: usize) -> Self;
    fn show(self) -> String;
}

/// How a face's C value of a type becomes the core's and back: the identity for most; FMI 2.0's
/// fmi2Boolean is a C int (any non-zero is true).
pub trait Wire<T>: Copy {
    fn into_core(self) -> T;
    fn from_core(value: T) -> Self;
}

impl<T: Copy> Wire<T> for T {
    fn into_core(self) -> T {
        self
    }
    fn from_core(value: T) -> T {
        value
    }
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Real;
    fn store<V: ValueArrays>(self, v: &mut V, slot: usize) {
        v.real_mut()[slot] = self;
    }
    fn load<V: ValueArrays>(v: &V, slot: usize) -> f64 {
        v.real()[slot]
    }
    /// As typed: plain, or with an exponent when very large or small (1e300, not 301 digits).
    fn show(self) -> String {
        if self != 0.0 && self.is_finite() && !(1e-4..1e9).contains(&self.abs()) {
            format!("{self:e}")
        } else {
            format!("{self}")
        }
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Integer;
    fn store<V: ValueArrays>(self, v: &mut V, slot: usize) {
        v.integer_mut()[slot] = self;
    }
    fn load<V: ValueArrays>(v: &V, slot: usize) -> i32 {
        v.integer()[slot]
    }
    fn show(self) -> String {
        self.to_string()
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    fn store<V: ValueArrays>(self, v: &mut V, slot: usize) {
        v.boolean_mut()[slot] = self;
    }
    fn load<V: ValueArrays>(v: &V, slot: usize) -> bool {
        v.boolean()[slot]
    }
    fn show(self) -> String {
        self.to_string()
    }
}

fn describe(words: &Words, vr: u32, var: &TableVariable) -> String {
    format!("value reference {vr} ({}, {} {})", var.name, var.causality.name(), words.ty(var.ty))
}

impl<M: FmiModel> Instance<M> {
    pub fn new(log: Logger, logging_on: bool, mut model: M, words: &'static Words) -> Result<Instance<M>, String> {
        let values = model.start_values();
        model.reset(&values).map_err(|e| format!("start value refused: {e}"))?;
        Ok(Instance {
            magic: M::INSTANCE_MAGIC,
            log,
            words,
            logging_on_at_start: logging_on,
            core: Core::start(values),
            spare: values,
            model,
        })
    }

    pub fn is_live(&self) -> bool {
        self.magic == M::INSTANCE_MAGIC
    }

    /// Clears the marker before the memory is freed.
    pub fn retire(&mut self) {
        self.magic = 0;
    }

    // ---------------------------------------------------------------------------------------------
    // Life cycle

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Answer {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
        }
        if start.abs() > M::MAX_TIME_S {
            return Err(format!(
                "startTime = {} s is beyond this FMU's time range +-{} s",
                start.show(),
                M::MAX_TIME_S
            ));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!("stopTime = {stop} must be finite and >= startTime = {start}"));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol >= 0.0) {
                return Err(format!("tolerance = {tol} must be finite and >= 0"));
            }
        }
        self.core.start_time = start;
        self.core.time = start;
        if self.log.events_enabled() {
            let stop = stop.map_or("none (not needed)".to_string(), |s| format!("{s} s"));
            self.log.event(&format!(
                "experiment: start time {start} s, stop time {stop}; tolerance unused (no integration)"
            ));
        }
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> Answer {
        self.core.state = CallState::Initialization;
        self.core.dirty = true;
        self.log.event(
            "entered Initialization Mode: outputs are computed on demand from the present inputs and parameters",
        );
        OK
    }

    pub fn exit_initialization_mode(&mut self) -> Answer {
        self.model.check_initialization(&self.core.values)?;
        self.refresh()?;
        self.core.state = CallState::Stepping;
        self.log.event(&format!("left Initialization Mode: outputs now change only in {}DoStep", self.words.prefix));
        OK
    }

    pub fn terminate(&mut self) -> Answer {
        self.core.state = CallState::Terminated;
        self.log.event("terminated");
        OK
    }

    /// fmi2Reset: as if freshly instantiated (same resources, logging as at instantiation).
    pub fn reset(&mut self) -> Answer {
        let start = Core::start(self.model.start_values());
        self.model.reset(&start.values)?;
        self.core = start;
        self.log.reset(self.logging_on_at_start);
        self.log.event(&format!("reset to the state after {}Instantiate", self.words.prefix));
        OK
    }

    // ---------------------------------------------------------------------------------------------
    // Computing outputs

    /// Outputs for the present values, before the first step (Initialization Mode semantics).
    fn refresh(&mut self) -> Result<(), String> {
        if !self.core.dirty {
            return Ok(());
        }
        self.evaluate(self.core.time, None)?;
        self.core.values = self.spare;
        self.core.dirty = false;
        Ok(())
    }

    /// Into `spare`: the values with the model's answer for the present values: `step = Some(h)` takes a
    /// step of size h ending at `end`, `None` evaluates before the first step. Nothing is committed here.
    fn evaluate(&mut self, end: f64, step: Option<f64>) -> Result<(), String> {
        let memory = self.model.memory();
        self.spare = self.core.values;
        self.model.evaluate(&mut self.spare, end, step)?;
        self.check_outputs(memory)
    }

    /// No NaN ever reaches the importer: the model promises finite outputs for finite inputs, and this
    /// holds it to that before anything is committed (the model's `memory` before the step is put back on
    /// a refusal).
    fn check_outputs(&mut self, memory: M::Memory) -> Result<(), String> {
        let real = self.spare.real();
        if let Some(bad) = self.model.variables().iter().find(|v| v.ty == VarType::Real && !real[v.slot].is_finite()) {
            let text = format!(
                "internal fault: the model returned {} = {} for these inputs; the step is refused and the previous outputs kept",
                bad.name, real[bad.slot]
            );
            self.model.set_memory(memory);
            return Err(text);
        }
        Ok(())
    }

    /// fmi2DoStep(t, h): t must continue the last step (a few ulps of drift accepted).
    pub fn do_step(&mut self, t: f64, h: f64) -> Answer {
        let end = self.check_step(t, h)?;
        let before = M::event_code(&self.core.values);
        self.evaluate(end, Some(h))?;
        self.commit_step(t, h, end, before);
        OK
    }

    /// fmi3DoStep(t, h) with what the importer allows ([`StepWatch`]): the step may end before `t + h`
    /// (at an event the model locates, or where the importer's intermediate update asks); the next step
    /// then starts where it ended. The same checks, outputs and logging as [`Instance::do_step`], which it
    /// equals bit for bit when the step runs to its end.
    pub fn do_step_watched(&mut self, t: f64, h: f64, watch: &mut dyn StepWatch) -> Result<(Status, StepEnd), String> {
        let full_end = self.check_step(t, h)?;
        let before = M::event_code(&self.core.values);
        let discrete = self.model.discrete_code(&self.core.values);
        let memory = self.model.memory();
        self.spare = self.core.values;
        let taken = self.model.evaluate_watched(&mut self.spare, t, h, watch)?;
        if !(taken > 0.0 && taken <= h) {
            self.model.set_memory(memory);
            return Err(format!(
                "internal fault: the model took {taken} s of a step of {h} s; the step is refused and the previous outputs kept"
            ));
        }
        self.check_outputs(memory)?;
        let early = taken < h;
        let end = if early { t + taken } else { full_end };
        self.commit_step(t, taken, end, before);
        let event = self.model.discrete_code(&self.core.values) != discrete;
        Ok((Status::Ok, StepEnd { end, early, event }))
    }

    /// The checks every step makes before it runs; the step's end `t + h`.
    fn check_step(&self, t: f64, h: f64) -> Result<f64, String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h} must be finite and > 0"));
        }
        if !t.is_finite() {
            return Err(format!("currentCommunicationPoint = {t} is not finite"));
        }
        let expected = self.core.time;
        let (t_prev, h_prev) = self.core.last_step.unwrap_or((expected, 0.0));
        let scale = expected.abs().max(t.abs()).max(t_prev.abs()).max(h_prev);
        if (t - expected).abs() > 8.0 * f64::EPSILON * scale {
            let what = match self.core.last_step {
                Some((tp, hp)) => format!("the last step ended at {tp} + {hp} s"),
                None => "the experiment's start time".to_string(),
            };
            return Err(format!(
                "currentCommunicationPoint = {t} s does not continue the simulation: expected {expected} s ({what}); steps must follow each other (restore an FMU state to go back)"
            ));
        }
        let end = t + h;
        if !end.is_finite() {
            return Err(format!("t + h = {t} + {h} is not finite"));
        }
        if end.abs() > M::MAX_TIME_S {
            return Err(format!("t + h = {} s is beyond this FMU's time range +-{} s", end.show(), M::MAX_TIME_S));
        }
        Ok(end)
    }

    /// Commits the evaluated step (t, h) ending at `end`, and logs its event.
    fn commit_step(&mut self, t: f64, h: f64, end: f64, before: i32) {
        self.core.values = self.spare;
        self.core.last_step = Some((t, h));
        self.core.time = end;
        let after = M::event_code(&self.core.values);
        if after != before && self.log.events_enabled() {
            self.log.event(&M::event_text(end, before, after));
        }
        if after != before {
            if let Some(w) = M::step_warning(end, before, after) {
                self.log.warning(&w);
            }
        }
    }

    // ---------------------------------------------------------------------------------------------
    // Variable access

    /// fmi2Get*: reads into `out` (same length as `vrs`).
    pub fn get<T: Scalar, C: Wire<T>>(&mut self, vrs: &[u32], out: &mut [C]) -> Answer {
        if !vrs.is_empty() && self.core.state == CallState::Initialization {
            self.refresh()?;
        }
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let var = self.variable::<T>(*vr)?;
            *slot = C::from_core(T::load(&self.core.values, var.slot));
        }
        OK
    }

    fn variable<T: Scalar>(&self, vr: u32) -> Result<&TableVariable, String> {
        let var = self.model.lookup(vr).ok_or_else(|| format!("value reference {vr} is not a variable of this FMU"))?;
        if var.ty != T::TYPE {
            return Err(format!(
                "{} is not a {} variable (use {}Get/Set{})",
                describe(self.words, vr, var),
                self.words.ty(T::TYPE),
                self.words.prefix,
                self.words.ty(var.ty)
            ));
        }
        Ok(var)
    }

    /// fmi2Set*: all values are checked, then all are stored, or none.
    pub fn set<T: Scalar, C: Wire<T>>(&mut self, vrs: &[u32], values: &[C]) -> Answer {
        let phase = match self.core.state {
            CallState::Instantiated => SetPhase::Instantiated,
            CallState::Initialization => SetPhase::Initialization,
            _ => SetPhase::Stepping,
        };
        let mut candidate = self.core.values;
        for (vr, value) in vrs.iter().zip(values.iter()) {
            let value: T = (*value).into_core();
            let var = self.variable::<T>(*vr)?;
            if !var.settable_in(phase) {
                let why = if var.causality == Causality::Output {
                    "an output is computed by the FMU and cannot be set".to_string()
                } else {
                    format!(
                        "a {} {} can be set only before {}ExitInitializationMode (now: {})",
                        var.variability.name(),
                        var.causality.name(),
                        self.words.prefix,
                        self.words.state(self.core.state)
                    )
                };
                return Err(format!("{}: {why}; value {} refused", describe(self.words, *vr, var), value.show()));
            }
            // The declared min/max of modelDescription.xml (where the model stops meaning anything).
            value.store(&mut candidate, var.slot);
            let x = match T::TYPE {
                VarType::Real => Some(candidate.real()[var.slot]),
                VarType::Integer => Some(f64::from(candidate.integer()[var.slot])),
                _ => None,
            };
            if let Some(x) = x {
                if var.min.is_some_and(|lo| x < lo) || var.max.is_some_and(|hi| x > hi) {
                    let bound = match (var.min, var.max) {
                        (Some(lo), Some(hi)) => format!("[{lo}, {hi}]"),
                        (Some(lo), None) => format!(">= {lo}"),
                        (None, Some(hi)) => format!("<= {hi}"),
                        (None, None) => String::new(),
                    };
                    let unit = var.unit.map_or(String::new(), |u| format!(" {u}"));
                    return Err(format!(
                        "{} = {}{unit} is refused: outside its declared range {bound}{unit} (modelDescription.xml); \
                         the previous value {} is kept",
                        var.name,
                        value.show(),
                        T::load(&self.core.values, var.slot).show()
                    ));
                }
            }
        }
        self.model.accept_set(&candidate, &self.core.values, vrs, &self.log)?;
        self.core.values = candidate;
        if matches!(phase, SetPhase::Instantiated | SetPhase::Initialization) && !vrs.is_empty() {
            self.core.dirty = true;
        }
        OK
    }

    // ---------------------------------------------------------------------------------------------
    // FMU state

    /// Replaces the whole core and the model's memory (fmi2SetFMUstate); the snapshot was validated
    /// when it was made.
    pub fn restore(&mut self, core: &Core<M::Values>, memory: &M::Memory) -> Answer {
        self.model.restore(&core.values, memory)?;
        self.core = *core;
        if self.log.events_enabled() {
            self.log.event(&format!("FMU state restored: {} at t = {} s", self.words.state(core.state), core.time));
        }
        OK
    }

    /// Checks that a core (from a snapshot made elsewhere, or deserialized) can be restored here.
    pub fn admissible(&self, core: &Core<M::Values>, memory: &M::Memory) -> Result<(), String> {
        self.model.admissible(&core.values, memory)?;
        let real = core.values.real();
        for v in self.model.variables().iter().filter(|v| v.ty == VarType::Real) {
            if !real[v.slot].is_finite() {
                return Err(format!("the state holds {} = {}", v.name, real[v.slot]));
            }
        }
        let times_finite = core.start_time.is_finite() && core.time.is_finite();
        if !times_finite || core.last_step.is_some_and(|(t, h)| !(t.is_finite() && h.is_finite() && h > 0.0)) {
            return Err("the state holds a non-finite time or step".into());
        }
        Ok(())
    }
}

/// GUID check: exact, ignoring surrounding braces and letter case (some importers add braces).
pub fn guid_matches(given: &str, expected: &str) -> bool {
    let bare = given.trim().trim_start_matches('{').trim_end_matches('}');
    bare.eq_ignore_ascii_case(expected)
}

#[cfg(test)]
mod tests {
    use super::*;
    const GUID: &str = "8f5c0a4e-7d1b-4c2a-9e3f-6b8d2a1c5e70";

    #[test]
    fn guid_check_accepts_only_this_fmus_guid() {
        assert!(guid_matches(GUID, GUID));
        assert!(guid_matches(&format!("{{{}}}", GUID.to_uppercase()), GUID));
        assert!(!guid_matches("00000000-0000-0000-0000-000000000000", GUID));
        assert!(!guid_matches("", GUID));
    }
}
