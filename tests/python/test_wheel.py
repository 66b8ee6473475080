"""The pip wheels, used as a user would: a fresh venv with the Linux x86-64 wheel and fmpy only,
and a PATH with no cargo, rustc or zig on it; the other hosts' wheels run where this machine can
run them.

scripts/wheel builds ``target/wheels/particle_drag_fmu-*.whl``, one per host platform (scripts/test
does, before this runs), each carrying every platform's library. Here the Linux wheel's
``particle-drag-fmu`` command builds every example scene, and each FMU must be byte for byte what
``cargo xtask scene`` wrote into ``target/fmu/`` and ``target/fmu-aarch64/``; fmpy (of the same venv)
validates and simulates one; ``check`` reports a bad scene's file, line and key; ``schema`` prints
the keys; ``--version`` the platforms; and the Python function ``particle_drag_fmu.build`` returns
the FMU's path. The ARM Linux wheel's command, under qemu-aarch64, writes every FMU byte for byte
as well; the Windows wheel's, under Wine, too, but for some clouds' reference results (the host's C
library rounds pow and exp; see that test); the macOS wheel's cannot run here and is read:
universal, its minimum macOS, libSystem only, arm64 signed.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import pytest

import foreign

ROOT = pathlib.Path(__file__).resolve().parents[2]
WHEELS = ROOT / "target/wheels"
SCENES = sorted((ROOT / "examples/scenes").glob("*.toml"))


def pinned(package: str) -> str:
    """The requirement line of `package` in requirements.txt (the version the repository tests)."""
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        if line.lower().startswith(package.lower() + "=="):
            return line.split("#")[0].strip()
    raise AssertionError(f"{package} is not pinned in requirements.txt")


# The platform tag of each host's wheel (xtask/src/wheel.rs).
HOST_TAGS = {
    "linux64": "manylinux2014_x86_64",
    "aarch64": "manylinux2014_aarch64",
    "win64": "win_amd64",
    "darwin64": "macosx_10_12_universal2",
}


def wheel_for(host: str) -> pathlib.Path:
    """The wheel for `host` machines in target/wheels."""
    found = [w for w in WHEELS.glob("particle_drag_fmu-*.whl") if f"-{HOST_TAGS[host]}" in w.name]
    if not found:
        pytest.skip(f"no {host} wheel in target/wheels: run scripts/wheel (scripts/test does)")
    assert len(found) == 1, found
    return found[0]


def command_of(host: str, into: pathlib.Path) -> pathlib.Path:
    """The particle-drag-fmu command of `host`'s wheel, unpacked into `into`."""
    with zipfile.ZipFile(wheel_for(host)) as wheel:
        name = next(n for n in wheel.namelist() if n.split("/")[-1].startswith("particle-drag-fmu"))
        path = into / name.split("/")[-1]
        path.write_bytes(wheel.read(name))
    path.chmod(0o755)
    return path


@pytest.fixture(scope="module")
def user(tmp_path_factory):
    """(venv bin folder, environment) of a fresh venv holding the wheel and fmpy only."""
    wheel = wheel_for("linux64")
    venv = tmp_path_factory.mktemp("user") / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    bin_dir = venv / ("Scripts" if os.name == "nt" else "bin")
    pip = [str(bin_dir / "python"), "-m", "pip", "install", "-q", "--disable-pip-version-check"]
    subprocess.run([*pip, str(wheel), pinned("FMPy")], check=True)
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


def reference_build(fmu_name: str) -> pathlib.Path:
    """What cargo xtask scene wrote for the FMU named `fmu_name`."""
    return ROOT / "target" / ("fmu-aarch64" if fmu_name.endswith("-aarch64.fmu") else "fmu") / fmu_name


def test_a_wheel_for_every_host_each_carrying_every_library():
    hosts = platforms()
    wheels = {host: wheel_for(host) for host in hosts}
    assert sorted(WHEELS.glob("*.whl")) == sorted(wheels.values()), "a wheel for no host, or two for one"
    libraries = {p: (ROOT / "target/libraries").glob(f"{p}.*") for p in hosts}
    libraries = {p: next(found).read_bytes() for p, found in libraries.items()}
    package = None
    for host, wheel in wheels.items():
        with zipfile.ZipFile(wheel) as z:
            names = z.namelist()
            init = z.read("particle_drag_fmu/__init__.py")
            command = z.read(next(n for n in names if "/scripts/particle-drag-fmu" in n))
        assert package in (None, init), f"the {host} wheel's Python package differs"
        package = init
        # The command embeds each library as it is (include_bytes): every one is in there.
        for platform, library in libraries.items():
            assert library in command, f"the {host} wheel's command lacks the {platform} library"


