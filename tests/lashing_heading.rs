//! Lashings that turn with the aircraft (MODEL.md section 10, `deck_point_axes`): a crew lashes to the deck
//! rings nearest the helicopter as it stands, so a lashing's deck point is given in the aircraft's axes at
//! its parking heading and its geometry relative to the aircraft does not depend on `aircraft.heading`;
//! the deck-fixed form (`deck_point_axes = "deck"`) keeps the ring where it is on the deck.
//!
//! With the shipped NH90 (port-starboard symmetric gear, a fore-aft and port-starboard symmetric four-chain
//! pattern about its main-gear fittings) on a calm deck: the lashed slide and lift-off roll limits at
//! heading psi on one side equal those at -psi on the other side (the mirror image), the chains' lengths and
//! directions in aircraft axes are the same at every heading, and the deck-fixed form at heading psi is the
//! aircraft form whose rings are the deck rings seen from the helicopter at psi.

use helideck::models::helideck::{
    Aircraft, Config, DeckPointAxes, DeckState, Instant, NH90_TOML, RotorState, Side, limit_angles,
};

const TOL_DEG: f64 = 0.1;

fn nh90() -> Aircraft {
    Aircraft::from_toml_str(NH90_TOML).unwrap()
}

/// The NH90 with every lashing's deck point in deck axes.
fn nh90_deck_fixed() -> Aircraft {
    let text = NH90_TOML.replace("deck_point_axes = \"aircraft\"\n", "deck_point_axes = \"deck\"\n");
    let ac = Aircraft::from_toml_str(&text).unwrap();
    assert!(ac.lashings.iter().all(|l| l.deck_point_axes == DeckPointAxes::Deck));
    ac
}

fn lashed(ac: &Aircraft, heading_deg: f64) -> Config {
    Config {
        lashed: true,
        heading_rad: heading_deg.to_radians(),
        rotor: RotorState::Stopped,
        ..Config::reference(ac.friction_efficiency)
    }
}

/// `[slide, lift-off]` first roots on `side`, deg (60 when none within 60 deg).
fn roots_deg(ac: &Aircraft, cfg: &Config, side: Side) -> [f64; 2] {
    Instant::new(ac, cfg, &DeckState::default()).first_roots(side).map(|r| r.map_or(60.0, |x| x.abs().to_degrees()))
}

#[test]
fn the_shipped_lashings_are_given_in_aircraft_axes_and_the_file_default_is_aircraft_axes() {
    let ac = nh90();
    assert!(ac.lashings.iter().all(|l| l.deck_point_axes == DeckPointAxes::Aircraft));
    let sh60b = Aircraft::from_toml_str(helideck::models::helideck::SH60B_TOML).unwrap();
    assert!(sh60b.lashings.iter().all(|l| l.deck_point_axes == DeckPointAxes::Aircraft));
    // no key: aircraft axes
    let bare = NH90_TOML.replace("deck_point_axes = \"aircraft\"\n", "");
    assert_eq!(Aircraft::from_toml_str(&bare).unwrap(), ac);
    let bad = NH90_TOML.replacen("deck_point_axes = \"aircraft\"\n", "deck_point_axes = \"ship\"\n", 1);
    let e = Aircraft::from_toml_str(&bad).unwrap_err();
    assert_eq!(e.field, "lashing[0].deck_point_axes", "{e}");
    assert!(e.message.contains("\"ship\""), "{e}");
}

#[test]
fn chain_lengths_and_directions_in_aircraft_axes_do_not_depend_on_the_heading() {
    let ac = nh90();
    let at_zero = ac.lashing_set(true, 0.0);
    for k in 0..=72 {
        let psi = f64::from(k) * 5.0_f64.to_radians();
        let set = ac.lashing_set(true, psi);
        for (j, (a, b)) in at_zero.as_slice().iter().zip(set.as_slice()).enumerate() {
            assert_eq!(a, b, "lashing {j} at {} deg", psi.to_degrees());
        }
        for l in &ac.lashings {
            let span = ac.deck_point_h(l, psi) - l.aircraft_point_m;
            // the shipped pattern: 1.414 m chains at 45 deg to the deck
            assert!((span.norm() - 2f64.sqrt()).abs() < 1e-5, "{}: {} m", l.name, span.norm());
            assert!((span.z / span.norm() + 0.5f64.sqrt()).abs() < 1e-5, "{}: rises at 45 deg", l.name);
        }
    }
    // deck-fixed: the rings stay on the deck, so seen from the aircraft they turn by -psi
    let fixed = nh90_deck_fixed();
    let l = &fixed.lashings[0];
    let psi = 90f64.to_radians();
    let d = fixed.deck_point_h(l, psi);
    assert!((d.x - l.deck_point_m.y).abs() < 1e-12 && (d.y + l.deck_point_m.x).abs() < 1e-12, "{d:?}");
}

