#!/usr/bin/env python3
"""A feeder, a riser and a cyclone (issue J): the fed cloud as a plant component with solids ports.

    .venv/bin/python examples/fed_riser.py [--fmu target/fmu/FedRiser.fmu] [--out out/fed_riser] [--quick]

FedRiser.fmu is the scene examples/scenes/fed-riser.toml (``cargo xtask scene``; ``scripts/run`` builds it):
sand (2650 kg/m3, radius log-normal by mass: median 20 um, geometric standard deviation 2, 1-150 um) fed
into a 2 m riser of 0.1 m x 0.1 m with a 1.2 m/s updraft, reflecting side walls (restitution 0.6,
friction 0.2) and outlets at the top and the bottom; 2000 parcels per second whatever the feed (each
parcel carries inlet.mass_flow / 2000), into a cloud of 10^4 slots that starts empty.

The feeder is an fmpy input table for the input ``inlet.mass_flow``: off until 0.5 s, 10 g/s to 3 s,
20 g/s to 5 s, off after (fmpy steps onto each change; the FMU holds the value over a step). The top's
outflow goes, size class by size class (``outlet.top.mass_flow[k]`` for the scene's diameter edges), to
a cyclone modelled here by Lapple's grade-efficiency curve

    eta(d) = 1 / (1 + (d50 / d)^2),    d50 = sqrt(9 mu W / (2 pi N_e v_in (rho_p - rho_g)))

(C. E. Lapple, 1951; as in Cooper & Alley, *Air Pollution Control*), for an inlet W = 0.2 m wide,
N_e = 6 effective turns and an inlet velocity of 5 m/s: d50 = 8.1 um. Each class counts at the
geometric mean of its edges (the end classes: of their edge and the distribution's bound).

Writes into --out (default out/fed_riser):

* fed_riser.csv: time, the feed, the holdup, the outflow at the top and the bottom, the cyclone's
  separated and lost mass flows, the cumulative fed, injected, separated and lost mass, and the mass
  balance's residual fed - (injected + pending + refused);
* fed_riser.png: (a) feed and outflows, (b) holdup, (c) the cyclone's separated and lost mass.

``--quick`` (the test's): 3 s instead of 8 s.
"""

from __future__ import annotations

import math
import pathlib
import sys
import tomllib

import numpy as np
from fmpy import read_model_description, simulate_fmu

from common import FMU_DIR, REPO, arguments, missing_fmu, pyplot, save_figure, write_rows

SCENE_FILE = REPO / "examples" / "scenes" / "fed-riser.toml"
DEFAULT_OUT = pathlib.Path("out") / "fed_riser"
#: The feeder: (time [s], mass flow from then on [kg/s]).
FEEDER = [(0.0, 0.0), (0.5, 0.01), (3.0, 0.02), (5.0, 0.0)]
#: The cyclone (Lapple): inlet width [m], effective turns, inlet velocity [m/s].
CYCLONE = {"width": 0.2, "turns": 6.0, "inlet_velocity": 5.0}


def feeder_table(scene: dict, stop: float) -> np.ndarray:
    """The feeder as fmpy's input signal (a step at each change: two rows at its time), with the
    other inputs held at the scene's values (fmpy warns of an input without a signal)."""
    rows = [(0.0, FEEDER[0][1])]
    for (t, flow), (_, before) in zip(FEEDER[1:], FEEDER[:-1], strict=True):
        if t < stop:
            rows += [(t, before), (t, flow)]
    rows.append((stop, [f for t, f in FEEDER if t < stop][-1]))
    fluid = scene["fluid"]
    held = {f"fluid.velocity.{c}": v for c, v in zip("xyz", fluid["velocity"], strict=True)}
    held |= {"fluid.density": fluid["density"], "fluid.viscosity": fluid["viscosity"]}
    dtype = [("time", np.float64), ("inlet.mass_flow", np.float64)] + [(n, np.float64) for n in held]
    return np.array([(t, flow, *held.values()) for t, flow in rows], dtype=dtype)


def lapple_d50(scene: dict) -> float:
    """Lapple's cut diameter [m] of the cyclone above for the scene's gas and sand."""
    mu, rho_g = scene["fluid"]["viscosity"], scene["fluid"]["density"]
    rho_p = scene["cloud"]["injection"]["density"]
    c = CYCLONE
    return math.sqrt(9.0 * mu * c["width"] / (2.0 * math.pi * c["turns"] * c["inlet_velocity"] * (rho_p - rho_g)))


def class_diameters(scene: dict) -> list[float]:
    """Each size class's representative diameter: the geometric mean of its edges, the end classes
    bounded by the radius distribution's min and max."""
    radius = scene["cloud"]["injection"]["radius"]["lognormal"]
    edges = [2.0 * radius["min"], *scene["cloud"]["domain"]["size_classes"], 2.0 * radius["max"]]
    return [math.sqrt(lo * hi) for lo, hi in zip(edges[:-1], edges[1:], strict=True)]


