//! Aircraft data: the human-editable TOML file (every number with unit and origin), its validation,
//! and the solver-ready [`Aircraft`] built from it (MODEL.md sections 3, 4 and 6).
//!
//! The model room does no I/O: callers read the file and pass its text to [`Aircraft::from_toml_str`].
//!
//! - [`file`](mod@file): the file schema as written (schema 1 and 2, units, origins) and its validation into an
//!   [`Aircraft`];
//! - [`layout`]: the gear and lashing layout (three wheels or contact points, tyres, damping, lashing
//!   points) and the contact points and lashings a configuration solves on;
//! - [`stability`]: the gear's static stability limit and the checks a file and a mass override must pass.

use nalgebra::{Matrix3, Vector3};
use std::fmt;

use super::aero::{AeroTable, TurningRotor};
use super::frames::STANDARD_GRAVITY;
pub use super::gear::{Gear, GearSet, LashSet, Lashing, MAX_GEAR, MAX_LASHING, Tyre};
use super::slide::SlideCriterion;

pub mod file;
pub mod layout;
pub mod stability;

pub use layout::{
    ContactPoint, DEFAULT_OLEO_DAMPING_RATIO, DEFAULT_TYRE_DAMPING_RATIO, DeckPointAxes, GearLayout, LashingPoint,
    PointLayout, ThreeWheel, Wheel, default_damping,
};
pub use stability::{STABILITY_WARNING_FRACTION, StabilityAxis, StabilityLimit};

/// The built-in Kaman SH-2F data file; also shipped in the FMU's `resources/`.
pub const SH2F_TOML: &str = include_str!("../data/sh2f.toml");

/// The Sikorsky SH-60B Seahawk data file (schema 2, tail-wheel layout; docs/AIRCRAFT.md).
pub const SH60B_TOML: &str = include_str!("../data/sh60b.toml");

/// The NH90 NFH data file (schema 2, nose-wheel tricycle; docs/AIRCRAFT.md).
pub const NH90_TOML: &str = include_str!("../data/nh90.toml");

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

/// Aircraft data in SI units, validated and ready for [`super::solve`](fn@super::solve).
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

impl Aircraft {
    /// The built-in SH-2F.
    pub fn sh2f() -> Aircraft {
        Aircraft::from_toml_str(SH2F_TOML).expect("the built-in SH-2F data file is valid")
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

    pub fn mass_kg(&self) -> f64 {
        self.weight_n / STANDARD_GRAVITY
    }

    /// Diagonal inertia as a matrix (H axes).
    pub fn inertia_matrix(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&self.inertia_kgm2)
    }
}
