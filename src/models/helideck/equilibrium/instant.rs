//! A configuration's support and one instant prepared on it (MODEL.md sections 3-4): everything about an
//! instant that does not depend on the helicopter's rotation `r`, prepared once. [`Instant`] is the model's
//! entry object: its solves are in [`super::solve`](mod@super::solve), its criteria (assessment, margins, lift-off onset) in
//! [`crate::models::helideck::criteria`], its limit angles in [`crate::models::helideck::limits`].

use nalgebra::Vector3;

use crate::models::helideck::aero::{AeroInputs, RotorSet, RotorState, aero_load};
use crate::models::helideck::aircraft::Aircraft;
use crate::models::helideck::conditions::{Config, DeckState};
use crate::models::helideck::frames::{DeckFrame, STANDARD_GRAVITY};
use crate::models::helideck::gear::{self, GearSet, LashSet};

use super::Blocks;

/// Gravity and ship-motion inertia at the c.g., H axes (MODEL.md section 3):
/// `F = W Rz^T [ g_D - a_cg / g ]`, `a_cg = a_deck + alpha x r_s + omega x (omega x r_s)`,
/// `M = -I Rz^T alpha`.
pub fn inertial_load(ac: &Aircraft, cfg: &Config, deck: &DeckState, frame: &DeckFrame) -> (Vector3<f64>, Vector3<f64>) {
    let omega = Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0);
    let alpha = Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0);
    let r_s = cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m());
    let a_cg = deck.accel_deck_mps2 + alpha.cross(&r_s) + omega.cross(&omega.cross(&r_s));
    let gravity_h = -frame.up_h();
    let force = ac.weight_n * (gravity_h - frame.d_to_h * a_cg / STANDARD_GRAVITY);
    let moment = -(ac.inertia_matrix() * (frame.d_to_h * alpha));
    (force, moment)
}

/// The contact points, lashings and stiffness blocks of one configuration (MODEL.md sections 4 and 10):
/// everything of an [`Instant`] that depends on the aircraft and the configuration (`tailWheel.locked`,
/// lashed, heading) but not on the deck state. Built once and borrowed by every instant of that
/// configuration ([`Instant::on`]): the FMU's stepping core keeps one per configuration. An instant on it
/// equals one from [`Instant::new`] bit for bit (the same functions of the same values).
#[derive(Debug, Clone, Copy)]
pub struct Support {
    pub gears: GearSet,
    /// The lashings in force (empty unless the configuration is lashed).
    pub lashings: LashSet,
    /// Every contact point and every lashing: where each solve starts.
    pub blocks: Blocks,
}

impl Support {
    pub fn new(ac: &Aircraft, cfg: &Config) -> Support {
        let gears = ac.gear_set(cfg);
        let lashings = ac.lashing_set(cfg.lashed, cfg.heading_rad);
        let blocks = Blocks::new(&gears, gear::all(gears.len()), &lashings, gear::all(lashings.len()));
        Support { gears, lashings, blocks }
    }

    /// The parts of the configuration a support depends on, for a cache: equal keys give equal supports
    /// for the same aircraft.
    pub fn key(cfg: &Config) -> (bool, bool, u64) {
        (cfg.tail_wheel_locked, cfg.lashed, cfg.heading_rad.to_bits())
    }
}

/// An instant's support: built for it, or borrowed from a cache or from the instant it was rolled from.
/// A built one is boxed (one allocation by [`Instant::new`]; [`Instant::on`] and [`Instant::rolled`]
/// allocate nothing), so that an instant stays a few hundred bytes: inline, every instant on the stepping
/// core's stack would carry a kilobyte and a half whatever its support.
#[derive(Debug, Clone)]
enum Held<'a> {
    Built(Box<Support>),
    Kept(&'a Support),
}

