//! `helideck motion`: synthetic deck motion at the landing spot for a sea state, a ship and a heading
//! to the waves (MOTION.md), written as CSV with the FMU's input names in SI units.

use clap::ValueEnum;
use helideck::models::shipmotion::{
    MIN_COMPONENTS, MotionGenerator, Seaway, ShipModel, Spreading, Synthesis, predict, sea_state, significant_amplitude,
};
use std::io::{BufWriter, Write};
use std::path::PathBuf;

use super::ToolError;
use super::output::{self, Format, Target};
use super::timeseries::write_motion;
use super::units::{KN_PER_MPS, kt_to_mps};

/// Sampling interval of the record: the FMU's DefaultExperiment step (INTERFACE.md).
pub const STEP_S: f64 = 1.0 / 3.0;

/// Components of the superposition when not given: long-crested / with spreading (single-summation needs
/// more components to sample directions as well as frequencies).
pub const DEFAULT_COMPONENTS: (usize, usize) = (256, 1024);

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SpreadingArg {
    /// Long-crested: all waves from the one heading.
    None,
    /// cos^2 spreading over +-90 deg about the heading.
    Cos2,
}

#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// Sea state (2-8; NATO open-ocean table, Bales 1983): most probable Hs and Tp.
    #[arg(long)]
    pub sea_state: Option<u32>,
    /// Record length, s (sampled every 1/3 s).
    #[arg(long, required_unless_present = "print_ship", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Wave heading relative to the bow, deg: 180 head seas, 90 beam seas from port, 0 following.
    #[arg(long, default_value_t = 90.0, allow_hyphen_values = true)]
    pub heading_to_waves: f64,
    /// Random seed: the same seed gives the same file.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output CSV [default: standard output].
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Significant wave height, m (overrides the sea state's).
    #[arg(long, allow_hyphen_values = true)]
    pub hs: Option<f64>,
    /// Spectral peak period, s (overrides the sea state's).
    #[arg(long, allow_hyphen_values = true)]
    pub tp: Option<f64>,
    /// Ship speed, kt [default: the ship data's, 15 kt].
    #[arg(long, allow_hyphen_values = true)]
    pub speed_kt: Option<f64>,
    /// Directional spreading.
    #[arg(long, value_enum, default_value_t = SpreadingArg::None)]
    pub spreading: SpreadingArg,
    /// Wave components in the superposition (>= 200) [default: 256 long-crested, 1024 with spreading].
    #[arg(long)]
    pub components: Option<usize>,
    /// Ship-motion data file (TOML, as --print-ship writes) [default: built-in frigate].
    #[arg(long, value_name = "FILE")]
    pub ship: Option<PathBuf>,
    /// Print the built-in ship data file (TOML, every value with its origin) and exit.
    #[arg(long)]
    pub print_ship: bool,
}

/// Everything `Args` resolves to.
pub struct Resolved {
    pub ship: ShipModel,
    pub sea: Seaway,
    pub synthesis: Synthesis,
    pub duration_s: f64,
    /// How the sea was stated, for the summary.
    pub sea_label: String,
}

fn positive(name: &str, v: f64) -> Result<f64, ToolError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ToolError::input(format!("{name} {v}: must be a finite number > 0")))
    }
}

/// Reads a ship file, naming the file and field on failure.
pub fn load_ship(path: Option<&std::path::Path>) -> Result<ShipModel, ToolError> {
    match path {
        None => Ok(ShipModel::frigate()),
        Some(p) => {
            let text =
                std::fs::read_to_string(p).map_err(|e| ToolError::input(format!("--ship {}: {e}", p.display())))?;
            ShipModel::from_toml_str(&text).map_err(|e| ToolError::input(format!("--ship {}: {e}", p.display())))
        }
    }
}

impl Args {
    pub fn resolve(&self) -> Result<Resolved, ToolError> {
        let mut ship = load_ship(self.ship.as_deref())?;
        let (mut hs, mut tp, mut label) = match self.sea_state {
            Some(n) => {
                let (hs, tp) = sea_state(n).ok_or_else(|| {
                    ToolError::input(format!(
                        "--sea-state {n}: sea states 2 to 8 are tabulated (NATO open-ocean table, Bales 1983)"
                    ))
                })?;
                (Some(hs), Some(tp), format!("sea state {n}"))
            }
            None => (None, None, "given sea".to_string()),
        };
        if let Some(h) = self.hs {
            hs = Some(positive("--hs", h)?);
            label += ", --hs";
        }
        if let Some(t) = self.tp {
            tp = Some(positive("--tp", t)?);
            label += ", --tp";
        }
        let (hs, tp) = match (hs, tp) {
            (Some(h), Some(t)) => (h, t),
            (None, _) => return Err(ToolError::input("--sea-state or --hs is needed (with --tp when no --sea-state)")),
            (_, None) => return Err(ToolError::input("--tp is needed with --hs when no --sea-state is given")),
        };
        let duration_s = positive("--duration", self.duration.unwrap_or(0.0))?;
        if duration_s > 30.0 * 86400.0 {
            return Err(ToolError::input(format!("--duration {duration_s}: at most 30 days (2,592,000 s)")));
        }
        if !self.heading_to_waves.is_finite() {
            return Err(ToolError::input(format!("--heading-to-waves {}: must be finite", self.heading_to_waves)));
        }
        if let Some(kt) = self.speed_kt {
            if !(kt.is_finite() && (0.0..=60.0).contains(&kt)) {
                return Err(ToolError::input(format!("--speed-kt {kt}: must be between 0 and 60 kt")));
            }
            ship.hull.speed.value = kt_to_mps(kt);
            ship.hull.speed.origin = format!("--speed-kt {kt}");
        }
        let spreading = match self.spreading {
            SpreadingArg::None => Spreading::LongCrested,
            SpreadingArg::Cos2 => Spreading::Cos2,
        };
        let components = self.components.unwrap_or(match spreading {
            Spreading::LongCrested => DEFAULT_COMPONENTS.0,
            Spreading::Cos2 => DEFAULT_COMPONENTS.1,
        });
        if !(MIN_COMPONENTS..=100_000).contains(&components) {
            return Err(ToolError::input(format!(
                "--components {components}: must be between {MIN_COMPONENTS} and 100000"
            )));
        }
        let sea = Seaway { hs_m: hs, tp_s: tp, heading_rad: self.heading_to_waves.to_radians(), spreading };
        Ok(Resolved { ship, sea, synthesis: Synthesis { components, seed: self.seed }, duration_s, sea_label: label })
    }
}

