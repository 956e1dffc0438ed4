"""Plausibility of the input: impossible values are errors, unusual ones warnings.

The readers check types, signs and the consistency of a file; this module checks the numbers
against physics and against the ship they describe. A value no ship or sea can have (a block
coefficient above 1, a radius of gyration larger than the hull allows, a gravity of 1 m/s², a sea
steeper than a breaking wave) raises :class:`~seakeep.errors.InputError` naming file, key and
line; a possible but unusual value (a Froude number beyond the range of strip theory, a sea
steeper than design practice allows) gives a warning of the same form, which the CLI prints
right after loading. Every message states the value and its range; each section below opens
with its bounds, and docs/input-checks.md tabulates them with their sources or reasons.

The ranges also keep the numbers finite: an absurd but finite value (kg = 1e308, Hs = 1e308)
is refused by its physical range where it is read, instead of overflowing in the solvers.

Each check takes the :class:`~seakeep.model.reader.Table` (or the
:class:`~seakeep.model.source.Source`) the value came from, raises on the impossible and returns
the texts of its warnings. The hull's own measures (volume, waterplane) are integrated here with
the trapezoidal rule over the stations: enough to bound them, and the model floor cannot call
the hydrostatics.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from seakeep.conventions import G_DEFAULT, KNOT
from seakeep.model.hull import Hull, Station, clip_station
from seakeep.model.reader import Table
from seakeep.model.source import Path_, Source

# -- the hull file -----------------------------------------------------------------------------
LPP_RANGE = (0.01, 10_000.0)  # m: error outside
LPP_WARN = 500.0  # m: longer than any ship built (458 m)
LENGTH_MAX = 10_000.0  # m: beam, draught, depth
B_L_MIN = 0.005  # B/L below: error (a knife, L/B > 200)
B_L_WARN = (0.02, 1.0)  # B/L outside: warning
B_T_RANGE = (0.05, 1000.0)  # B/T outside: error
B_T_WARN = (0.5, 20.0)  # B/T outside: warning
OVERHANG_WARN = 0.05  # of Lpp beyond a perpendicular: warning
OVERHANG_MAX = 0.30  # of Lpp beyond a perpendicular: error
BREADTH_MIN = 0.5  # widest station / beam below: error
BREADTH_WARN = 0.9  # widest station / beam below: warning
FORM_TOLERANCE = 0.05  # Cb, Cwp above 1 + this: error


def check_particulars(
    p: Table, lpp: float, beam: float, draught: float, depth: float
) -> tuple[str, ...]:
    """Lpp within reach of a floating structure; breadth, length and draught in proportion."""
    lo, hi = LPP_RANGE
    if not lo <= lpp <= hi:
        raise p.error(
            "lpp",
            f"lpp = {lpp:g} m is outside {lo:g} ... {hi:g} m: below 1 cm the waves of a hull's "
            "length are capillary ripples (surface tension, not gravity), and no floating "
            "structure comes near 10 km (the longest ship built was 458 m): is the unit right?",
        )
    for key, value in (("beam", beam), ("draught", draught), ("depth", depth)):
        if value > LENGTH_MAX:
            raise p.error(
                key,
                f"{key} = {value:g} m is more than {LENGTH_MAX:g} m: no floating structure "
                "comes near that; is the unit right?",
            )
    warnings: list[str] = []
    if lpp > LPP_WARN:
        warnings.append(
            p.warning("lpp", f"lpp = {lpp:g} m is longer than any ship built (458 m): unit?")
        )
    ratio = beam / lpp
    if ratio < B_L_MIN:
        raise p.error(
            "beam",
            f"B/L = {ratio:.3g} (beam {beam:g} m, lpp {lpp:g} m): a hull {lpp / beam:.3g} times "
            f"longer than wide is a knife, not a ship; accepted B/L >= {B_L_MIN:g} "
            "(L/B <= 200), usual 0.1 ... 0.3",
        )
    lo, hi = B_L_WARN
    if not lo <= ratio <= hi:
        warnings.append(
            p.warning(
                "beam",
                f"B/L = {ratio:.3g} (beam {beam:g} m, lpp {lpp:g} m) is unusual: ships have "
                f"0.1 ... 0.3, the slenderest hulls (catamaran hulls, rowing shells) about "
                f"{lo:g}; strip theory assumes a slender hull (B/L well below 1)",
            )
        )
    warnings += check_draught_ratio(p, "draught", beam, draught)
    return tuple(warnings)


def check_draught_ratio(t: Table, key: str, beam: float, draught: float) -> tuple[str, ...]:
    """Beam over draught: neither a knife nor a floating sheet."""
    ratio = beam / draught
    lo, hi = B_T_RANGE
    text = f"B/T = {ratio:.3g} (beam {beam:g} m, draught {draught:g} m)"
    if ratio < lo:
        raise t.error(
            key,
            f"{text}: a hull {1 / ratio:.3g} times deeper in the water than wide is a knife, "
            f"not a ship; accepted B/T >= {lo:g}, usual 2 ... 5",
        )
    if ratio > hi:
        raise t.error(
            key,
            f"{text}: a draught below a thousandth of the beam is a floating sheet, whose "
            f"sections the solvers cannot resolve; accepted B/T <= {hi:g}, usual 2 ... 5",
        )
    lo, hi = B_T_WARN
    if not lo <= ratio <= hi:
        return (
            t.warning(
                key, f"{text} is unusual: ships have 2 ... 5, flat barges up to about 10 ... 15"
            ),
        )
    return ()


def check_hull(hull: Hull, source: Source) -> tuple[str, ...]:
    """The stations against the particulars: breadth, coefficients of form, length, decks."""
    warnings = _check_breadth(hull, source)
    _check_form(hull, source)
    warnings += _check_overhangs(hull, source)
    check_floating(hull, source, hull.draught)
    return warnings


def _check_breadth(hull: Hull, source: Source) -> tuple[str, ...]:
    """The widest station against the beam, the hull's largest breadth by definition."""
    widest = max(hull.stations, key=lambda s: float(np.max(s.y)))
    breadth = 2.0 * float(np.max(widest.y))
    if breadth == 0.0:
        raise source.error(
            widest.key,
            f"every half-breadth of the hull is 0 m (beam = {hull.beam:g} m): a hull of no "
            "width displaces no water",
        )
    text = (
        f"the widest station (x = {widest.x + hull.lpp / 2:g} m from AP) is {breadth:.4g} m "
        f"wide, {breadth / hull.beam:.3g} of the beam B = {hull.beam:g} m; the beam is the "
        "hull's largest breadth"
    )
    if breadth < BREADTH_MIN * hull.beam:
        raise source.error(
            widest.key,
            f"{text}: accepted at least {BREADTH_MIN:g} B (are the half-breadths in the "
            "beam's unit, and half of the breadth?)",
        )
    if breadth < BREADTH_WARN * hull.beam:
        return (source.warning(widest.key, f"{text}: check the beam or the half-breadths"),)
    return ()


