// Reference values from independent implementations, for the tests of inbetween-anim:
//   three.js 0.187: LinearInterpolant (glTF LINEAR), DiscreteInterpolant (glTF STEP),
//   QuaternionLinearInterpolant (slerp) and GLTFLoader's GLTFCubicSplineInterpolant (glTF
//   CUBICSPLINE; the class is not exported, so its source is taken from GLTFLoader.js
//   and evaluated as is), on uneven key times;
//   bezier-easing 2.1 (the CSS cubic-bezier solver many web libraries use).
//
//   cd crates/inbetween-anim/tests/data/node && npm install && node make_references.mjs
import { readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import * as THREE from "three";
import BezierEasing from "bezier-easing";

const times = [0.0, 0.3, 1.1, 1.5, 2.75];
const values = [0.0, 2.0, -1.0, 0.5, 3.0, 1.0, 4.0, 4.0, -2.0, 0.25]; // 2 components per key
const queries = [];
for (let i = 0; i <= 60; i++) queries.push((2.75 * i) / 60);
queries.push(0.3, 1.1, 1.5, 0.2999999, 1.5000001);

function run(Kind, stride, vals) {
  const interp = new Kind(new Float64Array(times), new Float64Array(vals), stride, new Float64Array(stride));
  return queries.map((t) => [t, Array.from(interp.evaluate(t))]);
}

// Quaternion keys (x, y, z, w), unit, one with a flipped sign to exercise the short way.
const quats = [];
for (const [ax, ay, az, angle, sign] of [
  [0, 0, 1, 0.0, 1],
  [0, 0, 1, 0.8, 1],
  [1, 1, 0, 1.4, -1],
  [0, 1, 0, 2.2, 1],
  [1, 0, 1, 2.9, 1],
]) {
  const q = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(ax, ay, az).normalize(), angle);
  quats.push(sign * q.x, sign * q.y, sign * q.z, sign * q.w);
}

// GLTFCubicSplineInterpolant, from the loader's source (brace-matched class body).
const require = createRequire(import.meta.url);
const loaderPath = require.resolve("three/examples/jsm/loaders/GLTFLoader.js");
const loader = readFileSync(loaderPath, "utf8");
const start = loader.indexOf("class GLTFCubicSplineInterpolant");
let depth = 0, end = loader.indexOf("{", start);
for (let i = end; i < loader.length; i++) {
  if (loader[i] === "{") depth++;
  if (loader[i] === "}" && --depth === 0) { end = i + 1; break; }
}
const CubicSpline = new Function("Interpolant", loader.slice(start, end) + "; return GLTFCubicSplineInterpolant;")(THREE.Interpolant);
// glTF CUBICSPLINE layout per key: in tangent, value, out tangent (2 components each).
const tangentsIn = [1.0, -2.0, 0.5, 0.5, -3.0, 1.0, 0.0, 2.0, 4.0, -1.0];
const tangentsOut = [0.0, 1.0, -1.5, 2.0, 1.0, -1.0, 2.5, 0.0, -2.0, 3.0];
const cubicValues = [];
for (let k = 0; k < times.length; k++) {
  cubicValues.push(tangentsIn[2 * k], tangentsIn[2 * k + 1], values[2 * k], values[2 * k + 1], tangentsOut[2 * k], tangentsOut[2 * k + 1]);
}

const three = {
  generator: `three.js ${THREE.REVISION}`,
  times,
  values,
  quaternions: quats,
  linear: run(THREE.LinearInterpolant, 2, values),
  step: run(THREE.DiscreteInterpolant, 2, values),
  slerp: run(THREE.QuaternionLinearInterpolant, 4, quats),
  in_tangents: tangentsIn,
  out_tangents: tangentsOut,
  cubicspline: run(CubicSpline, 2, cubicValues),
};
writeFileSync("../three.json", JSON.stringify(three, null, 1));

const curves = {
  ease: [0.25, 0.1, 0.25, 1.0],
  "ease-in-out": [0.42, 0.0, 0.58, 1.0],
  overshoot: [0.34, 1.56, 0.64, 1.0],
  anticipate: [0.36, -0.6, 0.5, 1.0],
  "steep-start": [0.0, 1.0, 0.0, 1.0],
  "near-step": [1.0, 0.0, 0.0, 1.0],
};
const easing = Object.entries(curves).map(([name, p]) => {
  const f = BezierEasing(...p);
  const samples = [];
  for (let i = 0; i <= 100; i++) samples.push([i / 100, f(i / 100)]);
  return { name, params: p, samples };
});
writeFileSync("../bezier_easing.json", JSON.stringify(easing, null, 1));
console.log("wrote ../three.json and ../bezier_easing.json");
