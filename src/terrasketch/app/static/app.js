// The terrasketch page: wires the drawing canvas, the API and the two terrain views.
import { MapCanvas } from "./draw.js";
import { drawHillshade, pasteHeights } from "./shade.js";
import { TerrainView } from "./view3d.js";
import { call, report, status, terrain } from "./api.js";
import { cancelJob, estimateMs, jobRunning, longJob } from "./jobs.js";
import { state } from "./store.js";

const $ = (id) => document.getElementById(id);
const DEBOUNCE_MS = 40;
// keys that are shortcuts (see the help dialog), digits up to the number of bands
const SHORTCUT_KEYS = new Set(["1", "2", "3", "4", "5", "6", "7", "8", "9", "r", "v", "e", "f", "[", "]", "t", "s", "d", "?"]);

// ------------------------------------------------------------------ units
function units() {
  const min = parseFloat($("min-elev").value), max = parseFloat($("max-elev").value);
  const px = parseFloat($("pixel-size").value);
  if (!(max > min)) throw new Error("the maximum elevation must be above the minimum");
  if (!(px > 0)) throw new Error("the pixel size must be positive");
  return { min_elevation: min, max_elevation: max, pixel_size: px };
}
function setUnits(min, max, px) {
  $("min-elev").value = Math.round(min);
  $("max-elev").value = Math.round(max);
  $("pixel-size").value = +px.toPrecision(4);
  autoExaggeration();
}
// The vertical exaggeration for the units: true scale (1x) unless the relief is under a
// twelfth of the terrain's width, then just enough to show it at a twelfth, within the
// server's exaggeration range (/api/info). (Relief forced to a large share of the width, as
// before, made every plain a mountain range.)
const SHOWN_RELIEF = 1 / 12;
function autoExaggeration() {
  let u;
  try { u = units(); } catch (_) { return; }
  const [lo, hi] = state.info.exaggeration_range;
  const extent = u.pixel_size * (canvas ? canvas.size : state.info.size), relief = u.max_elevation - u.min_elevation;
  setExaggeration(Math.min(hi, Math.max(lo, (SHOWN_RELIEF * extent) / relief)));
}
function setExaggeration(x) {
  $("exaggeration").value = x.toFixed(1);
  $("exaggeration-out").textContent = (+$("exaggeration").value).toFixed(1);
  if (view) view.exaggeration = +$("exaggeration").value;
}

// ------------------------------------------------------------------ the terrain
let view = null;
let timer = null, current = null;   // the debounce timer; the AbortController of the request in flight
let note = "";   // said after the next terrain's timing (what changed with it), then dropped

// What the current terrain is, as the API describes it; with ``mapBox``, its map is that box
// of the canvas only (``map_box``), to paste into the map of the terrain the page holds.
function spec(mapBox = null) {
  // the terrain is made for the ground pixel size: finer pixels get a smoother terrain
  const px = parseFloat($("pixel-size").value), ground = px > 0 ? { pixel_size: px } : {};
  if (state.mode === "blend") {   // each slot made for the pixel size it was taken at
    return { map: state.slots.a, map_b: state.slots.b, g: parseFloat($("gamma").value),
             pixel_size: state.slotPixels.a, pixel_size_b: state.slotPixels.b };
  }
  const t = { map: canvas.dataURL(mapBox), temperature: parseFloat($("temperature").value), ...ground };
  if (mapBox) t.map_box = mapBox;
  if ($("sample").checked) t.seed = parseInt($("seed").value || "0", 10);
  return t;
}
// A map box is sent while it is at most this share of the canvas (past it, the whole map
// costs little more to encode and decode).
const MAP_BOX_SHARE = 0.5;

// A new terrain; ``token`` names it to the server, ``box`` is where it differs from the last,
// ``layers`` are the canvas's layers it was made from (canvas.layers()).
function show(heights, w, h, token = null, box = null, layers = null) {
  state.terrain = { heights, w, h, token, layers };
  paint(box);
  state.generation++;
  if (state.editAt !== null) { state.editToTerrain.push(performance.now() - state.editAt); state.editAt = null; }
}

