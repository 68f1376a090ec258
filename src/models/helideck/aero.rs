//! Aerodynamic sets (MODEL.md section 3): fuselage (always), plus one rotor state: turning, stopped with
//! blades extended, or folded. Everything returns force and moment about the c.g. in H axes.

use nalgebra::{Matrix3, Vector3};
use std::f64::consts::{PI, TAU};

use super::frames::{body_to_h, h_to_body};

/// Rotor state, as the FMU's `rotor.state` codes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RotorState {
    Turning = 1,
    Stopped = 2,
    Folded = 3,
}

impl RotorState {
    pub fn from_code(code: i32) -> Option<RotorState> {
        match code {
            1 => Some(RotorState::Turning),
            2 => Some(RotorState::Stopped),
            3 => Some(RotorState::Folded),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            RotorState::Turning => "turning",
            RotorState::Stopped => "stopped",
            RotorState::Folded => "folded",
        }
    }
}

/// Axes a table's forces and moments are written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableFrame {
    /// Body axes; the table's azimuth is the wind angle from the nose, `psi_WA`.
    Body,
    /// Rotor axes (x along blade no. 1, z along the shaft through the c.g.); the azimuth is the wind angle
    /// from blade no. 1, `psi_WB`; the result is turned by the blade azimuth `psi_BA` into body axes.
    Rotor,
}

/// A periodic azimuth table: per row, force (m^2) and moment (m^3) at zero disc angle of attack and their
/// slopes per radian of disc angle of attack; times the dynamic pressure they give N and N m.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTable {
    /// Azimuths in [0, 2 pi), strictly increasing.
    azimuth_rad: Vec<f64>,
    /// `[Fx, Fy, Fz, Mx, My, Mz, dFx, dFy, dFz, dMx, dMy, dMz]` per row.
    values: Vec<[f64; 12]>,
    pub frame: TableFrame,
}

impl AeroTable {
    /// Builds a table from `(azimuth_rad, values)` rows. A last row at 2 pi must repeat the row at 0
    /// (it is then dropped); anything else outside [0, 2 pi), or not strictly increasing, is refused.
    pub fn new(mut rows: Vec<(f64, [f64; 12])>, frame: TableFrame) -> Result<AeroTable, String> {
        if rows.is_empty() {
            return Err("the table has no rows".into());
        }
        if rows[0].0 != 0.0 {
            return Err(format!("the first azimuth is {} rad, expected 0", rows[0].0));
        }
        let last = rows[rows.len() - 1];
        if (last.0 - TAU).abs() < 1e-9 {
            let first = rows[0].1;
            if last.1.iter().zip(first.iter()).any(|(a, b)| (a - b).abs() > 1e-9 * (1.0 + b.abs())) {
                return Err("the row at 360 deg differs from the row at 0 deg: the table is not periodic".into());
            }
            rows.pop();
        }
        for w in rows.windows(2) {
            if w[1].0.partial_cmp(&w[0].0) != Some(std::cmp::Ordering::Greater) {
                return Err(format!("azimuths must increase strictly ({} then {} rad)", w[0].0, w[1].0));
            }
        }
        if rows[rows.len() - 1].0 >= TAU {
            return Err("azimuths must stay below 360 deg (or end at 360 deg repeating the 0 deg row)".into());
        }
        let (azimuth_rad, values) = rows.into_iter().unzip();
        Ok(AeroTable { azimuth_rad, values, frame })
    }

    /// Rows as `(azimuth_rad, values)`.
    pub fn rows(&self) -> impl Iterator<Item = (f64, &[f64; 12])> {
        self.azimuth_rad.iter().copied().zip(self.values.iter())
    }

