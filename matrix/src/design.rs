//! From the axes to the cases' assignments: full grid, one at a time, Latin hypercube, scrambled Sobol.
//! The same spec and seed always give the same assignments, in the same order.

use super::spec::{Axis, Design, Spec};
use crate::error::SpecError;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Values given to scenario keys by one case, in axis order.
pub type Assignments = Vec<(String, toml::Value)>;

/// Largest number of cases a design may expand to unless the spec's `max_cases` (`--max-cases`) raises it:
/// a design is refused, before anything is made, above this.
pub const DEFAULT_MAX_CASES: usize = 10_000_000;

fn level(axis: &Axis, index: usize) -> Assignments {
    axis.keys.iter().cloned().zip(axis.levels[index].iter().cloned()).collect()
}

/// The axis' assignment at the unit coordinate `u` in [0, 1): a point of its interval, or one of its levels.
fn at_unit(axis: &Axis, u: f64) -> Assignments {
    match axis.continuous {
        Some(interval) => vec![(axis.keys[0].clone(), toml::Value::Float(interval.at(u)))],
        None => level(axis, ((u * axis.levels.len() as f64) as usize).min(axis.levels.len() - 1)),
    }
}

/// The full design's case `k`: the mixed-radix digits of k, the last axis varying fastest.
fn full_case(axes: &[Axis], mut k: usize) -> Assignments {
    let mut indices = vec![0; axes.len()];
    for (slot, axis) in indices.iter_mut().zip(axes).rev() {
        *slot = k % axis.levels.len();
        k /= axis.levels.len();
    }
    axes.iter().zip(&indices).flat_map(|(a, &i)| level(a, i)).collect()
}

/// The one-at-a-time design's case `k`: the base (no assignment), then each axis' levels in turn.
fn one_at_a_time_case(axes: &[Axis], k: usize) -> Assignments {
    let mut rest = k;
    if rest == 0 {
        return Vec::new();
    }
    rest -= 1;
    for axis in axes {
        if rest < axis.levels.len() {
            return level(axis, rest);
        }
        rest -= axis.levels.len();
    }
    unreachable!("case {k} is past the design's count")
}

/// The Latin hypercube's cases in order: one shuffled stratum order per axis (held, `samples` indices an
/// axis), then a jitter inside each stratum drawn case by case.
fn latin_hypercube(axes: &[Axis], samples: usize, seed: u64) -> impl Iterator<Item = Assignments> + '_ {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let strata: Vec<Vec<usize>> = axes
        .iter()
        .map(|_| {
            let mut order: Vec<usize> = (0..samples).collect();
            order.shuffle(&mut rng);
            order
        })
        .collect();
    (0..samples).map(move |i| {
        axes.iter()
            .zip(&strata)
            .flat_map(|(axis, order)| at_unit(axis, (order[i] as f64 + rng.random::<f64>()) / samples as f64))
            .collect()
    })
}

/// The scrambled Sobol design's case `i`.
fn sobol_case(axes: &[Axis], i: usize, seed: u64) -> Assignments {
    let seed = (seed as u32) ^ ((seed >> 32) as u32);
    axes.iter()
        .enumerate()
        .flat_map(|(d, axis)| at_unit(axis, f64::from(sobol_burley::sample(i as u32, d as u32, seed))))
        .collect()
}

/// How many cases the spec's design has, counted without making them (saturating: a count past u128 is as
/// refused as any other above the limit).
pub fn count(spec: &Spec) -> u128 {
    match spec.design {
        Design::Full => spec.axes.iter().fold(1u128, |n, a| n.saturating_mul(a.levels.len() as u128)),
        Design::OneAtATime => 1 + spec.axes.iter().map(|a| a.levels.len() as u128).sum::<u128>(),
        Design::LatinHypercube | Design::Sobol => spec.samples as u128,
    }
}

/// How many cases the spec runs for its design: its cells times their replicates (saturating).
pub fn case_count(spec: &Spec) -> u128 {
    count(spec).saturating_mul(spec.replicates.count as u128)
}

/// The assignments of every cell of the spec's design, in order, made one at a time as they are taken (only
/// the Latin hypercube holds its stratum orders). A design of more than the spec's `max_cases` cases
/// (replicates counted) is refused before any case is made.
pub fn stream(spec: &Spec) -> Result<Box<dyn Iterator<Item = Assignments> + Send + '_>, SpecError> {
    let (count, cases) = (count(spec), case_count(spec));
    if cases > spec.max_cases as u128 {
        return Err(SpecError::field(
            format!("the {:?} design", spec.design),
            format!(
                "it has {cases} cases, more than the limit of {}: shrink the spec, or raise the limit with --max-cases",
                spec.max_cases
            ),
        ));
    }
    let (axes, count) = (&spec.axes, count as usize);
    Ok(match spec.design {
        Design::Full => Box::new((0..count).map(move |k| full_case(axes, k))),
        Design::OneAtATime => Box::new((0..count).map(move |k| one_at_a_time_case(axes, k))),
        Design::LatinHypercube => Box::new(latin_hypercube(axes, spec.samples, spec.seed)),
        Design::Sobol => Box::new((0..count).map(move |i| sobol_case(axes, i, spec.seed))),
    })
}

/// The assignments of every case of the spec's design, in order (see [`stream`]).
pub fn expand(spec: &Spec) -> Result<Vec<Assignments>, SpecError> {
    Ok(stream(spec)?.collect())
}
