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
steps of frame_skip * 1 ms = 20 s by default). reset(seed=...) is deterministic: the hip angles
and velocities start with uniform noise of reset_noise_scale from the generator seeded there.
"""
from __future__ import annotations

from typing import Optional

import mujoco
import numpy as np
from gymnasium import spaces

from .base import BedEnv, load_scene


class SandBotEnv(BedEnv):
    def __init__(self, phi: float = 0.60, frame_skip: int = 20, max_hip_speed: float = 30.0,
                 ctrl_cost_weight: float = 0.01, reset_noise_scale: float = 0.05,
                 render_mode: Optional[str] = None, width: int = 480, height: int = 360,
                 model: Optional[mujoco.MjModel] = None) -> None:
        model = model if model is not None else load_scene("sandbot", phi=repr(float(phi)))
        super().__init__(model, "sandbot", frame_skip, reset_noise_scale, render_mode, width,
                         height, camera_distance=0.9)
        m = self.model
        self.max_hip_speed = float(max_hip_speed)
        self.ctrl_cost_weight = float(ctrl_cost_weight)
        self._hip_qpos = np.array([m.jnt_qposadr[m.actuator_trnid[a, 0]] for a in range(m.nu)])
        self._hip_dof = np.array([m.jnt_dofadr[m.actuator_trnid[a, 0]] for a in range(m.nu)])
        # kv / kp of each position servo (gainprm[0] = kp, biasprm[2] = -kv).
        self._lead = np.array([-m.actuator_biasprm[a, 2] / m.actuator_gainprm[a, 0]
                               for a in range(m.nu)])
        self._target = np.zeros(m.nu)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(m.nu,), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(5 + 3 * m.nu + m.nv,),
                                            dtype=np.float64)

    def _reset_noise(self) -> None:
        s, n = self.reset_noise_scale, self.model.nu
        self.data.qpos[self._hip_qpos] += self.np_random.uniform(-s, s, n)
        self.data.qvel[self._hip_dof] += self.np_random.uniform(-s, s, n)
        self._target = self.data.qpos[self._hip_qpos].copy()
        self.data.ctrl[:] = self._target

    def _apply(self, action: np.ndarray) -> None:
        speed = action * self.max_hip_speed
        self._target += speed * self.model.opt.timestep
        self.data.ctrl[:] = self._target + self._lead * speed

    def _ctrl_cost(self, action: np.ndarray) -> float:
        return self.ctrl_cost_weight * float(np.sum(action * action))

    def _obs(self) -> np.ndarray:
        d = self.data
        hips = d.qpos[self._hip_qpos]
        return np.concatenate([d.qpos[2:7], np.sin(hips), np.cos(hips), d.qvel,
                               self._target - hips])
