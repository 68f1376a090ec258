//! `helideck simulate`: a ship-motion time history through the model, every FMU output written as CSV,
//! an optional PNG (deck roll, wheel loads, margins, slide and lift-off events) and a summary.

use clap::ValueEnum;
use helideck::analysis::dynamic::{Comparison, DynamicSummary, compare, summarize_dynamic, touchdown_trace};
use helideck::analysis::simulate::{CHUNK_SAMPLES, Record, Sample, SampleError, Summary, run_parallel, summarize};
use helideck::models::helideck::fmu::binding::variable;
use helideck::models::helideck::{DeckEdges, DynamicParams, Mode, Plant, StepSettings, default_step_s};
use helideck::models::shipmotion::{MotionGenerator, Seaway, ShipModel, Synthesis};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;

use super::ToolError;
use super::fields::{FieldOption, OPTIONS, help, named, show_value};
use super::output::{self, Format, Target, outln};
use super::thresholds::ConditionArgs;
use super::thresholds::check_option;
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

/// Which model `simulate` runs (`--mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RunMode {
    /// The verdict at each instant (model.mode = 1, MODEL.md sections 4-5).
    QuasiSteady,
    /// The motion that follows (model.mode = 2, MODEL.md section 9): slide distance, wheel off, tip-over.
    Dynamic,
    /// Both on the same record: the quasi-steady "sliding" instants next to the distance the dynamic mode
    /// slid (--out: comparison CSV, --plot: comparison figure).
    Both,
}

