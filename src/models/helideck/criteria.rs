//! Slide, wheel lift-off and airborne criteria, margins, and what is reported past lift-off
//! (MODEL.md section 5): what an [`Instant`] answers about itself ([`Instant::assess`],
//! [`Instant::margins`], [`Instant::onset`]).

use nalgebra::{Matrix3, Vector2, Vector3};

use super::aircraft::{Aircraft, GearLayout};
use super::conditions::{Config, DeckState};
use super::equilibrium::{Equilibrium, Instant};
use super::gear::{GearSet, MAX_GEAR, MAX_LASHING};
use super::slide::{self, SlideCriterion, TyreHold};

/// Margins are clamped to this range (MODEL.md section 5).
pub const MARGIN_FLOOR: f64 = -1000.0;

/// The highest condition that applies; codes are the FMU's `status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Secure = 0,
    Sliding = 1,
    Tipping = 2,
    Airborne = 3,
    /// Dynamic mode only (MODEL.md section 9): the c.g. has passed over the line of the wheels still on
    /// the deck; latched.
    TippedOver = 4,
    /// Dynamic mode only (MODEL.md section 9): a wheel's contact point has passed a deck edge; latched.
    OffDeck = 5,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Secure => "secure",
            Status::Sliding => "sliding",
            Status::Tipping => "tipping",
            Status::Airborne => "airborne",
            Status::TippedOver => "tipped over",
            Status::OffDeck => "off the deck",
        }
    }
}

/// Slide and lift-off margins of a bilateral solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// `1 - |F_xy| / (eta mu N)`, clamped to [-1000, 1]; with taut lashings, on the tyres' share.
    pub slide: f64,
    /// `min_i N_i / share_i` over the bilateral normal loads, clamped to [-1000, 1].
    pub liftoff: f64,
    /// The contact point (file order, 0-based) that sets the lift-off margin.
    pub critical_gear: usize,
    /// Load pressing on the deck, N: `N = -F_z`, or with taut lashings the sum of the tyres' normal loads.
    pub pressing_n: f64,
}

fn clamp_margin(m: f64) -> f64 {
    if m.is_nan() { MARGIN_FLOOR } else { m.clamp(MARGIN_FLOOR, 1.0) }
}

/// Normal loads of a rigid helicopter on its contact points from the applied load alone (used only where
/// the compliant system has no solution).
///
/// About the deck point G under the c.g. the applied load has the moment `M_G = M + (0, 0, h) x F`; the
/// in-plane tyre forces act in the deck plane and add none about G's x and y axes, so
/// `sum N_i = -F_z`, `sum y_i N_i = -M_G,x`, `sum x_i N_i = M_G,y`: statically determinate for three points
/// (schema 1: mains at `x = a, y = -+t`, the tail wheel at `x = -b`); for more, the least-squares share.
fn rigid_normal_loads(ac: &Aircraft, gears: &GearSet, eq: &Equilibrium) -> [f64; MAX_GEAR] {
    let n = -eq.load_n.z;
    let m_ground = eq.moment_nm + Vector3::new(0.0, 0.0, ac.cg_height_m()).cross(&eq.load_n);
    let mut out = [0.0; MAX_GEAR];
    if let GearLayout::ThreeWheel(tw) = &ac.layout {
        let (a, b, t) = (tw.main_ahead_m, tw.tail_behind_m(), tw.half_track_m);
        let tail = (a * n - m_ground.y) / (a + b);
        let mains = n - tail;
        let left_minus_right = -m_ground.x / t;
        out[..3].copy_from_slice(&[0.5 * (mains - left_minus_right), 0.5 * (mains + left_minus_right), tail]);
        return out;
    }
    // rows (1, y_i, x_i): A N = b, N = A^T (A A^T)^-1 b (exact for three points)
    let rhs = Vector3::new(n, -m_ground.x, m_ground.y);
    let mut aat = Matrix3::zeros();
    for g in gears.as_slice() {
        let c = Vector3::new(1.0, g.point_m.y, g.point_m.x);
        aat += c * c.transpose();
    }
    if let Some(inv) = aat.try_inverse() {
        let lambda = inv * rhs;
        for (o, g) in out.iter_mut().zip(gears.as_slice()) {
            *o = lambda.dot(&Vector3::new(1.0, g.point_m.y, g.point_m.x));
        }
    }
    out
}

