//! The user's files: a file that cannot be read, or is not what it should be, is bad input (exit code 2),
//! named in the message.

use crate::exit::Failure;
use agv_sim::Scenario;
use std::path::Path;

/// The text of `file`.
pub fn read(file: &Path) -> Result<String, Failure> {
    std::fs::read_to_string(file).map_err(|e| Failure::input(format!("cannot read {}: {e}", file.display())))
}

/// `file`, opened for reading line by line.
pub fn open(file: &Path) -> Result<std::io::BufReader<std::fs::File>, Failure> {
    let f = std::fs::File::open(file).map_err(|e| Failure::input(format!("cannot read {}: {e}", file.display())))?;
    Ok(std::io::BufReader::new(f))
}

/// The scenario of `file`, or the paper's without one.
pub fn scenario(file: Option<&Path>) -> Result<Scenario, Failure> {
    let Some(file) = file else { return Ok(Scenario::default()) };
    Scenario::from_toml(&read(file)?).map_err(|e| Failure::input(format!("{}: {e}", file.display())))
}
