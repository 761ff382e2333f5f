"""Pictures and animations of worlds, fleets and runs (matplotlib, Pillow; headless)."""
