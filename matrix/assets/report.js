// report.html: the views of a matrix, a tune or a calibration, drawn from the JSON in #agv-data with the
// embedded plotly.js. Nothing here fetches anything: the page works offline, opened from disk.
"use strict";

const DATA = JSON.parse(document.getElementById("agv-data").textContent);
const PLOT_CONFIG = { displaylogo: false, responsive: true };
const PASS_RATE = "pass_rate";

// ---- small helpers -------------------------------------------------------------------------------------

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") node.className = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  for (const c of children.flat()) node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return node;
}

function number(v) {
  if (v === null || v === undefined || v === "") return "";
  if (typeof v !== "number") return String(v);
  if (!isFinite(v)) return String(v);
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e-3 && a < 1e5 ? String(Number(v.toPrecision(4))) : v.toExponential(3);
}

function percent(share) {
  return (100 * share).toFixed(1) + " %";
}

function select(id, options, value, onchange) {
  const s = el("select", { id });
  for (const [v, label] of options) s.append(el("option", { value: v }, label));
  if (value !== undefined) s.value = value;
  s.addEventListener("change", () => onchange(s.value));
  return s;
}

function section(id, title, ...children) {
  document.getElementById("nav").append(el("a", { href: "#" + id }, title));
  return el("section", { id }, el("h2", {}, title), ...children);
}

function keyValueTable(rows) {
  return el("table", {}, el("tbody", {}, rows.map(([k, v]) => el("tr", {}, el("th", {}, k), el("td", {}, v)))));
}

// ---- the matrix ----------------------------------------------------------------------------------------

// A row of DATA.rows: [id, hash, boundary, levels, values, metrics, status, failed, message].
const ROW = { id: 0, hash: 1, boundary: 2, levels: 3, values: 4, metrics: 5, status: 6, failed: 7, message: 8 };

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
  const criteria = el(
    "table",
    { id: "criteria" },
    el("thead", {}, el("tr", {}, el("th", {}, "criterion"), el("th", {}, "bound"))),
    el("tbody", {}, DATA.criteria.map(([n, b]) => el("tr", {}, el("td", {}, metricLabel(n)), el("td", { class: "num" }, "≤ " + number(b))))),
  );
  const perAxis = s.per_axis.map((axis) =>
    el(
      "table",
      {},
      el("thead", {}, el("tr", {}, el("th", {}, axis.axis), el("th", {}, "cases"), el("th", {}, "pass rate"))),
      el("tbody", {}, axis.levels.map((l) => el("tr", {}, el("td", {}, l.value), el("td", { class: "num" }, l.cases), el("td", { class: "num" }, percent(l.pass_rate))))),
    ),
  );
  const worst = el(
    "table",
    {},
    el("thead", {}, el("tr", {}, el("th", {}, "worst cases"), el("th", {}, metricLabel(DATA.heatmap_metric)), el("th", {}, "status"), el("th", {}, "failed"))),
    el("tbody", {}, s.worst.map((w) => el("tr", {}, el("td", {}, caseLink(w.id)), el("td", { class: "num" }, number(w.value)), el("td", {}, w.status), el("td", {}, w.failed_criteria.join(", "))))),
  );
  return section(
    "summary",
    "Summary",
    el("p", {}, `agv ${s.version}, ${s.design} design. A case passes when it ran to the end and meets every criterion.`),
    cards,
    el("h3", {}, "Criteria"),
    criteria,
    el("h3", {}, "Pass rate per axis value"),
    el("div", { class: "grid2" }, perAxis),
    el("h3", {}, "Worst cases"),
    worst,
  );
}

function caseLink(id) {
  return el("a", { href: "#case=" + id, onclick: (e) => { e.preventDefault(); showCase(id); } }, id);
}

/// An axis's name short enough for a plot's axis title: a linked axis by its first key.
function shortName(i) {
  const keys = DATA.axes[i].keys;
  return keys.length > 1 ? `${keys[0]} (+${keys.length - 1} linked)` : keys[0];
}

// ---- heatmaps ------------------------------------------------------------------------------------------

const heat = { pair: 0, metric: null, slice: {} };

