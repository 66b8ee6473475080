"""Running this project's programs for other platforms on this Linux host: Windows ones under
Wine (with the test-only ProcessPrng shim), ARM Linux ones under qemu-aarch64; and comparing a
win64 result with linux64's to the rounding the two C libraries differ by.

Used by test_platforms.py (the FMU libraries through the C harness) and test_wheel.py (the
wheels' commands). A missing tool skips the caller's test with a reason naming the platform.
"""

from __future__ import annotations

import math
import os
import pathlib
import re
import shutil
import struct
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHIM = ROOT / "tests/harness/bcryptprimitives.c"
AARCH64_SYSROOT = pathlib.Path("/usr/aarch64-linux-gnu")

DECIMAL = re.compile(r"[-+]?(?:\d+\.?\d*(?:e[-+]?\d+)?|NaN|inf)", re.IGNORECASE)
# How far a win64 Real may be from linux64's, relative: the DLL calls the Windows C library's
# pow and exp (here Wine's), which round the last bit differently from glibc's in rare cases;
# over these short, damped runs such a last-bit difference stays within a few ulps (measured:
# 6.9e-16 at most, about 6 ulps).
WIN64_RELATIVE = 1e-14
# The momentum source of a cell (cloud.momentum_source[k]) is the parcels' change of momentum less
# their weight's impulse over a step: a difference of two terms of nearly the same size for parcels
# that accelerate almost freely, so a last-bit difference in their velocities comes out larger
# relative to it, by the ratio of those terms to their difference (measured: 2.0e-14 against
# 3e-16 for every other Real of the same run, RiserCells).
WIN64_SOURCE_RELATIVE = 1e-12


def numbers(line: str) -> tuple[str, list[float]]:
    """A line's text with its numbers taken out, and the numbers (a step line's are hex bits)."""
    if line.startswith("step "):
        words = line.split()
        return " ".join(words[:2]), [struct.unpack("<d", bytes.fromhex(w)[::-1])[0] for w in words[2:]]
    return DECIMAL.sub("#", line), [float(x) for x in DECIMAL.findall(line)]


def apart(got: str, want: str) -> float:
    """The largest relative difference between the numbers of two lines whose text is the same;
    infinite for lines whose text or count of numbers differs."""
    (text, xs), (their_text, ys) = numbers(got), numbers(want)
    if text != their_text or len(xs) != len(ys):
        return math.inf
    worst = 0.0
    for x, y in zip(xs, ys, strict=True):
        if x != y and not (math.isnan(x) and math.isnan(y)):
            worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    return worst


def windows_path(path: pathlib.Path) -> str:
    """`path` as Wine's Windows programs see it: Z: is the Unix root."""
    return "Z:" + str(path).replace("/", "\\")


def wine(folder: pathlib.Path) -> tuple[str, str, dict[str, str]]:
    """(wine, MinGW gcc, environment) for running Windows programs placed in `folder`: the
    ProcessPrng shim is built there (Wine 8.0 lacks ProcessPrng, which Rust's standard library
    calls; Windows 10 and later have it), so a program must sit beside it."""
    program = shutil.which("wine") or shutil.which("wine64")
    gcc = shutil.which("x86_64-w64-mingw32-gcc")
    if program is None or gcc is None:
        pytest.skip("win64 not tested: needs Wine and MinGW-w64 gcc (Debian's wine64, gcc-mingw-w64-x86-64)")
    shim = [gcc, "-O1", "-Wall", "-shared", "-o", str(folder / "bcryptprimitives.dll"), str(SHIM), "-lbcrypt"]
    subprocess.run(shim, check=True)
    env = dict(os.environ)
    env.update(
        WINEPREFIX=str(folder / "prefix"),
        WINEDEBUG="-all",
        # No Mono or Gecko installer at the prefix's first start; the shim before Wine's own DLL.
        WINEDLLOVERRIDES="mscoree,mshtml=;bcryptprimitives=n,b",
        DISPLAY="",
    )
    return program, gcc, env


def qemu_aarch64() -> list[str]:
    """The command prefix that runs an ARM Linux program here (qemu-aarch64 with Debian's arm64
    C library as its root)."""
    qemu = shutil.which("qemu-aarch64")
    if qemu is None or not (AARCH64_SYSROOT / "lib/libc.so.6").exists():
        pytest.skip("aarch64 not tested: needs qemu-aarch64 and the arm64 C library "
                    "(Debian's qemu-user, libc6-arm64-cross)")
    return [qemu, "-L", str(AARCH64_SYSROOT)]


# The oldest macOS each architecture's binaries load on: the FMU's libraries and the wheel's
# command alike (arm64 Macs start at 11.0).
MACOS_MIN = {"x86_64": "10.12", "arm64": "11.0"}


def llvm(tool: str) -> str:
    """LLVM's `tool` (llvm-lipo, llvm-objdump), or Debian's versioned name of it."""
    found = next((t for t in [tool, *(f"{tool}-{v}" for v in range(19, 13, -1))] if shutil.which(t)), None)
    if found is None:
        pytest.skip(f"darwin64 not checked: needs {tool} (Debian's llvm)")
    return found


def objdump(*args: str) -> str:
    return subprocess.run([llvm("llvm-objdump"), *args], capture_output=True, text=True, check=True).stdout


def macho(path: pathlib.Path) -> dict[str, dict]:
    """For each architecture of the universal Mach-O file `path`: its minimum macOS (`minos`),
    the libraries it links (`dylibs`), whether it carries a code signature (`signed`) and its
    exported names (`exports`, without the leading underscore)."""
    archs = subprocess.run([llvm("llvm-lipo"), "-archs", str(path)], capture_output=True, text=True, check=True)
    facts = {}
    for arch in archs.stdout.split():
        headers = objdump("--macho", f"--arch={arch}", "--private-headers", str(path))
        found = re.search(r"cmd LC_(?:BUILD_VERSION|VERSION_MIN_MACOSX)\n(?:.*\n)*?\s*(?:minos|version) (\S+)", headers)
        used = objdump("--macho", f"--arch={arch}", "--dylibs-used", str(path))
        trie = objdump("--macho", f"--arch={arch}", "--exports-trie", str(path))
        facts[arch] = {
            "minos": found and found.group(1),
            "dylibs": [line.split()[0] for line in used.splitlines()[1:]],
            "signed": "cmd LC_CODE_SIGNATURE" in headers,
            "exports": sorted(line.split()[1].removeprefix("_") for line in trie.splitlines() if line.startswith("0x")),
        }
    return facts