function paint(box = null) {        // draw the current terrain in both views (the 2D one in ``box`` only)
  if (!state.terrain) return;
  const { heights, w, h } = state.terrain;
  let u;
  try { u = units(); } catch (e) { u = { min_elevation: 0, max_elevation: state.info.typical_relief_m, pixel_size: state.info.typical_pixel_size_m }; }
  const opts = { relief: u.max_elevation - u.min_elevation, pixel: u.pixel_size };
  drawHillshade($("shade"), heights, w, h, { ...opts, exaggeration: parseFloat($("exaggeration").value), sun: parseFloat($("sun").value) }, box);
  view.setTerrain(heights, w, h, opts);
}

// A new terrain for the current spec. Slider drags are debounced; a finished edit (``now``)
// goes at once. The latest wins: a request still in flight is aborted, so its terrain is
// never shown, and the server drops it unless its model call has already begun.
function regenerate(now = false) {
  clearTimeout(timer);
  if (now) fetchTerrain();
  else timer = setTimeout(fetchTerrain, DEBOUNCE_MS);
}
async function fetchTerrain() {
  if (current) { current.abort(); state.superseded++; }
  const ctl = current = new AbortController();
  // large canvases take a while: say so while waiting
  const slow = setTimeout(() => status(`generating ${canvas.size} px terrain…`), 250);
  try {
    const t0 = performance.now(), held = state.terrain;
    // the terrain shown now is the base: the page sends only the box of the map that changed
    // since that terrain's map, and the server may send only the box of heights that changed
    const layers = state.mode === "blend" ? null : canvas.layers();
    let box = held && held.token && layers ? canvas.changedBox(held.layers) : undefined;
    if (box === null) box = [0, 8, 0, 8];    // nothing changed (a slider): any box of the same pixels
    if (box && (box[1] - box[0]) * (box[3] - box[2]) > MAP_BOX_SHARE * canvas.size ** 2) box = undefined;
    let body = spec(box), t1 = performance.now(), r;
    if (held && held.token) body.base = held.token;
    try {
      r = await terrain(body, { signal: ctl.signal });
    } catch (e) {
      if (!box || e.status !== 409) throw e;
      body = { ...spec(), base: held.token };   // the server forgot the base's map: the whole map
      r = await terrain(body, { signal: ctl.signal });
    }
    if (ctl.signal.aborted) return;
    if (box) state.boxMaps++;
    const t2 = performance.now();
    let heights = r.heights;
    if (r.box) { heights = pasteHeights(held.heights, r.width, heights, r.box); state.boxAnswers++; }
    const t3 = performance.now();
    show(heights, r.width, r.height, r.token, r.box, layers);
    const t4 = performance.now(), ms = t4 - t0;
    state.timings.push(ms);
    const steps = state.steps;
    steps.encode.push(t1 - t0); steps.wait.push(t2 - t1); steps.model.push(r.ms);
    steps.decode.push(t3 - t2); steps.paint.push(t4 - t3);
    state.msPerPixel = r.ms / (r.width * r.height);
    const what = state.mode === "blend" ? `blend g = ${(+$("gamma").value).toFixed(2)}` : ($("sample").checked ? `sample, seed ${$("seed").value}` : "z = mu");
    status(`terrain (${what}) in ${ms.toFixed(0)} ms, model ${r.ms.toFixed(0)} ms${note}`);
    note = "";
  } catch (e) {
    if (e.name !== "AbortError") report(e);
  } finally {
    clearTimeout(slow);
    if (current === ctl) current = null;
  }
}

// ------------------------------------------------------------------ tools
let canvas = null;
const sizes = { band: 16, ridge: 2, valley: 2, eraser: 6 };

function selectTool(tool) {
  canvas.tool = tool;
  document.querySelectorAll("#tool-buttons button").forEach((b) => {
    const t = b.dataset.tool;
    b.classList.toggle("active", t === tool.kind && (t !== "band" || +b.dataset.band === tool.band));
  });
  $("brush-size").value = sizes[tool.kind];
  $("brush-size-out").textContent = sizes[tool.kind];
}
function setFillMode(on) {
  canvas.fillMode = on;
  $("fill-mode").checked = on;
  $("map").classList.toggle("fill-mode", on);
}
function toolFromButton(b) {
  return b.dataset.tool === "band" ? { kind: "band", band: +b.dataset.band } : { kind: b.dataset.tool };
}
function nudgeSize(delta) {
  const k = canvas.tool.kind;
  sizes[k] = Math.min(+$("brush-size").max, Math.max(1, sizes[k] + delta));
  selectTool(canvas.tool);
}

