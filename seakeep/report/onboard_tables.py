"""Rich tables of the on-board results: wetness, comfort, operability (no physics here).

Stations are printed as x from the AP (the case-file convention); angles in degrees.
"""

from __future__ import annotations

import numpy as np
from rich.table import Table

_NONE = "-"


def _table(title: str, columns: tuple[str, ...], left: int = 0) -> Table:
    # The consoles take no markup (seakeep.cli.app): "[m/s]" or a user's "[bow]" print as such.
    table = Table(title=title, title_justify="left")
    for i, col in enumerate(columns):
        table.add_column(col, justify="left" if i < left else "right")
    return table


def _num(v: float) -> str:
    """3 significant digits; tiny non-negative values (probabilities) as <1e-6."""
    if 0.0 < v < 1e-6:
        return "<1e-6"
    return f"{v:.3g}"


def _span(aft: float, fwd: float, lpp: float) -> str:
    if not np.isfinite(aft):
        return _NONE
    return f"{aft + lpp / 2:.4g} ... {fwd + lpp / 2:.4g}"


def _case_label(strip, froude, iu: int, ih: int) -> str:
    return (
        f"U = {strip.speed[iu]:.4g} m/s (Fn {froude[iu]:.3f}), heading "
        f"{np.degrees(strip.heading[ih]):.0f}°"
    )


def wetness_regular_tables(reg, strip, froude: np.ndarray, lpp: float) -> list[Table]:
    """Per speed and heading: z_max peak and where deck wetness / keel emergence occur."""
    tables = []
    x_ap = reg.levels.x + lpp / 2
    for iu in range(strip.speed.size):
        for ih in range(strip.heading.size):
            table = _table(
                f"Wetness zones, wave amplitude {reg.wave_amplitude:g} m: "
                f"{_case_label(strip, froude, iu, ih)}",
                (
                    "ω [rad/s]",
                    "ωe [rad/s]",
                    "λ/Lpp",
                    "max z_max [m]",
                    "at x from AP [m]",
                    "deck wetness, x from AP [m]",
                    "keel emergence, x from AP [m]",
                ),
            )
            for iw, w in enumerate(strip.omega):
                lam = 2 * np.pi * strip.g / w**2 / lpp
                head = (f"{w:.4g}", f"{strip.encounter_omega[iu, ih, iw]:.4g}", f"{lam:.3g}")
                if not reg.valid[iu, ih, iw]:
                    table.add_row(*head, "not computed (|ωe| too small)", "", "", "", style="dim")
                    continue
                zm = reg.z_max[iu, ih, iw]
                i = int(np.argmax(zm))
                table.add_row(
                    *head,
                    f"{zm[i]:.3g}",
                    f"{x_ap[i]:.4g}",
                    _span(reg.deck_wet_aft_x[iu, ih, iw], reg.deck_wet_fwd_x[iu, ih, iw], lpp),
                    _span(reg.emergence_aft_x[iu, ih, iw], reg.emergence_fwd_x[iu, ih, iw], lpp),
                )
            tables.append(table)
    return tables


def _worst(values: np.ndarray, x_ap: np.ndarray) -> tuple[str, str]:
    if np.all(np.isnan(values)):
        return _NONE, _NONE
    i = int(np.nanargmax(values))
    return _num(values[i]), f"{x_ap[i]:.4g}"


def wetness_irregular_table(irr, sea, strip, lpp: float) -> Table:
    """Per sea state, speed and heading: the worst station for each event."""
    x_ap = irr.levels.x + lpp / 2
    table = _table(
        f"Deck wetness and slamming in irregular waves ({sea.origin}): worst "
        f"station (x from AP) per cycle and per hour; Ochi threshold velocity "
        f"{irr.threshold_velocity:.3g} m/s",
        (
            "sea state",
            "U [m/s]",
            "μ [deg]",
            "P wet",
            "x [m]",
            "wet/h",
            "P emerge",
            "P slam",
            "x [m]",
            "slam/h",
        ),
        left=1,
    )
    for s, name in enumerate(sea.names):
        for iu, u in enumerate(strip.speed):
            for ih, mu in enumerate(strip.heading):
                pd, xd = _worst(irr.deck_wetness_probability[s, iu, ih], x_ap)
                ps, xs = _worst(irr.slamming_probability[s, iu, ih], x_ap)
                table.add_row(
                    name,
                    f"{u:.4g}",
                    f"{np.degrees(mu):.0f}",
                    pd,
                    xd,
                    _num(np.nanmax(irr.deck_wetness_per_hour[s, iu, ih])),
                    _num(np.nanmax(irr.keel_emergence_probability[s, iu, ih])),
                    ps,
                    xs,
                    _num(np.nanmax(irr.slamming_per_hour[s, iu, ih])),
                )
    return table


