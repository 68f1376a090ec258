//! Time-history CSV files: ship motion in (the FMU's input names, SI) and a run's outputs out. Every
//! column name, its kind (Real, Integer, Boolean) and its unit come from the aircraft's variable table
//! (`helideck::models::helideck::fmu::Table`, derived from modelDescription.xml: gear and lashing columns named after the
//! aircraft file's), mapped to the model through the FMU's own binding, so a run's CSV holds exactly what
//! that aircraft's FMU reports.
//!
//! Format: comma-separated, one header line of column names, one row per sample; lines starting with `#`
//! are skipped; column names may be quoted. `time` (s, increasing) is required. Reals are written in the
//! shortest form that reads back to the same bits.

use helideck::analysis::simulate::{Record, Sample};
use helideck::models::helideck::Field;
use helideck::models::helideck::fmu::binding;
use helideck::models::helideck::fmu::variables::{Causality, VARIABLES, Values, VarType, Variable};
use helideck::models::helideck::fmu::{Table, TableVariable};
use helideck::models::shipmotion::DeckMotion;
use std::io::Write;
use std::path::Path;

use super::ToolError;

/// Columns a motion file must have besides `time`.
pub const REQUIRED_FIELDS: [Field; 1] = [Field::ShipRoll];

/// The FMU's inputs, in modelDescription order: what a motion file may carry.
pub fn input_variables() -> impl Iterator<Item = &'static Variable> {
    VARIABLES.iter().filter(|v| v.causality == Causality::Input)
}

/// The aircraft FMU's outputs, in modelDescription order: the columns of a run after `time`.
pub fn output_variables(table: &Table) -> impl Iterator<Item = &TableVariable> {
    table.with_causality(Causality::Output)
}

/// A real in the shortest text that parses back to the same bits, without a negative zero.
pub fn real_text(v: f64) -> String {
    if v == 0.0 { "0".to_string() } else { format!("{v}") }
}

/// One variable's value as CSV text: Integer and Boolean as integers, Real exact.
fn cell(values: &Values, var: &TableVariable) -> String {
    match var.ty {
        VarType::Real => real_text(values.real[var.slot]),
        VarType::Integer => values.integer[var.slot].to_string(),
        VarType::Boolean => u8::from(values.boolean[var.slot]).to_string(),
        VarType::String => String::new(),
    }
}

fn csv_error(e: csv::Error) -> std::io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => std::io::Error::other(format!("{other:?}")),
    }
}

/// Writes a ship-motion record: `time` and the deck-motion inputs (ship.roll ... ship.accelZ), SI (angles
/// rad, rates rad/s, angular accelerations rad/s2, linear accelerations m/s2).
pub fn write_motion(w: &mut impl Write, motion: &[DeckMotion]) -> std::io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    let fields = Field::DECK_MOTION;
    let header: Vec<&str> = ["time"].into_iter().chain(fields.iter().map(|f| binding::variable(*f).name)).collect();
    out.write_record(&header).map_err(csv_error)?;
    let mut row = Vec::with_capacity(header.len());
    for m in motion {
        let d = m.deck_state();
        row.clear();
        row.push(real_text(m.time_s));
        row.extend(fields.iter().map(|f| real_text(d.get(*f).expect("a deck field"))));
        out.write_record(&row).map_err(csv_error)?;
    }
    out.flush()
}

/// A motion file read: the samples, the file line of each, and what the header held.
#[derive(Debug, Clone)]
pub struct MotionRecord {
    pub samples: Vec<Sample>,
    pub lines: Vec<usize>,
    /// FMU input columns present (besides `time`).
    pub inputs: Vec<String>,
    /// Columns present that are no FMU input (ignored).
    pub ignored: Vec<String>,
}

impl MotionRecord {
    pub fn has(&self, column: &str) -> bool {
        self.inputs.iter().any(|c| c == column)
    }
}

/// Reads a motion CSV: `time` and `ship.roll` required, every other FMU input optional (its start value
/// when absent); a missing column, a bad cell, a short row or a time that does not increase is refused
/// with the file name and line number.
pub fn read_motion(path: &Path) -> Result<MotionRecord, ToolError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ToolError::input(format!("{name}: {e}")))?;
    parse_motion(&name, &text)
}