#[test]
fn a_symmetric_pattern_gives_mirror_symmetric_lashed_limits_over_a_heading_sweep() {
    let ac = nh90();
    let mut worst: f64 = 0.0;
    let mut slide = Vec::new();
    for k in 0..=24 {
        let psi_deg = f64::from(k) * 15.0;
        let plus = lashed(&ac, psi_deg);
        let minus = lashed(&ac, -psi_deg);
        for (side, mirror) in [(Side::Starboard, Side::Port), (Side::Port, Side::Starboard)] {
            let a = roots_deg(&ac, &plus, side);
            let b = roots_deg(&ac, &minus, mirror);
            for c in 0..2 {
                assert!((a[c] - b[c]).abs() < TOL_DEG, "heading +-{psi_deg}: {side:?} {a:?} vs mirrored {b:?}");
                worst = worst.max((a[c] - b[c]).abs());
            }
        }
        let l = limit_angles(&ac, &plus, &DeckState::default(), None);
        slide.push((psi_deg, l.slide_roll_rad.to_degrees(), l.liftoff_roll_rad.to_degrees()));
    }
    // heading 180 is heading 0 with the deck rolled the other way (the chains are the same relative to the
    // aircraft): the limits on the mirrored side are those of heading 0
    let at_0 = [roots_deg(&ac, &lashed(&ac, 0.0), Side::Starboard), roots_deg(&ac, &lashed(&ac, 0.0), Side::Port)];
    let at_180 =
        [roots_deg(&ac, &lashed(&ac, 180.0), Side::Port), roots_deg(&ac, &lashed(&ac, 180.0), Side::Starboard)];
    for s in 0..2 {
        for c in 0..2 {
            assert!((at_0[s][c] - at_180[s][c]).abs() < TOL_DEG, "heading 0 {at_0:?} vs 180 mirrored {at_180:?}");
        }
    }
    eprintln!("lashed NH90 limits (heading, slide, lift-off) deg: {slide:.2?}; worst mirror difference {worst:.4} deg");
}

#[test]
fn the_deck_fixed_form_at_a_heading_is_the_aircraft_form_with_the_rings_seen_from_there() {
    let fixed = nh90_deck_fixed();
    for psi_deg in [0.0, 10.0, 30.0, 90.0, 180.0] {
        let cfg = lashed(&fixed, psi_deg);
        let psi = cfg.heading_rad;
        // the same rings, written in the aircraft's axes at this heading
        let mut turned = fixed.clone();
        for l in &mut turned.lashings {
            let p = fixed.deck_point_h(l, psi);
            l.deck_point_m = nalgebra::Vector3::new(p.x, p.y, l.deck_point_m.z);
            l.deck_point_axes = DeckPointAxes::Aircraft;
        }
        assert_eq!(fixed.lashing_set(true, psi), turned.lashing_set(true, 0.0), "{psi_deg} deg");
        let a = limit_angles(&fixed, &cfg, &DeckState::default(), None);
        let b = limit_angles(&turned, &cfg, &DeckState::default(), None);
        eprintln!(
            "deck-fixed heading {psi_deg}: slide {:.2} deg, lift-off {:.2}",
            a.slide_roll_rad.to_degrees(),
            a.liftoff_roll_rad.to_degrees()
        );
        assert_eq!(a.slide_roll_rad, b.slide_roll_rad, "{psi_deg} deg");
        assert_eq!(a.liftoff_roll_rad, b.liftoff_roll_rad, "{psi_deg} deg");
    }
}
