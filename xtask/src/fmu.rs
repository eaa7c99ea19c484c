//! Packaging of the FMUs (filled in with the FMI layer).

/// Builds the FMUs into target/fmu/.
pub fn build() -> Result<(), String> {
    Ok(())
}
