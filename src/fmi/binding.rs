//! Where the FMU's variables meet the model's API: copies values between the variable table's slots
//! and `Config` / `DeckState` / `Assessment`. No physics here: every number comes from or goes to the
//! model unchanged (SI both sides).

use crate::model::{Aircraft, Assessment, Config, DeckState, InputError, LimitAngles, RotorState};
use nalgebra::Vector3;

use super::variables::{Values, slot};

/// The parameters as a model configuration, validated (the error names the FMU variable).
pub fn config(v: &Values) -> Result<Config, InputError> {
    let code = v.integer[slot::ROTOR_STATE];
    let rotor = RotorState::from_code(code).ok_or(InputError {
        variable: "rotor.state",
        value: f64::from(code),
        expected: "1 (turning), 2 (stopped) or 3 (folded)",
    })?;
    let cfg = Config {
        friction: v.real[slot::DECK_FRICTION],
        friction_efficiency: v.real[slot::DECK_FRICTION_EFFICIENCY],
        heading_rad: v.real[slot::AIRCRAFT_HEADING],
        rotor,
        blade_azimuth_rad: v.real[slot::ROTOR_BLADE_AZIMUTH],
        tail_wheel_locked: v.boolean[slot::TAIL_WHEEL_LOCKED],
        spot_m: Vector3::new(v.real[slot::SPOT_X], v.real[slot::SPOT_Y], v.real[slot::SPOT_Z]),
    };
    cfg.validate()?;
    Ok(cfg)
}

/// The inputs as a deck state (not yet validated: see [`DeckState::validate`]).
pub fn deck(v: &Values) -> DeckState {
    DeckState {
        roll_rad: v.real[slot::SHIP_ROLL],
        pitch_rad: v.real[slot::SHIP_PITCH],
        roll_rate_radps: v.real[slot::SHIP_ROLL_RATE],
        pitch_rate_radps: v.real[slot::SHIP_PITCH_RATE],
        roll_accel_radps2: v.real[slot::SHIP_ROLL_ACCEL],
        pitch_accel_radps2: v.real[slot::SHIP_PITCH_ACCEL],
        accel_deck_mps2: Vector3::new(
            v.real[slot::SHIP_ACCEL_X],
            v.real[slot::SHIP_ACCEL_Y],
            v.real[slot::SHIP_ACCEL_Z],
        ),
        wind_speed_mps: v.real[slot::WIND_SPEED],
        wind_direction_rad: v.real[slot::WIND_DIRECTION],
        rotor_thrust_n: v.real[slot::ROTOR_THRUST],
    }
}

pub fn mass_kg(v: &Values) -> f64 {
    v.real[slot::AIRCRAFT_MASS]
}

/// The aircraft at the `aircraft.mass` parameter, or the refusal naming it.
pub fn aircraft_at_mass(base: &Aircraft, v: &Values) -> Result<Aircraft, InputError> {
    let m = mass_kg(v);
    base.with_mass_kg(m).map_err(|_| InputError {
        variable: "aircraft.mass",
        value: m,
        expected: "finite and > 0 (kg)",
    })
}

pub fn differentiate_angles(v: &Values) -> bool {
    v.boolean[slot::SHIP_DIFFERENTIATE_ANGLES]
}

pub fn limits_on(v: &Values) -> bool {
    v.boolean[slot::OUTPUT_LIMITS]
}

/// Every input and parameter in range (the aircraft mass included).
pub fn validate(base: &Aircraft, v: &Values) -> Result<(), InputError> {
    config(v)?;
    deck(v).validate()?;
    if !(mass_kg(v).is_finite() && mass_kg(v) > 0.0) {
        aircraft_at_mass(base, v)?;
    }
    Ok(())
}

/// Writes one assessment (and the limit angles, when computed) into the output slots.
pub fn write_outputs(v: &mut Values, a: &Assessment, limits: Option<&LimitAngles>) {
    let f = &a.gear_force_n;
    let r = &mut v.real;
    r[slot::GEAR_RIGHT_NORMAL_FORCE] = f[0].z;
    r[slot::GEAR_LEFT_NORMAL_FORCE] = f[1].z;
    r[slot::GEAR_TAIL_NORMAL_FORCE] = f[2].z;
    r[slot::GEAR_RIGHT_SIDE_FORCE] = f[0].y;
    r[slot::GEAR_LEFT_SIDE_FORCE] = f[1].y;
    r[slot::GEAR_TAIL_SIDE_FORCE] = f[2].y;
    r[slot::GEAR_RIGHT_DRAG_FORCE] = f[0].x;
    r[slot::GEAR_LEFT_DRAG_FORCE] = f[1].x;
    r[slot::GEAR_TAIL_DRAG_FORCE] = f[2].x;
    r[slot::HELO_ROLL] = a.rotation_rad.x;
    r[slot::HELO_PITCH] = a.rotation_rad.y;
    r[slot::HELO_YAW] = a.rotation_rad.z;
    r[slot::HELO_X] = a.displacement_m.x;
    r[slot::HELO_Y] = a.displacement_m.y;
    r[slot::HELO_Z] = a.displacement_m.z;
    r[slot::SLIDE_MARGIN] = a.margins.slide;
    r[slot::LIFTOFF_MARGIN] = a.margins.liftoff;
    let (slide_roll, liftoff_roll) = limits.map_or((0.0, 0.0), |l| (l.slide_roll_rad, l.liftoff_roll_rad));
    r[slot::LIMIT_SLIDE_ROLL] = slide_roll;
    r[slot::LIMIT_LIFTOFF_ROLL] = liftoff_roll;
    let b = &mut v.boolean;
    b[slot::SLIDE_ACTIVE] = a.slide_active;
    b[slot::LIFTOFF_ACTIVE] = a.liftoff_active;
    b[slot::LIMIT_VALID] = limits.is_some();
    let i = &mut v.integer;
    i[slot::LIFTOFF_WHEEL] = a.liftoff_wheel.map_or(0, |w| w.code());
    i[slot::STATUS] = a.status as i32;
}

/// The status output (0 secure .. 3 airborne).
pub fn status(v: &Values) -> i32 {
    v.integer[slot::STATUS]
}
