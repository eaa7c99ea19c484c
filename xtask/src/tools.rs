//! The external FMI tools of the test suite: the FMU Compliance Checker and OMSimulator, built from the pinned
//! sources in `../shared/tools` (beside the clone) into a cache outside it, once per machine.

use crate::{root, run};
use std::path::PathBuf;
use std::process::Command;

/// Where the builds are kept: $AGV_TOOLS_CACHE, else ~/.cache/agv-tools.
pub fn cache() -> PathBuf {
    std::env::var_os("AGV_TOOLS_CACHE").map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(std::env::var_os("HOME").unwrap_or_else(|| "/tmp".into())).join(".cache/agv-tools")
    })
}

/// The workplace's shared folder, where a clone made elsewhere (a `mktemp -d` one) still finds the sources.
const WORKPLACE_TOOLS: &str = "/work/shared/tools";

/// Where the pinned sources are: `$AGV_SHARED_TOOLS`, else `shared/tools` beside the clone or beside a folder
/// above it (a clone made deeper than the sources' sibling still finds them), else [`WORKPLACE_TOOLS`];
/// `../shared/tools` when none has them.
fn sources() -> PathBuf {
    if let Some(dir) = std::env::var_os("AGV_SHARED_TOOLS") {
        return PathBuf::from(dir);
    }
    let root = root();
    let candidates = root.ancestors().skip(1).map(|a| a.join("shared/tools")).chain([PathBuf::from(WORKPLACE_TOOLS)]);
    let found = candidates.into_iter().find(|d| d.join("build-fcc.sh").exists());
    found.unwrap_or_else(|| root.join("../shared/tools"))
}

/// Fails under `AGV_REQUIRE_TOOLS=1` when the tools' sources are not found.
pub fn require_sources() -> Result<(), String> {
    let sources = sources();
    if required() && !sources.join("build-fcc.sh").exists() {
        return Err(format!("{} is absent, and AGV_REQUIRE_TOOLS=1 requires the tools", sources.display()));
    }
    Ok(())
}

/// True under `AGV_REQUIRE_TOOLS=1` (CI).
fn required() -> bool {
    std::env::var_os("AGV_REQUIRE_TOOLS").is_some_and(|v| v == "1")
}

/// The tools' programs as environment variables for the tests (`AGV_FCC`, `AGV_OMSIMULATOR`), built if need
/// be; none where `../shared/tools` is absent (a user's clone), and the tests then say they are skipped; an
/// error there under `AGV_REQUIRE_TOOLS=1` (CI).
pub fn ensure() -> Result<Vec<(&'static str, PathBuf)>, String> {
    let sources = sources();
    if !sources.join("build-fcc.sh").exists() {
        require_sources()?;
        eprintln!(
            "xtask: {} is absent: the Compliance Checker and OMSimulator tests will be skipped",
            sources.display()
        );
        return Ok(Vec::new());
    }
    let cache = cache();
    let builds = [
        ("AGV_FCC", "build-fcc.sh", "fcc", "bin/fmuCheck.linux64"),
        ("AGV_OMSIMULATOR", "build-omsimulator.sh", "omsimulator", "bin/OMSimulator"),
    ];
    let mut found = Vec::new();
    for (variable, script, folder, program) in builds {
        let prefix = cache.join(folder);
        // The scripts return at once when the prefix holds a build of the same sources.
        run(Command::new("bash").arg(sources.join(script)).arg(&prefix).stdout(std::process::Stdio::null()))?;
        found.push((variable, prefix.join(program)));
    }
    Ok(found)
}
