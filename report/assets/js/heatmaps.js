// ---- heatmaps ------------------------------------------------------------------------------------------

const heat = { pair: 0, metric: null, slice: {} };

/// What the pass share of a cell is: with replicates, the cell's pass probability over its runs.
const PASS_LABEL = DATA.summary?.replicates ? "P(pass)" : "pass rate";

/// The pairs of axes with a heatmap, as the report pairs them (more than one level each).
function heatPairs() {
  return DATA.pairs;
}

/// An empty sum of cells, as the report's `cells` count them.
function emptyCount() {
  return { cases: 0, passed: 0, unfinished: 0, ids: [], worst: DATA.metrics.map(() => null) };
}

/// `total` plus the counts of one of the report's cells.
function addCount(total, cell) {
  total.cases += cell.cases;
  total.passed += cell.passed;
  total.unfinished += cell.unfinished;
  total.ids.push(...cell.ids.slice(0, Math.max(0, DATA.cell_ids - total.ids.length)));
  cell.worst.forEach((v, m) => {
    if (v !== null && (total.worst[m] === null || v > total.worst[m])) total.worst[m] = v;
  });
}

/// Per cell (ix, iy) of axes (a, b), `cells[iy][ix]`: the sum of the report's design cells (counted in Rust, one
/// per design point) at those levels that match the slice of the other axes. Unsliced, it is the report's
/// `heatmaps` grid; a report too large to keep its design cells has only the grids, and no slice.
function heatCells(a, b) {
  const nx = DATA.axes[a].levels.length,
    ny = DATA.axes[b].levels.length;
  const cells = Array.from({ length: ny }, () => Array.from({ length: nx }, emptyCount));
  if (DATA.cells === null) {
    const grid = DATA.heatmaps.find((h) => h.x === a && h.y === b).cells;
    grid.forEach((column, ix) => column.forEach((cell, iy) => addCount(cells[iy][ix], cell)));
    return cells;
  }
  for (const cell of DATA.cells) {
    const lv = cell.levels;
    if (lv[a] !== null && lv[b] !== null && inSlice(lv)) addCount(cells[lv[b]][lv[a]], cell);
  }
  return cells;
}

/// Whether the levels `lv` (one per axis) match the slice of the other axes that the heatmap shows.
function inSlice(lv) {
  return Object.entries(heat.slice).every(([axis, level]) => level === "" || lv[axis] === Number(level));
}

/// A cell's colour: its pass rate, or the worst (largest) value of the metric over its cases.
function cellValue(count, metric) {
  if (count.cases === 0) return null;
  if (metric === PASS_RATE) return count.passed / count.cases;
  return count.worst[metricIndex(metric)];
}

function cellText(a, b, ix, iy, count, metric) {
  const more = count.cases - count.ids.length;
  const ids = count.ids.join(", ") + (more > 0 ? `, … (+${more})` : "");
  const value = cellValue(count, metric);
  const shown =
    metric === PASS_RATE
      ? `${PASS_LABEL}: ` + (value === null ? "-" : percent(value))
      : `worst ${metricLabel(metric)}: ${number(value)}`;
  return [
    `${DATA.axes[a].name} = ${DATA.axes[a].levels[ix]}`,
    `${DATA.axes[b].name} = ${DATA.axes[b].levels[iy]}`,
    `<b>${count.cases} cases</b>, ${count.passed} pass` +
      (count.unfinished ? `, ${count.unfinished} did not finish` : ""),
    shown,
    ids,
  ].join("<br>");
}

/// The colour scale of a heatmap: red to green for the pass rate; for a metric with a criterion, greens up to
/// its bound and reds beyond, so that the envelope shows; Viridis for any other metric.
function colouring(z, metric) {
  if (metric === PASS_RATE) {
    return {
      colorscale: "RdYlGn",
      zmin: 0,
      zmax: 1,
      colorbar: { title: { text: PASS_LABEL, side: "right" }, tickformat: ".0%" },
    };
  }
  const title = { text: metricLabel(metric), side: "right" };
  const criterion = DATA.criteria.find((c) => c[0] === metric);
  const values = z.flat().filter((v) => v !== null);
  if (!criterion || !isFinite(criterion[1]) || values.length === 0)
    return { colorscale: "Viridis", colorbar: { title } };
  const bound = criterion[1];
  const zmin = Math.min(0, ...values),
    zmax = Math.max(bound * 1.0001, ...values);
  const at = (bound - zmin) / (zmax - zmin);
  const colorscale = [
    [0, "#1a7f37"],
    [at, "#c2e699"],
    [at, "#fdae61"],
    [1, "#b2182b"],
  ];
  title.text += ` (criterion ≤ ${number(bound)})`;
  return {
    colorscale,
    zmin,
    zmax,
    colorbar: { title, tickvals: [zmin, bound, zmax], ticktext: [number(zmin), number(bound), number(zmax)] },
  };
}

