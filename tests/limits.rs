//! The limit-angle search (MODEL.md section 5): the fast path against the grid search it replaces, the tie
//! rule under mirroring, the fallback, history independence.

use helideck::models::helideck::{
    Aircraft, Config, Criterion, DeckState, Instant, RotorState, SEARCH_BOUND_RAD, Side, assess, limit_angles,
};
use nalgebra::Vector3;

const KT: f64 = 1.0 / 1.9438444924406046;
const CELL: f64 = 0.01 * std::f64::consts::PI / 180.0;

/// A small deterministic generator (xorshift64*), so that every run draws the same conditions.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// Random conditions with every input that the limit angles depend on in play, within what a ship deck
/// sees (wind to 60 kt, deck accelerations to about 0.2 g, thrust to half the weight).
fn random_condition(rng: &mut Rng, ac: &Aircraft) -> (Config, DeckState) {
    let base = Config::reference(ac.friction_efficiency);
    let rotor = [RotorState::Turning, RotorState::Stopped, RotorState::Folded][(rng.unit() * 3.0) as usize % 3];
    let calm = rng.unit() < 0.3;
    let cfg = Config {
        friction: rng.range(0.15, 1.0),
        heading_rad: if rng.unit() < 0.5 { 0.0 } else { rng.range(-3.2, 3.2) },
        rotor,
        blade_azimuth_rad: rng.range(-3.2, 3.2),
        tail_wheel_locked: rng.unit() < 0.7,
        spot_m: Vector3::new(rng.range(-5.0, 5.0), rng.range(-3.0, 3.0), rng.range(-1.0, 1.0)),
        ..base
    };
    let deck = DeckState {
        roll_rad: rng.range(-0.3, 0.3),
        pitch_rad: rng.range(-0.08, 0.08),
        roll_rate_radps: rng.range(-0.2, 0.2),
        pitch_rate_radps: rng.range(-0.1, 0.1),
        roll_accel_radps2: rng.range(-0.3, 0.3),
        pitch_accel_radps2: rng.range(-0.15, 0.15),
        accel_deck_mps2: Vector3::new(rng.range(-1.0, 1.0), rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)),
        wind_speed_mps: if calm { 0.0 } else { rng.range(0.0, 60.0) * KT },
        wind_direction_rad: rng.range(-3.2, 3.2),
        rotor_thrust_n: if rotor == RotorState::Turning && rng.unit() < 0.3 {
            rng.range(0.0, 0.5) * ac.weight_n
        } else {
            0.0
        },
    };
    (cfg, deck)
}

/// The mirror image of a condition about the ship's centreline: every lateral quantity negated.
fn mirrored(cfg: &Config, deck: &DeckState) -> (Config, DeckState) {
    let c = Config {
        heading_rad: -cfg.heading_rad,
        blade_azimuth_rad: -cfg.blade_azimuth_rad,
        spot_m: Vector3::new(cfg.spot_m.x, -cfg.spot_m.y, cfg.spot_m.z),
        ..*cfg
    };
    let a = deck.accel_deck_mps2;
    let d = DeckState {
        roll_rad: -deck.roll_rad,
        roll_rate_radps: -deck.roll_rate_radps,
        roll_accel_radps2: -deck.roll_accel_radps2,
        accel_deck_mps2: Vector3::new(a.x, -a.y, a.z),
        wind_direction_rad: -deck.wind_direction_rad,
        ..*deck
    };
    (c, d)
}

fn flag(ac: &Aircraft, cfg: &Config, deck: &DeckState, c: Criterion, roll: f64) -> bool {
    let out = assess(ac, cfg, &DeckState { roll_rad: roll, ..*deck });
    match c {
        Criterion::Slide => out.slide_active,
        Criterion::Liftoff => out.liftoff_active,
    }
}

