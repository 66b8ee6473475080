"""The fed riser (issue J) through fmpy: examples/fed_riser.py --quick with its feeder table, against
what the scene and the feeder say, computed here.

* fmpy sets the feeder's table (to rounding), and the FMU accounts for all it was fed (Σ of the
  recorded inlet.mass_flow·h over the steps): injected + pending + refused, to 1e-12 of it, at every point.
* Before the first grain can reach the top (it starts at most 0.2 m up and moves at most at the
  gas speed plus its start velocity: 1.2 + 0.6 m/s over 1.8 m), nothing leaves there, and the holdup
  plus what fell out of the bottom is everything injected (all that was fed but the pending part, less than one parcel).
* Lapple's cut diameter is the formula written here for the scene's gas, and the cyclone's
  separated plus lost mass is the top's outflow.
"""

from __future__ import annotations

import csv
import math
import pathlib

from conftest import load_example, package_scenes

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENE = REPO / "examples" / "scenes" / "fed-riser.toml"

fed_riser = load_example("fed_riser")


def test_the_fed_riser_example_accounts_for_every_gram_fed(tmp_path):
    [(_, scene, fmu)] = package_scenes([SCENE])
    out = tmp_path / "out"
    assert fed_riser.main(["--quick", "--fmu", str(fmu), "--out", str(out)]) == 0
    rows = list(csv.DictReader((out / "fed_riser.csv").open()))
    assert (out / "fed_riser.png").stat().st_size > 10_000
    t = [float(r["time"]) for r in rows]
    assert math.isclose(t[-1], 3.0)
    col = {k: [float(r[k]) for r in rows] for k in rows[0]}
    # The feeder's own integral, step by step (each recorded feed held over the step that ends there).
    feeder = dict(fed_riser.FEEDER)
    fed = 0.0
    for k in range(1, len(t)):
        held = [flow for start, flow in sorted(feeder.items()) if start <= t[k - 1] + 1e-12][-1]
        # (fmpy interpolates between the table's rows: the same value to rounding)
        assert math.isclose(col["feed"][k], held, rel_tol=1e-12, abs_tol=0.0), (t[k], col["feed"][k], held)
        fed += col["feed"][k] * (t[k] - t[k - 1])
        assert math.isclose(col["fed_mass"][k], fed, rel_tol=1e-12, abs_tol=1e-18)
        assert abs(col["balance_residual"][k]) <= 1e-12 * max(fed, 1e-300), (t[k], col["balance_residual"][k])
    assert math.isclose(fed, 0.01 * 2.5, rel_tol=1e-9)
    # Nothing reaches the top before 0.5 s + 1.8 m / (1.2 + 0.6) m/s = 1.5 s.
    bottom = 0.0
    for k in range(1, len(t)):
        bottom += col["out_bottom"][k] * (t[k] - t[k - 1])
        if t[k] <= 1.5:
            assert col["out_top"][k] == 0.0, t[k]
            assert math.isclose(col["holdup"][k] + bottom, col["injected_mass"][k], rel_tol=1e-12, abs_tol=1e-18), t[k]
    assert max(col["out_top"]) > 0.0, "the fines reach the top within 3 s"
    # The cyclone.
    fluid = scene["fluid"]
    c = fed_riser.CYCLONE
    d50 = math.sqrt(9 * fluid["viscosity"] * c["width"]
                    / (2 * math.pi * c["turns"] * c["inlet_velocity"] * (2650.0 - fluid["density"])))
    assert math.isclose(fed_riser.lapple_d50(scene), d50, rel_tol=1e-15)
    assert 7e-6 < d50 < 9e-6
    top = sum(col["out_top"][k] * (t[k] - t[k - 1]) for k in range(1, len(t)))
    assert math.isclose(col["separated_mass"][-1] + col["lost_mass"][-1], top, rel_tol=1e-12)
    assert 0.0 < col["lost_mass"][-1] < col["separated_mass"][-1]
