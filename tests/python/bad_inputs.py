"""Every bad input driven through fmpy gets an error status and a log message saying what was wrong.
Usage: bad_inputs.py FMU VERSION"""
import math
import sys
from helpers import Loaded, expect_error, fail

path, version = sys.argv[1], int(sys.argv[2])
set_real = "setReal" if version == 2 else "setFloat64"


def fresh(**params):
    loaded = Loaded(path, version)
    loaded.instantiate()
    if version == 2:
        loaded.call(loaded.fmu.setupExperiment, None, 0.0)
    loaded.set(**params)
    return loaded


# Wrong GUID / instantiation token: instantiate returns NULL and says why.
wrong = Loaded(path, version)
wrong.fmu.guid = "{00000000-0000-0000-0000-000000000000}"
try:
    wrong.instantiate()
    fail("instantiate with a wrong token succeeded")
except Exception:
    pass
if not any("does not match" in m for m in wrong.messages):
    fail(f"no message about the token: {wrong.messages}")
print("ok: wrong token refused")

f = fresh()
vr = f.vr
model = f.md.modelName
# Names of this model's variables for each kind of bad input.
NAMES = {
    "AgvController": {"integer": "encoderLeft", "real_parameter": "k1", "output": "vCmd", "invalid": [
        ("wheelRadius", -0.05, "wheelRadius: must be > 0"),
        ("sampleTime", 0.0, "sampleTime: must be > 0"),
        ("eta1", 0.0, "eta1: must be > 0"),
        ("goalX", 0.0, "must differ from the start"),
        ("odometryMethod", 7, "odometryMethod: must be 0, 1 or 2"),
        ("encoderCountsPerRev", 0, "encoderCountsPerRev: must be > 0"),
    ]},
    "AgvPlant": {"integer": "encoderCountsPerMotorRev", "real_parameter": "chassisMass", "output": "x", "invalid": [
        ("wheelRadiusLeft", -0.05, "wheelRadiusLeft: must be > 0"),
        ("physicsStep", 0.0, "physicsStep: must be > 0"),
        ("frictionCoefficient", -1.0, "frictionCoefficient: must be > 0"),
        ("frictionCoefficient", 0.12, "slidingFrictionCoefficient: must be <= frictionCoefficient (0.12)"),
        ("zoneRadius", -1.0, "zoneRadius: must be >= 0"),
        ("encoderCountsPerMotorRev", 0, "encoderCountsPerMotorRev: must be > 0"),
        ("payloadX", 2.0, "would tip"),
    ]},
}[model]
expect_error(f, "unknown value reference", getattr(f.fmu, set_real), [999], [1.0], keyword="unknown value reference 999")
expect_error(f, "wrong type", getattr(f.fmu, set_real), [vr[NAMES["integer"]]], [1.0], keyword="not Real")
expect_error(f, "NaN parameter", getattr(f.fmu, set_real), [vr[NAMES["real_parameter"]]], [math.nan], keyword=f"{NAMES['real_parameter']} must be finite")
expect_error(f, "setting an output", getattr(f.fmu, set_real), [vr[NAMES["output"]]], [1.0], keyword="is an output")
expect_error(f, "doStep before initialization", f.fmu.doStep, 0.0, 0.1, keyword="not allowed in mode Instantiated")
expect_error(f, "exit before enter", f.fmu.exitInitializationMode, keyword="not allowed in mode Instantiated")

for name, value, keyword in NAMES["invalid"]:  # each refused at exitInitializationMode, naming the field
    params = {name: value}
    if name == "goalX":
        params["goalY"] = 0.0
    if name == "payloadX":
        params["payloadMass"] = 50.0
    g = fresh(**params)
    if version == 2:
        g.call(g.fmu.enterInitializationMode)
    else:
        g.call(g.fmu.enterInitializationMode, None, 0.0)
    expect_error(g, f"invalid {name}", g.fmu.exitInitializationMode, keyword=keyword)

h = Loaded(path, version)
h.init()
expect_error(h, "fixed parameter after initialization", getattr(h.fmu, set_real), [vr[NAMES["real_parameter"]]], [5.0], keyword="fixed parameter")
h.step(0.0, 0.1)
expect_error(h, "doStep at a wrong communication point", h.fmu.doStep, 0.5, 0.1, keyword="not the end of the last step")
expect_error(h, "doStep with h = 0", h.fmu.doStep, 0.1, 0.0, keyword="must be > 0")
expect_error(h, "doStep with h < 0", h.fmu.doStep, 0.1, -0.1, keyword="must be > 0")
# After the refused calls the instance goes on normally.
h.step(0.1, 0.1)
print("ok: the instance steps on after refused calls")
