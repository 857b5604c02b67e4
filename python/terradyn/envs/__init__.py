"""Gymnasium environments on terradyn's granular beds (needs gymnasium: terradyn[gym])."""
from __future__ import annotations

ENV_IDS = ("terradyn/SandBot-v0",)


def register_envs() -> None:
    """Registers terradyn/SandBot-v0 with Gymnasium (done by `import terradyn`; idempotent)."""
    import gymnasium

    if "terradyn/SandBot-v0" not in gymnasium.registry:
        gymnasium.register(id="terradyn/SandBot-v0",
                           entry_point="terradyn.envs.sandbot:SandBotEnv",
                           max_episode_steps=1000)
