//! One FMU instance: the call state, every variable's value, the aircraft loaded from the resources,
//! the importer's logger, and the FMI semantics of INTERFACE.md on top of the model.
//!
//! - Instantiated / Initialization Mode: values may be set; from Initialization Mode on, outputs are
//!   computed on demand from the present inputs and parameters (a `dirty` flag avoids re-solving).
//! - After fmi2ExitInitializationMode, outputs change only in fmi2DoStep(t, h): the inputs set before
//!   the step hold over it, and the outputs after it are the equilibrium for them.
//! - Every method returns `Err(message)` for a refusal; the C boundary logs it, answers fmi2Error and
//!   puts the instance into the Error state. A refused value is never stored, and every update is
//!   computed completely before it is committed, so an error leaves the previous values readable.
//!
//! Instances share nothing: no globals, so separate instances may run in separate threads.

use std::path::PathBuf;

use crate::model::{Aircraft, RESOURCE_FILE_NAME, StepMemory, StepResult, Stepper};

/// The aircraft data file an FMU packaged for another aircraft carries in `resources/` (`helideck package
/// --aircraft FILE`); an instance reads it when present, else [`DEFAULT_RESOURCE`].
pub const AIRCRAFT_RESOURCE: &str = "aircraft.toml";
/// The default FMU's aircraft data file in `resources/`: the built-in SH-2F's.
pub const DEFAULT_RESOURCE: &str = RESOURCE_FILE_NAME;

use super::binding;
use super::calls::CallState;
use super::log::Logger;
use super::table::{Table, TableVariable};
use super::types::*;
use super::uri;
use super::variables::{self, SetPhase, Values, VarType};

/// Marks a live instance; checked on every call so that a foreign or stale pointer is refused
/// rather than used where possible.
pub const INSTANCE_MAGIC: u64 = 0x6865_6c69_6465_636b; // "helideck"

/// Everything that determines the instance's future answers besides the stepper's memory: an FMU state
/// is a copy of this and of [`StepMemory`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Core {
    pub state: CallState,
    pub values: Values,
    /// Outputs not yet computed for the present values (Instantiated / Initialization Mode only).
    pub dirty: bool,
    pub start_time: f64,
    /// The present communication point: where the next fmi2DoStep must start.
    pub time: f64,
    /// (t, h) of the last step taken.
    pub last_step: Option<(f64, f64)>,
}

impl Core {
    /// The core after fmi2Instantiate, with the table's start values.
    pub fn start(values: Values) -> Core {
        Core { state: CallState::Instantiated, values, dirty: true, start_time: 0.0, time: 0.0, last_step: None }
    }
}

/// `repr(C)` with the marker first: checking a foreign pointer reads its first 8 bytes only.
#[repr(C)]
pub struct Instance {
    magic: u64,
    pub log: Logger,
    logging_on_at_start: bool,
    /// The model's stepping core: the aircraft from the resources' data file at the `aircraft.mass`
    /// parameter, and what the steps remember.
    stepper: Stepper,
    /// The variables of this aircraft's FMU (names, value references, slots, GUID).
    pub table: Table,
    /// FNV-1a of the aircraft file: a saved state restores only into an instance of the same data.
    pub aircraft_digest: u64,
    pub core: Core,
}

/// Result of a method: a status to return (fmi2OK, or fmi2Warning with its message logged) or a
/// refusal message.
pub type Answer = Result<fmi2Status, String>;

/// A status a method answers besides its value.
pub const OK: Answer = Ok(fmi2OK);

/// FNV-1a, 64 bit: the digest of the aircraft file and the checksum of a serialized state.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The aircraft an instance loads: the data file in the resources folder ([`AIRCRAFT_RESOURCE`] when
/// present, else [`DEFAULT_RESOURCE`]), its variable table, digest and path; or why fmi2Instantiate
/// refuses, for the log.
pub fn load_aircraft(resource_location: &str) -> Result<(Aircraft, Table, u64, PathBuf), String> {
    let dir = uri::resource_dir(resource_location)?;
    let path = [AIRCRAFT_RESOURCE, DEFAULT_RESOURCE]
        .iter()
        .map(|f| dir.join(f))
        .find(|p| p.is_file())
        .unwrap_or_else(|| dir.join(DEFAULT_RESOURCE));
    let text = std::fs::read_to_string(&path).map_err(|e| {
        format!(
            "cannot read the aircraft data file {}: {e} (resource location \"{resource_location}\"; an FMU carries resources/{AIRCRAFT_RESOURCE} or resources/{DEFAULT_RESOURCE})",
            path.display()
        )
    })?;
    let ac = Aircraft::from_toml_str(&text).map_err(|e| format!("aircraft data file {}: {e}", path.display()))?;
    let table = Table::new(&ac, text.as_bytes());
    Ok((ac, table, fnv1a(text.as_bytes()), path))
}

