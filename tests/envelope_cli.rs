//! `helideck envelope` from the outside: the CSV's columns and units, the physical trends an operator reads
//! off the chart (a port-beam wind lowers the starboard-down limits, a starboard wind mirrors a port one),
//! the chart written and non-trivial, and bad options refused by name.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

mod common;
use common::helideck;

fn scratch(name: &str) -> PathBuf {
    common::scratch_dir("envelope", name)
}

/// Header and rows of the CSV (comment lines skipped); empty cells are `None`.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(path: &Path) -> Csv {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let header = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines.map(|l| l.split(',').map(String::from).collect()).collect();
        Csv { header, rows }
    }

    fn col(&self, name: &str) -> usize {
        self.header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    fn num(&self, row: &[String], name: &str) -> Option<f64> {
        let s = &row[self.col(name)];
        if s.is_empty() { None } else { Some(s.parse().unwrap_or_else(|_| panic!("{name}: {s}"))) }
    }

    /// (direction, speed) -> row.
    fn by_point(&self) -> HashMap<(i64, i64), &Vec<String>> {
        self.rows
            .iter()
            .map(|r| {
                let d = self.num(r, "direction_deg").unwrap().round() as i64;
                let v = self.num(r, "speed_kt").unwrap().round() as i64;
                ((d, v), r)
            })
            .collect()
    }
}

