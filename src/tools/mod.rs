//! The tools room: command line, packaging, plots. They call the model (or the FMU) and hold no physics.

pub mod calibrate;
pub mod default_run;
pub mod envelope;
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
pub mod thresholds;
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

/// Reads an aircraft data file, or the built-in SH-2F when `path` is `None`.
pub fn load_aircraft(path: Option<&std::path::Path>) -> Result<helideck::model::Aircraft, ToolError> {
    match path {
        None => Ok(helideck::model::Aircraft::sh2f()),
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| ToolError::input(format!("{}: {e}", p.display())))?;
            helideck::model::Aircraft::from_toml_str(&text)
                .map_err(|e| ToolError::input(format!("{}: {e}", p.display())))
        }
    }
}
