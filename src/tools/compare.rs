//! `helideck compare`: allowable ship roll against relative wind speed for several aircraft, each free
//! and lashed, as one line chart (PNG) and a CSV. The physics is `analysis::compare`.

use helideck::analysis::compare::allowable_vs_wind;
use helideck::models::helideck::Config;
use std::path::PathBuf;

use super::fields::help;
use super::linechart::{self, BLACK_INK, BLUE, Figure, GREEN, Line, Panel, VERMILION};
use super::output::{self, Format, Target};
use super::thresholds::check_option;
use super::units::{KN_PER_MPS, kt_to_mps};
use super::{ToolError, load_aircraft};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Aircraft data files or shipped names, each a pair of curves [default: sh2f sh60b nh90].
    #[arg(long, value_name = "FILE")]
    pub aircraft: Vec<PathBuf>,
    #[arg(long, default_value_t = 0.5, help = help("--friction", "Tyre-deck friction coefficient", ""))]
    pub friction: f64,
    #[arg(long, default_value_t = 90.0, allow_hyphen_values = true,
          help = help("--wind-dir-deg", "Where the wind comes from, deg from the bow, + toward port (90 = port beam)", ""))]
    pub wind_dir_deg: f64,
    #[arg(long, default_value_t = 60.0,
          help = help("--max-speed-kt", "Highest relative wind speed, kt, > 0 (curves from 0 in steps of 2 kt)", ""))]
    pub max_speed_kt: f64,
    /// Chart (PNG).
    #[arg(long, value_name = "PNG", default_value = "compare.png")]
    pub out: PathBuf,
    /// Also write every point as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

#[derive(serde::Serialize)]
struct Row<'a> {
    aircraft: &'a str,
    lashed: bool,
    wind_speed_kt: f64,
    slide_roll_deg: f64,
    liftoff_roll_deg: f64,
    /// Empty when not lashed or no lashing reaches its breaking load within 60 deg.
    securing_roll_deg: Option<f64>,
    allowable_roll_deg: f64,
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    check_option("--friction", args.friction)?;
    check_option("--wind-dir-deg", args.wind_dir_deg)?;
    check_option("--max-speed-kt", args.max_speed_kt)?;
    if args.max_speed_kt.is_nan() || args.max_speed_kt <= 0.0 {
        return Err(ToolError::input(format!("--max-speed-kt {}: must be > 0", args.max_speed_kt)));
    }
    let paths: Vec<PathBuf> = if args.aircraft.is_empty() {
        ["sh2f", "sh60b", "nh90"].map(PathBuf::from).to_vec()
    } else {
        args.aircraft.clone()
    };
    let aircraft = paths.iter().map(|p| load_aircraft(Some(p))).collect::<Result<Vec<_>, _>>()?;
    let colours = [BLUE, VERMILION, GREEN, BLACK_INK];
    if aircraft.len() > colours.len() {
        return Err(ToolError::input(format!(
            "--aircraft: {} given, at most {} curves pairs fit one chart",
            aircraft.len(),
            colours.len()
        )));
    }
    let mut chart = Target::new("--out", &args.out, Format::Png)?;
    let mut csv = args.csv.as_ref().map(|p| Target::new("--csv", p, Format::Text)).transpose()?;
    let steps = (args.max_speed_kt / 2.0).ceil() as usize;
    let speeds: Vec<f64> = (0..=steps).map(|k| kt_to_mps((k as f64 * 2.0).min(args.max_speed_kt))).collect();
    let direction = args.wind_dir_deg.to_radians();
    let mut lines = Vec::new();
    let mut rows = Vec::new();
    for (ac, colour) in aircraft.iter().zip(colours) {
        let name = super::envelope::short_name(&ac.name).to_string();
        let free = Config { friction: args.friction, ..Config::reference(ac.friction_efficiency) };
        free.validate().map_err(|e| super::option_error(&e))?;
        for lashed in [false, true] {
            if lashed && ac.lashings.is_empty() {
                continue;
            }
            let cfg = Config { lashed, ..free };
            let curve = allowable_vs_wind(ac, &cfg, direction, &speeds);
            for p in &curve {
                rows.push((name.clone(), lashed, *p));
            }
            lines.push(Line {
                label: format!(
                    "{name}, {}",
                    if lashed { format!("lashed ({} chains)", ac.lashings.len()) } else { "free".into() }
                ),
                points: curve
                    .iter()
                    .map(|p| (p.wind_speed_mps * KN_PER_MPS, Some(p.allowable_rad().to_degrees())))
                    .collect(),
                colour,
                dashed: lashed,
            });
        }
    }
    let fig = Figure {
        title: "Allowable ship roll against relative wind: free and lashed".into(),
        subtitle: vec![
            "the smallest of the slide and lift-off limit angles and (lashed) the roll at which a chain reaches its breaking load, either side"
                .into(),
            format!(
                "friction {}, wind from {} deg, rotor turning, each file's gross weight",
                args.friction, args.wind_dir_deg
            ),
        ],
        x_label: "relative wind speed (kt)".into(),
        x_range: (0.0, args.max_speed_kt),
        x_step: 10.0,
        panels: vec![Panel { y_label: "allowable roll (deg)".into(), lines, markers: Vec::new() }],
    };
    linechart::write(&mut chart, &fig, 1100, 520)?;
    let mut targets = vec![chart];
    if let Some(mut t) = csv.take() {
        let mut w = csv::Writer::from_writer(Vec::new());
        for (name, lashed, p) in &rows {
            w.serialize(Row {
                aircraft: name,
                lashed: *lashed,
                wind_speed_kt: p.wind_speed_mps * KN_PER_MPS,
                slide_roll_deg: p.slide_roll_rad.to_degrees(),
                liftoff_roll_deg: p.liftoff_roll_rad.to_degrees(),
                securing_roll_deg: p.securing_roll_rad.map(f64::to_degrees),
                allowable_roll_deg: p.allowable_rad().to_degrees(),
            })
            .map_err(|e| ToolError::new(format!("--csv: {e}")))?;
        }
        let bytes = w.into_inner().map_err(|e| ToolError::new(format!("--csv: {e}")))?;
        t.write_all(&bytes)?;
        targets.push(t);
    }
    output::commit(targets)?;
    eprintln!("helideck compare: wrote {}", args.out.display());
    Ok(())
}
