"""report.html in a real browser: Debian's Chromium, headless, driven by Playwright.

usage: report_page.py REPORT_HTML SCREENSHOT_DIR CHROMIUM

Opens the page from disk and fails on any console error, page error or request that is not the file itself.
A matrix's page: checks that the heatmaps the page sums from the report's cells are the report's own sums (both
counted in Rust), hovers a heatmap cell and checks the tooltip's counts against them, counts
the scatter's traces and points by colour, sorts and filters the case table, opens a case's detail with its
trajectory plots. A tune's or a calibration's page:
counts the points its plot draws against its data. Screenshots are kept in SCREENSHOT_DIR.
"""

import json
import pathlib
import re
import sys
import tempfile

from playwright.sync_api import sync_playwright

# What the machine's closed network needs of Chromium (no background connections, no first-run work).
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


# A case row's columns by name, as the page's data names them (`row_columns`): set by check_matrix.
COL = {}


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def cell_centre(page, ix, iy):
    """The pixel centre of heatmap cell (ix, iy), from plotly's own axes."""
    return page.evaluate(
        """([ix, iy]) => {
            const gd = document.getElementById('heatmap');
            const fl = gd._fullLayout;
            const box = gd.getBoundingClientRect();
            return [box.left + fl._size.l + fl.xaxis.l2p(ix), box.top + fl._size.t + fl.yaxis.l2p(iy)];
        }""",
        [ix, iy],
    )


def report_grid(data, a, b):
    """The report's heatmap of axes (a, b), `grid[ix][iy]`, as the matrix wrote it."""
    return next(h["cells"] for h in data["heatmaps"] if (h["x"], h["y"]) == (a, b))


def check_heatmap_sums(page, data):
    """The page's unsliced heatmaps (its sums of the report's cells) are the report's `heatmaps`, cell by cell:
    the counts, the ids and every metric's worst value."""
    fields = ("cases", "passed", "unfinished", "ids", "worst")
    if not data["rows_left_out"]:
        check(data["cells"] is not None, "the report kept no design cells: the page would only copy its grids")
    for a, b in data["pairs"]:
        drawn = page.evaluate(f"heatCells({a}, {b})")
        for ix, column in enumerate(report_grid(data, a, b)):
            for iy, cell in enumerate(column):
                shown = {f: drawn[iy][ix][f] for f in fields}
                wanted = {f: cell[f] for f in fields}
                where = f"heatmap ({a}, {b}) cell ({ix}, {iy})"
                check(shown == wanted, f"{where}: the page sums {shown}, the report {wanted}")
    return len(data["pairs"])


def table_ids(page):
    return page.eval_on_selector_all("#cases-table tbody tr", "rows => rows.map(r => r.dataset.case)")


def check_shown(page, expected, what):
    """The table lists exactly `expected`: its count says so and its page (of 100 rows) shows the first of them."""
    count = page.inner_text("#cases-count")
    check(count.startswith(f"{len(expected)} of "), f"{what}: the table counts {count!r}, not {len(expected)}")
    shown = table_ids(page)
    check(
        set(shown) <= set(expected) and len(shown) == min(len(expected), 100), f"{what} shows {shown}, not {expected}"
    )


def column_values(page, column):
    index = page.eval_on_selector_all(
        "#cases-table thead tr:first-child th", "(ths, c) => ths.findIndex(th => th.dataset.column === c)", column
    )
    return page.eval_on_selector_all(
        "#cases-table tbody tr", "(rows, i) => rows.map(r => r.children[i].textContent)", index
    )


def main(report, shots, chromium):
    report = pathlib.Path(report).resolve()
    shots = pathlib.Path(shots)
    shots.mkdir(parents=True, exist_ok=True)
    url = report.as_uri()
    problems = []
    with tempfile.TemporaryDirectory() as profile, sync_playwright() as p:
        browser = p.chromium.launch_persistent_context(
            profile,
            executable_path=chromium,
            args=CHROMIUM_ARGS,
            headless=True,
            viewport={"width": 1400, "height": 1000},
        )
        page = browser.new_page()
        page.on(
            "console",
            lambda m: problems.append(f"console {m.type}: {m.text}") if m.type in ("error", "warning") else None,
        )
        page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
        page.on("request", lambda r: None if r.url.split("#")[0] == url else problems.append(f"request: {r.url}"))
        try:
            done = run_checks(page, url, shots)
        finally:
            browser.close()
            if problems:
                print("the page had problems:\n" + "\n".join(problems), file=sys.stderr)
    check(not problems, "the page had problems (above)")
    print(f"report page ok: {done}; screenshots in {shots}")


