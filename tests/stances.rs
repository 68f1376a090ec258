//! Every stance checked (MODEL.md section 10, "One-sided contact"; issue 19): four or more contact points
//! swept to 45 deg of ship roll both ways, calm and in a beam wind, with the stance left after each lift-off
//! tested like the full one. Layouts: a symmetric four-wheel file with castoring noses (one braked main left
//! after the uphill main lifts: no stiffness in yaw), the same with braked noses, and two skids as six
//! braked points.

mod common;

use common::helideck;
use common::layouts::{H_M, four_wheel_nh90_text, four_wheel_text, load, skids_text};
use helideck::models::helideck::equilibrium::{Blocks, MAX_STANCE_ROTATION_RAD};
use helideck::models::helideck::{Aircraft, Config, Criterion, DeckState, Instant, Side, Status, assess, limit_angles};

/// 30 kt in m/s (1 kt = 1852 m / 3600 s).
const BEAM_WIND_MPS: f64 = 30.0 * 1852.0 / 3600.0;

fn layouts() -> [(&'static str, Aircraft); 4] {
    [
        ("four-wheel, castoring noses", load(&four_wheel_text("castoring"))),
        ("four-wheel, braked noses", load(&four_wheel_text("braked"))),
        ("four-wheel, NH90 stiffnesses", load(&four_wheel_nh90_text())),
        ("skids", load(&skids_text())),
    ]
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The rolls (0.1-deg steps from 0 to 45 deg on `side`, sign +1 starboard down) and the assessment at each.
fn sweep(ac: &Aircraft, cfg: &Config, wind_mps: f64, sign: f64) -> Vec<(f64, helideck::models::helideck::Assessment)> {
    (0..=450)
        .map(|i| {
            let roll = sign * f64::to_radians(i as f64 * 0.1);
            // the beam wind from port: it pushes to starboard, with the roll on one side, against it on the other
            let deck = DeckState {
                roll_rad: roll,
                wind_speed_mps: wind_mps,
                wind_direction_rad: f64::to_radians(90.0),
                ..Default::default()
            };
            (roll, assess(ac, cfg, &deck))
        })
        .collect()
}

#[test]
fn swept_to_45_deg_every_stance_holds_its_loads_or_is_reported_tipping_for_good() {
    for (name, ac) in layouts() {
        let cfg = Config { friction: 0.9, ..Config::reference(ac.friction_efficiency) };
        let w = ac.weight_n;
        for wind in [0.0, BEAM_WIND_MPS] {
            for sign in [1.0, -1.0] {
                let mut tipped_at: Option<f64> = None;
                for (roll, out) in sweep(&ac, &cfg, wind, sign) {
                    let at = format!("{name}, wind {wind:.1} m/s, ship roll {:.1} deg", roll.to_degrees());
                    let forces: Vec<f64> = out.gear_forces().iter().flat_map(|f| f.iter().copied()).collect();
                    let r = &out.rotation_rad;
                    assert!(finite(&forces), "{at}: forces {forces:?}");
                    assert!(finite(r.as_slice()) && finite(out.displacement_m.as_slice()), "{at}: {r:?}");
                    assert!(finite(&[out.margins.slide, out.margins.liftoff, out.securing_margin]), "{at}");
                    let normals: Vec<f64> = out.gear_forces().iter().map(|f| f.z).collect();
                    assert!(normals.iter().all(|n| *n >= 0.0 && *n <= 1.5 * w), "{at}: normal loads {normals:?} N");
                    assert!(
                        r.amax() <= f64::to_radians(30.0),
                        "{at}: helicopter rotation on its gear {:?} deg",
                        r.map(f64::to_degrees)
                    );
                    if out.status == Status::Tipping {
                        let first = *tipped_at.get_or_insert(roll);
                        assert!(out.liftoff_active && out.liftoff_wheel.is_some(), "{at}: tipping names a wheel");
                        // the last supported roll lies in the 0.1-deg step before the first tipping one
                        let onset = out.onset_roll_rad.unwrap_or(f64::NAN);
                        let step = f64::to_radians(0.1);
                        assert!(
                            onset.abs() <= first.abs() && onset.abs() > first.abs() - step - 1e-9,
                            "{at}: last supported at {} deg, tipping from {} deg",
                            onset.to_degrees(),
                            first.to_degrees()
                        );
                    } else {
                        assert!(tipped_at.is_none(), "{at}: {:?} after tipping from {tipped_at:?}", out.status);
                        // a supported solution carries the load pressing on the deck
                        let sum: f64 = normals.iter().sum();
                        let pressing = out.one_sided.as_ref().unwrap_or(&out.equilibrium).load_n.z.abs();
                        assert!((sum - pressing).abs() <= 0.01 * pressing, "{at}: sum {sum} vs pressing {pressing}");
                    }
                }
                let tipped_at = tipped_at.unwrap_or_else(|| panic!("{name}, wind {wind}, side {sign}: never tipped"));
                // the stance is lost no later than the rigid tip-over of the widest stance (the load line
                // through the c.g. reaching the downhill edge: tan(phi) = y_edge / h), and not before the first
                // point lifts in the bilateral solution
                let edge = if name == "skids" { 1.2 } else { 1.5 };
                assert!(tipped_at.abs() < (edge / H_M).atan(), "{name}: tipping from {} deg", tipped_at.to_degrees());
                let deck =
                    DeckState { wind_speed_mps: wind, wind_direction_rad: f64::to_radians(90.0), ..Default::default() };
                let side = if sign > 0.0 { Side::Starboard } else { Side::Port };
                let lift = Instant::new(&ac, &cfg, &deck).first_root(Criterion::Liftoff, side).unwrap();
                assert!(
                    tipped_at.abs() >= lift.abs() - 1e-9,
                    "{name}: tipping from {} deg, before the first lift-off {} deg",
                    tipped_at.to_degrees(),
                    lift.to_degrees()
                );
            }
        }
    }
}

/// With the noses castoring only the mains hold in the deck plane: once the uphill main lifts, the braked
/// main left is the one point that holds, the stance has no stiffness in yaw about it, and the helicopter
/// tips from the first lift-off on. Braked noses keep three holding points: then the stance is lost where
/// its `K + G(F)` stops being definite (the side load's coupling of fore-aft shift and yaw, MODEL.md
/// section 4's `G`), within a degree of the lift-off for this file.
#[test]
fn the_castoring_four_wheel_tips_at_its_first_lift_off_and_reports_the_last_supported_solution() {
    for nose in ["castoring", "braked"] {
        let ac = load(&four_wheel_text(nose));
        let cfg = Config { friction: 0.9, ..Config::reference(ac.friction_efficiency) };
        let lift =
            Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Liftoff, Side::Starboard).unwrap();
        let rolled = |phi: f64| assess(&ac, &cfg, &DeckState { roll_rad: phi, ..Default::default() });
        let before = rolled(lift - 1e-4);
        assert!(!before.liftoff_active && before.status != Status::Tipping, "{nose}: {:?}", before.status);
        let past = rolled(lift + 0.02);
        assert_eq!(ac.gear_name(past.liftoff_wheel.unwrap()), "main_l", "{nose}: the uphill main lifts");
        if nose == "castoring" {
            assert_eq!(rolled(lift + 1e-4).status, Status::Tipping, "castoring: tipping from the first lift-off");
            // the stance left: one braked point and two castoring ones, not definite
            let p = Instant::new(&ac, &cfg, &DeckState { roll_rad: lift, ..Default::default() });
            let b = Blocks::new(p.gears(), 0b0111, p.lashings(), 0);
            assert!(!b.holds(p.gears(), p.lashings(), &p.inertial_load().0), "castoring: the three-point stance holds");
        }
        assert_eq!(past.status, Status::Tipping, "{nose}: {} deg past lift-off", 0.02f64.to_degrees());
        // the last supported solution: reported at a roll at or before the present one, past the lift-off, its
        // loads those of the stance just before it was lost (the lifted main carries none)
        let onset = past.onset_roll_rad.unwrap();
        assert!(onset >= lift - 1e-6 && onset < lift + 0.02, "{nose}: last supported at {} deg", onset.to_degrees());
        let sum: f64 = past.gear_forces().iter().map(|f| f.z).sum();
        let pressing = ac.weight_n * onset.cos();
        assert!((sum - pressing).abs() < 1e-6 * pressing, "{nose}: {sum} N vs W cos(onset) {pressing} N");
        assert!(past.gear_forces()[3].z.abs() < 1e-6 * ac.weight_n, "{nose}: main_l {:?}", past.gear_forces()[3]);
        // the same solution however far the roll goes on
        let far = rolled(f64::to_radians(44.0));
        assert!((far.rotation_rad - past.rotation_rad).amax() < 1e-9, "{nose}: {:?}", far.rotation_rad);
        assert!(past.rotation_rad.amax() <= MAX_STANCE_ROTATION_RAD);
    }
}

/// Two braked mains and a castoring nose are a definite stance: with the NH90 file's stiffnesses the uphill
/// nose lifts first and the helicopter stands on the other three until the uphill main lifts too (two points
/// left, on one line: tipping).
#[test]
fn a_castoring_nose_off_leaves_a_stance_on_two_braked_mains_that_holds() {
    let ac = load(&four_wheel_nh90_text());
    let cfg = Config { friction: 1.5, ..Config::reference(ac.friction_efficiency) };
    let lift = Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Liftoff, Side::Starboard).unwrap();
    let rolled = |phi: f64| assess(&ac, &cfg, &DeckState { roll_rad: phi, ..Default::default() });
    let past = rolled(lift + 0.01);
    assert_eq!(ac.gear_name(past.liftoff_wheel.unwrap()), "nose_l", "the uphill nose lifts first");
    assert_ne!(past.status, Status::Tipping, "three points, two of them braked, hold");
    let one_sided = past.one_sided.unwrap();
    assert_eq!(one_sided.active_gear, 0b1101, "nose_r and both mains carry the helicopter");
    let p = Instant::new(&ac, &cfg, &DeckState { roll_rad: lift + 0.01, ..Default::default() });
    let b = Blocks::new(p.gears(), 0b1101, p.lashings(), 0);
    assert!(b.holds(p.gears(), p.lashings(), &one_sided.load_n));
    // roll on: the uphill main lifts as well and the stance is lost for good
    let mut phi = lift + 0.01;
    while rolled(phi).status != Status::Tipping {
        phi += f64::to_radians(0.1);
        assert!(phi < f64::to_radians(45.0), "never tipped");
    }
    assert!(phi > lift + 0.02, "tipping {} deg, lift-off {} deg", phi.to_degrees(), lift.to_degrees());
}

