//! A scenario's parameters as FMU variable values: through the FMU tables' rows (each parameter row reads its
//! field of the controller's or the plant's parameters), so that no name or field is written here. A scenario
//! that sets a field the FMU does not expose is refused rather than run with the FMU's default.

use agv_controller::ControllerParams;
use agv_core::marker::MAX_BEACONS;
use agv_core::ParamError;
use agv_fmi::row::{Binding, Row};
use agv_fmi::variable::Value;
use agv_fmu_floor::FloorLayout;
use agv_plant::gyro::{GyroGrade, GyroParams};
use agv_plant::PhysicsParams;
use serde::Serialize;

/// The dotted keys at which two JSON values differ.
fn differences(a: &serde_json::Value, b: &serde_json::Value, prefix: &str, out: &mut Vec<String>) {
    match (a, b) {
        (serde_json::Value::Object(x), serde_json::Value::Object(y)) => {
            for (key, value) in x {
                let path = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
                differences(value, y.get(key).unwrap_or(&serde_json::Value::Null), &path, out);
            }
        }
        _ if a != b => out.push(prefix.to_string()),
        _ => {}
    }
}

/// The values of `rows`' parameters for `params`, refused when the FMU cannot carry all of `params`: setting
/// those values on the defaults must give back `expected` (the parameters in the FMU's own normal form).
fn values<S: Default, P: Serialize, I, O>(
    rows: &[Row<S, I, O>],
    setup: &S,
    expected: &P,
    rebuild: impl Fn(S) -> P,
    section: &str,
    model: &str,
) -> Result<Vec<(&'static str, Value)>, ParamError> {
    let mut values = Vec::new();
    let mut rebuilt = S::default();
    for row in rows {
        if let Binding::Parameter { get, set, key } = &row.binding {
            let value = get(setup);
            set(&mut rebuilt, value).map_err(|e| ParamError::new(format!("{section}.{key}"), e.to_string()))?;
            values.push((row.name, value));
        }
    }
    let (want, got) = (
        serde_json::to_value(expected).expect("parameters serialize"),
        serde_json::to_value(rebuild(rebuilt)).expect("parameters serialize"),
    );
    let mut missing = Vec::new();
    differences(&want, &got, "", &mut missing);
    match missing.first() {
        None => Ok(values),
        Some(key) => Err(not_carried(&format!("{section}.{key}"), model)),
    }
}

/// AgvController's parameter values for the scenario's controller.
pub fn controller(params: &ControllerParams) -> Result<Vec<(&'static str, Value)>, ParamError> {
    // Fields a scenario sets outside `[controller]`, which the comparison below cannot see.
    if !params.mission.is_plain() {
        return Err(not_carried("mission", "AgvController"));
    }
    if !params.marker_map.is_empty() {
        return Err(markers_not_carried());
    }
    // The FMU always carries eta, the gyro's scale and noises, both wheel radii and the fixes' noises; the
    // native controller's `None` means their defaults.
    let (lsb_per_dps, output_rate) = params.gyro_scale();
    let geometry = params.geometry();
    let gyro_noise = params.ekf_gyro_noise();
    let fix_noise = params.fix_noise();
    let expected = ControllerParams {
        ekf_gyro_noise_density: Some(gyro_noise.noise_density),
        ekf_bias_random_walk: Some(gyro_noise.bias_random_walk),
        ekf_gyro_scale_sigma: Some(gyro_noise.scale_sigma),
        eta: Some(params.eta_or_default()),
        gyro_lsb_per_dps: Some(lsb_per_dps),
        gyro_output_rate: Some(output_rate),
        wheel_radius_right: Some(geometry.radius_right),
        wheel_radius_left: Some(geometry.radius_left),
        ekf_marker_position_sigma: Some(fix_noise.position),
        ekf_marker_angle_sigma: Some(fix_noise.angle),
        ekf_beacon_range_sigma: Some(params.range_noise().sigma),
        ..params.clone()
    };
    let setup = agv_fmu_controller_model::ControllerSetup { params: params.clone(), floor: floor(&params.beacon_map)? };
    values(&agv_fmu_controller_model::ROWS, &setup, &expected, |s| s.params, "controller", "AgvController")
}

/// The floor both FMUs take for the scenario's `beacons` (markers go as a list or along the route, which the
/// FMUs' grid cannot hold, and are refused before).
fn floor(beacons: &[agv_core::marker::Beacon]) -> Result<FloorLayout, ParamError> {
    let mut floor = FloorLayout { beacon_count: beacons.len() as u32, ..FloorLayout::default() };
    let slots = floor
        .beacons
        .get_mut(..beacons.len())
        .ok_or_else(|| ParamError::new("beacons", format!("at most {MAX_BEACONS} beacons go through the FMUs")))?;
    slots.copy_from_slice(beacons);
    Ok(floor)
}

