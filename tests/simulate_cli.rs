//! `helideck simulate`: a ship-motion CSV through the model. Asserts the output columns (every
//! INTERFACE.md output), the physics a user reads from a run (a steep roll slides before a wheel lifts,
//! at the `thresholds` angles; wind brings sliding earlier), the summary's counts, and that bad files
//! are refused naming the file, line and column.

use helideck::analysis::simulate::{Sample, run, run_parallel};
use helideck::models::helideck::{Aircraft, Config, DeckState, StepSettings, assess};
use helideck::models::shipmotion::{MotionGenerator, Seaway, ShipModel, Synthesis};
use nalgebra::Vector3;
use std::path::PathBuf;

mod common;

use common::{helideck, json, ok, s};

fn scratch(name: &str) -> PathBuf {
    common::scratch_file("simulate", name)
}

fn interface_outputs() -> Vec<String> {
    common::interface_names("Outputs (")
}

/// A roll record `time, ship.roll` in rad from a list of (time s, roll deg) corners, linear between,
/// sampled at 1/3 s.
fn roll_ramp(name: &str, corners: &[(f64, f64)]) -> PathBuf {
    let path = scratch(name);
    let mut text = String::from("time,ship.roll\n");
    let end = corners.last().unwrap().0;
    let mut i = 0;
    loop {
        let t = i as f64 / 3.0;
        if t > end + 1e-9 {
            break;
        }
        let k = corners.windows(2).position(|w| t <= w[1].0 + 1e-9).unwrap();
        let (a, b) = (corners[k], corners[k + 1]);
        let deg = a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0);
        text += &format!("{t:.6},{:.9}\n", deg.to_radians());
        i += 1;
    }
    std::fs::write(&path, text).unwrap();
    path
}

fn thresholds_deg(extra: &[&str]) -> (f64, f64) {
    let mut args = vec!["thresholds", "--json"];
    args.extend(extra);
    let v = json(&helideck(&args));
    (v["slide"]["ship_roll_deg"].as_f64().unwrap(), v["liftoff"]["ship_roll_deg"].as_f64().unwrap())
}

#[test]
fn the_output_csv_has_every_interface_output_for_every_input_row() {
    let motion = scratch("sea.csv");
    ok(&helideck(&["motion", "--sea-state", "6", "--duration", "60", "--seed", "3", "--out", s(&motion)]));
    let out = scratch("sea_out.csv");
    ok(&helideck(&[
        "simulate",
        "--motion",
        s(&motion),
        "--wind-speed-kt",
        "25",
        "--wind-dir-deg",
        "90",
        "--out",
        s(&out),
    ]));
    let (header, rows) = common::read_numeric_csv(&out);
    let outputs = interface_outputs();
    assert!(outputs.len() >= 24, "INTERFACE.md outputs: {outputs:?}");
    assert_eq!(header[0], "time");
    for name in &outputs {
        assert!(header.contains(name), "column {name} missing from {header:?}");
    }
    let (_, input) = common::read_numeric_csv(&motion);
    assert_eq!(rows.len(), input.len());
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let weight_n = Aircraft::sh2f().weight_n;
    for (r, i) in rows.iter().zip(&input) {
        assert_eq!(r[0], i[0], "time copied");
        assert!(r.iter().all(|v| v.is_finite()));
        // SI: wheel loads in N, of the order of the weight, never negative
        let normal: f64 = ["gear.right.normalForce", "gear.left.normalForce", "gear.tail.normalForce"]
            .iter()
            .map(|n| r[col(n)])
            .sum();
        assert!(normal > 0.5 * weight_n && normal < 1.5 * weight_n, "normal loads sum {normal} N");
        assert!(r[col("limit.valid")] == 1.0 && r[col("limit.slideRoll")].abs() <= 60f64.to_radians() + 1e-9);
        assert!([0.0, 1.0, 2.0, 3.0].contains(&r[col("status")]));
    }
    // each row is the model's answer for that row's inputs (the motion file's columns by name, the wind of
    // the options): the command feeds the right inputs to the right place and labels its columns right
    let (in_header, _) = common::read_numeric_csv(&motion);
    let icol = |n: &str| in_header.iter().position(|h| h == n).unwrap_or_else(|| panic!("motion column {n}"));
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    for (r, i) in rows.iter().zip(&input) {
        let deck = DeckState {
            roll_rad: i[icol("ship.roll")],
            pitch_rad: i[icol("ship.pitch")],
            roll_rate_radps: i[icol("ship.rollRate")],
            pitch_rate_radps: i[icol("ship.pitchRate")],
            roll_accel_radps2: i[icol("ship.rollAccel")],
            pitch_accel_radps2: i[icol("ship.pitchAccel")],
            accel_deck_mps2: Vector3::new(i[icol("ship.accelX")], i[icol("ship.accelY")], i[icol("ship.accelZ")]),
            wind_speed_mps: 25.0 / 1.9438444924406046,
            wind_direction_rad: 90f64.to_radians(),
            rotor_thrust_n: 0.0,
        };
        let want = assess(&ac, &cfg, &deck);
        for (w, wheel) in ["right", "left", "tail"].iter().enumerate() {
            for (c, comp) in [(2, "normalForce"), (1, "sideForce"), (0, "dragForce")] {
                let got = r[col(&format!("gear.{wheel}.{comp}"))];
                let d = (got - want.gear_force_n[w][c]).abs();
                assert!(
                    d < 1e-6 * weight_n,
                    "t {} s: gear.{wheel}.{comp} {got} N, model {} N",
                    r[0],
                    want.gear_force_n[w][c]
                );
            }
        }
        assert_eq!(r[col("status")], want.status as i32 as f64, "t {} s: status", r[0]);
        assert_eq!(r[col("slide.active")] == 1.0, want.slide_active, "t {} s: slide.active", r[0]);
        assert!((r[col("slide.margin")] - want.margins.slide).abs() < 1e-8, "t {} s: slide.margin", r[0]);
    }
}

