"""What the Dask scripts share: the environment of a user without an activated venv, the ledger's lines, and
bounded waits on a driver process."""

import json
import os
import subprocess
import sys
import time
from pathlib import Path

from helpers import fail

BIN = Path(sys.executable).parent
# As a user who has not activated the venv: its bin folder is not on PATH, so the driver and the workers must
# find the `agv` the wheel installed beside their interpreter.
ENV = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
ENV["PATH"] = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep) if p and Path(p) != BIN)
LIMIT = 300  # s, for any one run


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
