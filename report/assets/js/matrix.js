// ---- the matrix ----------------------------------------------------------------------------------------

// A row of DATA.rows: [id, hash, boundary, levels, values, metrics, status, failed, message].
// A case row's fields by name, at the columns the page's data names (`row_columns`, written by the matrix's
// report/explorer.rs): the one place their order is set.
const ROW = Object.fromEntries((DATA.row_columns || []).map((name, i) => [name, i]));

function metricIndex(name) {
  return DATA.metrics.findIndex((m) => m.name === name);
}

function metricLabel(name) {
  if (name === PASS_RATE) return "pass rate";
  const m = DATA.metrics[metricIndex(name)];
  return m.unit === "1" ? m.name : `${m.name} (${m.unit})`;
}

function metricOf(row, name) {
  const metrics = row[ROW.metrics];
  return metrics ? metrics[metricIndex(name)] : null;
}

function passes(row) {
  return row[ROW.failed].length === 0;
}

/// The metrics a reader picks first: the criteria's, the heatmap metric, then the drift and |e3|.
function preferredMetrics() {
  const names = [DATA.heatmap_metric, ...DATA.criteria.map((c) => c[0]), "max_heading_error", "final_position_drift"];
  return [...new Set(names)].filter((n) => metricIndex(n) >= 0);
}

function matrixSummary() {
  const s = DATA.summary;
  const card = (value, label) => el("div", { class: "card" }, el("b", {}, value), el("span", {}, label));
  const cards = el(
    "div",
    { class: "cards" },
    card(percent(s.pass_rate), "pass rate"),
    card(`${s.passed} / ${s.cases}`, "cases passed"),
    card(s.ok, "ran to the end"),
    card(s.diverged, "diverged"),
    card(s.refused, "refused"),
    card(s.stopped || 0, "stopped early"),
    card(s.boundary_cases, "boundary cases"),
  );
  const num = (v) => el("td", { class: "num" }, v);
  const criteria = headedTable(
    { id: "criteria" },
    [el("th", {}, "criterion"), el("th", {}, "bound")],
    DATA.criteria.map(([n, b]) => [el("td", {}, metricLabel(n)), num("≤ " + number(b))]),
  );
  const perAxis = s.per_axis.map((axis) =>
    headedTable(
      {},
      [el("th", { class: "axis", title: axis.axis }, axis.axis), el("th", {}, "cases"), el("th", {}, "pass rate")],
      axis.levels.map((l) => [el("td", {}, l.value), num(l.cases), num(percent(l.pass_rate))]),
    ),
  );
  const worst = headedTable(
    {},
    ["worst cases", metricLabel(DATA.heatmap_metric), "status", "failed"].map((h) => el("th", {}, h)),
    s.worst.map((w) => [
      el("td", {}, caseLink(w.id)),
      num(number(w.value)),
      el("td", {}, w.status),
      el("td", {}, w.failed_criteria.join(", ")),
    ]),
  );
  return section(
    "summary",
    "Summary",
    el(
      "p",
      {},
      `agv ${s.version}, ${s.design} design. A case passes when it ran to the end and meets every criterion.`,
    ),
    cards,
    el("h3", {}, "Criteria"),
    criteria,
    el("h3", {}, "Pass rate per axis value"),
    el("div", { class: "grid2" }, perAxis),
    el("h3", {}, "Worst cases"),
    worst,
  );
}

/// A case's id that opens its detail; plain text on a page past its rows, which has no details.
function caseLink(id) {
  if (DATA.rows_left_out > 0) return el("span", {}, id);
  return el(
    "a",
    {
      href: "#case=" + id,
      onclick: (e) => {
        e.preventDefault();
        showCase(id);
      },
    },
    id,
  );
}

/// An axis's name short enough for a plot's axis title: a linked axis by its first key.
function shortName(i) {
  const keys = DATA.axes[i].keys;
  return keys.length > 1 ? `${keys[0]} (+${keys.length - 1} linked)` : keys[0];
}

function matrixPage(app) {
  if (DATA.rows_left_out > 0) {
    const note =
      `This matrix has ${DATA.rows_left_out} cases, more than the ${DATA.max_rows} a page holds: its case ` +
      "table, scatter and details are left out, and its heatmaps are over all of the other axes. cases.csv and " +
      "report.md have every case.";
    const cases = section("cases", "Cases", el("p", { class: "note", id: "rows-left-out" }, note));
    app.append(matrixSummary(), heatmapSection(), cases);
    if (heatPairs().length) drawHeatmap();
    return;
  }
  app.append(matrixSummary(), heatmapSection(), scatterSection(), casesSection(), detailSection());
  if (heatPairs().length) drawHeatmap();
  drawScatter();
  drawTable();
  const m = location.hash.match(/^#case=(.+)$/);
  if (m) showCase(decodeURIComponent(m[1]));
}
