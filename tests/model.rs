//! Physics checks of the model room (issue 2): closed form, balance, symmetry, limit search, aerodynamic
//! sets, tail-wheel modes, data-file validation.

use helideck::models::helideck::{
    Aircraft, Config, Criterion, DeckState, FoldedEstimate, Instant, RotorState, Side, Status, StripEstimate, Wheel,
    assess, limit_angles, solve,
};
use nalgebra::Vector3;
use proptest::prelude::*;

const KT: f64 = 1.0 / 1.9438444924406046;

fn sh2f() -> (Aircraft, Config) {
    let ac = Aircraft::sh2f();
    let cfg = Config::reference(ac.friction_efficiency);
    (ac, cfg)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// MODEL.md section 6's near-rigid aircraft for the closed-form check.
fn closed_form_aircraft() -> Aircraft {
    let mut ac = Aircraft::sh2f();
    let tw = ac.three_wheel_mut().unwrap();
    let kz = tw.main_stiffness_npm.z;
    tw.main_stiffness_npm = Vector3::new(1e12, 1e12, kz);
    tw.tail_stiffness_npm = Vector3::new(0.0, 1e12, 2.0 * kz * tw.main_ahead_m / tw.tail_behind_m());
    ac
}

#[test]
fn closed_form_check_of_model_md_section_6_to_1e_6() {
    let ac = closed_form_aircraft();
    let cfg = Config::reference(ac.friction_efficiency);
    let tw = ac.three_wheel().unwrap();
    let (w, a, wb, t, h) = (ac.weight_n, tw.main_ahead_m, tw.wheelbase_m, tw.half_track_m, tw.cg_height_m);
    let kz = tw.main_stiffness_npm.z;
    let kzt = tw.tail_stiffness_npm.z;
    for deg in [2.0, 7.5, 15.0, 22.0, 28.0] {
        let phi = f64::to_radians(deg);
        let out = solve(&ac, &cfg, &DeckState { roll_rad: phi, ..Default::default() });
        let n = w * phi.cos();
        let tail = n * a / wb;
        let uz = (w - n) / (2.0 * kz + kzt);
        let r_minus_l = (h + uz) * w * phi.sin() / (t - n * h / (2.0 * t * kz));
        let roll = r_minus_l / (2.0 * t * kz);
        let f = out.gear_force_n;
        println!(
            "{deg} deg: tail {} / {tail}, R-L {} / {r_minus_l}, roll {} / {roll}",
            f[2].z,
            f[0].z - f[1].z,
            out.rotation_rad.x
        );
        assert!(rel(f[2].z, tail) < 1e-6, "{deg} deg: tail load {} vs {tail}", f[2].z);
        assert!(rel(out.displacement_m.z, uz) < 1e-6, "{deg} deg: c.g. rise {} vs {uz}", out.displacement_m.z);
        assert!(rel(f[0].z - f[1].z, r_minus_l) < 1e-6, "{deg} deg: R - L {} vs {r_minus_l}", f[0].z - f[1].z);
        assert!(rel(out.rotation_rad.x, roll) < 1e-6, "{deg} deg: helicopter roll {} vs {roll}", out.rotation_rad.x);
    }
    // slide at tan(phi) = eta mu
    for mu in [0.15, 0.3, 0.5, 0.7] {
        let c = Config { friction: mu, ..cfg };
        let got =
            Instant::new(&ac, &c, &DeckState::default()).first_root(Criterion::Slide, Side::Starboard).expect("slides");
        let want = (c.friction_efficiency * mu).atan();
        assert!(
            rel(got, want) < 1e-6,
            "mu {mu}: slide at {} deg, closed form {} deg",
            got.to_degrees(),
            want.to_degrees()
        );
    }
    // lift-off where R - L = (1 - a/wb) N: bisect the closed form
    let excess = |phi: f64| {
        let n = w * phi.cos();
        let uz = (w - n) / (2.0 * kz + kzt);
        (h + uz) * w * phi.sin() / (t - n * h / (2.0 * t * kz)) - (1.0 - a / wb) * n
    };
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) < 0.0 { lo = mid } else { hi = mid }
    }
    let got =
        Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Liftoff, Side::Starboard).expect("lifts");
    assert!(rel(got, lo) < 1e-6, "lift-off at {} deg, closed form {} deg", got.to_degrees(), lo.to_degrees());
}

