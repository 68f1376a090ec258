//! One declaration per input field (src/models/helideck/conditions.rs, `declare_fields!`): for each input
//! and parameter, modelDescription.xml's variable (unit, min, max, start), the model's bound and refusal,
//! the FMU's refusal at fmi2Set* through the C ABI, and the command line's range, help and refusal (exit 2)
//! all agree with the field's one row. Every check iterates the declaration, so a row changed without its
//! copies (or a copy without its row) fails here.

#[path = "common/mod.rs"]
mod common;
#[path = "../src/tools/fields.rs"]
#[allow(dead_code)]
mod fields;

use helideck::fmi::fmi2::types::{fmi2Error, fmi2OK};
use helideck::models::helideck::fmu::binding::{self, describe_input, field_of, variable};
use helideck::models::helideck::fmu::variables::{Causality, VARIABLES, Value, VarType, by_name};
use helideck::models::helideck::{
    BOUNDS, Config, DeckEdges, DeckState, DynamicParams, Field, Kind, SPECS, STANDARD_GRAVITY, in_bounds,
};
use std::f64::consts::PI;

#[test]
fn every_input_and_parameter_of_the_model_description_is_declared_once() {
    for v in VARIABLES.iter().filter(|v| matches!(v.causality, Causality::Input | Causality::Parameter)) {
        let rows: Vec<Field> = SPECS.iter().filter(|s| s.variable == v.name).map(|s| s.field).collect();
        assert_eq!(rows.len(), 1, "{}: declared {} times", v.name, rows.len());
        assert_eq!(field_of(v.vr), Some(rows[0]), "{}: value reference {}", v.name, v.vr);
        assert_eq!(variable(rows[0]).vr, v.vr);
    }
    for s in SPECS {
        let v = by_name(s.variable).unwrap_or_else(|| panic!("{:?}: {} is no variable", s.field, s.variable));
        assert!(matches!(v.causality, Causality::Input | Causality::Parameter), "{}: an output", s.variable);
    }
    assert_eq!(Field::ALL.len(), SPECS.len());
    for (k, f) in Field::ALL.into_iter().enumerate() {
        assert_eq!(SPECS[k].field, f);
    }
}

#[test]
fn the_model_description_declares_each_field_s_unit_min_max_and_an_admitted_start() {
    for s in SPECS {
        let v = by_name(s.variable).expect("declared");
        let start = match v.start {
            Some(Value::Real(x)) => x,
            Some(Value::Integer(x)) => f64::from(x),
            Some(Value::Boolean(x)) => f64::from(u8::from(x)),
            _ => panic!("{}: no start value", v.name),
        };
        assert!(s.admits(start), "{}: start {start} is refused by its declaration", v.name);
        match &s.kind {
            Kind::Real(r) => {
                assert_eq!(v.ty, VarType::Real, "{}", v.name);
                assert_eq!(v.unit, Some(s.unit), "{}: unit", v.name);
                assert_eq!(v.min, Some(r.min), "{}: min", v.name);
                assert_eq!(v.max, r.max.is_finite().then_some(r.max), "{}: max", v.name);
                if r.max.is_finite() {
                    assert!(v.description.contains("range"), "{}: the description states the range", v.name);
                }
            }
            Kind::Code(c) => {
                assert_eq!(v.ty, VarType::Integer, "{}", v.name);
                let (lo, hi) = c.range();
                assert_eq!((v.min, v.max), (Some(f64::from(lo)), Some(f64::from(hi))), "{}: min, max", v.name);
            }
            Kind::Flag => assert_eq!(v.ty, VarType::Boolean, "{}", v.name),
        }
    }
    // BOUNDS (what tests/bounds.rs and the tools read) are the declaration's two-ended ranges
    for b in BOUNDS {
        let r = b.field.spec().range().expect("a Real");
        assert_eq!((b.min, b.max, b.min_open, b.expected), (r.min, r.max, r.min_open, r.expected));
    }
}

/// The number a refusal's words give for a range end: `pi/2`, `4 pi`, `5 g`, `1e6`.
fn magnitude(words: &str) -> f64 {
    let t: Vec<&str> = words.split_whitespace().collect();
    match t.as_slice() {
        ["pi/2", ..] => PI / 2.0,
        [x, "pi", ..] => x.parse::<f64>().unwrap() * PI,
        [x, "g", ..] => x.parse::<f64>().unwrap() * STANDARD_GRAVITY,
        [x, ..] => x.parse().unwrap_or_else(|_| panic!("{words:?}")),
        [] => panic!("no number"),
    }
}

