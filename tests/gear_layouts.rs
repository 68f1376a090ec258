//! Any gear layout and securing (MODEL.md section 10, aircraft file schema 2): the closed form of a
//! symmetric nose-wheel tricycle, force and moment balance of every reported solution with lashing forces,
//! one-sided contact on four points (a wheel lifts without tipping, then the support is lost), lashings that
//! hold a helicopter the tyres alone would not, lashings going slack, and layouts the file must refuse.

mod common;

use helideck::models::helideck::{
    Aircraft, Config, Criterion, DeckState, Instant, RotorState, Side, SlideCriterion, Status, assess, limit_angles,
};
use nalgebra::Vector3;

const NH90: &str = include_str!("../src/models/helideck/data/nh90.toml");
const SH60B: &str = include_str!("../src/models/helideck/data/sh60b.toml");

/// The NH90 file with its `[[gear]]` and `[[lashing]]` blocks replaced.
fn schema2(gears: &str, lashings: &str) -> String {
    let start = NH90.find("[[gear]]").unwrap();
    let end = NH90.find("[friction]").unwrap();
    format!("{}{gears}\n{lashings}\n{}", &NH90[..start], &NH90[end..])
}

fn gear(name: &str, p: [f64; 3], k: [f64; 3], tyre: &str) -> String {
    format!(
        "[[gear]]\nname = \"{name}\"\nposition = {{ value = [{}, {}, {}], unit = \"m\", origin = \"test\" }}\n\
         stiffness = {{ value = [{}, {}, {}], unit = \"N/m\", origin = \"test\" }}\ntyre = \"{tyre}\"\n",
        p[0], p[1], p[2], k[0], k[1], k[2]
    )
}

fn load(text: &str) -> Aircraft {
    Aircraft::from_toml_str(text).unwrap_or_else(|e| panic!("{e}"))
}

/// A calm deck rolled by `phi`, everything else level.
fn rolled(phi: f64) -> DeckState {
    DeckState { roll_rad: phi, ..Default::default() }
}

// ---------------------------------------------------------------------------------------------------------
// Closed form (MODEL.md section 10: the tricycle counterpart of section 6's check)

/// Symmetric nose-wheel tricycle, near-rigid tyres: mains at (-b, -+t, -h) braked with kx = ky = 1e12,
/// nose at (a_n, 0, -h) castoring with kz_n = 2 kz b / a_n so that roll causes no pitch.
const TRI: (f64, f64, f64, f64, f64) = (4.0, 1.5, 1.6, 1.9, 2.0e5); // a_n, b, t, h, kz

fn tricycle() -> Aircraft {
    let (an, b, t, h, kz) = TRI;
    let kzn = 2.0 * kz * b / an;
    let gears = [
        gear("nose", [an, 0.0, -h], [0.0, 0.0, kzn], "castoring"),
        gear("right", [-b, -t, -h], [1e12, 1e12, kz], "braked"),
        gear("left", [-b, t, -h], [1e12, 1e12, kz], "braked"),
    ]
    .concat();
    load(&schema2(&gears, ""))
}

/// (nose, right, left) normal loads and helicopter roll of the closed form at roll phi.
fn tricycle_closed_form(ac: &Aircraft, phi: f64) -> ([f64; 3], f64) {
    let (an, b, t, h, kz) = TRI;
    let kzn = 2.0 * kz * b / an;
    let w = ac.weight_n;
    let n = w * phi.cos();
    let wb = an + b;
    let nose = n * b / wb;
    let uz = (w - n) / (2.0 * kz + kzn);
    let r_minus_l = (h + uz) * w * phi.sin() / (t - n * h / (2.0 * t * kz));
    let mains = n - nose;
    ([nose, 0.5 * (mains + r_minus_l), 0.5 * (mains - r_minus_l)], r_minus_l / (2.0 * t * kz))
}

