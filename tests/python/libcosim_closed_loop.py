"""libcosim runs the closed loop of both FMI 2 FMUs from the shipped OspSystemStructure.xml and prints the
plant's and the controller's values at each 0.1 s as CSV. Usage: libcosim_closed_loop.py OspSystemStructure.xml STOP"""

import sys
from fmpy import read_model_description
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from helpers import fail

log_output_level(CosimLogLevel.WARNING)
structure, stop = sys.argv[1], float(sys.argv[2])
folder = structure.rsplit("/", 1)[0]
ex = CosimExecution.from_osp_config_file(osp_path=structure)
observer = CosimObserver.create_last_value()
ex.add_observer(observer=observer)
index = {info.name.decode(): info.index for info in ex.slave_infos()}
plant_md = read_model_description(f"{folder}/AgvPlant.fmu")
ctrl_md = read_model_description(f"{folder}/AgvController.fmu")
pv = {v.name: v.valueReference for v in plant_md.modelVariables}
cv = {v.name: v.valueReference for v in ctrl_md.modelVariables}
print("t,x,y,theta,encoderLeft,encoderRight,xEst,yEst,thetaEst")
steps = int(round(stop / 0.1))
for k in range(steps + 1):
    if k > 0 and not ex.step(step_count=1):
        fail(f"step {k} failed")
    p = observer.last_real_values(slave_index=index["plant"], variable_references=[pv["x"], pv["y"], pv["theta"]])
    e = observer.last_integer_values(
        slave_index=index["plant"], variable_references=[pv["encoderLeft"], pv["encoderRight"]]
    )
    c = observer.last_real_values(
        slave_index=index["controller"], variable_references=[cv["xEst"], cv["yEst"], cv["thetaEst"]]
    )
    print(",".join(repr(float(v)) for v in [k * 0.1, *p]) + f",{e[0]},{e[1]}," + ",".join(repr(float(v)) for v in c))
