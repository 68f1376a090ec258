//! Where the FMU's variables meet the model's API: copies values between the variable table's slots
//! and the model's `StepSettings` / `DeckState` / `StepResult`, and names the model's typed fields
//! with the FMU's variable names. No physics here: every number comes from or goes to the model
//! unchanged (SI both sides). The tools use the same mapping, so `helideck simulate` writes exactly
//! what the FMU reports.

use crate::models::helideck::{
    CheckedSettings, Code, Config, DeckEdges, DeckState, DynamicError, DynamicParams, Field, InputError, Kind,
    ModeKind, SPECS, StepError, StepOutputs, StepResult, StepSettings,
};

use super::table::Layout;
use super::variables::{Causality, N_VARIABLES, VARIABLES, VR_INDEX, Values, VarType, Variable, slot};

/// Bytes equal (`str` equality in a constant).
const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Position in [`VARIABLES`] of the variable named `name`; a declared name modelDescription.xml lacks stops
/// the build.
const fn position(name: &str) -> usize {
    let mut j = 0;
    while j < N_VARIABLES && !same(VARIABLES[j].name, name) {
        j += 1;
    }
    assert!(j < N_VARIABLES, "a declared field's variable is not in modelDescription.xml");
    j
}

/// Position in [`VARIABLES`] of each field's variable, by [`Field::ALL`] order: the declaration's names
/// resolved when the crate is compiled.
static VARIABLE_OF: [u16; SPECS.len()] = {
    let mut out = [0; SPECS.len()];
    let mut i = 0;
    while i < SPECS.len() {
        out[i] = position(SPECS[i].variable) as u16;
        i += 1;
    }
    out
};

/// What a set of one value reference checks (made from the declaration when the crate is compiled, so that
/// a set looks up one entry per value): the field it sets (`u8::MAX`: none, an output), whether a parameter,
/// and for a Real its slot and declared range.
#[derive(Clone, Copy)]
struct AtVr {
    field: u8,
    parameter: bool,
    real: bool,
    min_open: bool,
    slot: u16,
    min: f64,
    max: f64,
}

static AT_VR: [AtVr; VR_INDEX.len()] = {
    let none = AtVr { field: u8::MAX, parameter: false, real: false, min_open: false, slot: 0, min: 0.0, max: 0.0 };
    assert!(SPECS.len() < u8::MAX as usize, "a field's index fits a u8");
    let mut out = [none; VR_INDEX.len()];
    let mut i = 0;
    while i < SPECS.len() {
        let var = &VARIABLES[position(SPECS[i].variable)];
        let mut at = AtVr { field: i as u8, parameter: matches!(var.causality, Causality::Parameter), ..none };
        if let Kind::Real(r) = SPECS[i].kind {
            at.real = true;
            at.min_open = r.min_open;
            at.slot = var.slot as u16;
            at.min = r.min;
            at.max = r.max;
        }
        out[var.vr as usize] = at;
        i += 1;
    }
    out
};

impl AtVr {
    /// The value set is one its field takes.
    fn admits(&self, v: &Values) -> bool {
        if !self.real {
            let field = Field::ALL[usize::from(self.field)];
            return field.spec().admits(value(v, field));
        }
        let x = v.real[usize::from(self.slot)];
        let above = if self.min_open { x > self.min } else { x >= self.min };
        above && x <= self.max && x.is_finite()
    }
}

/// The FMU variable that carries a model field (the default table's: inputs and parameters keep their
/// value reference and slot in every aircraft's table).
pub fn variable(field: Field) -> &'static Variable {
    let all: &'static [Variable; N_VARIABLES] = &VARIABLES;
    &all[usize::from(VARIABLE_OF[field as usize])]
}

/// The field that a value reference sets (`None` for an output or no variable).
pub fn field_of(vr: u32) -> Option<Field> {
    let at = AT_VR.get(usize::try_from(vr).ok()?)?;
    Field::ALL.get(usize::from(at.field)).copied()
}

fn slot_of(field: Field) -> usize {
    variable(field).slot
}

/// An input error in the FMU's words: `name = value is refused: expected ...`.
pub fn describe_input(e: &InputError) -> String {
    format!("{} = {} is refused: expected {}", variable(e.field).name, e.value, e.expected())
}

/// A step refusal in the FMU's words.
pub fn describe_step(e: &StepError) -> String {
    match e {
        StepError::Input(e) => describe_input(e),
        StepError::Derived { error, h_prev_s } => format!(
            "{}: the derived {} (previous step h = {h_prev_s} s is too short for these angle changes)",
            variable(Field::DifferentiateAngles).name,
            describe_input(error)
        ),
        StepError::Dynamic(d @ DynamicError::Unstable { step_s, .. }) => {
            format!("{} = {step_s} is refused: {d}", variable(Field::DynamicStepSize).name)
        }
        StepError::Dynamic(d) => {
            let dynamic = ModeKind::Dynamic;
            format!("{} = {} ({}): {d}", variable(Field::ModelMode).name, dynamic.code(), dynamic.name())
        }
    }
}

