"""The Dask driver of `agv matrix`.

Round by round, `agv matrix plan SPEC --out DIR` lists the cases the ledger DIR/results.jsonl lacks (the design's,
then the boundary search's next step in every cell); they go to the workers in chunks (`Client.map`,
`pure=False`), each chunk through the worker's long-lived `agv matrix run`; the result lines stream back
(`as_completed`) and go to `agv matrix record DIR`, which appends them to the ledger, each case once: the ledger has one
implementation, `agv`'s. When `plan` prints nothing,
`agv matrix report DIR` writes the same files as a local `agv matrix` run. Run the same command again and only
the missing cases go out.

A worker lost mid-chunk (killed, crashed) gets its chunk rerun by Dask elsewhere; a case that is refused or
diverges is a result like any other and is recorded, never retried. Workers must run the same `agv` version as
the driver: the driver checks `agv --version` on every worker before anything runs.
"""

import argparse
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path


class DriverError(Exception):
    """A refusal with a message for the user (exit code 2), or a failure (exit code 1)."""

    def __init__(self, message, code=1):
        super().__init__(message)
        self.code = code


def agv_path():
    """The `agv` binary: $AGV; else the one the wheel installed beside the running interpreter (its scripts
    directory, so that `venv/bin/python -m agv_matrix` and `venv/bin/dask worker` need no activated venv);
    else the one on PATH."""
    beside = Path(sysconfig.get_path("scripts")) / "agv"
    path = os.environ.get("AGV") or (str(beside) if beside.is_file() else None) or shutil.which("agv")
    if not path:
        raise DriverError(
            f"no `agv` beside this Python ({beside}) nor on PATH: install this package's wheel, or set AGV", 2
        )
    return path


def agv(*args, stdin=None):
    """Runs `agv ARGS`; its stdout, or a DriverError with its message and exit code."""
    done = subprocess.run([agv_path(), *args], input=stdin, capture_output=True, text=True)
    if done.returncode != 0:
        raise DriverError(done.stderr.strip() or f"agv {' '.join(args)} failed", 2 if done.returncode == 2 else 1)
    return done.stdout


def version():
    """`agv --version` of this machine."""
    return agv("--version").strip()


def worker_version():
    """`agv --version` on a worker (runs there)."""
    try:
        return subprocess.run([agv_path(), "--version"], capture_output=True, text=True, check=True).stdout.strip()
    except (DriverError, OSError, subprocess.CalledProcessError) as e:
        return f"no working agv ({e})"


_VERSIONS = {}


def known_worker_version():
    """`worker_version()`, asked once per binary: remembered by the file's path, size and modification time, so
    that a chunk's check costs a stat rather than a process while the same `agv` stays installed."""
    try:
        path = agv_path()
        stat = os.stat(path)
    except (DriverError, OSError):
        return worker_version()
    key = (path, stat.st_size, stat.st_mtime_ns)
    if key not in _VERSIONS:
        _VERSIONS[key] = worker_version()
    return _VERSIONS[key]


