//! The dynamic mode (MODEL.md section 9): what happens after the verdict. The helicopter is a rigid body on
//! its gear springs and oleo dampers, tyres that stick and slip, and its lashings, moving over a deck that
//! rolls, pitches and accelerates; same data, frames and loads as the quasi-steady model.
//!
//! # State (relative to the deck; H axes, the deck frame turned by the helicopter's heading)
//! - `u`, `v`: c.g. displacement from its level-deck static position and its velocity over the deck;
//! - attitude of B relative to H as a unit quaternion (`v_H = R v_B`, no small-angle limit);
//! - `Omega`: the helicopter's absolute angular velocity, body axes (so Euler's equations hold as written);
//! - for each tyre the anchor of its contact patch on the deck (the tyre deflection is the contact point's
//!   in-plane position less the anchor);
//! - which wheels touched the deck and which tyres slipped at the last evaluation, the lashings broken, and
//!   the work done by the dampers and the tyres (the energy balance of the checks).
//!
//! # Equations
//! `m dv/dt = F_gear + F_lash + F_aero + m g_H - m [a_deck + alpha x r + omega x (omega x r) + 2 omega x v]`
//! with `r = r_s + u` the c.g. from the motion-measurement point and `omega, alpha` the deck's angular rate
//! and acceleration (MODEL.md section 3), all in H axes; `I dOmega/dt = M_B - Omega x I Omega` about the
//! c.g. in body axes; `dq/dt = q (0, w) / 2` with `w = Omega - R^T omega` the rate relative to the deck.
//!
//! - Gear `i` at body point `p_i` (the loaded contact point of the level static state): its point is
//!   `P_i = u + R p_i`; its compression normal to the deck `d_i = d0_i - (P_i,z - p_i,z)`, `d0_i = F0_i / kz_i`
//!   (so the level static state carries exactly the preloads of MODEL.md section 4);
//!   `N_i = max(0, kz_i d_i + cz_i d_i')` when `d_i > 0`, else 0 (the wheel is off the deck).
//! - Tyre (elasto-plastic): deflection `s = P_i,xy - anchor`; the elastic force `-K_t s` is held to
//!   `mu_d N_i` (`mu_d = eta mu`) by moving the anchor (the patch slips); the total `-(K_t s + C_t s')` is
//!   limited to `mu_d N_i` as well. Braked tyres hold both axes, locked ones only sideways, castoring none.
//!   A tyre slips in a step when its patch moved or its force reached the limit.
//! - Lashing: `T = t0 + k (L - L0)` for the chain's exact length `L` from the aircraft point to its deck
//!   point, never below 0 (slack); past its breaking load it breaks (latched).
//! - Aerodynamics: MODEL.md section 3 with the air velocity relative to the moving helicopter (`wind - v`) and
//!   the exact attitude.
//!
//! # Integration
//! Velocity Verlet (kick, drift, kick) with one force evaluation per internal step; velocity-dependent forces
//! (dampers, tyre damping, Coriolis) take the half-step velocity. The communication step `h` is cut into
//! `n = ceil(h / dynamic.stepSize)` equal steps; inputs hold over it; nothing is allocated and the same calls
//! give the same bits. Second order: the bounded energy error scales with `(w dt)^2`.
//!
//! # Events
//! - A wheel is on the deck while `d_i > 0`. Lift-off: a wheel off while another is on.
//! - Gross sliding: every holding tyre on the deck slipping (the lightly loaded uphill tyre slips much
//!   earlier: partial slip, reported per tyre, not called sliding).
//! - Tipped over (latched): a wheel off the deck and the line of the applied load (gravity, ship-motion
//!   inertia and aerodynamics) through the c.g. meeting the deck plane beyond the line of the wheels still on
//!   it, away from the lifted ones. The state then freezes and the outputs hold.

use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector2, Vector3, Vector6};
use std::ops::AddAssign;

use super::aero::{AeroInputs, aero_load_rotated};
use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};
use super::criteria::{MARGIN_FLOOR, Status};
use super::equilibrium::{Prepared, Support, instant_parts};
use super::frames::{DeckFrame, STANDARD_GRAVITY, skew};
use super::gear::{self, MAX_GEAR, MAX_LASHING, Mask};

/// Default internal step, s (INTERFACE.md: chosen, <= 0.002). The stiffest SH-2F mode is about 35 rad/s,
/// so `w dt` is 0.07; halving it changes a sea-state-6 slide distance by far less than 1 %
/// (tests/dynamic.rs).
pub const DEFAULT_STEP_S: f64 = 0.002;
/// Declared range of `dynamic.stepSize`, s: below 1 us a communication step costs millions of evaluations;
/// above 10 ms the fastest gear and tyre modes are no longer resolved.
pub const STEP_RANGE_S: (f64, f64) = (1e-6, 0.01);
/// Declared range of `landing.sinkRate`, m/s: 0 (start at rest) to 10 m/s, far past any gear's design sink
/// rate (about 3-4 m/s for naval helicopters) and still representable by the springs.
pub const SINK_RATE_RANGE_MPS: (f64, f64) = (0.0, 10.0);
/// An internal step is refused when `dt w` exceeds this for the stiffest mode's Gershgorin bound `w` (the
/// Verlet scheme is stable to `w dt < 2`; the bound is conservative).
pub const STABILITY_FACTOR: f64 = 1.0;
/// The default internal step of an aircraft is `min(DEFAULT_STEP_S, STEP_FRACTION / w_max)` ([`default_step_s`]),
/// `w_max` of its stiffest configuration (lashed, when it has lashings): `w dt <= 1/8`, about 50 steps per
/// period of the fastest mode, for every configuration. The SH-2F's 0.002 s is 0.119 of its lashed limit
/// 0.0168 s (0.068 of its free 0.0296 s), so it keeps 0.002 s bit for bit (1/8 of 0.0168 s is 0.0021 s).
pub const STEP_FRACTION: f64 = 0.125;
/// A locked tyre whose contact point moves along its rolling axis (H x) faster than this, and faster than
/// it moves sideways, is rolling, not holding (MODEL.md section 9). Estimate: 1 cm/s is ten times the
/// contact points' speed in the elastic rocking of a stuck SH-2F in sea state 6 fore-aft (about 1 mm/s),
/// and a slow-ramp slide passes it within 0.2 deg of deck angle after its onset (tests/dynamic.rs).
pub const ROLL_SPEED_MPS: f64 = 0.01;
/// With no tyre on the deck able to hold (all castoring or rolling), the helicopter is sliding once its
/// c.g. moves over the deck faster than this (the same estimate as [`ROLL_SPEED_MPS`]).
pub const DRIFT_SPEED_MPS: f64 = 0.01;
/// Declared range of the deck-edge distances, m: from 1 cm (a landing spot at an edge) to 500 m (the
/// spot offsets' range, longer than any ship). Non-positive distances mean nothing and are refused.
pub const EDGE_RANGE_M: (f64, f64) = (0.01, 500.0);