def volume(hull: Hull, draught: float, trim: float = 0.0) -> tuple[float, float]:
    """Displaced volume [m^3] and waterplane area [m^2], trapezoidal over the stations."""
    x = hull.station_x
    sections = [clip_station(s, draught - trim * (s.x / hull.lpp)) for s in hull.stations]
    area = np.array([s.area for s in sections])
    beam = np.array([s.beam for s in sections])
    return float(np.trapezoid(area, x)), float(np.trapezoid(beam, x))


def _check_form(hull: Hull, source: Source) -> None:
    """Cb and Cwp in (0, 1]: a hull fills at most its box Lpp x B x T."""
    lpp, beam, t = hull.lpp, hull.beam, hull.draught
    v, awp = volume(hull, t)
    if v <= 0.0:
        return  # check_floating names it
    cb, cwp = v / (lpp * beam * t), awp / (lpp * beam)
    if max(cb, cwp) <= 1.0 + FORM_TOLERANCE:
        return
    mid = hull.section(0.0, t).area
    cm = mid / (beam * t)
    cp = v / (mid * lpp) if mid > 0 else math.nan
    xs = hull.station_x + lpp / 2
    raise source.error(
        ("particulars", "lpp"),
        f"at the design draught T = {t:g} m the hull's coefficients of form would be "
        f"Cb = {cb:.3g}, Cp = {cp:.3g}, Cwp = {cwp:.3g} (Cm = {cm:.3g}, with lpp = {lpp:g} m, "
        f"beam = {beam:g} m): Cb and Cwp are the volume and the waterplane over the box "
        f"Lpp x B x T and the rectangle Lpp x B, so they lie in (0, 1] (accepted up to "
        f"{1 + FORM_TOLERANCE:g}); the stations span {xs[0]:g} ... {xs[-1]:g} m from AP, "
        f"{(xs[-1] - xs[0]) / lpp:.3g} x lpp: is lpp right?",
    )