function download(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

async function fileToMap(file, size) {   // an uploaded map PNG -> data URL at this size
  return (await call(`/api/map?size=${size}`, undefined, { file })).map;
}

function leaveBlend() {
  if (state.mode !== "blend") return;
  state.mode = "map";
  $("blend-to-canvas").disabled = true;
  // the pixel-size field showed the blend's: back to the canvas's own
  if (state.canvasPixel) $("pixel-size").value = state.canvasPixel;
  state.canvasPixel = null;
}

async function realPatch() {
  await showPatch(call("/api/samples/random"));
}
async function showPatch(answer) {
  const r = await answer;
  await applyReal(r.map, r.meta, patchLabel(r));
}
async function galleryPatch(index) {
  const r = await call(`/api/samples/${index}`);
  await applyReal(r.map, r.meta, patchLabel(r));
}
function patchLabel(r) {
  return `held-out test patch #${r.index}${r.meta.place ? `, ${r.meta.place}` : ""} (${r.meta.source})`;
}
function applyReal(map, meta, label) {
  leaveBlend();
  // a real patch fills the canvas: a larger canvas shows it with finer pixels
  const scale = meta.size ? meta.size / canvas.size : state.info.size / canvas.size;
  const px = meta.pixel_size_m ? ((meta.pixel_size_m[0] + meta.pixel_size_m[1]) / 2) * scale : parseFloat($("pixel-size").value);
  // the units and caption change with the map, after its undo checkpoint: undo restores them
  return canvas.load(map, () => {
    setUnits(meta.elevation_min_m, meta.elevation_max_m, px);
    state.georef = meta.georef || null;   // a DEM upload's place: exports land there
    $("real-info").textContent = `${label}: ${Math.round(meta.elevation_min_m)}–${Math.round(meta.elevation_max_m)} m, ${px.toFixed(0)} m pixels`;
  });
}

// What an undo brings back besides the map: the units, exaggeration and caption of the time.
function pageExtras() {
  // (while blending, the field shows the blend's pixel size: the canvas's is kept aside)
  return { min: $("min-elev").value, max: $("max-elev").value, px: state.canvasPixel || $("pixel-size").value,
           exaggeration: $("exaggeration").value, caption: $("real-info").textContent, georef: state.georef };
}
function restoreExtras(x) {
  $("min-elev").value = x.min; $("max-elev").value = x.max;
  if (state.canvasPixel) state.canvasPixel = x.px; else $("pixel-size").value = x.px;
  setExaggeration(+x.exaggeration);
  $("real-info").textContent = x.caption;
  state.georef = x.georef || null;
}
// A georeferenced map (a DEM upload) stops being placed when its scale is changed by hand.
function dropGeoref(why) {
  if (!state.georef) return "";
  state.georef = null;
  return `; ${why}: exports are no longer placed where the DEM was`;
}

// ------------------------------------------------------------------ variants
// Thumbnails belong to the map, seed range and temperature they were made for: any change
// removes them, so a click never adopts a seed for a map it was not made from.
function dropVariants() {
  cancelJob("variants");
  const box = $("variant-thumbs");
  if (box.childElementCount) box.replaceChildren();
}

// Variant k is /api/generate with seed + k, fetched one by one: each thumbnail shows as it
// comes, the bar counts them, and Cancel keeps those already made.
async function showVariants() {
  const n = parseInt($("variant-count").value, 10), seed = parseInt($("seed").value || "0", 10);
  const map = canvas.dataURL(), temperature = parseFloat($("temperature").value);
  const box = $("variant-thumbs");
  box.replaceChildren();
  const u = units(), t0 = performance.now();
  const made = await longJob("variants", `making ${n} variants`, n * estimateMs(canvas.size ** 2), async (signal, progress) => {
    for (let k = 0; k < n; k++) {
      const r = await terrain({ map, seed: seed + k, temperature, pixel_size: u.pixel_size }, { signal });
      addThumb(box, r, seed + k, u);
      progress((k + 1) / n);
    }
    return n;
  });
  if (made) status(`${n} variants (seeds ${seed}–${seed + n - 1}) in ${(performance.now() - t0).toFixed(0)} ms; click one to adopt it`);
}
function addThumb(box, v, seed, u) {
  const c = document.createElement("canvas");
  drawHillshade(c, v.heights, v.width, v.height,
    { relief: u.max_elevation - u.min_elevation, pixel: u.pixel_size, exaggeration: parseFloat($("exaggeration").value) });
  c.title = `seed ${seed}: click to adopt`;
  c.dataset.seed = seed;
  c.addEventListener("click", () => {
    leaveBlend();
    $("sample").checked = true;
    $("seed").value = seed;
    box.querySelectorAll("canvas").forEach((x) => x.classList.toggle("adopted", x === c));
    regenerate(true);
  });
  box.appendChild(c);
}

// ------------------------------------------------------------------ interpolation
function clearSlots() {
  for (const w of ["a", "b"]) {
    state.slots[w] = state.slotPixels[w] = null;
    $(`slot-${w}`).removeAttribute("src"); $(`slot-${w}`).removeAttribute("title");
  }
  $("gamma").disabled = $("anim-gif").disabled = $("anim-zip").disabled = true;
}
// A slot keeps its map and the ground pixel size it was taken at (default: the canvas's now),
// so at g = 1 and g = 0 the blend is exactly that slot's own terrain.
function setSlot(which, url, px = null) {
  state.slots[which] = url;
  state.slotPixels[which] = px > 0 ? px : parseFloat(state.canvasPixel || $("pixel-size").value);
  $(`slot-${which}`).src = url;
  $(`slot-${which}`).title = `slot ${which.toUpperCase()}: made for ${+state.slotPixels[which].toPrecision(4)} m pixels`;
  const ready = state.slots.a && state.slots.b;
  $("gamma").disabled = $("anim-gif").disabled = $("anim-zip").disabled = !ready;
}
// The pixel size a blend at g is made for: the slots' mixed geometrically, as the server does.
function blendPixelSize(g = parseFloat($("gamma").value)) {
  const { a, b } = state.slotPixels;
  return g === 1 ? a : g === 0 ? b : a ** g * b ** (1 - g);
}
function blend() {
  if (!(state.slots.a && state.slots.b)) return;
  if (state.mode !== "blend") state.canvasPixel = $("pixel-size").value;
  state.mode = "blend";
  $("blend-to-canvas").disabled = false;
  $("gamma-out").textContent = (+$("gamma").value).toFixed(2);
  $("pixel-size").value = +blendPixelSize().toPrecision(4);   // what the blend is made for
  regenerate();
}
async function animation(format) {
  const frames = 24, body = { ...units(), map: state.slots.a, map_b: state.slots.b, frames, format,
                             pixel_size: state.slotPixels.a, pixel_size_b: state.slotPixels.b };
  const blob = await longJob("animation", `rendering ${frames} frames`, frames * estimateMs(canvas.size ** 2),
    async (signal) => (await call("/api/animation", body, { raw: true, signal })).blob());
  if (!blob) return;
  download(blob, format === "gif" ? "interpolation.gif" : "interpolation-frames.zip");
  status(`animation downloaded (${format === "gif" ? "GIF" : "ZIP of PNG frames"}, ${frames} frames A → B)`);
}

// ------------------------------------------------------------------ export
async function exportTerrain() {
  const format = $("format").value;
  const body = { ...units(), ...spec(), format, name: "terrain" };   // a blend: its slots' pixel sizes
  if (state.georef && state.mode === "map") { body.georef = state.georef; delete body.pixel_size; }
  if ($("unity").checked && (format === "r16" || format === "png16")) body.unity = true;
  const detail = $("mesh-detail").value;   // "": full grid; "N": at most N triangles; "eM": within M metres
  if (detail && ["glb", "obj", "stl"].includes(format)) {
    if (detail.startsWith("e")) body.max_error = +detail.slice(1);
    else body.max_triangles = +detail;
  }
  const got = await longJob("export", `exporting ${format}`, 2 * estimateMs(canvas.size ** 2), async (signal) => {
    const res = await call("/api/export", body, { raw: true, signal });
    return { name: (res.headers.get("Content-Disposition") || "").match(/filename="([^"]+)"/)?.[1] || "terrain",
             blob: await res.blob() };
  });
  if (!got) return;
  const { name, blob } = got;
  download(blob, name);
  const px = state.mode === "blend" ? +blendPixelSize(body.g).toPrecision(4) : body.pixel_size;
  status(`downloaded ${name} (${body.min_elevation}–${body.max_elevation} m, ${px} m pixels)`);
}

