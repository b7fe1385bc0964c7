"""terrasketch: realistic terrain (DEMs) from rough topographic sketches.

Data flows one way: ``geo`` (raster files -> :class:`~terrasketch.geo.Dem`) ->
``sketch`` (DEM -> topographic map) -> ``data`` (datasets) -> models -> pipeline -> CLI.
"""

from terrasketch.errors import TerrasketchError

__version__ = "0.1.0"
__all__ = ["TerrasketchError", "TerrainPipeline", "__version__"]


def __getattr__(name):
    # torch is imported only when the pipeline is used, so light commands start fast
    if name == "TerrainPipeline":
        from terrasketch.pipeline import TerrainPipeline
        return TerrainPipeline
    raise AttributeError(f"module 'terrasketch' has no attribute {name!r}")