/// How a value of each type crosses the C boundary and is kept in [`Values`].
pub trait Scalar: Copy {
    const TYPE: VarType;
    /// The C type of the importer's array.
    type C: Copy;
    fn from_c(c: Self::C) -> Self;
    fn to_c(self) -> Self::C;
    fn store(self, values: &mut Values, slot: usize);
    fn load(values: &Values, slot: usize) -> Self;
    fn show(self) -> String;
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Real;
    type C = fmi2Real;
    fn from_c(c: f64) -> f64 {
        c
    }
    fn to_c(self) -> f64 {
        self
    }
    fn store(self, v: &mut Values, slot: usize) {
        v.real[slot] = self;
    }
    fn load(v: &Values, slot: usize) -> f64 {
        v.real[slot]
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
    type C = fmi2Integer;
    fn from_c(c: fmi2Integer) -> i32 {
        c
    }
    fn to_c(self) -> fmi2Integer {
        self
    }
    fn store(self, v: &mut Values, slot: usize) {
        v.integer[slot] = self;
    }
    fn load(v: &Values, slot: usize) -> i32 {
        v.integer[slot]
    }
    fn show(self) -> String {
        self.to_string()
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    type C = fmi2Boolean;
    /// C truth: any non-zero fmi2Boolean is true.
    fn from_c(c: fmi2Boolean) -> bool {
        c != fmi2False
    }
    fn to_c(self) -> fmi2Boolean {
        if self { fmi2True } else { fmi2False }
    }
    fn store(self, v: &mut Values, slot: usize) {
        v.boolean[slot] = self;
    }
    fn load(v: &Values, slot: usize) -> bool {
        v.boolean[slot]
    }
    fn show(self) -> String {
        self.to_string()
    }
}

fn describe(vr: u32, var: &TableVariable) -> String {
    format!("value reference {vr} ({}, {} {})", var.name, var.causality.name(), var.ty.name())
}

impl Instance {
    pub fn new(
        log: Logger,
        logging_on: bool,
        base: Aircraft,
        table: Table,
        aircraft_digest: u64,
    ) -> Result<Instance, String> {
        let values = table.start_values();
        let mut stepper = Stepper::new(base);
        stepper
            .set_mass_kg(binding::mass_kg(&values))
            .map_err(|e| format!("start value refused: aircraft.mass: {}", e.message))?;
        Ok(Instance {
            magic: INSTANCE_MAGIC,
            log,
            logging_on_at_start: logging_on,
            stepper,
            aircraft_digest,
            core: Core::start(values),
            table,
        })
    }

    pub fn is_live(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    /// Clears the marker before the memory is freed.
    pub fn retire(&mut self) {
        self.magic = 0;
    }

    pub fn aircraft(&self) -> &Aircraft {
        self.stepper.aircraft()
    }

    /// What the steps remember (part of an FMU state).
    pub fn memory(&self) -> StepMemory {
        self.stepper.memory()
    }

    // ---------------------------------------------------------------------------------------------
    // Life cycle

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Answer {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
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
        if self.log.enabled(variables::category::LOG_EVENTS) {
            let stop = stop.map_or("none (not needed)".to_string(), |s| format!("{s} s"));
            self.log.event(&format!(
                "experiment: start time {start} s, stop time {stop}; tolerance unused (no integration)"
            ));
        }
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> Answer {
        self.core.state = CallState::InitializationMode;
        self.core.dirty = true;
        self.log.event(
            "entered Initialization Mode: outputs are computed on demand from the present inputs and parameters",
        );
        OK
    }

    pub fn exit_initialization_mode(&mut self) -> Answer {
        self.refresh()?;
        self.core.state = CallState::StepComplete;
        self.log.event("left Initialization Mode: outputs now change only in fmi2DoStep");
        OK
    }

    pub fn terminate(&mut self) -> Answer {
        self.core.state = CallState::Terminated;
        self.log.event("terminated");
        OK
    }

    /// fmi2Reset: as if freshly instantiated (same resources, logging as at instantiation).
    pub fn reset(&mut self) -> Answer {
        let start = Core::start(self.table.start_values());
        self.stepper
            .set_mass_kg(binding::mass_kg(&start.values))
            .map_err(|e| format!("aircraft.mass: {}", e.message))?;
        self.stepper.reset();
        self.core = start;
        self.log.reset(self.logging_on_at_start);
        self.log.event("reset to the state after fmi2Instantiate");
        OK
    }

    // ---------------------------------------------------------------------------------------------
    // Computing outputs

    /// Outputs for the present values, before the first step (Initialization Mode semantics):
    /// differentiated rates and accelerations are 0 there.
    fn refresh(&mut self) -> Result<(), String> {
        if !self.core.dirty {
            return Ok(());
        }
        self.evaluate(None)?;
        self.core.dirty = false;
        Ok(())
    }

    /// Writes the stepper's answer for the present values into the outputs: `step = Some(h)` takes a step
    /// of size h, `None` evaluates before the first step. Nothing is committed on a refusal.
    fn evaluate(&mut self, step: Option<f64>) -> Result<(), String> {
        let values = &self.core.values;
        let settings = binding::settings(values).map_err(|e| binding::describe_input(&e))?;
        let deck = binding::deck(values);
        let memory = self.stepper.memory();
        let outcome: Result<StepResult, _> = match step {
            Some(h) => self.stepper.step(&settings, &deck, h),
            None => self.stepper.evaluate(&settings, &deck),
        };
        // borrowed, not moved out: a step result is about 1.4 kB
        let result = match &outcome {
            Ok(r) => r,
            Err(e) => return Err(binding::describe_step(e)),
        };
        let before = self.core.values;
        binding::write_outputs(&mut self.core.values, result, &self.table.layout);
        // No NaN ever reaches the importer: the model promises finite outputs for finite inputs, and
        // this holds it to that before anything is committed. Every slot is checked first (the unused ones
        // hold 0), the table's variables only when one is not finite.
        let out = &self.core.values;
        if out.real.iter().fold(false, |bad, x| bad | !x.is_finite()) {
            if let Some(bad) =
                self.table.variables.iter().find(|v| v.ty == VarType::Real && !out.real[v.slot].is_finite())
            {
                let message = format!(
                    "internal fault: the model returned {} = {} for these inputs; the step is refused and the previous outputs kept",
                    bad.name, out.real[bad.slot]
                );
                self.core.values = before;
                self.stepper.set_memory(memory);
                return Err(message);
            }
        }
        Ok(())
    }

    /// fmi2DoStep(t, h): t must continue the last step (a few ulps of drift accepted).
    pub fn do_step(&mut self, t: f64, h: f64) -> Answer {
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
        let before = binding::status(&self.core.values);
        self.evaluate(Some(h))?;
        self.core.last_step = Some((t, h));
        self.core.time = end;
        let after = binding::status(&self.core.values);
        if after != before && self.log.enabled(variables::category::LOG_EVENTS) {
            const NAMES: [&str; 4] = ["secure", "sliding", "tipping", "airborne"];
            let name = |s: i32| NAMES.get(s as usize).copied().unwrap_or("?");
            self.log.event(&format!("t = {end} s: status {} -> {}", name(before), name(after)));
        }
        OK
    }

    // ---------------------------------------------------------------------------------------------
    // Variable access

    /// fmi2Get*: reads into `out` (same length as `vrs`).
    pub fn get<T: Scalar>(&mut self, vrs: &[u32], out: &mut [T::C]) -> Answer {
        if !vrs.is_empty() && self.core.state == CallState::InitializationMode {
            self.refresh()?;
        }
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let var = self.variable::<T>(*vr)?;
            *slot = T::load(&self.core.values, var.slot).to_c();
        }
        OK
    }

    fn variable<T: Scalar>(&self, vr: u32) -> Result<&TableVariable, String> {
        let var = self.table.lookup(vr).ok_or_else(|| format!("value reference {vr} is not a variable of this FMU"))?;
        if var.ty != T::TYPE {
            return Err(format!(
                "{} is not a {} variable (use fmi2Get/Set{})",
                describe(vr, var),
                T::TYPE.name(),
                var.ty.name()
            ));
        }
        Ok(var)
    }

    /// fmi2Set*: all values are checked, then all are stored, or none.
    pub fn set<T: Scalar>(&mut self, vrs: &[u32], values: &[T::C]) -> Answer {
        let phase = match self.core.state {
            CallState::Instantiated => SetPhase::Instantiated,
            CallState::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Stepping,
        };
        let mut candidate = self.core.values;
        let mut mass_changed = false;
        for (vr, value) in vrs.iter().zip(values.iter()) {
            let value = T::from_c(*value);
            let var = self.variable::<T>(*vr)?;
            if !var.settable_in(phase) {
                let why = if var.causality == variables::Causality::Output {
                    "an output is computed by the FMU and cannot be set".to_string()
                } else {
                    format!(
                        "a {} {} can be set only before fmi2ExitInitializationMode (now: {})",
                        var.variability.name(),
                        var.causality.name(),
                        self.core.state.name()
                    )
                };
                return Err(format!("{}: {why}; value {} refused", describe(*vr, var), value.show()));
            }
            // The declared min/max of modelDescription.xml (where the model stops meaning anything).
            value.store(&mut candidate, var.slot);
            let x = match T::TYPE {
                VarType::Real => Some(candidate.real[var.slot]),
                VarType::Integer => Some(f64::from(candidate.integer[var.slot])),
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
            mass_changed |= var.slot == variables::slot::AIRCRAFT_MASS && T::TYPE == VarType::Real;
        }
        if let Err(e) = binding::validate(&candidate) {
            let v = binding::variable(e.field);
            let kept = match v.ty {
                VarType::Real => format!("{}", self.core.values.real[v.slot]),
                VarType::Integer => self.core.values.integer[v.slot].to_string(),
                VarType::Boolean => self.core.values.boolean[v.slot].to_string(),
                VarType::String => String::new(),
            };
            return Err(format!("{}; the previous value {kept} is kept", binding::describe_input(&e)));
        }
        if mass_changed {
            // The gear's static stability limit (INTERFACE.md "Physical validity"), and the warning before it.
            self.stepper.set_mass_kg(binding::mass_kg(&candidate)).map_err(|e| {
                format!(
                    "aircraft.mass: {}; the previous value {} kg is kept",
                    e.message,
                    binding::mass_kg(&self.core.values)
                )
            })?;
            if let Some(w) = self.stepper.aircraft().stability_warning() {
                self.log.warning(&format!("aircraft.mass: {w}"));
            }
        }
        self.core.values = candidate;
        if matches!(phase, SetPhase::Instantiated | SetPhase::Initialization) && !vrs.is_empty() {
            self.core.dirty = true;
        }
        OK
    }

    // ---------------------------------------------------------------------------------------------
    // FMU state

    /// Replaces the whole core and the stepper's memory (fmi2SetFMUstate); the snapshot was validated
    /// when it was made.
    pub fn restore(&mut self, core: &Core, memory: &StepMemory) -> Answer {
        self.stepper
            .set_mass_kg(binding::mass_kg(&core.values))
            .map_err(|e| format!("aircraft.mass: {}", e.message))?;
        self.stepper.set_memory(*memory);
        self.core = *core;
        if self.log.enabled(variables::category::LOG_EVENTS) {
            self.log.event(&format!("FMU state restored: {} at t = {} s", core.state.name(), core.time));
        }
        OK
    }

    /// Checks that a core (from a snapshot made elsewhere, or deserialized) can be restored here.
    pub fn admissible(&self, core: &Core, memory: &StepMemory) -> Result<(), String> {
        binding::validate(&core.values).map_err(|e| format!("the state holds {}", binding::describe_input(&e)))?;
        for v in self.table.variables.iter().filter(|v| v.ty == VarType::Real) {
            if !core.values.real[v.slot].is_finite() {
                return Err(format!("the state holds {} = {}", v.name, core.values.real[v.slot]));
            }
        }
        let times_finite = core.start_time.is_finite() && core.time.is_finite() && memory.history.is_finite();
        if !times_finite || core.last_step.is_some_and(|(t, h)| !(t.is_finite() && h.is_finite() && h > 0.0)) {
            return Err("the state holds a non-finite time or angle history".into());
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
    use crate::fmi::variables::GUID;

    #[test]
    fn guid_check_accepts_only_this_fmus_guid() {
        assert!(guid_matches(GUID, GUID));
        assert!(guid_matches(&format!("{{{}}}", GUID.to_uppercase()), GUID));
        assert!(!guid_matches("00000000-0000-0000-0000-000000000000", GUID));
        assert!(!guid_matches("", GUID));
    }
}
