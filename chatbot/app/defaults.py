"""The table robochat starts on when none is given (the generator is one of world.generate.GENERATORS)."""

DEFAULT_GENERATOR = "tabletop"  # blocks beside household objects: words for both grounders, and duplicates to ask about
DEFAULT_SEED = 3
DEFAULT_N_OBJECTS = 10

__all__ = ["DEFAULT_GENERATOR", "DEFAULT_SEED", "DEFAULT_N_OBJECTS"]
