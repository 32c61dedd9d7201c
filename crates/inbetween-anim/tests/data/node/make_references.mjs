// Reference values from independent implementations, for the tests of inbetween-anim:
//   three.js 0.187: LinearInterpolant (glTF LINEAR), DiscreteInterpolant (glTF STEP) and
//   QuaternionLinearInterpolant (slerp), on uneven key times;
//   bezier-easing 2.1 (the CSS cubic-bezier solver many web libraries use).
//
//   cd crates/inbetween-anim/tests/data/node && npm install && node make_references.mjs
import { writeFileSync } from "node:fs";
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

const three = {
  generator: `three.js ${THREE.REVISION}`,
  times,
  values,
  quaternions: quats,
  linear: run(THREE.LinearInterpolant, 2, values),
  step: run(THREE.DiscreteInterpolant, 2, values),
  slerp: run(THREE.QuaternionLinearInterpolant, 4, quats),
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
