"""What the example scripts share: where the repository and the built FMUs are, CSV files whose
floats read back as the same doubles, matplotlib without a display, and the message for an FMU
that is not built yet.

The scripts import it as ``common`` (Python puts a script's own folder first on ``sys.path``);
``tests/python/conftest.py`` does the same for the examples it loads.
"""

from __future__ import annotations

import argparse
import csv
import numbers
import os
import pathlib
from collections.abc import Iterable, Sequence

REPO = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", str(REPO / "target"))) / "fmu"


def arguments(doc: str, out: pathlib.Path, fmu: pathlib.Path | None = None,
              fmu_help: str = "the FMU") -> argparse.ArgumentParser:
    """The command line every example starts from: its docstring as the help, ``--fmu`` (when it
    takes one) and ``--out`` with their defaults; the example adds its own options."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    if fmu is not None:
        parser.add_argument("--fmu", type=pathlib.Path, default=fmu, help=f"{fmu_help} (default: %(default)s)")
    parser.add_argument("--out", type=pathlib.Path, default=out, help="output folder (default: %(default)s)")
    return parser


def cell(x) -> str | int:
    """One CSV cell: a float as its ``repr`` (the shortest decimal that reads back as the same
    double), an integer as an integer, anything else as it prints. NumPy scalars count as the
    Python numbers they are (``repr(np.float64(0.5))`` would write ``np.float64(0.5)``)."""
    if isinstance(x, bool | str):
        return str(x)
    if isinstance(x, numbers.Integral):
        return int(x)
    if isinstance(x, numbers.Real):
        return repr(float(x))
    return str(x)


def write_rows(path: pathlib.Path, header: Sequence[str], rows: Iterable[Sequence]) -> pathlib.Path:
    """Writes ``header`` and ``rows`` to ``path`` (creating its folder), each cell by ``cell``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(list(header))
        for row in rows:
            writer.writerow([cell(x) for x in row])
    return path


def pyplot():
    """``matplotlib.pyplot`` on the Agg backend: the figures go to files, never to a display."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: pathlib.Path, dpi: int = 110) -> pathlib.Path:
    """Saves ``fig`` to ``path`` (creating its folder) and closes it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    return path


def print_estimates(fit, parameters: Sequence[tuple[str, str, float, float]], digits: int) -> None:
    """One line per fitted parameter: the estimate, its 95 % interval and the interval's half-width
    in %, the true value and the guess. ``parameters`` holds (label, unit, scale, true value) in the
    fit's order; ``fit`` has ``estimate``, ``interval`` and ``guess`` (SI), shown times the scale."""
    label_width = max(len(p[0]) for p in parameters)
    unit_width = max(len(p[1]) for p in parameters)
    for i, (label, unit, scale, true) in enumerate(parameters):
        lo, hi = fit.interval[i] * scale
        est = fit.estimate[i] * scale
        print(f"  {label:{label_width}s} = {est:10.{digits}f} {unit:{unit_width}s} 95 % interval "
              f"[{lo:.{digits}f}, {hi:.{digits}f}] (+-{(hi - lo) / 2 / est * 100:.2f} %), true {true * scale:g}, "
              f"guess {fit.guess[i] * scale:g}")


def print_written(out: pathlib.Path, what: str, wall: float, *others: pathlib.Path) -> None:
    """The last line of a study: how long `what` took, and the CSV files and `others` it wrote in `out`."""
    csvs = ", ".join(sorted(p.name for p in out.glob("*.csv")))
    rest = ", ".join(p.name for p in others[:-1])
    print(f"{what} in {wall:.1f} s; wrote {csvs}, {rest} and {others[-1].name} in {out}")


def missing_fmu(fmu: pathlib.Path, build: str) -> str:
    """The error for an FMU that is not there: where it was looked for and the command that
    builds it."""
    return f"error: {fmu} not found; build it with `{build}`"
