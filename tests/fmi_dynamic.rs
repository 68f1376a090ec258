//! The dynamic mode through the FMU's C ABI (docs/MODEL.md section 9, INTERFACE.md "Dynamic mode"): the
//! same answers as the model room, a state saved mid-slide and restored (also through serialized bytes)
//! reproducing the run bit for bit, refused parameters, the tipped-over warning, and the quasi-steady mode
//! unchanged by the new parameters.

mod common;

use helideck::fmi::types::*;
use helideck::fmi::variables::{VARIABLES, VarType, vr};
use helideck::model::{Aircraft, Config, DeckState, DynamicParams, Mode, StepSettings, Stepper};

use common::{DECK_INPUTS as INPUTS, deck_values};

/// 30 s of sea state 6 in beam seas at 10 Hz.
fn record() -> Vec<DeckState> {
    common::beam_sea_record(6, 30.0, 0.1)
}

/// Every Real output's value reference.
fn real_outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == helideck::fmi::variables::Causality::Output)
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
        edges: helideck::model::DeckEdges::FRIGATE,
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
    assert_eq!(b.set_real(&[vr::DYNAMIC_STEP_SIZE, vr::LANDING_SINK_RATE], &[0.001, 2.0]), fmi2OK);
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