/// The refusal of a scenario's markers: the FMUs take a rectangular grid, not a list or a route's grid.
fn markers_not_carried() -> ParamError {
    ParamError::new(
        "markers",
        "a list of markers or a grid along the route cannot go through the FMUs (--engine fmu), which take a \
        rectangular floor grid (markerGrid*): run it natively",
    )
}

/// The refusal of a scenario's `key` that the `model` FMU cannot carry.
fn not_carried(key: &str, model: &str) -> ParamError {
    ParamError::new(key, format!("cannot be set through the {model} FMU (--engine fmu): it has no such parameter"))
}

/// The gyro as the FMU carries it: every value of the grade's model set, on the ideal grade (the FMU has no
/// grade parameter; the values are the part).
fn gyro_as_carried(gyro: &GyroParams) -> GyroParams {
    let m = gyro.model();
    GyroParams {
        grade: GyroGrade::Ideal,
        seed: gyro.seed,
        noise_density: Some(m.noise_density),
        turn_on_bias: Some(m.turn_on_bias),
        bias_instability: Some(m.bias_instability),
        bias_correlation_time: Some(m.bias_correlation_time),
        scale_error: Some(m.scale_error),
        range: Some(m.range),
        lsb_per_dps: Some(m.lsb_per_dps),
        output_rate: Some(m.output_rate),
    }
}

/// AgvPlant's parameter values for the scenario's physics plant.
pub fn plant(params: &PhysicsParams) -> Result<Vec<(&'static str, Value)>, ParamError> {
    use agv_fmu_plant_model::{without_empty_zone, ROWS};
    if !params.markers.is_empty() {
        return Err(markers_not_carried());
    }
    let expected = PhysicsParams { gyro: gyro_as_carried(&params.gyro), ..params.clone() };
    let setup = agv_fmu_plant_model::PlantSetup {
        physics: params.clone(),
        floor: floor(&params.beacons)?,
        ..Default::default()
    };
    values(&ROWS, &setup, &expected, |s| without_empty_zone(s.physics), "physics_plant", "AgvPlant")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_the_fmus_lack_are_refused_by_their_scenario_key() {
        assert!(controller(&ControllerParams::default()).is_ok());
        assert!(plant(&PhysicsParams::default()).is_ok());
        let mut p = PhysicsParams::default();
        p.tire.nominal_load = 80.0;
        assert_eq!(plant(&p).unwrap_err().name, "physics_plant.tire.nominal_load");
        let c = ControllerParams { path: Some(agv_controller::presets::PathPreset::LaneChange), ..Default::default() };
        assert_eq!(controller(&c).unwrap_err().name, "controller.path");
        // A mission and markers, which a scenario sets outside `[controller]`, are refused too.
        let mission = agv_controller::mission::Mission { laps: 2, stops: vec![] };
        assert_eq!(controller(&ControllerParams { mission, ..Default::default() }).unwrap_err().name, "mission");
        let marker_map = vec![agv_core::marker::Marker::default()];
        assert_eq!(controller(&ControllerParams { marker_map, ..Default::default() }).unwrap_err().name, "markers");
        // Beacons travel as the floor's slots, the readers' and wheels' parameters as themselves.
        let mut p = PhysicsParams::default();
        p.measuring_wheels.enabled = true;
        p.beacon_receiver.enabled = true;
        p.beacons = vec![agv_core::marker::Beacon { x: 1.0, y: 2.0, height: 2.5 }];
        let values = plant(&p).unwrap();
        assert!(
            values.contains(&("beaconCount", Value::Integer(1))) && values.contains(&("beacon1Y", Value::Real(2.0)))
        );
        assert!(values.contains(&("measuringWheelsEnabled", Value::Boolean(true))));
        p.beacons = vec![agv_core::marker::Beacon::default(); 9];
        assert_eq!(plant(&p).unwrap_err().name, "beacons");
        let mut p = PhysicsParams::default();
        p.body.mass = 31.0;
        let values = plant(&p).unwrap();
        assert!(values.contains(&("chassisMass", Value::Real(31.0))));
        // A gyro grade travels as its values.
        p.gyro.grade = GyroGrade::Adis16448;
        assert!(plant(&p).unwrap().contains(&("gyroLsbPerDps", Value::Real(25.0))));
    }
}
