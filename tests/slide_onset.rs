//! The quasi-steady slide verdict against the motion it predicts (issue 19; MODEL.md sections 9 and 10):
//! for every shipped aircraft and three other layouts (a castoring-nose tricycle, a four-wheel file with
//! castoring noses, two skids), on slow ramps in roll at headings 0, 45 and 90 deg and in pitch, the deck
//! angle at which the per-tyre criterion's margin first reaches zero and the dynamic mode's first gross
//! slide lie within 0.5 deg of each other. The SH-2F's lumped criterion (its default, the reference
//! analysis's) is compared on the same ramps: equal at heading 0, later than the motion elsewhere.
//! `cargo test --release --test slide_onset -- --nocapture` prints the table of tests/records/SLIDE.md.

mod common;

use common::layouts::{four_wheel_text, load, skids_text, tricycle_text};
use common::{Ramp, RampAxis, dynamic_first_gross_slide};
use helideck::models::helideck::{Aircraft, Config, NH90_TOML, SH60B_TOML, SlideCriterion, assess};

/// The ramp rate, 0.05 deg/s: slow against the gear's modes (the helicopter follows the deck
/// quasi-statically to within a few hundredths of a degree).
const RATE_RADPS: f64 = 0.05 * std::f64::consts::PI / 180.0;
/// The agreement between the two modes, deg.
const AGREE_DEG: f64 = 0.5;

/// The deck angle on `ramp` at which the quasi-steady slide margin first reaches zero (a scan every
/// 0.05 deg, then bisection to 1e-6 deg), or `None` when a wheel lifts first or nothing slides by 45 deg.
fn quasi_steady_onset(ac: &Aircraft, cfg: &Config, ramp: Ramp) -> Option<f64> {
    let sign = ramp.rate_radps.signum();
    let at = |a: f64| {
        let mut m = assess(ac, cfg, &ramp.deck(sign * a));
        // lashed: a chain past its breaking load ends the holding as a slide does
        m.margins.slide = m.margins.slide.min(m.securing_margin);
        m
    };
    let step = 0.05f64.to_radians();
    let mut lo = 0.0;
    loop {
        let hi = lo + step;
        if hi > 45f64.to_radians() {
            return None;
        }
        let m = at(hi);
        if m.liftoff_active && !m.slide_active {
            return None;
        }
        if m.margins.slide <= 0.0 {
            let (mut a, mut b) = (lo, hi);
            while b - a > 1e-6f64.to_radians() {
                let mid = 0.5 * (a + b);
                if at(mid).margins.slide > 0.0 { a = mid } else { b = mid }
            }
            return Some(sign * b);
        }
        lo = hi;
    }
}

struct Case {
    name: &'static str,
    ac: Aircraft,
}

fn cases() -> Vec<Case> {
    vec![
        Case { name: "SH-2F", ac: Aircraft::sh2f() },
        Case { name: "SH-60B", ac: load(SH60B_TOML) },
        Case { name: "NH90", ac: load(NH90_TOML) },
        Case { name: "tricycle (castoring nose)", ac: load(&tricycle_text()) },
        Case { name: "four-wheel (castoring noses)", ac: load(&four_wheel_text("castoring")) },
        Case { name: "skids (six braked points)", ac: load(&skids_text()) },
    ]
}

