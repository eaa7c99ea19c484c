//! `agv calibrate`: UMBmark before, the correction, UMBmark after, and the paper's path before and after.

use crate::args::CalibrateArgs;
use crate::exit::Failure;
use agv_calibrate::{files, umbmark};

/// Runs the calibration and writes its files.
pub fn calibrate(args: &CalibrateArgs) -> Result<(), Failure> {
    let scenario = crate::input::scenario(args.scenario.as_deref())?;
    let (result, calibrated) = umbmark::calibrate(&scenario, args.runs as usize, args.passes as usize)
        .map_err(|e| Failure::input(e.to_string()))?;
    files::write(&args.out, &calibrated, &result).map_err(|e| Failure::run(format!("cannot write: {e}")))?;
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
    let gyro = &result.gyro_scale;
    println!(
        "gyro scale error {:+.3} % (sd {:.3} %): {:.3} LSB per deg/s",
        1e2 * gyro.scale_error,
        1e2 * gyro.scale_sigma,
        result.gyro_lsb_per_dps
    );
    println!("wrote {}", args.out.display());
    Ok(())
}
