//! Envelope benchmark (MODEL.md section 8): 36 directions x 13 speeds (0-60 kt), slide and lift-off on
//! both sides at every point (four first-root searches), parallel over the machine's cores as
//! `helideck envelope` runs it. Figures are recorded in tests/records/BENCHMARKS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use helideck::analysis::envelope::{Grid, envelope, point};
use helideck::models::helideck::{Aircraft, Config, DeckState};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    let deck = DeckState::default();
    let grid = Grid { directions: 36, speeds: 13, max_speed_mps: 60.0 / 1.9438444924406046 };
    let mut g = c.benchmark_group("envelope");
    g.sample_size(20);
    g.bench_function("36x13_both_limits_both_sides", |b| {
        b.iter(|| envelope(black_box(&ac), black_box(&cfg), black_box(&deck), black_box(&grid), &|| {}))
    });
    g.finish();
    c.bench_function("envelope_point/90deg_40kt", |b| {
        b.iter(|| {
            point(black_box(&ac), black_box(&cfg), black_box(&deck), 90f64.to_radians(), 40.0 / 1.9438444924406046)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
