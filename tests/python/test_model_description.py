"""The FMU as an archive and a model description: fmpy's validator and the variable table.

The expected variable table below is written from the model's specification (names, types,
causalities, variabilities, units, start values), not read back from the FMU.
"""

from fmpy.validation import validate_fmu

# name: (type, causality, variability, unit, start)
EXPECTED = {
    "fluid.velocity.x": ("Real", "input", "continuous", "m/s", 0.0),
    "fluid.velocity.y": ("Real", "input", "continuous", "m/s", 0.0),
    "fluid.velocity.z": ("Real", "input", "continuous", "m/s", 0.0),
    "fluid.density": ("Real", "input", "continuous", "kg/m3", 1.2),
    "fluid.viscosity": ("Real", "input", "continuous", "Pa.s", 1.8e-5),
    "particle.radius": ("Real", "parameter", "fixed", "m", 50e-6),
    "particle.density": ("Real", "parameter", "fixed", "kg/m3", 2650.0),
    "particle.initial_position.x": ("Real", "parameter", "fixed", "m", 0.0),
    "particle.initial_position.y": ("Real", "parameter", "fixed", "m", 0.0),
    "particle.initial_position.z": ("Real", "parameter", "fixed", "m", 0.0),
    "particle.initial_velocity.x": ("Real", "parameter", "fixed", "m/s", 0.0),
    "particle.initial_velocity.y": ("Real", "parameter", "fixed", "m/s", 0.0),
    "particle.initial_velocity.z": ("Real", "parameter", "fixed", "m/s", 0.0),
    "gravity.enabled": ("Boolean", "parameter", "fixed", None, False),
    "gravity.x": ("Real", "parameter", "fixed", "m/s2", 0.0),
    "gravity.y": ("Real", "parameter", "fixed", "m/s2", 0.0),
    "gravity.z": ("Real", "parameter", "fixed", "m/s2", -9.80665),
    "buoyancy.enabled": ("Boolean", "parameter", "fixed", None, False),
    "solver.method": ("Enumeration", "parameter", "fixed", None, 1),
    "solver.tolerance": ("Real", "parameter", "fixed", "1", 1e-9),
    "solver.step": ("Real", "parameter", "fixed", "s", 0.0),
    "particle.position.x": ("Real", "output", "continuous", "m", None),
    "particle.position.y": ("Real", "output", "continuous", "m", None),
    "particle.position.z": ("Real", "output", "continuous", "m", None),
    "particle.velocity.x": ("Real", "output", "continuous", "m/s", None),
    "particle.velocity.y": ("Real", "output", "continuous", "m/s", None),
    "particle.velocity.z": ("Real", "output", "continuous", "m/s", None),
    "particle.drag_force.x": ("Real", "output", "continuous", "N", None),
    "particle.drag_force.y": ("Real", "output", "continuous", "N", None),
    "particle.drag_force.z": ("Real", "output", "continuous", "N", None),
    "particle.reynolds": ("Real", "output", "continuous", "1", None),
    "solver.steps": ("Integer", "output", "discrete", None, None),
}


# The items of the SolverMethod enumeration, in order (values 1, 2, ...): issue B's six, default
# first, and exprb43 as a seventh for the work-precision study.
SOLVER_METHODS = [
    "exponential_rosenbrock",
    "exponential_euler",
    "velocity_verlet",
    "explicit_euler",
    "rk4",
    "dopri5",
    "exponential_rosenbrock_43",
]


def test_solver_method_enumeration(model_description):
    """solver.method is declared with the SolverMethod type, whose items are the methods."""
    types = {t.name: t for t in model_description.typeDefinitions}
    items = types["SolverMethod"].items
    assert [i.name for i in items] == SOLVER_METHODS
    assert [int(i.value) for i in items] == list(range(1, len(SOLVER_METHODS) + 1))
    method = next(v for v in model_description.modelVariables if v.name == "solver.method")
    assert method.declaredType.name == "SolverMethod"


def test_validate_fmu_reports_no_problems(fmu_path):
    """fmpy's validator (schema, names, ModelStructure, start values, units) finds nothing."""
    problems = validate_fmu(fmu_path)
    assert problems == [], "validate_fmu found problems:\n" + "\n".join(problems)


def test_co_simulation_interface(model_description):
    """A Co-Simulation FMU with model identifier ParticleDrag, FMI 2.0."""
    assert model_description.fmiVersion == "2.0"
    assert model_description.coSimulation is not None
    assert model_description.coSimulation.modelIdentifier == "ParticleDrag"


def test_variables_match_the_specification(variables):
    """Exactly the specified variables, with the specified type, causality, variability,
    unit and start value (value references are not checked: tests read them from the XML)."""
    assert sorted(variables) == sorted(EXPECTED)
    for name, (typ, causality, variability, unit, start) in EXPECTED.items():
        v = variables[name]
        assert v.type == typ, name
        assert v.causality == causality, name
        assert v.variability == variability, name
        if unit is not None:
            assert v.unit == unit, name
        if start is None:
            assert v.start is None, name
        elif typ == "Boolean":
            assert str(v.start).lower() == str(start).lower(), name
        else:
            assert float(v.start) == start, name


def test_solver_tolerance_range(variables):
    """solver.tolerance is declared with the range 1e-14 .. 0.1."""
    v = variables["solver.tolerance"]
    assert float(v.min) == 1e-14
    assert float(v.max) == 0.1
