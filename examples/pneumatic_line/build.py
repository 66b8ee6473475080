#!/usr/bin/env python3
"""Builds the gas FMUs ``PneumaticLine<K>.fmu`` of ``line_gas.py`` with pythonfmu, one per number of cells K.

    .venv/bin/python examples/pneumatic_line/build.py [--cells 16 ...] [--out target/fmu]

pythonfmu fixes an FMU's variables when it builds it, so each K is its own model: one script
``PneumaticLine<K>.py`` of ``examples/gas_plant/riser_gas.py``, then ``line_gas.py``, then a subclass of
``PneumaticLine`` that sets ``cells = K`` (pythonfmu takes the class with the longest hierarchy), built in a
temporary folder (``examples/gas_plant/build.py``'s ``build_pythonfmu``). One file, not the two model
files as pythonfmu's project files: with project files, pythonfmu 0.7.0's library crashes (a
segmentation fault) in the second ``fmi2Instantiate`` of one process, and the example instantiates each
FMU once per run. The FMUs go to ``target/fmu/`` beside the cloud FMUs of ``cargo xtask scene``.
"""

from __future__ import annotations

import argparse
import importlib.util
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]
GAS_PLANT = REPO / "examples" / "gas_plant"


def _gas_plant_build():
    spec = importlib.util.spec_from_file_location("gas_plant_build", GAS_PLANT / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_BUILD = _gas_plant_build()
DEFAULT_OUT = _BUILD.DEFAULT_OUT


def model_name(cells: int) -> str:
    """The model (and FMU file) name of the line of `cells` cells."""
    return f"PneumaticLine{cells}"


def build_fmu(cells: int, out_dir: pathlib.Path | str = DEFAULT_OUT) -> pathlib.Path:
    """Builds ``<out_dir>/PneumaticLine<cells>.fmu`` and returns its path."""
    if not 1 <= cells <= 1000:
        raise ValueError(f"cells = {cells}: must be 1 to 1000, as the cloud's [fluid.profile] cells")
    name = model_name(cells)
    script = f"{name}.py"
    # One self-contained script: pythonfmu's library crashes when a second instance in one process
    # imports project files again (measured: a segmentation fault in the second fmi2Instantiate).
    riser = (GAS_PLANT / "riser_gas.py").read_text()
    line = (HERE / "line_gas.py").read_text()
    for joined in ("from __future__ import annotations\n", "from riser_gas import SEMI_IMPLICIT, RiserGas\n"):
        line = line.replace(joined, "")
    files = {
        script: (f"{riser}\n\n# ---- examples/pneumatic_line/line_gas.py\n{line}\n\n"
                 f"class {name}(PneumaticLine):\n"
                 f'    """The line of {cells} cells."""\n\n'
                 f"    cells = {cells}\n"),
    }
    return _BUILD.build_pythonfmu(files, script, name, out_dir)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", type=int, nargs="+", default=[16], help="numbers of cells (default: 16)")
    parser.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    args = parser.parse_args(argv)
    for cells in args.cells:
        print(f"wrote {build_fmu(cells, args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