function heatPairs() {
  const multi = DATA.axes.map((a, i) => [a, i]).filter(([a]) => a.levels.length > 1).map(([, i]) => i);
  const pairs = [];
  for (let n = 0; n < multi.length; n++) for (let m = n + 1; m < multi.length; m++) pairs.push([multi[n], multi[m]]);
  return pairs;
}

/// Per cell (ix, iy) of axes (a, b): the design's cases in it that match the slice of the other axes.
function heatCells(a, b) {
  const nx = DATA.axes[a].levels.length, ny = DATA.axes[b].levels.length;
  const cells = Array.from({ length: ny }, () => Array.from({ length: nx }, () => []));
  for (const row of DATA.rows) {
    if (row[ROW.boundary]) continue;
    const lv = row[ROW.levels];
    if (lv[a] === null || lv[b] === null) continue;
    let inSlice = true;
    for (const [axis, level] of Object.entries(heat.slice)) if (level !== "" && lv[axis] !== Number(level)) inSlice = false;
    if (inSlice) cells[lv[b]][lv[a]].push(row);
  }
  return cells;
}

/// A cell's colour: its pass rate, or the worst (largest) value of the metric over its cases.
function cellValue(rows, metric) {
  if (rows.length === 0) return null;
  if (metric === PASS_RATE) return rows.filter(passes).length / rows.length;
  let worst = null;
  for (const r of rows) {
    const v = metricOf(r, metric);
    if (v !== null && (worst === null || v > worst)) worst = v;
  }
  return worst;
}

function cellText(a, b, ix, iy, rows, metric) {
  const passed = rows.filter(passes).length;
  const ids = rows.slice(0, 8).map((r) => r[ROW.id]).join(", ") + (rows.length > 8 ? `, … (+${rows.length - 8})` : "");
  const value = cellValue(rows, metric);
  const shown = metric === PASS_RATE ? "pass rate: " + (value === null ? "-" : percent(value)) : `worst ${metricLabel(metric)}: ${number(value)}`;
  const unfinished = rows.filter((r) => r[ROW.status] !== "ok").length;
  return [
    `${DATA.axes[a].name} = ${DATA.axes[a].levels[ix]}`,
    `${DATA.axes[b].name} = ${DATA.axes[b].levels[iy]}`,
    `<b>${rows.length} cases</b>, ${passed} pass` + (unfinished ? `, ${unfinished} did not finish` : ""),
    shown,
    ids,
  ].join("<br>");
}

function drawHeatmap() {
  const pairs = heatPairs();
  const [a, b] = pairs[heat.pair];
  const cells = heatCells(a, b);
  const metric = heat.metric;
  const z = cells.map((line) => line.map((rows) => cellValue(rows, metric)));
  const text = cells.map((line, iy) => line.map((rows, ix) => cellText(a, b, ix, iy, rows, metric)));
  const xs = DATA.axes[a].levels.map((_, i) => i), ys = DATA.axes[b].levels.map((_, i) => i);
  const traces = [{
    type: "heatmap", x: xs, y: ys, z, text, hovertemplate: "%{text}<extra></extra>", hoverongaps: false,
    colorscale: metric === PASS_RATE ? "RdYlGn" : "Viridis",
    reversescale: false, zmin: metric === PASS_RATE ? 0 : undefined, zmax: metric === PASS_RATE ? 1 : undefined,
    colorbar: { title: { text: metricLabel(metric), side: "right" } },
  }];
  const line = DATA.boundary_lines.find((l) => l.x === a && l.y === b);
  if (line) {
    traces.push({
      type: "scatter", mode: "lines+markers", name: "boundary: " + DATA.boundary_axis,
      x: line.points.map((p) => p[0]), y: line.points.map((p) => p[1]),
      line: { color: "white", width: 3, dash: "dash" }, marker: { color: "white", size: 7 },
      hovertemplate: "boundary: largest passing " + DATA.boundary_axis + "<extra></extra>",
    });
  }
  const axis = (i) => {
    // At most about 15 labels: every step-th level.
    const levels = DATA.axes[i].levels, step = Math.ceil(levels.length / 15);
    const ticks = levels.map((_, k) => k).filter((k) => k % step === 0);
    return { title: { text: shortName(i) }, tickmode: "array", tickvals: ticks, ticktext: ticks.map((k) => levels[k]), zeroline: false, showgrid: false };
  };
  const layout = {
    margin: { l: 110, r: 20, t: 30, b: 70 }, xaxis: axis(a), yaxis: axis(b),
    showlegend: Boolean(line), legend: { orientation: "h", y: 1.08 }, hoverlabel: { align: "left" },
  };
  const div = document.getElementById("heatmap");
  Plotly.react(div, traces, layout, PLOT_CONFIG);
  div.removeAllListeners && div.removeAllListeners("plotly_click");
  div.on("plotly_click", (event) => {
    const p = event.points.find((q) => q.curveNumber === 0);
    if (p) filterToCell(a, b, p.x, p.y);
  });
  drawSliceControls(a, b);
}

