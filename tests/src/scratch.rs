//! Scratch folders for tests: `<tmp>/agv-tests/<pid>/<name>`. The first one a test process asks for removes
//! the folders of test processes that have ended (on Linux, by `/proc/<pid>`), so that repeated runs do not
//! fill the disk with FMUs and matrices; a folder stays while its process runs, for the FMUs it has loaded.
//! Shared by the `agv-tests` crate and the `agv` command-line tests (`cli/tests/common`).

use std::path::{Path, PathBuf};
use std::sync::Once;

fn root() -> PathBuf {
    std::env::temp_dir().join("agv-tests")
}

/// Removes the folders of ended test processes; does nothing where `/proc` cannot tell.
fn sweep_ended() {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(root()) else { return };
    for entry in entries.flatten() {
        let pid = entry.file_name().to_str().and_then(|n| n.parse::<u32>().ok());
        if let Some(pid) = pid {
            if pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists() {
                let _ = std::fs::remove_dir_all(entry.path());
            }
        }
    }
}

/// An empty folder `name` of this test process.
pub fn scratch_dir(name: &str) -> PathBuf {
    static SWEEP: Once = Once::new();
    SWEEP.call_once(sweep_ended);
    let dir = root().join(std::process::id().to_string()).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
