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
//!
//! The entry object is [`Instant`]: one instant (aircraft, configuration, deck state) prepared once, which
//! answers its equilibrium, assessment, margins, lift-off onset and limit angles; [`solve()`], [`assess`] and
//! [`limit_angles`] are one-line conveniences over a fresh one.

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
pub use criteria::{Assessment, MARGIN_FLOOR, Margins, Status, assess};
pub use dynamic::{DeckEdges, DynamicError, DynamicParams, DynamicReport, DynamicState, Energy, Plant, default_step_s};
pub use equilibrium::{Equilibrium, Instant, Support, solve};
pub use frames::STANDARD_GRAVITY;
pub use limits::{Criterion, LimitAngles, LimitSeed, SEARCH_BOUND_RAD, Side, limit_angles};
pub use slide::SlideCriterion;
pub use stepper::{
    AngleHistory, CheckedSettings, Mode, ModeKind, StepError, StepMemory, StepOutputs, StepResult, StepSettings,
    Stepper,
};
