//! The aircraft data file as written (MODEL.md section 6, docs/AIRCRAFT.md): the serde schema of both
//! versions (schema 1: four geometry numbers and two gear units; schema 2: `[[gear]]` contact points), every
//! number a quantity with its unit and origin, and its validation into an [`Aircraft`] (units checked,
//! names, layouts and lashings refused with the field named).

use nalgebra::{Vector2, Vector3};
use serde::Deserialize;

use super::{Aircraft, ContactPoint, DataError, DeckPointAxes, GearLayout, LashingPoint, PointLayout, ThreeWheel, err};
use crate::models::helideck::aero::{AeroTable, TableFrame, TurningRotor};
use crate::models::helideck::gear::{self, MAX_GEAR, MAX_LASHING, Tyre};
use crate::models::helideck::slide::SlideCriterion;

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
    let (h, k) = gear::hull(&xy);
    if k < 3 {
        return Err(err("gear", "the contact points lie on one line: they give no support"));
    }
    let depth = gear::depth_inside(&h[..k], &Vector2::zeros());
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
    let shares = gear::static_preloads(&kz, 1.0).ok_or_else(|| err("gear", "the contact points give no support"))?;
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
