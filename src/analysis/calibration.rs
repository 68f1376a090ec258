//! Calibration against the reference analysis's Tables 1 and 2 (MODEL.md section 7): parse the
//! reference CSV, compare the model cell by cell against the stated tolerances, and re-fit the calibrated
//! parameters by Levenberg-Marquardt on tolerance-normalised residuals.

use crate::analysis::thresholds::{ThresholdPoint, thresholds};
use crate::models::helideck::{Aircraft, Config, Criterion, DeckState, RotorState, STANDARD_GRAVITY, Side};
use nalgebra::{DMatrix, DVector, Vector3};

// The reference tables are in pounds and knots.
use crate::units::{LBF_PER_N, MPS_PER_KT};

/// Where the repository keeps the reference tables (docs/MODEL.md section 7).
pub const REFERENCE_TABLES_PATH: &str = "tests/data/reference_tables_1_2.csv";
/// The reference tables, built in so that `helideck report` and `helideck calibrate` need no file beside the
/// binary (`--reference FILE` reads another).
pub const REFERENCE_TABLES_CSV: &str = include_str!("../../tests/data/reference_tables_1_2.csv");

/// One row of the reference tables.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceCell {
    pub table: u32,
    pub case: String,
    pub friction: f64,
    pub wind_speed_kt: f64,
    pub wind_dir_deg: f64,
    pub heading_deg: f64,
    pub lat_accel_g: f64,
    pub vert_accel_g: f64,
    pub rotor: RotorState,
    pub tail_wheel_locked: bool,
    pub event: Criterion,
    pub ship_roll_deg: f64,
    pub helo_roll_deg: f64,
    /// Wheel loads (right, left, tail), lbf.
    pub wheel_lbf: [f64; 3],
}

impl ReferenceCell {
    /// The model's configuration and deck state for this cell.
    pub fn condition(&self, ac: &Aircraft) -> (Config, DeckState) {
        let cfg = Config {
            friction: self.friction,
            heading_rad: self.heading_deg.to_radians(),
            rotor: self.rotor,
            tail_wheel_locked: self.tail_wheel_locked,
            ..Config::reference(ac.friction_efficiency)
        };
        let deck = DeckState {
            wind_speed_mps: self.wind_speed_kt * MPS_PER_KT,
            wind_direction_rad: self.wind_dir_deg.to_radians(),
            accel_deck_mps2: Vector3::new(0.0, self.lat_accel_g, self.vert_accel_g) * STANDARD_GRAVITY,
            ..Default::default()
        };
        (cfg, deck)
    }

    pub fn event_name(&self) -> &'static str {
        match self.event {
            Criterion::Slide => "slide",
            Criterion::Liftoff => "liftoff",
        }
    }
}

/// One CSV row of the reference tables, as the file spells it.
#[derive(Debug, serde::Deserialize)]
struct ReferenceRow {
    table: u32,
    case: String,
    friction: f64,
    wind_speed_kt: f64,
    wind_dir_deg: f64,
    heading_deg: f64,
    lat_accel_g: f64,
    vert_accel_g: f64,
    rotor: RotorColumn,
    tail_wheel: TailWheelColumn,
    event: EventColumn,
    ship_roll_deg: f64,
    helo_roll_deg: f64,
    right_lbf: f64,
    left_lbf: f64,
    tail_lbf: f64,
}

#[derive(Debug, Clone, Copy, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
enum RotorColumn {
    Turning,
    Stopped,
    Folded,
}

#[derive(Debug, Clone, Copy, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
enum TailWheelColumn {
    Locked,
    Castoring,
}

#[derive(Debug, Clone, Copy, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
enum EventColumn {
    Slide,
    Liftoff,
}