def _x_key(station: Station) -> Path_:
    """Where a station's position is written: offsets.stations[i] or contours[i].x."""
    if station.key[:2] == ("offsets", "half_breadths"):
        return ("offsets", "stations", station.key[2])
    return (*station.key, "x")


def _check_overhangs(hull: Hull, source: Source) -> tuple[str, ...]:
    """Stations may reach beyond the perpendiculars (overhangs, bulbs), but not far."""
    lpp = hull.lpp
    warnings: list[str] = []
    for end, station, beyond in (
        ("aft of the AP", hull.stations[0], -(hull.stations[0].x + lpp / 2)),
        ("forward of the FP", hull.stations[-1], hull.stations[-1].x - lpp / 2),
    ):
        text = (
            f"the station at {station.x + lpp / 2:g} m from AP lies {beyond:.4g} m "
            f"({beyond / lpp:.3g} Lpp) {end} (lpp = {lpp:g} m)"
        )
        if beyond > OVERHANG_MAX * lpp:
            raise source.error(
                _x_key(station),
                f"{text}: overhangs and bulbs reach a few per cent of Lpp beyond the "
                f"perpendiculars, accepted at most {OVERHANG_MAX:g} Lpp = "
                f"{OVERHANG_MAX * lpp:.4g} m: is lpp right, and are the stations measured "
                "from the AP?",
            )
        if beyond > OVERHANG_WARN * lpp:
            warnings.append(
                source.warning(
                    _x_key(station),
                    f"{text}: more than the {OVERHANG_WARN:g} Lpp that overhangs and bulbs "
                    "usually reach; check lpp and the stations",
                )
            )
    return tuple(warnings)


def check_floating(
    hull: Hull,
    source: Source,
    draught: float,
    trim: float = 0.0,
    condition: tuple[Table, str] | None = None,
) -> None:
    """At ``draught`` (midship) and ``trim`` the hull keeps its decks dry and displaces water.

    The hull file's design draught (``condition`` None) names the station's deck, the draught
    being below the depth; a loading condition names its own draught (or trim) key.
    """
    what = "design draught" if condition is None else "draught"
    at = f"{what} {draught:g} m" + (f" with trim {trim:g} m" if trim else "")
    for s in hull.stations:
        local = draught - trim * (s.x / hull.lpp)
        if s.deck >= local:
            continue
        text = (
            f"the deck at station x = {s.x + hull.lpp / 2:g} m from AP is {s.deck:g} m above "
            f"base, below the waterline there ({local:.4g} m at the {at}): the deck would be "
            f"under water (freeboard {s.deck - local:.4g} m); is the deck height or the "
            "draught right?"
        )
        if condition is not None:
            raise condition[0].error(condition[1], text)
        offsets = s.key[:2] == ("offsets", "half_breadths")
        raise source.error(("offsets", "deck", s.key[2]) if offsets else (*s.key, "deck"), text)
    v, _ = volume(hull, draught, trim)
    if v <= 0.0:
        keel = min(float(s.z[0]) for s in hull.stations)
        text = (
            f"the hull displaces no water at the {at} (its keel is at {keel:g} m above base): "
            "is the draught right?"
        )
        if condition is None:
            raise source.error(("particulars", "draught"), text)
        raise condition[0].error(condition[1], text)