/// The first roll on one side whose flag (`assess`'s `slide_active` / `liftoff_active`) is set: a 0.25-deg
/// sweep outward, then 60 bisections of the first flagged step. Independent of the search code.
fn bisected_root(ac: &Aircraft, cfg: &Config, deck: &DeckState, c: Criterion, sign: f64) -> Option<f64> {
    if flag(ac, cfg, deck, c, 0.0) {
        return Some(0.0);
    }
    let step = 0.25f64.to_radians();
    let n = (SEARCH_BOUND_RAD / step).round() as usize;
    let k = (1..=n).find(|&k| flag(ac, cfg, deck, c, sign * k as f64 * step))?;
    let (mut lo, mut hi) = ((k - 1) as f64 * step, k as f64 * step);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if flag(ac, cfg, deck, c, sign * mid) { hi = mid } else { lo = mid }
    }
    Some(sign * 0.5 * (lo + hi))
}

#[test]
fn first_roots_on_each_side_match_a_bisection_of_the_flags_to_1e_6_deg() {
    let ac = Aircraft::sh2f();
    let mut rng = Rng(0x2545F4914F6CDD1D);
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for _ in 0..150 {
        let (cfg, deck) = random_condition(&mut rng, &ac);
        for (side, sign) in [(Side::Starboard, 1.0), (Side::Port, -1.0)] {
            let got = Instant::new(&ac, &cfg, &deck).first_roots(side);
            for (c, got) in [(Criterion::Slide, got[0]), (Criterion::Liftoff, got[1])] {
                let want = bisected_root(&ac, &cfg, &deck, c, sign);
                match (got, want) {
                    (Some(g), Some(w)) => {
                        worst = worst.max((g - w).abs());
                        compared += 1;
                        assert!(
                            (g - w).abs() < 1e-6f64.to_radians(),
                            "{c:?} {side:?}: search {} deg, bisection {} deg ({cfg:?}, {deck:?})",
                            g.to_degrees(),
                            w.to_degrees()
                        );
                    }
                    (None, None) => {}
                    // a root within a sweep step of 60 deg may be found by one and not the other
                    (g, w) => assert!(
                        g.or(w).is_some_and(|r| r.abs() > SEARCH_BOUND_RAD - 0.25f64.to_radians()),
                        "{c:?} {side:?}: search {g:?}, bisection {w:?} ({cfg:?}, {deck:?})"
                    ),
                }
            }
        }
    }
    println!("{compared} roots compared, worst difference {:.2e} deg", worst.to_degrees());
    assert!(compared > 300, "too few roots in the sample: {compared}");
}

#[test]
fn fast_search_agrees_with_the_grid_search_over_3000_random_conditions() {
    let ac = Aircraft::sh2f();
    let mut rng = Rng(0x9E3779B97F4A7C15);
    let (mut fallbacks, mut worst) = (0u32, 0.0f64);
    let n = 3000;
    for _ in 0..n {
        let (cfg, deck) = random_condition(&mut rng, &ac);
        let fast = limit_angles(&ac, &cfg, &deck, None);
        let grid = Instant::new(&ac, &cfg, &deck).limits_by_grid();
        fallbacks += fast.fallbacks as u32;
        for (f, g) in [(fast.slide_roll_rad, grid.slide_roll_rad), (fast.liftoff_roll_rad, grid.liftoff_roll_rad)] {
            // the grid interpolates inside a 0.005-deg half cell: a few 1e-6 deg
            if (f - g).abs() > 1e-5f64.to_radians() {
                // only where the two sides are a tie-band width apart may the two pick different sides
                assert!(
                    f * g < 0.0 && (f.abs() - g.abs()).abs() < CELL + 1e-5f64.to_radians(),
                    "fast {} deg, grid {} deg ({cfg:?}, {deck:?})",
                    f.to_degrees(),
                    g.to_degrees()
                );
            } else {
                worst = worst.max((f - g).abs());
            }
        }
    }
    println!("fast vs grid: worst {:.2e} deg; {fallbacks} of {} criterion-sides fell back", worst.to_degrees(), 4 * n);
    assert!(fallbacks < 4 * n / 20, "the fast path should answer nearly everywhere: {fallbacks} fallbacks");
}

