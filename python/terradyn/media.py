"""The medium presets of the plugin, read from the library (plugin/core/medium.cc), not retyped."""
from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass, field
from typing import Optional, Tuple


@dataclass(frozen=True)
class Coefficients:
    """A medium's yield-law coefficients at one volume fraction (SI units)."""

    alpha_p: float  #: N/m^3: horizontal plate pushed down, F_p = alpha_p A z
    alpha_d: float  #: N/m^3: vertical plate dragged sideways, F_d = alpha_d w z^2
    alpha_up: float  #: N/m^3: horizontal plate pulled up, per area and depth
    friction: float  #: intruder-grain friction coefficient
    bulk_density: float  #: kg/m^3, of the dynamic (inertial) term


@dataclass(frozen=True)
class Medium:
    """A medium preset: its name (the plugin's `medium` key), description and phi range."""

    name: str
    description: str
    #: (phi_min, phi_max) accepted by the `phi` key, or None for a preset with one state (which
    #: refuses `phi`).
    phi_range: Optional[Tuple[float, float]]
    _index: int = field(repr=False, compare=False)

    def coefficients(self, phi: Optional[float] = None) -> Coefficients:
        """The coefficients at volume fraction `phi` (required for, and only for, presets with a
        phi range; ValueError outside it)."""
        from . import _lib  # the library, loaded by the package's import

        if (phi is None) != (self.phi_range is None):
            raise ValueError(f"medium '{self.name}': phi is "
                             + ("required" if self.phi_range else "refused (one state)"))
        out = (ctypes.c_double * 5)()
        if _lib.terradyn_medium_coefficients(self._index, 0.0 if phi is None else phi, out) != 0:
            raise ValueError(f"medium '{self.name}': phi = {phi} is outside {self.phi_range}")
        return Coefficients(*out)


def read_media(lib: ctypes.CDLL) -> dict[str, Medium]:
    media = {}
    for i in range(lib.terradyn_medium_count()):
        lo, hi = ctypes.c_double(), ctypes.c_double()
        dependent = lib.terradyn_medium_phi_range(i, ctypes.byref(lo), ctypes.byref(hi))
        name = lib.terradyn_medium_name(i).decode()
        phi_range = (lo.value, hi.value) if dependent == 1 else None
        assert phi_range is None or not math.isnan(lo.value)
        media[name] = Medium(name, lib.terradyn_medium_description(i).decode(), phi_range, i)
    return media