// ------------------------------------------------------------------ projects
// One file holds everything a session made: the map, its units and caption, the view, the
// sampling settings and the interpolation slots.
const PROJECT_FORMAT = "terrasketch-project";
function projectJSON() {
  return JSON.stringify({
    format: PROJECT_FORMAT, version: 1, model: state.info.model, size: canvas.size, map: canvas.dataURL(),
    // the canvas's own pixel size (while blending, the field shows the blend's)
    units: { min_elevation: +$("min-elev").value, max_elevation: +$("max-elev").value,
             pixel_size: +(state.canvasPixel || $("pixel-size").value) },
    caption: $("real-info").textContent, georef: state.georef,
    view: { exaggeration: +$("exaggeration").value, sun: +$("sun").value },
    sampling: { sample: $("sample").checked, seed: parseInt($("seed").value || "0", 10), temperature: +$("temperature").value },
    slots: { a: state.slots.a, b: state.slots.b },
    slot_pixel_sizes: { a: state.slotPixels.a, b: state.slotPixels.b },
  }, null, 1);
}
async function openProject(text, name) {
  let p;
  try { p = JSON.parse(text); } catch (_) { p = null; }
  if (!p || p.format !== PROJECT_FORMAT) throw new Error(`${name} is not a terrasketch project (save one with Save project)`);
  if (p.version !== 1) throw new Error(`${name} is a version ${p.version} project; this page reads version 1`);
  const sizes = [...$("canvas-size").options].map((o) => +o.value);
  if (!sizes.includes(p.size)) throw new Error(`${name} is a ${p.size} px project; this model offers ${sizes.join(", ")} px`);
  if (typeof p.map !== "string" || !p.map.startsWith("data:image/png")) throw new Error(`${name} has no map`);
  leaveBlend();
  if (p.size !== canvas.size) { $("canvas-size").value = p.size; changeCanvasSize(p.size); }
  await canvas.load(p.map, () => {
    setUnits(p.units.min_elevation, p.units.max_elevation, p.units.pixel_size);
    setExaggeration(+p.view.exaggeration);
    $("real-info").textContent = p.caption || "";
    state.georef = p.georef || null;
  });
  $("sun").value = p.view.sun; $("sun-out").textContent = `${p.view.sun}°`; view.setSun(+p.view.sun);
  $("sample").checked = !!p.sampling.sample; $("seed").value = p.sampling.seed;
  $("temperature").value = p.sampling.temperature; $("temperature-out").textContent = (+p.sampling.temperature).toFixed(2);
  clearSlots();
  // (a project saved before slots kept their pixel size: the project's own)
  for (const w of ["a", "b"]) if (p.slots && p.slots[w]) setSlot(w, p.slots[w], p.slot_pixel_sizes?.[w] || p.units.pixel_size);
  regenerate(true);
  status(`opened project ${name}`);
}

