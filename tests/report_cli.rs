//! `helideck report` from the outside: report.md holds the model-versus-reference table for every cell of
//! the reference tables and embeds six figures that exist and are real pictures; a bad reference file or
//! option is refused by name.

use std::path::PathBuf;

mod common;

use common::helideck;

fn scratch(name: &str) -> PathBuf {
    common::scratch_dir("report", name)
}

/// docs/MODEL.md section 7's tolerances, stated here independently of src/analysis/calibration.rs: slide
/// roll, lift-off roll, helicopter roll (deg), right wheel (fraction of the cell), left wheel (fraction of W),
/// tail wheel (fraction of the cell).
fn tolerances(table: &str) -> [f64; 6] {
    match table {
        "1" => [0.5, 1.0, 0.3, 0.10, 0.06, 0.10],
        "2" => [1.5, 4.0, 0.5, 0.15, 0.06, 0.30],
        t => panic!("table {t}"),
    }
}

/// The "N of M cells within every tolerance" line of a comparison section.
fn stated_pass_count(text: &str) -> (usize, usize) {
    let line = text.lines().find(|l| l.ends_with("cells within every tolerance.")).expect("a pass-count line");
    let w: Vec<&str> = line.split_whitespace().collect();
    assert_eq!(w[1], "of", "{line}");
    (w[0].parse().unwrap(), w[2].parse().unwrap())
}

/// Checks the report's table rows (reference / model per quantity) against the tolerances and returns how
/// many cells pass every one.
fn independent_pass_count(md: &str, weight_lbf: f64) -> usize {
    let mut pass = 0;
    for line in md.lines().filter(|l| l.starts_with("| 1 |") || l.starts_with("| 2 |")) {
        let cells: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        let tol = tolerances(cells[0]);
        let pair = |k: usize| -> Option<(f64, f64)> {
            let (r, m) = cells[k].split_once(" / ")?;
            Some((r.parse().ok()?, m.parse().ok()?))
        };
        let Some(roll) = pair(3) else { continue }; // "none": not reached, fails
        let roll_tol = if cells[2] == "slide" { tol[0] } else { tol[1] };
        let (helo, right, left, tail) = (pair(4).unwrap(), pair(5).unwrap(), pair(6).unwrap(), pair(7).unwrap());
        let ok = (roll.1 - roll.0).abs() <= roll_tol
            && (helo.1 - helo.0).abs() <= tol[2]
            && (right.1 - right.0).abs() <= tol[3] * right.0
            && (left.1 - left.0).abs() <= tol[4] * weight_lbf
            && (tail.1 - tail.0).abs() <= tol[5] * tail.0;
        pass += ok as usize;
    }
    pass
}

