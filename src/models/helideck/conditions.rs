//! The inputs of one solve: configuration (the FMU's parameters) and the deck state at an instant
//! (the FMU's inputs). SI units, MODEL.md section 2 signs.
//!
//! Every input and parameter is declared once, in [`declare_fields!`]'s table below: its [`Field`], the FMU
//! variable that carries it, its SI unit, what it is in words, what values it takes (a declared range and
//! the refusal's wording, a code enum, or a flag) and where it lives in the model's structs. Everything
//! else is made from that row: [`Field`] and [`Field::ALL`], [`BOUNDS`], [`Field::describe`], the
//! accessors and `validate` of [`DeckState`], [`Config`], [`DeckEdges`] and [`DynamicParams`], the FMU's
//! variable of each field and its refusals (`fmu::binding`), and the command line's ranges and messages
//! (src/tools/fields.rs). modelDescription.xml is a shipped file with its own min/max: tests/fields.rs
//! fails when it and this table disagree.

use nalgebra::Vector3;
use std::borrow::Cow;
use std::f64::consts::{FRAC_PI_2, TAU};
use std::fmt;

use super::aero::RotorState;
use super::codes::Codes;
use super::dynamic::{DeckEdges, DynamicParams, EDGE_RANGE_M, SINK_RATE_RANGE_MPS, STEP_RANGE_S};
use super::slide::SlideCriterion;
use super::stepper::ModeKind;

use super::frames::STANDARD_GRAVITY as G;

/// A declared range of a Real: `[min, max]`, or `(min, max]` when `min_open`; `max` infinite for none.
/// Where the model stops meaning anything: modelDescription.xml declares the same `min`/`max`, the FMU
/// refuses a value outside at fmi2Set* and the command line refuses the options that feed it (exit 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    /// `min` itself is refused (the friction-utilisation factor, the mass).
    pub min_open: bool,
    /// The range in words, for the refusal (`expected ...`).
    pub expected: &'static str,
}

impl Range {
    /// `x` finite and in the range.
    pub fn admits(&self, x: f64) -> bool {
        let above = if self.min_open { x > self.min } else { x >= self.min };
        above && x <= self.max && x.is_finite()
    }
}

/// `[min, max]`.
const fn closed(min: f64, max: f64, expected: &'static str) -> Kind {
    Kind::Real(Range { min, max, min_open: false, expected })
}

/// `(min, max]`.
const fn above(min: f64, max: f64, expected: &'static str) -> Kind {
    Kind::Real(Range { min, max, min_open: true, expected })
}

/// What values a field takes.
#[derive(Debug, Clone, Copy)]
pub enum Kind {
    /// A Real within its declared range.
    Real(Range),
    /// An Integer code of one of the model's enums ([`super::codes`]).
    Code(Codes),
    /// A Boolean.
    Flag,
}

/// Which of the model's structs holds a Real field (its accessor is generated on that struct).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Owner {
    Deck,
    Config,
    Edges,
    Dynamic,
    /// Read by the FMU binding itself (codes, flags, the mass).
    None,
}

/// One row of the declaration.
#[derive(Debug, Clone, Copy)]
pub struct Spec {
    pub field: Field,
    /// The FMU variable that carries it; its value reference and slot are modelDescription.xml's.
    pub variable: &'static str,
    /// Its SI unit as modelDescription.xml declares it ("1": a pure number; "" for codes and flags).
    pub unit: &'static str,
    /// What it is, for messages that have no interface name at hand.
    pub what: &'static str,
    pub kind: Kind,
    owner: Owner,
}

impl Spec {
    /// The declared range of a Real field.
    pub fn range(&self) -> Option<&Range> {
        match &self.kind {
            Kind::Real(r) => Some(r),
            _ => None,
        }
    }

