//! Threshold rolls for one condition: the ship roll at which the helicopter starts to slide and at which a
//! wheel lifts, each with the helicopter's roll and wheel loads there (the reference analysis's tables).

use crate::models::helideck::{Aircraft, Config, Criterion, DeckState, Instant, MAX_GEAR, MAX_LASHING, Side};

/// The state at one threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThresholdPoint {
    /// Signed ship roll, + starboard side down.
    pub ship_roll_rad: f64,
    /// Helicopter roll on its gear relative to the deck (`helo.roll`; the onset value past lift-off).
    pub helo_roll_rad: f64,
    /// Reported normal loads of the contact points in file order (right, left, tail for the SH-2F), N; the
    /// first `gear_count` are meaningful.
    pub wheel_normal_n: [f64; MAX_GEAR],
    pub gear_count: usize,
    /// Lashing tensions in file order, N (zero when not lashed); the first `lashing_count`.
    pub lashing_tension_n: [f64; MAX_LASHING],
    pub lashing_count: usize,
    /// `1 - max T / tb` (1 when not lashed).
    pub securing_margin: f64,
    /// For the slide threshold: it lies beyond the lift-off threshold on the same side.
    pub beyond_liftoff: bool,
}

/// Both thresholds; `None` where the criterion is not reached within 60 deg.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thresholds {
    pub slide: Option<ThresholdPoint>,
    pub liftoff: Option<ThresholdPoint>,
    /// Lashed: where the most loaded lashing reaches its breaking load ([`super::compare::securing_roll`]
    /// on the side asked; `None` unlashed or never).
    pub securing: Option<ThresholdPoint>,
}

/// The state of the instant `at` rolled to `roll`.
fn point(at: &Instant, roll: f64) -> ThresholdPoint {
    let out = at.rolled(roll).assess();
    let cfg = at.config();
    ThresholdPoint {
        ship_roll_rad: roll,
        helo_roll_rad: out.rotation_rad.x,
        wheel_normal_n: out.gear_force_n.map(|f| f.z),
        gear_count: out.gear_count,
        lashing_tension_n: out.lashing_tension_n,
        lashing_count: if cfg.lashed { out.lashing_count } else { 0 },
        securing_margin: out.securing_margin,
        beyond_liftoff: false,
    }
}

impl ThresholdPoint {
    /// The normal loads of the aircraft's contact points.
    pub fn wheels(&self) -> &[f64] {
        &self.wheel_normal_n[..self.gear_count]
    }

    /// The lashing tensions (empty when not lashed).
    pub fn tensions(&self) -> &[f64] {
        &self.lashing_tension_n[..self.lashing_count]
    }
}

/// Slide and lift-off thresholds on `side` for the condition `deck` (its roll is ignored).
pub fn thresholds(ac: &Aircraft, cfg: &Config, deck: &DeckState, side: Side) -> Thresholds {
    let at = Instant::new(ac, cfg, deck);
    let slide = at.first_root(Criterion::Slide, side);
    let liftoff = at.first_root(Criterion::Liftoff, side);
    let mut s = slide.map(|r| point(&at, r));
    let l = liftoff.map(|r| point(&at, r));
    if let (Some(sp), Some(lp)) = (s.as_mut(), l.as_ref()) {
        sp.beyond_liftoff =
            sp.ship_roll_rad.signum() == lp.ship_roll_rad.signum() && sp.ship_roll_rad.abs() > lp.ship_roll_rad.abs();
    }
    let securing = super::compare::securing_roll_on(ac, cfg, deck, side).map(|r| point(&at, r));
    Thresholds { slide: s, liftoff: l, securing }
}
