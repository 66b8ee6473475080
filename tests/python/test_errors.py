"""Refused calls: every bad value or illegal call gets fmi2Error with an explanatory message.

The FMU is driven directly through ``fmpy.fmi2.FMU2Slave`` (fixture ``slave``), whose logger
collects the messages. For every case the test asserts

1. the call raises ``FMICallException`` with status fmi2Error (3), not Fatal;
2. an fmi2Error message was logged that names the variable (or argument) and, where the
   refusal is about a value, writes that value right after the name (the numbers of the
   message are parsed, so the check does not depend on the float format);
3. the FMI 2.0 error state: after fmi2Error only getters, fmi2Reset and fmi2FreeInstance are
   allowed (FMI 2.0.4, section 4.2.4), so a further fmi2DoStep and fmi2SetReal are refused,
   a getter still works, and fmi2Reset brings back a working instance whose run matches the
   DOP853 reference.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException  # the exception fmpy raises for status > fmi2Warning
from fmpy.fmi2 import fmi2Error

import particle_drag_reference as ref
from conftest import LoggedSlave, numbers_in

NAN, INF = math.nan, math.inf


# ---------------------------------------------------------------------------------------------
# Helpers


def first_number_after(text: str, anchor: str) -> float | None:
    """The first number written after `anchor` in `text`, or None."""
    i = text.find(anchor)
    if i < 0:
        return None
    found = numbers_in(text[i + len(anchor):])
    return found[0] if found else None


def same_value(a: float, b: float) -> bool:
    if math.isnan(b):
        return a is not None and math.isnan(a)
    if a is None or math.isnan(a):
        return False
    if math.isinf(b) or b == 0.0:
        return a == b
    return abs(a - b) <= 1e-12 * abs(b)


def expect_error(slave: LoggedSlave, call, *, names: list[str], value=None, value_after=None) -> str:
    """Runs `call`, asserts it fails with fmi2Error, and that the logged error names every
    string of `names` and writes `value` as the first number after `value_after` (default:
    the first name). Returns the error text."""
    slave.clear_log()
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status == fmi2Error, f"status {info.value.status}, expected fmi2Error; log:\n{slave.log_text()}"
    errors = slave.errors()
    assert errors, f"no error message was logged for {info.value}"
    text = "\n".join(m.message for m in errors)
    assert all(m.status == fmi2Error and m.category == "logStatusError" for m in errors), slave.log_text()
    for name in names:
        assert name in text, f"the error message does not name {name!r}: {text!r}"
    if value is not None or value_after is not None:
        anchor = value_after or names[0]
        got = first_number_after(text, anchor)
        assert got is not None and same_value(got, value), (
            f"the error message does not give the value {value!r} after {anchor!r}: {text!r}"
        )
    return text


VALID_RUN = ref.Scene(initial_velocity=(0.2, 0.0, 0.1), fluid_velocity=(0.0, 0.05, 0.0), gravity_enabled=True)


def assert_error_state_then_recover(slave: LoggedSlave):
    """After an fmi2Error: doStep and setReal are refused, getters work, fmi2Reset works and a
    valid run afterwards matches the reference (and restored the model's start values)."""
    # Further doStep refused (illegal call sequence in the Error state).
    expect_error(slave, lambda: slave.fmu.doStep(currentCommunicationPoint=slave.time, communicationStepSize=0.01),
                 names=["fmi2DoStep"])
    # Setters refused too.
    expect_error(slave, lambda: slave.set("fluid.velocity.x", 0.1), names=["fmi2SetReal"])
    # Getters still allowed.
    slave.clear_log()
    values = slave.fmu.getReal([slave.vr["particle.position.x"], slave.vr["particle.velocity.x"]])
    assert all(math.isfinite(v) for v in values)
    assert slave.errors() == []

    # Reset, then a valid run. Getters are not allowed in the Instantiated state, so the
    # restored start values are read in Initialization Mode, where the run's parameters are
    # then set (allowed for fixed parameters with initial="exact").
    slave.reset()
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    assert slave.get("particle.radius") == 50e-6, "fmi2Reset must restore the start values"
    assert slave.get("fluid.density") == 1.2
    assert slave.get("fluid.velocity.x") == 0.0
    assert slave.get("gravity.enabled") is False
    slave.set_many(VALID_RUN.start_values())
    slave.fmu.exitInitializationMode()
    slave.time = 0.0
    times = ref.communication_grid(0.0, 0.1, 0.01)
    velocities = [slave.get_vector("particle.velocity")]
    for _ in times[1:]:
        slave.step(0.01)
        velocities.append(slave.get_vector("particle.velocity"))
    assert slave.errors() == [], slave.log_text()
    _, v_ref = ref.trajectory(VALID_RUN, times)
    err = np.max(ref.norm3(np.array(velocities) - v_ref)) / np.max(ref.norm3(v_ref))
    assert err <= 1e-8, f"run after reset deviates from the reference by {err:.3e}"


# ---------------------------------------------------------------------------------------------
# Bad values of parameters and inputs, set before initialization


POSITIVE = ["particle.radius", "particle.density", "fluid.density", "fluid.viscosity"]
FINITE_ONLY = [
    "particle.initial_position.x", "particle.initial_position.y", "particle.initial_position.z",
    "particle.initial_velocity.x", "particle.initial_velocity.y", "particle.initial_velocity.z",
    "gravity.x", "gravity.y", "gravity.z",
    "fluid.velocity.x", "fluid.velocity.y", "fluid.velocity.z",
]
BAD_VALUES = (
    [(n, v) for n in POSITIVE for v in (0.0, -0.0, -1e-6, -2650.0, NAN, INF, -INF)]
    + [(n, v) for n in FINITE_ONLY for v in (NAN, INF, -INF)]
    + [("solver.tolerance", v) for v in (0.0, -1e-9, 1e-15, 0.5, NAN, INF)]
)


@pytest.mark.parametrize("name,value", BAD_VALUES, ids=[f"{n}={v}" for n, v in BAD_VALUES])
def test_bad_value_before_initialization(slave, name, value):
    """Setting a parameter or input to a value outside its domain (<= 0 for radius and the
    densities and viscosity, NaN/inf for every Real, outside 1e-14..0.1 for the tolerance) in
    the Instantiated state is refused with a message naming the variable and the value."""
    expect_error(slave, lambda: slave.set(name, value), names=[name], value=value)
    assert_error_state_then_recover(slave)


@pytest.mark.parametrize("name,value", [("particle.radius", 0.0), ("fluid.viscosity", NAN), ("particle.density", -INF)])
def test_bad_value_in_initialization_mode(slave, name, value):
    """The same check in Initialization Mode (between enter and exit)."""
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    expect_error(slave, lambda: slave.set(name, value), names=[name], value=value)
    assert_error_state_then_recover(slave)


# ---------------------------------------------------------------------------------------------
# Bad inputs between steps


BAD_INPUTS = (
    [(f"fluid.velocity.{c}", v) for c in "xyz" for v in (NAN, INF, -INF)]
    + [(n, v) for n in ("fluid.density", "fluid.viscosity") for v in (0.0, -1.0, NAN, INF)]
)


@pytest.mark.parametrize("name,value", BAD_INPUTS, ids=[f"{n}={v}" for n, v in BAD_INPUTS])
def test_bad_input_between_steps(slave, name, value):
    """After initialization and one good step, a bad input value is refused (naming the input
    and the value) and the instance enters the Error state."""
    slave.initialize()
    slave.step(0.01)
    assert slave.errors() == []
    expect_error(slave, lambda: slave.set(name, value), names=[name], value=value)
    assert_error_state_then_recover(slave)


# ---------------------------------------------------------------------------------------------
# Unknown value references and wrong types


def _enter_state(slave: LoggedSlave, when: str) -> None:
    if when == "initialization_mode":
        slave.fmu.setupExperiment(startTime=0.0)
        slave.fmu.enterInitializationMode()
    elif when == "initialized":
        slave.initialize()
        slave.step(0.01)


# Getters are legal only from Initialization Mode on (FMI 2.0.4, section 4.2.4), so an unknown
# value reference is tested for them there; setters also in the Instantiated state.
UNKNOWN_VR_CASES = [
    (op, when)
    for op in ["getReal", "setReal", "getInteger", "getBoolean", "setBoolean", "setInteger"]
    for when in ["instantiated", "initialization_mode", "initialized"]
    if not (op.startswith("get") and when == "instantiated")
]


@pytest.mark.parametrize("op,when", UNKNOWN_VR_CASES, ids=[f"{o}-{w}" for o, w in UNKNOWN_VR_CASES])
def test_unknown_value_reference(slave, model_description, op, when):
    """A value reference that no variable has (one past the largest) is refused, and the
    message gives that value reference."""
    bad = max(v.valueReference for v in model_description.modelVariables) + 1
    _enter_state(slave, when)
    calls = {
        "getReal": lambda: slave.fmu.getReal([bad]),
        "setReal": lambda: slave.fmu.setReal([bad], [1.0]),
        "getInteger": lambda: slave.fmu.getInteger([bad]),
        "setInteger": lambda: slave.fmu.setInteger([bad], [1]),
        "getBoolean": lambda: slave.fmu.getBoolean([bad]),
        "setBoolean": lambda: slave.fmu.setBoolean([bad], [True]),
    }
    text = expect_error(slave, calls[op], names=["value reference"], value=bad, value_after="value reference")
    assert str(bad) in text
    assert_error_state_then_recover(slave)


@pytest.mark.parametrize("when", ["initialization_mode", "initialized"])
def test_wrong_type_for_value_reference(slave, when):
    """getInteger on a Real variable, and setBoolean on a Real variable, are refused, naming
    the variable."""
    _enter_state(slave, when)
    expect_error(slave, lambda: slave.fmu.getInteger([slave.vr["particle.radius"]]), names=["particle.radius"])
    assert_error_state_then_recover(slave)
    slave.reset()
    _enter_state(slave, when)
    expect_error(
        slave, lambda: slave.fmu.setBoolean([slave.vr["fluid.velocity.x"]], [True]), names=["fluid.velocity.x"]
    )
    assert_error_state_then_recover(slave)


# ---------------------------------------------------------------------------------------------
# doStep arguments


@pytest.mark.parametrize("h", [0.0, -0.0, -0.01, NAN, -INF, INF])
def test_non_positive_or_non_finite_step_size(slave, h):
    """fmi2DoStep with communicationStepSize <= 0 (or not finite) is refused, naming the
    argument and its value."""
    slave.initialize()
    expect_error(slave, lambda: slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=h),
                 names=["communicationStepSize"], value=h)
    assert_error_state_then_recover(slave)