/// How long the touchdown figure and summary follow a `--sink-rate` run, s.
const TOUCHDOWN_SPAN_S: f64 = 1.0;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// quasi-steady, dynamic, or both (the comparison) [FMU: model.mode].
    #[arg(long, value_enum, default_value_t = RunMode::QuasiSteady)]
    pub mode: RunMode,
    // The help of an option that sets a declared field states the field's range (src/tools/fields.rs).
    #[arg(long, value_name = "S", allow_hyphen_values = true, help = help(
        "--step-size",
        "Dynamic mode: longest internal step, s",
        "default: the aircraft's, min(0.002, 0.125 / w_max of its gear): 0.002 for the SH-2F",
    ))]
    pub step_size: Option<f64>,
    #[arg(long, value_name = "M", allow_hyphen_values = true, help = help(
        "--sink-rate",
        "Dynamic mode: > 0 starts a touchdown, wheels just touching, the c.g. closing on the deck at M m/s; the plot is then the touchdown figure (the first second)",
        "default 0",
    ))]
    pub sink_rate: Option<f64>,
    #[arg(long, value_name = "FWD,AFT,PORT,STBD", allow_hyphen_values = true, help = deck_edges_help())]
    pub deck_edges: Option<String>,
    /// Ship-motion CSV (`time`, `ship.roll` and optionally the other FMU inputs, SI; --lat-accel-g and
    /// --vert-accel-g add a steady offset to its accelerations) [default: the embedded case: sea state 5,
    /// 30 min, beam seas, 20 kt wind from 60 deg].
    #[arg(long, value_name = "FILE")]
    pub motion: Option<PathBuf>,
    /// The embedded case at another sea state (2-8, MOTION.md; its 30 min, beam seas and wind stay).
    #[arg(long, conflicts_with = "motion", value_parser = clap::value_parser!(u32).range(2..=8))]
    pub sea_state: Option<u32>,
    /// The embedded case with another random seed [default: 1].
    #[arg(long, conflicts_with = "motion")]
    pub seed: Option<u64>,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[arg(long, allow_hyphen_values = true, help = help(
        "--wind-speed-kt",
        "Relative wind speed over the deck, kt, held over the run",
        "default: the file's wind.speed, else 0",
    ))]
    pub wind_speed_kt: Option<f64>,
    #[arg(long, allow_hyphen_values = true, help = help(
        "--wind-dir-deg",
        "Where the wind comes from, deg from the bow, + toward port",
        "default: the file's wind.direction, else 90",
    ))]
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
            let c = DefaultCase {
                sea_state: args.sea_state.unwrap_or(DEFAULT_CASE.sea_state),
                seed: args.seed.unwrap_or(DEFAULT_CASE.seed),
                ..DEFAULT_CASE
            };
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
    let params = dynamic_params(args, &ac)?;
    let edges = deck_edges(args.deck_edges.as_deref())?;
    let mut out = args.out.as_deref().map(|p| Target::new("--out", p, Format::Text)).transpose()?;
    let mut plot = args.plot.as_deref().map(|p| Target::new("--plot", p, Format::Png)).transpose()?;
    let Input { mut samples, lines, label, default_wind } = input(args)?;
    if let (Some(p), Some(first)) = (&params, samples.first()) {
        // an internal step the gear cannot take is the user's option, refused before the run
        Plant::new(&ac, &cfg, &first.deck)
            .check_step(p.step_s)
            .map_err(|e| ToolError::input(format!("option --step-size {}: refused: {e}", p.step_s)))?;
    }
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
    let qs_settings = StepSettings {
        config: cfg,
        differentiate_angles: args.differentiate_angles,
        limits: with_limits,
        mode: Mode::QuasiSteady,
        edges,
    };

    let runs = if args.mode == RunMode::Both { 2 } else { 1 };
    let bar = if samples.len() >= PROGRESS_MIN_SAMPLES && std::io::stderr().is_terminal() {
        let b = ProgressBar::new((runs * samples.len()) as u64);
        b.set_style(ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {eta} left").expect("template"));
        b
    } else {
        ProgressBar::hidden()
    };
    let refused = |e: SampleError| {
        let where_ = match &args.motion {
            Some(p) => format!("{}:{}", p.display(), lines[e.index]),
            None => format!("embedded case, sample {}", e.index),
        };
        ToolError::input(format!("{where_}: {}", helideck::models::helideck::fmu::binding::describe_step(&e.error)))
    };
    let progress = |done: usize| bar.inc(done as u64);
    let qs_outputs = if args.mode == RunMode::Dynamic {
        Vec::new()
    } else {
        run_parallel(&ac, &qs_settings, &samples, CHUNK_SAMPLES, &progress).map_err(refused)?
    };
    let dyn_settings = params.map(|p| StepSettings { mode: Mode::Dynamic(p), ..qs_settings });
    let dyn_outputs = match &dyn_settings {
        Some(st) => run_parallel(&ac, st, &samples, CHUNK_SAMPLES, &progress).map_err(refused)?,
        None => Vec::new(),
    };
    bar.finish_and_clear();
    let sink_rate = params.map_or(0.0, |p| p.sink_rate_mps);
    let trace = match &dyn_settings {
        Some(st) if sink_rate > 0.0 => {
            Some(touchdown_trace(&ac, st, &dyn_outputs, &samples, TOUCHDOWN_SPAN_S).map_err(refused)?)
        }
        _ => None,
    };

    let gear_names = &table.gear_names;
    let comparison = (args.mode == RunMode::Both).then(|| compare(&qs_outputs, &dyn_outputs, gear_names.len()));
    let outputs = if args.mode == RunMode::QuasiSteady { &qs_outputs } else { &dyn_outputs };
    if let Some(t) = out.as_mut() {
        match &comparison {
            Some(_) => t.write_with(|w| write_comparison(w, &qs_outputs, &dyn_outputs))?,
            None => t.write_with(|w| write_outputs(w, outputs, &table))?,
        }
    }
    let summary = summarize(outputs);
    let dyn_summary = (args.mode != RunMode::QuasiSteady).then(|| summarize_dynamic(&dyn_outputs, gear_names.len()));
    let wind = match (wind_speed_kt, wind_dir_deg) {
        (Some(s), Some(d)) => format!("wind {s} kt from {d} deg"),
        (Some(s), None) => format!("wind {s} kt, direction from the file"),
        (None, Some(d)) => format!("wind speed from the file, from {d} deg"),
        (None, None) => "wind from the file".into(),
    };
    if let Some(t) = plot.as_mut() {
        let lashed = if cfg.lashed { ", lashed" } else { "" };
        let title = format!("{label}; {wind}, friction {}, rotor {}{lashed}", cfg.friction, cfg.rotor.name());
        match (&comparison, &dyn_summary, &trace) {
            (Some(c), _, _) => super::dynamic_plot::draw_comparison(t, &qs_outputs, &dyn_outputs, c, &title)?,
            (None, Some(_), Some(tr)) => {
                let title = format!("{title}; touchdown at {sink_rate} m/s");
                super::dynamic_plot::draw_touchdown(t, tr, &title, gear_names)?
            }
            (None, Some(d), None) => super::dynamic_plot::draw_dynamic(t, &dyn_outputs, d, &title, gear_names)?,
            (None, None, _) => super::history_plot::draw(t, outputs, &summary, &title, gear_names)?,
        }
    }
    output::commit(out.into_iter().chain(plot).collect())?;
    let touchdown = trace.as_deref().map(|tr| Touchdown::of(tr, sink_rate));
    if args.json {
        let mut j = summary_json(&summary, with_limits);
        j["mode"] = serde_json::json!(args.mode.to_possible_value().expect("a named mode").get_name());
        if let (Some(p), Some(d)) = (&params, &dyn_summary) {
            j["dynamic"] = dynamic_json(d, gear_names, p);
        }
        if let Some(c) = &comparison {
            j["quasi_steady"] = summary_json(&summarize(&qs_outputs), with_limits);
            j["comparison"] = comparison_json(c);
        }
        if let Some(td) = &touchdown {
            j["touchdown"] = td.json(gear_names);
        }
        return outln!("{}", j);
    }
    outln!("{label}")?;
    outln!(
        "{}; friction {}, eta {:.4}, heading {} deg, rotor {}, {}; limit angles {}",
        wind,
        cfg.friction,
        cfg.friction_efficiency,
        args.condition.heading_deg,
        cfg.rotor.name(),
        super::thresholds::describe_tyres(&ac, &cfg),
        if with_limits { "on" } else { "off" }
    )?;
    if let Some(p) = &params {
        let start = if sink_rate > 0.0 { format!("touchdown at {sink_rate} m/s") } else { "at rest".into() };
        outln!("{:<22} dynamic (MODEL.md section 9), internal step {} s, start {start}", "mode", p.step_s)?;
    }
    if comparison.is_some() {
        outln!("quasi-steady mode (the verdict at each instant):")?;
        print_summary(&summarize(&qs_outputs), &qs_outputs, gear_names)?;
        outln!("dynamic mode (the motion that follows):")?;
    }
    print_summary(&summary, outputs, gear_names)?;
    if let Some(d) = &dyn_summary {
        print_dynamic(d, gear_names)?;
    }
    if let Some(c) = &comparison {
        print_comparison(c)?;
    }
    if let Some(td) = &touchdown {
        td.print(gear_names)?;
    }
    if cfg.lashed {
        // The lashings' least margin to their breaking loads over the run (securing.margin).
        let (m, t) = outputs
            .iter()
            .map(|o| (o.reported().securing_margin, o.time_s))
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

/// The options that set the deck edges, in `--deck-edges`' order.
fn deck_edge_options() -> impl Iterator<Item = &'static FieldOption> {
    OPTIONS.iter().filter(|o| o.name == "--deck-edges")
}

fn deck_edges_help() -> String {
    let edges: Vec<&str> = deck_edge_options().map(|o| variable(o.field).name).collect();
    format!(
        "The landing spot's distances to the flight deck's forward (hangar face), aft, port and starboard edges, m, each {}; a wheel past one is status 5 in the dynamic mode [FMU: {}; default 10,12,7,7, a frigate's]",
        named("--deck-edges").range_text(),
        edges.join(", ")
    )
}

/// The deck edges of `--deck-edges FWD,AFT,PORT,STBD` (m; a frigate's without it), refused with exit 2
/// naming the option unless four numbers each in the declared range (positive).
fn deck_edges(text: Option<&str>) -> Result<DeckEdges, ToolError> {
    let Some(text) = text else { return Ok(DeckEdges::FRIGATE) };
    let refuse = |why: String| ToolError::input(format!("option --deck-edges {text}: refused: {why}"));
    let values: Vec<f64> = text
        .split(',')
        .map(|x| x.trim().parse::<f64>().map_err(|_| refuse(format!("\"{}\" is not a number", x.trim()))))
        .collect::<Result<_, _>>()?;
    let options: Vec<&FieldOption> = deck_edge_options().collect();
    if values.len() != options.len() {
        return Err(refuse(format!("expected 4 distances FWD,AFT,PORT,STBD in metres, got {}", values.len())));
    }
    let mut e = DeckEdges::FRIGATE;
    for (o, v) in options.into_iter().zip(values) {
        let what = o.field.spec().what;
        o.check_as(&format!("option --deck-edges {text}: the {what} {}", show_value(v)), v)
            .map_err(ToolError::input)?;
        *e.get_mut(o.field).expect("a deck-edge field") = v;
    }
    Ok(e)
}

/// The dynamic parameters of `--step-size` and `--sink-rate` (`None` in quasi-steady mode), refused with
/// exit 2 naming the option outside their declared ranges or without a dynamic run. Without `--step-size`
/// the aircraft's default step ([`default_step_s`], the per-aircraft FMU's start value).
fn dynamic_params(args: &Args, ac: &helideck::models::helideck::Aircraft) -> Result<Option<DynamicParams>, ToolError> {
    if args.mode == RunMode::QuasiSteady {
        for (name, v) in [("--step-size", args.step_size), ("--sink-rate", args.sink_rate)] {
            if let Some(v) = v {
                return Err(ToolError::input(format!(
                    "option {name} {v}: applies to the dynamic mode only; add --mode dynamic (or --mode both)"
                )));
            }
        }
        return Ok(None);
    }
    let p = DynamicParams {
        step_s: args.step_size.unwrap_or_else(|| default_step_s(ac)),
        sink_rate_mps: args.sink_rate.unwrap_or(0.0),
    };
    for (name, v) in [("--step-size", p.step_s), ("--sink-rate", p.sink_rate_mps)] {
        check_option(name, v)?;
    }
    Ok(Some(p))
}

/// The comparison CSV of `--mode both`: per sample, the quasi-steady verdict and the dynamic motion.
fn write_comparison(w: &mut impl std::io::Write, qs: &[Record], dynamic: &[Record]) -> std::io::Result<()> {
    use super::timeseries::real_text;
    writeln!(
        w,
        "time,ship.roll,qs.slide.active,qs.liftoff.active,qs.slide.margin,qs.status,dyn.slide.active,\
         dyn.liftoff.active,dyn.slide.margin,dyn.status,dyn.slide.path,slide.distance,dyn.slide.speed"
    )?;
    let mut path = 0.0;
    for (k, (q, d)) in qs.iter().zip(dynamic).enumerate() {
        let (rq, rd) = (q.reported(), d.reported());
        let dy = d.result.dynamic.expect("a dynamic record");
        if rd.slide_active && k > 0 {
            let prev = dynamic[k - 1].result.dynamic.expect("a dynamic record");
            path += (dy.displacement_m.xy() - prev.displacement_m.xy()).norm();
        }
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{},{}",
            real_text(q.time_s),
            real_text(q.ship_roll_rad()),
            u8::from(rq.slide_active),
            u8::from(rq.liftoff_active),
            real_text(rq.slide_margin),
            rq.status as i32,
            u8::from(rd.slide_active),
            u8::from(rd.liftoff_active),
            real_text(rd.slide_margin),
            rd.status as i32,
            real_text(path),
            real_text(dy.slide_distance_m),
            real_text(dy.velocity_mps.xy().norm()),
        )?;
    }
    w.flush()
}

