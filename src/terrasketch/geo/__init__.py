"""Elevation rasters in and out: the :class:`Dem` value type, readers, writers, and patch
windows (windows in spatial blocks, crops, resampling).

This package is the only place that imports rasterio.
"""

from terrasketch.geo.dem import Dem, Georef, ground_pixel_size
from terrasketch.geo.io import RASTER_SUFFIXES, read_dem, read_dem_bytes, write_geotiff

__all__ = ["Dem", "Georef", "ground_pixel_size", "read_dem", "read_dem_bytes", "write_geotiff", "RASTER_SUFFIXES"]
