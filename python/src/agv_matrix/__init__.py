"""The AGV slip-robustness matrix on Dask distributed.

`python -m agv_matrix SPEC.toml --out DIR --scheduler tcp://HOST:8786` (or `--local-workers N`) runs the same
cases as `agv matrix SPEC.toml --out DIR` on a Dask cluster and writes the same files. It drives the three
steps of the `agv` binary this wheel carries (`agv matrix plan`, `run`, `report`) and never re-implements them.
"""
