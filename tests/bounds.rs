//! The declared ranges (issue 9, INTERFACE.md "Physical validity") have one meaning everywhere: the model's
//! `BOUNDS` (what `DeckState::validate` / `Config::validate` and the command line refuse) equal the
//! `min`/`max` of modelDescription.xml (what the FMU refuses at fmi2Set*), and the gear's stability limit is
//! the closed form of a stiff-gear roll: `W h` equal to the roll stiffness about the c.g. height.

use helideck::models::helideck::fmu::binding::variable;
use helideck::models::helideck::fmu::variables::VARIABLES;
use helideck::models::helideck::{Aircraft, BOUNDS, Config, DeckState, STANDARD_GRAVITY, StabilityAxis, assess};
use nalgebra::Vector3;

#[test]
fn model_bounds_are_the_model_description_min_and_max() {
    for b in BOUNDS {
        let name = variable(b.field).name;
        let v = VARIABLES.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name} is no variable"));
        assert_eq!(v.min, Some(b.min), "{name}: min");
        assert_eq!(v.max, Some(b.max), "{name}: max");
        assert!(v.description.contains("range"), "{name}: description states the range");
    }
}

#[test]
fn a_value_just_outside_each_input_bound_is_refused_and_the_bound_itself_accepted() {
    let names = ["ship.roll", "ship.pitch", "ship.rollRate", "ship.accelZ", "wind.speed", "rotor.thrust"];
    for name in names {
        let b = BOUNDS.iter().find(|b| variable(b.field).name == name).expect("bounded");
        for (x, ok) in
            [(b.max, true), (b.max * (1.0 + 1e-12), false), (b.min, true), (b.min - 1e-9 - 1e-12 * b.min.abs(), false)]
        {
            let mut d = DeckState::default();
            match name {
                "ship.roll" => d.roll_rad = x,
                "ship.pitch" => d.pitch_rad = x,
                "ship.rollRate" => d.roll_rate_radps = x,
                "ship.accelZ" => d.accel_deck_mps2.z = x,
                "wind.speed" => d.wind_speed_mps = x,
                _ => d.rotor_thrust_n = x,
            }
            let r = d.validate();
            assert_eq!(r.is_ok(), ok, "{name} = {x}: {r:?}");
            if let Err(e) = r {
                assert_eq!(variable(e.field).name, name);
            }
        }
    }
    let cfg = Config { friction: 2.5, ..Config::reference(0.7) };
    assert_eq!(variable(cfg.validate().unwrap_err().field).name, "deck.friction");
}

#[test]
fn sh2f_stability_limit_is_about_78000_lbf_in_roll() {
    let ac = Aircraft::sh2f();
    let lim = ac.stability_limit();
    let lbf = lim.weight_n * 0.22480894309971047;
    assert_eq!(lim.axis, StabilityAxis::Roll);
    assert!((lbf - 78_000.0).abs() < 500.0, "limit {lbf} lbf, the issue's figure is about 78,000");
    // Just below the limit an equilibrium exists: the wheel loads carry the weight (level calm deck);
    // at the limit the loader, with_mass_kg and every caller refuse it.
    let below = ac.with_mass_kg(0.999 * lim.weight_n / STANDARD_GRAVITY).expect("below the limit");
    let a = assess(&below, &Config::reference(below.friction_efficiency), &DeckState::default());
    let total: f64 = a.gear_forces().iter().map(|f| f.z).sum();
    assert!((total - below.weight_n).abs() < 1e-6 * below.weight_n);
    let err = ac.with_mass_kg(lim.weight_n / STANDARD_GRAVITY).unwrap_err();
    assert!(err.message.contains("stability limit"), "{err}");
    // A data file at 80,000 lbf (355,858 N) is refused by the loader, naming the field.
    let text = helideck::models::helideck::SH2F_TOML.replacen("value = 56937.24,", "value = 355858.0,", 1);
    assert_ne!(text, helideck::models::helideck::SH2F_TOML);
    let err = Aircraft::from_toml_str(&text).unwrap_err();
    assert_eq!(err.field, "mass.weight", "{err}");
}

#[test]
fn stability_limit_is_where_roll_compliance_diverges() {
    // The helicopter roll on its gear under a small lateral load diverges as 1 / (1 - W / W_limit) at the
    // computed limit: roll per unit weight times (1 - W / W_limit) tends to one finite value (a limit off
    // by 0.1 % would send it to 0 or through a sign change at 0.999), and the roll at 0.999 is huge.
    let ac = Aircraft::sh2f();
    let lim = ac.stability_limit().weight_n;
    let roll_per_weight = |f: f64| {
        let a = ac.with_mass_kg(f * lim / STANDARD_GRAVITY).unwrap();
        let deck = DeckState { accel_deck_mps2: Vector3::new(0.0, 0.001, 0.0), ..Default::default() };
        assess(&a, &Config::reference(a.friction_efficiency), &deck).rotation_rad.x / f
    };
    let near = roll_per_weight(0.999) * (1.0 - 0.999);
    let nearer = roll_per_weight(0.9999) * (1.0 - 0.9999);
    assert!(near.is_finite() && near.signum() == nearer.signum(), "{near} {nearer}");
    assert!((near / nearer - 1.0).abs() < 1e-3, "roll x (1 - W/W_limit): {near} at 0.999, {nearer} at 0.9999");
    assert!(roll_per_weight(0.999).abs() > 100.0 * roll_per_weight(0.1).abs());
}
