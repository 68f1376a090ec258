//! helideck as one model over the generic FMI layer ([`FmiModel`]): the aircraft from the resources'
//! data file and its variable table ([`Table`]), the model's stepping core ([`Stepper`]), and the two
//! helideck-specific places the layer calls into:
//!
//! - values to and from the model: [`binding`] (settings, deck state, outputs, validation);
//! - what the steps remember ([`StepMemory`]) to and from an FMU state's bytes: [`write_memory`] and
//!   [`read_memory`], the one function each way.
//!
//! No physics here: every number comes from [`crate::models::helideck`].

pub mod binding;
pub mod description;
pub mod table;
pub mod variables;

pub use description::{CAPABILITIES_FMI3, model_description_fmi3_xml, model_description_xml};
pub use table::{Table, TableVariable, guid_for};
pub use variables::{GUID, MODEL_DESCRIPTION_XML, MODEL_IDENTIFIER, VARIABLES};

use std::path::PathBuf;

use crate::models::helideck::{
    Aircraft, AngleHistory, CheckedSettings, Code, DynamicState, InputError, LimitSeed, MAX_GEAR, MAX_LASHING,
    RESOURCE_FILE_NAME, Status, StepMemory, StepResult, Stepper,
};
use nalgebra::{Quaternion, UnitQuaternion, Vector2, Vector3};

use self::variables::{BOOLEAN_CAPACITY, INTEGER_CAPACITY, REAL_CAPACITY, Values, VarType};
use crate::fmi::core::instance::fnv1a;
use crate::fmi::core::log::Logger;
use crate::fmi::core::model::FmiModel;
use crate::fmi::core::snapshot;
use crate::fmi::core::step::StepWatch;
use crate::fmi::core::uri;
use crate::models::helideck::dynamic::Observer;
use crate::models::helideck::dynamic::events::event_code;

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
    /// The parameters as the settings a step takes unchecked: rebuilt (and checked) when a parameter is set
    /// and at fmi2Reset and fmi2SetFMUstate, never in a step. `model.mode`, a fixed parameter, is decoded
    /// here, so only before fmi2ExitInitializationMode. An `Err` only for start values out of range (a
    /// step then refuses with it, as it did when every step checked the settings).
    settings: Result<CheckedSettings, InputError>,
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
        let settings = binding::checked_settings(&table.start_values());
        Helideck { stepper: Stepper::new(base), settings, table, aircraft_digest, path }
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

/// Bytes of a [`StepMemory`] in an FMU state: the angle history (4 + 5 x 8), the limit seed (4 x (1 + 4))
/// and the dynamic mode's motion ([`DYNAMIC_BYTES`]).
pub const MEMORY_BYTES: usize = (4 + 5 * 8) + 4 * (1 + 4) + DYNAMIC_BYTES;

/// Bytes of a serialized [`DynamicState`]: flags (started, tipped, off the deck), time, position, velocity,
/// attitude, angular velocity, tyre patches, contact / slip / slipped / rolling / break masks, the gross-slide
/// flag, the first lifted wheel, the booked slide, the break ratio and the work done, the last forces and
/// tensions, the friction use and the edge margin.
pub const DYNAMIC_BYTES: usize = 3
    + 8
    + 3 * 8
    + 3 * 8
    + 4 * 8
    + 3 * 8
    + MAX_GEAR * 2 * 8
    + 5 * 2
    + 1
    + 2
    + 2 * 8
    + 3 * 8
    + MAX_GEAR * 3 * 8
    + MAX_LASHING * 8
    + 2 * 8;