class CaseRunner:
    """One `agv matrix run --jobs 1` that lives as long as the worker and runs the case lines it is given, one at
    a time: a fresh process a chunk cost some 11 ms of CPU more (measured over a tune's 3,191 cases), an eighth
    of a case. Its stderr goes to a file, read back when it fails."""

    def __init__(self, path):
        import tempfile

        self.errors = tempfile.TemporaryFile(mode="w+")
        self.process = subprocess.Popen(
            [path, "matrix", "run", "--jobs", "1"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self.errors,
            text=True,
            bufsize=1,
        )

    def run(self, lines):
        """The ledger lines of the case lines `lines`, one each, in their order (`--jobs 1`)."""
        try:
            self.process.stdin.write("".join(line + "\n" for line in lines))
            self.process.stdin.flush()
            results = [self.process.stdout.readline() for _ in lines]
        except (BrokenPipeError, OSError):
            results = [""]
        if not all(result.endswith("\n") for result in results):
            self.process.kill()
            code = self.process.wait()
            self.errors.seek(0)
            raise RuntimeError(f"agv matrix run failed ({code}): {self.errors.read().strip()}")
        return [result.rstrip("\n") for result in results]

    def alive(self):
        """Whether its process still runs."""
        return self.process.poll() is None


_RUNNERS = {}


def run_chunk(lines, expected_version):
    """Runs case lines on a worker, through a `CaseRunner` of the worker's thread (a new one after a failure,
    which Dask then retries); returns their ledger lines."""
    import threading

    found = known_worker_version()
    if found != expected_version:
        raise DriverError(f"this worker runs {found}, the driver {expected_version}", 2)
    key = (agv_path(), threading.get_ident())
    runner = _RUNNERS.get(key)
    if runner is None or not runner.alive():
        runner = _RUNNERS[key] = CaseRunner(key[0])
    try:
        return runner.run(lines)
    except RuntimeError:
        del _RUNNERS[key]
        raise


def record(out, lines):
    """Hands result lines to `agv matrix record OUT`, which appends those not yet in the ledger."""
    if lines:
        agv("matrix", "record", str(out), stdin="".join(line + "\n" for line in lines))


def check_workers(client, expected):
    """Refuses workers whose `agv --version` differs from the driver's."""
    found = client.run(worker_version)
    wrong = {worker: v for worker, v in found.items() if v != expected}
    if not found:
        raise DriverError("the cluster has no workers", 2)
    if wrong:
        listed = ", ".join(f"{worker}: {v}" for worker, v in sorted(wrong.items()))
        raise DriverError(
            f"workers run another agv than this driver's {expected}: {listed}; install the same wheel on every machine",
            2,
        )
    return len(found)


def run_matrix(client, spec, out, chunk, force, retries, log):
    """The rounds of plan, run on the cluster and append, then the report."""
    from dask.distributed import as_completed

    expected = version()
    workers = check_workers(client, expected)
    log(f"agv-matrix: {workers} workers run {expected}")
    Path(out).mkdir(parents=True, exist_ok=True)
    plan_args = ["matrix", "plan", str(spec), "--out", str(out)] + (["--force"] if force else [])
    agv(*plan_args)  # records the spec in DIR, or refuses another spec's folder
    for round_number in range(1, 10_000):
        # `plan --out` lists only what the ledger lacks.
        lines = agv(*plan_args).splitlines()
        if not lines:
            break
        chunks = [lines[i : i + chunk] for i in range(0, len(lines), chunk)]
        log(f"agv-matrix: round {round_number}: {len(lines)} cases in {len(chunks)} chunks")
        futures = client.map(run_chunk, chunks, expected_version=expected, pure=False, retries=retries)
        for future in as_completed(futures):
            record(out, future.result())
    agv("matrix", "report", str(out))
    log(f"agv-matrix: wrote {out}")


def run_tune(client, spec, out, jobs, retries, budget, log):
    """`agv tune SPEC --remote`: the search runs here, each case it needs runs on a worker (`agv matrix run`, as
    in a matrix), and its ledger line goes back to the search, which appends it to its ledger and writes the
    tune's files. The search is the local one, so tune.json is a local tune's, byte for byte.

    One case a task: tasks of 2 and 4 cases (gathered as the search wrote them) saved the driver some 10 ms of
    CPU a task, but the tune took no less time (book/src/tuning.md)."""
    import threading

    expected = version()
    workers = check_workers(client, expected)
    jobs = jobs or 2 * workers
    log(f"agv-matrix: {workers} workers run {expected}; up to {jobs} cases in flight")
    Path(out).mkdir(parents=True, exist_ok=True)
    search = subprocess.Popen(
        [agv_path(), "tune", str(spec), "--out", str(out), "--remote", "--jobs", str(jobs)]
        + (["--budget", str(budget)] if budget else []),
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
        bufsize=1,
    )
    lock = threading.Lock()
    failures = []

    def answer(future):
        # Runs on the client's thread as each task finishes; a case lost for good ends the search.
        try:
            lines = future.result()
        except Exception as e:  # noqa: BLE001 - any worker failure ends the tune, with its message
            failures.append(e)
            search.kill()
            return
        with lock:
            try:
                search.stdin.write("".join(line + "\n" for line in lines))
                search.stdin.flush()
            except (BrokenPipeError, ValueError):
                pass  # the search has ended; its exit code says why

    futures = []
    for line in search.stdout:
        if line.strip():
            future = client.submit(
                run_chunk, [line.rstrip("\n")], expected_version=expected, pure=False, retries=retries
            )
            future.add_done_callback(answer)
            futures.append(future)
    code = search.wait()
    if failures:
        raise DriverError(f"a case could not be run: {failures[0]}")
    if code != 0:
        raise DriverError(f"agv tune --remote failed (exit code {code})", 2 if code == 2 else 1)
    log(f"agv-matrix: {len(futures)} cases ran on the cluster; wrote {out}")


def add_cluster_arguments(parser):
    """Where the cases run: a running scheduler, or a LocalCluster the driver starts."""
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="address of a running Dask scheduler, tcp://HOST:8786")
    where.add_argument(
        "--local-workers", type=int, help="start a LocalCluster of N single-threaded worker processes on 127.0.0.1"
    )


