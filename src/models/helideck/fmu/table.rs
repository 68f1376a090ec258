//! The variable table of one aircraft: every FMU variable with its value reference, slot and text, built
//! at fmi2Instantiate (and by the tools) from the default table generated out of modelDescription.xml and
//! the aircraft file's gear and lashing names. It is the one table the instance, the model-description
//! writer ([`super::description`]), the FMU documentation and `helideck simulate`'s CSV read.
//!
//! The rule (docs/INTERFACE.md, "Variables of an aircraft file"):
//!
//! - Every variable that is not per gear or per lashing keeps its default name, value reference and slot.
//! - Gear `i` (file order) takes the place of the default's `i`-th gear (right, left, tail) for `i < 3`:
//!   its `gear.<name>.normalForce`, `.sideForce`, `.dragForce` and `.slipping` keep those value references
//!   (24-26, 27-29, 30-32 and 103, 113, 123). Gears `3..8` take the fixed block `100 + 10 i + k`
//!   (k = 0 normalForce, 1 sideForce, 2 dragForce, 3 slipping); the default's slipping references follow
//!   the same rule.
//! - Lashing `j` (file order) has `lashing.<name>.tension` at value reference `200 + j`.
//!
//! The GUID is a UUID-shaped FNV-1a 128 hash of a format salt and the aircraft file's bytes, so an FMU's
//! model description, binary and resources are checked against each other at instantiation.
//!
//! Built once per instance (a few kB): nothing here runs in a step.

use crate::models::helideck::{
    Aircraft, Code, Field, GearLayout, MAX_GEAR, MAX_LASHING, ModeKind, RotorState, STANDARD_GRAVITY, Tyre,
};

use super::variables::{
    BOOLEAN_CAPACITY, Causality, N_BOOLEAN, N_REAL, REAL_CAPACITY, VARIABLES, Value, Values, VarType, Variable, factor,
    lookup_in, vr, vr_index,
};

/// One row of an aircraft's table.
pub use crate::fmi::core::model::TableVariable;

/// The per-gear variables, in the order of their offsets `k` in a gear's value-reference block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GearField {
    NormalForce = 0,
    SideForce = 1,
    DragForce = 2,
    Slipping = 3,
}

impl GearField {
    pub const ALL: [GearField; 4] =
        [GearField::NormalForce, GearField::SideForce, GearField::DragForce, GearField::Slipping];

    /// The last part of the variable name: `gear.<name>.<suffix>`.
    pub fn suffix(self) -> &'static str {
        match self {
            GearField::NormalForce => "normalForce",
            GearField::SideForce => "sideForce",
            GearField::DragForce => "dragForce",
            GearField::Slipping => "slipping",
        }
    }

    fn from_suffix(s: &str) -> Option<GearField> {
        GearField::ALL.into_iter().find(|f| f.suffix() == s)
    }
}

/// How many gears the default table names (right, left, tail): gears past these take the fixed blocks.
pub const DEFAULT_GEARS: usize = 3;
/// Value reference of gear `i`'s block (i >= 3, and every gear's `slipping`): `GEAR_BLOCK_VR + GEAR_BLOCK_STRIDE i + k`.
pub const GEAR_BLOCK_VR: u32 = 100;
pub const GEAR_BLOCK_STRIDE: u32 = 10;
/// Value reference of lashing `j`'s tension: `LASHING_BLOCK_VR + j`.
pub const LASHING_BLOCK_VR: u32 = 200;

/// Value reference of gear `i`'s field by the fixed-block rule.
pub fn gear_block_vr(i: usize, field: GearField) -> u32 {
    GEAR_BLOCK_VR + GEAR_BLOCK_STRIDE * i as u32 + field as u32
}

/// Where a step's per-gear and per-lashing answers go in [`Values`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub gear_count: usize,
    /// Real slots of (normalForce, sideForce, dragForce), by gear.
    pub gear_force: [[usize; 3]; MAX_GEAR],
    /// Boolean slot of `slipping`, by gear.
    pub gear_slipping: [usize; MAX_GEAR],
    pub lashing_count: usize,
    /// Real slot of `tension`, by lashing.
    pub lashing_tension: [usize; MAX_LASHING],
}