/// Parses `reference_tables_1_2.csv` (comment lines start with `#`). Errors name the line.
pub fn parse_reference(text: &str) -> Result<Vec<ReferenceCell>, String> {
    let mut reader = csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).from_reader(text.as_bytes());
    let headers = reader.headers().map_err(|e| e.to_string())?.clone();
    let describe = |e: csv::Error| {
        let line = e.position().map_or(String::new(), |p| format!("line {}: ", p.line()));
        match e.kind() {
            csv::ErrorKind::Deserialize { err, .. } => {
                let column = err.field().and_then(|k| headers.get(k as usize)).unwrap_or("?");
                format!("{line}column `{column}`: {}", err.kind())
            }
            _ => format!("{line}{e}"),
        }
    };
    let mut cells = Vec::new();
    for row in reader.deserialize::<ReferenceRow>() {
        let r = row.map_err(describe)?;
        cells.push(ReferenceCell {
            table: r.table,
            case: r.case,
            friction: r.friction,
            wind_speed_kt: r.wind_speed_kt,
            wind_dir_deg: r.wind_dir_deg,
            heading_deg: r.heading_deg,
            lat_accel_g: r.lat_accel_g,
            vert_accel_g: r.vert_accel_g,
            rotor: match r.rotor {
                RotorColumn::Turning => RotorState::Turning,
                RotorColumn::Stopped => RotorState::Stopped,
                RotorColumn::Folded => RotorState::Folded,
            },
            tail_wheel_locked: matches!(r.tail_wheel, TailWheelColumn::Locked),
            event: match r.event {
                EventColumn::Slide => Criterion::Slide,
                EventColumn::Liftoff => Criterion::Liftoff,
            },
            ship_roll_deg: r.ship_roll_deg,
            helo_roll_deg: r.helo_roll_deg,
            wheel_lbf: [r.right_lbf, r.left_lbf, r.tail_lbf],
        });
    }
    if cells.is_empty() {
        return Err("no data rows".into());
    }
    Ok(cells)
}

/// Tolerances of MODEL.md section 7 for one table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub slide_roll_deg: f64,
    pub liftoff_roll_deg: f64,
    pub helo_roll_deg: f64,
    /// Right-wheel tolerance as a fraction of the cell's value.
    pub right_of_cell: f64,
    /// Left-wheel tolerance as a fraction of the weight.
    pub left_of_weight: f64,
    /// Tail-wheel tolerance as a fraction of the cell's value.
    pub tail_of_cell: f64,
}

impl Tolerance {
    pub fn for_table(table: u32) -> Tolerance {
        if table == 1 {
            Tolerance {
                slide_roll_deg: 0.5,
                liftoff_roll_deg: 1.0,
                helo_roll_deg: 0.3,
                right_of_cell: 0.10,
                left_of_weight: 0.06,
                tail_of_cell: 0.10,
            }
        } else {
            Tolerance {
                slide_roll_deg: 1.5,
                liftoff_roll_deg: 4.0,
                helo_roll_deg: 0.5,
                right_of_cell: 0.15,
                left_of_weight: 0.06,
                tail_of_cell: 0.30,
            }
        }
    }
}

/// The model against one reference cell.
#[derive(Debug, Clone, PartialEq)]
pub struct CellComparison {
    pub cell: ReferenceCell,
    /// The model's threshold (starboard side, the reference's), `None` if not reached within 60 deg.
    pub model: Option<ThresholdPoint>,
    /// Model minus reference: ship roll, helicopter roll (deg), wheel loads right, left, tail (lbf).
    pub diff: [f64; 5],
    /// Each difference divided by its tolerance (|x| <= 1 passes).
    pub ratio: [f64; 5],
    pub weight_lbf: f64,
}

impl CellComparison {
    pub fn passes(&self) -> bool {
        self.model.is_some() && self.ratio.iter().all(|r| r.abs() <= 1.0)
    }
}

/// Compares the model with every cell (starboard-down side, as the reference tabulates).
pub fn compare(ac: &Aircraft, cells: &[ReferenceCell]) -> Vec<CellComparison> {
    cells.iter().map(|c| compare_cell(ac, c)).collect()
}

