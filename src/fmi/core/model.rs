//! What a model supplies to the version-neutral FMI core: its configuration (identifier, markers,
//! variable table, log categories, start values, what it needs from the resources) and its equations
//! (initialize, step, outputs, the bytes of what its steps remember). The core (`instance`, `snapshot`)
//! and a face (FMI 2.0: [`crate::fmi::fmi2::exports`]) do everything else the same way for every model: the call-state
//! machine, argument and range checks, logging, the panic guard, FMU-state copies and their versioned,
//! checksummed bytes, and variable access by value reference.
//!
//! Two models implement it: [`crate::models::helideck::fmu::Helideck`] (the helicopter on its deck) and
//! [`crate::models::shipmotion::fmu::ShipMotion`] (the deck motion generator). docs/CONTRIBUTING.md
//! ("Adding a model") says how to add a third.

use std::fmt::Debug;

use super::log::Logger;
use super::variable::Variable;

/// One row of a model's variable table (names owned: a table may be built at instantiation).
pub type TableVariable = Variable<String>;

/// A model's value arrays, by type and slot: plain arrays sized at compile time, so copying one is part
/// of an FMU state and nothing is allocated per step.
pub trait ValueArrays: Copy + PartialEq + Debug {
    /// Every slot zero (outputs before they are computed; the start of a deserialization).
    fn zeroed() -> Self;
    fn real(&self) -> &[f64];
    fn real_mut(&mut self) -> &mut [f64];
    fn integer(&self) -> &[i32];
    fn integer_mut(&mut self) -> &mut [i32];
    fn boolean(&self) -> &[bool];
    fn boolean_mut(&mut self) -> &mut [bool];
}

/// A model's values: `R` Real, `I` Integer and `B` Boolean slots, the one [`ValueArrays`] every model
/// uses (a model names its sizes: `Slots<N_REAL, N_INTEGER, N_BOOLEAN>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slots<const R: usize, const I: usize, const B: usize> {
    pub real: [f64; R],
    pub integer: [i32; I],
    pub boolean: [bool; B],
}

impl<const R: usize, const I: usize, const B: usize> Slots<R, I, B> {
    /// The given start values in the first slots of each type, zero after them (outputs until computed,
    /// slots a table does not use).
    pub fn with_start(real: &[f64], integer: &[i32], boolean: &[bool]) -> Self {
        let mut v = Self::zeroed();
        v.real[..real.len()].copy_from_slice(real);
        v.integer[..integer.len()].copy_from_slice(integer);
        v.boolean[..boolean.len()].copy_from_slice(boolean);
        v
    }
}

impl<const R: usize, const I: usize, const B: usize> ValueArrays for Slots<R, I, B> {
    fn zeroed() -> Self {
        Slots { real: [0.0; R], integer: [0; I], boolean: [false; B] }
    }
    fn real(&self) -> &[f64] {
        &self.real
    }
    fn real_mut(&mut self) -> &mut [f64] {
        &mut self.real
    }
    fn integer(&self) -> &[i32] {
        &self.integer
    }
    fn integer_mut(&mut self) -> &mut [i32] {
        &mut self.integer
    }
    fn boolean(&self) -> &[bool] {
        &self.boolean
    }
    fn boolean_mut(&mut self) -> &mut [bool] {
        &mut self.boolean
    }
}

