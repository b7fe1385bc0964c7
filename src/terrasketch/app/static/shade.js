// Elevation colours and hillshading in the page, so a new terrain shows without another request.
// The colours are the land part of matplotlib's "terrain" map, as in the Python previews.

const STOPS = [  // [position 0..1, r, g, b] of terrain(0.25 + 0.75 t)
  [0.0, 0.0, 0.8, 0.4], [1 / 3, 1.0, 1.0, 0.6], [2 / 3, 0.5, 0.36, 0.33], [1.0, 1.0, 1.0, 1.0],
];

export function colour(t, out = [0, 0, 0]) {
  t = Math.min(1, Math.max(0, t));
  let k = 0;
  while (k < STOPS.length - 2 && t > STOPS[k + 1][0]) k++;
  const a = STOPS[k], b = STOPS[k + 1], f = (t - a[0]) / (b[0] - a[0]);
  for (let c = 0; c < 3; c++) out[c] = a[c + 1] + (b[c + 1] - a[c + 1]) * f;
  return out;
}

// The palette sampled at LUT_STEPS + 1 heights, as bytes (a 2048 px hillshade is 4M pixels:
// a table look-up each instead of a palette search).
const LUT_STEPS = 1023;
const LUT = (() => {
  const t = new Uint8ClampedArray(3 * (LUT_STEPS + 1)), rgb = [0, 0, 0];
  for (let i = 0; i <= LUT_STEPS; i++) {
    colour(i / LUT_STEPS, rgb);
    for (let c = 0; c < 3; c++) t[3 * i + c] = Math.round(rgb[c] * 255);
  }
  return t;
})();

// heights: Float32Array (w*h, 0..1); relief and pixel in metres; sun azimuth in degrees
// (clockwise from north), 45 degrees up.  Draws into the canvas at the terrain's size; with
// ``box`` ([top, bottom, left, right) of the heights that changed, on a canvas already
// showing this terrain's size), only the pixels whose shading they reach.
export function drawHillshade(canvas, heights, w, h, { relief = 1000, pixel = 30, exaggeration = 2, sun = 315 } = {}, box = null) {
  let [r0, r1, c0, c1] = [0, h, 0, w];
  if (box && canvas.width === w && canvas.height === h) {
    // a pixel's shade reads its four neighbours
    [r0, r1, c0, c1] = [Math.max(0, box[0] - 1), Math.min(h, box[1] + 1), Math.max(0, box[2] - 1), Math.min(w, box[3] + 1)];
    if (r1 <= r0 || c1 <= c0) return;
  } else {
    canvas.width = w; canvas.height = h;
  }
  const bw = c1 - c0, ctx = canvas.getContext("2d"), img = ctx.createImageData(bw, r1 - r0);
  const px = new Uint32Array(img.data.buffer);   // one store per pixel: RGBA bytes, little-endian
  const az = (sun * Math.PI) / 180, alt = Math.PI / 4;
  const lx = Math.sin(az) * Math.cos(alt), ly = -Math.cos(az) * Math.cos(alt), lz = Math.sin(alt);
  const half = (relief * exaggeration) / pixel / 2;  // height units per pixel step, over the central difference's 2
  for (let j = r0, q = 0; j < r1; j++) {
    const row = j * w, up = Math.max(0, j - 1) * w, down = Math.min(h - 1, j + 1) * w;
    for (let i = c0; i < c1; i++, q++) {
      const p = row + i;
      const gx = (heights[i < w - 1 ? p + 1 : p] - heights[i > 0 ? p - 1 : p]) * half;
      const gy = (heights[down + i] - heights[up + i]) * half;   // y grows southwards
      const lit = -gx * lx - gy * ly + lz;
      const s = lit > 0 ? 0.35 + (0.75 * lit) / Math.sqrt(gx * gx + gy * gy + 1) : 0.35;
      let t = heights[p];
      t = t < 0 ? 0 : t > 1 ? 1 : t;
      const k = 3 * ((t * LUT_STEPS + 0.5) | 0);
      const r = LUT[k] * s + 0.5, g = LUT[k + 1] * s + 0.5, b = LUT[k + 2] * s + 0.5;   // bright slopes saturate at 255
      px[q] = 0xff000000 | ((b > 255 ? 255 : b) << 16) | ((g > 255 ? 255 : g) << 8) | (r > 255 ? 255 : r);
    }
  }
  ctx.putImageData(img, c0, r0);
}

// A box answer's heights ([top, bottom, left, right) of rows ``part``) pasted into a copy of
// the terrain ``heights`` (w wide) they were made against.
export function pasteHeights(heights, w, part, box) {
  const out = new Float32Array(heights), bw = box[3] - box[2];
  for (let j = box[0]; j < box[1]; j++) out.set(part.subarray((j - box[0]) * bw, (j - box[0] + 1) * bw), j * w + box[2]);
  return out;
}
