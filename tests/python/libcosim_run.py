"""libcosim (libcosimpy) runs the FMI 2 AgvController for its default experiment; instances with different
parameters in one execution stay independent. Usage: libcosim_run.py FMU"""

import sys
from fmpy import read_model_description
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
from helpers import fail
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

log_output_level(CosimLogLevel.WARNING)

path = sys.argv[1]
md = read_model_description(path)
vr = {v.name: v.valueReference for v in md.modelVariables}
stop = float(md.defaultExperiment.stopTime)
step = float(md.defaultExperiment.stepSize)
step_ns = int(round(step * 1e9))


def execution(instances):
    """One execution with an instance per entry of `instances` (name -> reference speed)."""
    ex = CosimExecution.from_step_size(step_size=step_ns)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer=observer)
    indices = {}
    for name, speed in instances.items():
        indices[name] = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=path, instance_name=name))
        ex.real_initial_value(slave_index=indices[name], variable_reference=vr["referenceSpeed"], value=speed)
    return ex, observer, indices


# The whole default experiment, one instance.
ex, observer, idx = execution({"controller": 0.05})
if not ex.simulate_until(target_time=int(stop * 1e9)):
    fail("simulate_until failed")
status = ex.status()
ref = observer.last_real_values(slave_index=idx["controller"], variable_references=[vr["refX"], vr["refY"]])
finished = observer.last_boolean_values(slave_index=idx["controller"], variable_references=[vr["finished"]])
print(
    f"ok: default experiment to t = {status.current_time / 1e9:.2f} s, "
    f"reference at ({ref[0]:.4f}, {ref[1]:.4f}), finished {finished[0]}"
)
if abs(status.current_time / 1e9 - stop) > step or not finished[0]:
    fail("did not reach the end of the default experiment")
if abs(ref[0] - 1.4) > 1e-9 or abs(ref[1] - 1.4) > 1e-9:
    fail(f"reference did not end at the goal: {ref}")

# Three instances with different reference speeds in one execution, against each alone.
speeds = {"slow": 0.03, "paper": 0.05, "fast": 0.08}
together, obs, idx = execution(speeds)
together.simulate_until(target_time=int(10e9))
names = ["refX", "refY", "vCmd", "wheelSpeedRightCmd"]
for name, speed in speeds.items():
    shared = obs.last_real_values(slave_index=idx[name], variable_references=[vr[n] for n in names])
    alone, alone_obs, alone_idx = execution({name: speed})
    alone.simulate_until(target_time=int(10e9))
    single = alone_obs.last_real_values(slave_index=alone_idx[name], variable_references=[vr[n] for n in names])
    if shared != single:
        fail(f"instance {name} differs when run beside others: {shared} vs {single}")
    print(f"ok: instance {name} (vr {speed}) independent: refX {shared[0]:.6f}")
