//! The dynamic mode through the FMU's C ABI (docs/MODEL.md section 9, INTERFACE.md "Dynamic mode"): the
//! same answers as the model room, a state saved mid-slide and restored (also through serialized bytes)
//! reproducing the run bit for bit, refused parameters, the tipped-over and off-the-deck warnings, a sink
//! rate refused in the quasi-steady mode, and the quasi-steady mode unchanged by the new parameters.

mod common;

use helideck::fmi::fmi2::types::*;
use helideck::models::helideck::fmu::variables::{VARIABLES, VarType, vr};
use helideck::models::helideck::{Aircraft, Config, DeckState, DynamicParams, Mode, StepSettings, Stepper};

use common::{DECK_INPUTS as INPUTS, deck_values};

/// 30 s of sea state 6 in beam seas at 10 Hz.
fn record() -> Vec<DeckState> {
    common::beam_sea_record(6, 30.0, 0.1)
}

/// Every Real output's value reference.
fn real_outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| {
            v.ty == VarType::Real && v.causality == helideck::models::helideck::fmu::variables::Causality::Output
        })
        .map(|v| v.vr)
        .collect()
}

/// A dynamic-mode instance on a wet deck (friction 0.3), initialized at the record's first sample.
fn dynamic_instance(name: &str, first: &DeckState) -> common::fmu::Instance<'static> {
    let inst = common::instance(name);
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
    assert_eq!(inst.set_real(&[vr::DECK_FRICTION], &[0.3]), fmi2OK);
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.set_real(&INPUTS, &deck_values(first)), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    inst
}

#[test]
fn the_fmu_reports_the_model_rooms_motion_bit_for_bit() {
    let rec = record();
    let inst = dynamic_instance("dyn-model", &rec[0]);
    let ac = Aircraft::sh2f();
    let settings = StepSettings {
        config: Config { friction: 0.3, ..Config::reference(ac.friction_efficiency) },
        differentiate_angles: false,
        limits: false,
        mode: Mode::Dynamic(DynamicParams::default()),
        edges: helideck::models::helideck::DeckEdges::FRIGATE,
    };
    let mut stepper = Stepper::new(ac.clone());
    let mut slid = 0.0;
    for (k, d) in rec.iter().enumerate() {
        assert_eq!(inst.set_real(&INPUTS, &deck_values(d)), fmi2OK);
        assert_eq!(inst.do_step(k as f64 * 0.1, 0.1), fmi2OK);
        let m = stepper.step(&settings, d, 0.1).expect("step").dynamic.expect("dynamic");
        assert_eq!(inst.real(vr::GEAR_RIGHT_NORMAL_FORCE).to_bits(), m.gear_force_n[0].z.to_bits(), "step {k}");
        assert_eq!(inst.real(vr::GEAR_LEFT_SIDE_FORCE).to_bits(), m.gear_force_n[1].y.to_bits(), "step {k}");
        assert_eq!(inst.real(vr::HELO_VY).to_bits(), m.velocity_mps.y.to_bits(), "step {k}");
        assert_eq!(inst.real(vr::SLIDE_DISTANCE).to_bits(), m.slide_distance_m.to_bits(), "step {k}");
        assert_eq!(inst.real(vr::HELO_ROLL).to_bits(), m.attitude_rpy_rad.x.to_bits(), "step {k}");
        assert_eq!(inst.boolean(vr::SLIDE_ACTIVE), m.slide_active, "step {k}");
        assert_eq!(inst.boolean(vr::GEAR_LEFT_SLIPPING), m.slipping & 2 != 0, "step {k}");
        assert_eq!(inst.integer(vr::STATUS), m.status as i32, "step {k}");
        slid = m.slide_distance_m;
    }
    assert!(slid > 0.01, "the record slides the helicopter ({slid} m)");
    // physical: the normal loads carry about the weight on average over the record
    let w = ac.weight_n;
    let n: f64 = [vr::GEAR_RIGHT_NORMAL_FORCE, vr::GEAR_LEFT_NORMAL_FORCE, vr::GEAR_TAIL_NORMAL_FORCE]
        .iter()
        .map(|r| inst.real(*r))
        .sum();
    assert!(n > 0.5 * w && n < 1.5 * w, "normal loads {n} N, weight {w} N");
}

