"""The jobs of a fuzz campaign: damaged inputs, odd paths and options, damaged results files.

Every job starts from a shipped input and a command that runs on it undamaged (``PAIRS``, which
tests/test_fuzz.py checks), so what happens is the damage's doing.
"""

from __future__ import annotations

import os
import random
import re
import stat
from collections.abc import Callable, Iterator
from pathlib import Path

from seakeep.model.case import STAGES
from tests.fuzz.damage import TOML_DAMAGE, WEIGHTS
from tests.fuzz.runner import REPO, Job

HULL_COMMANDS = ("hydrostatics", "sections")
CASE_COMMANDS = (*STAGES, "run")  # each stage has its command

# (command, input) pairs that run undamaged (exit 0, or 3 for a failed criterion of `check`).
PAIRS: list[tuple[str, str]] = (
    [(c, f"hulls/{p.name}") for p in sorted((REPO / "hulls").glob("*.toml")) for c in HULL_COMMANDS]
    + [(c, "cases/wigley-i-head-seas.toml") for c in ("hydrostatics", "sections", "rao", "run")]
    + [(c, "cases/wigley-iii-head-seas.toml") for c in ("hydrostatics", "sections", "rao", "run")]
    + [(c, "cases/box-barge-beam-seas.toml") for c in ("hydrostatics", "sections", "rao", "run")]
    + [(c, "cases/series60-irregular.toml") for c in ("rao", "spectrum", "response", "run")]
    + [(c, "cases/series60-operability.toml") for c in CASE_COMMANDS]
)


def hull_of(case: str) -> str | None:
    """The workspace path of the hull a shipped case names."""
    m = re.search(r'^hull\s*=\s*"([^"]+)"', (REPO / case).read_text(), re.M)
    return os.path.normpath(os.path.join(os.path.dirname(case), m.group(1))) if m else None


def _names(*paths: str | None) -> tuple[str, ...]:
    return tuple(os.path.basename(p) for p in paths if p)


def damaged_input(rng: random.Random, kinds: list[str] | None = None) -> Job:
    """A shipped input (or the hull its case names) damaged one way, run by one command."""
    command, inp = rng.choice(PAIRS)
    hull = hull_of(inp) if inp.startswith("cases/") else None
    target = hull if hull and rng.random() < 0.3 else inp
    kinds = kinds or list(WEIGHTS)
    kind = rng.choices(kinds, weights=[WEIGHTS[k] for k in kinds])[0]
    damage = TOML_DAMAGE[kind]((REPO / target).read_text(), rng)
    return Job(
        kind=damage.kind,
        argv=[command, f"../{inp}", "-o", "out.h5"],
        files={target: damage.content},
        line=damage.line,
        names=_names(inp, hull, target),
        output="results/out.h5",
    )


# -- paths and options ---------------------------------------------------------------------
def _fifo(rel: str) -> Callable[[Path], None]:
    return lambda root: os.mkfifo(root / rel)


