//! The docs/GUIDE.md table "bad input and failures" (issue 9), command-line rows: each runs the real binary as a
//! user or a script would and asserts what helideck answers. No row needs root: a closed pipe is a pipe
//! whose read end is closed before the command starts, a full disk is `/dev/full` (directly, or through a
//! symlink named like the output, so that the output layer writes it in place); a small tmpfs is tried
//! too and skipped with a printed reason where mounting is not permitted.

use std::os::fd::{FromRawFd, OwnedFd};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_helideck");

/// Commands that write to standard output, with the arguments that make them small and quick.
fn stdout_commands(dir: &Path) -> Vec<(&'static str, Vec<String>)> {
    let motion = motion_file(dir, "stdout.csv", &[(0.0, 0.0), (1.0 / 3.0, 0.1)]);
    let reference = dir.join("reference.csv");
    std::fs::write(
        &reference,
        "table,case,friction,wind_speed_kt,wind_dir_deg,heading_deg,lat_accel_g,vert_accel_g,rotor,tail_wheel,event,\
         ship_roll_deg,helo_roll_deg,right_lbf,left_lbf,tail_lbf\n1,dry,0.70,0,90,0,0,0,turning,locked,slide,26.0,4.8,8157,326,2207\n",
    )
    .unwrap();
    let v = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let png = dir.join("stdout-envelope.png").display().to_string();
    vec![
        ("thresholds", v(&["thresholds"])),
        ("thresholds --json", v(&["thresholds", "--json"])),
        ("estimate-tables", v(&["estimate-tables"])),
        ("simulate", v(&["simulate", "--motion", motion.to_str().unwrap()])),
        ("simulate --json", v(&["simulate", "--motion", motion.to_str().unwrap(), "--json"])),
        ("simulate --mode dynamic", v(&["simulate", "--motion", motion.to_str().unwrap(), "--mode", "dynamic"])),
        (
            "simulate --mode both --sink-rate 1 --json",
            v(&["simulate", "--motion", motion.to_str().unwrap(), "--mode", "both", "--sink-rate", "1", "--json"]),
        ),
        ("envelope", v(&["envelope", "--directions", "4", "--speeds", "2", "--out", &png])),
        ("motion", v(&["motion", "--sea-state", "4", "--duration", "20"])),
        ("motion --print-ship", v(&["motion", "--print-ship"])),
        ("calibrate --out -", v(&["calibrate", "--reference", reference.to_str().unwrap(), "--out", "-"])),
    ]
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("helideck-cli-failures-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn motion_file(dir: &Path, name: &str, rows: &[(f64, f64)]) -> PathBuf {
    let mut text = String::from("time,ship.roll\n");
    for (t, r) in rows {
        text.push_str(&format!("{t:e},{r}\n"));
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("run helideck")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Never a Rust panic or backtrace, whatever the failure.
fn no_panic(o: &Output, what: &str) {
    let e = stderr(o);
    assert!(!e.contains("panicked") && !e.contains("RUST_BACKTRACE"), "{what}: panic text: {e}");
    assert_ne!(o.status.code(), Some(101), "{what}: exit 101 is a panic");
}

/// Refused as bad input: exit 2 before any work, a sentence naming `names`.
fn refused(o: &Output, names: &[&str], what: &str) {
    no_panic(o, what);
    assert_eq!(o.status.code(), Some(2), "{what}: exit {:?}, stderr {}", o.status.code(), stderr(o));
    for n in names {
        assert!(stderr(o).contains(n), "{what}: the message does not name {n:?}: {}", stderr(o));
    }
    assert!(!stderr(o).contains("Os {") && !stderr(o).contains("Error("), "{what}: Rust debug text: {}", stderr(o));
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

#[test]
fn closed_standard_output_ends_every_command_quietly_with_a_non_zero_status() {
    let dir = scratch("pipe");
    for (what, args) in stdout_commands(&dir) {
        let mut fds = [0; 2];
        assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0);
        let (read, write) = unsafe { (OwnedFd::from_raw_fd(fds[0]), OwnedFd::from_raw_fd(fds[1])) };
        drop(read); // the reader has gone before the command writes a byte (`| head -0`)
        let o = Command::new(BIN).args(&args).stdout(Stdio::from(write)).output().expect("run");
        no_panic(&o, what);
        assert!(!o.status.success(), "{what}: exit 0 with its output lost");
        assert!(!stderr(&o).contains("Broken pipe"), "{what}: a closed pipe is not an error to report: {}", stderr(&o));
    }
}

#[test]
fn full_standard_output_ends_every_command_with_one_sentence_and_a_non_zero_status() {
    let dir = scratch("full");
    for (what, args) in stdout_commands(&dir) {
        let full = std::fs::OpenOptions::new().write(true).open("/dev/full").expect("/dev/full");
        let o = Command::new(BIN).args(&args).stdout(Stdio::from(full)).output().expect("run");
        no_panic(&o, what);
        assert_eq!(o.status.code(), Some(1), "{what}: {}", stderr(&o));
        assert!(stderr(&o).contains("standard output: No space left"), "{what}: {}", stderr(&o));
    }
}

#[test]
fn one_of_two_outputs_failing_leaves_neither() {
    let dir = scratch("pair");
    let motion = motion_file(&dir, "m.csv", &[(0.0, 0.0), (1.0, 0.1), (2.0, 0.2)]);
    let m = motion.to_str().unwrap();
    // The CSV on a full disk, the PNG in a good folder; then the other way round (a symlink named .png).
    std::os::unix::fs::symlink("/dev/full", dir.join("full.png")).unwrap();
    std::os::unix::fs::symlink("/dev/full", dir.join("full.csv")).unwrap();
    let out = dir.join("x.csv");
    let plot = dir.join("x.png");
    for (o_arg, p_arg) in [(dir.join("full.csv"), plot.clone()), (out.clone(), dir.join("full.png"))] {
        let o = run(&["simulate", "--motion", m, "--out", o_arg.to_str().unwrap(), "--plot", p_arg.to_str().unwrap()]);
        no_panic(&o, "simulate with one output on a full disk");
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(stderr(&o).contains("No space left"), "{}", stderr(&o));
        assert_eq!(files_in(&dir), ["full.csv", "full.png", "m.csv"], "nothing of the run remains");
    }
    // envelope: chart and CSV
    let o = run(&[
        "envelope",
        "--directions",
        "4",
        "--speeds",
        "2",
        "--out",
        dir.join("e.png").to_str().unwrap(),
        "--csv",
        dir.join("full.csv").to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(files_in(&dir), ["full.csv", "full.png", "m.csv"], "envelope left its chart behind");
    // compare: chart and CSV
    let o = run(&[
        "compare",
        "--max-speed-kt",
        "4",
        "--out",
        dir.join("c.png").to_str().unwrap(),
        "--csv",
        dir.join("full.csv").to_str().unwrap(),
    ]);
    no_panic(&o, "compare with its CSV on a full disk");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(files_in(&dir), ["full.csv", "full.png", "m.csv"], "compare left its chart behind");
    // report: six figures and report.md, one of them on a full disk
    let rdir = dir.join("report");
    std::fs::create_dir_all(&rdir).unwrap();
    std::os::unix::fs::symlink("/dev/full", rdir.join("report.md")).unwrap();
    let o = run(&["report", "--out-dir", rdir.to_str().unwrap(), "--reference", "/nonexistent-reference.csv"]);
    refused(&o, &["--reference", "/nonexistent-reference.csv"], "report with a missing reference");
    let reference = dir.join("ref.csv");
    std::fs::write(
        &reference,
        "table,case,friction,wind_speed_kt,wind_dir_deg,heading_deg,lat_accel_g,vert_accel_g,rotor,tail_wheel,event,\
         ship_roll_deg,helo_roll_deg,right_lbf,left_lbf,tail_lbf\n1,dry,0.70,0,90,0,0,0,turning,locked,slide,26.0,4.8,8157,326,2207\n",
    )
    .unwrap();
    let o = run(&["report", "--out-dir", rdir.to_str().unwrap(), "--reference", reference.to_str().unwrap()]);
    no_panic(&o, "report with report.md on a full disk");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(files_in(&rdir), ["report.md"], "report left figures behind");
}

#[test]
fn a_full_small_disk_leaves_no_partial_file() {
    let dir = scratch("tmpfs");
    let mnt = dir.join("small");
    std::fs::create_dir_all(&mnt).unwrap();
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt.to_str().unwrap()])
        .output()
        .is_ok_and(|o| o.status.success());
    if !mounted {
        println!("skipped: mounting a 64 KiB tmpfs is not permitted here (needs root); /dev/full rows cover the class");
        return;
    }
    // The embedded case's CSV is about 1.5 MB: the write fails part-way on a 64 KiB disk.
    let csv = mnt.join("run.csv");
    let o = run(&["simulate", "--out", csv.to_str().unwrap()]);
    let left = files_in(&mnt);
    // The FMU is about 1.8 MB: `package` fails part-way too, and leaves nothing.
    let fmu = mnt.join("helideck.fmu");
    let p = run(&["package", "--out", fmu.to_str().unwrap()]);
    let left_by_package = files_in(&mnt);
    let _ = Command::new("umount").arg(&mnt).status();
    no_panic(&o, "simulate on a full tmpfs");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("--out") && stderr(&o).contains("No space left"), "{}", stderr(&o));
    assert!(left.is_empty(), "partial files left on the full disk: {left:?}");
    no_panic(&p, "package on a full tmpfs");
    assert_eq!(p.status.code(), Some(1), "{}", stderr(&p));
    assert!(stderr(&p).contains("--out") && stderr(&p).contains("No space left"), "{}", stderr(&p));
    assert!(left_by_package.is_empty(), "package left a partial FMU on the full disk: {left_by_package:?}");
}

#[test]
fn output_paths_and_formats_are_checked_before_any_work() {
    let dir = scratch("paths");
    let motion = motion_file(&dir, "m.csv", &[(0.0, 0.0), (1.0, 0.1)]);
    let m = motion.to_str().unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["envelope", "--out", "/nonexistent/e.png"], vec!["--out", "/nonexistent/e.png", "does not exist"]),
        (vec!["simulate", "--motion", m, "--plot", "/nonexistent/x.png"], vec!["--plot", "/nonexistent/x.png"]),
        (vec!["simulate", "--motion", m, "--out", "/nonexistent/x.csv"], vec!["--out", "/nonexistent/x.csv"]),
        (vec!["motion", "--sea-state", "4", "--duration", "10", "--out", "/nonexistent/m.csv"], vec!["--out"]),
        (vec!["simulate", "--motion", m, "--plot", "x.svg"], vec!["--plot", "x.svg", "PNG"]),
        (vec!["envelope", "--out", "x.jpg"], vec!["--out", "x.jpg", "PNG"]),
        (vec!["compare", "--out", "/nonexistent/c.png"], vec!["--out", "/nonexistent/c.png"]),
        (vec!["compare", "--aircraft", "nosuch.toml"], vec!["nosuch.toml"]),
        (vec!["simulate", "--motion", m, "--out", "/tmp"], vec!["--out", "/tmp", "folder"]),
        (vec!["package", "--out", "/nonexistent/h.fmu"], vec!["--out", "/nonexistent/h.fmu", "does not exist"]),
        (vec!["package", "--out", "h.fmu", "--ship-win64", "s.dll"], vec!["--ship-win64", "system"]),
        (vec!["package", "--out", "h.fmu", "--win64", "nosuch.dll"], vec!["--win64", "nosuch.dll"]),
    ];
    for (args, names) in cases {
        let o = Command::new(BIN).args(&args).current_dir(&dir).output().unwrap();
        refused(&o, &names, &args.join(" "));
        assert!(stdout(&o).is_empty(), "{}: printed results before refusing", args.join(" "));
    }
    assert_eq!(files_in(&dir), ["m.csv"], "a refused run wrote something");
}