#[test]
fn a_state_saved_mid_slide_and_serialized_restores_the_run_bit_for_bit() {
    let rec = record();
    let inst = dynamic_instance("dyn-state", &rec[0]);
    let outputs = real_outputs();
    let mut saved: Option<(usize, Vec<u8>)> = None;
    let mut after: Vec<Vec<u64>> = Vec::new();
    for (k, d) in rec.iter().enumerate() {
        assert_eq!(inst.set_real(&INPUTS, &deck_values(d)), fmi2OK);
        assert_eq!(inst.do_step(k as f64 * 0.1, 0.1), fmi2OK);
        if saved.is_none() && inst.boolean(vr::SLIDE_ACTIVE) {
            let (s, st) = inst.get_state();
            assert_eq!(s, fmi2OK);
            saved = Some((k, inst.serialize(st).expect("serialize")));
        }
        if saved.is_some() {
            after.push(inst.get_real(&outputs).1.iter().map(|x| x.to_bits()).collect());
        }
    }
    let (k, bytes) = saved.expect("the record slides the helicopter");
    // a fresh instance restores the bytes and continues identically
    let other = dynamic_instance("dyn-restored", &rec[0]);
    let (s, st) = other.deserialize(&bytes);
    assert_eq!(s, fmi2OK, "{}", other.last_message());
    assert_eq!(other.set_state(st), fmi2OK);
    for (i, d) in rec.iter().enumerate().skip(k + 1) {
        assert_eq!(other.set_real(&INPUTS, &deck_values(d)), fmi2OK);
        assert_eq!(other.do_step(i as f64 * 0.1, 0.1), fmi2OK);
        let got: Vec<u64> = other.get_real(&outputs).1.iter().map(|x| x.to_bits()).collect();
        assert_eq!(got, after[i - k], "step {i} after restoring the state saved at step {k}");
    }
}

#[test]
fn dynamic_parameters_out_of_range_are_refused_by_name() {
    let inst = common::instance("dyn-refuse");
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[3]), fmi2Error);
    assert!(inst.last_message().contains("model.mode"), "{}", inst.last_message());
    let inst = common::instance("dyn-refuse-step");
    assert_eq!(inst.set_real(&[vr::DYNAMIC_STEP_SIZE], &[0.5]), fmi2Error);
    assert!(inst.last_message().contains("dynamic.stepSize"), "{}", inst.last_message());
    let inst = common::instance("dyn-refuse-sink");
    assert_eq!(inst.set_real(&[vr::LANDING_SINK_RATE], &[-1.0]), fmi2Error);
    assert!(inst.last_message().contains("landing.sinkRate"), "{}", inst.last_message());
}

#[test]
fn a_tip_over_latches_warns_once_and_the_outputs_hold() {
    // High friction, the deck rolling at 3 deg/s: the uphill wheel lifts near 30 deg and the helicopter
    // tips over; afterwards fmi2DoStep answers fmi2OK and the outputs no longer change.
    let inst = common::instance("dyn-tip");
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
    assert_eq!(inst.set_real(&[vr::DECK_FRICTION], &[2.0]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    let rate = 3f64.to_radians();
    let mut tipped_at = None;
    let mut held = Vec::new();
    for k in 0..250 {
        let t = k as f64 * 0.05;
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL, vr::SHIP_ROLL_RATE], &[rate * (t + 0.05), rate]), fmi2OK);
        assert_eq!(inst.do_step(t, 0.05), fmi2OK);
        let status = inst.integer(vr::STATUS);
        if status == 4 && tipped_at.is_none() {
            tipped_at = Some(t);
            held = inst.get_real(&real_outputs()).1;
        } else if let Some(t0) = tipped_at {
            assert_eq!(status, 4, "latched");
            let now = inst.get_real(&real_outputs()).1;
            for ((a, b), r) in now.iter().zip(&held).zip(real_outputs()) {
                let limit = [vr::LIMIT_SLIDE_ROLL, vr::LIMIT_LIFTOFF_ROLL].contains(&r);
                assert!(limit || a.to_bits() == b.to_bits(), "vr {r} moved after the tip-over at {t0} s");
            }
        }
    }
    let t0 = tipped_at.expect("the helicopter tips over");
    let roll = (rate * (t0 + 0.05)).to_degrees();
    assert!(roll > 25.0 && roll < 36.0, "tipped over at {roll} deg of ship roll");
    let warnings = inst.messages().iter().filter(|m| m.message.contains("tipped over during the step")).count();
    assert_eq!(warnings, 1, "one warning");
}

#[test]
fn the_quasi_steady_mode_ignores_the_dynamic_parameters() {
    let a = common::instance("qs-a");
    let b = common::instance("qs-b");
    for inst in [&a, &b] {
        assert_eq!(inst.setup(0.0), fmi2OK);
    }
    // (a sink rate is refused in this mode: landing_sink_rate_in_the_quasi_steady_mode_is_refused)
    assert_eq!(b.set_real(&[vr::DYNAMIC_STEP_SIZE], &[0.001]), fmi2OK);
    for inst in [&a, &b] {
        assert_eq!(inst.initialize(), fmi2OK);
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[0.2]), fmi2OK);
        assert_eq!(inst.do_step(0.0, 1.0 / 3.0), fmi2OK);
    }
    let outputs = real_outputs();
    assert_eq!(a.get_real(&outputs).1, b.get_real(&outputs).1);
    assert_eq!(a.real(vr::SLIDE_DISTANCE), 0.0);
    assert_eq!(a.real(vr::HELO_VY), 0.0);
}

