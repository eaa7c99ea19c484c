"""The Dask driver (python -m agv_matrix) against a local `agv matrix` run, on the loopback interface only:
a LocalCluster of 2 worker processes gives byte-identical files; a worker killed mid-run, or the driver killed
mid-run and started again, still gives every case exactly once and the same files; a worker with another agv is
refused. Every wait is bounded. Usage: dask_matrix.py WORKDIR"""

import filecmp
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from dask.distributed import Client, LocalCluster
from helpers import fail

BIN = Path(sys.executable).parent
# As a user who has not activated the venv: its bin folder is not on PATH, so the driver and the workers must
# find the `agv` the wheel installed beside their interpreter.
ENV = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
ENV["PATH"] = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep) if p and Path(p) != BIN)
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
LIMIT = 240  # s, for any one run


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
    return subprocess.Popen(
        [sys.executable, "-m", "agv_matrix", str(SPEC), "--out", str(out), *args],
        env=ENV,
        stderr=subprocess.PIPE,
        text=True,
    )


def finish(process, what):
    try:
        _, err = process.communicate(timeout=LIMIT)
    except subprocess.TimeoutExpired:
        process.kill()
        fail(f"{what}: the driver did not finish in {LIMIT} s")
    if process.returncode != 0:
        fail(f"{what}: the driver exited {process.returncode}: {err}")
    return err


def ledger_lines(out):
    path = out / "results.jsonl"
    return [line for line in path.read_text().splitlines() if line.strip()] if path.exists() else []


def wait_for_lines(out, n, process):
    deadline = time.monotonic() + LIMIT
    while len(ledger_lines(out)) < n:
        if process.poll() is not None or time.monotonic() > deadline:
            err = process.stderr.read() if process.poll() is not None else ""
            fail(f"{out}: the ledger never reached {n} lines (driver exit {process.poll()}): {err}")
        time.sleep(0.01)


def check(out, what, total):
    hashes = [json.loads(line)["hash"] for line in ledger_lines(out)]
    if len(hashes) != len(set(hashes)):
        fail(f"{what}: a case is in the ledger twice")
    if len(hashes) != total:
        fail(f"{what}: {len(hashes)} cases in the ledger, not {total}")
    for name in FILES:
        if not filecmp.cmp(reference / name, out / name, shallow=False):
            fail(f"{what}: {name} differs from the local run's")
    print(f"ok: {what}: {total} cases, each once; {', '.join(FILES)} byte-identical to agv matrix")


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
        wait_for_lines(out, 3, process)
        victim = sorted(client.run(os.getpid).values())[0]
        os.kill(victim, signal.SIGKILL)
        at_kill = len(ledger_lines(out))
        if at_kill >= total:
            fail("the run finished before the worker was killed: make the spec longer")
        finish(process, "worker killed")
        check(out, f"a worker killed after {at_kill} of {total} cases", total)
        client.wait_for_workers(2, timeout=60)

        # 3. The driver killed mid-run and started again: it resumes.
        out = WORK / "driver-killed"
        process = driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1")
        wait_for_lines(out, 4, process)
        process.send_signal(signal.SIGKILL)
        process.wait(timeout=60)
        kept = len(ledger_lines(out))
        if kept >= total:
            fail("the run finished before the driver was killed: make the spec longer")
        err = finish(driver(out, "--scheduler", cluster.scheduler_address, "--chunk", "1"), "driver restarted")
        sent = [int(line.split(": ")[2].split()[0]) for line in err.splitlines() if ": round 1: " in line]
        if not sent or sent[0] > total - kept:
            fail(f"the restarted driver sent {sent} cases, the ledger already held {kept} of {total}: {err}")
        check(out, f"the driver killed after {kept} cases and restarted (it sent the other {sent[0]})", total)
    finally:
        client.close()
        cluster.close()

    # 4. A worker whose agv differs in version is refused before any case runs.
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


if __name__ == "__main__":
    # Worker processes start by importing this module: the runs belong under this guard.
    main()