fn gear_name(gears: &[String], i: usize) -> String {
    gears.get(i).map_or_else(|| format!("#{}", i + 1), |g| format!("gear.{g}"))
}

fn print_dynamic(d: &DynamicSummary, gears: &[String]) -> Result<(), ToolError> {
    let largest = d
        .slide_events
        .iter()
        .max_by(|a, b| a.distance_m.total_cmp(&b.distance_m))
        .map_or(String::new(), |e| format!(", largest {:.4} m from {:.2} s", e.distance_m, e.start_s));
    outln!(
        "{:<22} {} (path of the c.g. over the deck {:.4} m in all{largest})",
        "gross slide events",
        d.slide_events.len(),
        d.total_slide_m
    )?;
    outln!("{:<22} {:.4} m/s", "largest slide speed", d.max_slide_speed_mps)?;
    outln!("{:<22} {:.4} m (from the start, last sample)", "final slide.distance", d.final_slide_distance_m)?;
    let partial: Vec<String> =
        d.partial_slip_s.iter().enumerate().map(|(i, t)| format!("{} {t:.1} s", gear_name(gears, i))).collect();
    outln!("{:<22} {}", "partial slip", partial.join(", "))?;
    let offs = match d.wheel_off.iter().max_by(|a, b| a.duration_s.total_cmp(&b.duration_s)) {
        None => "0".to_string(),
        Some(l) => {
            let shown: Vec<String> = d.wheel_off.iter().take(8).map(|e| format!("{:.2}", e.duration_s)).collect();
            let more = if d.wheel_off.len() > 8 { ", ..." } else { "" };
            format!(
                "{} (durations {}{more} s; longest {:.2} s from {:.2} s, {} first)",
                d.wheel_off.len(),
                shown.join(", "),
                l.duration_s,
                l.start_s,
                l.wheel.map_or("-".into(), |w| gear_name(gears, w))
            )
        }
    };
    outln!("{:<22} {offs}", "wheel-off events")?;
    outln!("{:<22} {}", "tipped over", d.tipped_over_s.map_or("no".into(), |t| format!("at {t:.2} s (status 4)")))?;
    outln!(
        "{:<22} {}",
        "off the deck",
        d.off_deck_s.map_or(format!("no (least deck.edgeMargin {:.3} m)", d.min_edge_margin_m), |t| format!(
            "at {t:.2} s (status 5: a wheel past a deck edge)"
        ))
    )
}

