//! Where the FMU's variables meet the model's API: copies values between the variable table's slots
//! and the model's `StepSettings` / `DeckState` / `StepResult`, and names the model's typed fields
//! with the FMU's variable names. No physics here: every number comes from or goes to the model
//! unchanged (SI both sides). The tools use the same mapping, so `helideck simulate` writes exactly
//! what the FMU reports.

use crate::models::helideck::{
    Config, DeckEdges, DeckState, DynamicError, DynamicParams, Field, InputError, Mode, RotorState, SlideCriterion,
    StepError, StepOutputs, StepResult, StepSettings,
};
use nalgebra::Vector3;

use super::table::Layout;
use super::variables::{Values, Variable, lookup, slot, vr};

/// The FMU variable that carries a model field.
pub fn variable(field: Field) -> &'static Variable {
    let r = match field {
        Field::ShipRoll => vr::SHIP_ROLL,
        Field::ShipPitch => vr::SHIP_PITCH,
        Field::ShipRollRate => vr::SHIP_ROLL_RATE,
        Field::ShipPitchRate => vr::SHIP_PITCH_RATE,
        Field::ShipRollAccel => vr::SHIP_ROLL_ACCEL,
        Field::ShipPitchAccel => vr::SHIP_PITCH_ACCEL,
        Field::ShipAccelX => vr::SHIP_ACCEL_X,
        Field::ShipAccelY => vr::SHIP_ACCEL_Y,
        Field::ShipAccelZ => vr::SHIP_ACCEL_Z,
        Field::WindSpeed => vr::WIND_SPEED,
        Field::WindDirection => vr::WIND_DIRECTION,
        Field::RotorThrust => vr::ROTOR_THRUST,
        Field::Friction => vr::DECK_FRICTION,
        Field::FrictionEfficiency => vr::DECK_FRICTION_EFFICIENCY,
        Field::Heading => vr::AIRCRAFT_HEADING,
        Field::RotorState => vr::ROTOR_STATE,
        Field::BladeAzimuth => vr::ROTOR_BLADE_AZIMUTH,
        Field::SpotX => vr::SPOT_X,
        Field::SpotY => vr::SPOT_Y,
        Field::SpotZ => vr::SPOT_Z,
        Field::Mass => vr::AIRCRAFT_MASS,
        Field::ModelMode => vr::MODEL_MODE,
        Field::DynamicStepSize => vr::DYNAMIC_STEP_SIZE,
        Field::SinkRate => vr::LANDING_SINK_RATE,
        Field::SlideCriterion => vr::SLIDE_CRITERION,
        Field::DeckEdgeForward => vr::DECK_EDGE_FORWARD,
        Field::DeckEdgeAft => vr::DECK_EDGE_AFT,
        Field::DeckEdgePort => vr::DECK_EDGE_PORT,
        Field::DeckEdgeStarboard => vr::DECK_EDGE_STARBOARD,
    };
    lookup(r).expect("every model field has its generated FMU variable")
}

/// An input error in the FMU's words: `name = value is refused: expected ...`.
pub fn describe_input(e: &InputError) -> String {
    format!("{} = {} is refused: expected {}", variable(e.field).name, e.value, e.expected)
}

/// A step refusal in the FMU's words.
pub fn describe_step(e: &StepError) -> String {
    match e {
        StepError::Input(e) => describe_input(e),
        StepError::Derived { error, h_prev_s } => format!(
            "ship.differentiateAngles: the derived {} (previous step h = {h_prev_s} s is too short for these angle changes)",
            describe_input(error)
        ),
        StepError::Dynamic(d @ DynamicError::Unstable { step_s, .. }) => {
            format!("{} = {step_s} is refused: {d}", variable(Field::DynamicStepSize).name)
        }
        StepError::Dynamic(d) => format!("model.mode = 2 (dynamic): {d}"),
    }
}

/// An Integer parameter's code as the model's value, or its refusal naming the variable.
fn coded<T>(v: &Values, field: Field, from: fn(i32) -> Option<T>, expected: &'static str) -> Result<T, InputError> {
    let code = v.integer[variable(field).slot];
    from(code).ok_or(InputError { field, value: f64::from(code), expected })
}