function drawSliceControls(a, b) {
  const box = document.getElementById("heat-slice");
  box.replaceChildren();
  DATA.axes.forEach((axis, i) => {
    if (i === a || i === b || axis.levels.length < 2) return;
    const options = [["", "worst over all"], ...axis.levels.map((l, k) => [String(k), l])];
    box.append(el("label", {}, axis.name + " "), select(`slice-${i}`, options, heat.slice[i] ?? "", (v) => { heat.slice[i] = v; drawHeatmap(); }));
  });
}

function heatmapSection() {
  const pairs = heatPairs();
  if (pairs.length === 0) return section("heatmaps", "Heatmaps", el("p", { class: "note" }, "No two axes with more than one value: no heatmap."));
  heat.metric = DATA.heatmap_metric;
  const metricOptions = [[PASS_RATE, "pass rate"], ...DATA.metrics.map((m) => [m.name, metricLabel(m.name)])];
  const controls = el(
    "div",
    { class: "controls" },
    el("label", {}, "axes"),
    select("heat-pair", pairs.map(([a, b], i) => [String(i), `${DATA.axes[a].name} × ${DATA.axes[b].name}`]), "0", (v) => { heat.pair = Number(v); heat.slice = {}; drawHeatmap(); }),
    el("label", {}, "colour"),
    select("heat-metric", metricOptions, heat.metric, (v) => { heat.metric = v; drawHeatmap(); }),
    el("span", { id: "heat-slice", class: "controls" }),
  );
  const note = el("p", { class: "note" }, "Each cell: the worst value over the cases in it (over every value of the other axes, or the slice picked). Hover for its cases, click to list them in the table." + (DATA.sampled ? " A sampled design's values are counted in five equal bins." : ""));
  return section("heatmaps", "Heatmaps", controls, note, el("div", { id: "heatmap", class: "plot" }));
}

// ---- scatter -------------------------------------------------------------------------------------------

const scatter = { x: "0", y: null, colour: null };

function axisValue(row, i) {
  const axis = DATA.axes[i];
  const text = axis.keys.map((k) => row[ROW.values][DATA.keys.indexOf(k)]).join(", ");
  const v = Number(text);
  return text !== "" && isFinite(v) ? v : text;
}

function colourAxisDefault() {
  const i = DATA.axes.findIndex((a) => a.keys.some((k) => k === "controller.estimator" || k === "controller.gain_schedule"));
  return i >= 0 ? "axis:" + i : "pass";
}

