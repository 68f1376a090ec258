//! The helideck model: its physics (pure Rust of a helicopter on three linear gear springs on a moving deck
//! (MODEL.md). No FFI, no files, no globals, no printing; every function is a function of its arguments.
//!
//! ```
//! use helideck::models::helideck::{Aircraft, Config, DeckState, assess};
//! let ac = Aircraft::sh2f();
//! let cfg = Config::reference(ac.friction_efficiency);
//! let deck = DeckState { roll_rad: 10f64.to_radians(), ..Default::default() };
//! let out = assess(&ac, &cfg, &deck);
//! assert!(out.gear_force_n[0].z > out.gear_force_n[1].z); // starboard side down loads the right wheel
//! ```

pub mod aero;
pub mod aircraft;
pub mod codes;
pub mod conditions;
pub mod criteria;
pub mod dynamic;
pub mod equilibrium;
pub mod frames;
pub mod gear;
pub mod limits;
pub mod slide;
pub mod stepper;

// Its FMU: the binding of this physics to the version-neutral FMI core, and its variable table.
pub mod fmu;

pub use aero::{AeroTable, FoldedEstimate, RotorState, StripEstimate, TableFrame};
pub use aircraft::{
    Aircraft, ContactPoint, DataError, DeckPointAxes, Gear, GearLayout, GearSet, LashSet, Lashing, LashingPoint,
    MAX_GEAR, MAX_LASHING, NH90_TOML, PointLayout, RESOURCE_FILE_NAME, SH2F_TOML, SH60B_TOML, SHIPPED,
    STABILITY_WARNING_FRACTION, StabilityAxis, StabilityLimit, ThreeWheel, Tyre, Wheel,
};
pub use codes::{Code, Codes};
pub use conditions::{BOUNDS, Bound, Config, DeckState, Field, InputError, Kind, Range, SPECS, Spec, bound, in_bounds};
pub use criteria::{
    Assessment, MARGIN_FLOOR, Margins, Status, assess, assess_solution, assess_with, margins, margins_at, onset,
};
pub use dynamic::{DeckEdges, DynamicError, DynamicParams, DynamicReport, DynamicState, Energy, Plant, default_step_s};
pub use equilibrium::{Equilibrium, Prepared, PreparedRef, Support, solve};
pub use frames::STANDARD_GRAVITY;
pub use limits::{
    Criterion, LimitAngles, LimitSeed, SEARCH_BOUND_RAD, Side, first_root, first_roots, limit_angles,
    limit_angles_by_grid, limit_angles_with,
};
pub use slide::SlideCriterion;
pub use stepper::{
    AngleHistory, CheckedSettings, Mode, ModeKind, StepError, StepMemory, StepOutputs, StepResult, StepSettings,
    Stepper,
};
