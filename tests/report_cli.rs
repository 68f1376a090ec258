//! `helideck report` from the outside: report.md holds the model-versus-reference table for every cell of
//! the reference tables and embeds six figures that exist and are real pictures; a bad reference file or
//! option is refused by name.

use std::path::PathBuf;
use std::process::{Command, Output};

mod common;

fn helideck(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_helideck")).args(args).output().expect("run helideck")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("helideck-report-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn report_has_the_reference_table_and_six_figures() {
    let dir = scratch("full");
    let reference = common::shared_data("reference_tables_1_2.csv");
    let out = helideck(&["report", "--out-dir", dir.to_str().unwrap(), "--reference", reference.to_str().unwrap()]);
    assert!(out.status.success(), "report failed: {}", String::from_utf8_lossy(&out.stderr));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();

    // one table row per reference cell, with the model's value beside the reference's
    assert!(md.contains("| table | case | event | ship roll ref / model (deg)"));
    let (header, rows) = common::shared_csv("reference_tables_1_2.csv");
    let text = std::fs::read_to_string(&reference).unwrap();
    let cells: Vec<Vec<&str>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(cells.len(), rows.len());
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    for c in &cells {
        let roll: f64 = c[col("ship_roll_deg")].parse().unwrap();
        let row = format!("| {} | {} | {} | {:.1} / ", c[col("table")], c[col("case")], c[col("event")], roll);
        assert!(md.contains(&row), "report.md has no row starting {row}");
    }
    assert!(md.contains("cells within every tolerance"));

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
    let good = std::fs::read_to_string(common::shared_data("reference_tables_1_2.csv")).unwrap();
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
