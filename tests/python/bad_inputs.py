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
# Names of this model's variables for each kind of bad input; an invalid value's entry is (name, value) when it
# is refused as out of its range ("name: must be in ..."), else (name, value, what the refusal says).
NAMES = {
    "AgvController": {
        "integer": "encoderLeft",
        "real_parameter": "k1",
        "output": "vCmd",
        "invalid": [
            ("wheelRadius", -0.05, "wheelRadius: must be in [0.001, 10]"),
            ("sampleTime", 0.0),
            ("sampleTime", 5e-324),
            ("eta1", 0.0),
            ("eta3", 1e308),
            ("startCurvature", 1e308),
            ("goalX", -1e308),
            ("goalX", 0.0, "must differ from the start"),  # with goalY = 0
            ("odometryMethod", 7, "odometryMethod: must be 0, 1 or 2"),
            ("encoderCountsPerRev", 0),
            ("speedProfile", 2, "speedProfile: must be 0 or 1"),
            ("maxAcceleration", -0.1),
            ("frictionMargin", 1.5),
            # With the limited profile: an S-curve longer than the path (150 s of ramp at 0.05 m/s).
            ("maxJerk", 0.001, "maxJerk: with maxJerk the profile needs"),
            ("ekfEncoderNoise", -1e-5),
            ("ekfAlongSlipNoise", -1e-6),
            ("ekfLateralSlipNoise", 2.0),
            ("ekfGyroNoiseDensity", -0.01),
            ("ekfBiasRandomWalk", -1.0),
            ("ekfGyroScaleSigma", 0.9),
            ("ekfRadiusRatioSigma", -0.001),
            ("ekfSlipGate", 0.0),
            ("ekfTurnScaleSigma", -0.05),
            ("ekfTurnScaleWalk", -0.01),
            ("ekfTravelScaleSigma", 0.9),
            ("markerGridSpacing", -0.5),
            ("markerGridColumns", -1, "markerGridColumns: must be >= 0"),
            ("beaconCount", 9, "beaconCount: must be at most 8"),
            ("beacon3Height", 1e9),
            ("ekfMarkerGate", 0.5),
            ("ekfBeaconRangeSigma", -0.01),
            ("odometrySource", 2, "odometrySource: must be 0 or 1"),
            ("measuringWheelRadius", -0.03),
        ],
    },
    "AgvPlant": {
        "integer": "encoderCountsPerRev",
        "real_parameter": "chassisMass",
        "output": "x",
        "invalid": [
            ("wheelRadiusLeft", -0.05),
            ("physicsStep", 0.0),
            ("physicsStep", 5e-324),
            ("chassisMass", 1e308),
            ("motorResistance", 1e-300),
            ("frictionCoefficient", -1.0),
            ("frictionCoefficient", 0.12, "slidingFrictionCoefficient: must be <= frictionCoefficient (0.12)"),
            ("zoneRadius", -1.0),
            ("encoderCountsPerRev", 0, "encoderCountsPerRev: must be a whole number"),
            ("payloadX", 2.0, "would tip"),
            ("setpointRamp", -5.0),
            ("tireModel", 2, "tireModel: must be 0 or 1"),
            ("gyroBiasCorrelationTime", 0.0),
            ("gyroNoiseDensity", -0.01),
            ("gyroBiasInstability", -1.0),
            ("markerReaderWindow", -0.1),
            ("markerReaderMissProbability", 1.5),
            ("markerSurveyPositionError", -0.001),
            ("markerGridSpacing", -0.5),
            ("beaconReceiverRate", 0.0),
            ("beacon8X", 1e300),
            ("measuringPreload", -1.0),
        ],
    },
}[model]
expect_error(
    f, "unknown value reference", getattr(f.fmu, set_real), [999], [1.0], keyword="unknown value reference 999"
)
expect_error(f, "wrong type", getattr(f.fmu, set_real), [vr[NAMES["integer"]]], [1.0], keyword="not Real")
expect_error(
    f,
    "NaN parameter",
    getattr(f.fmu, set_real),
    [vr[NAMES["real_parameter"]]],
    [math.nan],
    keyword=f"{NAMES['real_parameter']} must be finite",
)
expect_error(f, "setting an output", getattr(f.fmu, set_real), [vr[NAMES["output"]]], [1.0], keyword="is an output")
expect_error(f, "doStep before initialization", f.fmu.doStep, 0.0, 0.1, keyword="not allowed in mode Instantiated")
expect_error(f, "exit before enter", f.fmu.exitInitializationMode, keyword="not allowed in mode Instantiated")

# How many checks this script makes for this model, so that the caller sees none was skipped.
print(f"checks: {7 + len(NAMES['invalid']) + 6 + 5 * (model == 'AgvController')}")

