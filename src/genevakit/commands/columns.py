"""Columns of the commands' CSV files in one angular unit family: deg, deg/s, deg/s², deg/s³.

The library keeps SI and radians inside (``wheel_speed_rad_s``); a file a person reads gives
every angle, angular speed, acceleration and jerk in degrees, the unit in each column's name.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

#: Name endings in radians and their degree counterparts (longest first).
RAD_TO_DEG: tuple[tuple[str, str], ...] = (
    ("_rad_s3", "_deg_s3"), ("_rad_s2", "_deg_s2"), ("_rad_s", "_deg_s"), ("_rad", "_deg"),
)


def in_degrees(columns: Mapping[str, Sequence[Any] | np.ndarray]) -> dict[str, Any]:
    """``columns`` with every radian column in degrees, renamed to its degree unit.

    Parameters
    ----------
    columns : Mapping[str, sequence or numpy.ndarray]
        Column name (unit in the name: ``_rad``, ``_rad_s``, ``_rad_s2``, ``_rad_s3``) to
        values; the order is kept.

    Returns
    -------
    dict of str to Any
        The columns with ``wheel_speed_rad_s`` [rad/s] as ``wheel_speed_deg_s`` [deg/s] and so
        on; a radian column whose degree twin is already there is left out (the same quantity
        once); other columns unchanged.
    """
    out: dict[str, Any] = {}
    for name, values in columns.items():
        twin = degree_name(name)
        if twin == name:
            out[name] = values
        elif twin not in columns:
            out[twin] = np.degrees(np.asarray(values, dtype=float))
    return out


def degree_name(name: str) -> str:
    """The name of a column in degrees: ``wheel_speed_rad_s`` -> ``wheel_speed_deg_s``.

    Parameters
    ----------
    name : str
        A column name, its unit at the end.

    Returns
    -------
    str
        The name with its radian unit (``_rad``, ``_rad_s``, ``_rad_s2``, ``_rad_s3``)
        replaced by the degree one; any other name unchanged.
    """
    for rad, deg in RAD_TO_DEG:
        if name.endswith(rad):
            return name[: -len(rad)] + deg
    return name


def described_in_degrees(descriptions: Mapping[str, str]) -> dict[str, str]:
    """The descriptions of columns (name -> text) under the names :func:`in_degrees` gives.

    Parameters
    ----------
    descriptions : Mapping[str, str]
        Column name to its description, e.g. :data:`genevakit.dynamics.result.COLUMNS`.

    Returns
    -------
    dict of str to str
        The same descriptions keyed by the columns' degree names, a radian column whose
        degree twin is described too left out (as :func:`in_degrees` leaves it out).
    """
    return {degree_name(k): v for k, v in descriptions.items()
            if degree_name(k) == k or degree_name(k) not in descriptions}
