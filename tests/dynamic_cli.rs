//! `helideck simulate --mode dynamic|both` and `--sink-rate` through the real binary: the CSV carries the
//! dynamic outputs and they move in a run that slides, the summary's slide path is the one a reader
//! integrates from the CSV, a touchdown loads the gear beyond its static load, the comparison's columns
//! are those of the two separate runs, and bad options are refused naming them before any work.

use std::path::PathBuf;

mod common;

use common::{helideck, json, ok, read_numeric_csv, s};

fn scratch(name: &str) -> PathBuf {
    common::scratch_file("dynamic-cli", name)
}

fn col(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

/// A level, still deck for `seconds` at 1/3 s.
fn level_deck(name: &str, seconds: f64) -> PathBuf {
    let path = scratch(name);
    let mut text = String::from("time,ship.roll\n");
    let n = (seconds * 3.0).round() as usize;
    for k in 0..=n {
        text += &format!("{},0\n", k as f64 / 3.0);
    }
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn the_embedded_case_slides_in_dynamic_mode_and_the_summary_path_is_the_csv_path() {
    // The embedded sea-state-5 case (20 kt from 60 deg, friction 0.5) slides once in the quasi-steady
    // verdict; the dynamic mode must carry the motion in its CSV.
    let out = scratch("embedded-dynamic.csv");
    let j = json(&helideck(&["simulate", "--mode", "dynamic", "--out", s(&out), "--json"]));
    let (header, rows) = read_numeric_csv(&out);
    for name in ["slide.distance", "helo.vx", "helo.vy", "helo.vz", "helo.x", "helo.y", "gear.right.slipping"] {
        col(&header, name);
    }
    let (x, y, active) = (col(&header, "helo.x"), col(&header, "helo.y"), col(&header, "slide.active"));
    let (vx, vy, vz, dist) =
        (col(&header, "helo.vx"), col(&header, "helo.vy"), col(&header, "helo.vz"), col(&header, "slide.distance"));
    for c in [vx, vy, vz, dist] {
        assert!(rows.iter().any(|r| r[c] != 0.0), "{} is zero throughout a run that slides", header[c]);
    }
    // the path of the c.g. over the deck while slide.active, integrated from the CSV
    let mut path = 0.0;
    let mut events = 0;
    for k in 1..rows.len() {
        if rows[k][active] == 1.0 {
            path += ((rows[k][x] - rows[k - 1][x]).powi(2) + (rows[k][y] - rows[k - 1][y]).powi(2)).sqrt();
        }
        if rows[k][active] == 1.0 && rows[k - 1][active] == 0.0 {
            events += 1;
        }
    }
    let d = &j["dynamic"];
    let total = d["total_slide_m"].as_f64().unwrap();
    assert!(total > 0.01, "the case slides a visible distance: {total} m");
    assert!((total - path).abs() <= 1e-12 * path.max(1.0), "summary {total} m, CSV path {path} m");
    assert_eq!(d["slide_events"].as_array().unwrap().len(), events);
    // the straight-line distance from the start cannot exceed the path slid plus the creep of partial slip
    let last = rows.last().unwrap()[dist];
    assert_eq!(d["final_slide_distance_m"].as_f64().unwrap(), last);
    // the largest slide speed is one the CSV shows while sliding
    let vmax =
        rows.iter().filter(|r| r[active] == 1.0).map(|r| (r[vx] * r[vx] + r[vy] * r[vy]).sqrt()).fold(0.0, f64::max);
    assert_eq!(d["max_slide_speed_mps"].as_f64().unwrap(), vmax);
    assert!(vmax > 0.0);
}

#[test]
fn a_touchdown_loads_the_gear_beyond_its_static_load() {
    let deck = level_deck("level.csv", 3.0);
    let j = json(&helideck(&["simulate", "--motion", s(&deck), "--mode", "dynamic", "--sink-rate", "2", "--json"]));
    let td = &j["touchdown"];
    let total = td["peak_total_n"].as_f64().unwrap();
    let statics = td["static_total_n"].as_f64().unwrap();
    // 2 m/s onto springs and dampers: the gear must take more than the weight to stop the sink
    assert!(total > 1.3 * statics, "peak {total} N against static {statics} N");
    for g in td["gears"].as_array().unwrap() {
        let (peak, st) = (g["peak_n"].as_f64().unwrap(), g["static_n"].as_f64().unwrap());
        assert!(peak > st, "{}: peak {peak} N not above its static {st} N", g["gear"]);
        let t = g["peak_time_s"].as_f64().unwrap();
        assert!(t > 0.0 && t < 0.5, "{}: peak at {t} s, not in the impact", g["gear"]);
    }
    // at rest on the same deck the loads stay at the static ones: no touchdown section, no wheel off
    let rest = json(&helideck(&["simulate", "--motion", s(&deck), "--mode", "dynamic", "--json"]));
    assert!(rest.get("touchdown").is_none());
    assert_eq!(rest["dynamic"]["total_slide_m"].as_f64().unwrap(), 0.0);
    let plot = scratch("touchdown.png");
    ok(&helideck(&["simulate", "--motion", s(&deck), "--mode", "dynamic", "--sink-rate", "2", "--plot", s(&plot)]));
    assert!(std::fs::read(&plot).unwrap().starts_with(b"\x89PNG"));
}

#[test]
fn the_comparison_columns_are_those_of_the_two_runs() {
    let motion = scratch("ss6.csv");
    ok(&helideck(&[
        "motion",
        "--sea-state",
        "6",
        "--duration",
        "120",
        "--heading-to-waves",
        "90",
        "--seed",
        "3",
        "--out",
        s(&motion),
    ]));
    let (qs, dynamic, both) = (scratch("qs.csv"), scratch("dyn.csv"), scratch("both.csv"));
    let common = ["simulate", "--motion", s(&motion), "--friction", "0.4"];
    ok(&helideck(&[&common[..], &["--out", s(&qs)]].concat()));
    ok(&helideck(&[&common[..], &["--mode", "dynamic", "--out", s(&dynamic)]].concat()));
    let j = json(&helideck(&[&common[..], &["--mode", "both", "--out", s(&both), "--json"]].concat()));
    let (hq, rq) = read_numeric_csv(&qs);
    let (hd, rd) = read_numeric_csv(&dynamic);
    let (hb, rb) = read_numeric_csv(&both);
    assert_eq!(rq.len(), rb.len());
    for (name, h, r, src) in [
        ("qs.slide.active", &hq, &rq, "slide.active"),
        ("qs.slide.margin", &hq, &rq, "slide.margin"),
        ("dyn.slide.active", &hd, &rd, "slide.active"),
        ("slide.distance", &hd, &rd, "slide.distance"),
    ] {
        let (cb, cs) = (col(&hb, name), col(h, src));
        assert!(rb.iter().zip(r.iter()).all(|(b, x)| b[cb] == x[cs]), "{name} differs from the run's {src}");
    }
    let c = &j["comparison"];
    let qs_events = c["qs_slide_events"].as_u64().unwrap();
    assert!(qs_events > 0 && c["dyn_total_slide_m"].as_f64().unwrap() > 0.0, "both show something: {c}");
    let path = rb.last().unwrap()[col(&hb, "dyn.slide.path")];
    assert!((path - c["dyn_total_slide_m"].as_f64().unwrap()).abs() <= 1e-12 * path);
}

#[test]
fn bad_dynamic_options_are_refused_naming_them_before_any_work() {
    let deck = level_deck("bad.csv", 1.0);
    let out = scratch("never.csv");
    let _ = std::fs::remove_file(&out);
    for (args, name) in [
        (vec!["--mode", "dynamic", "--step-size", "0.5"], "--step-size"),
        (vec!["--mode", "dynamic", "--step-size", "0"], "--step-size"),
        (vec!["--mode", "dynamic", "--step-size", "nan"], "--step-size"),
        (vec!["--mode", "dynamic", "--step-size", "-0.001"], "--step-size"),
        (vec!["--mode", "dynamic", "--sink-rate", "-1"], "--sink-rate"),
        (vec!["--mode", "dynamic", "--sink-rate", "11"], "--sink-rate"),
        (vec!["--mode", "both", "--sink-rate", "inf"], "--sink-rate"),
        (vec!["--step-size", "0.001"], "--step-size"),
        (vec!["--mode", "quasi-steady", "--sink-rate", "1"], "--sink-rate"),
        (vec!["--mode", "sideways"], "--mode"),
        (vec!["--mode", "dynamic", "--deck-edges", "0,12,7,7"], "--deck-edges"),
        (vec!["--mode", "dynamic", "--deck-edges", "10,-1,7,7"], "--deck-edges"),
        (vec!["--deck-edges", "10,12,7"], "--deck-edges"),
        (vec!["--deck-edges", "10,12,seven,7"], "--deck-edges"),
    ] {
        let o = helideck(&[&["simulate", "--motion", s(&deck), "--out", s(&out)][..], &args[..]].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(name), "{args:?}: the message does not name {name}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?}: wrote {} before refusing", out.display());
    }
}

#[test]
fn a_steep_ramp_in_a_beam_wind_lifts_a_wheel_and_tips_over_as_the_csv_shows() {
    // 0 to 45 deg over 60 s, 30 kt port-beam wind, friction 0.9: a wheel lifts before the tyres let go, and
    // three wheels have no two-wheel stance: the helicopter tips over (status 4, latched).
    let path = scratch("ramp.csv");
    let mut text = String::from("time,ship.roll\n");
    for k in 0..=240 {
        let t = k as f64 / 3.0;
        text += &format!("{t},{}\n", (45.0 * t / 60.0).min(45.0_f64).to_radians());
    }
    std::fs::write(&path, text).unwrap();
    let out = scratch("ramp-out.csv");
    let plot = scratch("ramp.png");
    let args = [
        "simulate",
        "--motion",
        s(&path),
        "--mode",
        "dynamic",
        "--friction",
        "0.9",
        "--wind-speed-kt",
        "30",
        "--wind-dir-deg",
        "90",
    ];
    let j = json(&helideck(&[&args[..], &["--out", s(&out), "--plot", s(&plot), "--json"]].concat()));
    let (header, rows) = read_numeric_csv(&out);
    let (t, status, lift) = (col(&header, "time"), col(&header, "status"), col(&header, "liftoff.active"));
    let d = &j["dynamic"];
    let tipped = d["tipped_over_s"].as_f64().expect("tips over");
    let first4 = rows.iter().find(|r| r[status] == 4.0).expect("status 4 in the CSV")[t];
    assert_eq!(tipped, first4);
    assert!(rows.iter().skip_while(|r| r[status] != 4.0).all(|r| r[status] == 4.0), "status 4 is latched");
    let offs = d["wheel_off_events"].as_array().unwrap();
    assert!(!offs.is_empty());
    let first_lift = rows.iter().find(|r| r[lift] == 1.0).unwrap()[t];
    assert_eq!(offs[0]["start_s"].as_f64().unwrap(), first_lift);
    assert!(first_lift <= tipped, "the wheel lifts ({first_lift} s) before the tip-over ({tipped} s)");
    let lifted_time: f64 = rows.iter().filter(|r| r[lift] == 1.0).count() as f64 / 3.0;
    let total: f64 = offs.iter().map(|e| e["duration_s"].as_f64().unwrap()).sum();
    assert!((total - lifted_time).abs() < 1e-9, "wheel-off durations {total} s, CSV {lifted_time} s");
    assert!(std::fs::read(&plot).unwrap().starts_with(b"\x89PNG"));
}

#[test]
fn a_bow_down_pitch_ramp_is_a_counted_slide_whose_path_covers_the_final_slide_distance() {
    // SH-2F, friction 0.5, the deck pitched bow down at 1 deg/s to 25 deg (past the 17.9 deg fore-aft slide
    // onset) and held: the summary counts gross slides, a slide speed, and their path is at least the final
    // slide.distance (a straight line is never longer than the path; the c.g.'s elastic offset from the
    // tyre patches, centimetres, is the slack). A deck long enough that it stays on.
    let path = scratch("pitch-ramp.csv");
    let mut text = String::from("time,ship.roll,ship.pitch\n");
    for k in 0..=90 {
        let t = k as f64 / 3.0;
        text += &format!("{t},0,{}\n", (t.min(25.0)).to_radians());
    }
    std::fs::write(&path, text).unwrap();
    let j = json(&helideck(&[
        "simulate",
        "--motion",
        s(&path),
        "--mode",
        "dynamic",
        "--no-limits",
        "--deck-edges",
        "400,400,400,400",
        "--json",
    ]));
    let d = &j["dynamic"];
    let events = d["slide_events"].as_array().unwrap().len();
    let (speed, total, last) = (
        d["max_slide_speed_mps"].as_f64().unwrap(),
        d["total_slide_m"].as_f64().unwrap(),
        d["final_slide_distance_m"].as_f64().unwrap(),
    );
    eprintln!(
        "pitch ramp: {events} gross slides, largest speed {speed:.3} m/s, path {total:.3} m, final slide.distance {last:.3} m"
    );
    assert!(events >= 1 && speed > 1.0 && last > 5.0, "{d}");
    assert!(total >= last - 0.05, "path {total} m against slide.distance {last} m");
    assert!(d["off_deck_s"].is_null(), "{d}");
    // the frigate's deck: the same ramp goes off its forward edge (status 5), the summary says when
    let j = json(&helideck(&["simulate", "--motion", s(&path), "--mode", "dynamic", "--no-limits", "--json"]));
    let off = j["dynamic"]["off_deck_s"].as_f64().expect("off the deck");
    assert!(off > 17.0 / 1.0 && off < 30.0, "off the deck at {off} s");
}