/// The landing spot's distances to the flight deck's edges, m, deck axes (the FMU's `deck.edgeForward`,
/// `deck.edgeAft`, `deck.edgePort`, `deck.edgeStarboard`). The landing spot is the deck point below the
/// c.g. in its level static state; a wheel's contact point past an edge is off the deck (status 5 in the
/// dynamic mode). MODEL.md section 9.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckEdges {
    /// To the hangar face (deck +x).
    pub forward_m: f64,
    /// To the aft edge (deck -x).
    pub aft_m: f64,
    /// To the port edge (deck +y).
    pub port_m: f64,
    /// To the starboard edge (deck -y).
    pub starboard_m: f64,
}

impl DeckEdges {
    /// A frigate's flight deck, estimates: about 20-25 m long and 13-15 m wide, hangar door forward, safety
    /// nets at the edges (issue 19); the spot (the deck's landing circle) about 10 m aft of the hangar face on
    /// a 22 m deck, on the centre line of a 14 m wide deck.
    pub const FRIGATE: DeckEdges = DeckEdges { forward_m: 10.0, aft_m: 12.0, port_m: 7.0, starboard_m: 7.0 };

    // `validate` (each distance within [`EDGE_RANGE_M`]) is the field declaration's (super::conditions).

    /// The distance in the deck plane from a point (H x, y relative to the landing spot, m) to the nearest
    /// edge, m: negative past an edge. The heading `psi` turns H into deck axes (`x_D = Rz(psi) x_H`).
    pub fn margin(&self, heading_rad: f64, p_h: Vector2<f64>) -> f64 {
        let (s, c) = heading_rad.sin_cos();
        let (x, y) = (c * p_h.x - s * p_h.y, s * p_h.x + c * p_h.y);
        (self.forward_m - x).min(self.aft_m + x).min(self.port_m - y).min(self.starboard_m + y)
    }

    /// The least [`DeckEdges::margin`] over `points` (`f64::INFINITY` for none).
    pub fn least_margin(&self, heading_rad: f64, points: impl Iterator<Item = Vector2<f64>>) -> f64 {
        points.map(|p| self.margin(heading_rad, p)).fold(f64::INFINITY, f64::min)
    }
}

impl Default for DeckEdges {
    fn default() -> DeckEdges {
        DeckEdges::FRIGATE
    }
}

/// The default internal step this aircraft's gear can take, s: `min(DEFAULT_STEP_S, STEP_FRACTION *
/// step_limit)` with the step limit `1 / w_max` of its stiffest configuration (tail wheel locked or
/// castoring, lashed or not, heading 0, level still deck, the data file's mass), never below the declared
/// range. The per-aircraft FMU's `dynamic.stepSize` start value and `simulate --mode dynamic`'s default.
pub fn default_step_s(ac: &Aircraft) -> f64 {
    let base = Config::reference(ac.friction_efficiency);
    let deck = DeckState::default();
    let limit = [(true, false), (false, false), (true, true), (false, true)]
        .into_iter()
        .map(|(locked, lashed)| {
            Plant::new(ac, &Config { tail_wheel_locked: locked, lashed, ..base }, &deck).step_limit_s()
        })
        .fold(f64::INFINITY, f64::min);
    DEFAULT_STEP_S.min(STEP_FRACTION * limit).max(STEP_RANGE_S.0)
}

/// The dynamic mode's parameters (the FMU's `dynamic.stepSize`, `landing.sinkRate`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicParams {
    /// Longest internal step, s.
    pub step_s: f64,
    /// > 0: start with the wheels just touching, the c.g. closing on the deck at this speed (m/s).
    pub sink_rate_mps: f64,
}

// `DynamicParams::validate` (the step and sink rate within their declared ranges) is the field
// declaration's (super::conditions).

impl Default for DynamicParams {
    fn default() -> DynamicParams {
        DynamicParams { step_s: DEFAULT_STEP_S, sink_rate_mps: 0.0 }
    }
}

/// The helicopter's motion over the deck and what it remembers (a plain copyable value; part of an FMU state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicState {
    /// False until the first step sets the initial state from its inputs.
    pub started: bool,
    /// Tipped over (latched): the state no longer moves.
    pub tipped: bool,
    /// A wheel past a deck edge (latched): the state no longer moves.
    pub off_deck: bool,
    /// Time since the start, s.
    pub elapsed_s: f64,
    /// `u`: c.g. displacement from its level-deck static position, H axes, m.
    pub displacement_m: Vector3<f64>,
    /// `v`: c.g. velocity over the deck, H axes, m/s.
    pub velocity_mps: Vector3<f64>,
    /// B relative to H (`v_H = R v_B`).
    pub attitude: UnitQuaternion<f64>,
    /// Absolute angular velocity of the helicopter, body axes, rad/s.
    pub omega_b_radps: Vector3<f64>,
    /// Contact-patch anchors in the deck plane (H x, y), m, file order.
    pub anchor_m: [Vector2<f64>; MAX_GEAR],
    /// Wheels on the deck at the last evaluation.
    pub contact: Mask,
    /// Tyres that slipped at the last evaluation (the last internal step).
    pub slipping: Mask,
    /// Tyres that slipped in any internal step of the last communication step (what `gear.*.slipping` reports).
    pub slipped: Mask,
    /// Tyres on the deck that do not hold in the direction their contact point moves at the last evaluation:
    /// locked tyres rolling along their axis, castoring tyres moving ([`ROLL_SPEED_MPS`]).
    pub rolling: Mask,
    /// Gross sliding at the last evaluation (MODEL.md section 9).
    pub gross_slide: bool,
    /// Lashings broken (latched).
    pub broken: Mask,
    /// The wheel that left the deck first while the others stayed (cleared when all are down again).
    pub first_lifted: Option<u8>,
    /// How far the helicopter has slid over the deck since the start (H x, y), m: the sum over the internal
    /// steps in which a tyre slipped of the mean move of the holding tyres' patches (MODEL.md section 9).
    pub slide_m: Vector2<f64>,
    /// Largest `T / tb` of a lashing when it broke (0: none broke).
    pub broken_peak_ratio: f64,
    /// Work absorbed by the oleo dampers and by the tyres (slip and tyre damping) since the start, J.
    pub damper_work_j: f64,
    pub tyre_work_j: f64,
    /// Forces of the last evaluation: deck on helicopter at each gear (x drag, y side, z normal), H axes, N.
    pub gear_force_n: [Vector3<f64>; MAX_GEAR],
    /// Lashing tensions of the last evaluation, N.
    pub tension_n: [f64; MAX_LASHING],
    /// Largest `|F_t| / (mu_d N)` over the holding tyres on the deck at the last evaluation.
    pub friction_use: f64,
    /// Least distance of a wheel's contact point to a deck edge at the last evaluation, m.
    pub edge_margin_m: f64,
}

