"""Fleet environments: PettingZoo ``fleet_v0`` and Gymnasium ``fleetsim/Fleet-v0``."""


def register_envs() -> None:
    """Register ``fleetsim/Fleet-v0`` with Gymnasium (idempotent; Gymnasium 1.x reads no
    plugin entry points, so ``import fleetsim`` calls this)."""
    from gymnasium.envs.registration import register, registry
    if "fleetsim/Fleet-v0" not in registry:
        register(id="fleetsim/Fleet-v0", entry_point="fleetsim.envs.fleet_gym:FleetEnv", max_episode_steps=500)