#[test]
fn each_refusal_s_words_state_the_declared_range() {
    for s in SPECS {
        let Kind::Real(r) = &s.kind else { continue };
        let w = r.expected;
        let (min, max, open) = if let Some(rest) = w.strip_prefix("within +-") {
            let m = magnitude(rest);
            (-m, m, false)
        } else if let Some(rest) = w.strip_prefix("in ") {
            let open = rest.starts_with('(');
            let inner = &rest[1..rest.find(']').expect("a closing bracket")];
            let (a, b) = inner.split_once(", ").expect("two ends");
            (magnitude(a), magnitude(b), open)
        } else if w == "finite and > 0 (kg)" {
            (0.0, f64::INFINITY, true)
        } else {
            panic!("{}: unknown words {w:?}", s.variable)
        };
        assert_eq!(open, r.min_open, "{}: {w}", s.variable);
        for (said, declared) in [(min, r.min), (max, r.max)] {
            assert!(said == declared || (said - declared).abs() <= 1e-12 * declared.abs(), "{}: {w}", s.variable);
        }
    }
}

#[test]
fn the_model_refuses_exactly_outside_each_declared_range_naming_the_field() {
    for s in SPECS {
        let Kind::Real(r) = &s.kind else { continue };
        let below = r.min - 1e-9 - 1e-12 * r.min.abs();
        let mut cases = vec![(r.min, !r.min_open), (below, false), (f64::NAN, false), (f64::INFINITY, false)];
        if r.max.is_finite() {
            cases.extend([(r.max, true), (r.max + 1e-9 + 1e-12 * r.max.abs(), false)]);
        }
        for (x, ok) in cases {
            let got = in_bounds(s.field, x);
            assert_eq!(got.is_ok(), ok, "{} = {x}: {got:?}", s.variable);
            if let Err(e) = got {
                assert_eq!(e.field, s.field);
                let fmu = describe_input(&e);
                assert!(fmu.starts_with(s.variable) && fmu.contains(r.expected), "{fmu}");
            }
            // the struct that holds the field refuses it through its own validate
            let held = match s.field {
                f if DeckState::FIELDS.contains(&f) => {
                    let mut d = DeckState::default();
                    *d.get_mut(f).unwrap() = x;
                    Some(d.validate())
                }
                f if Config::FIELDS.contains(&f) => {
                    let mut c = Config::reference(0.7);
                    *c.get_mut(f).unwrap() = x;
                    Some(c.validate())
                }
                f if DeckEdges::FIELDS.contains(&f) => {
                    let mut e = DeckEdges::FRIGATE;
                    *e.get_mut(f).unwrap() = x;
                    Some(e.validate())
                }
                f if DynamicParams::FIELDS.contains(&f) => {
                    let mut p = DynamicParams::default();
                    *p.get_mut(f).unwrap() = x;
                    Some(p.validate())
                }
                _ => None,
            };
            if let Some(held) = held {
                assert_eq!(held.is_ok(), ok, "{} = {x} in its struct: {held:?}", s.variable);
                assert!(held.err().is_none_or(|e| e.field == s.field));
            }
        }
    }
}

/// A fresh instance (a refused set puts an instance in the Error state).
fn instance() -> common::fmu::Instance<'static> {
    common::instance("fields")
}

#[test]
fn the_fmu_refuses_a_set_outside_each_declared_range_naming_the_variable_and_the_bound() {
    for s in SPECS {
        let v = variable(s.field);
        match &s.kind {
            Kind::Real(r) => {
                let inst = instance();
                assert_eq!(
                    inst.set_real(&[v.vr], &[r.min + if r.min_open { 1e-3 } else { 0.0 }]),
                    fmi2OK,
                    "{}",
                    v.name
                );
                // NaN passes the declared min/max of modelDescription.xml: the model's own check names it
                let inst = instance();
                assert_eq!(inst.set_real(&[v.vr], &[f64::NAN]), fmi2Error, "{} = NaN", v.name);
                let m = inst.last_message();
                assert!(m.contains(&format!("{} = NaN is refused: expected {}", v.name, r.expected)), "{m}");
                // below the range: the layer's min/max check or the model's (an open minimum) refuses it
                let inst = instance();
                let below = if r.min_open { r.min } else { r.min - 1e-6 * r.min.abs().max(1.0) };
                assert_eq!(inst.set_real(&[v.vr], &[below]), fmi2Error, "{} = {below}", v.name);
                assert!(inst.last_message().contains(v.name), "{}", inst.last_message());
                if r.max.is_finite() {
                    let inst = instance();
                    assert_eq!(inst.set_real(&[v.vr], &[r.max]), fmi2OK, "{} = max", v.name);
                    let above = r.max + 1e-6 * r.max.abs();
                    assert_eq!(inst.set_real(&[v.vr], &[above]), fmi2Error, "{} = {above}", v.name);
                    let m = inst.last_message();
                    assert!(m.contains(v.name) && m.contains(&format!("{}]", r.max)), "{m}");
                }
            }
            Kind::Code(c) => {
                let (lo, hi) = c.range();
                for (code, ok) in [(lo, true), (hi, true), (hi + 1, false), (lo - 1, false)] {
                    let inst = instance();
                    let got = inst.set_integer(&[v.vr], &[code]);
                    assert_eq!(got == fmi2OK, ok, "{} = {code}: {}", v.name, inst.last_message());
                }
            }
            Kind::Flag => assert_eq!(instance().set_boolean(&[v.vr], &[false]), fmi2OK, "{}", v.name),
        }
    }
    // several values in one call: the first refused in the declaration's order is named, as when the
    // whole configuration was checked at every set
    let inst = instance();
    let (wind, roll) = (variable(Field::WindSpeed), variable(Field::ShipRoll));
    assert_eq!(inst.set_real(&[wind.vr, roll.vr], &[f64::NAN, f64::NAN]), fmi2Error);
    assert!(inst.last_message().contains(": ship.roll = NaN is refused"), "{}", inst.last_message());
    assert!(binding::check_set(&helideck::models::helideck::fmu::Table::sh2f().start_values(), &[wind.vr]).is_ok());
}

