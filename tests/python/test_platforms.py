"""Every platform in the FMU gives the linux64 results: aarch64 bit for bit, win64 to rounding.

``tests/harness/harness.c`` is a small FMI 2.0 master in C: it instantiates a scene FMU with its
resources, runs it, takes an FMU state halfway, writes it to bytes and runs the second half again
from those bytes, and sets a NaN input; it prints every call's log and every Real output as its
64 bits. It is built here for each platform and run on the library that platform's FMU carries:
natively for linux64, under qemu-aarch64 for ``<Name>-aarch64.fmu``, under Wine for win64 (with
the resources as ``file:///Z:/...``, the form a Windows master writes).

The aarch64 transcript must be the linux64 one, line for line and bit for bit: both use glibc's
libm. The win64 transcript must have the same lines, the same text and the same integers; its Reals
may differ from linux64's by WIN64_RELATIVE, because the DLL calls the Windows C library's ``pow``
and ``exp`` (here Wine's), which round the last bit differently from glibc's in rare cases (of
the four scenes, only the 10^4-parcel cloud shows one, measured at 6.9e-16 relative; the test
prints how many lines differ, by how much). Nothing here runs macOS binaries, so the darwin64
library is checked for what can be read from it: both architectures, exactly the linux64
library's 34 exports in each, the minimum macOS version of each, and that it links only libSystem.

A platform whose tools are missing is skipped with a reason that names it (``pytest -rs``, as
``scripts/test`` runs it, prints them), never silently.
"""

from __future__ import annotations

import pathlib
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest

import foreign

ROOT = pathlib.Path(__file__).resolve().parents[2]
HARNESS = ROOT / "tests/harness/harness.c"
VENV_PYTHON = ROOT / ".venv/bin/python"

# (FMU, communication steps, step size): the default scene, one with added mass and the pressure
# gradient, a cloud stepped on the pool, and a fed cloud with walls and outlets.
SCENES = [
    ("ParticleDrag", 40, 0.01),
    ("BubbleInWater", 40, 0.005),
    ("PolydisperseCloud", 8, 0.01),
    ("FedRiser", 8, 0.02),
]
# Set before initialization, so that something moves: the default scene's particle starts at rest
# in still fluid with drag only, and the fed riser starts with its feeder off.
SETS = {"ParticleDrag": {"fluid.velocity.x": 2.0, "fluid.velocity.z": -0.5}, "FedRiser": {"inlet.mass_flow": 0.02}}
# At most this many Real outputs go on the harness's command line (Windows caps it at 32k chars).
MAX_OUTPUTS = 150


def fmu_file(name: str, platform: str) -> pathlib.Path:
    if platform == "aarch64":
        return ROOT / "target/fmu-aarch64" / f"{name}-aarch64.fmu"
    return ROOT / "target/fmu" / f"{name}.fmu"


def unpack(fmu: pathlib.Path, into: pathlib.Path) -> pathlib.Path:
    if not fmu.exists():
        pytest.skip(f"{fmu.relative_to(ROOT)} not built (`cargo xtask platforms` says what is missing)")
    with zipfile.ZipFile(fmu) as z:
        z.extractall(into)
    return into


def arguments(unpacked: pathlib.Path, uri: str, steps: int, h: float) -> list[str]:
    """The harness's arguments after LIBRARY: GUID, the resource location `uri`, steps, step size,
    a Real input to refuse, the values to set and the Real outputs."""
    root = ET.parse(unpacked / "modelDescription.xml").getroot()
    reals = [v for v in root.iter("ScalarVariable") if v.find("Real") is not None]
    ref = {v.get("name"): v.get("valueReference") for v in reals}
    outputs = [v.get("valueReference") for v in reals if v.get("causality") == "output"][:MAX_OUTPUTS]
    sets = [f"set:{ref[name]}={value!r}" for name, value in SETS.get(root.get("modelName"), {}).items()]
    return [root.get("guid"), uri, str(steps), repr(h), ref["fluid.density"], *sets, *outputs]