def test_the_arm_linux_command_under_qemu_builds_every_scene_byte_for_byte(tmp_path):
    qemu = foreign.qemu_aarch64()
    command = command_of("aarch64", tmp_path)
    version = subprocess.run([*qemu, str(command), "--version"], capture_output=True, text=True, check=True).stdout
    assert f"libraries: {', '.join(platforms())})" in version, version
    out = tmp_path / "out"
    for scene in SCENES:
        subprocess.run([*qemu, str(command), "build", str(scene), "-o", str(out)], check=True, capture_output=True)
    built = sorted(out.glob("*.fmu"))
    assert len(built) == (2 if "aarch64" in platforms() else 1) * len(SCENES)
    for fmu in built:
        assert fmu.read_bytes() == reference_build(fmu.name).read_bytes(), fmu.name


def csv_apart(got: str, want: str) -> tuple[float, float, int, int]:
    """How far a reference CSV `got` is from `want`: the largest relative difference of a Real,
    of a momentum source (see foreign.WIN64_SOURCE_RELATIVE), the largest difference of
    `solver.steps`, and the lines that differ. Every other column (the time, the counts) must be
    the same; the files must have the same header and lines."""
    rows, theirs = got.splitlines(), want.splitlines()
    assert rows[0] == theirs[0] and len(rows) == len(theirs)
    header = theirs[0].split(",")
    worst, source, steps, differing = 0.0, 0.0, 0, 0
    for mine, their in zip(rows[1:], theirs[1:], strict=True):
        differing += mine != their
        for name, a, b in zip(header, mine.split(","), their.split(","), strict=True):
            if name == '"solver.steps"':
                steps = max(steps, abs(int(a) - int(b)))
            elif "momentum_source" in name:
                source = max(source, foreign.apart(a, b))
            elif "." in b or "e" in b or "inf" in b.lower():
                worst = max(worst, foreign.apart(a, b))
            else:
                assert a == b, f"{name}: {a} against {b}"
    return worst, source, steps, differing


def test_the_windows_command_under_wine_builds_every_scene_as_on_linux(tmp_path):
    """Every FMU byte for byte, but for the reference results of some clouds: the command runs
    the scene's default experiment on the host, with the Windows C library's pow and exp,
    which round the last bit differently from glibc's in rare cases (as the win64 DLL does,
    test_platforms.py). There a Real may differ within WIN64_RELATIVE (a cell's momentum source,
    a difference of nearly equal terms, within WIN64_SOURCE_RELATIVE), and the adaptive method's
    count of accepted steps by one where such a last-bit difference flips an accept or reject
    decision; the time and every other integer are the same."""
    program, _, env = foreign.wine(tmp_path)
    command = command_of("win64", tmp_path)
    version = subprocess.run([program, str(command), "--version"], capture_output=True, text=True, env=env, check=True)
    assert f"libraries: {', '.join(platforms())})" in version.stdout, version.stdout
    out = tmp_path / "out"
    out.mkdir()
    for scene in SCENES:
        done = subprocess.run([program, str(command), "build", foreign.windows_path(scene), "-o",
                               foreign.windows_path(out)], capture_output=True, text=True, env=env, timeout=600)
        assert done.returncode == 0, done.stderr
    built = sorted(out.glob("*.fmu"))
    assert len(built) == (2 if "aarch64" in platforms() else 1) * len(SCENES)
    identical, lines, differing, worst, source, steps = 0, 0, 0, 0.0, 0.0, 0
    for fmu in built:
        if fmu.read_bytes() == reference_build(fmu.name).read_bytes():
            identical += 1
            continue
        with zipfile.ZipFile(fmu) as a, zipfile.ZipFile(reference_build(fmu.name)) as b:
            assert a.namelist() == b.namelist(), fmu.name
            for entry in a.namelist():
                x, y = a.read(entry), b.read(entry)
                if x == y:
                    continue
                assert entry.endswith("_out.csv"), f"{fmu.name}: {entry} differs"
                far, far_source, apart_steps, changed = csv_apart(x.decode(), y.decode())
                worst, source, steps = max(worst, far), max(source, far_source), max(steps, apart_steps)
                lines += len(y.decode().splitlines()) - 1
                differing += changed
    print(f"win64 command: {identical} of {len(built)} FMUs byte for byte; the others' reference CSVs differ in "
          f"{differing} of {lines} lines, Reals by {worst:.2g} relative at most (momentum sources by {source:.2g}), "
          f"solver.steps by {steps} at most")
    assert worst <= foreign.WIN64_RELATIVE
    assert source <= foreign.WIN64_SOURCE_RELATIVE
    assert steps <= 1


def test_the_macos_command_is_universal_signed_and_links_only_libsystem(tmp_path):
    command = command_of("darwin64", tmp_path)
    facts = foreign.macho(command)
    assert sorted(facts) == ["arm64", "x86_64"]
    for arch, minimum in foreign.MACOS_MIN.items():
        assert facts[arch]["minos"] == minimum, (arch, facts[arch]["minos"])
        assert facts[arch]["dylibs"] == ["/usr/lib/libSystem.B.dylib"], arch
    # macOS runs no arm64 program without a signature; an ad hoc one serves.
    assert facts["arm64"]["signed"]
