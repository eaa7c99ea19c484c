"""Helpers for the end-to-end scripts: load an FMU with fmpy, capture its log, check outcomes."""

import contextlib
import io
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave


class Loaded:
    """One FMU instance through fmpy, with its log messages collected in `messages`."""

    def __init__(self, path, version, name="instance"):
        self.md = read_model_description(path)
        self.version = version
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        directory = extract(path)
        cls = FMU2Slave if version == 2 else FMU3Slave
        self.fmu = cls(
            guid=self.md.guid,
            unzipDirectory=directory,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )

    def instantiate(self):
        if self.version == 2:
            with self.captured():
                self.fmu.instantiate(loggingOn=False)
        else:

            def log(env, status, category, message):
                self.messages.append(message.decode())

            self.fmu.instantiate(loggingOn=False, logMessage=log)

    @contextlib.contextmanager
    def captured(self):
        """fmpy's FMI 2 logger prints '[STATUS] message': collect those lines."""
        buffer = io.StringIO()
        with contextlib.redirect_stdout(buffer):
            try:
                yield
            finally:
                self.messages.extend(buffer.getvalue().splitlines())

    def call(self, fn, *args):
        with self.captured():
            return fn(*args)

    def init(self, start=0.0, **params):
        self.instantiate()
        if self.version == 2:
            self.call(self.fmu.setupExperiment, None, start)
        self.set(**params)
        if self.version == 2:
            self.call(self.fmu.enterInitializationMode)
            self.call(self.fmu.exitInitializationMode)
        else:
            self.call(self.fmu.enterInitializationMode, None, start)
            self.call(self.fmu.exitInitializationMode)

    def set(self, **values):
        for name, value in values.items():
            vr = [self.vr[name]]
            if isinstance(value, bool):
                self.call(self.fmu.setBoolean, vr, [value])
            elif isinstance(value, int):
                self.call(self.fmu.setInteger if self.version == 2 else self.fmu.setInt32, vr, [value])
            else:
                self.call(self.fmu.setReal if self.version == 2 else self.fmu.setFloat64, vr, [value])

    def real(self, *names):
        get = self.fmu.getReal if self.version == 2 else self.fmu.getFloat64
        return self.call(get, [self.vr[n] for n in names])

    def step(self, t, h):
        if self.version == 2:
            return self.call(self.fmu.doStep, t, h)
        return self.call(self.fmu.doStep, t, h)


def expect_error(loaded, what, fn, *args, keyword):
    """The call must fail with an error status and a log message containing `keyword`."""
    before = len(loaded.messages)
    try:
        loaded.call(fn, *args)
    except Exception as e:
        status = getattr(e, "status", None)
        if status is not None and status < 3:
            fail(f"{what}: status {status}, expected Error")
    else:
        fail(f"{what}: the call succeeded")
    new = loaded.messages[before:]
    if not any(keyword in m for m in new):
        fail(f"{what}: no log message with {keyword!r}; got {new}")
    print(f"ok: {what}: {new[-1]}")


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)