fn put_f64(b: &mut Vec<u8>, x: f64) {
    b.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// What the steps remember, as an FMU state's bytes (little-endian; [`MEMORY_BYTES`] of them).
pub fn write_memory(memory: &StepMemory, b: &mut Vec<u8>) {
    let hist = &memory.history;
    b.extend_from_slice(&hist.steps.to_le_bytes());
    for x in [hist.roll_rad, hist.pitch_rad, hist.roll_rate_radps, hist.pitch_rate_radps, hist.h_prev_s] {
        put_f64(b, x);
    }
    let seed = &memory.seed;
    for cell in seed.slide.iter().chain(seed.liftoff.iter()) {
        b.push(u8::from(cell.is_some()));
        b.extend_from_slice(&cell.unwrap_or(0).to_le_bytes());
    }
    write_dynamic(&memory.dynamic, b);
}

fn write_dynamic(d: &DynamicState, b: &mut Vec<u8>) {
    let start = b.len();
    b.push(u8::from(d.started));
    b.push(u8::from(d.tipped));
    b.push(u8::from(d.off_deck));
    put_f64(b, d.elapsed_s);
    let q = d.attitude.into_inner();
    let vectors = [d.displacement_m, d.velocity_mps];
    for x in vectors.iter().flat_map(|v| v.iter()).chain([q.w, q.i, q.j, q.k].iter()).chain(d.omega_b_radps.iter()) {
        put_f64(b, *x);
    }
    for a in &d.anchor_m {
        put_f64(b, a.x);
        put_f64(b, a.y);
    }
    for m in [d.contact, d.slipping, d.slipped, d.rolling, d.broken] {
        b.extend_from_slice(&m.to_le_bytes());
    }
    b.push(u8::from(d.gross_slide));
    b.push(u8::from(d.first_lifted.is_some()));
    b.push(d.first_lifted.unwrap_or(0));
    for x in [d.slide_m.x, d.slide_m.y, d.broken_peak_ratio, d.damper_work_j, d.tyre_work_j] {
        put_f64(b, x);
    }
    for f in &d.gear_force_n {
        for x in f.iter() {
            put_f64(b, *x);
        }
    }
    for t in &d.tension_n {
        put_f64(b, *t);
    }
    put_f64(b, d.friction_use);
    put_f64(b, d.edge_margin_m);
    debug_assert_eq!(b.len() - start, DYNAMIC_BYTES);
}

/// Little-endian reads from a slice whose length was checked.
struct Bytes<'a> {
    b: &'a [u8],
    at: usize,
}

impl Bytes<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let out: [u8; N] = self.b[self.at..self.at + N].try_into().expect("length checked");
        self.at += N;
        out
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8() {
            0 => Ok(false),
            1 => Ok(true),
            x => Err(format!("{what} flag byte {x} is neither 0 nor 1")),
        }
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.take())
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn f64(&mut self) -> f64 {
        f64::from_bits(u64::from_le_bytes(self.take()))
    }
    fn v3(&mut self) -> Vector3<f64> {
        Vector3::new(self.f64(), self.f64(), self.f64())
    }
}

/// The inverse of [`write_memory`]; `bytes` is exactly [`MEMORY_BYTES`] long.
pub fn read_memory(bytes: &[u8]) -> Result<StepMemory, String> {
    if bytes.len() != MEMORY_BYTES {
        return Err(format!("the state's memory is {} bytes, not {MEMORY_BYTES}", bytes.len()));
    }
    let mut r = Bytes { b: bytes, at: 0 };
    let history = AngleHistory {
        steps: r.u32(),
        roll_rad: r.f64(),
        pitch_rad: r.f64(),
        roll_rate_radps: r.f64(),
        pitch_rate_radps: r.f64(),
        h_prev_s: r.f64(),
    };
    let mut cells = [None; 4];
    for cell in &mut cells {
        let some = r.flag("seed")?;
        let k = r.u32();
        *cell = some.then_some(k);
    }
    let seed = LimitSeed { slide: [cells[0], cells[1]], liftoff: [cells[2], cells[3]] };
    let dynamic = read_dynamic(&mut r)?;
    Ok(StepMemory { history, seed, dynamic })
}

/// Refuses a motion that is not finite, not a unit attitude, or names a gear past the capacity.
fn read_dynamic(r: &mut Bytes<'_>) -> Result<DynamicState, String> {
    let started = r.flag("dynamic started")?;
    let tipped = r.flag("dynamic tipped")?;
    let off_deck = r.flag("dynamic off the deck")?;
    let elapsed_s = r.f64();
    let displacement_m = r.v3();
    let velocity_mps = r.v3();
    let q = Quaternion::new(r.f64(), r.f64(), r.f64(), r.f64());
    let omega_b_radps = r.v3();
    let mut anchor_m = [Vector2::zeros(); MAX_GEAR];
    for a in &mut anchor_m {
        *a = Vector2::new(r.f64(), r.f64());
    }
    let (contact, slipping, slipped, rolling, broken) = (r.u16(), r.u16(), r.u16(), r.u16(), r.u16());
    let gross_slide = r.flag("dynamic gross slide")?;
    let has_lifted = r.flag("dynamic lifted wheel")?;
    let lifted = r.u8();
    if usize::from(lifted) >= MAX_GEAR {
        return Err(format!("the state's dynamic mode names gear {lifted}, past the capacity of {MAX_GEAR}"));
    }
    let slide_m = Vector2::new(r.f64(), r.f64());
    let (broken_peak_ratio, damper_work_j, tyre_work_j) = (r.f64(), r.f64(), r.f64());
    let mut gear_force_n = [Vector3::zeros(); MAX_GEAR];
    for f in &mut gear_force_n {
        *f = r.v3();
    }
    let mut tension_n = [0.0; MAX_LASHING];
    for t in &mut tension_n {
        *t = r.f64();
    }
    let friction_use = r.f64();
    let edge_margin_m = r.f64();
    let d = DynamicState {
        started,
        tipped,
        off_deck,
        elapsed_s,
        displacement_m,
        velocity_mps,
        attitude: UnitQuaternion::new_unchecked(q),
        omega_b_radps,
        anchor_m,
        contact,
        slipping,
        slipped,
        rolling,
        gross_slide,
        broken,
        first_lifted: has_lifted.then_some(lifted),
        slide_m,
        broken_peak_ratio,
        damper_work_j,
        tyre_work_j,
        gear_force_n,
        tension_n,
        friction_use,
        edge_margin_m,
    };
    if started && !d.is_finite() {
        return Err("the state's dynamic-mode motion is not finite or its attitude not a unit quaternion".into());
    }
    Ok(d)
}

