//! Time-history CSV files: ship motion in (the FMU's input names, SI) and a run's outputs out.
//!
//! Format: comma-separated, one header line of column names, one row per sample; blank lines and lines
//! starting with `#` are skipped; column names may be quoted. `time` (s, increasing) is required.

use helideck::analysis::motion::DeckMotion;
use helideck::analysis::simulate::{OUTPUT_NAMES, Sample, StepOutput};
use helideck::model::DeckState;
use std::io::Write;
use std::path::Path;

use super::ToolError;

/// Ship-motion columns `helideck motion` writes, in order (INTERFACE.md inputs, SI).
pub const MOTION_COLUMNS: [&str; 9] = [
    "ship.roll",
    "ship.pitch",
    "ship.rollRate",
    "ship.pitchRate",
    "ship.rollAccel",
    "ship.pitchAccel",
    "ship.accelX",
    "ship.accelY",
    "ship.accelZ",
];

/// Further FMU inputs a motion file may carry (0 when absent).
pub const OPTIONAL_INPUT_COLUMNS: [&str; 3] = ["wind.speed", "wind.direction", "rotor.thrust"];

/// Columns a motion file must have.
pub const REQUIRED_COLUMNS: [&str; 2] = ["time", "ship.roll"];

/// Fixed-point text of a value with `decimals`, without a negative zero.
fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].bytes().all(|b| b == b'0' || b == b'.') { s[1..].to_string() } else { s }
}

/// Writes a ship-motion record: `time` and [`MOTION_COLUMNS`], SI (angles rad, rates rad/s, angular
/// accelerations rad/s2, linear accelerations m/s2), 9 decimals.
pub fn write_motion(w: &mut impl Write, motion: &[DeckMotion]) -> std::io::Result<()> {
    writeln!(w, "time,{}", MOTION_COLUMNS.join(","))?;
    for m in motion {
        let d = m.deck_state();
        let v = [
            d.roll_rad,
            d.pitch_rad,
            d.roll_rate_radps,
            d.pitch_rate_radps,
            d.roll_accel_radps2,
            d.pitch_accel_radps2,
            d.accel_deck_mps2.x,
            d.accel_deck_mps2.y,
            d.accel_deck_mps2.z,
        ];
        write!(w, "{}", fixed(m.time_s, 6))?;
        for x in v {
            write!(w, ",{}", fixed(x, 9))?;
        }
        writeln!(w)?;
    }
    Ok(())
}

/// A motion file read: the samples, the file line of each, and what the header held.
#[derive(Debug, Clone)]
pub struct MotionRecord {
    pub samples: Vec<Sample>,
    pub lines: Vec<usize>,
    /// Recognised input columns present (besides `time`).
    pub inputs: Vec<String>,
    /// Columns present that are no FMU input (ignored).
    pub ignored: Vec<String>,
}

impl MotionRecord {
    pub fn has(&self, column: &str) -> bool {
        self.inputs.iter().any(|c| c == column)
    }
}

/// Reads a motion CSV: `time` and `ship.roll` required, the other [`MOTION_COLUMNS`] and
/// [`OPTIONAL_INPUT_COLUMNS`] default to 0; a missing column, a bad cell, a short row or a time that
/// does not increase is refused with the file name and line number.
pub fn read_motion(path: &Path) -> Result<MotionRecord, ToolError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ToolError::input(format!("{name}: {e}")))?;
    parse_motion(&name, &text)
}