# -- mass properties (hull [mass] and loading conditions) --------------------------------------
KXX_WARN = (0.2, 0.6)  # kxx / B outside: warning
KYY_WARN = (0.15, 0.35)  # kyy / Lpp and kzz / Lpp outside: warning
RHO_MAX = 2000.0  # kg/m^3: the densest water [environment] rho accepts


def _length(hull: Hull) -> float:
    """The hull's length as the stations give it (at least Lpp)."""
    xs = hull.station_x
    return max(float(xs[-1] - xs[0]), hull.lpp)


def radius_bounds(hull: Hull) -> dict[str, tuple[float, str]]:
    """The largest radius of gyration about each axis through the CG, with its reason.

    A radius of gyration is the RMS distance of the mass from the axis; the variance of a
    quantity confined to an interval of width w is at most (w/2)² (Popoviciu's inequality). The
    mass lies within the beam B, within the stations' length L and, superstructure and deck
    cargo included, within twice the depth D above the keel: k² <= (B/2)² + D² about x,
    (L/2)² + D² about y and (L/2)² + (B/2)² about z.
    """
    b, d, length = hull.beam, hull.depth, _length(hull)
    rms = "a radius of gyration is the RMS distance of the mass from the axis, and the mass lies"
    height = "within twice the depth above the keel (superstructure and deck cargo included)"
    return {
        "kxx": (
            math.hypot(b / 2, d),
            f"sqrt((B/2)² + D²) = {math.hypot(b / 2, d):.3g} m (B = {b:g} m, D = {d:g} m): "
            f"{rms} within the beam and {height}",
        ),
        "kyy": (
            math.hypot(length / 2, d),
            f"sqrt((L/2)² + D²) = {math.hypot(length / 2, d):.3g} m (L = {length:g} m, the "
            f"stations' length, D = {d:g} m): {rms} within the hull's length and {height}",
        ),
        "kzz": (
            math.hypot(length / 2, b / 2),
            f"sqrt((L/2)² + (B/2)²) = {math.hypot(length / 2, b / 2):.3g} m (L = {length:g} m, "
            f"the stations' length, B = {b:g} m): {rms} within the hull's length and beam",
        ),
    }


def check_mass(
    t: Table,
    hull: Hull,
    *,
    kg: float,
    lcg: float | None,
    mass: float | None,
    radii: Mapping[str, float],
    rho: float,
    water: str,
) -> tuple[str, ...]:
    """The mass data a table gives (only the keys it has): KG, LCG, mass and radii."""
    warnings: list[str] = []
    if t.has("kg") or t.has("zg"):
        warnings += _check_kg(t, "zg" if t.has("zg") else "kg", kg, hull.depth)
    if lcg is not None and t.has("lcg"):
        xs = hull.station_x
        if not xs[0] - 1e-9 * hull.lpp <= lcg <= xs[-1] + 1e-9 * hull.lpp:
            half = hull.lpp / 2
            raise t.error(
                "lcg",
                f"LCG = {lcg + half:g} m from AP lies outside the hull (stations "
                f"{xs[0] + half:g} ... {xs[-1] + half:g} m from AP): the centre of gravity "
                "lies within the mass",
            )
    for key in ("mass", "displacement"):
        if mass is not None and t.has(key):
            _check_sinks(t, key, mass, hull, rho, water)
    bounds = radius_bounds(hull)
    for key, value in radii.items():
        if not t.has(key):
            continue
        bound, reason = bounds[key]
        if value > bound:
            usual = "0.30 ... 0.45 B" if key == "kxx" else "0.22 ... 0.28 Lpp"
            raise t.error(
                key,
                f"{key} = {value:g} m exceeds the largest radius of gyration this hull can "
                f"have, {reason}; usual {key} = {usual}",
            )
        warnings += _radius_warning(t, key, value, hull)
    return tuple(warnings)


