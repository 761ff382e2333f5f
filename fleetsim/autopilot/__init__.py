"""The autopilot: robots drive to random goals in their rooms on paths planned with A*."""