/// One instant of the model, prepared once (MODEL.md sections 3-5): the aircraft, the configuration and
/// the deck state, with the configuration's [`Support`] and everything about the instant that does not
/// depend on the helicopter's rotation `r` (gravity and ship-motion inertia, the aerodynamic inputs).
/// Every answer about the instant comes from it: the equilibrium ([`Instant::solve`], one-sided contact),
/// the criteria ([`Instant::assess`], [`Instant::margins`], [`Instant::onset`]) and the limit angles
/// ([`Instant::limits`], [`Instant::first_root`]). A step of the FMU prepares one and asks it everything.
///
/// ```
/// use helideck::models::helideck::{Aircraft, Config, DeckState, Instant, Status};
/// let ac = Aircraft::sh2f();
/// let cfg = Config::reference(ac.friction_efficiency);
/// let at = Instant::new(&ac, &cfg, &DeckState { roll_rad: 0.1, ..Default::default() });
/// assert_eq!(at.assess().status, Status::Secure);
/// assert!(at.limits(None).slide_roll_rad > 0.1);
/// ```
#[derive(Debug, Clone)]
pub struct Instant<'a> {
    ac: &'a Aircraft,
    cfg: &'a Config,
    deck: DeckState,
    support: Held<'a>,
    inertial_force_n: Vector3<f64>,
    inertial_moment_nm: Vector3<f64>,
    aero: AeroInputs<'a>,
    has_air: bool,
    /// The air velocity over the deck in E ([`air_e`]), which does not change with the roll.
    air_e_mps: Vector3<f64>,
}

impl<'a> Instant<'a> {
    /// The instant `deck` of `ac` in `cfg`, with the configuration's support built for it (boxed: the one
    /// allocation of an instant).
    pub fn new(ac: &'a Aircraft, cfg: &'a Config, deck: &DeckState) -> Instant<'a> {
        let (inertial_force_n, inertial_moment_nm, aero, has_air, air_e_mps) = instant_parts(ac, cfg, deck);
        Instant {
            ac,
            cfg,
            deck: *deck,
            support: Held::Built(Box::new(Support::new(ac, cfg))),
            inertial_force_n,
            inertial_moment_nm,
            aero,
            has_air,
            air_e_mps,
        }
    }

    /// The instant `deck` on a support built for this configuration ([`Support::new`]`(ac, cfg)`, kept
    /// between instants): equal field for field to [`Instant::new`], borrowing the gear instead of building
    /// it.
    pub fn on(support: &'a Support, ac: &'a Aircraft, cfg: &'a Config, deck: &DeckState) -> Instant<'a> {
        // (the fields written in place: a support passed by value would be a kilobyte copied)
        let (inertial_force_n, inertial_moment_nm, aero, has_air, air_e_mps) = instant_parts(ac, cfg, deck);
        Instant {
            ac,
            cfg,
            deck: *deck,
            support: Held::Kept(support),
            inertial_force_n,
            inertial_moment_nm,
            aero,
            has_air,
            air_e_mps,
        }
    }

    /// The same instant at another ship roll, on the same support, equal field for field to
    /// `Instant::new(ac, cfg, &DeckState { roll_rad, ..deck })`: only the roll-dependent parts (frame,
    /// gravity and inertia, the air velocity and the vertical in H) are recomputed, by the same functions in
    /// the same order, so a solve from either is bit-identical. Used by the lift-off onset and the limit
    /// search (MODEL.md section 5).
    pub fn rolled(&self, roll_rad: f64) -> Instant<'_> {
        let deck = DeckState { roll_rad, ..self.deck };
        let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, self.cfg.heading_rad);
        let (inertial_force_n, inertial_moment_nm) = inertial_load(self.ac, self.cfg, &deck, &frame);
        let mut aero = self.aero;
        aero.air_h_mps = frame.e_to_h * self.air_e_mps;
        aero.up_h = frame.up_h();
        Instant {
            ac: self.ac,
            cfg: self.cfg,
            deck,
            support: Held::Kept(self.support()),
            inertial_force_n,
            inertial_moment_nm,
            aero,
            has_air: self.has_air,
            air_e_mps: self.air_e_mps,
        }
    }

    pub fn aircraft(&self) -> &'a Aircraft {
        self.ac
    }

    pub fn config(&self) -> &'a Config {
        self.cfg
    }

    /// The deck state this instant is prepared at.
    pub fn deck(&self) -> &DeckState {
        &self.deck
    }

    /// The configuration's contact points, lashings and stiffness blocks.
    pub fn support(&self) -> &Support {
        match &self.support {
            Held::Built(s) => s,
            Held::Kept(s) => s,
        }
    }

    /// The contact points of the configuration (file order).
    pub fn gears(&self) -> &GearSet {
        &self.support().gears
    }

    /// The lashings in force (empty unless the configuration is lashed).
    pub fn lashings(&self) -> &LashSet {
        &self.support().lashings
    }

    /// Gravity and ship-motion inertia at the c.g. ([`inertial_load`]), N and N m, H axes.
    pub fn inertial_load(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.inertial_force_n, self.inertial_moment_nm)
    }

    /// The aerodynamic inputs (air over the deck in H, the rotor, the vertical).
    pub fn aero(&self) -> &AeroInputs<'a> {
        &self.aero
    }

    /// Whether the instant has aerodynamic loads to iterate on ([`has_air`]).
    pub fn has_air(&self) -> bool {
        self.has_air
    }

    /// The applied load at the helicopter's rotation `r`: gravity and inertia, and the aerodynamics when
    /// there is air.
    pub(super) fn loads(&self, r: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        if self.has_air {
            let (fa, ma) = aero_load(&self.aero, r);
            (self.inertial_force_n + fa, self.inertial_moment_nm + ma)
        } else {
            (self.inertial_force_n, self.inertial_moment_nm)
        }
    }
}

