// ---- agv tune ------------------------------------------------------------------------------------------

function tunePage(app) {
  const r = DATA;
  const gains = el(
    "table",
    {},
    el(
      "tbody",
      {},
      Object.entries(r.best).map(([k, v]) =>
        el(
          "tr",
          {},
          el("th", {}, k),
          el("td", { class: "num" }, number(r.paper.point[k] ?? null)),
          el("td", { class: "num" }, number(v)),
        ),
      ),
    ),
  );
  gains.prepend(el("thead", {}, el("tr", {}, el("th", {}, "key"), el("th", {}, "given"), el("th", {}, "tuned"))));
  const rates = [["tune matrix", percent(r.paper_pass_rate), percent(r.tuned_pass_rate)]];
  if (r.holdout) rates.push(["held-out matrix", percent(r.holdout[0].pass_rate), percent(r.holdout[1].pass_rate)]);
  const rateTable = el(
    "table",
    { id: "tune-rates" },
    el("thead", {}, el("tr", {}, el("th", {}, "pass rate"), el("th", {}, "given gains"), el("th", {}, "tuned gains"))),
    el(
      "tbody",
      {},
      rates.map((row) =>
        el(
          "tr",
          {},
          row.map((c) => el("td", {}, c)),
        ),
      ),
    ),
  );
  app.append(
    section(
      "tune-summary",
      "Gains",
      el("p", {}, `CMA-ES, seed ${r.seed}, ${r.history.length} of ${r.budget} evaluations.`),
      gains,
      el("h3", {}, "Pass rates"),
      rateTable,
    ),
    section("convergence", "Convergence", el("div", { id: "convergence-plot", class: "plot" })),
  );
  const n = r.history.map((_, i) => i + 1);
  let best = -Infinity;
  const bestSoFar = r.history.map((e) => (best = Math.max(best, e.pass_rate)));
  Plotly.newPlot(
    "convergence-plot",
    [
      {
        type: "scatter",
        mode: "markers",
        name: "pass rate",
        x: n,
        y: r.history.map((e) => e.pass_rate),
        text: r.history.map((e) =>
          Object.entries(e.point)
            .map(([k, v]) => `${k} = ${number(v)}`)
            .join("<br>"),
        ),
        hovertemplate: "evaluation %{x}: %{y:.1%}<br>%{text}<extra></extra>",
      },
      { type: "scatter", mode: "lines", name: "best so far", x: n, y: bestSoFar },
      {
        type: "scatter",
        mode: "markers",
        name: "worst final goal distance (m)",
        x: n,
        y: r.history.map((e) => (isFinite(e.worst_final_goal_distance) ? e.worst_final_goal_distance : null)),
        yaxis: "y2",
        marker: { symbol: "x" },
      },
    ],
    {
      margin: { l: 70, r: 70, t: 20, b: 50 },
      xaxis: { title: { text: "evaluation" } },
      yaxis: { title: { text: "pass rate" }, tickformat: ".0%", range: [0, 1.05] },
      yaxis2: { title: { text: "worst final goal distance (m)" }, overlaying: "y", side: "right", type: "log" },
      legend: { orientation: "h", y: -0.2 },
    },
    PLOT_CONFIG,
  );
}
