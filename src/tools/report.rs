//! `helideck report`: figures in the style of the reference analysis (threshold ship roll, helicopter roll
//! and wheel loads at the thresholds, versus friction, wind speed, wind angle, heading on deck, lateral and
//! vertical deck acceleration) and `report.md`, which embeds them with the model-versus-reference table.
//!
//! Every curve is `helideck thresholds` (starboard-down side, the reference's) evaluated along one
//! variable with the others held; the reference cells whose condition lies on a curve are drawn on it.

use helideck::analysis::calibration::{
    REFERENCE_TABLES_CSV, REFERENCE_TABLES_PATH, ReferenceCell, compare, comparison_section, parse_reference,
};
use helideck::analysis::thresholds::{Thresholds, thresholds};
use helideck::models::helideck::{Aircraft, Config, Criterion, DeckState, RotorState, STANDARD_GRAVITY, Side};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

use super::ToolError;
use super::linechart::{self, BLUE, Figure, GREEN, Line, Markers, Panel, Shape, VERMILION};
use super::output::{self, Format, Target};
use super::thresholds::ConditionArgs;
use super::units::{kt_to_mps, n_to_lbf};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Base condition of every figure (each figure varies one quantity of it); no wind unless a figure says.
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Folder for report.md and the figures (created if absent).
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub out_dir: PathBuf,
    /// Reference tables (CSV) [default: the built-in copy of the repository's
    /// tests/data/reference_tables_1_2.csv].
    #[arg(long, value_name = "FILE")]
    pub reference: Option<PathBuf>,
    #[arg(long, allow_hyphen_values = true, default_value_t = 30.0, help = super::fields::help(
        "--wind-speed-kt",
        "Wind speed of the wind-angle figure and of the dashed windy curves of the others, kt",
        "",
    ))]
    pub wind_speed_kt: f64,
}

/// A condition in the analyst's units (what the figures vary and the reference cells state).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cond {
    friction: f64,
    wind_speed_kt: f64,
    wind_dir_deg: f64,
    heading_deg: f64,
    lat_accel_g: f64,
    vert_accel_g: f64,
    rotor: RotorState,
}

impl Cond {
    fn model(&self, base: &Config) -> (Config, DeckState) {
        let cfg =
            Config { friction: self.friction, heading_rad: self.heading_deg.to_radians(), rotor: self.rotor, ..*base };
        let deck = DeckState {
            wind_speed_mps: kt_to_mps(self.wind_speed_kt),
            wind_direction_rad: self.wind_dir_deg.to_radians(),
            accel_deck_mps2: Vector3::new(0.0, self.lat_accel_g, self.vert_accel_g) * STANDARD_GRAVITY,
            ..Default::default()
        };
        (cfg, deck)
    }

    fn of_cell(c: &ReferenceCell) -> Cond {
        Cond {
            friction: c.friction,
            wind_speed_kt: c.wind_speed_kt,
            wind_dir_deg: c.wind_dir_deg,
            heading_deg: c.heading_deg,
            lat_accel_g: c.lat_accel_g,
            vert_accel_g: c.vert_accel_g,
            rotor: c.rotor,
        }
    }

    /// Same condition for the model: equal within rounding, wind direction and rotor state irrelevant in calm air.
    fn same(&self, o: &Cond) -> bool {
        let eq = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
        let calm = self.wind_speed_kt == 0.0 && o.wind_speed_kt == 0.0;
        eq(self.friction, o.friction)
            && eq(self.wind_speed_kt, o.wind_speed_kt)
            && (calm
                || (eq(self.wind_dir_deg.rem_euclid(360.0), o.wind_dir_deg.rem_euclid(360.0)) && self.rotor == o.rotor))
            && eq(self.heading_deg, o.heading_deg)
            && eq(self.lat_accel_g, o.lat_accel_g)
            && eq(self.vert_accel_g, o.vert_accel_g)
    }

    fn describe(&self) -> String {
        self.describe_except(None)
    }

