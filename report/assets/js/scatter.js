// ---- scatter -------------------------------------------------------------------------------------------

const scatter = { x: "0", y: null, colour: null };

function axisValue(row, i) {
  const axis = DATA.axes[i];
  return numberOrText(axis.keys.map((k) => row[ROW.values][DATA.keys.indexOf(k)]).join(", "));
}

function colourAxisDefault() {
  const i = DATA.axes.findIndex((a) =>
    a.keys.some((k) => k === "controller.estimator" || k === "controller.gain_schedule"),
  );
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
    type: "scatter",
    mode: "markers",
    name,
    x: rs.map(xOf),
    y: rs.map((r) => metricOf(r, scatter.y)),
    text: rs.map((r) => r[ROW.id]),
    hovertemplate: "%{text}: %{y}<extra>%{fullData.name}</extra>",
    marker: { size: 6, opacity: 0.75 },
  }));
  const bound = DATA.criteria.find((c) => c[0] === scatter.y);
  const shapes =
    bound && isFinite(bound[1])
      ? [
          {
            type: "line",
            xref: "paper",
            x0: 0,
            x1: 1,
            y0: bound[1],
            y1: bound[1],
            line: { color: "#c62828", dash: "dot" },
          },
        ]
      : [];
  const xTitle = xAxis === null ? metricLabel(scatter.x.slice(2)) : DATA.axes[xAxis].name;
  const layout = {
    margin: { l: 80, r: 20, t: 20, b: 60 },
    xaxis: { title: { text: xTitle } },
    yaxis: { title: { text: metricLabel(scatter.y) } },
    shapes,
    legend: { orientation: "h", y: -0.2 },
  };
  const div = document.getElementById("scatter");
  Plotly.react(div, traces, layout, PLOT_CONFIG);
  div.removeAllListeners && div.removeAllListeners("plotly_click");
  div.on("plotly_click", (event) => showCase(event.points[0].text));
}

function scatterSection() {
  scatter.y = DATA.heatmap_metric;
  scatter.colour = colourAxisDefault();
  const xOptions = [
    ...DATA.axes.map((a, i) => [String(i), a.name]),
    ...DATA.metrics.map((m) => ["m:" + m.name, metricLabel(m.name)]),
  ];
  const colourOptions = [["pass", "pass / fail"], ...DATA.axes.map((a, i) => ["axis:" + i, a.name])];
  const controls = el(
    "div",
    { class: "controls" },
    el("label", {}, "x"),
    select("scatter-x", xOptions, scatter.x, (v) => {
      scatter.x = v;
      drawScatter();
    }),
    el("label", {}, "y"),
    select(
      "scatter-y",
      DATA.metrics.map((m) => [m.name, metricLabel(m.name)]),
      scatter.y,
      (v) => {
        scatter.y = v;
        drawScatter();
      },
    ),
    el("label", {}, "colour"),
    select("scatter-colour", colourOptions, scatter.colour, (v) => {
      scatter.colour = v;
      drawScatter();
    }),
  );
  return section(
    "scatter-section",
    "One axis against one metric",
    controls,
    el("p", { class: "note" }, "Every case; the dotted line is the metric's criterion. Click a point for its case."),
    el("div", { id: "scatter", class: "plot" }),
  );
}