/// [`read_motion`] on text already read; `name` is used in messages.
pub fn parse_motion(name: &str, text: &str) -> Result<MotionRecord, ToolError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut rows = reader.records();
    let line_of = |r: &csv::StringRecord| r.position().map_or(0, |p| p.line() as usize);
    let bad = |e: csv::Error| {
        let line = e.position().map_or(0, |p| p.line());
        ToolError::input(format!("{name}:{line}: {e}"))
    };
    let header = loop {
        match rows.next() {
            None => return Err(ToolError::input(format!("{name}: empty file (no header line)"))),
            Some(r) => {
                let r = r.map_err(bad)?;
                if !(r.len() == 1 && r[0].is_empty()) {
                    break r;
                }
            }
        }
    };
    let header_line = line_of(&header);
    let columns: Vec<String> = header.iter().map(|c| c.trim().to_string()).collect();
    for (i, c) in columns.iter().enumerate() {
        if columns[..i].contains(c) {
            return Err(ToolError::input(format!("{name}:{header_line}: column \"{c}\" appears twice")));
        }
    }
    let required = ["time"].into_iter().chain(REQUIRED_FIELDS.iter().map(|f| binding::variable(*f).name));
    for r in required {
        if !columns.iter().any(|c| c == r) {
            return Err(ToolError::input(format!(
                "{name}:{header_line}: missing column \"{r}\" (the header has: {})",
                columns.join(", ")
            )));
        }
    }
    // Each column: None for time, Some(variable) for an FMU input, ignored otherwise.
    let time_col = columns.iter().position(|c| c == "time").expect("checked above");
    let input_of: Vec<Option<&'static Variable>> =
        columns.iter().map(|c| input_variables().find(|v| v.name == c)).collect();
    let inputs: Vec<String> =
        columns.iter().zip(&input_of).filter(|(_, v)| v.is_some()).map(|(c, _)| c.clone()).collect();
    let ignored: Vec<String> = columns
        .iter()
        .enumerate()
        .filter(|(k, _)| *k != time_col && input_of[*k].is_none())
        .map(|(_, c)| c.clone())
        .collect();

    let mut samples = Vec::new();
    let mut line_numbers = Vec::new();
    for row in rows {
        let row = row.map_err(bad)?;
        let line = line_of(&row);
        if row.len() == 1 && row[0].is_empty() {
            continue;
        }
        if row.len() != columns.len() {
            return Err(ToolError::input(format!(
                "{name}:{line}: {} fields where the header has {} columns",
                row.len(),
                columns.len()
            )));
        }
        let mut values = Values::start();
        let mut time_s = 0.0;
        for (k, f) in row.iter().enumerate() {
            let f = f.trim_matches('"');
            if k != time_col && input_of[k].is_none() {
                continue;
            }
            let v: f64 = f.parse().map_err(|_| {
                ToolError::input(format!("{name}:{line}: column \"{}\": \"{f}\" is not a number", columns[k]))
            })?;
            if !v.is_finite() {
                return Err(ToolError::input(format!("{name}:{line}: column \"{}\": {f} is not finite", columns[k])));
            }
            match input_of[k] {
                Some(var) if var.ty == VarType::Real => values.real[var.slot] = v,
                Some(var) => {
                    return Err(ToolError::input(format!(
                        "{name}:{line}: column \"{}\" is a {} input; motion files carry Real inputs only",
                        var.name,
                        var.ty.name()
                    )));
                }
                None => time_s = v,
            }
        }
        if let Some(prev) = samples.last().map(|s: &Sample| s.time_s) {
            if time_s <= prev {
                return Err(ToolError::input(format!(
                    "{name}:{line}: time {time_s} does not increase (previous {prev})"
                )));
            }
        }
        samples.push(Sample { time_s, deck: binding::deck(&values) });
        line_numbers.push(line);
    }
    if samples.is_empty() {
        return Err(ToolError::input(format!("{name}: no data rows after the header")));
    }
    Ok(MotionRecord { samples, lines: line_numbers, inputs, ignored })
}

/// Column names of a run's CSV: `time`, every output of the aircraft's FMU, then every FMU input as held
/// over the step (rates and accelerations as derived when `ship.differentiateAngles` is on), in
/// modelDescription order.
pub fn output_columns(table: &Table) -> Vec<&str> {
    ["time"]
        .into_iter()
        .chain(output_variables(table).chain(table.with_causality(Causality::Input)).map(|v| v.name.as_str()))
        .collect()
}

/// The FMU's values after one step of a run (outputs, and the inputs the model used).
pub fn step_values(r: &Record, table: &Table) -> Values {
    let mut v = table.start_values();
    binding::write_deck(&mut v, &r.result.deck);
    binding::write_outputs(&mut v, &r.result, &table.layout);
    v
}

/// Writes a run: [`output_columns`], SI (N, rad, m; margins 1; booleans and integers as 0/1/2/3).
pub fn write_outputs(w: &mut impl Write, outputs: &[Record], table: &Table) -> std::io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record(output_columns(table)).map_err(csv_error)?;
    let vars: Vec<&TableVariable> = output_variables(table).chain(table.with_causality(Causality::Input)).collect();
    let mut row = Vec::with_capacity(vars.len() + 1);
    for r in outputs {
        let values = step_values(r, table);
        row.clear();
        row.push(real_text(r.time_s));
        row.extend(vars.iter().map(|v| cell(&values, v)));
        out.write_record(&row).map_err(csv_error)?;
    }
    out.flush()
}
