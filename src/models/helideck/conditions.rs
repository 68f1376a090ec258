//! The inputs of one solve: configuration (the FMU's parameters) and the deck state at an instant
//! (the FMU's inputs). SI units, MODEL.md section 2 signs.

use nalgebra::Vector3;
use std::f64::consts::{FRAC_PI_2, TAU};
use std::fmt;

use super::aero::RotorState;
use super::slide::SlideCriterion;

use super::frames::STANDARD_GRAVITY as G;

/// A declared range: where the model stops meaning anything. modelDescription.xml declares the same
/// `min`/`max` (tests/bounds.rs holds them equal), the FMU refuses a value outside at fmi2Set* and the
/// command line refuses the options that feed it (exit 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub field: Field,
    pub min: f64,
    pub max: f64,
    /// The range in words, for the refusal (`expected ...`).
    pub expected: &'static str,
}

/// Every bounded input and parameter (SI). Origins:
/// - ship.roll, ship.pitch: +-90 deg; beyond it the deck is on its side or upside down.
/// - rates +-2 rad/s (115 deg/s) and angular accelerations +-20 rad/s2: ten or more times a frigate's
///   largest in sea state 8 (MOTION.md: about 10 deg/s and 15 deg/s2); past them the centripetal and
///   tangential loads of a spot tens of metres off the axis exceed the linear-acceleration bound.
/// - linear accelerations +-5 g: a ship's deck sees below 1 g in any sea (MOTION.md); at -1 g vertical the
///   helicopter is already weightless (status airborne), 5 g is far past anything a deck carries.
/// - wind.speed [0, 200] m/s (389 kt): past any hurricane gust; the earlier robustness work promised
///   finite answers with the right status up to 200 m/s.
/// - directions and heading +-720 deg: two turns either way (angles wrap; a larger angle is a unit mistake
///   and loses digits in sin and cos).
/// - rotor.thrust [-1e6, 1e6] N: 17 times the SH-2F's weight either way.
/// - deck.friction [0, 2]: no tyre on a deck reaches 1.5 (reference analysis: 0.15 oily to 0.7 dry).
/// - spot.x, y, z +-500 m: longer than any ship.
/// - dynamic.stepSize [1e-6, 0.01] s and landing.sinkRate [0, 10] m/s: the dynamic mode's
///   ([`super::dynamic::STEP_RANGE_S`], [`super::dynamic::SINK_RATE_RANGE_MPS`]).
/// - deck.edgeForward, Aft, Port, Starboard [0.01, 500] m ([`super::dynamic::EDGE_RANGE_M`]).
pub const BOUNDS: [Bound; 25] = [
    Bound { field: Field::ShipRoll, min: -FRAC_PI_2, max: FRAC_PI_2, expected: "within +-pi/2 rad (90 deg)" },
    Bound { field: Field::ShipPitch, min: -FRAC_PI_2, max: FRAC_PI_2, expected: "within +-pi/2 rad (90 deg)" },
    Bound { field: Field::ShipRollRate, min: -2.0, max: 2.0, expected: "within +-2 rad/s" },
    Bound { field: Field::ShipPitchRate, min: -2.0, max: 2.0, expected: "within +-2 rad/s" },
    Bound { field: Field::ShipRollAccel, min: -20.0, max: 20.0, expected: "within +-20 rad/s2" },
    Bound { field: Field::ShipPitchAccel, min: -20.0, max: 20.0, expected: "within +-20 rad/s2" },
    Bound { field: Field::ShipAccelX, min: -5.0 * G, max: 5.0 * G, expected: "within +-5 g (49.03325 m/s2)" },
    Bound { field: Field::ShipAccelY, min: -5.0 * G, max: 5.0 * G, expected: "within +-5 g (49.03325 m/s2)" },
    Bound { field: Field::ShipAccelZ, min: -5.0 * G, max: 5.0 * G, expected: "within +-5 g (49.03325 m/s2)" },
    Bound { field: Field::WindSpeed, min: 0.0, max: 200.0, expected: "in [0, 200] m/s" },
    Bound { field: Field::WindDirection, min: -2.0 * TAU, max: 2.0 * TAU, expected: "within +-4 pi rad (720 deg)" },
    Bound { field: Field::RotorThrust, min: -1e6, max: 1e6, expected: "within +-1e6 N" },
    Bound { field: Field::Friction, min: 0.0, max: 2.0, expected: "in [0, 2]" },
    Bound { field: Field::FrictionEfficiency, min: 0.0, max: 1.0, expected: "in (0, 1]" },
    Bound { field: Field::Heading, min: -2.0 * TAU, max: 2.0 * TAU, expected: "within +-4 pi rad (720 deg)" },
    Bound { field: Field::BladeAzimuth, min: -2.0 * TAU, max: 2.0 * TAU, expected: "within +-4 pi rad (720 deg)" },
    Bound { field: Field::SpotX, min: -500.0, max: 500.0, expected: "within +-500 m" },
    Bound { field: Field::SpotY, min: -500.0, max: 500.0, expected: "within +-500 m" },
    Bound { field: Field::SpotZ, min: -500.0, max: 500.0, expected: "within +-500 m" },
    Bound {
        field: Field::DynamicStepSize,
        min: super::dynamic::STEP_RANGE_S.0,
        max: super::dynamic::STEP_RANGE_S.1,
        expected: "in [1e-6, 0.01] s",
    },
    Bound {
        field: Field::SinkRate,
        min: super::dynamic::SINK_RATE_RANGE_MPS.0,
        max: super::dynamic::SINK_RATE_RANGE_MPS.1,
        expected: "in [0, 10] m/s",
    },
    edge_bound(Field::DeckEdgeForward),
    edge_bound(Field::DeckEdgeAft),
    edge_bound(Field::DeckEdgePort),
    edge_bound(Field::DeckEdgeStarboard),
];