def _check_kg(t: Table, key: str, kg: float, depth: float) -> list[str]:
    shown = f"KG = {kg:g} m" + (
        f" (zg = {t.data[key]} m above the waterline)" if key == "zg" else ""
    )
    if kg > 2 * depth or kg < -depth:
        raise t.error(
            key,
            f"{shown} lies outside -D ... 2 D = {-depth:g} ... {2 * depth:g} m (depth "
            f"D = {depth:g} m): the centre of gravity lies within the ship, its superstructure "
            "and deck cargo included; usual KG = 0.5 ... 0.8 D",
        )
    if kg > depth:
        return [
            t.warning(
                key,
                f"{shown} is above the deck (D = {depth:g} m): possible only with much mass "
                "above the deck (deck cargo, superstructure); usual KG = 0.5 ... 0.8 D",
            )
        ]
    if kg < 0:
        return [
            t.warning(
                key,
                f"{shown} is below the keel: possible only with ballast below the hull "
                "(a fin keel); usual KG = 0.5 ... 0.8 D",
            )
        ]
    return []


def _check_sinks(t: Table, key: str, mass: float, hull: Hull, rho: float, water: str) -> None:
    top = max(hull.depth, *(s.deck for s in hull.stations))
    v, _ = volume(hull, top)
    if mass > rho * v:
        given = (
            f"displacement = {mass / 1000:g} t" if key == "displacement" else f"mass = {mass:g} kg"
        )
        raise t.error(
            key,
            f"{given} exceeds the buoyancy of the whole hull submerged to its deck, "
            f"rho V = {rho * v:.4g} kg ({water} rho = {rho:g} kg/m³, V = {v:.4g} m³ up to "
            f"{top:g} m above base): the ship would sink",
        )


def _radius_warning(t: Table, key: str, value: float, hull: Hull) -> list[str]:
    if key == "kxx":
        ratio, (lo, hi), of = value / hull.beam, KXX_WARN, "B"
        usual = "0.30 ... 0.45 B"
    else:
        ratio, (lo, hi), of = value / hull.lpp, KYY_WARN, "Lpp"
        usual = "0.22 ... 0.28 Lpp"
    if lo <= ratio <= hi:
        return []
    return [
        t.warning(
            key,
            f"{key} = {value:g} m is {ratio:.3g} {of}, outside {lo:g} ... {hi:g} {of} "
            f"(usual {usual}): check the radius of gyration",
        )
    ]


# -- loading conditions and environment --------------------------------------------------------
PRODUCT_TOLERANCE = 0.05  # products of inertia: the displaced mass is a trapezoid estimate
RHO_WARN = (990.0, 1050.0)  # kg/m^3: fresh to sea water
G_RANGE = (9.7, 9.9)  # m/s^2: error outside


def check_gravity(t: Table, g: float) -> None:
    lo, hi = G_RANGE
    if not lo <= g <= hi:
        raise t.error(
            "g",
            f"g = {g:g} m/s² is not the gravity at the sea surface: it lies between 9.780 "
            f"m/s² (equator) and 9.832 m/s² (poles); accepted {lo:g} ... {hi:g} m/s²",
        )


def check_density(t: Table, rho: float) -> tuple[str, ...]:
    lo, hi = RHO_WARN
    if lo <= rho <= hi:
        return ()
    return (
        t.warning(
            "rho",
            f"rho = {rho:g} kg/m³ is unusual for water: fresh water has 996 ... 1000, sea "
            f"water 1020 ... 1030 kg/m³ (warned outside {lo:g} ... {hi:g})",
        ),
    )


