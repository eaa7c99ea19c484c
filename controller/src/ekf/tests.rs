use super::*;
use nalgebra::{Matrix3, Vector3};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

fn noise() -> EkfNoise {
    EkfNoise {
        encoder_noise: 1e-6,
        along_slip_noise: 0.0,
        lateral_slip_noise: 0.0,
        count_travel: 1e-4,
        gyro_noise_density: 2e-4,
        gyro_word_angle: 1e-7,
        gyro_words_per_sample: 100.0,
        bias_random_walk: 1e-6,
        turn_scale_walk: 0.0,
        sample_time: 0.1,
        slip_gate: f64::INFINITY,
    }
}

/// Priors of the gyro's scale error and the radius ratio (variances), the turn and travel scales known.
fn priors(scale_variance: f64, radius_variance: f64) -> Priors {
    Priors { scale_variance, radius_variance, ..Priors::default() }
}

fn start() -> FilterState {
    FilterState::start(0.0, 1e-8, priors(1e-4, 1e-6), noise().count_travel)
}

#[test]
fn the_heading_follows_the_gyro_when_the_encoders_disagree() {
    let geometry = DriveGeometry::symmetric(0.05, 0.1);
    let (mut pose, mut filter) = (Pose::default(), start());
    // The encoders say straight (both wheels 0.1 rad); the gyro says 0.01 rad of turn.
    for _ in 0..10 {
        step(&mut pose, &mut filter, WheelSpeeds { right: 0.1, left: 0.1 }, &geometry, 0.01, &noise());
    }
    assert!((pose.theta - 0.1).abs() < 2e-3, "{}", pose.theta);
    assert!(filter.covariance.iter().flatten().all(|v| v.is_finite()) && filter.covariance[THETA][THETA] > 0.0);
}

#[test]
fn agreeing_sensors_leave_the_odometry_as_it_is() {
    let geometry = DriveGeometry::symmetric(0.05, 0.1);
    let (mut pose, mut filter) = (Pose::default(), start());
    let increments = WheelSpeeds { right: 0.12, left: 0.08 };
    let (_, turn) = geometry.body_velocity(increments);
    let innovation = step(&mut pose, &mut filter, increments, &geometry, turn, &noise());
    assert!((pose.theta - turn).abs() < 1e-15 && filter.bias.abs() < 1e-15 && filter.scale.abs() < 1e-12);
    assert!(innovation.value.abs() < 1e-15, "{innovation:?}");
}

#[test]
fn the_quantisation_s_heading_error_stays_bounded_as_the_counts_make_it() {
    // Without a gyro worth the name the heading is the encoders', whose quantisation error is one reading's,
    // bounded: var = 2 (c^2 / 12) / (2 b)^2. A white increment noise of the same size would walk: 1000 samples
    // give 1000 times that.
    let geometry = DriveGeometry::symmetric(0.05, 0.1);
    let n = EkfNoise { encoder_noise: 0.0, gyro_noise_density: 1.0, ..noise() };
    // The radius ratio known: its uncertainty would turn the heading with the distance.
    let (mut pose, mut filter) = (Pose::default(), FilterState::start(0.0, 1e-8, priors(1e-4, 0.0), n.count_travel));
    for _ in 0..1000 {
        step(&mut pose, &mut filter, WheelSpeeds { right: 0.1, left: 0.1 }, &geometry, 0.0, &n);
    }
    let bound = 2.0 * n.count_travel.powi(2) / 12.0 / (2.0f64 * 0.1).powi(2);
    let var_theta = filter.covariance[THETA][THETA];
    assert!(var_theta < 2.5 * bound && var_theta > 0.5 * bound, "{var_theta} against {bound}");
}

#[test]
fn a_slipping_sample_fails_the_gate_and_the_gyro_carries_it() {
    let geometry = DriveGeometry::symmetric(0.05, 0.1);
    let gated = EkfNoise { slip_gate: 6.63, encoder_noise: 1e-5, ..noise() };
    let (mut pose, mut filter) = (Pose::default(), start());
    for _ in 0..5 {
        let agree = step(&mut pose, &mut filter, WheelSpeeds { right: 0.1, left: 0.1 }, &geometry, 0.0, &gated);
        assert!(!agree.slip_gated);
    }
    // The right wheel spins 0.05 rad more than the ground lets it: the encoders say 0.0125 rad of turn, the gyro
    // none.
    let (mut ungated_pose, mut ungated) = (pose, filter);
    let slip = step(&mut pose, &mut filter, WheelSpeeds { right: 0.15, left: 0.1 }, &geometry, 0.0, &gated);
    let plain = EkfNoise { slip_gate: f64::INFINITY, ..gated };
    step(&mut ungated_pose, &mut ungated, WheelSpeeds { right: 0.15, left: 0.1 }, &geometry, 0.0, &plain);
    assert!(slip.slip_gated && (slip.nis().unwrap() - 1.0).abs() < 1e-9, "{slip:?}");
    assert!(pose.theta.abs() < 0.1 * ungated_pose.theta.abs(), "{} against {}", pose.theta, ungated_pose.theta);
}

