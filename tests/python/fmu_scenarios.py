"""Low-level scenarios driving an FMU through fmpy's FMU2Slave.

Each scenario runs in its own Python process (test_slave.py starts them), so that a crash of the
FMU fails that one test instead of ending the run:

    python fmu_scenarios.py UNZIPPED_FMU_DIR SCENARIO [DESIGN]

The scenarios are the same for every FMU: what they need to know about one (which parameters
make another run, which inputs and parameters it must refuse, what its run must reach) is its
entry in fmus.py, found by the modelIdentifier of the extracted FMU; the variables they call
come from its model description.

With DESIGN (a track design of tracks/, e.g. `slab`), every instance a scenario makes gets the
design's values as start values: the host sets them after instantiation (and after a reset),
before the scenario's own parameters, and the design's entry in fmus.DESIGNS replaces the FMU's
`bad_parameters` (design values the FMU must refuse at initialization).

A scenario asserts what it checks and prints "scenario NAME: passed" at the end. The reference
for "continues correctly" is always a fresh instance that never saw the disturbing call, run
with the same steps, compared bit for bit.
"""

import math
import random
import sys
from ctypes import byref, c_double, c_uint

from pathlib import Path

from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
    fmi2FMUstate,
    free,
)

H = 1e-4  # communication step [s] (the default internal step)
STEPS = 200  # 0.02 s: the flat hits at s0 / v = 0.1 m / 18 m/s = 5.6 ms
ERROR_STATUSES = (fmi2Error,)

# Set by load(): the extracted FMU, its model description, its variables by name, its outputs,
# its test data (fmus.FMUS), and the design's start values (empty: none).
UNZIP_DIR = None
MD = None
VARIABLES = {}
OUTPUTS = []
DATA = {}
DESIGN = {}


def load(directory, design=None):
    global UNZIP_DIR, MD, VARIABLES, OUTPUTS, DATA, DESIGN
    UNZIP_DIR = directory
    MD = read_model_description(directory)
    VARIABLES = {v.name: v for v in MD.modelVariables}
    OUTPUTS = [v for v in MD.modelVariables if v.causality == "output"]
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import fmus

    DATA = fmus.FMUS[MD.coSimulation.modelIdentifier]
    if design is not None:
        DESIGN = fmus.design_start_values(design)
        DATA = {**DATA, **fmus.DESIGNS[design]}


def with_design(parameters):
    """The parameters a host sets before initialization: the design's start values, then
    `parameters`."""
    return {**DESIGN, **(parameters or {})}


def first(causality, *types):
    """The first variable of this causality (and one of these types) in the model description."""
    return next(v for v in MD.modelVariables if v.causality == causality and (not types or v.type in types))

# ---------------------------------------------------------------------------------------------
# Logging: every message the FMU sends is kept, so that a refused call can be checked to have
# logged a reason.

LOG = []


def _logger(component_environment, instance_name, status, category, message):
    LOG.append((instance_name.decode() if instance_name else "", status, (category or b"").decode(), (message or b"").decode()))


CALLBACKS = fmi2CallbackFunctions()
CALLBACKS.logger = fmi2CallbackLoggerTYPE(_logger)
CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
try:
    from fmpy.logging import addLoggerProxy

    addLoggerProxy(byref(CALLBACKS))
except Exception as e:  # pragma: no cover - fmpy ships the proxy for linux64
    print(f"no logger proxy: {e}")


def errors_logged():
    return [m for m in LOG if m[1] >= fmi2Error]


# ---------------------------------------------------------------------------------------------


