"""Case-file settings of the on-board commands: [wetness], [comfort], [check] and [[criteria]].

Every table is read strictly (unknown keys are errors naming file, key and line). Input units
follow the case-file rules: lengths in m (stations from the AP), angles in degrees, times in
hours; the settings hold SI values (rad, s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from seakeep.model import plausibility
from seakeep.model.criteria import US_NAVY_SOURCE, Criterion, us_navy_criteria
from seakeep.model.hull import Hull
from seakeep.model.reader import Table
from seakeep.model.settings import read_stations

if TYPE_CHECKING:
    from seakeep.errors import InputError
    from seakeep.model.condition import Environment
    from seakeep.model.point import Point

DECK_POSITIONS = ("centreplane", "deck_edge")
VELOCITY_FORMS = ("station", "section")
SEA_CHOICES = ("auto", "scatter", "sea_states")


@dataclass(frozen=True)
class WetnessSettings:
    """[wetness]: regular-wave zones at ``wave_amplitude``; irregular probabilities."""

    wave_amplitude: float = 1.0  # m
    stations: int | np.ndarray | None = None  # None: hull stations; N; or x from AP [m]
    deck_wetness_at: str = "centreplane"  # or "deck_edge" (worse of both sides)
    relative_velocity: str = "station"  # "station" i ωe r, "section" D/Dt (−U η5)
    irregular: bool = True


@dataclass(frozen=True)
class ComfortSettings:
    """[comfort]: points (None: all), regular amplitude, MSI exposure time [s]."""

    points: tuple[str, ...] | None = None
    wave_amplitude: float = 1.0  # m
    exposure_time: float = 7200.0  # s (exposure_hours in the file)
    irregular: bool = True


@dataclass(frozen=True)
class CheckSettings:
    """[check]: which sea states the operability runs over."""

    sea: str = "auto"  # auto: the scatter diagram if any


def read_wetness(t: Table, hull: Hull, env: Environment) -> WetnessSettings:
    amplitude = t.number("wave_amplitude", 1.0, positive=True, unit="m")
    plausibility.check_amplitude(t, "wave_amplitude", amplitude)
    stations = read_stations(t, "stations", hull)
    deck = t.string("deck_wetness_at", "centreplane", choices=DECK_POSITIONS)
    velocity = t.string("relative_velocity", "station", choices=VELOCITY_FORMS)
    irregular = t.boolean("irregular", True)
    t.finish()
    return WetnessSettings(
        wave_amplitude=amplitude,
        stations=stations,
        deck_wetness_at=deck,
        relative_velocity=velocity,
        irregular=irregular,
    )


def read_comfort(t: Table, hull: Hull, env: Environment) -> ComfortSettings:
    points = string_list(t, "points") if t.has("points") else None
    amplitude = t.number("wave_amplitude", 1.0, positive=True, unit="m")
    plausibility.check_amplitude(t, "wave_amplitude", amplitude)
    hours = t.number("exposure_hours", 2.0, positive=True, high=24.0 * 30, unit="h")
    irregular = t.boolean("irregular", True)
    t.finish()
    return ComfortSettings(
        points=points, wave_amplitude=amplitude, exposure_time=hours * 3600.0, irregular=irregular
    )


def read_check(t: Table, hull: Hull, env: Environment) -> CheckSettings:
    sea = t.string("sea", "auto", choices=SEA_CHOICES)
    t.finish()
    return CheckSettings(sea=sea)


STAGE_READERS = {"wetness": read_wetness, "comfort": read_comfort, "check": read_check}


# -- criteria -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Quantity:
    """What a criterion may limit: point binding, SI units, input units, statistics."""

    point: str  # "none", "required" or "optional"
    units: str  # SI units of the values and limits
    inputs: dict[str, float]  # input unit -> factor to SI (first is the default)
    statistics: tuple[str, ...]  # the first is the default
    high: float | None = None  # largest physical limit, SI


_M0_STATS = ("significant", "rms", "mean_amplitude", "most_probable")
_DEG = {"deg": math.pi / 180.0}
_ANGLE_HIGH = math.pi / 2.0
_PROB = Quantity("optional", "1", {"1": 1.0}, ("probability", "rate_per_hour"), 1.0)


def _acceleration(g: float) -> Quantity:
    return Quantity("required", "m/s^2", {"m/s^2": 1.0, "g": g}, _M0_STATS)


def quantities(g: float) -> dict[str, Quantity]:
    """Criterion quantities: rigid-body motions at the CG, point responses, wetness events."""
    q = {name: Quantity("none", "m", {"m": 1.0}, _M0_STATS) for name in ("surge", "sway", "heave")}
    q |= {
        name: Quantity("none", "rad", _DEG, _M0_STATS, _ANGLE_HIGH)
        for name in ("roll", "pitch", "yaw")
    }
    q |= {
        f"{axis}_acceleration": _acceleration(g) for axis in ("vertical", "lateral", "longitudinal")
    }
    q["msi"] = Quantity("required", "%", {"%": 1.0}, ("percent",), 100.0)
    q |= {
        "deck_wetness": _PROB,
        "slamming": _PROB,
        "keel_emergence": Quantity("optional", "1", {"1": 1.0}, ("probability",), 1.0),
    }
    return q


WETNESS_QUANTITIES = ("deck_wetness", "slamming", "keel_emergence")


def read_criteria(
    tables: list[Table], points: tuple[Point, ...], env: Environment
) -> tuple[Criterion, ...]:
    """The [[criteria]] tables: user criteria and ``preset = "us_navy"`` (seed ch. 5)."""
    names = {p.name for p in points}
    out: list[Criterion] = []
    seen: dict[str, Table] = {}
    for t in tables:
        made = _preset(t, names, env) if t.has("preset") else (_criterion(t, names, env),)
        for c in made:
            if c.name in seen:
                raise t.error("name", f"criterion name '{c.name}' is used twice")
            seen[c.name] = t
            out.append(c)
    return tuple(out)


def string_list(t: Table, key: str) -> tuple[str, ...]:
    """A non-empty array of strings (the Table reader has no getter for one)."""
    value = t._get(key, None)
    if not isinstance(value, list) or not value:
        raise t.error(key, "expected a non-empty array of names")
    for i, v in enumerate(value):
        if not isinstance(v, str):
            raise Table(t.source, {}, (*t.path, key)).error(i, f"expected a name, found {v!r}")
    return tuple(value)


def _unknown_point(t: Table, key: str | int, name: str, names: set[str]) -> InputError:
    known = ", ".join(sorted(names)) or "none: add points to the case"
    return t.error(key, f"unknown point '{name}' (points of the case: {known})")


def _point_name(t: Table, key: str, names: set[str]) -> str:
    name = t.string(key)
    if name not in names:
        raise _unknown_point(t, key, name, names)
    return name


def _criterion(t: Table, names: set[str], env: Environment) -> Criterion:
    table = quantities(env.g)
    name = t.string("name", nonempty=True)
    kind = t.string("quantity", choices=tuple(table))
    q = table[kind]
    statistic = t.string("statistic", q.statistics[0], choices=q.statistics)
    point = _criterion_point(t, kind, q, names)
    units = t.string("units", next(iter(q.inputs)), choices=tuple(q.inputs))
    scale = q.inputs[units]
    limit = t.number("limit", positive=True, unit=units)
    high = _high(q, statistic)
    if high is not None and limit * scale > high * (1 + 1e-12):
        raise t.error(
            "limit",
            f"{limit:g} {units} is not a physical limit of {kind} "
            f"{statistic} (at most {high / scale:g} {units})",
        )
    required = t.boolean("required", False)
    source = t.string("source", "user-defined criterion")
    t.finish()
    return Criterion(
        name=name,
        quantity=kind,
        statistic=statistic,
        limit=limit * scale,
        units=_si_units(q, statistic),
        point=point,
        required=required,
        source=source,
    )


def _high(q: Quantity, statistic: str) -> float | None:
    return None if statistic == "rate_per_hour" else q.high


def _si_units(q: Quantity, statistic: str) -> str:
    return "1/h" if statistic == "rate_per_hour" else q.units


def _criterion_point(t: Table, kind: str, q: Quantity, names: set[str]) -> str | None:
    if q.point == "none":
        if t.has("point"):
            raise t.error(
                "point", f"{kind} is a motion of the whole ship (about the CG): remove 'point'"
            )
        return None
    if q.point == "required" and not t.has("point"):
        raise t.error("point", f'{kind} is measured at a point: give point = "<name>"')
    return _point_name(t, "point", names) if t.has("point") else None


def _preset(t: Table, names: set[str], env: Environment) -> tuple[Criterion, ...]:
    t.string("preset", choices=("us_navy",))
    if t.has("point") == t.has("points"):
        raise t.error(
            None,
            "the US Navy set limits accelerations at points: give point = "
            '"<name>" or points = [...] (one of them)',
        )
    if t.has("point"):
        chosen = [_point_name(t, "point", names)]
    else:
        chosen = list(string_list(t, "points"))
        sub = Table(t.source, {}, (*t.path, "points"))
        for i, p in enumerate(chosen):
            if p not in names:
                raise _unknown_point(sub, i, p, names)
    required = t.boolean("required", False)
    t.finish()
    navy = us_navy_criteria(env.g, required=required)
    out = list(navy[:2])  # roll, pitch: the whole ship
    for p in chosen:
        out += [_at(c, p) for c in navy[2:]]
    return tuple(out)


def _at(c: Criterion, point: str) -> Criterion:
    return Criterion(
        name=f"{c.name} ({point})",
        quantity=c.quantity,
        statistic=c.statistic,
        limit=c.limit,
        units=c.units,
        point=point,
        required=c.required,
        source=US_NAVY_SOURCE,
    )