#[test]
fn mirrored_conditions_give_negated_limits_except_in_the_tie_band() {
    let ac = Aircraft::sh2f();
    let mut rng = Rng(0xD1B54A32D192ED03);
    let tol = 1e-9;
    let mut ties = 0;
    for _ in 0..3000 {
        let (cfg, deck) = random_condition(&mut rng, &ac);
        let (mcfg, mdeck) = mirrored(&cfg, &deck);
        let l = limit_angles(&ac, &cfg, &deck, None);
        let m = limit_angles(&ac, &mcfg, &mdeck, None);
        let stbd = Instant::new(&ac, &cfg, &deck).first_roots(Side::Starboard);
        let port = Instant::new(&ac, &cfg, &deck).first_roots(Side::Port);
        for (i, (a, b)) in
            [(l.slide_roll_rad, m.slide_roll_rad), (l.liftoff_roll_rad, m.liftoff_roll_rad)].into_iter().enumerate()
        {
            let (p, q) = (stbd[i], port[i]);
            // the exact tie rule: port only when smaller by more than 0.01 deg
            if let (Some(p), Some(q)) = (p, q) {
                let want = if q.abs() < p.abs() - CELL { q } else { p };
                assert_eq!(a, want, "criterion {i}: starboard {p}, port {q}, limit {a}");
                if (p.abs() - q.abs()).abs() <= CELL - tol {
                    ties += 1;
                    assert!(a >= 0.0 && b >= 0.0, "tie within 0.01 deg goes to +: {a} and mirrored {b}");
                    continue;
                }
                if (p.abs() - q.abs()).abs() < CELL + tol {
                    continue; // on the tie band's edge to round-off
                }
            }
            assert!((a + b).abs() < tol, "criterion {i}: {} deg, mirrored {} deg", a.to_degrees(), b.to_degrees());
        }
    }
    println!("{ties} criteria in the tie band");
}

#[test]
fn the_answer_is_the_same_bits_from_any_thread_and_any_seed() {
    let ac = Aircraft::sh2f();
    let mut rng = Rng(0x853C49E6748FEA9B);
    let conditions: Vec<_> = (0..200).map(|_| random_condition(&mut rng, &ac)).collect();
    let here: Vec<_> = conditions.iter().map(|(c, d)| limit_angles(&ac, c, d, None)).collect();
    let there: Vec<_> = std::thread::scope(|s| {
        s.spawn(|| {
            // seeded by the previous condition's cells, as an FMU instance stepping through them would be
            let mut seed = None;
            conditions
                .iter()
                .map(|(c, d)| {
                    let l = limit_angles(&ac, c, d, seed.as_ref());
                    seed = Some(l.seed);
                    l
                })
                .collect()
        })
        .join()
        .unwrap()
    });
    for (a, b) in here.iter().zip(&there) {
        assert_eq!(a.slide_roll_rad.to_bits(), b.slide_roll_rad.to_bits());
        assert_eq!(a.liftoff_roll_rad.to_bits(), b.liftoff_roll_rad.to_bits());
    }
}

#[test]
fn the_fallback_answers_where_the_fast_path_cannot_certify_and_agrees_with_the_grid() {
    // strong wind, thrust or a large offset from the motion point bend the margins away from the model fitted
    // at 0 and +-20 deg; where the fast root then lies too far from the model's, the grid search answers
    let ac = Aircraft::sh2f();
    let mut rng = Rng(0x9E3779B97F4A7C15);
    let mut seen = 0;
    for _ in 0..3000 {
        let (cfg, deck) = random_condition(&mut rng, &ac);
        let fast = limit_angles(&ac, &cfg, &deck, None);
        if fast.fallbacks == 0 {
            continue;
        }
        seen += 1;
        let grid = Instant::new(&ac, &cfg, &deck).limits_by_grid();
        for (f, g) in [(fast.slide_roll_rad, grid.slide_roll_rad), (fast.liftoff_roll_rad, grid.liftoff_roll_rad)] {
            assert!(
                (f - g).abs() < 1e-5f64.to_radians() || (f * g < 0.0 && (f.abs() - g.abs()).abs() < CELL + 1e-7),
                "fast {} deg, grid {} deg ({cfg:?}, {deck:?})",
                f.to_degrees(),
                g.to_degrees()
            );
        }
    }
    println!("{seen} of 3000 conditions used the fallback");
    assert!(seen > 0, "the sample must exercise the fallback");
}

