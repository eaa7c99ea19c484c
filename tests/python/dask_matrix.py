"""The Dask driver (python -m agv_matrix) against a local `agv matrix` run, on the loopback interface only:
a LocalCluster of 2 worker processes gives byte-identical files; a worker killed mid-run, or the driver killed
mid-run and started again, still gives every case exactly once and the same files; a worker's long-lived
`agv matrix run` that dies fails its chunk and is replaced; a worker with another agv is refused. Every wait is
bounded. Usage: dask_matrix.py WORKDIR"""

import json
import subprocess
import sys
from pathlib import Path

from dask_helpers import LIMIT, Comparison, finish, kill_a_worker, kill_the_driver, ledger_lines, local_cluster
from dask_helpers import run_agv
from helpers import fail

WORK = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")


def main():
    files = ["cases.csv", "cells.csv", "summary.json", "report.md", "report.html"]
    runs = Comparison(WORK, "dask_matrix.toml", "matrix", files)
    total = runs.total
    # 1. A LocalCluster of 2 worker processes started by the driver.
    runs.on_local_workers(WORK / "local-workers")

    with local_cluster() as (cluster, client):
        # 2. One worker process killed (SIGKILL) while cases are out.
        out = WORK / "worker-killed"
        process = runs.driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1")
        at_kill = kill_a_worker(client, out, process, 3, total)
        finish(process, "worker killed")
        runs.check(out, f"a worker killed after {at_kill} of {total} cases")
        client.wait_for_workers(2, timeout=60)

        # 3. The driver killed mid-run and started again: it resumes.
        out = WORK / "driver-killed"
        process = runs.driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1")
        kept = kill_the_driver(out, process, 4, total)
        err = finish(runs.driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1"), "driver restarted")
        sent = [int(line.split(": ")[2].split()[0]) for line in err.splitlines() if ": round 1: " in line]
        if not sent or sent[0] > total - kept:
            fail(f"the restarted driver sent {sent} cases, the ledger already held {kept} of {total}: {err}")
        runs.check(out, f"the driver killed after {kept} cases and restarted (it sent the other {sent[0]})")

    # 4. The long-lived `agv matrix run` of a worker's thread: the same lines as a process of its own; dead, it
    #    is replaced; dying on a chunk, it fails the chunk (for Dask to retry) with its message.
    check_case_runner(runs.spec)

    # 5. A worker whose agv differs in version is refused before any case runs.
    fake = WORK / "fake-agv"
    fake.write_text("#!/bin/sh\necho 'agv 9.9.9'\n")
    fake.chmod(0o755)
    with local_cluster(n_workers=1, env={"AGV": str(fake)}) as (other, _):
        out = WORK / "mismatch"
        process = runs.driver(out, "--scheduler", other.scheduler_address)
        try:
            _, err = process.communicate(timeout=LIMIT)
        except subprocess.TimeoutExpired:
            process.kill()
            fail("the driver facing another agv version did not stop")
        if process.returncode != 2 or "agv 9.9.9" not in err:
            fail(f"a worker with agv 9.9.9 was not refused (exit {process.returncode}): {err}")
        if ledger_lines(out):
            fail("cases ran on a worker with another agv")
        print(f"ok: a worker with another agv refused: {err.strip().splitlines()[-1]}")


def check_case_runner(spec):
    import threading

    from agv_matrix import driver as dask_driver

    lines = run_agv("matrix", "plan", str(spec)).stdout.splitlines()[:3]
    if len(lines) != 3:
        fail(f"agv matrix plan gave {len(lines)} of the 3 case lines wanted")
    alone = run_agv("matrix", "run", "--jobs", "1", input="".join(line + "\n" for line in lines)).stdout.splitlines()
    version = dask_driver.version()
    # Wall time is the one field that differs from run to run.
    strip = lambda records: [{**json.loads(r), "wall_time": 0} for r in records]  # noqa: E731
    if strip(dask_driver.run_chunk(lines[:2], version)) != strip(alone[:2]):
        fail("the case runner's ledger lines differ from `agv matrix run`'s")
    # One found dead between chunks is replaced before it is used.
    runner = dask_driver._RUNNERS[(dask_driver.agv_path(), threading.get_ident())]
    runner.process.kill()
    runner.process.wait()
    if strip(dask_driver.run_chunk(lines[2:], version)) != strip(alone[2:]):
        fail("the runner started after its predecessor died gives other ledger lines")
    # One that dies on a chunk (here refusing a line that is no case) fails it with its message.
    try:
        dask_driver.run_chunk(["not a case line"], version)
        fail("a chunk on which agv matrix run died did not fail")
    except RuntimeError as e:
        if "agv matrix run failed" not in str(e) or "line 1" not in str(e):
            fail(f"the failed chunk says {e}")
    if strip(dask_driver.run_chunk(lines[:1], version)) != strip(alone[:1]):
        fail("the runner after a failed chunk gives other ledger lines")
    print("ok: the case runner gives agv matrix run's lines, is replaced when dead, and fails a chunk it dies on")


if __name__ == "__main__":
    # Worker processes start by importing this module: the runs belong under this guard.
    main()
