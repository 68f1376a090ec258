//! Profiling aid for the limit search (not a benchmark): `limit_angles` in a loop at one condition, for
//! callgrind's instruction counts, which are repeatable under load.
//!
//! `cargo build --release --example limits_profile && valgrind --tool=callgrind
//! target/release/examples/limits_profile calm 2000` (cases: `calm`, level deck in calm air; `wind`, 30 kt
//! port beam, rotor turning, the deck rolling as in tests/bench/fmu_step.rs; `nh90-tyres` and `nh90-lumped`,
//! the shipped NH90 on a level calm deck under each slide criterion).

use helideck::models::helideck::{Aircraft, Config, DeckState, NH90_TOML, SlideCriterion, limit_angles};
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map_or("calm", |s| s.as_str());
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let (ac, criterion) = match case {
        "nh90-tyres" => (Aircraft::from_toml_str(NH90_TOML).expect("NH90"), Some(SlideCriterion::Tyres)),
        "nh90-lumped" => (Aircraft::from_toml_str(NH90_TOML).expect("NH90"), Some(SlideCriterion::Lumped)),
        _ => (Aircraft::sh2f(), None),
    };
    let cfg = Config { slide_criterion: criterion, ..Config::reference(ac.friction_efficiency) };
    let mut seed = None;
    let (mut solves, mut fallbacks, mut sum) = (0u64, 0u64, 0.0);
    for k in 0..n {
        let deck = match case {
            "wind" => DeckState {
                roll_rad: 0.2 * (0.1 * k as f64).sin(),
                wind_speed_mps: 15.4,
                wind_direction_rad: std::f64::consts::FRAC_PI_2,
                ..Default::default()
            },
            _ => DeckState::default(),
        };
        let l = limit_angles(&ac, &cfg, black_box(&deck), seed.as_ref());
        seed = Some(l.seed);
        solves += u64::from(l.solves);
        fallbacks += u64::from(l.fallbacks);
        sum += l.slide_roll_rad + l.liftoff_roll_rad;
    }
    println!(
        "{case}: {n} calls, {:.2} solves and {:.3} fallbacks per call (checksum {sum:e})",
        solves as f64 / n as f64,
        fallbacks as f64 / n as f64
    );
}
