"""Rich tables of wave spectra and irregular-sea statistics (no physics here).

Rotations are shown in degrees (deg, deg/s, deg/s^2); files keep SI.
"""

from __future__ import annotations

import numpy as np
from rich.table import Table

from seakeep.conventions import DOF_NAMES

NEGLIGIBLE = 1e-9  # SI amplitudes below this print as 0 (round-off of zero responses)
_DISPLAY = {
    "m": "m",
    "m/s": "m/s",
    "m/s^2": "m/s²",
    "rad": "deg",
    "rad/s": "deg/s",
    "rad/s^2": "deg/s²",
}


def _value(v: float, unit: str) -> str:
    if not np.isfinite(v):
        return "-"
    if abs(v) < NEGLIGIBLE:
        return "0"
    return f"{np.degrees(v) if unit.startswith('rad') else v:.4g}"


def _sea_label(sea) -> str:
    kind = {
        "pierson_moskowitz": "PM",
        "pierson_moskowitz_wind": "PM (wind)",
        "bretschneider": "ITTC",
        "jonswap": "JONSWAP",
        "tabulated": "tabulated",
    }[sea.kind]
    spreading = getattr(sea, "spreading", None)
    if spreading is None:
        return kind + ", long-crested"
    s = getattr(sea, "spreading_exponent", None)
    return f"{kind}, {spreading}" + (f" s={s:g}" if s is not None else "")


def wave_spectra_table(waves, sea_states, title: str) -> list[Table]:
    """Per sea state: what the numerical spectrum gives back: Hs, Tp, Tz, T1 and the peak, then
    the moments (two tables, to stay readable at 80 columns)."""
    grid = f"{waves.omega.size} frequencies {waves.omega[0]:.3g} ... {waves.omega[-1]:.3g} rad/s"
    first = Table(title=f"Wave spectra: {title} (on {grid})", title_justify="left")
    for col in (
        "sea state",
        "spectrum",
        "Hs [m]",
        "Tp [s]",
        "Tz [s]",
        "T1 [s]",
        "ωp [rad/s]",
        "variance error",
    ):
        left = col in ("sea state", "spectrum")
        first.add_column(col, justify="left" if left else "right")
    second = Table(title="Spectral moments (m_n = ∫ ωⁿ S dω on the grid)", title_justify="left")
    for col in (
        "sea state",
        "m0 [m²]",
        "m1 [m²/s]",
        "m2 [m²/s²]",
        "m4 [m²/s⁴]",
        "S(ωp) [m² s]",
        "bandwidth",
    ):
        second.add_column(col, justify="left" if col == "sea state" else "right")
    m = waves.moments
    for i, sea in enumerate(sea_states):
        err = waves.variance_error[i]
        first.add_row(
            sea.name,
            _sea_label(sea),
            f"{waves.hs[i]:.4g}",
            f"{waves.tp[i]:.4g}",
            f"{waves.tz[i]:.4g}",
            f"{waves.t1[i]:.4g}",
            f"{waves.peak_omega[i]:.4g}",
            f"{100 * err:+.2f} %",
            style="yellow" if abs(err) > 0.01 else None,
        )
        second.add_row(
            sea.name,
            *(f"{m[n][i]:.4g}" for n in (0, 1, 2, 4)),
            f"{waves.peak_density[i]:.4g}",
            f"{waves.bandwidth[i]:.3f}",
        )
    return [first, second]


def _rows(channels) -> list[tuple[str, str, int, int | None, int | None]]:
    """(row name, display unit, displacement, velocity, acceleration response indices)."""
    idx = {label: i for i, label in enumerate(channels.labels)}
    rows: list[tuple[str, str, int, int | None, int | None]] = []
    for dof in DOF_NAMES:
        i = idx[dof]
        rows.append((dof, channels.units[i], i, idx[f"{dof}_velocity"], idx[f"{dof}_acceleration"]))
    for name in dict.fromkeys(p for p in channels.point if p):
        for axis in "xyz":
            rows.append(
                (
                    f"{name} {axis}",
                    "m",
                    idx[f"{name}.displacement_{axis}"],
                    idx[f"{name}.velocity_{axis}"],
                    idx[f"{name}.acceleration_{axis}"],
                )
            )
        rows.append((f"{name} relative motion", "m", idx[f"{name}.relative_motion"], None, None))
    return rows