#[test]
fn the_along_track_and_lateral_slip_widen_the_position_alone() {
    // They reach x and y only, which the gyro does not measure: every estimate and every covariance entry off
    // the position block stay to the bit, also through the slip gate, and the position's variance grows by
    // the two noises times the travel (the trace, whatever the heading).
    let geometry = DriveGeometry::symmetric(0.05, 0.1);
    let widened = EkfNoise { along_slip_noise: 4e-6, lateral_slip_noise: 1e-6, slip_gate: 6.63, ..noise() };
    let plain = EkfNoise { slip_gate: 6.63, ..noise() };
    let run = |noise: &EkfNoise, disagree: f64| {
        let (mut pose, mut filter, mut log) = (Pose::default(), start(), Vec::new());
        for k in 0..200 {
            // A left turn, then straight; a gyro that now and then disagrees by `disagree` (rad).
            let (right, left) = if k < 100 { (0.12, 0.08) } else { (0.1, 0.1) };
            let increments = WheelSpeeds { right, left };
            let gyro = geometry.body_velocity(increments).1 + if k % 37 == 0 { disagree } else { 0.0 };
            log.push((step(&mut pose, &mut filter, increments, &geometry, gyro, noise), pose));
        }
        (log, filter.covariance)
    };
    let ((plain_log, p), (wide_log, w)) = (run(&plain, 0.01), run(&widened, 0.01));
    assert!(plain_log.iter().any(|(innovation, _)| innovation.slip_gated));
    assert_eq!(plain_log, wide_log);
    for i in 0..STATES {
        for j in 0..STATES {
            if i > Y || j > Y {
                assert_eq!(p[i][j], w[i][j], "entry {i}, {j}");
            }
        }
    }
    let ((_, p), (_, w)) = (run(&plain, 0.0), run(&widened, 0.0));
    let travel = 0.05 * (100.0 * 0.1 + 100.0 * 0.1);
    let (extra, expected) = ((w[X][X] + w[Y][Y]) - (p[X][X] + p[Y][Y]), (4e-6 + 1e-6) * travel);
    assert!((extra - expected).abs() < 1e-9 * expected, "{extra} against {expected}");
}

