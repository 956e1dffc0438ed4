"""Run seakeep commands in forked children and judge what they did.

A forked child starts in milliseconds (the parent has imported seakeep already), yet it is a
real process: a segfault, a hang or a memory blow-up ends the child, not the campaign, and the
exit code is the one a shell would see. Each run gets its own workspace: copies of the shipped
``hulls/`` and ``cases/``, an empty ``results/`` folder (the working directory), and whatever
damage the job applies. After the run the workspace is compared with its snapshot: no input may
change, no file may appear on failure, no temporary file may stay.
"""

from __future__ import annotations

import hashlib
import os
import resource
import shutil
import signal
import stat
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TIMEOUT = 60.0  # s: a run longer than this is a hang
MEMORY = 6 << 30  # bytes of address space per child: a blow-up is a MemoryError, not the machine
EXIT_CODES = {0, 1, 2, 3}  # ok, computation failure, bad input, a required criterion failed


@dataclass
class Job:
    kind: str  # the row of the campaign's table
    argv: list[str]  # seakeep's arguments; relative paths from the workspace's results/ folder
    files: dict[str, str | bytes] = field(default_factory=dict)  # workspace path -> new content
    setup: Callable[[Path], None] | None = None  # odd files: FIFOs, symlinks, devices, modes
    line: int | None = None  # the damaged line of the damaged file, when there is one
    names: tuple[str, ...] = ()  # what an exit-2 message may name (file names, options)
    output: str | None = None  # workspace path of the results file the run would write


@dataclass
class Outcome:
    job: Job
    code: int | None  # exit code (None: killed)
    signal: int | None  # the signal that ended the child
    seconds: float
    stdout: str
    stderr: str
    problems: list[str] = field(default_factory=list)
    hung: bool = False

    @property
    def message(self) -> str:
        lines = [ln for ln in self.stderr.splitlines() if ln.startswith(("error:", "computation"))]
        return lines[0] if lines else ""


def preload() -> None:
    """Import what the commands import lazily, once, so that forked children start at once."""
    import importlib

    for name in ("seakeep.cli", "seakeep.stages.ship", "seakeep.stages.seas",
                 "seakeep.stages.onboard", "seakeep.stages.plan", "seakeep.io.hdf5",
                 "seakeep.io.results", "seakeep.report.tables", "seakeep.model.case"):  # fmt: skip
        importlib.import_module(name)


def workspace() -> Path:
    root = Path(tempfile.mkdtemp(prefix="seakeep-fuzz-"))
    for sub in ("hulls", "cases"):
        shutil.copytree(REPO / sub, root / sub, ignore=shutil.ignore_patterns("*.py", "*.md"))
    (root / "results").mkdir()
    return root


def snapshot(root: Path) -> dict[str, str]:
    """Path -> digest of each regular file (kind name for FIFOs, devices and links)."""
    out: dict[str, str] = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in filenames + [d for d in dirnames if os.path.islink(os.path.join(dirpath, d))]:
            p = os.path.join(dirpath, name)
            rel = os.path.relpath(p, root)
            mode = os.lstat(p).st_mode
            if stat.S_ISLNK(mode):
                out[rel] = "link:" + os.readlink(p)
            elif stat.S_ISREG(mode):
                with open(p, "rb") as f:
                    out[rel] = hashlib.sha256(f.read()).hexdigest() + f":{stat.S_IMODE(mode):o}"
            else:
                out[rel] = f"special:{stat.S_IFMT(mode)}"
    return out


def _child(argv: list[str], cwd: Path, out: int, err: int) -> None:  # pragma: no cover
    code = 1
    try:
        os.chdir(cwd)
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        os.dup2(out, 1)
        os.dup2(err, 2)
        sys.stdout = open(1, "w", closefd=False)  # noqa: SIM115 (pytest replaced the streams)
        sys.stderr = open(2, "w", closefd=False)  # noqa: SIM115
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGPIPE):
            signal.signal(
                sig, signal.SIG_DFL if sig != signal.SIGINT else signal.default_int_handler
            )
        sys.setrecursionlimit(1000)
        from seakeep.cli import app

        app(args=argv, prog_name="seakeep")
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        if not isinstance(exc.code, int | None):
            print(exc.code, file=sys.stderr)
    except BaseException:  # as the interpreter would: a traceback and exit 1
        traceback.print_exc()
        code = 1
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        except BaseException:
            pass
        os._exit(code)