/// The ramps: roll at headings 0, 45, 90 deg and pitch (bow down) at heading 0.
fn ramps() -> [(&'static str, f64, Ramp); 4] {
    let roll = Ramp { axis: RampAxis::Roll, rate_radps: RATE_RADPS };
    let pitch = Ramp { axis: RampAxis::Pitch, rate_radps: RATE_RADPS };
    [
        ("roll, heading 0", 0.0, roll),
        ("roll, heading 45", 45.0, roll),
        ("roll, heading 90", 90.0, roll),
        ("pitch", 0.0, pitch),
    ]
}

fn compare(case: &Case, criterion: SlideCriterion) -> Vec<(String, Option<f64>, Option<f64>)> {
    ramps()
        .iter()
        .map(|(what, heading_deg, ramp)| {
            let cfg = Config {
                heading_rad: heading_deg.to_radians(),
                slide_criterion: Some(criterion),
                ..Config::reference(case.ac.friction_efficiency)
            };
            let qs = quasi_steady_onset(&case.ac, &cfg, *ramp).map(f64::to_degrees);
            let dynamic = dynamic_first_gross_slide(&case.ac, &cfg, *ramp).map(f64::to_degrees);
            println!(
                "| {} | {what} | {} | {} | {} |",
                case.name,
                qs.map_or("-".into(), |v| format!("{v:.2}")),
                dynamic.map_or("-".into(), |v| format!("{v:.2}")),
                match (qs, dynamic) {
                    (Some(q), Some(d)) => format!("{:+.2}", d - q),
                    _ => "-".into(),
                }
            );
            (format!("{}, {what}", case.name), qs, dynamic)
        })
        .collect()
}

#[test]
fn the_per_tyre_verdict_and_the_motion_agree_within_half_a_degree_for_every_layout_and_ramp() {
    println!("| aircraft | ramp | quasi-steady onset, deg | dynamic first gross slide, deg | difference |");
    println!("|---|---|---|---|---|");
    for case in cases() {
        for (what, qs, dynamic) in compare(&case, SlideCriterion::Tyres) {
            let (Some(q), Some(d)) = (qs, dynamic) else {
                panic!("{what}: both modes must slide on the ramp (quasi-steady {qs:?}, dynamic {dynamic:?})")
            };
            assert!((d - q).abs() <= AGREE_DEG, "{what}: quasi-steady {q:.3} deg, dynamic {d:.3} deg");
        }
    }
}

#[test]
fn the_sh2f_lumped_verdict_is_the_motions_at_heading_0_and_later_where_its_tail_wheel_rolls() {
    let case = Case { name: "SH-2F, lumped", ac: Aircraft::sh2f() };
    let rows = compare(&case, SlideCriterion::Lumped);
    let diff = |i: usize| rows[i].2.unwrap() - rows[i].1.unwrap();
    assert!(diff(0).abs() <= AGREE_DEG, "{}: {}", rows[0].0, diff(0));
    for i in [2, 3] {
        // heading 90 (roll is fore-aft) and the pitch ramp: the locked tail wheel rolls, the mains alone hold
        assert!(diff(i) < -AGREE_DEG, "{}: the lumped verdict must be later than the motion: {}", rows[i].0, diff(i));
    }
}

#[test]
fn lashed_the_per_tyre_verdict_on_the_tyres_share_is_never_later_than_the_motion() {
    // taut chains and tyres share the in-plane load indeterminately: judging the spring solution's share of
    // the tyres per tyre is conservative, since tyres that start to slip may hand load to the chains. The NH90
    // moves where the verdict says; the SH-60B's tyres hold 12 deg longer, to the chains' break (recorded in
    // tests/records/SLIDE.md: a known conservatism, MODEL.md section 10)
    for (name, text) in [("SH-60B lashed", SH60B_TOML), ("NH90 lashed", NH90_TOML)] {
        let case = Case { name, ac: load(text) };
        let cfg = Config { lashed: true, ..Config::reference(case.ac.friction_efficiency) };
        let ramp = Ramp { axis: RampAxis::Roll, rate_radps: RATE_RADPS };
        let qs = quasi_steady_onset(&case.ac, &cfg, ramp).map(f64::to_degrees);
        let dynamic = dynamic_first_gross_slide(&case.ac, &cfg, ramp).map(f64::to_degrees);
        println!("| {name} | roll, heading 0 | {qs:?} | {dynamic:?} |");
        let (Some(q), Some(d)) = (qs, dynamic) else { panic!("{name}: quasi-steady {qs:?}, dynamic {dynamic:?}") };
        assert!(q <= d + AGREE_DEG, "{name}: quasi-steady {q:.3} deg later than the motion's {d:.3} deg");
        if name.starts_with("NH90") {
            assert!((d - q).abs() <= AGREE_DEG, "{name}: quasi-steady {q:.3} deg, dynamic {d:.3} deg");
        }
    }
}