/// A spread of conditions with every input in play.
fn conditions() -> Vec<(Config, DeckState)> {
    let (_, base) = sh2f();
    let mut v = Vec::new();
    let mut k = 0u32;
    for rotor in [RotorState::Turning, RotorState::Stopped, RotorState::Folded] {
        for locked in [true, false] {
            for (roll, pitch, wind_kt, dir, heading) in [
                (8.0, 0.0, 0.0, 90.0, 0.0),
                (-12.0, 2.0, 30.0, 60.0, 10.0),
                (15.0, -3.0, 45.0, 200.0, -30.0),
                (4.0, 1.0, 20.0, 330.0, 180.0),
            ] {
                k += 1;
                let cfg = Config {
                    rotor,
                    tail_wheel_locked: locked,
                    heading_rad: f64::to_radians(heading),
                    blade_azimuth_rad: f64::to_radians(17.0 * k as f64),
                    spot_m: Vector3::new(-2.0, 1.0, 0.5),
                    ..base
                };
                let deck = DeckState {
                    roll_rad: f64::to_radians(roll),
                    pitch_rad: f64::to_radians(pitch),
                    roll_rate_radps: 0.05,
                    pitch_rate_radps: -0.02,
                    roll_accel_radps2: 0.1,
                    pitch_accel_radps2: 0.03,
                    accel_deck_mps2: Vector3::new(0.3, -0.8, 0.5),
                    wind_speed_mps: wind_kt * KT,
                    wind_direction_rad: f64::to_radians(dir),
                    rotor_thrust_n: if rotor == RotorState::Turning { 5000.0 } else { 0.0 },
                };
                v.push((cfg, deck));
            }
        }
    }
    v
}

#[test]
fn every_equilibrium_balances_force_and_moment() {
    let (ac, _) = sh2f();
    for (cfg, deck) in conditions() {
        let eq = solve(&ac, &cfg, &deck);
        assert!(eq.converged);
        let gears = ac.gears(cfg.tail_wheel_locked);
        let sum_f: Vector3<f64> = eq.gear_forces().iter().sum::<Vector3<f64>>() + eq.load_n;
        // moments about the level-deck c.g. position: gear forces at their points, the load at the shifted c.g.
        let sum_m: Vector3<f64> =
            gears.as_slice().iter().zip(&eq.gear_force_n).map(|(g, f)| g.point_m.cross(f)).sum::<Vector3<f64>>()
                + eq.displacement_m.cross(&eq.load_n)
                + eq.moment_nm;
        let scale = ac.weight_n;
        assert!(sum_f.norm() < 1e-6 * scale, "{cfg:?} {deck:?}: force residual {sum_f}");
        assert!(sum_m.norm() < 1e-6 * scale, "{cfg:?} {deck:?}: moment residual {sum_m}");
    }
}

#[test]
fn mirrored_roll_and_wind_give_mirrored_wheel_loads() {
    let (ac, _) = sh2f();
    for (cfg, deck) in conditions() {
        let m_cfg = Config {
            heading_rad: -cfg.heading_rad,
            blade_azimuth_rad: -cfg.blade_azimuth_rad,
            spot_m: Vector3::new(cfg.spot_m.x, -cfg.spot_m.y, cfg.spot_m.z),
            ..cfg
        };
        let m_deck = DeckState {
            roll_rad: -deck.roll_rad,
            roll_rate_radps: -deck.roll_rate_radps,
            roll_accel_radps2: -deck.roll_accel_radps2,
            accel_deck_mps2: Vector3::new(deck.accel_deck_mps2.x, -deck.accel_deck_mps2.y, deck.accel_deck_mps2.z),
            wind_direction_rad: -deck.wind_direction_rad,
            ..deck
        };
        let a = solve(&ac, &cfg, &deck);
        let b = solve(&ac, &m_cfg, &m_deck);
        let tol = 1e-7 * ac.weight_n;
        let (fa, fb) = (a.gear_force_n, b.gear_force_n);
        for (i, j) in [(0, 1), (1, 0), (2, 2)] {
            assert!((fa[i].z - fb[j].z).abs() < tol, "normal {i}/{j}: {} vs {}", fa[i].z, fb[j].z);
            assert!((fa[i].y + fb[j].y).abs() < tol, "side {i}/{j}: {} vs {}", fa[i].y, fb[j].y);
            assert!((fa[i].x - fb[j].x).abs() < tol, "drag {i}/{j}: {} vs {}", fa[i].x, fb[j].x);
        }
        assert!((a.rotation_rad.x + b.rotation_rad.x).abs() < 1e-10);
        assert!((a.rotation_rad.y - b.rotation_rad.y).abs() < 1e-10);
        assert!((a.rotation_rad.z + b.rotation_rad.z).abs() < 1e-10);
    }
}

