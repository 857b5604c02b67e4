"""add_bed: a granular bed (plugin instance, surface plane, optional floor) on a user's MjSpec."""
from __future__ import annotations

from typing import Iterable, Optional, Sequence, Union

import mujoco

PLUGIN_NAME = "terradyn.granular"

Named = Union[str, "mujoco.MjsBody", "mujoco.MjsGeom"]


def _names(items: Optional[Iterable[Named]], what: str) -> list[str]:
    names = []
    for item in items or []:
        name = item if isinstance(item, str) else item.name
        if not name or any(c.isspace() for c in name):
            raise ValueError(f"add_bed: {what} must have names without blanks to be tagged; "
                             f"got {name!r}")
        names.append(name)
    return names


def _text(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return " ".join(_text(v) for v in value)
    return str(value)


def add_bed(spec: mujoco.MjSpec, *, medium: str, bodies: Optional[Sequence[Named]] = None,
            geoms: Optional[Sequence[Named]] = None, phi: Optional[float] = None,
            model: str = "yield", name: str = "bed", surface: float = 0.0,
            size: Sequence[float] = (2.0, 2.0), floor_depth: Optional[float] = None,
            rgba: Sequence[float] = (0.66, 0.58, 0.46, 0.5), **keys: object) -> mujoco.MjsPlugin:
    """Adds a terradyn.granular bed to `spec` and returns its plugin instance.

    The bed is three things in the world body:

    - the plugin instance `name`, tagging every geom of `bodies` and the `geoms` (names or
      MjsBody / MjsGeom elements with names), with `medium`, `phi`, `model` and any further
      plugin key as a keyword (`element_size=0.005`, `static_support=False`, ...; values are
      written as MJCF text: bools as true/false, sequences blank-separated);
    - the visual plane `<name>_surface` at height `surface`, half-size `size` (m), whose geom is
      the instance's `surface`: contype and conaffinity 0, so that no geom, tagged or not, can
      collide with it (the tagged geoms feel granular forces instead of a rigid contact);
    - with `floor_depth` (m), a rigid floor `<name>_floor`, a box whose top lies that far below
      the surface, colliding as MuJoCo's defaults do (contype 1, conaffinity 1).

    Bad keys or values are refused when the spec compiles, with the plugin's message naming the
    instance, the key, the value and what is accepted (a ValueError from spec.compile()).
    """
    tagged_bodies, tagged_geoms = _names(bodies, "bodies"), _names(geoms, "geoms")
    if not tagged_bodies and not tagged_geoms:
        raise ValueError("add_bed: tag at least one body or geom (bodies=[...] or geoms=[...])")
    if len(size) != 2:
        raise ValueError(f"add_bed: size is the plane's two half-sizes, got {size!r}")
    config: dict[str, object] = {"medium": medium, "model": model,
                                 "surface": f"{name}_surface"}
    if phi is not None:
        config["phi"] = phi
    if tagged_bodies:
        config["bodies"] = tagged_bodies
    if tagged_geoms:
        config["geoms"] = tagged_geoms
    for key, value in keys.items():
        if key in config or key == "surface":
            raise ValueError(f"add_bed: key '{key}' is set by add_bed's own argument")
        config[key] = value

    world = spec.worldbody
    world.add_geom(name=f"{name}_surface", type=mujoco.mjtGeom.mjGEOM_PLANE,
                   pos=[0, 0, surface], size=[size[0], size[1], 0.01], rgba=list(rgba),
                   contype=0, conaffinity=0)
    if floor_depth is not None:
        if not floor_depth > 0:
            raise ValueError(f"add_bed: floor_depth must be > 0 m, got {floor_depth!r}")
        world.add_geom(name=f"{name}_floor", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[0, 0, surface - floor_depth - 0.01],
                       size=[size[0], size[1], 0.01], rgba=[0.36, 0.31, 0.24, 1])
    if not any(p.name == PLUGIN_NAME for p in spec.plugins if p.plugin_name == PLUGIN_NAME):
        spec.activate_plugin(PLUGIN_NAME)
    plugin = spec.add_plugin(name=name, plugin_name=PLUGIN_NAME, active=True)
    plugin.config = {key: _text(value) for key, value in config.items()}
    return plugin