/// The parameters as a model configuration, validated.
pub fn config(v: &Values) -> Result<Config, InputError> {
    let rotor = coded(v, Field::RotorState, RotorState::from_code, "1 (turning), 2 (stopped) or 3 (folded)")?;
    let slide_criterion = coded(v, Field::SlideCriterion, SlideCriterion::from_code, "1 (lumped) or 2 (tyres)")?;
    let cfg = Config {
        friction: v.real[slot::DECK_FRICTION],
        friction_efficiency: v.real[slot::DECK_FRICTION_EFFICIENCY],
        heading_rad: v.real[slot::AIRCRAFT_HEADING],
        rotor,
        blade_azimuth_rad: v.real[slot::ROTOR_BLADE_AZIMUTH],
        tail_wheel_locked: v.boolean[slot::TAIL_WHEEL_LOCKED],
        spot_m: Vector3::new(v.real[slot::SPOT_X], v.real[slot::SPOT_Y], v.real[slot::SPOT_Z]),
        lashed: v.boolean[slot::SECURING_LASHED],
        slide_criterion: Some(slide_criterion),
    };
    cfg.validate()?;
    Ok(cfg)
}

/// The model mode with the dynamic mode's parameters, validated.
pub fn mode(v: &Values) -> Result<Mode, InputError> {
    let params =
        DynamicParams { step_s: v.real[slot::DYNAMIC_STEP_SIZE], sink_rate_mps: v.real[slot::LANDING_SINK_RATE] };
    let code = v.integer[slot::MODEL_MODE];
    let mode = Mode::from_code(code, params).ok_or(InputError {
        field: Field::ModelMode,
        value: f64::from(code),
        expected: "1 (quasi-steady) or 2 (dynamic)",
    })?;
    params.validate()?;
    Ok(mode)
}

/// The landing spot's distances to the deck's edges, validated.
pub fn edges(v: &Values) -> Result<DeckEdges, InputError> {
    let e = DeckEdges {
        forward_m: v.real[slot::DECK_EDGE_FORWARD],
        aft_m: v.real[slot::DECK_EDGE_AFT],
        port_m: v.real[slot::DECK_EDGE_PORT],
        starboard_m: v.real[slot::DECK_EDGE_STARBOARD],
    };
    e.validate()?;
    Ok(e)
}

/// Every setting a step reads, validated.
pub fn settings(v: &Values) -> Result<StepSettings, InputError> {
    Ok(StepSettings {
        config: config(v)?,
        differentiate_angles: v.boolean[slot::SHIP_DIFFERENTIATE_ANGLES],
        limits: v.boolean[slot::OUTPUT_LIMITS],
        mode: mode(v)?,
        edges: edges(v)?,
    })
}

/// `landing.sinkRate` > 0 with `model.mode` = 1: a touchdown asked of the quasi-steady mode, which has no
/// motion (refused at fmi2ExitInitializationMode, the parameters being settable in any order before it).
pub fn sink_rate_without_dynamic(v: &Values) -> Option<String> {
    let (mode, sink) = (v.integer[slot::MODEL_MODE], v.real[slot::LANDING_SINK_RATE]);
    (mode == 1 && sink != 0.0).then(|| {
        format!(
            "{} = {sink} is refused with {} = 1 (quasi-steady): a touchdown needs the dynamic mode; set {} = 2 or {} = 0",
            variable(Field::SinkRate).name,
            variable(Field::ModelMode).name,
            variable(Field::ModelMode).name,
            variable(Field::SinkRate).name
        )
    })
}

/// The inputs as a deck state (not yet validated: see [`DeckState::validate`]).
pub fn deck(v: &Values) -> DeckState {
    let r = |f: Field| v.real[variable(f).slot];
    DeckState {
        roll_rad: r(Field::ShipRoll),
        pitch_rad: r(Field::ShipPitch),
        roll_rate_radps: r(Field::ShipRollRate),
        pitch_rate_radps: r(Field::ShipPitchRate),
        roll_accel_radps2: r(Field::ShipRollAccel),
        pitch_accel_radps2: r(Field::ShipPitchAccel),
        accel_deck_mps2: Vector3::new(r(Field::ShipAccelX), r(Field::ShipAccelY), r(Field::ShipAccelZ)),
        wind_speed_mps: r(Field::WindSpeed),
        wind_direction_rad: r(Field::WindDirection),
        rotor_thrust_n: r(Field::RotorThrust),
    }
}