/// A command that takes `option` and refuses its value before any work (the motion file is a level deck).
fn command_for(option: &str, motion: &str) -> Vec<String> {
    let v = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    match option {
        "--friction"
        | "--friction-efficiency"
        | "--heading-deg"
        | "--blade-azimuth-deg"
        | "--lat-accel-g"
        | "--vert-accel-g"
        | "--weight-lbf"
        | "--wind-speed-kt"
        | "--wind-dir-deg" => v(&["thresholds"]),
        "--max-speed-kt" => v(&["envelope", "--out", "never.png"]),
        "--step-size" | "--sink-rate" | "--deck-edges" => v(&["simulate", "--motion", motion, "--mode", "dynamic"]),
        other => panic!("{other}: a field option this test has no command for"),
    }
}

#[test]
fn each_command_line_option_refuses_outside_its_field_s_range_with_exit_2_naming_the_option_and_the_bound() {
    let dir = common::scratch_dir("fields", "cli");
    let motion = dir.join("level.csv");
    std::fs::write(&motion, "time,ship.roll\n0,0\n1,0\n").unwrap();
    let motion = motion.to_str().unwrap();
    let edges: Vec<&fields::FieldOption> = fields::OPTIONS.iter().filter(|o| o.name == "--deck-edges").collect();
    for o in &fields::OPTIONS {
        let r = o.field.spec().range().expect("a field option sets a Real");
        // the option's range is the field's, in the option's unit
        let text = o.range_text();
        assert!(text.contains(&o.show(r.min)), "{}: {text}", o.name);
        if r.max.is_finite() {
            assert!(text.contains(&format!("{}]", o.show(r.max))), "{}: {text}", o.name);
        }
        let outside = if r.max.is_finite() { r.max / o.si_per_unit * 1.01 + 1.0 } else { -1.0 };
        let value = if o.name == "--deck-edges" {
            let k = edges.iter().position(|e| e.field == o.field).unwrap();
            let mut four = ["10".to_string(), "12".into(), "7".into(), "7".into()];
            four[k] = outside.to_string();
            four.join(",")
        } else {
            outside.to_string()
        };
        let mut args = command_for(o.name, motion);
        args.extend([o.name.to_string(), value.clone()]);
        let args: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_helideck"))
            .args(&args)
            .current_dir(&dir)
            .output()
            .expect("run helideck");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        for part in [o.name, &text, variable(o.field).name, r.expected] {
            assert!(err.contains(part), "{args:?}: the message does not state {part:?}: {err}");
        }
        // the option's help states the same range
        let help = common::helideck(&[args[0], "--help"]);
        let help = String::from_utf8_lossy(&help.stdout).split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(help.contains(&text), "{} --help does not state {}'s range {text}: {help}", args[0], o.name);
    }
    assert!(std::fs::read_dir(&dir).unwrap().count() == 1, "a refused run wrote something");
}

#[test]
fn the_aircraft_file_loader_takes_exactly_the_declared_friction_efficiency() {
    // the loader (src/models/helideck/aircraft.rs) states the range in its own words: held to the declaration
    let r = Field::FrictionEfficiency.spec().range().unwrap();
    let file = |eta: f64| {
        let text = helideck::models::helideck::SH2F_TOML.replacen(
            "efficiency = { value = 0.6998216,",
            &format!("efficiency = {{ value = {eta:?},"),
            1,
        );
        assert_ne!(text, helideck::models::helideck::SH2F_TOML);
        helideck::models::helideck::Aircraft::from_toml_str(&text)
    };
    for (eta, ok) in [(r.min, !r.min_open), (r.min + 1e-9, true), (r.max, true), (r.max + 1e-9, false), (-0.5, false)] {
        let got = file(eta);
        assert_eq!(got.is_ok(), ok, "eta = {eta}: {:?}", got.err());
        assert!(got.err().is_none_or(|e| e.field == "friction.efficiency"));
    }
}
