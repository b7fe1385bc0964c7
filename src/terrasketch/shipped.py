"""The models that ship with the package, found by name (importing no torch: the CLI lists
them in its help)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

#: the default model: what ``TerrainPipeline.from_pretrained()`` loads
SHIPPED = "spatial-128"


def shipped_model_dir(name: str = SHIPPED) -> Path:
    """The folder of a model that ships with the package (default: the default model)."""
    return Path(str(resources.files("terrasketch").joinpath("weights", name)))


def shipped_models() -> list[str]:
    """The names of the models that ship with the package, sorted."""
    weights = resources.files("terrasketch").joinpath("weights")
    return sorted(p.name for p in weights.iterdir() if p.joinpath("pipeline.json").is_file())


def model_folder(spec: str | Path) -> Path:
    """A model folder given as a path, or by the name of a model that ships with the package
    (a path that exists wins)."""
    folder = Path(spec)
    if not folder.exists() and shipped_model_dir(str(spec)).is_dir():
        return shipped_model_dir(str(spec))
    return folder