/// A field's value as its declaration checks it (a code or a flag as its `f64`).
fn value(v: &Values, field: Field) -> f64 {
    let var = variable(field);
    match var.ty {
        VarType::Real => v.real[var.slot],
        VarType::Integer => f64::from(v.integer[var.slot]),
        VarType::Boolean => f64::from(u8::from(v.boolean[var.slot])),
        VarType::String => f64::NAN,
    }
}

/// An Integer parameter's code as the model's value, or its refusal naming the field.
fn code<C: Code>(v: &Values, field: Field) -> Result<C, InputError> {
    let code = v.integer[slot_of(field)];
    C::from_code(code).ok_or(InputError { field, value: f64::from(code) })
}

fn flag(v: &Values, field: Field) -> bool {
    v.boolean[slot_of(field)]
}

/// The parameters as a model configuration, validated.
pub fn config(v: &Values) -> Result<Config, InputError> {
    let mut cfg = Config {
        rotor: code(v, Field::RotorState)?,
        slide_criterion: Some(code(v, Field::SlideCriterion)?),
        tail_wheel_locked: flag(v, Field::TailWheelLocked),
        lashed: flag(v, Field::Lashed),
        ..Config::reference(0.0)
    };
    for f in Config::FIELDS {
        *cfg.get_mut(f).expect("a declared configuration field") = v.real[slot_of(f)];
    }
    cfg.validate()?;
    Ok(cfg)
}

/// The model mode with the dynamic mode's parameters (validated in either mode).
pub fn mode(v: &Values) -> Result<crate::models::helideck::Mode, InputError> {
    let mut params = DynamicParams::default();
    for f in DynamicParams::FIELDS {
        *params.get_mut(f).expect("a declared dynamic-mode field") = v.real[slot_of(f)];
    }
    let mode = code::<ModeKind>(v, Field::ModelMode)?.with(params);
    params.validate()?;
    Ok(mode)
}

/// The landing spot's distances to the deck's edges, validated.
pub fn edges(v: &Values) -> Result<DeckEdges, InputError> {
    let mut e = DeckEdges::FRIGATE;
    for f in DeckEdges::FIELDS {
        *e.get_mut(f).expect("a declared deck-edge field") = v.real[slot_of(f)];
    }
    e.validate()?;
    Ok(e)
}

/// Every setting a step reads, validated.
pub fn settings(v: &Values) -> Result<StepSettings, InputError> {
    Ok(StepSettings {
        config: config(v)?,
        differentiate_angles: flag(v, Field::DifferentiateAngles),
        limits: flag(v, Field::OutputLimits),
        mode: mode(v)?,
        edges: edges(v)?,
    })
}

/// [`settings`] as the checked settings a step takes without checking them again.
pub fn checked_settings(v: &Values) -> Result<CheckedSettings, InputError> {
    settings(v)?.checked()
}

/// `landing.sinkRate` > 0 with `model.mode` = 1: a touchdown asked of the quasi-steady mode, which has no
/// motion (refused at fmi2ExitInitializationMode, the parameters being settable in any order before it).
pub fn sink_rate_without_dynamic(v: &Values) -> Option<String> {
    let (mode, sink) = (v.integer[slot_of(Field::ModelMode)], v.real[slot_of(Field::SinkRate)]);
    let (quasi, dynamic) = (ModeKind::QuasiSteady, ModeKind::Dynamic);
    (mode == quasi.code() && sink != 0.0).then(|| {
        let (mode_name, sink_name) = (variable(Field::ModelMode).name, variable(Field::SinkRate).name);
        format!(
            "{sink_name} = {sink} is refused with {mode_name} = {} ({}): a touchdown needs the dynamic mode; set {mode_name} = {} or {sink_name} = 0",
            quasi.code(),
            quasi.name(),
            dynamic.code()
        )
    })
}

/// The inputs as a deck state (not validated here: each was checked at its set, see [`check_set`]).
pub fn deck(v: &Values) -> DeckState {
    let mut d = DeckState::default();
    for f in DeckState::FIELDS {
        *d.get_mut(f).expect("a declared deck field") = v.real[slot_of(f)];
    }
    d
}

/// Writes a deck state into the input slots (the inverse of [`deck`]).
pub fn write_deck(v: &mut Values, d: &DeckState) {
    for f in DeckState::FIELDS {
        v.real[slot_of(f)] = d.get(f).expect("a declared deck field");
    }
}

pub fn mass_kg(v: &Values) -> f64 {
    v.real[slot_of(Field::Mass)]
}

/// Every input and parameter in range (the aircraft mass included): the first refused in the
/// declaration's order.
pub fn validate(v: &Values) -> Result<(), InputError> {
    for field in Field::ALL {
        field.spec().check(value(v, field))?;
    }
    Ok(())
}

