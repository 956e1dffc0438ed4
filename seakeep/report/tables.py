"""Rich tables of stage results (no physics here)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Protocol

import numpy as np
from rich import box
from rich.table import Table

from seakeep.hydrostatics import QUANTITIES, Hydrostatics
from seakeep.report.text import literal

if TYPE_CHECKING:
    from seakeep.model.hull import Section
    from seakeep.motions.rao import RaoResult
    from seakeep.sections import SectionResult


# What the tables read of results from their own floor (io, stages), which report may not import.
class StoredVariableLike(Protocol):
    """A variable read back from a results file (seakeep.io.hdf5.StoredVariable)."""

    @property
    def dims(self) -> tuple[str, ...]: ...
    @property
    def data(self) -> np.ndarray: ...
    @property
    def units(self) -> object: ...


class SectionsRunLike(Protocol):
    """The sections stage's run (seakeep.stages.ship.SectionsRun)."""

    @property
    def title(self) -> str: ...
    @property
    def x(self) -> np.ndarray: ...
    @property
    def sections(self) -> Sequence[Section]: ...
    @property
    def result(self) -> SectionResult: ...
    @property
    def rho(self) -> float: ...
    @property
    def g(self) -> float: ...


_HYDRO_FORMAT = {"volume": "{:.6g}", "displacement": "{:.6g}", "tpc": "{:.4g}", "mct": "{:.4g}"}


def _fmt(name: str, value: float) -> str:
    value = float(value)
    if abs(value) < 1e-9 * max(1.0, abs(value)) or abs(value) < 1e-10:
        value = 0.0  # round-off, e.g. LCB of a symmetric hull
    return _HYDRO_FORMAT.get(name, "{:.5g}").format(value)


def hydrostatics_tables(h: Hydrostatics, title: str, per_table: int = 6) -> list[Table]:
    """Quantities as rows, one column per draught; wide ranges split into several tables."""
    values = {k: np.atleast_1d(v) for k, v in h.as_dict().items()}
    n = values["draught"].size
    tables = []
    for start in range(0, n, per_table):
        cols = range(start, min(start + per_table, n))
        part = f" ({start + 1}-{cols[-1] + 1} of {n} draughts)" if n > per_table else ""
        table = Table(title=title + part, title_justify="left")
        table.add_column("quantity")
        table.add_column("units")
        for i in cols:
            table.add_column(
                "value" if n == 1 else f"T = {values['draught'][i]:g}", justify="right"
            )
        if n == 1:
            table.add_column("meaning", style="dim")
        for name, (units, long_name) in QUANTITIES.items():
            if name == "draught" and n > 1:
                continue
            cells = [_fmt(name, values[name][i]) for i in cols]
            style = "bold red" if name == "gmt" and np.any(values[name][list(cols)] < 0) else None
            table.add_row(name, units, *cells, *([long_name] if n == 1 else []), style=style)
        tables.append(table)
    return tables


def variables_table(group: str, variables: Mapping[str, StoredVariableLike]) -> Table:
    """What a results group holds: name, dims, shape, units and a value summary."""
    table = Table(title=printable(f"/{group}"), title_justify="left")
    for col in ("name", "dims", "shape", "units", "values"):
        table.add_column(col, justify="right" if col == "values" else "left")
    for name, var in variables.items():
        table.add_row(
            printable(name),
            printable(", ".join(d for d in var.dims if d)),
            "x".join(map(str, var.data.shape)) or "scalar",
            printable(var.units),
            printable(_summary(var.data)),
        )
    return table


def printable(value: object) -> str:
    """Text from a file as it is written (the consoles take no markup), control and invisible
    characters (a terminal escape sequence in a damaged name) shown as escapes."""
    return literal(str(value))


def _summary(data: np.ndarray) -> str:
    data = np.asarray(data)
    if data.dtype.kind in "USO":
        items = [str(v) for v in data.ravel()[:6]]
        return " ".join(items) + (" ..." if data.size > 6 else "")
    if data.size == 0:
        return "(none)"
    if data.size == 1:
        v = data.ravel()[0]
        return f"{v:.6g}" if np.isrealobj(data) else f"{v:.4g}"
    values = np.abs(data) if np.iscomplexobj(data) else data
    known = values[~np.isnan(values)] if values.dtype.kind == "f" else values
    if known.size == 0:
        return "nan"  # (nanmin would warn on stderr)
    low, high = np.min(known), np.max(known)
    if np.iscomplexobj(data):
        return f"|.| {low:.4g} ... {high:.4g}"
    return f"{low:.5g} ... {high:.5g}"


