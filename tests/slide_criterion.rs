//! The per-tyre slide criterion (MODEL.md section 10, "Slide per tyre"): the limit-surface solver against an
//! independent brute-force search over rigid in-plane motions, and the FMU's `slide.criterion` parameter
//! through the real C ABI.

mod common;

use common::{Lcg, instance};
use helideck::fmi::fmi2::types::*;
use helideck::models::helideck::fmu::variables::vr;
use helideck::models::helideck::slide::{TyreHold, hold_factor};
use helideck::models::helideck::{Aircraft, Config, DeckState, SlideCriterion, limit_angles};
use nalgebra::{Vector2, Vector3};

/// The power of the load over the friction dissipated, for one rigid in-plane motion (twist) `d =
/// (vx, vy, omega)` of the helicopter: written from the definitions (patch velocity `v + omega z x p`, a
/// braked tyre dissipates `c |v_i|`, a locked one `c |v_i,y|`), not from the solver's code.
fn dissipation(tyres: &[TyreHold], d: Vector3<f64>) -> f64 {
    tyres
        .iter()
        .map(|t| {
            let v = Vector2::new(d.x - d.z * t.point_m.y, d.y + d.z * t.point_m.x);
            let v = Vector2::new(if t.holds_x { v.x } else { 0.0 }, if t.holds_y { v.y } else { 0.0 });
            t.capacity_n * v.norm()
        })
        .sum()
}

/// The least dissipation over load power among twist directions: a Fibonacci sphere of `n` directions,
/// then a compass search shrinking to 1e-10 around the best (independent of the solver's Newton iteration).
fn brute_force(tyres: &[TyreHold], f: Vector2<f64>, m: f64, len: f64) -> f64 {
    // twists with omega scaled by the layout length so that the sphere samples both parts alike
    let ratio = |u: Vector3<f64>| {
        let d = Vector3::new(u.x, u.y, u.z / len);
        let power = d.x * f.x + d.y * f.y + d.z * m;
        if power > 0.0 { dissipation(tyres, d) / power } else { f64::INFINITY }
    };
    let n = 40_000;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let mut best = (f64::INFINITY, Vector3::zeros());
    for i in 0..n {
        let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
        let r = (1.0 - z * z).sqrt();
        let u = Vector3::new(r * (golden * i as f64).cos(), r * (golden * i as f64).sin(), z);
        let q = ratio(u);
        if q < best.0 {
            best = (q, u);
        }
    }
    let mut step = 0.01;
    while step > 1e-10 {
        let mut improved = false;
        for axis in 0..3 {
            for sign in [-1.0, 1.0] {
                let mut u = best.1;
                u[axis] += sign * step;
                let q = ratio(u);
                if q < best.0 {
                    best = (q, u);
                    improved = true;
                }
            }
        }
        if !improved {
            step *= 0.5;
        }
    }
    best.0
}

#[test]
fn the_hold_factor_is_the_least_dissipation_over_every_rigid_motion_of_random_layouts() {
    let mut rng = Lcg(19);
    for case in 0..30 {
        let n = 3 + (rng.unit() * 6.0) as usize;
        let tyres: Vec<TyreHold> = (0..n)
            .map(|_| {
                let law = rng.unit();
                TyreHold {
                    point_m: Vector2::new(rng.range(-5.0, 5.0), rng.range(-2.0, 2.0)),
                    capacity_n: if rng.unit() < 0.1 { 0.0 } else { rng.range(100.0, 5000.0) },
                    holds_x: law < 0.6,
                    holds_y: law < 0.85,
                }
            })
            .collect();
        let f = Vector2::new(rng.range(-3000.0, 3000.0), rng.range(-3000.0, 3000.0));
        let m = rng.range(-5000.0, 5000.0);
        let s = hold_factor(&tyres, f, m);
        let len = tyres.iter().map(|t| t.point_m.norm()).fold(0.0, f64::max);
        let bf = brute_force(&tyres, f, m, len);
        let scale = tyres.iter().map(|t| t.capacity_n).sum::<f64>() / f.norm();
        if bf < 1e-6 * scale {
            // nothing holds the load in some direction (all castoring, or no capacity along it)
            assert!(s < 1e-6 * scale, "case {case}: {s} vs {bf}");
            continue;
        }
        assert!(s <= bf * (1.0 + 1e-9), "case {case}: the solver's {s} above a motion's ratio {bf}");
        assert!(s >= bf * (1.0 - 1e-6), "case {case}: the solver's {s} below the brute-force least ratio {bf}");
    }
}