#[test]
fn a_symmetric_nose_wheel_tricycle_matches_its_closed_form_to_1e_6() {
    let ac = tricycle();
    let cfg = Config::reference(ac.friction_efficiency);
    assert_eq!(ac.gear_names(), ["nose", "right", "left"]);
    // level deck: the lever rule
    let level = assess(&ac, &cfg, &rolled(0.0));
    let (an, b, ..) = TRI;
    assert!((level.gear_forces()[0].z / ac.weight_n - b / (an + b)).abs() < 1e-12);
    for deg in [3.0, 9.0, 15.0, 19.0] {
        let phi = f64::to_radians(deg);
        let out = assess(&ac, &cfg, &rolled(phi));
        let (want, roll) = tricycle_closed_form(&ac, phi);
        for (i, w) in want.iter().enumerate() {
            let got = out.gear_forces()[i].z;
            assert!((got - w).abs() < 1e-6 * ac.weight_n, "{deg} deg, gear {i}: {got} vs closed form {w}");
        }
        assert!((out.rotation_rad.x - roll).abs() < 1e-6 * roll.abs(), "helo roll {} vs {roll}", out.rotation_rad.x);
        assert!(out.rotation_rad.y.abs() < 1e-9, "no pitch from roll: {}", out.rotation_rad.y);
    }
    // lift-off where the uphill (left) main unloads: R - L = N a_n / wb, solved by bisection on the closed form
    let left = |phi: f64| tricycle_closed_form(&ac, phi).0[2];
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if left(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    let lim = Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Liftoff, Side::Starboard).unwrap();
    assert!((lim - lo).abs() < 1e-6 * lo, "lift-off {} deg vs closed form {} deg", lim.to_degrees(), lo.to_degrees());
    let past = assess(&ac, &cfg, &rolled(lo + 0.01));
    assert_eq!(past.liftoff_wheel, Some(2), "the uphill main lifts");
    assert_eq!(past.status, Status::Tipping, "three contacts: lift-off is tipping");
    // lumped criterion: slide at tan(phi) = eta mu
    let lumped = Config { slide_criterion: Some(SlideCriterion::Lumped), ..cfg };
    let slide =
        Instant::new(&ac, &lumped, &DeckState::default()).first_root(Criterion::Slide, Side::Starboard).unwrap();
    let want = (cfg.friction_efficiency * cfg.friction).atan();
    assert!((slide - want).abs() < 1e-6 * want, "slide {} vs {}", slide.to_degrees(), want.to_degrees());
    // per-tyre criterion (schema 2's default): the castoring nose holds nothing, so the mains carry the side
    // load W sin(phi) and, 1 + b behind the c.g., its yaw moment by opposite fore-aft forces +-k F,
    // k = b / (2 t); the most side force they hold is the F with
    // F = sqrt(c_R^2 - (k F)^2) + sqrt(c_L^2 - (k F)^2), c = eta mu N, or k F = c_L if that comes first
    assert_eq!(ac.slide_criterion_in(&cfg), SlideCriterion::Tyres);
    let eta_mu = cfg.friction_efficiency * cfg.friction;
    let k = b / (2.0 * TRI.2);
    let held = |phi: f64| {
        let [_, r, l] = tricycle_closed_form(&ac, phi).0;
        let (cr, cl) = (eta_mu * r.max(0.0), eta_mu * l.max(0.0));
        let g = |f: f64| (cr * cr - k * k * f * f).max(0.0).sqrt() + (cl * cl - k * k * f * f).max(0.0).sqrt() - f;
        let (mut lo, mut hi) = (0.0, cr.min(cl) / k);
        if g(hi) >= 0.0 {
            return hi;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g(mid) > 0.0 { lo = mid } else { hi = mid }
        }
        lo
    };
    for deg in [3.0, 6.0, 9.0, 12.0] {
        let phi = f64::to_radians(deg);
        let out = assess(&ac, &cfg, &rolled(phi));
        let want = 1.0 - ac.weight_n * phi.sin() / held(phi);
        assert!(
            (out.margins.slide - want).abs() < 1e-6,
            "{deg} deg: tyre margin {} vs closed form {want}",
            out.margins.slide
        );
    }
    let (mut lo, mut hi) = (0.0, want);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if held(mid) > ac.weight_n * mid.sin() { lo = mid } else { hi = mid }
    }
    let slide = Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Slide, Side::Starboard).unwrap();
    assert!((slide - lo).abs() < 2e-4 * lo, "tyre slide {} vs closed form {} deg", slide.to_degrees(), lo.to_degrees());
    assert!(
        slide < 0.75 * want,
        "the castoring nose costs a quarter of the lumped slide roll or more: {}",
        slide.to_degrees()
    );
}