@pytest.mark.parametrize("steps_before,point", [(0, 0.5), (0, -0.01), (3, 0.0), (3, 0.05), (1, NAN)])
def test_communication_point_not_current_time(slave, steps_before, point):
    """fmi2DoStep from a currentCommunicationPoint other than the FMU's time (after
    `steps_before` steps of 0.01 s) is refused, naming the argument and the value given."""
    slave.initialize()
    for _ in range(steps_before):
        slave.step(0.01)
    expect_error(slave, lambda: slave.fmu.doStep(currentCommunicationPoint=point, communicationStepSize=0.01),
                 names=["currentCommunicationPoint"], value=point)
    assert_error_state_then_recover(slave)


# ---------------------------------------------------------------------------------------------
# Setting what may not be set


FIXED_PARAMETERS = [("particle.radius", 1e-4), ("particle.density", 1000.0), ("particle.initial_velocity.x", 1.0),
                    ("gravity.z", -1.0), ("solver.tolerance", 1e-6), ("gravity.enabled", True),
                    ("buoyancy.enabled", True)]


@pytest.mark.parametrize("name,value", FIXED_PARAMETERS, ids=[n for n, _ in FIXED_PARAMETERS])
def test_fixed_parameter_after_initialization(slave, name, value):
    """A fixed parameter cannot change after fmi2ExitInitializationMode: refused, naming the
    parameter (the value itself is valid, so the message need not quote it)."""
    slave.initialize()
    slave.step(0.01)
    text = expect_error(slave, lambda: slave.set(name, value), names=[name])
    assert "parameter" in text
    assert_error_state_then_recover(slave)