/// The slide margin of a total applied load (MODEL.md section 5), clamped: it depends on the load alone.
pub fn slide_margin(cfg: &Config, load_n: &Vector3<f64>) -> f64 {
    let pressing_n = -load_n.z;
    // sqrt of the sum of squares, not hypot: hypot@GLIBC_2.35 would raise the FMU binary's glibc floor
    let f_xy = (load_n.x * load_n.x + load_n.y * load_n.y).sqrt();
    let capacity = cfg.friction_efficiency * cfg.friction * pressing_n;
    let mut slide = if capacity > 0.0 {
        1.0 - f_xy / capacity
    } else if f_xy == 0.0 {
        1.0
    } else {
        MARGIN_FLOOR
    };
    if pressing_n.is_nan() || pressing_n <= 0.0 {
        // Airborne: nothing presses the helicopter onto the deck, so no friction holds it, whatever the
        // in-plane load. The margin says so: an airborne status never reads a secure slide margin, nor a
        // "never" limit angle.
        slide = slide.min(0.0);
    }
    clamp_margin(slide)
}

/// The slide margin on the tyres' share (MODEL.md section 10, taut lashings):
/// `1 - |sum of tyre in-plane forces| / (eta mu sum N_i)`, clamped; the sum of the normal loads with it.
fn tyre_slide_margin(cfg: &Config, eq: &Equilibrium) -> (f64, f64) {
    let mut t = Vector3::zeros();
    for f in &eq.gear_force_n[..eq.gear_count] {
        t += f;
    }
    // the tyres' share is the load they balance, -t: the section 5 margin of that load
    (slide_margin(cfg, &(-t)), t.z)
}

/// The per-tyre slide margin of a converged solution (MODEL.md section 10, "Slide per tyre";
/// [`super::slide`]): the spring solution's tyre forces and yaw moment about the c.g.'s deck point against
/// each tyre's capacity `eta mu N_i` along the axes its law holds (those with stiffness after the law), not
/// clamped.
fn per_tyre_slide_margin(cfg: &Config, gears: &GearSet, eq: &Equilibrium) -> f64 {
    let eta_mu = cfg.friction_efficiency * cfg.friction;
    let mut tyres = [TyreHold { point_m: Vector2::zeros(), capacity_n: 0.0, holds_x: false, holds_y: false }; MAX_GEAR];
    let (mut force, mut moment) = (Vector2::zeros(), 0.0);
    for (i, (g, f)) in gears.as_slice().iter().zip(eq.gear_forces()).enumerate() {
        let p = g.point_m.xy();
        force += f.xy();
        moment += p.x * f.y - p.y * f.x;
        tyres[i] = TyreHold {
            point_m: p,
            capacity_n: (eta_mu * f.z).max(0.0),
            holds_x: g.stiffness_npm.x > 0.0,
            holds_y: g.stiffness_npm.y > 0.0,
        };
    }
    slide::tyre_margin(&tyres[..gears.len()], force, moment)
}

impl Instant<'_> {
    /// Slide and lift-off margins at this instant (one solve).
    pub fn margins(&self) -> Margins {
        self.margins_of(&self.solve())
    }

    /// Margins of a bilateral solution of this instant (MODEL.md sections 5 and 10).
    pub(crate) fn margins_of(&self, eq: &Equilibrium) -> Margins {
        let (ac, cfg, gears) = (self.aircraft(), self.config(), self.gears());
        let (mut slide, pressing_n) = if eq.active_lashing != 0 && eq.converged {
            tyre_slide_margin(cfg, eq)
        } else {
            (slide_margin(cfg, &eq.load_n), -eq.load_n.z)
        };
        // with taut lashings the tyres' share of the spring solution is judged: conservative, since tyres that
        // start to slip may hand load to the chains (MODEL.md section 10, tests/slide_onset.rs)
        if eq.converged && ac.slide_criterion_in(cfg) == SlideCriterion::Tyres {
            slide = per_tyre_slide_margin(cfg, gears, eq);
            if pressing_n.is_nan() || pressing_n <= 0.0 {
                // airborne: as `slide_margin` says
                slide = slide.min(0.0);
            }
            slide = clamp_margin(slide);
        }
        let mut normals = [0.0; MAX_GEAR];
        if eq.converged {
            for (n, f) in normals.iter_mut().zip(eq.gear_forces()) {
                *n = f.z;
            }
        } else {
            normals = rigid_normal_loads(ac, gears, eq);
        }
        let mut liftoff = f64::INFINITY;
        let mut critical_gear = 0;
        for (i, g) in gears.as_slice().iter().enumerate() {
            let m = normals[i] / g.preload_n;
            if m < liftoff {
                liftoff = m;
                critical_gear = i;
            }
        }
        if !eq.converged {
            // no equilibrium exists: the helicopter is tipping whatever the rigid estimate says
            liftoff = liftoff.min(MARGIN_FLOOR);
        }
        if pressing_n.is_nan() || pressing_n <= 0.0 {
            // Airborne: no wheel carries load; an airborne status never reads a secure lift-off margin (the
            // slide margin says the same through `slide_margin`).
            liftoff = liftoff.min(0.0);
        }
        Margins { slide, liftoff: clamp_margin(liftoff), critical_gear, pressing_n }
    }
}

