//! The eta^3 segment: end conditions, coefficients against a direct solve, arc length against adaptive quadrature.

mod common;

use agv_controller::path::default_eta;
use agv_controller::ControllerParams;
use agv_controller::{spline::Eta3Segment, spline::SplineEnd, spline::SplineError};
use agv_core::Pose;
use common::Rng;
use nalgebra::{SMatrix, SVector};

/// The paper's path: A(0, 0, 0) to B(1.4, 1.4, pi/12), straight ends, default eta.
fn paper_segment() -> (Eta3Segment, SplineEnd, SplineEnd) {
    let p = ControllerParams::default();
    (Eta3Segment::new(p.start, p.goal, p.eta_or_default()).unwrap(), p.start, p.goal)
}

fn angle_diff(a: f64, b: f64) -> f64 {
    agv_core::angle::wrap_angle(a - b).abs()
}

fn assert_ends(seg: &Eta3Segment, a: &SplineEnd, b: &SplineEnd, tol: f64) {
    for (u, end) in [(0.0, a), (1.0, b)] {
        let (x, y) = seg.position(u);
        let scale = 1.0 + end.x.abs().max(end.y.abs());
        assert!(
            (x - end.x).abs() < tol * scale && (y - end.y).abs() < tol * scale,
            "position at u={u}: ({x}, {y}) vs {end:?}"
        );
        assert!(angle_diff(seg.heading(u), end.theta) < tol, "heading at u={u}: {} vs {}", seg.heading(u), end.theta);
        let k = seg.curvature(u);
        assert!(
            (k - end.curvature).abs() < tol * (1.0 + end.curvature.abs()),
            "curvature at u={u}: {k} vs {}",
            end.curvature
        );
        let dk = seg.curvature_rate(u);
        assert!(
            (dk - end.curvature_rate).abs() < tol * (1.0 + end.curvature_rate.abs()) * 10.0,
            "dkappa/ds at u={u}: {dk} vs {}",
            end.curvature_rate
        );
    }
}

#[test]
fn paper_path_meets_its_end_conditions() {
    let (seg, a, b) = paper_segment();
    assert_ends(&seg, &a, &b, 1e-9);
    // The length against a polyline of 20,000 chords, a lower bound that converges as the chords' number
    // squared: its gap is some 1e-10 m here, so 1e-8 m tells a wrong quadrature from the path's own length.
    let points: Vec<(f64, f64)> = (0..=20_000).map(|i| seg.position(i as f64 / 20_000.0)).collect();
    let polyline: f64 = points.windows(2).map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1)).sum();
    assert!((seg.length() - polyline).abs() < 1e-8, "{} against the polyline's {polyline}", seg.length());
}

/// The derivatives 0..3 that the end conditions prescribe, written from the definition (T-RO 2007, eq. 4-7).
fn prescribed(end: &SplineEnd, e_speed: f64, e_accel: f64, e_jerk: f64) -> [[f64; 2]; 4] {
    let t = [end.theta.cos(), end.theta.sin()];
    let n = [-end.theta.sin(), end.theta.cos()];
    let mut out = [[0.0; 2]; 4];
    for i in 0..2 {
        out[0][i] = [end.x, end.y][i];
        out[1][i] = e_speed * t[i];
        out[2][i] = e_accel * t[i] + e_speed * e_speed * end.curvature * n[i];
        out[3][i] =
            e_jerk * t[i] + (e_speed.powi(3) * end.curvature_rate + 3.0 * e_speed * e_accel * end.curvature) * n[i];
    }
    out
}

/// Solves the 8 conditions of each coordinate (16 in all) for the 8 + 8 coefficients with an LU decomposition.
fn direct_solve(a: &SplineEnd, b: &SplineEnd, eta: [f64; 6]) -> [[f64; 8]; 2] {
    let start = prescribed(a, eta[0], eta[2], eta[4]);
    let goal = prescribed(b, eta[1], eta[3], eta[5]);
    let mut m = SMatrix::<f64, 8, 8>::zeros();
    for j in 0..4 {
        for k in 0..8 {
            if k >= j {
                let falling: f64 = ((k - j + 1)..=k).map(|f| f as f64).product();
                m[(j, k)] = if k == j { falling } else { 0.0 };
                m[(4 + j, k)] = falling;
            }
        }
    }
    let lu = m.lu();
    let mut out = [[0.0; 8]; 2];
    for (c, coefficients) in out.iter_mut().enumerate() {
        let rhs = SVector::<f64, 8>::from_fn(|i, _| if i < 4 { start[i][c] } else { goal[i - 4][c] });
        let solution = lu.solve(&rhs).unwrap();
        coefficients.copy_from_slice(solution.as_slice());
    }
    out
}

/// An end pose with curvature and its rate, each uniform in a range around the paper's.
fn random_end(rng: &mut Rng) -> SplineEnd {
    SplineEnd {
        x: rng.range(-2.0, 2.0),
        y: rng.range(-2.0, 2.0),
        theta: rng.range(-3.1, 3.1),
        curvature: rng.range(-2.0, 2.0),
        curvature_rate: rng.range(-2.0, 2.0),
    }
}

