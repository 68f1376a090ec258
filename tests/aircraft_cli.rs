//! The command line with other aircraft and lashings (issue 10): `--aircraft` by file or shipped name on
//! every condition command, per-gear and per-lashing names in the thresholds table and JSON, `--lashed`, and
//! `helideck compare`.

mod common;

use common::helideck;
use helideck::model::{Aircraft, Config, Criterion, DeckState, NH90_TOML, Side, first_root};

fn json(args: &[&str]) -> serde_json::Value {
    let out = helideck(args);
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn thresholds_name_each_gear_of_the_file_and_agree_with_the_model() {
    let path = common::repo_path("src/model/data/nh90.toml");
    let v = json(&["thresholds", "--aircraft", path.to_str().unwrap(), "--json"]);
    let lift = &v["liftoff"];
    for key in ["nose_lbf", "right_lbf", "left_lbf"] {
        assert!(lift[key].is_number(), "{key} in {lift}");
    }
    assert!(lift.get("tail_lbf").is_none(), "the NH90 has no tail wheel: {lift}");
    assert_eq!(lift["left_lbf"].as_f64().unwrap().round(), 0.0, "the uphill main lifts: {lift}");
    let ac = Aircraft::from_toml_str(NH90_TOML).unwrap();
    let want = first_root(
        &ac,
        &Config::reference(ac.friction_efficiency),
        &DeckState::default(),
        Criterion::Liftoff,
        Side::Starboard,
    )
    .unwrap();
    assert!((lift["ship_roll_deg"].as_f64().unwrap() - want.to_degrees()).abs() < 1e-9);
    // the shipped name reads the same file
    assert_eq!(json(&["thresholds", "--aircraft", "nh90", "--json"]), v);
    // the default keeps the SH-2F's keys (INTERFACE.md)
    let d = json(&["thresholds", "--json"]);
    for key in ["right_lbf", "left_lbf", "tail_lbf"] {
        assert!(d["slide"][key].is_number(), "{key}");
    }
}

#[test]
fn lashed_thresholds_report_each_chain_and_the_securing_margin() {
    let v = json(&["thresholds", "--lashed", "--json", "--side", "both"]);
    let slide = &v["slide"];
    let t: Vec<f64> = ["fwd_port", "fwd_stbd", "aft_port", "aft_stbd"]
        .iter()
        .map(|n| slide[format!("{n}_tension_lbf")].as_f64().unwrap())
        .collect();
    assert!(t.iter().any(|x| *x > 1000.0) && t.contains(&0.0), "some chains pull, some are slack: {t:?}");
    let m = slide["securing_margin"].as_f64().unwrap();
    assert!(m > 0.0 && m < 1.0, "{m}");
    let free = json(&["thresholds", "--json", "--side", "both"]);
    assert!(
        slide["ship_roll_deg"].as_f64().unwrap().abs() > free["slide"]["ship_roll_deg"].as_f64().unwrap().abs() + 10.0,
        "lashed {} vs free {}",
        slide["ship_roll_deg"],
        free["slide"]["ship_roll_deg"]
    );
    assert!(free["slide"].get("securing_margin").is_none());
    let table = helideck(&["thresholds", "--aircraft", "sh60b", "--lashed"]);
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(text.contains("fwd_port") && text.contains("securing") && text.contains("lashed"), "{text}");
}

#[test]
fn lashed_without_lashings_and_a_bad_file_are_refused_before_any_work() {
    let dir = common::scratch_dir("aircraft_cli", "refused");
    let file = dir.join("bare.toml");
    let start = NH90_TOML.find("[[lashing]]").unwrap();
    let end = NH90_TOML.find("[friction]").unwrap();
    std::fs::write(&file, format!("{}{}", &NH90_TOML[..start], &NH90_TOML[end..])).unwrap();
    let out = helideck(&["thresholds", "--aircraft", file.to_str().unwrap(), "--lashed"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--lashed"));
    let bad = dir.join("two.toml");
    let two = NH90_TOML.replacen("[[gear]]", "[[gearx]]", 1);
    std::fs::write(&bad, two).unwrap();
    let png = dir.join("e.png");
    let out = helideck(&["envelope", "--aircraft", bad.to_str().unwrap(), "--out", png.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("two.toml"));
    assert!(!png.exists(), "nothing written");
}

#[test]
fn compare_draws_free_and_lashed_curves_for_each_aircraft() {
    let dir = common::scratch_dir("aircraft_cli", "compare");
    let png = dir.join("c.png");
    let csv = dir.join("c.csv");
    let out =
        helideck(&["compare", "--max-speed-kt", "20", "--out", png.to_str().unwrap(), "--csv", csv.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<&str>> = text.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 3 * 2 * 11, "three aircraft, free and lashed, 0..20 kt every 2 kt");
    for r in &rows {
        let (slide, lift, allow): (f64, f64, f64) =
            (r[3].parse().unwrap(), r[4].parse().unwrap(), r[6].parse().unwrap());
        let securing = r[5].parse::<f64>().map_or(f64::INFINITY, f64::abs);
        assert!(r[1] == "true" || r[5].is_empty(), "free rows have no securing roll: {r:?}");
        assert_eq!(allow, slide.abs().min(lift.abs()).min(securing), "{r:?}");
    }
    // at every speed, the lashed allowable roll of an aircraft exceeds its free one
    for a in ["Kaman SH-2F Seasprite", "Sikorsky SH-60B Seahawk", "NHIndustries NH90 NFH"] {
        let of = |lashed: &str| -> Vec<f64> {
            rows.iter().filter(|r| r[0] == a && r[1] == lashed).map(|r| r[6].parse().unwrap()).collect()
        };
        assert!(of("true").iter().zip(of("false")).all(|(l, f)| *l > f), "{a}");
    }
}

#[test]
fn a_shipped_name_works_from_any_folder_for_simulate_out_columns_too() {
    // `--aircraft nh90` outside the repository: no file of that name, the shipped data is read, and the
    // CSV's columns are the NH90's gear (nose wheel) and lashings, not the SH-2F's
    let dir = common::scratch_dir("aircraft-cli", "shipped-name");
    let out = dir.join("nh90.csv");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_helideck"))
        .args(["simulate", "--aircraft", "nh90", "--out", out.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .expect("run helideck");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let header = std::fs::read_to_string(&out).unwrap().lines().next().unwrap_or_default().to_string();
    for name in ["gear.nose.normalForce", "gear.right.normalForce", "lashing.fwd_port.tension"] {
        assert!(header.split(',').any(|c| c == name), "{name} not among {header}");
    }
    assert!(!header.contains("gear.tail"), "the SH-2F's tail wheel in the NH90's columns: {header}");
    // a name that is neither a file nor shipped is refused naming it
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_helideck"))
        .args(["simulate", "--aircraft", "nh91"])
        .current_dir(&dir)
        .output()
        .expect("run helideck");
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("nh91"));
}
