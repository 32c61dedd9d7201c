// The browser editor end to end: the page built by scripts/web, opened from the file
// system in Debian's headless Chromium, driven by the pointer as a user would, and its
// results checked against computations of this file's own (de Casteljau, dense
// sampling, arc length by summed chords).
//
//   node --test crates/inbetween-web/browser-tests/editor.test.mjs
//
// EDITOR_DIR is the built page (default target/editor-test, from the repository root),
// SCREENSHOT_DIR where the screenshots go (target/editor-screenshots), CHROMIUM the
// browser (/usr/bin/chromium). scripts/web-test builds the page and runs this.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { execFileSync } from "node:child_process";
import { join, resolve, dirname } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "../../..");
const editorDir = resolve(root, process.env.EDITOR_DIR ?? "target/editor-test");
const screenshotDir = resolve(root, process.env.SCREENSHOT_DIR ?? "target/editor-screenshots");
const inbetween = resolve(root, process.env.INBETWEEN_BIN ?? "target/debug/inbetween");

let browser;
let page;
const problems = [];

before(async () => {
  // (Playwright starts Chromium with a new empty profile of its own.)
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: [
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--no-first-run",
    ],
  });
  page = await browser.newPage({ viewport: { width: 900, height: 1600 } });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("console", (m) => m.type() === "error" && problems.push(`console: ${m.text()}`));
  await page.goto(pathToFileURL(join(editorDir, "index.html")).href);
  await page.waitForFunction(() => window.inbetween && window.inbetween.ready, null, { timeout: 15000 });
  mkdirSync(screenshotDir, { recursive: true });
  await page.locator("body").screenshot({ path: join(screenshotDir, "editor-start.png") });
});

after(async () => {
  if (page) {
    await page.locator("body").screenshot({ path: join(screenshotDir, "editor.png") });
  }
  await browser?.close();
});

const state = () => page.evaluate(() => window.inbetween.state());

// --- Independent geometry --------------------------------------------------------------
function bezier(p, u) {
  const l = (a, b) => [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u];
  const [a, b, c] = [l(p[0], p[1]), l(p[1], p[2]), l(p[2], p[3])];
  return l(l(a, b), l(b, c));
}
function dense(points, perSegment) {
  const out = [points[0]];
  for (let j = 0; j + 3 < points.length; j += 3) {
    for (let i = 1; i <= perSegment; i++) out.push(bezier(points.slice(j, j + 4), i / perSegment));
  }
  return out;
}
function distanceToPolyline(p, poly) {
  let best = Infinity;
  for (let i = 0; i + 1 < poly.length; i++) {
    const [a, b] = [poly[i], poly[i + 1]];
    const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
    const l2 = dx * dx + dy * dy;
    const u = l2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy));
  }
  return best;
}
const chordLength = (poly) => poly.slice(1).reduce((s, p, i) => s + Math.hypot(p[0] - poly[i][0], p[1] - poly[i][1]), 0);
const worstDeviation = (s) => Math.max(...dense(s.points, 1500).map((p) => distanceToPolyline(p, s.flat.points)));

// A press at `from`, a move to `to` in `steps` pointer events and a release, in the
// coordinates of the curve canvas or the track (`mapping`: the page's own conversion).
async function drag(mapping, from, to, steps) {
  const [a, b] = await page.evaluate(([m, f, t]) => [window.inbetween[m](...f), window.inbetween[m](...t)], [mapping, from, to]);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps });
  await page.mouse.up();
}
const dragCurvePoint = (from, to) => drag("curveToPage", from, to, 6);
const dragKey = (from, to) => drag("trackToPage", from, to, 12);
async function setRange(id, value) {
  await page.evaluate(([id, v]) => {
    const input = document.getElementById(id);
    input.value = String(v);
    input.dispatchEvent(new Event("input"));
  }, [id, value]);
}

// --- The tests, in the order a user would meet them ------------------------------------
test("the page starts with a polyline within its tolerance of the curve", async () => {
  const s = await state();
  assert.equal(s.points.length, 7);
  assert.ok(s.flat.points.length > 10, `${s.flat.points.length} vertices`);
  assert.ok(s.flat.deviation <= s.tolerance, `measured ${s.flat.deviation} over ${s.tolerance}`);
  const worst = worstDeviation(s);
  assert.ok(worst <= s.tolerance, `sampled ${worst} over ${s.tolerance}`);
  assert.ok(worst > 0.5 * s.tolerance, `sampled ${worst}: far fewer segments would do`);
  assert.deepEqual(s.continuity, ["C1"]);
  assert.match(await page.textContent("#curve-status"), /segments · measured deviation/);
});