#[test]
fn a_steep_roll_slides_before_a_wheel_lifts_at_the_threshold_angles() {
    // 0 to 40 deg starboard-down in 40 s, no other motion: the quasi-steady answer is the thresholds one
    let motion = roll_ramp("ramp.csv", &[(0.0, 0.0), (40.0, 40.0)]);
    let v = json(&helideck(&["simulate", "--motion", s(&motion), "--json"]));
    let slide = v["first_slide_s"].as_f64().expect("the ramp slides");
    let liftoff = v["first_liftoff_s"].as_f64().expect("the ramp lifts a wheel");
    assert!(slide < liftoff, "slide at {slide} s, lift-off at {liftoff} s");
    let (slide_deg, liftoff_deg) = thresholds_deg(&[]);
    // one sample is 1/3 s = 1/3 deg of ramp
    assert!(slide >= slide_deg && slide < slide_deg + 0.34, "first slide at {slide} s, threshold {slide_deg} deg");
    assert!(
        liftoff >= liftoff_deg && liftoff < liftoff_deg + 0.34,
        "first lift-off at {liftoff} s, threshold {liftoff_deg} deg"
    );
    let (ms, ml) = (v["min_slide_margin"].as_f64().unwrap(), v["min_liftoff_margin"].as_f64().unwrap());
    assert!(ms.is_finite() && ms < 0.0 && ml.is_finite() && ml < 0.0, "margins {ms} {ml}");
    assert_eq!(v["slide_events"], 1);
    assert_eq!(v["liftoff_events"], 1);
    // at risk from the first slide to the end
    let risk = v["time_at_risk_s"].as_f64().unwrap();
    assert!((risk - (40.0 - slide)).abs() < 0.34, "time at risk {risk}");
}

#[test]
fn port_beam_wind_brings_the_first_slide_earlier() {
    let motion = roll_ramp("ramp_wind.csv", &[(0.0, 0.0), (30.0, 30.0)]);
    let calm = json(&helideck(&["simulate", "--motion", s(&motion), "--json", "--no-limits"]));
    let windy = json(&helideck(&[
        "simulate",
        "--motion",
        s(&motion),
        "--json",
        "--no-limits",
        "--wind-speed-kt",
        "40",
        "--wind-dir-deg",
        "90",
    ]));
    let (c, w) = (calm["first_slide_s"].as_f64().unwrap(), windy["first_slide_s"].as_f64().unwrap());
    assert!(w < c - 1.0, "first slide calm {c} s, 40 kt port beam wind {w} s");
    // and a wetter deck earlier still
    let wet = json(&helideck(&["simulate", "--motion", s(&motion), "--json", "--no-limits", "--friction", "0.3"]));
    assert!(wet["first_slide_s"].as_f64().unwrap() < c - 1.0);
}