/// An envelope of 8 directions (every 45 deg) x 5 speeds (0, 15, 30, 45, 60 kt).
fn small_envelope(name: &str, extra: &[&str]) -> (Csv, PathBuf) {
    let dir = scratch(name);
    let csv = dir.join("env.csv");
    let png = dir.join("env.png");
    let mut args = vec![
        "envelope",
        "--directions",
        "8",
        "--speeds",
        "5",
        "--max-speed-kt",
        "60",
        "--quiet",
        "--csv",
        csv.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = helideck(&args);
    assert!(out.status.success(), "envelope failed: {}", String::from_utf8_lossy(&out.stderr));
    (Csv::read(&csv), png)
}

#[test]
fn csv_has_every_grid_point_with_unit_named_columns() {
    let (csv, _) = small_envelope("columns", &[]);
    for c in [
        "direction_deg",
        "speed_kt",
        "slide_roll_stbd_deg",
        "slide_roll_port_deg",
        "liftoff_roll_stbd_deg",
        "liftoff_roll_port_deg",
        "allowable_roll_deg",
        "limited_by",
    ] {
        csv.col(c);
    }
    assert_eq!(csv.rows.len(), 40);
    let pts = csv.by_point();
    for d in (0..360).step_by(45) {
        for v in [0, 15, 30, 45, 60] {
            assert!(pts.contains_key(&(d, v)), "missing direction {d} deg, speed {v} kt");
        }
    }
    // signs of MODEL.md: starboard-down rolls positive, port-down negative
    for r in &csv.rows {
        assert!(csv.num(r, "slide_roll_stbd_deg").unwrap() > 0.0);
        assert!(csv.num(r, "slide_roll_port_deg").unwrap() < 0.0);
    }
}

#[test]
fn calm_point_is_what_thresholds_prints() {
    let (csv, _) = small_envelope("calm", &["--friction", "0.3"]);
    let out = helideck(&["thresholds", "--friction", "0.3", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let pts = csv.by_point();
    for d in (0..360).step_by(45) {
        let r = pts[&(d, 0)];
        let slide = csv.num(r, "slide_roll_stbd_deg").unwrap();
        let lift = csv.num(r, "liftoff_roll_stbd_deg").unwrap();
        assert!((slide - v["slide"]["ship_roll_deg"].as_f64().unwrap()).abs() < 1e-3);
        assert!((lift - v["liftoff"]["ship_roll_deg"].as_f64().unwrap()).abs() < 1e-3);
    }
}

#[test]
fn port_beam_wind_lowers_the_starboard_down_limits_as_it_rises() {
    let (csv, _) = small_envelope("trend", &[]);
    let pts = csv.by_point();
    let speeds = [0, 15, 30, 45, 60];
    for col in ["slide_roll_stbd_deg", "liftoff_roll_stbd_deg", "allowable_roll_deg"] {
        let v: Vec<f64> = speeds.iter().map(|s| csv.num(pts[&(90, *s)], col).unwrap()).collect();
        for w in v.windows(2) {
            assert!(w[1] < w[0], "{col} at 90 deg does not fall with speed: {v:?}");
        }
    }
    // and a 60-kt port-beam wind costs the operator several degrees of roll
    let calm = csv.num(pts[&(90, 0)], "allowable_roll_deg").unwrap();
    let windy = csv.num(pts[&(90, 60)], "allowable_roll_deg").unwrap();
    assert!(calm - windy > 3.0, "calm {calm}, 60 kt {windy}");
}

#[test]
fn starboard_wind_mirrors_port_wind() {
    let (csv, _) = small_envelope("mirror", &["--rotor", "stopped"]);
    let pts = csv.by_point();
    for d in (0..360).step_by(45) {
        let m = (360 - d) % 360;
        for v in [15, 30, 45, 60] {
            let (a, b) = (pts[&(d, v)], pts[&(m, v)]);
            for (x, y) in
                [("slide_roll_stbd_deg", "slide_roll_port_deg"), ("liftoff_roll_stbd_deg", "liftoff_roll_port_deg")]
            {
                let (p, q) = (csv.num(a, x), csv.num(b, y));
                match (p, q) {
                    (Some(p), Some(q)) => {
                        assert!((p + q).abs() < 2e-3, "{x} at {d} deg {v} kt = {p}, {y} at {m} deg = {q}")
                    }
                    (None, None) => {}
                    _ => panic!("{x} at {d} deg {v} kt and {y} at {m} deg: one reached, one not"),
                }
            }
            let (p, q) = (csv.num(a, "allowable_roll_deg").unwrap(), csv.num(b, "allowable_roll_deg").unwrap());
            assert!((p - q).abs() < 2e-3);
        }
    }
}

#[test]
fn allowable_roll_is_the_smallest_limit_on_either_side() {
    let (csv, _) = small_envelope("allowable", &["--friction", "0.8"]);
    let mut liftoff_limited = 0;
    for r in &csv.rows {
        let all: Vec<f64> =
            ["slide_roll_stbd_deg", "slide_roll_port_deg", "liftoff_roll_stbd_deg", "liftoff_roll_port_deg"]
                .iter()
                .filter_map(|c| csv.num(r, c).map(f64::abs))
                .collect();
        let min = all.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!((csv.num(r, "allowable_roll_deg").unwrap() - min).abs() < 1e-9);
        if r[csv.col("limited_by")] == "liftoff" {
            liftoff_limited += 1;
        }
    }
    // on a high-friction deck a beam wind makes a wheel lift before the helicopter slides
    assert!(liftoff_limited > 0 && liftoff_limited < csv.rows.len());
}

#[test]
fn chart_is_a_real_picture() {
    let (_, png) = small_envelope("png", &[]);
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let img = image::load_from_memory(&bytes).unwrap().to_rgb8();
    assert!(img.width() >= 800 && img.height() >= 800);
    let mut colours = std::collections::HashSet::new();
    let mut reds = 0;
    for p in img.pixels() {
        colours.insert(p.0);
        if p.0[0] as i32 > p.0[1] as i32 + 80 && p.0[0] as i32 > p.0[2] as i32 + 80 {
            reds += 1;
        }
    }
    assert!(colours.len() > 50, "only {} colours", colours.len());
    // the port and starboard beams at 60 kt allow little roll: drawn in the red end of the scale
    assert!(reds > 1000, "{reds} red pixels");
}

#[test]
fn bad_options_are_refused_by_name() {
    let dir = scratch("bad");
    let png = dir.join("x.png");
    for (args, name) in [
        (vec!["--directions", "2"], "--directions"),
        (vec!["--speeds", "1"], "--speeds"),
        (vec!["--max-speed-kt", "-5"], "--max-speed-kt"),
        (vec!["--max-speed-kt", "nan"], "--max-speed-kt"),
        (vec!["--friction=-0.1"], "--friction"),
        (vec!["--side", "sideways"], "--side"),
        (vec!["--directions", "1000", "--speeds", "1000"], "--directions"),
    ] {
        let mut a = vec!["envelope", "--quiet", "--out", png.to_str().unwrap()];
        a.extend(args.iter());
        let out = helideck(&a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} accepted");
        assert!(err.contains(name), "{args:?}: message does not name {name}: {err}");
    }
    assert!(!png.exists(), "a refused run wrote a chart");
}