test("dragging a handle moves it under the pointer and keeps the joint G1", async () => {
  const before = await state();
  const other = Math.hypot(before.points[4][0] - before.points[3][0], before.points[4][1] - before.points[3][1]);
  await dragCurvePoint(before.points[2], [300, 60]);
  const s = await state();
  assert.ok(Math.hypot(s.points[2][0] - 300, s.points[2][1] - 60) < 1e-6, `handle at ${s.points[2]}`);
  const a = [s.points[3][0] - s.points[2][0], s.points[3][1] - s.points[2][1]];
  const b = [s.points[4][0] - s.points[3][0], s.points[4][1] - s.points[3][1]];
  const cross = a[0] * b[1] - a[1] * b[0];
  assert.ok(Math.abs(cross) < 1e-9 * Math.hypot(...a) * Math.hypot(...b), "the handles stay collinear");
  assert.ok(a[0] * b[0] + a[1] * b[1] > 0, "and point the same way through the joint");
  assert.ok(Math.abs(Math.hypot(...b) - other) < 1e-9, "the other handle keeps its length");
  assert.deepEqual(s.continuity, ["G1"]);
  assert.ok(worstDeviation(s) <= s.tolerance);
});

test("free handles move alone and the joint becomes a corner", async () => {
  await page.selectOption("#mode", "0");
  const before = await state();
  await dragCurvePoint(before.points[4], [600, 200]);
  const s = await state();
  assert.deepEqual(s.points[2], before.points[2]);
  assert.deepEqual(s.continuity, ["C0"]);
  await page.selectOption("#mode", "2");
  assert.deepEqual((await state()).continuity, ["C1"], "mirrored mode makes it C1 again");
});

test("a smaller tolerance gives more segments, all within it", async () => {
  const coarse = await state();
  await setRange("tolerance", -2);
  const fine = await state();
  assert.ok(Math.abs(fine.tolerance - 0.01) < 1e-12);
  // The count grows as the square root of the tolerance ratio (25 here).
  const ratio = (fine.flat.points.length - 1) / (coarse.flat.points.length - 1);
  assert.ok(ratio > 3.5 && ratio < 6.5, `ratio ${ratio}`);
  assert.ok(worstDeviation(fine) <= fine.tolerance);
  await setRange("tolerance", -0.6);
});

test("double-clicking the curve splits it there; shift-clicking the joint merges it back", async () => {
  const before = await state();
  const on = before.flat.points[Math.floor(before.flat.points.length / 5)];
  const [x, y] = await page.evaluate((p) => window.inbetween.curveToPage(...p), on);
  await page.mouse.dblclick(x, y);
  const split = await state();
  assert.equal(split.points.length, 10);
  assert.equal(split.continuity.length, 2);
  assert.ok(Math.hypot(split.points[3][0] - on[0], split.points[3][1] - on[1]) < 0.5, "the new joint is where the click was");
  const poly = dense(split.points, 400);
  const moved = Math.max(...dense(before.points, 400).map((p) => distanceToPolyline(p, poly)));
  assert.ok(moved < 0.01, `the shape moved by ${moved}`);
  const [jx, jy] = await page.evaluate((p) => window.inbetween.curveToPage(...p), split.points[3]);
  await page.keyboard.down("Shift");
  await page.mouse.click(jx, jy);
  await page.keyboard.up("Shift");
  const merged = await state();
  assert.equal(merged.points.length, 7);
  merged.points.forEach((p, i) => assert.ok(Math.hypot(p[0] - before.points[i][0], p[1] - before.points[i][1]) < 1e-6, `point ${i}`));
});

test("keys follow the pointer, and one dragged past its neighbour is refused with the library's message", async () => {
  const before = await state();
  await dragKey(before.keys[1], [2.0, 0.5]);
  let s = await state();
  assert.ok(Math.abs(s.keys[1][0] - 2.0) < 1e-6 && Math.abs(s.keys[1][1] - 0.5) < 1e-6, `key at ${s.keys[1]}`);
  assert.equal(s.error, "");
  await dragKey(s.keys[1], [3.5, 0.5]);
  s = await state();
  assert.notEqual(s.error, "", "the refusal is shown");
  assert.ok(s.keys[1][0] < s.keys[2][0], "the keys stay in order");
  assert.ok(s.keys[1][0] > 2.0, "the key went as far as its neighbour allows");
});