def driver_parser(prog, description, what, folder, task):
    """The arguments the matrix's and the tune's drivers share: the `what` spec, its `folder`, where the cases
    run and how often a `task` whose worker failed reruns."""
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("spec", help=f"the {what} spec (TOML)")
    parser.add_argument("--out", required=True, help=folder)
    add_cluster_arguments(parser)
    parser.add_argument("--retries", type=int, default=3, help=f"reruns of a {task} whose worker failed (default 3)")
    return parser


def tune_main(argv):
    parser = driver_parser(
        "python -m agv_matrix tune",
        "Run `agv tune SPEC` with its cases on Dask distributed: the same tune.json as a local tune.",
        "tune",
        "the tune folder (its ledger resumes a killed tune)",
        "case",
    )
    parser.add_argument("--jobs", type=int, default=0, help="cases in flight (default: twice the workers)")
    parser.add_argument("--budget", type=int, help="evaluations, overriding the spec's [tune] budget")
    args = parser.parse_args(argv)
    if args.jobs < 0:
        parser.error("--jobs must be >= 0")
    if args.budget is not None and args.budget < 1:
        parser.error("--budget must be >= 1")
    return with_client(
        args, lambda client, log: run_tune(client, args.spec, args.out, args.jobs, args.retries, args.budget, log)
    )


# Dask's housekeeping at its default rates costs an idle 2-worker LocalCluster about 16 % of one core (measured on
# this project's 2-core machine: 4.7 s of CPU in 30 s, 0.6 s with these), which on 2 cores is time taken from
# the cases. Each rate feeds only the dashboard or a watchdog, which this driver does not start or can do
# with at a second's resolution. The last entry is no rate but the scheduler's hand-out of tasks.
QUIET_DASK = {
    # The event loop's responsiveness probe (default 20 ms): the warning of a blocked loop.
    "distributed.admin.tick.interval": "1s",
    # The worker's statistical profiler (default a sample every 10 ms): the dashboard's profile plot.
    "distributed.worker.profile.enabled": False,
    # CPU, memory and network counters (default 500 ms): the dashboard's system plots.
    "distributed.admin.system-monitor.interval": "2s",
    # The nanny's memory limit check (default 100 ms).
    "distributed.worker.memory.monitor-interval": "1s",
    # Tasks go to the workers as they are submitted (default 1.1: held on the scheduler until a thread is free),
    # so that a worker's next case is there when its last one ends, not a round trip later.
    "distributed.scheduler.worker-saturation": float("inf"),
}


def with_client(args, body):
    """Runs `body(client, log)` on the cluster that `args` names (a LocalCluster with `QUIET_DASK`'s rates; a
    running scheduler's workers keep their own); the exit code."""
    log = lambda message: print(message, file=sys.stderr, flush=True)  # noqa: E731
    try:
        import dask
        from dask.distributed import Client, LocalCluster

        with dask.config.set(QUIET_DASK):
            if args.local_workers is not None:
                if args.local_workers < 1:
                    raise DriverError("--local-workers must be >= 1", 2)
                with LocalCluster(
                    n_workers=args.local_workers,
                    threads_per_worker=1,
                    processes=True,
                    host="127.0.0.1",
                    dashboard_address=None,
                ) as cluster, Client(cluster) as client:
                    body(client, log)
            else:
                with Client(args.scheduler, timeout="30s") as client:
                    body(client, log)
    except DriverError as e:
        log(f"agv-matrix: error: {e}")
        return e.code
    except KeyboardInterrupt:
        log("agv-matrix: interrupted; the ledger holds every case that finished: run the same command to resume")
        return 130
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["tune"]:
        return tune_main(argv[1:])
    parser = driver_parser(
        "python -m agv_matrix",
        "Run an agv matrix spec on Dask distributed, with the files of a local `agv matrix` run.",
        "matrix",
        "the matrix folder (resumed if it holds this spec's ledger)",
        "chunk",
    )
    parser.add_argument("--chunk", type=int, default=4, help="cases per task (default 4)")
    parser.add_argument("--force", action="store_true", help="use a folder that holds another spec's results")
    args = parser.parse_args(argv)
    if args.chunk < 1:
        parser.error("--chunk must be >= 1")
    return with_client(
        args, lambda client, log: run_matrix(client, args.spec, args.out, args.chunk, args.force, args.retries, log)
    )
