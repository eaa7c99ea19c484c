//! The dependencies that the model descriptions declare (ModelStructure, from each table's `depends_on`) are
//! what the models read: an output that does not list an input does not change when only that input changes,
//! at initialisation or at a later communication point; an output that lists it does change at some point.

use agv_fmi::instance::Instance;
use agv_fmi::variable::{Causality, Value, VarType};
use agv_fmi::Model;
use agv_fmu_controller_model::ControllerModel;
use agv_fmu_plant_model::PlantModel;

/// Every output of `inst` now.
fn outputs<M: Model>(inst: &mut Instance<M>) -> Vec<Value> {
    let table = &M::info().variables;
    table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| inst.get(vr as u32, v.ty).unwrap())
        .collect()
}

/// Parameters an instance is made with: (name, value); an `Integer` input among them (other than the one under
/// test) ramps instead: it is set to k times its value at step k, so that the robot moves in the estimate. A
/// `Real` input among them is set once, before initialisation.
type Configuration = &'static [(&'static str, Value)];

/// An instance with the parameters of `configuration`, initialised and stepped `steps` times with `input` held
/// at `history` (when given), then set to `now`: two such instances differ only in the input's value at this
/// communication point.
fn instance<M: Model>(
    configuration: Configuration,
    input: u32,
    history: Option<Value>,
    steps: usize,
    now: Option<Value>,
) -> Instance<M> {
    let mut inst = Instance::<M>::new("x".into(), Box::new(|_, _, _| {}), false, agv_fmi::numbering::Numbering::Fmi2);
    inst.setup_experiment(0.0, None).unwrap();
    let ramps_up = |(name, value): &&(&str, Value)| {
        let v = &M::info().variables[M::info().vr(name).unwrap() as usize];
        v.causality == Causality::Input && matches!(value, Value::Integer(_))
    };
    let (ramps, parameters): (Vec<_>, Vec<_>) = configuration.iter().partition(ramps_up);
    for &(name, value) in parameters {
        inst.set(M::info().vr(name).unwrap(), value).unwrap();
    }
    inst.enter_initialization().unwrap();
    inst.exit_initialization().unwrap();
    for k in 0..steps {
        for (name, value) in ramps.iter().filter(|(name, _)| M::info().vr(name) != Some(input)) {
            inst.set(M::info().vr(name).unwrap(), Value::Integer(k as i32 * value.integer())).unwrap();
        }
        // From the second sample on: the first counts a controller sees are its zero.
        if let Some(v) = history.filter(|_| k > 0) {
            inst.set(input, v).unwrap();
        }
        // A reading the EKF cannot use (a nudged id off the map) is a warning; the step is taken.
        if let Err(problem) = inst.do_step(k as f64 * 0.1, 0.1) {
            assert_eq!(problem.status, agv_fmi::instance::Status::Warning, "{problem:?}");
        }
    }
    // The ramps go on at this communication point too, so that the robot moves in the sample the outputs preview
    // (the EKF's slip gate, and so its covariance, responds to the gyro only while the wheels turn).
    for (name, value) in ramps.iter().filter(|(name, _)| M::info().vr(name) != Some(input)) {
        inst.set(M::info().vr(name).unwrap(), Value::Integer(steps as i32 * value.integer())).unwrap();
    }
    if let Some(v) = now {
        inst.set(input, v).unwrap();
    }
    inst
}

/// A value of an input's type: `k` = 1, 2, ... give different values.
fn value(ty: VarType, k: i32) -> Value {
    match ty {
        VarType::Real => Value::Real(1.5 * k as f64),
        VarType::Integer => Value::Integer(700 * k),
        VarType::Boolean => Value::Boolean(k % 2 == 1),
    }
}

/// Checks the declared dependencies under each of `configurations`: an output that lists an input must change
/// with it in at least one (the EKF's outputs move with the counts only when the EKF runs).
fn declared_dependencies_hold<M: Model>(configurations: &[Configuration]) {
    let table = &M::info().variables;
    let outputs_of: Vec<&agv_fmi::variable::Variable> =
        table.iter().filter(|v| v.causality == Causality::Output).collect();
    for (input, v) in table.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input) {
        let mut changed = vec![false; outputs_of.len()];
        // Histories that leave the model in different states: the input at its start value, or moved (so that
        // the controller's heading estimate is off zero and every odometry output responds to the counts).
        let histories = [(None, 0), (None, 1), (None, 3), (Some(value(v.ty, 1)), 3)];
        for (configuration, (history, steps)) in
            configurations.iter().flat_map(|c| histories.iter().map(move |h| (*c, *h)))
        {
            let base = outputs(&mut instance::<M>(configuration, input as u32, history, steps, history));
            let nudge = outputs(&mut instance::<M>(configuration, input as u32, history, steps, Some(value(v.ty, 2))));
            for (i, output) in outputs_of.iter().enumerate() {
                let listed = output.depends_on.contains(&(input as u32));
                let differs = base[i] != nudge[i];
                assert!(
                    listed || !differs,
                    "{}: {} changes with {} after {steps} steps, which it does not list",
                    M::info().name,
                    output.name,
                    v.name
                );
                changed[i] |= differs;
            }
        }
        for (i, output) in outputs_of.iter().enumerate() {
            if output.depends_on.contains(&(input as u32)) {
                assert!(changed[i], "{}: {} lists {} but never changes with it", M::info().name, output.name, v.name);
            }
        }
    }
}

