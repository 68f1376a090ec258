//! The ship-motion generator (MOTION.md): its statistics against the spectral prediction, seeds,
//! heading trends, analytic derivatives, deck-point kinematics, and the `helideck motion` command
//! (columns, units, reproducibility, refused options).

use helideck::models::shipmotion::{
    DeckMotion, FRIGATE_TOML, MotionGenerator, Seaway, ShipModel, Spreading, Synthesis, predict, significant_amplitude,
    spot_acceleration,
};
use nalgebra::Vector3;
use std::path::PathBuf;

mod common;

const HOUR: f64 = 3600.0;
const DT: f64 = 1.0 / 3.0;

fn sea(state: u32, heading_deg: f64, spreading: Spreading) -> Seaway {
    Seaway { spreading, ..Seaway::sea_state(state, heading_deg.to_radians()).expect("tabulated") }
}

fn record(sea: &Seaway, seed: u64, hours: f64) -> Vec<DeckMotion> {
    let synthesis = Synthesis { components: if sea.spreading == Spreading::Cos2 { 1024 } else { 256 }, seed };
    MotionGenerator::new(&ShipModel::frigate(), sea, &synthesis).expect("generator").series(hours * HOUR, DT)
}

fn sig_roll(r: &[DeckMotion]) -> f64 {
    significant_amplitude(r.iter().map(|m| m.roll_rad))
}

fn sig_pitch(r: &[DeckMotion]) -> f64 {
    significant_amplitude(r.iter().map(|m| m.pitch_rad))
}

#[test]
fn significant_roll_of_a_long_record_is_within_10_percent_of_the_spectral_prediction() {
    let ship = ShipModel::frigate();
    for (s, heading, spreading) in [
        (5, 90.0, Spreading::LongCrested),
        (4, 120.0, Spreading::LongCrested),
        (6, 60.0, Spreading::LongCrested),
        (5, 90.0, Spreading::Cos2),
    ] {
        let sea = sea(s, heading, spreading);
        let r = record(&sea, 7, 3.0);
        let p = predict(&ship, &sea);
        let ratio = sig_roll(&r) / p.roll_rad;
        assert!(p.roll_rad > 1f64.to_radians(), "sea state {s} at {heading} deg should roll the ship");
        assert!(
            (ratio - 1.0).abs() < 0.10,
            "sea state {s}, {heading} deg, {spreading:?}: record / 2 sqrt(m0) = {ratio:.3}"
        );
    }
}

#[test]
fn significant_pitch_in_head_seas_is_within_10_percent_of_the_spectral_prediction() {
    let sea = sea(6, 180.0, Spreading::LongCrested);
    let r = record(&sea, 3, 3.0);
    let ratio = sig_pitch(&r) / predict(&ShipModel::frigate(), &sea).pitch_rad;
    assert!((ratio - 1.0).abs() < 0.10, "pitch record / 2 sqrt(m0) = {ratio:.3}");
}

#[test]
fn different_seeds_give_different_records_with_the_same_statistics() {
    let sea = sea(5, 90.0, Spreading::LongCrested);
    let p = predict(&ShipModel::frigate(), &sea).roll_rad;
    let records: Vec<Vec<DeckMotion>> = (1..=4).map(|seed| record(&sea, seed, 2.0)).collect();
    let sig: Vec<f64> = records.iter().map(|r| sig_roll(r)).collect();
    for (seed, s) in sig.iter().enumerate() {
        assert!(
            (s / p - 1.0).abs() < 0.10,
            "seed {}: significant roll {:.2} deg vs {:.2} deg",
            seed + 1,
            s.to_degrees(),
            p.to_degrees()
        );
    }
    let (lo, hi) = sig.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &s| (lo.min(s), hi.max(s)));
    assert!(hi / lo < 1.15, "seeds scatter: {sig:?}");
    // ... while the records themselves differ sample by sample
    let differ = records[0].iter().zip(&records[1]).filter(|(a, b)| (a.roll_rad - b.roll_rad).abs() > 1e-3).count();
    assert!(differ > records[0].len() / 2, "seeds 1 and 2 give nearly the same record");
}