class Instance:
    """One FMU instance with the host's bookkeeping of the communication time."""

    count = 0

    def __init__(self, parameters=None, inputs=None, initialize=True, name=None):
        Instance.count += 1
        self.fmu = FMU2Slave(
            guid=MD.guid,
            unzipDirectory=UNZIP_DIR,
            modelIdentifier=MD.coSimulation.modelIdentifier,
            instanceName=name or f"{MD.coSimulation.modelIdentifier.lower()}{Instance.count}",
        )
        self.fmu.instantiate(callbacks=CALLBACKS, loggingOn=False)
        self.time = 0.0
        if initialize:
            self.initialize(parameters, inputs)

    def initialize(self, parameters=None, inputs=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.set(with_design(parameters))
        self.fmu.enterInitializationMode()
        self.set(inputs or {})
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def set(self, values):
        for name, value in values.items():
            v = VARIABLES[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [value])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [value])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [value])
            else:
                raise AssertionError(f"{name} has type {v.type}")

    def get(self, name):
        v = VARIABLES[name]
        if v.type == "Real":
            return self.fmu.getReal([v.valueReference])[0]
        if v.type == "Boolean":
            return self.fmu.getBoolean([v.valueReference])[0]
        return self.fmu.getInteger([v.valueReference])[0]

    def outputs(self):
        """Every output, exactly (reals as their bit patterns)."""
        values = []
        for v in OUTPUTS:
            x = self.get(v.name)
            values.append(x.hex() if isinstance(x, float) else int(x))
        return tuple(values)

    def step(self, h, time_next=None):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h, noSetFMUStatePriorToCurrentPoint=False)
        self.time = self.time + h if time_next is None else time_next

    def run(self, steps, h=H):
        """`steps` steps of h, communication points t0 + k h as fmpy computes them."""
        t0 = self.time
        trajectory = []
        for k in range(steps):
            self.step(h, t0 + (k + 1) * h)
            trajectory.append(self.outputs())
        return trajectory

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def reference(steps=STEPS, parameters=None, inputs=None):
    """Outputs of an undisturbed run of `steps` steps of H."""
    instance = Instance(parameters, inputs)
    trajectory = [instance.outputs()] + instance.run(steps)
    instance.free()
    return trajectory


def expect_error(what, call, *args, statuses=ERROR_STATUSES, reason=None):
    """`call(*args)` must return an error status (fmpy raises on it) and log a reason."""
    LOG.clear()
    try:
        call(*args)
    except FMICallException as e:
        assert e.status in statuses, f"{what}: status {e.status}, expected one of {statuses}"
    else:
        raise AssertionError(f"{what}: accepted, expected an error status")
    if reason is not None:
        messages = " | ".join(m[3] for m in errors_logged())
        assert reason.lower() in messages.lower(), f"{what}: logged reason should mention '{reason}', got: {messages!r}"


def same(a, b, what):
    assert len(a) == len(b), f"{what}: {len(a)} vs {len(b)} samples"
    for k, (x, y) in enumerate(zip(a, b)):
        assert x == y, f"{what}: first difference at sample {k}:\n  {x}\n  {y}"


def as_floats(sample):
    return [float.fromhex(x) if isinstance(x, str) else float(x) for x in sample]


def close(a, b, rtol, what):
    """Every output within rtol of the output's largest magnitude over the run."""
    a = [as_floats(s) for s in a]
    b = [as_floats(s) for s in b]
    assert len(a) == len(b)
    for j, v in enumerate(OUTPUTS):
        scale = max(max(abs(s[j]) for s in a), 1e-300)
        for k, (x, y) in enumerate(zip(a, b)):
            assert abs(x[j] - y[j]) <= rtol * scale, f"{what}: {v.name} at sample {k}: {x[j]!r} vs {y[j]!r}"


def column(trajectory, name):
    j = [v.name for v in OUTPUTS].index(name)
    return [as_floats(s)[j] for s in trajectory]


# ---------------------------------------------------------------------------------------------
# Scenarios