def check_tables_fit(page, what):
    """At 1280 and 1400 px, no table is wider than what holds it (but the case table, whose box scrolls)."""
    for width in (1280, 1400):
        page.set_viewport_size({"width": width, "height": 1000})
        wide = page.evaluate("""() => [...document.querySelectorAll("table")]
                .filter(t => !t.closest(".table-wrap") && t.offsetParent !== null)
                .filter(t => {
                    // The room it has: its grid column's width in a grid, else its parent's box.
                    const holder = t.parentElement, style = getComputedStyle(holder);
                    const tracks = style.display === "grid" ? style.gridTemplateColumns.split(" ").map(parseFloat) : [];
                    const room = tracks.length ? Math.min(...tracks) : holder.getBoundingClientRect().width;
                    return t.getBoundingClientRect().width > room + 0.5;
                })
                .map(t => (t.id || t.querySelector("th")?.textContent || "a table") + ": " +
                     Math.round(t.getBoundingClientRect().width) + " px")""")
        check(not wide, f"{what}: tables wider than their column at {width} px: {wide}")
    page.set_viewport_size({"width": 1400, "height": 1000})


def run_checks(page, url, shots):
    page.goto(url, wait_until="load")
    page.wait_for_selector("main#app section", state="attached", timeout=20000)
    data = json.loads(page.eval_on_selector("#agv-data", "e => e.textContent"))
    kind = page.eval_on_selector("body", "b => b.dataset.kind")
    check_tables_fit(page, kind)
    return {"matrix": check_matrix, "tune": check_tune, "calibration": check_calibration}[kind](page, data, shots)


def points(page, plot):
    """Markers drawn per trace of a plot."""
    return page.eval_on_selector_all(
        f"#{plot} .scatterlayer .trace", "traces => traces.map(t => t.querySelectorAll('.point').length)"
    )


def check_tune(page, data, shots):
    page.wait_for_selector("#convergence-plot .scatterlayer .trace", state="attached", timeout=20000)
    drawn = points(page, "convergence-plot")
    check(drawn[0] == len(data["history"]), f"{drawn[0]} evaluations drawn, {len(data['history'])} in tune.json")
    rates = page.inner_text("#tune-rates")
    check(f"{100 * data['tuned_pass_rate']:.1f} %" in rates, f"the tuned pass rate is not in {rates!r}")
    page.screenshot(path=str(shots / "tune.png"), full_page=True)
    return f"{drawn[0]} evaluations drawn"


def check_calibration(page, data, shots):
    page.wait_for_selector("#returns-plot .scatterlayer .trace", state="attached", timeout=20000)
    drawn = sum(points(page, "returns-plot"))
    expected = sum(len(data[b][d]["errors"]) + 1 for b in ("before", "after") for d in ("cw", "ccw"))
    check(drawn == expected, f"{drawn} return positions and centres drawn, {expected} in calibration.json")
    page.screenshot(path=str(shots / "calibration.png"), full_page=True)
    return f"{drawn} return positions and centres drawn"


def check_matrix(page, data, shots):
    COL.update({name: i for i, name in enumerate(data["row_columns"])})
    page.wait_for_selector("#heatmap .hm, #heatmap .heatmaplayer", state="attached", timeout=20000)
    page.screenshot(path=str(shots / "report.png"), full_page=False)
    check(check_heatmap_sums(page, data) > 0, "the matrix has no heatmap")
    hovered = check_heatmap_hover(page, data, shots)
    if data["rows_left_out"]:
        return check_summary_only(page, data, hovered)
    return check_cases(page, data, shots, hovered)


def check_summary_only(page, data, hovered):
    """A matrix larger than a page: its summary and unsliced heatmaps, no table, and a note that says so."""
    check(data["rows"] == [] and data["cells"] is None, "a page past its rows still holds rows or design cells")
    note = page.inner_text("#rows-left-out")
    check(str(data["rows_left_out"]) in note, f"the note does not say how many cases were left out: {note!r}")
    check(page.query_selector("#cases-table") is None, "a page past its rows draws a case table")
    check(page.query_selector("#heat-slice select") is None, "a page without design cells offers slices")
    # Its worst cases are named, not linked to details it does not have.
    links = page.eval_on_selector_all('a[href^="#case="]', "a => a.length")
    check(links == 0, f"a page past its rows links {links} cases to details it does not have")
    return f"hovered a cell of {hovered} cases on a page of the summary and heatmaps"


def check_heatmap_hover(page, data, shots):
    """Hovers cell (1, 1) of the first heatmap: its tooltip's cases and passes are the report's."""
    # The first heatmap's axes, and a cell with cases in it.
    a, b = page.evaluate("heatPairs()[0]")
    ix, iy = 1, 1
    cell = report_grid(data, a, b)[ix][iy]
    expected = cell["cases"]
    check(expected > 0, f"cell ({ix}, {iy}) of axes {a}, {b} holds no case")
    page.locator("#heatmap").scroll_into_view_if_needed()
    x, y = cell_centre(page, ix, iy)
    page.mouse.move(x, y)
    page.wait_for_selector(".hoverlayer .hovertext", timeout=5000)
    # An SVG label: its lines are tspans.
    tooltip = page.eval_on_selector(
        ".hoverlayer .hovertext",
        "e => Array.from(e.querySelectorAll('tspan.line')).map(t => t.textContent).join('\\n') || e.textContent",
    )
    shown = re.search(r"^(\d+) cases, (\d+) pass", tooltip, re.MULTILINE)
    check(shown is not None, f"no case count in the tooltip: {tooltip!r}")
    said = (int(shown.group(1)), int(shown.group(2)))
    wanted = (expected, cell["passed"])
    check(said == wanted, f"tooltip says {said} (cases, passes), the report {wanted}: {tooltip!r}")
    page.screenshot(path=str(shots / "heatmap-hover.png"), clip=page.locator("#heatmaps").bounding_box())
    return expected


