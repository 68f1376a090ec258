//! helideck as one model over the generic FMI layer ([`FmiModel`]): the aircraft from the resources'
//! data file and its variable table ([`Table`]), the model's stepping core ([`Stepper`]), and the two
//! helideck-specific places the layer calls into:
//!
//! - values to and from the model: [`binding`] (settings, deck state, outputs, validation);
//! - what the steps remember ([`StepMemory`]) to and from an FMU state's bytes: [`write_memory`] and
//!   [`read_memory`], the one function each way.
//!
//! No physics here: every number comes from [`crate::model`].

use std::path::PathBuf;

use crate::model::{Aircraft, AngleHistory, LimitSeed, RESOURCE_FILE_NAME, StepMemory, StepResult, Stepper};

use super::binding;
use super::instance::fnv1a;
use super::log::Logger;
use super::model::{FmiModel, TableVariable, ValueArrays};
use super::snapshot;
use super::table::Table;
use super::uri;
use super::variables::{self, BOOLEAN_CAPACITY, INTEGER_CAPACITY, REAL_CAPACITY, Values, VarType};

/// The aircraft data file an FMU packaged for another aircraft carries in `resources/` (`helideck package
/// --aircraft FILE`); an instance reads it when present, else [`DEFAULT_RESOURCE`].
pub const AIRCRAFT_RESOURCE: &str = "aircraft.toml";
/// The default FMU's aircraft data file in `resources/`: the built-in SH-2F's.
pub const DEFAULT_RESOURCE: &str = RESOURCE_FILE_NAME;

/// The helicopter on its deck, behind the FMI layer.
pub struct Helideck {
    /// The model's stepping core: the aircraft from the resources' data file at the `aircraft.mass`
    /// parameter, and what the steps remember.
    stepper: Stepper,
    /// The variables of this aircraft's FMU (names, value references, slots, GUID).
    pub table: Table,
    /// FNV-1a of the aircraft file: a saved state restores only into an instance of the same data.
    pub aircraft_digest: u64,
    /// Where the aircraft file was read (for messages).
    pub path: PathBuf,
}

impl Helideck {
    /// The model for an aircraft and its table (tests; fmi2Instantiate reads them from the resources).
    pub fn new(base: Aircraft, table: Table, aircraft_digest: u64, path: PathBuf) -> Helideck {
        Helideck { stepper: Stepper::new(base), table, aircraft_digest, path }
    }

