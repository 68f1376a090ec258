"""A thin, name-based wrapper over fmpy's FMU2Slave for call-by-call tests, with a logger that keeps the
FMU's messages so that tests can check what an error names."""

from __future__ import annotations

from ctypes import byref

import pytest
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

import helideck_fmu as h


class Slave:
    """One FMU instance. `get(name)` / `set(name, value)` dispatch on the variable's type."""

    def __init__(self, model_description, unzipdir: str, instance_name: str = "helideck", **start):
        self.md = model_description
        self.vars = {v.name: v for v in model_description.modelVariables}
        self.messages: list[tuple[int, str, str]] = []  # (status, category, message)

        def logger(_env, _instance, status, category, message):
            self.messages.append((status, (category or b"").decode(errors="replace"),
                                  (message or b"").decode(errors="replace")))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))  # formats the variadic message in C, as fmpy does for its own logger
        self._callbacks = cb  # keep alive as long as the instance
        self.fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                             modelIdentifier=model_description.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate(callbacks=cb, loggingOn=True)
        self.time = 0.0
        self._start = start

    # -- life cycle -------------------------------------------------------------------------------
    def initialize(self, **inputs):
        """setupExperiment(0), parameters/inputs, Initialization Mode, exit; stop time not defined."""
        self.fmu.setupExperiment(startTime=0.0)
        for k, v in self._start.items():
            self.set(k, v)
        self.fmu.enterInitializationMode()
        for k, v in inputs.items():
            self.set(k, v)
        self.fmu.exitInitializationMode()
        self.time = 0.0
        return self

    def step(self, h_: float, **inputs):
        for k, v in inputs.items():
            self.set(k, v)
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h_)
        self.time += h_

    def free(self):
        """Terminate (when the state allows it) and free; never raises, so it can run in `finally`."""
        if self.fmu is not None:
            try:
                self.fmu.terminate()
            except Exception:  # noqa: BLE001 - an instance after fmi2Error may refuse terminate; free anyway
                pass
            self.fmu.freeInstance()
            self.fmu = None

    # -- variables --------------------------------------------------------------------------------
    def var(self, name):
        try:
            return self.vars[name]
        except KeyError:
            raise AssertionError(f"modelDescription has no variable {name!r}") from None

    def get(self, name):
        v = self.var(name)
        if v.type == "Real":
            return self.fmu.getReal([v.valueReference])[0]
        if v.type == "Integer":
            return self.fmu.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return bool(self.fmu.getBoolean([v.valueReference])[0])
        raise AssertionError(f"{name}: unexpected type {v.type}")

    def set(self, name, value):
        v = self.var(name)
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            raise AssertionError(f"{name}: unexpected type {v.type}")

    def outputs(self) -> dict:
        """Every output, read in one call per type (so a snapshot compares exactly)."""
        out = {}
        for names, getter in ((h.REAL_OUTPUTS, self.fmu.getReal), (h.INT_OUTPUTS, self.fmu.getInteger),
                              (h.BOOL_OUTPUTS, self.fmu.getBoolean)):
            vals = getter([self.var(n).valueReference for n in names])
            out.update(zip(names, vals))
        return out

    def errors(self) -> list[str]:
        return [m for s, _c, m in self.messages if s >= 3]


#: FMI 2.0 status codes as the logger reports them.
FMI2_WARNING, FMI2_ERROR = 1, 3


def refused(s: Slave, call, *fragments: str) -> list[str]:
    """`call()` must raise fmi2Error and log an error message containing every one of `fragments`."""
    before = len(s.messages)
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == FMI2_ERROR, f"status {e.value.status}, expected fmi2Error"
    new = [m for st, _c, m in s.messages[before:] if st >= FMI2_ERROR]
    assert new, "fmi2Error without a logged error message"
    for f in fragments:
        assert any(f in m for m in new), f"no logged error names {f!r}: {new}"
    return new
