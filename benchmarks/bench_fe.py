"""Finite-element twin benchmark: the typical hip's peak frame with ``cross_check``.

Prints, for ``examples/typical_hip_radiograph.json`` on normal walking's peak frame
(3,716 elements, 1 mm²), the median over ``--repeat`` runs of the whole ``run()`` (DEA
frame and FE twin), the FE's own seconds and its levels (unknowns, peak), the linear
solver used, and the peak memory (resident, VmHWM, and address space, VmPeak: what
``DEA_JOB_MEMORY_MB`` caps). Each configuration runs in its own process: MKL's threads
as the machine gives them, and one thread (``MKL_NUM_THREADS=1``), as the service's
workers run. ``--element-area`` for other sizes.

Usage: ``python benchmarks/bench_fe.py [--repeat 3] [--element-area 1.0]``
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import doc_writer

ROOT = Path(__file__).resolve().parents[1]


def _timed_parts() -> list[tuple[str, float, int]]:
    """Wrap the twin's costly steps so that each call is logged as (step, seconds, the
    size of the system it works on, 0 where none): the stiffness's assembly, PARDISO's
    factorisations (the first of a level analyses and factorises, phase 12; the others
    only refactorise, phase 22) and solves, and the contact sets tried. The log of the
    run in progress, cleared by the caller."""
    from dea_engine.fe import contact, elastic

    log: list[tuple[str, float, int]] = []

    def wrapped(owner, name: str, step: str) -> None:
        original = getattr(owner, name)

        def timed(*args, **kwargs):
            started = time.perf_counter()
            out = original(*args, **kwargs)
            log.append((step, time.perf_counter() - started, getattr(args[0], "size", 0) if args else 0))
            return out

        setattr(owner, name, timed)

    wrapped(elastic, "assemble", "assembly")
    wrapped(elastic.Factorised, "refactorise", "factorisation")
    wrapped(elastic.Factorised, "solve", "solve")
    wrapped(contact, "_solve_set", "contact set")
    return log


def _levels(log: list[tuple[str, float, int]]) -> list[dict]:
    """The log of one run by level (each begins with its assembly): per step, its count
    and seconds; the first factorisation's own seconds; the unknowns solved for."""
    levels: list[dict] = []
    for step, seconds, size in log:
        if step == "assembly":
            levels.append({"assembly": [0, 0.0], "factorisation": [0, 0.0], "solve": [0, 0.0], "contact set": [0, 0.0]})
        level = levels[-1]
        if step == "factorisation" and level["factorisation"][0] == 0:
            level["first factorisation"] = seconds
        level[step][0] += 1
        level[step][1] += seconds
        level["unknowns"] = max(level.get("unknowns", 0), size)
    return levels


def one_configuration(repeat: int, element_area: float) -> None:
    """In a child process: time the runs and print one JSON line."""
    from dea_engine import run

    log = _timed_parts()

    request = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
    request["loads"]["frames"] = "peak"
    request["mesh"] = {"element_area_mm2": element_area}
    request["cross_check"] = {"method": "fe"}
    totals, fe_seconds = [], []
    for _ in range(repeat):
        log.clear()
        started = time.perf_counter()
        result = run(request)
        totals.append(time.perf_counter() - started)
        fe_seconds.append(result["cross_check"]["seconds"])
    status = {line.split(":")[0]: int(line.split()[1]) for line in open("/proc/self/status") if line.startswith("Vm")}
    fe = result["cross_check"]
    print(
        json.dumps(
            {
                "elements": result["geometry"]["elements"],
                "run_s": statistics.median(totals),
                "fe_s": statistics.median(fe_seconds),
                "solver": fe["linear_solver"],
                "levels": fe["refinement"],
                "dea_peak": result["summary"]["peak_pressure_mpa"],
                "fe_peak": fe["peak_pressure_mpa"],
                "peak_difference_percent": fe["peak_difference_percent"],
                "area_difference_percent": fe["area_difference_percent"],
                "parts": _levels(log),  # the last run's
                "vmhwm_mb": status["VmHWM"] / 1024,
                "vmpeak_mb": status["VmPeak"] / 1024,
            }
        )
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--element-area", type=float, default=1.0)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    if args.child:
        one_configuration(args.repeat, args.element_area)
        return
    for name, threads in (("MKL threads: the machine's", None), ("MKL threads: 1 (as in a worker)", "1")):
        env = dict(os.environ)
        if threads is not None:
            env |= {"MKL_NUM_THREADS": threads, "OMP_NUM_THREADS": threads, "OPENBLAS_NUM_THREADS": threads}
        out = subprocess.run(
            [
                sys.executable,
                __file__,
                "--child",
                "--repeat",
                str(args.repeat),
                "--element-area",
                str(args.element_area),
            ],
            env=env,
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        r = json.loads(out.strip().splitlines()[-1])
        lv = r["levels"]
        print(
            f"{name}: typical hip peak frame, {r['elements']} elements, {args.repeat} runs\n"
            f"  run() median {r['run_s']:.2f} s, of which the FE twin {r['fe_s']:.2f} s ({r['solver']})\n"
            f"  levels: unknowns {lv['dofs']}, FE peak {[round(p, 4) for p in lv['peak_pressure_mpa']]} MPa, "
            f"last change {lv['peak_change_percent']:+.2f} %\n"
            f"  DEA peak {r['dea_peak']:.4f} MPa, FE {r['fe_peak']:.4f} MPa: "
            f"DEA − FE {r['peak_difference_percent']:+.1f} % "
            f"(area {r['area_difference_percent']:+.1f} %)\n"
            f"  memory: peak resident {r['vmhwm_mb']:.0f} MB, peak address space {r['vmpeak_mb']:.0f} MB"
        )
        print(_parts_report(r["parts"]))


def _parts_report(levels: list[dict]) -> str:
    """The last run's steps by level, and its floor: what the twin would take if every
    level's first contact set were its last (assembly, the first factorisation and one
    solve a level), against what the sets tried after the first added."""
    lines, floor = ["  the last run's steps (count, seconds):"], 0.0
    for number, level in enumerate(levels, start=1):
        steps = ", ".join(
            f"{step} {level[step][0]} x {level[step][1]:.2f} s" for step in ("assembly", "factorisation", "solve")
        )
        lines.append(
            f"    level {number} ({level['unknowns']} free unknowns): {steps}; {level['contact set'][0]} contact sets"
        )
        solve = level["solve"][1] / max(level["solve"][0], 1)
        first = level.get("first factorisation", 0.0)
        level_floor = level["assembly"][1] + first + solve
        spent = level["assembly"][1] + level["contact set"][1]
        lines.append(
            f"      first set right: {level_floor:.2f} s (assembly, first factorisation {first:.2f} s, "
            f"one solve {solve:.2f} s); the other sets added {spent - level_floor:.2f} s"
        )
        floor += level_floor
    lines.append(f"    floor with these levels, every first contact set right: {floor:.2f} s")
    return "\n".join(lines)


if __name__ == "__main__":
    doc_writer.run(main)
