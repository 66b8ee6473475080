#!/usr/bin/env python3
"""What one fmi2DoStep of a 10^5-parcel cloud costs through fmpy, against the cloud's own work.

A benchmark, not a test: it prints and writes numbers; nothing passes or fails on a timing.

    .venv/bin/python benches/cloud_fmpy.py [--threads N] [--rounds 7] [--out target/bench/cloud_fmpy]

Issue H's goal: "one doStep of 10^5 particles through fmpy costs no more than the cloud's own work plus
one single-particle doStep's overhead (no per-particle master cost)". fmpy's doStep is one C call,
whatever the FMU holds; what this measures is whether anything in the FMU's step grows with the parcels
beyond the integration itself.

Three scenes, written to a temporary directory and built by one `cargo xtask scene` call, with the
same physics: sand parcels (radius log-normal, median 30 um, geometric std 1.6, 10-100 um, 2650 kg/m3)
thrown at up to 5 m/s in every direction into still air, drag only (Schiller-Naumann), no domain;
exponential Euler with a fixed internal step solver.step = 1e-4 s and communication steps of 1e-3 s,
so that every doStep takes exactly 10 internal steps per parcel (checked: solver.steps = 10 N):

* BenchCloud100k: 10^5 parcels;
* BenchCloud10k: the same cloud with 10^4 parcels;
* BenchOne: one particle (the [particle] table, the one-particle code path), radius 30 um.

Each instance is initialized, stepped once (the first step allocates and starts the thread pool), and
its state taken with fmi2GetFMUstate. Every sample restores that state (fmi2SetFMUstate) and takes one
untimed doStep (a restored cloud allocates its working memory in its first step, as a run does once),
then the timed one: every timed doStep starts from the same state and does the same work. Each scene is
timed with communication steps of 1e-3 s and 2e-3 s (10 and 20 internal steps), which splits a doStep
into a fixed part and a part per internal step. Timed: fmpy's FMU2Slave.doStep alone
(time.perf_counter_ns around the call), and separately one getReal of the cloud aggregates
(cloud.mass and cloud.force_on_fluid.*: a sum over the parcels, which the FMU computes when they are
read). Rounds take turns over the scenes (the drift of a shared machine hits them alike); each round
times --per-round doSteps of each; the figures are medians over every timed doStep, with the
quartiles.

The comparison: the cloud's own work is taken from the 10^4-parcel run, c = T(10^4) / (10^4 * 10) per
parcel-step (so c still carries 10^-4 of the fixed per-doStep costs), and the prediction for
10^5 parcels is P = 10^5 * 10 * c + T(one). The goal is met when T(10^5) <= P; the ratio
T(10^5)/P is printed with the ratios of the quartiles, and the same ratio from the fastest doStep of
each scene (on a shared machine the one least disturbed by other work). Each cloud instance runs on a pool of
its own of cloud.threads = 0 threads, which follows RAYON_NUM_THREADS (--threads sets it; default: one thread
per core).

The model description of a 10^5-parcel scene lists 2*10^5 calculated parameters (each parcel's radius
and density): about 60 MB. The benchmark reads only what it needs (the GUID and the value references of
the variables before the per-parcel ones, which come after all others) by streaming the XML and stopping
at the first `particle[`; fmpy's read_model_description of the whole file takes tens of seconds.

Writes <out>.md (the table, the machine, the date, the load).
"""

from __future__ import annotations

import argparse
import datetime
import os
import pathlib
import platform
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]

COMMON = """
[fluid]
velocity = [0.0, 0.0, 0.0]

[solver]
method = "exponential_euler"
step = 1e-4
"""
STEP, INTERNAL = 1e-3, 10


def cloud_scene(name: str, count: int) -> str:
    return f"""[model]
name = "{name}"
{COMMON}
[cloud]
count = {count}
seed = 11
radius = {{ lognormal = {{ median = 30e-6, geometric_std = 1.6, min = 10e-6, max = 100e-6 }} }}
density = 2650.0
initial_position = {{ box = {{ min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] }} }}
initial_velocity = {{ box = {{ min = [-5.0, -5.0, -5.0], max = [5.0, 5.0, 5.0] }} }}

[outputs]
cloud = ["count", "mass", "force_on_fluid"]
solver = ["steps"]
"""


ONE = f"""[model]
name = "BenchOne"
{COMMON}
[particle]
radius = 30e-6
density = 2650.0
initial_velocity = [3.0, -2.0, 1.5]

[outputs]
particle = ["velocity"]
solver = ["steps"]
"""

SCENES = {"BenchOne": (ONE, 1), "BenchCloud10k": (cloud_scene("BenchCloud10k", 10_000), 10_000),
          "BenchCloud100k": (cloud_scene("BenchCloud100k", 100_000), 100_000)}