def _device(rel: str) -> Callable[[Path], None]:
    def make(root: Path) -> None:  # a private copy of /dev/null (a real device must never be hit)
        try:
            os.mknod(root / rel, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        except PermissionError:
            os.mkfifo(root / rel)

    return make


def _symlink(rel: str, to: str) -> Callable[[Path], None]:
    return lambda root: os.symlink(to, root / rel)


def _existing(rel: str, mode: int = 0o644) -> Callable[[Path], None]:
    def make(root: Path) -> None:
        (root / rel).write_bytes(b"an earlier results file")
        os.chmod(root / rel, mode)

    return make


def _chain(*steps: Callable[[Path], None]) -> Callable[[Path], None]:
    def make(root: Path) -> None:
        for step in steps:
            step(root)

    return make


def _deep(rel: str, depth: int) -> Callable[[Path], None]:
    def make(root: Path) -> None:
        (root / rel).mkdir(parents=True, exist_ok=True)

    return make


def path_jobs() -> Iterator[Job]:
    """Odd input and output paths: each job once."""
    case, hull = "cases/wigley-iii-head-seas.toml", "hulls/wigley-iii.toml"
    names = _names(case, hull)
    long = "x" * 300
    deep = "/".join(["d"] * 400)
    outputs: list[tuple[str, Callable[[Path], None] | None, str | None]] = [
        ("", None, None),
        (".", None, None),
        ("..", None, None),
        ("out/", None, None),
        ("sub/out.h5", None, None),  # no such folder
        (f"{long}.h5", None, None),
        ("y" * 5000 + ".h5", None, None),
        (f"{deep}/out.h5", _deep(f"results/{deep}", 400), f"results/{deep}/out.h5"),
        ("afile/out.h5", _existing("results/afile"), None),
        ("../cases/wigley-iii-head-seas.toml", None, None),
        ("../hulls/wigley-iii.toml", None, None),
        (
            "link.h5",
            _chain(_existing("results/real.h5"), _symlink("results/link.h5", "real.h5")),
            None,
        ),
        ("dangling.h5", _symlink("results/dangling.h5", "nowhere/x.h5"), None),
        (
            "caselink.h5",
            _symlink("results/caselink.h5", "../cases/wigley-iii-head-seas.toml"),
            None,
        ),
        ("null", _device("results/null"), None),
        ("fifo.h5", _fifo("results/fifo.h5"), None),
        ("ro.h5", _existing("results/ro.h5", 0o444), None),
        ("old.h5", _existing("results/old.h5"), "results/old.h5"),
        (
            "ro-dir/out.h5",
            lambda r: (r / "results/ro-dir").mkdir(mode=0o555),
            "results/ro-dir/out.h5",
        ),
        ("[bold red]x[/].h5", None, "results/[bold red]x[/].h5"),
        ("\x1b[31mred.h5", None, "results/\x1b[31mred.h5"),
        ("é😀.h5", None, "results/é😀.h5"),
        ("line\nbreak.h5", None, "results/line\nbreak.h5"),
        (" ", None, None),
    ]
    for command in ("rao", "hydrostatics"):
        for out, setup, written in outputs:
            yield Job(
                "paths",
                [command, f"../{case}", "-o", out],
                setup=setup,
                names=(*names, "--output"),
                output=written,
            )
    inputs: list[tuple[str, Callable[[Path], None] | None]] = [
        ("../cases", None),
        ("../cases/missing.toml", None),
        ("fifo.toml", _fifo("results/fifo.toml")),
        ("/dev/zero", None),
        ("/dev/null", None),
        ("z" * 5000 + ".toml", None),
        (f"../{deep}/case.toml", _deep(deep, 400)),
        ("", None),
        ("../hulls", None),
    ]
    for command in ("rao", "hydrostatics", "sections", "run", "show"):
        for inp, setup in inputs:
            name = os.path.basename(inp) or inp
            yield Job(
                "paths",
                [command, inp, "-o", "out.h5"],
                setup=setup,
                names=(name[:40], inp[:40], "FILE"),
                output=None,
            )
    # a case whose hull is itself, a hull file that is a folder, a case naming a FIFO hull
    selfish = (
        (REPO / case).read_text().replace("../hulls/wigley-iii.toml", "wigley-iii-head-seas.toml")
    )
    yield Job("paths", ["rao", f"../{case}", "-o", "out.h5"], files={case: selfish}, names=names)
    for hull_as, setup in [
        ("../hulls", None),
        ("../hulls/fifo.toml", _fifo("hulls/fifo.toml")),
        ("/dev/zero", None),
        ("../hulls/none.toml", None),
    ]:
        text = (REPO / case).read_text().replace("../hulls/wigley-iii.toml", hull_as)
        yield Job(
            "paths",
            ["rao", f"../{case}", "-o", "out.h5"],
            files={case: text},
            setup=setup,
            names=(*names, os.path.basename(hull_as)),
        )


OPTION_VALUES = {
    "hydrostatics": [
        ("--draughts", v)
        for v in [
            "1e-9:10:1e-9",
            "",
            "5:1:1",
            "a:b:c",
            "1e308:1e308:1",
            "0:1:0",
            "1,2,nan",
            "-1:2:1",
            "0.1:0.2:0.01",
            "1:2",
            ":::",
            "1e-300:1:1e-300",
        ]
    ]
    + [("--draught", v) for v in ["nan", "-1", "1e308", "0", "inf", "0.05"]],
    "sections": [
        ("--stations", v) for v in ["0", "1000", "abc", "1e9", "", "3", "10:0:1", "1,1,1", "-5:5:1"]
    ]
    + [
        ("--omega", v)
        for v in ["", "0", "-1:1:0.5", "1e-9:10:1e-9", "0.5,0.5", "1e308", "0.5:2:0.5"]
    ]
    + [("--method", v) for v in ["", "LEWIS", "panel", "lewis"]],
}


def option_jobs() -> Iterator[Job]:
    for command, options in OPTION_VALUES.items():
        for inp in ("hulls/box-barge.toml", "cases/wigley-iii-head-seas.toml"):
            for option, value in options:
                yield Job(
                    "command-line options",
                    [command, f"../{inp}", option, value, "-o", "out.h5"],
                    names=(option, os.path.basename(inp)),
                    output="results/out.h5",
                )
    for argv in (["rao"], ["rao", "--bogus"], ["show"], ["nosuch"], ["rao", "a", "b"]):
        yield Job("command-line options", argv, names=())


# -- results files for `show` --------------------------------------------------------------
def corrupt_results(valid: bytes, rng: random.Random) -> tuple[str, bytes]:
    raw = bytearray(valid)
    pick = rng.randrange(4)
    if pick == 0:
        for _ in range(rng.choice([1, 4, 32, 256])):
            i = rng.randrange(len(raw))
            raw[i] ^= 1 << rng.randrange(8)
        return "bit flips", bytes(raw)
    if pick == 1:
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(0, len(raw), 512)
            raw[i : i + 512] = bytes(min(512, len(raw) - i))
        return "zeroed blocks", bytes(raw)
    if pick == 2:
        return "truncation", bytes(raw[: rng.randrange(len(raw))])
    i = rng.randrange(len(raw))
    raw[i : i + 64] = bytes(rng.randrange(256) for _ in range(64))
    return "random bytes", bytes(raw[: len(valid)])


def foreign_files(folder: Path) -> dict[str, bytes]:
    """HDF5 files seakeep did not write, each a different oddity."""
    import h5py
    import numpy as np

    made: dict[str, bytes] = {}

    def make(name: str, fill: Callable[[h5py.File], None]) -> None:
        path = folder / f"{name}.h5"
        with h5py.File(path, "w") as f:
            fill(f)
        made[name] = path.read_bytes()

    vlen = h5py.vlen_dtype(np.float64)
    make("empty", lambda f: None)
    make("root-dataset", lambda f: f.create_dataset("x", data=np.arange(5.0)))
    make("vlen", lambda f: f.create_group("g").create_dataset("v", (3,), dtype=vlen))
    make(
        "compound",
        lambda f: f.create_group("g").create_dataset(
            "c", data=np.zeros(3, dtype=[("a", "i4"), ("b", "f8"), ("c", "S3")])
        ),
    )
    make(
        "references",
        lambda f: f.create_group("g").create_dataset(
            "r", data=np.array([f.ref], dtype=h5py.ref_dtype)
        ),
    )
    make("null", lambda f: f.create_group("g").create_dataset("n", data=h5py.Empty("f8")))
    make("null-attr", lambda f: f.attrs.__setitem__("a", h5py.Empty("f8")))
    make("scalar", lambda f: f.create_group("g").create_dataset("s", data=3.0))
    make("nested", lambda f: f.create_group("a/b/c/d").create_dataset("x", data=[1.0]))
    make("soft-link", lambda f: f.create_group("g").__setitem__("l", h5py.SoftLink("/nowhere")))
    make(
        "external", lambda f: f.create_group("g").__setitem__("e", h5py.ExternalLink("x.h5", "/y"))
    )
    make("big-attr", lambda f: f.attrs.__setitem__("big", np.zeros(8000)))
    make(
        "bytes-units",
        lambda f: (
            f.create_group("g")
            .create_dataset("x", data=[1.0])
            .attrs.__setitem__("units", np.array([1, 2]))
        ),
    )
    make(
        "enum",
        lambda f: f.create_group("g").create_dataset(
            "e", data=np.zeros(2, "i1"), dtype=h5py.enum_dtype({"A": 0}, basetype="i1")
        ),
    )
    make("bool", lambda f: f.create_group("g").create_dataset("b", data=np.array([True, False])))
    make(
        "strings",
        lambda f: f.create_group("g").create_dataset(
            "s", data=["[bold]x", "\x1b[31m"], dtype=h5py.string_dtype()
        ),
    )
    make(
        "fixed-bytes",
        lambda f: f.create_group("g").create_dataset("s", data=np.array([b"\xff\xfe"], "S2")),
    )
    make("4d", lambda f: f.create_group("g").create_dataset("x", data=np.zeros((2, 3, 4, 5))))
    make(
        "chunked-gzip",
        lambda f: f.create_group("g").create_dataset(
            "x", data=np.zeros(1000), chunks=(10,), compression="gzip"
        ),
    )
    made["not-hdf5"] = b"this is not an HDF5 file\n" * 10
    made["zero-bytes"] = b""
    made["signature-only"] = b"\x89HDF\r\n\x1a\n" + bytes(2000)
    return made


def show_job(kind: str, content: bytes) -> Job:
    return Job(kind, ["show", "bad.h5"], files={"results/bad.h5": content}, names=("bad.h5",))
