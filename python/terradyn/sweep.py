"""Parameter sweeps of SandBot walks (volume fraction phi x hip speed omega), run in local
processes (concurrent.futures) or as Ray tasks with the same function, into a resumable CSV."""
from __future__ import annotations

import csv
import os
import sys
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from multiprocessing import get_context
from typing import Any, Iterable, Optional

import mujoco

from . import scene_path

#: The CSV's columns: the grid point, then what the walk gave.
FIELDS = ("phi", "omega", "seconds", "distance", "speed")


def walk(phi: float, omega: float, seconds: float = 2.0) -> dict[str, float]:
    """SandBot (scene_path('sandbot')) on poppy seeds at volume fraction `phi`, its six hips
    driven by a clock at `omega` rad/s (each position servo's target turns at that rate, all
    hips in phase) for `seconds` s from rest: the chassis' forward (+x) travel `distance` (m)
    and mean `speed` (m/s)."""
    import terradyn  # noqa: F401  (loads the plugin in a fresh worker process)

    spec = mujoco.MjSpec.from_file(scene_path("sandbot"))
    bed = spec.plugin("bed")
    bed.config = dict(bed.config, phi=repr(float(phi)))
    m = spec.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    chassis = m.body("sandbot").id
    x0 = float(d.xipos[chassis, 0])
    for _ in range(int(round(seconds / m.opt.timestep))):
        d.ctrl[:] = omega * (d.time + m.opt.timestep)
        mujoco.mj_step(m, d)
    distance = float(d.xipos[chassis, 0]) - x0
    return {"phi": float(phi), "omega": float(omega), "seconds": float(seconds),
            "distance": distance, "speed": distance / seconds}


def _key(phi: float, omega: float, seconds: float) -> tuple[float, float, float]:
    return (float(phi), float(omega), float(seconds))


def read_rows(path: str) -> dict[tuple[float, float, float], dict[str, float]]:
    """The rows already in a sweep's CSV, by (phi, omega, seconds); empty when there is none."""
    rows: dict[tuple[float, float, float], dict[str, float]] = {}
    if not os.path.isfile(path):
        return rows
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            values = {k: float(row[k]) for k in FIELDS}
            rows[_key(values["phi"], values["omega"], values["seconds"])] = values
    return rows


def sweep(phis: Iterable[float], omegas: Iterable[float], csv_path: str, seconds: float = 2.0,
          backend: str = "local", workers: Optional[int] = None,
          progress: bool = True) -> list[dict[str, float]]:
    """Runs `walk` on the grid phis x omegas and returns its rows in grid order (phi-major).

    Each finished walk is appended to `csv_path` at once (columns FIELDS); grid points already
    there (same phi, omega and seconds) are skipped, so a killed sweep resumes where it stopped.
    backend "local": a ProcessPoolExecutor of `workers` processes (default: the CPU count);
    "ray": Ray tasks (ray.init() first, or the sweep starts a default local instance). With
    `progress`, one line per finished walk on stderr: "sweep: done/total ...".
    """
    if backend not in ("local", "ray"):
        raise ValueError(f"backend {backend!r}; accepted: 'local', 'ray'")
    omegas = list(omegas)
    grid = [_key(p, w, seconds) for p in phis for w in omegas]
    done = read_rows(csv_path)
    todo = [k for k in dict.fromkeys(grid) if k not in done]
    total, skipped = len(set(grid)), len(set(grid)) - len(todo)
    new_file = not os.path.isfile(csv_path) or os.path.getsize(csv_path) == 0
    with open(csv_path, "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=FIELDS)
        if new_file:
            writer.writeheader()
            f.flush()

        def record(row: dict[str, float]) -> None:
            writer.writerow({k: repr(row[k]) for k in FIELDS})
            f.flush()
            done[_key(row["phi"], row["omega"], row["seconds"])] = row
            if progress:
                count = sum(k in done for k in set(grid))
                print(f"sweep: {count}/{total} ({skipped} skipped) phi {row['phi']:g} omega "
                      f"{row['omega']:g}: {100 * row['speed']:.1f} cm/s", file=sys.stderr,
                      flush=True)

        if todo and backend == "local":
            with ProcessPoolExecutor(max_workers=workers or os.cpu_count(),
                                     mp_context=get_context("spawn")) as pool:
                pending = {pool.submit(walk, *k) for k in todo}
                while pending:
                    finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for future in finished:
                        record(future.result())
        elif todo:
            import ray

            if not ray.is_initialized():
                ray.init()
            remote: Any = ray.remote(walk)
            refs = [remote.remote(*k) for k in todo]
            while refs:
                finished, refs = ray.wait(refs, num_returns=1)
                for row in ray.get(finished):
                    record(row)
    return [done[k] for k in grid]
