"""Gymnasium environments on terradyn's granular beds (needs gymnasium: terradyn[gym])."""
from __future__ import annotations

ENV_IDS = ("terradyn/SandBot-v0", "terradyn/Swimmer-v0")


def register_envs() -> None:
    """Registers the environments with Gymnasium (done by `import terradyn`; idempotent)."""
    import gymnasium

    for env_id, entry_point in zip(ENV_IDS, ("terradyn.envs.sandbot:SandBotEnv",
                                             "terradyn.envs.swimmer:SwimmerEnv")):
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry_point, max_episode_steps=1000)
