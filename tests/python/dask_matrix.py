"""The Dask driver (python -m agv_matrix) against a local `agv matrix` run, on the loopback interface only:
a LocalCluster of 2 worker processes gives byte-identical files; a worker killed mid-run, or the driver killed
mid-run and started again, still gives every case exactly once and the same files; a worker's long-lived
`agv matrix run` that dies fails its chunk and is replaced; a worker with another agv is refused. Every wait is
bounded. Usage: dask_matrix.py WORKDIR"""

import json
import os
import subprocess
import sys
from pathlib import Path

from dask.distributed import Client, LocalCluster
from dask_helpers import BIN, ENV, LIMIT, check_files, finish, kill_a_worker, kill_the_driver, ledger_lines
from dask_helpers import driver as python_m
from helpers import fail

WORK = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")
SPEC = WORK / "spec.toml"
SPEC_TEXT = """replicates = 2
[base]
plant = "physics"
[axes]
"physics_plant.body.payload_mass" = { values = [0.0, 10.0, 20.0, 30.0] }
"controller.k1" = { values = [5.0, 9.0] }
[[linked]]
keys = ["physics_plant.tire.mu_adhesion", "physics_plant.tire.mu_slide"]
values = [[0.3, 0.22], [0.5, 0.37], [0.8, 0.6], [1.0, 0.75]]
"""
FILES = ["cases.csv", "cells.csv", "summary.json", "report.md", "report.html"]


def local():
    out = WORK / "local"
    done = subprocess.run(
        [str(BIN / "agv"), "matrix", str(SPEC), "--out", str(out), "--jobs", "2"],
        env=ENV,
        capture_output=True,
        text=True,
        timeout=LIMIT,
    )
    if done.returncode != 0:
        fail(f"agv matrix: {done.stderr}")
    return out


def driver(out, *args):
    return python_m(str(SPEC), "--out", str(out), *args)


def check(out, what, total):
    check_files(reference, out, FILES, what, total, "agv matrix")


def main():
    global reference
    # The clusters started here have their workers find agv where the driver does.
    os.environ["PATH"] = ENV["PATH"]
    SPEC.write_text(SPEC_TEXT)
    reference = local()
    total = len(ledger_lines(reference))

    # 1. A LocalCluster of 2 worker processes started by the driver.
    out = WORK / "local-workers"
    finish(driver(out, "--local-workers", "2"), "--local-workers 2")
    check(out, "LocalCluster of 2 workers", total)

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None)
    client = Client(cluster)
    try:
        # 2. One worker process killed (SIGKILL) while cases are out.
        out = WORK / "worker-killed"
        process = driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1")
        at_kill = kill_a_worker(client, out, process, 3, total)
        finish(process, "worker killed")
        check(out, f"a worker killed after {at_kill} of {total} cases", total)
        client.wait_for_workers(2, timeout=60)

        # 3. The driver killed mid-run and started again: it resumes.
        out = WORK / "driver-killed"
        process = driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1")
        kept = kill_the_driver(out, process, 4, total)
        err = finish(driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1"), "driver restarted")
        sent = [int(line.split(": ")[2].split()[0]) for line in err.splitlines() if ": round 1: " in line]
        if not sent or sent[0] > total - kept:
            fail(f"the restarted driver sent {sent} cases, the ledger already held {kept} of {total}: {err}")
        check(out, f"the driver killed after {kept} cases and restarted (it sent the other {sent[0]})", total)
    finally:
        client.close()
        cluster.close()

    # 4. The long-lived `agv matrix run` of a worker's thread: the same lines as a process of its own; dead, it
    #    is replaced; dying on a chunk, it fails the chunk (for Dask to retry) with its message.
    check_case_runner()

    # 5. A worker whose agv differs in version is refused before any case runs.
    fake = WORK / "fake-agv"
    fake.write_text("#!/bin/sh\necho 'agv 9.9.9'\n")
    fake.chmod(0o755)
    with LocalCluster(
        n_workers=1,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        env={"AGV": str(fake)},
    ) as other, Client(other):
        out = WORK / "mismatch"
        process = driver(out, "--scheduler", other.scheduler_address)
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


def check_case_runner():
    import threading

    from agv_matrix import driver as dask_driver

    plan = subprocess.run(
        [str(BIN / "agv"), "matrix", "plan", str(SPEC)], env=ENV, capture_output=True, text=True, timeout=LIMIT
    )
    lines = plan.stdout.splitlines()[:3]
    if plan.returncode != 0 or len(lines) != 3:
        fail(f"agv matrix plan: {plan.stderr}")
    alone = subprocess.run(
        [str(BIN / "agv"), "matrix", "run", "--jobs", "1"],
        input="".join(line + "\n" for line in lines),
        env=ENV,
        capture_output=True,
        text=True,
        timeout=LIMIT,
    ).stdout.splitlines()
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