    pub fn aircraft(&self) -> &Aircraft {
        self.stepper.aircraft()
    }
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

impl ValueArrays for Values {
    fn zeroed() -> Values {
        let mut v = Values::start();
        v.real.fill(0.0);
        v.integer.fill(0);
        v.boolean.fill(false);
        v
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

/// Bytes of a [`StepMemory`] in an FMU state: the angle history (4 + 5 x 8) and the limit seed
/// (4 x (1 + 4)).
pub const MEMORY_BYTES: usize = (4 + 5 * 8) + 4 * (1 + 4);

/// What the steps remember, as an FMU state's bytes (little-endian; [`MEMORY_BYTES`] of them).
pub fn write_memory(memory: &StepMemory, b: &mut Vec<u8>) {
    let hist = &memory.history;
    b.extend_from_slice(&hist.steps.to_le_bytes());
    for x in [hist.roll_rad, hist.pitch_rad, hist.roll_rate_radps, hist.pitch_rate_radps, hist.h_prev_s] {
        b.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    let seed = &memory.seed;
    for cell in seed.slide.iter().chain(seed.liftoff.iter()) {
        b.push(u8::from(cell.is_some()));
        b.extend_from_slice(&cell.unwrap_or(0).to_le_bytes());
    }
}

/// The inverse of [`write_memory`]; `bytes` is exactly [`MEMORY_BYTES`] long.
pub fn read_memory(bytes: &[u8]) -> Result<StepMemory, String> {
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
    let f64_at = |i: usize| f64::from_bits(u64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes")));
    let history = AngleHistory {
        steps: u32_at(0),
        roll_rad: f64_at(4),
        pitch_rad: f64_at(12),
        roll_rate_radps: f64_at(20),
        pitch_rate_radps: f64_at(28),
        h_prev_s: f64_at(36),
    };
    let mut cells = [None; 4];
    for (k, cell) in cells.iter_mut().enumerate() {
        let at = 44 + 5 * k;
        let some = match bytes[at] {
            0 => false,
            1 => true,
            x => return Err(format!("seed flag byte {x} is neither 0 nor 1")),
        };
        *cell = some.then_some(u32_at(at + 1));
    }
    let seed = LimitSeed { slide: [cells[0], cells[1]], liftoff: [cells[2], cells[3]] };
    Ok(StepMemory { history, seed })
}

/// Format version of helideck's serialized FMU states ([`FmiModel::STATE_VERSION`]).
pub const STATE_FORMAT_VERSION: u32 = <Helideck as FmiModel>::STATE_VERSION;
/// Length of every serialized helideck state.
pub const SERIALIZED_STATE_SIZE: usize =
    snapshot::HEADER + snapshot::payload::<Helideck>([REAL_CAPACITY, INTEGER_CAPACITY, BOOLEAN_CAPACITY]) + 8;

impl FmiModel for Helideck {
    type Values = Values;
    type Memory = StepMemory;

    const IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const INSTANCE_MAGIC: u64 = 0x6865_6c69_6465_636b; // "helideck"
    const SNAPSHOT_MAGIC: u64 = 0x6864_6b5f_7374_6174;
    const STATE_MAGIC: [u8; 8] = *b"HDKSTATE";
    /// Version 2: per-aircraft tables (value arrays of REAL_CAPACITY, INTEGER_CAPACITY and
    /// BOOLEAN_CAPACITY); version 1 held the default table's counts only.
    const STATE_VERSION: u32 = 2;
    const MEMORY_BYTES: usize = MEMORY_BYTES;
    const RESOURCE_WORDS: &'static str = "aircraft data (the aircraft file in resources/ differs)";

    fn instantiate(resource_location: Option<&str>) -> Result<Helideck, String> {
        let Some(location) = resource_location else {
            return Err(format!(
                "fmuResourceLocation is NULL: the FMU reads its aircraft data from resources/{AIRCRAFT_RESOURCE} or resources/{DEFAULT_RESOURCE}"
            ));
        };
        let (aircraft, table, digest, path) = load_aircraft(location)?;
        Ok(Helideck::new(aircraft, table, digest, path))
    }

    fn guid(&self) -> &str {
        &self.table.guid
    }

    fn guid_origin(&self) -> String {
        format!(
            "the GUID of this FMU's aircraft data file {} (modelDescription.xml, resources and binary from different FMUs or builds?)",
            self.path.display()
        )
    }

    fn digest(&self) -> u64 {
        self.aircraft_digest
    }

    fn instantiated_event(&self) -> String {
        format!(
            "instantiated: aircraft \"{}\" from {}, {:.2} kg",
            self.aircraft().name,
            self.path.display(),
            self.aircraft().mass_kg()
        )
    }

    fn variables(&self) -> &[TableVariable] {
        &self.table.variables
    }

    fn lookup(&self, vr: u32) -> Option<&TableVariable> {
        self.table.lookup(vr)
    }

    fn start_values(&self) -> Values {
        self.table.start_values()
    }

    fn reset(&mut self, start: &Values) -> Result<(), String> {
        self.stepper.set_mass_kg(binding::mass_kg(start)).map_err(|e| format!("aircraft.mass: {}", e.message))?;
        self.stepper.reset();
        Ok(())
    }

    fn accept_set(&mut self, candidate: &Values, current: &Values, set: &[u32], log: &Logger) -> Result<(), String> {
        if let Err(e) = binding::validate(candidate) {
            let v = binding::variable(e.field);
            let kept = match v.ty {
                VarType::Real => format!("{}", current.real[v.slot]),
                VarType::Integer => current.integer[v.slot].to_string(),
                VarType::Boolean => current.boolean[v.slot].to_string(),
                VarType::String => String::new(),
            };
            return Err(format!("{}; the previous value {kept} is kept", binding::describe_input(&e)));
        }
        // fmi2SetReal only reaches here with Real value references (the layer checked each one's type).
        if set.contains(&variables::vr::AIRCRAFT_MASS) {
            // The gear's static stability limit (INTERFACE.md "Physical validity"), and the warning before it.
            self.stepper.set_mass_kg(binding::mass_kg(candidate)).map_err(|e| {
                format!("aircraft.mass: {}; the previous value {} kg is kept", e.message, binding::mass_kg(current))
            })?;
            if let Some(w) = self.stepper.aircraft().stability_warning() {
                log.warning(&format!("aircraft.mass: {w}"));
            }
        }
        Ok(())
    }

    fn evaluate(&mut self, values: &mut Values, _end: f64, step: Option<f64>) -> Result<(), String> {
        let settings = binding::settings(values).map_err(|e| binding::describe_input(&e))?;
        let deck = binding::deck(values);
        let result: StepResult = match step {
            Some(h) => self.stepper.step(&settings, &deck, h),
            None => self.stepper.evaluate(&settings, &deck),
        }
        .map_err(|e| binding::describe_step(&e))?;
        binding::write_outputs(values, &result, &self.table.layout);
        Ok(())
    }

    fn event_code(values: &Values) -> i32 {
        binding::status(values)
    }

    fn event_text(end: f64, before: i32, after: i32) -> String {
        const NAMES: [&str; 4] = ["secure", "sliding", "tipping", "airborne"];
        let name = |s: i32| NAMES.get(s as usize).copied().unwrap_or("?");
        format!("t = {end} s: status {} -> {}", name(before), name(after))
    }

    fn memory(&self) -> StepMemory {
        self.stepper.memory()
    }

    fn set_memory(&mut self, memory: StepMemory) {
        self.stepper.set_memory(memory);
    }

    fn write_memory(memory: &StepMemory, out: &mut Vec<u8>) {
        write_memory(memory, out)
    }

    fn read_memory(bytes: &[u8]) -> Result<StepMemory, String> {
        read_memory(bytes)
    }

    fn admissible(&self, values: &Values, memory: &StepMemory) -> Result<(), String> {
        binding::validate(values).map_err(|e| format!("the state holds {}", binding::describe_input(&e)))?;
        if !memory.history.is_finite() {
            return Err("the state holds a non-finite angle history".into());
        }
        Ok(())
    }

    fn restore(&mut self, values: &Values, memory: &StepMemory) -> Result<(), String> {
        self.stepper.set_mass_kg(binding::mass_kg(values)).map_err(|e| format!("aircraft.mass: {}", e.message))?;
        self.stepper.set_memory(*memory);
        Ok(())
    }
}
