"""What terradyn's Gymnasium environments share: a MuJoCo model on a granular bed, stepped
frame_skip times per action, seeded resets, rgb_array rendering through mujoco.Renderer from a
camera tracking one body (MUJOCO_GL=egl off-screen), Gymnasium's MuJoCo conventions."""
from __future__ import annotations

from typing import Any, Optional

import gymnasium
import mujoco
import numpy as np

from .. import scene_path


def load_scene(name: str, **config: object) -> mujoco.MjModel:
    """A shipped scene with some keys of its instance "bed" replaced (values as MJCF text)."""
    spec = mujoco.MjSpec.from_file(scene_path(name))
    bed = spec.plugin("bed")
    bed.config = dict(bed.config, **{k: str(v) for k, v in config.items()})
    return spec.compile()


class BedEnv(gymnasium.Env):
    """Subclasses set the spaces and implement _apply (one substep's controls), _obs and
    _reward; `body` is the body whose +x speed they reward and that the camera tracks."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(self, model: mujoco.MjModel, body: str, frame_skip: int,
                 reset_noise_scale: float, render_mode: Optional[str], width: int, height: int,
                 camera_distance: float) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}; accepted: None, 'rgb_array'")
        self.model = model
        self.data = mujoco.MjData(model)
        self.frame_skip = int(frame_skip)
        self.reset_noise_scale = float(reset_noise_scale)
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.camera_distance = float(camera_distance)
        self.dt = model.opt.timestep * self.frame_skip
        self.metadata = dict(self.metadata, render_fps=int(round(1 / self.dt)))
        self._body = model.body(body).id
        self._renderer: Optional[mujoco.Renderer] = None

    def _x(self) -> float:
        return float(self.data.xipos[self._body, 0])

    def _reset_noise(self) -> None:
        """Uniform noise on the joints' positions and velocities (not the free joint's)."""

    def _apply(self, action: np.ndarray) -> None:
        raise NotImplementedError

    def _obs(self) -> np.ndarray:
        raise NotImplementedError

    def _ctrl_cost(self, action: np.ndarray) -> float:
        raise NotImplementedError

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[dict[str, Any]] = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        self._reset_noise()
        mujoco.mj_forward(self.model, self.data)
        return self._obs(), {"x": self._x()}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        x0 = self._x()
        for _ in range(self.frame_skip):
            self._apply(a)
            mujoco.mj_step(self.model, self.data)
        x1 = self._x()
        forward = (x1 - x0) / self.dt
        ctrl_cost = self._ctrl_cost(a)
        obs = self._obs()
        terminated = not bool(np.all(np.isfinite(obs)))
        if terminated:
            obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
        info = {"x": x1, "forward_speed": forward, "ctrl_cost": ctrl_cost}
        return obs, forward - ctrl_cost, terminated, False, info

    def render(self) -> Optional[np.ndarray]:
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, height=self.height, width=self.width)
        camera = mujoco.MjvCamera()
        mujoco.mjv_defaultFreeCamera(self.model, camera)
        camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        camera.trackbodyid = self._body
        camera.distance = self.camera_distance
        self._renderer.update_scene(self.data, camera)
        return np.asarray(self._renderer.render())

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