/// The core's step watch in the dynamic mode's terms: times from the step's start `t`.
struct Watched<'a> {
    t: f64,
    watch: &'a mut dyn StepWatch,
}

impl Observer for Watched<'_> {
    fn locate_events(&self) -> bool {
        self.watch.early_return_allowed()
    }
    fn observes(&self) -> bool {
        self.watch.wants_intermediate()
    }
    fn reached(&mut self, tau: f64, event: bool) -> Option<f64> {
        self.watch.intermediate(self.t + tau, event).map(|stop| stop - self.t)
    }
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
    /// Version 5 adds the face tag to the header (a state of the FMI 2.0 face is refused by the FMI 3.0
    /// face's and the other way round); version 4 adds the dynamic mode's deck-edge latch, slip and rolling masks, gross-slide flag, booked
    /// slide and edge margin; version 3 adds the dynamic mode's motion to the memory (MODEL.md section 9); version 2: per-aircraft
    /// tables (value arrays of REAL_CAPACITY, INTEGER_CAPACITY and BOOLEAN_CAPACITY); version 1 held the
    /// default table's counts only. Older versions are refused with their number.
    const STATE_VERSION: u32 = 5;
    const MEMORY_BYTES: usize = MEMORY_BYTES;
    const LOG_CATEGORIES: crate::fmi::core::log::Categories = &variables::LOG_CATEGORIES;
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
        self.settings = binding::checked_settings(start);
        Ok(())
    }

    /// Checks the values set (the others were checked when they were set), then, when a parameter is among
    /// them, rebuilds the settings once.
    fn accept_set(&mut self, candidate: &Values, current: &Values, set: &[u32], log: &Logger) -> Result<(), String> {
        let kind = binding::check_set(candidate, set);
        if let Err(e) = kind {
            let v = binding::variable(e.field);
            let kept = match v.ty {
                VarType::Real => format!("{}", current.real[v.slot]),
                VarType::Integer => current.integer[v.slot].to_string(),
                VarType::Boolean => current.boolean[v.slot].to_string(),
                VarType::String => String::new(),
            };
            return Err(format!("{}; the previous value {kept} is kept", binding::describe_input(&e)));
        }
        let settings = (kind == Ok(binding::SetKind::Parameters)).then(|| binding::checked_settings(candidate));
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
        if let Some(s) = settings {
            self.settings = s;
        }
        Ok(())
    }

    /// A step checks nothing again: the settings were checked when a parameter was set, each input at its set
    /// (only the rates and accelerations `ship.differentiateAngles` derives are checked here).
    fn evaluate(&mut self, values: &mut Values, _end: f64, step: Option<f64>) -> Result<(), String> {
        let settings = self.settings.as_ref().map_err(binding::describe_input)?;
        let deck = binding::deck(values);
        let result: StepResult = match step {
            Some(h) => self.stepper.step_checked(settings, &deck, h),
            None => self.stepper.evaluate_checked(settings, &deck),
        }
        .map_err(|e| binding::describe_step(&e))?;
        binding::write_outputs(values, &result, &self.table.layout);
        Ok(())
    }

    /// The dynamic mode's located steps ([`crate::models::helideck::dynamic::events`]) when the importer
    /// allows an early return or watches the internal steps; the whole step otherwise (as
    /// [`FmiModel::evaluate`]), and always in the quasi-steady mode.
    fn evaluate_watched(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        watch: &mut dyn StepWatch,
    ) -> Result<f64, String> {
        if !watch.early_return_allowed() && !watch.wants_intermediate() {
            return self.evaluate(values, t + h, Some(h)).map(|()| h);
        }
        let settings = self.settings.as_ref().map_err(binding::describe_input)?;
        let deck = binding::deck(values);
        let mut obs = Watched { t, watch };
        let (result, ended) =
            self.stepper.step_watched(settings, &deck, t, h, &mut obs).map_err(|e| binding::describe_step(&e))?;
        binding::write_outputs(values, &result, &self.table.layout);
        Ok(ended.tau_s)
    }

    /// Status, slide and lift-off flags (outputs) and the broken lashings (memory): what an event changes.
    fn discrete_code(&self, values: &Values) -> u64 {
        event_code(
            binding::status(values),
            binding::slide_active(values),
            binding::liftoff_active(values),
            self.stepper.broken(),
        )
    }

    const RETURNS_EARLY: bool = true;

    fn event_code(values: &Values) -> i32 {
        binding::status(values)
    }

    fn event_text(end: f64, before: i32, after: i32) -> String {
        let name = |s: i32| Status::from_code(s).map_or("?", Status::name);
        format!("t = {end} s: status {} -> {}", name(before), name(after))
    }

    fn step_warning(end: f64, _before: i32, after: i32) -> Option<String> {
        // MODEL.md section 9: latched; the outputs hold from here and fmi2DoStep goes on answering fmi2OK
        if after == Status::OffDeck.code() {
            return Some(format!(
                "a wheel went past the deck's edge (deck.edgeMargin <= 0) during the step ending at t = {end} s (dynamic mode): the helicopter is off the deck; the outputs hold their last values from now on"
            ));
        }
        (after == Status::TippedOver.code()).then(|| {
            format!(
                "the helicopter tipped over during the step ending at t = {end} s (dynamic mode): the outputs hold their last values from now on"
            )
        })
    }

    fn check_initialization(&self, values: &Values) -> Result<(), String> {
        binding::sink_rate_without_dynamic(values).map_or(Ok(()), Err)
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
        self.settings = binding::checked_settings(values);
        Ok(())
    }
}

