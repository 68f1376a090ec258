//! Profiling aid for one FMU step through the C ABI (not a benchmark): the cdylib `libhelideck_fmu.so` loaded with
//! dlopen, as tests/bench/fmu_step.rs loads it, and N steps of one case driven in a loop, for callgrind's
//! instruction counts, which are repeatable under load. The per-step figure is the difference of two runs
//! (e.g. 1,000 and 3,000 steps) over the difference in steps, so loading and instantiation drop out.
//!
//! `cargo build --release && cargo build --release --example fmu_step_profile && valgrind --tool=callgrind
//! target/release/examples/fmu_step_profile calm_on 3000` (cases as in tests/bench/fmu_step.rs: `calm_off`,
//! `calm_on`, level deck in calm air, `set_roll(0)` + `doStep`; `wind_off`, `wind_on`, 30 kt port beam,
//! rotor turning, the deck rolling 0.2 sin(0.1 k) rad; `master`, all 12 inputs set, one step, all 20 Real
//! outputs read, limits off; `dyn_off`, `dyn_on`, the dynamic mode (`model.mode` = 2, internal step 0.002 s)
//! in a 20 kt wind with the nine deck-motion inputs set before each step of 1/3 s, as tests/bench/dynamic.rs
//! (a synthetic beam-sea roll and heave instead of its sea-state-6 record); and two floors: `setget`,
//! `fmi2SetReal(ship.roll)` + `fmi2GetReal` of one output and no step (the C boundary and the layer's
//! set and get alone), and `ship`, one `fmi2DoStep` of the shipmotion FMU (256 `sin_cos` a step)). The
//! library is `target/release/libhelideck_fmu.so` (`libshipmotion_fmu.so` for `ship`; from `cargo build
//! --release`), or the path given as the third argument (a build kept from another commit, for a
//! before-and-after in the same run).

#[path = "../src/tools/fmu.rs"]
mod fmu;

use helideck::fmi::fmi2::types::fmi2OK;
use helideck::models::helideck::Field;
use helideck::models::helideck::fmu::binding::variable;
use helideck::models::helideck::fmu::variables::{Causality, VARIABLES, VarType, vr};
use std::hint::black_box;
use std::path::PathBuf;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map_or("calm_on", |s| s.as_str());
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(3000);
    let ship = case == "ship";
    let lib_path = args.get(3).map(PathBuf::from).unwrap_or_else(|| {
        let exe = std::env::current_exe().expect("executable path");
        let name = if ship { "libshipmotion_fmu.so" } else { "libhelideck_fmu.so" };
        exe.parent().and_then(|d| d.parent()).expect("target/release").join(name)
    });
    let lib = fmu::Library::load(&lib_path).unwrap_or_else(|e| panic!("{e}"));
    let dir = std::env::temp_dir().join(format!("helideck-fmu-step-profile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("resources folder");
    std::fs::write(dir.join(helideck::models::helideck::RESOURCE_FILE_NAME), helideck::models::helideck::SH2F_TOML)
        .expect("sh2f.toml");
    let guid = if ship { helideck::models::shipmotion::fmu::GUID } else { helideck::models::helideck::fmu::GUID };
    let inst = fmu::Instance::new(&lib, case, guid, &fmu::file_uri(&dir), false)
        .unwrap_or_else(|e| panic!("fmi2Instantiate: {e}"));
    let limits = case.ends_with("_on");
    let wind = case.starts_with("wind");
    let dynamic = case.starts_with("dyn");
    if !ship {
        assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[limits]), fmi2OK);
    }
    if wind {
        assert_eq!(inst.set_real(&[vr::WIND_SPEED, vr::WIND_DIRECTION], &[15.4, std::f64::consts::FRAC_PI_2]), fmi2OK);
    }
    if dynamic {
        assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
        assert_eq!(inst.set_real(&[vr::WIND_SPEED, vr::WIND_DIRECTION], &[10.3, 1.0]), fmi2OK);
    }
    assert_eq!(inst.initialize(), fmi2OK);
    let h = 1.0 / 3.0;
    let mut worst = fmi2OK;
    let mut checksum = 0.0;
    if ship {
        for k in 0..n {
            worst = worst.max(inst.do_step(black_box(k as f64 * h), h));
        }
    } else if case == "setget" {
        for k in 0..n {
            let roll = 0.2 * (0.1 * k as f64).sin();
            let (s, out) = inst.get_real(&[vr::GEAR_RIGHT_NORMAL_FORCE]);
            worst = worst.max(inst.set_real(&[vr::SHIP_ROLL], &[black_box(roll)])).max(s);
            checksum += out[0];
        }
    } else if dynamic {
        // a beam sea's roll (10 s period, 5 deg) and heave (0.5 m/s2), the deck motion as the ship-motion
        // inputs carry it: angles, rates and accelerations of the same sinusoids
        // the model's deck-motion fields in DeckState's order, by their FMU variables
        let inputs = Field::DECK_MOTION.map(|f| variable(f).vr);
        let w = std::f64::consts::TAU / 10.0;
        for k in 0..n {
            let t = k as f64 * h;
            let (s, c) = (w * t).sin_cos();
            let a = 5f64.to_radians();
            let deck = [a * s, 0.0, a * w * c, 0.0, -a * w * w * s, 0.0, 0.0, 0.3 * c, 0.5 * s];
            let st = inst.set_real(&inputs, &black_box(deck)).max(inst.do_step(black_box(t), h));
            worst = worst.max(st);
        }
        checksum = inst.real(vr::SLIDE_DISTANCE);
    } else if case == "master" {
        let inputs: Vec<u32> = VARIABLES.iter().filter(|v| v.causality == Causality::Input).map(|v| v.vr).collect();
        let outputs: Vec<u32> = VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let mut values = vec![0.0; inputs.len()];
        let mut out = vec![0.0; outputs.len()];
        let api = inst.api;
        for k in 0..n {
            values[0] = 0.2 * (0.1 * k as f64).sin();
            values[9] = 15.4;
            values[10] = std::f64::consts::FRAC_PI_2;
            // SAFETY: live instance; the arrays hold as many values as references.
            let s = unsafe {
                (api.fmi2SetReal)(inst.c, inputs.as_ptr(), inputs.len(), values.as_ptr())
                    .max((api.fmi2DoStep)(inst.c, k as f64 * h, h, 1))
                    .max((api.fmi2GetReal)(inst.c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr()))
            };
            worst = worst.max(s);
            checksum += out[0];
        }
    } else {
        for k in 0..n {
            let roll = if wind { 0.2 * (0.1 * k as f64).sin() } else { 0.0 };
            let s = inst.set_real(&[vr::SHIP_ROLL], &[black_box(roll)]).max(inst.do_step(black_box(k as f64 * h), h));
            worst = worst.max(s);
        }
        checksum = inst.real(vr::SHIP_ROLL);
    }
    drop(inst);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(worst, fmi2OK, "a step failed");
    println!("{case}: {n} steps (checksum {checksum:e})");
}
