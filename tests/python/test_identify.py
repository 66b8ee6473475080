"""examples/identify.py, parameter identification through one FMU instance: the radius and
density of a thrown grain from a noisy (seeded) measured trajectory, by least_squares.

Expectations independent of the FMU and of the fit:

* the true values (which made the synthetic data through the reference model) lie in the
  reported 95 % intervals, and the intervals are narrow (half width < 10 % of the value);
* the intervals have the width the noise implies: the linearised covariance sigma^2 (J^T J)^-1
  with the true sigma and J of the reference model (central differences of solve_ivp
  trajectories) at the true values gives the same standard deviations to 2 %, once the fit's
  residual sd s is replaced by sigma (s^2 (n - 2) / sigma^2 itself must be a plausible chi-square
  draw: within its 0.05 %...99.95 % quantiles);
* the FMU is extracted once and instantiated once for the whole fit: fmpy's FMU2Slave
  (constructor, instantiate, reset, exitInitializationMode) and zipfile's extractall are counted.
"""

from __future__ import annotations

import csv
import pathlib

import numpy as np
import pytest
from scipy.stats import chi2

import particle_drag_reference as ref
from conftest import count_fmu_calls, load_example

REPO = pathlib.Path(__file__).resolve().parents[2]


identify = load_example("identify")
TRUTH = (50e-6, 2650.0)
NOISE, SEED = 1e-3, 1


@pytest.fixture
def counts(monkeypatch) -> dict[str, int]:
    """Counts of FMU extractions, library loads, instantiations, resets and initializations."""
    return count_fmu_calls(monkeypatch)


def test_example_recovers_radius_and_density(fmu_path, tmp_path, counts):
    """The example's command line on the seeded case: the reported intervals (its parameter CSV)
    hold the truth and are narrow; one extraction, one instance, a reset per further evaluation."""
    assert identify.main(["--fmu", fmu_path, "--out", str(tmp_path), "--seed", str(SEED),
                          "--noise", str(NOISE)]) == 0
    with (tmp_path / "identify_parameters.csv").open() as f:
        rows = {r["parameter"]: r for r in csv.DictReader(f)}
    for name, true in zip(["particle.radius", "particle.density"], TRUTH, strict=True):
        row = rows[name]
        lo, hi, est = float(row["ci95_low"]), float(row["ci95_high"]), float(row["estimate"])
        assert float(row["true"]) == true
        assert lo < true < hi, f"{name}: true {true} outside [{lo}, {hi}]"
        assert (hi - lo) / 2 < 0.1 * est, f"{name}: interval [{lo}, {hi}] wider than 10 % of {est}"
    assert counts["extract"] == 1 and counts["load"] == 1 and counts["instantiate"] == 1, counts
    assert counts["initialize"] >= 10, counts  # the fit did evaluate many times ...
    assert counts["reset"] == counts["initialize"] - 1, counts  # ... each after a reset of the one instance
    with (tmp_path / "identify.csv").open() as f:
        assert len(list(csv.reader(f))) == 1 + 50
    assert (tmp_path / "identify.png").stat().st_size > 10_000


def reference_positions(experiment, radius, density) -> np.ndarray:
    scene = ref.Scene(radius=radius, particle_density=density, gravity_enabled=True, buoyancy_enabled=True,
                      initial_velocity=(experiment.throw[0], 0.0, experiment.throw[1]))
    x, _ = ref.trajectory(scene, experiment.times)
    return x[1:, [0, 2]]


def test_intervals_have_the_width_the_noise_implies(fmu_path, counts):
    experiment = identify.Experiment()
    measured = identify.measure(experiment, *TRUTH, NOISE, SEED)
    model = identify.FmuThrow(fmu_path, experiment)
    try:
        # The forward model is right: at the true values the FMU reproduces the noise-free data.
        clean = identify.measure(experiment, *TRUTH, 0.0, SEED)
        assert np.max(np.abs(model(*TRUTH) - clean)) < 1e-9
        fit = identify.identify(model, measured, (80e-6, 1500.0))
    finally:
        model.close()
    assert fit.evaluations == fit.nfev + 2 * fit.njev  # 2-point Jacobian: one simulation per parameter
    assert counts["instantiate"] == 1 and counts["reset"] == fit.evaluations  # the first call above was fresh

    n = measured.size
    assert fit.dof == n - 2
    q = fit.residual_sd**2 * fit.dof / NOISE**2
    assert chi2.ppf(0.0005, fit.dof) < q < chi2.ppf(0.9995, fit.dof), q

    h = 1e-5
    theta = np.log(TRUTH)
    def positions(th):
        return reference_positions(experiment, *np.exp(th)).ravel()

    jac = np.column_stack([(positions(theta + h * e) - positions(theta - h * e)) / (2 * h) for e in np.eye(2)])
    expected_sd = np.sqrt(np.diag(NOISE**2 * np.linalg.inv(jac.T @ jac)))
    got_sd = fit.sd_log * NOISE / fit.residual_sd
    print(f"sd(ln r), sd(ln rho): fit {fit.sd_log}, rescaled to sigma {got_sd}, reference {expected_sd}; "
          f"correlation {fit.correlation:.4f}; {fit.evaluations} simulations in {fit.wall_time:.3f} s")
    np.testing.assert_allclose(got_sd, expected_sd, rtol=0.02)
    assert fit.correlation < -0.9  # r and rho_p trade off (tau ~ rho_p r^2), as the docstring says