/// Everything the FMU reports for one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Assessment {
    /// The bilateral solution at the present inputs (the 3-wheel solution for three points).
    pub equilibrium: Equilibrium,
    /// With four or more points and one off the deck: the one-sided solution whose forces are reported
    /// (its applied load differs from the bilateral one's where the aerodynamics depend on the attitude);
    /// once the stance is lost (tipping), the last one tried, and the forces reported are those of the last
    /// supported roll (`onset_roll_rad`).
    pub one_sided: Option<Equilibrium>,
    pub margins: Margins,
    /// Reported contact forces (deck on helicopter, H axes), file order, the first `gear_count` meaningful:
    /// one-sided, redistributed past lift-off, zero when airborne.
    pub gear_force_n: [Vector3<f64>; MAX_GEAR],
    pub gear_count: usize,
    /// Reported lashing tensions, N, file order (zero when slack or not lashed).
    pub lashing_tension_n: [f64; MAX_LASHING],
    pub lashing_count: usize,
    /// `1 - max_j T_j / tb_j` over the lashings, clamped to [-1000, 1]; 1 when not lashed.
    pub securing_margin: f64,
    /// Reported helicopter rotation and c.g. displacement (the onset values once tipping).
    pub rotation_rad: Vector3<f64>,
    pub displacement_m: Vector3<f64>,
    pub slide_active: bool,
    pub liftoff_active: bool,
    /// The contact point (0-based, file order) that lifted first, when `liftoff_active`; the FMU's
    /// `liftoff.wheel` is this plus one.
    pub liftoff_wheel: Option<usize>,
    /// Ship roll at which the lifted wheel's load crossed zero (other inputs as now), when found (three
    /// contact points); with four or more, once tipping, the last roll at which the stance held.
    pub onset_roll_rad: Option<f64>,
    pub status: Status,
}

impl Assessment {
    /// The reported contact forces of the aircraft's points (the first `gear_count`).
    pub fn gear_forces(&self) -> &[Vector3<f64>] {
        &self.gear_force_n[..self.gear_count]
    }

    /// The reported lashing tensions (the first `lashing_count`).
    pub fn lashing_tensions(&self) -> &[f64] {
        &self.lashing_tension_n[..self.lashing_count]
    }
}

