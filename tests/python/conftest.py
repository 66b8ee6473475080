"""Fixtures for the Python tests of the ParticleDrag FMU.

* ``fmu_path``: the packaged FMU, from ``$PARTICLE_DRAG_FMU`` or ``target/fmu/ParticleDrag.fmu``.
* ``model_description`` / ``vr``: the model description and name -> value reference, read
  from the FMU itself (value references are never hard-coded).
* ``simulate``: runs ``fmpy.simulate_fmu`` and returns the result as numpy arrays.
* ``slave``: a fresh ``fmpy.fmi2.FMU2Slave`` instance whose logger callback collects every
  message, so that tests can assert on what an error message says.

About fmpy's logger: the FMI 2.0 logger is variadic (printf-like). ctypes cannot receive
variadic arguments, so fmpy's native ``addLoggerProxy`` replaces the callback in the
``fmi2CallbackFunctions`` struct by a C function that formats the message with vsnprintf and
then calls the Python callback. The proxy keeps that Python callback in ONE process-wide
static pointer: whichever struct was registered last receives every instance's messages. We
therefore register a single, module-level (never freed) callback and dispatch the messages to
each instance's list by ``componentEnvironment``, which the FMU passes back unchanged.
"""

from __future__ import annotations

import csv
import dataclasses
import importlib.util
import itertools
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tomllib
import zipfile
from ctypes import byref

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException  # fmpy raises it for status > fmi2Warning
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

REPO = pathlib.Path(__file__).resolve().parents[2]


def load_example(name: str, module_name: str | None = None):
    """``examples/<name>.py`` as a module, registered in ``sys.modules`` under ``module_name``
    (default ``example_<name>``), where dataclasses and pickling look their module up."""
    module_name = module_name or f"example_{name}"
    # Where a script run as `python examples/<name>.py` finds the shared `common` module.
    examples = str(REPO / "examples")
    if examples not in sys.path:
        sys.path.append(examples)
    spec = importlib.util.spec_from_file_location(module_name, REPO / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    spec.loader.exec_module(module)
    return module
DEFAULT_FMU = REPO / "target" / "fmu" / "ParticleDrag.fmu"

STATUS_LABELS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

__all__ = ["FMICallException", "LoggedSlave", "LogMessage", "numbers_in"]


# ---------------------------------------------------------------------------------------------
# Log collection


@dataclasses.dataclass(frozen=True)
class LogMessage:
    """One message from the FMU's logger callback."""

    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        label = STATUS_LABELS[self.status] if 0 <= self.status < len(STATUS_LABELS) else str(self.status)
        return f"[{label}] [{self.category}] {self.instance}: {self.message}"


_SINKS: dict[int, list[LogMessage]] = {}
_ENVIRONMENTS = itertools.count(1)


def read_csv(path: pathlib.Path) -> list[dict]:
    """An example's CSV file as rows of {column: value}, each value a float where it reads as one."""
    with path.open() as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for key, value in row.items():
            try:
                row[key] = float(value)
            except ValueError:
                pass
    return rows


def assert_masters_agree(rows: list[dict], names, rtol: float = 1e-12) -> None:
    """An example's masters.csv: each ``<name>_fmpy`` column equals ``<name>_libcosim`` to `rtol`."""
    for name in names:
        a = np.array([r[f"{name}_fmpy"] for r in rows])
        b = np.array([r[f"{name}_libcosim"] for r in rows])
        np.testing.assert_allclose(b, a, rtol=rtol, atol=0.0, err_msg=name)


def cargo_env() -> dict:
    """The environment for `cargo xtask`: the venv (cargo-zigbuild, ziglang) first on PATH."""
    env = dict(os.environ)
    venv_bin = REPO / ".venv" / "bin"
    if venv_bin.is_dir():
        env["PATH"] = f"{venv_bin}{os.pathsep}{env.get('PATH', '')}"
    return env


def xtask_scene(*files) -> subprocess.CompletedProcess:
    """`cargo xtask scene FILE...`, its output captured."""
    return subprocess.run(
        ["cargo", "xtask", "scene", *map(str, files)],
        cwd=REPO,
        env=cargo_env(),
        capture_output=True,
        text=True,
        timeout=1800,
    )


def package_scenes(files) -> list[tuple[pathlib.Path, dict, pathlib.Path]]:
    """The scene `files` packaged by one `cargo xtask scene` call: (file, its parsed TOML, its FMU) for
    each, the FMU checked to be named after the scene's model. A failed build fails the test."""
    done = xtask_scene(*files)
    if done.returncode != 0:
        pytest.fail(f"cargo xtask scene failed (exit {done.returncode}):\n{done.stdout}\n{done.stderr}", pytrace=False)
    # The main FMU of each scene (xtask writes the ARM Linux one, <Name>-aarch64.fmu, beside it).
    written = [pathlib.Path(line.removeprefix("wrote ").strip()) for line in done.stdout.splitlines()
               if line.startswith("wrote ") and not line.strip().endswith("-aarch64.fmu")]
    assert len(written) == len(files), done.stdout
    packaged = []
    for file, fmu in zip(files, written, strict=True):
        data = tomllib.loads(pathlib.Path(file).read_text())
        assert fmu.name == f"{data['model']['name']}.fmu", (file, fmu)
        packaged.append((pathlib.Path(file), data, fmu))
    return packaged


def count_fmu_calls(patcher: pytest.MonkeyPatch) -> dict[str, int]:
    """Counts of FMU extractions, library loads, instantiations, resets and initializations, from
    now until `patcher` undoes its patches: how the identification tests show that a fit reuses one
    instance."""
    counted = {"extract": 0, "load": 0, "instantiate": 0, "reset": 0, "initialize": 0}

    def wrap(owner, name, key):
        original = getattr(owner, name)

        def counting(*args, **kwargs):
            counted[key] += 1
            return original(*args, **kwargs)

        patcher.setattr(owner, name, counting)

    wrap(zipfile.ZipFile, "extractall", "extract")
    wrap(FMU2Slave, "__init__", "load")
    wrap(FMU2Slave, "instantiate", "instantiate")
    wrap(FMU2Slave, "reset", "reset")
    wrap(FMU2Slave, "exitInitializationMode", "initialize")
    return counted


def _decode(b) -> str:
    return b.decode("utf-8", errors="replace") if b is not None else ""


def _dispatch(env, instance_name, status, category, message):
    msg = LogMessage(_decode(instance_name), int(status), _decode(category), _decode(message))
    sink = _SINKS.get(env) if env is not None else None
    if sink is not None:
        sink.append(msg)
    else:
        # An instance without a collector (e.g. one made by simulate_fmu): print, as fmpy does.
        print(msg)


# Module level, so that the native proxy's static pointer to it never dangles.
_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)


