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
//!
//! Files: [`state`] the state and where it starts, [`events`] the events inside a step, located, [`plant`] the gear, mass and held inputs and the forces
//! they give, [`integrator`] the Verlet step and its events, [`report`] what a state reports,
//! [`edges`] the deck's edges.

use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};

pub mod edges;
pub mod events;
pub mod integrator;
pub mod plant;
pub mod report;
pub mod state;

pub use edges::DeckEdges;
pub use events::{EVENT_TOLERANCE_S, EarlyReturn, Ended, Observer};
pub use plant::Plant;
pub use report::{DynamicReport, Energy};
pub use state::{DynamicState, initial_equilibrium};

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
