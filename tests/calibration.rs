//! Calibration against the reference analysis's Tables 1 and 2 (MODEL.md section 7), and the committed
//! calibration record.

use helideck::analysis::calibration::{
    Tolerance, calibration_record, compare, comparison_markdown, parse_reference, refit,
};
use helideck::models::helideck::Aircraft;

mod common;

fn reference() -> Vec<helideck::analysis::calibration::ReferenceCell> {
    let path = common::data_path("reference_tables_1_2.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    parse_reference(&text).expect("reference tables parse")
}

#[test]
fn every_reference_cell_is_within_model_md_tolerances() {
    let ac = Aircraft::sh2f();
    let cells = reference();
    assert_eq!(cells.len(), 16, "Tables 1 and 2 hold 16 cells");
    let rows = compare(&ac, &cells);
    println!("{}", comparison_markdown(&rows));
    for r in &rows {
        let tol = Tolerance::for_table(r.cell.table);
        assert!(
            r.model.is_some(),
            "table {} {} {}: no threshold within 60 deg",
            r.cell.table,
            r.cell.case,
            r.cell.event_name()
        );
        println!(
            "table {} {:>5} {:>7}: ship roll {:+.2} deg, helo roll {:+.2} deg, right {:+.0}, left {:+.0}, tail {:+.0} lbf",
            r.cell.table,
            r.cell.case,
            r.cell.event_name(),
            r.diff[0],
            r.diff[1],
            r.diff[2],
            r.diff[3],
            r.diff[4]
        );
        assert!(
            r.passes(),
            "table {} {} {}: differences {:?} exceed tolerances {:?} (ratios {:?})",
            r.cell.table,
            r.cell.case,
            r.cell.event_name(),
            r.diff,
            tol,
            r.ratio
        );
    }
}

#[test]
fn refit_from_neutral_start_recovers_the_calibrated_values() {
    let ac = Aircraft::sh2f();
    let cells = reference();
    let (f1, f2) = refit(&ac, &cells);
    assert!(f1.cost_end < 0.1 * f1.cost_start, "stage 1 cost {} -> {}", f1.cost_start, f1.cost_end);
    assert!(f2.cost_end < 0.5 * f2.cost_start, "stage 2 cost {} -> {}", f2.cost_start, f2.cost_end);
    // the well-determined parameters come back near MODEL.md's fitted values
    let shipped = |p: helideck::analysis::calibration::Parameter| p.get(&ac);
    for (p, _, fitted) in f1.parameters.iter().chain(f2.parameters.iter()) {
        let want = shipped(*p);
        let rel = (fitted - want).abs() / want.abs();
        println!("{}: fitted {fitted:.6}, shipped {want:.6}, {:.1} %", p.name(), 100.0 * rel);
        if !matches!(p, helideck::analysis::calibration::Parameter::RotorX) {
            assert!(rel < 0.10, "{} re-fits to {fitted}, shipped {want}", p.name());
        }
    }
}

#[test]
fn committed_calibration_record_is_current() {
    let ac = Aircraft::sh2f();
    let cells = reference();
    let want = calibration_record(&ac, &cells);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/records/CALIBRATION.md");
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(have == want, "{} is stale: run `cargo run --release -- calibrate`", path.display());
}