#[test]
fn the_controller_reads_the_counts_its_commands_list_and_nothing_else() {
    // The EKF moving: its pose outputs then follow the gyro, and its bias and variances every input.
    let ekf: Configuration = &[
        ("estimator", Value::Integer(2)),
        ("standstillTime", Value::Real(0.0)),
        // A coarse gyro: the test's 1400 LSB are then about 90 deg in one sample, enough to move every output.
        ("gyroLsbPerDps", Value::Real(15.0)),
        ("gyroOutputRate", Value::Real(1.0)),
        // A noisy part whose bias walks, so that the EKF corrects it, and whose noise covers the ramps' turn: the
        // slip gate then opens only for a nudge.
        ("ekfGyroNoiseDensity", Value::Real(2.0)),
        ("ekfBiasRandomWalk", Value::Real(0.0015)),
        ("ekfGyroScaleSigma", Value::Real(0.01)),
        // The turn's and the travel's scale errors estimated, so that their outputs move.
        ("ekfTurnScaleSigma", Value::Real(0.05)),
        ("ekfTurnScaleWalk", Value::Real(0.02)),
        ("ekfTravelScaleSigma", Value::Real(0.01)),
        ("encoderRight", Value::Integer(40)),
        ("encoderLeft", Value::Integer(30)),
    ];
    let with = |extra: Vec<(&'static str, Value)>| -> Configuration {
        Box::leak(ekf.iter().copied().chain(extra).collect::<Vec<_>>().into_boxed_slice())
    };
    // Markers 1 mm apart along x, ids 1 to 1500, read at every sample (id k at sample k, at the estimate), with a
    // fix noise that lets the ramps' turn pass the gate and a nudge's not.
    let marker_grid = vec![
        ("markerGridSpacing", Value::Real(0.001)),
        ("markerGridColumns", Value::Integer(1500)),
        ("markerCount", Value::Integer(1)),
        ("markerId", Value::Integer(1)),
        ("ekfMarkerPositionSigma", Value::Real(0.01)),
        ("ekfMarkerAngleSigma", Value::Real(0.05)),
    ];
    // Eight beacons on the x axis, beacon k at x = 10 + k, each range as from the start (`ranges`), or all 1 m,
    // which no pose explains.
    let beacons = |ranges: fn(f64) -> f64| {
        let mut beacons = vec![("beaconCount", Value::Integer(8)), ("beaconEpoch", Value::Integer(1))];
        for (k, (x, range)) in [
            ("beacon1X", "beaconRange1"),
            ("beacon2X", "beaconRange2"),
            ("beacon3X", "beaconRange3"),
            ("beacon4X", "beaconRange4"),
            ("beacon5X", "beaconRange5"),
            ("beacon6X", "beaconRange6"),
            ("beacon7X", "beaconRange7"),
            ("beacon8X", "beaconRange8"),
        ]
        .into_iter()
        .enumerate()
        {
            let at = 11.0 + k as f64;
            beacons.extend([(x, Value::Real(at)), (range, Value::Real(ranges(at)))]);
        }
        beacons.push(("ekfBeaconRangeSigma", Value::Real(0.05)));
        beacons
    };
    let true_ranges: fn(f64) -> f64 = |at| at;
    let unexplained: fn(f64) -> f64 = |_| 1.0;
    // Gates that take everything, and fixes that the pose follows: a nudge then moves it far enough for the
    // limits to act, or, from a reading half a metre off, takes that jump away.
    let lenient = vec![
        ("ekfMarkerGate", Value::Real(1e12)),
        ("ekfBeaconGate", Value::Real(1e12)),
        ("ekfMarkerPositionSigma", Value::Real(1e-4)),
        // Slip noise that leaves the pose uncertain enough to follow a fix at once.
        ("ekfEncoderNoise", Value::Real(0.5)),
    ];
    let measuring = vec![
        ("odometrySource", Value::Integer(1)),
        // Coarse, so that a nudge moves the pose as much as the drive encoders' does.
        ("measuringCountsPerRev", Value::Integer(500)),
        ("measuringRight", Value::Integer(4)),
        ("measuringLeft", Value::Integer(3)),
    ];
    let join = |parts: &[&[(&'static str, Value)]]| with(parts.concat());
    let markers = join(&[&marker_grid]);
    let beacon_fixes = join(&[&beacons(true_ranges)]);
    let lenient_fixes = join(&[&marker_grid, &beacons(true_ranges), &lenient]);
    let marker_off = join(&[&marker_grid, &lenient, &[("markerY", Value::Real(0.5))]]);
    let beacons_lenient = join(&[&beacons(true_ranges), &lenient]);
    let beacons_off = join(&[&beacons(unexplained), &lenient]);
    let measured = join(&[&measuring]);
    // The measuring wheels' travel reaches the travel's scale error only through a fix.
    let measured_fixes = join(&[&measuring, &marker_grid, &lenient]);
    let configurations = [
        &[][..],
        ekf,
        markers,
        beacon_fixes,
        lenient_fixes,
        marker_off,
        beacons_lenient,
        beacons_off,
        measured,
        measured_fixes,
    ];
    declared_dependencies_hold::<ControllerModel>(&configurations);
}

#[test]
fn no_plant_output_depends_directly_on_its_setpoints() {
    declared_dependencies_hold::<PlantModel>(&[&[]]);
    let info = &*agv_fmu_plant_model::INFO;
    assert!(info.variables.iter().all(|v| v.depends_on.is_empty()));
}
