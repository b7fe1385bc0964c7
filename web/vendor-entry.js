// The parts of three.js the app uses, bundled into one ES module.
export * from "three";
export { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
