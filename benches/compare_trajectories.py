"""Two builds' FMUs of the same scenes, side by side: every output of every scene at every
communication point, compared bit for bit.

    python benches/compare_trajectories.py DIR_A DIR_B [--steps N]

Each directory holds `<Model>.fmu` files (as `cargo xtask scene examples/scenes/*.toml` writes them
into target/fmu). Every FMU of DIR_A is run with fmpy's simulate_fmu over its default experiment
(or N communication steps of it), and so is the FMU of the same name in DIR_B; the outputs both
declare are compared as bits. Prints one line per scene and exits 1 if any output differs. For a
restructuring that must not change what the FMU computes (the GUIDs and the variable list may
differ; the numbers may not).
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu


def outputs(fmu: pathlib.Path, steps: int | None) -> dict[str, np.ndarray]:
    """Every output of `fmu` over its default experiment, by name."""
    md = read_model_description(str(fmu))
    names = [v.name for v in md.modelVariables if v.causality == "output"]
    experiment = md.defaultExperiment
    step = float(experiment.stepSize)
    stop = float(experiment.stopTime) if steps is None else float(experiment.startTime) + steps * step
    result = simulate_fmu(str(fmu), stop_time=stop, output_interval=step, output=names)
    return {name: np.asarray(result[name]) for name in names} | {"time": np.asarray(result["time"])}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=pathlib.Path)
    parser.add_argument("b", type=pathlib.Path)
    parser.add_argument("--steps", type=int, default=None, help="communication steps (default: the whole experiment)")
    args = parser.parse_args(argv)
    differing = 0
    for fmu in sorted(args.a.glob("*.fmu")):
        other = args.b / fmu.name
        if not other.exists():
            print(f"{fmu.stem:24} only in {args.a}")
            differing += 1
            continue
        a, b = outputs(fmu, args.steps), outputs(other, args.steps)
        common = sorted(set(a) & set(b))
        differ = [n for n in common if a[n].shape != b[n].shape or not np.array_equal(
            np.ascontiguousarray(a[n]).view(np.uint8), np.ascontiguousarray(b[n]).view(np.uint8))]
        only = sorted(set(a) ^ set(b))
        rows = len(a["time"])
        verdict = "bit for bit" if not differ else f"{len(differ)} outputs differ, e.g. {differ[:3]}"
        print(f"{fmu.stem:24} {len(common) - 1:6} outputs x {rows:4} points: {verdict}"
              + (f"; declared by one only: {only[:4]}" if only else ""))
        differing += bool(differ)
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