/// The variables of one aircraft's FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The FMU's GUID (derived from the aircraft file's bytes, [`guid_for`]).
    pub guid: String,
    /// The model description's `modelName`: the aircraft's name up to its first comma ([`model_name`]).
    pub model_name: String,
    /// The model description's `description` attribute.
    pub description: String,
    pub aircraft_name: String,
    pub gear_names: Vec<String>,
    pub lashing_names: Vec<String>,
    /// Every variable, in ModelVariables order.
    pub variables: Vec<TableVariable>,
    pub layout: Layout,
    /// Position in `variables` of each value reference (`u16::MAX`: none).
    index: Vec<u16>,
    start: Values,
}

/// What a row of the default table is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    Base,
    Gear(usize, GearField),
    Lashing(usize),
}

/// The role of each default row: `gear.<name>.<field>` rows are numbered by the order in which their gear
/// names first appear, `lashing.<name>.tension` rows likewise.
fn default_roles() -> Vec<Role> {
    let mut gears: Vec<&str> = Vec::new();
    let mut lashings: Vec<&str> = Vec::new();
    VARIABLES
        .iter()
        .map(|v| {
            let parts: Vec<&str> = v.name.split('.').collect();
            match parts.as_slice() {
                ["gear", g, f] if GearField::from_suffix(f).is_some() => {
                    let i = gears.iter().position(|x| x == g).unwrap_or_else(|| {
                        gears.push(g);
                        gears.len() - 1
                    });
                    Role::Gear(i, GearField::from_suffix(f).expect("checked"))
                }
                ["lashing", l, "tension"] => {
                    let j = lashings.iter().position(|x| x == l).unwrap_or_else(|| {
                        lashings.push(l);
                        lashings.len() - 1
                    });
                    Role::Lashing(j)
                }
                _ => Role::Base,
            }
        })
        .collect()
}

/// The default table's gear names (right, left, tail) and lashing names, in order.
pub fn default_names() -> (Vec<&'static str>, Vec<&'static str>) {
    let roles = default_roles();
    let mut gears = Vec::new();
    let mut lashings = Vec::new();
    for (v, r) in VARIABLES.iter().zip(&roles) {
        let name = v.name.split('.').nth(1).unwrap_or_default();
        match r {
            Role::Gear(i, _) if *i == gears.len() => gears.push(name),
            Role::Lashing(j) if *j == lashings.len() => lashings.push(name),
            _ => {}
        }
    }
    (gears, lashings)
}

/// Salt of the GUID hash: changes when the table rule or the crate version changes.
const GUID_SALT: &str = concat!("helideck FMU ", env!("CARGO_PKG_VERSION"), ", variable table rule 1\n");

