"""The tune on Dask (python -m agv_matrix tune) against a local `agv tune`, on the loopback interface only: a
LocalCluster of 2 worker processes gives tune.json, tuned.toml, report.html and convergence.png byte-identical to
the local tune's; so does a tune whose worker is killed mid-tune, and one whose driver is killed and started
again (it resumes from the ledger). Every wait is bounded. Usage: dask_tune.py WORKDIR"""

import sys
import time
from pathlib import Path

from dask_helpers import Comparison, finish, kill_a_worker, kill_the_driver, ledger_lines, local_cluster

WORK = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")


def main():
    runs = Comparison(WORK, "dask_tune.toml", "tune", ["tune.json", "tuned.toml", "report.html", "convergence.png"])
    total = runs.total
    # 1. A LocalCluster of 2 worker processes started by the driver.
    runs.on_local_workers(WORK / "local-workers")

    with local_cluster() as (cluster, client):
        # 2. One worker process killed (SIGKILL) mid-tune: Dask runs its case again elsewhere.
        out = WORK / "worker-killed"
        process = runs.driver(out, "--scheduler", cluster.scheduler_address)
        at_kill = kill_a_worker(client, out, process, total // 3, total)
        finish(process, "worker killed")
        runs.check(out, f"a worker killed after {at_kill} of {total} cases")
        client.wait_for_workers(2, timeout=60)

        # 3. The driver killed mid-tune and started again: the search replays the ledger and goes on.
        out = WORK / "driver-killed"
        process = runs.driver(out, "--scheduler", cluster.scheduler_address)
        kill_the_driver(out, process, total // 3, total)
        # Its `agv tune --remote` sees its results stream close and stops; wait for it to let go of the ledger.
        time.sleep(1.0)
        kept = len(ledger_lines(out))
        finish(runs.driver(out, "--scheduler", cluster.scheduler_address), "driver restarted")
        runs.check(out, f"the driver killed after {kept} cases and restarted")


if __name__ == "__main__":
    # Worker processes start by importing this module: the runs belong under this guard.
    main()
