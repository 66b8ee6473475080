"""Each FMU carries its reference results (fmi-ls-ref, draft 1.0.0-alpha.1), and fmpy reproduces them.

``extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml`` names the layered standard and lists one
``Related`` entry per file of its folder; ``<Name>_out.csv`` holds the outputs of the default
experiment as the packager ran them through the model's own instance (``packaging/src/reference.rs``).
Here fmpy runs every example scene's FMU through its C API at the default experiment and must give the
CSV's numbers: the same calls (fmpy's communication points start + k * step) on the same code, built
once for the packager's host and once as the FMU's linux64 library, so to 1e-12 relative (and the
integers exactly).
"""

from __future__ import annotations

import csv
import io
import pathlib
import tomllib
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FOLDER = "extra/org.fmi-standard.fmi-ls-ref"
LS = "{http://fmi-standard.org/fmi-ls-manifest}"
SCENES = sorted((ROOT / "examples/scenes").glob("*.toml"))


def model_name(scene: pathlib.Path) -> str:
    return tomllib.loads(scene.read_text())["model"]["name"]


@pytest.mark.parametrize("scene", SCENES, ids=[s.stem for s in SCENES])
def test_the_fmu_carries_its_reference_results_and_fmpy_reproduces_them(scene):
    name = model_name(scene)
    fmu = ROOT / "target/fmu" / f"{name}.fmu"
    with zipfile.ZipFile(fmu) as z:
        files = [n for n in z.namelist() if n.startswith(FOLDER + "/")]
        manifest = ET.fromstring(z.read(f"{FOLDER}/fmi-ls-manifest.xml"))
        table = list(csv.reader(io.StringIO(z.read(f"{FOLDER}/{name}_out.csv").decode())))
    assert manifest.tag == "fmiReferences"
    assert manifest.get(f"{LS}fmi-ls-name") == "org.fmi-standard.fmi-ls-ref"
    assert manifest.get(f"{LS}fmi-ls-version") == "1.0.0-alpha.1"
    related = [r.get("source") for r in manifest.iter("Related")]
    assert sorted(f"{FOLDER}/{s}" for s in related) == sorted(f for f in files if not f.endswith("fmi-ls-manifest.xml"))
    header, rows = table[0], np.array(table[1:], dtype=float)
    md = read_model_description(str(fmu))
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    assert header[0] == "time" and set(header[1:]) <= outputs and len(header) > 1
    experiment = md.defaultExperiment
    result = simulate_fmu(str(fmu), start_time=float(experiment.startTime), stop_time=float(experiment.stopTime),
                          output_interval=float(experiment.stepSize), output=header[1:])
    assert len(result) == len(rows)
    np.testing.assert_allclose(result["time"], rows[:, 0], rtol=1e-12, atol=1e-15)
    for k, column in enumerate(header[1:], start=1):
        theirs = np.asarray(result[column], dtype=float)
        if np.issubdtype(result[column].dtype, np.integer) or column == "solver.steps":
            assert np.array_equal(theirs, rows[:, k]), column
        else:
            scale = max(np.max(np.abs(rows[:, k])), 1e-300)
            np.testing.assert_allclose(theirs, rows[:, k], rtol=1e-12, atol=1e-12 * scale, err_msg=column)