def build(directory: pathlib.Path) -> dict[str, pathlib.Path]:
    files = []
    for name, (text, _) in SCENES.items():
        path = directory / f"{name}.toml"
        path.write_text(text)
        files.append(path)
    env = dict(os.environ, PATH=f"{REPO / '.venv' / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}")
    started = time.perf_counter()
    done = subprocess.run(["cargo", "xtask", "scene", *map(str, files)], cwd=REPO, env=env, capture_output=True,
                          text=True)
    if done.returncode != 0:
        sys.exit(f"cargo xtask scene failed:\n{done.stdout}\n{done.stderr}")
    # Each scene's main FMU (the ARM Linux one, <Name>-aarch64.fmu, is written beside it).
    written = [pathlib.Path(line.removeprefix("wrote ").strip()) for line in done.stdout.splitlines()
               if line.startswith("wrote ") and not line.strip().endswith("-aarch64.fmu")]
    print(f"built {', '.join(p.name for p in written)} in {time.perf_counter() - started:.0f} s")
    return {p.stem: p for p in written}


def head_of_description(unzipdir: pathlib.Path) -> tuple[str, dict[str, int]]:
    """The GUID and name -> value reference of every variable before the per-parcel ones."""
    guid, vrs = None, {}
    for _event, element in ET.iterparse(unzipdir / "modelDescription.xml", events=("start",)):
        if element.tag == "fmiModelDescription":
            guid = element.get("guid")
        elif element.tag == "ScalarVariable":
            name = element.get("name")
            if name.startswith("particle["):
                break
            vrs[name] = int(element.get("valueReference"))
    return guid, vrs


class Case:
    def __init__(self, name: str, fmu_path: pathlib.Path, workdir: pathlib.Path):
        from fmpy import extract
        from fmpy.fmi2 import FMU2Slave

        self.name, self.parcels = name, SCENES[name][1]
        unzipdir = pathlib.Path(extract(str(fmu_path), unzipdir=str(workdir / name)))
        guid, self.vr = head_of_description(unzipdir)
        self.fmu = FMU2Slave(guid=guid, unzipDirectory=str(unzipdir), modelIdentifier=name, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=STEP)
        steps = self.fmu.getInteger([self.vr["solver.steps"]])[0]
        if steps != INTERNAL * self.parcels:
            sys.exit(f"{name}: solver.steps = {steps}, expected {INTERNAL} x {self.parcels}")
        self.state = self.fmu.getFMUstate()
        self.aggregates = [self.vr[n] for n in ("cloud.mass", "cloud.force_on_fluid.x", "cloud.force_on_fluid.y",
                                                "cloud.force_on_fluid.z") if n in self.vr]
        # A doubled communication step from the same state: 2 x INTERNAL internal steps.
        self.fmu.doStep(currentCommunicationPoint=STEP, communicationStepSize=2 * STEP)
        steps = self.fmu.getInteger([self.vr["solver.steps"]])[0]
        if steps != 2 * INTERNAL * self.parcels:
            sys.exit(f"{name}: solver.steps = {steps} for a doubled step, expected {2 * INTERNAL} x {self.parcels}")
        self.step_ns: list[int] = []
        self.double_ns: list[int] = []
        self.read_ns: list[int] = []

    def sample(self, k: int) -> None:
        fmu, clock = self.fmu, time.perf_counter_ns
        for _ in range(k):
            for h, samples in ((STEP, self.step_ns), (2 * STEP, self.double_ns)):
                # A restored cloud has no working memory yet: one untimed step allocates it, as the
                # first step of a run does; the timed step reuses it, as every later step does.
                fmu.setFMUstate(self.state)
                fmu.doStep(currentCommunicationPoint=STEP, communicationStepSize=STEP)
                start = clock()
                fmu.doStep(currentCommunicationPoint=2 * STEP, communicationStepSize=h)
                samples.append(clock() - start)
            if self.aggregates:
                start = clock()
                fmu.getReal(self.aggregates)
                self.read_ns.append(clock() - start)

    def free(self) -> None:
        self.fmu.freeFMUstate(self.state)
        self.fmu.terminate()
        self.fmu.freeInstance()


def quartiles(samples) -> np.ndarray:
    return np.percentile(np.asarray(samples, dtype=float), [25, 50, 75])