let changeCanvasSize = null;

// ------------------------------------------------------------------ start
// The model's facts in the page: its name, units, exaggeration range, and what a model without a latent cannot do.
function showModel(info) {
  $("model").textContent = `model ${info.model} · ${info.size} px`;
  $("pixel-size").value = +info.typical_pixel_size_m.toPrecision(4);
  [$("exaggeration").min, $("exaggeration").max] = info.exaggeration_range;
  $("max-elev").value = Math.round(info.typical_relief_m);
  autoExaggeration();
  if (!info.latent) {
    for (const id of ["sample", "seed", "temperature", "show-variants", "a-from-canvas", "b-from-canvas"]) $(id).disabled = true;
  }
}

// One brush per elevation band, lowest first.
function makeBandButtons(info) {
  const tools = $("tool-buttons");
  info.band_levels.slice().reverse().forEach((level, r) => {
    const k = info.band_levels.length - 1 - r;
    const b = document.createElement("button");
    b.dataset.tool = "band"; b.dataset.band = k;
    b.title = `elevation band ${k + 1} of ${info.bands} (${k + 1})`;
    b.innerHTML = `<i class="swatch" style="background:rgb(0,${level},0)"></i>Band ${k + 1}${k === 0 ? " (low)" : k === info.bands - 1 ? " (high)" : ""} <kbd>${k + 1}</kbd>`;
    tools.prepend(b);
  });
}

