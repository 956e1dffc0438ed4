"""The Typer app and what every command shares: consoles, the error guard, options, output.

Tables go to stdout, messages and progress to stderr. Exit codes: 0 ok, 1 computation error,
2 bad input (file, key and line named), 3 a required operability criterion failed.
"""

from __future__ import annotations

import functools
import os
import tempfile
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, ParamSpec, TypeVar

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape

from seakeep import __version__
from seakeep.errors import InputError, SeakeepError

if TYPE_CHECKING:
    from seakeep.model.case import Case

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    help="Seakeeping analysis of ships: hydrostatics, sections, strip theory, "
    "RAOs, spectra and statistics.",
)
# No emoji shortcodes: a file name and line like "case.toml:100:" must print as written.
out = Console(emoji=False)
err = Console(stderr=True, emoji=False)

InputFile = Annotated[Path, typer.Argument(help="hull or case file (TOML)", show_default=False)]
OutputFile = Annotated[
    Path | None,
    typer.Option("--output", "-o", help="results file (HDF5); default: <input name>.h5 here"),
]


DEBUG = {"on": os.environ.get("SEAKEEP_DEBUG", "") not in ("", "0")}

_P = ParamSpec("_P")
_R = TypeVar("_R")


def guarded(fn: Callable[_P, _R]) -> Callable[_P, _R]:
    """Turn every error into one line on stderr and its exit code (a traceback with --debug).

    Bad input (InputError) exits 2; anything else that goes wrong while computing is a
    numerical failure: exit 1, the stage's message and the kind of error, in one line.
    """

    @functools.wraps(fn)
    def wrapper(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        try:
            return fn(*args, **kwargs)
        except SeakeepError as exc:
            if DEBUG["on"]:
                raise
            err.print(f"[bold red]error:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
            raise typer.Exit(exc.exit_code) from None
        except (typer.Exit, typer.Abort, KeyboardInterrupt):
            raise
        except Exception as exc:
            if DEBUG["on"]:
                raise
            text = " ".join(str(exc).split()) or "no message"
            err.print(
                f"[bold red]computation failed:[/] {escape(text)} "
                f"({type(exc).__name__}; run with --debug for the traceback)",
                highlight=False,
                soft_wrap=True,
            )
            raise typer.Exit(1) from None

    return wrapper


def _version(value: bool) -> None:
    if value:
        out.print(f"seakeep {__version__}")
        raise typer.Exit()


@app.callback()
def callback(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="print the version")
    ] = False,
    debug: Annotated[
        bool, typer.Option("--debug", help="show the traceback of a failure (also SEAKEEP_DEBUG=1)")
    ] = False,
) -> None:
    """seakeep command line."""
    if debug:
        DEBUG["on"] = True


def output_path(output: Path | None, inp: Path) -> Path:
    return output if output is not None else Path(inp.stem + ".h5")


def prepare_output(output: Path | None, inp: Path, case: Case) -> Path:
    """The results path, checked before anything is computed (an unusable one is bad input).

    The folder must exist and take a new file (a probe file is made and removed); the path must
    not be a folder, a device or FIFO, nor any input file of the case.
    """
    path = output_path(output, inp)
    key = "--output"
    if not str(output if output is not None else path).strip():
        raise InputError("the results path is empty", key=key)
    if path.is_dir() or str(output).endswith(("/", os.sep)):
        raise InputError(
            f"'{path}' is a folder: give a file name (e.g. {path / 'out.h5'})", key=key
        )
    parent = path.parent
    if not parent.exists():
        raise InputError(f"the folder '{parent}' does not exist", key=key)
    if not parent.is_dir():
        raise InputError(f"'{parent}' is not a folder", key=key)
    if path.exists() and not path.is_file():
        raise InputError(f"'{path}' exists and is not a regular file", key=key)
    resolved = path.resolve()
    for src in case.sources:
        if src.path.resolve() == resolved:
            raise InputError(
                f"'{path}' is an input file of the case ({src.path.name}): "
                "choose another results file",
                key=key,
            )
    try:
        with tempfile.NamedTemporaryFile(dir=parent, prefix=f".{path.name}.", suffix=".probe"):
            pass
    except OSError as exc:
        raise InputError(f"cannot write in '{parent}' ({exc.strerror or exc})", key=key) from None
    return path