#[test]
fn heading_180_equals_the_level_frame_mirror_fore_and_aft() {
    // Facing aft, the helicopter sees the ship's roll, pitch, rates, lateral and fore-aft accelerations and
    // spot offset with their signs turned, and the wind from 180 deg further round (MODEL.md section 2).
    let (ac, _) = sh2f();
    for (cfg, deck) in conditions() {
        let aft = Config { heading_rad: std::f64::consts::PI, ..cfg };
        let fwd = Config { heading_rad: 0.0, spot_m: Vector3::new(-cfg.spot_m.x, -cfg.spot_m.y, cfg.spot_m.z), ..cfg };
        let fwd_deck = DeckState {
            roll_rad: -deck.roll_rad,
            pitch_rad: -deck.pitch_rad,
            roll_rate_radps: -deck.roll_rate_radps,
            pitch_rate_radps: -deck.pitch_rate_radps,
            roll_accel_radps2: -deck.roll_accel_radps2,
            pitch_accel_radps2: -deck.pitch_accel_radps2,
            accel_deck_mps2: Vector3::new(-deck.accel_deck_mps2.x, -deck.accel_deck_mps2.y, deck.accel_deck_mps2.z),
            wind_direction_rad: deck.wind_direction_rad - std::f64::consts::PI,
            ..deck
        };
        let a = assess(&ac, &aft, &deck);
        let b = assess(&ac, &fwd, &fwd_deck);
        for w in 0..3 {
            assert!(
                (a.gear_force_n[w] - b.gear_force_n[w]).norm() < 1e-6,
                "wheel {w}: {} vs {}",
                a.gear_force_n[w],
                b.gear_force_n[w]
            );
        }
        assert!((a.rotation_rad - b.rotation_rad).norm() < 1e-12);
        assert_eq!(a.status, b.status);
    }
    // and facing aft, a starboard-down roll loads the helicopter's LEFT wheel
    let (_, cfg) = sh2f();
    let aft = Config { heading_rad: std::f64::consts::PI, ..cfg };
    let out = assess(&ac, &aft, &DeckState { roll_rad: f64::to_radians(10.0), ..Default::default() });
    assert!(out.gear_force_n[1].z > out.gear_force_n[0].z);
}

#[test]
fn limit_angles_agree_with_a_fine_sweep_of_the_flags() {
    let (ac, base) = sh2f();
    let cases = [
        (Config { friction: 0.5, ..base }, DeckState::default()),
        (
            Config { friction: 0.3, ..base },
            DeckState { wind_speed_mps: 30.0 * KT, wind_direction_rad: f64::to_radians(90.0), ..Default::default() },
        ),
        (
            Config { friction: 0.7, rotor: RotorState::Stopped, blade_azimuth_rad: 0.4, ..base },
            DeckState {
                wind_speed_mps: 40.0 * KT,
                wind_direction_rad: f64::to_radians(-60.0),
                accel_deck_mps2: Vector3::new(0.0, -1.0, 0.5),
                ..Default::default()
            },
        ),
        (
            Config { friction: 0.5, rotor: RotorState::Folded, ..base },
            DeckState {
                wind_speed_mps: 50.0 * KT,
                wind_direction_rad: f64::to_radians(120.0),
                pitch_rad: 0.05,
                ..Default::default()
            },
        ),
    ];
    for (cfg, deck) in cases {
        let limits = limit_angles(&ac, &cfg, &deck, None);
        for (criterion, got) in
            [(Criterion::Slide, limits.slide_roll_rad), (Criterion::Liftoff, limits.liftoff_roll_rad)]
        {
            // sweep both sides outward in 0.005 deg steps; the first roll whose flag is set
            let mut best: Option<f64> = None;
            for sign in [1.0, -1.0] {
                for k in 0..=12_000 {
                    let roll = sign * f64::to_radians(k as f64 * 0.005);
                    let out = assess(&ac, &cfg, &DeckState { roll_rad: roll, ..deck });
                    let flag = match criterion {
                        Criterion::Slide => out.slide_active,
                        Criterion::Liftoff => out.liftoff_active,
                    };
                    if flag {
                        if best.is_none_or(|b| roll.abs() < b.abs() - f64::to_radians(0.011)) {
                            best = Some(roll);
                        }
                        break;
                    }
                }
            }
            let sweep = best.expect("the sweep finds the criterion within 60 deg");
            println!("{criterion:?}: search {:.4} deg, sweep {:.4} deg", got.to_degrees(), sweep.to_degrees());
            assert!(
                (got - sweep).abs() < f64::to_radians(0.05),
                "{criterion:?}: search {} deg vs sweep {} deg",
                got.to_degrees(),
                sweep.to_degrees()
            );
        }
    }
}

