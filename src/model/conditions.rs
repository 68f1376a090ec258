//! The inputs of one solve: configuration (the FMU's parameters) and the deck state at an instant
//! (the FMU's inputs). SI units, MODEL.md section 2 signs.

use nalgebra::Vector3;
use std::fmt;

use super::aero::RotorState;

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

    /// Refuses values outside their physical range, naming the parameter.
    pub fn validate(&self) -> Result<(), InputError> {
        check("deck.friction", self.friction, self.friction.is_finite() && self.friction >= 0.0, ">= 0")?;
        check(
            "deck.frictionEfficiency",
            self.friction_efficiency,
            self.friction_efficiency > 0.0 && self.friction_efficiency <= 1.0,
            "in (0, 1]",
        )?;
        check("aircraft.heading", self.heading_rad, self.heading_rad.is_finite(), "finite")?;
        check("rotor.bladeAzimuth", self.blade_azimuth_rad, self.blade_azimuth_rad.is_finite(), "finite")?;
        for (name, v) in ["spot.x", "spot.y", "spot.z"].iter().zip(self.spot_m.iter()) {
            check(name, *v, v.is_finite(), "finite")?;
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
    /// Refuses non-finite inputs (and a negative wind speed), naming the FMU input.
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
            ("wind.direction", self.wind_direction_rad),
            ("rotor.thrust", self.rotor_thrust_n),
        ];
        for (name, x) in v {
            check(name, x, x.is_finite(), "finite")?;
        }
        check(
            "wind.speed",
            self.wind_speed_mps,
            self.wind_speed_mps.is_finite() && self.wind_speed_mps >= 0.0,
            "finite and >= 0",
        )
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