function drawScatter() {
  const rows = DATA.rows;
  const xAxis = scatter.x.startsWith("m:") ? null : Number(scatter.x);
  const xOf = (r) => (xAxis === null ? metricOf(r, scatter.x.slice(2)) : axisValue(r, xAxis));
  const groupOf = (r) => {
    if (scatter.colour === "pass") return passes(r) ? "pass" : "fail";
    const i = Number(scatter.colour.slice(5));
    return DATA.axes[i].name + " = " + axisValue(r, i);
  };
  const groups = new Map();
  for (const r of rows) {
    const g = groupOf(r);
    if (!groups.has(g)) groups.set(g, []);
    groups.get(g).push(r);
  }
  const traces = [...groups.entries()].map(([name, rs]) => ({
    type: "scatter", mode: "markers", name, x: rs.map(xOf), y: rs.map((r) => metricOf(r, scatter.y)),
    text: rs.map((r) => r[ROW.id]), hovertemplate: "%{text}: %{y}<extra>%{fullData.name}</extra>",
    marker: { size: 6, opacity: 0.75 },
  }));
  const bound = DATA.criteria.find((c) => c[0] === scatter.y);
  const shapes = bound && isFinite(bound[1]) ? [{ type: "line", xref: "paper", x0: 0, x1: 1, y0: bound[1], y1: bound[1], line: { color: "#c62828", dash: "dot" } }] : [];
  const xTitle = xAxis === null ? metricLabel(scatter.x.slice(2)) : DATA.axes[xAxis].name;
  const layout = { margin: { l: 80, r: 20, t: 20, b: 60 }, xaxis: { title: { text: xTitle } }, yaxis: { title: { text: metricLabel(scatter.y) } }, shapes, legend: { orientation: "h", y: -0.2 } };
  const div = document.getElementById("scatter");
  Plotly.react(div, traces, layout, PLOT_CONFIG);
  div.removeAllListeners && div.removeAllListeners("plotly_click");
  div.on("plotly_click", (event) => showCase(event.points[0].text));
}

function scatterSection() {
  scatter.y = DATA.heatmap_metric;
  scatter.colour = colourAxisDefault();
  const xOptions = [...DATA.axes.map((a, i) => [String(i), a.name]), ...DATA.metrics.map((m) => ["m:" + m.name, metricLabel(m.name)])];
  const colourOptions = [["pass", "pass / fail"], ...DATA.axes.map((a, i) => ["axis:" + i, a.name])];
  const controls = el(
    "div",
    { class: "controls" },
    el("label", {}, "x"), select("scatter-x", xOptions, scatter.x, (v) => { scatter.x = v; drawScatter(); }),
    el("label", {}, "y"), select("scatter-y", DATA.metrics.map((m) => [m.name, metricLabel(m.name)]), scatter.y, (v) => { scatter.y = v; drawScatter(); }),
    el("label", {}, "colour"), select("scatter-colour", colourOptions, scatter.colour, (v) => { scatter.colour = v; drawScatter(); }),
  );
  return section("scatter-section", "One axis against one metric", controls, el("p", { class: "note" }, "Every case; the dotted line is the metric's criterion. Click a point for its case."), el("div", { id: "scatter", class: "plot" }));
}

// ---- the case table ------------------------------------------------------------------------------------

const table = { sort: null, descending: false, filters: {}, status: "", pass: "", cell: null, page: 0, allMetrics: false };
const PAGE_ROWS = 100;

/// The table's columns: [label, value of a row, numeric].
function columns() {
  const metrics = table.allMetrics ? DATA.metrics.map((m) => m.name) : preferredMetrics();
  return [
    ["id", (r) => r[ROW.id], false],
    ...DATA.keys.map((k, i) => [k, (r) => { const v = r[ROW.values][i]; const n = Number(v); return v !== "" && isFinite(n) ? n : v; }, DATA.rows.every((r) => r[ROW.values][i] === "" || isFinite(Number(r[ROW.values][i])))]),
    ...metrics.map((m) => [metricLabel(m), (r) => metricOf(r, m), true]),
    ["status", (r) => r[ROW.status], false],
    ["pass", (r) => (passes(r) ? "pass" : "fail"), false],
    ["failed criteria", (r) => r[ROW.failed].join(", "), false],
  ];
}

/// A column filter: `>0.02`, `<=1e-3`, `0.01..0.05` or `=0.3` on numbers; a substring on text.
function matches(value, filter, numeric) {
  filter = filter.trim();
  if (filter === "") return true;
  if (numeric) {
    const range = filter.match(/^(-?[\d.e+-]+)\s*\.\.\s*(-?[\d.e+-]+)$/i);
    if (range) return value !== null && value >= Number(range[1]) && value <= Number(range[2]);
    const cmp = filter.match(/^(<=|>=|<|>|=)\s*(-?[\d.e+-]+)$/i);
    if (cmp) {
      if (value === null) return false;
      const b = Number(cmp[2]);
      return { "<": value < b, ">": value > b, "<=": value <= b, ">=": value >= b, "=": value === b }[cmp[1]];
    }
  }
  return String(value ?? "").toLowerCase().includes(filter.toLowerCase());
}

