//! `helideck thresholds`: INTERFACE.md's command, in degrees, knots, g and pounds.

use clap::ValueEnum;
use helideck::analysis::thresholds::{ThresholdPoint, thresholds};
use helideck::model::{Config, DeckState, RotorState, STANDARD_GRAVITY, Side};
use nalgebra::Vector3;
use std::path::PathBuf;

use super::units::{kt_to_mps, lbf_to_n, n_to_lbf};
use super::{ToolError, load_aircraft};

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum RotorArg {
    Turning,
    Stopped,
    Folded,
}

impl From<RotorArg> for RotorState {
    fn from(r: RotorArg) -> RotorState {
        match r {
            RotorArg::Turning => RotorState::Turning,
            RotorArg::Stopped => RotorState::Stopped,
            RotorArg::Folded => RotorState::Folded,
        }
    }
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SideArg {
    Starboard,
    Port,
    Both,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum TailWheelArg {
    Locked,
    Castoring,
}

/// One operating condition, as the command line states it (shared by the analysis subcommands).
#[derive(clap::Args, Debug, Clone)]
pub struct ConditionArgs {
    /// Tyre-deck friction coefficient (0.7 dry, 0.5 worn, 0.3 wet, 0.15 oily).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub friction: f64,
    /// Friction-utilisation factor eta in (0, 1] [default: the aircraft file's].
    #[arg(long, allow_hyphen_values = true)]
    pub friction_efficiency: Option<f64>,
    /// Helicopter axis from the ship's axis, deg, + nose to port.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub heading_deg: f64,
    /// Deck lateral acceleration (ship.accelY) in g, + deck accelerating to port.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lat_accel_g: f64,
    /// Deck vertical acceleration (ship.accelZ) in g, + up, gravity excluded.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub vert_accel_g: f64,
    /// Rotor state.
    #[arg(long, value_enum, default_value_t = RotorArg::Turning)]
    pub rotor: RotorArg,
    /// Stopped blade no. 1 from the nose, deg, + toward port.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub blade_azimuth_deg: f64,
    /// Tail wheel locked (carries side force) or castoring.
    #[arg(long, value_enum, default_value_t = TailWheelArg::Locked)]
    pub tail_wheel: TailWheelArg,
    /// Gross weight, lbf [default: the aircraft file's].
    #[arg(long, allow_hyphen_values = true)]
    pub weight_lbf: Option<f64>,
    /// Aircraft data file (TOML) [default: built-in SH-2F].
    #[arg(long, value_name = "FILE")]
    pub aircraft: Option<PathBuf>,
}

impl ConditionArgs {
    /// The aircraft, configuration and (level, calm) deck state the options describe.
    pub fn resolve(&self) -> Result<(helideck::model::Aircraft, Config, DeckState), ToolError> {
        let mut ac = load_aircraft(self.aircraft.as_deref())?;
        if let Some(w) = self.weight_lbf {
            if !(w.is_finite() && w > 0.0) {
                return Err(ToolError::input(format!("--weight-lbf {w}: must be a positive weight")));
            }
            ac = ac
                .with_mass_kg(lbf_to_n(w) / STANDARD_GRAVITY)
                .map_err(|e| ToolError::input(format!("--weight-lbf {w}: {e}")))?;
        }
        let cfg = Config {
            friction: self.friction,
            friction_efficiency: self.friction_efficiency.unwrap_or(ac.friction_efficiency),
            heading_rad: self.heading_deg.to_radians(),
            rotor: self.rotor.into(),
            blade_azimuth_rad: self.blade_azimuth_deg.to_radians(),
            tail_wheel_locked: matches!(self.tail_wheel, TailWheelArg::Locked),
            spot_m: Vector3::zeros(),
        };
        cfg.validate().map_err(|e| ToolError::input(format!("option {}", option_of(&e.to_string()))))?;
        let deck = DeckState {
            accel_deck_mps2: Vector3::new(
                0.0,
                self.lat_accel_g * STANDARD_GRAVITY,
                self.vert_accel_g * STANDARD_GRAVITY,
            ),
            ..Default::default()
        };
        for (name, v) in [("--lat-accel-g", self.lat_accel_g), ("--vert-accel-g", self.vert_accel_g)] {
            if !v.is_finite() {
                return Err(ToolError::input(format!("{name} {v}: must be finite")));
            }
        }
        Ok((ac, cfg, deck))
    }
}

/// Renames an FMU variable in a validation message to the command-line option that sets it.
fn option_of(msg: &str) -> String {
    msg.replace("deck.frictionEfficiency", "--friction-efficiency")
        .replace("deck.friction", "--friction")
        .replace("aircraft.heading", "--heading-deg (in rad)")
        .replace("rotor.bladeAzimuth", "--blade-azimuth-deg (in rad)")
}

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Relative wind speed over the deck, kt.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub wind_speed_kt: f64,
    /// Where the wind comes from, deg from the bow, + toward port (90 = port beam).
    #[arg(long, default_value_t = 90.0, allow_hyphen_values = true)]
    pub wind_dir_deg: f64,
    /// Which side: starboard (+ roll, starboard down), port (- roll), or both (smaller magnitude).
    #[arg(long, value_enum, default_value_t = SideArg::Starboard)]
    pub side: SideArg,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn json_point(p: &Option<ThresholdPoint>, slide: bool) -> serde_json::Value {
    match p {
        None => serde_json::Value::Null,
        Some(p) => {
            let mut v = serde_json::json!({
                "ship_roll_deg": p.ship_roll_rad.to_degrees(),
                "helo_roll_deg": p.helo_roll_rad.to_degrees(),
                "right_lbf": n_to_lbf(p.wheel_normal_n[0]),
                "left_lbf": n_to_lbf(p.wheel_normal_n[1]),
                "tail_lbf": n_to_lbf(p.wheel_normal_n[2]),
            });
            if slide {
                v["beyond_liftoff"] = serde_json::Value::Bool(p.beyond_liftoff);
            }
            v
        }
    }
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    let (ac, cfg, mut deck) = args.condition.resolve()?;
    if !(args.wind_speed_kt.is_finite() && args.wind_speed_kt >= 0.0) {
        return Err(ToolError::input(format!("--wind-speed-kt {}: must be finite and >= 0", args.wind_speed_kt)));
    }
    if !args.wind_dir_deg.is_finite() {
        return Err(ToolError::input(format!("--wind-dir-deg {}: must be finite", args.wind_dir_deg)));
    }
    deck.wind_speed_mps = kt_to_mps(args.wind_speed_kt);
    deck.wind_direction_rad = args.wind_dir_deg.to_radians();
    let side = match args.side {
        SideArg::Starboard => Side::Starboard,
        SideArg::Port => Side::Port,
        SideArg::Both => Side::Both,
    };
    let t = thresholds(&ac, &cfg, &deck, side);
    if args.json {
        let v = serde_json::json!({ "slide": json_point(&t.slide, true), "liftoff": json_point(&t.liftoff, false) });
        println!("{v}");
        return Ok(());
    }
    println!(
        "{}: friction {}, eta {:.4}, wind {} kt from {} deg, heading {} deg, rotor {}, tail wheel {}",
        ac.name,
        cfg.friction,
        cfg.friction_efficiency,
        args.wind_speed_kt,
        args.wind_dir_deg,
        args.condition.heading_deg,
        cfg.rotor.name(),
        if cfg.tail_wheel_locked { "locked" } else { "castoring" }
    );
    println!("{:<9} {:>10} {:>10} {:>10} {:>10} {:>10}", "event", "ship roll", "helo roll", "right", "left", "tail");
    println!("{:<9} {:>10} {:>10} {:>10} {:>10} {:>10}", "", "deg", "deg", "lbf", "lbf", "lbf");
    for (name, p) in [("slide", &t.slide), ("lift-off", &t.liftoff)] {
        match p {
            None => println!("{name:<9} {:>10}", "none within 60 deg"),
            Some(p) => println!(
                "{name:<9} {:>10.2} {:>10.2} {:>10.0} {:>10.0} {:>10.0}{}",
                p.ship_roll_rad.to_degrees(),
                p.helo_roll_rad.to_degrees(),
                n_to_lbf(p.wheel_normal_n[0]),
                n_to_lbf(p.wheel_normal_n[1]),
                n_to_lbf(p.wheel_normal_n[2]),
                if p.beyond_liftoff { "  (beyond lift-off)" } else { "" }
            ),
        }
    }
    Ok(())
}
