//! The gear and lashing layout of an aircraft (MODEL.md sections 4 and 10): schema 1's three wheels or
//! schema 2's contact points, their tyres and damping, the lashing points, and from them the contact points
//! and lashings ready for the solve in a configuration.

use nalgebra::Vector3;

use super::Aircraft;
use crate::models::helideck::conditions::Config;
use crate::models::helideck::frames::STANDARD_GRAVITY;
use crate::models::helideck::gear::{self, Gear, GearSet, LashSet, Lashing, MAX_GEAR, MAX_LASHING, Tyre};
use crate::models::helideck::slide::SlideCriterion;

/// The wheels of a schema-1 (three-wheel) layout: the index of each in every per-gear array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Wheel {
    Right = 0,
    Left = 1,
    Tail = 2,
}

impl Wheel {
    pub const ALL: [Wheel; 3] = [Wheel::Right, Wheel::Left, Wheel::Tail];

    /// The FMU's `liftoff.wheel` code: 1 right, 2 left, 3 tail.
    pub fn code(self) -> i32 {
        self as i32 + 1
    }

    pub fn name(self) -> &'static str {
        match self {
            Wheel::Right => "right",
            Wheel::Left => "left",
            Wheel::Tail => "tail",
        }
    }
}

/// Schema 1's three wheels from four numbers (MODEL.md section 4): right `(a, -t, -h)`, left `(a, +t, -h)`,
/// tail `(-b, 0, -h)`, `b = wb - a`, preloads by the lever rule.
#[derive(Debug, Clone, PartialEq)]
pub struct ThreeWheel {
    pub half_track_m: f64,
    pub wheelbase_m: f64,
    /// `a`: main gear ahead of the c.g.
    pub main_ahead_m: f64,
    /// `h`: c.g. above the deck, gear loaded.
    pub cg_height_m: f64,
    pub main_stiffness_npm: Vector3<f64>,
    /// Tail gear stiffness with the wheel locked; castoring zeroes kx and ky.
    pub tail_stiffness_npm: Vector3<f64>,
    /// (cx, cy, cz) of each main gear and of the tail gear when the file gives them (dynamic mode;
    /// [`default_damping`] otherwise).
    pub main_damping_nspm: Option<Vector3<f64>>,
    pub tail_damping_nspm: Option<Vector3<f64>>,
}

impl ThreeWheel {
    /// `b = wb - a`: tail gear behind the c.g.
    pub fn tail_behind_m(&self) -> f64 {
        self.wheelbase_m - self.main_ahead_m
    }
}

/// One contact point of a schema-2 file (MODEL.md section 10), body axes about the c.g. in the level static
/// state.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPoint {
    pub name: String,
    pub point_m: Vector3<f64>,
    /// (kx, ky, kz) as the file gives them, before the tyre law.
    pub stiffness_npm: Vector3<f64>,
    /// (cx, cy, cz), N/(m/s): the dynamic mode's tyre and oleo damping, when the file gives it
    /// ([`default_damping`] otherwise).
    pub damping_nspm: Option<Vector3<f64>>,
    pub tyre: Tyre,
}

/// A schema-2 layout: the points and each one's level-deck share of the weight.
#[derive(Debug, Clone, PartialEq)]
pub struct PointLayout {
    pub points: Vec<ContactPoint>,
    /// `F0_i / W` from [`gear::static_preloads`].
    pub shares: [f64; MAX_GEAR],
    /// c.g. above the deck plane of the contact points.
    pub cg_height_m: f64,
}

/// How the gear is described.
#[derive(Debug, Clone, PartialEq)]
pub enum GearLayout {
    ThreeWheel(ThreeWheel),
    Points(PointLayout),
}

/// The axes a lashing's deck point is given in (MODEL.md section 10, `deck_point_axes` of the file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DeckPointAxes {
    /// The helicopter's axes at its parking heading (the default): the crew lashes to the deck rings
    /// nearest the aircraft as it stands, so the lashing's geometry relative to the aircraft is the same at
    /// every `aircraft.heading`.
    Aircraft,
    /// The deck's axes: the ring stays where it is on the deck when the heading changes.
    Deck,
}

impl DeckPointAxes {
    pub fn parse(s: &str) -> Option<DeckPointAxes> {
        match s {
            "aircraft" => Some(DeckPointAxes::Aircraft),
            "deck" => Some(DeckPointAxes::Deck),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            DeckPointAxes::Aircraft => "aircraft",
            DeckPointAxes::Deck => "deck",
        }
    }
}

