// The 3D view: one height-field mesh, updated in place, with orbit controls and a sun.
import * as THREE from "./vendor/three.bundle.js";
import { OrbitControls } from "./vendor/three.bundle.js";
import { colour } from "./shade.js";

const MAX_SIDE = 256;
// How long the camera may glide on after the controls are let go (ms).
const GLIDE_MS = 1500;
// The palette as linear vertex colours (the palette is sRGB), sampled at LINEAR_STEPS + 1 heights.
const LINEAR_STEPS = 1023;
const LINEAR = (() => {
  const t = new Float32Array(3 * (LINEAR_STEPS + 1)), rgb = [0, 0, 0];
  for (let i = 0; i <= LINEAR_STEPS; i++) {
    colour(i / LINEAR_STEPS, rgb);
    for (let c = 0; c < 3; c++) t[3 * i + c] = rgb[c] ** 2.2;
  }
  return t;
})();

export class TerrainView {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x0d1014);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.controls.maxPolarAngle = Math.PI * 0.49;
    // Frames are drawn while the controls are held and while the camera glides after the
    // release (damping), for GLIDE_MS at most (what is left of it then is far under a pixel),
    // and none while the view is still: an idle page costs no CPU. A camera move is drawn
    // once, in the next frame, however many pointer events moved it.
    this.held = false;
    this.looping = false;
    this.released = 0;
    this.moved = false;
    const tick = () => {
      const moving = this.controls.update();
      if (this.moved) { this.moved = false; this.draw(); }
      if (this.held || (moving && performance.now() - this.released < GLIDE_MS)) requestAnimationFrame(tick);
      else this.looping = false;
    };
    const wake = () => { if (!this.looping) { this.looping = true; requestAnimationFrame(tick); } };
    this.controls.addEventListener("change", () => { this.moved = true; wake(); });
    this.controls.addEventListener("start", () => { this.held = true; wake(); });
    this.controls.addEventListener("end", () => { this.held = false; this.released = performance.now(); wake(); });
    this.scene.add(new THREE.HemisphereLight(0xdde8ff, 0x2a2418, 0.9));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.2);
    this.scene.add(this.sun);
    this.material = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.95, metalness: 0 });
    this.mesh = null;
    this.exaggeration = 2;
    this.relief = 1000;   // metres spanned by heights 0..1
    this.extent = 3840;   // ground metres across the terrain
    this.setSun(315);
    this.resetCamera();
    new ResizeObserver(() => this.#fit()).observe(container);
    this.#fit();
    this.frames = 0;      // rendered frames, for tests and the curious
  }

  #fit() {
    const w = this.container.clientWidth, h = this.container.clientHeight;
    if (!w || !h) return;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.draw();
  }

  resetCamera() {
    this.camera.position.set(0.0, 0.75, 1.05);
    this.controls.target.set(0, 0.05, 0);
    this.controls.update();
    this.draw();
  }

  setSun(azimuth) {   // degrees clockwise from north (-z), 45 degrees up
    const a = (azimuth * Math.PI) / 180;
    this.sun.position.set(Math.sin(a), Math.SQRT2 / 1.4, -Math.cos(a));
    this.draw();
  }

  // heights: Float32Array (w*h, 0..1); relief and pixel size in metres.  Terrains over
  // MAX_SIDE vertices a side are shown subsampled (the 2D view and exports keep every pixel).
  setTerrain(heights, w, h, { relief, pixel } = {}) {
    if (relief) this.relief = relief;
    if (pixel) this.extent = pixel * Math.max(w, h);
    const step = Math.ceil(Math.max(w, h) / MAX_SIDE);
    if (step > 1) {
      const sw = Math.ceil(w / step), sh = Math.ceil(h / step), sub = new Float32Array(sw * sh);
      for (let j = 0; j < sh; j++) for (let i = 0; i < sw; i++) sub[j * sw + i] = heights[Math.min(h - 1, j * step) * w + Math.min(w - 1, i * step)];
      heights = sub; w = sw; h = sh;
    }
    if (!this.mesh || this.w !== w || this.h !== h) {
      if (this.mesh) { this.scene.remove(this.mesh); this.mesh.geometry.dispose(); }
      const g = new THREE.PlaneGeometry(w / Math.max(w, h), h / Math.max(w, h), w - 1, h - 1);
      g.rotateX(-Math.PI / 2);   // lie flat, y up; row 0 (north) at -z
      g.setAttribute("color", new THREE.BufferAttribute(new Float32Array(w * h * 3), 3));
      this.mesh = new THREE.Mesh(g, this.material);
      this.scene.add(this.mesh);
      this.w = w; this.h = h;
    }
    this.heights = heights;
    this.#apply();
  }

  setExaggeration(x) { this.exaggeration = x; if (this.heights) this.#apply(); }

  #apply() {
    const g = this.mesh.geometry, pos = g.attributes.position.array, col = g.attributes.color.array;
    const scale = (this.relief / this.extent) * this.exaggeration, hs = this.heights;
    for (let i = 0; i < hs.length; i++) {
      pos[3 * i + 1] = hs[i] * scale;
      const k = 3 * Math.round(Math.min(1, Math.max(0, hs[i])) * LINEAR_STEPS);
      col[3 * i] = LINEAR[k]; col[3 * i + 1] = LINEAR[k + 1]; col[3 * i + 2] = LINEAR[k + 2];
    }
    g.attributes.position.needsUpdate = true;
    g.attributes.color.needsUpdate = true;
    this.#normals(pos, g.attributes.normal);
    g.computeBoundingSphere();
    this.draw();
  }

  // Vertex normals of the height grid from central differences (one-sided at the edges): what
  // three's computeVertexNormals gives a grid, up to how it weights the faces, in a tenth
  // of the time (a 256 x 256 mesh: ~13 ms there).
  #normals(pos, attr) {
    const w = this.w, h = this.h, n = attr.array;
    const dx = pos[3] - pos[0], dz = pos[3 * w + 2] - pos[2];   // the grid's steps along x and z
    for (let j = 0; j < h; j++) {
      const j0 = j > 0 ? j - 1 : j, j1 = j < h - 1 ? j + 1 : j;
      for (let i = 0; i < w; i++) {
        const i0 = i > 0 ? i - 1 : i, i1 = i < w - 1 ? i + 1 : i;
        const sx = (pos[3 * (j * w + i1) + 1] - pos[3 * (j * w + i0) + 1]) / ((i1 - i0) * dx);
        const sz = (pos[3 * (j1 * w + i) + 1] - pos[3 * (j0 * w + i) + 1]) / ((j1 - j0) * dz);
        const inv = 1 / Math.sqrt(sx * sx + sz * sz + 1), q = 3 * (j * w + i);
        n[q] = -sx * inv; n[q + 1] = inv; n[q + 2] = -sz * inv;
      }
    }
    attr.needsUpdate = true;
  }

  draw() {
    this.renderer.render(this.scene, this.camera);
    this.frames++;
  }
}