def check_products(
    t: Table,
    mass: float,
    radii: Mapping[str, float],
    products: Mapping[str, float],
    displaced: bool = False,
) -> None:
    """|I_xz| <= m kyy²/2 and alike (Cauchy-Schwarz: |∫xz dm| <= m sqrt(var_x var_z)).

    ``displaced``: ``mass`` is the displaced mass at the draught (the table gives none).
    """
    partner = {"ixy": "kzz", "ixz": "kyy", "iyz": "kxx"}
    for key, value in products.items():
        k = radii[partner[key]]
        bound = mass * k**2 / 2
        if abs(value) > bound * (1 + PRODUCT_TOLERANCE):
            raise t.error(
                key,
                f"{key} = {value:g} kg m² exceeds m {partner[key]}²/2 = {bound:.4g} kg m² "
                f"(mass {mass:.4g} kg{', the displaced mass' if displaced else ''}, "
                f"{partner[key]} = {k:g} m): a product of inertia is at "
                "most half the moment of inertia about the third axis (Cauchy-Schwarz)",
            )


# -- speeds, frequencies, amplitudes, heights --------------------------------------------------
FROUDE_WARN = 0.4  # strip theory's usual limit
FROUDE_MAX = 1.0  # planing beyond
OMEGA_MAX = 100.0  # rad/s: shorter waves (6 mm) are capillary ripples
AMPLITUDE_MAX = 15.0  # m: regular-wave amplitude (a 30 m wave)


def check_froude(
    t: Table, key: str, fn: np.ndarray, speed: np.ndarray, lpp: float
) -> tuple[str, ...]:
    """Strip theory is for displacement ships: warn above Fn 0.4, refuse planing (Fn > 1)."""
    sub = Table(t.source, {}, (*t.path, key))  # names the element: rao.froude[1]
    planing = np.flatnonzero(fn > FROUDE_MAX)
    if planing.size:
        i = int(planing[0])
        raise sub.error(
            i,
            f"Fn = {fn[i]:.3g} ({speed[i]:.4g} m/s, {speed[i] / KNOT:.4g} kn, Lpp = {lpp:g} m) "
            f"is beyond displacement-ship strip theory: above Fn ≈ 1 a hull planes (its weight "
            f"carried by dynamic lift, not buoyancy); accepted Fn <= {FROUDE_MAX:g}, strip "
            f"theory's range Fn <= {FROUDE_WARN:g}",
        )
    fast = np.flatnonzero(fn > FROUDE_WARN).tolist()
    if not fast:
        return ()
    i = fast[int(np.argmax(fn[fast]))]
    return (
        sub.warning(
            i,
            f"Fn = {fn[i]:.3g} ({speed[i]:.4g} m/s, {speed[i] / KNOT:.4g} kn) is above "
            f"Fn = {FROUDE_WARN:g}, the usual limit of strip theory (Salvesen, Tuck & Faltinsen "
            "1970): wave making, sinkage and trim are left out; take the results as indicative",
        ),
    )


def check_omega(t: Table, key: str, omega: np.ndarray) -> None:
    """Gravity waves: ω <= 100 rad/s (shorter waves are capillary ripples)."""
    if not np.any(omega > OMEGA_MAX):
        return
    w = float(np.max(omega))
    raise t.error(
        key,
        f"ω = {w:.4g} rad/s is a wave {2 * math.pi * G_DEFAULT / w / w:.2g} m long: above "
        f"{OMEGA_MAX:g} rad/s (6 mm) waves are capillary ripples, governed by surface "
        "tension, which gravity-wave theory leaves out",
    )


def check_amplitude(t: Table, key: str, amplitude: float) -> None:
    if amplitude > AMPLITUDE_MAX:
        raise t.error(
            key,
            f"{key} = {amplitude:g} m is more than half the height of the largest waves "
            f"measured (about 30 m): accepted at most {AMPLITUDE_MAX:g} m",
        )