/// The parts of an instant that depend on the deck state: gravity and inertia, the aerodynamic inputs,
/// whether there is air to iterate on, and the air velocity over the deck in E.
fn instant_parts<'a>(
    ac: &'a Aircraft,
    cfg: &Config,
    deck: &DeckState,
) -> (Vector3<f64>, Vector3<f64>, AeroInputs<'a>, bool, Vector3<f64>) {
    let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, cfg.heading_rad);
    let (inertial_force_n, inertial_moment_nm) = inertial_load(ac, cfg, deck, &frame);
    let air_e_mps = air_e(deck);
    let rotor = match cfg.rotor {
        RotorState::Turning => RotorSet::Turning { rotor: &ac.turning, thrust_n: deck.rotor_thrust_n },
        RotorState::Stopped => RotorSet::Stopped { table: &ac.stopped, blade_azimuth_rad: cfg.blade_azimuth_rad },
        RotorState::Folded => RotorSet::Folded { table: &ac.folded },
    };
    let aero = AeroInputs {
        fuselage_side_area_m2: ac.fuselage_side_area_m2,
        fuselage_drag_area_m2: ac.fuselage_drag_area_m2,
        fuselage_height_m: ac.fuselage_height_m,
        fuselage_table: ac.fuselage_table.as_ref(),
        density_kgpm3: ac.air_density_kgpm3,
        rotor,
        air_h_mps: frame.e_to_h * air_e_mps,
        up_h: frame.up_h(),
        pitch_rate_radps: deck.pitch_rate_radps,
    };
    (inertial_force_n, inertial_moment_nm, aero, has_air(cfg, deck), air_e_mps)
}

/// Air velocity over the deck in E: `v_E = -V (cos psi_WS, sin psi_WS, 0)` (roll-independent).
fn air_e(deck: &DeckState) -> Vector3<f64> {
    let (sw, cw) = deck.wind_direction_rad.sin_cos();
    -deck.wind_speed_mps * Vector3::new(cw, sw, 0.0)
}

/// Whether an instant has aerodynamic loads to iterate on: wind over the deck, or thrust of a turning rotor.
pub fn has_air(cfg: &Config, deck: &DeckState) -> bool {
    let thrust = matches!(cfg.rotor, RotorState::Turning) && deck.rotor_thrust_n != 0.0;
    deck.wind_speed_mps != 0.0 || thrust
}
