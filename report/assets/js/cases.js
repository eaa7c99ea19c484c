// ---- the case table ------------------------------------------------------------------------------------

const table = {
  sort: null,
  descending: false,
  filters: {},
  status: "",
  pass: "",
  cell: null,
  page: 0,
  allMetrics: false,
};
const PAGE_ROWS = 100;

/// Per key: do all its values read as numbers (or are empty)? Looked at once, the first time a table is drawn.
let keysNumeric = null;

/// The table's columns: [label, value of a row, numeric].
function columns() {
  const metrics = table.allMetrics ? DATA.metrics.map((m) => m.name) : preferredMetrics();
  keysNumeric ??= DATA.keys.map((_, i) =>
    DATA.rows.every((r) => typeof numberOrText(r[ROW.values][i]) === "number" || r[ROW.values][i] === ""),
  );
  return [
    ["id", (r) => r[ROW.id], false],
    ...DATA.keys.map((k, i) => [k, (r) => numberOrText(r[ROW.values][i]), keysNumeric[i]]),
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
  return String(value ?? "")
    .toLowerCase()
    .includes(filter.toLowerCase());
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
      rows = rows
        .map((r, i) => [value(r), i, r])
        .sort((p, q) => {
          const [a, b] = [p[0], q[0]];
          if (a === b) return p[1] - q[1];
          if (a === null || a === "") return 1;
          if (b === null || b === "") return -1;
          return (a < b ? -1 : 1) * sign;
        })
        .map((t) => t[2]);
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
  const head = el(
    "tr",
    {},
    cols.map(([label]) => {
      const cls = "sortable" + (table.sort === label ? (table.descending ? " sorted-desc" : " sorted-asc") : "");
      return el("th", { class: cls, "data-column": label, onclick: () => sortBy(label) }, label);
    }),
  );
  const filters = el(
    "tr",
    {},
    cols.map(([label, , numeric]) => {
      const input = el("input", {
        type: "search",
        "data-filter": label,
        placeholder: numeric ? ">0.02, a..b" : "contains",
        value: table.filters[label] || "",
      });
      input.addEventListener("change", () => {
        table.filters[label] = input.value;
        table.page = 0;
        drawTable();
      });
      return el("th", {}, input);
    }),
  );
  const body = el(
    "tbody",
    {},
    shown.map((r) =>
      el(
        "tr",
        { "data-case": r[ROW.id], onclick: () => showCase(r[ROW.id]) },
        cols.map(([label, value, numeric]) => {
          const v = value(r);
          const cls = label === "pass" ? (v === "pass" ? "pass" : "fail") : numeric ? "num" : "";
          return el("td", { class: cls }, numeric ? number(v) : v);
        }),
      ),
    ),
  );
  document.getElementById("cases-table").replaceChildren(el("thead", {}, head, filters), body);
  const first = rows.length === 0 ? 0 : table.page * PAGE_ROWS + 1;
  document.getElementById("cases-count").textContent =
    `${rows.length} of ${DATA.rows.length} cases; rows ${first}–${table.page * PAGE_ROWS + shown.length}`;
  document.getElementById("cases-prev").disabled = table.page === 0;
  document.getElementById("cases-next").disabled = table.page >= pages - 1;
  const chip = document.getElementById("cases-cell");
  chip.replaceChildren();
  if (table.cell)
    chip.append(
      el(
        "span",
        { class: "chip" },
        table.cell.label + " ",
        el(
          "button",
          {
            title: "show every cell",
            onclick: () => {
              table.cell = null;
              drawTable();
            },
          },
          "×",
        ),
      ),
    );
}

function sortBy(label) {
  table.descending = table.sort === label ? !table.descending : false;
  table.sort = label;
  drawTable();
}

/// The table filtered to the design's cases in heatmap cell (ix, iy) of axes (a, b), in the slice shown.
function filterToCell(a, b, ix, iy) {
  const rows = DATA.rows.filter((r) => {
    const lv = r[ROW.levels];
    return !r[ROW.boundary] && lv[a] === ix && lv[b] === iy && inSlice(lv);
  });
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
    el("label", {}, "status"),
    select("filter-status", [["", "any"], ...statuses.map((s) => [s, s])], "", (v) => {
      table.status = v;
      table.page = 0;
      drawTable();
    }),
    el("label", {}, "outcome"),
    select(
      "filter-pass",
      [
        ["", "any"],
        ["pass", "pass"],
        ["fail", "fail"],
      ],
      "",
      (v) => {
        table.pass = v;
        table.page = 0;
        drawTable();
      },
    ),
    el(
      "label",
      {},
      el("input", {
        type: "checkbox",
        id: "all-metrics",
        onchange: (e) => {
          table.allMetrics = e.target.checked;
          drawTable();
        },
      }),
      " every metric",
    ),
    el("span", { id: "cases-cell" }),
    el(
      "button",
      {
        id: "cases-prev",
        onclick: () => {
          table.page--;
          drawTable();
        },
      },
      "◀",
    ),
    el(
      "button",
      {
        id: "cases-next",
        onclick: () => {
          table.page++;
          drawTable();
        },
      },
      "▶",
    ),
    el("span", { id: "cases-count" }),
  );
  const note = el(
    "p",
    { class: "note" },
    "Click a header to sort (again to reverse). Filters: text contains; numbers `>0.02`, `<=1e-3`, `=0.3` or " +
      "`0.01..0.05`. Click a row for the case.",
  );
  return section(
    "cases",
    "Cases",
    controls,
    note,
    el("div", { class: "table-wrap" }, el("table", { id: "cases-table" })),
  );
}