fn compare_cell(ac: &Aircraft, cell: &ReferenceCell) -> CellComparison {
    let (cfg, deck) = cell.condition(ac);
    let t = thresholds(ac, &cfg, &deck, Side::Starboard);
    let model = match cell.event {
        Criterion::Slide => t.slide,
        Criterion::Liftoff => t.liftoff,
    };
    let tol = Tolerance::for_table(cell.table);
    let weight_lbf = ac.weight_n * LBF_PER_N;
    let (diff, ratio) = match &model {
        None => ([f64::NAN; 5], [f64::INFINITY; 5]),
        Some(p) => {
            let roll_tol = if cell.event == Criterion::Slide { tol.slide_roll_deg } else { tol.liftoff_roll_deg };
            let lbf = p.wheel_normal_n.map(|n| n * LBF_PER_N);
            let d = [
                p.ship_roll_rad.to_degrees() - cell.ship_roll_deg,
                p.helo_roll_rad.to_degrees() - cell.helo_roll_deg,
                lbf[0] - cell.wheel_lbf[0],
                lbf[1] - cell.wheel_lbf[1],
                lbf[2] - cell.wheel_lbf[2],
            ];
            let r = [
                d[0] / roll_tol,
                d[1] / tol.helo_roll_deg,
                d[2] / (tol.right_of_cell * cell.wheel_lbf[0]),
                d[3] / (tol.left_of_weight * weight_lbf),
                d[4] / (tol.tail_of_cell * cell.wheel_lbf[2]),
            ];
            (d, r)
        }
    };
    CellComparison { cell: cell.clone(), model, diff, ratio, weight_lbf }
}

/// The per-cell table as markdown: reference, model, difference and tolerance use.
pub fn comparison_markdown(rows: &[CellComparison]) -> String {
    let mut s = String::new();
    s.push_str("| table | case | event | ship roll ref / model (deg) | helo roll ref / model (deg) | right ref / model (lbf) | left ref / model (lbf) | tail ref / model (lbf) | worst tolerance use | within |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        let c = &r.cell;
        match &r.model {
            None => s.push_str(&format!(
                "| {} | {} | {} | {:.1} / none | {:.1} / - | {:.0} / - | {:.0} / - | {:.0} / - | - | no |\n",
                c.table,
                c.case,
                c.event_name(),
                c.ship_roll_deg,
                c.helo_roll_deg,
                c.wheel_lbf[0],
                c.wheel_lbf[1],
                c.wheel_lbf[2]
            )),
            Some(p) => {
                let lbf = p.wheel_normal_n.map(|n| n * LBF_PER_N);
                let worst = r.ratio.iter().fold(0.0f64, |a, b| a.max(b.abs()));
                s.push_str(&format!(
                    "| {} | {} | {} | {:.1} / {:.2} | {:.1} / {:.2} | {:.0} / {:.0} | {:.0} / {:.0} | {:.0} / {:.0} | {:.0} % | {} |\n",
                    c.table,
                    c.case,
                    c.event_name(),
                    c.ship_roll_deg,
                    p.ship_roll_rad.to_degrees(),
                    c.helo_roll_deg,
                    p.helo_roll_rad.to_degrees(),
                    c.wheel_lbf[0],
                    lbf[0],
                    c.wheel_lbf[1],
                    lbf[1],
                    c.wheel_lbf[2],
                    lbf[2],
                    100.0 * worst,
                    if r.passes() { "yes" } else { "NO" }
                ));
            }
        }
    }
    s
}

// ---------------------------------------------------------------------------------------------
// Re-fit.

/// A calibrated parameter of the data file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    /// `h`, c.g. height above the deck (Table 1).
    CgHeight,
    /// Main gear vertical stiffness `kz` (Table 1).
    MainKz,
    /// Friction-utilisation factor `eta` (Table 1).
    FrictionEfficiency,
    /// Rotor lift per upflow `K_V` (Table 2).
    LiftPerUpflow,
    /// Rotor lift point `x_R` (Table 2).
    RotorX,
    /// Fuselage side-force area `S_y` (Table 2).
    SideArea,
}

