"""The job estimates of seakeep.stages.budget beside what the jobs measure, side by side.

For every shipped case (`seakeep rao`, `seakeep run`) and hull (`seakeep sections`): the
estimated time and memory, and the wall time and peak memory of the command run as a child
process (its own rusage). The estimates need only be of the right order: the budget they feed
refuses jobs tens of times larger than these.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from seakeep.model.case import load_case, load_input  # noqa: E402
from seakeep.stages.budget import BASE_BYTES, rao_cost, run_cost, sections_cost  # noqa: E402
from seakeep.stages.plan import stage_plan  # noqa: E402


def measure(args: list[str]) -> tuple[float, float]:
    """Wall time [s] and peak resident memory [MiB] of one seakeep command."""
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        proc = subprocess.Popen(
            [sys.executable, "-m", "seakeep.cli", *args, "-o", f"{tmp}/out.h5"],
            cwd=REPO,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env={**os.environ, "SEAKEEP_PROGRESS": "0"},
        )
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        if proc.returncode not in (0, 3):
            sys.exit(f"{' '.join(args)}: exit {proc.returncode}")
        return time.perf_counter() - t0, usage.ru_maxrss / 1024


def main() -> None:
    rows = []
    for case_path in sorted((REPO / "cases").glob("*.toml")):
        case = load_case(case_path)
        rel = str(case_path.relative_to(REPO))
        rows.append((f"rao {rel}", [rao_cost(case)], ["rao", rel]))
        rows.append((f"run {rel}", run_cost(case, stage_plan(case)), ["run", rel]))
    for hull_path in sorted((REPO / "hulls").glob("*.toml")):
        case = load_input(hull_path)
        rel = str(hull_path.relative_to(REPO))
        rows.append(
            (f"sections {rel}", [sections_cost(case, case.sections, None)], ["sections", rel])
        )
    print(f"{'job':55s} {'estimated':>10s} {'measured':>9s} {'est. MiB':>9s} {'peak MiB':>9s}")
    for name, estimates, args in rows:
        seconds = sum(e.seconds for e in estimates)
        memory = (BASE_BYTES + sum(e.bytes for e in estimates)) / 2**20
        wall, peak = measure(args)
        print(f"{name:55s} {seconds:9.2f}s {wall:8.2f}s {memory:9.0f} {peak:9.0f}")
    print("(measured: the whole command, interpreter start and file writing included)")


if __name__ == "__main__":
    main()