function visibleRows() {
  const cols = columns();
  let rows = DATA.rows.filter((r) => {
    if (table.status && r[ROW.status] !== table.status) return false;
    if (table.pass && (passes(r) ? "pass" : "fail") !== table.pass) return false;
    if (table.cell && !table.cell.ids.has(r[ROW.id])) return false;
    return cols.every(([label, value, numeric]) => matches(value(r), table.filters[label] || "", numeric));
  });
  if (table.sort !== null) {
    const col = cols.find((c) => c[0] === table.sort);
    if (col) {
      const value = col[1];
      const sign = table.descending ? -1 : 1;
      rows = rows.map((r, i) => [value(r), i, r]).sort((p, q) => {
        const [a, b] = [p[0], q[0]];
        if (a === b) return p[1] - q[1];
        if (a === null || a === "") return 1;
        if (b === null || b === "") return -1;
        return (a < b ? -1 : 1) * sign;
      }).map((t) => t[2]);
    }
  }
  return rows;
}

function drawTable() {
  const cols = columns();
  const rows = visibleRows();
  const pages = Math.max(1, Math.ceil(rows.length / PAGE_ROWS));
  table.page = Math.min(table.page, pages - 1);
  const shown = rows.slice(table.page * PAGE_ROWS, (table.page + 1) * PAGE_ROWS);
  const head = el("tr", {}, cols.map(([label]) => {
    const cls = "sortable" + (table.sort === label ? (table.descending ? " sorted-desc" : " sorted-asc") : "");
    return el("th", { class: cls, "data-column": label, onclick: () => sortBy(label) }, label);
  }));
  const filters = el("tr", {}, cols.map(([label, , numeric]) => {
    const input = el("input", { type: "search", "data-filter": label, placeholder: numeric ? ">0.02, a..b" : "contains", value: table.filters[label] || "" });
    input.addEventListener("change", () => { table.filters[label] = input.value; table.page = 0; drawTable(); });
    return el("th", {}, input);
  }));
  const body = el("tbody", {}, shown.map((r) => el(
    "tr",
    { "data-case": r[ROW.id], onclick: () => showCase(r[ROW.id]) },
    cols.map(([label, value, numeric]) => {
      const v = value(r);
      const cls = label === "pass" ? (v === "pass" ? "pass" : "fail") : numeric ? "num" : "";
      return el("td", { class: cls }, numeric ? number(v) : v);
    }),
  )));
  document.getElementById("cases-table").replaceChildren(el("thead", {}, head, filters), body);
  const first = rows.length === 0 ? 0 : table.page * PAGE_ROWS + 1;
  document.getElementById("cases-count").textContent = `${rows.length} of ${DATA.rows.length} cases; rows ${first}–${table.page * PAGE_ROWS + shown.length}`;
  document.getElementById("cases-prev").disabled = table.page === 0;
  document.getElementById("cases-next").disabled = table.page >= pages - 1;
  const chip = document.getElementById("cases-cell");
  chip.replaceChildren();
  if (table.cell) chip.append(el("span", { class: "chip" }, table.cell.label + " ", el("button", { title: "show every cell", onclick: () => { table.cell = null; drawTable(); } }, "×")));
}

function sortBy(label) {
  table.descending = table.sort === label ? !table.descending : false;
  table.sort = label;
  drawTable();
}

function filterToCell(a, b, ix, iy) {
  const rows = heatCells(a, b)[iy][ix];
  const label = `${DATA.axes[a].name} = ${DATA.axes[a].levels[ix]}, ${DATA.axes[b].name} = ${DATA.axes[b].levels[iy]}`;
  table.cell = { label, ids: new Set(rows.map((r) => r[ROW.id])) };
  table.page = 0;
  drawTable();
  document.getElementById("cases").scrollIntoView();
}