/// The values an fmi2Set* set (value references `set`, new values in `v`), each against its declaration:
/// whether a parameter is among them, or the first refused in the declaration's order, as [`validate`] of
/// the whole would find it when every other value is in range (which every set, reset and restore keeps).
pub fn check_set(v: &Values, set: &[u32]) -> Result<SetKind, InputError> {
    let mut parameter = false;
    let mut refused: Option<u8> = None;
    for at in set.iter().filter_map(|vr| AT_VR.get(usize::try_from(*vr).ok()?)) {
        if at.field == u8::MAX {
            continue;
        }
        parameter |= at.parameter;
        if !at.admits(v) && refused.is_none_or(|f| at.field < f) {
            refused = Some(at.field);
        }
    }
    match refused {
        Some(f) => {
            let field = Field::ALL[usize::from(f)];
            Err(InputError { field, value: value(v, field) })
        }
        None if parameter => Ok(SetKind::Parameters),
        None => Ok(SetKind::Inputs),
    }
}

/// What an accepted set set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetKind {
    /// Inputs only: the settings stand.
    Inputs,
    /// A parameter among them: the settings are rebuilt.
    Parameters,
}

/// Writes one step's answer into the output slots; `layout` places the aircraft's per-gear and per-lashing
/// outputs (its [`super::table::Table`]'s). In the dynamic mode the motion's values replace the quasi-steady
/// ones; `limit.*` stay the quasi-steady limit angles of the inputs (INTERFACE.md "Dynamic mode").
pub fn write_outputs(v: &mut Values, result: &StepResult, layout: &Layout) {
    write_step_outputs(v, &result.outputs(), layout);
    let limits = result.limits.as_ref();
    let (slide_roll, liftoff_roll) = limits.map_or((0.0, 0.0), |l| (l.slide_roll_rad, l.liftoff_roll_rad));
    v.real[slot::LIMIT_SLIDE_ROLL] = slide_roll;
    v.real[slot::LIMIT_LIFTOFF_ROLL] = liftoff_roll;
    v.boolean[slot::LIMIT_VALID] = limits.is_some();
}

/// Writes a step's outputs into their slots.
fn write_step_outputs(v: &mut Values, out: &StepOutputs, layout: &Layout) {
    let r = &mut v.real;
    // Every gear and lashing of the table is written: one the model does not report (a lashing not in
    // force) reads 0, never a stale value.
    for (i, slots) in layout.gear_force[..layout.gear_count].iter().enumerate() {
        let f = out.gear_force_n.get(i).copied().unwrap_or_default();
        r[slots[0]] = f.z;
        r[slots[1]] = f.y;
        r[slots[2]] = f.x;
    }
    for (j, s) in layout.lashing_tension[..layout.lashing_count].iter().enumerate() {
        r[*s] = out.tension_n.get(j).copied().unwrap_or(0.0);
    }
    r[slot::SECURING_MARGIN] = out.securing_margin;
    r[slot::HELO_ROLL] = out.attitude_rad.x;
    r[slot::HELO_PITCH] = out.attitude_rad.y;
    r[slot::HELO_YAW] = out.attitude_rad.z;
    r[slot::HELO_X] = out.displacement_m.x;
    r[slot::HELO_Y] = out.displacement_m.y;
    r[slot::HELO_Z] = out.displacement_m.z;
    r[slot::HELO_VX] = out.velocity_mps.x;
    r[slot::HELO_VY] = out.velocity_mps.y;
    r[slot::HELO_VZ] = out.velocity_mps.z;
    r[slot::SLIDE_DISTANCE] = out.slide_distance_m;
    r[slot::DECK_EDGE_MARGIN] = out.edge_margin_m;
    r[slot::SLIDE_MARGIN] = out.slide_margin;
    r[slot::LIFTOFF_MARGIN] = out.liftoff_margin;
    let b = &mut v.boolean;
    b[slot::SLIDE_ACTIVE] = out.slide_active;
    b[slot::LIFTOFF_ACTIVE] = out.liftoff_active;
    for (i, s) in layout.gear_slipping[..layout.gear_count].iter().enumerate() {
        b[*s] = out.slipping & (1 << i) != 0;
    }
    let i = &mut v.integer;
    i[slot::LIFTOFF_WHEEL] = out.liftoff_wheel.map_or(0, |w| w as i32 + 1);
    i[slot::STATUS] = out.status.code();
}

/// The slide.active output.
pub fn slide_active(v: &Values) -> bool {
    v.boolean[slot::SLIDE_ACTIVE]
}

/// The liftoff.active output.
pub fn liftoff_active(v: &Values) -> bool {
    v.boolean[slot::LIFTOFF_ACTIVE]
}

/// The status output (0 secure .. 5 off the deck).
pub fn status(v: &Values) -> i32 {
    v.integer[slot::STATUS]
}