#[test]
fn landing_sink_rate_in_the_quasi_steady_mode_is_refused_at_exit_initialization() {
    // landing.sinkRate > 0 asks for a touchdown, which only the dynamic mode has: accepted at the set (the
    // parameters may come in any order), refused at fmi2ExitInitializationMode naming both variables.
    let inst = common::instance("qs-sink");
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.set_real(&[vr::LANDING_SINK_RATE], &[2.0]), fmi2OK);
    assert_eq!(inst.enter_init(), fmi2OK);
    assert_eq!(inst.exit_init(), fmi2Error);
    let m = inst.last_message();
    assert!(m.contains("landing.sinkRate") && m.contains("model.mode"), "{m}");
    // the same sink rate with the dynamic mode is a touchdown
    let ok = common::instance("dyn-sink");
    assert_eq!(ok.setup(0.0), fmi2OK);
    assert_eq!(ok.set_real(&[vr::LANDING_SINK_RATE], &[2.0]), fmi2OK);
    assert_eq!(ok.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
    assert_eq!(ok.initialize(), fmi2OK);
}

#[test]
fn non_positive_deck_edges_are_refused_at_the_set_by_name() {
    for (r, name) in [
        (vr::DECK_EDGE_FORWARD, "deck.edgeForward"),
        (vr::DECK_EDGE_AFT, "deck.edgeAft"),
        (vr::DECK_EDGE_PORT, "deck.edgePort"),
        (vr::DECK_EDGE_STARBOARD, "deck.edgeStarboard"),
    ] {
        for bad in [0.0, -3.0, f64::NAN] {
            // (an fmi2Error leaves the instance in the Error state: a fresh one each time)
            let inst = common::instance("edges-bad");
            assert_eq!(inst.setup(0.0), fmi2OK);
            assert_eq!(inst.set_real(&[r], &[bad]), fmi2Error, "{name} = {bad}");
            assert!(inst.last_message().contains(name), "{}", inst.last_message());
        }
    }
    let inst = common::instance("edges-good");
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.set_real(&[vr::DECK_EDGE_STARBOARD], &[3.0]), fmi2OK);
}

#[test]
fn a_slide_past_the_starboard_edge_latches_status_5_warns_once_and_the_outputs_hold() {
    // A wet deck (friction 0.3) rolled to 25 deg starboard down: the helicopter slides to starboard until a
    // wheel's contact point reaches the starboard edge (3 m from the spot): deck.edgeMargin goes from
    // positive to <= 0 in that step, status 5 latches, the outputs hold, one warning.
    let inst = common::instance("dyn-edge");
    assert_eq!(inst.setup(0.0), fmi2OK);
    assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
    assert_eq!(inst.set_real(&[vr::DECK_FRICTION, vr::DECK_EDGE_STARBOARD], &[0.3, 3.0]), fmi2OK);
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    let start = inst.real(vr::DECK_EDGE_MARGIN);
    assert!(start > 0.0 && start < 3.0, "the right wheel is inside the 3 m edge at the start: {start} m");
    let rate = 5f64.to_radians();
    let (mut off_at, mut held, mut before) = (None, Vec::new(), start);
    for k in 0..400 {
        let t = k as f64 * 0.05;
        let roll = (rate * (t + 0.05)).min(25f64.to_radians());
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[roll]), fmi2OK);
        assert_eq!(inst.do_step(t, 0.05), fmi2OK);
        let (status, margin) = (inst.integer(vr::STATUS), inst.real(vr::DECK_EDGE_MARGIN));
        match off_at {
            None if status == 5 => {
                assert!(before > 0.0 && margin <= 0.0, "the margin crosses 0 in this step: {before} -> {margin} m");
                assert!(inst.real(vr::SLIDE_DISTANCE) > 0.5, "it slid there");
                off_at = Some(t);
                held = inst.get_real(&real_outputs()).1;
            }
            None => assert!(margin > 0.0, "status {status} with margin {margin} m at {t} s"),
            Some(t0) => {
                assert_eq!(status, 5, "latched");
                let now = inst.get_real(&real_outputs()).1;
                for ((a, b), r) in now.iter().zip(&held).zip(real_outputs()) {
                    assert!(a.to_bits() == b.to_bits(), "vr {r} moved after going off the deck at {t0} s");
                }
            }
        }
        before = margin;
    }
    let t0 = off_at.expect("the helicopter slides off the starboard edge");
    eprintln!("off the deck's starboard edge at {t0:.2} s");
    let warnings = inst.messages().iter().filter(|m| m.message.contains("past the deck's edge")).count();
    assert_eq!(warnings, 1, "one warning");
}

