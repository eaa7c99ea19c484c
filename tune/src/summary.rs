//! What `agv tune` says as it goes and at its end, as lines of text.

use crate::search::{Evaluation, TuneReport};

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
