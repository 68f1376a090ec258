//! Aircraft data: the human-editable TOML file (every number with unit and origin), its validation,
//! and the solver-ready [`Aircraft`] built from it (MODEL.md sections 3, 4 and 6).
//!
//! The model room does no I/O: callers read the file and pass its text to [`Aircraft::from_toml_str`].

use nalgebra::{Matrix3, Vector2, Vector3};
use serde::Deserialize;
use std::fmt;

use super::aero::{AeroTable, TableFrame, TurningRotor};
use super::conditions::Config;
use super::frames::STANDARD_GRAVITY;
pub use super::gear::{Gear, GearSet, LashSet, Lashing, MAX_GEAR, MAX_LASHING, Tyre};
use super::slide::SlideCriterion;

/// The built-in Kaman SH-2F data file; also shipped in the FMU's `resources/`.
pub const SH2F_TOML: &str = include_str!("data/sh2f.toml");

/// The Sikorsky SH-60B Seahawk data file (schema 2, tail-wheel layout; docs/AIRCRAFT.md).
pub const SH60B_TOML: &str = include_str!("data/sh60b.toml");

/// The NH90 NFH data file (schema 2, nose-wheel tricycle; docs/AIRCRAFT.md).
pub const NH90_TOML: &str = include_str!("data/nh90.toml");

/// The shipped aircraft files by short name (`--aircraft` also takes a path).
pub const SHIPPED: [(&str, &str); 3] = [("sh2f", SH2F_TOML), ("sh60b", SH60B_TOML), ("nh90", NH90_TOML)];

/// File name of the aircraft data inside the FMU's resources folder.
pub const RESOURCE_FILE_NAME: &str = "sh2f.toml";

/// A refused data file: which field, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct DataError {
    /// Dotted path of the field in the file (`gear.main.kz`), or `file` for a syntax error.
    pub field: String,
    pub message: String,
}

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "aircraft data field `{}`: {}", self.field, self.message)
    }
}

impl std::error::Error for DataError {}

fn err(field: &str, message: impl Into<String>) -> DataError {
    DataError { field: field.to_string(), message: message.into() }
}