def scenario_get_set_state():
    expected = reference()
    a = Instance()
    first = [a.outputs()] + a.run(50)
    same(first, expected[:51], "run up to the saved point")
    state = a.fmu.getFMUstate()
    t_saved = a.time
    continued = a.run(STEPS - 50)
    same(continued, expected[51:], "run after getFMUstate")
    a.fmu.setFMUstate(state)
    assert a.outputs() == expected[50], "outputs right after setFMUstate are those of the saved point"
    a.time = t_saved
    again = a.run(STEPS - 50)
    same(again, continued, "run after setFMUstate")
    # The same state can be restored again, and a second saved state is independent.
    later = a.fmu.getFMUstate()
    a.fmu.setFMUstate(state)
    a.time = t_saved
    same(a.run(STEPS - 50), continued, "second restore")
    a.fmu.setFMUstate(later)
    assert a.outputs() == expected[-1]
    a.fmu.freeFMUstate(state)
    a.fmu.freeFMUstate(later)
    a.free()


def scenario_serialize():
    expected = reference()
    a = Instance()
    a.run(80)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    assert len(blob) > 0
    assert a.fmu.serializeFMUstate(state) == blob, "serializing the same state twice gives the same bytes"
    t_saved = a.time
    rest = a.run(STEPS - 80)
    same(rest, expected[81:], "original instance")
    a.fmu.freeFMUstate(state)
    a.free()

    b = Instance()
    b.run(7)  # somewhere else entirely
    restored = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(restored)
    assert b.outputs() == expected[80], "outputs after deserialize + setFMUstate"
    b.time = t_saved
    same(b.run(STEPS - 80), rest, "second instance continuing from the blob")
    b.fmu.freeFMUstate(restored)
    b.free()

    # A blob of a model with other parameters (WheelRail: another mesh) is foreign: refused, at
    # deserialization or when set.
    c = Instance(parameters=DATA["foreign_parameters"])
    before = c.outputs()
    LOG.clear()
    try:
        foreign = c.fmu.deSerializeFMUstate(blob)
        c.fmu.setFMUstate(foreign)
    except FMICallException as e:
        assert e.status in ERROR_STATUSES, f"foreign blob: status {e.status}"
    else:
        raise AssertionError(f"a state of the default run was accepted by an instance with {DATA['foreign_parameters']}")
    assert errors_logged(), "foreign blob: a reason is logged"
    assert c.outputs() == before
    c.free()