def check_cases(page, data, shots, hovered):
    """The colour picker, the scatter, the table (sorted and filtered) and a case's detail."""
    # With replicates, the cells' pass share is a pass probability, and the colour picker says so.
    first = page.eval_on_selector("#heat-metric", "s => s.options[0].textContent")
    wanted = "P(pass)" if data["summary"].get("replicates") else "pass rate"
    check(first == wanted, f"the colour picker offers {first!r}, not {wanted!r}")

    # The scatter: coloured by the estimator axis by default, one trace per estimator; by pass / fail on request.
    traces = lambda: page.eval_on_selector_all("#scatter .scatterlayer .trace", "t => t.length")
    estimator = next((i for i, axis in enumerate(data["axes"]) if "controller.estimator" in axis["keys"]), None)
    if estimator is not None:
        check(traces() == len(data["axes"][estimator]["levels"]), f"{traces()} scatter traces, not one per estimator")
    page.select_option("#scatter-colour", "pass")
    outcomes = len({bool(r[COL["failed"]]) for r in data["rows"]})
    check(traces() == outcomes, f"{traces()} scatter traces coloured by outcome, not {outcomes}")
    drawn = sum(
        page.eval_on_selector_all(
            "#scatter .scatterlayer .trace", "t => t.map(x => x.querySelectorAll('.point').length)"
        )
    )
    plotted = sum(1 for r in data["rows"] if r[COL["metrics"]] is not None)
    check(drawn == plotted, f"the scatter draws {drawn} points for {plotted} cases with metrics")

    # Sorting: the heatmap metric's column, ascending then descending.
    metric = data["heatmap_metric"]
    unit = next(m["unit"] for m in data["metrics"] if m["name"] == metric)
    column = f"{metric} ({unit})"
    page.click(f'#cases-table th[data-column="{column}"]')
    values = [float(v) for v in column_values(page, column) if v]
    check(values == sorted(values) and len(values) > 1, f"not sorted ascending: {values}")
    page.click(f'#cases-table th[data-column="{column}"]')
    values = [float(v) for v in column_values(page, column) if v]
    check(values == sorted(values, reverse=True), f"not sorted descending: {values}")

    # Filtering: the failing cases only, then a numeric filter on the metric.
    failing = [r[COL["id"]] for r in data["rows"] if r[COL["failed"]]]
    page.select_option("#filter-pass", "fail")
    check_shown(page, failing, "the fail filter")
    page.select_option("#filter-pass", "")
    index = [m["name"] for m in data["metrics"]].index(metric)
    finite = sorted(r[COL["metrics"]][index] for r in data["rows"] if r[COL["metrics"]] is not None)
    bound = finite[len(finite) // 2]
    page.fill(f'#cases-table input[data-filter="{column}"]', f">{bound!r}")
    page.press(f'#cases-table input[data-filter="{column}"]', "Enter")
    above = sorted(
        r[COL["id"]] for r in data["rows"] if r[COL["metrics"]] is not None and r[COL["metrics"]][index] > bound
    )
    check_shown(page, above, f"the filter >{bound}")
    page.fill(f'#cases-table input[data-filter="{column}"]', "")
    page.press(f'#cases-table input[data-filter="{column}"]', "Enter")

    # A failing case's detail, whose trajectory the matrix kept.
    kept = sorted(data["trajectories"])
    check(kept, "the report embeds no trajectory")
    case = kept[0]
    page.fill('#cases-table input[data-filter="id"]', case)
    page.press('#cases-table input[data-filter="id"]', "Enter")
    # The id filter matches text: the case and its replicates (`{case}r1`), nothing else.
    replicas = {r[COL["id"]] for r in data["rows"]}
    expected = sorted(i for i in replicas if i == case or (i.startswith(case + "r") and i[len(case) + 1 :].isdigit()))
    check(sorted(table_ids(page)) == expected, f"the id filter {case} shows {table_ids(page)}, not {expected}")
    page.click(f'#cases-table tr[data-case="{case}"]')
    page.wait_for_selector("#detail-title")
    check(case in page.inner_text("#detail-title"), f"the detail is not case {case}")
    command = page.inner_text("#detail-command")
    check(f"cases/{case}.toml" in command, f"the command does not name the case's scenario: {command!r}")
    for plot in ("path", "errors", "drift"):
        page.wait_for_selector(f"#trajectory-{plot} .scatterlayer .trace", state="attached", timeout=10000)
    page.screenshot(path=str(shots / "case-detail.png"), clip=page.locator("#detail").bounding_box())
    return f"hovered a cell of {hovered} cases, sorted, filtered, opened {case}"


if __name__ == "__main__":
    main(*sys.argv[1:4])