// ---------------------------------------------------------------------------------------------
// The file as written (serde), before validation.

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Quantity<T> {
    value: T,
    unit: String,
    #[allow(dead_code)]
    origin: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileMass {
    weight: Quantity<f64>,
    inertia_roll: Quantity<f64>,
    inertia_pitch: Quantity<f64>,
    inertia_yaw: Quantity<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGeometry {
    half_track: Quantity<f64>,
    wheelbase: Quantity<f64>,
    main_gear_ahead_of_cg: Quantity<f64>,
    cg_height: Quantity<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGearUnit {
    kx: Quantity<f64>,
    ky: Quantity<f64>,
    kz: Quantity<f64>,
    /// (cx, cy, cz), the dynamic mode's tyre and oleo damping (optional: [`default_damping`] otherwise).
    damping: Option<Quantity<[f64; 3]>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGear {
    main: FileGearUnit,
    tail: FileGearUnit,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileFriction {
    efficiency: Quantity<f64>,
    /// `"lumped"` or `"tyres"` (MODEL.md section 10, "Slide per tyre"); absent: schema 1 lumped, schema 2
    /// tyres.
    slide_criterion: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileAir {
    density: Quantity<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileTable {
    #[allow(dead_code)]
    origin: String,
    /// `deg` or `rad`: unit of the first column of each row.
    azimuth_unit: String,
    /// Each row: azimuth, force (3, m^2), moment (3, m^3), force per rad of disc angle of attack (3),
    /// moment per rad (3): 13 numbers.
    rows: Vec<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileFuselage {
    side_area: Quantity<f64>,
    drag_area: Quantity<f64>,
    height: Quantity<f64>,
    table: Option<FileTable>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileTurning {
    lift_per_upflow: Quantity<f64>,
    x: Quantity<f64>,
    z: Quantity<f64>,
    force_per_alpha: Quantity<[f64; 3]>,
    moment_per_alpha: Quantity<[f64; 3]>,
    force_per_pitch_rate: Quantity<[f64; 3]>,
    moment_per_pitch_rate: Quantity<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileTabulated {
    table: FileTable,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileRotor {
    diameter: Quantity<f64>,
    blades: Quantity<f64>,
    turning: FileTurning,
    stopped: FileTabulated,
    folded: FileTabulated,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileContact {
    name: String,
    position: Quantity<[f64; 3]>,
    stiffness: Quantity<[f64; 3]>,
    damping: Option<Quantity<[f64; 3]>>,
    tyre: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileLashing {
    name: String,
    aircraft_point: Quantity<[f64; 3]>,
    deck_point: Quantity<[f64; 3]>,
    /// `"aircraft"` (default) or `"deck"`: the axes `deck_point` is given in ([`DeckPointAxes`]).
    deck_point_axes: Option<String>,
    stiffness: Quantity<f64>,
    pretension: Quantity<f64>,
    breaking_load: Quantity<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct AircraftFile {
    name: String,
    schema: u32,
    mass: FileMass,
    geometry: Option<FileGeometry>,
    /// Schema 1: `[gear.main]` and `[gear.tail]` ([`FileGear`]); schema 2: `[[gear]]` points ([`FileContact`]).
    gear: toml::Value,
    #[serde(default)]
    lashing: Vec<FileLashing>,
    friction: FileFriction,
    air: FileAir,
    fuselage: FileFuselage,
    rotor: FileRotor,
}

fn scalar(q: &Quantity<f64>, field: &str, unit: &str) -> Result<f64, DataError> {
    if q.unit != unit {
        return Err(err(field, format!("unit is \"{}\", expected \"{unit}\"", q.unit)));
    }
    if !q.value.is_finite() {
        return Err(err(field, format!("value {} is not finite", q.value)));
    }
    Ok(q.value)
}

fn positive(q: &Quantity<f64>, field: &str, unit: &str) -> Result<f64, DataError> {
    let v = scalar(q, field, unit)?;
    if v <= 0.0 {
        return Err(err(field, format!("value {v} must be > 0")));
    }
    Ok(v)
}

fn non_negative(q: &Quantity<f64>, field: &str, unit: &str) -> Result<f64, DataError> {
    let v = scalar(q, field, unit)?;
    if v < 0.0 {
        return Err(err(field, format!("value {v} must be >= 0 (a negative stiffness is not physical)")));
    }
    Ok(v)
}

fn vector(q: &Quantity<[f64; 3]>, field: &str, unit: &str) -> Result<Vector3<f64>, DataError> {
    if q.unit != unit {
        return Err(err(field, format!("unit is \"{}\", expected \"{unit}\"", q.unit)));
    }
    if q.value.iter().any(|v| !v.is_finite()) {
        return Err(err(field, "a component is not finite"));
    }
    Ok(Vector3::from(q.value))
}

fn table(t: &FileTable, field: &str, frame: TableFrame) -> Result<AeroTable, DataError> {
    let scale = match t.azimuth_unit.as_str() {
        "deg" => std::f64::consts::PI / 180.0,
        "rad" => 1.0,
        other => {
            return Err(err(&format!("{field}.azimuth_unit"), format!("\"{other}\" is neither \"deg\" nor \"rad\"")));
        }
    };
    let mut rows = Vec::with_capacity(t.rows.len());
    for (i, row) in t.rows.iter().enumerate() {
        if row.len() != 13 {
            return Err(err(&format!("{field}.rows[{i}]"), format!("has {} numbers, expected 13", row.len())));
        }
        if row.iter().any(|v| !v.is_finite()) {
            return Err(err(&format!("{field}.rows[{i}]"), "holds a non-finite number"));
        }
        let mut values = [0.0; 12];
        values.copy_from_slice(&row[1..]);
        rows.push((row[0] * scale, values));
    }
    AeroTable::new(rows, frame).map_err(|m| err(&format!("{field}.rows"), m))
}

// ---------------------------------------------------------------------------------------------
// The solver-ready aircraft.

/// The wheels of a schema-1 (three-wheel) layout: the index of each in every per-gear array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Wheel {
    Right = 0,
    Left = 1,
    Tail = 2,
}

impl Wheel {
    pub const ALL: [Wheel; 3] = [Wheel::Right, Wheel::Left, Wheel::Tail];

    /// The FMU's `liftoff.wheel` code: 1 right, 2 left, 3 tail.
    pub fn code(self) -> i32 {
        self as i32 + 1
    }

    pub fn name(self) -> &'static str {
        match self {
            Wheel::Right => "right",
            Wheel::Left => "left",
            Wheel::Tail => "tail",
        }
    }
}

/// Schema 1's three wheels from four numbers (MODEL.md section 4): right `(a, -t, -h)`, left `(a, +t, -h)`,
/// tail `(-b, 0, -h)`, `b = wb - a`, preloads by the lever rule.
#[derive(Debug, Clone, PartialEq)]
pub struct ThreeWheel {
    pub half_track_m: f64,
    pub wheelbase_m: f64,
    /// `a`: main gear ahead of the c.g.
    pub main_ahead_m: f64,
    /// `h`: c.g. above the deck, gear loaded.
    pub cg_height_m: f64,
    pub main_stiffness_npm: Vector3<f64>,
    /// Tail gear stiffness with the wheel locked; castoring zeroes kx and ky.
    pub tail_stiffness_npm: Vector3<f64>,
    /// (cx, cy, cz) of each main gear and of the tail gear when the file gives them (dynamic mode;
    /// [`default_damping`] otherwise).
    pub main_damping_nspm: Option<Vector3<f64>>,
    pub tail_damping_nspm: Option<Vector3<f64>>,
}

impl ThreeWheel {
    /// `b = wb - a`: tail gear behind the c.g.
    pub fn tail_behind_m(&self) -> f64 {
        self.wheelbase_m - self.main_ahead_m
    }
}

/// One contact point of a schema-2 file (MODEL.md section 10), body axes about the c.g. in the level static
/// state.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPoint {
    pub name: String,
    pub point_m: Vector3<f64>,
    /// (kx, ky, kz) as the file gives them, before the tyre law.
    pub stiffness_npm: Vector3<f64>,
    /// (cx, cy, cz), N/(m/s): the dynamic mode's tyre and oleo damping, when the file gives it
    /// ([`default_damping`] otherwise).
    pub damping_nspm: Option<Vector3<f64>>,
    pub tyre: Tyre,
}

/// A schema-2 layout: the points and each one's level-deck share of the weight.
#[derive(Debug, Clone, PartialEq)]
pub struct PointLayout {
    pub points: Vec<ContactPoint>,
    /// `F0_i / W` from [`super::gear::static_preloads`].
    pub shares: [f64; MAX_GEAR],
    /// c.g. above the deck plane of the contact points.
    pub cg_height_m: f64,
}

/// How the gear is described.
#[derive(Debug, Clone, PartialEq)]
pub enum GearLayout {
    ThreeWheel(ThreeWheel),
    Points(PointLayout),
}

/// The axes a lashing's deck point is given in (MODEL.md section 10, `deck_point_axes` of the file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DeckPointAxes {
    /// The helicopter's axes at its parking heading (the default): the crew lashes to the deck rings
    /// nearest the aircraft as it stands, so the lashing's geometry relative to the aircraft is the same at
    /// every `aircraft.heading`.
    Aircraft,
    /// The deck's axes: the ring stays where it is on the deck when the heading changes.
    Deck,
}

impl DeckPointAxes {
    pub fn parse(s: &str) -> Option<DeckPointAxes> {
        match s {
            "aircraft" => Some(DeckPointAxes::Aircraft),
            "deck" => Some(DeckPointAxes::Deck),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            DeckPointAxes::Aircraft => "aircraft",
            DeckPointAxes::Deck => "deck",
        }
    }
}

/// One lashing as the file gives it (MODEL.md section 10).
#[derive(Debug, Clone, PartialEq)]
pub struct LashingPoint {
    pub name: String,
    /// Body axes from the c.g.
    pub aircraft_point_m: Vector3<f64>,
    /// From the deck point below the c.g. in the level static state, in the axes `deck_point_axes` says:
    /// the helicopter's at its parking heading (x forward, y to port, z up) or the deck's.
    pub deck_point_m: Vector3<f64>,
    pub deck_point_axes: DeckPointAxes,
    pub stiffness_npm: f64,
    pub pretension_n: f64,
    pub breaking_load_n: f64,
}

/// The rotation the gear loses first as the weight grows (see [`Aircraft::stability_limit`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StabilityAxis {
    Roll,
    Pitch,
    Yaw,
}

impl StabilityAxis {
    pub fn name(self) -> &'static str {
        match self {
            StabilityAxis::Roll => "roll",
            StabilityAxis::Pitch => "pitch",
            StabilityAxis::Yaw => "yaw",
        }
    }
}

/// The gear's static stability limit: the weight at which `W h` reaches the gear's roll or pitch
/// stiffness, so that the 6x6 system `K + G(W)` of MODEL.md section 4 (level deck, calm) stops being
/// positive definite. At and above it no equilibrium exists and the answers would be nonsense.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityLimit {
    pub weight_n: f64,
    pub axis: StabilityAxis,
    /// Locked or castoring tail wheel, whichever gives the lower limit.
    pub tail_wheel_locked: bool,
}

/// Fraction of the stability weight from which helideck warns (command line on standard error, FMU in its
/// log), where the small-rotation model (MODEL.md section 4: `sin r = r`, loads in the undeflected
/// geometry) stops being accurate. Rotations on the gear grow as `1 / (1 - W / W_limit)`; at 0.25 of the
/// limit the SH-2F's helicopter roll on its gear at the lift-off threshold (level calm deck, friction 0.5)
/// is 9.0 deg and passes 10 deg at 0.28, against 5.8 deg at its 12,800 lbf gross weight (0.164). Origin:
/// helideck's judgement, measured with the built-in data; for the SH-2F 0.25 is 19,490 lbf.
pub const STABILITY_WARNING_FRACTION: f64 = 0.25;

/// Aircraft data in SI units, validated and ready for [`super::solve`].
#[derive(Debug, Clone, PartialEq)]
pub struct Aircraft {
    pub name: String,
    pub weight_n: f64,
    /// Diagonal rotational inertia (Ixx, Iyy, Izz), kg m^2, H axes.
    pub inertia_kgm2: Vector3<f64>,
    pub layout: GearLayout,
    /// The securing set (in force when the configuration says the helicopter is lashed).
    pub lashings: Vec<LashingPoint>,
    pub friction_efficiency: f64,
    /// The slide criterion this aircraft's verdicts use unless the configuration says otherwise
    /// (`[friction] slide_criterion`; schema 1 lumped, schema 2 tyres by default).
    pub slide_criterion: SlideCriterion,
    pub air_density_kgpm3: f64,
    pub fuselage_side_area_m2: f64,
    pub fuselage_drag_area_m2: f64,
    pub fuselage_height_m: f64,
    pub fuselage_table: Option<AeroTable>,
    pub rotor_diameter_m: f64,
    pub rotor_blades: u32,
    pub turning: TurningRotor,
    pub stopped: AeroTable,
    pub folded: AeroTable,
}

/// A name usable in an FMU variable (`gear.<name>.normalForce`): letters, digits and `_`, not starting with
/// a digit.
fn is_name(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_ascii_alphabetic() || f == '_') && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

fn three_wheel(file: &AircraftFile) -> Result<ThreeWheel, DataError> {
    let Some(g) = &file.geometry else {
        return Err(err(
            "geometry",
            "schema 1 needs [geometry] (half_track, wheelbase, main_gear_ahead_of_cg, cg_height)",
        ));
    };
    let gear: FileGear = file.gear.clone().try_into().map_err(|e: toml::de::Error| {
        err("gear", format!("schema 1 needs [gear.main] and [gear.tail] with kx, ky, kz: {}", e.message()))
    })?;
    let half_track_m = positive(&g.half_track, "geometry.half_track", "m")?;
    let wheelbase_m = positive(&g.wheelbase, "geometry.wheelbase", "m")?;
    let main_ahead_m = scalar(&g.main_gear_ahead_of_cg, "geometry.main_gear_ahead_of_cg", "m")?;
    if !(main_ahead_m > 0.0 && main_ahead_m < wheelbase_m) {
        return Err(err(
            "geometry.main_gear_ahead_of_cg",
            format!(
                "value {main_ahead_m} must lie strictly between 0 and the wheelbase {wheelbase_m} (c.g. inside the gear triangle)"
            ),
        ));
    }
    let cg_height_m = positive(&g.cg_height, "geometry.cg_height", "m")?;
    let gm = &gear.main;
    let gt = &gear.tail;
    let main = Vector3::new(
        non_negative(&gm.kx, "gear.main.kx", "N/m")?,
        non_negative(&gm.ky, "gear.main.ky", "N/m")?,
        positive(&gm.kz, "gear.main.kz", "N/m")?,
    );
    let tail = Vector3::new(
        non_negative(&gt.kx, "gear.tail.kx", "N/m")?,
        non_negative(&gt.ky, "gear.tail.ky", "N/m")?,
        positive(&gt.kz, "gear.tail.kz", "N/m")?,
    );
    if main.x <= 0.0 || main.y <= 0.0 {
        return Err(err(
            "gear.main",
            "kx and ky must be > 0: the main gear is what holds the helicopter in the deck plane",
        ));
    }
    Ok(ThreeWheel {
        half_track_m,
        wheelbase_m,
        main_ahead_m,
        cg_height_m,
        main_stiffness_npm: main,
        tail_stiffness_npm: tail,
        main_damping_nspm: damping(&gm.damping, "gear.main")?,
        tail_damping_nspm: damping(&gt.damping, "gear.tail")?,
    })
}

/// A gear's optional `damping = { value = [cx, cy, cz], unit = "N/(m/s)" }`, refused when negative.
fn damping(q: &Option<Quantity<[f64; 3]>>, gear: &str) -> Result<Option<Vector3<f64>>, DataError> {
    let Some(q) = q else { return Ok(None) };
    let field = format!("{gear}.damping");
    let c = vector(q, &field, "N/(m/s)")?;
    if c.iter().any(|v| *v < 0.0) {
        return Err(err(&field, format!("({}, {}, {}): a negative damping is not physical", c.x, c.y, c.z)));
    }
    Ok(Some(c))
}

/// Fraction of critical damping of the default oleo (gear vertical) damping, MODEL.md section 9: an
/// estimate for helicopter oleo-pneumatic gear (about 0.3 of critical in the heave mode).
pub const DEFAULT_OLEO_DAMPING_RATIO: f64 = 0.3;
/// Fraction of critical damping of the default tyre (in-plane) damping: an estimate (about 0.05 for tyres).
pub const DEFAULT_TYRE_DAMPING_RATIO: f64 = 0.05;

/// The documented default damping of a gear whose file gives none (MODEL.md section 9, estimates):
/// `c = 2 zeta sqrt(k m)` per axis with `m = F0 / g` the mass the gear carries in the level static state,
/// `zeta` [`DEFAULT_TYRE_DAMPING_RATIO`] for the tyre axes and [`DEFAULT_OLEO_DAMPING_RATIO`] for the oleo.
pub fn default_damping(stiffness_npm: &Vector3<f64>, preload_n: f64) -> Vector3<f64> {
    let m = preload_n.max(0.0) / STANDARD_GRAVITY;
    let c = |zeta: f64, k: f64| 2.0 * zeta * (k * m).sqrt();
    Vector3::new(
        c(DEFAULT_TYRE_DAMPING_RATIO, stiffness_npm.x),
        c(DEFAULT_TYRE_DAMPING_RATIO, stiffness_npm.y),
        c(DEFAULT_OLEO_DAMPING_RATIO, stiffness_npm.z),
    )
}

/// The field and message of an error in the `[[gear]]` or `[[lashing]]` table `item` (`gear[2]`): a missing
/// or unknown key named in the field (`gear[2].position`), anything else on the table itself.
fn item_error(item: &str, message: &str) -> (String, String) {
    for prefix in ["missing field `", "unknown field `"] {
        if let Some(rest) = message.strip_prefix(prefix) {
            if let Some((key, _)) = rest.split_once('`') {
                return (format!("{item}.{key}"), message.to_string());
            }
        }
    }
    (item.to_string(), message.to_string())
}

/// Distance from a support polygon's edge within which the c.g. is said to lie on it, m (the messages print
/// millimetres).
const EDGE_TOLERANCE_M: f64 = 5e-4;

/// Deck-plane tolerance of the contact points' heights, m: in the level static state every contact touches
/// the deck.
const DECK_PLANE_TOLERANCE_M: f64 = 1e-3;

fn point_layout(file: &AircraftFile) -> Result<PointLayout, DataError> {
    if file.geometry.is_some() {
        return Err(err("geometry", "schema 2 gives the gear as [[gear]] contact points; [geometry] is schema 1's"));
    }
    let items: Vec<toml::Value> = file.gear.clone().try_into().map_err(|e: toml::de::Error| {
        err(
            "gear",
            format!("schema 2 needs [[gear]] contact points (name, position, stiffness, tyre): {}", e.message()),
        )
    })?;
    let contacts = items
        .into_iter()
        .enumerate()
        .map(|(i, v)| {
            v.try_into::<FileContact>().map_err(|e| {
                let (field, message) = item_error(&format!("gear[{i}]"), e.message());
                err(&field, format!("{message} (a [[gear]] contact point has name, position, stiffness, tyre and an optional damping)"))
            })
        })
        .collect::<Result<Vec<FileContact>, DataError>>()?;
    if contacts.len() < 3 || contacts.len() > MAX_GEAR {
        return Err(err(
            "gear",
            format!("{} contact points given: at least 3 and at most {MAX_GEAR} are needed", contacts.len()),
        ));
    }
    let mut points = Vec::with_capacity(contacts.len());
    for (i, c) in contacts.iter().enumerate() {
        let f = format!("gear[{i}]");
        if !is_name(&c.name) {
            return Err(err(&format!("{f}.name"), format!("\"{}\" is not a name of letters, digits and _", c.name)));
        }
        if contacts[..i].iter().any(|o| o.name == c.name) {
            return Err(err(&format!("{f}.name"), format!("\"{}\" is used twice", c.name)));
        }
        let point_m = vector(&c.position, &format!("{f}.position"), "m")?;
        if point_m.z >= 0.0 {
            return Err(err(
                &format!("{f}.position"),
                format!("z = {} must be < 0: the contact is below the c.g.", point_m.z),
            ));
        }
        let k = vector(&c.stiffness, &format!("{f}.stiffness"), "N/m")?;
        if k.x < 0.0 || k.y < 0.0 || k.z <= 0.0 {
            return Err(err(
                &format!("{f}.stiffness"),
                format!("({}, {}, {}): kx, ky must be >= 0 and kz > 0", k.x, k.y, k.z),
            ));
        }
        let damping_nspm = damping(&c.damping, &f)?;
        let tyre = Tyre::parse(&c.tyre).ok_or_else(|| {
            err(&format!("{f}.tyre"), format!("\"{}\" is none of \"braked\", \"locked\", \"castoring\"", c.tyre))
        })?;
        points.push(ContactPoint { name: c.name.clone(), point_m, stiffness_npm: k, damping_nspm, tyre });
    }
    let z0 = points[0].point_m.z;
    if let Some((i, p)) = points.iter().enumerate().find(|(_, p)| (p.point_m.z - z0).abs() > DECK_PLANE_TOLERANCE_M) {
        return Err(err(
            &format!("gear[{i}].position"),
            format!(
                "z = {} differs from gear[0]'s {z0} by more than {DECK_PLANE_TOLERANCE_M} m: in the level static state every contact touches the deck",
                p.point_m.z
            ),
        ));
    }
    let cg_height_m = -points.iter().map(|p| p.point_m.z).sum::<f64>() / points.len() as f64;
    let xy: Vec<Vector2<f64>> = points.iter().map(|p| p.point_m.xy()).collect();
    let (h, k) = super::gear::hull(&xy);
    if k < 3 {
        return Err(err("gear", "the contact points lie on one line: they give no support"));
    }
    let depth = super::gear::depth_inside(&h[..k], &Vector2::zeros());
    if depth <= 0.0 {
        // to the millimetre the file's positions are given in: on the edge, or how far outside
        let where_ = if depth > -EDGE_TOLERANCE_M {
            "lies on an edge of the support polygon of the contact points (within 1 mm)".to_string()
        } else {
            format!("lies {:.3} m outside the support polygon of the contact points", -depth)
        };
        return Err(err("gear", format!("the c.g. {where_}: the helicopter would tip")));
    }
    let kz: Vec<(Vector2<f64>, f64)> = points.iter().map(|p| (p.point_m.xy(), p.stiffness_npm.z)).collect();
    let shares =
        super::gear::static_preloads(&kz, 1.0).ok_or_else(|| err("gear", "the contact points give no support"))?;
    if let Some(i) = (0..points.len()).find(|&i| shares[i] <= 0.0) {
        return Err(err(
            &format!("gear[{i}]"),
            format!(
                "would carry {:.4} of the weight in the level static state: the c.g. is too near the support polygon's edge for this layout's springs",
                shares[i]
            ),
        ));
    }
    Ok(PointLayout { points, shares, cg_height_m })
}

fn lashing_points(file: &AircraftFile) -> Result<Vec<LashingPoint>, DataError> {
    if file.lashing.len() > MAX_LASHING {
        return Err(err("lashing", format!("{} lashings given: at most {MAX_LASHING}", file.lashing.len())));
    }
    let mut out = Vec::with_capacity(file.lashing.len());
    for (j, l) in file.lashing.iter().enumerate() {
        let f = format!("lashing[{j}]");
        if !is_name(&l.name) {
            return Err(err(&format!("{f}.name"), format!("\"{}\" is not a name of letters, digits and _", l.name)));
        }
        if file.lashing[..j].iter().any(|o| o.name == l.name) {
            return Err(err(&format!("{f}.name"), format!("\"{}\" is used twice", l.name)));
        }
        let aircraft_point_m = vector(&l.aircraft_point, &format!("{f}.aircraft_point"), "m")?;
        let deck_point_m = vector(&l.deck_point, &format!("{f}.deck_point"), "m")?;
        let deck_point_axes = match l.deck_point_axes.as_deref() {
            None => DeckPointAxes::Aircraft,
            Some(a) => DeckPointAxes::parse(a).ok_or_else(|| {
                err(&format!("{f}.deck_point_axes"), format!("\"{a}\" is neither \"aircraft\" nor \"deck\""))
            })?,
        };
        let stiffness_npm = positive(&l.stiffness, &format!("{f}.stiffness"), "N/m")?;
        let pretension_n = non_negative(&l.pretension, &format!("{f}.pretension"), "N")?;
        let breaking_load_n = positive(&l.breaking_load, &format!("{f}.breaking_load"), "N")?;
        if breaking_load_n <= pretension_n {
            return Err(err(
                &format!("{f}.breaking_load"),
                format!("value {breaking_load_n} N must exceed the pretension {pretension_n} N"),
            ));
        }
        out.push(LashingPoint {
            name: l.name.clone(),
            aircraft_point_m,
            deck_point_m,
            deck_point_axes,
            stiffness_npm,
            pretension_n,
            breaking_load_n,
        });
    }
    Ok(out)
}

/// Shortest lashing, m: a lashing shorter than this has no direction.
const MIN_LASHING_LENGTH_M: f64 = 1e-3;

impl Aircraft {
    /// The built-in SH-2F.
    pub fn sh2f() -> Aircraft {
        Aircraft::from_toml_str(SH2F_TOML).expect("the built-in SH-2F data file is valid")
    }

    /// Parses and validates an aircraft data file. A malformed or physically impossible file is refused
    /// with an error naming the field.
    pub fn from_toml_str(text: &str) -> Result<Aircraft, DataError> {
        let file: AircraftFile = toml::from_str(text).map_err(|e| {
            let field = e.span().map(|s| locate(text, s.start)).unwrap_or_else(|| "file".into());
            err(&field, e.message().to_string())
        })?;
        let layout = match file.schema {
            1 => GearLayout::ThreeWheel(three_wheel(&file)?),
            2 => GearLayout::Points(point_layout(&file)?),
            v => return Err(err("schema", format!("version {v} is not supported (expected 1 or 2)"))),
        };
        let m = &file.mass;
        let weight_n = positive(&m.weight, "mass.weight", "N")?;
        let inertia = Vector3::new(
            non_negative(&m.inertia_roll, "mass.inertia_roll", "kg m^2")?,
            non_negative(&m.inertia_pitch, "mass.inertia_pitch", "kg m^2")?,
            non_negative(&m.inertia_yaw, "mass.inertia_yaw", "kg m^2")?,
        );
        let eta = scalar(&file.friction.efficiency, "friction.efficiency", "1")?;
        if !(eta > 0.0 && eta <= 1.0) {
            return Err(err("friction.efficiency", format!("value {eta} must lie in (0, 1]")));
        }
        let slide_criterion = match file.friction.slide_criterion.as_deref() {
            None if file.schema == 1 => SlideCriterion::Lumped,
            None => SlideCriterion::Tyres,
            Some(s) => SlideCriterion::parse(s).ok_or_else(|| {
                err(
                    "friction.slide_criterion",
                    format!("\"{s}\" is not a criterion (expected \"lumped\" or \"tyres\")"),
                )
            })?,
        };
        let rho = positive(&file.air.density, "air.density", "kg/m^3")?;
        let f = &file.fuselage;
        let t = &file.rotor.turning;
        let blades = positive(&file.rotor.blades, "rotor.blades", "1")?;
        if blades.fract() != 0.0 {
            return Err(err("rotor.blades", format!("value {blades} is not a whole number")));
        }
        let ac = Aircraft {
            name: file.name.clone(),
            weight_n,
            inertia_kgm2: inertia,
            layout,
            lashings: lashing_points(&file)?,
            friction_efficiency: eta,
            slide_criterion,
            air_density_kgpm3: rho,
            fuselage_side_area_m2: non_negative(&f.side_area, "fuselage.side_area", "m^2")?,
            fuselage_drag_area_m2: non_negative(&f.drag_area, "fuselage.drag_area", "m^2")?,
            fuselage_height_m: scalar(&f.height, "fuselage.height", "m")?,
            fuselage_table: match &f.table {
                Some(tb) => Some(table(tb, "fuselage.table", TableFrame::Body)?),
                None => None,
            },
            rotor_diameter_m: positive(&file.rotor.diameter, "rotor.diameter", "m")?,
            rotor_blades: blades as u32,
            turning: TurningRotor {
                lift_per_upflow: non_negative(&t.lift_per_upflow, "rotor.turning.lift_per_upflow", "N/(m/s)")?,
                point_b_m: Vector3::new(
                    scalar(&t.x, "rotor.turning.x", "m")?,
                    0.0,
                    scalar(&t.z, "rotor.turning.z", "m")?,
                ),
                force_per_alpha_m2: vector(&t.force_per_alpha, "rotor.turning.force_per_alpha", "m^2/rad")?,
                moment_per_alpha_m3: vector(&t.moment_per_alpha, "rotor.turning.moment_per_alpha", "m^3/rad")?,
                force_per_pitch_rate: vector(
                    &t.force_per_pitch_rate,
                    "rotor.turning.force_per_pitch_rate",
                    "N/(rad/s)",
                )?,
                moment_per_pitch_rate: vector(
                    &t.moment_per_pitch_rate,
                    "rotor.turning.moment_per_pitch_rate",
                    "N m/(rad/s)",
                )?,
            },
            stopped: table(&file.rotor.stopped.table, "rotor.stopped.table", TableFrame::Rotor)?,
            folded: table(&file.rotor.folded.table, "rotor.folded.table", TableFrame::Body)?,
        };
        for (j, l) in ac.lashings.iter().enumerate() {
            let length = (ac.deck_point_h(l, 0.0) - l.aircraft_point_m).norm();
            if length.is_nan() || length < MIN_LASHING_LENGTH_M {
                return Err(err(
                    &format!("lashing[{j}]"),
                    format!("has length {length} m in the level static state: a lashing needs a length to pull along"),
                ));
            }
        }
        ac.check_gear()?;
        ac.check_stability("mass.weight", &format!("{weight_n} N"))?;
        Ok(ac)
    }

    /// The same aircraft at another gross mass (kg): the FMU's `aircraft.mass` and the command line's
    /// `--weight-lbf`. Preloads follow from the new weight.
    pub fn with_mass_kg(&self, mass_kg: f64) -> Result<Aircraft, DataError> {
        if !(mass_kg.is_finite() && mass_kg > 0.0) {
            return Err(err("mass", format!("value {mass_kg} kg must be finite and > 0")));
        }
        let mut ac = self.clone();
        ac.weight_n = mass_kg * STANDARD_GRAVITY;
        ac.check_stability("mass", &format!("{mass_kg} kg"))?;
        Ok(ac)
    }

    /// Schema 1's three-wheel description, when the file is schema 1.
    pub fn three_wheel(&self) -> Option<&ThreeWheel> {
        match &self.layout {
            GearLayout::ThreeWheel(t) => Some(t),
            GearLayout::Points(_) => None,
        }
    }

    /// Schema 1's three-wheel description, to change it (calibration, tests).
    pub fn three_wheel_mut(&mut self) -> Option<&mut ThreeWheel> {
        match &mut self.layout {
            GearLayout::ThreeWheel(t) => Some(t),
            GearLayout::Points(_) => None,
        }
    }

    /// `h`: c.g. above the deck in the level static state.
    pub fn cg_height_m(&self) -> f64 {
        match &self.layout {
            GearLayout::ThreeWheel(t) => t.cg_height_m,
            GearLayout::Points(p) => p.cg_height_m,
        }
    }

    /// How many contact points.
    pub fn gear_count(&self) -> usize {
        match &self.layout {
            GearLayout::ThreeWheel(_) => 3,
            GearLayout::Points(p) => p.points.len(),
        }
    }

    /// The name of contact point `i` (FMU variables `gear.<name>.*`).
    pub fn gear_name(&self, i: usize) -> &str {
        match &self.layout {
            GearLayout::ThreeWheel(_) => Wheel::ALL[i].name(),
            GearLayout::Points(p) => &p.points[i].name,
        }
    }

    /// Every contact point's name, in file order.
    pub fn gear_names(&self) -> Vec<&str> {
        (0..self.gear_count()).map(|i| self.gear_name(i)).collect()
    }

    /// Every lashing's name, in file order.
    pub fn lashing_names(&self) -> Vec<&str> {
        self.lashings.iter().map(|l| l.name.as_str()).collect()
    }

    /// Damping of contact point `i` (cx, cy, cz), N/(m/s), before the tyre law: the file's, or
    /// [`default_damping`] of its stiffness and level-deck preload when the file gives none.
    pub fn gear_damping_nspm(&self, i: usize) -> Vector3<f64> {
        let given = match &self.layout {
            GearLayout::ThreeWheel(tw) if i < 2 => tw.main_damping_nspm,
            GearLayout::ThreeWheel(tw) => tw.tail_damping_nspm,
            GearLayout::Points(p) => p.points[i].damping_nspm,
        };
        given.unwrap_or_else(|| {
            let k = match &self.layout {
                GearLayout::ThreeWheel(tw) if i < 2 => tw.main_stiffness_npm,
                GearLayout::ThreeWheel(tw) => tw.tail_stiffness_npm,
                GearLayout::Points(p) => p.points[i].stiffness_npm,
            };
            default_damping(&k, self.gears(true)[i].preload_n)
        })
    }

    /// Whether the file gives contact point `i`'s damping (else [`default_damping`] applies).
    pub fn gear_damping_given(&self, i: usize) -> bool {
        match &self.layout {
            GearLayout::ThreeWheel(tw) if i < 2 => tw.main_damping_nspm.is_some(),
            GearLayout::ThreeWheel(tw) => tw.tail_damping_nspm.is_some(),
            GearLayout::Points(p) => p.points[i].damping_nspm.is_some(),
        }
    }

    /// The slide criterion in force under `cfg`: the configuration's `slide.criterion` when set, else this
    /// file's.
    pub fn slide_criterion_in(&self, cfg: &Config) -> SlideCriterion {
        cfg.slide_criterion.unwrap_or(self.slide_criterion)
    }

    /// The tyre law of contact point `i` (schema 1: braked mains, a locked tail wheel).
    pub fn gear_tyre(&self, i: usize) -> Tyre {
        match &self.layout {
            GearLayout::ThreeWheel(_) if i < 2 => Tyre::Braked,
            GearLayout::ThreeWheel(_) => Tyre::Locked,
            GearLayout::Points(p) => p.points[i].tyre,
        }
    }

    /// The contact points ready for the solve, in file order; `lock_engaged` is `tailWheel.locked`
    /// (MODEL.md section 4; for schema 2, the `locked` tyres).
    pub fn gears(&self, lock_engaged: bool) -> GearSet {
        match &self.layout {
            GearLayout::ThreeWheel(tw) => {
                let (a, b, t, h) = (tw.main_ahead_m, tw.tail_behind_m(), tw.half_track_m, tw.cg_height_m);
                let w = self.weight_n;
                let wb = tw.wheelbase_m;
                let tail_k =
                    if lock_engaged { tw.tail_stiffness_npm } else { Vector3::new(0.0, 0.0, tw.tail_stiffness_npm.z) };
                GearSet::new(&[
                    Gear {
                        point_m: Vector3::new(a, -t, -h),
                        stiffness_npm: tw.main_stiffness_npm,
                        preload_n: w * b / (2.0 * wb),
                    },
                    Gear {
                        point_m: Vector3::new(a, t, -h),
                        stiffness_npm: tw.main_stiffness_npm,
                        preload_n: w * b / (2.0 * wb),
                    },
                    Gear { point_m: Vector3::new(-b, 0.0, -h), stiffness_npm: tail_k, preload_n: w * a / wb },
                ])
            }
            GearLayout::Points(pl) => {
                let mut g =
                    [Gear { point_m: Vector3::zeros(), stiffness_npm: Vector3::zeros(), preload_n: 0.0 }; MAX_GEAR];
                for (i, p) in pl.points.iter().enumerate() {
                    g[i] = Gear {
                        point_m: p.point_m,
                        stiffness_npm: p.tyre.stiffness(p.stiffness_npm, lock_engaged),
                        preload_n: pl.shares[i] * self.weight_n,
                    };
                }
                GearSet::new(&g[..pl.points.len()])
            }
        }
    }

    /// The contact points of a configuration: [`Aircraft::gears`] with, when lashed, the lashings'
    /// pretension in the preloads ([`super::gear::lashed_preloads`]).
    pub fn gear_set(&self, cfg: &Config) -> GearSet {
        let mut g = self.gears(cfg.tail_wheel_locked);
        if cfg.lashed {
            super::gear::lashed_preloads(&mut g, &self.lashing_set(true, cfg.heading_rad), self.weight_n);
        }
        g
    }

    /// A lashing's deck point relative to the c.g. in H axes for the helicopter at `heading_rad` on the deck,
    /// the deck `h` below the c.g. (MODEL.md section 10): given in the aircraft's axes it turns with the
    /// helicopter (the heading does not enter); given in deck axes it stays on the deck,
    /// `v_H = Rz(psi_AS)^T v_D` (MODEL.md section 2). Both modes build their lashings from this point.
    pub fn deck_point_h(&self, l: &LashingPoint, heading_rad: f64) -> Vector3<f64> {
        let d = l.deck_point_m;
        let h = self.cg_height_m();
        match l.deck_point_axes {
            DeckPointAxes::Aircraft => Vector3::new(d.x, d.y, d.z - h),
            DeckPointAxes::Deck => {
                let (s, c) = heading_rad.sin_cos();
                Vector3::new(c * d.x + s * d.y, -s * d.x + c * d.y, d.z - h)
            }
        }
    }

    /// The lashings ready for the solve at this heading (empty unless `lashed`), MODEL.md section 10.
    pub fn lashing_set(&self, lashed: bool, heading_rad: f64) -> LashSet {
        if !lashed || self.lashings.is_empty() {
            return LashSet::EMPTY;
        }
        let mut out = [Lashing {
            point_m: Vector3::zeros(),
            direction: Vector3::zeros(),
            stiffness_npm: 0.0,
            pretension_n: 0.0,
            breaking_load_n: 1.0,
        }; MAX_LASHING];
        for (o, l) in out.iter_mut().zip(&self.lashings) {
            let span = self.deck_point_h(l, heading_rad) - l.aircraft_point_m;
            *o = Lashing {
                point_m: l.aircraft_point_m,
                direction: span / span.norm(),
                stiffness_npm: l.stiffness_npm,
                pretension_n: l.pretension_n,
                breaking_load_n: l.breaking_load_n,
            };
        }
        LashSet::new(&out[..self.lashings.len()])
    }

    /// The gear's static stability limit ([`StabilityLimit`]): the smallest weight at which the Schur
    /// complement `K22 - (K12^T + skew(F)) K11^-1 K12` of the level-deck system (F = -W z, the weight)
    /// becomes singular, for a locked and a castoring tail wheel, unlashed. The gear stiffness does not depend
    /// on the weight, so the matrix is `S0 + W skew(z) K11^-1 K12`: its determinant is scanned upward in 1 %
    /// steps from 1 N and the first sign change bisected to 1e-12 relative.
    pub fn stability_limit(&self) -> StabilityLimit {
        let mut best = StabilityLimit { weight_n: f64::INFINITY, axis: StabilityAxis::Roll, tail_wheel_locked: true };
        for locked in [true, false] {
            let gears = self.gears(locked);
            let k = super::gear::gear_stiffness(gears.as_slice(), super::gear::all(gears.len()));
            let k11_inv = k.fixed_view::<3, 3>(0, 0).diagonal().map(|d| 1.0 / d);
            let k12 = k.fixed_view::<3, 3>(0, 3).into_owned();
            let k22 = k.fixed_view::<3, 3>(3, 3).into_owned();
            let k11_inv_k12 = Matrix3::from_fn(|i, j| k11_inv[i] * k12[(i, j)]);
            let s0: Matrix3<f64> = k22 - k12.transpose() * k11_inv_k12;
            let m: Matrix3<f64> = Vector3::<f64>::z().cross_matrix() * k11_inv_k12;
            let schur = |w: f64| -> Matrix3<f64> { s0 + m * w };
            let det = |w: f64| schur(w).determinant();
            let (mut lo, mut hi) = (0.0, 1.0);
            while det(hi) > 0.0 && hi < 1e15 {
                lo = hi;
                hi *= 1.01;
            }
            if det(hi) > 0.0 {
                continue;
            }
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if det(mid) > 0.0 {
                    lo = mid
                } else {
                    hi = mid
                }
                if hi - lo <= 1e-12 * hi {
                    break;
                }
            }
            if hi < best.weight_n {
                // The lost rotation: the null vector of the singular matrix (cross product of its two
                // largest rows), read by its largest component.
                let s = schur(hi);
                let rows = [s.row(0).transpose(), s.row(1).transpose(), s.row(2).transpose()];
                let null = [rows[0].cross(&rows[1]), rows[1].cross(&rows[2]), rows[2].cross(&rows[0])]
                    .into_iter()
                    .max_by(|a, b| a.norm().total_cmp(&b.norm()))
                    .unwrap_or_else(Vector3::x);
                let axis = match null.iamax() {
                    0 => StabilityAxis::Roll,
                    1 => StabilityAxis::Pitch,
                    _ => StabilityAxis::Yaw,
                };
                best = StabilityLimit { weight_n: hi, axis, tail_wheel_locked: locked };
            }
        }
        best
    }
    /// The gross mass (kg) from which helideck warns: [`STABILITY_WARNING_FRACTION`] of the limit.
    pub fn stability_warning_mass_kg(&self) -> f64 {
        STABILITY_WARNING_FRACTION * self.stability_limit().weight_n / STANDARD_GRAVITY
    }

    /// A warning when this aircraft's weight is past [`STABILITY_WARNING_FRACTION`] of its stability limit.
    pub fn stability_warning(&self) -> Option<String> {
        let lim = self.stability_limit();
        let ratio = self.weight_n / lim.weight_n;
        (ratio >= STABILITY_WARNING_FRACTION).then(|| {
            format!(
                "gross mass {:.1} kg is {:.0} % of the gear's static {} stability limit {:.1} kg: rotations on the gear are \
                 amplified {:.1} times by the weight's overturning moment and the small-rotation model loses accuracy \
                 (helideck warns from {:.0} %)",
                self.mass_kg(),
                100.0 * ratio,
                lim.axis.name(),
                lim.weight_n / STANDARD_GRAVITY,
                1.0 / (1.0 - ratio),
                100.0 * STABILITY_WARNING_FRACTION
            )
        })
    }

    /// Refuses a weight at or above the stability limit (`field` names it in the error, `given` is its value
    /// in the unit it was given in, `56937.24 N` or `5806 kg`; the limit is stated in that unit first).
    fn check_stability(&self, field: &str, given: &str) -> Result<(), DataError> {
        let lim = self.stability_limit();
        if self.weight_n >= lim.weight_n {
            let kg = lim.weight_n / STANDARD_GRAVITY;
            let limit = if given.ends_with(" N") {
                format!("{:.0} N ({kg:.1} kg)", lim.weight_n)
            } else {
                format!("{kg:.1} kg ({:.0} N)", lim.weight_n)
            };
            return Err(err(
                field,
                format!(
                    "value {given} is at or above the gear's static {} stability limit {limit}: W h reaches \
                     the gear's {} stiffness{}, the 6x6 system is no longer positive definite and no equilibrium exists",
                    lim.axis.name(),
                    lim.axis.name(),
                    if lim.tail_wheel_locked { "" } else { " (tail wheel castoring)" }
                ),
            ));
        }
        Ok(())
    }

    pub fn mass_kg(&self) -> f64 {
        self.weight_n / STANDARD_GRAVITY
    }

    /// Diagonal inertia as a matrix (H axes).
    pub fn inertia_matrix(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&self.inertia_kgm2)
    }

    /// Refuses geometry on which no equilibrium exists (wheels on one line, no stiffness about an axis).
    fn check_gear(&self) -> Result<(), DataError> {
        for locked in [true, false] {
            let gears = self.gears(locked);
            let k = super::gear::gear_stiffness(gears.as_slice(), super::gear::all(gears.len()));
            if !super::gear::definite(&k) {
                let field = if self.three_wheel().is_some() { "geometry" } else { "gear" };
                let when = if locked { "" } else { " with the locked tyres castoring (tailWheel.locked = false)" };
                return Err(err(
                    field,
                    format!(
                        "the gear gives no stiffness about some axis{when} (wheels on one line, or no tyre that holds fore-aft and one that holds sideways?): no equilibrium exists"
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Dotted path of the TOML key or table header in force at byte offset `at` (for error messages).
fn locate(text: &str, at: usize) -> String {
    let mut section = String::new();
    let mut key = String::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim();
        if offset > at {
            break;
        }
        if let Some(h) = trimmed.strip_prefix('[').and_then(|s| s.split(']').next()) {
            section = h.trim_matches('[').trim().to_string();
            key.clear();
        } else if let Some((k, _)) = trimmed.split_once('=') {
            if !trimmed.starts_with('#') {
                key = k.trim().to_string();
            }
        }
        offset += line.len();
    }
    let line_no = text[..at.min(text.len())].matches('\n').count() + 1;
    match (section.is_empty(), key.is_empty()) {
        (true, true) => format!("file (line {line_no})"),
        (true, false) => format!("{key} (line {line_no})"),
        (false, true) => format!("{section} (line {line_no})"),
        (false, false) => format!("{section}.{key} (line {line_no})"),
    }
}