OUTPUTS = ["particle.position.x", "particle.velocity.z", "particle.drag_force.y", "particle.reynolds", "solver.steps"]


@pytest.mark.parametrize("when", ["instantiated", "initialized"])
@pytest.mark.parametrize("name", OUTPUTS)
def test_setting_an_output(slave, name, when):
    """Outputs are computed by the FMU; setting one is refused, naming it."""
    if when == "initialized":
        slave.initialize()
    text = expect_error(slave, lambda: slave.set(name, 1), names=[name])
    assert "output" in text
    assert_error_state_then_recover(slave)


# ---------------------------------------------------------------------------------------------
# Illegal call sequences


def test_do_step_before_initialization(slave):
    """fmi2DoStep in the Instantiated state is an illegal call sequence: refused, and the
    message names the function."""
    text = expect_error(slave, lambda: slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01),
                        names=["fmi2DoStep"])
    assert "illegal call sequence" in text or "not allowed" in text
    assert_error_state_then_recover(slave)


def test_do_step_in_initialization_mode(slave):
    """fmi2DoStep between enter and exit of Initialization Mode is refused as well."""
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    expect_error(slave, lambda: slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01),
                 names=["fmi2DoStep"])
    assert_error_state_then_recover(slave)


def test_do_step_after_terminate(slave):
    """After fmi2Terminate no further step is allowed."""
    slave.initialize()
    slave.step(0.01)
    slave.fmu.terminate()
    expect_error(slave, lambda: slave.fmu.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01),
                 names=["fmi2DoStep"])
    assert_error_state_then_recover(slave)


def test_error_state_is_sticky_until_reset(slave):
    """Repeated calls in the Error state keep failing (the state does not silently heal), and
    every refusal is logged."""
    expect_error(slave, lambda: slave.set("particle.radius", -1.0), names=["particle.radius"], value=-1.0)
    for _ in range(3):
        expect_error(slave, lambda: slave.fmu.enterInitializationMode(), names=["fmi2EnterInitializationMode"])
    assert_error_state_then_recover(slave)


def test_good_run_logs_no_errors_and_counts_steps(slave):
    """Control case for the error tests: a valid run logs no error and every step reports
    solver.steps >= 1."""
    slave.initialize(VALID_RUN.start_values())
    for _ in range(5):
        slave.step(0.01)
        assert slave.get("solver.steps") >= 1
    assert slave.errors() == [], slave.log_text()


def test_wrong_guid_is_refused_with_a_message(make_slave):
    """fmi2Instantiate with a GUID that is not the binary's returns NULL (fmpy raises) and the
    logged error says why, naming fmuGUID and the GUID given."""
    wrong = "{00000000-0000-0000-0000-000000000000}"
    s = make_slave(guid=wrong, instantiate=False)
    with pytest.raises(Exception, match="instantiate"):
        s.instantiate()
    text = "\n".join(m.message for m in s.errors())
    assert "fmuGUID" in text and wrong in text, s.log_text()