function casesSection() {
  const statuses = [...new Set(DATA.rows.map((r) => r[ROW.status]))].sort();
  const controls = el(
    "div",
    { class: "controls" },
    el("label", {}, "status"), select("filter-status", [["", "any"], ...statuses.map((s) => [s, s])], "", (v) => { table.status = v; table.page = 0; drawTable(); }),
    el("label", {}, "outcome"), select("filter-pass", [["", "any"], ["pass", "pass"], ["fail", "fail"]], "", (v) => { table.pass = v; table.page = 0; drawTable(); }),
    el("label", {}, el("input", { type: "checkbox", id: "all-metrics", onchange: (e) => { table.allMetrics = e.target.checked; drawTable(); } }), " every metric"),
    el("span", { id: "cases-cell" }),
    el("button", { id: "cases-prev", onclick: () => { table.page--; drawTable(); } }, "◀"),
    el("button", { id: "cases-next", onclick: () => { table.page++; drawTable(); } }, "▶"),
    el("span", { id: "cases-count" }),
  );
  const note = el("p", { class: "note" }, "Click a header to sort (again to reverse). Filters: text contains; numbers `>0.02`, `<=1e-3`, `=0.3` or `0.01..0.05`. Click a row for the case.");
  return section("cases", "Cases", controls, note, el("div", { class: "table-wrap" }, el("table", { id: "cases-table" })));
}

// ---- a case's detail -----------------------------------------------------------------------------------

function reproduce(row) {
  const id = row[ROW.id];
  if (!passes(row) || row[ROW.boundary]) return `agv simulate --scenario cases/${id}.toml`;
  return `agv matrix case . ${id} > cases/${id}.toml && agv simulate --scenario cases/${id}.toml`;
}

function showCase(id) {
  const row = DATA.rows.find((r) => r[ROW.id] === id);
  const box = document.getElementById("detail-body");
  if (!row) {
    box.replaceChildren(el("p", {}, `No case ${id} in this report.`));
    return;
  }
  document.querySelectorAll("#cases-table tr.selected").forEach((tr) => tr.classList.remove("selected"));
  const tr = document.querySelector(`#cases-table tr[data-case="${id}"]`);
  if (tr) tr.classList.add("selected");
  const bounds = new Map(DATA.criteria);
  const metricRows = DATA.metrics.map((m, i) => {
    const v = row[ROW.metrics] ? row[ROW.metrics][i] : null;
    const b = bounds.get(m.name);
    const verdict = b === undefined ? "" : row[ROW.failed].includes(m.name) ? el("span", { class: "fail" }, "fails ≤ " + number(b)) : el("span", { class: "pass" }, "meets ≤ " + number(b));
    return el("tr", {}, el("td", {}, metricLabel(m.name)), el("td", { class: "num" }, number(v)), el("td", {}, verdict));
  });
  const values = DATA.keys.map((k, i) => [k, row[ROW.values][i]]);
  const outcome = passes(row) ? el("span", { class: "pass" }, "pass") : el("span", { class: "fail" }, "fail: " + (row[ROW.failed].join(", ") || row[ROW.status]));
  box.replaceChildren(
    el("h3", { id: "detail-title" }, `Case ${id} `, outcome),
    el("pre", { id: "detail-command", title: "reproduce, from the matrix folder" }, reproduce(row)),
    trajectoryPlots(id),
    el(
      "div",
      { class: "grid2" },
      el(
        "div",
        {},
        keyValueTable([["status", row[ROW.status]], ["hash", row[ROW.hash]], ["kind", row[ROW.boundary] ? "boundary search" : "design"], ...(row[ROW.message] ? [["message", row[ROW.message]]] : [])]),
        el("h3", {}, "Scenario: the spec's base with these values"),
        keyValueTable(values),
        el("details", {}, el("summary", {}, "the base scenario"), el("pre", {}, DATA.base)),
      ),
      el("div", {}, el("table", { id: "detail-metrics" }, el("tbody", {}, metricRows))),
    ),
  );
  document.getElementById("detail").scrollIntoView();
  history.replaceState(null, "", "#case=" + id);
}

