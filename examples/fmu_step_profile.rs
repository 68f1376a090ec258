//! Profiling aid for the FMI layer (not a benchmark): `fmi2SetReal` of the ship roll and one `fmi2DoStep`
//! in a loop through the real C ABI (the FMU binary loaded with dlopen by the project's own importer,
//! src/tools/fmu.rs), for callgrind's instruction counts, which are repeatable under load.
//!
//! `cargo build --release --lib --example fmu_step_profile && valgrind --tool=callgrind
//! target/release/examples/fmu_step_profile target/release/libhelideck.so off 3000` (limits `off` or `on`);
//! the instructions per step are the difference of two runs of different lengths over their difference.

#[path = "../src/tools/fmu.rs"]
mod fmu;

use helideck::fmi::variables::vr;
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let lib_path = args.get(1).map_or("target/release/libhelideck.so", |s| s.as_str());
    let limits = args.get(2).is_some_and(|s| s == "on");
    let n: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let lib = fmu::Library::load(Path::new(lib_path)).unwrap_or_else(|e| panic!("{e}"));
    let dir = std::env::temp_dir().join(format!("helideck-step-profile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("resources folder");
    std::fs::write(dir.join(helideck::model::RESOURCE_FILE_NAME), helideck::model::SH2F_TOML).expect("sh2f.toml");
    let inst = fmu::Instance::new(&lib, "profile", helideck::fmi::GUID, &fmu::file_uri(&dir), false)
        .unwrap_or_else(|e| panic!("fmi2Instantiate: {e}"));
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[limits]), 0);
    assert_eq!(inst.set_real(&[vr::WIND_SPEED, vr::WIND_DIRECTION], &[15.4, std::f64::consts::FRAC_PI_2]), 0);
    assert_eq!(inst.initialize(), 0);
    let h = 1.0 / 3.0;
    let mut sum = 0.0;
    for k in 0..n {
        let roll = 0.2 * (0.1 * k as f64).sin();
        assert_eq!(inst.set_real(&[vr::SHIP_ROLL], &[roll]), 0);
        assert_eq!(inst.do_step(k as f64 * h, h), 0);
        sum += inst.real(vr::SLIDE_MARGIN);
    }
    println!("{n} steps, limits {}, checksum {sum:e}", if limits { "on" } else { "off" });
    let _ = std::fs::remove_dir_all(&dir);
}