#[test]
fn limit_search_is_history_independent() {
    let (ac, cfg) = sh2f();
    let deck = DeckState {
        wind_speed_mps: 25.0 * KT,
        wind_direction_rad: 1.2,
        accel_deck_mps2: Vector3::new(0.0, 0.5, 0.0),
        ..Default::default()
    };
    let fresh = limit_angles(&ac, &cfg, &deck, None);
    // seeds from other conditions (as a previous step would leave) must not change the answer
    for other_kt in [0.0, 10.0, 24.0, 26.0, 60.0] {
        let prev = limit_angles(&ac, &cfg, &DeckState { wind_speed_mps: other_kt * KT, ..deck }, None);
        let seeded = limit_angles(&ac, &cfg, &deck, Some(&prev.seed));
        assert_eq!(seeded.slide_roll_rad.to_bits(), fresh.slide_roll_rad.to_bits(), "seed from {other_kt} kt");
        assert_eq!(seeded.liftoff_roll_rad.to_bits(), fresh.liftoff_roll_rad.to_bits(), "seed from {other_kt} kt");
    }
}

#[test]
fn no_threshold_within_60_deg_reports_60_on_the_worse_side() {
    let (ac, cfg) = sh2f();
    let grippy = Config { friction: 5.0, friction_efficiency: 1.0, ..cfg };
    let deck = DeckState { accel_deck_mps2: Vector3::new(0.0, 0.5, 0.0), ..Default::default() };
    let l = limit_angles(&ac, &grippy, &deck, None);
    assert!(Instant::new(&ac, &grippy, &deck).first_root(Criterion::Slide, Side::Both).is_none());
    // +y deck acceleration throws the helicopter to starboard: starboard-down is the worse side
    assert!((l.slide_roll_rad - f64::to_radians(60.0)).abs() < 1e-12, "{} deg", l.slide_roll_rad.to_degrees());
}

#[test]
fn crosswind_toward_the_low_side_unloads_the_wheels_and_lowers_the_slide_angle() {
    let (ac, base) = sh2f();
    let calm = DeckState::default();
    let port_wind =
        DeckState { wind_speed_mps: 40.0 * KT, wind_direction_rad: f64::to_radians(90.0), ..Default::default() };
    let calm_slide = Instant::new(&ac, &base, &calm).first_root(Criterion::Slide, Side::Starboard).unwrap();
    let roll = f64::to_radians(10.0);
    let calm_out = assess(&ac, &base, &DeckState { roll_rad: roll, ..calm });
    let calm_sum: f64 = calm_out.gear_forces().iter().map(|f| f.z).sum();
    for (rotor, lifts) in [(RotorState::Turning, true), (RotorState::Stopped, true), (RotorState::Folded, false)] {
        let cfg = Config { rotor, ..base };
        let slide = Instant::new(&ac, &cfg, &port_wind).first_root(Criterion::Slide, Side::Starboard).unwrap();
        let out = assess(&ac, &cfg, &DeckState { roll_rad: roll, ..port_wind });
        let sum: f64 = out.gear_forces().iter().map(|f| f.z).sum();
        println!(
            "{rotor:?}: slide {:.2} deg (calm {:.2}), normal sum {sum:.0} N (calm {calm_sum:.0})",
            slide.to_degrees(),
            calm_slide.to_degrees()
        );
        assert!(
            slide < calm_slide - f64::to_radians(0.5),
            "{rotor:?}: a port wind must lower the starboard-down slide roll"
        );
        // the wind pushes toward the low (starboard) side: more load moves onto the right wheel
        let right_share = out.gear_force_n[0].z / sum;
        let calm_share = calm_out.gear_force_n[0].z / calm_sum;
        assert!(right_share > calm_share, "{rotor:?}: right share {right_share} vs calm {calm_share}");
        if lifts {
            assert!(
                sum < calm_sum - 100.0,
                "{rotor:?}: upflow through the disc must unload the wheels ({sum} vs {calm_sum})"
            );
        } else {
            assert!((sum - calm_sum).abs() < 0.01 * calm_sum, "folded rotor adds no lift ({sum} vs {calm_sum})");
        }
    }
    // collective thrust along the shaft unloads the wheels
    let thrust = assess(&ac, &base, &DeckState { rotor_thrust_n: 20_000.0, ..calm });
    let sum: f64 = thrust.gear_forces().iter().map(|f| f.z).sum();
    assert!((sum - (ac.weight_n - 20_000.0)).abs() < 1.0, "thrust 20 kN leaves {sum} N on the wheels");
}