def check_height(t: Table, key: str, z: float, hull: Hull) -> None:
    """A point on board or a roll axis lies within the ship's height: -D ... D + 2 Lpp."""
    lo, hi = -hull.depth, hull.depth + 2 * hull.lpp
    if not lo <= z <= hi:
        raise t.error(
            key,
            f"{key} = {z:g} m above base lies outside {lo:g} ... {hi:g} m (from a depth below "
            "the keel to twice Lpp above the deck: appendages below, the tallest masts above)",
        )


# -- sea states --------------------------------------------------------------------------------
HS_RANGE = (0.001, 30.0)  # m: error outside
HS_WARN = 20.0  # m: above the largest measured (19 m)
TP_RANGE = (0.1, 60.0)  # s: error outside
TP_WARN = 25.0  # s: longer than the longest swell
STEEPNESS_MAX = 1 / 7  # Hs / lambda_p above: error (Michell's limiting wave steepness)
# Hs g / U^2 of the fully developed Pierson-Moskowitz sea, seed (6.25), alpha = 0.0081 and
# beta = 0.74 as in seakeep.seas.waves (which the model floor cannot import)
PM_HS_PER_U2_G = 2.0 * math.sqrt(0.0081 / 0.74)
GAMMA_3_4 = math.gamma(0.75)


def peak_period(period: str, value: float) -> float:
    """Tp of the two-parameter (Bretschneider/ITTC) spectrum given by one period (waves.py)."""
    if period == "t1":  # T1 = 2 pi / (Gamma(3/4) B^(1/4)), omega_p^4 = 4 B / 5
        return GAMMA_3_4 * value / math.pow(0.8, 0.25)
    if period == "tz":  # Tz = 2 pi (pi B)^(-1/4)
        return 2 * math.pi * value / math.pow(0.8 * 16 * math.pi**3, 0.25)
    return value


def steepness_limit(tp: float) -> float:
    """Design limit of Hs / lambda_p: 1/15 for Tp <= 8 s, 1/25 for Tp >= 15 s (DNV-RP-C205)."""
    return float(np.interp(tp, [8.0, 15.0], [1 / 15, 1 / 25]))


def check_hs(t: Table, key: str | int, hs: float, what: str = "") -> tuple[str, ...]:
    lo, hi = HS_RANGE
    shown = f"Hs = {hs:.4g} m{what}"
    if not lo <= hs <= hi:
        raise t.error(
            key,
            f"{shown} is outside {lo:g} ... {hi:g} m: the largest significant wave height "
            "measured is 19 m (and single waves about 30 m); below 1 mm the waves are "
            "capillary ripples",
        )
    if hs > HS_WARN:
        return (
            t.warning(
                key,
                f"{shown} is above {HS_WARN:g} m, more than the largest significant wave "
                "height measured (19 m, North Atlantic)",
            ),
        )
    return ()


def check_tp(t: Table, key: str | int, tp: float, what: str = "") -> tuple[str, ...]:
    lo, hi = TP_RANGE
    shown = f"Tp = {tp:.4g} s{what}"
    if not lo <= tp <= hi:
        raise t.error(
            key,
            f"{shown} is outside {lo:g} ... {hi:g} s: waves of periods below 0.1 s (1.6 cm "
            "long) are capillary ripples; above a minute, infragravity waves and tides, not a "
            "sea",
        )
    if tp > TP_WARN:
        return (t.warning(key, f"{shown} is longer than the longest ocean swell (about 25 s)"),)
    return ()


def steepness(hs: float, tp: float, g: float) -> float:
    """Hs / lambda_p with the deep-water length of the peak period, lambda_p = g Tp² / 2 pi."""
    return hs / (g * tp**2 / (2 * math.pi))