    /// The condition in words, leaving out the swept quantity.
    fn describe_except(&self, swept: Option<Var>) -> String {
        let mut parts = vec![];
        let keep = |v: Var| swept != Some(v);
        if keep(Var::Friction) {
            parts.push(format!("friction {}", self.friction));
        }
        match (keep(Var::WindSpeed), keep(Var::WindAngle)) {
            (true, _) if self.wind_speed_kt == 0.0 => parts.push("no wind".into()),
            (true, true) => parts.push(format!("wind {} kt from {} deg", self.wind_speed_kt, self.wind_dir_deg)),
            (true, false) => parts.push(format!("wind {} kt", self.wind_speed_kt)),
            (false, _) => parts.push(format!("wind from {} deg", self.wind_dir_deg)),
        }
        if keep(Var::Heading) {
            parts.push(format!("heading {} deg", self.heading_deg));
        }
        if keep(Var::LatAccel) {
            parts.push(format!("lateral accel {} g", self.lat_accel_g));
        }
        if keep(Var::VertAccel) {
            parts.push(format!("vertical accel {} g", self.vert_accel_g));
        }
        parts.push(format!("rotor {}", self.rotor.name()));
        parts.join(", ")
    }
}

/// The swept quantity of one figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Var {
    Friction,
    WindSpeed,
    WindAngle,
    Heading,
    LatAccel,
    VertAccel,
}

impl Var {
    fn set(self, c: &mut Cond, x: f64) {
        match self {
            Var::Friction => c.friction = x,
            Var::WindSpeed => c.wind_speed_kt = x,
            Var::WindAngle => c.wind_dir_deg = x,
            Var::Heading => c.heading_deg = x,
            Var::LatAccel => c.lat_accel_g = x,
            Var::VertAccel => c.vert_accel_g = x,
        }
    }

    fn get(self, c: &Cond) -> f64 {
        match self {
            Var::Friction => c.friction,
            Var::WindSpeed => c.wind_speed_kt,
            Var::WindAngle => c.wind_dir_deg,
            Var::Heading => c.heading_deg,
            Var::LatAccel => c.lat_accel_g,
            Var::VertAccel => c.vert_accel_g,
        }
    }
}

/// One curve family: a condition along the sweep, and the side its thresholds are read on.
struct Variant {
    label: String,
    cond: Cond,
    side: Side,
}

struct FigureSpec {
    file: &'static str,
    heading: &'static str,
    var: Var,
    x_label: &'static str,
    xs: Vec<f64>,
    x_step: f64,
    primary: Variant,
    secondary: Option<Variant>,
    caption: String,
}

fn steps(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| a + (b - a) * k as f64 / (n - 1) as f64).collect()
}

