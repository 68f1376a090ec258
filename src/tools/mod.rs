//! The tools room: command line, packaging, plots. They call the model (or the FMU) and hold no physics.

pub mod calibrate;
pub mod compare;
pub mod default_run;
pub mod dynamic_plot;
pub mod envelope;
pub mod fields;
pub mod fmi3_docs;
pub mod fmu;
pub mod fmu_docs;
pub mod history_plot;
pub mod linechart;
pub mod motion;
pub mod output;
pub mod package;
pub mod png;
pub mod polar;
pub mod report;
pub mod simulate;
pub mod ssp;
pub mod thresholds;
pub mod time_panels;
pub mod timeseries;
pub mod units;

use std::fmt;

/// A tool's failure: a message naming the file, line or option, and the process exit code.
#[derive(Debug)]
pub struct ToolError {
    pub message: String,
    pub code: u8,
}

impl ToolError {
    pub fn new(message: impl Into<String>) -> ToolError {
        ToolError { message: message.into(), code: 1 }
    }

    /// A failure already explained (standard output closed by its reader): no message, exit code 1.
    pub fn quiet() -> ToolError {
        ToolError { message: String::new(), code: 1 }
    }

    /// Bad input from the user (option, file, line): exit code 2.
    pub fn input(message: impl Into<String>) -> ToolError {
        ToolError { message: message.into(), code: 2 }
    }
}

impl fmt::Display for ToolError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl From<std::io::Error> for ToolError {
    fn from(e: std::io::Error) -> ToolError {
        ToolError::new(e.to_string())
    }
}

/// The text of an aircraft data file, or of the shipped data for a shipped name (`sh2f`, `sh60b`, `nh90`)
/// that is not a file; a file that cannot be read, or is not UTF-8, is refused (exit 2) naming it.
fn aircraft_text(p: &std::path::Path) -> Result<std::borrow::Cow<'static, str>, ToolError> {
    if !p.exists() {
        if let Some((_, text)) = helideck::models::helideck::SHIPPED.iter().find(|(n, _)| p.as_os_str() == *n) {
            return Ok(std::borrow::Cow::Borrowed(text));
        }
    }
    let bytes = std::fs::read(p).map_err(|e| ToolError::input(format!("{}: {e}", p.display())))?;
    let text =
        String::from_utf8(bytes).map_err(|e| ToolError::input(format!("{}: not UTF-8 text: {e}", p.display())))?;
    Ok(std::borrow::Cow::Owned(text))
}

/// Reads an aircraft data file, or the built-in SH-2F when `path` is `None`; a shipped name (`sh2f`, `sh60b`,
/// `nh90`) that is not a file reads the shipped data.
pub fn load_aircraft(path: Option<&std::path::Path>) -> Result<helideck::models::helideck::Aircraft, ToolError> {
    match path {
        None => Ok(helideck::models::helideck::Aircraft::sh2f()),
        Some(p) => helideck::models::helideck::Aircraft::from_toml_str(&aircraft_text(p)?)
            .map_err(|e| ToolError::input(format!("{}: {e}", p.display()))),
    }
}

/// The variable table of the FMU for an aircraft data file (or shipped name, as [`load_aircraft`]), or the
/// built-in SH-2F's when `path` is `None` (the columns of `helideck simulate --out`).
pub fn aircraft_table(path: Option<&std::path::Path>) -> Result<helideck::models::helideck::fmu::Table, ToolError> {
    match path {
        None => Ok(helideck::models::helideck::fmu::Table::sh2f()),
        Some(p) => {
            let text = aircraft_text(p)?;
            let ac = helideck::models::helideck::Aircraft::from_toml_str(&text)
                .map_err(|e| ToolError::input(format!("{}: {e}", p.display())))?;
            Ok(helideck::models::helideck::fmu::Table::new(&ac, text.as_bytes()))
        }
    }
}

/// A model refusal in the command line's words: the option that set the quantity and its value in the
/// option's unit (degrees, knots, g, pounds; [`fields::OPTIONS`]); a quantity no option sets is named by its
/// FMU variable, as a motion file's column is.
pub fn option_error(e: &helideck::models::helideck::InputError) -> ToolError {
    let (name, value) = match fields::of_field(e.field) {
        Some(o) => (o.name, o.show(e.value)),
        None => (helideck::models::helideck::fmu::binding::variable(e.field).name, e.value.to_string()),
    };
    let what = e.field.spec().what;
    ToolError::input(format!("option {name} {value}: refused, expected {} ({what})", e.expected()))
}