test("the marker is on the curve at the fraction of its length the track gives", async () => {
  await page.selectOption("#key-mode", "3");
  for (const t of [0.7, 2.0, 3.3]) {
    await setRange("time", t);
    const s = await state();
    const value = await page.evaluate((t) => window.inbetween.api.trackValue(t), t);
    const samples = dense(s.points, 20000);
    let nearest = 0;
    samples.forEach((p, i) => {
      if (Math.hypot(p[0] - s.marker[0], p[1] - s.marker[1]) < Math.hypot(samples[nearest][0] - s.marker[0], samples[nearest][1] - s.marker[1])) nearest = i;
    });
    const onCurve = Math.hypot(samples[nearest][0] - s.marker[0], samples[nearest][1] - s.marker[1]);
    assert.ok(onCurve < 0.05, `the marker is ${onCurve} px off the curve`);
    const fraction = chordLength(samples.slice(0, nearest + 1)) / chordLength(samples);
    assert.ok(Math.abs(fraction - Math.min(1, Math.max(0, value))) < 2e-3, `at ${t} s: ${fraction} against ${value}`);
  }
  assert.match(await page.textContent("#track-status"), /Catmull-Rom · progress/);
});

test("bad input through the module is refused with a message and changes nothing", async () => {
  const before = await state();
  const messages = await page.evaluate(() => {
    const ib = window.inbetween.api;
    let flatten = "";
    try {
      ib.flatten(-1);
    } catch (e) {
      flatten = e.message;
    }
    return [ib.drag(99, 0, 0), ib.drag(2, NaN, 0), ib.setMode(9), ib.moveKey(0, NaN, 0), ib.removePoint(0), ib.insertKey(1e9), flatten];
  });
  for (const m of messages) assert.ok(typeof m === "string" && m.length > 0, `message ${JSON.stringify(m)}`);
  assert.match(messages[0], /no control point 99/);
  const after = await page.evaluate(() => [window.inbetween.api.points(), window.inbetween.api.keys()]);
  assert.deepEqual(after, [before.points, before.keys]);
});

