//! `helideck`: the command line (tools room). Degrees, knots and pounds live here, at the edge; the
//! model and the FMU work in SI.

mod tools;

use clap::{Parser, Subcommand};
use std::io::Write as _;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "helideck", version, about = "When a helicopter on a moving ship deck will slide or tip")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Ship roll at which the helicopter starts to slide and a wheel lifts, for one condition.
    Thresholds(tools::thresholds::Args),
    /// Re-fit the calibrated parameters to the reference tables and write the calibration record.
    Calibrate(tools::calibrate::Args),
    /// Allowable ship roll over relative wind direction and speed: polar chart (PNG) and CSV.
    Envelope(tools::envelope::Args),
    /// Allowable ship roll against wind speed for several aircraft, free and lashed: chart (PNG) and CSV.
    Compare(tools::compare::Args),
    /// Figures of the thresholds versus friction, wind, heading and deck accelerations, and report.md.
    Report(tools::report::Args),
    /// Print the estimated stopped- and folded-rotor tables of a shipped data file, as TOML.
    EstimateTables {
        /// Shipped data file whose tables to print (src/models/helideck/data/NAME.toml).
        #[arg(long, default_value = "sh2f",
              value_parser = clap::builder::PossibleValuesParser::new(helideck::analysis::estimates::AIRCRAFT_NAMES))]
        aircraft: String,
    },
    /// Write the FMU, target/fmu/helideck.fmu (FMI 2.0 Co-Simulation).
    Package(tools::package::Args),
    /// Synthetic deck motion at the landing spot for a sea state, ship and heading to the waves (CSV).
    Motion(tools::motion::Args),
    /// Run a ship-motion time history through the model: outputs CSV, PNG and a summary.
    Simulate(tools::simulate::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Thresholds(a)) => tools::thresholds::run(&a),
        Some(Command::Calibrate(a)) => tools::calibrate::run(&a),
        Some(Command::Envelope(a)) => tools::envelope::run(&a),
        Some(Command::Report(a)) => tools::report::run(&a),
        Some(Command::Compare(a)) => tools::compare::run(&a),
        Some(Command::EstimateTables { aircraft }) => tools::output::print(
            &helideck::analysis::estimates::tables_toml(&aircraft).expect("the parser admits shipped names only"),
        ),
        Some(Command::Motion(a)) => tools::motion::run(&a),
        Some(Command::Simulate(a)) => tools::simulate::run(&a),
        Some(Command::Package(a)) => tools::package::run(&a),
        // The main job: package the FMU and run the default scenario through its C ABI.
        None => tools::default_run::run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // An empty message: already explained (standard output closed). Standard error may be closed too.
            if !e.message.is_empty() {
                let _ = writeln!(std::io::stderr(), "helideck: {e}");
            }
            ExitCode::from(e.code)
        }
    }
}