#[test]
fn negative_numbers_are_taken_as_values_for_every_numeric_option() {
    let dir = scratch("negative");
    let motion = motion_file(&dir, "m.csv", &[(0.0, 0.0), (1.0, 0.1)]);
    let png = dir.join("e.png");
    let runs: Vec<Vec<&str>> = vec![
        vec!["thresholds", "--lat-accel-g", "-3.3e-05", "--vert-accel-g", "-.5", "--heading-deg", "-1e-3"],
        vec!["thresholds", "--wind-dir-deg", "-90", "--blade-azimuth-deg", "-1E-2", "--json"],
        vec!["simulate", "--motion", motion.to_str().unwrap(), "--lat-accel-g", "-1e-3", "--wind-dir-deg", "-.5"],
        vec![
            "envelope",
            "--directions",
            "4",
            "--speeds",
            "2",
            "--heading-deg",
            "-1e-3",
            "--out",
            png.to_str().unwrap(),
        ],
        vec!["motion", "--sea-state", "4", "--duration", "5", "--heading-to-waves", "-4.5e1"],
    ];
    for args in runs {
        let o = run(&args);
        no_panic(&o, &args.join(" "));
        assert!(o.status.success(), "{}: {}", args.join(" "), stderr(&o));
    }
    // the value really is the negative number: -0.5 g vertical halves the pressing load
    let o = run(&["thresholds", "--vert-accel-g", "-.5"]);
    assert!(stdout(&o).contains("vertical accel -0.5 g"), "{}", stdout(&o));
}