#[test]
fn coefficients_match_a_direct_solve_on_random_cases() {
    let mut rng = Rng(7);
    let mut built = 0;
    for _ in 0..300 {
        let (a, b) = (random_end(&mut rng), random_end(&mut rng));
        let chord = a.pose().distance(&b.pose());
        let eta = [
            rng.range(0.5, 2.0) * chord,
            rng.range(0.5, 2.0) * chord,
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        ];
        let seg = match Eta3Segment::new(a, b, eta) {
            Ok(s) => s,
            Err(SplineError::Cusp { .. }) => continue,
            Err(e) => panic!("{e}"),
        };
        built += 1;
        let direct = direct_solve(&a, &b, eta);
        let (x, y) = seg.coefficients();
        for (ours, theirs) in [(x, &direct[0]), (y, &direct[1])] {
            for k in 0..8 {
                let scale = 1.0 + theirs[k].abs();
                assert!((ours[k] - theirs[k]).abs() < 1e-9 * scale, "a{k}: {} vs {}", ours[k], theirs[k]);
            }
        }
        // The end conditions themselves, wherever the segment is regular enough for heading and curvature.
        if seg.speed(0.0) > 1e-3 && seg.speed(1.0) > 1e-3 {
            assert_ends(&seg, &a, &b, 1e-9);
        }
    }
    assert!(built > 200, "only {built} of 300 random segments were regular");
}

/// Adaptive Simpson quadrature, independent of the Gauss-Legendre table under test.
fn adaptive_simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    fn simpson(f: &dyn Fn(f64) -> f64, a: f64, fa: f64, b: f64, fb: f64) -> (f64, f64, f64) {
        let m = 0.5 * (a + b);
        let fm = f(m);
        (m, fm, (b - a) / 6.0 * (fa + 4.0 * fm + fb))
    }
    #[allow(clippy::too_many_arguments)]
    fn recurse(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        fa: f64,
        b: f64,
        fb: f64,
        whole: f64,
        m: f64,
        fm: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let (lm, flm, left) = simpson(f, a, fa, m, fm);
        let (rm, frm, right) = simpson(f, m, fm, b, fb);
        let delta = left + right - whole;
        if depth == 0 || delta.abs() <= 15.0 * tol {
            return left + right + delta / 15.0;
        }
        recurse(f, a, fa, m, fm, left, lm, flm, tol / 2.0, depth - 1)
            + recurse(f, m, fm, b, fb, right, rm, frm, tol / 2.0, depth - 1)
    }
    let (fa, fb) = (f(a), f(b));
    let (m, fm, whole) = simpson(f, a, fa, b, fb);
    recurse(f, a, fa, b, fb, whole, m, fm, tol, 40)
}

#[test]
fn arc_length_agrees_with_adaptive_quadrature_to_1e_9() {
    let (paper, _, _) = paper_segment();
    let mut segments = vec![paper];
    let mut rng = Rng(11);
    while segments.len() < 20 {
        let a = SplineEnd {
            x: 0.0,
            y: 0.0,
            theta: rng.range(-3.0, 3.0),
            curvature: rng.range(-1.0, 1.0),
            curvature_rate: 0.0,
        };
        let b = SplineEnd {
            x: rng.range(-2.0, 2.0),
            y: rng.range(-2.0, 2.0),
            theta: rng.range(-3.0, 3.0),
            curvature: rng.range(-1.0, 1.0),
            curvature_rate: 0.0,
        };
        if let Ok(s) = Eta3Segment::new(a, b, default_eta(&a.pose(), &b.pose())) {
            segments.push(s);
        }
    }
    for seg in &segments {
        for u in [0.13, 0.5, 0.77, 1.0] {
            let reference = adaptive_simpson(&|v| seg.speed(v), 0.0, u, 1e-14);
            let ours = seg.arc_length(u);
            assert!(((ours - reference) / reference).abs() < 1e-9, "s({u}) = {ours} vs {reference}");
        }
        assert_eq!(seg.arc_length(1.0), seg.length());
    }
}

#[test]
fn arc_length_inverse_round_trips() {
    let (seg, _, _) = paper_segment();
    for i in 0..=200 {
        let s = seg.length() * i as f64 / 200.0;
        let u = seg.parameter_at(s);
        assert!((seg.arc_length(u) - s).abs() < 1e-12, "s = {s}: got back {}", seg.arc_length(u));
    }
    assert_eq!(seg.parameter_at(-1.0), 0.0);
    assert!((seg.parameter_at(1e9) - 1.0).abs() < 1e-15);
}

#[test]
fn cusp_is_refused() {
    // Straight along x, but asked to arrive heading backwards with a tiny end speed: the curve doubles back.
    let a = SplineEnd::straight(Pose::new(0.0, 0.0, 0.0));
    let b = SplineEnd::straight(Pose::new(1.0, 0.0, 0.0));
    let err = Eta3Segment::new(a, b, [1.0, 1.0, -60.0, 60.0, 0.0, 0.0]);
    assert!(matches!(err, Err(SplineError::Cusp { .. })), "{err:?}");
}