// The map canvas and the 3D view, wired to regeneration, undo and the page's extras.
function makeCanvas(info) {
  canvas = new MapCanvas($("map"), info.size, info.band_levels);
  canvas.diameter = () => sizes[canvas.tool.kind];
  canvas.onchange = () => { state.editAt = performance.now(); leaveBlend(); dropVariants(); regenerate(true); };
  state.moveMs = canvas.moveMs;
  canvas.extra = pageExtras;
  canvas.onrestore = restoreExtras;
  canvas.onhistory = () => { $("undo").disabled = !canvas.canUndo; $("redo").disabled = !canvas.canRedo; };
  canvas.onhistory();
  state.mapDataURL = () => canvas.dataURL();
  view = state.view = new TerrainView($("view3d"));
  view.exaggeration = parseFloat($("exaggeration").value);
}

// The canvas sizes the model offers, and what a change of size resets.
function makeCanvasSizes(info) {
  for (let k = 1; info.size * k <= info.max_canvas; k *= 2) {
    const o = document.createElement("option"), tiles = 2 * k - 1;   // half-overlapping tiles
    o.value = info.size * k;
    o.textContent = k === 1 ? `${info.size} px (one patch)`
      : info.one_pass ? `${info.size * k} px (one pass)` : `${info.size * k} px (${tiles}x${tiles} tiles)`;
    $("canvas-size").appendChild(o);
  }
  $("canvas-size").onchange = (e) => changeCanvasSize(+e.target.value);
  changeCanvasSize = (n) => {
    const k = n / canvas.size;
    for (const t of Object.keys(sizes)) sizes[t] = Math.max(1, Math.min(48 * (n / info.size), Math.round(sizes[t] * k)));
    $("brush-size").max = 48 * (n / info.size);
    leaveBlend();
    // the slots hold maps of the old size: interpolating them with this one would squeeze one
    const hadSlots = !!(state.slots.a || state.slots.b);
    clearSlots();
    canvas.rescale(n);
    autoExaggeration();
    selectTool(canvas.tool);
    const placed = dropGeoref("canvas size changed");
    const how = n <= info.size ? "one model patch" : info.one_pass ? "the model in one pass" : "terrain from overlapping model tiles";
    status(`canvas ${n} px: ${how} (undo history starts afresh${hadSlots ? "; interpolation slots emptied" : ""}${placed})`);
  };
}

// Tools, brush size, band fill, smoothing and the brush outline.
function wireTools() {
  const tools = $("tool-buttons");
  tools.addEventListener("click", (e) => { const b = e.target.closest("button"); if (b) selectTool(toolFromButton(b)); });
  $("brush-size").addEventListener("input", (e) => { sizes[canvas.tool.kind] = +e.target.value; $("brush-size-out").textContent = e.target.value; });
  $("fill-mode").onchange = () => setFillMode($("fill-mode").checked);
  $("smoothing").oninput = (e) => { canvas.smoothing = +e.target.value; $("smoothing-out").textContent = e.target.value; };
  // the brush's outline at its size follows the pointer over the map
  canvas.onpointer = (p, d) => {
    const o = $("brush-outline");
    o.hidden = !p || (canvas.fillMode && canvas.tool.kind === "band");
    if (o.hidden) return;
    const k = $("map").clientWidth / canvas.size;
    o.style.left = `${p.x * k}px`; o.style.top = `${p.y * k}px`;
    o.style.width = o.style.height = `${Math.max(3, d * k)}px`;
  };
}

