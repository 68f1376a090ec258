//! `helideck envelope`: the ship roll at which sliding and wheel lift-off would start, over relative wind
//! direction and speed, as a SHOL-style polar chart (PNG), a CSV and a table on stdout.

use clap::ValueEnum;
use helideck::analysis::envelope::{Envelope, Grid, Limiter, SideChoice, envelope};
use helideck::models::helideck::Side;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;

use super::ToolError;
use super::output::{self, Format, Target};
use super::polar::{self, Labels, Show};
use super::thresholds::ConditionArgs;
use super::units::{KN_PER_MPS, kt_to_mps};

/// Which side of a level deck the allowable roll is read on.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum EnvelopeSide {
    /// The smaller of starboard-down and port-down: the roll amplitude a ship rolling both ways may reach.
    Both,
    /// The side the wind loads (starboard down for a wind from port, port down for one from starboard).
    Loaded,
    /// Starboard side down (+ roll).
    Starboard,
    /// Port side down (- roll).
    Port,
}

impl From<EnvelopeSide> for SideChoice {
    fn from(s: EnvelopeSide) -> SideChoice {
        match s {
            EnvelopeSide::Both => SideChoice::Fixed(Side::Both),
            EnvelopeSide::Loaded => SideChoice::Loaded,
            EnvelopeSide::Starboard => SideChoice::Fixed(Side::Starboard),
            EnvelopeSide::Port => SideChoice::Fixed(Side::Port),
        }
    }
}

/// Most grid points the command accepts (a 1-deg by 1-kt grid to 100 kt is 36,360).
const MAX_POINTS: usize = 100_000;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Wind directions round the circle, equally spaced from 0 (from ahead).
    #[arg(long, default_value_t = 36)]
    pub directions: usize,
    /// Wind speeds, equally spaced from 0 to --max-speed-kt inclusive.
    #[arg(long, default_value_t = 13)]
    pub speeds: usize,
    #[arg(long, allow_hyphen_values = true, default_value_t = 60.0,
          help = super::fields::help("--max-speed-kt", "Highest relative wind speed over the deck, kt, > 0", ""))]
    pub max_speed_kt: f64,
    /// Side the allowable roll is read on (the CSV always holds both sides).
    #[arg(long, value_enum, default_value_t = EnvelopeSide::Both)]
    pub side: EnvelopeSide,
    /// What the chart's colour shows.
    #[arg(long, value_enum, default_value_t = Show::Allowable)]
    pub show: Show,
    /// Polar chart (PNG).
    #[arg(long, value_name = "PNG", default_value = "envelope.png")]
    pub out: PathBuf,
    /// Also write every grid point as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Do not print the table on stdout.
    #[arg(long)]
    pub quiet: bool,
}

fn grid_of(args: &Args) -> Result<Grid, ToolError> {
    super::thresholds::check_option("--max-speed-kt", args.max_speed_kt)?;
    if args.max_speed_kt <= 0.0 {
        return Err(ToolError::input(format!("--max-speed-kt {}: must be > 0", args.max_speed_kt)));
    }
    if args.directions < 4 {
        return Err(ToolError::input(format!("--directions {}: need at least 4 round the circle", args.directions)));
    }
    if args.speeds < 2 {
        return Err(ToolError::input(format!("--speeds {}: need at least 2 (0 and --max-speed-kt)", args.speeds)));
    }
    if args.directions.saturating_mul(args.speeds) > MAX_POINTS {
        return Err(ToolError::input(format!(
            "--directions {} x --speeds {}: more than {MAX_POINTS} grid points",
            args.directions, args.speeds
        )));
    }
    let grid = Grid { directions: args.directions, speeds: args.speeds, max_speed_mps: kt_to_mps(args.max_speed_kt) };
    grid.validate().map_err(ToolError::input)?;
    Ok(grid)
}

fn deg(v: Option<f64>) -> String {
    v.map_or(String::new(), |r| format!("{:.3}", r.to_degrees()))
}

/// The condition in one line (chart subtitle, CSV header comment).
pub fn condition_line(
    c: &ConditionArgs,
    ac: &helideck::models::helideck::Aircraft,
    cfg: &helideck::models::helideck::Config,
) -> String {
    format!(
        "friction {} (eta {:.3}), rotor {}, heading on deck {} deg, {}, lateral accel {} g, vertical accel {} g, {:.0} lbf",
        c.friction,
        cfg.friction_efficiency,
        cfg.rotor.name(),
        c.heading_deg,
        super::thresholds::describe_tyres(ac, cfg),
        c.lat_accel_g,
        c.vert_accel_g,
        super::units::n_to_lbf(ac.weight_n)
    )
}

/// One grid point of the envelope CSV (the header is these field names).
#[derive(serde::Serialize)]
struct EnvelopeRow {
    direction_deg: String,
    speed_kt: String,
    slide_roll_stbd_deg: String,
    slide_roll_port_deg: String,
    liftoff_roll_stbd_deg: String,
    liftoff_roll_port_deg: String,
    loaded_side: &'static str,
    allowable_side: &'static str,
    allowable_roll_deg: String,
    limited_by: &'static str,
}

