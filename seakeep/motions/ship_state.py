"""The ship state of a loading condition: its mass properties against its hydrostatics.

The condition gives draught, KG and what it knows of mass, LCG and radii of gyration; what it
does not give is the hydrostatics' (the displaced mass, the LCB). The resolved state is what
strip theory and every later stage use; its record (/condition) goes into every results file
that depends on a ship state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from seakeep.hydrostatics import Hydrostatics, hydrostatics
from seakeep.model.condition import LoadingCondition
from seakeep.model.hull import Hull
from seakeep.schema import attribute, coordinate, variable


@dataclass(frozen=True)
class ShipState:
    """Mass properties resolved against the hydrostatics of the loading condition."""

    mass: float
    xg: float
    zg: float  # from the waterline
    inertia: np.ndarray  # (3, 3) about the CG [kg m^2]
    notes: tuple[str, ...]


def inertia_tensor(mass: float, c: LoadingCondition) -> np.ndarray:
    """Rotational inertia about the CG [kg m^2]: m k^2 on the diagonal, -I_xy ... off it."""
    return np.array(
        [
            [mass * c.kxx**2, -c.ixy, -c.ixz],
            [-c.ixy, mass * c.kyy**2, -c.iyz],
            [-c.ixz, -c.iyz, mass * c.kzz**2],
        ]
    )


def ship_state(
    hull: Hull, condition: LoadingCondition, rho: float
) -> tuple[ShipState, Hydrostatics]:
    """The condition's mass properties resolved against its hydrostatics (even keel)."""
    c = condition
    h = hydrostatics(hull, c.draught, kg=c.kg, rho=rho).at(0)
    notes = list(c.defaults)
    mass = c.mass if c.mass is not None else float(h.displacement)
    if c.mass is not None and abs(mass / h.displacement - 1) > 0.01:
        notes.append(
            f"mass {mass:.6g} kg differs from the displaced mass {h.displacement:.6g} "
            "kg by more than 1 %: the ship is not in equilibrium at this draught"
        )
    xg = c.lcg if c.lcg is not None else float(h.lcb)
    if c.lcg is not None and abs(xg - h.lcb) > 0.005 * hull.lpp:
        notes.append(
            f"LCG {xg:.4g} m and LCB {float(h.lcb):.4g} m differ: not in trim "
            "equilibrium (the trimming moment is ignored)"
        )
    state = ShipState(
        mass=mass, xg=xg, zg=c.zg, inertia=inertia_tensor(mass, c), notes=tuple(notes)
    )
    return state, h


@dataclass(frozen=True)
class ConditionRecord:
    """A loading condition as solved (the /condition group): mass data and stability."""

    GROUP: ClassVar[str] = "condition"

    draught: float = variable((), "m", "draught at midship")
    trim: float = variable((), "m", "trim, positive by the stern")
    mass: float = variable((), "kg", "mass (given, or the displaced mass)")
    lcg: float = variable((), "m", "longitudinal centre of gravity, from midship, + forward")
    kg: float = variable((), "m", "centre of gravity above base")
    inertia: np.ndarray = variable(("i", "j"), "kg m^2", "inertia tensor about the CG")
    volume: float = variable((), "m^3", "displaced volume")
    displacement: float = variable((), "kg", "displaced mass")
    lcb: float = variable((), "m", "longitudinal centre of buoyancy, from midship, + forward")
    gmt: float = variable((), "m", "transverse metacentric height")
    gml: float = variable((), "m", "longitudinal metacentric height")
    name: str = attribute()
    warnings: tuple[str, ...] = ()
    i: tuple[str, ...] = coordinate(default=("x", "y", "z"))
    j: tuple[str, ...] = coordinate(default=("x", "y", "z"))


def condition_record(
    hull: Hull, condition: LoadingCondition, rho: float, min_gmt: float
) -> ConditionRecord:
    """The condition's state and stability; a warning where GMt is below ``min_gmt``."""
    state, h = ship_state(hull, condition, rho)
    warnings: tuple[str, ...] = ()
    if h.gmt < min_gmt:
        what = (
            "negative: the ship is statically unstable upright (it would heel to an angle "
            "of loll), so the sway, roll and yaw RAOs, computed about the upright, describe "
            "no steady motion; heave and pitch (uncoupled from them on a port/starboard "
            "symmetric hull) are not affected"
            if h.gmt < 0
            else f"below {min_gmt:g} m ([hydrostatics] min_gmt)"
        )
        warnings = (
            f"loading condition '{condition.name}': transverse metacentric height "
            f"GMt = {float(h.gmt):.4g} m is {what}",
        )
    return ConditionRecord(
        draught=condition.draught,
        trim=condition.trim,
        mass=state.mass,
        lcg=state.xg,
        kg=condition.kg,
        inertia=state.inertia,
        volume=float(h.volume),
        displacement=float(h.displacement),
        lcb=float(h.lcb),
        gmt=float(h.gmt),
        gml=float(h.gml),
        name=condition.name,
        warnings=warnings,
    )