/// The filter against its own model: true wheel angles read by encoders that count (quantisation as it is),
/// slip and gyro noise drawn as it assumes, a bias and a turn scale that walk, and a gyro scale error, radius
/// ratio, turn scale and travel scale drawn from their priors. Then it
/// is consistent (Bar-Shalom et al., 5.4): the mean NIS over all samples and the mean pose NEES (3 dof) over
/// the runs at a few instants lie in their chi-square 95 % bands.
#[test]
fn the_filter_is_consistent_with_its_own_noise_model() {
    const RUNS: usize = 200;
    const SAMPLES: usize = 300;
    let (radius, half_track, cpr) = (0.051, 0.12, 3200.0);
    let geometry = DriveGeometry::symmetric(radius, half_track);
    let count = std::f64::consts::TAU * radius / cpr;
    let n =
        EkfNoise { encoder_noise: 1e-5, count_travel: count, bias_random_walk: 1e-4, turn_scale_walk: 0.01, ..noise() };
    let (bias_variance, scale_variance, radius_variance): (f64, f64, f64) = (1e-6, 1e-4, 1e-5);
    let prior =
        Priors { turn_scale_variance: 4e-4, travel_scale_variance: 2.5e-5, ..priors(scale_variance, radius_variance) };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut gauss = || -> f64 { StandardNormal.sample(&mut rng) };
    let (mut nis_sum, mut nees_at) = (0.0, [0.0; 3]);
    let checkpoints = [60, 150, 299];
    for _ in 0..RUNS {
        let (mut truth, mut true_bias) = (Pose::default(), bias_variance.sqrt() * gauss());
        let true_scale = scale_variance.sqrt() * gauss();
        let true_ratio = 1.0 + radius_variance.sqrt() * gauss();
        let mut true_turn_scale = prior.turn_scale_variance.sqrt() * gauss();
        let true_travel_scale = prior.travel_scale_variance.sqrt() * gauss();
        // The wheels' true angles (rad) and the counts read of them; a start within a count.
        let mut angle = [0.37 + gauss().abs() % 1.0, 0.81];
        let read = |a: f64| (a / std::f64::consts::TAU * cpr).floor();
        let mut counts = [read(angle[0]), read(angle[1])];
        let (mut pose, mut filter) = (Pose::default(), FilterState::start(0.0, bias_variance, prior, count));
        for k in 0..SAMPLES {
            // A gentle S-curve: 0.1 and 0.08 rad a sample, sides swapped half-way.
            let turning = if k < SAMPLES / 2 { [0.1, 0.08] } else { [0.08, 0.1] };
            // The ground travel: the wheel's, plus slip.
            let ground = [0, 1].map(|w| {
                let wheel = radius * turning[w] * if w == 0 { true_ratio } else { 1.0 };
                wheel + (n.encoder_noise * radius * turning[w]).sqrt() * gauss()
            });
            // C's travel and turn: the wheels', scaled by the travel's and the turn's scale errors.
            let wheels_turn = (ground[0] - ground[1]) / (2.0 * half_track);
            let (ds, turn) =
                (0.5 * (ground[0] + ground[1]) * (1.0 + true_travel_scale), wheels_turn * (1.0 + true_turn_scale));
            true_turn_scale += n.turn_scale_walk * wheels_turn.abs().sqrt() * gauss();
            let heading = truth.theta + 0.5 * turn;
            truth = Pose::new(truth.x + ds * heading.cos(), truth.y + ds * heading.sin(), truth.theta + turn);
            angle = [angle[0] + turning[0], angle[1] + turning[1]];
            let now = [read(angle[0]), read(angle[1])];
            let measured = WheelSpeeds {
                right: (now[0] - counts[0]) * std::f64::consts::TAU / cpr,
                left: (now[1] - counts[1]) * std::f64::consts::TAU / cpr,
            };
            counts = now;
            true_bias += n.bias_random_walk * n.sample_time.sqrt() * gauss();
            let r = n.gyro_noise_density.powi(2) * n.sample_time;
            let gyro = (1.0 + true_scale) * turn + true_bias * n.sample_time + r.sqrt() * gauss();
            nis_sum += step(&mut pose, &mut filter, measured, &geometry, gyro, &n).nis().expect("a correction");
            if let Some(c) = checkpoints.iter().position(|&at| at == k) {
                let e = Vector3::new(truth.x - pose.x, truth.y - pose.y, truth.theta - pose.theta);
                let block = Matrix3::from_fn(|i, j| filter.covariance[i][j]);
                nees_at[c] += (e.transpose() * block.try_inverse().expect("a full-rank pose covariance") * e)[0];
            }
        }
    }
    // The mean of N chi-square(1) draws lies within 1 +- 1.96 sqrt(2 / N) (+-0.011 here); the bound is 3 %
    // because the counts of a steadily turning wheel are a deterministic sequence whose errors vary a little
    // less than the uniform draws the filter assumes (measured: 1.002 over these 200 runs, 0.989 over 400 of an
    // earlier seed). A
    // filter that missed the slip or the scale error would be far off.
    let samples = (RUNS * SAMPLES) as f64;
    let nis = nis_sum / samples;
    eprintln!("mean NIS {nis:.4}, mean NEES {:?}", nees_at.map(|s| s / RUNS as f64));
    assert!((nis - 1.0).abs() < 0.03, "mean NIS {nis}");
    // The mean of 200 chi-square(3) draws: chi-square(600) / 200, 95 % in [2.66, 3.34].
    for (at, sum) in checkpoints.iter().zip(nees_at) {
        let nees = sum / RUNS as f64;
        assert!((2.66..=3.34).contains(&nees), "mean NEES {nees} at sample {at}");
    }
}

/// 300 samples of the paper's robot whose right wheel is 0.5 % larger than the controller thinks, the wheels
/// turning `path`(sample) (rad, right and left), read by a gyro of scale 1 + `gyro_scale_error`; the filter's
/// scale prior `scale_variance`. Returns what the filter learnt.
fn learn(path: impl Fn(usize) -> (f64, f64), gyro_scale_error: f64, scale_variance: f64) -> FilterState {
    let geometry = DriveGeometry::symmetric(0.051, 0.12);
    let n = EkfNoise { encoder_noise: 1e-9, bias_random_walk: 0.0, ..noise() };
    let (mut pose, mut filter) =
        (Pose::default(), FilterState::start(0.0, 1e-14, priors(scale_variance, 1e-4), n.count_travel));
    for k in 0..300 {
        let (right, left) = path(k);
        let true_turn = 0.051 * (right * 1.005 - left) / (2.0 * 0.12);
        step(&mut pose, &mut filter, WheelSpeeds { right, left }, &geometry, true_turn * (1.0 + gyro_scale_error), &n);
    }
    filter
}

