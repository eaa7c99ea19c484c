"""How long report.html takes to open in headless Chromium: from navigation to the heatmap, the scatter and the
first page of the case table drawn, median of N loads. Prints `bytes`, `cases` and the times (ms).

usage: report_page_open.py REPORT_HTML CHROMIUM [N]
"""

import pathlib
import statistics
import sys
import tempfile
import time

from playwright.sync_api import sync_playwright

from report_page import CHROMIUM_ARGS


def main(report, chromium, n=5):
    report = pathlib.Path(report).resolve()
    times = []
    with tempfile.TemporaryDirectory() as profile, sync_playwright() as p:
        browser = p.chromium.launch_persistent_context(
            profile, executable_path=chromium, args=CHROMIUM_ARGS, headless=True
        )
        page = browser.new_page()
        for _ in range(int(n)):
            start = time.perf_counter()
            page.goto(report.as_uri(), wait_until="load")
            page.wait_for_selector("#cases-table tbody tr", state="attached", timeout=120000)
            page.wait_for_selector("#scatter .scatterlayer .trace", state="attached", timeout=120000)
            times.append(1e3 * (time.perf_counter() - start))
        cases = page.evaluate("DATA.rows.length")
        browser.close()
    print(
        f"bytes {report.stat().st_size} cases {cases} open_ms median {statistics.median(times):.0f} "
        f"min {min(times):.0f} max {max(times):.0f}"
    )


if __name__ == "__main__":
    main(*sys.argv[1:4])
