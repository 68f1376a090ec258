//! `helideck thresholds`: INTERFACE.md's command, in degrees, knots, g and pounds.

use clap::ValueEnum;
use helideck::analysis::thresholds::{ThresholdPoint, thresholds};
use helideck::models::helideck::{
    Aircraft, Code, Config, DeckState, RotorState, STANDARD_GRAVITY, Side, SlideCriterion, Tyre,
};
use nalgebra::Vector3;
use std::path::PathBuf;

use super::fields::{help, named};
use super::output::outln;
use super::units::{kt_to_mps, lbf_to_n, n_to_lbf};
use super::{ToolError, load_aircraft};

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SideArg {
    Starboard,
    Port,
    Both,
}

/// A value parser of a code enum by its names ([`Code::name`]): the command line's values are the names the
/// FMU's descriptions give the codes (`--rotor folded` is `rotor.state` = 3).
pub fn code_names<C: Code + Send + Sync>() -> impl clap::builder::TypedValueParser<Value = C> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(C::ALL.iter().map(|c| PossibleValue::new(c.name())))
        .map(|name| C::from_name(&name).expect("one of the possible values"))
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum TailWheelArg {
    Locked,
    Castoring,
}

/// One operating condition, as the command line states it (shared by the analysis subcommands).
#[derive(clap::Args, Debug, Clone)]
pub struct ConditionArgs {
    // The help of an option that sets a declared field states the field's range in the option's unit
    // (src/tools/fields.rs).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true,
          help = help("--friction", "Tyre-deck friction coefficient (0.7 dry, 0.5 worn, 0.3 wet, 0.15 oily)", ""))]
    pub friction: f64,
    #[arg(long, allow_hyphen_values = true,
          help = help("--friction-efficiency", "Friction-utilisation factor eta", "default: the aircraft file's"))]
    pub friction_efficiency: Option<f64>,
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true,
          help = help("--heading-deg", "Helicopter axis from the ship's axis, deg, + nose to port", ""))]
    pub heading_deg: f64,
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true,
          help = help("--lat-accel-g", "Deck lateral acceleration in g, + deck accelerating to port", ""))]
    pub lat_accel_g: f64,
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true,
          help = help("--vert-accel-g", "Deck vertical acceleration in g, + up, gravity excluded", ""))]
    pub vert_accel_g: f64,
    /// Rotor state [FMU: rotor.state].
    #[arg(long, value_parser = code_names::<RotorState>(), default_value = RotorState::Turning.name())]
    pub rotor: RotorState,
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true,
          help = help("--blade-azimuth-deg", "Stopped blade no. 1 from the nose, deg, + toward port", ""))]
    pub blade_azimuth_deg: f64,
    /// The aircraft's `locked` tyres (the SH-2F's tail wheel) locked in trail (carry side force) or castoring
    /// [default: locked]; refused for an aircraft with no locked tyre.
    #[arg(long, value_enum)]
    pub tail_wheel: Option<TailWheelArg>,
    /// Lash the helicopter down with the aircraft file's lashings (MODEL.md section 10).
    #[arg(long)]
    pub lashed: bool,
    /// Slide criterion (MODEL.md sections 5 and 10): lumped, the total in-plane load against eta mu N (the
    /// reference analysis's; schema 1's default), or tyres, each tyre within its own capacity and law (schema 2's
    /// default) [default: the aircraft file's `[friction] slide_criterion`] [FMU: slide.criterion].
    #[arg(long, value_parser = code_names::<SlideCriterion>())]
    pub slide_criterion: Option<SlideCriterion>,
    #[arg(long, allow_hyphen_values = true,
          help = help("--weight-lbf", "Gross weight, lbf, below the gear's stability limit", "default: the aircraft file's"))]
    pub weight_lbf: Option<f64>,
    /// Aircraft data file (TOML) [default: built-in SH-2F].
    #[arg(long, value_name = "FILE")]
    pub aircraft: Option<PathBuf>,
}

/// Whether the aircraft has a tyre the `--tail-wheel` option (the FMU's `tailWheel.locked`) acts on.
pub fn has_locked_tyre(ac: &Aircraft) -> bool {
    (0..ac.gear_count()).any(|i| ac.gear_tyre(i) == Tyre::Locked)
}

/// `nose castoring, right braked, left braked`: each contact point's tyre as the file gives it.
fn tyre_list(ac: &Aircraft) -> String {
    let list: Vec<String> =
        (0..ac.gear_count()).map(|i| format!("{} {}", ac.gear_name(i), ac.gear_tyre(i).name())).collect();
    list.join(", ")
}

