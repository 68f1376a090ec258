//! `helideck` with no arguments: packages the FMU, then runs a default scenario through the FMU's own
//! C ABI, as a co-simulation master would (unzip, dlopen `binaries/linux64/helideck.so`,
//! fmi2Instantiate with the unzipped resources, fmi2DoStep ...), and reports when the helicopter starts
//! to slide and when a wheel lifts.
//!
//! Scenario: the deck rolls starboard side down at a steady rate, from level to 40 deg over 120 s, in
//! a 30 kt wind from the port beam, on a worn deck (friction 0.5), rotor turning, step 1/3 s (the
//! reference use). Every step's inputs and outputs go to `target/fmu/default_run.csv` (SI, FMU names).

use std::path::Path;

use helideck::fmi::fmi2::types::fmi2OK;
use helideck::models::helideck::fmu::variables::{
    Causality, DEFAULT_STEP_SIZE, GUID, MODEL_IDENTIFIER, VARIABLES, VarType, vr,
};

use super::ToolError;
use super::fmu::{Instance, Library, file_uri};
use super::output::{self, Format, Target, outln};
use super::package;
use super::timeseries::real_text;
use super::units;

const RAMP_END_DEG: f64 = 40.0;
const RAMP_TIME_S: f64 = 120.0;
const WIND_KT: f64 = 30.0;
const WIND_FROM_DEG: f64 = 90.0;
const FRICTION: f64 = 0.5;

fn deg(rad: f64) -> f64 {
    rad.to_degrees()
}

fn lbf(n: f64) -> f64 {
    units::n_to_lbf(n)
}

fn check(status: i32, what: &str, inst: &Instance) -> Result<(), ToolError> {
    if status == fmi2OK {
        Ok(())
    } else {
        Err(ToolError::new(format!("{what} answered status {status}: {}", inst.last_message())))
    }
}

/// One onset seen during the run: when, at which ship roll, and the loads then.
struct Onset {
    t: f64,
    roll_deg: f64,
    helo_roll_deg: f64,
    loads_lbf: [f64; 3],
    wheel: i32,
}

