"""The inference API: load a trained two-stage model once, then generate terrain from maps.

    from terrasketch import TerrainPipeline
    pipe = TerrainPipeline.from_pretrained()          # the shipped model, or a folder
    result = pipe.generate("sketch.png")             # z = mu: the same map, the same terrain
    dem = result.to_dem(min_elevation=200, max_elevation=2400, pixel_size=30)

A map goes: resize to the model (:func:`terrasketch.sketch.drawing.resize_map`) -> VAE
encode -> z -> VAE decode (a cleaned-up topographic map) -> U-Net generator -> height in 0..1,
resized back to the map's own size.  ``variants`` samples z = mu + temperature*sigma*eps;
``interpolate`` mixes the means, z = g*mu_a + (1-g)*mu_b.

The same class runs the comparison's other variants (``pipeline.json`` ``kind``):
``tsynthnet`` (the generator on the raw map; no latent space, so no variants or
interpolation), ``only_vae`` (the VAE decodes the DEM), ``two_vaes`` (a second decoder
emits the DEM from the stage-1 latent).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Sequence

import numpy as np
import torch
from affine import Affine

from terrasketch.errors import TerrasketchError
from terrasketch.geo import Dem
from terrasketch.models import load_model, signed_to_dem
from terrasketch.sketch.drawing import _resize_float, load_map, resize_map
from terrasketch.tiles import TileParams, band_anchor, blend_anchor, generate_tiled

SHIPPED = "cpu-128"


def shipped_model_dir(name: str = SHIPPED) -> Path:
    return Path(str(resources.files("terrasketch").joinpath("weights", name)))


@dataclass
class TerrainResult:
    """One generated terrain."""

    height: np.ndarray          # float32, the input map's size, normalised 0..1
    reconstruction: np.ndarray | None  # HxWx3 uint8 at model size: the VAE's version of the map
    z: np.ndarray | None        # the latent vector used (None without a latent space)
    default_relief: float       # metres spanned by 0..1 unless told otherwise
    default_pixel_size: float   # ground metres per pixel unless told otherwise

    def metres(self, min_elevation: float = 0.0, max_elevation: float | None = None) -> np.ndarray:
        top = min_elevation + self.default_relief if max_elevation is None else max_elevation
        if top <= min_elevation:
            raise TerrasketchError(f"the maximum elevation ({top}) must be above the minimum "
                                   f"({min_elevation})")
        return (min_elevation + self.height.astype(np.float64) * (top - min_elevation)).astype(np.float32)

    def to_dem(self, min_elevation: float = 0.0, max_elevation: float | None = None,
               pixel_size: float | None = None, name: str = "generated") -> Dem:
        """Float32 metres on a local grid (no CRS) with ``pixel_size`` metres per pixel."""
        px = self.default_pixel_size if pixel_size is None else float(pixel_size)
        if px <= 0:
            raise TerrasketchError(f"the pixel size must be positive, not {px}")
        return Dem.from_array(self.metres(min_elevation, max_elevation),
                              transform=Affine(px, 0, 0, 0, -px, 0), pixel_size=px, name=name)


def _eps(seed: int, dim: int) -> np.ndarray:
    """The standard normal draw of a seed: the same for one patch and for every tile."""
    return torch.randn((dim,), generator=torch.Generator().manual_seed(int(seed))).numpy()


PARTS = {"vae_cgan": ["vae", "generator"], "tsynthnet": ["generator"], "only_vae": ["vae"],
         "two_vaes": ["vae", "dem_decoder"]}


class TerrainPipeline:
    def __init__(self, nets: dict, info: dict, folder: Path | None = None):
        self.kind = info.get("kind", "vae_cgan")
        self.nets = {k: m.eval() for k, m in nets.items()}
        self.vae = self.nets.get("vae")
        self.generator = self.nets.get("generator")
        self.info = info
        self.folder = folder
        self.size = int(info["sketch"]["image_size"])
        self.bands = int(info["sketch"]["bands"])
        dem = info.get("dem", {})
        self.default_relief = float(dem.get("typical_relief_m") or 1000.0)
        self.default_pixel_size = float(dem.get("typical_pixel_size_m") or 30.0)

    @classmethod
    def from_pretrained(cls, folder: str | Path | None = None) -> "TerrainPipeline":
        """Load the shipped model (``folder=None``) or a model folder written by training."""
        folder = shipped_model_dir() if folder is None else Path(folder)
        meta = folder / "pipeline.json"
        if not meta.exists():
            raise TerrasketchError(f"{folder} is not a terrasketch model folder (no pipeline.json)")
        try:
            info = json.loads(meta.read_text())
        except json.JSONDecodeError as e:
            raise TerrasketchError(f"{meta} is not valid JSON ({e})") from None
        kind = info.get("kind", "vae_cgan")
        if kind not in PARTS:
            raise TerrasketchError(f"{meta}: unknown model kind {kind!r}")
        missing = [p for p in PARTS[kind] if p not in info.get("stages", [])]
        if missing:
            raise TerrasketchError(f"{folder} is not fully trained yet (missing: {', '.join(missing)})")
        return cls({p: load_model(folder / p) for p in PARTS[kind]}, info, folder)

    # ---------------------------------------------------------------- building blocks

    def prepare(self, topo) -> np.ndarray:
        """A map (path, PIL image, array) at the model's size, as the model expects it."""
        return resize_map(load_map(topo), self.size, self.bands)

    def _tensor(self, maps: Sequence[np.ndarray]) -> torch.Tensor:
        return torch.from_numpy(np.stack(maps).astype(np.float32) / 255.0).permute(0, 3, 1, 2)

    def _need_latent(self) -> None:
        if self.vae is None:
            raise TerrasketchError(f"this model ({self.kind}) has no latent space: no variants, "
                                   "interpolation or encoding")

    @torch.inference_mode()
    def encode(self, topo) -> tuple[np.ndarray, np.ndarray]:
        """(mu, sigma) of a map's latent Gaussian."""
        self._need_latent()
        mu, logvar = self.vae.encode(self._tensor([self.prepare(topo)]))
        return mu[0].numpy(), torch.exp(0.5 * logvar[0]).numpy()

    @torch.inference_mode()
    def _heights_from_z(self, zt: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        if self.kind == "only_vae":
            return self.vae.decode(zt)[:, 0], None
        recon = self.vae.decode(zt)
        if self.kind == "two_vaes":
            return self.nets["dem_decoder"].decode(zt)[:, 0], recon
        return signed_to_dem(self.generator(recon)).clamp(0, 1)[:, 0], recon

    @torch.inference_mode()
    def heights(self, maps: Sequence[np.ndarray]) -> np.ndarray:
        """Batch authoring for model-sized maps (``N x S x S x 3`` uint8): heights 0..1, z = mu."""
        x = self._tensor(list(maps))
        if self.kind == "tsynthnet":
            return signed_to_dem(self.generator(x)).clamp(0, 1)[:, 0].numpy()
        mu, _ = self.vae.encode(x)
        return self._heights_from_z(mu)[0].numpy()

    def _results(self, height: np.ndarray, recon, z, out_shape) -> list[TerrainResult]:
        out = []
        for i in range(height.shape[0]):
            h = height[i]
            if out_shape is not None and tuple(out_shape) != h.shape:
                h = np.clip(_resize_float(h, *out_shape), 0, 1)
            rec = None
            if recon is not None:
                rec = (recon[i].permute(1, 2, 0).numpy() * 255).round().astype(np.uint8)
            out.append(TerrainResult(h.astype(np.float32), rec,
                                     None if z is None else z[i].numpy().copy(),
                                     self.default_relief, self.default_pixel_size))
        return out

    @torch.inference_mode()
    def decode(self, z: np.ndarray, out_shape: tuple[int, int] | None = None) -> list[TerrainResult]:
        """Terrains of latent vectors (``latent_dim`` or ``N x latent_dim``)."""
        self._need_latent()
        zt = torch.as_tensor(np.atleast_2d(z), dtype=torch.float32)
        height, recon = self._heights_from_z(zt)
        return self._results(height.numpy(), recon, zt, out_shape)

    # ---------------------------------------------------------------- the API

    @torch.inference_mode()
    def generate(self, topo, seed: int | None = None, temperature: float = 1.0, *,
                 tiled: bool | None = None, tile_params: TileParams = TileParams(),
                 progress=None) -> TerrainResult:
        """The terrain of a map: z = mu (``seed=None``), or the sample mu + temperature*sigma*eps
        with eps drawn from ``seed`` (the same seed gives the same terrain).

        Maps larger than the model's patch (and at least a patch on each side) are made from
        overlapping tiles at the map's own scale, aligned and blended into one seamless DEM
        (:mod:`terrasketch.tiles`); ``tiled=False`` instead resizes the whole map to one
        patch.  ``progress(done, total)`` is called as tiles finish.
        """
        m = load_map(topo)
        if seed is not None and self.kind == "tsynthnet":
            raise TerrasketchError("this model (tsynthnet) has no latent space to sample: drop --seed")
        if temperature < 0:
            raise TerrasketchError(f"the temperature must be >= 0, not {temperature}")
        if tiled is None:
            tiled = self.tiles(m.shape[:2])
        if tiled:
            if min(m.shape[:2]) < self.size:
                raise TerrasketchError(f"a tiled map must be at least {self.size} px on each side, "
                                       f"not {m.shape[1]}x{m.shape[0]}")
            h, _ = generate_tiled(m, self.size, self.bands, self._tile_heights(seed, temperature),
                                  tile_params, progress)
            return TerrainResult(h, None, None, self.default_relief, self.default_pixel_size)
        if self.kind == "tsynthnet":
            h = signed_to_dem(self.generator(self._tensor([self.prepare(m)]))).clamp(0, 1)[:, 0]
            return self._results(h.numpy(), None, None, m.shape[:2])[0]
        if seed is None:
            mu, _ = self.encode(m)
            return self.decode(mu, m.shape[:2])[0]
        return self.samples(m, [seed], temperature)[0]

    def tiles(self, shape: tuple[int, int]) -> bool:
        """Whether a map of this shape is generated from tiles (larger than the patch, and
        at least a patch on each side)."""
        return max(shape) > self.size and min(shape) >= self.size

    def _tile_heights(self, seed: int | None, temperature: float):
        """Batch function for tiling: model-sized map tiles -> heights 0..1.  A seed gives
        every tile the same eps, so the sample's character is shared across the terrain."""
        @torch.inference_mode()
        def run(maps):
            prepared = [self.prepare(t) for t in maps]
            if seed is None:
                return self.heights(prepared)
            mu, logvar = self.vae.encode(self._tensor(prepared))
            eps = torch.from_numpy(_eps(seed, mu.shape[1]))
            return self._heights_from_z(mu + temperature * torch.exp(0.5 * logvar) * eps)[0].numpy()
        return run

    def samples(self, topo, seeds: Sequence[int], temperature: float = 1.0) -> list[TerrainResult]:
        """One terrain per seed, each exactly ``generate(topo, seed, temperature)`` (the map is encoded once)."""
        if temperature < 0:
            raise TerrasketchError(f"the temperature must be >= 0, not {temperature}")
        if len(seeds) == 0:
            raise TerrasketchError("give at least one seed")
        m = load_map(topo)
        if self.tiles(m.shape[:2]):
            return [self.generate(m, int(s), temperature) for s in seeds]
        mu, sigma = self.encode(m)
        out = []
        for s in seeds:  # one at a time: a batch would differ from generate() in the last bits
            out += self.decode(mu + temperature * sigma * _eps(s, mu.shape[0]), m.shape[:2])
        return out

    def variants(self, topo, n: int, temperature: float = 1.0,
                 seed: int | None = None) -> list[TerrainResult]:
        """``n`` terrains z = mu + temperature*sigma*eps, eps drawn from ``seed``."""
        if n < 1:
            raise TerrasketchError(f"the number of variants must be at least 1, not {n}")
        if temperature < 0:
            raise TerrasketchError(f"the temperature must be >= 0, not {temperature}")
        m = load_map(topo)
        mu, sigma = self.encode(m)
        g = torch.Generator().manual_seed(int(seed) if seed is not None else int(torch.seed() % 2**63))
        eps = torch.randn((n, mu.shape[0]), generator=g).numpy()
        return self.decode(mu + temperature * sigma * eps, m.shape[:2])

    def interpolate(self, topo_a, topo_b, gammas: Sequence[float]) -> list[TerrainResult]:
        """Terrains along z = g*mu_a + (1-g)*mu_b (g=1 is A, g=0 is B), at A's size.

        Maps larger than the patch are blended tile by tile (B must then be A's size), so
        g = 1 and g = 0 give exactly ``generate`` of A and of B."""
        gammas = np.asarray(list(gammas), dtype=np.float32)
        if gammas.size == 0 or (gammas < 0).any() or (gammas > 1).any():
            raise TerrasketchError("interpolation weights must be in 0..1")
        a = load_map(topo_a)
        if self.tiles(a.shape[:2]):
            b = load_map(topo_b)
            if b.shape != a.shape:
                raise TerrasketchError(f"map B is {b.shape[1]}x{b.shape[0]}, map A {a.shape[1]}x{a.shape[0]}: "
                                       "large maps interpolate only at the same size")
            self._need_latent()
            both = np.concatenate([a, b], axis=-1)
            out = []
            for g in gammas:
                g = float(g)   # the endpoints anchor to their own map's bands, as generate does
                anchor = (band_anchor(a, self.bands) if g == 1.0 else band_anchor(b, self.bands) if g == 0.0
                          else blend_anchor(a, b, self.bands, g))
                h, _ = generate_tiled(both, self.size, self.bands, self._blend_heights(g), anchor=anchor)
                out.append(TerrainResult(h, None, None, self.default_relief, self.default_pixel_size))
            return out
        mu_a, _ = self.encode(a)
        mu_b, _ = self.encode(topo_b)
        z = gammas[:, None] * mu_a[None] + (1 - gammas[:, None]) * mu_b[None]
        return self.decode(z, a.shape[:2])

    def _blend_heights(self, g: float):
        """Batch function for tiled interpolation: tiles of A and B stacked on channels."""
        @torch.inference_mode()
        def run(tiles):
            if g == 1.0 or g == 0.0:   # the endpoints are exactly the maps' own terrains
                return self.heights([self.prepare(t[..., :3] if g == 1.0 else t[..., 3:]) for t in tiles])
            mu_a, _ = self.vae.encode(self._tensor([self.prepare(t[..., :3]) for t in tiles]))
            mu_b, _ = self.vae.encode(self._tensor([self.prepare(t[..., 3:]) for t in tiles]))
            return self._heights_from_z(g * mu_a + (1 - g) * mu_b)[0].numpy()
        return run
