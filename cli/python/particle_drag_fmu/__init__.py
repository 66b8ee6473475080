"""Build and check particle-drag-fmu scene FMUs from Python, with no Rust installed.

The wheel carries the command ``particle-drag-fmu`` with every platform's FMU library; these
functions run it::

    import particle_drag_fmu
    fmu = particle_drag_fmu.build("my-grain.toml", out="fmus")   # -> fmus/MyGrain.fmu
    print(particle_drag_fmu.check("my-grain.toml"))

A scene error raises ``SceneError`` with the command's message (``FILE:LINE: key: what``).
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig

__all__ = ["SceneError", "build", "check", "command"]


class SceneError(ValueError):
    """A scene file the command refused; the message says where and why."""


def command() -> str:
    """The path of the ``particle-drag-fmu`` command this package was installed with."""
    name = "particle-drag-fmu" + (".exe" if os.name == "nt" else "")
    for folder in (sysconfig.get_path("scripts"), os.path.dirname(sys.executable)):
        candidate = pathlib.Path(folder) / name
        if candidate.exists():
            return str(candidate)
    found = shutil.which("particle-drag-fmu")
    if found is None:
        raise FileNotFoundError("the particle-drag-fmu command is not installed (pip install particle-drag-fmu)")
    return found


def _run(*args: str) -> str:
    done = subprocess.run([command(), *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise SceneError(done.stderr.strip().removeprefix("particle-drag-fmu: "))
    return done.stdout


def build(scene: str | os.PathLike, out: str | os.PathLike = ".") -> pathlib.Path:
    """Builds the FMUs of ``scene`` into ``out`` and returns the path of ``<Name>.fmu`` (the ARM
    Linux FMU, ``<Name>-aarch64.fmu``, is written beside it)."""
    output = _run("build", os.fspath(scene), "-o", os.fspath(out))
    written = [line.removeprefix("wrote ") for line in output.splitlines()]
    return pathlib.Path(next(path for path in written if not path.endswith("-aarch64.fmu")))


def check(scene: str | os.PathLike) -> str:
    """Checks ``scene``: returns what its FMU will be (name, variables, GUID)."""
    return _run("check", os.fspath(scene)).strip()