// ---------------------------------------------------------------------------------------------------------
// Balance of every reported solution

/// Residual force and moment (about the level-deck c.g.) of the reported contact and lashing forces with
/// the applied load, as fractions of W and W m.
fn residual(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Option<(f64, f64, Status)> {
    let out = assess(ac, cfg, deck);
    if matches!(out.status, Status::Tipping | Status::Airborne) {
        return None;
    }
    let p = Instant::new(ac, cfg, deck);
    // the solution whose forces are reported: one-sided contact's when a point is off, else the bilateral one
    let eq = out.one_sided.as_ref().unwrap_or(&out.equilibrium);
    let mut f = eq.load_n;
    let mut m = eq.moment_nm + out.displacement_m.cross(&eq.load_n);
    for (g, fi) in p.gears().as_slice().iter().zip(out.gear_forces()) {
        f += fi;
        m += g.point_m.cross(fi);
    }
    for (l, t) in p.lashings().as_slice().iter().zip(out.lashing_tensions()) {
        f += *t * l.direction;
        m += l.point_m.cross(&(*t * l.direction));
    }
    Some((f.norm() / ac.weight_n, m.norm() / ac.weight_n, out.status))
}

#[test]
fn every_reported_solution_balances_its_loads_with_lashings_included() {
    let aircraft = [Aircraft::sh2f(), load(SH60B), load(NH90), four_point()];
    let mut rng = common::Lcg(7);
    let mut next = move || rng.unit();
    let mut checked = 0;
    for ac in &aircraft {
        for lashed in [false, true] {
            for _ in 0..150 {
                let cfg = Config {
                    lashed: lashed && !ac.lashings.is_empty(),
                    friction: 0.2 + 0.6 * next(),
                    heading_rad: 0.6 * (next() - 0.5),
                    rotor: [RotorState::Turning, RotorState::Stopped, RotorState::Folded][(next() * 3.0) as usize % 3],
                    ..Config::reference(ac.friction_efficiency)
                };
                let deck = DeckState {
                    roll_rad: 0.8 * (next() - 0.5),
                    pitch_rad: 0.2 * (next() - 0.5),
                    roll_accel_radps2: 0.4 * (next() - 0.5),
                    accel_deck_mps2: Vector3::new(next() - 0.5, 2.0 * (next() - 0.5), 2.0 * (next() - 0.5)),
                    wind_speed_mps: 20.0 * next(),
                    wind_direction_rad: 6.0 * next(),
                    ..Default::default()
                };
                if let Some((fr, mr, _)) = residual(ac, &cfg, &deck) {
                    assert!(
                        fr < 1e-9 && mr < 1e-9,
                        "{}: lashed {lashed}: residual force {fr} W, moment {mr} W m at {deck:?} {cfg:?}",
                        ac.name
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 600, "only {checked} supported solutions checked");
}

// ---------------------------------------------------------------------------------------------------------
// One-sided contact on four points

/// A four-wheel layout (skid-like rectangle, 4 m by 2 m), c.g. 0.8 m ahead of its centre: the lightly
/// loaded uphill rear wheel lifts first and the c.g. stays inside the triangle of the other three, whose long
/// side runs from the front uphill wheel to the rear downhill one.
fn four_point() -> Aircraft {
    let h = 1.6;
    let gears = [
        gear("front_right", [1.2, -1.0, -h], [6e5, 6e5, 2.0e5], "braked"),
        gear("front_left", [1.2, 1.0, -h], [6e5, 6e5, 2.0e5], "braked"),
        gear("rear_right", [-2.8, -1.0, -h], [6e5, 6e5, 2.0e5], "braked"),
        gear("rear_left", [-2.8, 1.0, -h], [6e5, 6e5, 2.0e5], "braked"),
    ]
    .concat();
    load(&schema2(&gears, ""))
}

#[test]
fn four_points_lose_a_wheel_without_tipping_and_tip_when_the_support_is_lost() {
    let ac = four_point();
    let cfg = Config { friction: 1.5, ..Config::reference(ac.friction_efficiency) };
    let lift = limit_angles(&ac, &cfg, &DeckState::default(), None).liftoff_roll_rad;
    assert!(lift > 0.0 && lift < 0.9, "a wheel lifts at {} deg", lift.to_degrees());
    let just_past = assess(&ac, &cfg, &rolled(lift + 0.005));
    assert!(just_past.liftoff_active, "a point is off");
    let lifted = just_past.liftoff_wheel.unwrap();
    assert_eq!(ac.gear_name(lifted), "rear_left", "the lightly loaded uphill wheel lifts first");
    assert_eq!(just_past.gear_forces()[lifted], Vector3::zeros(), "the lifted point carries nothing");
    assert_ne!(just_past.status, Status::Tipping, "three points still hold the c.g.: no tipping yet");
    let (fr, mr, _) = residual(&ac, &cfg, &rolled(lift + 0.005)).unwrap();
    assert!(fr < 1e-9 && mr < 1e-9, "the three-point solution balances: {fr}, {mr}");
    assert!(just_past.gear_forces().iter().all(|f| f.z >= 0.0));
    // roll on: the support is lost at a larger roll, and that is tipping
    let mut phi = lift + 0.005;
    while assess(&ac, &cfg, &rolled(phi)).status != Status::Tipping {
        phi += 0.002;
        assert!(phi < 1.2, "never tipped");
    }
    assert!(
        phi > lift + 0.02,
        "tipping {} deg well after the first lift-off {} deg",
        phi.to_degrees(),
        lift.to_degrees()
    );
}

// ---------------------------------------------------------------------------------------------------------
// Lashings

#[test]
fn a_lashed_helicopter_holds_where_the_unlashed_one_slides_and_its_tensions_balance_the_load() {
    for ac in [Aircraft::sh2f(), load(SH60B), load(NH90)] {
        let free = Config::reference(ac.friction_efficiency);
        let lashed = Config { lashed: true, ..free };
        let slide_free =
            Instant::new(&ac, &free, &DeckState::default()).first_root(Criterion::Slide, Side::Starboard).unwrap();
        let phi = slide_free + 0.1;
        let f = assess(&ac, &free, &rolled(phi));
        let l = assess(&ac, &lashed, &rolled(phi));
        assert!(f.slide_active, "{}: unlashed slides at {} deg", ac.name, phi.to_degrees());
        assert!(!l.slide_active && l.status == Status::Secure, "{}: lashed holds: {:?}", ac.name, l.status);
        assert!(l.securing_margin > 0.0 && l.securing_margin < 1.0, "{}: {}", ac.name, l.securing_margin);
        let (fr, mr, _) = residual(&ac, &lashed, &rolled(phi)).unwrap();
        assert!(fr < 1e-9 && mr < 1e-9, "{}: tensions balance the load: {fr} {mr}", ac.name);
        // the lashings carry what the tyres cannot: their in-plane pull exceeds the load's excess over the
        // tyres' lumped capacity
        let p = Instant::new(&ac, &lashed, &rolled(phi));
        let pull: Vector3<f64> =
            p.lashings().as_slice().iter().zip(l.lashing_tensions()).map(|(x, t)| *t * x.direction).sum();
        let load = l.equilibrium.load_n;
        assert!(pull.y * load.y < 0.0, "{}: the chains pull against the downhill load", ac.name);
        let lim = limit_angles(&ac, &lashed, &DeckState::default(), None);
        assert!(
            lim.slide_roll_rad.abs() > slide_free + 0.1,
            "{}: lashed slide limit {} deg",
            ac.name,
            lim.slide_roll_rad.to_degrees()
        );
    }
}

#[test]
fn the_uphill_lashings_take_the_load_and_the_downhill_ones_go_slack() {
    let ac = Aircraft::sh2f();
    let cfg = Config { lashed: true, ..Config::reference(ac.friction_efficiency) };
    let phi = f64::to_radians(12.0);
    let out = assess(&ac, &cfg, &rolled(phi));
    let p = Instant::new(&ac, &cfg, &rolled(phi));
    let eq = &out.equilibrium;
    for (j, l) in ac.lashings.iter().enumerate() {
        let t = out.lashing_tensions()[j];
        let would_be = p.lashings().as_slice()[j].tension(&eq.displacement_m, &eq.rotation_rad);
        if l.deck_point_m.y > 0.0 {
            // port (uphill) chains hold the helicopter from sliding and rolling to starboard
            assert!(t > 1.5 * l.pretension_n, "{}: {t} N", l.name);
        } else {
            assert_eq!(t, 0.0, "{}: slack", l.name);
            assert!(would_be < 0.0, "{}: taken out because its tension would be {would_be} N", l.name);
        }
    }
    assert_eq!(eq.active_lashing.count_ones(), 2);
    // level deck: the lashed static state, every chain at its pretension, the gear carrying the weight and
    // the chains' downward pull
    let level = assess(&ac, &cfg, &rolled(0.0));
    for (t, l) in level.lashing_tensions().iter().zip(&ac.lashings) {
        assert!((t - l.pretension_n).abs() < 1e-6 * l.pretension_n, "{}: {t} N", l.name);
    }
    let pull: f64 = Instant::new(&ac, &cfg, &rolled(0.0))
        .lashings()
        .as_slice()
        .iter()
        .map(|l| -l.pretension_n * l.direction.z)
        .sum();
    let n: f64 = level.gear_forces().iter().map(|f| f.z).sum();
    assert!(
        (n - ac.weight_n - pull).abs() < 1e-6 * ac.weight_n,
        "gear carries W + pull: {n} vs {}",
        ac.weight_n + pull
    );
}

// ---------------------------------------------------------------------------------------------------------
// Refused layouts

fn refused(text: &str, field: &str) {
    match Aircraft::from_toml_str(text) {
        Ok(_) => panic!("accepted a layout that should be refused for {field}"),
        Err(e) => assert!(e.field.starts_with(field), "refused for `{}` ({}), expected `{field}`", e.field, e.message),
    }
}

#[test]
fn impossible_layouts_are_refused_naming_the_field() {
    let k = [4e5, 4e5, 2e5];
    let two = [gear("a", [2.0, 0.0, -1.5], k, "braked"), gear("b", [-1.0, 1.0, -1.5], k, "braked")].concat();
    refused(&schema2(&two, ""), "gear");
    let line = [
        gear("a", [2.0, 0.0, -1.5], k, "braked"),
        gear("b", [0.0, 0.0, -1.5], k, "braked"),
        gear("c", [-2.0, 0.0, -1.5], k, "braked"),
    ]
    .concat();
    refused(&schema2(&line, ""), "gear");
    let outside = [
        gear("a", [3.0, 0.0, -1.5], k, "braked"),
        gear("b", [1.0, -1.0, -1.5], k, "braked"),
        gear("c", [1.0, 1.0, -1.5], k, "braked"),
    ]
    .concat();
    refused(&schema2(&outside, ""), "gear");
    let good = [
        gear("a", [3.0, 0.0, -1.5], k, "castoring"),
        gear("b", [-1.0, -1.0, -1.5], k, "braked"),
        gear("c", [-1.0, 1.0, -1.5], k, "braked"),
    ]
    .concat();
    assert!(Aircraft::from_toml_str(&schema2(&good, "")).is_ok());
    refused(&schema2(&good.replace("\"c\"", "\"b\""), ""), "gear[2].name");
    refused(&schema2(&good.replace("castoring", "swivel"), ""), "gear[0].tyre");
    refused(&schema2(&good.replace("[-1, 1, -1.5]", "[-1, 1, -1.2]"), ""), "gear[2].position");
    refused(&schema2(&good.replace("\"braked\"", "\"castoring\""), ""), "gear");
    let zero = "[[lashing]]\nname = \"z\"\naircraft_point = { value = [0.0, 0.0, -1.5], unit = \"m\", origin = \"t\" }\n\
                deck_point = { value = [0.0, 0.0, 0.0], unit = \"m\", origin = \"t\" }\n\
                stiffness = { value = 1e6, unit = \"N/m\", origin = \"t\" }\npretension = { value = 500.0, unit = \"N\", origin = \"t\" }\n\
                breaking_load = { value = 4e4, unit = \"N\", origin = \"t\" }\n";
    refused(&schema2(&good, zero), "lashing[0]");
    refused(
        &schema2(
            &good,
            &zero.replace("value = 4e4", "value = 400.0").replace("value = [0.0, 0.0, 0.0]", "value = [1.0, 1.0, 0.0]"),
        ),
        "lashing[0].breaking_load",
    );
    // a weight beyond the gear's stability limit
    let soft = good.replace("200000", "2000");
    refused(&schema2(&soft, ""), "mass.weight");
}