#[test]
fn the_gyro_teaches_the_filter_a_wheel_radius_error() {
    // On a straight line the encoders say straight and the gyro sees the turn the larger wheel makes: the
    // filter learns rho = 0.005.
    let filter = learn(|_| (0.1, 0.1), 0.0, 1e-6);
    assert!((filter.radius_ratio - 0.005).abs() < 2e-4, "{}", filter.radius_ratio);
}

#[test]
fn on_turns_the_gyro_tells_its_scale_error_from_a_radius_error() {
    // The radius error turns the heading with the distance, the scale error with the turn: an S-curve (the two
    // turns of opposite sense) separates them.
    let filter = learn(|k| if k < 150 { (0.1, 0.08) } else { (0.08, 0.1) }, 0.01, 1e-4);
    assert!((filter.radius_ratio - 0.005).abs() < 2e-4, "rho {}", filter.radius_ratio);
    assert!((filter.scale - 0.01).abs() < 5e-4, "eps {}", filter.scale);
}

#[test]
fn the_gyro_teaches_the_filter_how_much_less_the_chassis_turns_than_the_encoders_say() {
    // The tyres and the castor resist the yaw: the chassis turns 3 % less than the wheels' difference says, so
    // the encoders' heading runs ahead on every turn. A gyro of known scale sees the true turn, and the filter
    // learns kappa = -0.03 on the S-curve's turns; the estimated heading then follows the chassis'.
    let geometry = DriveGeometry::symmetric(0.051, 0.12);
    let n = EkfNoise { encoder_noise: 1e-9, bias_random_walk: 0.0, ..noise() };
    let prior = Priors { turn_scale_variance: 0.05f64.powi(2), ..priors(1e-10, 1e-10) };
    let (mut pose, mut filter, mut chassis) =
        (Pose::default(), FilterState::start(0.0, 1e-14, prior, n.count_travel), 0.0);
    for k in 0..300 {
        let (right, left) = if k < 150 { (0.1, 0.08) } else { (0.08, 0.1) };
        let turn = 0.97 * 0.051 * (right - left) / (2.0 * 0.12);
        chassis += turn;
        step(&mut pose, &mut filter, WheelSpeeds { right, left }, &geometry, turn, &n);
    }
    assert!((filter.turn_scale + 0.03).abs() < 5e-4, "kappa {}", filter.turn_scale);
    assert!((pose.theta - chassis).abs() < 1e-3, "heading {} against the chassis' {chassis}", pose.theta);
}

#[test]
fn the_transition_is_the_prediction_s_derivative() {
    // Central differences of the predicted pose against each state it depends on, at a turning sample with
    // every correction non-zero: a wrong entry of the transition would show here as a wrong gain, which the
    // estimates alone can hide when the gyro carries the heading.
    let filter = FilterState {
        radius_ratio: 0.004,
        turn_scale: -0.03,
        travel_scale: 0.01,
        quantisation: [2e-5, -3e-5],
        ..start()
    };
    let (theta, measured, half_track) = (0.7, [0.0061, 0.0042], 0.12);
    let pose_after = |theta: f64, f: &FilterState| {
        let m = Motion::predicted(theta, f, measured, half_track);
        [m.ds * m.heading.1, m.ds * m.heading.0, theta + m.turn]
    };
    let a = transition(&Motion::predicted(theta, &filter, measured, half_track));
    let h = 1e-7;
    let nudged = |state: usize, by: f64| {
        let mut f = filter;
        match state {
            RADIUS_RATIO => f.radius_ratio += by,
            TURN_SCALE => f.turn_scale += by,
            TRAVEL_SCALE => f.travel_scale += by,
            QUANTISATION_RIGHT => f.quantisation[0] += by,
            QUANTISATION_LEFT => f.quantisation[1] += by,
            _ => return pose_after(theta + by, &f),
        }
        pose_after(theta, &f)
    };
    for state in [THETA, RADIUS_RATIO, QUANTISATION_RIGHT, QUANTISATION_LEFT, TURN_SCALE, TRAVEL_SCALE] {
        let (up, down) = (nudged(state, h), nudged(state, -h));
        for row in [X, Y, THETA] {
            let (numeric, analytic) = ((up[row] - down[row]) / (2.0 * h), a[(row, state)]);
            // The radius ratio's column takes the measured travel for the corrected one (q_r / d, 0.3 % here).
            let tolerance = if state == RADIUS_RATIO { 1e-2 * numeric.abs() } else { 1e-6 };
            assert!((numeric - analytic).abs() <= tolerance, "d{row}/d{state}: {analytic} against {numeric}");
        }
    }
}
