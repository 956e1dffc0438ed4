"""The long fuzz campaign: ``python -m tests.fuzz.campaign --runs 10000`` prints its table.

Damaged hull and case files of every shipped input over every command, odd paths and options,
corrupt and foreign results files for `show`. Each run is judged by tests.fuzz.runner.judge;
the table counts runs and defects per class, and ``--examples FILE`` keeps the first few runs
of each defect (argv, exit code, stderr) to reproduce them.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import random
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # forked children: no inherited BLAS threads
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("COLUMNS", "120")
os.environ["SEAKEEP_PROGRESS"] = "0"

from tests.fuzz import jobs as J
from tests.fuzz.runner import Job, Outcome, run_jobs, run_one

COLUMNS = [
    "runs",
    "exit 0/3",
    "exit 1",
    "exit 2",
    "tracebacks",
    "hangs",
    "crashes",
    "left behind",
    "overwritten",
    "exit 2 naming no file",
    "other",
]


def valid_results(folder: Path) -> dict[str, bytes]:
    """Small real results files to damage (hydrostatics of a hull, RAOs of a case)."""
    made = {}
    for name, argv in {
        "hydrostatics": ["hydrostatics", "../hulls/box-barge.toml"],
        "rao": ["rao", "../cases/wigley-iii-head-seas.toml"],
    }.items():
        path = folder / f"{name}.h5"
        o = run_one(Job("setup", [*argv, "-o", str(path)]))
        if o.code != 0:
            sys.exit(f"cannot make a valid results file: {o.stderr}")
        made[name] = path.read_bytes()
    return made


def all_jobs(runs: int, seed: int, folder: Path) -> Iterator[Job]:
    rng = random.Random(seed)
    fixed = [*J.path_jobs(), *J.option_jobs()]
    yield from fixed
    valid = valid_results(folder)
    foreign = J.foreign_files(folder)
    for content in foreign.values():
        yield J.show_job("show: foreign HDF5", content)
    n_show = max(0, runs // 20)
    for _ in range(n_show):
        _how, content = J.corrupt_results(valid[rng.choice(list(valid))], rng)
        yield J.show_job("show: corrupt HDF5", content)
    for _ in range(max(0, runs - len(fixed) - len(foreign) - n_show)):
        yield J.damaged_input(rng)


def tally(o: Outcome, row: collections.Counter) -> None:
    row["runs"] += 1
    if o.code in (0, 3):
        row["exit 0/3"] += 1
    elif o.code in (1, 2):
        row[f"exit {o.code}"] += 1
    for p in o.problems:
        if p == "traceback":
            row["tracebacks"] += 1
        elif p == "hang":
            row["hangs"] += 1
        elif p.startswith("killed"):
            row["crashes"] += 1
        elif "left behind" in p:
            row["left behind"] += 1
        elif "overwritten" in p or "changed" in p:
            row["overwritten"] += 1
        elif p == "exit-2 message names no file":
            row["exit 2 naming no file"] += 1
        else:
            row["other"] += 1


def table(rows: dict[str, collections.Counter]) -> str:
    total: collections.Counter = collections.Counter()
    for r in rows.values():
        total.update(r)
    lines = ["| class | " + " | ".join(COLUMNS) + " |", "|---" * (len(COLUMNS) + 1) + "|"]
    for name, r in [*sorted(rows.items()), ("all", total)]:
        lines.append(f"| {name} | " + " | ".join(str(r[c]) for c in COLUMNS) + " |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--runs", type=int, default=10_000)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--examples", type=Path, help="JSON file for the first runs of each defect")
    args = ap.parse_args()
    rows: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    examples: dict[str, list[dict]] = collections.defaultdict(list)
    slowest = (0.0, "")
    exit1: collections.Counter = collections.Counter()
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as folder:
        for n, o in enumerate(
            run_jobs(all_jobs(args.runs, args.seed, Path(folder)), args.workers), 1
        ):
            tally(o, rows[o.job.kind])
            if o.seconds > slowest[0]:
                slowest = (o.seconds, " ".join(o.job.argv)[:120])
            if o.code == 1:
                exit1[o.message[:160]] += 1
                if exit1[o.message[:160]] == 1 and len(examples["exit 1"]) < 40:
                    examples["exit 1"].append(
                        {
                            "argv": o.job.argv,
                            "stderr": o.stderr[-1000:],
                            "files": {
                                k: v if isinstance(v, str) and len(v) < 20000 else "<big>"
                                for k, v in o.job.files.items()
                            },
                        }
                    )
            for p in o.problems:
                if len(examples[p]) < 5:
                    examples[p].append(
                        {
                            "argv": o.job.argv,
                            "code": o.code,
                            "line": o.job.line,
                            "files": {
                                k: (
                                    v
                                    if isinstance(v, str) and len(v) < 20000
                                    else f"<{len(v)} bytes>"
                                )
                                for k, v in o.job.files.items()
                            },
                            "stderr": o.stderr[-3000:],
                        }
                    )
            if n % 250 == 0:
                print(f"{n} runs, {time.monotonic() - t0:.0f} s", file=sys.stderr, flush=True)
    print(table(rows))
    print(
        f"\n{sum(r['runs'] for r in rows.values())} runs in {time.monotonic() - t0:.0f} s "
        f"({args.workers} workers); slowest run {slowest[0]:.1f} s: {slowest[1]}"
    )
    if exit1:
        print("\nexit 1 (numerical failures), by message:")
        for message, n in exit1.most_common(30):
            print(f"  {n:5d}  {message}")
    if args.examples:
        args.examples.write_text(json.dumps(examples, indent=1, ensure_ascii=True))


if __name__ == "__main__":
    main()