/// [`read_motion`] on text already read; `name` is used in messages.
pub fn parse_motion(name: &str, text: &str) -> Result<MotionRecord, ToolError> {
    let mut lines =
        text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) =
        lines.next().ok_or_else(|| ToolError::input(format!("{name}: empty file (no header line)")))?;
    let columns: Vec<String> = header.split(',').map(|c| c.trim().trim_matches('"').trim().to_string()).collect();
    for (i, c) in columns.iter().enumerate() {
        if columns[..i].contains(c) {
            return Err(ToolError::input(format!("{name}:{header_line}: column \"{c}\" appears twice")));
        }
    }
    for required in REQUIRED_COLUMNS {
        if !columns.iter().any(|c| c == required) {
            return Err(ToolError::input(format!(
                "{name}:{header_line}: missing column \"{required}\" (the header has: {})",
                columns.join(", ")
            )));
        }
    }
    let known = |c: &str| c == "time" || MOTION_COLUMNS.contains(&c) || OPTIONAL_INPUT_COLUMNS.contains(&c);
    let inputs: Vec<String> = columns.iter().filter(|c| c.as_str() != "time" && known(c)).cloned().collect();
    let ignored: Vec<String> = columns.iter().filter(|c| !known(c)).cloned().collect();
    let index = |c: &str| columns.iter().position(|x| x == c);
    let slots: Vec<Option<usize>> =
        ["time"].iter().chain(MOTION_COLUMNS.iter()).chain(OPTIONAL_INPUT_COLUMNS.iter()).map(|c| index(c)).collect();

    let mut samples = Vec::new();
    let mut line_numbers = Vec::new();
    let mut cells = vec![0.0; columns.len()];
    for (line, row) in lines {
        let fields: Vec<&str> = row.split(',').collect();
        if fields.len() != columns.len() {
            return Err(ToolError::input(format!(
                "{name}:{line}: {} fields where the header has {} columns",
                fields.len(),
                columns.len()
            )));
        }
        for (k, f) in fields.iter().enumerate() {
            let f = f.trim().trim_matches('"');
            let v: f64 = f.parse().map_err(|_| {
                ToolError::input(format!("{name}:{line}: column \"{}\": \"{f}\" is not a number", columns[k]))
            })?;
            if !v.is_finite() {
                return Err(ToolError::input(format!("{name}:{line}: column \"{}\": {f} is not finite", columns[k])));
            }
            cells[k] = v;
        }
        let get = |slot: usize| slots[slot].map_or(0.0, |k| cells[k]);
        let time_s = get(0);
        if let Some(prev) = samples.last().map(|s: &Sample| s.time_s) {
            if time_s <= prev {
                return Err(ToolError::input(format!(
                    "{name}:{line}: time {time_s} does not increase (previous {prev})"
                )));
            }
        }
        let deck = DeckState {
            roll_rad: get(1),
            pitch_rad: get(2),
            roll_rate_radps: get(3),
            pitch_rate_radps: get(4),
            roll_accel_radps2: get(5),
            pitch_accel_radps2: get(6),
            accel_deck_mps2: nalgebra::Vector3::new(get(7), get(8), get(9)),
            wind_speed_mps: get(10),
            wind_direction_rad: get(11),
            rotor_thrust_n: get(12),
        };
        samples.push(Sample { time_s, deck });
        line_numbers.push(line);
    }
    if samples.is_empty() {
        return Err(ToolError::input(format!("{name}: no data rows after the header")));
    }
    Ok(MotionRecord { samples, lines: line_numbers, inputs, ignored })
}

/// Column names of a run's CSV: `time`, every FMU output ([`OUTPUT_NAMES`]), and the input `ship.roll`.
pub fn output_columns() -> Vec<&'static str> {
    let mut v = vec!["time"];
    v.extend(OUTPUT_NAMES);
    v.push("ship.roll");
    v
}

/// Writes a run: [`output_columns`], time exact (shortest round-trip), SI (N, rad, m; margins 1; booleans and integers as 0/1/2/3).
pub fn write_outputs(w: &mut impl Write, outputs: &[StepOutput]) -> std::io::Result<()> {
    writeln!(w, "{}", output_columns().join(","))?;
    let integral =
        |name: &str| name.ends_with(".active") || name == "liftoff.wheel" || name == "limit.valid" || name == "status";
    for o in outputs {
        // time: shortest round-trip text (1e-300 and 0 stay apart)
        write!(w, "{}", o.time_s)?;
        for (name, v) in OUTPUT_NAMES.iter().zip(o.values()) {
            if integral(name) {
                write!(w, ",{}", v as i64)?;
            } else {
                write!(w, ",{}", fixed(v, 9))?;
            }
        }
        writeln!(w, ",{}", fixed(o.ship_roll_rad, 9))?;
    }
    Ok(())
}
