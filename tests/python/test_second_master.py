"""The same FMU under a second FMI master, libcosim (through libcosimpy), gives the same
trajectory as under fmpy.

libcosim loads the FMU with FMI Library, instantiates it itself, sets start values, steps it at
a fixed communication step (in nanoseconds) and reads outputs through its own observer: a master
implementation independent of fmpy's. Both masters hand the FMU the same start values and the
same communication points, so the FMU must answer with the same numbers."""

import numpy as np
from fmpy import read_model_description, simulate_fmu

# libcosimpy is a pinned requirement (requirements.txt): without it this module fails to import,
# and pytest reports that as an error, never as a skip.
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

OUTPUTS = [f"particle.{q}.{c}" for q in ("position", "velocity") for c in "xyz"]
REALS = {"particle.radius": 100e-6, "particle.initial_velocity.x": 2.0, "particle.initial_velocity.z": 3.0}
FLAGS = {"gravity.enabled": True, "buoyancy.enabled": True}
STEP = 0.01
STEPS = 50


def run_libcosim(fmu_path):
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=int(round(STEP * 1e9)))
    slave = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path), instance_name="particle"))
    for name, value in REALS.items():
        assert execution.real_initial_value(slave, vr[name], value)
    for name, value in FLAGS.items():
        assert execution.boolean_initial_value(slave, vr[name], value)
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    rows = []
    for _ in range(STEPS):
        assert execution.step()
        rows.append(observer.last_real_values(slave, [vr[n] for n in OUTPUTS]))
    return np.array(rows)


def test_libcosim_and_fmpy_agree(fmu_path):
    under_libcosim = run_libcosim(fmu_path)
    result = simulate_fmu(
        str(fmu_path),
        start_time=0.0,
        stop_time=STEP * STEPS,
        output_interval=STEP,
        start_values={**REALS, **FLAGS},
        output=OUTPUTS,
    )
    under_fmpy = np.column_stack([result[n] for n in OUTPUTS])[1:]  # fmpy also records t = 0
    assert under_fmpy.shape == under_libcosim.shape
    # The particle moved: the comparison is not between two zero arrays.
    assert np.abs(under_fmpy[-1, :3]).max() > 0.01
    np.testing.assert_allclose(under_libcosim, under_fmpy, rtol=1e-12, atol=1e-15)
