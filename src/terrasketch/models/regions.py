"""A :class:`~terrasketch.models.band_generator.BandGenerator`'s terrain redone layer by layer
where an edit reaches (inference only; the live editor's path, :class:`~terrasketch.kinds.spatial.EditCache`).

Every layer of the generator is local: a 3x3 conv, a strided 4x4 conv, an upsampling, the
final head's 9 px slope box. So when its inputs change in a box, each layer's output changes
only in the box its own inputs changed in, grown by that layer's reach (a pixel or two, in
its own resolution). :class:`GeneratorActivations` keeps every layer's output of the last
terrain and, for an edit, recomputes each layer on a crop around its changed box only, in
order, writing the result into the kept outputs.

Regenerating the whole network on one crop, as the edit cache did before, has to grow the
changed box by *twice* the network's 78 px reach (the crop's own cut edges must be a reach
away from every kept pixel) at every layer, the full-resolution ones included. Layer by
layer, a layer at full resolution near the input computes its changed box plus a pixel, and
only the last ones the box plus one reach. Each crop is cut with its layer's context and
aligned to its stride, so every value is what the whole pass computes (to float rounding).

The price is memory: every layer's output at the map's size, about 30 float32 channels of
the full resolution for the default generator (137 MB at 1024 px, 532 MB at 2048 px).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from terrasketch.models.band_generator import DETAIL_BOX, BandGenerator, texture_noise
from terrasketch.models.fuse import conv_of_concat

Box = tuple[int, int, int, int]   # rows r0:r1, columns c0:c1


def union(a: Box | None, b: Box | None) -> Box | None:
    """The smallest box holding both (either may be None: nothing)."""
    if a is None or b is None:
        return a or b
    return min(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), max(a[3], b[3])


@dataclass(frozen=True)
class Layer:
    """One step of the network: ``name`` is made from ``inputs`` (earlier steps, or the
    network's inputs) at ``scale`` (2: half their resolution, a stride-2 conv; -2: twice,
    an upsampling; 1: the same). Its output pixel ``o`` reads the inputs' pixels
    ``s(o + first) .. s(o + last)`` along each axis: ``s`` is ``2 o`` at scale 2, ``o // 2``
    at -2 (the offsets added before halving) and ``o`` at 1."""
    name: str
    inputs: tuple[str, ...]
    scale: int
    first: int
    last: int

    def outputs(self, lo: int, hi: int, n: int) -> tuple[int, int]:
        """The outputs (of ``n``) that read some of the input pixels ``lo:hi``."""
        a, b = self.first, self.last
        if self.scale == 2:
            span = -((b - lo) // 2), (hi - 1 - a) // 2 + 1
        elif self.scale == -2:
            span = 2 * lo - b, 2 * hi - a
        else:
            span = lo - b, hi - a
        return max(0, span[0]), min(n, span[1])

    def crop(self, lo: int, hi: int, n: int) -> tuple[int, int]:
        """The input pixels (of ``n``) that outputs ``lo:hi`` read, starting on the stride: a
        crop that makes those outputs exactly."""
        a, b = self.first, self.last
        if self.scale == 2:
            span = (2 * lo + a) // 2 * 2, 2 * (hi - 1) + b + 1
        elif self.scale == -2:
            span = (lo + a) // 2, (hi - 1 + b) // 2 + 1
        else:
            span = lo + a, hi + b
        return max(0, span[0]), min(n, span[1])

    def start(self, i0: int) -> int:
        """Where the output of an input crop starting at ``i0`` starts."""
        return i0 // 2 if self.scale == 2 else 2 * i0 if self.scale == -2 else i0


class GeneratorActivations:
    """The layers of ``generator`` (a loaded, eval-mode :class:`BandGenerator`, usually with
    the inference rewrites of :mod:`~terrasketch.models.fuse`), run whole
    (:meth:`full`) or where an edit reached (:meth:`update`), at ``v = 0``."""

    #: the network's inputs: the soft map, the guide, the decoded band, the texture noise
    INPUTS = ("soft", "guide", "band", "noise")

    def __init__(self, generator: BandGenerator):
        g = self.g = generator
        c = g.config
        n = c.levels
        # what each output pixel reads: a 3x3 conv, 1 pixel each side; a 4x4 stride-2 conv and
        # the 3x3 after it, input pixels 2o-3 .. 2o+4; an x2 upsampling (nearest: output q
        # reads q // 2; bilinear: (q-1) // 2 .. (q+1) // 2), its 3x3 and the 3x3 after it,
        # (o-2) // 2 .. (o+2) // 2 (bilinear: one more each side); the head's slope (1 px)
        # averaged over its box
        up = 2 if c.upsample == "nearest" else 3
        box = DETAIL_BOX // 2 + 1
        layers = [Layer("a0", ("soft", "guide", "noise"), 1, -1, 1)]
        layers += [Layer(f"a{i + 1}", (f"a{i}",), 2, -3, 4) for i in range(n)]
        layers += [Layer(f"u{n - 1}", (f"a{n}",), -2, -up, up)]
        layers += [Layer(f"u{i}", (f"u{i + 1}", f"a{i + 1}"), -2, -up, up) for i in range(n - 2, -1, -1)]
        layers += [Layer("r", ("u0", "a0"), 1, -1, 1), Layer("h", ("r", "band", "guide", "noise"), 1, -box, box)]
        self.layers = layers

    def _noise(self, soft: torch.Tensor, texture: float = 1.0) -> torch.Tensor | None:
        """The fixed texture noise of the whole map (crops are cut from it), at strength
        ``texture`` (the runtime's ``texture``)."""
        c = self.g.config
        if not c.texture_channels:
            return None
        noise = texture_noise(1, c.texture_channels, *soft.shape[-2:], device=soft.device, dtype=soft.dtype)
        return noise if texture == 1 else noise * texture

    def _run(self, layer: Layer, xs: list[torch.Tensor]) -> torch.Tensor:
        g, c = self.g, self.g.config
        name = layer.name
        if name == "a0":
            soft, guide, noise = xs
            return conv_of_concat(g.inc, g.inputs(soft, guide, None, None if noise is None else noise[:, :c.noise_channels]))
        if name == "r":
            return conv_of_concat(g.out, xs)
        if name == "h":
            return g.heights(*xs)
        i = int(name[1:])
        if name[0] == "a":
            return g.downs[i - 1](xs[0])
        return g.ups[i](xs[0] if len(xs) == 1 else torch.cat(xs, 1))

    @torch.inference_mode()
    def full(self, soft: torch.Tensor, guide: torch.Tensor | None, band: torch.Tensor,
             texture: float = 1.0) -> dict[str, torch.Tensor]:
        """Every layer's output for these inputs (one map, ``1 x C x H x W``); the heights are
        ``["h"]``, as ``generator(soft, guide, v=0, band, noise)`` gives them, the noise the
        fixed field at strength ``texture``."""
        acts = dict(zip(self.INPUTS, (soft, guide, band, self._noise(soft, texture))))
        for layer in self.layers:
            acts[layer.name] = self._run(layer, [acts[k] for k in layer.inputs])
        for k in self.INPUTS:
            del acts[k]
        return acts

    @torch.inference_mode()
    def update(self, acts: dict[str, torch.Tensor], soft: torch.Tensor, guide: torch.Tensor | None,
               band: torch.Tensor, box: Box, texture: float = 1.0) -> dict[str, Box | None]:
        """Bring ``acts`` (:meth:`full` of earlier inputs, at the same ``texture``) up to date, in
        place, with inputs that differ from those only within ``box``. Returns each layer's
        redone box."""
        inputs = dict(zip(self.INPUTS, (soft, guide, band, self._noise(soft, texture))))
        boxes: dict[str, Box | None] = {"soft": box, "guide": box, "band": box, "noise": None}   # the noise is fixed
        for layer in self.layers:
            src = [acts[k] if k in acts else inputs[k] for k in layer.inputs]
            rows, cols = next(t for t in src if t is not None).shape[-2:]
            out = acts[layer.name]
            changed = None
            for k in layer.inputs:
                changed = union(changed, boxes.get(k))
            if changed is None:
                boxes[layer.name] = None
                continue
            r0, r1 = layer.outputs(changed[0], changed[1], out.shape[-2])
            c0, c1 = layer.outputs(changed[2], changed[3], out.shape[-1])
            i0, i1 = layer.crop(r0, r1, rows)
            j0, j1 = layer.crop(c0, c1, cols)
            y = self._run(layer, [None if t is None else t[..., i0:i1, j0:j1] for t in src])
            oy, ox = layer.start(i0), layer.start(j0)
            out[..., r0:r1, c0:c1] = y[..., r0 - oy:r1 - oy, c0 - ox:c1 - ox]
            boxes[layer.name] = (r0, r1, c0, c1)
        return boxes


def nbytes(acts: dict[str, torch.Tensor] | None) -> int:
    """The memory ``acts`` take."""
    return sum(t.element_size() * t.nelement() for t in (acts or {}).values())