/// The GUID of the FMU for an aircraft file: FNV-1a 128 of [`GUID_SALT`] and the file's bytes, written as
/// a UUID (version 8, custom; RFC 4122 variant).
pub fn guid_for(file: &[u8]) -> String {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for &b in GUID_SALT.as_bytes().iter().chain(file) {
        h ^= u128::from(b);
        h = h.wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    h = (h & !(0xf << 76)) | (0x8 << 76);
    h = (h & !(0x3 << 62)) | (0x2 << 62);
    let x = format!("{h:032x}");
    format!("{}-{}-{}-{}-{}", &x[..8], &x[8..12], &x[12..16], &x[16..20], &x[20..])
}

/// The `modelName` of an aircraft's FMU: its name up to the first comma (`Kaman SH-2F Seasprite` of
/// `Kaman SH-2F Seasprite, 12,800 lb mission gross weight`); the modelIdentifier stays `helideck`.
pub fn model_name(aircraft_name: &str) -> String {
    aircraft_name.split(',').next().unwrap_or(aircraft_name).trim().to_string()
}

/// `12800.4` -> `12,800`.
fn grouped(x: f64) -> String {
    let digits = format!("{:.0}", x.abs());
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    if x < 0.0 { format!("-{out}") } else { out }
}

/// How a gear is named in descriptions.
fn gear_label(ac: &Aircraft, i: usize) -> String {
    match &ac.layout {
        GearLayout::ThreeWheel(_) => match i {
            0 => "right main wheel".into(),
            1 => "left main wheel".into(),
            _ => "tail wheel".into(),
        },
        GearLayout::Points(p) => format!("{} gear contact point ({} tyre)", p.points[i].name, p.points[i].tyre.name()),
    }
}

/// The tyre law of gear `i` (schema 1: the mains braked, the tail wheel locked in trail).
fn gear_tyre(ac: &Aircraft, i: usize) -> Tyre {
    match &ac.layout {
        GearLayout::ThreeWheel(_) => {
            if i == 2 {
                Tyre::Locked
            } else {
                Tyre::Braked
            }
        }
        GearLayout::Points(p) => p.points[i].tyre,
    }
}

fn gear_description(ac: &Aircraft, i: usize, field: GearField) -> String {
    let label = gear_label(ac, i);
    let schema1 = matches!(ac.layout, GearLayout::ThreeWheel(_));
    let tyre = gear_tyre(ac, i);
    match field {
        GearField::NormalForce => {
            format!(
                "Deck force on the helicopter at the {label}, normal to the deck (H z); positive = pushing up; >= 0"
            )
        }
        GearField::SideForce => {
            let note = match (tyre, schema1) {
                (Tyre::Braked, _) => "",
                (Tyre::Locked, true) => " (0 when castoring)",
                (Tyre::Locked, false) => " (0 when tailWheel.locked is false: the tyre castors)",
                (Tyre::Castoring, _) => " (0: the tyre castors)",
            };
            format!(
                "Tyre force on the helicopter at the {label} along the helicopter's y axis; positive = to port{note}"
            )
        }
        GearField::DragForce => {
            let note = match (tyre, schema1) {
                (Tyre::Braked, _) => "",
                (_, true) => " (0: the tail wheel rolls fore-aft)",
                (_, false) => " (0: the tyre rolls fore-aft)",
            };
            format!(
                "Tyre force on the helicopter at the {label} along the helicopter's x axis; positive = forward{note}"
            )
        }
        GearField::Slipping => format!(
            "The tyre at the {label} slips over the deck (quasi-steady mode: equal to slide.active, the slide criterion being lumped over the gear)"
        ),
    }
}

fn lashing_description(ac: &Aircraft, j: usize) -> String {
    let l = &ac.lashings[j];
    format!(
        "Tension in lashing {} (no. {} of the aircraft file), pulling the helicopter toward its deck point; >= 0: 0 when slack or when securing.lashed is false (pretension {} N, breaking load {} N)",
        l.name,
        j + 1,
        l.pretension_n,
        l.breaking_load_n
    )
}

/// A base row's aircraft-dependent start value and text (`None`: the default's stands).
fn base_override(ac: &Aircraft, v: &Variable, gears: &[String]) -> (Option<Value>, Option<f64>, Option<String>) {
    let lbf = |n: f64| n * factor::N_TO_LBF;
    if v.vr == vr::AIRCRAFT_MASS {
        let lim = ac.stability_limit().weight_n;
        let text = format!(
            "Gross mass, > 0; overrides the aircraft data file's (default: the file's weight, {} lbf / g = {:.2} kg). Must lie below the gear static stability limit, the weight at which W h reaches the gear roll or pitch stiffness (this aircraft's data: {} kg, {} lbf): refused at the set with fmi2Error naming the limit; from 25 % of it the FMU logs a warning (the small-rotation model loses accuracy)",
            grouped(lbf(ac.weight_n)),
            ac.mass_kg(),
            grouped(lim / STANDARD_GRAVITY),
            grouped(lbf(lim))
        );
        return (Some(Value::Real(ac.weight_n / STANDARD_GRAVITY)), v.max, Some(text));
    }
    if v.vr == vr::DECK_FRICTION_EFFICIENCY {
        let eta = ac.friction_efficiency;
        let range = Field::FrictionEfficiency.spec().expected();
        let text = format!(
            "Friction-utilisation factor eta, declared range {}: sliding starts at |F_xy| = eta mu N (start {eta}: the aircraft data file's value; 1 = plain Coulomb)",
            range.trim_start_matches("in ")
        );
        return (Some(Value::Real(eta)), v.max, Some(text));
    }
    if v.vr == vr::SLIDE_CRITERION {
        return (Some(Value::Integer(ac.slide_criterion.code())), v.max, None);
    }
    if v.vr == vr::ROTOR_THRUST {
        let max = v.max.unwrap_or(f64::INFINITY);
        let turning = RotorState::Turning;
        let text = format!(
            "Collective thrust along the rotor shaft (body z); positive = lifting; acts with {} = {} ({}) only. Declared range +-{max:e} N, {:.1} times this aircraft's weight ({} N); a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)",
            super::binding::variable(Field::RotorState).name,
            turning.code(),
            turning.name(),
            max / ac.weight_n,
            grouped(ac.weight_n)
        );
        return (v.start, v.max, Some(text));
    }
    if v.vr == vr::LIFTOFF_MARGIN {
        let text = format!(
            "Lift-off margin: smallest contact-point load over its level-deck load in the solution with all {} contact points ({}) held on the deck, clamped to [-1000, 1]: 1 on a level still deck, 0 at lift-off, negative beyond",
            gears.len(),
            gears.join(", ")
        );
        return (v.start, v.max, Some(text));
    }
    if v.vr == vr::DYNAMIC_STEP_SIZE {
        // a step this aircraft's gear can take (MODEL.md section 9): 0.002 s for the SH-2F
        return (Some(Value::Real(crate::models::helideck::default_step_s(ac))), v.max, None);
    }
    if v.vr == vr::LIFTOFF_WHEEL {
        let list: Vec<String> = gears.iter().enumerate().map(|(i, g)| format!("{} {g}", i + 1)).collect();
        let text = format!("The lifted wheel, by gear in file order: 0 none, {}", list.join(", "));
        return (v.start, Some(gears.len() as f64), Some(text));
    }
    if v.vr == vr::TAIL_WHEEL_LOCKED {
        if let GearLayout::Points(p) = &ac.layout {
            let locked: Vec<&str> =
                p.points.iter().filter(|c| c.tyre == Tyre::Locked).map(|c| c.name.as_str()).collect();
            let which = if locked.is_empty() { "none in this file".to_string() } else { locked.join(", ") };
            let text = format!(
                "true: the gear points whose tyre the aircraft file marks locked ({which}) are locked in trail (carry side force); false: they castor (carry no side force)"
            );
            return (v.start, v.max, Some(text));
        }
    }
    (v.start, v.max, None)
}

impl Table {
    /// The table of the built-in SH-2F (the default FMU's).
    pub fn sh2f() -> Table {
        Table::new(&Aircraft::sh2f(), crate::models::helideck::SH2F_TOML.as_bytes())
    }

    /// The table of `ac`, read from the aircraft file `file` (its bytes give the GUID).
    pub fn new(ac: &Aircraft, file: &[u8]) -> Table {
        let roles = default_roles();
        let gear_names: Vec<String> = ac.gear_names().iter().map(|s| s.to_string()).collect();
        let lashing_names: Vec<String> = ac.lashing_names().iter().map(|s| s.to_string()).collect();
        let (default_gears, default_lashings) = default_names();
        assert!(gear_names.len() <= MAX_GEAR && lashing_names.len() <= MAX_LASHING, "the model limits them");
        let default_row = |role: Role| VARIABLES.iter().zip(&roles).find(|(_, r)| **r == role).map(|(v, _)| v);
        let mut layout = Layout {
            gear_count: gear_names.len(),
            gear_force: [[0; 3]; MAX_GEAR],
            gear_slipping: [0; MAX_GEAR],
            lashing_count: lashing_names.len(),
            lashing_tension: [0; MAX_LASHING],
        };
        // Slots past the default's, for the gears and lashings it does not have.
        let (mut next_real, mut next_bool) = (N_REAL, N_BOOLEAN);
        let mut variables = Vec::with_capacity(VARIABLES.len() + 4 * MAX_GEAR + MAX_LASHING);
        for (v, role) in VARIABLES.iter().zip(&roles) {
            match *role {
                Role::Base => {
                    let mut row = v.owned();
                    let (start, max, text) = base_override(ac, v, &gear_names);
                    row.start = start;
                    row.max = max;
                    if let Some(t) = text {
                        row.description = t;
                    }
                    variables.push(row);
                }
                Role::Gear(0, field) => {
                    for (i, name) in gear_names.iter().enumerate() {
                        let here = (i < default_gears.len()).then(|| default_row(Role::Gear(i, field))).flatten();
                        let mut row = v.owned();
                        row.name = format!("gear.{name}.{}", field.suffix());
                        row.description = gear_description(ac, i, field);
                        match here {
                            Some(d) => {
                                row.vr = d.vr;
                                row.slot = d.slot;
                            }
                            None => {
                                row.vr = gear_block_vr(i, field);
                                let next = if v.ty == VarType::Boolean { &mut next_bool } else { &mut next_real };
                                row.slot = *next;
                                *next += 1;
                            }
                        }
                        match field {
                            GearField::Slipping => layout.gear_slipping[i] = row.slot,
                            f => layout.gear_force[i][f as usize] = row.slot,
                        }
                        variables.push(row);
                    }
                }
                Role::Lashing(0) => {
                    for (j, name) in lashing_names.iter().enumerate() {
                        let mut row = v.owned();
                        row.name = format!("lashing.{name}.tension");
                        row.description = lashing_description(ac, j);
                        row.vr = LASHING_BLOCK_VR + j as u32;
                        row.slot = match (j < default_lashings.len()).then(|| default_row(Role::Lashing(j))).flatten() {
                            Some(d) => d.slot,
                            None => {
                                next_real += 1;
                                next_real - 1
                            }
                        };
                        layout.lashing_tension[j] = row.slot;
                        variables.push(row);
                    }
                }
                Role::Gear(..) | Role::Lashing(_) => {}
            }
        }
        assert!(next_real <= REAL_CAPACITY && next_bool <= BOOLEAN_CAPACITY, "Values holds every aircraft's slots");
        let index = vr_index(&variables);
        let mut start = Values::start();
        for v in &variables {
            match v.start {
                Some(Value::Real(x)) => start.real[v.slot] = x,
                Some(Value::Integer(x)) => start.integer[v.slot] = x,
                Some(Value::Boolean(x)) => start.boolean[v.slot] = x,
                _ => {}
            }
        }
        let n = gear_names.len();
        let (quasi, dynamic) = (ModeKind::QuasiSteady, ModeKind::Dynamic);
        let description = format!(
            "Helicopter on {n} linear-spring landing-gear contact points ({}) on a rolling, pitching, accelerating ship deck in a steady wind, optionally lashed; {} ({mode} = {}: the equilibrium for each step's inputs) or {} ({mode} = {}: its 6-DOF motion over the deck through time): wheel loads, attitude on the gear, slide and wheel-lift-off flags, margins and limit roll angles, lashing tensions. Aircraft: {}",
            gear_names.join(", "),
            quasi.name(),
            quasi.code(),
            dynamic.name(),
            dynamic.code(),
            ac.name,
            mode = super::binding::variable(Field::ModelMode).name,
        );
        Table {
            guid: guid_for(file),
            model_name: model_name(&ac.name),
            description,
            aircraft_name: ac.name.clone(),
            gear_names,
            lashing_names,
            variables,
            layout,
            index,
            start,
        }
    }

    /// The variable with this value reference.
    pub fn lookup(&self, vr: u32) -> Option<&TableVariable> {
        lookup_in(&self.variables, &self.index, vr)
    }

    /// The variable with this name.
    pub fn by_name(&self, name: &str) -> Option<&TableVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Every variable's start value (outputs zero until computed).
    pub fn start_values(&self) -> Values {
        self.start
    }

    /// The variables of one causality, in ModelVariables order.
    pub fn with_causality(&self, c: Causality) -> impl Iterator<Item = &TableVariable> {
        self.variables.iter().filter(move |v| v.causality == c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sh2f_table_is_the_generated_default_row_for_row() {
        let t = Table::sh2f();
        assert_eq!(t.variables.len(), VARIABLES.len());
        for (a, b) in t.variables.iter().zip(VARIABLES.iter()) {
            assert_eq!(a, &b.owned(), "{}", b.name);
        }
        assert_eq!(t.guid, super::super::variables::GUID, "the committed GUID is the hash of sh2f.toml");
        assert_eq!(t.start_values(), Values::start());
        let (gears, lashings) = default_names();
        assert_eq!(gears, Aircraft::sh2f().gear_names());
        assert_eq!(lashings, Aircraft::sh2f().lashing_names());
    }

    #[test]
    fn guids_are_uuids_that_follow_the_file_bytes() {
        let a = guid_for(b"a");
        assert_eq!(a.len(), 36);
        assert_eq!(a, guid_for(b"a"));
        assert_ne!(a, guid_for(b"b"));
        assert_eq!(&a[14..15], "8");
    }

    #[test]
    fn grouped_thousands() {
        assert_eq!(grouped(12800.4), "12,800");
        assert_eq!(grouped(999.0), "999");
        assert_eq!(grouped(1234567.0), "1,234,567");
    }
}
