"""FMU state through fmpy: get, set, serialize, deserialize into a fresh instance; garbage bytes refused.
Usage: state_roundtrip.py FMU VERSION"""

import math
import sys
from helpers import Loaded, expect_error, fail

path, version = sys.argv[1], int(sys.argv[2])
TS = 0.1
probe = Loaded(path, version, "probe")
INPUTS = [v for v in probe.md.modelVariables if v.causality == "input"]
OUT = [v.name for v in probe.md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]


def counts(k):
    """Deterministic inputs: encoder counts of a robot turning gently, or wheel-speed setpoints that vary."""
    values = {}
    for i, v in enumerate(INPUTS):
        if v.type in ("Integer", "Int32"):
            values[v.name] = (30 + i) * k + (k * k) // (50 - 10 * i)
        else:
            values[v.name] = 1.5 + 0.5 * math.sin(k / (7.0 + i))
    return values


def run(loaded, k0, k1):
    rows = []
    for k in range(k0, k1):
        loaded.set(**counts(k))
        rows.append(loaded.real(*OUT))
        loaded.step(k * TS, TS)
    return rows


a = Loaded(path, version, "a")
a.init()
run(a, 0, 100)
state = a.fmu.getFMUState() if version == 3 else a.fmu.getFMUstate()
first = run(a, 100, 200)
(a.fmu.setFMUState if version == 3 else a.fmu.setFMUstate)(state)
again = run(a, 100, 200)
if first != again:
    fail("restored state did not continue identically")
print("ok: get/set state continues bit-identically")

data = (a.fmu.serializeFMUState if version == 3 else a.fmu.serializeFMUstate)(state)
b = Loaded(path, version, "b")
b.init()
restored = (b.fmu.deserializeFMUState if version == 3 else b.fmu.deSerializeFMUstate)(data)
(b.fmu.setFMUState if version == 3 else b.fmu.setFMUstate)(restored)
fresh = run(b, 100, 200)
if first != fresh:
    fail("a fresh instance from the serialized state did not continue identically")
print(f"ok: serialized state ({len(data)} bytes) continues bit-identically in a fresh instance")

deserialize = b.fmu.deserializeFMUState if version == 3 else b.fmu.deSerializeFMUstate
expect_error(b, "garbage state bytes", deserialize, bytes(range(256)) * 4, keyword="not an FMU state")
expect_error(b, "truncated state bytes", deserialize, data[: len(data) // 2], keyword="FMU state")

# Reset restores start values and time 0: the run from 0 repeats.
c = Loaded(path, version, "c")
c.init()
one = run(c, 0, 50)
c.fmu.reset()
if version == 2:
    c.fmu.setupExperiment(startTime=0.0)
    c.fmu.enterInitializationMode()
else:
    c.fmu.enterInitializationMode(startTime=0.0)
c.fmu.exitInitializationMode()
two = run(c, 0, 50)
if one != two:
    fail("after reset the run differs")
print("ok: reset restores everything")
