//! docs/FMU.md's FMU sections are generated text: the variable table must be the one the variable
//! table (from modelDescription.xml) gives today, and the misuse table must name every refusal the
//! ABI tests exercise.

#[path = "../src/tools/fmu_docs.rs"]
mod fmu_docs;

use fmu_docs::{FMU_MD, FMU_MD_PATH, MISUSE_HEADING, VARIABLES_HEADING, section, variables_markdown};

#[test]
fn docs_fmu_md_variable_table_is_current_with_the_model_description() {
    let body = section(FMU_MD, VARIABLES_HEADING).expect("docs/FMU.md has the variables section");
    let table = variables_markdown();
    if !body.contains(&table) {
        let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmu_variables.md");
        std::fs::write(&out, &table).expect("write the expected table");
        panic!(
            "{FMU_MD_PATH} section {VARIABLES_HEADING:?} does not hold the current variable table; the expected table is in {}",
            out.display()
        );
    }
    for name in ["gear.right.normalForce", "ship.roll", "aircraft.mass", "status"] {
        assert!(body.contains(&format!("`{name}`")), "{name} missing");
    }
}

#[test]
fn docs_fmu_md_misuse_table_covers_every_refusal_and_becomes_the_fmu_documentation() {
    let body = section(FMU_MD, MISUSE_HEADING).expect("docs/FMU.md has the misuse section");
    for case in [
        "NULL instance",
        "illegal call sequence",
        "nvr > 0",
        "unknown value reference",
        "output",
        "fixed parameter",
        "non-finite input",
        "deck.frictionEfficiency",
        "aircraft.mass",
        "rotor.state",
        "h <= 0",
        "does not continue",
        "after fmi2Terminate",
        "Model Exchange",
        "GUID",
        "resources/sh2f.toml",
        "truncated",
        "format version",
        "panic",
        "threads",
    ] {
        assert!(body.contains(case), "misuse table lacks {case:?}");
    }
    let html = fmu_docs::index_html(Some("2.35"));
    assert!(html.contains("<table>") && html.contains("illegal call sequence"), "index.html carries the misuse table");
    assert!(html.contains("<code>gear.left.normalForce</code>"), "index.html carries the variable table");
    assert!(html.contains("glibc 2.35 or newer"), "index.html states the binary's glibc requirement");
}

#[test]
fn each_fmus_documentation_lists_its_own_variables_modes_and_misuse_rows() {
    use helideck::fmi::FmiModel;

    let helo = fmu_docs::index_html(None);
    // the dynamic mode is documented where an importer's user reads it
    for needle in ["<code>model.mode</code>", "dynamic", "<code>slide.distance</code>", "<code>landing.sinkRate</code>"]
    {
        assert!(helo.contains(needle), "helideck's index.html lacks {needle:?}");
    }
    assert!(!helo.contains("The shipmotion FMU under misuse"), "helideck's page carries the ship's rows");
    let ship = fmu_docs::shipmotion_index_html(Some("2.34"), true);
    for v in helideck::models::shipmotion::fmu::ShipMotion::new().variables() {
        assert!(ship.contains(&format!("<code>{}</code>", v.name)), "shipmotion's page lacks {}", v.name);
    }
    assert!(ship.contains(helideck::models::shipmotion::fmu::GUID) && ship.contains("glibc 2.34 or newer"));
    assert!(ship.contains("<code>binaries/win64</code>") && ship.contains("not a shipmotion FMU state"));
    assert!(!ship.contains("rotor.state") && !ship.contains("gear.right"), "helideck's rows on the ship's page");
}