    /// Periodic linear interpolation at azimuth `psi` (any real), then the linear disc-angle-of-attack
    /// model: `C(psi, alpha) = C0(psi) + alpha dC/dalpha(psi)`. Returns (force m^2, moment m^3).
    pub fn coefficients(&self, psi_rad: f64, alpha_rad: f64) -> (Vector3<f64>, Vector3<f64>) {
        let psi = psi_rad.rem_euclid(TAU);
        let n = self.azimuth_rad.len();
        // index of the last azimuth <= psi (rows are few: a binary search beats a scan only past ~16)
        let i = match self.azimuth_rad.binary_search_by(|a| a.total_cmp(&psi)) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        };
        let j = (i + 1) % n;
        let a0 = self.azimuth_rad[i];
        let a1 = if j == 0 { TAU } else { self.azimuth_rad[j] };
        let f = if a1 > a0 { ((psi - a0) / (a1 - a0)).clamp(0.0, 1.0) } else { 0.0 };
        let (r0, r1) = (&self.values[i], &self.values[j]);
        let c = |k: usize| {
            let v0 = r0[k] + alpha_rad * r0[k + 6];
            let v1 = r1[k] + alpha_rad * r1[k + 6];
            v0 + f * (v1 - v0)
        };
        (Vector3::new(c(0), c(1), c(2)), Vector3::new(c(3), c(4), c(5)))
    }
}

/// Rotor turning (MODEL.md section 3): lift `K_V w` along the earth vertical, collective thrust along the
/// shaft (body z), both at an effective point `(x_R, 0, z_R)`; optional derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct TurningRotor {
    /// `K_V`, N per m/s of upflow through the disc (not scaled by dynamic pressure).
    pub lift_per_upflow: f64,
    /// Effective point of lift and thrust in body axes, m.
    pub point_b_m: Vector3<f64>,
    pub force_per_alpha_m2: Vector3<f64>,
    pub moment_per_alpha_m3: Vector3<f64>,
    pub force_per_pitch_rate: Vector3<f64>,
    pub moment_per_pitch_rate: Vector3<f64>,
}

impl TurningRotor {
    fn has_alpha_derivatives(&self) -> bool {
        self.force_per_alpha_m2 != Vector3::zeros() || self.moment_per_alpha_m3 != Vector3::zeros()
    }
}

/// What the aerodynamic loads depend on, besides the helicopter's small rotation `r`.
#[derive(Debug, Clone, Copy)]
pub struct AeroInputs<'a> {
    pub fuselage_side_area_m2: f64,
    pub fuselage_drag_area_m2: f64,
    pub fuselage_height_m: f64,
    pub fuselage_table: Option<&'a AeroTable>,
    pub density_kgpm3: f64,
    pub rotor: RotorSet<'a>,
    /// Air velocity relative to the helicopter in H axes, m/s.
    pub air_h_mps: Vector3<f64>,
    /// Earth vertical (up) in H axes.
    pub up_h: Vector3<f64>,
    /// Ship pitch rate, rad/s (turning-rotor pitch-rate derivatives).
    pub pitch_rate_radps: f64,
}

/// The rotor state with its data.
#[derive(Debug, Clone, Copy)]
pub enum RotorSet<'a> {
    Turning { rotor: &'a TurningRotor, thrust_n: f64 },
    Stopped { table: &'a AeroTable, blade_azimuth_rad: f64 },
    Folded { table: &'a AeroTable },
}

/// How body axes and H axes map onto each other: the first-order small rotation of the quasi-steady model
/// (MODEL.md section 2) or an exact rotation matrix (the dynamic mode, MODEL.md section 9).
trait BodyMap {
    fn to_body(&self, v_h: &Vector3<f64>) -> Vector3<f64>;
    fn to_h(&self, v_b: &Vector3<f64>) -> Vector3<f64>;
}

/// `v_B = v_H - r x v_H`, `v_H = v_B + r x v_B`.
struct SmallRotation<'r>(&'r Vector3<f64>);

impl BodyMap for SmallRotation<'_> {
    #[inline]
    fn to_body(&self, v_h: &Vector3<f64>) -> Vector3<f64> {
        h_to_body(self.0, v_h)
    }
    #[inline]
    fn to_h(&self, v_b: &Vector3<f64>) -> Vector3<f64> {
        body_to_h(self.0, v_b)
    }
}

/// `v_H = R v_B`, `R` orthonormal.
struct Rotation<'r>(&'r Matrix3<f64>);

impl BodyMap for Rotation<'_> {
    #[inline]
    fn to_body(&self, v_h: &Vector3<f64>) -> Vector3<f64> {
        self.0.tr_mul(v_h)
    }
    #[inline]
    fn to_h(&self, v_b: &Vector3<f64>) -> Vector3<f64> {
        self.0 * v_b
    }
}

