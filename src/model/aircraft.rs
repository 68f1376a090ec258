//! Aircraft data: the human-editable TOML file (every number with unit and origin), its validation,
//! and the solver-ready [`Aircraft`] built from it (MODEL.md sections 3, 4 and 6).
//!
//! The model room does no I/O: callers read the file and pass its text to [`Aircraft::from_toml_str`].

use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;
use std::fmt;

use super::aero::{AeroTable, TableFrame, TurningRotor};
use super::frames::STANDARD_GRAVITY;

/// The built-in Kaman SH-2F data file; also shipped in the FMU's `resources/`.
pub const SH2F_TOML: &str = include_str!("data/sh2f.toml");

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
struct AircraftFile {
    name: String,
    schema: u32,
    mass: FileMass,
    geometry: FileGeometry,
    gear: FileGear,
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

/// Which wheel. The order is the order of every per-wheel array in the model.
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

/// One landing gear: contact point relative to the c.g. (H axes, level-deck static state),
/// diagonal tyre stiffness and the level-deck preload it carries (MODEL.md section 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    pub point_m: Vector3<f64>,
    /// (kx, ky, kz) in N/m.
    pub stiffness_npm: Vector3<f64>,
    /// Vertical preload of the level, still, calm state (N), `F0` of MODEL.md section 4.
    pub preload_n: f64,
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
    pub half_track_m: f64,
    pub wheelbase_m: f64,
    /// `a`: main gear ahead of the c.g.
    pub main_ahead_m: f64,
    /// `h`: c.g. above the deck, gear loaded.
    pub cg_height_m: f64,
    pub main_stiffness_npm: Vector3<f64>,
    /// Tail gear stiffness with the wheel locked; castoring zeroes kx and ky.
    pub tail_stiffness_npm: Vector3<f64>,
    pub friction_efficiency: f64,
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
        if file.schema != 1 {
            return Err(err("schema", format!("version {} is not supported (expected 1)", file.schema)));
        }
        let m = &file.mass;
        let g = &file.geometry;
        let weight_n = positive(&m.weight, "mass.weight", "N")?;
        let inertia = Vector3::new(
            non_negative(&m.inertia_roll, "mass.inertia_roll", "kg m^2")?,
            non_negative(&m.inertia_pitch, "mass.inertia_pitch", "kg m^2")?,
            non_negative(&m.inertia_yaw, "mass.inertia_yaw", "kg m^2")?,
        );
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
        let gm = &file.gear.main;
        let gt = &file.gear.tail;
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
        let eta = scalar(&file.friction.efficiency, "friction.efficiency", "1")?;
        if !(eta > 0.0 && eta <= 1.0) {
            return Err(err("friction.efficiency", format!("value {eta} must lie in (0, 1]")));
        }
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
            half_track_m,
            wheelbase_m,
            main_ahead_m,
            cg_height_m,
            main_stiffness_npm: main,
            tail_stiffness_npm: tail,
            friction_efficiency: eta,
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
        ac.check_gear()?;
        ac.check_stability("mass.weight", weight_n / STANDARD_GRAVITY)?;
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
        ac.check_stability("mass", mass_kg)?;
        Ok(ac)
    }

    /// The gear's static stability limit ([`StabilityLimit`]): the smallest weight at which the Schur
    /// complement `K22 - (K12^T + skew(F)) K11^-1 K12` of the level-deck system (F = -W z, the weight)
    /// becomes singular, for a locked and a castoring tail wheel. The gear stiffness does not depend on the
    /// weight, so the matrix is `S0 + W skew(z) K11^-1 K12`: its determinant is scanned upward in 1 %
    /// steps from 1 N and the first sign change bisected to 1e-12 relative.
    pub fn stability_limit(&self) -> StabilityLimit {
        let mut best = StabilityLimit { weight_n: f64::INFINITY, axis: StabilityAxis::Roll, tail_wheel_locked: true };
        for locked in [true, false] {
            let k = super::equilibrium::gear_stiffness(&self.gears(locked));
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

    /// Refuses a weight at or above the stability limit (`field` names it in the error).
    fn check_stability(&self, field: &str, mass_kg: f64) -> Result<(), DataError> {
        let lim = self.stability_limit();
        if self.weight_n >= lim.weight_n {
            return Err(err(
                field,
                format!(
                    "value {mass_kg} kg is at or above the gear's static {} stability limit {:.1} kg ({:.0} N): W h reaches \
                     the gear's {} stiffness{}, the 6x6 system is no longer positive definite and no equilibrium exists",
                    lim.axis.name(),
                    lim.weight_n / STANDARD_GRAVITY,
                    lim.weight_n,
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

    /// `b = wb - a`: tail gear behind the c.g.
    pub fn tail_behind_m(&self) -> f64 {
        self.wheelbase_m - self.main_ahead_m
    }

    /// The three gears in [`Wheel`] order, tail wheel locked or castoring (MODEL.md section 4).
    pub fn gears(&self, tail_locked: bool) -> [Gear; 3] {
        let (a, b, t, h) = (self.main_ahead_m, self.tail_behind_m(), self.half_track_m, self.cg_height_m);
        let w = self.weight_n;
        let wb = self.wheelbase_m;
        let tail_k =
            if tail_locked { self.tail_stiffness_npm } else { Vector3::new(0.0, 0.0, self.tail_stiffness_npm.z) };
        [
            Gear {
                point_m: Vector3::new(a, -t, -h),
                stiffness_npm: self.main_stiffness_npm,
                preload_n: w * b / (2.0 * wb),
            },
            Gear {
                point_m: Vector3::new(a, t, -h),
                stiffness_npm: self.main_stiffness_npm,
                preload_n: w * b / (2.0 * wb),
            },
            Gear { point_m: Vector3::new(-b, 0.0, -h), stiffness_npm: tail_k, preload_n: w * a / wb },
        ]
    }

    /// Diagonal inertia as a matrix (H axes).
    pub fn inertia_matrix(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&self.inertia_kgm2)
    }

    /// Refuses geometry on which no equilibrium exists (wheels on one line, no stiffness about an axis).
    fn check_gear(&self) -> Result<(), DataError> {
        for locked in [true, false] {
            let k = super::equilibrium::gear_stiffness(&self.gears(locked));
            if k.determinant().abs() <= f64::EPSILON * k.norm().powi(6) {
                return Err(err(
                    "geometry",
                    "the gear gives no stiffness about some axis (wheels on one line?): no equilibrium exists",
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