/// Writes a deck state into the input slots (the inverse of [`deck`]).
pub fn write_deck(v: &mut Values, d: &DeckState) {
    for field in Field::DECK_MOTION.into_iter().chain([Field::WindSpeed, Field::WindDirection, Field::RotorThrust]) {
        v.real[variable(field).slot] = d.get(field).expect("a deck field");
    }
}

pub fn mass_kg(v: &Values) -> f64 {
    v.real[slot::AIRCRAFT_MASS]
}

/// Every input and parameter in range (the aircraft mass included).
pub fn validate(v: &Values) -> Result<(), InputError> {
    config(v)?;
    mode(v)?;
    edges(v)?;
    deck(v).validate()?;
    let m = mass_kg(v);
    if !(m.is_finite() && m > 0.0) {
        return Err(InputError { field: Field::Mass, value: m, expected: "finite and > 0 (kg)" });
    }
    Ok(())
}

/// Writes one step's answer into the output slots; `layout` places the aircraft's per-gear and per-lashing
/// outputs (its [`super::table::Table`]'s). In the dynamic mode the motion's values replace the quasi-steady
/// ones; `limit.*` stay the quasi-steady limit angles of the inputs (INTERFACE.md "Dynamic mode").
pub fn write_outputs(v: &mut Values, result: &StepResult, layout: &Layout) {
    write_step_outputs(v, &result.outputs(), layout);
    let limits = result.limits.as_ref();
    let (slide_roll, liftoff_roll) = limits.map_or((0.0, 0.0), |l| (l.slide_roll_rad, l.liftoff_roll_rad));
    v.real[slot::LIMIT_SLIDE_ROLL] = slide_roll;
    v.real[slot::LIMIT_LIFTOFF_ROLL] = liftoff_roll;
    v.boolean[slot::LIMIT_VALID] = limits.is_some();
}

/// Writes a step's outputs into their slots.
fn write_step_outputs(v: &mut Values, out: &StepOutputs, layout: &Layout) {
    let r = &mut v.real;
    // Every gear and lashing of the table is written: one the model does not report (a lashing not in
    // force) reads 0, never a stale value.
    for (i, slots) in layout.gear_force[..layout.gear_count].iter().enumerate() {
        let f = out.gear_force_n.get(i).copied().unwrap_or_default();
        r[slots[0]] = f.z;
        r[slots[1]] = f.y;
        r[slots[2]] = f.x;
    }
    for (j, s) in layout.lashing_tension[..layout.lashing_count].iter().enumerate() {
        r[*s] = out.tension_n.get(j).copied().unwrap_or(0.0);
    }
    r[slot::SECURING_MARGIN] = out.securing_margin;
    r[slot::HELO_ROLL] = out.attitude_rad.x;
    r[slot::HELO_PITCH] = out.attitude_rad.y;
    r[slot::HELO_YAW] = out.attitude_rad.z;
    r[slot::HELO_X] = out.displacement_m.x;
    r[slot::HELO_Y] = out.displacement_m.y;
    r[slot::HELO_Z] = out.displacement_m.z;
    r[slot::HELO_VX] = out.velocity_mps.x;
    r[slot::HELO_VY] = out.velocity_mps.y;
    r[slot::HELO_VZ] = out.velocity_mps.z;
    r[slot::SLIDE_DISTANCE] = out.slide_distance_m;
    r[slot::DECK_EDGE_MARGIN] = out.edge_margin_m;
    r[slot::SLIDE_MARGIN] = out.slide_margin;
    r[slot::LIFTOFF_MARGIN] = out.liftoff_margin;
    let b = &mut v.boolean;
    b[slot::SLIDE_ACTIVE] = out.slide_active;
    b[slot::LIFTOFF_ACTIVE] = out.liftoff_active;
    for (i, s) in layout.gear_slipping[..layout.gear_count].iter().enumerate() {
        b[*s] = out.slipping & (1 << i) != 0;
    }
    let i = &mut v.integer;
    i[slot::LIFTOFF_WHEEL] = out.liftoff_wheel.map_or(0, |w| w as i32 + 1);
    i[slot::STATUS] = out.status as i32;
}

/// The status output (0 secure .. 5 off the deck).
pub fn status(v: &Values) -> i32 {
    v.integer[slot::STATUS]
}
