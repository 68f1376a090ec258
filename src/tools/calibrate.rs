//! `helideck calibrate`: re-fit and write the calibration record.

use super::ToolError;

#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_args: &Args) -> Result<(), ToolError> {
    Err(ToolError::new("calibrate: not written yet"))
}
