//! What the dynamic mode reports after a step (MODEL.md section 9, INTERFACE.md "Dynamic mode"): forces,
//! motion, margins and status of a state, and its energy for the checks.

use nalgebra::Vector3;

use crate::models::helideck::aircraft::Aircraft;
use crate::models::helideck::criteria::{MARGIN_FLOOR, Status};
use crate::models::helideck::gear::{self, MAX_GEAR, MAX_LASHING, Mask};

use super::{DynamicState, Plant};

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

impl Plant<'_> {
    /// How far the helicopter has slid over the deck: the straight-line distance of the booked slide
    /// ([`DynamicState::slide_m`]). It changes only in an internal step in which a tyre slips (or, with no
    /// holding tyre on the deck, the helicopter drifts), never with its elastic rocking on its gear.
    pub fn slide_distance_m(&self, st: &DynamicState) -> f64 {
        st.slide_m.norm()
    }

    /// The discrete part of a state's report: its status, and whether the helicopter slides and has a
    /// wheel off the deck (the one rule [`Plant::report`] and the event location of [`super::events`] share).
    pub fn verdict(&self, st: &DynamicState) -> (Status, bool, bool) {
        let all = gear::all(self.n);
        let on_deck = st.contact != 0;
        let liftoff_active = on_deck && st.contact != all;
        let slide_active = st.gross_slide;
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
        (status, slide_active, liftoff_active)
    }

    /// The report of a state (after [`Plant::start`] or [`Plant::advance`]).
    pub fn report(&self, ac: &Aircraft, st: &DynamicState) -> DynamicReport {
        let on_deck = st.contact != 0;
        let (status, slide_active, liftoff_active) = self.verdict(st);
        let slide_margin = if on_deck { clamp(1.0 - st.friction_use) } else { 0.0 };
        let liftoff_margin =
            clamp((0..self.n).map(|i| st.gear_force_n[i].z / self.contacts[i].preload).fold(f64::INFINITY, f64::min));
        let mut worst = st.broken_peak_ratio;
        for j in 0..self.nl {
            worst = worst.max(st.tension_n[j] / self.ties[j].tb);
        }
        let securing_margin = if self.nl == 0 { 1.0 } else { clamp(1.0 - worst) };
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
