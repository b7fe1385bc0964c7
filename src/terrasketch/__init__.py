"""terrasketch: realistic terrain (DEMs) from rough topographic sketches.

Data flows one way: ``geo`` (raster files -> :class:`~terrasketch.geo.Dem`) ->
``sketch`` (DEM -> topographic map) -> ``data`` (datasets) -> models -> pipeline -> CLI.
"""

from terrasketch.errors import TerrasketchError

__version__ = "0.1.0"
__all__ = ["TerrasketchError", "__version__"]