/// A deck edge's declared range ([`super::dynamic::EDGE_RANGE_M`]).
const fn edge_bound(field: Field) -> Bound {
    Bound {
        field,
        min: super::dynamic::EDGE_RANGE_M.0,
        max: super::dynamic::EDGE_RANGE_M.1,
        expected: "in [0.01, 500] m (a positive distance)",
    }
}

/// The declared range of `field`, if it has one.
pub fn bound(field: Field) -> Option<&'static Bound> {
    BOUNDS.iter().find(|b| b.field == field)
}

/// Refuses a value outside its declared range, NaN included.
pub fn in_bounds(field: Field, value: f64) -> Result<(), InputError> {
    match bound(field) {
        Some(b) => check(field, value, value >= b.min && value <= b.max, b.expected),
        None => check(field, value, true, "finite"),
    }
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

    /// Refuses values outside their declared range ([`BOUNDS`]), naming the field.
    pub fn validate(&self) -> Result<(), InputError> {
        in_bounds(Field::Friction, self.friction)?;
        check(
            Field::FrictionEfficiency,
            self.friction_efficiency,
            self.friction_efficiency > 0.0 && self.friction_efficiency <= 1.0,
            "in (0, 1]",
        )?;
        in_bounds(Field::Heading, self.heading_rad)?;
        in_bounds(Field::BladeAzimuth, self.blade_azimuth_rad)?;
        for (field, v) in [Field::SpotX, Field::SpotY, Field::SpotZ].into_iter().zip(self.spot_m.iter()) {
            in_bounds(field, *v)?;
        }
        Ok(())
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

impl DeckState {
    /// Refuses inputs outside their declared range ([`BOUNDS`]; NaN and infinities included), naming the
    /// field.
    pub fn validate(&self) -> Result<(), InputError> {
        let v = [
            (Field::ShipRoll, self.roll_rad),
            (Field::ShipPitch, self.pitch_rad),
            (Field::ShipRollRate, self.roll_rate_radps),
            (Field::ShipPitchRate, self.pitch_rate_radps),
            (Field::ShipRollAccel, self.roll_accel_radps2),
            (Field::ShipPitchAccel, self.pitch_accel_radps2),
            (Field::ShipAccelX, self.accel_deck_mps2.x),
            (Field::ShipAccelY, self.accel_deck_mps2.y),
            (Field::ShipAccelZ, self.accel_deck_mps2.z),
            (Field::WindSpeed, self.wind_speed_mps),
            (Field::WindDirection, self.wind_direction_rad),
            (Field::RotorThrust, self.rotor_thrust_n),
        ];
        for (field, x) in v {
            in_bounds(field, x)?;
        }
        Ok(())
    }
}

/// A quantity of the model's inputs, named by what it is, not by an interface's spelling: the FMI layer
/// maps it to its variable name, the command line to its option or column (each in its own units).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Field {
    ShipRoll,
    ShipPitch,
    ShipRollRate,
    ShipPitchRate,
    ShipRollAccel,
    ShipPitchAccel,
    ShipAccelX,
    ShipAccelY,
    ShipAccelZ,
    WindSpeed,
    WindDirection,
    RotorThrust,
    Friction,
    FrictionEfficiency,
    Heading,
    RotorState,
    BladeAzimuth,
    SpotX,
    SpotY,
    SpotZ,
    Mass,
    /// The FMU's `model.mode` (1 quasi-steady, 2 dynamic).
    ModelMode,
    DynamicStepSize,
    SinkRate,
    /// The FMU's `slide.criterion` (1 lumped, 2 tyres).
    SlideCriterion,
    /// The landing spot's distances to the deck's edges (the FMU's `deck.edge*`).
    DeckEdgeForward,
    DeckEdgeAft,
    DeckEdgePort,
    DeckEdgeStarboard,
}

impl Field {
    /// The deck-motion fields of [`DeckState`], in its order (what a ship-motion record carries).
    pub const DECK_MOTION: [Field; 9] = [
        Field::ShipRoll,
        Field::ShipPitch,
        Field::ShipRollRate,
        Field::ShipPitchRate,
        Field::ShipRollAccel,
        Field::ShipPitchAccel,
        Field::ShipAccelX,
        Field::ShipAccelY,
        Field::ShipAccelZ,
    ];

    /// What the quantity is and its SI unit, for messages that have no interface name at hand.
    pub fn describe(self) -> &'static str {
        match self {
            Field::ShipRoll => "ship roll (rad)",
            Field::ShipPitch => "ship pitch (rad)",
            Field::ShipRollRate => "ship roll rate (rad/s)",
            Field::ShipPitchRate => "ship pitch rate (rad/s)",
            Field::ShipRollAccel => "ship roll acceleration (rad/s2)",
            Field::ShipPitchAccel => "ship pitch acceleration (rad/s2)",
            Field::ShipAccelX => "deck acceleration x (m/s2)",
            Field::ShipAccelY => "deck acceleration y (m/s2)",
            Field::ShipAccelZ => "deck acceleration z (m/s2)",
            Field::WindSpeed => "wind speed (m/s)",
            Field::WindDirection => "wind direction (rad)",
            Field::RotorThrust => "rotor thrust (N)",
            Field::Friction => "deck friction",
            Field::FrictionEfficiency => "friction-utilisation factor",
            Field::Heading => "helicopter heading on deck (rad)",
            Field::RotorState => "rotor state",
            Field::BladeAzimuth => "blade azimuth (rad)",
            Field::SpotX => "spot x (m)",
            Field::SpotY => "spot y (m)",
            Field::SpotZ => "spot z (m)",
            Field::Mass => "aircraft mass (kg)",
            Field::ModelMode => "model mode",
            Field::DynamicStepSize => "dynamic-mode internal step (s)",
            Field::SinkRate => "touchdown sink rate (m/s)",
            Field::SlideCriterion => "slide criterion",
            Field::DeckEdgeForward => "landing spot to the deck's forward edge (m)",
            Field::DeckEdgeAft => "landing spot to the deck's aft edge (m)",
            Field::DeckEdgePort => "landing spot to the deck's port edge (m)",
            Field::DeckEdgeStarboard => "landing spot to the deck's starboard edge (m)",
        }
    }
}

