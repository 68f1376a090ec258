//! Operating envelope (ship-helicopter operating limits, SHOL style): over a polar grid of relative wind
//! direction and speed, the ship roll at which the helicopter would start to slide and at which a wheel
//! would lift, on each side, with every other input of the condition held (MODEL.md section 5, limit angles).
//!
//! Signs are MODEL.md section 2's: the wind direction is where the wind comes FROM, from the bow, + toward
//! port (90 deg = port beam); ship roll + is starboard side down. A wind from port pushes the helicopter
//! toward starboard, so it loads the starboard-down side.
//!
//! Each grid point is the first roots of both criteria on each side ([`Instant::first_roots`], equal to
//! [`Instant::first_root`] per criterion and side), so the answer is the same as `helideck thresholds` gives for that wind, whatever the grid,
//! the order of evaluation or the number of threads. Points are evaluated in parallel with rayon.

#[cfg(feature = "parallel")]
use rayon::prelude::*;

#[cfg(test)]
use crate::models::helideck::Criterion;
use crate::models::helideck::{Aircraft, Config, DeckState, Instant, Side};

/// The polar grid: `directions` equally spaced from 0 (wind from ahead) round the full circle, and `speeds`
/// equally spaced from 0 to `max_speed_mps` inclusive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub directions: usize,
    pub speeds: usize,
    pub max_speed_mps: f64,
}

impl Grid {
    /// Refuses a grid that cannot describe a polar envelope (fewer than 4 directions or 2 speeds, a speed
    /// range that is not positive and finite); the message names the quantity.
    pub fn validate(&self) -> Result<(), String> {
        if self.directions < 4 {
            return Err(format!("directions = {}: need at least 4 round the circle", self.directions));
        }
        if self.speeds < 2 {
            return Err(format!("speeds = {}: need at least 2 (0 and the maximum)", self.speeds));
        }
        if !(self.max_speed_mps.is_finite() && self.max_speed_mps > 0.0) {
            return Err(format!("maximum speed = {} m/s: must be finite and > 0", self.max_speed_mps));
        }
        Ok(())
    }

    /// Direction step, rad.
    pub fn direction_step_rad(&self) -> f64 {
        std::f64::consts::TAU / self.directions as f64
    }

    /// Speed step, m/s.
    pub fn speed_step_mps(&self) -> f64 {
        self.max_speed_mps / (self.speeds - 1) as f64
    }

    /// Direction `i` (0-based), rad in [0, 2 pi).
    pub fn direction_rad(&self, i: usize) -> f64 {
        i as f64 * self.direction_step_rad()
    }

    /// Speed `j` (0-based), m/s in [0, max].
    pub fn speed_mps(&self, j: usize) -> f64 {
        if j + 1 == self.speeds { self.max_speed_mps } else { j as f64 * self.speed_step_mps() }
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.directions * self.speeds
    }

    /// True for an empty grid (never, once validated).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// First roots of one criterion on each side, signed rad (starboard >= 0, port <= 0); `None` where the
/// criterion is not reached within the 60-deg search bound on that side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SideRolls {
    pub starboard: Option<f64>,
    pub port: Option<f64>,
}

impl SideRolls {
    /// The magnitude on `side` (for [`Side::Both`], the smaller of the two; ties to starboard).
    pub fn magnitude(&self, side: Side) -> Option<f64> {
        let s = self.starboard.map(f64::abs);
        let p = self.port.map(f64::abs);
        match side {
            Side::Starboard => s,
            Side::Port => p,
            Side::Both => match (s, p) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            },
        }
    }
}

/// Which side an allowable roll is read on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SideChoice {
    /// The side the wind loads: starboard down for a wind from port (0 < psi_WS < 180 deg), port down for a
    /// wind from starboard, both sides (the smaller) for a wind from dead ahead or astern or no wind.
    Loaded,
    /// One fixed side, or both (the smaller magnitude: the roll amplitude a ship rolling both ways may reach).
    Fixed(Side),
}

/// The criterion that sets an allowable roll.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limiter {
    Slide,
    Liftoff,
    /// Neither criterion is reached within the search bound.
    None,
}

impl Limiter {
    pub fn name(self) -> &'static str {
        match self {
            Limiter::Slide => "slide",
            Limiter::Liftoff => "liftoff",
            Limiter::None => "none",
        }
    }
}

/// One grid point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Relative wind direction `psi_WS`, rad, where it comes from, + toward port.
    pub direction_rad: f64,
    /// Relative wind speed over the deck, m/s.
    pub speed_mps: f64,
    pub slide: SideRolls,
    pub liftoff: SideRolls,
}

/// The wind's side: `sin(psi_WS)` below this counts as a head or tail wind (or calm).
const BEAM_EPS: f64 = 1e-9;

impl Point {
    /// The side the wind loads (see [`SideChoice::Loaded`]).
    pub fn loaded_side(&self) -> Side {
        let lateral = self.speed_mps * self.direction_rad.sin();
        if lateral > BEAM_EPS {
            Side::Starboard
        } else if lateral < -BEAM_EPS {
            Side::Port
        } else {
            Side::Both
        }
    }

    /// The side `choice` reads at this point.
    pub fn side(&self, choice: SideChoice) -> Side {
        match choice {
            SideChoice::Loaded => self.loaded_side(),
            SideChoice::Fixed(s) => s,
        }
    }