/// Total aerodynamic force and moment about the c.g., H axes, for helicopter rotation `r`.
pub fn aero_load(inp: &AeroInputs<'_>, r: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    aero_load_with(inp, &SmallRotation(r))
}

/// [`aero_load`] for a helicopter at the exact attitude `body_to_h` (B relative to H, `v_H = R v_B`): the
/// dynamic mode's large rotations (MODEL.md section 9).
pub fn aero_load_rotated(inp: &AeroInputs<'_>, body_to_h: &Matrix3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    aero_load_with(inp, &Rotation(body_to_h))
}

#[inline]
fn aero_load_with<M: BodyMap>(inp: &AeroInputs<'_>, map: &M) -> (Vector3<f64>, Vector3<f64>) {
    let v_b = map.to_body(&inp.air_h_mps);
    let q_d = 0.5 * inp.density_kgpm3 * v_b.norm_squared();
    // Disc angle of attack, + when the air flows up through the disc, and the wind angle from the nose
    // (where the air comes FROM, + toward port) in body axes; only the tabulated sets need them.
    let angles = || {
        let v_xy = (v_b.x * v_b.x + v_b.y * v_b.y).sqrt();
        let alpha = if v_xy > 0.0 || v_b.z != 0.0 { v_b.z.atan2(v_xy) } else { 0.0 };
        let psi_wa = if v_xy > 0.0 { (-v_b.y).atan2(-v_b.x) } else { 0.0 };
        (alpha, psi_wa)
    };

    // Fuselage cross-flow (keeps its cos^2 dependence on deck roll), at (0, 0, z_F).
    let half_rho = 0.5 * inp.density_kgpm3;
    let mut force_b = Vector3::new(
        half_rho * inp.fuselage_drag_area_m2 * v_b.x * v_b.x.abs(),
        half_rho * inp.fuselage_side_area_m2 * v_b.y * v_b.y.abs(),
        0.0,
    );
    let mut moment_b = Vector3::new(0.0, 0.0, inp.fuselage_height_m).cross(&force_b);
    if let Some(t) = inp.fuselage_table {
        let (alpha, psi_wa) = angles();
        let (f, m) = t.coefficients(psi_wa, alpha);
        force_b += q_d * f;
        moment_b += q_d * m;
    }

    // Forces in H axes; extra forces given directly in H axes (earth-vertical rotor lift) go in `force_h`.
    let mut force_h = Vector3::zeros();
    let mut moment_h = Vector3::zeros();
    match inp.rotor {
        RotorSet::Turning { rotor, thrust_n } => {
            let lift_h = inp.up_h * (rotor.lift_per_upflow * v_b.z);
            let thrust_h = map.to_h(&Vector3::new(0.0, 0.0, thrust_n));
            let point_h = map.to_h(&rotor.point_b_m);
            force_h += lift_h + thrust_h;
            moment_h += point_h.cross(&(lift_h + thrust_h));
            if rotor.has_alpha_derivatives() {
                let (alpha, _) = angles();
                force_b += q_d * alpha * rotor.force_per_alpha_m2;
                moment_b += q_d * alpha * rotor.moment_per_alpha_m3;
            }
            force_b += inp.pitch_rate_radps * rotor.force_per_pitch_rate;
            moment_b += inp.pitch_rate_radps * rotor.moment_per_pitch_rate;
        }
        RotorSet::Stopped { table, blade_azimuth_rad } => {
            let (alpha, psi_wa) = angles();
            let (f, m) = table.coefficients(psi_wa - blade_azimuth_rad, alpha);
            let (s, c) = blade_azimuth_rad.sin_cos();
            let turn = |v: Vector3<f64>| Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
            force_b += q_d * turn(f);
            moment_b += q_d * turn(m);
        }
        RotorSet::Folded { table } => {
            let (alpha, psi_wa) = angles();
            let (f, m) = table.coefficients(psi_wa, alpha);
            force_b += q_d * f;
            moment_b += q_d * m;
        }
    }
    (force_h + map.to_h(&force_b), moment_h + map.to_h(&moment_b))
}