#[test]
fn events_are_counted_per_entry_and_per_hour() {
    // two excursions past the slide threshold, the second held
    let motion = roll_ramp("two.csv", &[(0.0, 0.0), (25.0, 25.0), (50.0, 0.0), (75.0, 25.0), (90.0, 25.0)]);
    let v = json(&helideck(&["simulate", "--motion", s(&motion), "--json", "--no-limits"]));
    assert_eq!(v["slide_events"], 2);
    assert_eq!(v["liftoff_events"], 0);
    let per_hour = v["slide_events_per_hour"].as_f64().unwrap();
    assert!((per_hour - 2.0 * 3600.0 / 90.0).abs() < 1e-9, "{per_hour}");
    let (slide_deg, _) = thresholds_deg(&[]);
    let expected_risk = 3.0 * (25.0 - slide_deg) + 15.0;
    let risk = v["time_at_risk_s"].as_f64().unwrap();
    assert!((risk - expected_risk).abs() < 0.7, "time at risk {risk} s, expected about {expected_risk}");
    let pct = v["time_at_risk_percent"].as_f64().unwrap();
    assert!((pct - 100.0 * risk / 90.0).abs() < 1e-9);
}

#[test]
fn limit_outputs_match_the_thresholds_command_and_go_invalid_without_limits() {
    let motion = roll_ramp("limits.csv", &[(0.0, 0.0), (5.0, 5.0)]);
    let out = scratch("limits_out.csv");
    ok(&helideck(&["simulate", "--motion", s(&motion), "--out", s(&out), "--limits"]));
    let (header, rows) = common::read_numeric_csv(&out);
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let (slide_deg, liftoff_deg) = thresholds_deg(&["--side", "both"]);
    for r in &rows {
        assert!(
            (r[col("limit.slideRoll")].to_degrees() - slide_deg).abs() < 1e-3,
            "{}",
            r[col("limit.slideRoll")].to_degrees()
        );
        assert!((r[col("limit.liftoffRoll")].to_degrees() - liftoff_deg).abs() < 1e-3);
    }
    ok(&helideck(&["simulate", "--motion", s(&motion), "--out", s(&out), "--no-limits"]));
    let (_, rows) = common::read_numeric_csv(&out);
    assert!(rows.iter().all(|r| r[col("limit.valid")] == 0.0 && r[col("limit.slideRoll")] == 0.0));
}