def _unit(si: str, suffix: str = "") -> str:
    return _DISPLAY[si + suffix] if si + suffix in _DISPLAY else si + suffix


def response_table(result, i: int, iu: int, ih: int, froude: np.ndarray) -> Table:
    """Significant and most probable amplitudes of every motion at one sea state, speed and
    heading (with the velocity and acceleration significant amplitudes)."""
    sea = result.sea_states[i]
    st = result.statistics
    table = Table(
        title=f"Sea state '{sea.name}' ({_sea_label(sea)}): U = "
        f"{result.speed[iu]:.4g} m/s (Fn {froude[iu]:.3f}), heading "
        f"{np.degrees(result.heading[ih]):.0f}°",
        title_justify="left",
    )
    for col in (
        "response",
        "units",
        "significant",
        "most probable",
        "Tz [s]",
        "sig. velocity",
        "sig. acceleration",
    ):
        table.add_column(col, justify="left" if col in ("response", "units") else "right")
    sig, mp, tz = st.significant[i, iu, ih], st.most_probable[i, iu, ih], st.tz[i, iu, ih]
    for name, unit, d, vel, acc in _rows(result.channels):
        quiet = abs(sig[d]) < NEGLIGIBLE
        cells = [_value(sig[d], unit), _value(mp[d], unit), "-" if quiet else f"{tz[d]:.4g}"]
        for k, suffix in ((vel, "/s"), (acc, "/s^2")):
            cells.append("" if k is None else f"{_value(sig[k], unit)} {_unit(unit, suffix)}")
        table.add_row(name, _unit(unit), *cells, style="dim" if quiet else None)
    return table


def exceedance_table(result, stats, lead: tuple, title: str) -> Table:
    """P(amplitude > threshold) and counts in the duration for every threshold of the case."""
    p = result.exceedance_probability(stats)[lead]
    n = result.number_exceeding(stats)[lead]
    total = stats.number_of_oscillations(result.duration)[lead]
    hours = result.duration / 3600.0
    table = Table(title=f"Thresholds: {title}", title_justify="left")
    for col in (
        "response",
        "threshold",
        "P(a > threshold)",
        f"oscillations in {hours:g} h",
        "above threshold",
    ):
        table.add_column(col, justify="left" if col == "response" else "right")
    th = result.thresholds
    for k, (label, value) in enumerate(zip(th.labels, th.values, strict=True)):
        unit = result.channels.units[th.index[k]]
        nt = total[th.index[k]]
        table.add_row(
            label,
            f"{_value(value, unit)} {_unit(unit)}",
            f"{p[k]:.4g}",
            f"{nt:.4g}" if np.isfinite(nt) else "-",
            f"{n[k]:.4g}" if np.isfinite(n[k]) else "-",
        )
    return table


def scatter_summary_table(result, iu: int, ih: int, froude: np.ndarray) -> Table:
    """Over the scatter cells: the largest significant amplitude (and its cell) and the
    probability-weighted mean significant amplitude of every motion."""
    sc = result.scatter
    sig = sc.statistics.significant[:, :, iu, ih]  # (n_hs, n_tp, nr)
    p = sc.scatter.probability
    table = Table(
        title=f"Scatter diagram ({p.size} cells): U = {result.speed[iu]:.4g} m/s "
        f"(Fn {froude[iu]:.3f}), heading {np.degrees(result.heading[ih]):.0f}°",
        title_justify="left",
    )
    for col in (
        "response",
        "units",
        "max significant",
        "at Hs [m]",
        "at Tp [s]",
        "mean significant (P-weighted)",
    ):
        table.add_column(col, justify="left" if col in ("response", "units") else "right")
    for name, unit, d, _, _ in _rows(result.channels):
        s = sig[..., d]
        a, b = np.unravel_index(int(np.argmax(s)), s.shape)
        quiet = abs(s[a, b]) < NEGLIGIBLE
        table.add_row(
            name,
            _unit(unit),
            _value(s[a, b], unit),
            "-" if quiet else f"{sc.scatter.hs[a]:g}",
            "-" if quiet else f"{sc.scatter.tp[b]:g}",
            _value(float(np.sum(p * s)), unit),
            style="dim" if quiet else None,
        )
    return table
