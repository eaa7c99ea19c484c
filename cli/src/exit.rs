//! How `agv` fails: a message on stderr and an exit code, 2 for bad input, 1 for a failure to run or write.

use agv_matrix::MatrixError;
use std::process::ExitCode;

/// A failed command.
#[derive(Debug)]
pub struct Failure {
    /// 2: the input was refused; 1: running or writing failed.
    pub code: u8,
    /// What to tell the user.
    pub message: String,
}

impl Failure {
    /// Bad input: exit code 2.
    pub fn input(message: impl Into<String>) -> Self {
        Failure { code: 2, message: message.into() }
    }

    /// A failure to run or write: exit code 1.
    pub fn run(message: impl Into<String>) -> Self {
        Failure { code: 1, message: message.into() }
    }

    /// Prints the message and gives the exit code.
    pub fn report(self) -> ExitCode {
        eprintln!("agv: error: {}", self.message);
        ExitCode::from(self.code)
    }
}

impl From<MatrixError> for Failure {
    fn from(e: MatrixError) -> Self {
        if e.is_input() {
            Failure::input(e.to_string())
        } else {
            Failure::run(e.to_string())
        }
    }
}