fn heading_words(beta_deg: f64) -> &'static str {
    let b = beta_deg.rem_euclid(360.0);
    match b {
        b if !(22.5..337.5).contains(&b) => "following seas",
        b if b < 67.5 => "stern quartering from port",
        b if b < 112.5 => "beam seas from port",
        b if b < 157.5 => "bow quartering from port",
        b if b < 202.5 => "head seas",
        b if b < 247.5 => "bow quartering from starboard",
        b if b < 292.5 => "beam seas from starboard",
        _ => "stern quartering from starboard",
    }
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    if args.print_ship {
        return output::print(helideck::models::shipmotion::FRIGATE_TOML);
    }
    let r = args.resolve()?;
    // The output checked and staged before any work; renamed into place once written.
    let mut target = args.out.as_deref().map(|p| Target::new("--out", p, Format::Text)).transpose()?;
    let generator = MotionGenerator::new(&r.ship, &r.sea, &r.synthesis).map_err(|e| ToolError::input(e.to_string()))?;
    let record = generator.series(r.duration_s, STEP_S);

    let to_file = target.is_some();
    match target.as_mut() {
        Some(t) => {
            t.write_with(|w| write_motion(w, &record))?;
        }
        None => {
            let stdout = std::io::stdout();
            let mut w = BufWriter::new(stdout.lock());
            write_motion(&mut w, &record).and_then(|_| w.flush()).map_err(output::stdout_error)?;
        }
    }
    output::commit(target.into_iter().collect())?;

    // The summary goes to standard output when the CSV went to a file, else to standard error.
    let p = predict(&r.ship, &r.sea);
    let roll = significant_amplitude(record.iter().map(|m| m.roll_rad));
    let pitch = significant_amplitude(record.iter().map(|m| m.pitch_rad));
    let heave = significant_amplitude(record.iter().map(|m| m.heave_m));
    let max_roll = record.iter().map(|m| m.roll_rad.abs()).fold(0.0, f64::max);
    let max_ay = record.iter().map(|m| m.accel_spot_mps2.y.abs()).fold(0.0, f64::max);
    let max_az = record.iter().map(|m| m.accel_spot_mps2.z.abs()).fold(0.0, f64::max);
    let g = helideck::models::helideck::STANDARD_GRAVITY;
    let mut text = String::new();
    text += &format!(
        "{}: Hs {} m, Tp {} s (Bretschneider), waves at {} deg ({}), {}; {} at {:.1} kt; {} components, seed {}\n",
        r.sea_label,
        r.sea.hs_m,
        r.sea.tp_s,
        args.heading_to_waves,
        heading_words(args.heading_to_waves),
        if r.sea.spreading == Spreading::Cos2 { "cos^2 spreading" } else { "long-crested" },
        r.ship.name,
        r.ship.hull.speed.value * KN_PER_MPS,
        r.synthesis.components,
        r.synthesis.seed
    );
    text += &format!(
        "{} samples, {:.1} s at 3 Hz{}\n",
        record.len(),
        record.last().map_or(0.0, |m| m.time_s),
        args.out.as_ref().map_or(String::new(), |p| format!(", written to {}", p.display()))
    );
    text += "significant amplitude (2 std)   record   spectral 2 sqrt(m0)\n";
    text += &format!("  roll, deg                   {:>8.2}   {:>8.2}\n", roll.to_degrees(), p.roll_rad.to_degrees());
    text += &format!("  pitch, deg                  {:>8.2}   {:>8.2}\n", pitch.to_degrees(), p.pitch_rad.to_degrees());
    text += &format!("  heave (motion centre), m    {:>8.2}   {:>8.2}\n", heave, p.heave_m);
    text += &format!(
        "largest |roll| {:.2} deg; at the spot largest |accelY| {:.3} g, |accelZ| {:.3} g\n",
        max_roll.to_degrees(),
        max_ay / g,
        max_az / g
    );
    if r.duration_s < 1800.0 {
        text += "(a record shorter than 30 min scatters about the spectral values)\n";
    }
    if to_file {
        output::print(&text)
    } else {
        let _ = std::io::stderr().write_all(text.as_bytes());
        Ok(())
    }
}
