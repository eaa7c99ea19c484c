"""The shipped AgvClosedLoop.ssp run by an SSP master, printing the plant's true pose at each 0.1 s as CSV.
Usage: ssp_closed_loop.py SSP SET STOP MASTER, MASTER `fmpy` (fmpy.ssp's loop with the SSV set SET) or `libcosim`
(cosim_ssp_execution_create, with the system's default binding: the paper set)."""
import sys
import tempfile
import zipfile

from helpers import fail

ssp, parameter_set, stop, master = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
steps = int(round(stop / 0.1))
print("t,x,y,theta")
if master == "fmpy":
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv

    values = read_ssv(ssp, resource=f"resources/{parameter_set}.ssv")
    result = simulate_ssp(ssp, stop_time=stop + 0.05, step_size=0.1, parameter_set=values)
    # fmpy's rows hold the values after the step from their time: the pose at t + 0.1.
    for k, row in enumerate(result[:steps]):
        print(",".join(repr(float(v)) for v in [(k + 1) * 0.1, row["plant.x"], row["plant.y"], row["plant.theta"]]))
elif master == "libcosim":
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    if parameter_set != "paper":
        fail("libcosim runs the default binding (the paper set) only")
    log_output_level(CosimLogLevel.WARNING)
    folder = tempfile.mkdtemp()
    zipfile.ZipFile(ssp).extractall(folder)
    ex = CosimExecution.from_ssp_file(ssp_path=folder, step_size=100_000_000)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer=observer)
    index = {info.name.decode(): info.index for info in ex.slave_infos()}
    pv = {v.name: v.valueReference for v in read_model_description(f"{folder}/resources/AgvPlant.fmu").modelVariables}
    for k in range(1, steps + 1):
        if not ex.step(step_count=1):
            fail(f"step {k} failed")
        p = observer.last_real_values(slave_index=index["plant"], variable_references=[pv["x"], pv["y"], pv["theta"]])
        print(",".join(repr(float(v)) for v in [k * 0.1, *p]))
else:
    fail(f"unknown master {master}")
