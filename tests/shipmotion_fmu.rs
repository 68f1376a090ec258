//! The shipmotion FMU (src/models/shipmotion/fmu.rs over the generic FMI layer; the cdylib of src/fmus/shipmotion)
//! through its real C ABI: its records equal `helideck motion`'s bit for bit at the same times for the same
//! seed and parameters, at the motion file's 1/3 s step and at the system's 0.1 s step; the relative wind
//! is the vector sum of the true wind and the ship's speed; and the misuse rows of docs/FMU.md hold for it
//! as they do for helideck (the same layer answers them): illegal call sequences, unknown and mistyped
//! value references, outputs and fixed parameters set, out-of-range and NaN values, bad steps, damaged or
//! foreign FMU states, another model's instance pointer, a wrong GUID.

mod common;

use common::fmu::Instance;
use common::{helideck, read_numeric_csv, scratch_file, ship_instance};
use helideck::fmi::fmi2::types::*;
use helideck::models::shipmotion::fmu::{GUID, vr};
use std::ffi::CString;
use std::ptr::null_mut;

const MOTION_COLUMNS: [u32; 9] = [
    vr::SHIP_ROLL,
    vr::SHIP_PITCH,
    vr::SHIP_ROLL_RATE,
    vr::SHIP_PITCH_RATE,
    vr::SHIP_ROLL_ACCEL,
    vr::SHIP_PITCH_ACCEL,
    vr::SHIP_ACCEL_X,
    vr::SHIP_ACCEL_Y,
    vr::SHIP_ACCEL_Z,
];

