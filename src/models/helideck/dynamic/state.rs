//! The dynamic mode's state (module doc of [`super`], "State") and where it starts: at rest in the
//! quasi-steady equilibrium, settled to this model's own exact geometry, or closing on the deck at the
//! sink rate.

use nalgebra::{UnitQuaternion, Vector2, Vector3, Vector6};
use std::ops::AddAssign;

use crate::models::helideck::aircraft::Aircraft;
use crate::models::helideck::conditions::{Config, DeckState};
use crate::models::helideck::equilibrium::Instant;
use crate::models::helideck::frames::skew;
use crate::models::helideck::gear::{self, MAX_GEAR, MAX_LASHING, Mask};

use super::{DynamicParams, Plant};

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
    /// locked tyres rolling along their axis, castoring tyres moving ([`ROLL_SPEED_MPS`](super::ROLL_SPEED_MPS)).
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

impl Plant<'_> {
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
}

/// The quasi-steady equilibrium's `(u, r)` for the initial state, when it exists.
pub fn initial_equilibrium(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Option<(Vector3<f64>, Vector3<f64>)> {
    let eq = Instant::new(ac, cfg, deck).solve();
    eq.converged.then_some((eq.displacement_m, eq.rotation_rad))
}
