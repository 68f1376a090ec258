//! One FMU communication step through the C ABI (MODEL.md section 8 targets: <= 1 us with the limit
//! angles off, <= 20 us with them on): the cdylib loaded with dlopen, as an importer loads it, and
//! each iteration a new ship roll (a slow roll oscillation sampled every 1/3 s) set and stepped.
//! Figures are recorded in tests/records/BENCHMARKS.md ("FMU step through the C ABI").

#[path = "../common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use helideck::fmi::fmi2::types::fmi2OK;
use helideck::models::helideck::fmu::variables::{VARIABLES, VarType, vr};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let h = 1.0 / 3.0;
    for (name, limits) in [("limits_off", false), ("limits_on", true)] {
        let inst = common::instance(name);
        assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[limits]), fmi2OK);
        assert_eq!(inst.set_real(&[vr::WIND_SPEED, vr::WIND_DIRECTION], &[15.4, std::f64::consts::FRAC_PI_2]), fmi2OK);
        assert_eq!(inst.initialize(), fmi2OK);
        let mut k = 0u64;
        c.bench_function(&format!("fmu_step/{name}/set_roll+doStep"), |b| {
            b.iter(|| {
                let t = k as f64 * h;
                let roll = 0.2 * (0.1 * k as f64).sin();
                let s1 = inst.set_real(&[vr::SHIP_ROLL], &[roll]);
                let s2 = inst.do_step(black_box(t), h);
                k += 1;
                black_box((s1, s2))
            })
        });
    }
    // level deck, calm air (the limit search's cheapest case, MODEL.md section 8's aim for limits on)
    for (name, limits) in [("limits_off", false), ("limits_on", true)] {
        let inst = common::instance(name);
        assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[limits]), fmi2OK);
        assert_eq!(inst.initialize(), fmi2OK);
        let mut k = 0u64;
        c.bench_function(&format!("fmu_step/{name}/level_calm/set_roll+doStep"), |b| {
            b.iter(|| {
                let s1 = inst.set_real(&[vr::SHIP_ROLL], &[0.0]);
                let s2 = inst.do_step(black_box(k as f64 * h), h);
                k += 1;
                black_box((s1, s2))
            })
        });
    }
    // a whole master step: all 12 inputs set, one step, every Real output read
    let inst = common::instance("master");
    assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[false]), fmi2OK);
    assert_eq!(inst.initialize(), fmi2OK);
    let inputs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality == helideck::models::helideck::fmu::variables::Causality::Input)
        .map(|v| v.vr)
        .collect();
    let outputs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| {
            v.causality == helideck::models::helideck::fmu::variables::Causality::Output && v.ty == VarType::Real
        })
        .map(|v| v.vr)
        .collect();
    let mut values = vec![0.0; inputs.len()];
    let mut out = vec![0.0; outputs.len()];
    let mut k = 0u64;
    c.bench_function("fmu_step/limits_off/set_12_inputs+doStep+get_20_outputs", |b| {
        b.iter(|| {
            let t = k as f64 * h;
            values[0] = 0.2 * (0.1 * k as f64).sin();
            values[9] = 15.4;
            values[10] = std::f64::consts::FRAC_PI_2;
            let api = inst.api;
            let s = unsafe {
                (api.fmi2SetReal)(inst.c, inputs.as_ptr(), inputs.len(), values.as_ptr())
                    .max((api.fmi2DoStep)(inst.c, t, h, 1))
                    .max((api.fmi2GetReal)(inst.c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr()))
            };
            k += 1;
            black_box((s, out[0]))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
