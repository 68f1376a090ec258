//! `helideck simulate`: a ship-motion time history through the model, every FMU output written as CSV,
//! an optional PNG (deck roll, wheel loads, margins, slide and lift-off events) and a summary.

use helideck::analysis::motion::{MotionGenerator, Seaway, ShipModel, Synthesis};
use helideck::analysis::simulate::{CHUNK_SAMPLES, Record, Sample, Summary, run_parallel, summarize};
use helideck::model::{Mode, StepSettings};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;

use super::ToolError;
use super::output::{self, Format, Target, outln};
use super::thresholds::ConditionArgs;
use super::timeseries::{read_motion, write_outputs};
use super::units::{kt_to_mps, n_to_lbf};

/// The embedded case run without `--motion`: sea state 5, 30 min, beam seas from port, frigate at
/// 15 kt, seed 1, with 20 kt of relative wind from 60 deg (port bow) unless the wind options say otherwise.
pub const DEFAULT_CASE: DefaultCase = DefaultCase {
    sea_state: 5,
    duration_s: 1800.0,
    heading_to_waves_deg: 90.0,
    seed: 1,
    wind_speed_kt: 20.0,
    wind_dir_deg: 60.0,
};

#[derive(Debug, Clone, Copy)]
pub struct DefaultCase {
    pub sea_state: u32,
    pub duration_s: f64,
    pub heading_to_waves_deg: f64,
    pub seed: u64,
    pub wind_speed_kt: f64,
    pub wind_dir_deg: f64,
}