def _start(job: Job) -> tuple[int, Path, float, dict[str, str]]:
    root = workspace()
    for rel, content in job.files.items():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(content if isinstance(content, bytes) else content.encode())
    if job.setup is not None:
        job.setup(root)
    before = snapshot(root)
    out = os.open(root / "stdout", os.O_WRONLY | os.O_CREAT, 0o600)
    err = os.open(root / "stderr", os.O_WRONLY | os.O_CREAT, 0o600)
    pid = os.fork()
    if pid == 0:  # pragma: no cover
        _child(job.argv, root / "results", out, err)
    os.close(out)
    os.close(err)
    return pid, root, time.monotonic(), before


def _finish(job: Job, root: Path, status: int | None, seconds: float, before: dict) -> Outcome:
    read = lambda name: (root / name).read_bytes().decode("utf-8", "replace")  # noqa: E731
    code = sig = None
    if status is not None:
        if os.WIFSIGNALED(status):
            sig = os.WTERMSIG(status)
        else:
            code = os.WEXITSTATUS(status)
    o = Outcome(job, code, sig, seconds, read("stdout"), read("stderr"), hung=status is None)
    (root / "stdout").unlink()
    (root / "stderr").unlink()
    o.problems = judge(o, before, snapshot(root))
    _remove(root)
    return o


def _remove(root: Path) -> None:
    for dirpath, dirnames, _ in os.walk(root):
        for d in dirnames:
            p = os.path.join(dirpath, d)
            if not os.path.islink(p):
                os.chmod(p, 0o755)
    shutil.rmtree(root, ignore_errors=True)


def judge(o: Outcome, before: dict[str, str], after: dict[str, str]) -> list[str]:
    """What went wrong: every entry is a defect of seakeep."""
    problems = []
    text = o.stdout + o.stderr
    if o.hung:
        return ["hang"]
    if o.signal is not None:
        problems.append(f"killed by signal {o.signal}")
    if "Traceback (most recent call last)" in text:
        problems.append("traceback")
    if o.code is not None and o.code not in EXIT_CODES:
        problems.append(f"exit code {o.code}")
    if "\x1b" in text:
        problems.append("escape sequence on the terminal")
    ok = o.code in (0, 3)
    errors = [ln for ln in o.stderr.splitlines() if ln.startswith(("error:", "computation failed"))]
    if o.code == 2 and not o.stderr.startswith("Usage:"):
        if len(errors) != 1:
            problems.append(f"{len(errors)} error lines")
        elif o.job.names and not any(n in errors[0] for n in o.job.names):
            problems.append("exit-2 message names no file")
    if o.code == 1 and len(errors) != 1:
        problems.append(f"exit 1 with {len(errors)} error lines")
    out = o.job.output
    for rel in set(before) | set(after):
        if rel == out and ok:
            continue
        if rel not in before:
            problems.append("file left behind" if not rel.endswith(".tmp") else "temp left behind")
        elif rel not in after or after[rel] != before[rel]:
            problems.append("input overwritten" if rel != out else "old results file changed")
    return sorted(set(problems))


def run_jobs(jobs: Iterable[Job], workers: int = 2, timeout: float = TIMEOUT) -> Iterator[Outcome]:
    """Run the jobs, ``workers`` at a time; yields each outcome as it ends."""
    preload()
    pending = iter(jobs)
    running: dict[int, tuple[Job, Path, float, dict]] = {}
    exhausted = False
    try:
        while running or not exhausted:
            while not exhausted and len(running) < workers:
                job = next(pending, None)
                if job is None:
                    exhausted = True
                    break
                pid, root, t0, before = _start(job)
                running[pid] = (job, root, t0, before)
            now = time.monotonic()
            for pid, (job, root, t0, before) in list(running.items()):
                done, status = os.waitpid(pid, os.WNOHANG)  # this job's child only (runs may nest)
                if done == pid:
                    running.pop(pid)
                    yield _finish(job, root, status, now - t0, before)
                elif now - t0 > timeout:
                    os.kill(pid, signal.SIGKILL)
                    os.waitpid(pid, 0)
                    running.pop(pid)
                    yield _finish(job, root, None, now - t0, before)
            time.sleep(0.005)
    finally:  # a campaign stopped early leaves no child running
        for pid, (_, root, _, _) in running.items():
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            _remove(root)


def run_one(job: Job, timeout: float = TIMEOUT) -> Outcome:
    return next(run_jobs([job], workers=1, timeout=timeout))
