//! Model benchmarks (MODEL.md section 8): one quasi-steady solve, one full limit search (unseeded and
//! seeded). Figures are recorded in tests/records/BENCHMARKS.md with the command that produced them.

use criterion::{Criterion, criterion_group, criterion_main};
use helideck::models::helideck::{Aircraft, Config, DeckState, SlideCriterion, assess, limit_angles, solve};
use nalgebra::Vector3;
use std::hint::black_box;

fn conditions() -> (Aircraft, Config, [(&'static str, DeckState); 2]) {
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    let calm = DeckState { roll_rad: 10f64.to_radians(), ..Default::default() };
    let windy = DeckState {
        roll_rad: 12f64.to_radians(),
        pitch_rad: 2f64.to_radians(),
        roll_rate_radps: 0.05,
        accel_deck_mps2: Vector3::new(0.1, 0.8, -0.5),
        wind_speed_mps: 40.0 / 1.9438444924406046,
        wind_direction_rad: 90f64.to_radians(),
        ..Default::default()
    };
    (ac, cfg, [("calm", calm), ("40kt", windy)])
}

fn bench(c: &mut Criterion) {
    let (ac, cfg, cases) = conditions();
    for (name, deck) in cases {
        c.bench_function(&format!("solve/{name}"), |b| {
            b.iter(|| solve(black_box(&ac), black_box(&cfg), black_box(&deck)))
        });
        c.bench_function(&format!("assess/{name}"), |b| {
            b.iter(|| assess(black_box(&ac), black_box(&cfg), black_box(&deck)))
        });
        c.bench_function(&format!("limits_unseeded/{name}"), |b| {
            b.iter(|| limit_angles(black_box(&ac), black_box(&cfg), black_box(&deck), None))
        });
        let seed = limit_angles(&ac, &cfg, &deck, None).seed;
        c.bench_function(&format!("limits_seeded/{name}"), |b| {
            b.iter(|| limit_angles(black_box(&ac), black_box(&cfg), black_box(&deck), Some(black_box(&seed))))
        });
    }
}

/// The slide criteria side by side on the NH90 (castoring nose): the per-tyre margin's limit-surface solve
/// and its grid-searched limit angle against the lumped criterion in the same run (the baseline).
fn criteria(c: &mut Criterion) {
    let ac = Aircraft::from_toml_str(helideck::models::helideck::NH90_TOML).expect("the shipped NH90 file");
    let deck = DeckState { roll_rad: 6f64.to_radians(), ..Default::default() };
    for criterion in [SlideCriterion::Lumped, SlideCriterion::Tyres] {
        let cfg = Config { slide_criterion: Some(criterion), ..Config::reference(ac.friction_efficiency) };
        let name = criterion.name();
        c.bench_function(&format!("nh90_assess/{name}"), |b| {
            b.iter(|| assess(black_box(&ac), black_box(&cfg), black_box(&deck)))
        });
        let seed = limit_angles(&ac, &cfg, &deck, None).seed;
        c.bench_function(&format!("nh90_limits_seeded/{name}"), |b| {
            b.iter(|| limit_angles(black_box(&ac), black_box(&cfg), black_box(&deck), Some(black_box(&seed))))
        });
    }
}

criterion_group!(benches, bench, criteria);
criterion_main!(benches);
