//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// `../shared/data/<name>` beside the repository (CI lays `shared/` beside the clone).
pub fn shared_data(name: &str) -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().expect("repository has a parent folder").join("shared").join("data").join(name)
}

/// A shared CSV: header and numeric rows; `#` lines are comments. Non-numeric cells read as NaN.
pub fn shared_csv(name: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let path = shared_data(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines().filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let header: Vec<String> = lines.next().expect("header").split(',').map(|s| s.trim().to_string()).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.trim().parse().unwrap_or(f64::NAN)).collect()).collect();
    (header, rows)
}

/// INTERFACE.md's FMU variable names in one table (`"Inputs ("`, `"Outputs ("`): the first column, split at
/// commas.
pub fn interface_names(table_heading: &str) -> Vec<String> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/docs/INTERFACE.md");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut names = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with(table_heading) {
            inside = true;
            continue;
        }
        if inside {
            if line.starts_with('|') {
                let cell = line.split('|').nth(1).unwrap().trim();
                if cell != "name" && !cell.starts_with("---") {
                    names.extend(cell.split(',').map(|n| n.trim().to_string()));
                }
            } else if !names.is_empty() {
                break;
            }
        }
    }
    names
}

/// A numeric CSV written by the tools: header and rows.
pub fn read_numeric_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().expect("header").split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap()).collect()).collect();
    (header, rows)
}
