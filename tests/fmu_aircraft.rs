//! An FMU per aircraft: the variable table built from an aircraft file (names from its gear and lashings,
//! value references by the stated rule), the model description written from it (the committed one, byte
//! for byte, for the built-in SH-2F), and instances of the one binary for the SH-60B and NH90 files through
//! the real C ABI, answering the model's per-gear forces and lashing tensions.
//!
//! `HELIDECK_BLESS=1 cargo test --release --test fmu_aircraft` rewrites modelDescription/modelDescription.xml
//! with the writer's text (after a change to the XML's head, a description, or the table rule).

mod common;

use common::fmu::{Instance, LogBook, callbacks, file_uri};
use common::{library, repo_path};
use helideck::fmi::fmi2::types::*;
use helideck::models::helideck::fmu::variables::{VARIABLES, VarType, vr};
use helideck::models::helideck::fmu::{AIRCRAFT_RESOURCE, MODEL_DESCRIPTION_XML, Table, model_description_xml};
use helideck::models::helideck::{Aircraft, Config, DeckState, STANDARD_GRAVITY, assess};
use std::collections::HashSet;
use std::ffi::CString;
use std::path::PathBuf;

fn data_file(name: &str) -> String {
    let p = repo_path(&format!("src/models/helideck/data/{name}.toml"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn aircraft(name: &str) -> (Aircraft, Table) {
    let text = data_file(name);
    let ac = Aircraft::from_toml_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
    let t = Table::new(&ac, text.as_bytes());
    (ac, t)
}

fn vr_of(t: &Table, name: &str) -> u32 {
    t.by_name(name).unwrap_or_else(|| panic!("{name} is not in the table of {}", t.aircraft_name)).vr
}

/// A resources folder holding `text` as aircraft.toml, like an unzipped `helideck package --aircraft` FMU.
fn resources_with(name: &str, text: &str) -> PathBuf {
    // one folder per test thread: tests run in parallel and must not see each other's half-written files
    let thread = format!("{:?}", std::thread::current().id()).replace(|c: char| !c.is_ascii_alphanumeric(), "");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("aircraft resources {name} {thread}"));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(AIRCRAFT_RESOURCE), text).unwrap();
    dir
}

/// An initialized instance of the FMU for shipped data file `name`, limit search off.
fn ready(name: &str) -> (Instance<'static>, Aircraft, Table) {
    let (ac, t) = aircraft(name);
    let dir = resources_with(name, &data_file(name));
    let inst = Instance::new(library(), name, &t.guid, &file_uri(&dir), true).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK, "{}", inst.last_message());
    (inst, ac, t)
}

// -------------------------------------------------------------------------------------------------
// The table and the model description

#[test]
fn the_committed_model_description_is_what_the_writer_gives_for_the_built_in_sh2f() {
    let xml = model_description_xml(&Table::sh2f());
    if xml != MODEL_DESCRIPTION_XML {
        let committed = repo_path("modelDescription/modelDescription.xml");
        if std::env::var_os("HELIDECK_BLESS").is_some() {
            std::fs::write(&committed, &xml).unwrap();
            panic!("rewrote {}: build and test again", committed.display());
        }
        let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("modelDescription.xml");
        std::fs::write(&out, &xml).unwrap();
        let line = xml.lines().zip(MODEL_DESCRIPTION_XML.lines()).position(|(a, b)| a != b).map_or(0, |i| i + 1);
        panic!(
            "{} differs from the writer's text from line {line} on; the writer's is in {} (HELIDECK_BLESS=1 rewrites it)",
            committed.display(),
            out.display()
        );
    }
}

