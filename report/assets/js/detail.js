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
    const verdict =
      b === undefined
        ? ""
        : row[ROW.failed].includes(m.name)
          ? el("span", { class: "fail" }, "fails ≤ " + number(b))
          : el("span", { class: "pass" }, "meets ≤ " + number(b));
    return el(
      "tr",
      {},
      el("td", {}, metricLabel(m.name)),
      el("td", { class: "num" }, number(v)),
      el("td", {}, verdict),
    );
  });
  const values = DATA.keys.map((k, i) => [k, row[ROW.values][i]]);
  const outcome = passes(row)
    ? el("span", { class: "pass" }, "pass")
    : el("span", { class: "fail" }, "fail: " + (row[ROW.failed].join(", ") || row[ROW.status]));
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
        keyValueTable([
          ["status", row[ROW.status]],
          ["hash", row[ROW.hash]],
          ["kind", row[ROW.boundary] ? "boundary search" : "design"],
          ...(row[ROW.message] ? [["message", row[ROW.message]]] : []),
        ]),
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
    const left = DATA.trajectories_left_out
      ? ` (${DATA.trajectories_left_out} kept trajectories were left out of the page: see trajectories/)`
      : "";
    return el(
      "p",
      { class: "note", id: "detail-trajectory" },
      "No trajectory of this case in the page: run the matrix with --keep-trajectories failing or all" + left + ".",
    );
  }
  const col = Object.fromEntries(DATA.trajectory_columns.map((c, i) => [c, t[i]]));
  const box = el("div", { class: "grid2", id: "detail-trajectory" });
  // Each plot: its name, its lines [label, x, y], its axes' titles and whether x and y share a scale.
  const overTime = (name, yTitle, lines) => {
    return [name, lines.map(([label, y]) => [label, col.t, y]), "t (s)", yTitle, false];
  };
  const path = [
    ["reference", col.x_ref, col.y_ref],
    ["true", col.x, col.y],
    ["estimate", col.x_est, col.y_est],
  ];
  const plots = [
    ["path", path, "x (m)", "y (m)", true],
    overTime("errors", "e1, e2 (m); e3 (rad)", [["e1", col.e1], ["e2", col.e2], ["e3 (rad)", col.e3]]),
    overTime("drift", "drift", [
      ["position drift (m)", col.position_drift],
      ["heading drift (rad)", col.heading_drift],
    ]),
  ];
  // Drawn once the boxes are in the page, so that plotly can measure them.
  requestAnimationFrame(() => {
    for (const [name, lines, xTitle, yTitle, equal] of plots) {
      const div = document.getElementById("trajectory-" + name);
      const traces = lines.map(([label, x, y]) => ({ type: "scatter", mode: "lines", name: label, x, y }));
      const yaxis = equal ? { title: { text: yTitle }, scaleanchor: "x" } : { title: { text: yTitle } };
      Plotly.newPlot(
        div,
        traces,
        {
          margin: { l: 70, r: 10, t: 30, b: 50 },
          title: { text: name },
          xaxis: { title: { text: xTitle } },
          yaxis,
          legend: { orientation: "h", y: -0.25 },
        },
        PLOT_CONFIG,
      );
    }
  });
  for (const [name] of plots) box.append(el("div", { id: "trajectory-" + name, class: "plot" }));
  return box;
}

function detailSection() {
  return section(
    "detail",
    "Case detail",
    el(
      "div",
      { id: "detail-body" },
      el("p", { class: "note" }, "Click a case in the table, a heatmap's list or the scatter."),
    ),
  );
}
