"""Unwritable results files (issue 10, part 4).

Writing: a full disk or a file size limit is one line, exit 1, the old file intact; a signal
during the write leaves no temporary file and no half file; a killed writer's temporary file
is removed by the next write; symbolic links and read-only files are not replaced.
"""

from __future__ import annotations

import errno
import json
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from seakeep.cli import app
from seakeep.errors import InputError
from seakeep.io import atomic
from seakeep.io.atomic import WriteError, remove_stale_temps, temp_name_pattern
from seakeep.io.hdf5 import Group, Variable, read_results, write_results
from tests.conftest import HULLS, REPO

PY = sys.executable
ENV = {
    **os.environ,
    "PYTHONPATH": os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH")) if p),
    "SEAKEEP_PROGRESS": "0",
    "COLUMNS": "120",
}
BOX = HULLS / "box-barge.toml"


def hydrostatics(out: Path, *extra: str) -> Path:
    result = CliRunner().invoke(app, ["hydrostatics", str(BOX), "-o", str(out), *extra])
    assert result.exit_code == 0, result.output
    return out


@pytest.fixture(scope="module")
def good(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small valid results file (16 kB), as `seakeep hydrostatics` writes it."""
    return hydrostatics(tmp_path_factory.mktemp("good") / "box-barge.h5")


# --- writing: full disks, file size limits, links, modes ------------------------------------


def sample_groups(n: int = 1000) -> list[Group]:
    omega = np.linspace(0.1, 2, n)
    return [Group("rao", {"omega": (omega, "rad/s")}, {"x": Variable(("omega",), omega**2, "m")})]


def temps(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith((".tmp", ".probe")))


def test_file_size_limit_is_one_line_exit_1_and_keeps_the_old_file(
    good: Path, tmp_path: Path
) -> None:
    """`ulimit -f 8`: HDF5 writing the file itself crashed (exit 139 and HDF5 error stacks);
    the file is now written by plain os.write, so EFBIG is an ordinary error."""
    target = tmp_path / "out.h5"
    shutil.copy(good, target)
    old = target.read_bytes()

    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (8192, 8192))

    proc = subprocess.run(
        [PY, "-m", "seakeep.cli", "hydrostatics", str(BOX), "-o", str(target)],
        env=ENV,
        capture_output=True,
        text=True,
        timeout=60,
        preexec_fn=limit,
    )
    assert proc.returncode == 1, proc
    assert proc.stderr == (
        f"error: {target}: cannot write the results file (File too large); "
        "the previous file is left as it was\n"
    )
    assert target.read_bytes() == old and temps(tmp_path) == []


def test_full_disk_is_a_write_error_and_keeps_the_old_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """ENOSPC half way through (os.write simulated; the slow test fills a real tmpfs)."""
    target = write_results(tmp_path / "r.h5", sample_groups(10))
    old = target.read_bytes()
    writes = []

    def full(fd: int, data: object) -> int:
        if writes:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        writes.append(fd)
        return real(fd, memoryview(data)[:1000])  # type: ignore[arg-type]

    real = os.write
    monkeypatch.setattr(atomic.os, "write", full)
    with pytest.raises(WriteError, match=r"r\.h5: cannot write the results file \(No space left"):
        write_results(target, sample_groups())
    monkeypatch.undo()
    assert target.read_bytes() == old and temps(tmp_path) == []
    with pytest.raises(WriteError, match=r"no file written"):
        monkeypatch.setattr(atomic.os, "write", full)
        writes.clear()
        write_results(tmp_path / "new.h5", sample_groups())
    monkeypatch.undo()
    assert not (tmp_path / "new.h5").exists() and temps(tmp_path) == []


def test_symbolic_link_and_read_only_targets_are_refused(good: Path, tmp_path: Path) -> None:
    real = tmp_path / "real.h5"
    shutil.copy(good, real)
    link = tmp_path / "link.h5"
    link.symlink_to(real)
    with pytest.raises(InputError, match=r"link\.h5: is a symbolic link: give the real path"):
        write_results(link, sample_groups())
    assert link.is_symlink() and real.read_bytes() == good.read_bytes()
    result = CliRunner().invoke(app, ["hydrostatics", str(BOX), "-o", str(link)])
    assert result.exit_code == 2 and "is a symbolic link" in result.stderr
    real.chmod(0o444)
    with pytest.raises(InputError, match=r"real\.h5: is read-only"):
        write_results(real, sample_groups())
    assert real.stat().st_mode & 0o777 == 0o444 and real.read_bytes() == good.read_bytes()
    assert temps(tmp_path) == []


def test_the_mode_of_a_replaced_file_is_kept(tmp_path: Path) -> None:
    target = write_results(tmp_path / "r.h5", sample_groups(10))
    mask = os.umask(0o022)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask
    target.chmod(0o640)
    write_results(target, sample_groups())
    assert target.stat().st_mode & 0o777 == 0o640
    assert read_results(target)[1]["rao"]["x"].data.size == 1000


def test_stale_temporary_files_of_dead_writers_are_removed(tmp_path: Path) -> None:
    target = tmp_path / "r.h5"
    dead = subprocess.run([PY, "-c", "import os; print(os.getpid())"], capture_output=True)
    dead_pid = int(dead.stdout)
    live = subprocess.Popen([PY, "-c", "import time; time.sleep(60)"])
    try:
        names = [
            f".r.h5.{dead_pid}.0123456789abcdef.tmp",  # a killed writer's
            f".r.h5.{live.pid}.0123456789abcdef.tmp",  # a running writer's: kept
            ".r.h5.x1y2z3w4.tmp",  # not of this scheme: kept
            f".other.h5.{dead_pid}.0123456789abcdef.tmp",  # another target's: kept
        ]
        for name in names:
            (tmp_path / name).write_bytes(b"half")
        assert temp_name_pattern(target).fullmatch(names[0])
        write_results(target, sample_groups(10))
        assert sorted(temps(tmp_path)) == sorted(names[1:])
        assert remove_stale_temps(target) == []
    finally:
        live.kill()
        live.wait()


# --- writing: signals -----------------------------------------------------------------------

# A bare writer of 1.6 MB (0.3 s to start, where the CLI takes 0.9 s): the quick trials.
WRITER = """
import sys, numpy as np
from seakeep.io.hdf5 import Group, Variable, write_results
omega = np.linspace(0.1, 2, 200_000)
write_results(sys.argv[1], [Group("rao", {"omega": (omega, "rad/s")},
                                  {"x": Variable(("omega",), omega**2, "m")})])
"""


@dataclass(frozen=True)
class Trial:
    signal: str
    in_window: bool  # the signal reached the writer while its temporary file existed
    returncode: int
    stderr: str


def signal_trial(folder: Path, sig: signal.Signals, at: float | None, cli: bool) -> Trial:
    """A write over ``folder/r.h5`` (`seakeep hydrostatics`, or WRITER), sent ``sig`` ``at`` s
    after its start or, ``at`` None, in the write window: when the temporary file appears the
    writer is stopped (SIGSTOP), the file checked to be still there, ``sig`` sent and the
    writer continued. No hook in the product code."""
    target = folder / "r.h5"
    pattern = temp_name_pattern(target)
    before = set(os.listdir(folder))
    command = ["-m", "seakeep.cli", "hydrostatics", str(BOX), "-o"] if cli else ["-c", WRITER]
    proc = subprocess.Popen(
        [PY, *command, str(target)],
        env=ENV,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )

    def temp_now() -> bool:
        return any(pattern.fullmatch(n) for n in set(os.listdir(folder)) - before)

    in_window = False
    if at is None:
        deadline = time.monotonic() + 60
        while proc.poll() is None and time.monotonic() < deadline:
            if temp_now():
                os.kill(proc.pid, signal.SIGSTOP)
                _, status = os.waitpid(proc.pid, os.WUNTRACED)
                if not os.WIFSTOPPED(status):  # it ended first (and is reaped here)
                    proc.returncode = os.waitstatus_to_exitcode(status)
                    break
                in_window = temp_now()
                os.kill(proc.pid, sig)
                os.kill(proc.pid, signal.SIGCONT)
                break
            time.sleep(0.0002)  # (a busy loop would slow the writer down on a small machine)
    else:
        time.sleep(at)
        if proc.poll() is None:
            os.kill(proc.pid, sig)
    _, err = proc.communicate(timeout=60)
    return Trial(sig.name, in_window, proc.returncode, err)


# How each signal ends a writer: Typer exits 130 on KeyboardInterrupt; Python dies of SIGINT
# on an uncaught one (WRITER, or the CLI still importing).
EXIT_BY = {
    signal.SIGINT: {130, -signal.SIGINT},
    signal.SIGTERM: {-signal.SIGTERM},
    signal.SIGHUP: {-signal.SIGHUP},
    signal.SIGKILL: {-signal.SIGKILL},
}


def check_after_trial(folder: Path, trial: Trial, old: bytes, sig: signal.Signals) -> str:
    """The target is the old file or a complete new one, never half of one; no temporary
    file remains but a killed writer's, which the next write removes. Returns the outcome
    (and puts the old file back)."""
    target = folder / "r.h5"
    # (SIGINT while Python imports `site`, before any seakeep code: "Fatal Python error", 1)
    early = {1} if sig == signal.SIGINT else set()
    assert trial.returncode in EXIT_BY[sig] | {0} | early, trial
    if trial.in_window:
        assert trial.returncode in EXIT_BY[sig], trial
    if target.read_bytes() == old:
        outcome = "old file intact"
    else:
        groups = read_results(target)[1]  # whole and readable
        assert "hydrostatics" in groups or groups["rao"]["x"].data.size == 200_000
        outcome = "new file complete"
    left = temps(folder)
    if sig != signal.SIGKILL:
        assert left == [], trial
    write_results(folder / "r.h5", sample_groups(10))  # the next write
    assert temps(folder) == [], left
    target.write_bytes(old)
    return outcome


@pytest.fixture
def old_results(tmp_path: Path) -> bytes:
    """The previous results in ``tmp_path/r.h5``: those at a draught of 4 m (the trials
    write 5 m)."""
    return hydrostatics(tmp_path / "r.h5", "--draught", "4").read_bytes()


def test_signals_in_the_write_window(tmp_path: Path, old_results: bytes) -> None:
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGKILL):
        for _ in range(5):  # the window is some ms: again if the writer was quicker
            trial = signal_trial(tmp_path, sig, None, cli=False)
            if trial.in_window:
                break
            check_after_trial(tmp_path, trial, old_results, sig)
        assert trial.in_window, trial
        assert check_after_trial(tmp_path, trial, old_results, sig) == "old file intact"


@pytest.mark.slow
def test_signals_at_random_instants_and_in_the_write_window(
    tmp_path: Path, old_results: bytes
) -> None:
    """64 trials of `seakeep hydrostatics`: SIGINT, SIGTERM, SIGHUP, SIGKILL, each 8 times in
    the write window and 8 times at a random instant of the run (seed 3)."""
    rng = random.Random(3)
    start = time.monotonic()
    outcomes: dict[str, list[str]] = {}
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGKILL):
        for i in range(16):
            trial = signal_trial(tmp_path, sig, None if i % 2 else rng.uniform(0, 1.2), cli=True)
            outcome = check_after_trial(tmp_path, trial, old_results, sig)
            where = "in the window" if trial.in_window else "anywhere"
            outcomes.setdefault(f"{sig.name} {where}", []).append(f"{outcome}, {trial.returncode}")
    counts = {k: {o: v.count(o) for o in sorted(set(v))} for k, v in sorted(outcomes.items())}
    print(json.dumps(counts, indent=1), f"{time.monotonic() - start:.0f} s")
    assert sum(len(v) for k, v in outcomes.items() if "window" in k) >= 24


@pytest.mark.slow
@pytest.mark.skipif(os.geteuid() != 0, reason="mounts a small tmpfs (needs root)")
def test_a_real_full_disk(good: Path, tmp_path: Path) -> None:
    """`seakeep rao` (1 MB of results) into a 256 kB tmpfs holding an old results file:
    exit 1 with one error line, the old file intact; it was exit 139 (SIGSEGV in HDF5)."""
    mount = tmp_path / "small"
    mount.mkdir()
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mount)])
    if made.returncode:
        pytest.skip("cannot mount a tmpfs here")
    try:
        target = mount / "out.h5"
        shutil.copy(good, target)
        case = REPO / "cases" / "wigley-i-head-seas.toml"
        proc = subprocess.run(
            [PY, "-m", "seakeep.cli", "rao", str(case), "-o", str(target)],
            env=ENV,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert proc.returncode == 1, proc.stderr
        errors = [line for line in proc.stderr.splitlines() if line.startswith("error:")]
        assert errors == [
            f"error: {target}: cannot write the results file (No space left on device); "
            "the previous file is left as it was"
        ]
        assert "Traceback" not in proc.stderr and "HDF5" not in proc.stderr
        assert target.read_bytes() == good.read_bytes() and temps(mount) == []
    finally:
        subprocess.run(["umount", str(mount)], check=True)