#[test]
fn sh60b_and_nh90_tables_have_the_names_of_their_files_and_no_duplicate_value_references() {
    let (_, default_lashings) = helideck::models::helideck::fmu::table::default_names();
    for name in ["sh60b", "nh90"] {
        let (ac, t) = aircraft(name);
        let gears = ac.gear_names();
        assert_eq!(t.gear_names, gears);
        for (i, g) in gears.iter().enumerate() {
            for (k, field) in ["normalForce", "sideForce", "dragForce"].iter().enumerate() {
                // gear i (< 3) takes the place of the default's i-th gear (right, left, tail)
                let default = [
                    [vr::GEAR_RIGHT_NORMAL_FORCE, vr::GEAR_RIGHT_SIDE_FORCE, vr::GEAR_RIGHT_DRAG_FORCE],
                    [vr::GEAR_LEFT_NORMAL_FORCE, vr::GEAR_LEFT_SIDE_FORCE, vr::GEAR_LEFT_DRAG_FORCE],
                    [vr::GEAR_TAIL_NORMAL_FORCE, vr::GEAR_TAIL_SIDE_FORCE, vr::GEAR_TAIL_DRAG_FORCE],
                ][i][k];
                assert_eq!(vr_of(&t, &format!("gear.{g}.{field}")), default, "{name}: gear.{g}.{field}");
            }
            assert_eq!(vr_of(&t, &format!("gear.{g}.slipping")), 103 + 10 * i as u32);
            let d = &t.by_name(&format!("gear.{g}.normalForce")).unwrap().description;
            assert!(d.contains(&format!("{g} gear contact point")), "{name}: the description names the gear: {d}");
        }
        for (j, l) in ac.lashing_names().iter().enumerate() {
            assert_eq!(vr_of(&t, &format!("lashing.{l}.tension")), 200 + j as u32);
        }
        assert_eq!(t.lashing_names.len(), ac.lashings.len());
        let names: HashSet<&str> = t.variables.iter().map(|v| v.name.as_str()).collect();
        let vrs: HashSet<u32> = t.variables.iter().map(|v| v.vr).collect();
        assert_eq!(names.len(), t.variables.len(), "{name}: names unique");
        assert_eq!(vrs.len(), t.variables.len(), "{name}: value references unique");
        for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
            let slots: HashSet<usize> = t.variables.iter().filter(|v| v.ty == ty).map(|v| v.slot).collect();
            assert_eq!(slots.len(), t.variables.iter().filter(|v| v.ty == ty).count(), "{name}: {ty:?} slots unique");
        }
        // every variable that is not per gear or per lashing keeps its default name and reference
        for v in VARIABLES.iter().filter(|v| !v.name.starts_with("gear.") && !v.name.starts_with("lashing.")) {
            let here = t.by_name(v.name).unwrap_or_else(|| panic!("{name}: {} kept", v.name));
            assert_eq!((here.vr, here.slot, here.ty), (v.vr, v.slot, v.ty), "{name}: {}", v.name);
        }
        assert!(!names.contains("gear.tail.normalForce") || gears.contains(&"tail"));
        assert_eq!(t.by_name("liftoff.wheel").unwrap().max, Some(gears.len() as f64));
        let mass = t.by_name("aircraft.mass").unwrap().start;
        assert_eq!(mass, Some(helideck::models::helideck::fmu::variables::Value::Real(ac.weight_n / STANDARD_GRAVITY)));
        assert_ne!(t.guid, helideck::models::helideck::fmu::GUID);
        // the writer's text for this aircraft holds every variable once
        let xml = model_description_xml(&t);
        assert_eq!(xml.matches("<ScalarVariable ").count(), t.variables.len());
        assert!(xml.contains(&format!("guid=\"{}\"", t.guid)));
        assert!(default_lashings.len() <= t.variables.len());
    }
}

/// The NH90 file with six braked skid points (three each side) in place of its wheels, and no lashings.
fn skid_file() -> String {
    let base = data_file("nh90");
    let start = base.find("[[gear]]").unwrap();
    let end = base.find("[friction]").unwrap();
    let mut gears = String::new();
    for (name, x, y) in [
        ("fl", 2.0, 1.2),
        ("fr", 2.0, -1.2),
        ("ml", 0.0, 1.2),
        ("mr", 0.0, -1.2),
        ("al", -2.0, 1.2),
        ("ar", -2.0, -1.2),
    ] {
        gears += &format!(
            "[[gear]]\nname = \"{name}\"\nposition = {{ value = [{x}, {y}, -1.5], unit = \"m\", origin = \"test\" }}\n\
             stiffness = {{ value = [4e5, 4e5, 2e5], unit = \"N/m\", origin = \"test\" }}\ntyre = \"braked\"\n\n"
        );
    }
    format!("{}{gears}{}", &base[..start], &base[end..])
}

/// The text of the XML comment before the root element.
fn header_comment(xml: &str) -> &str {
    let from = xml.find("<!--").expect("a header comment") + 4;
    let to = xml.find("-->").expect("a closed comment");
    assert!(to < xml.find("<fmiModelDescription").unwrap(), "the header comment comes first");
    &xml[from..to]
}