def criteria_text_table(lines: tuple[str, ...], title: str = "Criteria") -> Table:
    table = _table(title, ("criterion and source",), left=1)
    for line in lines:
        table.add_row(line)
    return table


def comfort_regular_tables(reg, responses, strip, froude: np.ndarray) -> list[Table]:
    """Per speed and heading and point: peak accelerations and MSI in regular waves."""
    tables = []
    hours = reg.exposure_time / 3600
    for iu in range(strip.speed.size):
        for ih in range(strip.heading.size):
            table = _table(
                f"Accelerations and MSI ({hours:g} h) in regular waves of amplitude "
                f"{reg.wave_amplitude:g} m: {_case_label(strip, froude, iu, ih)}",
                (
                    "point",
                    "max |a_z| [m/s²]",
                    "at ω [rad/s]",
                    "max |a_y| [m/s²]",
                    "at ω [rad/s]",
                    "max MSI [%]",
                    "at ω [rad/s]",
                ),
                left=1,
            )
            valid = strip.valid[iu, ih]
            if not np.any(valid):
                continue
            for ip, name in enumerate(responses.names):
                cells = []
                for values in (
                    reg.acceleration_amplitude[iu, ih, :, ip, 2],
                    reg.acceleration_amplitude[iu, ih, :, ip, 1],
                    reg.msi[iu, ih, :, ip],
                ):
                    v = np.where(valid, values, -np.inf)
                    i = int(np.argmax(v))
                    cells += [_num(v[i]), f"{strip.omega[i]:.4g}"]
                table.add_row(name, *cells)
            tables.append(table)
    return tables


def comfort_irregular_table(irr, responses, sea, strip, g: float) -> Table:
    """RMS and significant (2 sqrt m0) accelerations and MSI per sea state and point."""
    hours = irr.exposure_time / 3600
    table = _table(
        f"Accelerations at points and MSI ({hours:g} h exposure) in irregular waves ({sea.origin})",
        (
            "sea state",
            "U [m/s]",
            "heading [deg]",
            "point",
            "a_z rms [m/s²]",
            "a_z sig [g]",
            "a_y rms [m/s²]",
            "a_y sig [g]",
            "MSI [%]",
        ),
        left=1,
    )
    for s, name in enumerate(sea.names):
        for iu, u in enumerate(strip.speed):
            for ih, mu in enumerate(strip.heading):
                for ip, point in enumerate(responses.names):
                    rms = irr.acceleration.std[s, iu, ih, ip]
                    sig = irr.acceleration.significant[s, iu, ih, ip]
                    table.add_row(
                        name,
                        f"{u:.4g}",
                        f"{np.degrees(mu):.0f}",
                        point,
                        *(
                            _num(v)
                            for v in (
                                rms[2],
                                sig[2] / g,
                                rms[1],
                                sig[1] / g,
                                irr.msi[s, iu, ih, ip],
                            )
                        ),
                    )
    return table