fn specs(base: &Cond, windy_kt: f64) -> Vec<FigureSpec> {
    let calm = Cond { wind_speed_kt: 0.0, wind_dir_deg: 90.0, ..*base };
    let windy = Cond { wind_speed_kt: windy_kt, wind_dir_deg: 90.0, ..*base };
    let windy_label = format!("{windy_kt} kt from the port beam");
    let other_rotor = if base.rotor == RotorState::Turning { RotorState::Folded } else { RotorState::Turning };
    let stbd = |label: &str, cond: Cond| Variant { label: label.to_string(), cond, side: Side::Starboard };
    vec![
        FigureSpec {
            file: "fig1_friction.png",
            heading: "Versus deck friction",
            var: Var::Friction,
            x_label: "tyre-deck friction coefficient",
            xs: steps(0.05, 1.0, 96),
            x_step: 0.05,
            primary: stbd("no wind", calm),
            secondary: Some(stbd(&windy_label, windy)),
            caption: format!(
                "Reference Table 1 conditions (no wind). Sliding starts where the deck's slope exceeds what the \
                 utilised friction holds (tan(roll) = eta mu without wind); lift-off does not depend on friction, so the \
                 slide curve crosses it near mu = 0.85. Dashed: {windy_label}."
            ),
        },
        FigureSpec {
            file: "fig2_wind_speed.png",
            heading: "Versus wind speed (port beam)",
            var: Var::WindSpeed,
            x_label: "relative wind speed over the deck, kt (from the port beam, 90 deg)",
            xs: steps(0.0, 60.0, 61),
            x_step: 5.0,
            primary: stbd(&format!("rotor {}", base.rotor.name()), Cond { wind_dir_deg: 90.0, ..calm }),
            secondary: Some(stbd(&format!("rotor {}", other_rotor.name()), Cond { wind_dir_deg: 90.0, rotor: other_rotor, ..calm })),
            caption: "Reference Table 2 conditions (rotor turning, friction 0.5). A wind from port pushes the helicopter \
                      toward starboard, so both starboard-down thresholds fall with speed. With the rotor turning, the \
                      upflow through the disc of a rolled helicopter lifts it (lighter wheels, earlier lift-off); folded, \
                      the blades add side area (earlier sliding). Dashed: the other rotor state."
                .into(),
        },
        FigureSpec {
            file: "fig3_wind_angle.png",
            heading: "Versus relative wind direction",
            var: Var::WindAngle,
            x_label: "relative wind direction, deg off the bow (where it comes from, + toward port; 90 = port beam)",
            xs: steps(0.0, 360.0, 73),
            x_step: 30.0,
            primary: stbd("starboard side down", Cond { wind_speed_kt: windy_kt, ..calm }),
            secondary: Some(Variant { label: "port side down (magnitude)".into(), cond: Cond { wind_speed_kt: windy_kt, ..calm }, side: Side::Port }),
            caption: format!(
                "Wind {windy_kt} kt. The starboard-down thresholds are lowest for a wind from the port beam and highest for \
                 one from the starboard beam; the port-down side (dashed, its magnitude) mirrors them."
            ),
        },
        FigureSpec {
            file: "fig4_heading.png",
            heading: "Versus helicopter heading on deck",
            var: Var::Heading,
            x_label: "helicopter axis from the ship's axis, deg (+ nose to port)",
            xs: steps(-180.0, 180.0, 73),
            x_step: 30.0,
            primary: stbd("no wind", calm),
            secondary: Some(stbd(&windy_label, windy)),
            caption: format!(
                "Turned on deck, the helicopter feels ship roll partly as pitch. Nose to starboard (negative heading) a \
                 starboard-down roll tilts it nose down and it tips forward over the main wheels (the tail wheel lifts); \
                 nose to port it tilts tail down, and near +90 deg no wheel lifts within 60 deg (the gap). The slide \
                 threshold hardly depends on heading. Dashed: {windy_label} (relative to the ship)."
            ),
        },
        FigureSpec {
            file: "fig5_lateral_accel.png",
            heading: "Versus lateral deck acceleration",
            var: Var::LatAccel,
            x_label: "lateral deck acceleration (ship.accelY), g (+ deck accelerating to port)",
            xs: steps(-0.3, 0.3, 61),
            x_step: 0.05,
            primary: stbd("no wind", calm),
            secondary: Some(stbd(&windy_label, windy)),
            caption: format!(
                "A deck accelerating to port throws the helicopter toward starboard, as the lateral component of gravity \
                 does on a starboard-down deck, so the starboard-down thresholds fall. Dashed: {windy_label}."
            ),
        },
        FigureSpec {
            file: "fig6_vertical_accel.png",
            heading: "Versus vertical deck acceleration",
            var: Var::VertAccel,
            x_label: "vertical deck acceleration (ship.accelZ), g (+ up, gravity excluded)",
            xs: steps(-0.5, 0.5, 51),
            x_step: 0.1,
            primary: stbd("no wind", calm),
            secondary: Some(stbd(&windy_label, windy)),
            caption: format!(
                "ship.accelZ is along the deck normal (deck axes): an upward deck acceleration presses the helicopter \
                 onto the deck without adding to the lateral pull of the slope, so both thresholds rise, and a deck \
                 falling away lowers them (without wind, sliding starts where sin(roll) = eta mu (cos(roll) + a_z/g)). \
                 Dashed: {windy_label}."
            ),
        },
    ]
}