impl Default for DynamicState {
    fn default() -> DynamicState {
        DynamicState {
            started: false,
            tipped: false,
            off_deck: false,
            elapsed_s: 0.0,
            displacement_m: Vector3::zeros(),
            velocity_mps: Vector3::zeros(),
            attitude: UnitQuaternion::identity(),
            omega_b_radps: Vector3::zeros(),
            anchor_m: [Vector2::zeros(); MAX_GEAR],
            contact: 0,
            slipping: 0,
            slipped: 0,
            rolling: 0,
            gross_slide: false,
            broken: 0,
            first_lifted: None,
            slide_m: Vector2::zeros(),
            broken_peak_ratio: 0.0,
            damper_work_j: 0.0,
            tyre_work_j: 0.0,
            gear_force_n: [Vector3::zeros(); MAX_GEAR],
            tension_n: [0.0; MAX_LASHING],
            friction_use: 0.0,
            edge_margin_m: 0.0,
        }
    }
}

impl DynamicState {
    /// Every number finite and the attitude a unit quaternion (a restored state must be).
    pub fn is_finite(&self) -> bool {
        let v = |x: &Vector3<f64>| x.iter().all(|c| c.is_finite());
        let q = self.attitude.coords;
        self.elapsed_s.is_finite()
            && v(&self.displacement_m)
            && v(&self.velocity_mps)
            && v(&self.omega_b_radps)
            && q.iter().all(|c| c.is_finite())
            && (q.norm() - 1.0).abs() < 1e-6
            && self.anchor_m.iter().all(|a| a.iter().all(|c| c.is_finite()))
            && self.gear_force_n.iter().all(v)
            && self.tension_n.iter().all(|t| t.is_finite())
            && [self.slide_m.x, self.slide_m.y, self.broken_peak_ratio, self.damper_work_j, self.tyre_work_j]
                .iter()
                .all(|x| x.is_finite())
            && self.friction_use.is_finite()
            && self.edge_margin_m.is_finite()
    }
}

/// What the dynamic mode reports after a step (MODEL.md section 9, INTERFACE.md "Dynamic mode").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicReport {
    /// Actual gear forces, deck on helicopter (x drag, y side, z normal), H axes, N, file order.
    pub gear_force_n: [Vector3<f64>; MAX_GEAR],
    pub gear_count: usize,
    /// Actual lashing tensions, N (0 slack or broken).
    pub tension_n: [f64; MAX_LASHING],
    pub lashing_count: usize,
    pub contact: Mask,
    pub slipping: Mask,
    pub broken: Mask,
    /// `u`, m, and `v`, m/s, H axes.
    pub displacement_m: Vector3<f64>,
    pub velocity_mps: Vector3<f64>,
    /// Roll, pitch, yaw of B relative to H (`R = Rz(yaw) Ry(pitch) Rx(roll)`), rad.
    pub attitude_rpy_rad: Vector3<f64>,
    /// Horizontal distance the helicopter has slid over the deck from where it started (the tyre patches'
    /// mean; the elastic rocking of the c.g. on the gear does not count), m.
    pub slide_distance_m: f64,
    /// Least distance of a wheel's contact point to a deck edge, in the deck plane, m (negative past one).
    pub edge_margin_m: f64,
    /// `1 - max |F_t| / (mu_d N)` over the holding tyres on the deck, clamped; 0 with no wheel on the deck.
    pub slide_margin: f64,
    /// `min_i N_i / F0_i` with the actual loads, clamped.
    pub liftoff_margin: f64,
    /// `1 - max T / tb` (a broken chain's ratio at its break counts), clamped; 1 when not lashed.
    pub securing_margin: f64,
    pub slide_active: bool,
    pub liftoff_active: bool,
    /// The wheel (0-based) that lifted first, while lift-off is active.
    pub liftoff_wheel: Option<usize>,
    pub status: Status,
    pub tipped: bool,
    /// A wheel went past a deck edge (latched, status 5).
    pub off_deck: bool,
    pub elapsed_s: f64,
    /// Energy bookkeeping (J): oleo damper work and tyre work since the start.
    pub damper_work_j: f64,
    pub tyre_work_j: f64,
}

/// Why the dynamic mode refuses a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DynamicError {
    /// The internal step is too long for the gear's stiffest mode: `dt w` above [`STABILITY_FACTOR`].
    Unstable { step_s: f64, omega_radps: f64, limit_s: f64 },
    /// The motion left every representable value (never with inputs inside their bounds and a stable step;
    /// refused rather than answered).
    Diverged { elapsed_s: f64 },
}

impl std::fmt::Display for DynamicError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DynamicError::Unstable { step_s, omega_radps, limit_s } => write!(
                f,
                "an internal step of {step_s} s is too long for this gear: its stiffest mode reaches {omega_radps:.1} rad/s, so steps must be at or below {limit_s:.3e} s"
            ),
            DynamicError::Diverged { elapsed_s } => {
                write!(f, "the motion diverged {elapsed_s} s after the start (no finite state to report)")
            }
        }
    }
}

/// One gear ready for the dynamic mode.
#[derive(Debug, Clone, Copy)]
struct Contact {
    /// Body point, m (the loaded contact point of the level static state, about the c.g.).
    p: Vector3<f64>,
    /// Tyre in-plane stiffness and damping after the tyre law.
    kt: Vector2<f64>,
    ct: Vector2<f64>,
    kz: f64,
    cz: f64,
    /// Static compression `F0 / kz`, m.
    d0: f64,
    /// Level-deck load `F0` (the lift-off margin's share), N.
    preload: f64,
}

