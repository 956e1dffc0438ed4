"""`seakeep wetness`, `seakeep comfort`, `seakeep check`: consequences of the motions on board.

Each command loads the case, checks the stage's inputs before solving (bad input: exit 2), runs
the RAO stage and the stage of :mod:`seakeep.stages.onboard`, prints tables and writes its
group with ``/strip`` and ``/rao``. ``check`` exits with 3 when a required criterion fails.
The ``print_*`` functions are shared with `seakeep run`.
"""

# No `from __future__ import annotations`: Typer reads the command annotations at run time.
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from seakeep.cli.app import OutputFile, app, guarded, print_input_warnings

if TYPE_CHECKING:
    from seakeep.model.case import Case
    from seakeep.stages.onboard import CheckRun, ComfortRun, WetnessRun
    from seakeep.stages.ship import RaoRun

CaseFile = Annotated[Path, typer.Argument(help="case file (TOML)", show_default=False)]
EXIT_CRITERION_FAILED = 3


@app.command()
@guarded
def wetness(file: CaseFile, output: OutputFile = None) -> None:
    """Deck wetness and slamming: zones in regular waves, probabilities in sea states."""
    _command(file, output, "wetness")


@app.command()
@guarded
def comfort(file: CaseFile, output: OutputFile = None) -> None:
    """Accelerations at points, motion sickness incidence and the US Navy limits."""
    _command(file, output, "comfort")


@app.command()
@guarded
def check(file: CaseFile, output: OutputFile = None) -> None:
    """Operability over the sea states; exit code 3 when a required criterion fails."""
    _command(file, output, "check")


def _stage(name: str):
    """(input check, run, print) of an on-board stage."""
    from seakeep.stages import onboard as p

    return {
        "wetness": (p.check_wetness_inputs, p.run_wetness, print_wetness),
        "comfort": (p.check_comfort_inputs, p.run_comfort, print_comfort),
        "check": (p.check_check_inputs, p.run_check, print_check),
    }[name]


def _command(file: Path, output, name: str) -> None:
    from seakeep.cli.app import (
        per_condition,
        prepare_output,
        print_notes,
        progress_bar,
        within_budget,
        write_output,
    )
    from seakeep.model.case import load_case
    from seakeep.stages.budget import rao_cost
    from seakeep.stages.ship import run_rao

    check_inputs, run_stage, show = _stage(name)
    case = load_case(file)
    print_input_warnings(case)
    target = prepare_output(output, file, case)
    within_budget(case, rao_cost(case))

    def solve(one: "Case") -> list:
        with progress_bar("strip theory") as tick:
            rao = run_rao(one, progress=tick)
        run = run_stage(one, rao)
        show(run, rao)
        print_notes(tuple(rao.notes) + tuple(run.notes))
        return [rao, run]

    runs = per_condition(case, solve, check_inputs)
    write_output(target, case, runs)
    if name == "check":
        exit_if_required_failed([run for _, run in runs])


def print_wetness(run: "WetnessRun", rao: "RaoRun") -> None:
    """Zones per speed and heading, probabilities per sea state, the criteria used."""
    from seakeep import wetness
    from seakeep.cli.app import out
    from seakeep.report import onboard_tables as tables

    strip, lpp = rao.result.strip, rao.lpp
    for table in tables.wetness_regular_tables(run.regular, strip, rao.settings.froude, lpp):
        out.print(table)
    if run.irregular is not None:
        out.print(tables.wetness_irregular_table(run.irregular, run.sea, strip, lpp))
    out.print(tables.criteria_text_table(wetness.CRITERIA))


def print_comfort(run: "ComfortRun", rao: "RaoRun") -> None:
    """Accelerations and MSI in regular waves; RMS values, MSI and US Navy limits in seas."""
    from seakeep.cli.app import out
    from seakeep.report import onboard_tables as tables

    strip = rao.result.strip
    for table in tables.comfort_regular_tables(
        run.regular, run.responses, strip, rao.settings.froude
    ):
        out.print(table)
    if run.irregular is not None:
        out.print(
            tables.comfort_irregular_table(run.irregular, run.responses, run.sea, strip, run.g)
        )
        out.print(tables.us_navy_table(run.us_navy, run.sea, strip, run.g))


def print_check(run: "CheckRun", rao: "RaoRun") -> None:
    """The criteria, the operability summary and pass/fail per sea state."""
    from seakeep.cli.app import out
    from seakeep.report import onboard_tables as tables

    out.print(tables.criteria_table(run.criteria))
    for table in tables.operability_tables(
        run.values, run.operability, run.criteria, run.sea, rao.result.strip, rao.settings.froude
    ):
        out.print(table)


def exit_if_required_failed(runs: "list[CheckRun]") -> None:
    """Name the failed required criteria on stderr and exit 3 (after the file is written)."""
    failed = [n for run in runs for n in run.required_failures]
    if not failed:
        return
    from seakeep.cli.app import say

    say("required criteria failed:", ", ".join(dict.fromkeys(failed)), "bold red")
    raise typer.Exit(EXIT_CRITERION_FAILED)
