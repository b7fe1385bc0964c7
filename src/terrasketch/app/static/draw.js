// The map being drawn: three layers at the model's size, painted with brushes, with undo.
//
// bands: the elevation band index of every pixel (0 = lowest); ridges, valleys: 0/1 strokes.
// The map image (dataURL, toBlob) is the authors' encoding: R = ridges, G = the band's level,
// B = valleys. The visible canvas shows the same layers in display colours instead, so a
// ridge is red and a valley blue on every band (encoded, a ridge on a high band is R + G:
// yellow).

const UNDO_LIMIT = 100;
const RIDGE_RGB = [255, 48, 48], VALLEY_RGB = [48, 112, 255];

export class MapCanvas {
  constructor(canvas, size, levels) {
    this.canvas = canvas;
    this.levels = levels;            // G values of the bands, e.g. [63, 127, 191, 255]
    this.undoStack = [];
    this.redoStack = [];
    this.onchange = () => {};        // called after every finished edit
    this.onhistory = () => {};       // called whenever undo or redo become (un)available
    // what else an edit may change and undo must bring back (units, caption...): the page
    // supplies it; snapshots carry it and restoring hands it back
    this.extra = () => null;
    this.onrestore = () => {};
    this.resize(size);
    this.#listen();
  }

  resize(size) {
    this.size = size;
    this.canvas.width = this.canvas.height = size;
    this.ctx = this.canvas.getContext("2d");
    this.image = this.ctx.createImageData(size, size);
    this.encoded = document.createElement("canvas");   // the map in its encoding, never shown
    this.encoded.width = this.encoded.height = size;
    this.encodedCtx = this.encoded.getContext("2d");
    this.encodedImage = this.encodedCtx.createImageData(size, size);
    this.bands = new Uint8Array(size * size);
    this.ridges = new Uint8Array(size * size);
    this.valleys = new Uint8Array(size * size);
    this.render();
  }

  // Change the canvas size, keeping the drawing (nearest neighbour).  Undo history is
  // per size, so it starts afresh.
  rescale(size) {
    const old = this.snapshot(), n = this.size;
    this.resize(size);
    for (let j = 0; j < size; j++) {
      const sj = Math.min(n - 1, Math.floor(((j + 0.5) * n) / size));
      for (let i = 0; i < size; i++) {
        const si = Math.min(n - 1, Math.floor(((i + 0.5) * n) / size)), p = j * size + i, q = sj * n + si;
        this.bands[p] = old.bands[q]; this.ridges[p] = old.ridges[q]; this.valleys[p] = old.valleys[q];
      }
    }
    this.forget();
    this.render();
    this.onchange("rescale");
  }

  // ------------------------------------------------------------------ state and undo
  snapshot() {
    return { bands: this.bands.slice(), ridges: this.ridges.slice(), valleys: this.valleys.slice(),
             extra: this.extra() };
  }
  restore(s) {
    this.bands.set(s.bands); this.ridges.set(s.ridges); this.valleys.set(s.valleys);
    this.render();
    if (s.extra !== null) this.onrestore(s.extra);
  }
  checkpoint() {                      // call before an edit, so it can be undone
    this.undoStack.push(this.snapshot());
    if (this.undoStack.length > UNDO_LIMIT) this.undoStack.shift();
    this.redoStack.length = 0;
    this.onhistory();
  }
  forget() {                          // the current map becomes the start: nothing to undo
    this.undoStack.length = 0;
    this.redoStack.length = 0;
    this.onhistory();
  }
  get canUndo() { return this.undoStack.length > 0; }
  get canRedo() { return this.redoStack.length > 0; }
  undo() {
    if (!this.undoStack.length) return false;
    this.redoStack.push(this.snapshot());
    this.restore(this.undoStack.pop());
    this.onhistory();
    this.onchange("undo");
    return true;
  }
  redo() {
    if (!this.redoStack.length) return false;
    this.undoStack.push(this.snapshot());
    this.restore(this.redoStack.pop());
    this.onhistory();
    this.onchange("redo");
    return true;
  }
  clear() {
    this.checkpoint();
    this.bands.fill(0); this.ridges.fill(0); this.valleys.fill(0);
    this.render();
    this.onchange("clear");
  }

