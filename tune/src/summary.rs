//! What `agv tune` says as it goes and at its end, as lines of text.

use crate::search::{Evaluation, TuneReport};

/// A search's progress as `agv tune` tells it: a line per evaluation, with the best objective so far among the
/// evaluations of every case (a raced point's objective is the bound that dropped it, not a result).
#[derive(Debug)]
pub struct Progress {
    count: usize,
    budget: usize,
    best: f64,
}

impl Progress {
    /// Before the first of `budget` evaluations.
    pub fn new(budget: usize) -> Self {
        Progress { count: 0, budget, best: f64::INFINITY }
    }

    /// Counts `evaluation`, and gives its line.
    pub fn line(&mut self, evaluation: &Evaluation) -> String {
        self.count += 1;
        if !evaluation.raced {
            self.best = self.best.min(evaluation.objective);
        }
        evaluation.progress_line(self.count, self.budget, self.best)
    }
}

impl Evaluation {
    /// The progress line of evaluation `count` of `budget`, with the best objective so far.
    pub fn progress_line(&self, count: usize, budget: usize, best: f64) -> String {
        let point: Vec<String> = self.point.iter().map(|(k, v)| format!("{k} = {v:.4}")).collect();
        format!(
            "agv tune: evaluation {count}/{budget}: pass {:.1} %, worst goal distance {:.4} m, longest mission \
             {:.2} s ({}); best objective {best:.6}",
            100.0 * self.pass_rate,
            self.worst_final_goal_distance,
            self.worst_mission_time,
            point.join(", ")
        )
    }
}

impl TuneReport {
    /// The summary: the given and the tuned gains' pass rates and longest missions, and the held-out matrix's.
    pub fn summary_lines(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "given: {:.1} % pass, longest mission {:.2} s; tuned: {:.1} % pass, longest mission {:.2} s",
            100.0 * self.paper_pass_rate,
            self.paper.worst_mission_time,
            100.0 * self.tuned_pass_rate,
            self.tuned.worst_mission_time
        )];
        if let Some((paper, tuned)) = &self.holdout {
            lines.push(format!(
                "held out: paper {:.1} %, tuned {:.1} %",
                100.0 * paper.pass_rate,
                100.0 * tuned.pass_rate
            ));
        }
        lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn evaluation(objective: f64, raced: bool) -> Evaluation {
        Evaluation {
            point: vec![("controller.k2".to_string(), 100.0)],
            cases: if raced { 13 } else { 100 },
            pass_rate: 1.0 - objective,
            worst_final_goal_distance: 0.01,
            worst_mission_time: 44.1,
            objective,
            raced,
        }
    }

    /// A raced point's bound, lower than every full evaluation's objective, is not shown as the best.
    #[test]
    fn the_best_so_far_is_of_full_evaluations_only() {
        let mut progress = Progress::new(3);
        assert!(progress.line(&evaluation(0.05, false)).ends_with("best objective 0.050000"));
        let raced = progress.line(&evaluation(0.03, true));
        assert!(raced.starts_with("agv tune: evaluation 2/3: pass 97.0 %"), "{raced}");
        assert!(raced.ends_with("best objective 0.050000"), "{raced}");
        assert!(progress.line(&evaluation(0.04, false)).ends_with("best objective 0.040000"));
    }
}
