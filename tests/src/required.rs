//! What a test does when an external tool or the browser it needs is absent: it says it is skipped, unless
//! `AGV_REQUIRE_TOOLS=1` (set by `.ci/run`), under which a missing tool fails the test. A user's clone without
//! `../shared/tools` stays green; CI cannot pass without running the tools.
//! Shared by the `agv-tests` crate and the `agv` command-line tests (`cli/tests/common`).

/// Reports that `what` is missing: panics under `AGV_REQUIRE_TOOLS=1`, else prints that the test is skipped.
pub fn missing(what: &str) {
    if std::env::var_os("AGV_REQUIRE_TOOLS").is_some_and(|v| v == "1") {
        panic!("{what}, and AGV_REQUIRE_TOOLS=1 requires it");
    }
    eprintln!("skipped: {what}");
}
