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