fn description_of<'a>(t: &'a Table, name: &str) -> &'a str {
    &t.by_name(name).unwrap_or_else(|| panic!("{name}")).description
}

#[test]
fn every_aircrafts_model_description_speaks_of_that_aircraft() {
    let skid = skid_file();
    let cases: Vec<(String, String)> = vec![
        ("nh90".into(), data_file("nh90")),
        ("sh60b".into(), data_file("sh60b")),
        ("skid".into(), skid),
        ("sh2f".into(), data_file("sh2f")),
    ];
    for (name, text) in &cases {
        let ac = Aircraft::from_toml_str(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let t = Table::new(&ac, text.as_bytes());
        let xml = model_description_xml(&t);
        let short = ac.name.split(',').next().unwrap().trim();
        // the aircraft's name as modelName; the binary's identifier unchanged
        assert!(xml.contains(&format!("\n  modelName=\"{short}\"\n")), "{name}: modelName");
        assert!(xml.contains("modelIdentifier=\"helideck\""), "{name}");
        let comment = header_comment(&xml);
        assert!(!comment.contains("--"), "{name}: `--` inside an XML comment");
        if *name == "sh2f" {
            assert!(comment.contains("built-in Kaman SH-2F"));
        } else {
            assert!(!comment.contains("SH-2F") && comment.contains(short), "{name}: {comment}");
            for g in ac.gear_names() {
                assert!(comment.contains(g), "{name}: {g} in {comment}");
            }
        }
        // both modes named in the description
        let d = &t.description;
        assert!(!d.starts_with("Quasi-steady") && d.contains("model.mode = 2") && d.contains("dynamic"), "{d}");
        assert!(d.contains(&format!("on {} linear-spring", ac.gear_count())) && d.ends_with(&ac.name), "{d}");
        // the thrust range against this aircraft's weight, from the file's number
        let file: toml::Value = toml::from_str(text).unwrap();
        let weight_n = file["mass"]["weight"]["value"].as_float().unwrap();
        let thrust = description_of(&t, "rotor.thrust");
        let max = t.by_name("rotor.thrust").unwrap().max.unwrap();
        assert!(thrust.contains(&format!("{:.1} times this aircraft's weight", max / weight_n)), "{name}: {thrust}");
        assert!(!thrust.contains("SH-2F"), "{name}: {thrust}");
        let lift = description_of(&t, "liftoff.margin");
        assert!(
            lift.contains(&format!("all {} contact points", ac.gear_count())) && !lift.contains("3-wheel"),
            "{lift}"
        );
        for g in ac.gear_names() {
            assert!(lift.contains(g), "{name}: {lift}");
        }
    }
}

#[test]
fn package_aircraft_documents_that_aircraft_not_the_sh2f() {
    let dir = common::scratch_dir("fmu_aircraft", "skid docs");
    let file = dir.join("skid.toml");
    std::fs::write(&file, skid_file()).unwrap();
    let out = dir.join("skid.fmu");
    let o = common::helideck(&["package", "--aircraft", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = String::from_utf8(zip_entry(&out, "documentation/index.html")).unwrap();
    assert!(html.contains("six") || html.contains("on 6 landing-gear contact points"), "the skid's six points");
    assert!(!html.contains("fitted to the reference"), "nothing of the skid is fitted to the SH-2F's tables");
    assert!(html.contains("four or more contact points") && !html.contains("the lifted wheel reports 0"));
}

#[test]
fn a_fifth_and_sixth_gear_take_the_fixed_value_reference_blocks() {
    // nh90 with two more contact points (a second nose wheel pair, say), still a valid file
    let extra = r#"
[[gear]]
name = "nose_aft"
position = { value = [3.0, 0.6, -1.88], unit = "m", origin = "test" }
stiffness = { value = [0.0, 300000.0, 150000.0], unit = "N/m", origin = "test" }
tyre = "castoring"

[[gear]]
name = "nose_aft2"
position = { value = [3.0, -0.6, -1.88], unit = "m", origin = "test" }
stiffness = { value = [0.0, 300000.0, 150000.0], unit = "N/m", origin = "test" }
tyre = "castoring"
"#;
    let base = data_file("nh90");
    let at = base.find("[[lashing]]").expect("nh90 has lashings");
    let text = format!("{}{extra}\n{}", &base[..at], &base[at..]);
    let ac = match Aircraft::from_toml_str(&text) {
        Ok(ac) => ac,
        Err(e) => panic!("the five-point file should load: {e}"),
    };
    let t = Table::new(&ac, text.as_bytes());
    assert_eq!(t.gear_names.len(), 5);
    for (i, g) in [(3u32, "nose_aft"), (4, "nose_aft2")] {
        for (k, f) in ["normalForce", "sideForce", "dragForce", "slipping"].iter().enumerate() {
            assert_eq!(vr_of(&t, &format!("gear.{g}.{f}")), 100 + 10 * i + k as u32);
        }
    }
    let vrs: HashSet<u32> = t.variables.iter().map(|v| v.vr).collect();
    assert_eq!(vrs.len(), t.variables.len());
    // and the instance answers them
    let dir = resources_with("five", &text);
    let inst = Instance::new(library(), "five", &t.guid, &file_uri(&dir), true).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK, "{}", inst.last_message());
    assert_eq!(inst.do_step(0.0, 0.5), fmi2OK, "{}", inst.last_message());
    let a = assess(&ac, &Config::reference(ac.friction_efficiency), &DeckState::default());
    for (i, g) in t.gear_names.iter().enumerate() {
        let n = inst.real(vr_of(&t, &format!("gear.{g}.normalForce")));
        assert_eq!(n.to_bits(), a.gear_forces()[i].z.to_bits(), "gear.{g}.normalForce");
    }
}

// -------------------------------------------------------------------------------------------------
// Instances of the one binary for other aircraft

#[test]
fn nh90_per_gear_forces_on_a_rolled_deck_are_the_models() {
    let (inst, ac, t) = ready("nh90");
    let roll = 12f64.to_radians();
    assert_eq!(inst.set_real(&[vr::SHIP_ROLL, vr::WIND_SPEED, vr::WIND_DIRECTION], &[roll, 10.0, 1.0]), fmi2OK);
    assert_eq!(inst.do_step(0.0, 0.5), fmi2OK, "{}", inst.last_message());
    let deck = DeckState { roll_rad: roll, wind_speed_mps: 10.0, wind_direction_rad: 1.0, ..Default::default() };
    let a = assess(&ac, &Config::reference(ac.friction_efficiency), &deck);
    assert_eq!(a.gear_count, 3);
    for (i, g) in ["nose", "right", "left"].iter().enumerate() {
        let f = a.gear_forces()[i];
        for (field, want) in [("normalForce", f.z), ("sideForce", f.y), ("dragForce", f.x)] {
            let got = inst.real(vr_of(&t, &format!("gear.{g}.{field}")));
            assert_eq!(got.to_bits(), want.to_bits(), "gear.{g}.{field}: FMU {got}, model {want}");
        }
        assert_eq!(inst.boolean(vr_of(&t, &format!("gear.{g}.slipping"))), a.slide_active);
    }
    let right = inst.real(vr_of(&t, "gear.right.normalForce"));
    let left = inst.real(vr_of(&t, "gear.left.normalForce"));
    assert!(right > left, "starboard side down loads the right main: right {right} N, left {left} N");
    assert_eq!(inst.real(vr::SECURING_MARGIN), 1.0, "not lashed");
    for l in ac.lashing_names() {
        assert_eq!(inst.real(vr_of(&t, &format!("lashing.{l}.tension"))), 0.0, "{l} not in force");
    }
    // gear.nose.normalForce sits where the SH-2F's gear.right.normalForce does
    assert_eq!(vr_of(&t, "gear.nose.normalForce"), vr::GEAR_RIGHT_NORMAL_FORCE);
}

#[test]
fn lashed_nh90_and_sh60b_pull_on_their_lashings_and_spend_securing_margin() {
    for name in ["nh90", "sh60b"] {
        let (inst, ac, t) = ready(name);
        let roll = 15f64.to_radians();
        assert_eq!(inst.set_boolean(&[vr::SECURING_LASHED], &[true]), fmi2OK);
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL, vr::DECK_FRICTION], &[roll, 0.3]), fmi2OK);
        assert_eq!(inst.do_step(0.0, 0.5), fmi2OK, "{}", inst.last_message());
        let cfg = Config { friction: 0.3, lashed: true, ..Config::reference(ac.friction_efficiency) };
        let a = assess(&ac, &cfg, &DeckState { roll_rad: roll, ..Default::default() });
        let tensions: Vec<f64> =
            ac.lashing_names().iter().map(|l| inst.real(vr_of(&t, &format!("lashing.{l}.tension")))).collect();
        for (got, want) in tensions.iter().zip(a.lashing_tensions()) {
            assert_eq!(got.to_bits(), want.to_bits(), "{name}: FMU {got} N, model {want} N");
        }
        assert!(tensions.iter().all(|x| *x >= 0.0), "{name}: tension only: {tensions:?}");
        assert!(tensions.iter().any(|x| *x > 0.0), "{name}: lashed and rolled, a lashing pulls: {tensions:?}");
        let margin = inst.real(vr::SECURING_MARGIN);
        assert_eq!(margin.to_bits(), a.securing_margin.to_bits());
        assert!(margin > 0.0 && margin < 1.0, "{name}: securing.margin {margin}");
        // unlashed again (a tunable parameter): no tension, margin 1
        assert_eq!(inst.set_boolean(&[vr::SECURING_LASHED], &[false]), fmi2OK);
        assert_eq!(inst.do_step(0.5, 0.5), fmi2OK);
        assert_eq!(inst.real(vr::SECURING_MARGIN), 1.0, "{name}: not lashed");
        assert!(ac.lashing_names().iter().all(|l| inst.real(vr_of(&t, &format!("lashing.{l}.tension"))) == 0.0));
    }
}

