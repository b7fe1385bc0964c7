"""The shipped training configs (one JSON file per config, named by the file)."""

from importlib import resources


def shipped_configs() -> list[str]:
    """The names of the configs in this package (importing no training code)."""
    return sorted(p.name[:-5] for p in resources.files(__name__).iterdir() if p.name.endswith(".json"))