def make_callbacks(environment: int) -> fmi2CallbackFunctions:
    """Callbacks whose (proxied) logger collects into ``_SINKS[environment]``."""
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
    callbacks.componentEnvironment = environment
    # Swaps callbacks.logger for the native formatting proxy and points the proxy at _LOGGER.
    addLoggerProxy(byref(callbacks))
    return callbacks


# A number in any float format (1e-5, 1.0e-05, 0.00001, -0e0, NaN, inf), not part of a word.
_NUMBER = re.compile(
    r"(?<![\w.])[-+]?(?:nan|inf(?:inity)?|(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?)(?![\w])", re.IGNORECASE
)


def numbers_in(text: str) -> list[float]:
    """Every number written in `text`, in order (parsing makes value checks independent of the
    FMU's float format)."""
    return [float(tok) for tok in _NUMBER.findall(text)]


# ---------------------------------------------------------------------------------------------
# The FMU and its model description


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """Path to the packaged FMU; fails with instructions when it does not exist."""
    path = pathlib.Path(os.environ.get("PARTICLE_DRAG_FMU", str(DEFAULT_FMU)))
    if not path.is_file():
        pytest.fail(
            f"FMU not found at {path}. Build it first with `cargo xtask package` in {REPO} "
            "(with the venv that provides cargo-zigbuild and ziglang on PATH), or point "
            "PARTICLE_DRAG_FMU at an existing ParticleDrag.fmu.",
            pytrace=False,
        )
    return str(path)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    """The FMU's model description, read (and schema-validated) by fmpy."""
    return read_model_description(fmu_path, validate=True)


@pytest.fixture(scope="session")
def variables(model_description) -> dict:
    """Variable name -> fmpy ScalarVariable."""
    return {v.name: v for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def vr(variables) -> dict:
    """Variable name -> value reference, from modelDescription.xml."""
    return {name: v.valueReference for name, v in variables.items()}


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    """The FMU, extracted once for the whole session."""
    directory = extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("ParticleDrag")))
    yield directory
    shutil.rmtree(directory, ignore_errors=True)


# ---------------------------------------------------------------------------------------------
# Simulation through fmpy.simulate_fmu


@dataclasses.dataclass
class Trajectory:
    """A simulate_fmu result as arrays; vectors are (N, 3)."""

    raw: np.ndarray
    time: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    drag_force: np.ndarray
    reynolds: np.ndarray
    steps: np.ndarray


def _vector(result, stem: str) -> np.ndarray:
    return np.column_stack([result[f"{stem}.{c}"] for c in "xyz"]).astype(float)