/// One lashing ready for the dynamic mode.
#[derive(Debug, Clone, Copy)]
struct Tie {
    p: Vector3<f64>,
    deck: Vector3<f64>,
    len0: f64,
    k: f64,
    t0: f64,
    tb: f64,
}

/// Everything a communication step needs besides the state: the gear, the mass, and the inputs held over
/// the step (gravity, ship motion, air).
#[derive(Debug, Clone, Copy)]
pub struct Plant<'a> {
    n: usize,
    contacts: [Contact; MAX_GEAR],
    /// Tyres that hold anything (not castoring), and of them those that hold sideways only (locked: they
    /// roll freely along H x).
    holding: Mask,
    locked: Mask,
    /// The helicopter's heading on the deck (turns H into deck axes) and the deck's edges.
    heading_rad: f64,
    edges: DeckEdges,
    nl: usize,
    ties: [Tie; MAX_LASHING],
    mass: f64,
    inertia: Vector3<f64>,
    inv_inertia: Vector3<f64>,
    inv_mass: f64,
    mu_d: f64,
    /// Deck plane height in H (the level static contact points' z), m.
    deck_z: f64,
    gravity_h: Vector3<f64>,
    accel_ref_h: Vector3<f64>,
    omega_h: Vector3<f64>,
    alpha_h: Vector3<f64>,
    r_s_h: Vector3<f64>,
    aero: AeroInputs<'a>,
    wind_h: Vector3<f64>,
    has_air: bool,
    /// Stiffness of every gear and lashing about the c.g. (MODEL.md section 4): the initial state's Newton
    /// iteration's Jacobian with the load term.
    stiffness: Matrix6<f64>,
    /// Gershgorin bounds of the stiffest mode (rad/s) and of the damping rate (1/s).
    omega_max: f64,
    damping_max: f64,
}

/// Forces and accelerations of one evaluation.
/// The accelerations are the velocity-free parts: the Coriolis acceleration `2 omega x v`
/// ([`Plant::coriolis`]) and the gyroscopic term `I^-1 (Omega x I Omega)` ([`Plant::gyroscopic`]) are
/// applied by the integrator.
struct Eval {
    /// Total force on the helicopter (Coriolis excluded) and total moment about its c.g., H axes.
    force_h: Vector3<f64>,
    moment_h: Vector3<f64>,
    accel_h: Vector3<f64>,
    domega_b: Vector3<f64>,
    /// Gravity, ship-motion inertia and aerodynamics on the c.g. (the load whose line decides tip-over), N.
    applied_h: Vector3<f64>,
}

