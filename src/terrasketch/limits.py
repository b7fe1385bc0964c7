"""Every size limit and range the library, the CLI and the app share, in one place (the page
reads those it needs from ``/api/info``)."""

#: Largest raster side read from a file (GeoTIFF, .hgt, heightmaps): a 2.3 GB float32 array.
MAX_RASTER_SIDE = 65536
#: Largest map side, and largest upload side in the app (maps and DEMs alike).
MAX_MAP_SIDE = 4096
#: Largest side an export may be resampled to (``--size``).
MAX_EXPORT_SIDE = 16384
#: Largest canvas the app offers.
MAX_CANVAS = 2048
#: Vertical exaggeration: the range of the app's slider, and the cap of the automatic choice
#: (true scale unless the relief would look flat, then just enough to read it) in the app's
#: 3D view and in hillshades.
MIN_EXAGGERATION, MAX_EXAGGERATION = 1.0, 10.0