def parse_range(text: str, option: str) -> np.ndarray:
    """``2:10:0.5`` -> 2, 2.5, ... 10 (stop included); or a comma list ``2,3,5``."""
    try:
        if ":" in text:
            start, stop, step = (float(p) for p in text.split(":"))
            if not np.isfinite([start, stop, step]).all() or step <= 0 or stop < start:
                raise ValueError
            return start + step * np.arange(int(np.floor((stop - start) / step + 1e-9)) + 1)
        values = np.array([float(p) for p in text.split(",")])
        if not np.isfinite(values).all():
            raise ValueError
        return values
    except ValueError:
        raise InputError(
            f"expected finite numbers: start:stop:step with step > 0 or a comma "
            f"list, found '{text}'",
            key=option,
        ) from None


def write_output(path: Path, case: Case, runs: Sequence[Sequence[object]]) -> None:
    """One results file from the runs of each loading condition (``runs[i]``: condition i).

    Every run's records become groups (seakeep.io.results); with several conditions each
    group is stacked over a leading ``condition`` axis. ``path`` comes from prepare_output.
    """
    from seakeep.io.hdf5 import write_results
    from seakeep.io.results import run_groups, stack_conditions

    per = [[g for run in runs_i for g in run_groups(run)] for runs_i in runs]
    names_of_groups = [g.name for g in per[0]]
    if len(set(names_of_groups)) != len(names_of_groups):
        raise RuntimeError(f"a results group twice in {names_of_groups}")
    names = [c.name for c in case.conditions][: len(per)]
    groups = [stack_conditions([p[k] for p in per], names) for k in range(len(per[0]))]
    env = case.environment
    written = write_results(
        path,
        groups,
        sources=case.sources,
        attrs={"rho": env.rho, "g": env.g, "water_depth": env.water_depth},
    )
    err.print(f"wrote {escape(str(written))}", highlight=False)


def per_condition(
    case: Case, solve: Callable[[Case], _R], check: Callable[[Case], object] | None = None
) -> list[_R]:
    """``solve`` (which prints its tables) on each loading condition of the case, in turn,
    with a heading line when there are several; ``check`` first runs on every condition, so
    bad input fails before anything is solved."""
    one = [case.for_condition(i) for i in range(len(case.conditions))]
    if check is not None:
        for c in one:
            check(c)
    results = []
    for c in one:
        if len(one) > 1:
            out.print(f"[bold]Loading condition {escape(c.condition.name)}[/]", highlight=False)
        results.append(solve(c))
    return results


def print_warnings(warnings: Iterable[str]) -> None:
    """WARNING lines on stderr."""
    for text in warnings:
        err.print(f"[bold yellow]WARNING:[/] {escape(text)}", highlight=False, soft_wrap=True)


def print_notes(notes: Iterable[object]) -> None:
    for note in notes:
        err.print(f"[yellow]note:[/] {escape(str(note))}", highlight=False, soft_wrap=True)


class progress_bar:
    """A transient progress bar on stderr (only on a terminal; SEAKEEP_PROGRESS=0 turns it off)."""

    def __init__(self, what: str) -> None:
        import os

        from rich.progress import Progress

        show = err.is_terminal and os.environ.get("SEAKEEP_PROGRESS", "1") != "0"
        self._bar = Progress(console=err, transient=True, disable=not show)
        self._what = what

    def __enter__(self) -> Callable[[], None]:
        self._bar.start()
        task = self._bar.add_task(self._what, total=None)
        return lambda: self._bar.advance(task)

    def __exit__(self, *exc: object) -> None:
        self._bar.stop()


def print_input_warnings(case: Case) -> None:
    """The warnings of reading the input (unusual values, each naming file, line and key),
    printed once, right after loading, before anything is computed."""
    print_warnings(case.warnings)