impl<'a> Plant<'a> {
    pub fn new(ac: &'a Aircraft, cfg: &Config, deck: &DeckState) -> Plant<'a> {
        Plant::on(ac, cfg, &Support::new(ac, cfg), deck)
    }

    /// The plant on a gear already built for `cfg` (the stepping core keeps one per configuration): equal
    /// field for field to [`Plant::new`].
    pub fn on(ac: &'a Aircraft, cfg: &Config, support: &Support, deck: &DeckState) -> Plant<'a> {
        let (_, _, aero, has_air) = instant_parts(ac, cfg, deck);
        let gears = &support.gears;
        let n = gears.len();
        let mut contacts = [Contact {
            p: Vector3::zeros(),
            kt: Vector2::zeros(),
            ct: Vector2::zeros(),
            kz: 1.0,
            cz: 0.0,
            d0: 0.0,
            preload: 1.0,
        }; MAX_GEAR];
        let (mut holding, mut locked) = (0, 0);
        for (i, (c, g)) in contacts.iter_mut().zip(gears.as_slice()).enumerate() {
            let tyre = ac.gear_tyre(i);
            // the tyre law applies to damping as to stiffness (a free axis has neither)
            let damping = tyre.stiffness(ac.gear_damping_nspm(i), cfg.tail_wheel_locked);
            *c = Contact {
                p: g.point_m,
                kt: g.stiffness_npm.xy(),
                ct: damping.xy(),
                kz: g.stiffness_npm.z,
                cz: damping.z,
                d0: g.preload_n / g.stiffness_npm.z,
                preload: g.preload_n,
            };
            if c.kt != Vector2::zeros() {
                holding |= 1 << i;
            }
            if c.kt.x == 0.0 && c.kt.y != 0.0 {
                locked |= 1 << i;
            }
        }
        let mut ties =
            [Tie { p: Vector3::zeros(), deck: Vector3::zeros(), len0: 1.0, k: 0.0, t0: 0.0, tb: 1.0 }; MAX_LASHING];
        let mut nl = 0;
        if cfg.lashed {
            for (t, l) in ties.iter_mut().zip(&ac.lashings) {
                let deck_h = ac.deck_point_h(l, cfg.heading_rad);
                *t = Tie {
                    p: l.aircraft_point_m,
                    deck: deck_h,
                    len0: (deck_h - l.aircraft_point_m).norm(),
                    k: l.stiffness_npm,
                    t0: l.pretension_n,
                    tb: l.breaking_load_n,
                };
                nl += 1;
            }
        }
        let mass = ac.mass_kg();
        let inertia = ac.inertia_kgm2;
        let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, cfg.heading_rad);
        let (stiffness, omega_max, damping_max) = mode_bounds(support, &contacts[..n], mass, &inertia);
        Plant {
            n,
            contacts,
            holding,
            locked,
            heading_rad: cfg.heading_rad,
            edges: DeckEdges::FRIGATE,
            nl,
            ties,
            mass,
            inertia,
            inv_inertia: inertia.map(|x| 1.0 / x),
            inv_mass: 1.0 / mass,
            mu_d: cfg.friction_efficiency * cfg.friction,
            deck_z: -ac.cg_height_m(),
            gravity_h: -STANDARD_GRAVITY * frame.up_h(),
            accel_ref_h: frame.d_to_h * deck.accel_deck_mps2,
            omega_h: frame.d_to_h * Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0),
            alpha_h: frame.d_to_h * Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0),
            r_s_h: frame.d_to_h * cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m()),
            aero,
            wind_h: aero.air_h_mps,
            has_air,
            stiffness,
            omega_max,
            damping_max,
        }
    }

    /// The same plant with these deck edges ([`DeckEdges::FRIGATE`] otherwise).
    pub fn with_edges(self, edges: DeckEdges) -> Plant<'a> {
        Plant { edges, ..self }
    }

    /// The longest stable internal step for this gear (s).
    pub fn step_limit_s(&self) -> f64 {
        STABILITY_FACTOR / self.omega_max.max(self.damping_max)
    }

    /// Refuses an internal step the gear's stiffest mode cannot take.
    pub fn check_step(&self, step_s: f64) -> Result<(), DynamicError> {
        let limit_s = self.step_limit_s();
        if step_s > limit_s {
            return Err(DynamicError::Unstable { step_s, omega_radps: self.omega_max, limit_s });
        }
        Ok(())
    }

    /// The initial state for these inputs (MODEL.md section 9): at rest relative to the deck in the
    /// quasi-steady equilibrium, or with `sink_rate_mps > 0` the wheels just touching, springs unloaded,
    /// level with the deck, closing on it at that speed.
    pub fn start(&self, ac: &Aircraft, cfg: &Config, deck: &DeckState, params: &DynamicParams) -> DynamicState {
        let mut st = DynamicState { started: true, ..DynamicState::default() };
        if params.sink_rate_mps > 0.0 {
            let lift = self.contacts[..self.n].iter().map(|c| c.d0).fold(0.0, f64::max);
            st.displacement_m = Vector3::new(0.0, 0.0, lift);
            st.velocity_mps = Vector3::new(0.0, 0.0, -params.sink_rate_mps);
            st.contact = 0;
            // the patches will form below the wheels (set again at each first contact)
            for (a, c) in st.anchor_m.iter_mut().zip(&self.contacts[..self.n]) {
                *a = c.p.xy();
            }
        } else {
            let (u, r) = initial_equilibrium(ac, cfg, deck).unwrap_or((Vector3::zeros(), Vector3::zeros()));
            st.displacement_m = u;
            st.attitude = UnitQuaternion::from_scaled_axis(r);
            st.contact = gear::all(self.n);
            // tyre deflections measured from the level static contact points, as the quasi-steady model's
            for (a, c) in st.anchor_m.iter_mut().zip(&self.contacts[..self.n]) {
                *a = c.p.xy();
            }
            self.settle(&mut st);
        }
        let rot = st.attitude.to_rotation_matrix().into_inner();
        st.omega_b_radps = rot.tr_mul(&self.omega_h);
        let (v, w) = (st.velocity_mps, st.omega_b_radps);
        self.evaluate(&mut st, &v, &w, &rot, 0.0, false);
        st.slipped = st.slipping;
        self.update_lift(&mut st);
        st
    }

    /// Newton's method from the quasi-steady solution to this model's own static equilibrium with the tyres
    /// holding (its exact geometry differs from the first-order one by `O(r^2)`), the quasi-steady system
    /// matrix `K + G(F)` as the Jacobian; a tyre past its limit slips to it on the way. Kept only when it
    /// converges with every wheel on the deck; otherwise the quasi-steady state stands.
    fn settle(&self, st: &mut DynamicState) {
        let all = gear::all(self.n);
        let mut trial = *st;
        for _ in 0..40 {
            trial.contact = all;
            let rot = trial.attitude.to_rotation_matrix().into_inner();
            let w = rot.tr_mul(&self.omega_h);
            let e = self.evaluate(&mut trial, &Vector3::zeros(), &w, &rot, 0.0, true);
            // at rest relative to the deck: no acceleration over it, and the deck's angular acceleration
            let needed = rot * self.inertia.component_mul(&rot.tr_mul(&self.alpha_h));
            let gyro = rot * w.cross(&self.inertia.component_mul(&w));
            let residual = Vector6::new(
                e.force_h.x,
                e.force_h.y,
                e.force_h.z,
                e.moment_h.x - needed.x - gyro.x,
                e.moment_h.y - needed.y - gyro.y,
                e.moment_h.z - needed.z - gyro.z,
            );
            let mut jacobian = self.stiffness;
            jacobian.fixed_view_mut::<3, 3>(3, 0).add_assign(&skew(&e.applied_h));
            let Some(dx) = jacobian.lu().solve(&residual) else { return };
            trial.displacement_m += dx.fixed_rows::<3>(0);
            let turn = UnitQuaternion::from_scaled_axis(dx.fixed_rows::<3>(3).into_owned());
            trial.attitude = UnitQuaternion::new_normalize((turn * trial.attitude).into_inner());
            if !trial.is_finite() {
                return;
            }
            if dx.amax() < 1e-12 {
                if trial.contact == all {
                    *st = trial;
                }
                return;
            }
        }
    }

    /// One communication step of `h` seconds from `st` (inputs held), in `ceil(h / step_s)` equal internal
    /// steps. A tipped-over state, or one with a wheel off the deck's edge, does not move.
    pub fn advance(&self, st: &mut DynamicState, h: f64, step_s: f64) -> Result<(), DynamicError> {
        if st.tipped || st.off_deck || h <= 0.0 {
            return Ok(());
        }
        let steps = (h / step_s - 1e-9).ceil().max(1.0);
        let n = steps as u64;
        let dt = h / steps;
        let mut rot = st.attitude.to_rotation_matrix().into_inner();
        let (v0, w0) = (st.velocity_mps, st.omega_b_radps);
        let mut e = self.evaluate(st, &v0, &w0, &rot, 0.0, false);
        st.slipped = 0;
        for _ in 0..n {
            let (anchors, contact, u0) = (st.anchor_m, st.contact, st.displacement_m);
            // kick: the velocity-free accelerations, with the Coriolis and gyroscopic terms at the step's start
            let v_half = st.velocity_mps + 0.5 * dt * (e.accel_h - self.coriolis(&st.velocity_mps));
            let w_half = st.omega_b_radps + 0.5 * dt * (e.domega_b - self.gyroscopic(&st.omega_b_radps));
            // drift
            st.displacement_m += dt * v_half;
            let w_rel = w_half - rot.tr_mul(&self.omega_h);
            // q (1, w dt / 2), normalized: the rotation by w dt to second order, without trigonometry
            let half = 0.5 * dt * w_rel;
            let q = st.attitude.into_inner() * Quaternion::new(1.0, half.x, half.y, half.z);
            st.attitude = UnitQuaternion::new_normalize(q);
            rot = st.attitude.to_rotation_matrix().into_inner();
            e = self.evaluate(st, &v_half, &w_half, &rot, dt, true);
            st.slipped |= st.slipping;
            self.book_slide(st, &anchors, contact, &u0);
            // kick: the Coriolis and gyroscopic terms at the step's end (implicit, a few fixed-point passes:
            // they do no work, and the symmetric kicks keep the scheme second order)
            let (mut v, mut w) = (v_half, w_half);
            for _ in 0..2 {
                v = v_half + 0.5 * dt * (e.accel_h - self.coriolis(&v));
                w = w_half + 0.5 * dt * (e.domega_b - self.gyroscopic(&w));
            }
            st.velocity_mps = v;
            st.omega_b_radps = w;
            st.elapsed_s += dt;
            self.update_lift(st);
            if st.edge_margin_m <= 0.0 {
                st.off_deck = true;
            }
            if self.tipped_over(st, &rot, &e.applied_h) {
                st.tipped = true;
            }
            if st.tipped || st.off_deck {
                break;
            }
        }
        if !st.is_finite() {
            return Err(DynamicError::Diverged { elapsed_s: st.elapsed_s });
        }
        Ok(())
    }

    /// Forces and accelerations at the state's position and attitude `rot` with velocities `v` (H) and `w`
    /// (absolute, body axes). With `dt > 0` it is an internal step's evaluation: tyre patches slip, lashings
    /// break and the dampers' and tyres' work over `dt` is booked.
    fn evaluate(
        &self,
        st: &mut DynamicState,
        v: &Vector3<f64>,
        w: &Vector3<f64>,
        rot: &Matrix3<f64>,
        dt: f64,
        slip: bool,
    ) -> Eval {
        let stepping = dt > 0.0;
        let u = st.displacement_m;
        let w_rel_h = rot * (w - rot.tr_mul(&self.omega_h));
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let mut contact: Mask = 0;
        let mut slipping: Mask = 0;
        let mut rolling: Mask = 0;
        let mut friction_use: f64 = 0.0;
        let mut edge_margin = f64::INFINITY;
        for i in 0..self.n {
            let c = &self.contacts[i];
            let arm = rot * c.p;
            let point = u + arm;
            let vel = v + w_rel_h.cross(&arm);
            edge_margin = edge_margin.min(self.edges.margin(self.heading_rad, point.xy()));
            let d = c.d0 - (point.z - c.p.z);
            if d <= 0.0 {
                st.gear_force_n[i] = Vector3::zeros();
                continue;
            }
            contact |= 1 << i;
            let dd = -vel.z;
            let normal = (c.kz * d + c.cz * dd).max(0.0);
            if stepping {
                st.damper_work_j += dt * (normal - c.kz * d) * dd;
            }
            let mut tangential = Vector2::zeros();
            // where the deck pushes: the tyre's patch (the wheel's footprint less the tyre deflection on the
            // axes the tyre holds), as the quasi-steady model's forces act at the undeformed contact points
            let mut patch = point.xy();
            let along = vel.x.abs();
            if self.holding & (1 << i) == 0 {
                if vel.xy().norm() > ROLL_SPEED_MPS {
                    rolling |= 1 << i; // a castoring tyre holds in no direction
                }
            } else {
                if st.contact & (1 << i) == 0 {
                    st.anchor_m[i] = point.xy();
                }
                if self.locked & (1 << i) != 0 {
                    if slip {
                        // rolls freely along H x: the patch goes with the wheel (no fore-aft deflection)
                        st.anchor_m[i].x = point.x;
                    }
                    if along > ROLL_SPEED_MPS && along > vel.y.abs() {
                        rolling |= 1 << i;
                    }
                }
                let cap = self.mu_d * normal;
                let mut s = point.xy() - st.anchor_m[i];
                let mut ks = c.kt.component_mul(&s);
                let elastic = ks.norm();
                let mut slipped = false;
                if elastic > cap {
                    let scale = if elastic > 0.0 { cap / elastic } else { 0.0 };
                    let before = 0.5 * s.dot(&ks);
                    s *= scale;
                    ks = c.kt.component_mul(&s);
                    if slip {
                        st.anchor_m[i] = point.xy() - s;
                    }
                    if stepping {
                        st.tyre_work_j += before - 0.5 * s.dot(&ks);
                    }
                    slipped = true;
                }
                let vel_xy = vel.xy();
                let mut f = -(ks + c.ct.component_mul(&vel_xy));
                let mut total = f.norm();
                if total > cap {
                    f *= if total > 0.0 { cap / total } else { 0.0 };
                    total = cap;
                    slipped = true;
                }
                if stepping {
                    st.tyre_work_j += -dt * (f + ks).dot(&vel_xy);
                }
                // a tyre with no capacity (frictionless deck, no load) holds nothing: it slips
                if slipped || cap <= 0.0 {
                    slipping |= 1 << i;
                }
                let used = if cap > 0.0 {
                    total / cap
                } else {
                    1.0 // a frictionless deck: the tyre is always at its limit
                };
                friction_use = friction_use.max(used);
                tangential = f;
                patch -= Vector2::new(if c.kt.x > 0.0 { s.x } else { 0.0 }, if c.kt.y > 0.0 { s.y } else { 0.0 });
            }
            let f = Vector3::new(tangential.x, tangential.y, normal);
            st.gear_force_n[i] = f;
            force += f;
            moment += Vector3::new(patch.x - u.x, patch.y - u.y, self.deck_z - u.z).cross(&f);
        }
        for j in 0..self.nl {
            let t = &self.ties[j];
            if st.broken & (1 << j) != 0 {
                st.tension_n[j] = 0.0;
                continue;
            }
            let arm = rot * t.p;
            let span = t.deck - (u + arm);
            let len = span.norm();
            let mut tension = (t.t0 + t.k * (len - t.len0)).max(0.0);
            if tension > t.tb {
                if stepping {
                    st.broken |= 1 << j;
                    st.broken_peak_ratio = st.broken_peak_ratio.max(tension / t.tb);
                }
                tension = 0.0;
            }
            st.tension_n[j] = tension;
            let f = span * (tension / len);
            force += f;
            moment += arm.cross(&f);
        }
        let mut applied = Vector3::zeros();
        if self.has_air {
            let mut aero = self.aero;
            aero.air_h_mps = self.wind_h - v;
            let (fa, ma) = aero_load_rotated(&aero, rot);
            applied += fa;
            moment += ma;
        }
        let r = self.r_s_h + u;
        let inertial = self.accel_ref_h + self.alpha_h.cross(&r) + self.omega_h.cross(&self.omega_h.cross(&r));
        applied += self.mass * (self.gravity_h - inertial);
        force += applied;
        st.contact = contact;
        st.slipping = slipping;
        st.rolling = rolling;
        st.friction_use = friction_use;
        st.edge_margin_m = edge_margin;
        // gross sliding: every tyre on the deck able to hold in the direction its patch moves (braked ones
        // always, locked ones unless rolling) slips; with none able, the c.g. moving over the deck
        let able = self.holding & contact & !rolling;
        st.gross_slide =
            if able != 0 { able & !slipping == 0 } else { contact != 0 && v.xy().norm() > DRIFT_SPEED_MPS };
        let m_b = rot.tr_mul(&moment);
        let domega_b = m_b.component_mul(&self.inv_inertia);
        Eval { force_h: force, moment_h: moment, accel_h: force * self.inv_mass, domega_b, applied_h: applied }
    }

    /// Books one internal step's slide (MODEL.md section 9): with `anchors`, `contact` and `u0` the patches,
    /// wheels on the deck and c.g. before it, the mean move of the patches of the holding tyres on the deck
    /// before and after (a locked tyre's patch goes with its wheel fore-aft) is added when some tyre slipped;
    /// with no holding tyre on the deck, the c.g.'s move, when it moves faster than [`DRIFT_SPEED_MPS`].
    fn book_slide(&self, st: &mut DynamicState, anchors: &[Vector2<f64>; MAX_GEAR], contact: Mask, u0: &Vector3<f64>) {
        let both = self.holding & contact & st.contact;
        let n = both.count_ones();
        if n == 0 {
            if st.contact != 0 && st.velocity_mps.xy().norm() > DRIFT_SPEED_MPS {
                st.slide_m += (st.displacement_m - u0).xy();
            }
            return;
        }
        if st.slipping == 0 {
            return;
        }
        let moved: Vector2<f64> =
            (0..self.n).filter(|i| both & (1 << i) != 0).map(|i| st.anchor_m[i] - anchors[i]).sum();
        st.slide_m += moved / f64::from(n);
    }

    /// How far the helicopter has slid over the deck: the straight-line distance of the booked slide
    /// ([`DynamicState::slide_m`]). It changes only in an internal step in which a tyre slips (or, with no
    /// holding tyre on the deck, the helicopter drifts), never with its elastic rocking on its gear.
    pub fn slide_distance_m(&self, st: &DynamicState) -> f64 {
        st.slide_m.norm()
    }

    /// The Coriolis acceleration of a c.g. moving at `v` over the rotating deck, H axes.
    #[inline]
    fn coriolis(&self, v: &Vector3<f64>) -> Vector3<f64> {
        2.0 * self.omega_h.cross(v)
    }

    /// `I^-1 (Omega x I Omega)`, body axes.
    #[inline]
    fn gyroscopic(&self, w: &Vector3<f64>) -> Vector3<f64> {
        w.cross(&self.inertia.component_mul(w)).component_mul(&self.inv_inertia)
    }

    /// Tracks the wheel that lifted first.
    fn update_lift(&self, st: &mut DynamicState) {
        let all = gear::all(self.n);
        if st.contact == all || st.contact == 0 {
            st.first_lifted = None;
        } else if st.first_lifted.is_none() {
            st.first_lifted = (0..self.n).find(|i| st.contact & (1 << i) == 0).map(|i| i as u8);
        }
    }

    /// A wheel off the deck and the applied load's line through the c.g. meeting the deck plane beyond the
    /// line of the wheels still on it (away from the lifted ones).
    fn tipped_over(&self, st: &DynamicState, rot: &Matrix3<f64>, applied: &Vector3<f64>) -> bool {
        let all = gear::all(self.n);
        if st.contact == all || st.contact == 0 || applied.z >= 0.0 {
            return false;
        }
        let c = st.displacement_m;
        let t = (self.deck_z - c.z) / applied.z;
        let x = c.xy() + t * applied.xy();
        let points: [Vector2<f64>; MAX_GEAR] = std::array::from_fn(|i| {
            if i < self.n { (st.displacement_m + rot * self.contacts[i].p).xy() } else { Vector2::zeros() }
        });
        let on = |i: usize| st.contact & (1 << i) != 0;
        let down: Vec2Set = Vec2Set::collect((0..self.n).filter(|i| on(*i)).map(|i| points[i]));
        let up: Vec2Set = Vec2Set::collect((0..self.n).filter(|i| !on(*i)).map(|i| points[i]));
        let lifted = up.centroid();
        let cross = |a: Vector2<f64>, b: Vector2<f64>| a.x * b.y - a.y * b.x;
        // the two wheels on the deck farthest apart span the support line; a support with area cannot tip
        let (a, b) = down.extremes();
        let span = b - a;
        let scale = span.norm_squared().max(1e-12);
        if down.iter().any(|p| cross(span, p - a).abs() > 1e-3 * scale) {
            return false;
        }
        if span.norm() < 1e-9 {
            // one wheel on the deck: tipped once the load line passes it, away from the others
            return (x - a).dot(&(a - lifted)) > 0.0;
        }
        let side_lifted = cross(span, lifted - a);
        let side_load = cross(span, x - a);
        side_lifted * side_load < 0.0
    }

    /// The report of a state (after [`Plant::start`] or [`Plant::advance`]).
    pub fn report(&self, ac: &Aircraft, st: &DynamicState) -> DynamicReport {
        let all = gear::all(self.n);
        let on_deck = st.contact != 0;
        let liftoff_active = on_deck && st.contact != all;
        let slide_active = st.gross_slide;
        let slide_margin = if on_deck { clamp(1.0 - st.friction_use) } else { 0.0 };
        let liftoff_margin =
            clamp((0..self.n).map(|i| st.gear_force_n[i].z / self.contacts[i].preload).fold(f64::INFINITY, f64::min));
        let mut worst = st.broken_peak_ratio;
        for j in 0..self.nl {
            worst = worst.max(st.tension_n[j] / self.ties[j].tb);
        }
        let securing_margin = if self.nl == 0 { 1.0 } else { clamp(1.0 - worst) };
        let status = if st.off_deck {
            Status::OffDeck
        } else if st.tipped {
            Status::TippedOver
        } else if !on_deck {
            Status::Airborne
        } else if liftoff_active {
            Status::Tipping
        } else if slide_active {
            Status::Sliding
        } else {
            Status::Secure
        };
        let (roll, pitch, yaw) = st.attitude.euler_angles();
        DynamicReport {
            gear_force_n: st.gear_force_n,
            gear_count: self.n,
            tension_n: st.tension_n,
            lashing_count: ac.lashings.len(),
            contact: st.contact,
            slipping: st.slipped,
            broken: st.broken,
            displacement_m: st.displacement_m,
            velocity_mps: st.velocity_mps,
            attitude_rpy_rad: Vector3::new(roll, pitch, yaw),
            slide_distance_m: self.slide_distance_m(st),
            edge_margin_m: st.edge_margin_m,
            slide_margin,
            liftoff_margin,
            securing_margin,
            slide_active,
            liftoff_active,
            liftoff_wheel: if liftoff_active { st.first_lifted.map(usize::from) } else { None },
            status,
            tipped: st.tipped,
            off_deck: st.off_deck,
            elapsed_s: st.elapsed_s,
            damper_work_j: st.damper_work_j,
            tyre_work_j: st.tyre_work_j,
        }
    }

    /// The mechanical energy of a state (J): kinetic (relative to the deck, plus rotation), the springs'
    /// (gear, tyre, lashing) and gravity's potential `-m g_H . u`. Conserved with friction and damping off on
    /// a still deck (MODEL.md section 9 checks).
    pub fn energy(&self, st: &DynamicState) -> Energy {
        let rot = st.attitude.to_rotation_matrix().into_inner();
        let u = st.displacement_m;
        let w = st.omega_b_radps;
        let kinetic = 0.5 * self.mass * st.velocity_mps.norm_squared() + 0.5 * w.dot(&self.inertia.component_mul(&w));
        let mut springs = 0.0;
        for i in 0..self.n {
            let c = &self.contacts[i];
            let point = u + rot * c.p;
            let d = c.d0 - (point.z - c.p.z);
            if d > 0.0 {
                springs += 0.5 * c.kz * d * d;
                if self.holding & (1 << i) != 0 && st.contact & (1 << i) != 0 {
                    let s = point.xy() - st.anchor_m[i];
                    springs += 0.5 * s.dot(&c.kt.component_mul(&s));
                }
            }
        }
        for j in 0..self.nl {
            let t = &self.ties[j];
            if st.broken & (1 << j) == 0 {
                let len = (t.deck - (u + rot * t.p)).norm();
                let stretch = len - t.len0 + t.t0 / t.k;
                if stretch > 0.0 {
                    springs += 0.5 * t.k * stretch * stretch;
                }
            }
        }
        Energy {
            kinetic_j: kinetic,
            spring_j: springs,
            gravity_j: -self.mass * self.gravity_h.dot(&u),
            damper_work_j: st.damper_work_j,
            tyre_work_j: st.tyre_work_j,
        }
    }

    /// The mass, kg (the mass override in force).
    pub fn mass_kg(&self) -> f64 {
        self.mass
    }

    /// The gravity vector in H axes, m/s^2.
    pub fn gravity_h(&self) -> Vector3<f64> {
        self.gravity_h
    }
}

