"""The pip wheel, used as a user would: a fresh venv with the wheel and fmpy only, and a PATH
with no cargo, rustc or zig on it.

scripts/wheel builds ``target/wheels/particle_drag_fmu-*.whl`` (scripts/test does, before this
runs). Here the wheel's ``particle-drag-fmu`` command builds every example scene, and each FMU must
be byte for byte what ``cargo xtask scene`` wrote into ``target/fmu/`` and ``target/fmu-aarch64/``;
fmpy (of the same venv) validates and simulates one; ``check`` reports a bad scene's file, line and
key; ``schema`` prints the keys; ``--version`` the platforms; and the Python function
``particle_drag_fmu.build`` returns the FMU's path.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
WHEELS = ROOT / "target/wheels"
SCENES = sorted((ROOT / "examples/scenes").glob("*.toml"))


def pinned(package: str) -> str:
    """The requirement line of `package` in requirements.txt (the version the repository tests)."""
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        if line.lower().startswith(package.lower() + "=="):
            return line.split("#")[0].strip()
    raise AssertionError(f"{package} is not pinned in requirements.txt")


@pytest.fixture(scope="module")
def user(tmp_path_factory):
    """(venv bin folder, environment) of a fresh venv holding the wheel and fmpy only."""
    wheels = sorted(WHEELS.glob("particle_drag_fmu-*.whl"))
    if not wheels:
        pytest.skip("no wheel in target/wheels: run scripts/wheel (scripts/test does)")
    venv = tmp_path_factory.mktemp("user") / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    bin_dir = venv / ("Scripts" if os.name == "nt" else "bin")
    pip = [str(bin_dir / "python"), "-m", "pip", "install", "-q", "--disable-pip-version-check"]
    subprocess.run([*pip, str(wheels[-1]), pinned("FMPy")], check=True)
    # A PATH a user without Rust has: the venv and the system's own folders, none with cargo,
    # rustc or zig (checked, so that a machine where /usr/bin has them fails here, loudly).
    path = os.pathsep.join([str(bin_dir), "/usr/bin", "/bin"])
    for tool in ("cargo", "rustc", "zig"):
        assert shutil.which(tool, path=path) is None, f"{tool} is on the user's PATH {path}"
    env = {"PATH": path, "HOME": str(venv.parent), "LANG": "C.UTF-8"}
    return bin_dir, env


def run(user, *command: str, cwd: pathlib.Path | None = None, ok: bool = True) -> subprocess.CompletedProcess:
    bin_dir, env = user
    done = subprocess.run(list(command), capture_output=True, text=True, env=env, cwd=cwd, timeout=600)
    if ok:
        assert done.returncode == 0, f"{command}: {done.stdout}\n{done.stderr}"
    return done


def platforms() -> list[str]:
    """The platforms built here: all four, less what scripts/test found it could not build."""
    missing = os.environ.get("PARTICLE_DRAG_MISSING_PLATFORMS", "").replace(",", " ").split()
    return [p for p in ("linux64", "win64", "darwin64", "aarch64") if p not in missing]


def test_the_command_builds_every_scene_byte_for_byte_as_cargo_xtask_does(user, tmp_path):
    version = run(user, "particle-drag-fmu", "--version").stdout
    assert f"libraries: {', '.join(platforms())})" in version, version
    for scene in SCENES:
        run(user, "particle-drag-fmu", "build", str(scene), "-o", str(tmp_path))
    built = sorted(tmp_path.glob("*.fmu"))
    assert len(built) == (2 if "aarch64" in platforms() else 1) * len(SCENES), [p.name for p in built]
    for fmu in built:
        folder = "fmu-aarch64" if fmu.name.endswith("-aarch64.fmu") else "fmu"
        assert fmu.read_bytes() == (ROOT / "target" / folder / fmu.name).read_bytes(), fmu.name


def test_fmpy_of_the_users_venv_validates_and_simulates_a_built_fmu(user, tmp_path):
    scene = ROOT / "examples/scenes/sand-in-updraft.toml"
    run(user, "particle-drag-fmu", "build", str(scene), "-o", str(tmp_path))
    fmu = tmp_path / "SandInUpdraft.fmu"
    validated = run(user, "fmpy", "validate", str(fmu))
    assert "No problems found" in validated.stdout + validated.stderr, validated.stdout
    result = tmp_path / "result.csv"
    run(user, "fmpy", "simulate", str(fmu), "--output-file", str(result))
    rows = result.read_text().splitlines()
    assert rows[0].startswith('"time","particle.position.x"') and len(rows) > 10, rows[:3]
    # The grain moved: its start velocity was 0.5 m/s along x.
    assert float(rows[-1].split(",")[1]) > 0.001


def test_check_and_schema_say_what_the_repository_tools_say(user, tmp_path):
    good = run(user, "particle-drag-fmu", "check", str(ROOT / "examples/scenes/bubble-in-water.toml")).stdout
    assert "ok: BubbleInWater" in good and "GUID {" in good, good
    bad = tmp_path / "bad.toml"
    bad.write_text('[model]\nname = "Bad"\n\n[particle]\nradius = -5e-5\n')
    refused = run(user, "particle-drag-fmu", "check", "bad.toml", cwd=tmp_path, ok=False)
    assert refused.returncode == 1
    want = "particle-drag-fmu: bad.toml:5: particle.radius: particle.radius = -5e-5 must be > 0"
    assert refused.stderr.strip() == want
    schema = run(user, "particle-drag-fmu", "schema").stdout
    for key in ("`[model] name`", "### The `[cloud]` table", "`[effects.gravity]`"):
        assert key in schema, key


def test_the_python_function_builds_and_returns_the_fmus_path(user, tmp_path):
    bin_dir, _ = user
    code = (
        "import particle_drag_fmu, sys\n"
        "print(particle_drag_fmu.build(sys.argv[1], out=sys.argv[2]))\n"
        "try:\n"
        "    particle_drag_fmu.build(sys.argv[3])\n"
        "except particle_drag_fmu.SceneError as e:\n"
        "    print('refused:', e)\n"
    )
    missing = tmp_path / "missing.toml"
    scene = ROOT / "examples/scenes/small-cloud.toml"
    out = run(user, str(bin_dir / "python"), "-c", code, str(scene), str(tmp_path), str(missing)).stdout.splitlines()
    assert out[0] == str(tmp_path / "SmallCloud.fmu")
    assert (tmp_path / "SmallCloud.fmu").read_bytes() == (ROOT / "target/fmu/SmallCloud.fmu").read_bytes()
    assert out[1].startswith("refused: ") and "missing.toml" in out[1], out