/// `helideck motion` for (sea state, heading deg, seed, duration): its rows (time, the nine ship.* columns).
fn motion_record(sea_state: u32, heading_deg: f64, seed: i32, duration: f64) -> Vec<Vec<f64>> {
    let out = scratch_file("shipmotion", &format!("motion_{sea_state}_{heading_deg}_{seed}.csv"));
    let o = helideck(&[
        "motion",
        "--sea-state",
        &sea_state.to_string(),
        "--heading-to-waves",
        &heading_deg.to_string(),
        "--seed",
        &seed.to_string(),
        "--duration",
        &duration.to_string(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "helideck motion: {}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = read_numeric_csv(&out);
    assert_eq!(
        header[1..],
        [
            "ship.roll",
            "ship.pitch",
            "ship.rollRate",
            "ship.pitchRate",
            "ship.rollAccel",
            "ship.pitchAccel",
            "ship.accelX",
            "ship.accelY",
            "ship.accelZ"
        ]
    );
    rows
}

/// A ship set to (sea state, heading, seed), initialized at t = 0.
fn ship(sea_state: i32, heading_deg: f64, seed: i32) -> Instance<'static> {
    let s = ship_instance("ship");
    assert_eq!(s.set_integer(&[vr::SEA_STATE, vr::SEA_SEED], &[sea_state, seed]), fmi2OK, "{}", s.last_message());
    assert_eq!(s.set_real(&[vr::SHIP_HEADING_TO_WAVES], &[heading_deg.to_radians()]), fmi2OK);
    assert_eq!(s.initialize(), fmi2OK, "{}", s.last_message());
    s
}

fn bits(inst: &Instance) -> Vec<u64> {
    let (s, v) = inst.get_real(&MOTION_COLUMNS);
    assert_eq!(s, fmi2OK, "{}", inst.last_message());
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn records_equal_helideck_motion_bit_for_bit_at_a_third_of_a_second() {
    for (sea_state, heading, seed) in [(5, 90.0, 1), (6, 150.0, 42), (3, 30.0, 7)] {
        let rows = motion_record(sea_state as u32, heading, seed, 120.0);
        let s = ship(sea_state, heading, seed);
        let h = 1.0 / 3.0;
        for (i, row) in rows.iter().enumerate() {
            if i > 0 {
                // as a master adds its steps: t = the previous point, h = 1/3
                assert_eq!(s.do_step((i - 1) as f64 * h, h), fmi2OK, "{}", s.last_message());
            }
            let want: Vec<u64> = row[1..].iter().map(|x| x.to_bits()).collect();
            assert_eq!(
                bits(&s),
                want,
                "sea state {sea_state}, heading {heading}, seed {seed}: row {i} (t = {})",
                row[0]
            );
        }
    }
}

#[test]
fn records_at_the_systems_tenth_of_a_second_equal_helideck_motion_at_every_whole_second() {
    let rows = motion_record(5, 90.0, 3, 60.0);
    let s = ship(5, 90.0, 3);
    let mut t = 0.0;
    for k in 1..=600u32 {
        assert_eq!(s.do_step(t, 0.1), fmi2OK, "{}", s.last_message());
        t += 0.1; // fmpy's and ecos's accumulated time (0.9999999999999999 after 10 steps)
        if k % 10 == 0 {
            let row = &rows[3 * (k as usize / 10)];
            assert_eq!(row[0], f64::from(k / 10));
            let want: Vec<u64> = row[1..].iter().map(|x| x.to_bits()).collect();
            assert_eq!(bits(&s), want, "t = {t} (k = {k})");
        }
    }
}

#[test]
fn the_relative_wind_is_the_true_wind_plus_the_ships_own_headwind() {
    let s = ship_instance("wind");
    let u = 7.7166667; // ship.speed start value: the frigate data file's 15 kt
    assert_eq!(s.initialize(), fmi2OK);
    let wind = |s: &Instance| (s.real(vr::WIND_SPEED), s.real(vr::WIND_DIRECTION));
    assert_eq!(wind(&s), (u, 0.0), "calm air: the ship's own speed, from ahead");
    let cases = [
        (10.0, 0.0, (u + 10.0, 0.0)),                                             // head wind adds
        (u, std::f64::consts::PI, (0.0, 0.0)), // a following wind at the ship's speed: still air on deck
        (10.0, std::f64::consts::FRAC_PI_2, (u.hypot(10.0), (10.0f64).atan2(u))), // from port beam: ahead of the beam
        (10.0, -std::f64::consts::FRAC_PI_2, (u.hypot(10.0), (-10.0f64).atan2(u))),
    ];
    let mut t = 0.0;
    for (speed, dir, (want_speed, want_dir)) in cases {
        assert_eq!(s.set_real(&[vr::WIND_TRUE_SPEED, vr::WIND_TRUE_DIRECTION], &[speed, dir]), fmi2OK, "tunable");
        assert_eq!(s.do_step(t, 0.1), fmi2OK);
        t += 0.1;
        let (got_speed, got_dir) = wind(&s);
        assert!((got_speed - want_speed).abs() <= 1e-12 * (1.0 + want_speed), "{speed} from {dir}: {got_speed}");
        assert!((got_dir - want_dir).abs() <= 1e-12 || want_speed.abs() < 1e-9, "{speed} from {dir}: {got_dir}");
    }
}

fn assert_refused(inst: &Instance, status: fmi2Status, needles: &[&str]) {
    assert_eq!(status, fmi2Error, "expected fmi2Error; log: {:?}", inst.messages());
    let last = inst.last_message();
    for n in needles {
        assert!(last.contains(n), "message {last:?} should name {n:?}");
    }
}

#[test]
fn misuse_is_refused_naming_the_variable_value_or_call_and_nothing_is_stored() {
    let s = ship_instance("misuse");
    // illegal call sequence: a step before initialization, then only reading, restoring, reset, free
    assert_refused(&s, s.do_step(0.0, 0.1), &["fmi2DoStep", "illegal call sequence", "Instantiated"]);
    assert_refused(&s, s.set_real(&[vr::SHIP_SPEED], &[5.0]), &["illegal call sequence", "Error"]);
    assert_eq!(s.reset(), fmi2OK);
    // unknown and mistyped value references
    assert_refused(&s, s.set_real(&[999], &[1.0]), &["value reference 999", "not a variable"]);
    assert_eq!(s.reset(), fmi2OK);
    assert_refused(&s, s.set_real(&[vr::SEA_STATE], &[5.0]), &["sea.state", "not a Real", "Integer"]);
    assert_eq!(s.reset(), fmi2OK);
    // out of the declared range, NaN: refused naming variable, value and bound; the previous value kept
    assert_refused(
        &s,
        s.set_real(&[vr::SEA_SIGNIFICANT_WAVE_HEIGHT], &[1e300]),
        &["sea.significantWaveHeight = 1e300", "[0, 30]"],
    );
    assert_eq!(s.reset(), fmi2OK);
    assert_refused(&s, s.set_real(&[vr::WIND_TRUE_SPEED], &[f64::NAN]), &["wind.trueSpeed = NaN"]);
    assert_eq!(s.reset(), fmi2OK);
    assert_refused(&s, s.set_integer(&[vr::SEA_STATE], &[9]), &["sea.state = 9", "[0, 8]"]);
    assert_eq!(s.reset(), fmi2OK);
    // an output is not set
    assert_refused(&s, s.set_real(&[vr::SHIP_ROLL], &[0.1]), &["ship.roll", "output"]);
    assert_eq!(s.reset(), fmi2OK);
    // a sea state without a tabulated sea needs both overrides, set first
    assert_refused(
        &s,
        s.set_integer(&[vr::SEA_STATE], &[1]),
        &["sea.state = 1", "sea.significantWaveHeight must be > 0"],
    );
    assert_eq!(s.reset(), fmi2OK);
    assert_refused(&s, s.set_real(&[vr::SEA_PEAK_PERIOD], &[1e-300]), &["sea.peakPeriod = 1e-300", "at least 1 s"]);
    assert_eq!(s.reset(), fmi2OK);
    assert_eq!(s.set_real(&[vr::SEA_SIGNIFICANT_WAVE_HEIGHT, vr::SEA_PEAK_PERIOD], &[0.5, 5.0]), fmi2OK);
    assert_eq!(s.set_integer(&[vr::SEA_STATE], &[1]), fmi2OK);
    assert_eq!(s.initialize(), fmi2OK, "{}", s.last_message());
    assert_eq!(s.real(vr::SEA_SIGNIFICANT_WAVE_HEIGHT), 0.5);
    assert_refused(&s, s.set_real(&[vr::SEA_PEAK_PERIOD], &[0.0]), &["only before fmi2ExitInitializationMode"]);
    assert_eq!(s.reset(), fmi2OK);
    assert_eq!(s.initialize(), fmi2OK);
    // fixed parameters after initialization: refused, kept; tunable ones accepted
    let before = s.real(vr::SHIP_SPEED);
    assert_refused(
        &s,
        s.set_real(&[vr::SHIP_SPEED], &[3.0]),
        &["ship.speed", "fixed", "only before fmi2ExitInitializationMode"],
    );
    assert_eq!(s.real(vr::SHIP_SPEED), before, "refused, not stored");
    assert_eq!(s.reset(), fmi2OK);
    assert_eq!(s.initialize(), fmi2OK);
    assert_eq!(s.set_real(&[vr::WIND_TRUE_SPEED], &[12.0]), fmi2OK, "tunable while stepping");
    // bad steps
    assert_refused(&s, s.do_step(0.0, 0.0), &["communicationStepSize = 0"]);
    assert_eq!(s.reset(), fmi2OK);
    assert_eq!(s.initialize(), fmi2OK);
    assert_refused(&s, s.do_step(0.0, f64::NAN), &["communicationStepSize = NaN"]);
    assert_eq!(s.reset(), fmi2OK);
    assert_eq!(s.initialize(), fmi2OK);
    assert_eq!(s.do_step(0.0, 0.1), fmi2OK);
    assert_refused(&s, s.do_step(5.0, 0.1), &["currentCommunicationPoint = 5", "does not continue"]);
    // a time the generator cannot answer for (its phases W t): refused at the set-up
    let far = ship_instance("far");
    assert_refused(&far, far.setup(f64::MAX), &["startTime = 1.7976931348623157e308 s", "time range +-1000000000 s"]);
}

#[test]
fn a_saved_state_restores_bit_for_bit_and_damaged_or_foreign_bytes_are_refused() {
    let s = ship(5, 90.0, 11);
    let mut t = 0.0;
    for _ in 0..17 {
        assert_eq!(s.do_step(t, 0.1), fmi2OK);
        t += 0.1;
    }
    let (st, mut saved) = s.get_state();
    assert_eq!(st, fmi2OK);
    let bytes = s.serialize(saved).expect("serialize");
    let at_save = bits(&s);
    let mut later = Vec::new();
    for k in 0..5 {
        assert_eq!(s.do_step(t + 0.1 * f64::from(k), 0.1), fmi2OK);
        later.push(bits(&s));
    }
    // into a fresh instance with other parameters: the state carries them
    let fresh = ship(3, 0.0, 2);
    let (st, mut restored) = fresh.deserialize(&bytes);
    assert_eq!(st, fmi2OK, "{}", fresh.last_message());
    assert_eq!(fresh.set_state(restored), fmi2OK, "{}", fresh.last_message());
    assert_eq!(bits(&fresh), at_save);
    for (k, want) in later.iter().enumerate() {
        assert_eq!(fresh.do_step(t + 0.1 * k as f64, 0.1), fmi2OK);
        assert_eq!(&bits(&fresh), want, "step {k} after the restore");
    }
    // damaged bytes
    let (st, _) = fresh.deserialize(&bytes[..bytes.len() - 3]);
    assert_refused(&fresh, st, &["serialized state refused", "truncated"]);
    assert_eq!(fresh.reset(), fmi2OK);
    let mut flipped = bytes.clone();
    flipped[70] ^= 0x04;
    let (st, _) = fresh.deserialize(&flipped);
    assert_refused(&fresh, st, &["checksum"]);
    assert_eq!(fresh.reset(), fmi2OK);
    // a helideck state is not a shipmotion state
    let helo = common::instance("helo");
    assert_eq!(helo.initialize(), fmi2OK);
    let (_, mut hs) = helo.get_state();
    let helo_bytes = helo.serialize(hs).expect("helideck serialize");
    let (st, _) = fresh.deserialize(&helo_bytes);
    assert_refused(&fresh, st, &["not a shipmotion FMU state", "SHMSTATE"]);
    let (st, _) = helo.deserialize(&bytes);
    assert_eq!(st, fmi2Error, "and the other way round: {}", helo.last_message());
    assert!(helo.last_message().contains("not a helideck FMU state"));
    // an importer frees what it got (memcheck counts every state)
    assert_eq!(s.free_state(&mut saved), fmi2OK);
    assert_eq!(fresh.reset(), fmi2OK);
    assert_eq!(fresh.free_state(&mut restored), fmi2OK);
    assert_eq!(helo.reset(), fmi2OK);
    assert_eq!(helo.free_state(&mut hs), fmi2OK);
}

#[test]
fn another_models_instance_pointer_and_a_wrong_guid_are_refused() {
    let ship_lib = common::shipmotion_library();
    let helo = common::instance("helo");
    // a live helideck instance handed to shipmotion's functions: refused by the marker, not used
    let mut x = 0.0;
    let status = unsafe { (ship_lib.api.fmi2GetReal)(helo.c, [vr::SHIP_ROLL].as_ptr(), 1, &mut x) };
    assert_eq!(status, fmi2Error);
    assert_eq!(unsafe { (ship_lib.api.fmi2DoStep)(helo.c, 0.0, 0.1, fmi2True) }, fmi2Error);
    assert_eq!(helo.initialize(), fmi2OK, "the helideck instance is untouched");
    // helideck's GUID is not shipmotion's
    match Instance::new(ship_lib, "wrong", helideck::models::helideck::fmu::GUID, &common::resources_uri(), true) {
        Ok(_) => panic!("shipmotion accepted helideck's GUID"),
        Err(e) => assert!(e.contains("does not match") && e.contains(GUID), "{e}"),
    }
    // Model Exchange is not provided; a NULL resource location is fine (no resources needed)
    let (name, guid) = (CString::new("me").unwrap(), CString::new(GUID).unwrap());
    let book = common::fmu::LogBook::default();
    let cb = common::fmu::callbacks(&book);
    let c = unsafe {
        (ship_lib.api.fmi2Instantiate)(
            name.as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            fmi2True,
        )
    };
    assert!(c.is_null());
    let c = unsafe {
        (ship_lib.api.fmi2Instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            fmi2True,
        )
    };
    assert_ne!(c, null_mut(), "no resources needed");
    unsafe { (ship_lib.api.fmi2FreeInstance)(c) };
}

/// The committed shipmotion.xml's ModelStructure and `<!-- index N -->` comments are the ones its table
/// gives (written by `helideck::fmi::fmi2::description`, not by hand); `HELIDECK_BLESS=1 cargo test
/// --release --test shipmotion_fmu` rewrites them.
#[test]
fn the_ship_descriptions_model_structure_and_index_comments_are_generated_from_its_table() {
    use helideck::fmi::fmi2::description::with_generated_parts;
    use helideck::models::shipmotion::fmu::{MODEL_DESCRIPTION_XML, VARIABLES};
    let want = with_generated_parts(MODEL_DESCRIPTION_XML, &VARIABLES)
        .expect("a ModelStructure and one ScalarVariable per row");
    if want != MODEL_DESCRIPTION_XML {
        let committed = common::repo_path("modelDescription/shipmotion.xml");
        if std::env::var_os("HELIDECK_BLESS").is_some() {
            std::fs::write(&committed, &want).unwrap();
            panic!("rewrote {}: build and test again", committed.display());
        }
        let line = want.lines().zip(MODEL_DESCRIPTION_XML.lines()).position(|(a, b)| a != b).map_or(0, |i| i + 1);
        panic!(
            "{} differs from its generated ModelStructure / index comments at line {line} (HELIDECK_BLESS=1 rewrites it)",
            committed.display()
        );
    }
    // and the check can fail: a wrong index comment or a dropped output is seen
    let broken = MODEL_DESCRIPTION_XML.replacen("<!-- index 2 -->", "<!-- index 7 -->", 1);
    assert_ne!(with_generated_parts(&broken, &VARIABLES).as_deref(), Some(broken.as_str()));
    let dropped = MODEL_DESCRIPTION_XML.replacen("      <Unknown index=\"9\"/>\n", "", 1);
    assert_ne!(with_generated_parts(&dropped, &VARIABLES).as_deref(), Some(dropped.as_str()));
}
