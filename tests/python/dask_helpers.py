"""What the Dask scripts share: the environment of a user without an activated venv, the ledger's lines, and
bounded waits on a driver process."""

import json
import os
import shutil
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

from helpers import fail

BIN = Path(sys.executable).parent
# As a user who has not activated the venv: its bin folder is not on PATH, so the driver and the workers must
# find the `agv` the wheel installed beside their interpreter.
ENV = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
ENV["PATH"] = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep) if p and Path(p) != BIN)
LIMIT = 300  # s, for any one run
SPECS = Path(__file__).parent / "specs"


def run_agv(*args, **kwargs):
    """`agv ARGS` as that user runs it ($AGV, or the one beside the interpreter), to the end; fails on an error."""
    agv = os.environ.get("AGV") or str(BIN / "agv")
    done = subprocess.run([agv, *args], env=ENV, capture_output=True, text=True, timeout=LIMIT, **kwargs)
    if done.returncode != 0:
        fail(f"agv {' '.join(args[:2])}: {done.stderr}")
    return done


@contextmanager
def local_cluster(n_workers=2, **kwargs):
    """A LocalCluster of worker processes (one thread each) on the loopback interface, and its client."""
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(
        n_workers=n_workers, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None, **kwargs
    )
    client = Client(cluster)
    try:
        yield cluster, client
    finally:
        client.close()
        cluster.close()


def ledger_lines(out):
    path = out / "results.jsonl"
    return [line for line in path.read_text().splitlines() if line.strip()] if path.exists() else []


def driver(*args):
    """`python -m agv_matrix ARGS`, started."""
    return subprocess.Popen([sys.executable, "-m", "agv_matrix", *args], env=ENV, stderr=subprocess.PIPE, text=True)


def finish(process, what):
    """Waits for a driver; its stderr, or a failure when it does not finish well."""
    try:
        _, err = process.communicate(timeout=LIMIT)
    except subprocess.TimeoutExpired:
        process.kill()
        fail(f"{what}: the driver did not finish in {LIMIT} s")
    if process.returncode != 0:
        fail(f"{what}: the driver exited {process.returncode}: {err}")
    return err


def wait_for_lines(out, n, process):
    deadline = time.monotonic() + LIMIT
    while len(ledger_lines(out)) < n:
        if process.poll() is not None or time.monotonic() > deadline:
            err = process.stderr.read() if process.poll() is not None else ""
            fail(f"{out}: the ledger never reached {n} lines (driver exit {process.poll()}): {err}")
        time.sleep(0.01)


def check_each_once(out, what, total):
    hashes = [json.loads(line)["hash"] for line in ledger_lines(out)]
    if len(hashes) != len(set(hashes)):
        fail(f"{what}: a case is in the ledger twice")
    if len(hashes) != total:
        fail(f"{what}: {len(hashes)} cases in the ledger, not {total}")


def kill_a_worker(client, out, process, after, total):
    """SIGKILLs one worker process once the ledger at `out` has `after` lines; the lines it had then."""
    import signal

    wait_for_lines(out, after, process)
    victim = sorted(client.run(os.getpid).values())[0]
    os.kill(victim, signal.SIGKILL)
    at_kill = len(ledger_lines(out))
    if at_kill >= total:
        fail("the run finished before the worker was killed: make the spec longer")
    return at_kill


def kill_the_driver(out, process, after, total):
    """SIGKILLs the driver once the ledger has `after` lines; the lines it kept."""
    import signal

    wait_for_lines(out, after, process)
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=60)
    kept = len(ledger_lines(out))
    if kept >= total:
        fail("the run finished before the driver was killed: make the spec longer")
    return kept


def check_files(reference, out, files, what, total, tool):
    """Each case once in the ledger at `out`, and `files` byte-identical to `reference`'s (made by `tool`)."""
    import filecmp

    check_each_once(out, what, total)
    for name in files:
        if not filecmp.cmp(reference / name, out / name, shallow=False):
            fail(f"{what}: {name} differs from {tool}'s")
    print(f"ok: {what}: {total} cases, each once; {', '.join(files)} byte-identical to {tool}")


class Comparison:
    """The Dask driver's runs of `specs/SPEC_NAME` against the `agv TOOL` run of it: each case once in the ledger
    and `files` byte-identical to the local run's."""

    def __init__(self, work, spec_name, tool, files):
        self.spec = work / spec_name
        shutil.copy(SPECS / spec_name, self.spec)
        # The driver's subcommand: none for the matrix.
        self.command = [] if tool == "matrix" else [tool]
        self.tool, self.files = tool, files
        self.reference = work / "local"
        run_agv(tool, str(self.spec), "--out", str(self.reference), "--jobs", "2")
        self.total = len(ledger_lines(self.reference))

    def driver(self, out, *args):
        """`python -m agv_matrix [tune] SPEC --out OUT ARGS`, started."""
        return driver(*self.command, str(self.spec), "--out", str(out), *args)

    def check(self, out, what):
        check_files(self.reference, out, self.files, what, self.total, f"agv {self.tool}")

    def on_local_workers(self, out):
        """A LocalCluster of 2 worker processes started by the driver."""
        finish(self.driver(out, "--local-workers", "2"), "--local-workers 2")
        self.check(out, f"the {self.tool} on a LocalCluster of 2 workers")