fn print_comparison(c: &Comparison) -> Result<(), ToolError> {
    outln!("comparison (same record, same inputs):")?;
    outln!(
        "{:<22} quasi-steady {}, {:.1} s; dynamic {}, {:.1} s, {:.4} m of path",
        "sliding",
        plural(c.qs_slide_events, "event"),
        c.qs_slide_time_s,
        plural(c.dynamic.slide_events.len(), "gross slide"),
        c.dyn_slide_time_s,
        c.dynamic.total_slide_m
    )?;
    outln!(
        "{:<22} {} of {} quasi-steady slide events overlap a dynamic slide; dynamic slides overlapping none: {}",
        "overlap",
        c.qs_events_with_dynamic_slide,
        c.qs_slide_events,
        c.dynamic_events_without_qs
    )?;
    outln!(
        "{:<22} quasi-steady {}, {:.1} s; dynamic {}",
        "wheel off",
        plural(c.qs_liftoff_events, "event"),
        c.qs_liftoff_time_s,
        plural(c.dynamic.wheel_off.len(), "event")
    )
}

/// The first second of a touchdown: peak gear loads against the static ones.
struct Touchdown {
    sink_rate_mps: f64,
    /// Per gear: peak normal load in the trace, N, and when (s after the start).
    peak_n: Vec<(f64, f64)>,
    /// Per gear: the static load of the first sample's inputs (quasi-steady), N.
    static_n: Vec<f64>,
    /// Peak of the summed normal loads, N, and the summed static loads.
    peak_total_n: f64,
    static_total_n: f64,
}