/// Runs at least this long show a progress bar (on a terminal only).
const PROGRESS_MIN_SAMPLES: usize = 5000;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Ship-motion CSV (`time`, `ship.roll` and optionally the other FMU inputs, SI; --lat-accel-g and
    /// --vert-accel-g add a steady offset to its accelerations) [default: the embedded case: sea state 5,
    /// 30 min, beam seas, 20 kt wind from 60 deg].
    #[arg(long, value_name = "FILE")]
    pub motion: Option<PathBuf>,
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Relative wind speed over the deck, kt, held over the run [default: the file's wind.speed, else 0].
    #[arg(long, allow_hyphen_values = true)]
    pub wind_speed_kt: Option<f64>,
    /// Where the wind comes from, deg from the bow, + toward port [default: the file's wind.direction, else 90].
    #[arg(long, allow_hyphen_values = true)]
    pub wind_dir_deg: Option<f64>,
    /// Write every FMU output to this CSV (time, then the FMU's outputs and inputs by their variable names,
    /// SI, reals exact), as the FMU reports them step by step.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Write a PNG of deck roll, wheel normal loads and margins with slide and lift-off events marked.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Compute limit.slideRoll and limit.liftoffRoll every step (the default).
    #[arg(long, conflicts_with = "no_limits")]
    pub limits: bool,
    /// Skip the limit-angle search (limit.* read 0, limit.valid 0).
    #[arg(long)]
    pub no_limits: bool,
    /// Derive roll and pitch rates and accelerations from the angles by backward differences, as the FMU's
    /// ship.differentiateAngles does (the record's rate and acceleration columns are then ignored).
    #[arg(long)]
    pub differentiate_angles: bool,
    // --lashed (the aircraft file's lashings in force, the FMU's securing.lashed) comes with the condition
    // options above; the CSV then carries the lashing tensions and securing.margin.
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// The samples to run, where they came from, and the wind to apply when no option gives one.
struct Input {
    samples: Vec<Sample>,
    /// File line of each sample (for messages).
    lines: Vec<usize>,
    label: String,
    /// (kt, deg from the bow); `None`: the file's wind columns stand.
    default_wind: Option<(f64, f64)>,
}

fn input(args: &Args) -> Result<Input, ToolError> {
    match &args.motion {
        Some(path) => {
            let rec = read_motion(path)?;
            if !rec.ignored.is_empty() {
                eprintln!(
                    "helideck simulate: {}: ignoring columns that are no FMU input: {}",
                    path.display(),
                    rec.ignored.join(", ")
                );
            }
            let file_wind = rec.has("wind.speed") || rec.has("wind.direction");
            let label = format!(
                "{} ({}{})",
                path.display(),
                plural(rec.samples.len(), "sample"),
                if file_wind { ", wind from the file" } else { "" }
            );
            let default_wind = if file_wind { None } else { Some((0.0, 90.0)) };
            Ok(Input { samples: rec.samples, lines: rec.lines, label, default_wind })
        }
        None => {
            let c = DEFAULT_CASE;
            let sea = Seaway::sea_state(c.sea_state, c.heading_to_waves_deg.to_radians()).expect("tabulated sea state");
            let ship = ShipModel::frigate();
            let generator = MotionGenerator::new(&ship, &sea, &Synthesis { components: 256, seed: c.seed })
                .map_err(|e| ToolError::new(e.to_string()))?;
            let s: Vec<Sample> = generator
                .series(c.duration_s, super::motion::STEP_S)
                .iter()
                .map(|m| Sample { time_s: m.time_s, deck: m.deck_state() })
                .collect();
            let lines = (0..s.len()).collect();
            let label = format!(
                "embedded case: sea state {}, {} min, beam seas from port ({} deg), frigate, seed {}",
                c.sea_state,
                c.duration_s / 60.0,
                c.heading_to_waves_deg,
                c.seed
            );
            Ok(Input { samples: s, lines, label, default_wind: Some((c.wind_speed_kt, c.wind_dir_deg)) })
        }
    }
}

/// `1 sample`, `2 samples`.
fn plural(n: usize, what: &str) -> String {
    if n == 1 { format!("1 {what}") } else { format!("{n} {what}s") }
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    let (ac, cfg, offsets) = args.condition.resolve()?;
    // The aircraft FMU's variables: the CSV columns and the plot's gear lines follow the file's names.
    let table = super::aircraft_table(args.condition.aircraft.as_deref())?;
    super::thresholds::check_wind(args.wind_speed_kt, args.wind_dir_deg)?;
    // Every output checked and staged before any work; renamed into place together at the end.
    let mut out = args.out.as_deref().map(|p| Target::new("--out", p, Format::Text)).transpose()?;
    let mut plot = args.plot.as_deref().map(|p| Target::new("--plot", p, Format::Png)).transpose()?;
    let Input { mut samples, lines, label, default_wind } = input(args)?;
    // Wind: an option overrides the file's column; without either, the default (calm, or the embedded case's).
    let wind_speed_kt = args.wind_speed_kt.or(default_wind.map(|w| w.0));
    let wind_dir_deg = args.wind_dir_deg.or(default_wind.map(|w| w.1));
    for s in &mut samples {
        if let Some(kt) = wind_speed_kt {
            s.deck.wind_speed_mps = kt_to_mps(kt);
        }
        if let Some(deg) = wind_dir_deg {
            s.deck.wind_direction_rad = deg.to_radians();
        }
        // --lat-accel-g / --vert-accel-g: a steady offset (a turn, say) added to the record's accelerations.
        s.deck.accel_deck_mps2 += offsets.accel_deck_mps2;
    }
    let with_limits = !args.no_limits;
    let settings = StepSettings {
        config: cfg,
        differentiate_angles: args.differentiate_angles,
        limits: with_limits,
        mode: Mode::QuasiSteady,
    };

    let bar = if samples.len() >= PROGRESS_MIN_SAMPLES && std::io::stderr().is_terminal() {
        let b = ProgressBar::new(samples.len() as u64);
        b.set_style(ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {eta} left").expect("template"));
        b
    } else {
        ProgressBar::hidden()
    };
    let outputs = run_parallel(&ac, &settings, &samples, CHUNK_SAMPLES, &|done| bar.inc(done as u64)).map_err(|e| {
        let where_ = match &args.motion {
            Some(p) => format!("{}:{}", p.display(), lines[e.index]),
            None => format!("embedded case, sample {}", e.index),
        };
        ToolError::input(format!("{where_}: {}", helideck::fmi::binding::describe_step(&e.error)))
    })?;
    bar.finish_and_clear();

    if let Some(t) = out.as_mut() {
        t.write_with(|w| write_outputs(w, &outputs, &table))?;
    }
    let summary = summarize(&outputs);
    let wind = match (wind_speed_kt, wind_dir_deg) {
        (Some(s), Some(d)) => format!("wind {s} kt from {d} deg"),
        (Some(s), None) => format!("wind {s} kt, direction from the file"),
        (None, Some(d)) => format!("wind speed from the file, from {d} deg"),
        (None, None) => "wind from the file".into(),
    };
    if let Some(t) = plot.as_mut() {
        let lashed = if cfg.lashed { ", lashed" } else { "" };
        let title = format!("{label}; {wind}, friction {}, rotor {}{lashed}", cfg.friction, cfg.rotor.name());
        super::history_plot::draw(t, &outputs, &summary, &title, &table.gear_names)?;
    }
    output::commit(out.into_iter().chain(plot).collect())?;
    if args.json {
        return outln!("{}", summary_json(&summary, with_limits));
    }
    outln!("{label}")?;
    outln!(
        "{}; friction {}, eta {:.4}, heading {} deg, rotor {}, tail wheel {}; limit angles {}",
        wind,
        cfg.friction,
        cfg.friction_efficiency,
        args.condition.heading_deg,
        cfg.rotor.name(),
        if cfg.tail_wheel_locked { "locked" } else { "castoring" },
        if with_limits { "on" } else { "off" }
    )?;
    print_summary(&summary, &outputs, &table.gear_names)?;
    if cfg.lashed {
        // The lashings' least margin to their breaking loads over the run (securing.margin).
        let (m, t) = outputs
            .iter()
            .map(|o| (o.result.assessment.securing_margin, o.time_s))
            .fold((f64::INFINITY, 0.0), |best, x| if x.0 < best.0 { x } else { best });
        outln!("{:<22} {:.4} at {:.2} s (lashed: {})", "min securing margin", m, t, table.lashing_names.join(", "))?;
    }
    for (flag, path) in [("--out", &args.out), ("--plot", &args.plot)] {
        if let Some(p) = path {
            outln!("{flag}: wrote {}", p.display())?;
        }
    }
    Ok(())
}

fn roll_at(outputs: &[Record], t: f64) -> f64 {
    outputs.iter().find(|o| o.time_s == t).map_or(f64::NAN, |o| o.ship_roll_rad().to_degrees())
}

fn print_summary(s: &Summary, outputs: &[Record], gears: &[String]) -> Result<(), ToolError> {
    let first = |t: Option<f64>| match t {
        Some(t) => format!("{t:.2} s (ship roll {:+.2} deg)", roll_at(outputs, t)),
        None => "none".into(),
    };
    outln!("{:<22} {:.1} s, {}", "record", s.duration_s, plural(s.samples, "sample"))?;
    outln!("{:<22} {}", "first slide", first(s.first_slide_s))?;
    outln!("{:<22} {}", "first lift-off", first(s.first_liftoff_s))?;
    outln!("{:<22} {:.1} s ({:.2} %)", "time at risk", s.time_at_risk_s, 100.0 * s.risk_fraction)?;
    outln!("{:<22} {:.4} at {:.2} s", "min slide margin", s.min_slide_margin, s.min_slide_margin_time_s)?;
    outln!("{:<22} {:.4} at {:.2} s", "min lift-off margin", s.min_liftoff_margin, s.min_liftoff_margin_time_s)?;
    outln!("{:<22} {} ({:.1} per hour)", "slide events", s.slide_events, s.slide_events_per_hour)?;
    outln!("{:<22} {} ({:.1} per hour)", "lift-off events", s.liftoff_events, s.liftoff_events_per_hour)?;
    outln!("{:<22} {:.2} deg", "largest |ship roll|", s.max_abs_roll_rad.to_degrees())?;
    // The largest normal load of any gear, and which.
    let (peak, at) = outputs
        .iter()
        .flat_map(|o| o.result.assessment.gear_forces().iter().enumerate().map(|(i, f)| (f.z, i)))
        .fold((0.0, 0), |best, x| if x.0 > best.0 { x } else { best });
    let name = gears.get(at).map_or("-", String::as_str);
    outln!("{:<22} {:.0} lbf (gear.{name})", "largest wheel load", n_to_lbf(peak))
}

fn summary_json(s: &Summary, with_limits: bool) -> serde_json::Value {
    serde_json::json!({
        "duration_s": s.duration_s,
        "samples": s.samples,
        "first_slide_s": s.first_slide_s,
        "first_liftoff_s": s.first_liftoff_s,
        "time_at_risk_s": s.time_at_risk_s,
        "time_at_risk_percent": 100.0 * s.risk_fraction,
        "min_slide_margin": s.min_slide_margin,
        "min_slide_margin_time_s": s.min_slide_margin_time_s,
        "min_liftoff_margin": s.min_liftoff_margin,
        "min_liftoff_margin_time_s": s.min_liftoff_margin_time_s,
        "slide_events": s.slide_events,
        "liftoff_events": s.liftoff_events,
        "slide_events_per_hour": s.slide_events_per_hour,
        "liftoff_events_per_hour": s.liftoff_events_per_hour,
        "max_abs_roll_deg": s.max_abs_roll_rad.to_degrees(),
        "limits": with_limits,
    })
}
