// The page's state, one object, readable by tests and from the console as window.terrasketch.
export const state = {
  info: null,
  mode: "map",            // "map": the canvas's terrain; "blend": slot A/B interpolation
  slots: { a: null, b: null },  // interpolation slots' maps (data URLs)
  slotPixels: { a: null, b: null },  // the ground pixel size each slot was taken at
  canvasPixel: null,      // while blending: the canvas's own pixel size (the field shows the blend's)
  terrain: null,          // {heights, w, h, token, layers}: token names it to the server (null: unnamed),
                          // layers are the canvas's layers it was made from (null: not the canvas's)
  georef: null,           // {crs, transform} of a DEM upload's map: exports land where the DEM was
  generation: 0,          // terrains shown so far
  timings: [],            // round trips of /api/generate, ms (map encoded, sent, terrain drawn)
  editToTerrain: [],      // ms from the end of an edit (stroke, undo...) to its terrain drawn
  editAt: null,
  // where each round trip's ms went: map encoding, waiting (of which the server's model
  // call), heights decoding, drawing
  steps: { encode: [], wait: [], model: [], decode: [], paint: [] },
  boxAnswers: 0,          // terrains that came back as the box that changed, pasted into the last
  boxMaps: 0,             // maps sent as the box that changed since the terrain held (map_box)
  superseded: 0,          // requests aborted because a newer edit replaced them
  cancelled: 0,           // long jobs (variants, animations, exports) aborted: Cancel, Esc, or a new one replacing one
  msPerPixel: 1e-3,       // the server's model time per terrain pixel, last measured
  lastError: null,
  view: null,             // the 3D view (view3d.js's TerrainView; its ``frames`` counts what it drew)
};
window.terrasketch = state;