def sections_table(run: SectionsRunLike, omega_index: int | None = None) -> list[Table]:
    """Per frequency, per station: Ca = μ/(ρA), Cb = λ/(ρAω) for sway and heave, and roll
    about the roll centre as μ44/(ρAB²), λ44/(ρAB²ω)."""
    res = run.result
    area = np.array([s.area for s in run.sections])
    beam = np.array([s.beam for s in run.sections])
    tables = []
    for iw, w in enumerate(res.omega):
        if omega_index is not None and iw != omega_index:
            continue
        xi_ref = w**2 * np.max(beam) / 2 / run.g
        table = Table(
            title=f"{run.title}: ω = {w:.4g} rad/s, ξ = ω²(B/2)/g = {xi_ref:.3g} at "
            "the widest section",
            title_justify="left",
            box=box.SIMPLE_HEAD,
            padding=(0, 1),
        )
        for col in ("x [m]", "ξ", "Ca22", "Cb22", "Ca33", "Cb33", "Ca44", "Cb44", "Ā33"):
            table.add_column(col, justify="right")
        for i in range(len(run.sections)):
            ra = run.rho * area[i]
            mu, lam = res.added_mass[i, iw], res.damping[i, iw]
            if ra > 0:
                rb = ra * beam[i] ** 2
                nd = [
                    mu[0, 0] / ra,
                    lam[0, 0] / (ra * w),
                    mu[1, 1] / ra,
                    lam[1, 1] / (ra * w),
                    mu[2, 2] / rb,
                    lam[2, 2] / (rb * w),
                ]
            else:
                nd = [0.0] * 6
            abar = abs(res.wave_amplitude[i, iw, 1, 0])
            table.add_row(
                f"{run.x[i]:.4g}",
                f"{w**2 * beam[i] / 2 / run.g:.3g}",
                *(f"{v:.4f}" for v in nd),
                f"{abar:.3g}",
            )
        tables.append(table)
    return tables


_DOF_UNITS = ("m/m", "m/m", "m/m", "deg/m", "deg/m", "deg/m")


def rao_peaks_table(result: RaoResult, froude: np.ndarray, lpp: float, iu: int, ih: int) -> Table:
    """Peak of each RAO over the computed wave frequencies, with its frequency and period."""
    from seakeep.conventions import DOF_NAMES

    strip = result.strip
    omega = strip.omega
    heading = np.degrees(strip.heading[ih])
    table = Table(
        title=f"RAO peaks: U = {strip.speed[iu]:.4g} m/s (Fn {froude[iu]:.3f}), "
        f"heading {heading:.0f}°; ω, ωe in rad/s, T in s; rotations peak on "
        "η/(kζa)",
        title_justify="left",
    )
    for col in ("dof", "peak", "units", "/(kζa)", "ω", "ωe", "T", "λ/Lpp", "phase°"):
        table.add_column(col, justify="left" if col in ("dof", "units") else "right")
    rao = result.rao[iu, ih]
    valid = strip.valid[iu, ih]
    k = omega**2 / strip.g
    for j, name in enumerate(DOF_NAMES):
        rot = j >= 3
        amp = np.where(valid, np.abs(rao[:, j]), -np.inf)
        if not np.any(valid) or np.max(amp) <= 1e-12:
            table.add_row(name, "0", _DOF_UNITS[j], "", "", "", "", "", "", style="dim")
            continue
        # rotations peak on the non-dimensional curve η/(kζa), the one naval architects read
        i = int(np.argmax(amp / k if rot else amp))
        peak = np.degrees(amp[i]) if rot else amp[i]
        nd = f"{amp[i] / k[i]:.4g}" if rot else ""
        table.add_row(
            name,
            f"{peak:.4g}",
            _DOF_UNITS[j],
            nd,
            f"{omega[i]:.4g}",
            f"{strip.encounter_omega[iu, ih, i]:.4g}",
            f"{2 * np.pi / omega[i]:.4g}",
            f"{2 * np.pi / k[i] / lpp:.3g}",
            f"{np.degrees(np.angle(rao[i, j])):.1f}",
        )
    return table


def natural_periods_table(result: RaoResult) -> Table:
    table = Table(
        title="Natural periods (zero speed, frequency-dependent added mass; roll "
        "damping incl. the additional)",
        title_justify="left",
    )
    for col in ("mode", "ω_n [rad/s]", "T_n [s]", "added mass", "damping ratio ζ", "ν [1/s]"):
        table.add_column(col, justify="left" if col == "mode" else "right")
    dof = {"heave": 2, "roll": 3, "pitch": 4}
    for name, mode in result.natural.items():
        if mode is None:
            stiff = result.strip.hydrostatic_stiffness[dof[name], dof[name]]
            why = "no restoring (C <= 0)" if stiff <= 0 else "outside the computed ω range"
            table.add_row(name, "-", "-", why, "-", "-", style="dim")
            continue
        table.add_row(
            name,
            f"{mode.omega_n:.4g}",
            f"{mode.period:.4g}",
            f"{mode.added_mass:.4g}",
            f"{mode.damping_ratio:.4g}",
            f"{mode.nu:.4g}",
        )
    return table