/// One lashing as the file gives it (MODEL.md section 10).
#[derive(Debug, Clone, PartialEq)]
pub struct LashingPoint {
    pub name: String,
    /// Body axes from the c.g.
    pub aircraft_point_m: Vector3<f64>,
    /// From the deck point below the c.g. in the level static state, in the axes `deck_point_axes` says:
    /// the helicopter's at its parking heading (x forward, y to port, z up) or the deck's.
    pub deck_point_m: Vector3<f64>,
    pub deck_point_axes: DeckPointAxes,
    pub stiffness_npm: f64,
    pub pretension_n: f64,
    pub breaking_load_n: f64,
}
/// estimate for helicopter oleo-pneumatic gear (about 0.3 of critical in the heave mode).
pub const DEFAULT_OLEO_DAMPING_RATIO: f64 = 0.3;
/// Fraction of critical damping of the default tyre (in-plane) damping: an estimate (about 0.05 for tyres).
pub const DEFAULT_TYRE_DAMPING_RATIO: f64 = 0.05;

/// The documented default damping of a gear whose file gives none (MODEL.md section 9, estimates):
/// `c = 2 zeta sqrt(k m)` per axis with `m = F0 / g` the mass the gear carries in the level static state,
/// `zeta` [`DEFAULT_TYRE_DAMPING_RATIO`] for the tyre axes and [`DEFAULT_OLEO_DAMPING_RATIO`] for the oleo.
pub fn default_damping(stiffness_npm: &Vector3<f64>, preload_n: f64) -> Vector3<f64> {
    let m = preload_n.max(0.0) / STANDARD_GRAVITY;
    let c = |zeta: f64, k: f64| 2.0 * zeta * (k * m).sqrt();
    Vector3::new(
        c(DEFAULT_TYRE_DAMPING_RATIO, stiffness_npm.x),
        c(DEFAULT_TYRE_DAMPING_RATIO, stiffness_npm.y),
        c(DEFAULT_OLEO_DAMPING_RATIO, stiffness_npm.z),
    )
}

/// The field and message of an error in the `[[gear]]` or `[[lashing]]` table `item` (`gear[2]`): a missing
/// or unknown key named in the field (`gear[2].position`), anything else on the table itself.
impl Aircraft {
    /// Schema 1's three-wheel description, when the file is schema 1.
    pub fn three_wheel(&self) -> Option<&ThreeWheel> {
        match &self.layout {
            GearLayout::ThreeWheel(t) => Some(t),
            GearLayout::Points(_) => None,
        }
    }

    /// Schema 1's three-wheel description, to change it (calibration, tests).
    pub fn three_wheel_mut(&mut self) -> Option<&mut ThreeWheel> {
        match &mut self.layout {
            GearLayout::ThreeWheel(t) => Some(t),
            GearLayout::Points(_) => None,
        }
    }

    /// `h`: c.g. above the deck in the level static state.
    pub fn cg_height_m(&self) -> f64 {
        match &self.layout {
            GearLayout::ThreeWheel(t) => t.cg_height_m,
            GearLayout::Points(p) => p.cg_height_m,
        }
    }

    /// How many contact points.
    pub fn gear_count(&self) -> usize {
        match &self.layout {
            GearLayout::ThreeWheel(_) => 3,
            GearLayout::Points(p) => p.points.len(),
        }
    }

    /// The name of contact point `i` (FMU variables `gear.<name>.*`).
    pub fn gear_name(&self, i: usize) -> &str {
        match &self.layout {
            GearLayout::ThreeWheel(_) => Wheel::ALL[i].name(),
            GearLayout::Points(p) => &p.points[i].name,
        }
    }

    /// Every contact point's name, in file order.
    pub fn gear_names(&self) -> Vec<&str> {
        (0..self.gear_count()).map(|i| self.gear_name(i)).collect()
    }

    /// Every lashing's name, in file order.
    pub fn lashing_names(&self) -> Vec<&str> {
        self.lashings.iter().map(|l| l.name.as_str()).collect()
    }

    /// Damping of contact point `i` (cx, cy, cz), N/(m/s), before the tyre law: the file's, or
    /// [`default_damping`] of its stiffness and level-deck preload when the file gives none.
    pub fn gear_damping_nspm(&self, i: usize) -> Vector3<f64> {
        let given = match &self.layout {
            GearLayout::ThreeWheel(tw) if i < 2 => tw.main_damping_nspm,
            GearLayout::ThreeWheel(tw) => tw.tail_damping_nspm,
            GearLayout::Points(p) => p.points[i].damping_nspm,
        };
        given.unwrap_or_else(|| {
            let k = match &self.layout {
                GearLayout::ThreeWheel(tw) if i < 2 => tw.main_stiffness_npm,
                GearLayout::ThreeWheel(tw) => tw.tail_stiffness_npm,
                GearLayout::Points(p) => p.points[i].stiffness_npm,
            };
            default_damping(&k, self.gears(true)[i].preload_n)
        })
    }

    /// Whether the file gives contact point `i`'s damping (else [`default_damping`] applies).
    pub fn gear_damping_given(&self, i: usize) -> bool {
        match &self.layout {
            GearLayout::ThreeWheel(tw) if i < 2 => tw.main_damping_nspm.is_some(),
            GearLayout::ThreeWheel(tw) => tw.tail_damping_nspm.is_some(),
            GearLayout::Points(p) => p.points[i].damping_nspm.is_some(),
        }
    }