fn evaluate(ac: &Aircraft, base: &Config, spec: &FigureSpec, v: &Variant) -> Vec<Thresholds> {
    spec.xs
        .par_iter()
        .map(|&x| {
            let mut c = v.cond;
            spec.var.set(&mut c, x);
            let (cfg, deck) = c.model(base);
            thresholds(ac, &cfg, &deck, v.side)
        })
        .collect()
}

type Pick = fn(&helideck::analysis::thresholds::ThresholdPoint) -> f64;

fn line(
    label: String,
    xs: &[f64],
    t: &[Thresholds],
    c: Criterion,
    pick: Pick,
    colour: plotters::style::RGBColor,
    dashed: bool,
) -> Line {
    let points = xs
        .iter()
        .zip(t)
        .map(|(x, t)| {
            (
                *x,
                match c {
                    Criterion::Slide => t.slide.as_ref().map(pick),
                    Criterion::Liftoff => t.liftoff.as_ref().map(pick),
                },
            )
        })
        .collect();
    Line { label, points, colour, dashed }
}

fn build_figure(ac: &Aircraft, base: &Config, spec: &FigureSpec, cells: &[ReferenceCell], aircraft: &str) -> Figure {
    let prim = evaluate(ac, base, spec, &spec.primary);
    let sec = spec.secondary.as_ref().map(|v| (v, evaluate(ac, base, spec, v)));
    let xs = &spec.xs;
    let roll: Pick = |p| p.ship_roll_rad.to_degrees().abs();
    let helo: Pick = |p| p.helo_roll_rad.to_degrees().abs();
    let wheel: [Pick; 3] =
        [|p| n_to_lbf(p.wheel_normal_n[0]), |p| n_to_lbf(p.wheel_normal_n[1]), |p| n_to_lbf(p.wheel_normal_n[2])];

    // reference cells lying on the primary curve
    let on_curve: Vec<&ReferenceCell> = cells
        .iter()
        .filter(|c| {
            let cc = Cond::of_cell(c);
            let mut p = spec.primary.cond;
            spec.var.set(&mut p, spec.var.get(&cc));
            spec.primary.side == Side::Starboard && p.same(&cc)
        })
        .collect();
    let refs = |c: Criterion, f: &dyn Fn(&ReferenceCell) -> f64| -> Vec<(f64, f64)> {
        on_curve.iter().filter(|r| r.event == c).map(|r| (spec.var.get(&Cond::of_cell(r)), f(r))).collect()
    };
    let mk = |label: &str, points: Vec<(f64, f64)>, colour, shape| Markers {
        label: label.into(),
        points,
        colour,
        shape,
        filled: false,
    };

    let pl = &spec.primary.label;
    let mut roll_lines = vec![
        line(format!("slide, {pl}"), xs, &prim, Criterion::Slide, roll, BLUE, false),
        line(format!("lift-off, {pl}"), xs, &prim, Criterion::Liftoff, roll, VERMILION, false),
    ];
    let mut helo_lines = vec![
        line(format!("at slide, {pl}"), xs, &prim, Criterion::Slide, helo, BLUE, false),
        line(format!("at lift-off, {pl}"), xs, &prim, Criterion::Liftoff, helo, VERMILION, false),
    ];
    if let Some((v, t)) = &sec {
        roll_lines.push(line(format!("slide, {}", v.label), xs, t, Criterion::Slide, roll, BLUE, true));
        roll_lines.push(line(format!("lift-off, {}", v.label), xs, t, Criterion::Liftoff, roll, VERMILION, true));
        helo_lines.push(line(format!("at slide, {}", v.label), xs, t, Criterion::Slide, helo, BLUE, true));
        helo_lines.push(line(format!("at lift-off, {}", v.label), xs, t, Criterion::Liftoff, helo, VERMILION, true));
    }
    let wheel_colours = [BLUE, VERMILION, GREEN];
    let wheel_names = ["right", "left", "tail"];
    let wheel_panel =
        |c: Criterion, what: &str| {
            let mut lines: Vec<Line> = (0..3)
                .map(|k| line(format!("{}, {pl}", wheel_names[k]), xs, &prim, c, wheel[k], wheel_colours[k], false))
                .collect();
            if let Some((v, t)) = &sec {
                lines.extend((0..3).map(|k| {
                    line(format!("{}, {}", wheel_names[k], v.label), xs, t, c, wheel[k], wheel_colours[k], true)
                }));
            }
            let markers = (0..3)
                .map(|k| {
                    mk(
                        &format!("reference, {}", wheel_names[k]),
                        refs(c, &|r| r.wheel_lbf[k]),
                        wheel_colours[k],
                        Shape::Square,
                    )
                })
                .filter(|m| !m.points.is_empty())
                .collect();
            Panel { y_label: format!("wheel loads at {what}, lbf"), lines, markers }
        };
    let roll_markers = vec![
        mk("reference, slide", refs(Criterion::Slide, &|r| r.ship_roll_deg), BLUE, Shape::Circle),
        mk("reference, lift-off", refs(Criterion::Liftoff, &|r| r.ship_roll_deg), VERMILION, Shape::Triangle),
    ];
    let helo_markers = vec![
        mk("reference, at slide", refs(Criterion::Slide, &|r| r.helo_roll_deg), BLUE, Shape::Circle),
        mk("reference, at lift-off", refs(Criterion::Liftoff, &|r| r.helo_roll_deg), VERMILION, Shape::Triangle),
    ];
    let side_word = match spec.primary.side {
        Side::Port => "port side down",
        _ => "starboard side down",
    };
    Figure {
        title: format!("{aircraft}: thresholds {}", spec.heading.to_lowercase()),
        subtitle: vec![
            format!("Held: {}; ship pitch 0; thresholds {side_word}", spec.primary.cond.describe_except(Some(spec.var))),
            "Magnitudes: ship roll at which sliding / a wheel lift-off starts, helicopter roll on its gear there; loads as the wheels report them".into(),
        ],
        x_label: spec.x_label.to_string(),
        x_range: (xs[0], xs[xs.len() - 1]),
        x_step: spec.x_step,
        panels: vec![
            Panel { y_label: "threshold ship roll, deg".into(), lines: roll_lines, markers: roll_markers.into_iter().filter(|m| !m.points.is_empty()).collect() },
            Panel { y_label: "helicopter roll, deg".into(), lines: helo_lines, markers: helo_markers.into_iter().filter(|m| !m.points.is_empty()).collect() },
            wheel_panel(Criterion::Slide, "slide"),
            wheel_panel(Criterion::Liftoff, "lift-off"),
        ],
    }
}

