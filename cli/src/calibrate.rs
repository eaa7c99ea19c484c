//! `agv calibrate`: UMBmark before, the correction, UMBmark after, and the paper's path before and after.

use crate::args::CalibrateArgs;
use crate::exit::Failure;
use agv_report::page::{self, Kind};
use agv_report::umbmark::umbmark;
use agv_sim::umbmark::{self, Calibration};
use agv_sim::Scenario;

fn scenario(args: &CalibrateArgs) -> Result<Scenario, Failure> {
    match &args.scenario {
        Some(file) => {
            let text = std::fs::read_to_string(file)
                .map_err(|e| Failure::input(format!("cannot read {}: {e}", file.display())))?;
            Scenario::from_toml(&text).map_err(|e| Failure::input(format!("{}: {e}", file.display())))
        }
        None => Ok(Scenario::default()),
    }
}

/// Runs the calibration and writes its files.
pub fn calibrate(args: &CalibrateArgs) -> Result<(), Failure> {
    let scenario = scenario(args)?;
    let (result, calibrated) = umbmark::calibrate(&scenario, args.runs as usize, args.passes as usize)
        .map_err(|e| Failure::input(e.to_string()))?;
    write(args, &calibrated, &result)?;
    for (k, c) in result.passes.iter().enumerate() {
        println!("pass {}: E_d {:.5}, E_b {:.5}", k + 1, c.e_d, c.e_b);
    }
    println!(
        "UMBmark E_max,syst {:.1} mm before, {:.1} mm after ({:.1}x)",
        1e3 * result.e_max_syst_before,
        1e3 * result.e_max_syst_after,
        result.reduction
    );
    println!(
        "the scenario's path: final drift {:.1} mm before, {:.1} mm after",
        1e3 * result.path_drift_before,
        1e3 * result.path_drift_after
    );
    println!("wrote {}", args.out.display());
    Ok(())
}

fn write(args: &CalibrateArgs, calibrated: &Scenario, result: &Calibration) -> Result<(), Failure> {
    let out = &args.out;
    let io = |e: std::io::Error| Failure::run(format!("cannot write to {}: {e}", out.display()));
    std::fs::create_dir_all(out).map_err(io)?;
    let json = serde_json::to_string_pretty(result).map_err(|e| Failure::run(e.to_string()))? + "\n";
    std::fs::write(out.join("calibration.json"), json).map_err(io)?;
    let body = toml::to_string(calibrated).map_err(|e| Failure::run(e.to_string()))?;
    let head = "# The scenario with the controller geometry that agv calibrate (UMBmark) found.\n";
    std::fs::write(out.join("calibrated.toml"), format!("{head}{body}")).map_err(io)?;
    let title = format!(
        "agv calibrate: UMBmark {:.1} mm to {:.1} mm",
        1e3 * result.e_max_syst_before,
        1e3 * result.e_max_syst_after
    );
    page::write(&out.join("report.html"), Kind::Calibration, &title, |w| Ok(serde_json::to_writer(w, result)?))
        .map_err(io)?;
    umbmark(&out.join("umbmark.png"), &result.before, &result.after)
        .map_err(|e| Failure::run(format!("cannot draw umbmark.png: {e}")))
}