    /// The slide criterion in force under `cfg`: the configuration's `slide.criterion` when set, else this
    /// file's.
    pub fn slide_criterion_in(&self, cfg: &Config) -> SlideCriterion {
        cfg.slide_criterion.unwrap_or(self.slide_criterion)
    }

    /// The tyre law of contact point `i` (schema 1: braked mains, a locked tail wheel).
    pub fn gear_tyre(&self, i: usize) -> Tyre {
        match &self.layout {
            GearLayout::ThreeWheel(_) if i < 2 => Tyre::Braked,
            GearLayout::ThreeWheel(_) => Tyre::Locked,
            GearLayout::Points(p) => p.points[i].tyre,
        }
    }

    /// The contact points ready for the solve, in file order; `lock_engaged` is `tailWheel.locked`
    /// (MODEL.md section 4; for schema 2, the `locked` tyres).
    pub fn gears(&self, lock_engaged: bool) -> GearSet {
        match &self.layout {
            GearLayout::ThreeWheel(tw) => {
                let (a, b, t, h) = (tw.main_ahead_m, tw.tail_behind_m(), tw.half_track_m, tw.cg_height_m);
                let w = self.weight_n;
                let wb = tw.wheelbase_m;
                let tail_k =
                    if lock_engaged { tw.tail_stiffness_npm } else { Vector3::new(0.0, 0.0, tw.tail_stiffness_npm.z) };
                GearSet::new(&[
                    Gear {
                        point_m: Vector3::new(a, -t, -h),
                        stiffness_npm: tw.main_stiffness_npm,
                        preload_n: w * b / (2.0 * wb),
                    },
                    Gear {
                        point_m: Vector3::new(a, t, -h),
                        stiffness_npm: tw.main_stiffness_npm,
                        preload_n: w * b / (2.0 * wb),
                    },
                    Gear { point_m: Vector3::new(-b, 0.0, -h), stiffness_npm: tail_k, preload_n: w * a / wb },
                ])
            }
            GearLayout::Points(pl) => {
                let mut g =
                    [Gear { point_m: Vector3::zeros(), stiffness_npm: Vector3::zeros(), preload_n: 0.0 }; MAX_GEAR];
                for (i, p) in pl.points.iter().enumerate() {
                    g[i] = Gear {
                        point_m: p.point_m,
                        stiffness_npm: p.tyre.stiffness(p.stiffness_npm, lock_engaged),
                        preload_n: pl.shares[i] * self.weight_n,
                    };
                }
                GearSet::new(&g[..pl.points.len()])
            }
        }
    }

    /// The contact points of a configuration: [`Aircraft::gears`] with, when lashed, the lashings'
    /// pretension in the preloads ([`gear::lashed_preloads`]).
    pub fn gear_set(&self, cfg: &Config) -> GearSet {
        let mut g = self.gears(cfg.tail_wheel_locked);
        if cfg.lashed {
            gear::lashed_preloads(&mut g, &self.lashing_set(true, cfg.heading_rad), self.weight_n);
        }
        g
    }

    /// A lashing's deck point relative to the c.g. in H axes for the helicopter at `heading_rad` on the deck,
    /// the deck `h` below the c.g. (MODEL.md section 10): given in the aircraft's axes it turns with the
    /// helicopter (the heading does not enter); given in deck axes it stays on the deck,
    /// `v_H = Rz(psi_AS)^T v_D` (MODEL.md section 2). Both modes build their lashings from this point.
    pub fn deck_point_h(&self, l: &LashingPoint, heading_rad: f64) -> Vector3<f64> {
        let d = l.deck_point_m;
        let h = self.cg_height_m();
        match l.deck_point_axes {
            DeckPointAxes::Aircraft => Vector3::new(d.x, d.y, d.z - h),
            DeckPointAxes::Deck => {
                let (s, c) = heading_rad.sin_cos();
                Vector3::new(c * d.x + s * d.y, -s * d.x + c * d.y, d.z - h)
            }
        }
    }

    /// The lashings ready for the solve at this heading (empty unless `lashed`), MODEL.md section 10.
    pub fn lashing_set(&self, lashed: bool, heading_rad: f64) -> LashSet {
        if !lashed || self.lashings.is_empty() {
            return LashSet::EMPTY;
        }
        let mut out = [Lashing {
            point_m: Vector3::zeros(),
            direction: Vector3::zeros(),
            stiffness_npm: 0.0,
            pretension_n: 0.0,
            breaking_load_n: 1.0,
        }; MAX_LASHING];
        for (o, l) in out.iter_mut().zip(&self.lashings) {
            let span = self.deck_point_h(l, heading_rad) - l.aircraft_point_m;
            *o = Lashing {
                point_m: l.aircraft_point_m,
                direction: span / span.norm(),
                stiffness_npm: l.stiffness_npm,
                pretension_n: l.pretension_n,
                breaking_load_n: l.breaking_load_n,
            };
        }
        LashSet::new(&out[..self.lashings.len()])
    }
}