impl Touchdown {
    fn of(trace: &[Record], sink_rate_mps: f64) -> Touchdown {
        let t0 = trace.first().map_or(0.0, |o| o.time_s);
        let n = trace.first().map_or(0, |o| o.gear_forces().len());
        let static_n: Vec<f64> =
            trace.first().map_or(Vec::new(), |o| o.result.assessment.gear_forces().iter().map(|f| f.z).collect());
        let mut peak_n = vec![(0.0, 0.0); n];
        let mut peak_total_n: f64 = 0.0;
        for o in trace {
            let f = o.gear_forces();
            for (p, fi) in peak_n.iter_mut().zip(f) {
                if fi.z > p.0 {
                    *p = (fi.z, o.time_s - t0);
                }
            }
            peak_total_n = peak_total_n.max(f.iter().map(|x| x.z).sum());
        }
        let static_total_n = static_n.iter().sum();
        Touchdown { sink_rate_mps, peak_n, static_n, peak_total_n, static_total_n }
    }

    fn print(&self, gears: &[String]) -> Result<(), ToolError> {
        outln!(
            "touchdown at {} m/s, first {} s at {} s steps:",
            self.sink_rate_mps,
            TOUCHDOWN_SPAN_S,
            helideck::analysis::dynamic::TRACE_STEP_S
        )?;
        for (i, ((p, t), s)) in self.peak_n.iter().zip(&self.static_n).enumerate() {
            outln!(
                "  {:<20} peak {:.0} lbf at {:.3} s, {:.2} x its static {:.0} lbf",
                gear_name(gears, i),
                n_to_lbf(*p),
                t,
                p / s,
                n_to_lbf(*s)
            )?;
        }
        outln!(
            "  {:<20} peak {:.0} lbf, {:.2} x the static {:.0} lbf",
            "all gears",
            n_to_lbf(self.peak_total_n),
            self.peak_total_n / self.static_total_n,
            n_to_lbf(self.static_total_n)
        )
    }