#[test]
fn a_guid_that_does_not_match_the_aircraft_file_is_refused_naming_both() {
    let (_, t) = aircraft("nh90");
    let dir = resources_with("guid", &data_file("nh90"));
    let book = LogBook::default();
    let cb = callbacks(&book);
    let (n, g, u) = (
        CString::new("wrong guid").unwrap(),
        CString::new(helideck::models::helideck::fmu::GUID).unwrap(),
        CString::new(file_uri(&dir)).unwrap(),
    );
    let c = unsafe {
        (library().api.fmi2Instantiate)(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), u.as_ptr(), &cb, fmi2False, fmi2True)
    };
    assert!(c.is_null(), "the default FMU's GUID with the NH90's file is refused");
    let r = book.records.lock().unwrap();
    assert_eq!(r.len(), 1);
    assert_eq!(r[0].status, fmi2Error);
    let why = &r[0].message;
    assert!(
        why.contains(helideck::models::helideck::fmu::GUID) && why.contains(&t.guid) && why.contains(AIRCRAFT_RESOURCE),
        "{why}"
    );
}

#[test]
fn a_state_of_another_aircraft_is_refused_and_an_own_one_restores() {
    let (nh90, _, _) = ready("nh90");
    let (sh60b, _, _) = ready("sh60b");
    assert_eq!(sh60b.set_real(&[vr::SHIP_ROLL], &[0.1]), fmi2OK);
    assert_eq!(sh60b.do_step(0.0, 0.25), fmi2OK);
    let (_, mut st) = sh60b.get_state();
    let bytes = sh60b.serialize(st).unwrap();
    assert_eq!(
        bytes.len(),
        helideck::models::helideck::fmu::SERIALIZED_STATE_SIZE,
        "every aircraft's state has one size"
    );
    let (s, other) = nh90.deserialize(&bytes);
    assert_eq!(s, fmi2Error);
    assert!(other.is_null());
    assert!(nh90.last_message().contains("another FMU"), "{}", nh90.last_message());
    let (s, mut own) = sh60b.deserialize(&bytes);
    assert_eq!(s, fmi2OK, "{}", sh60b.last_message());
    assert_eq!(sh60b.free_state(&mut own), fmi2OK);
    assert_eq!(sh60b.free_state(&mut st), fmi2OK);
}