#[cfg(test)]
mod snapshot_tests {
    //! helideck's FMU states through the core's snapshot framing.
    use crate::fmi::core::instance::Core;
    use crate::fmi::core::snapshot::{Snapshot, serialized_size};
    use crate::models::helideck::fmu::table::Table;
    use crate::models::helideck::fmu::variables::Values;
    use crate::models::helideck::fmu::{Helideck, SERIALIZED_STATE_SIZE};
    use crate::models::helideck::{Aircraft, StepMemory};

    fn sample() -> Snapshot<Helideck> {
        let mut core = Core::start(Values::start());
        core.values.real[0] = 0.1234567890123;
        core.time = 12.5;
        core.last_step = Some((12.0, 0.5));
        let mut memory = StepMemory::default();
        memory.seed.slide = [Some(1929), None];
        memory.history.steps = 3;
        Snapshot::new(core, memory, 0xdead_beef)
    }

    fn model() -> Helideck {
        Helideck::new(Aircraft::sh2f(), Table::sh2f(), 0, "sh2f.toml".into())
    }

    #[test]
    fn serialized_state_round_trips_bit_for_bit() {
        let s = sample();
        let m = model();
        let bytes = s.serialize(&m.table.guid);
        assert_eq!(bytes.len(), SERIALIZED_STATE_SIZE);
        assert_eq!(serialized_size::<Helideck>(), SERIALIZED_STATE_SIZE);
        assert_eq!(Snapshot::deserialize(&bytes, &m).unwrap(), s);
    }

    #[test]
    fn truncated_padded_corrupted_and_foreign_bytes_are_refused() {
        let t = model();
        let bytes = sample().serialize(&t.table.guid);
        assert!(Snapshot::deserialize(&bytes[..bytes.len() - 1], &t).unwrap_err().contains("truncated"));
        let mut padded = bytes.clone();
        padded.push(0);
        assert!(Snapshot::deserialize(&padded, &t).is_err());
        let mut flipped = bytes.clone();
        flipped[60] ^= 0x10;
        assert!(Snapshot::deserialize(&flipped, &t).unwrap_err().contains("checksum"));
        let mut version = bytes.clone();
        version[8] = 9;
        assert!(Snapshot::deserialize(&version, &t).unwrap_err().contains("version"));
        let mut guid = bytes.clone();
        guid[12] = if guid[12] == b'0' { b'1' } else { b'0' };
        assert!(Snapshot::deserialize(&guid, &t).unwrap_err().contains("another FMU"));
        assert!(Snapshot::deserialize(b"not a state", &t).is_err());
        assert!(Snapshot::deserialize(&[], &t).is_err());
    }
}