pub fn run() -> Result<(), ToolError> {
    package::build_fmu_binaries()?;
    let library = package::locate_library()?;
    let dir = package::fmu_dir();
    let fmu = dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    package::package(&library, &fmu)?;
    outln!("Packaged the FMU: {}", fmu.display())?;
    outln!(
        "  (modelDescription.xml, binaries/linux64/{MODEL_IDENTIFIER}.so, resources/sh2f.toml, documentation/index.html)"
    )?;
    outln!("  {}", package::WIN64_HINT)?;

    let unzipped = dir.join(MODEL_IDENTIFIER);
    package::extract(&fmu, &unzipped)?;
    let lib = Library::load(&unzipped.join("binaries/linux64").join(format!("{MODEL_IDENTIFIER}.so")))
        .map_err(ToolError::new)?;
    let inst = Instance::new(&lib, "default-scenario", GUID, &file_uri(&unzipped.join("resources")), false)
        .map_err(ToolError::new)?;

    let h = DEFAULT_STEP_SIZE;
    let steps = (RAMP_TIME_S / h).round() as usize;
    let rate = RAMP_END_DEG.to_radians() / RAMP_TIME_S;
    check(inst.set_real(&[vr::DECK_FRICTION], &[FRICTION]), "fmi2SetReal(deck.friction)", &inst)?;
    check(inst.setup(0.0), "fmi2SetupExperiment", &inst)?;
    check(inst.enter_init(), "fmi2EnterInitializationMode", &inst)?;
    let inputs = [vr::SHIP_ROLL, vr::SHIP_ROLL_RATE, vr::WIND_SPEED, vr::WIND_DIRECTION];
    check(
        inst.set_real(&inputs, &[0.0, rate, units::kt_to_mps(WIND_KT), WIND_FROM_DEG.to_radians()]),
        "fmi2SetReal(inputs)",
        &inst,
    )?;
    check(inst.exit_init(), "fmi2ExitInitializationMode", &inst)?;
    let predicted = (inst.real(vr::LIMIT_SLIDE_ROLL), inst.real(vr::LIMIT_LIFTOFF_ROLL));

    let columns: Vec<_> =
        VARIABLES.iter().filter(|v| matches!(v.causality, Causality::Input | Causality::Output)).collect();
    let mut csv = csv::Writer::from_writer(Vec::new());
    let header = ["time"].into_iter().chain(columns.iter().map(|v| v.name));
    csv.write_record(header).expect("write to memory");
    let mut row: Vec<String> = Vec::with_capacity(columns.len() + 1);
    let (mut slide, mut liftoff): (Option<Onset>, Option<Onset>) = (None, None);
    for k in 0..steps {
        let t = k as f64 * h;
        let roll = rate * t;
        check(inst.set_real(&[vr::SHIP_ROLL], &[roll]), "fmi2SetReal(ship.roll)", &inst)?;
        check(inst.do_step(t, h), "fmi2DoStep", &inst)?;
        row.clear();
        row.push(real_text((k + 1) as f64 * h));
        row.extend(columns.iter().map(|v| match v.ty {
            VarType::Real => real_text(inst.real(v.vr)),
            VarType::Integer => inst.integer(v.vr).to_string(),
            VarType::Boolean => u8::from(inst.boolean(v.vr)).to_string(),
            VarType::String => String::new(),
        }));
        csv.write_record(&row).expect("write to memory");
        let onset = || Onset {
            t,
            roll_deg: deg(roll),
            helo_roll_deg: deg(inst.real(vr::HELO_ROLL)),
            loads_lbf: [
                lbf(inst.real(vr::GEAR_RIGHT_NORMAL_FORCE)),
                lbf(inst.real(vr::GEAR_LEFT_NORMAL_FORCE)),
                lbf(inst.real(vr::GEAR_TAIL_NORMAL_FORCE)),
            ],
            wheel: inst.integer(vr::LIFTOFF_WHEEL),
        };
        if slide.is_none() && inst.boolean(vr::SLIDE_ACTIVE) {
            slide = Some(onset());
        }
        if liftoff.is_none() && inst.boolean(vr::LIFTOFF_ACTIVE) {
            liftoff = Some(onset());
        }
    }
    check(inst.terminate(), "fmi2Terminate", &inst)?;
    drop(inst);
    let csv_path = dir.join("default_run.csv");
    let csv = csv.into_inner().map_err(|e| ToolError::new(format!("{}: {e}", csv_path.display())))?;
    let mut target = Target::new("results", &csv_path, Format::Text)?;
    target.write_all(&csv)?;
    output::commit(vec![target])?;

    outln!("")?;
    outln!(
        "Default scenario through the FMU's C ABI: deck roll ramping from 0 to {RAMP_END_DEG} deg (starboard side down) over {RAMP_TIME_S} s,"
    )?;
    outln!(
        "{WIND_KT} kt wind from the port beam, worn deck (friction {FRICTION}), rotor turning, step {h:.4} s ({steps} steps)."
    )?;
    outln!(
        "  At t = 0 the FMU predicts sliding at ship roll {:+.2} deg and wheel lift-off at {:+.2} deg (limit.slideRoll, limit.liftoffRoll).",
        deg(predicted.0),
        deg(predicted.1)
    )?;
    let wheel_name = |w: i32| match w {
        1 => "right main wheel",
        2 => "left main wheel",
        3 => "tail wheel",
        _ => "no wheel",
    };
    let report = |what: &str, o: &Option<Onset>, with_wheel: bool| match o {
        None => outln!("  {what}: not within the {RAMP_END_DEG}-deg ramp."),
        Some(o) => {
            let wheel = if with_wheel { format!(": the {} lifts", wheel_name(o.wheel)) } else { String::new() };
            outln!(
                "  {what} at t = {:.2} s, ship roll {:+.2} deg{wheel} (helicopter roll on its gear {:+.2} deg; wheel loads right/left/tail {:.0} / {:.0} / {:.0} lbf)",
                o.t,
                o.roll_deg,
                o.helo_roll_deg,
                o.loads_lbf[0],
                o.loads_lbf[1],
                o.loads_lbf[2]
            )
        }
    };
    report("Starts to slide", &slide, false)?;
    report("A wheel lifts off", &liftoff, true)?;
    outln!("Results, every step (SI units, FMU variable names as columns): {}", display(&csv_path))?;
    outln!("FMU: {} (load it in fmpy, libcosim or ecos; see the README)", display(&fmu))?;
    Ok(())
}

fn display(p: &Path) -> String {
    p.canonicalize().unwrap_or_else(|_| p.to_path_buf()).display().to_string()
}