/// Solves the instant `deck` and applies the criteria of MODEL.md section 5: [`Instant::assess`] of a
/// fresh instant.
pub fn assess(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Assessment {
    Instant::new(ac, cfg, deck).assess()
}

/// `1 - max_j T_j / tb_j`, clamped (MODEL.md section 10).
fn securing_margin(ac: &Aircraft, cfg: &Config, tensions: &[f64]) -> f64 {
    if !cfg.lashed || ac.lashings.is_empty() {
        return 1.0;
    }
    let worst = ac.lashings.iter().zip(tensions).map(|(l, t)| t / l.breaking_load_n).fold(f64::NEG_INFINITY, f64::max);
    clamp_margin(1.0 - worst)
}

impl Instant<'_> {
    /// Solves the instant and applies the criteria of MODEL.md section 5: margins, flags, status and the
    /// reported loads (one-sided, redistributed past lift-off, zero when airborne).
    pub fn assess(&self) -> Assessment {
        self.judge(&self.solve())
    }

    /// The criteria applied to this instant's bilateral solution `eq`.
    fn judge(&self, eq: &Equilibrium) -> Assessment {
        let (ac, cfg, gears) = (self.aircraft(), self.config(), self.gears());
        let margins = self.margins_of(eq);
        let airborne = margins.pressing_n <= 0.0;
        let slide_active = margins.slide <= 0.0;
        let liftoff_active = margins.liftoff <= 0.0;
        let mut tipping = liftoff_active;
        let mut out = Assessment {
            equilibrium: *eq,
            one_sided: None,
            margins,
            gear_force_n: eq.gear_force_n,
            gear_count: eq.gear_count,
            lashing_tension_n: eq.lashing_tension_n,
            lashing_count: eq.lashing_count,
            securing_margin: 1.0,
            rotation_rad: eq.rotation_rad,
            displacement_m: eq.displacement_m,
            slide_active,
            liftoff_active,
            liftoff_wheel: liftoff_active.then_some(margins.critical_gear),
            onset_roll_rad: None,
            status: Status::Secure,
        };
        if eq.gear_count >= 4 {
            // one-sided contact while a stable support remains, every stance on the way checked, the bilateral
            // one included (MODEL.md section 10)
            let (one_sided, supported) = self.solve_one_sided(eq);
            let supported = supported && eq.converged;
            if liftoff_active || !supported {
                tipping = !supported;
                out.liftoff_active = true;
                out.liftoff_wheel = Some(margins.critical_gear);
                out.gear_force_n = one_sided.gear_force_n;
                out.lashing_tension_n = one_sided.lashing_tension_n;
                out.rotation_rad = one_sided.rotation_rad;
                out.displacement_m = one_sided.displacement_m;
                out.one_sided = Some(one_sided);
                if !supported {
                    // past the loss of the stance: the last supported solution on the way back toward a level
                    // deck, as the onset solution of three points; none (the stance is lost at a level deck
                    // too): the level static state, the rigid split of the load clamped at zero
                    match self.last_supported() {
                        Some((roll, last)) => {
                            out.onset_roll_rad = Some(roll);
                            out.gear_force_n = last.gear_force_n;
                            out.lashing_tension_n = last.lashing_tension_n;
                            out.rotation_rad = last.rotation_rad;
                            out.displacement_m = last.displacement_m;
                        }
                        None => {
                            out.gear_force_n = rigid_forces(ac, gears, eq);
                            out.lashing_tension_n = [0.0; MAX_LASHING];
                            out.rotation_rad = Vector3::zeros();
                            out.displacement_m = Vector3::zeros();
                        }
                    }
                }
            }
        } else if liftoff_active {
            let wheel = margins.critical_gear;
            if let Some((roll, onset)) = self.onset_from(wheel, eq) {
                out.onset_roll_rad = Some(roll);
                out.rotation_rad = onset.rotation_rad;
                out.displacement_m = onset.displacement_m;
            }
            out.gear_force_n = redistribute(ac, gears, eq, wheel);
        }
        out.status = if airborne {
            Status::Airborne
        } else if tipping {
            Status::Tipping
        } else if slide_active {
            Status::Sliding
        } else {
            Status::Secure
        };
        if airborne {
            out.gear_force_n = [Vector3::zeros(); MAX_GEAR];
        }
        for f in out.gear_force_n.iter_mut() {
            f.z = f.z.max(0.0);
        }
        for t in out.lashing_tension_n.iter_mut() {
            *t = t.max(0.0);
        }
        out.securing_margin = securing_margin(ac, cfg, &out.lashing_tension_n[..out.lashing_count]);
        out
    }

    /// Four or more contact points past the loss of their stance (MODEL.md section 10): the ship roll
    /// nearest the present one, on the way back toward a level deck, at which the one-sided solution still
    /// holds ([`Instant::solve_one_sided`], every stance checked), with that solution; other inputs as now.
    /// Bisection on the roll to 1e-9 rad (the held/lost verdict has no slope to follow). `None` when the
    /// stance is lost at a level deck too (not caused by roll).
    fn last_supported(&self) -> Option<(f64, Equilibrium)> {
        let at = |roll: f64| {
            let q = self.rolled(roll);
            let eq = q.solve();
            let (one_sided, held) = q.solve_one_sided(&eq);
            (held && eq.converged).then_some(one_sided)
        };
        let (mut a, mut held) = (0.0, at(0.0)?);
        let mut b = self.deck().roll_rad;
        while (b - a).abs() > 1e-9 {
            let c = 0.5 * (a + b);
            match at(c) {
                Some(eq) => (a, held) = (c, eq),
                None => b = c,
            }
        }
        Some((a, held))
    }

    /// The ship roll nearest the present one, on the way back toward a level deck, at which `wheel`'s
    /// 3-wheel normal load crosses zero, with the 3-wheel solution there (other inputs as now). `None` when
    /// the wheel is off at a level deck too (lift-off not caused by roll).
    pub fn onset(&self, wheel: usize) -> Option<(f64, Equilibrium)> {
        self.onset_from(wheel, &self.solve())
    }

    /// [`Instant::onset`] from this instant's bilateral solution `eq` (the solve at the present roll).
    fn onset_from(&self, wheel: usize, eq: &Equilibrium) -> Option<(f64, Equilibrium)> {
        let share = self.gears()[wheel].preload_n;
        let margin = |eq: &Equilibrium| if eq.converged { eq.gear_force_n[wheel].z / share } else { -1.0 };
        let at = |roll: f64| {
            let eq = self.rolled(roll).solve();
            (margin(&eq), eq)
        };
        let (g0, eq0) = at(0.0);
        if g0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let roll = self.deck().roll_rad;
        let g1 = margin(eq);
        if g1 > 0.0 {
            return Some((roll, *eq));
        }
        // Illinois regula falsi on [0, roll]: deterministic, a few solves
        let (mut a, mut fa, mut ea) = (0.0, g0, eq0);
        let (mut b, mut fb) = (roll, g1);
        let mut side = 0;
        for _ in 0..80 {
            if (b - a).abs() < 1e-10 {
                break;
            }
            let c = (a * fb - b * fa) / (fb - fa);
            let c = if c.is_finite() && (c - a) * (c - b) < 0.0 { c } else { 0.5 * (a + b) };
            let (fc, ec) = at(c);
            if fc > 0.0 {
                (a, fa, ea) = (c, fc, ec);
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                (b, fb) = (c, fc);
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
            if fc == 0.0 {
                break;
            }
        }
        // the last solution with the wheel still (just) on the deck
        Some((a, ea))
    }
}

/// The rigid split of the applied load ([`rigid_normal_loads`]) as contact forces, normal loads clamped at
/// zero and the in-plane load shared in proportion to them: what is reported when no supported solution
/// exists.
fn rigid_forces(ac: &Aircraft, gears: &GearSet, eq: &Equilibrium) -> [Vector3<f64>; MAX_GEAR] {
    let mut normals = rigid_normal_loads(ac, gears, eq);
    let n = &mut normals[..gears.len()];
    n.iter_mut().for_each(|v| *v = v.max(0.0));
    let total: f64 = n.iter().sum();
    let in_plane = -eq.load_n.xy();
    let mut out = [Vector3::zeros(); MAX_GEAR];
    if total > 0.0 {
        for (o, v) in out.iter_mut().zip(n.iter()) {
            let share = v / total;
            *o = Vector3::new(in_plane.x * share, in_plane.y * share, *v);
        }
    }
    out
}

/// Past lift-off with three contact points (MODEL.md section 5): the lifted wheel reports 0; the other two
/// share the normal load by the lever rule along their support line, and the in-plane load in proportion
/// to their normal loads.
fn redistribute(ac: &Aircraft, gears: &GearSet, eq: &Equilibrium, lifted: usize) -> [Vector3<f64>; MAX_GEAR] {
    let n_total = -eq.load_n.z;
    let mut out = [Vector3::zeros(); MAX_GEAR];
    if n_total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return out;
    }
    // centre of the normal load in the deck plane; in-plane forces act in the contact plane, so it is
    // where the applied load's moment puts it
    let normals: [f64; MAX_GEAR] =
        if eq.converged { std::array::from_fn(|i| eq.gear_force_n[i].z) } else { rigid_normal_loads(ac, gears, eq) };
    let centre =
        gears.as_slice().iter().zip(normals).fold(Vector2::zeros(), |acc, (g, n)| acc + g.point_m.xy() * n) / n_total;
    let (j, k) = match lifted {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    let pj = gears[j].point_m.xy();
    let pk = gears[k].point_m.xy();
    let line = pk - pj;
    let s = ((centre - pj).dot(&line) / line.norm_squared()).clamp(0.0, 1.0);
    let in_plane = -eq.load_n.xy();
    for (i, share) in [(j, 1.0 - s), (k, s)] {
        let n = share * n_total;
        out[i] = Vector3::new(in_plane.x * share, in_plane.y * share, n);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rigid_loads_balance_the_applied_load_like_the_compliant_solution_of_a_stiff_aircraft() {
        let mut ac = Aircraft::sh2f();
        let tw = ac.three_wheel_mut().unwrap();
        tw.main_stiffness_npm *= 1e6;
        tw.tail_stiffness_npm *= 1e6;
        let cfg = Config::reference(ac.friction_efficiency);
        let deck = DeckState {
            roll_rad: 0.15,
            pitch_rad: -0.04,
            pitch_accel_radps2: 0.2,
            accel_deck_mps2: Vector3::new(0.5, -0.7, 1.0),
            wind_speed_mps: 15.0,
            wind_direction_rad: 1.0,
            ..Default::default()
        };
        let eq = Instant::new(&ac, &cfg, &deck).solve();
        let rigid = rigid_normal_loads(&ac, &ac.gears(true), &eq);
        for (w, (r, f)) in rigid.iter().zip(&eq.gear_force_n).enumerate() {
            assert!((r - f.z).abs() < 1e-3 * ac.weight_n, "wheel {w}: {r} vs {}", f.z);
        }
    }
}