def fmt(ns: float) -> str:
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if abs(ns) >= 0.9995 * scale:  # (what .3g would round up to a thousand of the smaller unit)
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def machine() -> str:
    cpu = platform.processor() or "?"
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    import fmpy

    return (f"{platform.node()}: {cpu}, {os.cpu_count()} logical cores, {platform.platform()}; Python "
            f"{platform.python_version()}, fmpy {fmpy.__version__}; RAYON_NUM_THREADS = "
            f"{os.environ.get('RAYON_NUM_THREADS', '(unset: one per core)')}; load average {load}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--threads", type=int, default=None, help="RAYON_NUM_THREADS (default: rayon's)")
    parser.add_argument("--rounds", type=int, default=7, help="rounds over the scenes (default: %(default)s)")
    parser.add_argument("--per-round", type=int, default=5, help="timed doSteps per scene and round (%(default)s)")
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "target" / "bench" / "cloud_fmpy")
    args = parser.parse_args(argv)
    if args.threads is not None:
        # Read when an instance starts its pool (its first parallel step, with cloud.threads = 0),
        # so it must be in the environment before any cloud steps.
        os.environ["RAYON_NUM_THREADS"] = str(args.threads)
    started = datetime.datetime.now().astimezone()
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="cloud-fmpy-") as tmp:
        workdir = pathlib.Path(tmp)
        fmus = build(workdir)
        cases = [Case(name, fmus[name], workdir) for name in SCENES]
        print(f"timing {args.rounds} rounds x {args.per_round} doSteps of each scene ...", flush=True)
        for _ in range(args.rounds):
            for case in cases:
                case.sample(args.per_round)
        for case in cases:
            case.free()
        for fmu in fmus.values():  # throwaway scenes (xtask writes every FMU to target/fmu)
            fmu.unlink()
    by = {c.name: c for c in cases}
    one, small, big = (quartiles(by[n].step_ns) for n in ("BenchOne", "BenchCloud10k", "BenchCloud100k"))
    per_parcel_step = small / (10_000 * INTERNAL)
    predicted = 100_000 * INTERNAL * per_parcel_step + one
    ratio = big / predicted
    fastest = {c.name: float(min(c.step_ns)) for c in cases}
    fastest_prediction = 100_000 * fastest["BenchCloud10k"] / 10_000 + fastest["BenchOne"]
    lines = [
        f"# One fmi2DoStep of a 10^5-parcel cloud through fmpy ({started:%Y-%m-%d %H:%M %Z})",
        "",
        f"Machine: {machine()} (load average before the run "
        f"{', '.join(f'{x:.2f}' for x in load_before)}).",
        "",
        f"Drag only, exponential Euler, solver.step = 1e-4 s, communication step {STEP:g} s: {INTERNAL} internal "
        f"steps per parcel per doStep; {args.rounds} rounds x {args.per_round} doSteps per scene, every timed "
        "doStep from the same state; medians [quartiles]. Fixed part a and per-step part b from T(10 steps) "
        "= a + 10 b and T(20 steps) = a + 20 b (medians).",
        "",
        "| scene | parcels | doStep through fmpy | per parcel-step | doStep of 2 x 10 internal steps | "
        "its extra 10 steps per parcel-step | fixed per doStep (per parcel) | getReal of the aggregates |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for case in cases:
        q, d = quartiles(case.step_ns), quartiles(case.double_ns)
        read = quartiles(case.read_ns) if case.read_ns else None
        # T(10 steps) = a + 10 b and T(20 steps) = a + 20 b, from the medians.
        b, a = (d[1] - q[1]) / INTERNAL, 2 * q[1] - d[1]
        lines.append(
            f"| {case.name} | {case.parcels} | {fmt(q[1])} [{fmt(q[0])}, {fmt(q[2])}] | "
            f"{q[1] / (case.parcels * INTERNAL):.1f} ns | {fmt(d[1])} [{fmt(d[0])}, {fmt(d[2])}] | "
            f"{b / case.parcels:.1f} ns | {fmt(a)} ({a / case.parcels:.1f} ns) | "
            + (f"{fmt(read[1])} [{fmt(read[0])}, {fmt(read[2])}] (" f"{read[1] / case.parcels:.0f} ns per parcel) |"
               if read is not None else "- |"))
    met = ratio[1] <= 1.0
    lines += [
        "",
        f"Prediction for 10^5 parcels: 10^5 x {INTERNAL} x {per_parcel_step[1]:.2f} ns (per parcel-step of the "
        f"10^4 run) + {fmt(one[1])} (one single-particle doStep) = {fmt(predicted[1])}; measured "
        f"{fmt(big[1])}: ratio {ratio[1]:.3f} (first quartile over first quartile {ratio[0]:.3f}, third over third "
        f"{ratio[2]:.3f}).",
        "",
        f"The same from the fastest doStep of each (the least disturbed by other work on a shared machine): "
        f"10^5 x {INTERNAL} x {fastest['BenchCloud10k'] / (10_000 * INTERNAL):.2f} ns + {fmt(fastest['BenchOne'])} "
        f"= {fmt(fastest_prediction)} against {fmt(fastest['BenchCloud100k'])}: ratio "
        f"{fastest['BenchCloud100k'] / fastest_prediction:.3f}.",
        "",
        ("Goal met: the 10^5-parcel doStep costs no more than the cloud's own work plus one single-particle "
         "doStep." if met else
         f"Goal NOT met at the median: the 10^5-parcel doStep costs {100 * (ratio[1] - 1):.1f} % more than "
         "the prediction" + (" (within the quartiles' spread)." if ratio[0] <= 1.0 else ".")),
    ]
    text = "\n".join(lines) + "\n"
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    path = args.out.with_suffix(".md")
    path.write_text(text)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