def check_steepness(
    t: Table, key: str | int | None, hs: float, tp: float, g: float, what: str
) -> tuple[str, ...]:
    """Hs/lambda_p: error above the breaking limit 1/7, warning above DNV's design limit."""
    s = steepness(hs, tp, g)
    shown = (
        f"{what}Hs = {hs:.4g} m with Tp = {tp:.4g} s: steepness Hs/λp = {s:.3g} "
        f"(1/{1 / s:.3g}; λp = g Tp²/2π = {g * tp**2 / (2 * math.pi):.4g} m)"
    )
    if s > STEEPNESS_MAX:
        raise t.error(
            key,
            f"{shown}; waves break above H/λ = 0.142 ≈ 1/7 (Michell 1893), and the "
            "significant waves of a sea cannot be steeper than its steepest waves: accepted "
            "Hs/λp <= 1/7",
        )
    limit = steepness_limit(tp)
    if s > limit:
        return (
            t.warning(
                key,
                f"{shown}, steeper than seas get: DNV-RP-C205 gives 1/{1 / limit:.3g} as the "
                "limit of the steepness at this Tp (1/15 up to 8 s, 1/25 from 15 s)",
            ),
        )
    return ()


def check_sea_state(t: Table, hs: float, period: str, value: float, g: float) -> tuple[str, ...]:
    """Hs, the period and the steepness of a parametric sea state given by (hs, a period)."""
    tp = peak_period(period, value)
    what = "" if period == "tp" else f" (from {period} = {value:g} s)"
    warnings = check_hs(t, "hs", hs)
    warnings += check_tp(t, period, tp, what)
    return warnings + check_steepness(t, period, hs, tp, g, "")


def check_wind_sea(t: Table, wind_speed: float, g: float) -> tuple[str, ...]:
    """A fully developed Pierson-Moskowitz sea: its Hs follows from the wind speed."""
    hs = PM_HS_PER_U2_G * wind_speed**2 / g
    return check_hs(t, "wind_speed", hs, f" of a fully developed sea in a {wind_speed:g} m/s wind")


def check_table_spectrum(
    t: Table, omega: np.ndarray, density: np.ndarray, g: float
) -> tuple[str, ...]:
    """A tabulated spectrum: frequencies of gravity waves, Hs = 4 sqrt(m0) and its steepness."""
    check_omega(t, "omega", omega)
    with np.errstate(over="ignore"):
        m0 = float(np.trapezoid(density, omega))
    hs = 4 * math.sqrt(m0) if math.isfinite(m0) else math.inf
    warnings = check_hs(t, "density", hs, " (4 sqrt(m0) of the table)")
    peak = float(omega[int(np.argmax(density))])
    if peak > 0:
        warnings += check_steepness(t, "density", hs, 2 * math.pi / peak, g, "the table's ")
    return warnings


def check_scatter(
    t: Table, hs: np.ndarray, tp: np.ndarray, probability: np.ndarray, g: float
) -> tuple[str, ...]:
    """Every cell with a probability: Hs, Tp and steepness (empty cells may be anything)."""
    hs_t = Table(t.source, {}, (*t.path, "hs"))
    tp_t = Table(t.source, {}, (*t.path, "tp"))
    warnings: list[str] = []
    rows, cols = np.nonzero(probability > 0)
    for i in sorted(set(rows.tolist())):
        warnings += check_hs(hs_t, i, float(hs[i]))
    for j in sorted(set(cols.tolist())):
        warnings += check_tp(tp_t, j, float(tp[j]))
    steep: list[tuple[float, int, int]] = []
    for i, j in zip(rows.tolist(), cols.tolist(), strict=True):
        cell = Table(t.source, {}, (*t.path, "probability", i))
        s = steepness(float(hs[i]), float(tp[j]), g)
        if s > STEEPNESS_MAX:
            check_steepness(cell, j, float(hs[i]), float(tp[j]), g, "the cell ")
        if s > steepness_limit(float(tp[j])):
            steep.append((s, i, j))
    if steep:
        _, i, j = max(steep)
        cell = Table(t.source, {}, (*t.path, "probability", i))
        what = "the cell " if len(steep) == 1 else f"the steepest of {len(steep)} steep cells, "
        warnings += check_steepness(cell, j, float(hs[i]), float(tp[j]), g, what)
    return tuple(warnings)