#[test]
fn beam_seas_roll_more_than_head_seas_and_head_seas_pitch_more_than_beam_seas() {
    for spreading in [Spreading::LongCrested, Spreading::Cos2] {
        let beam = record(&sea(5, 90.0, spreading), 11, 1.0);
        let head = record(&sea(5, 180.0, spreading), 11, 1.0);
        assert!(
            sig_roll(&beam) > 2.0 * sig_roll(&head),
            "{spreading:?}: roll beam {} head {}",
            sig_roll(&beam),
            sig_roll(&head)
        );
        assert!(
            sig_pitch(&head) > 1.2 * sig_pitch(&beam),
            "{spreading:?}: pitch head {} beam {}",
            sig_pitch(&head),
            sig_pitch(&beam)
        );
    }
    // and the roll grows with the sea state
    let rolls: Vec<f64> = (3..=7).map(|s| sig_roll(&record(&sea(s, 90.0, Spreading::LongCrested), 5, 1.0))).collect();
    assert!(rolls.windows(2).all(|w| w[1] > w[0]), "roll by sea state 3..7: {rolls:?}");
}

#[test]
fn rates_and_accelerations_are_the_time_derivatives_of_the_motion() {
    let g = MotionGenerator::new(
        &ShipModel::frigate(),
        &sea(6, 135.0, Spreading::Cos2),
        &Synthesis { components: 400, seed: 9 },
    )
    .unwrap();
    let h = 1e-4;
    for t in [0.0, 17.3, 333.3, 2999.9] {
        let (a, m, b) = (g.sample(t - h), g.sample(t), g.sample(t + h));
        let d = |f: fn(&DeckMotion) -> f64| (f(&b) - f(&a)) / (2.0 * h);
        let pairs = [
            (m.roll_rate_radps, d(|x| x.roll_rad), "roll rate"),
            (m.pitch_rate_radps, d(|x| x.pitch_rad), "pitch rate"),
            (m.heave_rate_mps, d(|x| x.heave_m), "heave rate"),
            (m.roll_accel_radps2, d(|x| x.roll_rate_radps), "roll acceleration"),
            (m.pitch_accel_radps2, d(|x| x.pitch_rate_radps), "pitch acceleration"),
            (m.heave_accel_mps2, d(|x| x.heave_rate_mps), "heave acceleration"),
        ];
        for (analytic, numeric, what) in pairs {
            assert!(
                (analytic - numeric).abs() < 1e-6 * (1.0 + analytic.abs()),
                "t {t}: {what} {analytic} vs difference {numeric}"
            );
        }
    }
}

#[test]
fn the_phase_recurrence_of_a_series_agrees_with_direct_evaluation() {
    let g = MotionGenerator::new(&ShipModel::frigate(), &sea(5, 120.0, Spreading::LongCrested), &Synthesis::default())
        .unwrap();
    let s = g.series(HOUR, DT);
    assert_eq!(s.len(), 10801);
    for i in [0, 1, 255, 256, 257, 5000, 10800] {
        let direct = g.sample(i as f64 * DT);
        assert!((s[i].roll_rad - direct.roll_rad).abs() < 1e-12, "sample {i}");
        assert!((s[i].accel_spot_mps2 - direct.accel_spot_mps2).norm() < 1e-11, "sample {i}");
    }
}

