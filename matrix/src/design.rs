//! From the axes to the cases' assignments: full grid, one at a time, Latin hypercube, scrambled Sobol.
//! The same spec and seed always give the same assignments, in the same order.

use super::spec::{Axis, Design, Spec};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Values given to scenario keys by one case, in axis order.
pub type Assignments = Vec<(String, toml::Value)>;

/// Largest number of cases a design may expand to.
pub const MAX_CASES: usize = 1_000_000;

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

fn full(axes: &[Axis]) -> Result<Vec<Assignments>, String> {
    let count = axes.iter().try_fold(1usize, |n, a| n.checked_mul(a.levels.len()).filter(|&n| n <= MAX_CASES));
    let count = count.ok_or(format!("the full design has more than {MAX_CASES} cases"))?;
    let mut cases = Vec::with_capacity(count);
    for mut k in 0..count {
        // Mixed-radix digits of k, the last axis varying fastest.
        let mut indices = vec![0; axes.len()];
        for (slot, axis) in indices.iter_mut().zip(axes).rev() {
            *slot = k % axis.levels.len();
            k /= axis.levels.len();
        }
        cases.push(axes.iter().zip(&indices).flat_map(|(a, &i)| level(a, i)).collect());
    }
    Ok(cases)
}

fn one_at_a_time(axes: &[Axis]) -> Vec<Assignments> {
    let mut cases = vec![Vec::new()];
    for axis in axes {
        cases.extend((0..axis.levels.len()).map(|i| level(axis, i)));
    }
    cases
}

fn latin_hypercube(axes: &[Axis], samples: usize, seed: u64) -> Vec<Assignments> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // One shuffled stratum order per axis, then a jitter inside each stratum.
    let strata: Vec<Vec<usize>> = axes
        .iter()
        .map(|_| {
            let mut order: Vec<usize> = (0..samples).collect();
            order.shuffle(&mut rng);
            order
        })
        .collect();
    (0..samples)
        .map(|i| {
            axes.iter()
                .zip(&strata)
                .flat_map(|(axis, order)| at_unit(axis, (order[i] as f64 + rng.random::<f64>()) / samples as f64))
                .collect()
        })
        .collect()
}

fn sobol(axes: &[Axis], samples: usize, seed: u64) -> Vec<Assignments> {
    let seed = (seed as u32) ^ ((seed >> 32) as u32);
    (0..samples)
        .map(|i| {
            axes.iter()
                .enumerate()
                .flat_map(|(d, axis)| at_unit(axis, f64::from(sobol_burley::sample(i as u32, d as u32, seed))))
                .collect()
        })
        .collect()
}

/// The assignments of every case of the spec's design, in order.
pub fn expand(spec: &Spec) -> Result<Vec<Assignments>, String> {
    if spec.samples > MAX_CASES {
        return Err(format!("samples = {} is more than {MAX_CASES}", spec.samples));
    }
    Ok(match spec.design {
        Design::Full => full(&spec.axes)?,
        Design::OneAtATime => one_at_a_time(&spec.axes),
        Design::LatinHypercube => latin_hypercube(&spec.axes, spec.samples, spec.seed),
        Design::Sobol => sobol(&spec.axes, spec.samples, spec.seed),
    })
}