function trajectoryPlots(id) {
  const t = DATA.trajectories[id];
  if (!t) {
    const left = DATA.trajectories_left_out ? ` (${DATA.trajectories_left_out} kept trajectories were left out of the page: see trajectories/)` : "";
    return el("p", { class: "note", id: "detail-trajectory" }, "No trajectory of this case in the page: run the matrix with --keep-trajectories failing or all" + left + ".");
  }
  const col = Object.fromEntries(DATA.trajectory_columns.map((c, i) => [c, t[i]]));
  const box = el("div", { class: "grid2", id: "detail-trajectory" });
  const plots = [
    ["path", [["reference", col.x_ref, col.y_ref], ["true", col.x, col.y], ["estimate", col.x_est, col.y_est]], "x (m)", "y (m)", true],
    ["errors", [["e1", col.t, col.e1], ["e2", col.t, col.e2], ["e3 (rad)", col.t, col.e3]], "t (s)", "e1, e2 (m); e3 (rad)", false],
    ["drift", [["position drift (m)", col.t, col.position_drift], ["heading drift (rad)", col.t, col.heading_drift]], "t (s)", "drift", false],
  ];
  // Drawn once the boxes are in the page, so that plotly can measure them.
  requestAnimationFrame(() => {
    for (const [name, lines, xTitle, yTitle, equal] of plots) {
      const div = document.getElementById("trajectory-" + name);
      const traces = lines.map(([label, x, y]) => ({ type: "scatter", mode: "lines", name: label, x, y }));
      const yaxis = equal ? { title: { text: yTitle }, scaleanchor: "x" } : { title: { text: yTitle } };
      Plotly.newPlot(div, traces, { margin: { l: 70, r: 10, t: 30, b: 50 }, title: { text: name }, xaxis: { title: { text: xTitle } }, yaxis, legend: { orientation: "h", y: -0.25 } }, PLOT_CONFIG);
    }
  });
  for (const [name] of plots) box.append(el("div", { id: "trajectory-" + name, class: "plot" }));
  return box;
}

function detailSection() {
  return section("detail", "Case detail", el("div", { id: "detail-body" }, el("p", { class: "note" }, "Click a case in the table, a heatmap's list or the scatter.")));
}

