"""The one HDF5 writer and reader of seakeep results.

The writer builds the file in memory and seakeep.io.atomic puts it in place (a temporary file
renamed when complete), so neither an interrupted run nor a full disk leaves a half-written
file. Each group holds its coordinates as HDF5 dimension scales attached to every variable, so
``xarray.open_dataset(path, group=..., engine="h5netcdf")`` reads named dimensions. Complex
data is stored natively (h5py compound r/i). Root attributes carry the version, conventions and
the input files' text and SHA-256.
"""

from __future__ import annotations

import io
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from seakeep import __version__
from seakeep.conventions import PHASE_REFERENCE, TIME_CONVENTION
from seakeep.io.atomic import check_target, write_atomic
from seakeep.model.source import Source


@dataclass(frozen=True)
class Variable:
    dims: tuple[str, ...]
    data: np.ndarray
    units: str = ""
    long_name: str = ""
    attrs: Mapping[str, object] = field(default_factory=dict)


@dataclass(frozen=True)
class Group:
    """One stage's results: coordinates (name -> values, units) and variables on them."""

    name: str
    coords: Mapping[str, tuple[np.ndarray, str]]
    variables: Mapping[str, Variable]
    attrs: Mapping[str, object] = field(default_factory=dict)
    coord_attrs: Mapping[str, Mapping[str, object]] = field(default_factory=dict)
    attr_units: Mapping[str, str] = field(default_factory=dict)  # of numeric attributes


def write_results(
    path: str | Path,
    groups: Iterable[Group],
    *,
    sources: Iterable[Source] = (),
    attrs: Mapping[str, object] | None = None,
) -> Path:
    """Write ``groups`` atomically to ``path``; returns the path.

    The file is built in memory and written by seakeep.io.atomic: HDF5 never writes to disk,
    so a full disk is a clean WriteError (HDF5 crashes closing a file whose writes failed).
    """
    path = Path(path)
    check_target(path)  # before the work of building the file
    write_atomic(path, file_image(groups, sources=sources, attrs=attrs))
    return path


def file_image(
    groups: Iterable[Group],
    *,
    sources: Iterable[Source] = (),
    attrs: Mapping[str, object] | None = None,
) -> bytes:
    """The bytes of the results file of ``groups`` (an HDF5 file built in memory)."""
    # h5py's file-object driver: HDF5 touches no file (the core driver would still open
    # and read a file of the name given), and the bytes are those of the closed file.
    buffer = io.BytesIO()
    with h5py.File(buffer, "w") as f:
        _root_attrs(f, sources, attrs or {})
        for group in groups:
            _write_group(f, group)
    return buffer.getvalue()


def _root_attrs(f: h5py.File, sources: Iterable[Source], attrs: Mapping[str, object]) -> None:
    f.attrs["seakeep_version"] = __version__
    f.attrs["time_convention"] = TIME_CONVENTION
    f.attrs["phase_reference"] = PHASE_REFERENCE
    f.attrs["length_scale"] = 1.0
    for key, value in attrs.items():
        f.attrs[key] = value
    for i, src in enumerate(sources):
        f.attrs[f"input_{i}_name"] = src.path.name
        f.attrs[f"input_{i}_text"] = src.text
        f.attrs[f"input_{i}_sha256"] = src.sha256


def _write_group(f: h5py.File, group: Group) -> None:
    g = f.require_group(group.name)
    for key, value in group.attrs.items():
        g.attrs[key] = value
    for name, (values, units) in group.coords.items():
        values = np.asarray(values)
        if values.dtype.kind in "UO":
            ds = g.create_dataset(name, data=values.astype(object), dtype=h5py.string_dtype())
        else:
            ds = g.create_dataset(name, data=values)
        ds.attrs["units"] = units
        for key, value in group.coord_attrs.get(name, {}).items():
            ds.attrs[key] = value
        ds.make_scale(name)
    for name, var in group.variables.items():
        data = np.asarray(var.data)
        if data.ndim != len(var.dims):
            raise ValueError(f"{group.name}/{name}: {data.ndim}-D data for dims {var.dims}")
        if data.dtype.kind in "UO":
            ds = g.create_dataset(name, data=data.astype(object), dtype=h5py.string_dtype())
        else:
            ds = g.create_dataset(name, data=data)
        ds.attrs["units"] = var.units
        if var.long_name:
            ds.attrs["long_name"] = var.long_name
        for key, value in var.attrs.items():
            ds.attrs[key] = value
        for axis, dim in enumerate(var.dims):
            if dim not in g:
                raise ValueError(f"{group.name}/{name}: no coordinate '{dim}'")
            if g[dim].shape != (data.shape[axis],):
                raise ValueError(
                    f"{group.name}/{name}: axis {axis} has {data.shape[axis]} "
                    f"values, coordinate '{dim}' {g[dim].shape[0]}"
                )
            ds.dims[axis].attach_scale(g[dim])


@dataclass(frozen=True)
class StoredVariable:
    dims: tuple[str, ...]
    data: np.ndarray
    units: object  # the attribute as the file holds it (text in seakeep's files)


Groups = dict[str, dict[str, StoredVariable]]


def read_results(path: str | Path) -> tuple[dict[str, object], Groups]:
    """Root attributes and ``{group: {name: StoredVariable}}`` of a results file."""
    out: dict[str, dict[str, StoredVariable]] = {}
    with h5py.File(path, "r") as f:
        attrs = {k: _plain(v) for k, v in f.attrs.items()}
        for gname, g in f.items():
            if not isinstance(g, h5py.Group):
                continue
            out[gname] = {}
            for name, ds in g.items():
                dims = tuple(d[0].name.rsplit("/", 1)[-1] if len(d) else "" for d in ds.dims)
                data = ds[()]
                if ds.dtype.kind == "O" or h5py.check_string_dtype(ds.dtype):
                    data = np.array(ds.asstr()[()])
                out[gname][name] = StoredVariable(dims, data, _units(g, name, ds))
    return attrs, out


def _units(group: h5py.Group, name: str, ds: h5py.Dataset) -> object:
    """The units attribute, or the distinct units along an axis ("m/m, rad/m per dof")."""
    along = _plain(ds.attrs.get("units_along", ""))
    if not along:
        return _plain(ds.attrs.get("units", ""))
    axis = str(along).split()[0]
    per = group[axis].attrs.get(f"{name}_units") if axis in group else None
    if per is None:
        return f"per {along}"
    distinct = dict.fromkeys(str(_plain(u)) for u in np.asarray(per).ravel())
    return f"{', '.join(distinct)} per {along}"


def _plain(value: object) -> object:
    return value.decode() if isinstance(value, bytes) else value
