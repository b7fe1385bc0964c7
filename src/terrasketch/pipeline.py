"""The inference API: load a trained model once, then generate terrain from maps.

    from terrasketch import TerrainPipeline
    pipe = TerrainPipeline.from_pretrained()          # the shipped model, or a folder
    result = pipe.generate("sketch.png")             # z = mu: the same map, the same terrain
    dem = result.to_dem(min_elevation=200, max_elevation=2400, pixel_size=30)
    variants = pipe.variants("sketch.png", n=6, seed=1)   # = samples(map, [1, 2, ... 6])

One sampling rule everywhere (the CLI, the app, Python): the terrain of ``(map, seed,
temperature)`` is ``decode(mu + temperature * sigma * eps(seed))``, with ``eps(seed)`` the
standard normal draw of that seed in the latent's shape; ``seed=None`` is ``z = mu``.
``variants(map, n, T, seed)`` is ``samples(map, [seed, seed + 1, ...], T)``, and each sample
equals ``generate(map, seed=s, temperature=T)`` bit for bit, at any map size.
``interpolate`` mixes the means, ``z = g*mu_a + (1-g)*mu_b``.

The model's kind (:mod:`terrasketch.kinds`) supplies the networks behind this; the pipeline
is the same for all of them. Fully convolutional kinds (the default) run any map in one
pass at its own scale; patch kinds (the paper's) resize maps up to one patch and tile
larger ones (:mod:`terrasketch.mosaic`). Every terrain comes back spanning exactly 0..1
(the kind's ``finish``), so ``to_dem`` / ``metres`` give exactly the elevation range asked for.
"""

from __future__ import annotations

import hashlib
import math
import threading
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import torch
from affine import Affine

from terrasketch.arrays import minmax01, resize_cells
from terrasketch.errors import TerrasketchError
from terrasketch.geo import Dem, Georef
from terrasketch.kinds import BUILTIN, get_kind
from terrasketch.kinds.base import Runtime
from terrasketch.kinds.classical import builtin_info
from terrasketch.models import load_model
from terrasketch.models.io import read_pipeline_info
from terrasketch.mosaic import TileParams, band_anchor, blend_anchor, generate_tiled
from terrasketch.shipped import model_folder, shipped_model_dir, shipped_models
from terrasketch.sketch.drawing import load_map, resize_map

#: the side (px) at most that ``even_gammas`` probes an interpolation at, and the least
PROBE_SIZE, PROBE_MIN = 128, 16
#: interpolation endpoints whose normalisation is kept: at most this many maps, and fewer
#: when they would take more memory (two 4096 px maps fill it)
OFFSETS_KEPT, OFFSETS_MAX_BYTES = 8, 128 * 2 ** 20


@dataclass
class TerrainResult:
    """One generated terrain."""

    height: np.ndarray          # float32, the input map's size, min-max normalised to 0..1
    reconstruction: np.ndarray | None  # HxWx3 uint8: the model's version of the map (if it has one)
    z: np.ndarray | None        # the latent used (None without a latent space or for tiled maps)
    default_relief: float       # metres spanned by 0..1 unless told otherwise
    default_pixel_size: float   # ground metres per pixel unless told otherwise

    def metres(self, min_elevation: float = 0.0, max_elevation: float | None = None) -> np.ndarray:
        """Heights in metres: ``min_elevation`` at the lowest point, ``max_elevation`` at the
        highest."""
        top = min_elevation + self.default_relief if max_elevation is None else max_elevation
        if top <= min_elevation:
            raise TerrasketchError(f"the maximum elevation ({top}) must be above the minimum "
                                   f"({min_elevation})")
        return (min_elevation + self.height.astype(np.float64) * (top - min_elevation)).astype(np.float32)

    def to_dem(self, min_elevation: float = 0.0, max_elevation: float | None = None,
               pixel_size: float | None = None, name: str = "generated", georef: Georef | None = None) -> Dem:
        """Float32 metres: on a local grid (no CRS) with ``pixel_size`` metres per pixel, or
        where ``georef`` puts the map's grid (its CRS and transform; the pixel size follows:
        ``georef_over(dem, shape)`` places a map made from a real DEM where that DEM was)."""
        if georef is not None:
            if pixel_size is not None:
                raise TerrasketchError("give a pixel size or a georeference, not both: the georeference sets it")
            return Dem.from_array(self.metres(min_elevation, max_elevation), transform=georef.transform,
                                  crs=georef.crs, name=name)
        px = self.default_pixel_size if pixel_size is None else float(pixel_size)
        if px <= 0:
            raise TerrasketchError(f"the pixel size must be positive, not {px}")
        return Dem.from_array(self.metres(min_elevation, max_elevation),
                              transform=Affine(px, 0, 0, 0, -px, 0), pixel_size=px, name=name)