// -------------------------------------------------------------------------------------------------
// The command line

fn zip_entry(fmu: &std::path::Path, name: &str) -> Vec<u8> {
    use std::io::Read;
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut entry = archive.by_name(name).unwrap_or_else(|e| panic!("{}: {name}: {e}", fmu.display()));
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).unwrap();
    bytes
}

#[test]
fn package_aircraft_writes_that_files_fmu_and_refuses_a_bad_file_before_writing_anything() {
    let file = repo_path("src/models/helideck/data/nh90.toml");
    let out = common::scratch_file("fmu_aircraft", "nh90.fmu");
    let o = common::helideck(&["package", "--aircraft", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, t) = aircraft("nh90");
    let md = String::from_utf8(zip_entry(&out, "modelDescription.xml")).unwrap();
    assert_eq!(md, model_description_xml(&t), "the writer's text for the file's table");
    assert_eq!(zip_entry(&out, "resources/aircraft.toml"), data_file("nh90").into_bytes());
    let html = String::from_utf8(zip_entry(&out, "documentation/index.html")).unwrap();
    for v in ["gear.nose.normalForce", "gear.left.slipping", "lashing.aft_stbd.tension", "securing.margin"] {
        assert!(html.contains(&format!("<code>{v}</code>")), "index.html lists {v}");
    }
    assert!(html.contains(&t.guid) && html.contains("resources/aircraft.toml"));
    assert!(!zip_entry(&out, "binaries/linux64/helideck.so").is_empty());

    let bad = common::scratch_file("fmu_aircraft", "bad.toml");
    std::fs::write(&bad, data_file("nh90").replacen("value = 103950.49", "value = -1.0", 1)).unwrap();
    let never = common::scratch_file("fmu_aircraft", "never.fmu");
    let o = common::helideck(&["package", "--aircraft", bad.to_str().unwrap(), "--out", never.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("bad.toml") && err.contains("mass.weight"), "{err}");
    assert!(!never.exists(), "nothing written");
}

#[test]
fn simulate_aircraft_writes_the_columns_of_that_files_fmu_and_lashed_the_tensions() {
    let motion = common::scratch_file("fmu_aircraft", "roll.csv");
    std::fs::write(&motion, "time,ship.roll\n0,0\n0.5,0.1\n1,0.2\n1.5,0.25\n").unwrap();
    let csv = common::scratch_file("fmu_aircraft", "nh90.csv");
    let file = repo_path("src/models/helideck/data/nh90.toml");
    let args = ["simulate", "--aircraft", file.to_str().unwrap(), "--motion", motion.to_str().unwrap()];
    let o = common::helideck(&[&args[..], &["--lashed", "--no-limits", "--out", csv.to_str().unwrap()]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("min securing margin"));
    let (header, rows) = common::read_numeric_csv(&csv);
    let (_, t) = aircraft("nh90");
    let outputs: Vec<&str> =
        t.variables.iter().filter(|v| v.causality.name() == "output").map(|v| v.name.as_str()).collect();
    assert_eq!(&header[1..=outputs.len()], &outputs[..], "the FMU's outputs, in its order");
    assert!(!header.iter().any(|h| h.starts_with("gear.tail.")), "no SH-2F gear");
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let last = rows.last().unwrap();
    let pull = last[col("lashing.fwd_port.tension")] + last[col("lashing.aft_port.tension")];
    assert!(pull > 0.0, "lashed at 0.25 rad, the port lashings pull");
    assert!(last[col("securing.margin")] < 1.0);
}

#[test]
fn a_file_without_lashings_accepts_securing_lashed_and_it_changes_nothing() {
    let sh2f = helideck::models::helideck::SH2F_TOML;
    let text = &sh2f[..sh2f.find("[[lashing]]").expect("sh2f.toml lists lashings")];
    let ac = Aircraft::from_toml_str(text).unwrap();
    assert!(ac.lashings.is_empty());
    let t = Table::new(&ac, text.as_bytes());
    assert!(t.variables.iter().all(|v| !v.name.starts_with("lashing.")), "no lashing variables");
    let dir = resources_with("unlashed", text);
    let run = |lashed: bool| {
        let inst = Instance::new(library(), "no lashings", &t.guid, &file_uri(&dir), true).unwrap();
        assert_eq!(inst.set_boolean(&[vr::SECURING_LASHED], &[lashed]), fmi2OK, "{}", inst.last_message());
        assert_eq!(inst.initialize(), fmi2OK);
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[0.2]), fmi2OK);
        assert_eq!(inst.do_step(0.0, 0.5), fmi2OK);
        let reals: Vec<u32> = t.variables.iter().filter(|v| v.ty == VarType::Real).map(|v| v.vr).collect();
        inst.get_real(&reals).1.iter().map(|x| x.to_bits()).collect::<Vec<u64>>()
    };
    assert_eq!(run(true), run(false), "lashed with no lashings: every output as unlashed");
}