#[test]
fn the_calm_closed_form_slide_root_is_atan_eta_mu_on_a_level_pitch_to_1e_12() {
    // calm, no deck motion, level pitch: F = W (0, -sin phi, -cos phi) in deck axes, so the slide starts at
    // tan phi = eta mu on either side, at any heading and spot
    let ac = Aircraft::sh2f();
    for (mu, heading) in [(0.15, 0.0), (0.3, 0.7), (0.5, 0.0), (0.7, -2.0), (1.0, 3.1), (1.6, 0.0)] {
        let cfg = Config {
            friction: mu,
            heading_rad: heading,
            spot_m: Vector3::new(-3.0, 1.5, 0.5),
            ..Config::reference(ac.friction_efficiency)
        };
        let deck = DeckState { roll_rad: 0.3, ..Default::default() };
        let want = (ac.friction_efficiency * mu).atan();
        let stbd = Instant::new(&ac, &cfg, &deck).first_roots(Side::Starboard)[0].unwrap();
        let port = Instant::new(&ac, &cfg, &deck).first_roots(Side::Port)[0].unwrap();
        assert!((stbd - want).abs() < 1e-12, "mu {mu}: {stbd} rad, atan(eta mu) {want} rad");
        assert!((port + want).abs() < 1e-12, "mu {mu}: {port} rad, -atan(eta mu) {} rad", -want);
    }
}

#[test]
fn a_level_calm_step_costs_five_solves_and_no_fallback() {
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    let l = limit_angles(&ac, &cfg, &DeckState::default(), None);
    assert_eq!(l.fallbacks, 0);
    assert!(l.solves <= 5, "{} solves", l.solves);
    // the same answer as the grid (the tie rule puts both on the starboard side)
    let g = Instant::new(&ac, &cfg, &DeckState::default()).limits_by_grid();
    assert!((l.slide_roll_rad - g.slide_roll_rad).abs() < 1e-5f64.to_radians());
    assert!((l.liftoff_roll_rad - g.liftoff_roll_rad).abs() < 1e-5f64.to_radians());
}

#[test]
fn fast_search_agrees_with_the_grid_for_the_other_aircraft_free_and_lashed() {
    let aircraft = [
        ("sh60b", Aircraft::from_toml_str(helideck::models::helideck::SH60B_TOML).unwrap()),
        ("nh90", Aircraft::from_toml_str(helideck::models::helideck::NH90_TOML).unwrap()),
        ("sh2f", Aircraft::sh2f()),
    ];
    let mut rng = Rng(0xA0761D6478BD642F);
    for (name, ac) in &aircraft {
        // fallbacks of the free and the lashed configurations (lashed ones always use the grid)
        let (mut fallbacks, mut worst, mut n) = ([0u32; 2], 0.0f64, [0u32; 2]);
        for i in 0..400 {
            let (cfg, deck) = random_condition(&mut rng, ac);
            let cfg = Config { lashed: i % 2 == 1 && !ac.lashings.is_empty(), ..cfg };
            let fast = limit_angles(ac, &cfg, &deck, None);
            let grid = Instant::new(ac, &cfg, &deck).limits_by_grid();
            fallbacks[usize::from(cfg.lashed)] += fast.fallbacks as u32;
            n[usize::from(cfg.lashed)] += 1;
            for (f, g) in [(fast.slide_roll_rad, grid.slide_roll_rad), (fast.liftoff_roll_rad, grid.liftoff_roll_rad)] {
                if (f - g).abs() > 1e-5f64.to_radians() {
                    assert!(
                        f * g < 0.0 && (f.abs() - g.abs()).abs() < CELL + 1e-5f64.to_radians(),
                        "{name}: fast {} deg, grid {} deg ({cfg:?}, {deck:?})",
                        f.to_degrees(),
                        g.to_degrees()
                    );
                } else {
                    worst = worst.max((f - g).abs());
                }
            }
        }
        println!(
            "{name}: fast vs grid worst {:.2e} deg; criterion-sides fallen back: free {} of {}, lashed {} of {}",
            worst.to_degrees(),
            fallbacks[0],
            4 * n[0],
            fallbacks[1],
            4 * n[1]
        );
        assert!(fallbacks[0] < n[0] / 5, "{name}: the fast path should answer nearly every free configuration");
    }
}
