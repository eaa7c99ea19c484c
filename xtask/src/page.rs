//! The report page's table of `cargo xtask bench`: report.html of a 10,000-case matrix (100 x 100, ideal plant,
//! every case failing so that the page embeds its most trajectories), its size and how long headless Chromium
//! takes to open it, from navigation to the heatmap, the scatter and the case table drawn.

use std::process::Command;

/// A 100 x 100 grid of short ideal-plant cases whose drift bound fails them all.
fn spec() -> String {
    let k2: Vec<String> = (0..100).map(|i| format!("{:.1}", 100.0 + 40.0 * i as f64)).collect();
    let radius: Vec<String> = (0..100).map(|i| format!("{:.5}", 0.0505 + 0.00002 * i as f64)).collect();
    format!(
        "[base]\nplant = \"ideal\"\nstop_time = 20.0\n[axes]\n\"controller.k2\" = {{ values = [{}] \
            }}\n\"ideal_plant.wheel_radius\" = {{ values = [{}] }}\n[criteria]\nfinal_position_drift = 0.0001\n",
        k2.join(", "),
        radius.join(", ")
    )
}

/// Builds the release `agv`, writes the matrix and prints the table.
pub fn table(cargo: &str, python: &std::path::Path) -> Result<(), String> {
    let agv = crate::bench::release_agv(cargo)?;
    let dir = crate::target_dir().join("page-bench");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let spec_path = dir.join("spec.toml");
    std::fs::write(&spec_path, spec()).map_err(|e| e.to_string())?;
    let out = dir.join("matrix");
    crate::run(
        Command::new(&agv)
            .arg("matrix")
            .arg(&spec_path)
            .arg("--out")
            .arg(&out)
            .args(["--keep-trajectories", "failing"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null()),
    )?;
    let measured = Command::new(python)
        .current_dir(crate::root().join("tests/python"))
        .arg("report_page_open.py")
        .arg(out.join("report.html"))
        .args([crate::system::CHROMIUM, "5"])
        .output()
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&measured.stdout).into_owned();
    if !measured.status.success() {
        return Err(format!("report_page_open.py: {text}{}", String::from_utf8_lossy(&measured.stderr)));
    }
    let field = |name: &str| text.split_whitespace().skip_while(|w| *w != name).nth(1).unwrap_or("?").to_string();
    let megabytes = field("bytes").parse::<f64>().map_or("?".into(), |b| format!("{:.1} MB", b / 1e6));
    println!("\n| report.html, 100 x 100 ideal-plant matrix | value |\n| --- | --- |");
    println!("| cases | {} |\n| size | {megabytes} |", field("cases"));
    println!("| open in headless Chromium (median of 5) | {} ms |", field("median"));
    std::fs::remove_dir_all(&dir).map_err(|e| e.to_string())
}