    /// Slide and lift-off magnitudes on `choice`'s side.
    pub fn magnitudes(&self, choice: SideChoice) -> (Option<f64>, Option<f64>) {
        let side = self.side(choice);
        (self.slide.magnitude(side), self.liftoff.magnitude(side))
    }

    /// Allowable roll on `choice`'s side: the smallest magnitude among the slide and lift-off rolls of the
    /// side (of both sides for [`Side::Both`]), the criterion that sets it and the side it lies on
    /// (`None`, [`Limiter::None`] when neither is reached within 60 deg). Ties go to slide, then starboard.
    pub fn allowable(&self, choice: SideChoice) -> (Option<f64>, Limiter, Side) {
        let side = self.side(choice);
        let sides: &[Side] = match side {
            Side::Both => &[Side::Starboard, Side::Port],
            Side::Starboard => &[Side::Starboard],
            Side::Port => &[Side::Port],
        };
        let mut best: (Option<f64>, Limiter, Side) = (None, Limiter::None, sides[0]);
        for &s in sides {
            for (rolls, lim) in [(&self.slide, Limiter::Slide), (&self.liftoff, Limiter::Liftoff)] {
                if let Some(m) = rolls.magnitude(s) {
                    if best.0.is_none_or(|b| m < b) {
                        best = (Some(m), lim, s);
                    }
                }
            }
        }
        best
    }
}

/// The envelope of one condition: the points in direction-major order (`points[i * speeds + j]` is
/// direction `i`, speed `j`).
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    pub grid: Grid,
    pub points: Vec<Point>,
}

impl Envelope {
    /// Direction `i`, speed `j`.
    pub fn at(&self, i: usize, j: usize) -> &Point {
        &self.points[i * self.grid.speeds + j]
    }
}

/// Slide and lift-off first roots on both sides for one wind over the deck of `deck` (whose own roll and
/// wind are replaced).
pub fn point(ac: &Aircraft, cfg: &Config, deck: &DeckState, direction_rad: f64, speed_mps: f64) -> Point {
    let d = DeckState { roll_rad: 0.0, wind_speed_mps: speed_mps, wind_direction_rad: direction_rad, ..*deck };
    let at = Instant::new(ac, cfg, &d);
    let [slide_stbd, liftoff_stbd] = at.first_roots(Side::Starboard);
    let [slide_port, liftoff_port] = at.first_roots(Side::Port);
    Point {
        direction_rad,
        speed_mps,
        slide: SideRolls { starboard: slide_stbd, port: slide_port },
        liftoff: SideRolls { starboard: liftoff_stbd, port: liftoff_port },
    }
}

/// The envelope over `grid` for the condition `cfg`, `deck` (deck roll and wind are the grid's; pitch,
/// rates and accelerations are held). `progress` is called once per finished point, from any thread.
pub fn envelope(ac: &Aircraft, cfg: &Config, deck: &DeckState, grid: &Grid, progress: &(dyn Fn() + Sync)) -> Envelope {
    let indices = 0..grid.len();
    // the order of evaluation does not change a point (module note): sequential without the `parallel` feature
    #[cfg(feature = "parallel")]
    let indices = indices.into_par_iter();
    let points = indices
        .map(|k| {
            let (i, j) = (k / grid.speeds, k % grid.speeds);
            let p = point(ac, cfg, deck, grid.direction_rad(i), grid.speed_mps(j));
            progress();
            p
        })
        .collect();
    Envelope { grid: *grid, points }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> Envelope {
        let ac = Aircraft::sh2f();
        let cfg = Config::reference(ac.friction_efficiency);
        let grid = Grid { directions: 4, speeds: 3, max_speed_mps: 20.0 };
        envelope(&ac, &cfg, &DeckState::default(), &grid, &|| {})
    }

    #[test]
    fn calm_point_equals_the_threshold_search() {
        let ac = Aircraft::sh2f();
        let cfg = Config::reference(ac.friction_efficiency);
        let env = small();
        let calm = Instant::new(&ac, &cfg, &DeckState::default()).first_root(Criterion::Slide, Side::Starboard);
        for i in 0..4 {
            assert_eq!(env.at(i, 0).slide.starboard, calm);
        }
    }

    #[test]
    fn port_wind_loads_starboard_side() {
        let env = small();
        let p = env.at(1, 2); // 90 deg, 20 m/s
        assert_eq!(p.loaded_side(), Side::Starboard);
        assert!(p.slide.starboard.unwrap() < p.slide.port.unwrap().abs());
        assert_eq!(env.at(3, 2).loaded_side(), Side::Port);
        assert_eq!(env.at(0, 2).loaded_side(), Side::Both);
    }

    #[test]
    fn grid_refuses_degenerate_sizes() {
        assert!(Grid { directions: 3, speeds: 5, max_speed_mps: 1.0 }.validate().unwrap_err().contains("directions"));
        assert!(Grid { directions: 8, speeds: 1, max_speed_mps: 1.0 }.validate().unwrap_err().contains("speeds"));
        assert!(Grid { directions: 8, speeds: 2, max_speed_mps: f64::NAN }.validate().is_err());
    }
}