#[test]
fn weight_at_the_gear_stability_limit_is_refused_and_a_heavy_one_warned_about() {
    let o = run(&["thresholds", "--weight-lbf", "78000"]);
    refused(&o, &["--weight-lbf 78000", "stability limit", "77966 lbf"], "weight past the limit");
    let o = run(&["simulate", "--weight-lbf", "1e6"]);
    refused(&o, &["--weight-lbf", "stability limit"], "simulate weight past the limit");
    let o = run(&["thresholds", "--weight-lbf", "25000"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("warning") && stderr(&o).contains("small-rotation"), "{}", stderr(&o));
    let o = run(&["thresholds"]);
    assert!(stderr(&o).is_empty(), "the default weight is far from the limit: {}", stderr(&o));
    // the data-file loader refuses it too, naming the field
    let dir = scratch("weight");
    let file = dir.join("heavy.toml");
    std::fs::write(&file, helideck::models::helideck::SH2F_TOML.replacen("value = 56937.24,", "value = 355858.0,", 1))
        .unwrap();
    let o = run(&["thresholds", "--aircraft", file.to_str().unwrap()]);
    refused(&o, &["heavy.toml", "mass.weight", "stability limit"], "data file past the limit");
}

#[test]
fn absurd_magnitudes_are_refused_with_the_declared_range() {
    let dir = scratch("absurd");
    let rows: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["thresholds", "--wind-speed-kt", "1e9"], vec!["--wind-speed-kt 1e9", "388.768898] kt"]),
        (vec!["thresholds", "--vert-accel-g", "1e300"], vec!["--vert-accel-g 1e300", "[-5, 5] g"]),
        (vec!["thresholds", "--lat-accel-g", "-6"], vec!["--lat-accel-g -6"]),
        (vec!["thresholds", "--friction", "50"], vec!["--friction 50", "[0, 2]"]),
        (vec!["thresholds", "--heading-deg", "1e5"], vec!["--heading-deg", "[-720, 720] deg"]),
        (vec!["thresholds", "--wind-dir-deg", "nan"], vec!["--wind-dir-deg NaN"]),
        (vec!["simulate", "--wind-speed-kt", "1000"], vec!["--wind-speed-kt 1000"]),
        (vec!["envelope", "--vert-accel-g", "-9", "--out", "x.png"], vec!["--vert-accel-g -9"]),
    ];
    for (args, names) in rows {
        let o = Command::new(BIN).args(&args).current_dir(&dir).output().unwrap();
        refused(&o, &names, &args.join(" "));
    }
    // a motion file's value past the range: refused naming the file, the line and the variable
    let file = dir.join("bad.csv");
    std::fs::write(&file, "time,ship.roll,ship.accelZ\n0,0,0\n0.5,0.1,1e300\n").unwrap();
    let o = run(&["simulate", "--motion", file.to_str().unwrap()]);
    refused(&o, &["bad.csv:3", "ship.accelZ"], "motion file with an absurd acceleration");
    // degree options are named in degrees, never "(in rad)"
    let o = run(&["thresholds", "--blade-azimuth-deg", "1000"]);
    assert!(!stderr(&o).contains("in rad"), "{}", stderr(&o));
    // extreme but valid: 90 deg roll is not an option here; 200 m/s wind (388.77 kt) answers, finite
    let o = run(&["thresholds", "--wind-speed-kt", "388", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let slide = &v["slide"]["ship_roll_deg"];
    assert!(slide.as_f64().is_some_and(|d| d.abs() < 1e-9), "a 388-kt beam wind slides it on a level deck: {v}");
}

#[test]
fn thresholds_table_states_the_condition_and_flags_what_a_reader_would_miss() {
    let o = run(&["thresholds", "--weight-lbf", "14000", "--lat-accel-g", "0.05", "--vert-accel-g", "-0.1"]);
    let t = stdout(&o);
    let head = t.lines().next().unwrap();
    assert!(head.contains("14000 lbf") && !head.contains("12,800"), "{head}");
    assert!(head.contains("lateral accel 0.05 g") && head.contains("vertical accel -0.1 g"), "{head}");
    // A wind from starboard loads the port-down side: the default starboard reading says so.
    let o = run(&["thresholds", "--wind-speed-kt", "30", "--wind-dir-deg", "-90"]);
    let t = stdout(&o);
    assert!(t.contains("note: the port-down side is worse"), "{t}");
    let port = run(&["thresholds", "--wind-speed-kt", "30", "--wind-dir-deg", "-90", "--side", "port", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&port)).unwrap();
    let deg = v["slide"]["ship_roll_deg"].as_f64().unwrap();
    assert!(t.contains(&format!("slide at {deg:+.2} deg")), "the hint gives the port value {deg:+.2}: {t}");
    // symmetric condition: no hint
    assert!(!stdout(&run(&["thresholds"])).contains("note:"));
    // a threshold at 0.00 deg is flagged
    let t = stdout(&run(&["thresholds", "--friction", "0.001", "--lat-accel-g", "0.2"]));
    let slide = t.lines().find(|l| l.starts_with("slide")).unwrap();
    assert!(slide.contains("0.00") && slide.contains("already sliding on a level deck"), "{slide}");
}

#[test]
fn simulate_limits_flags_conflict_and_its_csv_keeps_time_exact() {
    let o = run(&["simulate", "--limits", "--no-limits"]);
    refused(&o, &["--limits", "--no-limits"], "--limits --no-limits");
    let dir = scratch("time");
    let one = motion_file(&dir, "one.csv", &[(1e-300, 0.0)]);
    let out = dir.join("out.csv");
    let o = run(&["simulate", "--motion", one.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("1 sample") && !stdout(&o).contains("1 samples"), "{}", stdout(&o));
    let csv = std::fs::read_to_string(&out).unwrap();
    let t: f64 = csv.lines().nth(1).unwrap().split(',').next().unwrap().parse().unwrap();
    assert_eq!(t, 1e-300, "time 1e-300 written as {t}, not as 0");
}