/// CSV: one row per grid point. Rolls are signed deg (+ starboard down); empty = not reached within 60 deg.
fn csv_text(env: &Envelope, choice: SideChoice, condition: &str) -> String {
    let mut out = String::new();
    out.push_str(&format!("# helideck envelope: {condition}\n"));
    out.push_str("# direction_deg: relative wind FROM, deg off the bow, + toward port (90 = port beam); speed_kt: relative wind over the deck\n");
    out.push_str("# rolls: signed ship roll, deg, + starboard side down; empty = not reached within 60 deg\n");
    out.push_str(&format!(
        "# allowable_roll_deg: smallest magnitude of slide and lift-off on the side(s) read ({}); allowable_side: where it lies; limited_by: slide|liftoff|none\n",
        match choice {
            SideChoice::Loaded => "loaded: the side the wind loads, both for a head or tail wind",
            SideChoice::Fixed(Side::Both) => "both",
            SideChoice::Fixed(Side::Starboard) => "starboard",
            SideChoice::Fixed(Side::Port) => "port",
        }
    ));
    let mut table = csv::Writer::from_writer(Vec::new());
    for p in &env.points {
        let (allow, lim, side) = p.allowable(choice);
        table
            .serialize(EnvelopeRow {
                direction_deg: format!("{:.3}", p.direction_rad.to_degrees()),
                speed_kt: format!("{:.3}", p.speed_mps * KN_PER_MPS),
                slide_roll_stbd_deg: deg(p.slide.starboard),
                slide_roll_port_deg: deg(p.slide.port),
                liftoff_roll_stbd_deg: deg(p.liftoff.starboard),
                liftoff_roll_port_deg: deg(p.liftoff.port),
                loaded_side: side_name(p.loaded_side()),
                allowable_side: if lim == Limiter::None { "" } else { side_name(side) },
                allowable_roll_deg: deg(allow),
                limited_by: lim.name(),
            })
            .expect("writing to memory cannot fail");
    }
    let rows = table.into_inner().expect("writing to memory cannot fail");
    out.push_str(std::str::from_utf8(&rows).expect("the CSV writer writes UTF-8"));
    out
}

fn side_name(s: Side) -> &'static str {
    match s {
        Side::Starboard => "starboard",
        Side::Port => "port",
        Side::Both => "both",
    }
}

/// Allowable roll table: one row per direction, one column per speed; `*` marks lift-off limiting.
fn print_table(env: &Envelope, choice: SideChoice) -> Result<(), ToolError> {
    let g = &env.grid;
    let mut s = String::new();
    s.push_str(
        "allowable ship roll, deg (smaller of slide and lift-off; * = lift-off limits, - = neither within 60 deg)\n",
    );
    s.push_str(&format!("{:>9} |", "wind from"));
    for j in 0..g.speeds {
        s.push_str(&format!("{:>6.0}", g.speed_mps(j) * KN_PER_MPS));
    }
    s.push_str("  kt\n");
    s.push_str(&format!("{:->10}+{:->w$}\n", "", "", w = 6 * g.speeds + 4));
    for i in 0..g.directions {
        let d = g.direction_rad(i).to_degrees();
        s.push_str(&format!("{:>5.0} deg |", d));
        for j in 0..g.speeds {
            let (a, lim, _) = env.at(i, j).allowable(choice);
            let cell = match a {
                None => "-".to_string(),
                Some(r) => format!("{:.1}{}", r.to_degrees(), if lim == Limiter::Liftoff { "*" } else { " " }),
            };
            s.push_str(&format!("{cell:>6}"));
        }
        s.push('\n');
    }
    output::print(&s)
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    let grid = grid_of(args)?;
    let (ac, cfg, deck) = args.condition.resolve()?;
    // Every output checked and staged before any work; renamed into place together at the end.
    let mut chart = Target::new("--out", &args.out, Format::Png)?;
    let mut csv = args.csv.as_deref().map(|p| Target::new("--csv", p, Format::Text)).transpose()?;
    let bar = ProgressBar::new(grid.len() as u64);
    if std::io::stderr().is_terminal() {
        bar.set_style(
            ProgressStyle::with_template("envelope {bar:40} {pos}/{len} points, {elapsed}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    let env = envelope(&ac, &cfg, &deck, &grid, &|| bar.inc(1));
    bar.finish_and_clear();

    let choice: SideChoice = args.side.into();
    let condition = condition_line(&args.condition, &ac, &cfg);
    if let Some(t) = csv.as_mut() {
        t.write_all(csv_text(&env, choice, &condition).as_bytes())?;
    }
    let what = match args.show {
        Show::Allowable => "allowable ship roll",
        Show::Slide => "ship roll at which it slides",
        Show::Liftoff => "ship roll at which a wheel lifts off",
        Show::Each => "ship roll at which it slides / a wheel lifts off",
    };
    let labels = Labels {
        title: format!("{}: {what} versus relative wind", short_name(&ac.name)),
        condition,
        heading_rad: cfg.heading_rad,
    };
    polar::draw(&mut chart, &env, choice, args.show, &labels)?;
    output::commit(std::iter::once(chart).chain(csv).collect())?;
    if !args.quiet {
        print_table(&env, choice)?;
    }
    eprintln!(
        "helideck envelope: {} directions x {} speeds to {} kt; chart {}{}",
        grid.directions,
        grid.speeds,
        args.max_speed_kt,
        args.out.display(),
        args.csv.as_ref().map_or(String::new(), |c| format!(", CSV {}", c.display()))
    );
    Ok(())
}

/// The aircraft name up to its first comma ("Kaman SH-2F Seasprite").
pub fn short_name(name: &str) -> &str {
    name.split(',').next().unwrap_or(name).trim()
}