def us_navy_table(navy, sea, strip, g: float) -> Table:
    """The US Navy limits of seed ch. 5 as significant amplitudes (worst point): the values and
    verdicts of the comfort stage's check (roll, pitch, vertical, transverse)."""
    roll, pitch, vert, lat = navy.criteria
    table = _table(
        "US Navy limits (seed ch. 5; significant single amplitudes, worst point): "
        f"roll {np.degrees(roll.limit):g}°, pitch {np.degrees(pitch.limit):g}°, "
        f"vertical {vert.limit / g:g} g, transverse {lat.limit / g:g} g",
        (
            "sea state",
            "U [m/s]",
            "heading [deg]",
            "roll [deg]",
            "pitch [deg]",
            "a_z [g]",
            "a_y [g]",
            "verdict",
        ),
        left=1,
    )
    passes = navy.result.sea_state_passes  # (nu, nh, ns)
    for s, name in enumerate(sea.names):
        for iu, u in enumerate(strip.speed):
            for ih, mu in enumerate(strip.heading):
                r, p, az, ay = navy.values[iu, ih, s]
                ok = bool(passes[iu, ih, s])
                table.add_row(
                    name,
                    f"{u:.4g}",
                    f"{np.degrees(mu):.0f}",
                    *(_num(v) for v in (np.degrees(r), np.degrees(p), az / g, ay / g)),
                    "pass" if ok else "FAIL",
                    style=None if ok else "bold red",
                )
    return table


def _display(value: float, units: str) -> tuple[float, str]:
    """SI -> printed units: angles in degrees."""
    if units == "rad":
        return float(np.degrees(value)), "deg"
    return float(value), units


def criteria_table(criteria) -> Table:
    """Name, quantity, statistic, point, limit, required; sources numbered in the caption."""
    sources = list(dict.fromkeys(c.source for c in criteria))
    table = _table(
        "Criteria",
        ("name", "quantity", "statistic", "point", "limit", "units", "required", "source"),
        left=4,
    )
    for c in criteria:
        limit, units = _display(c.limit, c.units)
        table.add_row(
            c.name,
            c.quantity,
            c.statistic,
            c.point or "",
            f"{limit:.4g}",
            units,
            "yes" if c.required else "no",
            f"[{sources.index(c.source) + 1}]",
        )
    table.caption = "  ".join(f"[{i + 1}] {s}" for i, s in enumerate(sources))
    table.caption_justify = "left"
    return table


def operability_tables(values, op, criteria, sea, strip, froude) -> list[Table]:
    """Summary per speed and heading, then pass/fail of every sea state and criterion."""
    summary = _table(
        f"Operability over the {sea.origin} ({len(sea.names)} sea states, probability-weighted)",
        (
            "U [m/s]",
            "Fn",
            "heading [deg]",
            "operability [%]",
            "limiting criterion",
            "its pass rate [%]",
        ),
    )
    tables = [summary]
    for iu, u in enumerate(strip.speed):
        for ih, mu in enumerate(strip.heading):
            pct = op.criterion_percent[iu, ih]
            j = int(np.argmin(pct))
            failed = op.required_failed[iu, ih].any()
            summary.add_row(
                f"{u:.4g}",
                f"{froude[iu]:.3f}",
                f"{np.degrees(mu):.0f}",
                f"{op.operability_percent[iu, ih]:.1f}",
                criteria[j].name if pct[j] < 100.0 else _NONE,
                f"{pct[j]:.1f}",
                style="bold red" if failed else None,
            )
            tables.append(
                _pass_fail(
                    values[iu, ih],
                    op.passes[iu, ih],
                    pct,
                    criteria,
                    sea,
                    _case_label(strip, froude, iu, ih),
                )
            )
    return tables


def _pass_fail(values, passes, percent, criteria, sea, label: str) -> Table:
    heads = (f"{c.name} [{_display(c.limit, c.units)[1]}]" for c in criteria)
    table = _table(
        f"Pass/fail per sea state (✗: fails): {label}", ("sea state", "probability", *heads), left=1
    )
    for s, name in enumerate(sea.names):
        cells = []
        for j, c in enumerate(criteria):
            v, _ = _display(values[s, j], c.units)
            cells.append(_num(v) + ("" if passes[s, j] else " ✗"))
        table.add_row(
            name, f"{sea.probability[s]:.3g}", *cells, style=None if passes[s].all() else "red"
        )
    table.add_row(
        "passing [%]", "", *(f"{p:.1f}" for p in percent), style="bold", end_section=False
    )
    return table