/// A skid aircraft file: the NH90's file with four braked skid points of tyre stiffness `k` N/m (in-plane).
fn stiff_skid(k: f64) -> String {
    let nh90 = std::fs::read_to_string(common::repo_path("src/models/helideck/data/nh90.toml")).unwrap();
    let (start, end) = (nh90.find("[[gear]]").unwrap(), nh90.find("[friction]").unwrap());
    let point = |name: &str, x: f64, y: f64| {
        format!(
            "[[gear]]\nname = \"{name}\"\nposition = {{ value = [{x}, {y}, -1.8], unit = \"m\", origin = \"test\" }}\n\
             stiffness = {{ value = [{k}, {k}, 8.0e5], unit = \"N/m\", origin = \"test\" }}\ntyre = \"braked\"\n"
        )
    };
    let gears = [
        point("skid_fl", 1.5, 1.2),
        point("skid_fr", 1.5, -1.2),
        point("skid_rl", -1.5, 1.2),
        point("skid_rr", -1.5, -1.2),
    ];
    format!("{}{}\n{}", &nh90[..start], gears.concat(), &nh90[end..])
}

#[test]
fn a_stiff_skid_packages_with_a_default_step_it_can_take_and_runs_the_dynamic_mode_at_it() {
    // Tyre stiffness 4e8 N/m: the gear's step limit 1 / w_max is far below 0.002 s. The packaged FMU declares
    // dynamic.stepSize start = min(0.002, 0.125 / w_max) (its stiffest configuration), an instance starts with
    // it, the dynamic mode runs at it, and simulate --mode dynamic does without --step-size.
    use helideck::models::helideck::fmu::table::Table;
    let text = stiff_skid(4e8);
    let ac = Aircraft::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let cfg = Config::reference(ac.friction_efficiency);
    let limit = helideck::models::helideck::Plant::new(&ac, &cfg, &DeckState::default()).step_limit_s();
    let step = helideck::models::helideck::default_step_s(&ac);
    eprintln!("stiff skid: step limit {limit:.4e} s, default step {step:.4e} s");
    assert!(limit < 0.002, "the gear cannot take 0.002 s ({limit} s)");
    assert!(step <= 0.125 * limit * (1.0 + 1e-12) && step > 0.0, "default {step} s against the limit {limit} s");
    assert_eq!(helideck::models::helideck::default_step_s(&Aircraft::sh2f()), 0.002, "the SH-2F keeps 0.002 s");
    // packaged: the modelDescription's start value
    let file = common::scratch_file("fmi_dynamic", "stiff_skid.toml");
    std::fs::write(&file, &text).unwrap();
    let fmu = common::scratch_file("fmi_dynamic", "stiff_skid.fmu");
    let o = common::helideck(&["package", "--aircraft", common::s(&file), "--out", common::s(&fmu)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = Table::new(&ac, text.as_bytes());
    let md = helideck::models::helideck::fmu::description::model_description_xml(&table);
    let row = md.find("name=\"dynamic.stepSize\"").expect("the step's row");
    let tail = &md[row..];
    let at = tail.find("start=\"").expect("a start value") + 7;
    let declared: f64 = tail[at..at + tail[at..].find('"').unwrap()].parse().unwrap();
    assert_eq!(declared, step, "the declared start value");
    // an instance of it starts with that step and runs the dynamic mode
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stiff skid resources");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(helideck::models::helideck::fmu::AIRCRAFT_RESOURCE), &text).unwrap();
    let inst = common::fmu::Instance::new(common::library(), "skid", &table.guid, &common::fmu::file_uri(&dir), true)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK, "{}", inst.last_message());
    let step_vr = table.by_name("dynamic.stepSize").unwrap().vr;
    assert_eq!(inst.get_real(&[step_vr]).1[0], step, "the instance starts with the declared step");
    assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[0.1]), fmi2OK);
    assert_eq!(inst.do_step(0.0, 0.02), fmi2OK, "{}", inst.last_message());
    let total: f64 =
        ac.gear_names().iter().map(|g| inst.real(table.by_name(&format!("gear.{g}.normalForce")).unwrap().vr)).sum();
    assert!(total > 0.5 * ac.weight_n && total.is_finite(), "the gear carries the helicopter: {total} N");
    // and simulate --mode dynamic without --step-size
    let motion = common::scratch_file("fmi_dynamic", "skid_motion.csv");
    std::fs::write(&motion, "time,ship.roll\n0,0\n0.1,0.02\n0.2,0.04\n").unwrap();
    let o = common::helideck(&[
        "simulate",
        "--aircraft",
        common::s(&file),
        "--mode",
        "dynamic",
        "--motion",
        common::s(&motion),
        "--no-limits",
    ]);
    let out = common::ok(&o);
    assert!(out.contains(&format!("internal step {step} s")), "{out}");
}