/// What the aircraft's tyres do in this configuration, for the table headers: the SH-2F's `tail wheel
/// locked` (or `castoring`); for a schema-2 file each contact point's tyre, a `locked` one shown castoring
/// when `tailWheel.locked` is false.
pub fn describe_tyres(ac: &Aircraft, cfg: &Config) -> String {
    if ac.three_wheel().is_some() {
        return format!("tail wheel {}", if cfg.tail_wheel_locked { "locked" } else { "castoring" });
    }
    let list: Vec<String> = (0..ac.gear_count())
        .map(|i| {
            let state = match ac.gear_tyre(i) {
                Tyre::Locked if !cfg.tail_wheel_locked => "castoring (lock off)",
                t => t.name(),
            };
            format!("{} {state}", ac.gear_name(i))
        })
        .collect();
    format!("tyres {}", list.join(", "))
}

/// Refuses an option value outside the declared range of the field it sets, stated in the option's unit
/// (src/tools/fields.rs): exit 2, naming the option, the value and the range.
pub fn check_option(option: &str, value: f64) -> Result<(), ToolError> {
    named(option).check(value).map_err(ToolError::input)
}

impl ConditionArgs {
    /// The aircraft, configuration and (level, calm) deck state the options describe. Every option is
    /// checked against the range of the FMU variable it feeds; a weight at or above the gear's stability
    /// limit is refused and one past [`helideck::models::helideck::STABILITY_WARNING_FRACTION`] of it warned about.
    pub fn resolve(&self) -> Result<(helideck::models::helideck::Aircraft, Config, DeckState), ToolError> {
        check_option("--friction", self.friction)?;
        check_option("--heading-deg", self.heading_deg)?;
        check_option("--blade-azimuth-deg", self.blade_azimuth_deg)?;
        check_option("--lat-accel-g", self.lat_accel_g)?;
        check_option("--vert-accel-g", self.vert_accel_g)?;
        if let Some(eta) = self.friction_efficiency {
            check_option("--friction-efficiency", eta)?;
        }
        let mut ac = load_aircraft(self.aircraft.as_deref())?;
        if let Some(t) = self.tail_wheel {
            if !has_locked_tyre(&ac) {
                let value = t.to_possible_value().map_or(String::new(), |v| v.get_name().to_string());
                return Err(ToolError::input(format!(
                    "--tail-wheel {value}: the aircraft ({}) has no tyre marked locked ({}): there is no tail wheel to lock or free",
                    ac.name,
                    tyre_list(&ac)
                )));
            }
        }
        if let Some(w) = self.weight_lbf {
            check_option("--weight-lbf", w)?;
            let limit = ac.stability_limit();
            let limit_lbf = n_to_lbf(limit.weight_n);
            if lbf_to_n(w) >= limit.weight_n {
                return Err(ToolError::input(format!(
                    "--weight-lbf {w}: at or above the gear's static {} stability limit {limit_lbf:.0} lbf for this \
                     aircraft (W h reaches the gear's {} stiffness; no equilibrium exists)",
                    limit.axis.name(),
                    limit.axis.name()
                )));
            }
            ac = ac
                .with_mass_kg(lbf_to_n(w) / STANDARD_GRAVITY)
                .map_err(|e| ToolError::input(format!("--weight-lbf {w}: {e}")))?;
        }
        let limit = ac.stability_limit();
        let ratio = ac.weight_n / limit.weight_n;
        if ac.stability_warning().is_some() {
            super::output::warn(&format!(
                "{:.0} lbf is {:.0} % of the gear's static {} stability limit {:.0} lbf: rotations on the gear are \
                 amplified {:.1} times by the weight's overturning moment and the small-rotation model loses accuracy \
                 (helideck warns from {:.0} %)",
                n_to_lbf(ac.weight_n),
                100.0 * ratio,
                limit.axis.name(),
                n_to_lbf(limit.weight_n),
                1.0 / (1.0 - ratio),
                100.0 * helideck::models::helideck::STABILITY_WARNING_FRACTION
            ));
        }
        let cfg = Config {
            friction: self.friction,
            friction_efficiency: self.friction_efficiency.unwrap_or(ac.friction_efficiency),
            heading_rad: self.heading_deg.to_radians(),
            rotor: self.rotor,
            blade_azimuth_rad: self.blade_azimuth_deg.to_radians(),
            tail_wheel_locked: !matches!(self.tail_wheel, Some(TailWheelArg::Castoring)),
            spot_m: Vector3::zeros(),
            lashed: self.lashed,
            slide_criterion: self.slide_criterion,
        };
        if self.lashed && ac.lashings.is_empty() {
            return Err(ToolError::input(format!("--lashed: the aircraft file ({}) lists no [[lashing]]", ac.name)));
        }
        cfg.validate().map_err(|e| super::option_error(&e))?;
        let deck = DeckState {
            accel_deck_mps2: Vector3::new(
                0.0,
                self.lat_accel_g * STANDARD_GRAVITY,
                self.vert_accel_g * STANDARD_GRAVITY,
            ),
            ..Default::default()
        };
        Ok((ac, cfg, deck))
    }