/// The limit angles of the four-or-more-point layouts are finite and agree with the sweep: the lift-off
/// limit where the sweep first shows a point off, the slide limit where it first shows `slide.active`.
#[test]
fn limit_angles_are_finite_and_agree_with_the_sweep() {
    for (name, ac) in layouts() {
        let cfg = Config { friction: 0.9, ..Config::reference(ac.friction_efficiency) };
        for wind in [0.0, BEAM_WIND_MPS] {
            let deck =
                DeckState { wind_speed_mps: wind, wind_direction_rad: f64::to_radians(90.0), ..Default::default() };
            let lim = limit_angles(&ac, &cfg, &deck, None);
            assert!(lim.slide_roll_rad.is_finite() && lim.liftoff_roll_rad.is_finite(), "{name}: {lim:?}");
            let sign = lim.liftoff_roll_rad.signum();
            let rows = sweep(&ac, &cfg, wind, sign);
            let first = |f: &dyn Fn(&helideck::models::helideck::Assessment) -> bool| {
                rows.iter().find(|(_, a)| f(a)).map(|(r, _)| *r).unwrap_or(f64::NAN)
            };
            let step = f64::to_radians(0.1);
            for (what, limit, seen) in [
                ("lift-off", lim.liftoff_roll_rad, first(&|a| a.liftoff_active)),
                ("slide", lim.slide_roll_rad, first(&|a| a.slide_active)),
            ] {
                if limit.signum() != sign || limit.abs() > f64::to_radians(45.0) {
                    continue;
                }
                assert!(
                    seen.abs() >= limit.abs() - 1e-9 && seen.abs() < limit.abs() + step + 1e-9,
                    "{name}, wind {wind:.1}: {what} limit {} deg, first seen in the sweep at {} deg",
                    limit.to_degrees(),
                    seen.to_degrees()
                );
            }
        }
    }
}