def _pixel_size(pixel_size) -> float:
    """A ground pixel size asked for, as positive metres (a clear error otherwise)."""
    try:
        px = float(pixel_size)
    except (TypeError, ValueError):
        raise TerrasketchError(f"the pixel size must be a number of metres, not {pixel_size!r}") from None
    if not (px > 0 and math.isfinite(px)):
        raise TerrasketchError(f"the pixel size must be positive metres, not {pixel_size}")
    return px


def eps(seed: int, shape: Sequence[int]) -> torch.Tensor:
    """The standard normal draw of a seed in a latent's shape (no batch dimension)."""
    return torch.randn(tuple(shape), generator=torch.Generator().manual_seed(int(seed)))


def _check_temperature(temperature: float) -> None:
    if not np.isfinite(temperature) or temperature < 0:
        raise TerrasketchError(f"the temperature must be >= 0, not {temperature}")


def frame_changes(frames: Sequence[np.ndarray]) -> np.ndarray:
    """The RMS change between consecutive frames of an interpolation."""
    return np.array([np.sqrt(np.mean((np.asarray(x, np.float64) - y) ** 2)) for x, y in zip(frames, frames[1:])])


def evenness(frames: Sequence[np.ndarray]) -> float:
    """The largest RMS change between consecutive frames over the mean one (1: perfectly even)."""
    steps = frame_changes(frames)
    return float(steps.max() / max(steps.mean(), 1e-12))