impl Parameter {
    pub fn name(self) -> &'static str {
        match self {
            Parameter::CgHeight => "geometry.cg_height (h, m)",
            Parameter::MainKz => "gear.main.kz (N/m)",
            Parameter::FrictionEfficiency => "friction.efficiency (eta)",
            Parameter::LiftPerUpflow => "rotor.turning.lift_per_upflow (K_V, N/(m/s))",
            Parameter::RotorX => "rotor.turning.x (x_R, m)",
            Parameter::SideArea => "fuselage.side_area (S_y, m^2)",
        }
    }

    pub fn get(self, ac: &Aircraft) -> f64 {
        match self {
            Parameter::CgHeight => ac.cg_height_m(),
            Parameter::MainKz => ac.three_wheel().map_or(f64::NAN, |t| t.main_stiffness_npm.z),
            Parameter::FrictionEfficiency => ac.friction_efficiency,
            Parameter::LiftPerUpflow => ac.turning.lift_per_upflow,
            Parameter::RotorX => ac.turning.point_b_m.x,
            Parameter::SideArea => ac.fuselage_side_area_m2,
        }
    }

    pub fn set(self, ac: &mut Aircraft, v: f64) {
        match self {
            Parameter::CgHeight => {
                if let Some(t) = ac.three_wheel_mut() {
                    t.cg_height_m = v
                }
            }
            Parameter::MainKz => {
                if let Some(t) = ac.three_wheel_mut() {
                    t.main_stiffness_npm.z = v
                }
            }
            Parameter::FrictionEfficiency => ac.friction_efficiency = v,
            Parameter::LiftPerUpflow => ac.turning.lift_per_upflow = v,
            Parameter::RotorX => ac.turning.point_b_m.x = v,
            Parameter::SideArea => ac.fuselage_side_area_m2 = v,
        }
    }

    /// A neutral starting value for the re-fit (round figures of the right size, not the fitted ones).
    pub fn neutral_start(self) -> f64 {
        match self {
            Parameter::CgHeight => 1.8,
            Parameter::MainKz => 100_000.0,
            Parameter::FrictionEfficiency => 0.8,
            Parameter::LiftPerUpflow => 1500.0,
            Parameter::RotorX => 0.3,
            Parameter::SideArea => 10.0,
        }
    }

    /// Physical bounds kept during the fit.
    fn bounds(self) -> (f64, f64) {
        match self {
            Parameter::CgHeight => (0.5, 4.0),
            Parameter::MainKz => (1e4, 1e7),
            Parameter::FrictionEfficiency => (0.05, 1.0),
            Parameter::LiftPerUpflow => (0.0, 2e4),
            Parameter::RotorX => (-3.0, 3.0),
            Parameter::SideArea => (0.0, 60.0),
        }
    }
}

/// Table 1 fixes the gear and friction, Table 2 (with them held) the wind parameters.
pub const TABLE1_PARAMETERS: [Parameter; 3] = [Parameter::CgHeight, Parameter::MainKz, Parameter::FrictionEfficiency];
pub const TABLE2_PARAMETERS: [Parameter; 3] = [Parameter::LiftPerUpflow, Parameter::RotorX, Parameter::SideArea];

/// Tolerance-normalised residuals of the cells (5 per cell; a cell without a threshold counts 10 each).
pub fn residuals(ac: &Aircraft, cells: &[ReferenceCell]) -> Vec<f64> {
    compare(ac, cells).iter().flat_map(|c| c.ratio.map(|r| if r.is_finite() { r } else { 10.0 })).collect()
}

/// Result of one fit.
#[derive(Debug, Clone)]
pub struct Fit {
    pub parameters: Vec<(Parameter, f64, f64)>,
    pub cost_start: f64,
    pub cost_end: f64,
    pub iterations: u32,
    pub aircraft: Aircraft,
}

