//! Allowable ship roll against relative wind speed for several aircraft, free and lashed (MODEL.md
//! sections 5 and 10): the comparison an analyst makes before choosing a securing state for a given
//! helicopter on a given ship. Pure functions; the chart is `helideck compare`.

#[cfg(test)]
use crate::models::helideck::assess;
use crate::models::helideck::{Aircraft, Config, DeckState, Instant, SEARCH_BOUND_RAD, Side};

/// One point of a curve: both limit angles (signed, either side, the FMU's `limit.*` with its tie rule),
/// the roll at which a lashing reaches its breaking load (lashed only), and the allowable roll, the
/// smallest of their magnitudes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub wind_speed_mps: f64,
    pub slide_roll_rad: f64,
    pub liftoff_roll_rad: f64,
    /// Signed roll of smallest magnitude within 60 deg at which `securing.margin` reaches 0; `None` when
    /// not lashed or never.
    pub securing_roll_rad: Option<f64>,
}

impl Point {
    /// The roll amplitude the ship may reach before any criterion is met.
    pub fn allowable_rad(&self) -> f64 {
        let a = self.slide_roll_rad.abs().min(self.liftoff_roll_rad.abs());
        self.securing_roll_rad.map_or(a, |s| a.min(s.abs()))
    }
}

/// Scan step of the securing search, rad (0.5 deg); the crossing is then bisected to 1e-9 rad.
const SECURING_SCAN_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// The signed ship roll of smallest magnitude within 60 deg (either side, starboard on a tie) at which the
/// most loaded lashing reaches its breaking load, other inputs as `deck`: `securing.margin` crosses 0
/// (MODEL.md section 10). A scan every 0.5 deg outward from a level deck, then bisection; `None` when the
/// configuration is not lashed or no lashing breaks within 60 deg. Already broken on a level deck: 0.
pub fn securing_roll(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Option<f64> {
    securing_roll_on(ac, cfg, deck, Side::Both)
}

/// [`securing_roll`] on one side (or both, the smaller magnitude, starboard on a tie).
pub fn securing_roll_on(ac: &Aircraft, cfg: &Config, deck: &DeckState, which: Side) -> Option<f64> {
    if !cfg.lashed || ac.lashings.is_empty() {
        return None;
    }
    let at = Instant::new(ac, cfg, deck);
    let margin = |roll: f64| at.rolled(roll).assess().securing_margin;
    if margin(0.0) <= 0.0 {
        return Some(0.0);
    }
    let side = |sign: f64| -> Option<f64> {
        let mut lo = 0.0;
        while lo < SEARCH_BOUND_RAD {
            let hi = (lo + SECURING_SCAN_RAD).min(SEARCH_BOUND_RAD);
            if margin(sign * hi) <= 0.0 {
                let (mut a, mut b) = (lo, hi);
                while b - a > 1e-9 {
                    let m = 0.5 * (a + b);
                    if margin(sign * m) > 0.0 { a = m } else { b = m }
                }
                return Some(sign * b);
            }
            lo = hi;
        }
        None
    };
    match which {
        Side::Starboard => side(1.0),
        Side::Port => side(-1.0),
        Side::Both => match (side(1.0), side(-1.0)) {
            (Some(p), Some(m)) => Some(if m.abs() < p.abs() { m } else { p }),
            (p, m) => p.or(m),
        },
    }
}

/// The curve of one aircraft and configuration over `speeds` (m/s) for wind from `direction_rad`.
pub fn allowable_vs_wind(ac: &Aircraft, cfg: &Config, direction_rad: f64, speeds: &[f64]) -> Vec<Point> {
    speeds
        .iter()
        .map(|&v| {
            let deck = DeckState { wind_speed_mps: v, wind_direction_rad: direction_rad, ..Default::default() };
            let l = Instant::new(ac, cfg, &deck).limits(None);
            Point {
                wind_speed_mps: v,
                slide_roll_rad: l.slide_roll_rad,
                liftoff_roll_rad: l.liftoff_roll_rad,
                securing_roll_rad: securing_roll(ac, cfg, &deck),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::helideck::SHIPPED;

    #[test]
    fn lashing_raises_the_allowable_roll_of_every_shipped_aircraft_at_every_wind() {
        for (name, text) in SHIPPED {
            let ac = Aircraft::from_toml_str(text).unwrap();
            let free = Config::reference(ac.friction_efficiency);
            let lashed = Config { lashed: true, ..free };
            let speeds = [0.0, 10.0, 20.0];
            let a = allowable_vs_wind(&ac, &free, 90f64.to_radians(), &speeds);
            let b = allowable_vs_wind(&ac, &lashed, 90f64.to_radians(), &speeds);
            for (f, l) in a.iter().zip(&b) {
                assert!(
                    l.allowable_rad() > f.allowable_rad() + 0.05,
                    "{name} at {} m/s: {f:?} vs {l:?}",
                    f.wind_speed_mps
                );
            }
            // a beam wind costs roll: the curve falls with wind speed
            assert!(a[2].allowable_rad() < a[0].allowable_rad(), "{name}: {a:?}");
            // at a securing root the worst lashing is at its breaking load
            for p in &b {
                if let Some(r) = p.securing_roll_rad {
                    let deck = DeckState {
                        roll_rad: r,
                        wind_speed_mps: p.wind_speed_mps,
                        wind_direction_rad: 90f64.to_radians(),
                        ..Default::default()
                    };
                    let m = assess(&ac, &lashed, &deck).securing_margin;
                    assert!(m.abs() < 1e-6, "{name}: securing margin {m} at its root {r}");
                }
            }
        }
    }
}
