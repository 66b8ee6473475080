"""examples/identify_cloud.py, the second identification case: the median and spread of a
log-normal cloud (SettlingColumn.fmu, 2000 size classes) from a noisy (seeded) settling curve, by
least_squares through one FMU instance.

Expectations independent of the FMU and of the fit:

* the example's command line on the seeded case: the true values lie in the reported 95 %
  intervals, which are narrow (half width < 20 % of the value); the FMU is extracted and
  instantiated once, and reset before every further simulation (fmpy's FMU2Slave and zipfile's
  extractall are counted);
* another noise seed, from a start farther away (--quick: 20 readings): the truth again lies in
  the intervals;
* the forward model is right: the FMU's radii are the seeded draw written out in Python, its fall
  distances and its settling curve at the truth those of the reference model;
* the observable is the FMU's own balance output averaged over start heights: started at height
  z0, the mass cloud.escaped_mass.bottom puts on the pan is that of the classes whose fall distance
  (from the run started at the top) exceeds z0, and the mean over K start heights is within 1/(2K)
  of W;
* near the estimate W changes smoothly with the median, the point parcels' pan fraction in jumps
  (the example's scan);
* the intervals have the width the noise implies: sigma^2 (J^T J)^-1 with J from central
  differences of the reference model at the truth gives the fit's standard deviations (rescaled
  from s to sigma) to 5 %, and s^2 (n - 2) / sigma^2 is a plausible chi-square draw.

The whole module takes about 30 s on the 2-core development machine.
"""

from __future__ import annotations

import csv
import pathlib

import matplotlib  # noqa: F401  (the example plots: a missing matplotlib fails here, never skips)
import numpy as np
import pytest
import scipy  # noqa: F401
from scipy.stats import chi2

from conftest import count_fmu_calls, load_example

example = load_example("identify_cloud")
TRUTH = example.TRUTH
NOISE, SEED = 0.005, 1


@pytest.fixture(scope="module")
def fmu() -> pathlib.Path:
    """target/fmu/SettlingColumn.fmu, built by `cargo xtask scene` when missing or stale."""
    return example.default_fmu()


@pytest.fixture(scope="module")
def seeded(fmu, tmp_path_factory):
    """The example's command line on the seeded case, run once: (output folder, call counts)."""
    out = tmp_path_factory.mktemp("identify_cloud")
    with pytest.MonkeyPatch.context() as patcher:
        counts = count_fmu_calls(patcher)
        assert example.main(["--fmu", str(fmu), "--out", str(out), "--seed", str(SEED), "--noise", str(NOISE)]) == 0
    return out, counts


def parameters(out: pathlib.Path) -> dict[str, dict]:
    with (out / "identify_cloud_parameters.csv").open() as f:
        return {r["parameter"]: r for r in csv.DictReader(f)}


def assert_truth_inside(rows: dict[str, dict]) -> None:
    for name, true in zip(example.PARAMETERS, TRUTH, strict=True):
        row = rows[name]
        lo, hi, est = float(row["ci95_low"]), float(row["ci95_high"]), float(row["estimate"])
        assert float(row["true"]) == true
        assert lo < est < hi
        assert lo < true < hi, f"{name}: true {true} outside [{lo}, {hi}]"
        assert (hi - lo) / 2 < 0.2 * est, f"{name}: interval [{lo}, {hi}] wider than 20 % of {est}"


def test_seeded_case_holds_the_truth_in_narrow_intervals_on_one_instance(seeded):
    out, counts = seeded
    rows = parameters(out)
    assert_truth_inside(rows)
    evaluations = int(rows[example.PARAMETERS[0]]["evaluations"])
    assert evaluations >= 10
    assert counts["extract"] == 1 and counts["load"] == 1 and counts["instantiate"] == 1, counts
    # The fit, the curves at the estimate and the guess, and the scan: all on the one instance.
    assert counts["initialize"] >= evaluations + 2, counts
    assert counts["reset"] == counts["initialize"] - 1, counts
    with (out / "identify_cloud.csv").open() as f:
        assert len(list(csv.reader(f))) == 1 + 40
    assert (out / "identify_cloud.png").stat().st_size > 50_000


def test_another_seed_from_a_start_farther_away(fmu, tmp_path):
    assert example.main(["--fmu", str(fmu), "--out", str(tmp_path), "--quick", "--seed", "2", "--noise", str(NOISE),
                         "--guess", "8e-6", "2.0"]) == 0
    rows = parameters(tmp_path)
    assert_truth_inside(rows)
    assert int(rows[example.PARAMETERS[0]]["dof"]) == 20 - 2
    with (tmp_path / "identify_cloud.csv").open() as f:
        assert len(list(csv.reader(f))) == 1 + 20


