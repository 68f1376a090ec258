//! The crate's rooms import only downward (docs/CONTRIBUTING.md): units < fmi < models < analysis < the
//! command line, and the FMI core knows no FMI version's types and no model. Read from the sources, test
//! modules (`#[cfg(test)]` to the end of a file) excepted.

use std::path::{Path, PathBuf};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let p = e.expect("entry").path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The code of a file outside comments and test modules.
fn code(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let body = text.split("#[cfg(test)]").next().unwrap_or("");
    body.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n")
}

fn room(rel: &str) -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join(rel);
    let mut files = Vec::new();
    if root.is_dir() {
        sources(&root, &mut files);
    } else {
        files.push(root);
    }
    files.into_iter().map(|p| (p.clone(), code(&p))).collect()
}

fn forbid(rel: &str, needles: &[&str]) {
    let mut found = Vec::new();
    for (path, code) in room(rel) {
        for n in needles {
            if code.contains(n) {
                found.push(format!("{} mentions `{n}`", path.display()));
            }
        }
    }
    assert!(found.is_empty(), "src/{rel} reaches up or sideways:\n{}", found.join("\n"));
}

#[test]
fn units_import_no_other_room() {
    forbid("units.rs", &["crate::fmi", "crate::models", "crate::analysis"]);
}

#[test]
fn the_fmi_room_knows_no_model_and_no_analysis() {
    forbid("fmi", &["crate::models", "crate::analysis", "helideck::models"]);
}

#[test]
fn the_fmi_core_is_version_neutral() {
    // no FMI 2 (or 3) type, function or face module in the core's code; its messages take the face's words
    forbid("fmi/core", &["fmi2", "fmi3", "crate::fmi::fmi2"]);
}

#[test]
fn the_models_do_not_import_the_analyses() {
    forbid("models", &["crate::analysis"]);
}

#[test]
fn the_helideck_model_does_not_import_the_ship() {
    forbid("models/helideck", &["crate::models::shipmotion"]);
}

#[test]
fn every_fmu_member_is_the_export_lines_of_the_faces_for_one_model_and_nothing_else() {
    for model in ["helideck", "shipmotion"] {
        let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/fmus").join(model).join("src/lib.rs");
        let code = code(&lib);
        let lines: Vec<&str> = code.lines().filter(|l| !l.trim().is_empty()).collect();
        assert_eq!(lines.len(), 2, "{}: {lines:?}", lib.display());
        let exported = |face: &str| {
            lines[..].iter().position(|l| l.starts_with(&format!("helideck::export_{face}!(helideck::models::")))
        };
        assert_eq!(exported("fmi2"), Some(0), "{}: {lines:?}", lib.display());
        assert_eq!(exported("fmi3"), Some(1), "{}: {lines:?}", lib.display());
        // both faces export the same model
        let model_of = |l: &str| l.split_once('(').map(|(_, m)| m.to_string());
        assert_eq!(model_of(lines[0]), model_of(lines[1]), "{}", lib.display());
    }
}