#[test]
fn spot_acceleration_follows_rigid_body_kinematics_with_interface_signs() {
    let r = Vector3::new(-45.0, 0.0, 5.0); // aft and above the motion centre
    // roll accelerating starboard-down (+) swings a spot above the centre toward starboard (-y)
    let a = spot_acceleration(0.0, 0.0, [0.0, 0.0], [0.1, 0.0], 0.0, &r);
    assert!((a - Vector3::new(0.0, -0.5, 0.0)).norm() < 1e-12, "{a}");
    // pitch accelerating bow-down (+) lifts a spot aft of the centre (+z) and pushes one above it forward
    let a = spot_acceleration(0.0, 0.0, [0.0, 0.0], [0.0, 0.1], 0.0, &r);
    assert!((a - Vector3::new(0.5, 0.0, 4.5)).norm() < 1e-12, "{a}");
    // heave on a level deck is deck z; on a deck rolled starboard-down it has a +y (port) component
    let a = spot_acceleration(0.0, 0.0, [0.0, 0.0], [0.0, 0.0], 2.0, &Vector3::zeros());
    assert!((a - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-12);
    let phi = 0.2f64;
    let a = spot_acceleration(phi, 0.0, [0.0, 0.0], [0.0, 0.0], 2.0, &Vector3::zeros());
    assert!((a - Vector3::new(0.0, 2.0 * phi.sin(), 2.0 * phi.cos())).norm() < 1e-12, "{a}");
    // a steady roll rate gives the centripetal acceleration toward the roll axis
    let a = spot_acceleration(0.0, 0.0, [0.2, 0.0], [0.0, 0.0], 0.0, &r);
    assert!((a - Vector3::new(0.0, 0.0, -0.04 * 5.0)).norm() < 1e-12, "{a}");
}

#[test]
fn the_ship_file_round_trips_and_drives_the_responses() {
    let ship = ShipModel::from_toml_str(FRIGATE_TOML).unwrap();
    assert_eq!(ship, ShipModel::frigate());
    assert_eq!(ShipModel::from_toml_str(&ship.to_toml_string()).unwrap(), ship);
    // a more heavily damped roll (say, fins) rolls less
    let mut damped = ship.clone();
    damped.roll.damping_ratio.value = 0.2;
    let s = sea(5, 90.0, Spreading::LongCrested);
    assert!(predict(&damped, &s).roll_rad < 0.7 * predict(&ship, &s).roll_rad);
    // a wrong unit or value is refused naming the field
    let e = ShipModel::from_toml_str(
        &FRIGATE_TOML.replace("unit = \"s\", origin = \"estimate: 13.7", "unit = \"min\", origin = \"estimate: 13.7"),
    )
    .unwrap_err();
    assert_eq!(e.field, "roll.natural_period", "{e}");
    let e = ShipModel::from_toml_str(&FRIGATE_TOML.replace("value = 13.7", "value = -13.7")).unwrap_err();
    assert_eq!(e.field, "hull.beam", "{e}");
}

// ------------------------------------------------------------------------------------------------
// The command

use common::helideck;

fn scratch(name: &str) -> PathBuf {
    common::scratch_file("motion", name)
}

fn interface_inputs() -> Vec<String> {
    common::interface_names("Inputs (")
}

#[test]
fn motion_csv_has_time_and_the_interface_ship_inputs_in_si_units() {
    let out = scratch("columns.csv");
    let o =
        helideck(&["motion", "--sea-state", "5", "--duration", "1200", "--seed", "4", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = common::read_numeric_csv(&out);
    let ship_inputs: Vec<String> = interface_inputs().into_iter().filter(|n| n.starts_with("ship.")).collect();
    assert_eq!(ship_inputs.len(), 9, "INTERFACE.md ship inputs: {ship_inputs:?}");
    let mut expected = vec!["time".to_string()];
    expected.extend(ship_inputs);
    assert_eq!(header, expected);
    assert_eq!(rows.len(), 3601);
    for (i, r) in rows.iter().enumerate() {
        assert!((r[0] - i as f64 / 3.0).abs() < 1e-6, "row {i}: time {}", r[0]);
        assert!(r.iter().all(|v| v.is_finite()));
    }
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    // radians, not degrees: sea state 5 beam seas rolls a frigate by several degrees, well under a radian
    let roll = significant_amplitude(rows.iter().map(|r| r[col("ship.roll")]));
    assert!(roll > 3f64.to_radians() && roll < 20f64.to_radians(), "significant roll {roll} rad");
    // m/s2, gravity excluded: the vertical deck acceleration is centred on 0, not on -9.8 or +9.8
    let az: f64 = rows.iter().map(|r| r[col("ship.accelZ")]).sum::<f64>() / rows.len() as f64;
    assert!(az.abs() < 0.1, "mean ship.accelZ {az}");
    // rates: central differences of the written angles agree with the written rates
    let (ir, ip) = (col("ship.roll"), col("ship.rollRate"));
    let (mut err2, mut rate2) = (0.0, 0.0);
    for w in rows.windows(3) {
        let fd = (w[2][ir] - w[0][ir]) / (2.0 / 3.0);
        err2 += (fd - w[1][ip]).powi(2);
        rate2 += w[1][ip].powi(2);
    }
    assert!(
        (err2 / rate2).sqrt() < 0.05,
        "roll rate vs differences of roll: rms error {:.3} of rms rate",
        (err2 / rate2).sqrt()
    );
}

#[test]
fn the_same_seed_gives_the_same_file_and_another_seed_another() {
    let paths = [scratch("seed_a.csv"), scratch("seed_b.csv"), scratch("seed_c.csv")];
    for (p, seed) in paths.iter().zip(["12", "12", "13"]) {
        let o = helideck(&[
            "motion",
            "--sea-state",
            "6",
            "--duration",
            "300",
            "--heading-to-waves",
            "150",
            "--seed",
            seed,
            "--out",
            p.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let bytes: Vec<Vec<u8>> = paths.iter().map(|p| std::fs::read(p).unwrap()).collect();
    assert_eq!(bytes[0], bytes[1], "same seed, different files");
    assert_ne!(bytes[0], bytes[2], "different seeds, same file");
    // standard output carries the same CSV when no --out is given
    let o = helideck(&["motion", "--sea-state", "6", "--duration", "300", "--heading-to-waves", "150", "--seed", "12"]);
    assert_eq!(o.stdout, bytes[0]);
}

#[test]
fn the_summary_reports_achieved_and_predicted_significant_amplitudes() {
    let out = scratch("summary.csv");
    let o = helideck(&["motion", "--hs", "4", "--tp", "11", "--duration", "7200", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("roll, deg"))
        .unwrap_or_else(|| panic!("no roll line in\n{text}"));
    let v: Vec<f64> = line.split_whitespace().filter_map(|w| w.parse().ok()).collect();
    assert_eq!(v.len(), 2, "{line}");
    assert!((v[0] / v[1] - 1.0).abs() < 0.1, "{line}");
    let s = Seaway { hs_m: 4.0, tp_s: 11.0, heading_rad: 90f64.to_radians(), spreading: Spreading::LongCrested };
    assert!((v[1] - predict(&ShipModel::frigate(), &s).roll_rad.to_degrees()).abs() < 0.01, "{line}");
}

#[test]
fn speed_and_ship_file_options_change_the_motion() {
    let run = |extra: &[&str]| {
        let mut args = vec!["motion", "--sea-state", "5", "--duration", "600", "--heading-to-waves", "180"];
        args.extend(extra);
        let o = helideck(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        o.stdout
    };
    assert_ne!(run(&[]), run(&["--speed-kt", "25"]), "ship speed changes the encounter frequency");
    let ship = scratch("ship.toml");
    std::fs::write(&ship, FRIGATE_TOML.replace("x = { value = -45.0", "x = { value = -30.0")).unwrap();
    assert_ne!(run(&[]), run(&["--ship", ship.to_str().unwrap()]), "the spot position changes the deck accelerations");
}

#[test]
fn bad_options_are_refused_naming_the_option() {
    let bad_ship = scratch("bad_ship.toml");
    std::fs::write(
        &bad_ship,
        FRIGATE_TOML.replace("damping_ratio = { value = 0.08", "damping_ratio = { value = -0.08"),
    )
    .unwrap();
    let cases: [(&[&str], &str); 9] = [
        (&["--sea-state", "9", "--duration", "60"], "--sea-state"),
        (&["--sea-state", "5", "--duration", "-60"], "--duration"),
        (&["--sea-state", "5", "--duration", "0"], "--duration"),
        (&["--sea-state", "5", "--duration", "60", "--hs", "0"], "--hs"),
        (&["--hs", "3", "--duration", "60"], "--tp"),
        (&["--sea-state", "5", "--duration", "60", "--components", "50"], "--components"),
        (&["--sea-state", "5", "--duration", "60", "--speed-kt", "-3"], "--speed-kt"),
        (&["--sea-state", "5", "--duration", "60", "--spreading", "cos8"], "--spreading"),
        (&["--sea-state", "5", "--duration", "60", "--ship", bad_ship.to_str().unwrap()], "roll.damping_ratio"),
    ];
    for (args, named) in cases {
        let mut full = vec!["motion"];
        full.extend(args);
        let o = helideck(&full);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} was accepted");
        assert!(err.contains(named), "{args:?}: message does not name {named}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}: wrote output");
    }
}