/// Energy of a state and the work absorbed so far (J).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    pub kinetic_j: f64,
    pub spring_j: f64,
    pub gravity_j: f64,
    pub damper_work_j: f64,
    pub tyre_work_j: f64,
}

impl Energy {
    /// Kinetic + spring + gravity.
    pub fn mechanical_j(&self) -> f64 {
        self.kinetic_j + self.spring_j + self.gravity_j
    }
}

fn clamp(m: f64) -> f64 {
    if m.is_nan() { MARGIN_FLOOR } else { m.clamp(MARGIN_FLOOR, 1.0) }
}

/// Gershgorin bounds of the stiffest mode `w` (rad/s) of `M^-1/2 K M^-1/2` and of the damping rate
/// `M^-1/2 C M^-1/2` (1/s), `M = diag(m, m, m, Ixx, Iyy, Izz)`, over every gear and lashing spring.
fn mode_bounds(support: &Support, contacts: &[Contact], mass: f64, inertia: &Vector3<f64>) -> (Matrix6<f64>, f64, f64) {
    let gears = support.gears.as_slice();
    let mut k = gear::gear_stiffness(gears, gear::all(gears.len()));
    gear::add_lashing_stiffness(&mut k, support.lashings.as_slice(), gear::all(support.lashings.len()));
    let mut c = Matrix6::zeros();
    for ct in contacts {
        let g = gear::Gear { point_m: ct.p, stiffness_npm: Vector3::new(ct.ct.x, ct.ct.y, ct.cz), preload_n: 0.0 };
        c += gear::gear_stiffness(&[g], 1);
    }
    let s = [mass, mass, mass, inertia.x, inertia.y, inertia.z].map(|x| 1.0 / x.sqrt());
    let bound = |a: &Matrix6<f64>| {
        (0..6).map(|i| (0..6).map(|j| (a[(i, j)] * s[i] * s[j]).abs()).sum::<f64>()).fold(0.0, f64::max)
    };
    (k, bound(&k).sqrt(), bound(&c))
}