def scenario_corrupted_blobs():
    expected = reference()
    a = Instance()
    a.run(60)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)

    def flipped(i):
        b = bytearray(blob)
        b[i] ^= 0x40
        return bytes(b)

    rng = random.Random(20240611)
    corrupted = {
        "empty": b"",
        "one byte": blob[:1],
        "truncated to half": blob[: len(blob) // 2],
        "last byte missing": blob[:-1],
        "one byte appended": blob + b"\x00",
        "first byte flipped": flipped(0),
        "middle byte flipped": flipped(len(blob) // 2),
        "last byte flipped": flipped(len(blob) - 1),
        "random bytes": bytes(rng.getrandbits(8) for _ in range(len(blob))),
        "text": b"this is not a WheelRail state" * 4,
    }
    before = a.outputs()
    for what, data in corrupted.items():
        expect_error(f"deserialize {what}", a.fmu.deSerializeFMUstate, data)
        assert errors_logged(), f"{what}: a reason is logged"
        assert a.outputs() == before, f"{what}: the instance is unchanged"
    # The instance goes on as if nothing had happened.
    a.time = 60 * H
    same(a.run(STEPS - 60), expected[61:], "run after the refused blobs")
    # And the good blob still works.
    good = a.fmu.deSerializeFMUstate(blob)
    a.fmu.setFMUstate(good)
    assert a.outputs() == expected[60]
    a.fmu.freeFMUstate(good)
    a.free()


def scenario_reset():
    parameters = DATA["reset_parameters"]
    expected = reference(parameters=parameters)
    a = Instance(parameters=parameters)
    same([a.outputs()] + a.run(STEPS), expected, "first run")
    a.fmu.reset()
    # Reset returns to the just-instantiated state: parameters back at their start values
    # (readable from initialization mode on: FMI 2.0 allows no fmi2Get* in Instantiated).
    a.fmu.setupExperiment(startTime=0.0)
    a.fmu.enterInitializationMode()
    for name in parameters:
        start = float(VARIABLES[name].start)
        assert a.get(name) == start, f"{name} after reset: {a.get(name)} (start {start})"
    a.set(with_design(parameters))
    a.fmu.exitInitializationMode()
    a.time = 0.0
    same([a.outputs()] + a.run(STEPS), expected, "run after reset")
    # Reset from the middle of a run, then run with the default parameters.
    a.run(33)
    a.fmu.reset()
    a.initialize()
    same([a.outputs()] + a.run(STEPS), reference(), "default run after a reset mid-run")
    a.free()


def scenario_interleaved():
    pa, pb, ib = DATA["interleaved"]
    alone_a = reference(parameters=pa)
    alone_b = reference(parameters=pb, inputs=ib)
    assert alone_a[-1] != alone_b[-1], "the two runs differ"
    a = Instance(pa)
    b = Instance(pb, ib)
    ta, tb = [a.outputs()], [b.outputs()]
    for k in range(STEPS):
        a.step(H, (k + 1) * H)
        b.step(H, (k + 1) * H)
        ta.append(a.outputs())
        tb.append(b.outputs())
    same(ta, alone_a, "instance A interleaved")
    same(tb, alone_b, "instance B interleaved")
    # Freeing one leaves the other working.
    a.free()
    b.run(5)
    b.free()


def scenario_varying_steps():
    uniform = reference()
    # (a) Steps that are whole multiples of the internal step: the same run.
    multiples = [1, 2, 3, 5, 1, 4, 7, 2, 10, 1, 1, 3, 20, 6, 9, 1, 2, 2, 8, 12, 50, 3, 4, 43]
    assert sum(multiples) == STEPS
    a = Instance()
    done = 0
    samples = [a.outputs()]
    expected = [uniform[0]]
    for m in multiples:
        done += m
        a.step(m * H, done * H)
        samples.append(a.outputs())
        expected.append(uniform[done])
    close(samples, expected, 1e-9, "multiples of the internal step")
    a.free()

    # (b) One communication step for the whole run.
    b = Instance()
    b.step(STEPS * H)
    close([b.outputs()], [uniform[-1]], 1e-9, "one step of 0.02 s")
    b.free()

    # (c) Irregular sizes up to the internal step (so every step is one Newmark step of its
    # own size and every step is sampled), the host accumulating its own time.
    rng = random.Random(7)
    c = Instance()
    watched, low, high = DATA.get("irregular_peak") or (first("output", "Real").name, None, None)
    distance_name, speed_name = DATA.get("distance") or (None, None)
    speed = float(VARIABLES[speed_name].start) if speed_name else None
    values = []
    while c.time < 0.02:
        h = min(rng.uniform(2e-5, 1e-4), 0.02 - c.time)
        if h <= 1e-9:
            break
        c.step(h)
        values.append(c.get(watched))
        assert all(math.isfinite(x) for x in as_floats(c.outputs()))
        if distance_name:
            distance = c.get(distance_name)
            assert abs(distance - speed * c.time) <= 1e-12 * max(1.0, distance), f"distance {distance} at t = {c.time}"
    if low is not None:
        # WheelRail: sub-steps at most 0.1 ms, so the peak lies between the converged 145.6 kN
        # and 147.4 kN (±1 %).
        peak = max(values)
        assert low < peak < high, f"peak {peak}"
    c.free()


def other_value(v):
    """A value of parameter v other than its start (the call is refused anyway)."""
    if v.type == "Boolean":
        return not (str(v.start).lower() in ("true", "1"))
    if v.type in ("Integer", "Enumeration"):
        return int(v.start) + 1
    return float(v.start) * 2.5 if float(v.start) != 0.0 else 1.0


def scenario_illegal_calls():
    expected = reference()
    vr = {name: v.valueReference for name, v in VARIABLES.items()}
    illegal = "illegal call sequence"
    speed = first("input", "Real")
    force = first("output", "Real")

    def finish(instance, what):
        same([instance.outputs()] + instance.run(STEPS), expected, f"run after {what}")
        instance.free()

    # doStep before initialization
    a = Instance(initialize=False)
    expect_error("doStep after instantiate", a.fmu.doStep, 0.0, H, reason=illegal)
    a.initialize()
    finish(a, "doStep before init")

    # doStep in initialization mode
    a = Instance(initialize=False)
    a.fmu.setupExperiment(startTime=0.0)
    a.fmu.enterInitializationMode()
    expect_error("doStep in initialization mode", a.fmu.doStep, 0.0, H, reason=illegal)
    a.fmu.exitInitializationMode()
    finish(a, "doStep in initialization mode")

    # enterInitializationMode twice
    a = Instance(initialize=False)
    a.fmu.setupExperiment(startTime=0.0)
    a.fmu.enterInitializationMode()
    expect_error("enterInitializationMode twice", a.fmu.enterInitializationMode, reason=illegal)
    a.fmu.exitInitializationMode()
    finish(a, "enterInitializationMode twice")

    # exitInitializationMode without entering
    a = Instance(initialize=False)
    a.fmu.setupExperiment(startTime=0.0)
    expect_error("exitInitializationMode before enter", a.fmu.exitInitializationMode, reason=illegal)
    a.fmu.enterInitializationMode()
    a.fmu.exitInitializationMode()
    finish(a, "exitInitializationMode before enter")

    # After initialization: init calls, setupExperiment, fixed parameters
    a = Instance()
    expect_error("exitInitializationMode twice", a.fmu.exitInitializationMode, reason=illegal)
    expect_error("enterInitializationMode after init", a.fmu.enterInitializationMode, reason=illegal)
    expect_error("setupExperiment after init", a.fmu.setupExperiment, None, 0.0, reason=illegal)
    setters = {"Real": a.fmu.setReal, "Integer": a.fmu.setInteger, "Boolean": a.fmu.setBoolean}
    for kind, setter in setters.items():
        parameter = next((v for v in MD.modelVariables if v.causality == "parameter" and v.type == kind), None)
        if parameter is not None:
            expect_error(f"set{kind} on a parameter after init", setter, [parameter.valueReference], [other_value(parameter)])
    real_parameter = first("parameter", "Real")
    assert a.get(real_parameter.name) == float(real_parameter.start)
    finish(a, "calls refused after init")

    # Bad communication points and step sizes
    a = Instance()
    a.run(10)
    t = a.time
    expect_error("doStep at the wrong time", a.fmu.doStep, t + 1e-3, H)
    expect_error("doStep back in time", a.fmu.doStep, 0.0, H)
    expect_error("doStep with h = 0", a.fmu.doStep, t, 0.0)
    expect_error("doStep with h < 0", a.fmu.doStep, t, -H)
    expect_error("doStep with h = NaN", a.fmu.doStep, t, float("nan"))
    expect_error("doStep with h = inf", a.fmu.doStep, t, float("inf"))
    expect_error("doStep at t = NaN", a.fmu.doStep, float("nan"), H)
    same(a.run(STEPS - 10), expected[11:], "run after refused doStep arguments")
    a.free()

    # Wrong variables
    a = Instance()
    unknown = max(vr.values()) + 99999
    expect_error("setReal on an output", a.fmu.setReal, [force.valueReference], [1.0])
    expect_error("getReal of an unknown value reference", a.fmu.getReal, [unknown])
    expect_error("setReal of an unknown value reference", a.fmu.setReal, [unknown], [1.0])
    integer = next((v for v in MD.modelVariables if v.type == "Integer"), None)
    if integer is not None:
        expect_error("getReal of an Integer", a.fmu.getReal, [integer.valueReference])
    expect_error("getInteger of a Real", a.fmu.getInteger, [force.valueReference])
    expect_error("getBoolean of a Real", a.fmu.getBoolean, [force.valueReference])
    expect_error("getString (no String variables)", a.fmu.getString, [force.valueReference])
    expect_error("setString (no String variables)", a.fmu.setString, [speed.valueReference], ["fast"])
    finish(a, "wrong variables")

    # Derivatives as the model description declares them (SPEC §10), and asynchronous steps
    cs = MD.coSimulation
    a = Instance()
    a.run(10)
    if cs.providesDirectionalDerivative:
        # The first output does not depend on the first input: 0, not an error.
        derivative = a.fmu.getDirectionalDerivative([force.valueReference], [speed.valueReference], [1.0])
        assert derivative == [0.0], f"directional derivative of an independent pair: {derivative}"
        expect_error("getDirectionalDerivative of an input", a.fmu.getDirectionalDerivative, [speed.valueReference], [speed.valueReference], [1.0])
        expect_error("getDirectionalDerivative with dvKnown = NaN", a.fmu.getDirectionalDerivative, [force.valueReference], [speed.valueReference], [float("nan")])
    else:
        expect_error("getDirectionalDerivative", a.fmu.getDirectionalDerivative, [force.valueReference], [speed.valueReference], [1.0])
    if cs.canInterpolateInputs:
        a.fmu.setRealInputDerivatives([speed.valueReference], [1], [0.0])
        expect_error("setRealInputDerivatives of order 2", a.fmu.setRealInputDerivatives, [speed.valueReference], [2], [1.0])
        expect_error("setRealInputDerivatives of an output", a.fmu.setRealInputDerivatives, [force.valueReference], [1], [1.0])
        expect_error("setRealInputDerivatives = inf", a.fmu.setRealInputDerivatives, [speed.valueReference], [1], [float("inf")])
    else:
        expect_error("setRealInputDerivatives", a.fmu.setRealInputDerivatives, [speed.valueReference], [1], [1.0])
    if (cs.maxOutputDerivativeOrder or 0) >= 1:
        rates = a.fmu.getRealOutputDerivatives([force.valueReference], [1])
        assert all(math.isfinite(x) for x in rates), f"output derivative: {rates}"
        expect_error("getRealOutputDerivatives of order 2", a.fmu.getRealOutputDerivatives, [force.valueReference], [2])
    else:
        expect_error("getRealOutputDerivatives", a.fmu.getRealOutputDerivatives, [force.valueReference], [1])
    expect_error("cancelStep", a.fmu.cancelStep)
    same(a.run(STEPS - 10), expected[11:], "run after the derivative calls")
    a.free()

    # After terminate: no more steps or inputs; reset brings it back
    a = Instance()
    a.run(10)
    a.fmu.terminate()
    expect_error("doStep after terminate", a.fmu.doStep, a.time, H, reason=illegal)
    expect_error("setReal of an input after terminate", a.fmu.setReal, [speed.valueReference], [float(speed.start)], reason=illegal)
    a.get(force.name)  # getting outputs is allowed in Terminated
    a.fmu.reset()
    a.initialize()
    finish(a, "terminate")

    # Null pointers and empty requests: a status, never a crash
    a = Instance()
    a.fmu.fmi2FreeInstance(None)  # a no-op
    for what, call, args in [
        ("setupExperiment(NULL)", a.fmu.fmi2SetupExperiment, (None, 0, 0.0, 0.0, 0, 0.0)),
        ("doStep(NULL)", a.fmu.fmi2DoStep, (None, 0.0, H, 1)),
        ("getReal(NULL component)", a.fmu.fmi2GetReal, (None, (c_uint * 1)(force.valueReference), 1, (c_double * 1)())),
        ("getReal(NULL vr)", a.fmu.fmi2GetReal, (a.fmu.component, None, 1, (c_double * 1)())),
        ("getReal(NULL values)", a.fmu.fmi2GetReal, (a.fmu.component, (c_uint * 1)(force.valueReference), 1, None)),
        ("setReal(NULL values)", a.fmu.fmi2SetReal, (a.fmu.component, (c_uint * 1)(speed.valueReference), 1, None)),
        ("getFMUstate(NULL out)", a.fmu.fmi2GetFMUstate, (a.fmu.component, None)),
        ("setFMUstate(NULL state)", a.fmu.fmi2SetFMUstate, (a.fmu.component, fmi2FMUstate())),
        ("serializedFMUstateSize(NULL state)", a.fmu.fmi2SerializedFMUstateSize, (a.fmu.component, fmi2FMUstate(), None)),
        ("deSerializeFMUstate(NULL bytes)", a.fmu.fmi2DeSerializeFMUstate, (a.fmu.component, None, 10, byref(fmi2FMUstate()))),
    ]:
        expect_error(what, call, *args, statuses=(fmi2Error, 4))
    # nvr = 0 is answered (OK or an error), without touching the (NULL) arrays.
    for call in (a.fmu.fmi2GetReal, a.fmu.fmi2SetReal):
        try:
            call(a.fmu.component, None, 0, None)
        except FMICallException as e:
            assert e.status in ERROR_STATUSES
    finish(a, "null pointers")


def scenario_bad_inputs():
    expected = reference()
    a = Instance()
    samples = [a.outputs()]
    k = 0
    bad_inputs = DATA["bad_inputs"]
    assert 15 * len(bad_inputs) <= STEPS
    for name, bad in bad_inputs:
        samples += a.run(15)
        k += 15
        good = a.get(name)
        before = a.outputs()
        LOG.clear()
        refused_at = None
        try:
            a.set({name: bad})
        except FMICallException as e:
            assert e.status in ERROR_STATUSES, f"setReal {name} = {bad}: status {e.status}"
            refused_at = "setReal"
        if refused_at is None:
            # Accepted by setReal: then doStep must refuse it and leave the state as it was.
            expect_error(f"doStep with {name} = {bad}", a.fmu.doStep, a.time, H)
            refused_at = "doStep"
        messages = " | ".join(m[3] for m in errors_logged())
        assert name in messages, f"{name} = {bad} refused at {refused_at}; the logged reason should name it: {messages!r}"
        assert a.outputs() == before, f"{name} = {bad}: outputs changed"
        a.set({name: good})
    samples += a.run(STEPS - k)
    same(samples, expected, "run with refused inputs")
    a.free()


def scenario_bad_parameters():
    expected = reference()
    for name, bad in DATA["bad_parameters"]:
        a = Instance(initialize=False)
        a.fmu.setupExperiment(startTime=0.0)
        LOG.clear()
        try:
            a.set(with_design({name: bad}))
            a.fmu.enterInitializationMode()
            a.fmu.exitInitializationMode()
        except FMICallException as e:
            assert e.status in ERROR_STATUSES, f"{name} = {bad}: status {e.status}"
        else:
            raise AssertionError(f"parameter {name} = {bad} was accepted")
        messages = " | ".join(m[3] for m in errors_logged())
        assert name in messages, f"{name} = {bad}: the logged reason should name it: {messages!r}"
        print(f"{name} = {bad} refused: {messages}")
        a.fmu.reset()
        a.initialize()
        same([a.outputs()] + a.run(STEPS), expected, f"run after refusing {name} = {bad}")
        a.free()


def main():
    if len(sys.argv) not in (3, 4):
        print(__doc__)
        sys.exit(2)
    load(sys.argv[1], sys.argv[3] if len(sys.argv) == 4 else None)
    name = sys.argv[2]
    globals()[f"scenario_{name}"]()
    print(f"scenario {name}: passed")


if __name__ == "__main__":
    main()