/// Parameters of the stopped-rotor strip estimate (MODEL.md section 3; all estimates).
#[derive(Debug, Clone, Copy)]
pub struct StripEstimate {
    pub blades: u32,
    pub chord_m: f64,
    pub radius_m: f64,
    /// Section lift slope per rad on the wind component normal to each blade's span.
    pub lift_slope_per_rad: f64,
    pub hub_drag_area_m2: f64,
    /// Hub above the c.g., m (blade loads act at the hub height).
    pub hub_height_m: f64,
}

impl StripEstimate {
    /// SH-2F: four flat blades of chord 0.56 m and radius 6.71 m, lift slope 2 pi, hub drag area 0.8 m^2
    /// at 2.4 m above the c.g. (estimates).
    pub const SH2F: StripEstimate = StripEstimate {
        blades: 4,
        chord_m: 0.56,
        radius_m: 6.71,
        lift_slope_per_rad: 2.0 * PI,
        hub_drag_area_m2: 0.8,
        hub_height_m: 2.4,
    };

    /// SH-60B Seahawk (docs/AIRCRAFT.md). Origins:
    /// - `blades` 4: public data (UH-60 / S-70 rotor, shared by the SH-60B);
    /// - `chord_m` 0.527: public data, blade chord 1.73 ft of the UH-60 / S-70 main rotor;
    /// - `radius_m` 8.18: public data, main rotor diameter 53 ft 8 in (16.36 m) / 2;
    /// - `lift_slope_per_rad` 2 pi: estimate, flat-plate value as for the SH-2F;
    /// - `hub_drag_area_m2` 1.19: estimate, the SH-2F's 0.8 m^2 times the disc-area ratio (16.36 / 13.41)^2;
    /// - `hub_height_m` 1.67: estimate, rotor hub 3.335 m above the deck (UH-60 station diagram: hub WL 315,
    ///   static ground line WL 183.7) minus the c.g. height 1.6675 m (half the hub height).
    pub const SH60B: StripEstimate = StripEstimate {
        blades: 4,
        chord_m: 0.527,
        radius_m: 8.18,
        lift_slope_per_rad: 2.0 * PI,
        hub_drag_area_m2: 1.19,
        hub_height_m: 1.67,
    };

    /// NH90 NFH (docs/AIRCRAFT.md). Origins:
    /// - `blades` 4: public data;
    /// - `chord_m` 0.58: estimate, read off the public NH90 three-view drawing;
    /// - `radius_m` 8.15: public data, main rotor diameter 16.30 m / 2;
    /// - `lift_slope_per_rad` 2 pi: estimate, flat-plate value as for the SH-2F;
    /// - `hub_drag_area_m2` 1.18: estimate, the SH-2F's 0.8 m^2 times the disc-area ratio (16.30 / 13.41)^2;
    /// - `hub_height_m` 1.88: estimate, rotor hub 3.76 m above the deck (three-view drawing) minus the c.g.
    ///   height 1.88 m (half the hub height).
    pub const NH90: StripEstimate = StripEstimate {
        blades: 4,
        chord_m: 0.58,
        radius_m: 8.15,
        lift_slope_per_rad: 2.0 * PI,
        hub_drag_area_m2: 1.18,
        hub_height_m: 1.88,
    };

    /// Table row at wind angle `psi_wb` from blade no. 1, rotor axes, about the c.g.
    ///
    /// Each flat blade lies in the disc plane along `e_k = (cos b_k, sin b_k, 0)`. For a disc angle of
    /// attack `alpha`, the section sees the in-plane normal component `V_n = V |sin(psi - b_k)|` and the
    /// upflow `V alpha`, so its lift per span is `q_d c a |sin(psi - b_k)| alpha`, along +z, uniform along the
    /// span: a blade of span R carries `q_d c R a |sin(psi - b_k)| alpha` at `R/2` along `e_k`. The hub adds
    /// a drag area along the air velocity `-(cos psi, sin psi, -alpha)` at (0, 0, z_hub).
    pub fn row(&self, psi_wb: f64) -> [f64; 12] {
        let (sp, cp) = psi_wb.sin_cos();
        let z = self.hub_height_m;
        let hub = Vector3::new(0.0, 0.0, z);
        let f0 = Vector3::new(-self.hub_drag_area_m2 * cp, -self.hub_drag_area_m2 * sp, 0.0);
        let m0 = hub.cross(&f0);
        let mut df = Vector3::new(0.0, 0.0, self.hub_drag_area_m2);
        let mut dm = Vector3::zeros();
        for k in 0..self.blades {
            let b = TAU * k as f64 / self.blades as f64;
            let lift = self.chord_m * self.radius_m * self.lift_slope_per_rad * (psi_wb - b).sin().abs();
            let point = Vector3::new(0.5 * self.radius_m * b.cos(), 0.5 * self.radius_m * b.sin(), z);
            let f = Vector3::new(0.0, 0.0, lift);
            df += f;
            dm += point.cross(&f);
        }
        [f0.x, f0.y, f0.z, m0.x, m0.y, m0.z, df.x, df.y, df.z, dm.x, dm.y, dm.z]
    }

