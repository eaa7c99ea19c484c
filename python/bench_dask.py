"""Wall time of a 200-case spec: `agv matrix --jobs 2` against the Dask driver with 2 LocalCluster workers on
this machine, for a few chunk sizes. Usage: python bench_dask.py WORKDIR (with the agv-matrix wheel installed)."""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

SPEC = """[base]
plant = "physics"
[axes]
"physics_plant.body.payload_mass" = { range = { start = 0.0, stop = 40.0, num = 10 } }
"physics_plant.tire.load_sensitivity" = { values = [0.0, 0.05, 0.1, 0.15, 0.2] }
"controller.k1" = { values = [6.0, 9.0, 12.0, 15.0] }
"""


def timed(args):
    start = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True)
    return time.perf_counter() - start


def main():
    work = Path(sys.argv[1] if len(sys.argv) > 1 else "bench-dask")
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    spec = work / "spec.toml"
    spec.write_text(SPEC)
    agv = shutil.which("agv") or sys.exit("agv is not on PATH: install the agv-matrix wheel")
    local = timed([agv, "matrix", str(spec), "--out", str(work / "local"), "--jobs", "2"])
    print(f"| 200 physics cases, agv matrix --jobs 2 | {local:.1f} s | 1.00x |")
    for chunk in [1, 5, 25]:
        dask = timed(
            [
                sys.executable,
                "-m",
                "agv_matrix",
                str(spec),
                "--out",
                str(work / f"dask-{chunk}"),
                "--local-workers",
                "2",
                "--chunk",
                str(chunk),
            ]
        )
        print(f"| 200 physics cases, Dask, 2 local workers, --chunk {chunk} | {dask:.1f} s | {dask / local:.2f}x |")


if __name__ == "__main__":
    main()