#[test]
fn missing_optional_columns_read_as_zero() {
    let short = roll_ramp("short.csv", &[(0.0, 0.0), (10.0, 12.0)]);
    let text = std::fs::read_to_string(&short).unwrap();
    let full = scratch("full.csv");
    let mut t = String::from(
        "time,ship.accelY,ship.roll,ship.pitch,ship.rollRate,ship.pitchRate,ship.rollAccel,ship.pitchAccel,ship.accelX,ship.accelZ,wind.speed,wind.direction,rotor.thrust\n",
    );
    for l in text.lines().skip(1) {
        let (time, roll) = l.split_once(',').unwrap();
        // a file without wind columns gets the calm default, wind "from 90 deg" (pi/2 exactly)
        t += &format!("{time},0,{roll},0,0,0,0,0,0,0,0,1.5707963267948966,0\n");
    }
    std::fs::write(&full, t).unwrap();
    let (a, b) = (scratch("short_out.csv"), scratch("full_out.csv"));
    ok(&helideck(&["simulate", "--motion", s(&short), "--out", s(&a), "--no-limits"]));
    ok(&helideck(&["simulate", "--motion", s(&full), "--out", s(&b), "--no-limits"]));
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn a_file_without_a_required_column_is_refused_naming_it() {
    for (name, header, missing) in
        [("no_roll.csv", "time,ship.pitch", "ship.roll"), ("no_time.csv", "t,ship.roll", "time")]
    {
        let p = scratch(name);
        std::fs::write(&p, format!("{header}\n0,0\n0.333333,0.01\n")).unwrap();
        let o = helideck(&["simulate", "--motion", s(&p)]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success());
        assert!(err.contains(&format!("{}:1", p.display())) && err.contains(&format!("\"{missing}\"")), "{err}");
    }
}

#[test]
fn a_bad_row_is_refused_naming_the_file_line_and_column() {
    let cases = [
        ("text.csv", "0.666667,abc\n", "column \"ship.roll\""),
        ("short_row.csv", "0.666667\n", "1 fields"),
        ("time_back.csv", "0.2,0.01\n", "does not increase"),
        ("nan.csv", "0.666667,NaN\n", "not finite"),
    ];
    for (name, bad, says) in cases {
        let p = scratch(name);
        // line 1 comment, 2 header, 3-4 good rows, 5 the bad one
        std::fs::write(&p, format!("# a comment\ntime,ship.roll\n0,0\n0.333333,0.01\n{bad}1.0,0.02\n")).unwrap();
        let o = helideck(&["simulate", "--motion", s(&p)]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{name} accepted");
        assert!(err.contains(&format!("{}:5:", p.display())) && err.contains(says), "{name}: {err}");
    }
    // a value the model refuses (negative wind speed) names the line and the FMU input
    let p = scratch("neg_wind.csv");
    std::fs::write(&p, "time,ship.roll,wind.speed\n0,0,5\n0.333333,0.01,-5\n").unwrap();
    let err = String::from_utf8_lossy(&helideck(&["simulate", "--motion", s(&p)]).stderr).into_owned();
    assert!(err.contains(&format!("{}:3:", p.display())) && err.contains("wind.speed"), "{err}");
    // and a missing file names the file
    let err = String::from_utf8_lossy(&helideck(&["simulate", "--motion", "no/such/file.csv"]).stderr).into_owned();
    assert!(err.contains("no/such/file.csv"), "{err}");
}

#[test]
fn bad_condition_options_are_refused_naming_the_option() {
    let motion = roll_ramp("opt.csv", &[(0.0, 0.0), (1.0, 1.0)]);
    for (args, named) in [
        (vec!["--wind-speed-kt", "-4"], "--wind-speed-kt"),
        (vec!["--friction=-0.5"], "--friction"),
        (vec!["--rotor", "spinning"], "--rotor"),
    ] {
        let mut full = vec!["simulate", "--motion", s(&motion)];
        full.extend(args.iter());
        let o = helideck(&full);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(named), "{args:?}: {err}");
    }
}

#[test]
fn without_a_motion_file_the_embedded_sea_state_case_runs_and_plots() {
    let png = scratch("default.png");
    let o = helideck(&["simulate", "--no-limits", "--plot", s(&png)]);
    let text = ok(&o);
    assert!(text.contains("embedded case: sea state 5"), "{text}");
    for label in [
        "first slide",
        "first lift-off",
        "time at risk",
        "min slide margin",
        "min lift-off margin",
        "slide events",
        "lift-off events",
    ] {
        assert!(text.contains(label), "summary lacks {label}: {text}");
    }
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.len() > 20_000, "PNG of {} bytes", bytes.len());
    let v = json(&helideck(&["simulate", "--no-limits", "--json"]));
    assert_eq!(v["samples"], 5401);
    assert_eq!(v["duration_s"], 1800.0);
}

#[test]
fn chunked_parallel_run_equals_the_sequential_run_bit_for_bit() {
    // The limit search is seeded by the previous step; MODEL.md requires the answer not to depend on it.
    let sea = Seaway::sea_state(6, 70f64.to_radians()).unwrap();
    let g = MotionGenerator::new(&ShipModel::frigate(), &sea, &Synthesis::default()).unwrap();
    let samples: Vec<Sample> = g
        .series(70.0, 1.0 / 3.0)
        .iter()
        .map(|m| {
            let mut deck = m.deck_state();
            deck.wind_speed_mps = 8.0;
            deck.wind_direction_rad = 1.0;
            Sample { time_s: m.time_s, deck }
        })
        .collect();
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    // With ship.differentiateAngles each chunk must also start from the right angle history.
    for differentiate_angles in [false, true] {
        let settings = StepSettings {
            config: cfg,
            differentiate_angles,
            limits: true,
            mode: helideck::models::helideck::Mode::QuasiSteady,
            edges: helideck::models::helideck::DeckEdges::FRIGATE,
        };
        let a = run(&ac, &settings, &samples, |_| {}).unwrap();
        let b = run_parallel(&ac, &settings, &samples, 23, &|_| {}).unwrap();
        assert_eq!(a.len(), samples.len());
        assert!(a == b, "parallel and sequential runs differ (differentiateAngles {differentiate_angles})");
        if differentiate_angles {
            // the derived rates are the record's own to the backward-difference error, not zero
            let k = 100;
            let (given, derived) = (samples[k].deck.roll_rate_radps, a[k].result.deck.roll_rate_radps);
            assert!(derived != 0.0 && (derived - given).abs() < 0.2 * given.abs().max(1e-3), "{derived} vs {given}");
        }
    }
}
