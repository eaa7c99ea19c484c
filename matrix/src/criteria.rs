//! Pass criteria: an upper bound on named metrics. Defaults below; a spec's `[criteria]` overrides them one by
//! one (`= inf` turns one off) and may bound any other metric.

use crate::error::SpecError;
use agv_sim::Metrics;

/// Defaults (m, rad): end within 2 cm and 0.05 rad of the goal, never 5 cm off the path, odometry within 5 cm.
pub const DEFAULT_CRITERIA: [(&str, f64); 4] = [
    ("final_goal_distance", 0.02),
    ("final_heading_error", 0.05),
    ("max_lateral_error", 0.05),
    ("final_position_drift", 0.05),
];

/// Upper bounds on metrics, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Criteria(pub Vec<(String, f64)>);

impl Criteria {
    /// The defaults overridden by `table` (metric name = bound).
    pub(crate) fn from_table(table: &toml::Table) -> Result<Criteria, SpecError> {
        let mut bounds: Vec<(String, f64)> = DEFAULT_CRITERIA.iter().map(|(n, b)| (n.to_string(), *b)).collect();
        let names = Metrics::names();
        for (name, value) in table {
            if !names.contains(&name.as_str()) {
                return Err(SpecError::field(
                    format!("criteria: `{name}`"),
                    format!("is not a metric; metrics: {}", names.join(", ")),
                ));
            }
            let bound = super::keys::number(value)
                .ok_or_else(|| SpecError::field(format!("criteria: `{name}`"), "must be a number"))?;
            if bound.is_nan() || bound < 0.0 {
                return Err(SpecError::field(format!("criteria: `{name}`"), format!("must be >= 0, got {bound}")));
            }
            match bounds.iter_mut().find(|(n, _)| n == name) {
                Some(slot) => slot.1 = bound,
                None => bounds.push((name.clone(), bound)),
            }
        }
        Ok(Criteria(bounds))
    }

    /// The first criterion on a running maximum that `row` already breaks, said as why the case stops: what
    /// follows cannot bring the maximum back under its bound.
    pub fn broken_at(&self, row: &agv_sim::Sample) -> Option<String> {
        self.0.iter().find_map(|(name, bound)| {
            agv_sim::metrics::running_maximum(name, row).filter(|v| v > bound).map(|v| {
                format!("stopped early at t = {} s: {name} is {v:.6}, above its bound {bound}", row.control.time)
            })
        })
    }

    /// The names of the criteria that `metrics` fails (empty: it passes).
    pub fn failed(&self, metrics: &Metrics) -> Vec<String> {
        self.0
            .iter()
            .filter(|(name, bound)| !(metrics.get(name).is_some_and(|v| v <= *bound)))
            .map(|(n, _)| n.clone())
            .collect()
    }
}