#[test]
fn report_has_the_reference_table_and_six_figures() {
    let dir = scratch("full");
    // no --reference: the tables built into the binary (a copy of tests/data/reference_tables_1_2.csv)
    let out = helideck(&["report", "--out-dir", dir.to_str().unwrap()]);
    assert!(out.status.success(), "report failed: {}", String::from_utf8_lossy(&out.stderr));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let reference = common::data_path("reference_tables_1_2.csv");

    // one table row per reference cell, with the model's value beside the reference's
    assert!(md.contains("| table | case | event | ship roll ref / model (deg)"));
    let (header, rows) = common::data_csv("reference_tables_1_2.csv");
    let text = std::fs::read_to_string(&reference).unwrap();
    let cells: Vec<Vec<&str>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(cells.len(), rows.len());
    assert_eq!(cells.len(), 16, "Tables 1 and 2 hold 16 cells");
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    for c in &cells {
        let roll: f64 = c[col("ship_roll_deg")].parse().unwrap();
        let row = format!("| {} | {} | {} | {:.1} / ", c[col("table")], c[col("case")], c[col("event")], roll);
        assert!(md.contains(&row), "report.md has no row starting {row}");
    }

    // the pass count: what the report states, what its own table shows against the tolerances, and no
    // fewer than the calibration record states for the shipped data (16 of 16 today)
    let (stated, total) = stated_pass_count(&md);
    assert_eq!(total, cells.len(), "the report counts {total} cells");
    let record = std::fs::read_to_string(common::repo_path("tests/records/CALIBRATION.md")).unwrap();
    let (recorded, recorded_total) = stated_pass_count(&record);
    assert_eq!(recorded_total, cells.len());
    let independent = independent_pass_count(&md, 12_800.0);
    println!("report: {stated} of {total}; its table against the tolerances: {independent}; record: {recorded}");
    assert_eq!(stated, independent, "the report's pass count disagrees with its own table");
    assert!(stated >= recorded, "{stated} of {total} cells pass; the calibration record states {recorded}");
    assert!(
        md.contains(&format!("Cells of `{}`", "tests/data/reference_tables_1_2.csv")),
        "the built-in source is named"
    );

    // six figures, embedded and written, each a real line chart
    let figures: Vec<&str> =
        md.lines().filter_map(|l| l.strip_prefix("![")).filter_map(|l| l.split("](").nth(1)).collect();
    assert!(figures.len() >= 6, "{} figures embedded", figures.len());
    for f in figures {
        let name = f.trim_end_matches(')');
        let bytes = std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let img = image::load_from_memory(&bytes).unwrap().to_rgb8();
        assert!(img.width() >= 1000 && img.height() >= 800, "{name}: {}x{}", img.width(), img.height());
        // the line colours (blue for slide, vermilion for lift-off) are drawn, not just axes
        let has = |c: [u8; 3]| img.pixels().filter(|p| p.0 == c).count();
        assert!(has([0, 114, 178]) > 500, "{name}: no slide curves");
        assert!(has([213, 94, 0]) > 500, "{name}: no lift-off curves");
    }
    for h in [
        "Versus deck friction",
        "Versus wind speed",
        "Versus relative wind direction",
        "Versus helicopter heading on deck",
        "Versus lateral deck acceleration",
        "Versus vertical deck acceleration",
    ] {
        assert!(md.contains(&format!(". {h}")), "no figure section {h}");
    }
}

#[test]
fn a_missing_or_broken_reference_file_is_refused_by_name() {
    let dir = scratch("bad");
    let out = helideck(&["report", "--out-dir", dir.to_str().unwrap(), "--reference", "/nonexistent/reference.csv"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--reference /nonexistent/reference.csv"));

    let broken = std::env::temp_dir().join(format!("helideck-report-test-{}-broken.csv", std::process::id()));
    let good = std::fs::read_to_string(common::data_path("reference_tables_1_2.csv")).unwrap();
    let header_line = good.lines().position(|l| l.starts_with("table,")).unwrap();
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[header_line + 2] = lines[header_line + 2].replacen("0.70", "dry-ish", 1);
    std::fs::write(&broken, lines.join("\n")).unwrap();
    let out = helideck(&["report", "--out-dir", dir.to_str().unwrap(), "--reference", broken.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(err.contains(&format!("line {}", header_line + 3)) && err.contains("friction"), "{err}");
    assert!(!dir.join("report.md").exists());
}

#[test]
fn bad_report_options_are_refused_by_name() {
    let dir = scratch("opts");
    for (args, name) in [
        (vec!["--wind-speed-kt", "-3"], "--wind-speed-kt"),
        (vec!["--wind-speed-kt", "inf"], "--wind-speed-kt"),
        (vec!["--friction-efficiency", "1.5"], "--friction-efficiency"),
    ] {
        let mut a = vec!["report", "--out-dir", dir.to_str().unwrap()];
        a.extend(args.iter());
        let out = helideck(&a);
        assert!(!out.status.success(), "{args:?} accepted");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(name), "{args:?}: {err}");
    }
}