def build(tmp: pathlib.Path, compiler: list[str], output: str, *extra: str) -> pathlib.Path:
    exe = tmp / output
    subprocess.run([*compiler, "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(HARNESS), *extra], check=True)
    return exe


def assert_same_transcript(got: str, want: str, platform: str) -> None:
    """`got` is `want` line for line; else the first line that differs, both ways."""
    if got == want:
        return
    mine, theirs = got.splitlines(), want.splitlines()
    k = next((i for i, (a, b) in enumerate(zip(mine, theirs, strict=False)) if a != b), min(len(mine), len(theirs)))
    a, b = (lines[k] if k < len(lines) else "(none)" for lines in (mine, theirs))
    c = next((i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), min(len(a), len(b)))
    start = max(0, c - 200)
    raise AssertionError(
        f"{platform} line {k + 1} differs from column {c + 1}:\n  {platform}: ...{a[start:c + 200]}\n"
        f"  linux64: ...{b[start:c + 200]}"
    )


def run(command: list[str], **kwargs) -> str:
    done = subprocess.run(command, capture_output=True, text=True, timeout=600, **kwargs)
    assert done.returncode == 0, f"{command[0]} exited {done.returncode}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout.replace("\r\n", "\n")


@pytest.fixture(scope="module")
def native(tmp_path_factory):
    """The linux64 transcripts: what every other platform must print."""
    if shutil.which("gcc") is None:
        pytest.skip("gcc not found: cannot build the harness for linux64")
    tmp = tmp_path_factory.mktemp("linux64")
    exe = build(tmp, ["gcc"], "harness", "-ldl")
    transcripts = {}
    for name, steps, h in SCENES:
        unpacked = unpack(fmu_file(name, "linux64"), tmp / name)
        library = unpacked / "binaries/linux64" / f"{name}.so"
        uri = (unpacked / "resources").as_uri()
        transcripts[name] = run([str(exe), str(library), *arguments(unpacked, uri, steps, h)])
    return transcripts


def test_the_linux64_transcript_is_a_whole_run(native):
    for name, steps, _ in SCENES:
        text = native[name]
        assert text.rstrip().endswith("done"), name
        assert f"step {steps} " in text, name
        assert "second half from the deserialized state: the same bits" in text, name
        # The log reached the master, through the variadic callback: the refused resource
        # location of the first fmi2Instantiate and the refused NaN.
        assert re.search(r'logStatusError: fmi2Instantiate: .*"http://example.org/r".* not a file: URI', text), name
        assert "fluid.density = NaN" in text, name
        # The outputs moved: a run, not a start value printed 40 times.
        rows = [line.split()[2:] for line in text.splitlines() if line.startswith("step ")]
        assert rows[0] != rows[-1], name


@pytest.mark.parametrize("name,steps,h", SCENES)
def test_aarch64_under_qemu_gives_the_linux64_bits(native, tmp_path, name, steps, h):
    qemu = foreign.qemu_aarch64()
    if not VENV_PYTHON.exists():
        pytest.skip("aarch64 not tested: needs zig from the project's .venv (scripts/setup) to build the harness")
    unpacked = unpack(fmu_file(name, "aarch64"), tmp_path / "fmu")
    zig_cc = [str(VENV_PYTHON), "-m", "ziglang", "cc", "-target", "aarch64-linux-gnu.2.17"]
    exe = build(tmp_path, zig_cc, "harness", "-ldl")
    library = unpacked / "binaries/linux64" / f"{name}.so"
    # The ELF header's e_machine: 183 is AArch64 (62 would be x86-64).
    assert int.from_bytes(library.read_bytes()[18:20], "little") == 183
    uri = (unpacked / "resources").as_uri()
    args = arguments(unpacked, uri, steps, h)
    assert_same_transcript(run([*qemu, str(exe), str(library), *args]), native[name], "aarch64")


@pytest.fixture(scope="module")
def wine(tmp_path_factory):
    """The Windows harness, the ProcessPrng shim beside it, and the environment Wine needs."""
    tmp = tmp_path_factory.mktemp("win64")
    program, gcc, env = foreign.wine(tmp)
    return program, build(tmp, [gcc], "harness.exe"), env


@pytest.mark.parametrize("name,steps,h", SCENES)
def test_win64_under_wine_gives_the_linux64_bits(native, wine, tmp_path, name, steps, h):
    program, exe, env = wine
    unpacked = unpack(fmu_file(name, "win64"), tmp_path / "fmu")
    library = unpacked / "binaries/win64" / f"{name}.dll"
    assert library.exists(), f"{name}.fmu carries no binaries/win64"
    # The form Windows masters write (fmpy: Path.as_uri()): file:///Z:/tmp/.../resources.
    uri = "file:///" + foreign.windows_path(unpacked / "resources").replace("\\", "/")
    args = arguments(unpacked, uri, steps, h)
    got = run([program, str(exe), foreign.windows_path(library), *args], env=env)
    mine, theirs = got.splitlines(), native[name].splitlines()
    assert len(mine) == len(theirs), f"win64 printed {len(mine)} lines, linux64 {len(theirs)}"
    distances = [foreign.apart(a, b) for a, b in zip(mine, theirs, strict=True)]
    worst = max(distances)
    print(f"{name}: win64 differs from linux64 in {sum(d > 0 for d in distances)} of {len(distances)} lines, "
          f"by {worst:.2g} relative at most")
    if worst > foreign.WIN64_RELATIVE:
        assert_same_transcript(got, native[name], "win64")


def test_darwin64_is_universal_with_the_34_exports_and_its_minimum_macos(tmp_path):
    unpacked = unpack(fmu_file("ParticleDrag", "darwin64"), tmp_path / "fmu")
    dylib = unpacked / "binaries/darwin64/ParticleDrag.dylib"
    assert dylib.exists(), "ParticleDrag.fmu carries no binaries/darwin64"
    facts = foreign.macho(dylib)
    assert sorted(facts) == ["arm64", "x86_64"]
    elf = foreign.objdump("-T", str(unpacked / "binaries/linux64/ParticleDrag.so"))
    linux = sorted(line.split()[-1] for line in elf.splitlines() if " DF .text" in line)
    assert len(linux) == 34 and all(n.startswith("fmi2") for n in linux)
    for arch, minimum in foreign.MACOS_MIN.items():
        assert facts[arch]["exports"] == linux, arch
        assert facts[arch]["minos"] == minimum, (arch, facts[arch]["minos"])
        # Only the system library: nothing from this build machine.
        assert facts[arch]["dylibs"] == ["@rpath/particle_drag_fmu.dylib", "/usr/lib/libSystem.B.dylib"], arch