impl DeckState {
    /// The value of one deck-motion or wind field (`None` for a configuration field).
    pub fn get(&self, field: Field) -> Option<f64> {
        Some(match field {
            Field::ShipRoll => self.roll_rad,
            Field::ShipPitch => self.pitch_rad,
            Field::ShipRollRate => self.roll_rate_radps,
            Field::ShipPitchRate => self.pitch_rate_radps,
            Field::ShipRollAccel => self.roll_accel_radps2,
            Field::ShipPitchAccel => self.pitch_accel_radps2,
            Field::ShipAccelX => self.accel_deck_mps2.x,
            Field::ShipAccelY => self.accel_deck_mps2.y,
            Field::ShipAccelZ => self.accel_deck_mps2.z,
            Field::WindSpeed => self.wind_speed_mps,
            Field::WindDirection => self.wind_direction_rad,
            Field::RotorThrust => self.rotor_thrust_n,
            _ => return None,
        })
    }
}

/// An input or parameter outside its range: which quantity (SI value) and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub field: Field,
    pub value: f64,
    pub expected: &'static str,
}

impl fmt::Display for InputError {
    /// Without an interface's names: the FMI layer and the command line word it their own way.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is refused: expected {}", self.field.describe(), self.value, self.expected)
    }
}

impl std::error::Error for InputError {}

fn check(field: Field, value: f64, ok: bool, expected: &'static str) -> Result<(), InputError> {
    if ok && value.is_finite() { Ok(()) } else { Err(InputError { field, value, expected }) }
}