/// One FMU's model over the generic layer. Every method that can refuse returns `Err(message)` in the
/// FMU's words (variable names and values); the layer logs it, answers fmi2Error and enters the Error
/// state. A method that refuses must leave the model as it was.
pub trait FmiModel: Sized + 'static {
    /// Every variable's value (inputs, parameters and outputs).
    type Values: ValueArrays;
    /// What the steps remember besides the values (part of an FMU state).
    type Memory: Copy + PartialEq + Debug;

    /// The CoSimulation modelIdentifier (the binary's name), used in messages.
    const IDENTIFIER: &'static str;
    /// First 8 bytes of a live instance: checked on every call, different for every model, so another
    /// model's (or any foreign) pointer is refused where possible.
    const INSTANCE_MAGIC: u64;
    /// First 8 bytes of a live FMU state of this model (same purpose).
    const SNAPSHOT_MAGIC: u64;
    /// First 8 bytes of this model's serialized FMU states, and their format version.
    const STATE_MAGIC: [u8; 8];
    const STATE_VERSION: u32;
    /// Length of [`FmiModel::write_memory`]'s bytes.
    const MEMORY_BYTES: usize;
    /// The log categories of its model description, `(name, description)` in declaration order; the
    /// core's four ([`super::log`]) among them.
    const LOG_CATEGORIES: super::log::Categories;
    /// What the resource digest stands for, in messages: "aircraft data (...)".
    const RESOURCE_WORDS: &'static str;
    /// The largest |time| the model answers for, s (fmi2SetupExperiment's start and every step's end are
    /// refused beyond it); the default is any finite time.
    const MAX_TIME_S: f64 = f64::MAX;

    /// fmi2Instantiate: reads what the model needs from the resources (`None`: the importer passed
    /// NULL), builds its variable table.
    fn instantiate(resource_location: Option<&str>) -> Result<Self, String>;
    /// The GUID this instance answers to, and where it comes from (for the refusal of another GUID).
    fn guid(&self) -> &str;
    fn guid_origin(&self) -> String;
    /// Digest of the resources the instance was made with: a saved state restores only into the same.
    fn digest(&self) -> u64;
    /// The event logged after a successful instantiation.
    fn instantiated_event(&self) -> String;

    /// Every variable, in ModelVariables order, and the one with a value reference.
    fn variables(&self) -> &[TableVariable];
    fn lookup(&self, vr: u32) -> Option<&TableVariable>;
    /// The values after fmi2Instantiate (and fmi2Reset).
    fn start_values(&self) -> Self::Values;

    /// fmi2Reset: the model as after fmi2Instantiate, for these start values.
    fn reset(&mut self, start: &Self::Values) -> Result<(), String>;
    /// The semantic checks of an fmi2Set* beyond the declared ranges the layer checks: `candidate` holds
    /// the new values, `current` the old ones, `set` the value references set. May update parameters the
    /// model keeps (and log warnings) once the values are accepted.
    fn accept_set(
        &mut self,
        candidate: &Self::Values,
        current: &Self::Values,
        set: &[u32],
        log: &Logger,
    ) -> Result<(), String>;
    /// The checks of fmi2ExitInitializationMode: parameters that are each in range but mean nothing
    /// together (set in any order during Initialization Mode, so refused only here). None by default.
    fn check_initialization(&self, _values: &Self::Values) -> Result<(), String> {
        Ok(())
    }
    /// Computes the outputs for the present inputs into `values` (on entry a copy of the instance's
    /// values; the layer commits it only on success): `Some(h)` after a step of size `h` that ends at
    /// `end`, `None` before the first step (Initialization Mode, at `end` = the start time). Only outputs
    /// are written; on a refusal the copy is dropped.
    fn evaluate(&mut self, values: &mut Self::Values, end: f64, step: Option<f64>) -> Result<(), String>;
    /// A step that may end before `t + h` ([`super::step`]): at the first event the model locates inside
    /// it, when `watch` allows an early return, or where the importer's intermediate update asks. Returns
    /// the part of `h` taken (`h` for the whole step; else [`super::step::taken`] of the time the step
    /// ended at), the outputs at that time in `values`. By default the whole step ([`FmiModel::evaluate`]):
    /// events then fall on the step's end.
    fn evaluate_watched(
        &mut self,
        values: &mut Self::Values,
        t: f64,
        h: f64,
        _watch: &mut dyn super::step::StepWatch,
    ) -> Result<f64, String> {
        self.evaluate(values, t + h, Some(h)).map(|()| h)
    }
    /// The model's discrete state, as a code that changes exactly when an event happens (FMI 3.0
    /// `eventHandlingNeeded`); by default [`FmiModel::event_code`]. Asked with the values and the
    /// model's memory of the same instant (before a step, and after it).
    fn discrete_code(&self, values: &Self::Values) -> u64 {
        Self::event_code(values) as u32 as u64
    }
    /// Whether the model may end a step early at an event it locates (FMI 3.0 `mightReturnEarlyFromDoStep`).
    const RETURNS_EARLY: bool = false;
    /// A code that changes when something worth an event happens in a step (0 when nothing does), and the
    /// event's text.
    fn event_code(values: &Self::Values) -> i32;
    fn event_text(end: f64, before: i32, after: i32) -> String;
    /// A warning to log (always, with fmi2Warning; the step still answers fmi2OK) when the event code
    /// changes from `before` to `after` in the step ending at `end`: none by default.
    fn step_warning(_end: f64, _before: i32, _after: i32) -> Option<String> {
        None
    }

    /// What the steps remember, each way.
    fn memory(&self) -> Self::Memory;
    fn set_memory(&mut self, memory: Self::Memory);
    /// Exactly [`FmiModel::MEMORY_BYTES`] bytes, little-endian.
    fn write_memory(memory: &Self::Memory, out: &mut Vec<u8>);
    fn read_memory(bytes: &[u8]) -> Result<Self::Memory, String>;
    /// Can these values and memory (from a state made elsewhere, or deserialized) be restored here? The
    /// layer has checked the times, that every Real is finite and every Integer in its declared range.
    fn admissible(&self, values: &Self::Values, memory: &Self::Memory) -> Result<(), String>;
    /// fmi2SetFMUstate: the model's part (parameters it keeps, the memory).
    fn restore(&mut self, values: &Self::Values, memory: &Self::Memory) -> Result<(), String>;
}
