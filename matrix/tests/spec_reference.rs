//! The book's spec reference (book/src/matrix/spec.md) against the parser: each table of keys there is the
//! set of keys that the parser accepts at that level, the metrics' table is `Metrics`' names and units in
//! order, and the page's example is a valid spec.

use agv_matrix::spec::Spec;
use std::collections::BTreeSet;

fn page() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../book/src/matrix/spec.md");
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The rows of the first table under the heading `## heading`: each row's cells, without the header.
fn table_rows(page: &str, heading: &str) -> Vec<Vec<String>> {
    let start = page.find(&format!("\n## {heading}\n")).unwrap_or_else(|| panic!("spec.md has no `## {heading}`"));
    let section = &page[start + heading.len() + 5..];
    let section = &section[..section.find("\n## ").unwrap_or(section.len())];
    let rows: Vec<Vec<String>> = section
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| l.trim_matches('|').split(" | ").map(|c| c.trim().to_string()).collect())
        .collect();
    assert!(!rows.is_empty(), "spec.md's `## {heading}` has no table");
    rows
}

/// The keys of a section's table: its first column, without the backticks.
fn documented(page: &str, heading: &str) -> BTreeSet<String> {
    table_rows(page, heading).iter().map(|row| row[0].trim_matches('`').to_string()).collect()
}

/// The keys the parser accepts in the table where `spec` puts the unknown key `zzz`, read from its refusal
/// ("unknown field `zzz`, expected one of `a`, `b`, ...").
fn accepted(spec: &str) -> BTreeSet<String> {
    let message = Spec::from_toml(spec).expect_err("a spec with an unknown key is refused").to_string();
    let expected = message.split_once("expected").unwrap_or_else(|| panic!("no key list in: {message}")).1;
    let keys: BTreeSet<String> =
        expected.split('`').skip(1).step_by(2).map(str::to_string).filter(|k| !k.contains(' ')).collect();
    assert!(!keys.is_empty(), "no keys in: {message}");
    keys
}

#[test]
fn every_table_of_keys_is_what_the_parser_accepts() {
    let page = page();
    let levels = [
        ("Top-level keys", "zzz = 1\n"),
        ("`[axes.KEY]`", "[axes.\"controller.k1\"]\nzzz = 1\n"),
        ("`range` and `log_range`", "[axes.\"controller.k1\"]\nrange = { zzz = 1 }\n"),
        ("`[[linked]]`", "[[linked]]\nzzz = 1\n"),
        ("`[boundary]`", "[boundary]\nzzz = 1\n"),
    ];
    for (heading, spec) in levels {
        assert_eq!(documented(&page, heading), accepted(spec), "spec.md's `{heading}` against the parser");
    }
}

#[test]
fn the_metrics_table_is_the_metric_list() {
    let rows = table_rows(&page(), "`[criteria]`");
    let documented: Vec<(String, String)> =
        rows.iter().map(|row| (row[0].trim_matches('`').to_string(), row[1].clone())).collect();
    let metrics: Vec<(String, String)> = agv_sim::Metrics::names()
        .into_iter()
        .map(|name| (name.to_string(), agv_sim::Metrics::unit(name).unwrap().to_string()))
        .collect();
    assert_eq!(documented, metrics);
}

/// The page shows docs/matrix/example.toml (by mdBook's include), which is a valid spec.
#[test]
fn the_pages_example_is_a_valid_spec() {
    assert!(page().contains("{{#include ../../../docs/matrix/example.toml}}"), "spec.md includes the example");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/matrix/example.toml");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let spec = Spec::from_toml(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    assert_eq!(spec.axes.len(), 3);
    let drift = spec.criteria.0.iter().find(|(metric, _)| metric == "final_position_drift");
    assert!(drift.is_none_or(|(_, bound)| bound.is_infinite()), "inf turns a criterion off: {drift:?}");
}