for name, value, *message in NAMES["invalid"]:  # each refused at exitInitializationMode, naming the field
    keyword = message[0] if message else f"{name}: must be in"  # a range's refusal unless the entry says
    params = {name: value}
    if name == "goalX" and value == 0.0:
        params["goalY"] = 0.0
    if name == "payloadX":
        params["payloadMass"] = 50.0
    if name == "maxJerk" and value == 0.001:
        params["speedProfile"] = 1
    if name == "markerGridColumns":
        params["markerGridSpacing"] = 1.0
    g = fresh(**params)
    if version == 2:
        g.call(g.fmu.enterInitializationMode)
    else:
        g.call(g.fmu.enterInitializationMode, None, 0.0)
    expect_error(g, f"invalid {name}", g.fmu.exitInitializationMode, keyword=keyword)

h = Loaded(path, version)
h.init()
expect_error(
    h,
    "fixed parameter after initialization",
    getattr(h.fmu, set_real),
    [vr[NAMES["real_parameter"]]],
    [5.0],
    keyword="fixed parameter",
)
h.step(0.0, 0.1)
expect_error(h, "doStep at a wrong communication point", h.fmu.doStep, 0.5, 0.1, keyword="not the end of the last step")
expect_error(h, "doStep with h = 0", h.fmu.doStep, 0.1, 0.0, keyword="must be > 0")
expect_error(h, "doStep with h < 0", h.fmu.doStep, 0.1, -0.1, keyword="must be > 0")
# A step the FMU will not take in reasonable time is refused at once, not run for hours.
expect_error(h, "doStep with h = 1e300", h.fmu.doStep, 0.1, 1e300, keyword="refused")
# After the refused calls the instance goes on normally.
h.step(0.1, 0.1)
print("ok: the instance steps on after refused calls")

if model == "AgvController":
    # Sampling starts at the start time, however far from 0: the reference leaves A at t = startTime.
    late = Loaded(path, version)
    start = 1e12
    late.init(start=start)
    for k in range(3):
        late.step(start + k * 0.1, 0.1)
    ref_x, ref_y = late.real("refX", "refY")
    along = math.hypot(ref_x, ref_y)
    if not abs(along - 3 * 0.1 * 0.05) < 1e-9:
        fail(f"start time 1e12: the reference went {along} m in 3 samples, not 0.015 m")
    print(f"ok: start time 1e12 samples from the start time ({along:.4f} m in 3 samples)")

    # The limited speed profile takes 44.6 s on the paper's path: an experiment that stops at 20 s is refused,
    # naming stopTime; one that stops at 60 s is not.
    def limited_until(stop):
        g = Loaded(path, version)
        g.instantiate()
        if version == 2:
            g.call(g.fmu.setupExperiment, None, 0.0, stop)
        g.set(speedProfile=1)
        if version == 2:
            g.call(g.fmu.enterInitializationMode)
        else:
            g.call(g.fmu.enterInitializationMode, None, 0.0, stop)
        return g

    short = limited_until(20.0)
    expect_error(
        short,
        "limited profile past stopTime",
        short.fmu.exitInitializationMode,
        keyword="stopTime: 20 s is before the limited speed profile",
    )
    long = limited_until(60.0)
    long.call(long.fmu.exitInitializationMode)
    long.step(0.0, 0.1)
    print("ok: the limited profile within stopTime initializes and steps")

    # A marker reading the EKF cannot use (an id not on its map, a negative range) is a warning of the step that
    # took it, with a message, once; the controller goes on.
    def warned(what, keyword, **inputs):
        g = Loaded(path, version)
        g.init(estimator=2, standstillTime=0.0, markerGridSpacing=1.0, markerGridColumns=3, beaconCount=1)
        g.step(0.0, 0.1)
        g.set(**inputs)
        before = len(g.messages)
        status = g.step(0.1, 0.1)
        new = g.messages[before:]
        if not any(keyword in m for m in new):
            fail(f"{what}: no message with {keyword!r}; got {new} (status {status})")
        g.step(0.2, 0.1)
        if len(g.messages) != before + len(new):
            fail(f"{what}: told again at the next step: {g.messages[before:]}")
        print(f"ok: {what}: {new[-1]}")

    off_map = "markerId 99 (reading 1) is not on the map of 3 markers"
    warned("marker id not on the map", off_map, markerCount=1, markerId=99, markerCapturedAt=0.1)
    negative = "beaconRange1 is -2 m (epoch 1): a range cannot be negative"
    warned("negative beacon range", negative, beaconEpoch=1, beaconRange1=-2.0, beaconCapturedAt=0.1)