    fn json(&self, gears: &[String]) -> serde_json::Value {
        let per: Vec<serde_json::Value> = self
            .peak_n
            .iter()
            .zip(&self.static_n)
            .enumerate()
            .map(|(i, ((p, t), s))| {
                serde_json::json!({"gear": gear_name(gears, i), "peak_n": p, "peak_time_s": t, "static_n": s})
            })
            .collect();
        serde_json::json!({
            "sink_rate_mps": self.sink_rate_mps,
            "span_s": TOUCHDOWN_SPAN_S,
            "trace_step_s": helideck::analysis::dynamic::TRACE_STEP_S,
            "gears": per,
            "peak_total_n": self.peak_total_n,
            "static_total_n": self.static_total_n,
        })
    }
}

fn dynamic_json(d: &DynamicSummary, gears: &[String], p: &DynamicParams) -> serde_json::Value {
    serde_json::json!({
        "step_size_s": p.step_s,
        "sink_rate_mps": p.sink_rate_mps,
        "slide_events": d.slide_events.iter().map(|e| serde_json::json!({
            "start_s": e.start_s, "end_s": e.end_s, "distance_m": e.distance_m, "max_speed_mps": e.max_speed_mps,
        })).collect::<Vec<_>>(),
        "total_slide_m": d.total_slide_m,
        "largest_slide_m": d.largest_slide_m,
        "max_slide_speed_mps": d.max_slide_speed_mps,
        "final_slide_distance_m": d.final_slide_distance_m,
        "partial_slip_s": d.partial_slip_s.iter().enumerate()
            .map(|(i, t)| (gear_name(gears, i), serde_json::json!(t))).collect::<serde_json::Map<_, _>>(),
        "wheel_off_events": d.wheel_off.iter().map(|e| serde_json::json!({
            "start_s": e.start_s, "duration_s": e.duration_s, "wheel": e.wheel.map(|w| gear_name(gears, w)),
        })).collect::<Vec<_>>(),
        "tipped_over_s": d.tipped_over_s,
        "off_deck_s": d.off_deck_s,
        "min_edge_margin_m": d.min_edge_margin_m,
        "max_wheel_load_n": d.max_wheel_load_n,
        "max_wheel_load_lbf": n_to_lbf(d.max_wheel_load_n),
        "max_wheel_load_gear": gear_name(gears, d.max_wheel_load_gear),
        "max_wheel_load_time_s": d.max_wheel_load_time_s,
    })
}

fn comparison_json(c: &Comparison) -> serde_json::Value {
    serde_json::json!({
        "qs_slide_events": c.qs_slide_events,
        "qs_slide_time_s": c.qs_slide_time_s,
        "qs_liftoff_events": c.qs_liftoff_events,
        "qs_liftoff_time_s": c.qs_liftoff_time_s,
        "dyn_slide_events": c.dynamic.slide_events.len(),
        "dyn_slide_time_s": c.dyn_slide_time_s,
        "dyn_total_slide_m": c.dynamic.total_slide_m,
        "dyn_wheel_off_events": c.dynamic.wheel_off.len(),
        "qs_events_with_dynamic_slide": c.qs_events_with_dynamic_slide,
        "dynamic_events_without_qs": c.dynamic_events_without_qs,
    })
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
        .flat_map(|o| o.gear_forces().iter().enumerate().map(|(i, f)| (f.z, i)))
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