/// Reads and parses the reference tables; errors name the file and line.
fn read_reference(path: &Path) -> Result<Vec<ReferenceCell>, ToolError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| ToolError::input(format!("--reference {}: {e}", path.display())))?;
    parse_reference(&text).map_err(|e| ToolError::input(format!("--reference {}: {e}", path.display())))
}

fn reference_section(ac: &Aircraft, source: &str, cells: &[ReferenceCell]) -> String {
    let rows = compare(ac, cells);
    let mut s = String::new();
    s.push_str("## Model versus the reference analysis\n\n");
    s.push_str(&format!(
        "Cells of `{}` (the reference analysis's Tables 1 and 2; starboard side down, locked tail wheel), against the \
         model with this report's aircraft; tolerances as MODEL.md section 7 states them. \"Worst tolerance use\" is \
         the largest |model - reference| / tolerance in the row.\n\n",
        source
    ));
    s.push_str(&comparison_section(&rows));
    s.push('\n');
    s
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    let (ac, cfg, _) = args.condition.resolve()?;
    if !(args.wind_speed_kt.is_finite() && args.wind_speed_kt > 0.0 && args.wind_speed_kt <= 200.0) {
        return Err(ToolError::input(format!("--wind-speed-kt {}: must be in (0, 200] kt", args.wind_speed_kt)));
    }
    let given = args.reference.as_deref();

    let c = &args.condition;
    let base = Cond {
        friction: c.friction,
        wind_speed_kt: 0.0,
        wind_dir_deg: 90.0,
        heading_deg: c.heading_deg,
        lat_accel_g: c.lat_accel_g,
        vert_accel_g: c.vert_accel_g,
        rotor: cfg.rotor,
    };
    let name = super::envelope::short_name(&ac.name).to_string();
    // `--reference FILE`, else the built-in copy of the repository's tables
    let (source, cells) = match given {
        Some(p) => {
            (p.file_name().map_or(p.display().to_string(), |n| n.to_string_lossy().into_owned()), read_reference(p)?)
        }
        None => (
            REFERENCE_TABLES_PATH.to_string(),
            parse_reference(REFERENCE_TABLES_CSV)
                .map_err(|e| ToolError::new(format!("built-in {REFERENCE_TABLES_PATH}: {e}")))?,
        ),
    };
    std::fs::create_dir_all(&args.out_dir)
        .map_err(|e| ToolError::input(format!("--out-dir {}: {e}", args.out_dir.display())))?;
    // Every output (six figures and report.md) staged before any work; renamed into place together.
    let specs = specs(&base, args.wind_speed_kt);
    let mut figures = specs
        .iter()
        .map(|spec| Target::new("--out-dir", &args.out_dir.join(spec.file), Format::Png))
        .collect::<Result<Vec<_>, _>>()?;
    let md_path = args.out_dir.join("report.md");
    let mut md_target = Target::new("--out-dir", &md_path, Format::Text)?;
    let cells: &[ReferenceCell] = &cells;
    let mut md = String::new();
    md.push_str(&format!("# {name}: slide and lift-off thresholds\n\n"));
    md.push_str(&format!(
        "Written by `helideck report` (helideck {}). Aircraft: {}, {:.0} lbf gross weight. Every curve is the ship roll at which the \
         helicopter would start to slide or lift a wheel, read on the starboard-down side (the reference's) with \
         every other input held, and the helicopter roll and wheel loads there: `helideck thresholds` along one \
         variable. Base condition: {} (friction-utilisation factor eta {:.4}, {}).\n\n",
        env!("CARGO_PKG_VERSION"),
        name,
        n_to_lbf(ac.weight_n),
        base.describe(),
        cfg.friction_efficiency,
        super::thresholds::describe_tyres(&ac, &cfg)
    ));
    md.push_str(&reference_section(&ac, &source, cells));
    md.push_str("## Figures\n\n");
    md.push_str(
        "Each figure: threshold ship roll; helicopter roll on its gear at the threshold; the three wheel loads at the \
         slide threshold; the same at the lift-off threshold. Solid: the base condition; dashed: the variant named in \
         the legend; markers: reference cells whose condition lies on the solid curve. A gap means the criterion is not \
         reached within 60 deg of roll.\n\n",
    );
    for (k, (spec, target)) in specs.iter().zip(figures.iter_mut()).enumerate() {
        let fig = build_figure(&ac, &cfg, spec, cells, &name);
        linechart::write(target, &fig, 1300, 300)?;
        md.push_str(&format!(
            "### {}. {}\n\n![{}]({})\n\n{}\n\n",
            k + 1,
            spec.heading,
            spec.heading,
            spec.file,
            spec.caption
        ));
    }
    md_target.write_all(md.as_bytes())?;
    let n = figures.len();
    figures.push(md_target);
    output::commit(figures)?;
    eprintln!("helideck report: wrote {} and {n} figures", md_path.display());
    Ok(())
}
