//! Time-history benchmarks (MODEL.md section 8): one hour of ship motion at 3 Hz (10,801 samples) through
//! the model, limit angles off and on, sequential and chunked over the rayon pool; and generating that
//! hour of motion. The record is the `helideck simulate` embedded case run for an hour: sea state 5,
//! beam seas, frigate at 15 kt, seed 1, 20 kt relative wind from 60 deg (and the same motion in calm
//! air, `_calm`, where a solve needs no aerodynamic iteration). Figures are recorded in
//! tests/records/BENCHMARKS.md ("Time histories").

use criterion::{Criterion, criterion_group, criterion_main};
use helideck::analysis::simulate::{CHUNK_SAMPLES, Sample, run, run_parallel};
use helideck::models::helideck::{Aircraft, Config, StepSettings};
use helideck::models::shipmotion::{MotionGenerator, Seaway, ShipModel, Synthesis};
use std::hint::black_box;
use std::time::Duration;

const HOUR_S: f64 = 3600.0;
const STEP_S: f64 = 1.0 / 3.0;

fn hour_of_motion(wind_kt: f64) -> Vec<Sample> {
    let sea = Seaway::sea_state(5, 90f64.to_radians()).expect("sea state 5");
    let generator =
        MotionGenerator::new(&ShipModel::frigate(), &sea, &Synthesis { components: 256, seed: 1 }).expect("generator");
    generator
        .series(HOUR_S, STEP_S)
        .iter()
        .map(|m| {
            let mut deck = m.deck_state();
            deck.wind_speed_mps = wind_kt * helideck::units::MPS_PER_KT;
            deck.wind_direction_rad = 60f64.to_radians();
            Sample { time_s: m.time_s, deck }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    let on = StepSettings {
        config: cfg,
        differentiate_angles: false,
        limits: true,
        mode: helideck::models::helideck::Mode::QuasiSteady,
        edges: helideck::models::helideck::DeckEdges::FRIGATE,
    };
    let off = StepSettings { limits: false, ..on };
    let samples = hour_of_motion(20.0);
    let calm = hour_of_motion(0.0);
    let mut g = c.benchmark_group("hour_3hz");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(3));
    g.bench_function("generate_motion_256_components", |b| {
        let sea = Seaway::sea_state(5, 90f64.to_radians()).unwrap();
        let generator =
            MotionGenerator::new(&ShipModel::frigate(), &sea, &Synthesis { components: 256, seed: 1 }).unwrap();
        b.iter(|| black_box(generator.series(black_box(HOUR_S), STEP_S)))
    });
    g.bench_function("simulate_limits_off", |b| b.iter(|| run(&ac, &off, black_box(&samples), |_| {}).unwrap()));
    g.bench_function("simulate_limits_on", |b| b.iter(|| run(&ac, &on, black_box(&samples), |_| {}).unwrap()));
    g.bench_function("simulate_limits_off_calm", |b| b.iter(|| run(&ac, &off, black_box(&calm), |_| {}).unwrap()));
    g.bench_function("simulate_limits_on_calm", |b| b.iter(|| run(&ac, &on, black_box(&calm), |_| {}).unwrap()));
    g.bench_function("simulate_limits_on_parallel", |b| {
        b.iter(|| run_parallel(&ac, &on, black_box(&samples), CHUNK_SAMPLES, &|_| {}).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
