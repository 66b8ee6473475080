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

pythonfmu 0.7.0 writes ``ModelStructure/Outputs`` but no ``InitialUnknowns``, which FMI 2.0 (section
2.2.8) requires to list every output whose ``initial`` is ``approx`` or ``calculated`` and every
calculated parameter; ``fmpy validate`` refuses the FMU for it. :func:`add_initial_unknowns` writes that
list into the built FMU, each entry without ``dependencies`` (the standard's "depends on every known",
the safe claim for a model whose dependencies pythonfmu does not know).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]
MODEL_FILE = HERE / "riser_gas.py"
MODEL_NAME = "RiserGas"
DEFAULT_OUT = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", str(REPO / "target"))) / "fmu"


def build_pythonfmu(files: dict[str, str], script: str, name: str, out_dir: pathlib.Path | str) -> pathlib.Path:
    """``pythonfmu build`` of `script` with the other `files` (file name -> text, all written into a
    temporary folder; the others become project files, beside the script in ``resources/``); moves the
    FMU `name`.fmu into `out_dir` (replacing it atomically) and returns its path."""
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=f"{name}-") as tmp:
        work = pathlib.Path(tmp)
        for file, text in files.items():
            (work / file).write_text(text)
        others = [file for file in files if file != script]
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
        done = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", script, "-d", "fmu", *others],
                              cwd=work, env=env, capture_output=True, text=True)
        built = work / "fmu" / f"{name}.fmu"
        if done.returncode != 0 or not built.is_file():
            raise RuntimeError(f"pythonfmu build failed (exit {done.returncode}):\n{done.stdout}{done.stderr}")
        add_initial_unknowns(built)
        target = out_dir / f"{name}.fmu"
        partial = out_dir / f".{name}.fmu.{os.getpid()}"
        shutil.copyfile(built, partial)
        os.replace(partial, target)
    return target


def initial_unknowns(description: ET.Element) -> list[int]:
    """The 1-based indices (into ``ModelVariables``) that FMI 2.0 requires in ``InitialUnknowns`` for a
    Co-Simulation model: outputs whose ``initial`` is not ``exact`` (an output's default is
    ``calculated``) and calculated parameters."""
    indices = []
    for index, variable in enumerate(description.find("ModelVariables").iter("ScalarVariable"), start=1):
        causality = variable.get("causality", "local")
        if (causality == "output" and variable.get("initial", "calculated") != "exact") \
                or causality == "calculatedParameter":
            indices.append(index)
    return indices


def add_initial_unknowns(fmu: pathlib.Path) -> None:
    """Rewrites `fmu` in place with ``ModelStructure/InitialUnknowns`` (:func:`initial_unknowns`) after
    its ``Outputs``; every other entry of the archive is copied unchanged, in its order."""
    with zipfile.ZipFile(fmu) as archive:
        entries = [(info, archive.read(info)) for info in archive.infolist()]
    rewritten = []
    for info, data in entries:
        if info.filename == "modelDescription.xml":
            description = ET.fromstring(data)
            structure = description.find("ModelStructure")
            if structure.find("InitialUnknowns") is not None:
                raise RuntimeError(f"{fmu}: already has InitialUnknowns (a pythonfmu that writes them: drop this step)")
            indices = initial_unknowns(description)
            if indices:  # the schema wants at least one Unknown in an InitialUnknowns
                unknowns = ET.SubElement(structure, "InitialUnknowns")
                for index in indices:
                    ET.SubElement(unknowns, "Unknown", index=str(index))
            ET.indent(description)
            data = ET.tostring(description, encoding="UTF-8", xml_declaration=True)
        rewritten.append((info, data))
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
        for info, data in rewritten:
            archive.writestr(info, data)


def build_fmu(out_dir: pathlib.Path | str = DEFAULT_OUT) -> pathlib.Path:
    """Builds ``<out_dir>/RiserGas.fmu`` (replacing it atomically) and returns its path."""
    return build_pythonfmu({MODEL_FILE.name: MODEL_FILE.read_text()}, MODEL_FILE.name, MODEL_NAME, out_dir)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    args = parser.parse_args(argv)
    print(f"wrote {build_fmu(args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