    pub fn table(&self, step_deg: f64) -> AeroTable {
        azimuth_table(step_deg, TableFrame::Rotor, |psi| self.row(psi))
    }
}

/// Parameters of the folded-rotor estimate: the folded blades add side area, no lift (MODEL.md section 3).
#[derive(Debug, Clone, Copy)]
pub struct FoldedEstimate {
    pub side_area_m2: f64,
    /// Centre of the added side area from the c.g., body axes, m.
    pub centre_m: [f64; 3],
}

impl FoldedEstimate {
    /// SH-2F: blades folded aft add about 7.5 m^2 of side area centred at (-3.0, 0, 1.2) m (estimates).
    pub const SH2F: FoldedEstimate = FoldedEstimate { side_area_m2: 7.5, centre_m: [-3.0, 0.0, 1.2] };

    /// SH-60B Seahawk (docs/AIRCRAFT.md), scaled from the SH-2F's estimate. Origins:
    /// - `side_area_m2` 8.6: estimate, the SH-2F's 7.5 m^2 times the blade planform ratio
    ///   (4 x 0.527 m x 8.18 m) / (4 x 0.56 m x 6.71 m);
    /// - `centre_m` (-3.66, 0, 0.83): estimate, as the SH-2F's: 3.0 / 6.71 of the rotor radius aft of the hub
    ///   (taken above the c.g.), half the hub height (1.67 m) above the c.g.
    pub const SH60B: FoldedEstimate = FoldedEstimate { side_area_m2: 8.6, centre_m: [-3.66, 0.0, 0.83] };

    /// NH90 NFH (docs/AIRCRAFT.md), scaled from the SH-2F's estimate. Origins:
    /// - `side_area_m2` 9.4: estimate, the SH-2F's 7.5 m^2 times the blade planform ratio
    ///   (4 x 0.58 m x 8.15 m) / (4 x 0.56 m x 6.71 m);
    /// - `centre_m` (-3.64, 0, 0.94): estimate, as the SH-2F's: 3.0 / 6.71 of the rotor radius aft of the hub
    ///   (taken above the c.g.), half the hub height (1.88 m) above the c.g.
    pub const NH90: FoldedEstimate = FoldedEstimate { side_area_m2: 9.4, centre_m: [-3.64, 0.0, 0.94] };

    /// Cross-flow side force `q_d S (-sin psi |sin psi|)` of the air velocity `-(cos psi, sin psi, 0)`, with
    /// its moment about the c.g.; no dependence on disc angle of attack to first order.
    pub fn row(&self, psi_wa: f64) -> [f64; 12] {
        let s = psi_wa.sin();
        let f = Vector3::new(0.0, -self.side_area_m2 * s * s.abs(), 0.0);
        let m = Vector3::from(self.centre_m).cross(&f);
        [f.x, f.y, f.z, m.x, m.y, m.z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    }

    pub fn table(&self, step_deg: f64) -> AeroTable {
        azimuth_table(step_deg, TableFrame::Body, |psi| self.row(psi))
    }
}

fn azimuth_table(step_deg: f64, frame: TableFrame, row: impl Fn(f64) -> [f64; 12]) -> AeroTable {
    let n = (360.0 / step_deg).round() as usize;
    let rows = (0..n)
        .map(|i| {
            let psi = (i as f64 * step_deg).to_radians();
            (psi, row(psi))
        })
        .collect();
    AeroTable::new(rows, frame).expect("a generated azimuth table is periodic")
}