#[test]
fn stopped_blade_azimuth_changes_the_loads() {
    let (ac, base) = sh2f();
    let deck = DeckState {
        roll_rad: 0.2,
        wind_speed_mps: 40.0 * KT,
        wind_direction_rad: f64::to_radians(90.0),
        ..Default::default()
    };
    let sums: Vec<f64> = [0.0, 22.5, 45.0]
        .iter()
        .map(|az: &f64| {
            let cfg = Config { rotor: RotorState::Stopped, blade_azimuth_rad: az.to_radians(), ..base };
            assess(&ac, &cfg, &deck).gear_forces().iter().map(|f| f.z).sum()
        })
        .collect();
    // blades at 45 deg to a beam wind present more span normal to it: more lift, less load on the wheels
    assert!(sums[2] < sums[1] && sums[1] < sums[0], "{sums:?}");
}

#[test]
fn castoring_tail_wheel_carries_no_side_or_drag_force() {
    let (ac, _) = sh2f();
    for (cfg, deck) in conditions() {
        let out = assess(&ac, &Config { tail_wheel_locked: false, ..cfg }, &deck);
        let tail = out.equilibrium.gear_force_n[Wheel::Tail as usize];
        assert_eq!(tail.y, 0.0, "castoring tail wheel side force");
        assert_eq!(tail.x, 0.0, "castoring tail wheel drag force");
        let locked = solve(&ac, &Config { tail_wheel_locked: true, ..cfg }, &deck);
        if deck.accel_deck_mps2.y != 0.0 || deck.roll_rad != 0.0 {
            assert!(locked.gear_force_n[2].y.abs() > 1.0, "a locked tail wheel takes side force");
        }
    }
}

#[test]
fn level_still_calm_deck_carries_the_static_shares() {
    let (ac, cfg) = sh2f();
    let out = assess(&ac, &cfg, &DeckState::default());
    let f = out.gear_force_n;
    assert!((f[0].z - f[1].z).abs() < 1e-6);
    assert!((f[2].z / ac.weight_n - 0.2065).abs() < 5e-4, "tail share {}", f[2].z / ac.weight_n);
    assert!((f.iter().map(|f| f.z).sum::<f64>() - ac.weight_n).abs() < 1e-6);
    assert_eq!((out.margins.slide, out.margins.liftoff, out.status), (1.0, 1.0, Status::Secure));
}

#[test]
fn past_lift_off_the_lifted_wheel_reports_zero_and_the_others_carry_the_load() {
    let (ac, cfg) = sh2f();
    let deck = DeckState { roll_rad: f64::to_radians(35.0), ..Default::default() };
    let out = assess(&ac, &cfg, &deck);
    assert_eq!(out.status, Status::Tipping);
    assert_eq!(out.liftoff_wheel, Some(Wheel::Left as usize));
    assert_eq!(out.gear_force_n[1], Vector3::zeros());
    let n: f64 = out.gear_forces().iter().map(|f| f.z).sum();
    assert!((n + out.equilibrium.load_n.z).abs() < 1e-6, "reported normal loads carry N");
    let onset = out.onset_roll_rad.expect("onset found");
    let limit = Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Liftoff, Side::Starboard).unwrap();
    assert!(
        (onset - limit).abs() < f64::to_radians(0.01),
        "onset {} vs limit {}",
        onset.to_degrees(),
        limit.to_degrees()
    );
    // helo.* report the onset state, not the (unphysical) 3-wheel state at 35 deg
    assert!(out.rotation_rad.x < out.equilibrium.rotation_rad.x);
}

#[test]
fn airborne_when_thrust_exceeds_weight() {
    let (ac, cfg) = sh2f();
    let out = assess(&ac, &cfg, &DeckState { rotor_thrust_n: 1.2 * ac.weight_n, ..Default::default() });
    assert_eq!(out.status, Status::Airborne);
    assert!(out.gear_forces().iter().all(|f| *f == Vector3::zeros()));
}

#[test]
fn shipped_estimated_tables_are_what_their_estimates_give() {
    let ac = Aircraft::sh2f();
    let stopped = StripEstimate::SH2F.table(helideck::analysis::estimates::TABLE_STEP_DEG);
    let folded = FoldedEstimate::SH2F.table(helideck::analysis::estimates::TABLE_STEP_DEG);
    for (shipped, estimate) in [(&ac.stopped, &stopped), (&ac.folded, &folded)] {
        for ((a, va), (b, vb)) in shipped.rows().zip(estimate.rows()) {
            assert!((a - b).abs() < 1e-12);
            for (x, y) in va.iter().zip(vb.iter()) {
                assert!((x - y).abs() < 1e-8, "row {} deg: {x} vs {y}", a.to_degrees());
            }
        }
        assert_eq!(shipped.rows().count(), estimate.rows().count());
    }
}