@pytest.fixture(scope="session")
def simulate(unzipdir, model_description):
    """``simulate(start_values=None, stop_time=1.0, output_interval=0.01, input=None, **kw)``.

    Runs ``fmpy.simulate_fmu`` (Co-Simulation, start time 0) on the extracted FMU and returns a
    :class:`Trajectory`. Extra keyword arguments go to ``simulate_fmu``.
    """

    inputs = [v for v in model_description.modelVariables if v.causality == "input"]

    def complete(signals, start_values):
        # Inputs missing from `signals` are held at their start value (the given one, else the
        # model's), so that fmpy neither warns nor leaves them to chance.
        names = list(signals.dtype.names)
        extra = [v for v in inputs if v.name not in names]
        if not extra:
            return signals
        dtype = signals.dtype.descr + [(v.name, np.float64) for v in extra]
        full = np.zeros(signals.shape, dtype=dtype)
        for n in names:
            full[n] = signals[n]
        for v in extra:
            full[v.name] = float(start_values.get(v.name, v.start))
        return full

    def run(start_values=None, stop_time=1.0, output_interval=0.01, input=None, **kwargs) -> Trajectory:
        start_values = dict(start_values or {})
        if input is not None:
            input = complete(input, start_values)
        result = fmpy.simulate_fmu(
            unzipdir,
            model_description=model_description,
            start_time=0.0,
            stop_time=stop_time,
            output_interval=output_interval,
            start_values=start_values,
            input=input,
            **kwargs,
        )
        return Trajectory(
            raw=result,
            time=np.asarray(result["time"], dtype=float),
            position=_vector(result, "particle.position"),
            velocity=_vector(result, "particle.velocity"),
            drag_force=_vector(result, "particle.drag_force"),
            reynolds=np.asarray(result["particle.reynolds"], dtype=float),
            steps=np.asarray(result["solver.steps"]),
        )

    return run


# ---------------------------------------------------------------------------------------------
# A directly driven FMU2Slave that collects its log


class LoggedSlave:
    """An instantiated ``FMU2Slave`` plus the messages its logger received.

    Values are addressed by variable name; value references come from the model description.
    Every fmpy call raises :class:`FMICallException` when the FMU returns fmi2Error or worse.
    """

    def __init__(self, unzipdir, model_description, instance_name="particle", logging_on=False,
                 guid=None, instantiate=True):
        self.model_description = model_description
        self.vr = {v.name: v.valueReference for v in model_description.modelVariables}
        self.types = {v.name: v.type for v in model_description.modelVariables}
        self.environment = next(_ENVIRONMENTS)
        self.messages: list[LogMessage] = []
        _SINKS[self.environment] = self.messages
        self.callbacks = make_callbacks(self.environment)
        self.fmu = FMU2Slave(
            guid=model_description.guid if guid is None else guid,
            unzipDirectory=unzipdir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.logging_on = logging_on
        self.time = 0.0
        self.instantiated = False
        if instantiate:
            self.instantiate()

    def instantiate(self) -> None:
        """fmi2Instantiate (fmpy raises when the FMU returns NULL)."""
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=self.logging_on)
        self.instantiated = True

    # -- log -----------------------------------------------------------------------------

    def errors(self) -> list[LogMessage]:
        """Messages logged with status fmi2Error or fmi2Fatal."""
        return [m for m in self.messages if m.status >= 3]

    def log_text(self) -> str:
        return "\n".join(str(m) for m in self.messages)

    def clear_log(self) -> None:
        self.messages.clear()

    # -- values --------------------------------------------------------------------------

    def set(self, name: str, value) -> None:
        """Sets one variable by name with the setter of its type."""
        t = self.types[name]
        if t == "Real":
            self.fmu.setReal([self.vr[name]], [float(value)])
        elif t == "Boolean":
            self.fmu.setBoolean([self.vr[name]], [bool(value)])
        elif t == "Integer":
            self.fmu.setInteger([self.vr[name]], [int(value)])
        else:  # pragma: no cover - the model has no other types
            raise TypeError(t)

    def set_many(self, values: dict) -> None:
        for name, value in values.items():
            self.set(name, value)

    def get(self, name: str):
        t = self.types[name]
        if t == "Real":
            return self.fmu.getReal([self.vr[name]])[0]
        if t == "Boolean":
            return bool(self.fmu.getBoolean([self.vr[name]])[0])
        return self.fmu.getInteger([self.vr[name]])[0]

    def get_vector(self, stem: str) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[f"{stem}.{c}"] for c in "xyz"]))

    # -- life cycle ----------------------------------------------------------------------

    def initialize(self, start_values: dict | None = None, start_time=0.0, stop_time=None, tolerance=None):
        """setupExperiment, start values, enter and exit initialization mode."""
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        if start_values:
            self.set_many(start_values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start_time

    def step(self, h: float) -> None:
        """doStep from the tracked current time by h."""
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def reset(self) -> None:
        self.fmu.reset()
        self.time = 0.0

    def free(self) -> None:
        try:
            if self.instantiated:
                self.fmu.freeInstance()
            else:
                self.fmu.freeLibrary()
        finally:
            _SINKS.pop(self.environment, None)


@pytest.fixture
def make_slave(unzipdir, model_description):
    """Factory of :class:`LoggedSlave` instances, all freed at teardown."""
    made: list[LoggedSlave] = []

    def factory(**kwargs) -> LoggedSlave:
        s = LoggedSlave(unzipdir, model_description, **kwargs)
        made.append(s)
        return s

    yield factory
    for s in made:
        s.free()


@pytest.fixture
def slave(make_slave) -> LoggedSlave:
    """A freshly instantiated Co-Simulation instance with a collecting logger."""
    return make_slave()