// Projects, first-run hints, undo/redo, the map file, real patches (random, gallery, your DEM).
async function wireFiles(samples) {
  $("save-project").onclick = () => download(new Blob([projectJSON()], { type: "application/json" }), "terrain.terrasketch.json");
  $("load-project").onchange = async (e) => {
    const f = e.target.files[0]; e.target.value = "";
    if (!f) return;
    try { await openProject(await f.text(), f.name); } catch (err) { report(err); }
  };
  if (!localStorage.getItem("terrasketch.hints-seen")) $("hints").hidden = false;
  $("hints-ok").onclick = () => { $("hints").hidden = true; localStorage.setItem("terrasketch.hints-seen", "1"); };
  $("undo").onclick = () => canvas.undo();
  $("redo").onclick = () => canvas.redo();
  // a cleared map is no longer the patch or DEM it came from: its place and caption go
  // (after the undo checkpoint, so undo brings them back); the units stay the user's
  $("clear").onclick = () => { canvas.clear(); state.georef = null; $("real-info").textContent = ""; };
  $("save-map").onclick = () => canvas.toBlob((b) => download(b, "map.png"));
  $("load-map").onchange = async (e) => {
    const f = e.target.files[0]; e.target.value = "";
    if (!f) return;
    try { leaveBlend(); await canvas.load(await fileToMap(f, canvas.size), () => { state.georef = null; }); status(`loaded map ${f.name}`); } catch (err) { report(err); }
  };
  $("random-real").onclick = () => realPatch().catch(report);
  for (const g of (await samples).samples) {
    const o = document.createElement("option");
    o.value = g.index;
    o.textContent = `${g.place || `patch #${g.index}`}: ${Math.round(g.elevation_min_m)}–${Math.round(g.elevation_max_m)} m`;
    $("gallery").appendChild(o);
  }
  $("gallery").onchange = (e) => { if (e.target.value !== "") galleryPatch(+e.target.value).catch(report); e.target.value = ""; e.target.blur(); };
  $("load-dem").onchange = async (e) => {
    const f = e.target.files[0]; e.target.value = "";
    if (!f) return;
    status(`reading ${f.name}…`);
    try {
      const r = await call(`/api/map/from-dem?size=${canvas.size}&filename=${encodeURIComponent(f.name)}`, undefined, { file: f });
      await applyReal(r.map, r.meta, `${f.name}${r.meta.cropped ? " (centre square)" : ""}`);
    } catch (err) { report(err); }
  };
}

// Sampling (seed, temperature, variants), the views, the units.
function wireSamplingAndView() {
  $("sample").onchange = () => { leaveBlend(); regenerate(); };
  $("seed").onchange = () => { if ($("sample").checked) { leaveBlend(); regenerate(); } };
  $("temperature").oninput = (e) => { $("temperature-out").textContent = (+e.target.value).toFixed(2); dropVariants(); if ($("sample").checked && state.mode === "map") regenerate(); };
  $("show-variants").onclick = () => showVariants().catch(report);

  $("exaggeration").oninput = (e) => { setExaggeration(+e.target.value); paint(); };
  $("sun").oninput = (e) => { $("sun-out").textContent = `${e.target.value}°`; view.setSun(+e.target.value); paint(); };
  $("reset-view").onclick = () => view.resetCamera();
  for (const id of ["min-elev", "max-elev", "pixel-size"]) $(id).onchange = () => {
    try {
      units(); autoExaggeration(); paint();
      if (id !== "pixel-size") { status("units updated"); return; }
      if (state.mode === "blend") {
        // the field shows the blend's pixel size: both slots scaled alike to give it
        const k = parseFloat($("pixel-size").value) / blendPixelSize();
        for (const w of ["a", "b"]) setSlot(w, state.slots[w], state.slotPixels[w] * k);
        note = `; made for ${+$("pixel-size").value} m pixels (both slots scaled by ${+k.toPrecision(3)})`;
        status(`units updated${note}`);
        regenerate(true);
        return;
      }
      // the texture follows the pixel size: a new terrain, and variants made for the old one go
      note = `; made for ${+$("pixel-size").value} m pixels${dropGeoref("pixel size changed")}`;
      status(`units updated${note}`);
      dropVariants(); regenerate(true);
    } catch (e) { report(e); }
  };
}

