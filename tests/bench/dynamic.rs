//! The dynamic mode's cost (issue 11 aims: one communication step of 1/3 s at or under 30 us, at least
//! 10,000x real time; one hour of sea state 6 at 3 Hz under 0.5 s). Figures are recorded in
//! tests/records/BENCHMARKS.md ("Dynamic mode").
//!
//! - `dynamic/fmu_step_1_3s/...`: one fmi2DoStep of 1/3 s through the C ABI (the cdylib loaded with dlopen,
//!   as an importer loads it) on a sea-state-6 record at 3 Hz, a new deck state set before each step, limit
//!   angles off and on; internal step 0.002 s (167 internal steps).
//! - `dynamic/model_hour_ss6`: one hour of sea state 6 at 3 Hz (10,800 communication steps) through the
//!   model's stepping core, limit angles off: what `helideck simulate --mode dynamic` spends.
//! - `dynamic/10min_ss6_wet/{plain,early_return}`: ten minutes of it on a wet deck (friction 0.3: it slides on
//!   and off), through the plant: every step run to its end, or ended at each located event (FMI 3.0
//!   earlyReturnAllowed) and continued to the 1/3-s grid point.

#[path = "../common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use helideck::fmi::fmi2::types::fmi2OK;
use helideck::models::helideck::dynamic::{EarlyReturn, Plant};
use helideck::models::helideck::fmu::variables::vr;
use helideck::models::helideck::{Aircraft, Config, DeckEdges, DynamicParams, Mode, StepSettings, Stepper};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let h = 1.0 / 3.0;
    let record = common::beam_sea_record(6, 3600.0, 1.0 / 3.0);
    let inputs = common::DECK_INPUTS;
    for (name, limits) in [("limits_off", false), ("limits_on", true)] {
        let inst = common::instance(name);
        assert_eq!(inst.set_integer(&[vr::MODEL_MODE], &[2]), fmi2OK);
        assert_eq!(inst.set_boolean(&[vr::OUTPUT_LIMITS], &[limits]), fmi2OK);
        assert_eq!(inst.set_real(&[vr::WIND_SPEED, vr::WIND_DIRECTION], &[10.3, 1.0]), fmi2OK);
        // a deck 1 km wide: criterion runs this for many simulated hours, and a helicopter that slid off a
        // frigate's deck would freeze (status 5) and measure nothing
        let edges = [vr::DECK_EDGE_FORWARD, vr::DECK_EDGE_AFT, vr::DECK_EDGE_PORT, vr::DECK_EDGE_STARBOARD];
        assert_eq!(inst.set_real(&edges, &[500.0; 4]), fmi2OK);
        assert_eq!(inst.initialize(), fmi2OK);
        let mut k = 0usize;
        c.bench_function(&format!("dynamic/fmu_step_1_3s/{name}/set_deck+doStep"), |b| {
            b.iter(|| {
                let d = &record[k % record.len()];
                let v = common::deck_values(d);
                let s1 = inst.set_real(&inputs, &v);
                let s2 = inst.do_step(black_box(k as f64 * h), h);
                k += 1;
                black_box((s1, s2))
            })
        });
    }
    let ac = Aircraft::sh2f();
    let settings = StepSettings {
        config: Config::reference(ac.friction_efficiency),
        differentiate_angles: false,
        limits: false,
        mode: Mode::Dynamic(DynamicParams::default()),
        edges: helideck::models::helideck::DeckEdges::FRIGATE,
    };
    let mut group = c.benchmark_group("dynamic");
    group.sample_size(10);
    group.bench_function("model_hour_ss6", |b| {
        b.iter(|| {
            let mut s = Stepper::new(ac.clone());
            let mut last = 0.0;
            for d in &record {
                last = s.step(&settings, d, h).expect("step").dynamic.expect("dynamic").slide_distance_m;
            }
            black_box(last)
        })
    });
    // Event location (src/models/helideck/dynamic/events.rs): ten minutes of sea state 6 at 3 Hz on a wet
    // deck (friction 0.3: the helicopter slides on and off; a deck 1 km wide, so it never slides off and
    // freezes), each step plain, and ended at every event as an FMI 3.0 step with earlyReturnAllowed is (the
    // master then steps on to its grid point).
    let record = &record[..1800];
    let wide = DeckEdges { forward_m: 500.0, aft_m: 500.0, port_m: 500.0, starboard_m: 500.0 };
    let wet = Config { friction: 0.3, ..Config::reference(ac.friction_efficiency) };
    let step_s = DynamicParams::default().step_s;
    let run = |early: bool| {
        let mut st = Plant::new(&ac, &wet, &record[0]).start(&ac, &wet, &record[0], &DynamicParams::default());
        let mut returns = 0u32;
        for (k, d) in record.iter().enumerate() {
            let plant = Plant::new(&ac, &wet, d).with_edges(wide);
            let (t_end, mut t) = ((k + 1) as f64 * h, k as f64 * h);
            while t < t_end - 1e-12 {
                let e = plant
                    .advance_until(&mut st, t_end - t, step_s, |tau| (t + tau) - t, &mut EarlyReturn(early))
                    .expect("step");
                returns += u32::from(e.tau_s < t_end - t);
                t = if e.tau_s < t_end - t { t + e.tau_s } else { t_end };
            }
        }
        assert!(!st.off_deck && !st.tipped, "the run must keep moving to measure");
        (st.slide_m.norm(), returns)
    };
    // The same ten minutes through the FMI 3.0 C ABI (the cdylib loaded with dlopen): a new deck state and
    // one fmi3DoStep to each 1/3-s grid point, with earlyReturnAllowed off and on (then continued from
    // lastSuccessfulTime to the grid point after each early return).
    let lib3 = common::fmu3::Library::load(&common::library_path()).expect("the FMI 3.0 binary");
    let path = format!("{}/", common::resources_dir().display());
    for early in [false, true] {
        let o = common::fmu3::Options { logging_on: false, early_return_allowed: early, ..Default::default() };
        let inst = common::fmu3::Instance::new(&lib3, "bench", helideck::models::helideck::fmu::GUID, Some(&path), o)
            .expect("instance");
        assert_eq!(inst.set_int32(&[vr::MODEL_MODE], &[2]), 0);
        assert_eq!(inst.set_float64(&[vr::DECK_FRICTION], &[0.3]), 0);
        // a deck 1 km wide, as the plant runs above: the helicopter never slides off it and freezes
        let edges = [vr::DECK_EDGE_FORWARD, vr::DECK_EDGE_AFT, vr::DECK_EDGE_PORT, vr::DECK_EDGE_STARBOARD];
        assert_eq!(inst.set_float64(&edges, &[500.0; 4]), 0);
        assert_eq!(inst.initialize(), 0);
        let mut t = 0.0;
        let mut k = 0usize;
        let name = if early { "fmi3_10min_ss6_wet/early_return" } else { "fmi3_10min_ss6_wet/plain" };
        group.bench_function(name, |b| {
            b.iter(|| {
                // one communication interval of 1/3 s (two calls or more when it returns early)
                let end = (k + 1) as f64 * h;
                let v = common::deck_values(&record[k % record.len()]);
                while t < end - 1e-12 {
                    assert_eq!(inst.set_float64(&inputs, &v), 0);
                    let s = inst.do_step(t, end - t);
                    t = if s.early_return { s.last_successful_time } else { end };
                }
                k += 1;
                black_box(t)
            })
        });
    }
    let (slid, returns) = run(true);
    eprintln!("10 min of sea state 6 on a wet deck: {returns} early returns, {slid:.3} m slid");
    for early in [false, true] {
        let name = if early { "10min_ss6_wet/early_return" } else { "10min_ss6_wet/plain" };
        group.bench_function(name, |b| b.iter(|| black_box(run(early))));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
