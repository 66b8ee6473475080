#!/usr/bin/env python3
"""Builds the gas FMU ``RiserGas.fmu`` from ``riser_gas.py`` with pythonfmu.

    python examples/gas_plant/build.py [--out target/fmu]

``pythonfmu build`` imports the model file to read its variables (which would leave a
``__pycache__`` next to it), so the file is copied into a temporary directory and built there, and
only the finished ``.fmu`` is moved to the output folder (default ``target/fmu/``, where
``cargo xtask scene`` writes the cloud FMUs). pythonfmu ships its FMI library prebuilt
(``binaries/linux64/RiserGas.so``): no compiler is needed. The FMU runs ``riser_gas.py`` in the Python
of the process that loads it (fmpy's or libcosimpy's), with pythonfmu's own Python files packed in
``resources/``.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]
MODEL_FILE = HERE / "riser_gas.py"
MODEL_NAME = "RiserGas"
DEFAULT_OUT = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", str(REPO / "target"))) / "fmu"


def build_fmu(out_dir: pathlib.Path | str = DEFAULT_OUT) -> pathlib.Path:
    """Builds ``<out_dir>/RiserGas.fmu`` (replacing it atomically) and returns its path."""
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="riser-gas-") as tmp:
        work = pathlib.Path(tmp)
        shutil.copy2(MODEL_FILE, work / MODEL_FILE.name)
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
        done = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", MODEL_FILE.name, "-d", "fmu"],
                              cwd=work, env=env, capture_output=True, text=True)
        built = work / "fmu" / f"{MODEL_NAME}.fmu"
        if done.returncode != 0 or not built.is_file():
            raise RuntimeError(f"pythonfmu build failed (exit {done.returncode}):\n{done.stdout}{done.stderr}")
        target = out_dir / f"{MODEL_NAME}.fmu"
        partial = out_dir / f".{MODEL_NAME}.fmu.{os.getpid()}"
        shutil.copyfile(built, partial)
        os.replace(partial, target)
    return target


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    args = parser.parse_args(argv)
    print(f"wrote {build_fmu(args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