#[test]
fn three_tyres_that_all_hold_sideways_under_a_side_load_match_the_lumped_criterion_within_a_percent() {
    // the SH-2F at heading 0 (braked mains, locked tail wheel, the load through the c.g.): the tyres' yaw
    // balance costs almost nothing, so the two criteria agree to within 0.3 deg
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    let tyres = Config { slide_criterion: Some(SlideCriterion::Tyres), ..cfg };
    let lumped = limit_angles(&ac, &cfg, &DeckState::default(), None).slide_roll_rad;
    let per_tyre = limit_angles(&ac, &tyres, &DeckState::default(), None).slide_roll_rad;
    assert!(per_tyre <= lumped + 1e-9, "the per-tyre verdict is never later: {per_tyre} vs {lumped}");
    assert!((lumped - per_tyre).to_degrees() < 0.3, "{} vs {} deg", per_tyre.to_degrees(), lumped.to_degrees());
}

#[test]
fn at_heading_90_the_sh2f_slides_when_its_mains_alone_no_longer_hold_the_fore_aft_load() {
    // the deck's roll is a fore-aft load on a helicopter turned 90 deg: its locked tail wheel rolls along it,
    // so the mains alone hold, W sin(phi) = eta mu (N_right + N_left)
    let ac = Aircraft::sh2f();
    let cfg = Config {
        heading_rad: 90f64.to_radians(),
        slide_criterion: Some(SlideCriterion::Tyres),
        ..Config::reference(ac.friction_efficiency)
    };
    let phi = limit_angles(&ac, &cfg, &DeckState::default(), None).slide_roll_rad;
    let out = helideck::models::helideck::assess(&ac, &cfg, &DeckState { roll_rad: phi, ..Default::default() });
    let mains = out.gear_forces()[0].z + out.gear_forces()[1].z;
    let eta_mu = cfg.friction_efficiency * cfg.friction;
    let along = ac.weight_n * phi.abs().sin();
    assert!((along - eta_mu * mains).abs() < 2e-4 * along, "{along} N vs the mains' {} N", eta_mu * mains);
    let lumped = limit_angles(&ac, &Config { slide_criterion: None, ..cfg }, &DeckState::default(), None);
    assert!(lumped.slide_roll_rad.abs() - phi.abs() > 5f64.to_radians(), "the lumped verdict is 5+ deg later");
}

#[test]
fn the_fmu_parameter_chooses_the_criterion_and_refuses_an_unknown_code_by_name() {
    let ac = Aircraft::sh2f();
    let heading = 60f64.to_radians();
    let base = Config { heading_rad: heading, ..Config::reference(ac.friction_efficiency) };
    for (code, criterion) in [(1, SlideCriterion::Lumped), (2, SlideCriterion::Tyres)] {
        let inst = instance("criterion");
        assert_eq!(inst.set_real(&[vr::AIRCRAFT_HEADING], &[heading]), fmi2OK);
        assert_eq!(inst.set_integer(&[vr::SLIDE_CRITERION], &[code]), fmi2OK, "{}", inst.last_message());
        assert_eq!(inst.initialize(), fmi2OK, "{}", inst.last_message());
        assert_eq!(inst.do_step(0.0, 0.1), fmi2OK, "{}", inst.last_message());
        let want = limit_angles(&ac, &Config { slide_criterion: Some(criterion), ..base }, &DeckState::default(), None);
        assert_eq!(inst.real(vr::LIMIT_SLIDE_ROLL).to_bits(), want.slide_roll_rad.to_bits(), "code {code}");
    }
    let inst = instance("criterion");
    assert_eq!(inst.set_integer(&[vr::SLIDE_CRITERION], &[3]), fmi2Error);
    let msg = inst.last_message();
    assert!(msg.contains("slide.criterion") && msg.contains('3'), "{msg}");
    assert_eq!(inst.integer(vr::SLIDE_CRITERION), 1, "the previous value is kept");
}