// Interpolation slots, animation, export, help and Cancel.
function wireSlotsAndExport() {
  $("a-from-canvas").onclick = () => { setSlot("a", canvas.dataURL()); blend(); };
  $("b-from-canvas").onclick = () => { setSlot("b", canvas.dataURL()); blend(); };
  for (const w of ["a", "b"]) {
    $(`${w}-file`).onchange = async (e) => {
      const f = e.target.files[0]; e.target.value = "";
      if (!f) return;
      try { setSlot(w, await fileToMap(f, canvas.size)); blend(); } catch (err) { report(err); }
    };
  }
  $("gamma").oninput = blend;
  $("anim-gif").onclick = () => animation("gif").catch(report);
  $("anim-zip").onclick = () => animation("zip").catch(report);
  $("blend-to-canvas").onclick = () => { leaveBlend(); regenerate(); };
  $("download").onclick = () => exportTerrain().catch(report);
  $("help-button").onclick = () => $("help").showModal();
  $("cancel").onclick = () => cancelJob();
}

// Keyboard shortcuts (a focused dropdown keeps its own keys; the help dialog has the keyboard).
function wireKeys(info) {
  document.addEventListener("keydown", (e) => {
    if ($("help").open) return;   // the help dialog has the keyboard (Esc closes it)
    if (e.key === "Escape" && jobRunning()) { e.preventDefault(); cancelJob(); return; }
    if (e.target.matches("input[type=number], input[type=text]")) return;
    const k = e.key.toLowerCase();
    // a focused dropdown keeps its own keys (arrows, Enter, space, Home/End); a shortcut
    // key is the shortcut, not a jump to the option starting with that letter
    if (e.target.matches("select")) {
      if (!(SHORTCUT_KEYS.has(k) || ((e.ctrlKey || e.metaKey) && "zy".includes(k)))) return;
      e.preventDefault();
    }
    if ((e.ctrlKey || e.metaKey) && k === "z") { e.preventDefault(); e.shiftKey ? canvas.redo() : canvas.undo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === "y") { e.preventDefault(); canvas.redo(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const band = parseInt(e.key, 10);
    if (band >= 1 && band <= info.bands) selectTool({ kind: "band", band: band - 1 });
    else if (k === "r") selectTool({ kind: "ridge" });
    else if (k === "v") selectTool({ kind: "valley" });
    else if (k === "e") selectTool({ kind: "eraser" });
    else if (k === "f") setFillMode(!canvas.fillMode);
    else if (e.key === "[") nudgeSize(-1);
    else if (e.key === "]") nudgeSize(1);
    else if (k === "t") realPatch().catch(report);
    else if (k === "s" && info.latent) showVariants().catch(report);
    else if (k === "d") exportTerrain().catch(report);
    else if (e.key === "?") $("help").showModal();
  });
}

async function main() {
  // what the page opens with, asked for at once (none waits on another); a failure is
  // reported where it is awaited
  const opening = { info: call("/api/info"), samples: call("/api/samples"), first: call("/api/samples/random?seed=0") };
  for (const p of Object.values(opening)) p.catch(() => {});
  state.info = await opening.info;
  const info = state.info;
  showModel(info);
  makeBandButtons(info);
  makeCanvas(info);
  makeCanvasSizes(info);
  wireTools();
  await wireFiles(opening.samples);
  wireSamplingAndView();
  wireSlotsAndExport();
  wireKeys(info);
  selectTool({ kind: "band", band: 0 });
  await showPatch(opening.first);   // open on a real held-out patch, so there is terrain to look at at once
  canvas.forget();      // ... which is where undo stops (not at the blank canvas before it)
}

main().catch(report);