  // ------------------------------------------------------------------ the map image
  // Redraw the visible canvas, or only the pixels of ``rect`` ({x0, y0, x1, y1}, inclusive):
  // a pointer move repaints what its brush touched, not the whole map (at 2048 px a full
  // redraw costs tens of ms and the pen would trail the pointer).
  render(rect = null) {
    const s = this.size, d = this.image.data;
    const { x0, y0, x1, y1 } = rect || { x0: 0, y0: 0, x1: s - 1, y1: s - 1 };
    if (x1 < x0 || y1 < y0) return;
    for (let j = y0; j <= y1; j++) {
      for (let i = j * s + x0, end = j * s + x1; i <= end; i++) {
        const c = this.ridges[i] ? RIDGE_RGB : this.valleys[i] ? VALLEY_RGB : null;
        d[4 * i] = c ? c[0] : 0;
        d[4 * i + 1] = c ? c[1] : this.levels[this.bands[i]];
        d[4 * i + 2] = c ? c[2] : 0;
        d[4 * i + 3] = 255;
      }
    }
    if (rect) this.ctx.putImageData(this.image, 0, 0, x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    else this.ctx.putImageData(this.image, 0, 0);
  }
  // The pixels of rows t..b-1, columns l..r-1 in the map encoding, into RGBA ``d``.
  #encodeInto(d, t, b, l, r) {
    const w = r - l;
    for (let j = t; j < b; j++) {
      for (let i = l, p = j * this.size + l, q = 4 * (j - t) * w; i < r; i++, p++, q += 4) {
        d[q] = this.ridges[p] ? 255 : 0;
        d[q + 1] = this.levels[this.bands[p]];
        d[q + 2] = this.valleys[p] ? 255 : 0;
        d[q + 3] = 255;
      }
    }
  }
  #encode() {
    this.#encodeInto(this.encodedImage.data, 0, this.size, 0, this.size);
    this.encodedCtx.putImageData(this.encodedImage, 0, 0);
    return this.encoded;
  }
  // The map as a PNG data URL; with ``box`` ([top, bottom, left, right)), that part of it only.
  dataURL(box = null) {
    if (!box) return this.#encode().toDataURL("image/png");
    const [t, b, l, r] = box, c = document.createElement("canvas");
    c.width = r - l; c.height = b - t;
    const cx = c.getContext("2d"), img = cx.createImageData(r - l, b - t);
    this.#encodeInto(img.data, t, b, l, r);
    cx.putImageData(img, 0, 0);
    return c.toDataURL("image/png");
  }
  toBlob(callback) { this.#encode().toBlob(callback, "image/png"); }

  // The layers as they are now (copies), to find later what an edit changed (changedBox).
  layers() {
    return { size: this.size, bands: this.bands.slice(), ridges: this.ridges.slice(), valleys: this.valleys.slice() };
  }
  // [top, bottom, left, right) of the pixels that differ from ``layers`` (an earlier
  // ``layers()``), its columns to a multiple of 4 (the layers are compared 4 pixels at a
  // time), grown to at least ``min`` px each way inside the map; null when none differs,
  // undefined when ``layers`` is of another size.
  changedBox(layers, min = 8) {
    const s = this.size;
    if (!layers || layers.size !== s) return undefined;
    const k = s % 4 === 0 ? 4 : 1, n = s / k;
    const view = (a) => (k === 4 ? new Uint32Array(a.buffer, a.byteOffset, a.length / 4) : a);
    const now = [this.bands, this.ridges, this.valleys].map(view), was = [layers.bands, layers.ridges, layers.valleys].map(view);
    let t = -1, b = -1, l = n, r = -1;
    for (let j = 0; j < s; j++) {
      let first = -1, last = -1;
      for (let c = 0; c < 3; c++) {
        const x = now[c], y = was[c], row = j * n;
        let f = 0;
        while (f < n && x[row + f] === y[row + f]) f++;
        if (f === n) continue;                     // this layer's row is unchanged
        if (first < 0 || f < first) first = f;
        let e = n - 1;
        while (e > last && x[row + e] === y[row + e]) e--;
        last = Math.max(last, e);
      }
      if (first >= 0) { if (t < 0) t = j; b = j; l = Math.min(l, first); r = Math.max(r, last); }
    }
    if (b < 0) return null;
    const grow = (lo, hi) => {   // [lo, hi) widened to at least min px, inside the map
      lo = Math.max(0, Math.min(lo - Math.ceil(Math.max(0, min - (hi - lo)) / 2), s - min));
      return [lo, Math.min(s, Math.max(hi, lo + min))];
    };
    const [t0, b0] = grow(t, b + 1), [l0, r0] = grow(l * k, (r + 1) * k);
    return [t0, b0, l0, r0];
  }

  // Set the layers from an RGB(A) pixel array of this size (a decoded map image).
  setPixels(rgba) {
    const n = this.size * this.size, lv = this.levels;
    for (let i = 0; i < n; i++) {
      const g = rgba[4 * i + 1];
      let best = 0;
      for (let k = 1; k < lv.length; k++) if (Math.abs(lv[k] - g) < Math.abs(lv[best] - g)) best = k;
      this.bands[i] = best;
      this.ridges[i] = rgba[4 * i] > 127 ? 1 : 0;
      this.valleys[i] = rgba[4 * i + 2] > 127 && !this.ridges[i] ? 1 : 0;
    }
    this.render();
  }
  // An image URL (data URL) at this size, undoable; ``alongside`` runs after the undo
  // checkpoint, for what changes with the map (units, caption), so undo restores it too.
  async load(url, alongside = null) {
    const img = new Image();
    img.src = url;
    await img.decode();
    const c = new OffscreenCanvas(this.size, this.size), cx = c.getContext("2d");
    cx.imageSmoothingEnabled = false;
    cx.drawImage(img, 0, 0, this.size, this.size);
    this.checkpoint();
    this.setPixels(cx.getImageData(0, 0, this.size, this.size).data);
    if (alongside) alongside();
    this.onchange("load");
  }

  // ------------------------------------------------------------------ painting
  // tool: {kind: "band", band: k} | {kind: "ridge"} | {kind: "valley"} | {kind: "eraser"}
  // The brush is centred on the pixel grid the way its diameter fits (odd: a pixel centre,
  // even: a pixel corner), so its footprint is the same pixel mask wherever it lands and a
  // stroke keeps one width along its length (unsnapped, a 2 px pen is 2 or 3 px wide by
  // turns: notched edges).
  stamp(x, y, diameter, tool, dirty = null) {
    const odd = Math.max(1, Math.round(diameter)) % 2 === 1;
    x = odd ? Math.floor(x) + 0.5 : Math.round(x);
    y = odd ? Math.floor(y) + 0.5 : Math.round(y);
    const r = diameter / 2, s = this.size;
    const x0 = Math.max(0, Math.floor(x - r)), x1 = Math.min(s - 1, Math.ceil(x + r));
    const y0 = Math.max(0, Math.floor(y - r)), y1 = Math.min(s - 1, Math.ceil(y + r));
    if (dirty) {
      dirty.x0 = Math.min(dirty.x0, x0); dirty.y0 = Math.min(dirty.y0, y0);
      dirty.x1 = Math.max(dirty.x1, x1); dirty.y1 = Math.max(dirty.y1, y1);
    }
    const r2 = Math.max(r * r, 0.5);
    for (let j = y0; j <= y1; j++) {
      for (let i = x0; i <= x1; i++) {
        const dx = i + 0.5 - x, dy = j + 0.5 - y;
        if (dx * dx + dy * dy > r2) continue;
        this.#paint(j * s + i, tool);
      }
    }
  }
  // Paint from a to b; returns the rectangle of pixels it may have changed. Brushes up to
  // 4 px stamp their snapped footprint every half pixel (even edges); larger ones paint the
  // capsule around the segment in one pass over its bounding box, each pixel once (stamping
  // a 256 px brush every half pixel cost tens of ms per pointer move on a 2048 px canvas).
  segment(a, b, diameter, tool) {
    if (diameter > 4) return this.#capsule(a, b, diameter / 2, tool);
    const len = Math.hypot(b.x - a.x, b.y - a.y), steps = Math.max(1, Math.ceil(len / 0.5));
    const dirty = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
    for (let k = 0; k <= steps; k++) {
      const t = k / steps;
      this.stamp(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, diameter, tool, dirty);
    }
    return dirty;
  }

  #paint(p, tool) {
    if (tool.kind === "band") this.bands[p] = tool.band;
    else if (tool.kind === "ridge") { this.ridges[p] = 1; this.valleys[p] = 0; }
    else if (tool.kind === "valley") { this.valleys[p] = 1; this.ridges[p] = 0; }
    else { this.ridges[p] = 0; this.valleys[p] = 0; }
  }

  #capsule(a, b, r, tool) {
    const s = this.size;
    const x0 = Math.max(0, Math.floor(Math.min(a.x, b.x) - r)), x1 = Math.min(s - 1, Math.ceil(Math.max(a.x, b.x) + r));
    const y0 = Math.max(0, Math.floor(Math.min(a.y, b.y) - r)), y1 = Math.min(s - 1, Math.ceil(Math.max(a.y, b.y) + r));
    const dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy, r2 = r * r;
    for (let j = y0; j <= y1; j++) {
      const py = j + 0.5 - a.y;
      for (let i = x0; i <= x1; i++) {
        const px = i + 0.5 - a.x;
        const t = len2 > 0 ? Math.min(1, Math.max(0, (px * dx + py * dy) / len2)) : 0;
        const ex = px - t * dx, ey = py - t * dy;
        if (ex * ex + ey * ey > r2) continue;
        this.#paint(j * s + i, tool);
      }
    }
    return { x0, y0, x1, y1 };
  }

  #point(e) {
    const r = this.canvas.getBoundingClientRect();
    return { x: ((e.clientX - r.left) / r.width) * this.size, y: ((e.clientY - r.top) / r.height) * this.size };
  }
  // Flood-fill the band region under (x, y) (4-connected pixels of its band) with ``band``;
  // strokes stay. Returns whether anything changed.
  fill(x, y, band) {
    const s = this.size, i0 = Math.floor(y) * s + Math.floor(x), from = this.bands[i0];
    if (from === band) return false;
    const stack = [i0];
    this.bands[i0] = band;
    while (stack.length) {
      const i = stack.pop(), cx = i % s;
      for (const j of [cx > 0 ? i - 1 : -1, cx < s - 1 ? i + 1 : -1, i - s, i + s]) {
        if (j >= 0 && j < s * s && this.bands[j] === from) { this.bands[j] = band; stack.push(j); }
      }
    }
    return true;
  }

  // The brush's diameter for a pointer event: a pen's pressure scales it (a light touch
  // draws at a quarter of the set size, full pressure at the set size); mouse and touch
  // draw at the set size.
  #diameterFor(e) {
    const d = this.diameter();
    if (e.pointerType !== "pen" || !(e.pressure > 0)) return d;
    return Math.max(1, Math.round(d * (0.25 + 0.75 * Math.min(1, e.pressure))));
  }

  #listen() {
    let last = null, aim = null;
    this.tool = { kind: "band", band: 0 };
    this.diameter = () => 12;
    this.fillMode = false;          // band tools fill the clicked region instead of painting
    this.smoothing = 0;             // 0..0.95: the pen trails the pointer (steadier lines)
    this.moveMs = [];               // time spent on each pointer move (paint + redraw), newest last
    this.onpointer = () => {};      // (point in map pixels or null, diameter): for the brush outline
    this.canvas.addEventListener("pointerdown", (e) => {
      if (e.button !== 0) return;
      try { this.canvas.setPointerCapture(e.pointerId); } catch (_) { /* synthetic events */ }
      const p = this.#point(e);
      if (this.fillMode && this.tool.kind === "band") {
        const x = Math.min(this.size - 1, p.x), y = Math.min(this.size - 1, p.y);
        if (this.bands[Math.floor(y) * this.size + Math.floor(x)] !== this.tool.band) {
          this.checkpoint();
          this.fill(x, y, this.tool.band);
          this.render();
          this.onchange("fill");
        }
        return;
      }
      this.checkpoint();
      last = aim = p;
      this.render(this.segment(last, last, this.#diameterFor(e), this.tool));
    });
    this.canvas.addEventListener("pointermove", (e) => {
      const p = this.#point(e);
      this.onpointer(p, this.diameter());
      if (!last) return;
      const t0 = performance.now();
      aim = p;
      // smoothing: the pen moves part of the way towards the pointer on each event
      const k = 1 - Math.min(0.95, Math.max(0, this.smoothing));
      const q = { x: last.x + (p.x - last.x) * k, y: last.y + (p.y - last.y) * k };
      this.render(this.segment(last, q, this.#diameterFor(e), this.tool));
      last = q;
      this.moveMs.push(performance.now() - t0);
      if (this.moveMs.length > 1000) this.moveMs.shift();
    });
    const end = (e) => {
      if (!last) return;
      if (aim && (aim.x !== last.x || aim.y !== last.y)) {   // the trailing pen catches up
        this.render(this.segment(last, aim, this.#diameterFor(e), this.tool));
      }
      last = aim = null;
      this.onchange("stroke");
    };
    this.canvas.addEventListener("pointerup", end);
    this.canvas.addEventListener("pointercancel", end);
    this.canvas.addEventListener("pointerleave", () => this.onpointer(null, 0));
  }
}
