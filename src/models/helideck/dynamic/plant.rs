//! The plant (module doc of [`super`], "Equations"): the gear, tyres and lashings ready for the dynamic
//! mode, the mass, the inputs held over a communication step, and the forces and accelerations they give at
//! a state.

use nalgebra::{Matrix3, Matrix6, Vector2, Vector3};

use crate::models::helideck::aero::{AeroInputs, aero_load_rotated};
use crate::models::helideck::aircraft::Aircraft;
use crate::models::helideck::conditions::{Config, DeckState};
use crate::models::helideck::equilibrium::{Instant, Support};
use crate::models::helideck::frames::{DeckFrame, STANDARD_GRAVITY};
use crate::models::helideck::gear::{self, MAX_GEAR, MAX_LASHING, Mask};

use super::{DRIFT_SPEED_MPS, DeckEdges, DynamicError, DynamicState, ROLL_SPEED_MPS, STABILITY_FACTOR};

/// One gear ready for the dynamic mode.
#[derive(Debug, Clone, Copy)]
pub(super) struct Contact {
    /// Body point, m (the loaded contact point of the level static state, about the c.g.).
    pub(super) p: Vector3<f64>,
    /// Tyre in-plane stiffness and damping after the tyre law.
    pub(super) kt: Vector2<f64>,
    pub(super) ct: Vector2<f64>,
    pub(super) kz: f64,
    pub(super) cz: f64,
    /// Static compression `F0 / kz`, m.
    pub(super) d0: f64,
    /// Level-deck load `F0` (the lift-off margin's share), N.
    pub(super) preload: f64,
}

/// One lashing ready for the dynamic mode.
#[derive(Debug, Clone, Copy)]
pub(super) struct Tie {
    pub(super) p: Vector3<f64>,
    pub(super) deck: Vector3<f64>,
    pub(super) len0: f64,
    pub(super) k: f64,
    pub(super) t0: f64,
    pub(super) tb: f64,
}

/// Everything a communication step needs besides the state: the gear, the mass, and the inputs held over
/// the step (gravity, ship motion, air).
#[derive(Debug, Clone, Copy)]
pub struct Plant<'a> {
    pub(super) n: usize,
    pub(super) contacts: [Contact; MAX_GEAR],
    /// Tyres that hold anything (not castoring), and of them those that hold sideways only (locked: they
    /// roll freely along H x).
    pub(super) holding: Mask,
    pub(super) locked: Mask,
    /// The helicopter's heading on the deck (turns H into deck axes) and the deck's edges.
    pub(super) heading_rad: f64,
    pub(super) edges: DeckEdges,
    pub(super) nl: usize,
    pub(super) ties: [Tie; MAX_LASHING],
    pub(super) mass: f64,
    pub(super) inertia: Vector3<f64>,
    pub(super) inv_inertia: Vector3<f64>,
    pub(super) inv_mass: f64,
    pub(super) mu_d: f64,
    /// Deck plane height in H (the level static contact points' z), m.
    pub(super) deck_z: f64,
    pub(super) gravity_h: Vector3<f64>,
    pub(super) accel_ref_h: Vector3<f64>,
    pub(super) omega_h: Vector3<f64>,
    pub(super) alpha_h: Vector3<f64>,
    pub(super) r_s_h: Vector3<f64>,
    pub(super) aero: AeroInputs<'a>,
    pub(super) wind_h: Vector3<f64>,
    pub(super) has_air: bool,
    /// Stiffness of every gear and lashing about the c.g. (MODEL.md section 4): the initial state's Newton
    /// iteration's Jacobian with the load term.
    pub(super) stiffness: Matrix6<f64>,
    /// Gershgorin bounds of the stiffest mode (rad/s) and of the damping rate (1/s).
    pub(super) omega_max: f64,
    pub(super) damping_max: f64,
}

/// Forces and accelerations of one evaluation.
/// The accelerations are the velocity-free parts: the Coriolis acceleration `2 omega x v`
/// ([`Plant::coriolis`]) and the gyroscopic term `I^-1 (Omega x I Omega)` ([`Plant::gyroscopic`]) are
/// applied by the integrator.
pub(super) struct Eval {
    /// Total force on the helicopter (Coriolis excluded) and total moment about its c.g., H axes.
    pub(super) force_h: Vector3<f64>,
    pub(super) moment_h: Vector3<f64>,
    pub(super) accel_h: Vector3<f64>,
    pub(super) domega_b: Vector3<f64>,
    /// Gravity, ship-motion inertia and aerodynamics on the c.g. (the load whose line decides tip-over), N.
    pub(super) applied_h: Vector3<f64>,
}

impl<'a> Plant<'a> {
    pub fn new(ac: &'a Aircraft, cfg: &'a Config, deck: &DeckState) -> Plant<'a> {
        Plant::at(&Instant::new(ac, cfg, deck))
    }

    /// The plant of a prepared instant (the stepping core's, on the gear it keeps per configuration): equal
    /// field for field to [`Plant::new`] of the instant's aircraft, configuration and deck state.
    pub fn at(at: &Instant<'a>) -> Plant<'a> {
        let (ac, cfg, deck, support) = (at.aircraft(), at.config(), at.deck(), at.support());
        let (aero, has_air) = (*at.aero(), at.has_air());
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
    /// Forces and accelerations at the state's position and attitude `rot` with velocities `v` (H) and `w`
    /// (absolute, body axes). With `dt > 0` it is an internal step's evaluation: tyre patches slip, lashings
    /// break and the dampers' and tyres' work over `dt` is booked.
    pub(super) fn evaluate(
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
    /// The mass, kg (the mass override in force).
    pub fn mass_kg(&self) -> f64 {
        self.mass
    }

    /// The gravity vector in H axes, m/s^2.
    pub fn gravity_h(&self) -> Vector3<f64> {
        self.gravity_h
    }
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
