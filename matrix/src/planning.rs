//! A spec's cases, in order: the design's cells each made as it is taken (streamed) or all at once, each
//! cell's replicates one after the other. The driver, the steps and the tuner all take their cases from here.

use crate::case::{design_id, Case};
use crate::design;
use crate::error::SpecError;
use crate::spec::Spec;

/// The design's cases, in order, each made as it is taken, each cell's replicates one after the other; an error
/// is a case whose scenario is refused.
pub fn design_cases(spec: &Spec) -> Result<impl Iterator<Item = Result<Case, SpecError>> + '_, SpecError> {
    let count = design::count(spec) as usize;
    let assignments = design::stream(spec)?;
    let reps = spec.replicates;
    Ok(assignments.enumerate().flat_map(move |(i, a)| {
        let cell = Case::of_spec(design_id(i, count), spec, a);
        (0..reps.count).map(move |r| cell.clone().map(|c| c.replicate(r, &reps, &spec.engine_tag)))
    }))
}

/// The design's cases, in order, all at once (see [`design_cases`]).
pub fn plan(spec: &Spec) -> Result<Vec<Case>, SpecError> {
    design_cases(spec)?.collect()
}

/// The design's cases all at once when the boundary search needs them (it looks across cells), else none:
/// they stream, made one at a time.
pub fn held_design(spec: &Spec) -> Result<Option<Vec<Case>>, SpecError> {
    spec.boundary.is_some().then(|| plan(spec)).transpose()
}

/// The design's cases: those held, or made one at a time.
pub fn cases_of<'a>(
    spec: &'a Spec,
    held: Option<&'a [Case]>,
) -> Result<Box<dyn Iterator<Item = Result<Case, SpecError>> + Send + 'a>, SpecError> {
    Ok(match held {
        Some(cases) => Box::new(cases.iter().cloned().map(Ok)),
        None => Box::new(design_cases(spec)?),
    })
}