fn refused(edit: impl Fn(&str) -> String, field: &str) {
    let text = edit(helideck::models::helideck::SH2F_TOML);
    let e = Aircraft::from_toml_str(&text).expect_err("the edited file must be refused");
    println!("{e}");
    assert!(e.field.starts_with(field), "error names `{}`, expected `{field}`: {e}", e.field);
}

#[test]
fn malformed_or_impossible_data_files_are_refused_naming_the_field() {
    refused(|t| t.replacen("kz = { value = 117180.6", "kz = { value = -117180.6", 1), "gear.main.kz");
    refused(|t| t.replacen("weight = { value = 56937.24", "weight = { value = 0.0", 1), "mass.weight");
    refused(|t| t.replacen("half_track = { value = 1.651", "half_track = { value = 0.0", 1), "geometry.half_track");
    refused(
        |t| t.replacen("main_gear_ahead_of_cg = { value = 1.059489", "main_gear_ahead_of_cg = { value = 6.0", 1),
        "geometry.main_gear_ahead_of_cg",
    );
    refused(|t| t.replacen("unit = \"N/m\"", "unit = \"lbf/in\"", 1), "gear.main.kz");
    refused(|t| t.replacen("efficiency = { value = 0.6998216", "efficiency = { value = 1.5", 1), "friction.efficiency");
    // a stopped-rotor table that ends at 360 deg with a row unlike the 0-deg row is not periodic
    refused(
        |t| {
            let at = t.find("[rotor.folded.table]").unwrap();
            let (head, tail) = t.split_at(at);
            let end = head.rfind("]\n").unwrap();
            format!("{}  [360.0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],\n{}", &head[..end], &head[end..]) + tail
        },
        "rotor.stopped.table",
    );
    refused(|t| t.replacen("[air]", "[air]\nhumidity = 0.5", 1), "air");
    let broken = format!("{}\n[[[broken", helideck::models::helideck::SH2F_TOML);
    let e = Aircraft::from_toml_str(&broken).expect_err("a syntax error is refused");
    let last_line = broken.lines().count();
    assert!(e.field.contains(&format!("line {last_line}")), "a syntax error names its line: {e}");
}

/// Gravity and ship-motion inertia on the helicopter in H axes, written from docs/MODEL.md section 3 alone
/// (no call into the model): force `W Rz^T [g_D - a_cg / g]` and moment `-I Rz^T alpha`, with
/// `a_cg = a_deck + alpha x r_s + omega x (omega x r_s)`, `r_s = spot + (0, 0, h)` in deck axes.
fn gravity_and_inertia_h(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> (Vector3<f64>, Vector3<f64>) {
    let (phi, theta) = (deck.roll_rad, deck.pitch_rad);
    let g_d = Vector3::new(theta.sin(), -phi.sin() * theta.cos(), -phi.cos() * theta.cos());
    let omega = Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0);
    let alpha = Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0);
    let r_s = cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m());
    let a_cg = deck.accel_deck_mps2 + alpha.cross(&r_s) + omega.cross(&omega.cross(&r_s));
    let (c, s) = (cfg.heading_rad.cos(), cfg.heading_rad.sin());
    let d_to_h = |v: Vector3<f64>| Vector3::new(c * v.x + s * v.y, -s * v.x + c * v.y, v.z);
    let force = ac.weight_n * d_to_h(g_d - a_cg / helideck::models::helideck::STANDARD_GRAVITY);
    let moment = -(ac.inertia_matrix() * d_to_h(alpha));
    (force, moment)
}

/// The reported state seen from the deck side: the reported wheel forces of `out` at the gear points.
fn reported_totals(
    ac: &Aircraft,
    cfg: &Config,
    out: &helideck::models::helideck::Assessment,
) -> (Vector3<f64>, Vector3<f64>) {
    let gears = ac.gears(cfg.tail_wheel_locked);
    let f: Vector3<f64> = out.gear_forces().iter().sum();
    let m: Vector3<f64> = gears.as_slice().iter().zip(&out.gear_force_n).map(|(g, f)| g.point_m.cross(f)).sum();
    (f, m)
}