    /// The condition's accelerations and weight in words (the table headers).
    pub fn describe_loads(&self, ac: &helideck::models::helideck::Aircraft) -> String {
        format!(
            "{:.0} lbf, lateral accel {} g, vertical accel {} g",
            n_to_lbf(ac.weight_n),
            self.lat_accel_g,
            self.vert_accel_g
        )
    }
}

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true,
          help = help("--wind-speed-kt", "Relative wind speed over the deck, kt", ""))]
    pub wind_speed_kt: f64,
    #[arg(long, default_value_t = 90.0, allow_hyphen_values = true,
          help = help("--wind-dir-deg", "Where the wind comes from, deg from the bow, + toward port (90 = port beam)", ""))]
    pub wind_dir_deg: f64,
    /// Which side: starboard (+ roll, starboard down), port (- roll), or both (smaller magnitude).
    #[arg(long, value_enum, default_value_t = SideArg::Starboard)]
    pub side: SideArg,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// One threshold as JSON: `<gear>_lbf` for each contact point by name (right_lbf, left_lbf, tail_lbf for
/// the SH-2F, INTERFACE.md), and when lashed `<lashing>_tension_lbf` and `securing_margin`.
fn json_point(ac: &Aircraft, p: &Option<ThresholdPoint>, slide: bool) -> serde_json::Value {
    match p {
        None => serde_json::Value::Null,
        Some(p) => {
            let mut v = serde_json::json!({
                "ship_roll_deg": p.ship_roll_rad.to_degrees(),
                "helo_roll_deg": p.helo_roll_rad.to_degrees(),
            });
            for (i, n) in p.wheels().iter().enumerate() {
                v[format!("{}_lbf", ac.gear_name(i))] = serde_json::json!(n_to_lbf(*n));
            }
            for (l, t) in ac.lashings.iter().zip(p.tensions()) {
                v[format!("{}_tension_lbf", l.name)] = serde_json::json!(n_to_lbf(*t));
            }
            if p.lashing_count > 0 {
                v["securing_margin"] = serde_json::json!(p.securing_margin);
            }
            if slide {
                v["beyond_liftoff"] = serde_json::Value::Bool(p.beyond_liftoff);
            }
            v
        }
    }
}

/// Wind options against the FMU's wind.speed and wind.direction ranges (shared with simulate and report).
pub fn check_wind(speed_kt: Option<f64>, dir_deg: Option<f64>) -> Result<(), ToolError> {
    if let Some(kt) = speed_kt {
        check_option("--wind-speed-kt", kt)?;
    }
    if let Some(d) = dir_deg {
        check_option("--wind-dir-deg", d)?;
    }
    Ok(())
}

/// Where the two slide criteria's rolls differ by more than this, deg, `thresholds` prints both (issue 19's
/// threshold: below it the difference is within the dynamic mode's own onset spread).
const OTHER_CRITERION_DEG: f64 = 0.5;