/// Up to [`MAX_GEAR`] deck-plane points, without allocation.
struct Vec2Set {
    p: [Vector2<f64>; MAX_GEAR],
    n: usize,
}

impl Vec2Set {
    fn collect(it: impl Iterator<Item = Vector2<f64>>) -> Vec2Set {
        let mut out = Vec2Set { p: [Vector2::zeros(); MAX_GEAR], n: 0 };
        for x in it.take(MAX_GEAR) {
            out.p[out.n] = x;
            out.n += 1;
        }
        out
    }

    fn iter(&self) -> impl Iterator<Item = &Vector2<f64>> {
        self.p[..self.n].iter()
    }

    fn centroid(&self) -> Vector2<f64> {
        self.iter().sum::<Vector2<f64>>() / self.n.max(1) as f64
    }

    /// The two points farthest apart (the same point twice for one).
    fn extremes(&self) -> (Vector2<f64>, Vector2<f64>) {
        let mut best = (self.p[0], self.p[0], -1.0);
        for i in 0..self.n {
            for j in i..self.n {
                let d = (self.p[i] - self.p[j]).norm_squared();
                if d > best.2 {
                    best = (self.p[i], self.p[j], d);
                }
            }
        }
        (best.0, best.1)
    }
}

/// The quasi-steady equilibrium's `(u, r)` for the initial state, when it exists.
pub fn initial_equilibrium(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Option<(Vector3<f64>, Vector3<f64>)> {
    let eq = Prepared::new(ac, cfg, deck).solve();
    eq.converged.then_some((eq.displacement_m, eq.rotation_rad))
}
