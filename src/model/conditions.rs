//! The inputs of one solve: configuration (the FMU's parameters) and the deck state at an instant
//! (the FMU's inputs). SI units, MODEL.md section 2 signs.

use nalgebra::Vector3;
use std::f64::consts::{FRAC_PI_2, TAU};
use std::fmt;

use super::aero::RotorState;

use super::frames::STANDARD_GRAVITY as G;

/// A declared range: where the model stops meaning anything. modelDescription.xml declares the same
/// `min`/`max` (tests/bounds.rs holds them equal), the FMU refuses a value outside at fmi2Set* and the
/// command line refuses the options that feed it (exit 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub variable: &'static str,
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
pub const BOUNDS: [Bound; 19] = [
    Bound { variable: "ship.roll", min: -FRAC_PI_2, max: FRAC_PI_2, expected: "within +-pi/2 rad (90 deg)" },
    Bound { variable: "ship.pitch", min: -FRAC_PI_2, max: FRAC_PI_2, expected: "within +-pi/2 rad (90 deg)" },
    Bound { variable: "ship.rollRate", min: -2.0, max: 2.0, expected: "within +-2 rad/s" },
    Bound { variable: "ship.pitchRate", min: -2.0, max: 2.0, expected: "within +-2 rad/s" },
    Bound { variable: "ship.rollAccel", min: -20.0, max: 20.0, expected: "within +-20 rad/s2" },
    Bound { variable: "ship.pitchAccel", min: -20.0, max: 20.0, expected: "within +-20 rad/s2" },
    Bound { variable: "ship.accelX", min: -5.0 * G, max: 5.0 * G, expected: "within +-5 g (49.03325 m/s2)" },
    Bound { variable: "ship.accelY", min: -5.0 * G, max: 5.0 * G, expected: "within +-5 g (49.03325 m/s2)" },
    Bound { variable: "ship.accelZ", min: -5.0 * G, max: 5.0 * G, expected: "within +-5 g (49.03325 m/s2)" },
    Bound { variable: "wind.speed", min: 0.0, max: 200.0, expected: "in [0, 200] m/s" },
    Bound { variable: "wind.direction", min: -2.0 * TAU, max: 2.0 * TAU, expected: "within +-4 pi rad (720 deg)" },
    Bound { variable: "rotor.thrust", min: -1e6, max: 1e6, expected: "within +-1e6 N" },
    Bound { variable: "deck.friction", min: 0.0, max: 2.0, expected: "in [0, 2]" },
    Bound { variable: "deck.frictionEfficiency", min: 0.0, max: 1.0, expected: "in (0, 1]" },
    Bound { variable: "aircraft.heading", min: -2.0 * TAU, max: 2.0 * TAU, expected: "within +-4 pi rad (720 deg)" },
    Bound { variable: "rotor.bladeAzimuth", min: -2.0 * TAU, max: 2.0 * TAU, expected: "within +-4 pi rad (720 deg)" },
    Bound { variable: "spot.x", min: -500.0, max: 500.0, expected: "within +-500 m" },
    Bound { variable: "spot.y", min: -500.0, max: 500.0, expected: "within +-500 m" },
    Bound { variable: "spot.z", min: -500.0, max: 500.0, expected: "within +-500 m" },
];

/// The declared range of `variable`, if it has one.
pub fn bound(variable: &str) -> Option<&'static Bound> {
    BOUNDS.iter().find(|b| b.variable == variable)
}

/// Refuses a value outside its declared range, NaN included.
fn in_bounds(variable: &'static str, value: f64) -> Result<(), InputError> {
    match bound(variable) {
        Some(b) => check(variable, value, value >= b.min && value <= b.max, b.expected),
        None => check(variable, value, true, "finite"),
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
        }
    }

    /// Refuses values outside their declared range ([`BOUNDS`]), naming the parameter.
    pub fn validate(&self) -> Result<(), InputError> {
        in_bounds("deck.friction", self.friction)?;
        check(
            "deck.frictionEfficiency",
            self.friction_efficiency,
            self.friction_efficiency > 0.0 && self.friction_efficiency <= 1.0,
            "in (0, 1]",
        )?;
        in_bounds("aircraft.heading", self.heading_rad)?;
        in_bounds("rotor.bladeAzimuth", self.blade_azimuth_rad)?;
        for (name, v) in ["spot.x", "spot.y", "spot.z"].into_iter().zip(self.spot_m.iter()) {
            in_bounds(name, *v)?;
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
    /// FMU input.
    pub fn validate(&self) -> Result<(), InputError> {
        let v = [
            ("ship.roll", self.roll_rad),
            ("ship.pitch", self.pitch_rad),
            ("ship.rollRate", self.roll_rate_radps),
            ("ship.pitchRate", self.pitch_rate_radps),
            ("ship.rollAccel", self.roll_accel_radps2),
            ("ship.pitchAccel", self.pitch_accel_radps2),
            ("ship.accelX", self.accel_deck_mps2.x),
            ("ship.accelY", self.accel_deck_mps2.y),
            ("ship.accelZ", self.accel_deck_mps2.z),
            ("wind.speed", self.wind_speed_mps),
            ("wind.direction", self.wind_direction_rad),
            ("rotor.thrust", self.rotor_thrust_n),
        ];
        for (name, x) in v {
            in_bounds(name, x)?;
        }
        Ok(())
    }
}

/// An input or parameter outside its range.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub variable: &'static str,
    pub value: f64,
    pub expected: &'static str,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is refused: expected {}", self.variable, self.value, self.expected)
    }
}

impl std::error::Error for InputError {}

fn check(variable: &'static str, value: f64, ok: bool, expected: &'static str) -> Result<(), InputError> {
    if ok && value.is_finite() { Ok(()) } else { Err(InputError { variable, value, expected }) }
}
