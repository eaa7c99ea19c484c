//! report.md, in two parts around the list of failing cases, which streams from a file of its own.

use super::summary::Summary;
use crate::boundary::Bracket;
use crate::case::VERSION;
use std::fmt::Write as _;

/// The report up to the list of failing cases: the summary, criteria, pass rates, worst cases and boundary.
pub(super) fn head(s: &Summary, failing: usize) -> String {
    let mut md = String::new();
    let stopped = if s.stopped > 0 { format!(", {} stopped early", s.stopped) } else { String::new() };
    let _ = writeln!(
        md,
        "# Slip-robustness matrix\n\nagv {VERSION}, design `{}`: {} cases ({} ok, {} refused, {} \
        diverged{stopped}), {} pass ({:.1} %); {} boundary cases.\n",
        s.design,
        s.cases,
        s.ok,
        s.refused,
        s.diverged,
        s.passed,
        100.0 * s.pass_rate,
        s.boundary_cases
    );
    let _ = writeln!(md, "## Criteria (true values, m and rad)\n\n| metric | at most |\n| --- | --- |");
    for (name, bound) in &s.criteria {
        let _ = writeln!(md, "| `{name}` | {bound} |");
    }
    let _ = writeln!(md, "\n## Pass rate per axis value\n");
    for axis in &s.per_axis {
        let _ = writeln!(md, "| `{}` | cases | pass | rate |\n| --- | --- | --- | --- |", axis.axis);
        for l in &axis.levels {
            let _ = writeln!(md, "| {} | {} | {} | {:.0} % |", l.value, l.cases, l.passed, 100.0 * l.pass_rate);
        }
        md.push('\n');
    }
    let _ = writeln!(
        md,
        "## Worst cases by `{}`\n\n| case | value | status | failed |\n| --- | --- | --- | --- |",
        s.heatmap_metric
    );
    for w in &s.worst {
        let value = w.value.map_or("-".into(), |v| format!("{v:.6}"));
        let _ = writeln!(md, "| {} | {value} | {} | {} |", w.id, w.status, w.failed_criteria.join(", "));
    }
    boundary(&mut md, s);
    let _ =
        writeln!(md, "\n## Failing cases ({failing})\n\nEach reproduces, from this folder, with the command shown.\n");
    md
}

fn boundary(md: &mut String, s: &Summary) {
    if s.boundary.is_empty() {
        return;
    }
    let _ =
        writeln!(md, "\n## Failure boundary\n\n| cell | passes from | fails at | note |\n| --- | --- | --- | --- |");
    for b in &s.boundary {
        let cell = b.cell.iter().map(|(k, v)| format!("{k} = {v}")).collect::<Vec<_>>().join(", ");
        let (passing, failing) = match b.bracket {
            Bracket::Found { passing, failing } => (format!("{passing:.4}"), format!("{failing:.4}")),
            Bracket::AllPass => ("whole bracket".into(), "-".into()),
            Bracket::AllFail => ("-".into(), "whole bracket".into()),
        };
        let note =
            if b.non_monotone.is_empty() { String::new() } else { format!("non-monotone: {:?}", b.non_monotone) };
        let _ = writeln!(md, "| {cell} | {passing} | {failing} | {note} |");
    }
}

/// One line of the list of failing cases.
pub(super) fn failing_line(id: &str, failed: &[String]) -> String {
    format!("- {id} ({}): `agv simulate --scenario cases/{id}.toml`\n", failed.join(", "))
}

/// The report after the list of failing cases: the heatmaps and the spec.
pub(super) fn tail(spec_text: &str, heatmaps: &[String]) -> String {
    let mut md = String::new();
    if !heatmaps.is_empty() {
        let _ = writeln!(md, "\n## Heatmaps\n");
        for h in heatmaps {
            let _ = writeln!(md, "![{h}]({h})");
        }
    }
    let _ = writeln!(md, "\n## Spec\n\n```toml\n{}\n```", spec_text.trim_end());
    md
}
