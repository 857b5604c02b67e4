"""Per-instance results of the last granular compute of an MjData, through the library's C API."""
from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import Dict, Optional, Union

import mujoco
import numpy as np


@dataclass(frozen=True)
class BodyForce:
    """What the grains applied to one tagged body in the last compute (mj_forward, mj_step)."""

    body: str  #: body name ("" if unnamed)
    body_id: int
    force: np.ndarray  #: (3,) N, world frame, after the passivity rule
    torque: np.ndarray  #: (3,) N m about the body's centre of mass, world frame
    active_elements: int  #: its surface elements that were submerged and leading


@dataclass(frozen=True)
class BedState:
    """One terradyn.granular instance in one MjData."""

    instance: str  #: the instance's name
    bodies: Dict[str, BodyForce]  #: per tagged body, by name (or "body<id>" when unnamed)
    element_count: int  #: surface elements of all tagged geoms
    active_elements: int  #: of them, active in the last compute
    stable_timestep: float  #: estimated largest stable time step, s (inf: no constraint)
    stable_body: Optional[str]  #: the body that sets it
    surface_height: float  #: m


def instances(model: mujoco.MjModel) -> list[int]:
    """Indices of the terradyn.granular instances of `model` (plugin instance ids)."""
    from . import _lib

    return [i for i in range(model.nplugin) if _lib.terradyn_is_instance(model._address, None, i)]


def _instance_id(model: mujoco.MjModel, data: mujoco.MjData,
                 instance: Union[str, int, None]) -> int:
    from . import _lib

    if isinstance(instance, str):
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_PLUGIN, instance)
        if i < 0:
            raise KeyError(f"no plugin instance named '{instance}'")
    elif instance is None:
        found = [i for i in range(model.nplugin)
                 if _lib.terradyn_is_instance(model._address, data._address, i)]
        if len(found) != 1:
            raise ValueError(f"the model has {len(found)} terradyn.granular instances; name one")
        i = int(found[0])
    else:
        i = int(instance)
    if not _lib.terradyn_is_instance(model._address, data._address, i):
        raise ValueError(f"plugin instance {instance!r} is not a terradyn.granular instance")
    return int(i)


def bed_state(model: mujoco.MjModel, data: mujoco.MjData,
              instance: Union[str, int, None] = None) -> BedState:
    """The results of `instance` (its name or index; None: the model's only terradyn instance) in
    `data`, as of the last mj_forward or mj_step. Copies; nothing refers to `data` afterwards."""
    from . import _lib

    i = _instance_id(model, data, instance)
    m, d = model._address, data._address
    bodies = {}
    force, torque = (ctypes.c_double * 3)(), (ctypes.c_double * 3)()
    for slot in range(_lib.terradyn_body_count(m, d, i)):
        body_id = _lib.terradyn_body_id(m, d, i, slot)
        active = _lib.terradyn_body_wrench(m, d, i, slot, force, torque)
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body_id) or ""
        bodies[name or f"body{body_id}"] = BodyForce(name, body_id, np.array(force[:]),
                                                     np.array(torque[:]), int(active))
    stable_body = ctypes.c_int()
    dt = _lib.terradyn_stable_timestep(m, d, i, ctypes.byref(stable_body))
    return BedState(
        instance=mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_PLUGIN, i) or "",
        bodies=bodies,
        element_count=int(_lib.terradyn_element_count(m, d, i)),
        active_elements=int(_lib.terradyn_active_elements(m, d, i)),
        stable_timestep=float(dt),
        stable_body=(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, stable_body.value)
                     if stable_body.value >= 0 else None),
        surface_height=float(_lib.terradyn_surface_height(m, d, i)))
