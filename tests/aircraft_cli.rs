//! The command line with other aircraft and lashings (issue 10): `--aircraft` by file or shipped name on
//! every condition command, per-gear and per-lashing names in the thresholds table and JSON, `--lashed`, and
//! `helideck compare`.

mod common;

use common::helideck;
use helideck::models::helideck::{Aircraft, Config, Criterion, DeckState, Instant, NH90_TOML, Side};

fn json(args: &[&str]) -> serde_json::Value {
    let out = helideck(args);
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn thresholds_name_each_gear_of_the_file_and_agree_with_the_model() {
    let path = common::repo_path("src/models/helideck/data/nh90.toml");
    let v = json(&["thresholds", "--aircraft", path.to_str().unwrap(), "--json"]);
    let lift = &v["liftoff"];
    for key in ["nose_lbf", "right_lbf", "left_lbf"] {
        assert!(lift[key].is_number(), "{key} in {lift}");
    }
    assert!(lift.get("tail_lbf").is_none(), "the NH90 has no tail wheel: {lift}");
    assert_eq!(lift["left_lbf"].as_f64().unwrap().round(), 0.0, "the uphill main lifts: {lift}");
    let ac = Aircraft::from_toml_str(NH90_TOML).unwrap();
    let want = Instant::new(&ac, &Config::reference(ac.friction_efficiency), &DeckState::default())
        .first_root(Criterion::Liftoff, Side::Starboard)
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

// ---------------------------------------------------------------------------------------------------------
// Texts true for the aircraft in hand (issue 19): the thresholds header, `--tail-wheel`, the data-file
// messages.

/// The first line of `helideck thresholds` for these arguments.
fn header(args: &[&str]) -> String {
    let out = helideck(&[&["thresholds"], args].concat());
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).lines().next().unwrap_or_default().to_string()
}

#[test]
fn the_thresholds_header_states_the_tyres_the_aircraft_has() {
    let sh2f = header(&[]);
    assert!(sh2f.contains("tail wheel locked"), "{sh2f}");
    assert!(header(&["--tail-wheel", "castoring"]).contains("tail wheel castoring"));
    let nh90 = header(&["--aircraft", "nh90"]);
    assert!(!nh90.contains("tail wheel"), "the NH90 has no tail wheel: {nh90}");
    assert!(nh90.contains("nose castoring") && nh90.contains("right braked") && nh90.contains("left braked"), "{nh90}");
    let sh60b = header(&["--aircraft", "sh60b", "--tail-wheel", "castoring"]);
    assert!(sh60b.contains("tail castoring (lock off)") && sh60b.contains("right braked"), "{sh60b}");
    assert!(header(&["--aircraft", "sh60b"]).contains("tail locked"));
}

#[test]
fn tail_wheel_is_refused_for_an_aircraft_without_a_locked_tyre() {
    for value in ["castoring", "locked"] {
        for cmd in [vec!["thresholds"], vec!["simulate", "--sea-state", "3"]] {
            let args = [cmd.as_slice(), &["--aircraft", "nh90", "--tail-wheel", value]].concat();
            let out = helideck(&args);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
            assert!(err.contains(&format!("--tail-wheel {value}")) && err.contains("NH90"), "{err}");
            assert!(err.contains("nose castoring") && out.stdout.is_empty(), "{err}");
        }
    }
    // an aircraft with a locked tyre takes it
    assert!(helideck(&["thresholds", "--aircraft", "sh60b", "--tail-wheel", "castoring"]).status.success());
}

/// The NH90 file with its `[[gear]]` blocks replaced (lashings dropped).
fn with_gear(gears: &str) -> String {
    let start = NH90_TOML.find("[[gear]]").unwrap();
    let end = NH90_TOML.find("[friction]").unwrap();
    format!("{}{gears}\n{}", &NH90_TOML[..start], &NH90_TOML[end..])
}

fn gear(name: &str, p: [f64; 2], tyre: &str) -> String {
    format!(
        "[[gear]]\nname = \"{name}\"\nposition = {{ value = [{}, {}, -1.5], unit = \"m\", origin = \"test\" }}\n\
         stiffness = {{ value = [4e5, 4e5, 2e5], unit = \"N/m\", origin = \"test\" }}\ntyre = \"{tyre}\"\n",
        p[0], p[1]
    )
}

fn refusal(name: &str, text: &str) -> String {
    let dir = common::scratch_dir("aircraft_cli", "messages");
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap();
    let out = helideck(&["thresholds", "--aircraft", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{name}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn data_file_messages_name_the_item_and_speak_in_the_unit_given() {
    // the c.g. on the mains' line: on the edge, not "-0.000 m outside"
    let edge = [gear("r", [0.0, -1.0], "braked"), gear("l", [0.0, 1.0], "braked"), gear("t", [-3.0, 0.0], "braked")];
    let msg = refusal("edge", &with_gear(&edge.concat()));
    assert!(msg.contains("on an edge of the support polygon") && !msg.contains("-0.000"), "{msg}");
    // 0.25 m outside: the distance
    let out = [gear("r", [-0.25, -1.0], "braked"), gear("l", [-0.25, 1.0], "braked"), gear("t", [-3.0, 0.0], "braked")];
    let msg = refusal("outside", &with_gear(&out.concat()));
    assert!(msg.contains("lies 0.250 m outside the support polygon"), "{msg}");
    // a weight given in N beyond the stability limit: the value and the limit in N
    let heavy = NH90_TOML.replacen("weight = { value = 103950.49,", "weight = { value = 5e7,", 1);
    let msg = refusal("heavy", &heavy);
    let ac = Aircraft::from_toml_str(NH90_TOML).unwrap();
    let limit = ac.stability_limit().weight_n;
    assert!(5e7 > limit, "the test weight is past the limit {limit} N");
    assert!(msg.contains("mass.weight") && msg.contains("value 50000000 N is at or above"), "{msg}");
    assert!(msg.contains(&format!("limit {limit:.0} N (")), "{msg}");
    // a missing position or tyre: the item's index and the key
    let tri = [gear("n", [3.0, 0.0], "castoring"), gear("r", [-1.0, -1.0], "braked"), gear("l", [-1.0, 1.0], "braked")];
    let no_position =
        tri.concat().replacen("position = { value = [-1, 1, -1.5], unit = \"m\", origin = \"test\" }\n", "", 1);
    assert_ne!(no_position, tri.concat());
    let msg = refusal("no_position", &with_gear(&no_position));
    assert!(msg.contains("`gear[2].position`"), "{msg}");
    let no_tyre = tri.concat().replacen("tyre = \"castoring\"\n", "", 1);
    let msg = refusal("no_tyre", &with_gear(&no_tyre));
    assert!(msg.contains("`gear[0].tyre`"), "{msg}");
}