/// A threshold at 0.00 deg: the criterion is met on a level deck already.
fn at_level(p: &ThresholdPoint) -> bool {
    p.ship_roll_rad.to_degrees().abs() < 0.005
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    let (ac, cfg, mut deck) = args.condition.resolve()?;
    check_wind(Some(args.wind_speed_kt), Some(args.wind_dir_deg))?;
    deck.wind_speed_mps = kt_to_mps(args.wind_speed_kt);
    deck.wind_direction_rad = args.wind_dir_deg.to_radians();
    let side = match args.side {
        SideArg::Starboard => Side::Starboard,
        SideArg::Port => Side::Port,
        SideArg::Both => Side::Both,
    };
    let t = thresholds(&ac, &cfg, &deck, side);
    // the other slide criterion, shown where the two differ by more than OTHER_CRITERION_DEG
    let criterion = ac.slide_criterion_in(&cfg);
    let other = match criterion {
        SlideCriterion::Lumped => SlideCriterion::Tyres,
        SlideCriterion::Tyres => SlideCriterion::Lumped,
    };
    let other_slide = thresholds(&ac, &Config { slide_criterion: Some(other), ..cfg }, &deck, side).slide;
    let roll_of = |p: &Option<ThresholdPoint>| p.map(|p| p.ship_roll_rad.to_degrees());
    let differs = match (roll_of(&t.slide), roll_of(&other_slide)) {
        (Some(a), Some(b)) => (a - b).abs() > OTHER_CRITERION_DEG,
        (None, None) => false,
        _ => true,
    };
    let other_key = format!("slide_{}", other.name());
    if args.json {
        let mut v = serde_json::json!({
            "slide": json_point(&ac, &t.slide, true),
            "liftoff": json_point(&ac, &t.liftoff, false),
            "slide_criterion": criterion.name(),
        });
        if differs {
            v[&other_key] = json_point(&ac, &other_slide, true);
        }
        if cfg.lashed {
            v["securing"] = json_point(&ac, &t.securing, false);
        }
        return outln!("{v}");
    }
    outln!(
        "{}: {}; friction {}, eta {:.4}, wind {} kt from {} deg, heading {} deg, rotor {}, {}{}; {} side",
        super::envelope::short_name(&ac.name),
        args.condition.describe_loads(&ac),
        cfg.friction,
        cfg.friction_efficiency,
        args.wind_speed_kt,
        args.wind_dir_deg,
        args.condition.heading_deg,
        cfg.rotor.name(),
        describe_tyres(&ac, &cfg),
        if cfg.lashed { ", lashed" } else { "" },
        match args.side {
            SideArg::Starboard => "starboard-down (+ roll)",
            SideArg::Port => "port-down (- roll)",
            SideArg::Both => "either (smaller magnitude)",
        }
    )?;
    // one column per contact point by name, then (lashed) one per lashing and the securing margin
    // the event column: 9 wide, wider when the other criterion's row is shown
    let w = if differs { 9 + 6 + other.name().len() } else { 9 };
    let mut head = format!("{:<w$} {:>10} {:>10}", "event", "ship roll", "helo roll");
    let mut units = format!("{:<w$} {:>10} {:>10}", "", "deg", "deg");
    for name in ac.gear_names() {
        head.push_str(&format!(" {name:>10}"));
        units.push_str(&format!(" {:>10}", "lbf"));
    }
    if cfg.lashed {
        for name in ac.lashing_names() {
            head.push_str(&format!(" {name:>10}"));
            units.push_str(&format!(" {:>10}", "lbf"));
        }
        head.push_str(&format!(" {:>10}", "securing"));
        units.push_str(&format!(" {:>10}", "margin"));
    }
    outln!("{head}")?;
    outln!("{units}")?;
    let mut events = vec![
        ("slide", &t.slide, "already sliding on a level deck"),
        ("lift-off", &t.liftoff, "a wheel already off on a level deck"),
    ];
    let other_row = format!("slide ({})", other.name());
    if differs {
        events.insert(1, (other_row.as_str(), &other_slide, "already sliding on a level deck"));
    }
    if cfg.lashed {
        events.push(("securing", &t.securing, "a lashing already past its breaking load on a level deck"));
    }
    for (name, p, already) in events {
        match p {
            None => outln!("{name:<w$} {:>10}", "none within 60 deg")?,
            Some(p) => {
                let mut row =
                    format!("{name:<w$} {:>10.2} {:>10.2}", p.ship_roll_rad.to_degrees(), p.helo_roll_rad.to_degrees());
                for n in p.wheels().iter().chain(p.tensions()) {
                    row.push_str(&format!(" {:>10.0}", n_to_lbf(*n)));
                }
                if cfg.lashed {
                    row.push_str(&format!(" {:>10.3}", p.securing_margin));
                }
                outln!(
                    "{row}{}{}",
                    if p.beyond_liftoff { "  (beyond lift-off)" } else { "" },
                    if at_level(p) { format!("  ({already})") } else { String::new() }
                )?
            }
        }
    }
    if differs {
        outln!(
            "note: slide is judged by the {} criterion (--slide-criterion {}); the {} criterion differs by more than \
             {OTHER_CRITERION_DEG} deg (MODEL.md sections 5 and 10)",
            criterion.name(),
            criterion.name(),
            other.name()
        )?;
    }
    // One side read: say so when the other side is reached at a smaller roll.
    let other = match args.side {
        SideArg::Starboard => Some((Side::Port, "port", "port")),
        SideArg::Port => Some((Side::Starboard, "starboard", "starboard")),
        SideArg::Both => None,
    };
    if let Some((other_side, name, flag)) = other {
        let o = thresholds(&ac, &cfg, &deck, other_side);
        let mag = |p: &Option<ThresholdPoint>| p.map_or(f64::INFINITY, |p| p.ship_roll_rad.abs());
        let worse: Vec<String> = [("slide", &t.slide, &o.slide), ("lift-off", &t.liftoff, &o.liftoff)]
            .iter()
            // worse by more than MODEL.md's 0.01-deg tie (a symmetric condition reads the same both sides)
            .filter(|(_, this, that)| mag(that) < mag(this) - 0.01f64.to_radians())
            .map(|(what, _, that)| format!("{what} at {:+.2} deg", that.map_or(0.0, |p| p.ship_roll_rad.to_degrees())))
            .collect();
        if !worse.is_empty() {
            outln!("note: the {name}-down side is worse: {} (--side {flag} or --side both)", worse.join(", "))?;
        }
    }
    Ok(())
}
