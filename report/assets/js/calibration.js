// ---- agv calibrate -------------------------------------------------------------------------------------

function calibrationPage(app) {
  const c = DATA;
  const mm = (v) => (1e3 * v).toFixed(1) + " mm";
  app.append(
    section(
      "calibration-summary",
      "UMBmark",
      keyValueTable([
        ["E_max,syst before", mm(c.e_max_syst_before)],
        ["E_max,syst after", mm(c.e_max_syst_after)],
        ["reduction", c.reduction.toFixed(1) + "×"],
        ["wheel radius right (m)", number(c.wheel_radius_right)],
        ["wheel radius left (m)", number(c.wheel_radius_left)],
        ["half track (m)", number(c.half_track)],
        ["path drift before", mm(c.path_drift_before)],
        ["path drift after", mm(c.path_drift_after)],
        ["runs per direction", c.runs_per_direction],
        ["passes", c.passes.length],
      ]),
    ),
    section("returns", "Return position errors", el("div", { id: "returns-plot", class: "plot" })),
  );
  const cloud = (bench, dir, label, symbol) => [
    {
      type: "scatter",
      mode: "markers",
      name: `${label} ${dir}`,
      x: bench[dir].errors.map((e) => 1e3 * e[0]),
      y: bench[dir].errors.map((e) => 1e3 * e[1]),
      marker: { symbol, size: 8 },
    },
    {
      type: "scatter",
      mode: "markers",
      name: `${label} ${dir} centre`,
      x: [1e3 * bench[dir].centre[0]],
      y: [1e3 * bench[dir].centre[1]],
      marker: { symbol: "cross", size: 14 },
    },
  ];
  Plotly.newPlot(
    "returns-plot",
    [
      ...cloud(c.before, "cw", "before", "circle-open"),
      ...cloud(c.before, "ccw", "before", "square-open"),
      ...cloud(c.after, "cw", "after", "circle"),
      ...cloud(c.after, "ccw", "after", "square"),
    ],
    {
      margin: { l: 70, r: 20, t: 20, b: 50 },
      xaxis: { title: { text: "x error (mm)" } },
      yaxis: { title: { text: "y error (mm)" }, scaleanchor: "x" },
    },
    PLOT_CONFIG,
  );
}