class TerrainPipeline:
    """A loaded model: ``generate``, ``samples``, ``variants``, ``interpolate``, ``encode``,
    ``decode``."""

    def __init__(self, runtime, info: dict, folder: Path | None = None):
        self.runtime = runtime
        self.info = info
        self.kind = info["kind"]
        self.folder = folder
        self.size = runtime.size
        self.bands = runtime.bands
        dem = info.get("dem", {})
        self.default_relief = float(dem.get("typical_relief_m") or 1000.0)
        self.default_pixel_size = float(dem.get("typical_pixel_size_m") or 30.0)
        self._offsets: OrderedDict = OrderedDict()   # interpolation endpoints (interpolate)
        self._offsets_lock = threading.Lock()

    @property
    def latent(self) -> bool:
        """Whether this model has a latent space (variants, interpolation)."""
        return self.runtime.latent

    @classmethod
    def from_pretrained(cls, folder: str | Path | None = None, device: str = "cpu") -> "TerrainPipeline":
        """Load the shipped model (``folder=None``), a model folder written by training, a
        model that ships with the package by name (``"spatial-128-teacher"``), or a built-in
        classical kind by name (``"contour"``, ``"band_blur"``)."""
        from terrasketch.train.loop import resolve_device
        dev = resolve_device(device)
        if isinstance(folder, str) and folder in BUILTIN and not Path(folder).exists():
            return cls.classical(folder)
        folder = shipped_model_dir() if folder is None else model_folder(folder)
        if not folder.exists():
            raise TerrasketchError(f"{folder}: no such model folder; the models that ship with terrasketch are "
                                   f"{', '.join(shipped_models())}, and the classical surfaces {', '.join(BUILTIN)}")
        info = read_pipeline_info(folder)
        kind = get_kind(info["kind"])
        missing = [p for p in kind.parts if p not in info.get("stages", [])]
        if missing:
            raise TerrasketchError(f"{folder} is not fully trained yet (missing: {', '.join(missing)})")
        runtime = kind.runtime({p: load_model(folder / p) for p in kind.parts}, info).to(dev)
        return cls(runtime, info, folder)

    @classmethod
    def classical(cls, kind: str, size: int = 128) -> "TerrainPipeline":
        """A built-in classical kind (``"contour"``, ``"band_blur"``, ``"contour_strokes"``)
        working at ``size`` px."""
        info = builtin_info(kind, size)
        return cls(get_kind(kind).runtime({}, info), info, None)

    # ---------------------------------------------------------------- building blocks

    def prepare(self, topo) -> np.ndarray:
        """A map (path, PIL image, array) as the model reads it."""
        return self.runtime.prepare(load_map(topo))

    def _need_latent(self) -> None:
        if not self.latent:
            raise TerrasketchError(f"this model ({self.kind}) has no latent space: no variants, "
                                   "interpolation or encoding")

    def _at_shape(self, h: torch.Tensor | np.ndarray, shape, recon=None):
        """A raw height (and map) at the map's shape: cropped (one-pass models pad) or resized
        (patch models)."""
        h = np.asarray(h.cpu() if torch.is_tensor(h) else h, np.float32)
        m = self.runtime.margin
        if recon is not None:
            recon = recon[m:m + shape[0], m:m + shape[1]] if self.runtime.fully_convolutional else recon
        if self.runtime.fully_convolutional:
            h = h[m:m + shape[0], m:m + shape[1]]
        elif h.shape != tuple(shape):
            h = resize_cells(h, *shape)
        return h, recon

    def _result(self, h: torch.Tensor | np.ndarray, shape, recon=None, z=None, blended: bool = False,
                pixel_size: float | None = None) -> TerrainResult:
        """A result at the map's shape, normalised by the kind's ``finish``; its pixel size the
        one it was made for (default: the model's typical one)."""
        h, recon = self._at_shape(h, shape, recon)
        zz = None if z is None else np.asarray(z.cpu()).copy()
        return TerrainResult(self.runtime.finish(h, recon, blended, **self._finish_kw(pixel_size)), recon, zz,
                             self.default_relief,
                             self._pixel_size_or_typical(pixel_size))

    def _pixel_size_or_typical(self, pixel_size) -> float:
        """A pixel size as given (checked), or the model's typical one for None."""
        return self.default_pixel_size if pixel_size is None else _pixel_size(pixel_size)

    def texture(self, pixel_size: float | None = None) -> float:
        """How strong the noise the model's generator reads is on a map of this ground pixel
        size (metres per pixel; None: the model's typical size): 1 as the model was trained,
        0 none. Models whose folder gives no rule (``texture_by_pixel_size`` in
        ``pipeline.json``) are always at 1, and so is the default model, which smooths its
        terrain on fine pixels instead (:meth:`smoothing`; docs/results.md); a rule without
        smoothing fades the noise out from its ``full_at_m`` to its ``none_at_m``."""
        px = self._pixel_size_or_typical(pixel_size)
        rule = getattr(self.runtime, "texture", None)
        return 1.0 if rule is None else float(rule(px))

    def smoothing(self, pixel_size: float | None = None) -> float:
        """The sigma (px) by which the model smooths a terrain of this ground pixel size (None:
        the model's typical size) instead of fading its noise: 0 for models whose folder says
        nothing of it. The default model keeps its noise as trained and smooths terrains
        finer than 500 m pixels, by 0.55 px at 100 m and finer (docs/results.md)."""
        px = self._pixel_size_or_typical(pixel_size)
        rule = getattr(self.runtime, "smoothing", None)
        return 0.0 if rule is None else float(rule(px))

    def _finish_kw(self, pixel_size: float | None) -> dict:
        """The runtime's ``finish`` keywords for a terrain of this pixel size: empty where it
        is not smoothed (so other kinds finish as they always did)."""
        sigma = self.smoothing(pixel_size)
        return {"smooth": sigma} if sigma > 0 else {}

    def _ranges_kw(self, prepared: Sequence[np.ndarray]) -> dict:
        """The runtime's ``ranges`` keyword for latents of these prepared maps: the bands each
        drew, which their decoded maps keep to (empty for kinds without it)."""
        rule = getattr(self.runtime, "band_ranges", None)
        return {} if rule is None else {"ranges": rule(prepared)}

    def _decode_kw(self, pixel_sizes: Sequence[float | None]) -> dict:
        """The runtime's ``texture`` keyword for maps of these pixel sizes: empty where every
        strength is 1 (so models without the rule, and maps at the typical size, decode as
        they always did)."""
        t = [self.texture(p) for p in pixel_sizes]
        return {} if all(v == 1.0 for v in t) else {"texture": t}

    def tiles(self, shape: tuple[int, int]) -> bool:
        """Whether a map of this shape is made from tiles (patch models only: larger than the
        patch, and at least a patch on each side)."""
        return (not self.runtime.fully_convolutional and max(shape) > self.size
                and min(shape) >= self.size)

    @torch.inference_mode()
    def heights(self, maps: Sequence[np.ndarray], reconstructions: bool = False,
                pixel_sizes: Sequence[float | None] | None = None):
        """Batch authoring for prepared maps of one size (``N x H x W x 3`` uint8): heights
        at z = mu, each spanning exactly 0..1 (the kind's ``finish``). With ``reconstructions``, also the model's
        decoded maps (a list with None for models without one). ``pixel_sizes``: each map's
        ground metres per pixel (:meth:`texture`; default: the model's typical size)."""
        maps = list(maps)
        shape = np.asarray(maps[0]).shape[:2]
        sizes = list(pixel_sizes) if pixel_sizes is not None else [None] * len(maps)
        if len(sizes) != len(maps):
            raise TerrasketchError("heights needs one pixel size per map")
        if self.latent:   # the decoded map too: finishing a terrain may need its bands
            mu, _ = self.runtime.encode(maps)
            h, recon = self.runtime.decode(mu, **self._decode_kw(sizes), **self._ranges_kw(maps))
        else:
            h, recon = self.runtime.heights(maps), None
        out = [self._result(h[i], shape, None if recon is None else recon[i], pixel_size=sizes[i])
               for i in range(len(maps))]
        hs = np.stack([r.height for r in out])
        return (hs, [r.reconstruction for r in out]) if reconstructions else hs

    @torch.inference_mode()
    def encode(self, topo) -> tuple[np.ndarray, np.ndarray]:
        """(mu, sigma) of a map's latent Gaussian."""
        self._need_latent()
        mu, sigma = self.runtime.encode([self.prepare(topo)])
        return mu[0].cpu().numpy(), sigma[0].cpu().numpy()

    @torch.inference_mode()
    def decode(self, z: np.ndarray, out_shape: tuple[int, int] | None = None,
               pixel_size: float | None = None) -> list[TerrainResult]:
        """Terrains of latents (one latent, or a batch of them); ``out_shape`` is the map's
        size (default: the latent's full extent); ``pixel_size`` as in :meth:`generate`."""
        self._need_latent()
        zt = torch.as_tensor(np.asarray(z, np.float32)).to(self.runtime.device)
        single = zt.ndim == (1 if not self.runtime.fully_convolutional else 3)
        if single:
            zt = zt[None]
        h, recon = self.runtime.decode(zt, **self._decode_kw([pixel_size] * zt.shape[0]))
        shape = out_shape or tuple(h.shape[-2:])
        return [self._result(h[i], shape, None if recon is None else recon[i], zt[i], pixel_size=pixel_size)
                for i in range(h.shape[0])]

    # ---------------------------------------------------------------- the API

    @torch.inference_mode()
    def generate(self, topo, seed: int | None = None, temperature: float = 1.0, *,
                 tiled: bool | None = None, tile_params: TileParams = TileParams(),
                 progress=None, edits=None, pixel_size: float | None = None) -> TerrainResult:
        """The terrain of a map: z = mu (``seed=None``), or the sample mu + temperature*sigma*eps
        with eps drawn from ``seed`` (the same seed gives the same terrain).

        ``pixel_size``: the map's ground metres per pixel (default: the model's typical
        size, ``default_pixel_size``). It sets how smooth the terrain is at the pixel scale
        (:meth:`smoothing`: the default model smooths maps finer than 500 m pixels, most at
        100 m and finer; :meth:`texture`), and the result's pixel size.

        One-pass models take any map at its own scale. For patch models, maps larger than
        the patch (and at least a patch on each side) are made from overlapping tiles,
        aligned and blended into one seamless DEM (:mod:`terrasketch.mosaic`);
        ``tiled=False`` instead resizes the whole map to one patch. ``progress(done,
        total)`` is called as tiles finish. ``edits``: an :meth:`edit_cache`, through which
        a map at z = mu is regenerated only where it differs from one made before.
        """
        m = load_map(topo)
        if seed is not None:
            self._need_latent()
        _check_temperature(temperature)
        if tiled is None:
            tiled = self.tiles(m.shape[:2])
        if tiled and not self.runtime.fully_convolutional:
            if min(m.shape[:2]) < self.size:
                raise TerrasketchError(f"a tiled map must be at least {self.size} px on each side, "
                                       f"not {m.shape[1]}x{m.shape[0]}")
            h, _ = generate_tiled(m, self.size, self.bands, self._tile_heights(seed, temperature),
                                  tile_params, progress)
            return TerrainResult(h, None, None, self.default_relief,
                                 self._pixel_size_or_typical(pixel_size))
        if seed is None and edits is not None:
            height, recon, z = edits.terrain(self.runtime.prepare(m), self.texture(pixel_size),
                                             self.smoothing(pixel_size))
            result = TerrainResult(height, recon, z, self.default_relief,
                                   self._pixel_size_or_typical(pixel_size))
        else:
            result = self._one_pass([m], [seed], [temperature], [pixel_size])[0]
        if progress:
            progress(1, 1)
        return result

    def edit_cache(self, size: int = 4, **options):
        """A memory of the last ``size`` terrains made at z = mu, for ``generate(...,
        edits=cache)``: a map that differs from one of them is regenerated only where the
        difference reaches (the same terrain, to float rounding; see
        :class:`~terrasketch.kinds.spatial.EditCache`, whose ``options`` these are). For a
        live editor. None for models that are not one-pass."""
        make = getattr(self.runtime, "edit_cache", None)
        return make(size, **options) if make is not None else None

    def _one_pass(self, maps, seeds, temperatures, pixel_sizes) -> list[TerrainResult]:
        """Maps of one shape in one model call, each at z = mu or its seed's sample."""
        shape = maps[0].shape[:2]
        xs = [self.runtime.prepare(m) for m in maps]
        with torch.inference_mode():
            if not self.latent:
                return [self._result(h, shape, pixel_size=p) for h, p in zip(self.runtime.heights(xs), pixel_sizes)]
            mu, sigma = self.runtime.encode(xs)
            z = torch.stack([mu[i] if s is None else mu[i] + t * sigma[i] * eps(s, mu.shape[1:]).to(mu.device)
                             for i, (s, t) in enumerate(zip(seeds, temperatures))])
            h, recon = self.runtime.decode(z, **self._decode_kw(pixel_sizes), **self._ranges_kw(xs))
        return [self._result(h[i], shape, None if recon is None else recon[i], z[i], pixel_size=pixel_sizes[i])
                for i in range(len(maps))]

    def generate_batch(self, topos, seeds: Sequence[int | None] | None = None,
                       temperatures: Sequence[float] | None = None,
                       pixel_sizes: Sequence[float | None] | None = None) -> list[TerrainResult]:
        """``generate`` of several maps in one model call (the app batches concurrent
        requests): the same terrains as one call per map, to float rounding. Maps of
        different shapes, or large maps of patch models (tiles), are generated one by one."""
        maps = [load_map(t) for t in topos]
        n = len(maps)
        seeds = list(seeds) if seeds is not None else [None] * n
        temps = list(temperatures) if temperatures is not None else [1.0] * n
        sizes = list(pixel_sizes) if pixel_sizes is not None else [None] * n
        if len(seeds) != n or len(temps) != n or len(sizes) != n:
            raise TerrasketchError("generate_batch needs one seed, one temperature and one pixel size per map")
        for t in temps:
            _check_temperature(t)
        shape = maps[0].shape[:2] if maps else None
        if (n <= 1 or any(m.shape[:2] != shape for m in maps) or self.tiles(shape)
                or (not self.latent and any(s is not None for s in seeds))):
            return [self.generate(m, s, t, pixel_size=p) for m, s, t, p in zip(maps, seeds, temps, sizes)]
        return self._one_pass(maps, seeds, temps, sizes)

    def _tile_heights(self, seed: int | None, temperature: float):
        """Batch function for tiling: model-sized map tiles -> heights 0..1. A seed gives
        every tile the same eps, so the sample's character is shared across the terrain."""
        @torch.inference_mode()
        def run(maps):
            prepared = [self.runtime.prepare(t) for t in maps]
            if seed is None:
                return self.runtime.heights(prepared).cpu().numpy()
            mu, sigma = self.runtime.encode(prepared)
            z = mu + temperature * sigma * eps(seed, mu.shape[1:]).to(mu.device)
            return self.runtime.decode(z)[0].cpu().numpy()
        return run

    def samples(self, topo, seeds: Sequence[int], temperature: float = 1.0, *,
                progress=None, pixel_size: float | None = None) -> list[TerrainResult]:
        """One terrain per seed, each exactly ``generate(topo, seed, temperature,
        pixel_size=pixel_size)``."""
        _check_temperature(temperature)
        if len(seeds) == 0:
            raise TerrasketchError("give at least one seed")
        self._need_latent()
        m = load_map(topo)
        out = []
        for i, s in enumerate(seeds):   # one at a time: a batch would differ in the last bits
            out.append(self.generate(m, int(s), temperature, pixel_size=pixel_size))
            if progress:
                progress(i + 1, len(seeds))
        return out

    def variants(self, topo, n: int, temperature: float = 1.0,
                 seed: int | None = None, pixel_size: float | None = None) -> list[TerrainResult]:
        """``n`` terrains: ``samples(topo, [seed, seed + 1, ..., seed + n - 1], temperature)``
        (a random first seed when ``seed`` is None)."""
        if n < 1:
            raise TerrasketchError(f"the number of variants must be at least 1, not {n}")
        first = int(seed) if seed is not None else int(torch.seed() % 2**31)
        return self.samples(topo, [first + k for k in range(n)], temperature, pixel_size=pixel_size)

    def blend_pixel_size(self, g: float, pixel_size: float | None = None,
                         pixel_size_b: float | None = None) -> float:
        """The ground pixel size the frame at weight ``g`` is made for: A's ``pixel_size``
        (None: the model's typical size) and B's ``pixel_size_b`` (None: A's) mixed
        geometrically, ``a**g * b**(1-g)`` (a pixel size is a scale: half-way between 30 m and
        900 m is 164 m), so g = 1 is exactly A's and g = 0 exactly B's."""
        a = self._pixel_size_or_typical(pixel_size)
        if pixel_size_b is None:
            return a
        b = _pixel_size(pixel_size_b)
        g = float(g)
        if g in (0.0, 1.0):
            return a if g == 1.0 else b
        # to 12 digits: both sizes scaled by k give exactly k times the mix (25 m, not 25.000000000000004)
        return float(f"{a ** g * b ** (1.0 - g):.12g}")

    def interpolate(self, topo_a, topo_b, gammas: Sequence[float], progress=None,
                    pixel_size: float | None = None, pixel_size_b: float | None = None) -> list[TerrainResult]:
        """Terrains along z = g*mu_a + (1-g)*mu_b (g=1 is A, g=0 is B), at A's size.

        B is first resized to A's size if it differs (one-pass models), or must match it
        (tiled maps of patch models). g = 1 and g = 0 give exactly ``generate`` of A and B,
        each at its own pixel size. ``progress(done, total)`` is called after each frame; an
        exception it raises stops the interpolation (the app's cancel). ``pixel_size``: A's
        ground pixel size, as in :meth:`generate`; ``pixel_size_b``: B's (None: A's); each
        frame is made for :meth:`blend_pixel_size` and carries it."""
        gammas = np.asarray(list(gammas), dtype=np.float32)
        if gammas.size == 0 or not np.isfinite(gammas).all() or (gammas < 0).any() or (gammas > 1).any():
            raise TerrasketchError("interpolation weights must be in 0..1")
        sizes = [self.blend_pixel_size(g, pixel_size, pixel_size_b) for g in gammas]
        self._need_latent()
        a, b = load_map(topo_a), load_map(topo_b)
        if self.tiles(a.shape[:2]):
            return self._interpolate_tiled(a, b, gammas, progress, sizes)
        if self.runtime.fully_convolutional and b.shape != a.shape:
            b = resize_map(b, a.shape[:2], self.bands)
        with torch.inference_mode():
            prep_a, prep_b = self.runtime.prepare(a), self.runtime.prepare(b)
            mu_a, _ = self.runtime.encode([prep_a])
            mu_b, _ = self.runtime.encode([prep_b])
        r_a, r_b = self._ranges_kw([prep_a]), self._ranges_kw([prep_b])   # the bands each drew
        out, shape = [], a.shape[:2]
        gs = [float(g) for g in gammas]   # one frame at a time, so the endpoints equal generate() exactly
        # a kind that normalises its terrains otherwise than min-max (the default's band rule)
        # departs from min-max at the endpoints: the frames between carry those departures
        own_rule = type(self.runtime).finish is not Runtime.finish
        got: dict[float, np.ndarray] = {}   # this call's endpoints: each map hashed once
        textures = self._decode_kw(sizes).get("texture")   # one strength per frame; None: all at 1
        end_px = {g: self.blend_pixel_size(g, pixel_size, pixel_size_b) for g in (1.0, 0.0)}
        ends = {g: self._decode_kw([px]) for g, px in end_px.items()}

        def offset(g: float, h=None, recon=None) -> np.ndarray:
            if g not in got:
                got[g] = _offset(g, h, recon)
            return got[g]

        def _offset(g: float, h=None, recon=None) -> np.ndarray:
            """An endpoint's finished terrain minus its finish as a blended frame (min-max
            normalised, after the same smoothing), at the endpoint's own pixel size; kept per
            map, so a live g slider decodes the endpoints once, not on every move."""
            m = a if g == 1.0 else b
            kw, fin = ends[g], self._finish_kw(end_px[g])   # the endpoint at its own pixel size
            key = (m.shape, hashlib.blake2b(m.tobytes(), digest_size=16).digest(),
                   kw["texture"][0] if kw else None, fin.get("smooth"))
            with self._offsets_lock:
                if key in self._offsets:
                    self._offsets.move_to_end(key)
                    return self._offsets[key]
            if h is None:
                h, recon = self.runtime.decode(mu_a if g == 1.0 else mu_b, **kw, **(r_a if g == 1.0 else r_b))
            h, recon = self._at_shape(h[0], shape, None if recon is None else recon[0])
            d = self.runtime.finish(h, recon, **fin) - self.runtime.finish(h, recon, blended=True, **fin)
            with self._offsets_lock:
                self._offsets[key] = d
                while len(self._offsets) > 1 and (len(self._offsets) > OFFSETS_KEPT or sum(
                        x.nbytes for x in self._offsets.values()) > OFFSETS_MAX_BYTES):
                    self._offsets.popitem(last=False)
            return d
        with torch.inference_mode():
            both = {"ranges": (r_a["ranges"], r_b["ranges"])} if r_a else {}
            for g, px, (h, recon) in zip(gs, sizes, self.runtime.blend(
                    mu_a, mu_b, gs, **({} if textures is None else {"texture": textures}), **both)):
                z = mu_a if g == 1.0 else mu_b if g == 0.0 else g * mu_a + (1 - g) * mu_b
                recon0 = None if recon is None else recon[0]
                if g in (0.0, 1.0):
                    r = self._result(h[0], shape, recon0, z[0], pixel_size=px)
                    if own_rule:
                        offset(g, h, recon)
                else:
                    # the kind's blended-frame normalisation, plus the endpoints' own departures
                    # from min-max, mixed along g: continuous at both ends (A to A stays A)
                    r = self._result(h[0], shape, recon0, z[0], blended=True, pixel_size=px)
                    if own_rule:
                        r.height = minmax01(r.height + g * offset(1.0) + (1 - g) * offset(0.0), np.float32)
                out.append(r)
                if progress is not None:
                    progress(len(out), len(gs))
        return out

    def even_gammas(self, topo_a, topo_b, steps: int, oversample: int = 4,
                    probe_size: int = PROBE_SIZE, pixel_size: float | None = None,
                    pixel_size_b: float | None = None) -> np.ndarray:
        """``steps`` weights from g = 1 (A) to g = 0 (B) at which the terrain changes by the
        same amount from frame to frame (constant speed along the latent line; uniform g
        speeds up and slows down where the decoded map changes more or less).

        The path is probed on a grid of ``oversample * (steps - 1) + 1`` uniform weights, on
        the maps shrunk to at most ``probe_size`` px (the change profile of a large map is its
        small copy's, at a fraction of the cost); the RMS change between neighbouring probe
        frames is summed along the way, and the weights are read off at equal shares of that
        length, linearly between probes. The endpoints stay exactly 1 and 0. A jump inside
        one probe interval stays a jump: this evens the speed, it does not hide a cut.
        ``pixel_size``, ``pixel_size_b``: the full-size maps' (as in :meth:`interpolate`; the
        probes' pixels are larger by the shrink)."""
        if steps < 2:
            raise TerrasketchError("an interpolation needs at least 2 frames")
        self._need_latent()
        a, b = load_map(topo_a), load_map(topo_b)
        shape = a.shape[:2]
        scale = min(1.0, probe_size / max(shape))
        small = (max(PROBE_MIN, round(shape[0] * scale)), max(PROBE_MIN, round(shape[1] * scale)))
        if scale == 1.0:   # probed as they are: resizing redraws their strokes, another terrain
            a_s, b_s = a, b
        else:
            a_s, b_s = resize_map(a, small, self.bands), resize_map(b, small, self.bands)
        grid = np.linspace(1.0, 0.0, oversample * (steps - 1) + 1)
        probe_px = None if pixel_size is None else _pixel_size(pixel_size) / scale
        probe_b = None if pixel_size_b is None else self.blend_pixel_size(0.0, None, pixel_size_b) / scale
        if probe_b is not None and probe_px is None:
            probe_px = self.default_pixel_size / scale
        frames = [r.height for r in self.interpolate(a_s, b_s, grid, pixel_size=probe_px, pixel_size_b=probe_b)]
        length = np.concatenate([[0.0], np.cumsum(frame_changes(frames))])
        uniform = np.linspace(1.0, 0.0, steps)
        if length[-1] <= 1e-5:   # nothing changes (float rounding aside)
            return uniform
        g = np.interp(np.linspace(0.0, length[-1], steps), length, grid)
        g[0], g[-1] = 1.0, 0.0
        # weights read off linearly across a jump can step less evenly than uniform ones:
        # whichever steps more evenly on the probe is kept (the uniform frames are probed ones)
        spaced = [frames[0], *(r.height for r in self.interpolate(a_s, b_s, g[1:-1], pixel_size=probe_px,
                                                                  pixel_size_b=probe_b)), frames[-1]]
        return g if evenness(spaced) <= evenness(frames[::oversample]) else uniform

    def _interpolate_tiled(self, a: np.ndarray, b: np.ndarray, gammas: np.ndarray,
                           progress, sizes: list[float]) -> list[TerrainResult]:
        if b.shape != a.shape:
            raise TerrasketchError(f"map B is {b.shape[1]}x{b.shape[0]}, map A {a.shape[1]}x{a.shape[0]}: "
                                   "large maps interpolate only at the same size")
        both = np.concatenate([a, b], axis=-1)
        out = []
        for g, px in zip(gammas, sizes):
            g = float(g)   # the endpoints anchor to their own map's bands, as generate does
            anchor = (band_anchor(a, self.bands) if g == 1.0 else band_anchor(b, self.bands) if g == 0.0
                      else blend_anchor(a, b, self.bands, g))
            h, _ = generate_tiled(both, self.size, self.bands, self._blend_heights(g), anchor=anchor)
            out.append(TerrainResult(h, None, None, self.default_relief, px))
            if progress is not None:
                progress(len(out), len(gammas))
        return out

    def _blend_heights(self, g: float):
        """Batch function for tiled interpolation: tiles of A and B stacked on channels."""
        @torch.inference_mode()
        def run(tiles):
            rt = self.runtime
            if g == 1.0 or g == 0.0:   # the endpoints are exactly the maps' own terrains
                return rt.heights([rt.prepare(t[..., :3] if g == 1.0 else t[..., 3:]) for t in tiles]).cpu().numpy()
            mu_a, _ = rt.encode([rt.prepare(t[..., :3]) for t in tiles])
            mu_b, _ = rt.encode([rt.prepare(t[..., 3:]) for t in tiles])
            return next(rt.blend(mu_a, mu_b, [g]))[0].cpu().numpy()
        return run