function drawHeatmap() {
  const pairs = heatPairs();
  const [a, b] = pairs[heat.pair];
  const cells = heatCells(a, b);
  const metric = heat.metric;
  const z = cells.map((line) => line.map((count) => cellValue(count, metric)));
  const text = cells.map((line, iy) => line.map((count, ix) => cellText(a, b, ix, iy, count, metric)));
  const xs = DATA.axes[a].levels.map((_, i) => i),
    ys = DATA.axes[b].levels.map((_, i) => i);
  const traces = [
    {
      type: "heatmap",
      x: xs,
      y: ys,
      z,
      text,
      hovertemplate: "%{text}<extra></extra>",
      hoverongaps: false,
      ...colouring(z, metric),
    },
  ];
  const line = DATA.boundary_lines.find((l) => l.x === a && l.y === b);
  if (line) {
    traces.push({
      type: "scatter",
      mode: "lines+markers",
      name: "boundary: " + DATA.boundary_axis,
      x: line.points.map((p) => p[0]),
      y: line.points.map((p) => p[1]),
      line: { color: "white", width: 3, dash: "dash" },
      marker: { color: "white", size: 7 },
      hovertemplate: "boundary: largest passing " + DATA.boundary_axis + "<extra></extra>",
    });
  }
  const axis = (i) => {
    // At most about 15 labels: every step-th level.
    const levels = DATA.axes[i].levels,
      step = Math.ceil(levels.length / 15);
    const ticks = levels.map((_, k) => k).filter((k) => k % step === 0);
    return {
      title: { text: shortName(i) },
      tickmode: "array",
      tickvals: ticks,
      ticktext: ticks.map((k) => levels[k]),
      zeroline: false,
      showgrid: false,
    };
  };
  const layout = {
    margin: { l: 110, r: 20, t: 30, b: 70 },
    xaxis: axis(a),
    yaxis: axis(b),
    showlegend: Boolean(line),
    legend: { orientation: "h", y: 1.08 },
    hoverlabel: { align: "left" },
  };
  const div = document.getElementById("heatmap");
  Plotly.react(div, traces, layout, PLOT_CONFIG);
  div.removeAllListeners && div.removeAllListeners("plotly_click");
  // A page past its rows has no table to list a cell's cases in.
  if (DATA.rows_left_out === 0) {
    div.on("plotly_click", (event) => {
      const p = event.points.find((q) => q.curveNumber === 0);
      if (p) filterToCell(a, b, p.x, p.y);
    });
  }
  drawSliceControls(a, b);
}

function drawSliceControls(a, b) {
  const box = document.getElementById("heat-slice");
  box.replaceChildren();
  const others = DATA.axes
    .map((axis, i) => [axis, i])
    .filter(([axis, i]) => i !== a && i !== b && axis.levels.length > 1);
  if (others.length > 0 && DATA.cells === null) {
    box.append(el("span", { class: "note" }, "The design has too many cells for slices: each cell is over all."));
    return;
  }
  for (const [axis, i] of others) {
    const options = [["", "worst over all"], ...axis.levels.map((l, k) => [String(k), l])];
    box.append(
      el("label", {}, axis.name + " "),
      select(`slice-${i}`, options, heat.slice[i] ?? "", (v) => {
        heat.slice[i] = v;
        drawHeatmap();
      }),
    );
  }
}

function heatmapSection() {
  const pairs = heatPairs();
  if (pairs.length === 0)
    return section(
      "heatmaps",
      "Heatmaps",
      el("p", { class: "note" }, "No two axes with more than one value: no heatmap."),
    );
  heat.metric = DATA.heatmap_metric;
  const metricOptions = [[PASS_RATE, PASS_LABEL], ...DATA.metrics.map((m) => [m.name, metricLabel(m.name)])];
  const controls = el(
    "div",
    { class: "controls" },
    el("label", {}, "axes"),
    select(
      "heat-pair",
      pairs.map(([a, b], i) => [String(i), `${DATA.axes[a].name} × ${DATA.axes[b].name}`]),
      "0",
      (v) => {
        heat.pair = Number(v);
        heat.slice = {};
        drawHeatmap();
      },
    ),
    el("label", {}, "colour"),
    select("heat-metric", metricOptions, heat.metric, (v) => {
      heat.metric = v;
      drawHeatmap();
    }),
    el("span", { id: "heat-slice", class: "controls" }),
  );
  const note = el(
    "p",
    { class: "note" },
    "Each cell: the worst value over the cases in it (over every value of the other axes, or the slice picked). " +
      (DATA.rows_left_out ? "Hover for its cases." : "Hover for its cases, click to list them in the table.") +
      (DATA.sampled ? " A sampled design's values are counted in five equal bins." : ""),
  );
  return section("heatmaps", "Heatmaps", controls, note, el("div", { id: "heatmap", class: "plot" }));
}
