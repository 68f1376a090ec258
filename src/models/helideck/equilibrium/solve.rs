//! The solves of a prepared instant (MODEL.md sections 4 and 10): the fixed point on the aerodynamics,
//! lashings going slack, and with four or more contact points one-sided contact, every stance checked.

use nalgebra::{Vector3, Vector6};

use crate::models::helideck::gear::{self, GearSet, LashSet, MAX_GEAR, MAX_LASHING};

use super::{Blocks, Equilibrium, Instant, MAX_PASSES, ROTATION_TOLERANCE_RAD, finite_or_zero, normal_centre};

impl Instant<'_> {
    /// Fixed-point iteration on the aerodynamics from `r = 0` (MODEL.md section 4) until
    /// `|delta r| < 1e-12 rad`, every contact point bilateral, lashings going slack taken out (MODEL.md
    /// section 10).
    pub fn solve(&self) -> Equilibrium {
        self.solve_from(Vector3::zeros(), ROTATION_TOLERANCE_RAD)
    }

    /// [`Instant::solve`] with the fixed point started from `r0` instead of `r = 0` and stopped at
    /// `|delta r| < tolerance` (the limit search starts it near the answer and needs less than 1e-12 rad).
    pub(crate) fn solve_from(&self, r0: Vector3<f64>, tolerance_rad: f64) -> Equilibrium {
        let blocks = &self.support().blocks;
        if blocks.lashings == 0 {
            // (in tail position: the solution is built where the caller wants it, not copied)
            self.fixed_point(blocks, r0, tolerance_rad)
        } else {
            self.slacken(self.fixed_point(blocks, r0, tolerance_rad), *blocks, tolerance_rad)
        }
    }

    /// Takes out, one at a time, the lashing whose tension is most negative and solves again, until every
    /// lashing left is taut (each pass takes one out: at most [`MAX_LASHING`] passes).
    fn slacken(&self, mut eq: Equilibrium, mut blocks: Blocks, tolerance_rad: f64) -> Equilibrium {
        while blocks.lashings != 0 && eq.converged {
            let slack = (0..self.lashings().len())
                .filter(|j| blocks.lashings & (1 << j) != 0)
                .map(|j| (j, self.lashings().as_slice()[j].tension(&eq.displacement_m, &eq.rotation_rad)))
                .filter(|(_, t)| *t < 0.0)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some((j, _)) = slack else { break };
            blocks = Blocks::new(self.gears(), blocks.gears, self.lashings(), blocks.lashings & !(1 << j));
            eq = self.fixed_point(&blocks, eq.rotation_rad, tolerance_rad);
        }
        eq
    }

    /// Whether the stance of `eq` (its contact points and taut lashings) holds it (MODEL.md section 10,
    /// "Every stance checked"): a converged solve, the stance statically stable under the solution's applied
    /// force ([`Blocks::holds`]), and the helicopter's rotation on its gear within
    /// [`MAX_STANCE_ROTATION_RAD`].
    pub fn stance_holds(&self, eq: &Equilibrium) -> bool {
        let blocks = Blocks::new(self.gears(), eq.active_gear, self.lashings(), eq.active_lashing);
        stance_holds_in(self.gears(), self.lashings(), &blocks, eq)
    }

    /// One-sided contact with four or more points (MODEL.md section 10): from the bilateral solution `eq`,
    /// takes out the point whose normal load is most negative and solves again, as long as the points left
    /// give a stable support (at least three not on one line, the centre of the normal load inside their
    /// polygon) and every stance on the way holds ([`Instant::stance_holds`]: the bilateral one too).
    /// Returns the last solution and whether the support held (false: the helicopter is tipping; the
    /// solution is then the last one before the support was lost, not a supported one: criteria.rs reports
    /// the solution at the last supported roll instead). With three points nothing is taken out and nothing
    /// checked (MODEL.md section 5).
    pub fn solve_one_sided(&self, eq: &Equilibrium) -> (Equilibrium, bool) {
        let mut eq = *eq;
        if self.gears().len() < 4 || !eq.converged {
            return (eq, true);
        }
        let mut blocks = Blocks::new(self.gears(), eq.active_gear, self.lashings(), eq.active_lashing);
        if !stance_holds_in(self.gears(), self.lashings(), &blocks, &eq) {
            return (eq, false);
        }
        loop {
            let lifted = (0..self.gears().len())
                .filter(|i| blocks.gears & (1 << i) != 0)
                .map(|i| (i, eq.gear_force_n[i].z))
                .filter(|(_, n)| *n < 0.0)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some((i, _)) = lifted else { return (eq, true) };
            let keep = blocks.gears & !(1 << i);
            let Some(centre) = normal_centre(self.gears(), &eq) else { return (eq, false) };
            if !gear::stable_support(self.gears().as_slice(), keep, &centre) {
                return (eq, false);
            }
            blocks = Blocks::new(self.gears(), keep, self.lashings(), blocks.lashings);
            let next = self.fixed_point(&blocks, eq.rotation_rad, ROTATION_TOLERANCE_RAD);
            let next = self.slacken(next, blocks, ROTATION_TOLERANCE_RAD);
            blocks = Blocks::new(self.gears(), next.active_gear, self.lashings(), next.active_lashing);
            if !stance_holds_in(self.gears(), self.lashings(), &blocks, &next) {
                return (eq, false);
            }
            eq = next;
        }
    }

    /// The fixed point of one contact and lashing set, accelerated by Anderson mixing of depth 1 (a secant
    /// step on the last two passes: same fixed point, about half the passes at 40 kt). The reported loads are
    /// those of the last linear solve, so force and moment balance hold to round-off.
    fn fixed_point(&self, blocks: &Blocks, r0: Vector3<f64>, tolerance_rad: f64) -> Equilibrium {
        let mut r = r0;
        let (mut force, mut moment) = self.loads(&r);
        let mut previous: Option<(Vector3<f64>, Vector3<f64>)> = None;
        let mut x = Vector6::zeros();
        let mut converged = false;
        let mut passes = 0;
        while passes < MAX_PASSES {
            passes += 1;
            let Some(next) = blocks.linear(&force, &moment) else { break };
            x = next;
            let g = x.fixed_rows::<3>(3).into_owned();
            let f = g - r;
            if !self.has_air() || f.amax() < tolerance_rad {
                converged = true;
                break;
            }
            let mut r_next = g;
            if let Some((f0, g0)) = previous {
                let df = f - f0;
                let d2 = df.norm_squared();
                let gamma = f.dot(&df) / d2;
                if d2 > 0.0 && gamma.is_finite() {
                    r_next = g - gamma * (g - g0);
                }
            }
            previous = Some((f, g));
            r = r_next;
            (force, moment) = self.loads(&r);
        }
        let r = x.fixed_rows::<3>(3).into_owned();
        let u = x.fixed_rows::<3>(0).into_owned();
        let mut gear_force_n = [Vector3::zeros(); MAX_GEAR];
        for (i, (out, g)) in gear_force_n.iter_mut().zip(self.gears().as_slice()).enumerate() {
            if blocks.gears & (1 << i) != 0 {
                // F_i = F0_i - K_i T_i x, T_i x = u + r x p_i
                let d = u + r.cross(&g.point_m);
                *out = Vector3::new(0.0, 0.0, g.preload_n) - g.stiffness_npm.component_mul(&d);
            }
        }
        let mut lashing_tension_n = [0.0; MAX_LASHING];
        for (j, (t, l)) in lashing_tension_n.iter_mut().zip(self.lashings().as_slice()).enumerate() {
            if blocks.lashings & (1 << j) != 0 {
                *t = l.tension(&u, &r);
            }
        }
        if !converged {
            x = Vector6::zeros();
            gear_force_n = [Vector3::zeros(); MAX_GEAR];
            lashing_tension_n = [0.0; MAX_LASHING];
        }
        Equilibrium {
            displacement_m: x.fixed_rows::<3>(0).into_owned(),
            rotation_rad: x.fixed_rows::<3>(3).into_owned(),
            gear_force_n,
            gear_count: self.gears().len(),
            active_gear: blocks.gears,
            lashing_tension_n,
            lashing_count: self.lashings().len(),
            active_lashing: blocks.lashings,
            load_n: finite_or_zero(force),
            moment_nm: finite_or_zero(moment),
            passes,
            converged,
        }
    }
}

/// Largest rotation of the helicopter on its gear (any component of `r`) that a reported four-or-more-point
/// solution may have (MODEL.md section 10): past it the small-rotation model of section 4 (`sin r = r`,
/// loads in the undeflected geometry) no longer represents the helicopter and the stance counts as lost.
/// Origin: helideck's judgement; at 15 deg `sin r = r` is 1.2 % off and `cos r = 1` 3.4 %, and a stance that
/// holds turns far less (the SH-2F 5.8 deg at its lift-off threshold; the layouts of tests/stances.rs at
/// most 6.2 deg calm and 8.4 deg in a 30 kt beam wind, swept to 45 deg of ship roll).
pub const MAX_STANCE_ROTATION_RAD: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// [`Instant::stance_holds`] on the stance's blocks.
fn stance_holds_in(gears: &GearSet, lashings: &LashSet, blocks: &Blocks, eq: &Equilibrium) -> bool {
    eq.converged && eq.rotation_rad.amax() <= MAX_STANCE_ROTATION_RAD && blocks.holds(gears, lashings, &eq.load_n)
}