def test_the_forward_model_and_the_observable(fmu):
    experiment = example.Experiment()
    model = example.FmuColumn(fmu, experiment)
    column = model.column
    try:
        curve = model(*TRUTH)
        top = dict(model.last)
        heights = (np.arange(8) + 0.5) / 8 * column.height + column.floor
        balances = []
        for z0 in heights:
            model(*TRUTH, start={"cloud.initial_position.z": float(z0)})
            balances.append((model.last["fall"], model.last["balance"]))
    finally:
        model.close()

    # The radii: the seeded log-normal quantiles, written out in Python.
    radii = example.class_radii(column, *TRUTH)
    np.testing.assert_allclose(top["radii"], radii, rtol=1e-14, atol=0)
    masses = example.class_masses(column, radii)
    assert abs(float(top["total"]) / (column.parcel_size * masses.sum()) - 1) < 1e-13
    # The fall distances of the classes still in the column, and the curve: the reference model's.
    reference = example.reference_fall(column, radii, experiment.times)
    # A class on the pan stops there (its crossing located on its integration): it has fallen
    # exactly the column's height, where the reference goes on falling.
    inside = top["fall"] < column.height
    assert inside.any() and (~inside).any()
    np.testing.assert_allclose(top["fall"][inside], reference[inside], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(curve, example.settled_fraction(masses, reference, column.height), rtol=0, atol=1e-9)

    # The FMU's own pan reading for parcels started at z0: the classes that have fallen farther
    # than z0 - floor, with the fall distances of the run from the top (they do not depend on
    # where a parcel starts); W is its mean over the start heights.
    settled = []
    for z0, (fall, balance) in zip(heights, balances, strict=True):
        still = fall < z0 - column.floor
        np.testing.assert_allclose(fall[still], top["fall"][still], rtol=1e-9, atol=1e-12)
        expected = masses @ (top["fall"] > z0 - column.floor) / masses.sum()
        np.testing.assert_allclose(balance, expected, rtol=1e-12, atol=1e-15)
        settled.append(balance)
    assert np.max(np.abs(np.mean(settled, axis=0) - curve)) <= 1 / (2 * len(heights)) + 1e-12


def test_the_scan_shows_a_smooth_objective_and_a_staircase(seeded):
    out, _ = seeded
    with (out / "identify_cloud_scan.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 41
    curve = np.array([float(r["curve"]) for r in rows])
    point = np.array([float(r["point_parcels_on_pan"]) for r in rows])
    dw, dp = np.diff(curve), np.diff(point)
    # W rises with the median (coarser beads settle sooner) in even steps ...
    assert np.all(dw > 0) and np.max(dw) < 1.2 * np.min(dw), dw
    # ... the point parcels' pan fraction jumps (a class reaching the pan) and is flat in between.
    jumps = np.abs(dp) > 10 * np.median(np.abs(dp))
    assert 1 <= jumps.sum() <= 10, dp


def test_intervals_have_the_width_the_noise_implies(seeded):
    out, _ = seeded
    rows = parameters(out)
    first = rows[example.PARAMETERS[0]]
    s, dof = float(first["residual_sd"]), int(first["dof"])
    assert dof == 40 - 2
    q = s**2 * dof / NOISE**2
    assert chi2.ppf(0.0005, dof) < q < chi2.ppf(0.9995, dof), q

    column = example.Column.from_scene(example.SCENE_FILE.read_text(encoding="utf-8"))
    experiment = example.Experiment()
    theta, h = example.to_theta(*TRUTH), 1e-5

    def curve(th):
        return example.reference_curve(column, experiment, *example.from_theta(th))

    jac = np.column_stack([(curve(theta + h * e) - curve(theta - h * e)) / (2 * h) for e in np.eye(2)])
    expected = np.sqrt(np.diag(NOISE**2 * np.linalg.inv(jac.T @ jac)))
    got = np.array([float(rows[name]["sd_theta"]) for name in example.PARAMETERS]) * NOISE / s
    print(f"sd(ln median), sd(ln sigma): fit {got} (rescaled to sigma), reference at the truth {expected}")
    np.testing.assert_allclose(got, expected, rtol=0.05)
    assert float(first["correlation"]) < -0.9  # the curve sees the mass median best
