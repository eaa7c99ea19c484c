"""The tune on Dask (python -m agv_matrix tune) against a local `agv tune`, on the loopback interface only: a
LocalCluster of 2 worker processes gives tune.json, tuned.toml, report.html and convergence.png byte-identical to
the local tune's; so does a tune whose worker is killed mid-tune, and one whose driver is killed and started
again (it resumes from the ledger). Every wait is bounded. Usage: dask_tune.py WORKDIR"""

import os
import subprocess
import sys
import time
from pathlib import Path

from dask.distributed import Client, LocalCluster
from dask_helpers import BIN, ENV, LIMIT, check_files, finish, kill_a_worker, kill_the_driver, ledger_lines
from dask_helpers import driver as python_m
from helpers import fail

WORK = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")
SPEC = WORK / "tune.toml"
# stop_early and racing: the workers must stop the cases where the local tune does, and the race must see the
# same records.
SPEC_TEXT = """design = "full"
stop_early = true
[base]
plant = "physics"
stop_time = 20.0
[axes]
"controller.reference_speed" = { values = [0.1, 0.2] }
"physics_plant.tire.mu_adhesion" = { values = [0.3, 0.5, 0.8] }
[criteria]
final_goal_distance = 0.5
max_lateral_error = 0.02
[tune]
bounds = { "controller.k2" = [100.0, 10000.0], "controller.k3" = [0.5, 10.0] }
seed = 3
budget = 12
race = true
"""
FILES = ["tune.json", "tuned.toml", "report.html", "convergence.png"]


def local():
    out = WORK / "local"
    done = subprocess.run(
        [os.environ.get("AGV") or str(BIN / "agv"), "tune", str(SPEC), "--out", str(out), "--jobs", "2"],
        env=ENV,
        capture_output=True,
        text=True,
        timeout=LIMIT,
    )
    if done.returncode != 0:
        fail(f"agv tune: {done.stderr}")
    return out


def driver(out, *args):
    return python_m("tune", str(SPEC), "--out", str(out), *args)


def check(out, what, total):
    check_files(reference, out, FILES, what, total, "agv tune")


def main():
    global reference
    os.environ["PATH"] = ENV["PATH"]
    SPEC.write_text(SPEC_TEXT)
    reference = local()
    total = len(ledger_lines(reference))

    # 1. A LocalCluster of 2 worker processes started by the driver.
    out = WORK / "local-workers"
    finish(driver(out, "--local-workers", "2"), "--local-workers 2")
    check(out, "the tune on a LocalCluster of 2 workers", total)

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None)
    client = Client(cluster)
    try:
        # 2. One worker process killed (SIGKILL) mid-tune: Dask runs its case again elsewhere.
        out = WORK / "worker-killed"
        process = driver(out, "--scheduler", cluster.scheduler_address)
        at_kill = kill_a_worker(client, out, process, total // 3, total)
        finish(process, "worker killed")
        check(out, f"a worker killed after {at_kill} of {total} cases", total)
        client.wait_for_workers(2, timeout=60)

        # 3. The driver killed mid-tune and started again: the search replays the ledger and goes on.
        out = WORK / "driver-killed"
        process = driver(out, "--scheduler", cluster.scheduler_address)
        kept = kill_the_driver(out, process, total // 3, total)
        # Its `agv tune --remote` sees its results stream close and stops; wait for it to let go of the ledger.
        time.sleep(1.0)
        kept = len(ledger_lines(out))
        finish(driver(out, "--scheduler", cluster.scheduler_address), "driver restarted")
        check(out, f"the driver killed after {kept} cases and restarted", total)
    finally:
        client.close()
        cluster.close()


if __name__ == "__main__":
    # Worker processes start by importing this module: the runs belong under this guard.
    main()