/// Levenberg-Marquardt on `sum r_i^2` (residuals normalised by their tolerance), parameters scaled by their
/// starting value, forward-difference Jacobian, bounds by clamping. Deterministic.
pub fn fit(start: &Aircraft, params: &[Parameter], cells: &[ReferenceCell]) -> Fit {
    let n = params.len();
    let scale: Vec<f64> = params.iter().map(|p| p.get(start).abs().max(1e-3)).collect();
    let apply = |z: &DVector<f64>| {
        let mut ac = start.clone();
        for (k, p) in params.iter().enumerate() {
            let (lo, hi) = p.bounds();
            p.set(&mut ac, (z[k] * scale[k]).clamp(lo, hi));
        }
        ac
    };
    let cost = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut z = DVector::from_element(n, 1.0);
    let mut r = residuals(&apply(&z), cells);
    let cost_start = cost(&r);
    let mut c = cost_start;
    let mut lambda = 1e-2;
    let mut iterations = 0;
    for _ in 0..40 {
        iterations += 1;
        let m = r.len();
        let mut jac = DMatrix::zeros(m, n);
        for k in 0..n {
            let mut zk = z.clone();
            let h = 1e-4;
            zk[k] += h;
            let rk = residuals(&apply(&zk), cells);
            for i in 0..m {
                jac[(i, k)] = (rk[i] - r[i]) / h;
            }
        }
        let rv = DVector::from_vec(r.clone());
        let jtj = jac.transpose() * &jac;
        let jtr = jac.transpose() * rv;
        let mut improved = false;
        for _ in 0..8 {
            let mut a = jtj.clone();
            for k in 0..n {
                a[(k, k)] += lambda * jtj[(k, k)].max(1e-9);
            }
            let Some(step) = a.lu().solve(&(-&jtr)) else { break };
            let z_new = &z + step;
            let r_new = residuals(&apply(&z_new), cells);
            let c_new = cost(&r_new);
            if c_new < c {
                z = z_new;
                r = r_new;
                lambda = (lambda / 3.0).max(1e-9);
                improved = c - c_new > 1e-10 * c.max(1e-12);
                c = c_new;
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    let aircraft = apply(&z);
    let parameters = params.iter().map(|p| (*p, p.get(start), p.get(&aircraft))).collect();
    Fit { parameters, cost_start, cost_end: c, iterations, aircraft }
}

/// The two-stage re-fit of MODEL.md's calibrated values from neutral starting values: Table 1's cells fix
/// `h`, `kz`, `eta`; then Table 2's cells, with those held, fix `K_V`, `x_R`, `S_y`.
pub fn refit(base: &Aircraft, cells: &[ReferenceCell]) -> (Fit, Fit) {
    let mut start = base.clone();
    for p in TABLE1_PARAMETERS.iter().chain(TABLE2_PARAMETERS.iter()) {
        p.set(&mut start, p.neutral_start());
    }
    let t1: Vec<ReferenceCell> = cells.iter().filter(|c| c.table == 1).cloned().collect();
    let t2: Vec<ReferenceCell> = cells.iter().filter(|c| c.table == 2).cloned().collect();
    let fit1 = fit(&start, &TABLE1_PARAMETERS, &t1);
    let fit2 = fit(&fit1.aircraft, &TABLE2_PARAMETERS, &t2);
    (fit1, fit2)
}

/// The per-cell table, the worst errors per table and the count of cells within tolerance (markdown).
pub fn comparison_section(rows: &[CellComparison]) -> String {
    let mut s = comparison_markdown(rows);
    for t in [1, 2] {
        let (a, b, c) = worst_errors(rows, t);
        s.push_str(&format!(
            "\nTable {t}: worst slide-roll error {a:.2} deg, lift-off-roll error {b:.2} deg, helicopter-roll error {c:.2} deg.\n"
        ));
    }
    let pass = rows.iter().filter(|r| r.passes()).count();
    s.push_str(&format!("\n{pass} of {} cells within every tolerance.\n", rows.len()));
    s
}

/// Largest |model - reference| per table for ship roll (slide, lift-off) and helicopter roll, deg.
pub fn worst_errors(rows: &[CellComparison], table: u32) -> (f64, f64, f64) {
    let mut w = (0.0f64, 0.0f64, 0.0f64);
    for r in rows.iter().filter(|r| r.cell.table == table) {
        let d = if r.model.is_some() { r.diff } else { [f64::INFINITY; 5] };
        match r.cell.event {
            Criterion::Slide => w.0 = w.0.max(d[0].abs()),
            Criterion::Liftoff => w.1 = w.1.max(d[0].abs()),
        }
        w.2 = w.2.max(d[1].abs());
    }
    w
}

fn fit_markdown(s: &mut String, title: &str, f: &Fit) {
    s.push_str(&format!(
        "\n{title}: cost (sum of squared tolerance-normalised residuals) {:.4} -> {:.4} in {} iterations.\n\n",
        f.cost_start, f.cost_end, f.iterations
    ));
    s.push_str("| parameter | start | fitted |\n|---|---|---|\n");
    for (p, a, b) in &f.parameters {
        s.push_str(&format!("| {} | {:.7} | {:.7} |\n", p.name(), a, b));
    }
}

/// The calibration record (tests/records/CALIBRATION.md), regenerated by `helideck calibrate`.
pub fn calibration_record(ac: &Aircraft, cells: &[ReferenceCell]) -> String {
    let rows = compare(ac, cells);
    let mut s = String::new();
    s.push_str("# Calibration record\n\n");
    s.push_str(&format!(
        "Regenerated by `cargo run --release -- calibrate` from `{REFERENCE_TABLES_PATH}` (built into the binary);\n"
    ));
    s.push_str("`tests/calibration.rs` fails when this file is not what the command writes.\n\n");
    s.push_str("## Method\n\n");
    s.push_str(
        "Each reference cell is a threshold on the starboard-down side: the model's `helideck thresholds` for the\n",
    );
    s.push_str(
        "cell's condition (locked tail wheel, rotor turning, no thrust) gives the ship roll at which the slide\n",
    );
    s.push_str(
        "criterion or a main wheel's lift-off is first met, with the helicopter roll and reported wheel loads there.\n",
    );
    s.push_str(
        "Differences are model minus reference; tolerances are those of MODEL.md section 7 (Table 1: slide roll\n",
    );
    s.push_str("0.5 deg, lift-off roll 1 deg, helicopter roll 0.3 deg, right and tail wheels 10 % of the cell, left 6 % of W;\n");
    s.push_str(
        "Table 2: 1.5 deg, 4 deg, 0.5 deg, right 15 %, left 6 % of W, tail 30 %). \"Worst tolerance use\" is the\n",
    );
    s.push_str("largest |difference| / tolerance in the row.\n\n");
    s.push_str(
        "Fit: Levenberg-Marquardt on the sum of squared tolerance-normalised residuals (five per cell: ship roll,\n",
    );
    s.push_str(
        "helicopter roll, three wheel loads), parameters scaled by their start, forward-difference Jacobian. Stage 1\n",
    );
    s.push_str(
        "fits `h`, `kz`, `eta` to Table 1; stage 2 holds them and fits `K_V`, `x_R`, `S_y` to Table 2. Every other\n",
    );
    s.push_str("number is the data file's (public data or estimate). No cell is weighted or tuned on its own.\n\n");
    s.push_str("## With the shipped data file (MODEL.md section 6 values)\n\n");
    for (p, _, _) in refit_parameter_list() {
        s.push_str(&format!("- {} = {:.7}\n", p.name(), p.get(ac)));
    }
    s.push('\n');
    s.push_str(&comparison_section(&rows));
    s.push_str("\n## Re-fit from neutral starting values\n");
    let (f1, f2) = refit(ac, cells);
    fit_markdown(&mut s, "Stage 1 (Table 1)", &f1);
    fit_markdown(&mut s, "Stage 2 (Table 2)", &f2);
    let stage_cost = |table: u32| {
        let t: Vec<ReferenceCell> = cells.iter().filter(|c| c.table == table).cloned().collect();
        residuals(ac, &t).iter().map(|x| x * x).sum::<f64>()
    };
    s.push_str(&format!(
        "\nThe shipped values score {:.4} (Table 1) and {:.4} (Table 2) on the same objectives. The objective is flat\n\
         along `x_R` (the lift point mostly shifts load between the mains and the tail wheel, whose tolerance is\n\
         wide), so stage 2 recovers `K_V` and `S_y` better than `x_R`.\n",
        stage_cost(1),
        stage_cost(2)
    ));
    let refit_rows = compare(&f2.aircraft, cells);
    let pass = refit_rows.iter().filter(|r| r.passes()).count();
    s.push_str(&format!(
        "\nWith the re-fitted values {pass} of {} cells are within every tolerance. The shipped file keeps MODEL.md's\n\
         values: this implementation reproduces the golden file with them (tests/golden.rs), and they meet every\n\
         tolerance above; the re-fit shows they are recovered by a documented procedure, not tuned per cell.\n\n",
        refit_rows.len()
    ));
    s.push_str(&comparison_markdown(&refit_rows));
    s
}

fn refit_parameter_list() -> Vec<(Parameter, f64, f64)> {
    TABLE1_PARAMETERS.iter().chain(TABLE2_PARAMETERS.iter()).map(|p| (*p, 0.0, 0.0)).collect()
}