def main(argv: list[str] | None = None) -> int:
    parser = arguments(__doc__, DEFAULT_OUT, FMU_DIR / "FedRiser.fmu")
    parser.add_argument("--quick", action="store_true", help="3 s instead of 8 s")
    args = parser.parse_args(argv)
    if not args.fmu.exists():
        sys.exit(missing_fmu(args.fmu, "cargo xtask scene examples/scenes/fed-riser.toml"))
    scene = tomllib.loads(SCENE_FILE.read_text())
    stop = 3.0 if args.quick else 8.0
    h = 0.01
    classes = len(scene["cloud"]["domain"]["size_classes"]) + 1
    names = ["inlet.mass_flow", "cloud.holdup", "cloud.count", "outlet.top.mass_flow", "outlet.bottom.mass_flow",
             "inlet.injected_mass", "inlet.pending_mass", "inlet.mass_refused"]
    names += [f"outlet.top.mass_flow[{k}]" for k in range(1, classes + 1)]
    md = read_model_description(str(args.fmu))
    known = {v.name for v in md.modelVariables}
    assert all(n in known for n in names), [n for n in names if n not in known]
    result = simulate_fmu(str(args.fmu), stop_time=stop, output_interval=h, input=feeder_table(scene, stop),
                          output=frozenset(names))
    t = result["time"]
    d50 = lapple_d50(scene)
    eta = [1.0 / (1.0 + (d50 / d) ** 2) for d in class_diameters(scene)]
    by_class = np.stack([result[f"outlet.top.mass_flow[{k}]"] for k in range(1, classes + 1)])
    separated = (np.array(eta)[:, None] * by_class).sum(axis=0)
    lost = by_class.sum(axis=0) - separated
    # Each recorded value is the step's that ended there (an outflow) or held over it (the feed).
    dt = np.diff(t, prepend=t[0])
    fed = np.cumsum(result["inlet.mass_flow"] * dt)
    separated_mass, lost_mass = np.cumsum(separated * dt), np.cumsum(lost * dt)
    accounted = result["inlet.injected_mass"] + result["inlet.pending_mass"] + result["inlet.mass_refused"]
    residual = fed - accounted
    args.out.mkdir(parents=True, exist_ok=True)
    header = ["time", "feed", "holdup", "count", "out_top", "out_bottom", "separated", "lost", "fed_mass",
              "injected_mass", "separated_mass", "lost_mass", "balance_residual"]
    columns = [t, result["inlet.mass_flow"], result["cloud.holdup"], result["cloud.count"],
               result["outlet.top.mass_flow"], result["outlet.bottom.mass_flow"], separated, lost, fed,
               result["inlet.injected_mass"], separated_mass, lost_mass, residual]
    csv = write_rows(args.out / "fed_riser.csv", header, zip(*columns, strict=True))

    fig, (a, b, c) = pyplot().subplots(3, 1, figsize=(8, 9), sharex=True)
    a.plot(t, 1e3 * result["inlet.mass_flow"], label="feed (inlet.mass_flow)")
    a.plot(t, 1e3 * result["outlet.top.mass_flow"], label="out at the top")
    a.plot(t, 1e3 * result["outlet.bottom.mass_flow"], label="out at the bottom")
    a.set_ylabel("mass flow [g/s]")
    a.legend()
    a.set_title("(a) a feeder into a 2 m riser (1.2 m/s updraft, reflecting walls)")
    b.plot(t, 1e3 * result["cloud.holdup"])
    b.set_ylabel("holdup [g]")
    b.set_title("(b) sand in the riser (cloud.holdup)")
    c.plot(t, 1e3 * separated_mass, label="separated")
    c.plot(t, 1e3 * lost_mass, label="lost (to the cyclone's gas outlet)")
    c.set_ylabel("mass [g]")
    c.set_xlabel("time [s]")
    c.legend()
    c.set_title(f"(c) the cyclone on the top's outflow: Lapple, d50 = {1e6 * d50:.1f} um")
    png = save_figure(fig, args.out / "fed_riser.png")
    top, bottom = (float(np.sum(result[f"outlet.{f}.mass_flow"] * dt)) for f in ("top", "bottom"))
    print(f"fed {1e3 * fed[-1]:.3f} g; out at the top {1e3 * top:.3f} g, at the bottom {1e3 * bottom:.3f} g, "
          f"in the riser {1e3 * result['cloud.holdup'][-1]:.3f} g; "
          f"cyclone: separated {1e3 * separated_mass[-1]:.3f} g, lost {1e3 * lost_mass[-1]:.4f} g "
          f"(d50 = {1e6 * d50:.2f} um); "
          f"mass balance residual {np.max(np.abs(residual)):.2e} kg")
    print(f"wrote {csv} and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
