//! The integrator (module doc of [`super`], "Integration" and "Events"): velocity Verlet over the internal
//! steps of a communication step, the slide booked per internal step, lift-off and tip-over.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector2, Vector3};

use crate::models::helideck::gear::{self, MAX_GEAR, Mask};

use super::{DRIFT_SPEED_MPS, DynamicError, DynamicState, Plant};

impl Plant<'_> {
    /// One communication step of `h` seconds from `st` (inputs held), in `ceil(h / step_s)` equal internal
    /// steps. A tipped-over state, or one with a wheel off the deck's edge, does not move.
    pub fn advance(&self, st: &mut DynamicState, h: f64, step_s: f64) -> Result<(), DynamicError> {
        self.advance_observed(st, h, step_s, |_, _| false)
    }

    /// [`Plant::advance`], with `stop(state, k)` asked after internal step `k` (1-based): `true` ends the
    /// communication step there (the state after `k` internal steps; [`super::events`] uses it to find
    /// the internal step in which an event happens). With a `stop` that never stops, the same bits as
    /// [`Plant::advance`].
    #[inline]
    pub fn advance_observed(
        &self,
        st: &mut DynamicState,
        h: f64,
        step_s: f64,
        mut stop: impl FnMut(&DynamicState, u64) -> bool,
    ) -> Result<(), DynamicError> {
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
        for k in 1..=n {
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
            if stop(st, k) || st.tipped || st.off_deck {
                break;
            }
        }
        if !st.is_finite() {
            return Err(DynamicError::Diverged { elapsed_s: st.elapsed_s });
        }
        Ok(())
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
    pub(super) fn update_lift(&self, st: &mut DynamicState) {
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