/// The command line on the four-wheel file: every helicopter roll `thresholds` prints is finite and within
/// 30 deg, at the friction 0.9 and at 1.5 (where the slide lies past the loss of the stance).
#[test]
fn thresholds_on_the_four_wheel_file_print_finite_helicopter_rolls() {
    let dir = common::scratch_dir("stances", "thresholds");
    for nose in ["castoring", "braked"] {
        let file = dir.join(format!("four_wheel_{nose}.toml"));
        std::fs::write(&file, four_wheel_text(nose)).unwrap();
        for friction in ["0.9", "1.5"] {
            let args = ["thresholds", "--aircraft", file.to_str().unwrap(), "--friction", friction, "--side", "both"];
            let out = helideck(&[&args[..], &["--json"]].concat());
            assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            let mut rolls = 0;
            for (event, row) in v.as_object().unwrap() {
                if let Some(r) = row.get("helo_roll_deg") {
                    let r = r.as_f64().unwrap_or(f64::NAN);
                    assert!(r.is_finite() && r.abs() <= 30.0, "{nose}, friction {friction}, {event}: {r} deg");
                    rolls += 1;
                }
            }
            assert!(rolls >= 2, "{nose}, friction {friction}: {v}");
            // the table prints the same rows
            let table = helideck(&args);
            assert!(table.status.success());
            let text = String::from_utf8(table.stdout).unwrap();
            let rows = |l: &&str| (l.starts_with("slide") || l.starts_with("lift-off")) && !l.contains("none within");
            for line in text.lines().filter(rows) {
                let cells: Vec<f64> = line.split_whitespace().filter_map(|c| c.parse().ok()).collect();
                assert!(cells.len() >= 2 && cells[1].abs() <= 30.0, "{nose}, friction {friction}: {line}");
            }
        }
    }
}