function matrixPage(app) {
  if (DATA.rows_left_out > 0) {
    const note = `This matrix has ${DATA.rows_left_out} cases, more than the ${DATA.max_rows} a page holds: its heatmaps and case table are left out. cases.csv, report.md and the heatmap PNGs have them all.`;
    app.append(matrixSummary(), section("cases", "Cases", el("p", { class: "note", id: "rows-left-out" }, note)));
    return;
  }
  app.append(matrixSummary(), heatmapSection(), scatterSection(), casesSection(), detailSection());
  if (heatPairs().length) drawHeatmap();
  drawScatter();
  drawTable();
  const m = location.hash.match(/^#case=(.+)$/);
  if (m) showCase(decodeURIComponent(m[1]));
}

// ---- agv tune ------------------------------------------------------------------------------------------

function tunePage(app) {
  const r = DATA;
  const gains = el("table", {}, el("tbody", {}, r.best.map(([k, v], i) => el("tr", {}, el("th", {}, k), el("td", { class: "num" }, number(r.paper.point[i] ? r.paper.point[i][1] : null)), el("td", { class: "num" }, number(v))))));
  gains.prepend(el("thead", {}, el("tr", {}, el("th", {}, "key"), el("th", {}, "given"), el("th", {}, "tuned"))));
  const rates = [["tune matrix", percent(r.paper_pass_rate), percent(r.tuned_pass_rate)]];
  if (r.holdout) rates.push(["held-out matrix", percent(r.holdout[0].pass_rate), percent(r.holdout[1].pass_rate)]);
  const rateTable = el("table", { id: "tune-rates" }, el("thead", {}, el("tr", {}, el("th", {}, "pass rate"), el("th", {}, "given gains"), el("th", {}, "tuned gains"))), el("tbody", {}, rates.map((row) => el("tr", {}, row.map((c) => el("td", {}, c))))));
  app.append(
    section("tune-summary", "Gains", el("p", {}, `CMA-ES, seed ${r.seed}, ${r.history.length} of ${r.budget} evaluations.`), gains, el("h3", {}, "Pass rates"), rateTable),
    section("convergence", "Convergence", el("div", { id: "convergence-plot", class: "plot" })),
  );
  const n = r.history.map((_, i) => i + 1);
  let best = -Infinity;
  const bestSoFar = r.history.map((e) => (best = Math.max(best, e.pass_rate)));
  Plotly.newPlot("convergence-plot", [
    { type: "scatter", mode: "markers", name: "pass rate", x: n, y: r.history.map((e) => e.pass_rate), text: r.history.map((e) => e.point.map(([k, v]) => `${k} = ${number(v)}`).join("<br>")), hovertemplate: "evaluation %{x}: %{y:.1%}<br>%{text}<extra></extra>" },
    { type: "scatter", mode: "lines", name: "best so far", x: n, y: bestSoFar },
    { type: "scatter", mode: "markers", name: "worst final goal distance (m)", x: n, y: r.history.map((e) => (isFinite(e.worst_final_goal_distance) ? e.worst_final_goal_distance : null)), yaxis: "y2", marker: { symbol: "x" } },
  ], { margin: { l: 70, r: 70, t: 20, b: 50 }, xaxis: { title: { text: "evaluation" } }, yaxis: { title: { text: "pass rate" }, tickformat: ".0%", range: [0, 1.05] }, yaxis2: { title: { text: "worst final goal distance (m)" }, overlaying: "y", side: "right", type: "log" }, legend: { orientation: "h", y: -0.2 } }, PLOT_CONFIG);
}

// ---- agv calibrate -------------------------------------------------------------------------------------

function calibrationPage(app) {
  const c = DATA;
  const mm = (v) => (1e3 * v).toFixed(1) + " mm";
  app.append(
    section("calibration-summary", "UMBmark", keyValueTable([
      ["E_max,syst before", mm(c.e_max_syst_before)], ["E_max,syst after", mm(c.e_max_syst_after)], ["reduction", c.reduction.toFixed(1) + "×"],
      ["wheel radius right (m)", number(c.wheel_radius_right)], ["wheel radius left (m)", number(c.wheel_radius_left)], ["half track (m)", number(c.half_track)],
      ["path drift before", mm(c.path_drift_before)], ["path drift after", mm(c.path_drift_after)], ["runs per direction", c.runs_per_direction], ["passes", c.passes.length],
    ])),
    section("returns", "Return position errors", el("div", { id: "returns-plot", class: "plot" })),
  );
  const cloud = (bench, dir, label, symbol) => [
    { type: "scatter", mode: "markers", name: `${label} ${dir}`, x: bench[dir].errors.map((e) => 1e3 * e[0]), y: bench[dir].errors.map((e) => 1e3 * e[1]), marker: { symbol, size: 8 } },
    { type: "scatter", mode: "markers", name: `${label} ${dir} centre`, x: [1e3 * bench[dir].centre[0]], y: [1e3 * bench[dir].centre[1]], marker: { symbol: "cross", size: 14 } },
  ];
  Plotly.newPlot("returns-plot", [...cloud(c.before, "cw", "before", "circle-open"), ...cloud(c.before, "ccw", "before", "square-open"), ...cloud(c.after, "cw", "after", "circle"), ...cloud(c.after, "ccw", "after", "square")],
    { margin: { l: 70, r: 20, t: 20, b: 50 }, xaxis: { title: { text: "x error (mm)" } }, yaxis: { title: { text: "y error (mm)" }, scaleanchor: "x" } }, PLOT_CONFIG);
}

// ---- start ---------------------------------------------------------------------------------------------

const app = document.getElementById("app");
document.getElementById("loading").remove();
({ matrix: matrixPage, tune: tunePage, calibration: calibrationPage })[document.body.dataset.kind](app);