test("for every kind, the JSON the page shows is read by the native command, which measures the same length", async () => {
  const dir = mkdtempSync(join(tmpdir(), "inbetween-editor-"));
  try {
    for (const kind of ["1", "2", "0"]) {
      await page.selectOption("#kind", kind);
      const json = await page.inputValue("#json");
      const file = join(dir, `editor-${kind}.json`);
      writeFileSync(file, json);
      const native = Number(execFileSync(inbetween, ["length", file], { encoding: "utf8" }).trim());
      const inPage = await page.evaluate(() => window.inbetween.api.length());
      // Both to 1e-9: the x86-64 build and the WebAssembly one agree.
      assert.ok(Math.abs(native - inPage) < 1e-7, `kind ${kind}: native ${native}, page ${inPage}`);
      assert.match(json, [/"type": "spline"/, /"type": "catmull_rom"/, /"type": "nurbs"/][Number(kind)]);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  const d = await page.textContent("#svg-path");
  assert.match(d, /^M [-\d.e]+ [-\d.e]+( C( [-\d.e]+){6})+$/);
});

test("a spline typed into the text area loads; a malformed one is refused and stays to be mended", async () => {
  const points = [[100, 400], [150, 100], [300, 100], [400, 250], [500, 400], [650, 400], [700, 150]];
  await page.fill("#json", JSON.stringify({ type: "spline", points, knots: [0, 1, 3] }));
  await page.click("#load");
  let s = await state();
  assert.deepEqual(s.points, points);
  assert.equal(s.error, "");
  // Its joint is G1 (collinear handles of unequal length at uneven knots), and the
  // handle menu says so.
  assert.deepEqual(s.continuity, ["G1"]);
  assert.equal(await page.inputValue("#mode"), "1");
  assert.match(await page.inputValue("#json"), /"knots": \[0, 1, 3\]/, "the text shows the loaded spline");
  const five = JSON.stringify({ type: "spline", points: points.slice(0, 5) });
  await page.fill("#json", five);
  await page.click("#load");
  s = await state();
  assert.match(s.error, /3n \+ 1/, s.error);
  assert.equal(await page.inputValue("#json"), five, "the refused text is kept");
  assert.deepEqual(s.points, points, "nothing loaded");
  await page.fill("#json", "{ not json");
  await page.click("#load");
  assert.match((await state()).error, /not JSON/);
  await page.fill("#json", JSON.stringify({ type: "spline", points, knots: [0, 2, 1] }));
  await page.click("#load");
  assert.notEqual((await state()).error, "", "knots out of order are refused by the library");
});

test("a Catmull-Rom spline passes through the points dragged", async () => {
  await page.selectOption("#kind", "1");
  const before = await state();
  assert.equal(before.kind, 1);
  assert.equal(await page.isDisabled("#mode"), true, "handles belong to Bezier splines");
  await dragCurvePoint(before.points[2], [430, 300]);
  const s = await state();
  assert.ok(Math.hypot(s.points[2][0] - 430, s.points[2][1] - 300) < 1e-6);
  for (const p of s.points) {
    assert.ok(distanceToPolyline(p, s.flat.points) <= s.tolerance, `${p} is passed through`);
  }
  assert.ok(s.continuity.every((c) => c === "C1" || c === "C2"), s.continuity.join());
  assert.match(await page.textContent("#curve-status"), /points: C1/);
});

test("a B-spline point's weight turns it into a NURBS that bends towards the point", async () => {
  await page.selectOption("#kind", "2");
  let s = await state();
  assert.deepEqual(s.continuity, ["C2", "C2", "C2"], "a cubic B-spline is C2 at its knots");
  const p = s.points[2];
  // (The polyline's vertices lie on the curve.)
  const gap = (st) => Math.min(...st.flat.points.map((q) => Math.hypot(q[0] - p[0], q[1] - p[1])));
  const plain = gap(s);
  // Select point 2 with a click, then the weight slider.
  const [x, y] = await page.evaluate((q) => window.inbetween.curveToPage(...q), p);
  await page.mouse.click(x, y);
  assert.match(await page.textContent("#weight-label"), /point 2/);
  await setRange("weight", Math.log10(4));
  s = await state();
  assert.ok(Math.abs(s.weights[2] - 4) < 1e-9, `weight ${s.weights[2]}`);
  assert.ok(gap(s) < 0.6 * plain, `${gap(s)} against ${plain}`);
  assert.ok(s.flat.deviation <= s.tolerance);
  assert.match(await page.textContent("#curve-status"), /rational/);
  const exported = JSON.parse(await page.inputValue("#json"));
  assert.equal(exported.type, "nurbs");
  assert.deepEqual(exported.weights.map((w) => Math.round(w * 1e9) / 1e9), [1, 1, 4, 1, 1, 1, 1]);
});

test("Ctrl+Z undoes edits one by one, and refused edits leave nothing to undo", async () => {
  await page.selectOption("#kind", "0");
  const s0 = await state();
  await dragCurvePoint(s0.points[1], [180, 160]);
  const s1 = await state();
  assert.notDeepEqual(s1.points, s0.points);
  // A refused load is not an edit.
  await page.fill("#json", "[]");
  await page.click("#load");
  assert.notEqual((await state()).error, "");
  const on = s1.flat.points[Math.floor((3 * s1.flat.points.length) / 4)];
  const [x, y] = await page.evaluate((p) => window.inbetween.curveToPage(...p), on);
  await page.mouse.dblclick(x, y);
  assert.equal((await state()).points.length, s1.points.length + 3);
  await page.keyboard.press("Control+z");
  assert.deepEqual((await state()).points, s1.points, "the split undone");
  await page.keyboard.press("Control+z");
  assert.deepEqual((await state()).points, s0.points, "the drag undone");
});

test("each keyboard step of the weight slider is one edit to undo, a drag one in all", async () => {
  await page.selectOption("#kind", "2");
  const [x, y] = await page.evaluate((q) => window.inbetween.curveToPage(...q), (await state()).points[4]);
  await page.mouse.click(x, y);
  assert.match(await page.textContent("#weight-label"), /point 4/);
  const w0 = (await state()).weights[4];
  await page.focus("#weight");
  await page.keyboard.press("ArrowRight");
  const w1 = (await state()).weights[4];
  await page.keyboard.press("ArrowRight");
  const w2 = (await state()).weights[4];
  assert.ok(w0 < w1 && w1 < w2, `${w0} < ${w1} < ${w2}`);
  await page.keyboard.press("Control+z");
  assert.equal((await state()).weights[4], w1, "one key step undone");
  // A drag across the slider, then one undo: back to before the drag.
  const box = await page.locator("#weight").boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.8, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  assert.ok((await state()).weights[4] > 2, `dragged to ${(await state()).weights[4]}`);
  await page.keyboard.press("Control+z");
  assert.equal((await state()).weights[4], w1, "the drag undone at once");
  await page.keyboard.press("Control+z");
  assert.equal((await state()).weights[4], w0, "the first key step undone");
});

test("nothing went to the console as an error", () => {
  assert.deepEqual(problems, []);
});