fn mirror(cfg: &Config, deck: &DeckState) -> (Config, DeckState) {
    (
        Config {
            heading_rad: -cfg.heading_rad,
            blade_azimuth_rad: -cfg.blade_azimuth_rad,
            spot_m: Vector3::new(cfg.spot_m.x, -cfg.spot_m.y, cfg.spot_m.z),
            ..*cfg
        },
        DeckState {
            roll_rad: -deck.roll_rad,
            roll_rate_radps: -deck.roll_rate_radps,
            roll_accel_radps2: -deck.roll_accel_radps2,
            accel_deck_mps2: Vector3::new(deck.accel_deck_mps2.x, -deck.accel_deck_mps2.y, deck.accel_deck_mps2.z),
            wind_direction_rad: -deck.wind_direction_rad,
            ..*deck
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, .. ProptestConfig::default() })]

    /// In still air the only applied loads are gravity and ship-motion inertia, which the test computes from
    /// docs/MODEL.md section 3 itself: the wheel forces and helicopter displacement the model reports must
    /// balance them (force, and moment about the level-deck c.g. position with the load at the displaced
    /// c.g.); the flags must say what those reported forces say (docs/MODEL.md section 5).
    #[test]
    fn reported_wheel_forces_balance_gravity_and_inertia_computed_independently(
        roll in -1.2f64..1.2, pitch in -0.4f64..0.4,
        rates in prop::array::uniform4(-0.5f64..0.5),
        accel in prop::array::uniform3(-6.0f64..6.0),
        spot in prop::array::uniform3(-10.0f64..10.0),
        heading in -4.0f64..4.0, locked: bool, mu in 0.0f64..1.5,
    ) {
        let (ac, base) = sh2f();
        let cfg = Config { friction: mu, heading_rad: heading, tail_wheel_locked: locked, spot_m: Vector3::from(spot), ..base };
        let deck = DeckState {
            roll_rad: roll, pitch_rad: pitch, roll_rate_radps: rates[0], pitch_rate_radps: rates[1],
            roll_accel_radps2: rates[2], pitch_accel_radps2: rates[3], accel_deck_mps2: Vector3::from(accel),
            ..Default::default()
        };
        let out = assess(&ac, &cfg, &deck);
        let (load, moment) = gravity_and_inertia_h(&ac, &cfg, &deck);
        let (f, m) = reported_totals(&ac, &cfg, &out);
        let w = ac.weight_n;
        let pressing = -load.z;
        let in_plane = (load.x * load.x + load.y * load.y).sqrt();
        if pressing <= 0.0 {
            prop_assert_eq!(out.status, Status::Airborne, "nothing presses on the deck: {:?}", load);
            prop_assert!(out.gear_forces().iter().all(|f| *f == Vector3::zeros()));
            return Ok(());
        }
        prop_assert!(out.status != Status::Airborne, "{} N press on the deck", pressing);
        if !out.liftoff_active {
            // every wheel in contact: the reported forces hold the helicopter
            prop_assert!((f + load).norm() < 1e-6 * w, "force residual {}", f + load);
            let m_total = m + out.displacement_m.cross(&load) + moment;
            prop_assert!(m_total.norm() < 1e-6 * w, "moment residual {}", m_total);
            prop_assert!(out.gear_forces().iter().all(|f| f.z > 0.0), "a wheel in contact pushes: {:?}", out.gear_force_n);
        } else {
            // tipping: the lifted wheel reports nothing, the others carry at most the whole normal load
            let lifted = out.liftoff_wheel.expect("a lifted wheel is named");
            prop_assert_eq!(out.gear_force_n[lifted as usize], Vector3::zeros());
            prop_assert!(f.z <= pressing * (1.0 + 1e-9), "{} N reported of {} N", f.z, pressing);
            if out.gear_forces().iter().filter(|g| g.z > 0.0).count() == 2 {
                prop_assert!((f.z - pressing).abs() < 1e-6 * w, "{} N reported of {} N", f.z, pressing);
            }
            prop_assert_eq!(out.status, Status::Tipping);
        }
        // the slide verdict from the load itself: |F_xy| >= eta mu N, away from the boundary
        let capacity = cfg.friction_efficiency * mu * pressing;
        if (in_plane - capacity).abs() > 1e-9 * w {
            prop_assert_eq!(out.slide_active, in_plane >= capacity, "|F_xy| {} N, eta mu N {} N", in_plane, capacity);
        }
        if !out.slide_active && !out.liftoff_active {
            prop_assert_eq!(out.status, Status::Secure);
        }
    }

    /// Port and starboard are mirror images (docs/MODEL.md section 2): the mirrored inputs, over the whole
    /// input space, give the mirrored wheel loads, the same verdicts and the mirrored limit angles (equal but
    /// for the tie rule: sides within 0.01 deg both go to +, starboard down).
    #[test]
    fn mirrored_inputs_give_mirrored_outputs_and_limit_angles_over_the_input_space(
        roll in -1.2f64..1.2, pitch in -0.4f64..0.4,
        rates in prop::array::uniform4(-0.5f64..0.5),
        accel in prop::array::uniform3(-6.0f64..6.0),
        wind in 0.0f64..40.0, dir in -7.0f64..7.0, thrust in -2e4f64..4e4,
        heading in -4.0f64..4.0, rotor in 1i32..=3, locked: bool, mu in 0.05f64..1.5,
    ) {
        let (ac, base) = sh2f();
        let cfg = Config { friction: mu, heading_rad: heading, rotor: RotorState::from_code(rotor).unwrap(), tail_wheel_locked: locked, blade_azimuth_rad: 0.3 * dir, ..base };
        let deck = DeckState {
            roll_rad: roll, pitch_rad: pitch, roll_rate_radps: rates[0], pitch_rate_radps: rates[1],
            roll_accel_radps2: rates[2], pitch_accel_radps2: rates[3], accel_deck_mps2: Vector3::from(accel),
            wind_speed_mps: wind, wind_direction_rad: dir, rotor_thrust_n: thrust,
        };
        let (m_cfg, m_deck) = mirror(&cfg, &deck);
        let a = assess(&ac, &cfg, &deck);
        let b = assess(&ac, &m_cfg, &m_deck);
        let finite = a.gear_forces().iter().flat_map(|f| f.iter()).chain(a.rotation_rad.iter()).chain(a.displacement_m.iter())
            .chain([a.margins.slide, a.margins.liftoff].iter()).all(|v| v.is_finite());
        prop_assert!(finite, "non-finite output {:?}", a);
        let near_boundary = a.margins.slide.abs() < 1e-9 || a.margins.liftoff.abs() < 1e-9;
        prop_assume!(!near_boundary);
        prop_assert_eq!(a.status, b.status);
        prop_assert_eq!((a.slide_active, a.liftoff_active), (b.slide_active, b.liftoff_active));
        let tol = 1e-6 * ac.weight_n;
        for (i, j) in [(0, 1), (1, 0), (2, 2)] {
            let (fa, fb) = (a.gear_force_n[i], b.gear_force_n[j]);
            prop_assert!((fa.z - fb.z).abs() < tol && (fa.y + fb.y).abs() < tol && (fa.x - fb.x).abs() < tol,
                "wheel {} vs mirrored {}: {} vs {}", i, j, fa, fb);
        }
        let la = limit_angles(&ac, &cfg, &deck, None);
        let lb = limit_angles(&ac, &m_cfg, &m_deck, None);
        for (x, y) in [(la.slide_roll_rad, lb.slide_roll_rad), (la.liftoff_roll_rad, lb.liftoff_roll_rad)] {
            prop_assert!(x.is_finite() && y.is_finite());
            let mirrored = (x + y).abs() < f64::to_radians(1e-6);
            let tie = x > 0.0 && y > 0.0 && (x - y).abs() < f64::to_radians(0.0101);
            prop_assert!(mirrored || tie, "limit {} deg, mirrored {} deg", x.to_degrees(), y.to_degrees());
        }
    }

    /// docs/MODEL.md section 6's closed form at any roll either side, not only the fixed rolls above.
    #[test]
    fn closed_form_holds_at_any_roll_below_lift_off(deg in -25.0f64..25.0, mu in 0.05f64..1.0) {
        let ac = closed_form_aircraft();
        let cfg = Config { friction: mu, ..Config::reference(ac.friction_efficiency) };
        let tw = ac.three_wheel().unwrap();
        let (w, a, wb, t, h) = (ac.weight_n, tw.main_ahead_m, tw.wheelbase_m, tw.half_track_m, tw.cg_height_m);
        let (kz, kzt) = (tw.main_stiffness_npm.z, tw.tail_stiffness_npm.z);
        let phi = deg.to_radians();
        let out = assess(&ac, &cfg, &DeckState { roll_rad: phi, ..Default::default() });
        let n = w * phi.cos();
        let uz = (w - n) / (2.0 * kz + kzt);
        let r_minus_l = (h + uz) * w * phi.sin() / (t - n * h / (2.0 * t * kz));
        let f = out.gear_force_n;
        prop_assert!((f[2].z - n * a / wb).abs() < 1e-6 * w, "tail {} vs {}", f[2].z, n * a / wb);
        prop_assert!((f[0].z - f[1].z - r_minus_l).abs() < 1e-6 * w, "R - L {} vs {}", f[0].z - f[1].z, r_minus_l);
        let roll = r_minus_l / (2.0 * t * kz);
        prop_assert!(rel(out.rotation_rad.x, roll) < 1e-6, "helicopter roll {} vs {}", out.rotation_rad.x, roll);
        let slides = phi.abs().tan() >= cfg.friction_efficiency * mu;
        if (phi.abs().tan() - cfg.friction_efficiency * mu).abs() > 1e-9 {
            prop_assert_eq!(out.slide_active, slides, "tan {} vs eta mu {}", phi.abs().tan(), cfg.friction_efficiency * mu);
        }
    }
}