    /// What a refusal says is expected.
    pub fn expected(&self) -> Cow<'static, str> {
        match &self.kind {
            Kind::Real(r) => Cow::Borrowed(r.expected),
            Kind::Code(c) => Cow::Owned((c.expected)()),
            Kind::Flag => Cow::Borrowed("true or false"),
        }
    }

    /// `value` is one this field takes (a code as its `f64`).
    pub fn admits(&self, value: f64) -> bool {
        match &self.kind {
            Kind::Real(r) => r.admits(value),
            Kind::Code(c) => value.fract() == 0.0 && value.abs() <= f64::from(i32::MAX) && c.admits(value as i32),
            Kind::Flag => value.is_finite(),
        }
    }

    /// `value` (SI), or its refusal naming the field.
    pub fn check(&self, value: f64) -> Result<(), InputError> {
        if self.admits(value) { Ok(()) } else { Err(InputError { field: self.field, value }) }
    }
}

/// The declaration: one row per input and parameter, in the order their refusals are checked in
/// (`[place]` is the Real's place in [`DeckState`] (`deck.`), [`Config`] (`config.`), [`DeckEdges`]
/// (`edges.`) or [`DynamicParams`] (`dynamic.`), empty for what the FMU binding reads itself).
macro_rules! declare_fields {
    ($(
        $(#[$doc:meta])*
        $field:ident [$($place:tt)*] => $variable:literal, $unit:literal, $what:literal, $kind:expr;
    )*) => {
        /// A quantity of the model's inputs, named by what it is: the FMI layer reads its variable name, the
        /// command line its option (each in its own units), from the declaration ([`Field::spec`]).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Field {
            $( $(#[$doc])* $field, )*
        }

        impl Field {
            /// Every field, in the declaration's order.
            pub const ALL: [Field; [$(stringify!($field)),*].len()] = [$(Field::$field),*];
        }

        const DECLARED: [Spec; Field::ALL.len()] = [$(
            Spec {
                field: Field::$field,
                variable: $variable,
                unit: $unit,
                what: $what,
                kind: $kind,
                owner: owner!($($place)*),
            },
        )*];

        accessors!(DeckState, Owner::Deck, deck, [$($field [$($place)*])*]);
        accessors!(Config, Owner::Config, config, [$($field [$($place)*])*]);
        accessors!(DeckEdges, Owner::Edges, edges, [$($field [$($place)*])*]);
        accessors!(DynamicParams, Owner::Dynamic, dynamic, [$($field [$($place)*])*]);
    };
}

macro_rules! owner {
    (deck $($p:tt)*) => {
        Owner::Deck
    };
    (config $($p:tt)*) => {
        Owner::Config
    };
    (edges $($p:tt)*) => {
        Owner::Edges
    };
    (dynamic $($p:tt)*) => {
        Owner::Dynamic
    };
    () => {
        Owner::None
    };
}

/// `if field == Field::X { return Some(&self.path) }` for the rows of one owner.
macro_rules! place {
    (deck $s:ident $f:ident $v:ident [deck . $($p:tt)+] $($m:tt)?) => { if $f == Field::$v { return Some(& $($m)? $s.$($p)+) } };
    (config $s:ident $f:ident $v:ident [config . $($p:tt)+] $($m:tt)?) => { if $f == Field::$v { return Some(& $($m)? $s.$($p)+) } };
    (edges $s:ident $f:ident $v:ident [edges . $($p:tt)+] $($m:tt)?) => { if $f == Field::$v { return Some(& $($m)? $s.$($p)+) } };
    (dynamic $s:ident $f:ident $v:ident [dynamic . $($p:tt)+] $($m:tt)?) => { if $f == Field::$v { return Some(& $($m)? $s.$($p)+) } };
    ($($other:tt)*) => {};
}

macro_rules! accessors {
    ($ty:ident, $owner:expr, $tag:ident, [$($field:ident [$($place:tt)*])*]) => {
        impl $ty {
            /// Its declared fields, in the declaration's order.
            pub const FIELDS: [Field; count($owner)] = owned($owner);

            /// The value of one of its declared fields (`None` for another field).
            pub fn get(&self, field: Field) -> Option<f64> {
                self.place(field).copied()
            }

            fn place(&self, field: Field) -> Option<&f64> {
                $( place!($tag self field $field [$($place)*]); )*
                None
            }

            /// Its declared field's place (`None` for another field).
            pub fn get_mut(&mut self, field: Field) -> Option<&mut f64> {
                $( place!($tag self field $field [$($place)*] mut); )*
                None
            }

            /// Refuses a value outside its declared range (NaN and infinities included), naming the field;
            /// the first refused in the declaration's order.
            pub fn validate(&self) -> Result<(), InputError> {
                for field in Self::FIELDS {
                    field.spec().check(self.get(field).unwrap_or(f64::NAN))?;
                }
                Ok(())
            }
        }
    };
}

// Origins of the ranges (SI):
// - ship.roll, ship.pitch: +-90 deg; beyond it the deck is on its side or upside down.
// - rates +-2 rad/s (115 deg/s) and angular accelerations +-20 rad/s2: ten or more times a frigate's
//   largest in sea state 8 (MOTION.md: about 10 deg/s and 15 deg/s2); past them the centripetal and
//   tangential loads of a spot tens of metres off the axis exceed the linear-acceleration bound.
// - linear accelerations +-5 g: a ship's deck sees below 1 g in any sea (MOTION.md); at -1 g vertical the
//   helicopter is already weightless (status airborne), 5 g is far past anything a deck carries.
// - wind.speed [0, 200] m/s (389 kt): past any hurricane gust; the earlier robustness work promised
//   finite answers with the right status up to 200 m/s.
// - directions and heading +-720 deg: two turns either way (angles wrap; a larger angle is a unit mistake
//   and loses digits in sin and cos).
// - rotor.thrust [-1e6, 1e6] N: 17 times the SH-2F's weight either way.
// - deck.friction [0, 2]: no tyre on a deck reaches 1.5 (reference analysis: 0.15 oily to 0.7 dry).
// - deck.frictionEfficiency (0, 1]: eta scales the friction the tyres use; 1 is plain Coulomb.
// - spot.x, y, z +-500 m: longer than any ship.
// - dynamic.stepSize [1e-6, 0.01] s and landing.sinkRate [0, 10] m/s: the dynamic mode's
//   ([`STEP_RANGE_S`], [`SINK_RATE_RANGE_MPS`]).
// - deck.edgeForward, Aft, Port, Starboard [0.01, 500] m ([`EDGE_RANGE_M`]).
// - aircraft.mass > 0; its upper bound is the aircraft's gear stability limit, checked by the model.
declare_fields! {
    RotorState [] => "rotor.state", "", "rotor state", Kind::Code(Codes::of::<RotorState>());
    /// The FMU's `slide.criterion` ([`SlideCriterion`]).
    SlideCriterion [] => "slide.criterion", "", "slide criterion", Kind::Code(Codes::of::<SlideCriterion>());
    Friction [config.friction] => "deck.friction", "1", "deck friction", closed(0.0, 2.0, "in [0, 2]");
    FrictionEfficiency [config.friction_efficiency] =>
        "deck.frictionEfficiency", "1", "friction-utilisation factor", above(0.0, 1.0, "in (0, 1]");
    Heading [config.heading_rad] => "aircraft.heading", "rad", "helicopter heading on deck",
        closed(-2.0 * TAU, 2.0 * TAU, "within +-4 pi rad (720 deg)");
    BladeAzimuth [config.blade_azimuth_rad] => "rotor.bladeAzimuth", "rad", "blade azimuth",
        closed(-2.0 * TAU, 2.0 * TAU, "within +-4 pi rad (720 deg)");
    SpotX [config.spot_m.x] => "spot.x", "m", "spot x", closed(-500.0, 500.0, "within +-500 m");
    SpotY [config.spot_m.y] => "spot.y", "m", "spot y", closed(-500.0, 500.0, "within +-500 m");
    SpotZ [config.spot_m.z] => "spot.z", "m", "spot z", closed(-500.0, 500.0, "within +-500 m");
    /// The FMU's `model.mode` ([`ModeKind`]).
    ModelMode [] => "model.mode", "", "model mode", Kind::Code(Codes::of::<ModeKind>());
    DynamicStepSize [dynamic.step_s] => "dynamic.stepSize", "s", "dynamic-mode internal step",
        closed(STEP_RANGE_S.0, STEP_RANGE_S.1, "in [1e-6, 0.01] s");
    SinkRate [dynamic.sink_rate_mps] => "landing.sinkRate", "m/s", "touchdown sink rate",
        closed(SINK_RATE_RANGE_MPS.0, SINK_RATE_RANGE_MPS.1, "in [0, 10] m/s");
    /// The landing spot's distances to the deck's edges.
    DeckEdgeForward [edges.forward_m] => "deck.edgeForward", "m", "landing spot to the deck's forward edge",
        closed(EDGE_RANGE_M.0, EDGE_RANGE_M.1, "in [0.01, 500] m (a positive distance)");
    DeckEdgeAft [edges.aft_m] => "deck.edgeAft", "m", "landing spot to the deck's aft edge",
        closed(EDGE_RANGE_M.0, EDGE_RANGE_M.1, "in [0.01, 500] m (a positive distance)");
    DeckEdgePort [edges.port_m] => "deck.edgePort", "m", "landing spot to the deck's port edge",
        closed(EDGE_RANGE_M.0, EDGE_RANGE_M.1, "in [0.01, 500] m (a positive distance)");
    DeckEdgeStarboard [edges.starboard_m] => "deck.edgeStarboard", "m", "landing spot to the deck's starboard edge",
        closed(EDGE_RANGE_M.0, EDGE_RANGE_M.1, "in [0.01, 500] m (a positive distance)");
    ShipRoll [deck.roll_rad] => "ship.roll", "rad", "ship roll",
        closed(-FRAC_PI_2, FRAC_PI_2, "within +-pi/2 rad (90 deg)");
    ShipPitch [deck.pitch_rad] => "ship.pitch", "rad", "ship pitch",
        closed(-FRAC_PI_2, FRAC_PI_2, "within +-pi/2 rad (90 deg)");
    ShipRollRate [deck.roll_rate_radps] => "ship.rollRate", "rad/s", "ship roll rate",
        closed(-2.0, 2.0, "within +-2 rad/s");
    ShipPitchRate [deck.pitch_rate_radps] => "ship.pitchRate", "rad/s", "ship pitch rate",
        closed(-2.0, 2.0, "within +-2 rad/s");
    ShipRollAccel [deck.roll_accel_radps2] => "ship.rollAccel", "rad/s2", "ship roll acceleration",
        closed(-20.0, 20.0, "within +-20 rad/s2");
    ShipPitchAccel [deck.pitch_accel_radps2] => "ship.pitchAccel", "rad/s2", "ship pitch acceleration",
        closed(-20.0, 20.0, "within +-20 rad/s2");
    ShipAccelX [deck.accel_deck_mps2.x] => "ship.accelX", "m/s2", "deck acceleration x",
        closed(-5.0 * G, 5.0 * G, "within +-5 g (49.03325 m/s2)");
    ShipAccelY [deck.accel_deck_mps2.y] => "ship.accelY", "m/s2", "deck acceleration y",
        closed(-5.0 * G, 5.0 * G, "within +-5 g (49.03325 m/s2)");
    ShipAccelZ [deck.accel_deck_mps2.z] => "ship.accelZ", "m/s2", "deck acceleration z",
        closed(-5.0 * G, 5.0 * G, "within +-5 g (49.03325 m/s2)");
    WindSpeed [deck.wind_speed_mps] => "wind.speed", "m/s", "wind speed", closed(0.0, 200.0, "in [0, 200] m/s");
    WindDirection [deck.wind_direction_rad] => "wind.direction", "rad", "wind direction",
        closed(-2.0 * TAU, 2.0 * TAU, "within +-4 pi rad (720 deg)");
    RotorThrust [deck.rotor_thrust_n] => "rotor.thrust", "N", "rotor thrust", closed(-1e6, 1e6, "within +-1e6 N");
    Mass [] => "aircraft.mass", "kg", "aircraft mass", above(0.0, f64::INFINITY, "finite and > 0 (kg)");
    TailWheelLocked [] => "tailWheel.locked", "", "tail wheel lock", Kind::Flag;
    Lashed [] => "securing.lashed", "", "lashings in force", Kind::Flag;
    DifferentiateAngles [] => "ship.differentiateAngles", "", "rates derived from the angles", Kind::Flag;
    OutputLimits [] => "output.limits", "", "limit angles computed", Kind::Flag;
}

/// How many Real fields `owner` holds.
const fn count(owner: Owner) -> usize {
    let (mut i, mut n) = (0, 0);
    while i < DECLARED.len() {
        if DECLARED[i].owner as u8 == owner as u8 {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The Real fields `owner` holds, in the declaration's order.
const fn owned<const N: usize>(owner: Owner) -> [Field; N] {
    let mut out = [Field::ALL[0]; N];
    let (mut i, mut k) = (0, 0);
    while i < DECLARED.len() {
        if DECLARED[i].owner as u8 == owner as u8 {
            out[k] = DECLARED[i].field;
            k += 1;
        }
        i += 1;
    }
    out
}

const fn bounded(spec: &Spec) -> bool {
    matches!(spec.kind, Kind::Real(r) if r.max < f64::INFINITY)
}

const N_BOUNDED: usize = {
    let (mut i, mut n) = (0, 0);
    while i < DECLARED.len() {
        if bounded(&DECLARED[i]) {
            n += 1;
        }
        i += 1;
    }
    n
};

/// A declared range with both ends, and its field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub field: Field,
    pub min: f64,
    pub max: f64,
    /// `min` itself is refused.
    pub min_open: bool,
    /// The range in words, for the refusal (`expected ...`).
    pub expected: &'static str,
}

/// Every Real input and parameter with a range of two ends (SI), from the declaration: what
/// modelDescription.xml declares as `min`/`max` (tests/bounds.rs, tests/fields.rs).
pub const BOUNDS: [Bound; N_BOUNDED] = {
    let mut out = [Bound { field: Field::ALL[0], min: 0.0, max: 0.0, min_open: false, expected: "" }; N_BOUNDED];
    let (mut i, mut k) = (0, 0);
    while i < DECLARED.len() {
        if let Kind::Real(r) = DECLARED[i].kind {
            if bounded(&DECLARED[i]) {
                out[k] = Bound {
                    field: DECLARED[i].field,
                    min: r.min,
                    max: r.max,
                    min_open: r.min_open,
                    expected: r.expected,
                };
                k += 1;
            }
        }
        i += 1;
    }
    out
};

/// The declared range of `field`, if it has two ends.
pub fn bound(field: Field) -> Option<&'static Bound> {
    BOUNDS.iter().find(|b| b.field == field)
}

/// Refuses a value `field` does not take (outside its declared range, NaN included).
pub fn in_bounds(field: Field, value: f64) -> Result<(), InputError> {
    field.spec().check(value)
}

/// The declaration's rows, in [`Field::ALL`]'s order.
pub const SPECS: &[Spec] = &DECLARED;

impl Field {
    /// Its row of the declaration.
    pub const fn spec(self) -> &'static Spec {
        &SPECS[self as usize]
    }

    /// The deck-motion fields of [`DeckState`], in its order (what a ship-motion record carries: the
    /// deck's `ship.*` variables).
    pub const DECK_MOTION: [Field; 9] = {
        let mut out = [Field::ALL[0]; 9];
        let (mut i, mut k) = (0, 0);
        while i < DeckState::FIELDS.len() {
            let spec = &DECLARED[DeckState::FIELDS[i] as usize];
            if starts_with(spec.variable, "ship.") {
                out[k] = spec.field;
                k += 1;
            }
            i += 1;
        }
        assert!(k == 9, "nine deck-motion inputs");
        out
    };

    /// What the quantity is and its SI unit, for messages that have no interface name at hand.
    pub fn describe(self) -> Cow<'static, str> {
        let s = self.spec();
        match s.unit {
            "" | "1" => Cow::Borrowed(s.what),
            unit => Cow::Owned(format!("{} ({unit})", s.what)),
        }
    }
}

const fn starts_with(s: &str, prefix: &str) -> bool {
    let (s, p) = (s.as_bytes(), prefix.as_bytes());
    if s.len() < p.len() {
        return false;
    }
    let mut i = 0;
    while i < p.len() {
        if s[i] != p[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Parameters that change rarely (FMU parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Tyre-deck friction coefficient `mu`.
    pub friction: f64,
    /// Friction-utilisation factor `eta` in (0, 1].
    pub friction_efficiency: f64,
    /// `psi_AS`: helicopter axis from the ship's, + nose to port, rad.
    pub heading_rad: f64,
    pub rotor: RotorState,
    /// `psi_BA`: stopped blade no. 1 from the nose, + toward port, rad.
    pub blade_azimuth_rad: f64,
    /// Locked tail wheel carries side force; castoring carries none.
    pub tail_wheel_locked: bool,
    /// Landing spot relative to the motion-measurement point, deck axes, m.
    pub spot_m: Vector3<f64>,
    /// The aircraft file's lashings are in force (MODEL.md section 10); false: the helicopter stands free.
    pub lashed: bool,
    /// The slide criterion (the FMU's `slide.criterion`); `None`: the aircraft file's
    /// ([`super::Aircraft::slide_criterion`]).
    pub slide_criterion: Option<SlideCriterion>,
}

impl Config {
    /// The reference analysis's case: worn deck (0.5), the aircraft file's eta, heading 0, rotor turning,
    /// tail wheel locked, spot at the measurement point.
    pub fn reference(friction_efficiency: f64) -> Config {
        Config {
            friction: 0.5,
            friction_efficiency,
            heading_rad: 0.0,
            rotor: RotorState::Turning,
            blade_azimuth_rad: 0.0,
            tail_wheel_locked: true,
            spot_m: Vector3::zeros(),
            lashed: false,
            slide_criterion: None,
        }
    }
}

/// Ship motion, wind and collective at one instant (FMU inputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeckState {
    /// `phi`, + starboard side down.
    pub roll_rad: f64,
    /// `theta`, + bow down.
    pub pitch_rad: f64,
    pub roll_rate_radps: f64,
    pub pitch_rate_radps: f64,
    pub roll_accel_radps2: f64,
    pub pitch_accel_radps2: f64,
    /// Deck linear acceleration at the measurement point, deck axes, gravity excluded (+y to port).
    pub accel_deck_mps2: Vector3<f64>,
    /// Relative wind over the deck.
    pub wind_speed_mps: f64,
    /// Where the wind comes from, from the bow, + toward port.
    pub wind_direction_rad: f64,
    /// Collective thrust along the shaft (turning rotor only).
    pub rotor_thrust_n: f64,
}

/// An input or parameter outside its range: which quantity and its SI value (a code as its `f64`).
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub field: Field,
    pub value: f64,
}

impl InputError {
    /// What the field's declaration accepts, in words.
    pub fn expected(&self) -> Cow<'static, str> {
        self.field.spec().expected()
    }
}

impl fmt::Display for InputError {
    /// Without an interface's names: the FMI layer and the command line word it their own way.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is refused: expected {}", self.field.describe(), self.value, self.expected())
    }
}

impl std::error::Error for InputError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_owner_holds_its_declared_fields_and_refuses_outside_their_ranges() {
        let mut d = DeckState::default();
        for (k, f) in DeckState::FIELDS.into_iter().enumerate() {
            *d.get_mut(f).expect("a deck field") = k as f64 * 0.01;
        }
        assert_eq!(d.get(Field::ShipAccelY), Some(0.07));
        assert_eq!(d.accel_deck_mps2.y, 0.07);
        assert_eq!(d.get(Field::Friction), None);
        assert_eq!(Field::DECK_MOTION[8], Field::ShipAccelZ);
        let cfg = Config { friction_efficiency: 0.0, ..Config::reference(0.7) };
        assert_eq!(cfg.validate().unwrap_err().field, Field::FrictionEfficiency);
        assert!(Config::reference(1.0).validate().is_ok());
        assert_eq!(DeckEdges { aft_m: 0.0, ..DeckEdges::FRIGATE }.validate().unwrap_err().field, Field::DeckEdgeAft);
        assert_eq!(Field::Heading.describe(), "helicopter heading on deck (rad)");
        assert_eq!(Field::Friction.describe(), "deck friction");
        assert_eq!(BOUNDS.len(), 25);
    }
}
