"""terradyn/SandBot-v0: SandBot (the seed paper's six-legged RHex-class robot, models/sandbot.xml)
walking on poppy seeds (scenes/sandbot.xml), with Gymnasium's MuJoCo conventions.

Action: the six hip speeds, each in [-1, 1] times `max_hip_speed` (rad/s), in the order of the
scene's actuators (hip_L1, hip_R2, hip_L3 | hip_R1, hip_L2, hip_R3: the two tripods). Each hip's
position servo tracks a target angle that the action turns at that speed (ctrl = target +
kv/kp * speed, as terradyn_sandbot's clock drives it), so a constant action walks.

Observation (35): chassis height and orientation (quaternion), sin and cos of the six hip
angles, the 12 velocities (qvel), and the six servos' tracking errors (target - angle).

Reward: forward speed of the chassis (+x, m/s, over the step) - ctrl_cost_weight * |action|^2.
Terminated when the state is not finite; truncated by the TimeLimit of the registration (1000
steps of frame_skip * 1 ms = 10 s by default). reset(seed=...) is deterministic: the hip angles
and velocities start with uniform noise of reset_noise_scale from the generator seeded there.
"""
from __future__ import annotations

from typing import Any, Optional

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

from .. import scene_path


class SandBotEnv(gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(self, phi: float = 0.60, frame_skip: int = 20, max_hip_speed: float = 30.0,
                 ctrl_cost_weight: float = 0.01, reset_noise_scale: float = 0.05,
                 render_mode: Optional[str] = None, width: int = 480, height: int = 360,
                 model: Optional[mujoco.MjModel] = None) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}; accepted: None, 'rgb_array'")
        if model is None:
            spec = mujoco.MjSpec.from_file(scene_path("sandbot"))
            spec.plugin("bed").config = dict(spec.plugin("bed").config, phi=repr(float(phi)))
            model = spec.compile()
        self.model = model
        self.data = mujoco.MjData(self.model)
        self.frame_skip = int(frame_skip)
        self.max_hip_speed = float(max_hip_speed)
        self.ctrl_cost_weight = float(ctrl_cost_weight)
        self.reset_noise_scale = float(reset_noise_scale)
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self._renderer: Optional[mujoco.Renderer] = None
        self.metadata = dict(self.metadata,
                             render_fps=int(round(1 / (self.model.opt.timestep * frame_skip))))
        m = self.model
        self._hip_qpos = np.array([m.jnt_qposadr[m.actuator_trnid[a, 0]] for a in range(m.nu)])
        self._hip_dof = np.array([m.jnt_dofadr[m.actuator_trnid[a, 0]] for a in range(m.nu)])
        # kv / kp of each position servo (gainprm[0] = kp, biasprm[2] = -kv).
        self._lead = np.array([-m.actuator_biasprm[a, 2] / m.actuator_gainprm[a, 0]
                               for a in range(m.nu)])
        self._chassis = m.body("sandbot").id
        self._target = np.zeros(m.nu)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(m.nu,), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(5 + 3 * m.nu + m.nv,),
                                            dtype=np.float64)

    def _obs(self) -> np.ndarray:
        d = self.data
        hips = d.qpos[self._hip_qpos]
        return np.concatenate([d.qpos[2:7], np.sin(hips), np.cos(hips), d.qvel,
                               self._target - hips])

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[dict[str, Any]] = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        s = self.reset_noise_scale
        n = self.model.nu
        self.data.qpos[self._hip_qpos] += self.np_random.uniform(-s, s, n)
        self.data.qvel[self._hip_dof] += self.np_random.uniform(-s, s, n)
        self._target = self.data.qpos[self._hip_qpos].copy()
        self.data.ctrl[:] = self._target
        mujoco.mj_forward(self.model, self.data)
        return self._obs(), {"x": float(self.data.xipos[self._chassis, 0])}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        speed = a * self.max_hip_speed
        x0 = float(self.data.xipos[self._chassis, 0])
        dt = self.model.opt.timestep
        for _ in range(self.frame_skip):
            self._target += speed * dt
            self.data.ctrl[:] = self._target + self._lead * speed
            mujoco.mj_step(self.model, self.data)
        x1 = float(self.data.xipos[self._chassis, 0])
        forward = (x1 - x0) / (dt * self.frame_skip)
        ctrl_cost = self.ctrl_cost_weight * float(np.sum(a * a))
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
        camera.trackbodyid = self._chassis
        camera.distance = 0.9
        self._renderer.update_scene(self.data, camera)
        return self._renderer.render()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
