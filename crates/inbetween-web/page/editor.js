// The inbetween editor: the page's drawing and pointer handling. Every number shown
// comes from the library, compiled to WebAssembly (crates/inbetween-web/src); this file
// only draws what it returns and passes the pointer's positions to it.
"use strict";

(() => {
  const errorLine = document.getElementById("error");

  // --- The module and its C ABI (crates/inbetween-web/src/ffi.rs) -----------------
  function wrap(x) {
    const out = () => new Float64Array(x.memory.buffer, x.ib_out_ptr(), x.ib_out_len()).slice();
    const utf8 = (ptr, len) => new TextDecoder().decode(new Uint8Array(x.memory.buffer, ptr, len));
    const message = () => utf8(x.ib_error_ptr(), x.ib_error_len());
    const text = (len) => utf8(x.ib_text_ptr(), len);
    const pairs = (a, from = 0) => {
      const p = [];
      for (let i = from; i + 1 < a.length; i += 2) p.push([a[i], a[i + 1]]);
      return p;
    };
    // An edit: null on success, the library's message on refusal (nothing changed).
    const edit = (code) => (code === 0 ? null : message());
    return {
      reset: () => x.ib_reset(),
      checkpoint: () => x.ib_checkpoint(),
      forget: () => x.ib_forget(),
      undo: () => edit(x.ib_undo()),
      points: () => (x.ib_points(), pairs(out())),
      setMode: (m) => edit(x.ib_set_mode(m)),
      drag: (i, px, py) => edit(x.ib_drag(i, px, py)),
      insertJointNear: (px, py) => edit(x.ib_insert_joint_near(px, py)),
      removePoint: (i) => edit(x.ib_remove_point(i)),
      kind: () => x.ib_kind(),
      setKind: (k) => edit(x.ib_set_kind(k)),
      weights: () => (x.ib_weights(), Array.from(out())),
      setWeight: (i, w) => edit(x.ib_set_weight(i, w)),
      continuity: () => {
        x.ib_continuity();
        return Array.from(out(), (c) => ["none", "C0", "G1", "C1", "G2", "C2"][c]);
      },
      flatten: (tol) => {
        const failed = edit(x.ib_flatten(tol));
        if (failed) throw new Error(failed);
        const a = out();
        return { deviation: a[0], points: pairs(a, 1) };
      },
      length: () => x.ib_length(),
      dots: (n, equalLength) => (x.ib_dots(n, equalLength ? 1 : 0), pairs(out())),
      keys: () => (x.ib_keys(), pairs(out())),
      setKeyMode: (m) => edit(x.ib_set_key_mode(m)),
      moveKey: (i, t, v) => edit(x.ib_move_key(i, t, v)),
      insertKey: (t) => edit(x.ib_insert_key(t)),
      removeKey: (i) => edit(x.ib_remove_key(i)),
      sampleTrack: (n) => (x.ib_sample_track(n), pairs(out())),
      trackValue: (t) => x.ib_track_value(t),
      marker: (t) => (x.ib_marker(t), pairs(out())[0]),
      exportJson: () => text(x.ib_export_json()),
      exportSvgPath: () => text(x.ib_export_svg_path()),
      // A curve of `kind` from points `[[x, y], …]`, weights and knots (or none) into the
      // module, then loaded.
      load: (kind, points, weights, knots) => {
        const numbers = points.flat().concat(weights ?? [], knots ?? []);
        new Float64Array(x.memory.buffer, x.ib_input(numbers.length), numbers.length).set(numbers);
        return edit(x.ib_load(kind, points.length, weights ? weights.length : 0, knots ? knots.length : 0));
      },
    };
  }

  function start(ib) {
    const curve = document.getElementById("curve");
    const track = document.getElementById("track");
    const ui = {
      kind: document.getElementById("kind"),
      mode: document.getElementById("mode"),
      weight: document.getElementById("weight"),
      weightValue: document.getElementById("weight-value"),
      weightLabel: document.getElementById("weight-label"),
      weightControl: document.getElementById("weight-control"),
      tolerance: document.getElementById("tolerance"),
      toleranceValue: document.getElementById("tolerance-value"),
      dots: document.getElementById("dots"),
      vertices: document.getElementById("vertices"),
      keyMode: document.getElementById("key-mode"),
      json: document.getElementById("json"),
      load: document.getElementById("load"),
      svgPath: document.getElementById("svg-path"),
      undo: document.getElementById("undo"),
      time: document.getElementById("time"),
      timeValue: document.getElementById("time-value"),
      play: document.getElementById("play"),
      curveStatus: document.getElementById("curve-status"),
      trackStatus: document.getElementById("track-status"),
    };
    const state = { time: Number(ui.time.value), playing: false, dragPoint: null, dragKey: null, last: null, typed: false, changed: false, selected: 3 };

    const tolerance = () => Math.pow(10, Number(ui.tolerance.value));
    // A discrete edit that Ctrl+Z can take back (`run` returns the refusal, or null).
    const undoable = (run) => {
      ib.checkpoint();
      const failed = run();
      if (failed) ib.forget();
      else state.typed = false; // an edit that took replaces any unloaded text
      report(failed);
      render();
    };
    const report = (message) => {
      errorLine.textContent = message || "";
    };

    // Canvas pixels from a pointer event (the canvas may be drawn scaled).
    function at(canvas, event) {
      const r = canvas.getBoundingClientRect();
      return [
        ((event.clientX - r.left - canvas.clientLeft) * canvas.width) / canvas.clientWidth,
        ((event.clientY - r.top - canvas.clientTop) * canvas.height) / canvas.clientHeight,
      ];
    }

    // The inverse of `at`: page coordinates of canvas pixels.
    function toPage(canvas, [x, y]) {
      const r = canvas.getBoundingClientRect();
      return [
        r.left + canvas.clientLeft + (x * canvas.clientWidth) / canvas.width,
        r.top + canvas.clientTop + (y * canvas.clientHeight) / canvas.height,
      ];
    }

    // The track's frame: time across, progress up (with room for overshoot).
    const frame = { left: 44, right: 784, top: 14, bottom: 196, v0: -0.2, v1: 1.2 };
    const span = () => {
      const k = ib.keys();
      return [k[0][0], k[k.length - 1][0]];
    };
    // (`toTrack` and `fromTrack` take the span where a caller maps many points, so the
    // keys are read once, not once a point.)
    const toTrack = ([t, v], [t0, t1] = span()) => {
      return [
        frame.left + ((t - t0) / (t1 - t0)) * (frame.right - frame.left),
        frame.bottom - ((v - frame.v0) / (frame.v1 - frame.v0)) * (frame.bottom - frame.top),
      ];
    };
    const fromTrack = ([px, py], [t0, t1] = span()) => {
      return [
        t0 + ((px - frame.left) / (frame.right - frame.left)) * (t1 - t0),
        frame.v0 + ((frame.bottom - py) / (frame.bottom - frame.top)) * (frame.v1 - frame.v0),
      ];
    };

    function nearestIndex(list, p, radius) {
      let best = -1;
      let bestD = radius;
      list.forEach((q, i) => {
        const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
        if (d <= bestD) [best, bestD] = [i, d];
      });
      return best;
    }

    function dot(g, [x, y], r, fill, stroke) {
      g.beginPath();
      g.arc(x, y, r, 0, 2 * Math.PI);
      if (fill) (g.fillStyle = fill), g.fill();
      if (stroke) (g.strokeStyle = stroke), g.stroke();
    }

    function path(g, points, color, width) {
      g.beginPath();
      points.forEach(([x, y], i) => (i ? g.lineTo(x, y) : g.moveTo(x, y)));
      g.strokeStyle = color;
      g.lineWidth = width;
      g.stroke();
    }

    const BEZIER = 0;
    const NURBS = 2;

    function drawCurve() {
      const g = curve.getContext("2d");
      g.clearRect(0, 0, curve.width, curve.height);
      const kind = ib.kind();
      const points = ib.points();
      const weights = ib.weights();
      const tol = tolerance();
      const flat = ib.flatten(tol);
      g.setLineDash([4, 4]);
      if (kind === BEZIER) {
        // Handle lines: each joint to its handles.
        for (let j = 0; j + 3 < points.length; j += 3) {
          path(g, [points[j], points[j + 1]], "#9aa3b5", 1);
          path(g, [points[j + 3], points[j + 2]], "#9aa3b5", 1);
        }
      } else if (kind === NURBS) {
        path(g, points, "#9aa3b5", 1); // the control polygon (the curve lies in its hull)
      }
      g.setLineDash([]);
      path(g, flat.points, "#1f5fbf", 2);
      if (ui.vertices.checked) flat.points.forEach((p) => dot(g, p, 2.2, "#12336b"));
      const n = 24;
      const mode = ui.dots.value;
      if (mode === "param" || mode === "both") ib.dots(n, false).forEach((p) => dot(g, p, 5, null, "#6b7280"));
      if (mode === "length" || mode === "both") ib.dots(n, true).forEach((p) => dot(g, p, 3.5, "#e8741a"));
      dot(g, ib.marker(state.time), 7, "#d0312d", "#fff");
      points.forEach((p, i) => {
        g.lineWidth = 1.5;
        const fill = i === state.dragPoint ? "#ffd966" : kind !== BEZIER && i === state.selected ? "#cfe0ff" : "#fff";
        if (kind === BEZIER && i % 3 === 0) {
          g.fillStyle = fill;
          g.strokeStyle = "#1d2330";
          g.fillRect(p[0] - 5, p[1] - 5, 10, 10);
          g.strokeRect(p[0] - 5, p[1] - 5, 10, 10);
        } else {
          // A NURBS point's ring grows with its weight.
          const r = kind === NURBS ? 5 * Math.min(2.2, Math.max(0.6, Math.sqrt(weights[i]))) : 5;
          dot(g, p, r, fill, "#1d2330");
        }
      });
      const joints = ib.continuity();
      const rational = weights.some((w) => w !== 1);
      const where = ["inner joints", "points", "inner knots"][kind];
      const smooth = rational
        ? "rational (weights ≠ 1): smooth in homogeneous space"
        : `${where}: ${joints.length ? joints.join(", ") : "none"}`;
      ui.toleranceValue.textContent = `${tol.toPrecision(2)} px`;
      ui.curveStatus.textContent =
        `${flat.points.length - 1} segments · measured deviation ${flat.deviation.toFixed(4)} px ` +
        `(tolerance ${tol.toPrecision(2)}) · length ${ib.length().toFixed(2)} px · ${smooth}`;
      // The controls that apply to this kind.
      ui.kind.value = String(kind);
      ui.mode.disabled = kind !== BEZIER;
      const selected = Math.min(state.selected, points.length - 1);
      ui.weightControl.hidden = kind !== NURBS;
      ui.weightLabel.textContent = kind === NURBS ? `Weight of point ${selected}` : "Weight";
      if (kind === NURBS && document.activeElement !== ui.weight) ui.weight.value = Math.log10(weights[selected]);
      ui.weightValue.textContent = kind === NURBS ? weights[selected].toPrecision(3) : "";
      state.last = { kind, points, weights, flat, tolerance: tol, continuity: joints };
    }

    function drawTrack() {
      const g = track.getContext("2d");
      g.clearRect(0, 0, track.width, track.height);
      const frameSpan = span();
      const [t0, t1] = frameSpan;
      const place = (p) => toTrack(p, frameSpan);
      g.font = "12px system-ui, sans-serif";
      g.fillStyle = "#475063";
      g.setLineDash([3, 4]);
      for (const v of [0, 1]) {
        const [, y] = place([t0, v]);
        path(g, [[frame.left, y], [frame.right, y]], "#c3c9d4", 1);
        g.fillText(v.toFixed(0), 20, y + 4);
      }
      g.setLineDash([]);
      for (let s = Math.ceil(t0); s <= t1; s += 1) {
        const [x] = place([s, 0]);
        g.fillText(`${s} s`, x - 8, frame.bottom + 16);
      }
      path(g, ib.sampleTrack(400).map(place), "#1f5fbf", 2);
      const [hx] = place([state.time, 0]);
      path(g, [[hx, frame.top], [hx, frame.bottom]], "#d0312d", 1);
      const keys = ib.keys();
      keys.forEach((k, i) => {
        const [x, y] = place(k);
        g.beginPath();
        g.moveTo(x, y - 7);
        g.lineTo(x + 7, y);
        g.lineTo(x, y + 7);
        g.lineTo(x - 7, y);
        g.closePath();
        g.fillStyle = i === state.dragKey ? "#ffd966" : "#fff";
        g.strokeStyle = "#1d2330";
        g.lineWidth = 1.5;
        g.fill();
        g.stroke();
      });
      ui.time.min = t0;
      ui.time.max = t1;
      ui.timeValue.textContent = `${state.time.toFixed(2)} s`;
      const progress = ib.trackValue(state.time);
      ui.trackStatus.textContent =
        `${keys.length} keys · ${ui.keyMode.selectedOptions[0].text} · progress ${progress.toFixed(3)}` +
        (progress < 0 || progress > 1 ? " (the marker stops at the curve's end)" : "");
    }

    function render() {
      drawCurve();
      drawTrack();
      // (Not over text the user has typed and not loaded yet.)
      if (!state.typed) ui.json.value = ib.exportJson();
      ui.svgPath.textContent = ib.exportSvgPath();
    }

    // A curve of the command line's format from the text area: its shape checked here
    // (the entries the editor draws: a `spline`, a centripetal `catmull_rom`, a cubic
    // `bspline` or `nurbs`), its counts, weights, knots and numbers by the library.
    function loadJson() {
      let spec;
      try {
        spec = JSON.parse(ui.json.value);
      } catch (e) {
        return `the text is not JSON: ${e.message}`;
      }
      const kinds = { spline: 0, catmull_rom: 1, bspline: 2, nurbs: 2 };
      if (!spec || !(spec.type in kinds)) {
        return 'the editor loads a "spline", "catmull_rom", "bspline" or "nurbs" curve';
      }
      const kind = kinds[spec.type];
      const numbers = (v) => Array.isArray(v) && v.every((x) => typeof x === "number");
      const pair = (p) => numbers(p) && p.length === 2;
      if (!Array.isArray(spec.points) || !spec.points.every(pair)) return "points: a list of [x, y] pairs";
      for (const field of ["weights", "knots"]) {
        if (spec[field] !== undefined && !numbers(spec[field])) return `${field}: a list of numbers`;
      }
      if (kind === 1 && (spec.parameterization ?? "centripetal") !== "centripetal") {
        return "the editor draws centripetal Catmull-Rom splines";
      }
      if (kind === 1 && spec.closed) return "the editor draws open Catmull-Rom splines";
      if (kind === 2 && (spec.degree ?? 3) !== 3) return "the editor draws cubic B-splines (degree 3)";
      if (kind === 2 && (spec.knots_kind ?? "clamped") !== "clamped") return "the editor draws clamped B-splines";
      if (spec.type === "bspline" && spec.weights !== undefined) return 'weights belong to a "nurbs"';
      const failed = ib.load(kind, spec.points, spec.weights, spec.knots);
      if (failed) return failed;
      if (kind !== BEZIER) return null;
      // The strongest handle mode the loaded joints already satisfy, so the first drag
      // keeps what they have instead of changing it.
      const joints = ib.continuity();
      const mode = joints.every((c) => c === "C1" || c === "C2") ? 2 : joints.every((c) => c !== "C0" && c !== "none") ? 1 : 0;
      ui.mode.value = String(mode);
      return ib.setMode(mode);
    }

    // One pointer step of a drag (`failed`: the edit's refusal, or null). A drag is one
    // edit for undo: its checkpoint, taken as it starts, is dropped at its end if no step
    // took.
    const dragStep = (failed) => {
      state.changed ||= !failed;
      state.typed &&= !!failed;
      report(failed);
      render();
    };
    const endDragOf = (field) => () => {
      if (state[field] !== null && !state.changed) ib.forget();
      state[field] = null;
      render();
    };

    // --- Curve pointer handling ---------------------------------------------------
    curve.addEventListener("pointerdown", (e) => {
      const p = at(curve, e);
      const i = nearestIndex(ib.points(), p, 9);
      if (i < 0) return;
      if (e.shiftKey) {
        undoable(() => ib.removePoint(i));
        return;
      }
      ib.checkpoint();
      state.changed = false;
      state.dragPoint = i;
      state.selected = i;
      curve.setPointerCapture(e.pointerId);
      render();
    });
    curve.addEventListener("pointermove", (e) => {
      if (state.dragPoint === null) return;
      const [x, y] = at(curve, e);
      dragStep(ib.drag(state.dragPoint, x, y));
    });
    const endDrag = endDragOf("dragPoint");
    curve.addEventListener("pointerup", endDrag);
    curve.addEventListener("pointercancel", endDrag);
    curve.addEventListener("dblclick", (e) => {
      const p = at(curve, e);
      if (nearestIndex(ib.points(), p, 9) >= 0) return;
      undoable(() => ib.insertJointNear(p[0], p[1]));
    });

    // --- Track pointer handling ---------------------------------------------------
    track.addEventListener("pointerdown", (e) => {
      const p = at(track, e);
      const frameSpan = span();
      const i = nearestIndex(ib.keys().map((k) => toTrack(k, frameSpan)), p, 9);
      if (i < 0) return;
      if (e.shiftKey) {
        undoable(() => ib.removeKey(i));
        return;
      }
      ib.checkpoint();
      state.changed = false;
      state.dragKey = { index: i, span: frameSpan };
      track.setPointerCapture(e.pointerId);
      render();
    });
    track.addEventListener("pointermove", (e) => {
      if (state.dragKey === null) return;
      // The frame stays as it was when the drag began, so moving an end key does not
      // slide the axis under the pointer.
      const [t, v] = fromTrack(at(track, e), state.dragKey.span);
      dragStep(ib.moveKey(state.dragKey.index, t, v));
    });
    const endKeyDrag = endDragOf("dragKey");
    track.addEventListener("pointerup", endKeyDrag);
    track.addEventListener("pointercancel", endKeyDrag);
    track.addEventListener("dblclick", (e) => {
      const p = at(track, e);
      const frameSpan = span();
      if (nearestIndex(ib.keys().map((k) => toTrack(k, frameSpan)), p, 9) >= 0) return;
      undoable(() => ib.insertKey(fromTrack(p)[0]));
    });

    // --- Controls -----------------------------------------------------------------
    ui.json.addEventListener("input", () => (state.typed = true));
    // A refused text stays for the user to mend; a loaded one is shown as exported.
    ui.load.addEventListener("click", () => undoable(loadJson));
    ui.mode.addEventListener("change", () => undoable(() => ib.setMode(Number(ui.mode.value))));
    ui.kind.addEventListener("change", () => undoable(() => ib.setKind(Number(ui.kind.value))));
    // A weight drag is one edit: remembered as it starts, forgotten if it changed
    // nothing. Without a pointer (the arrow, Page and Home/End keys) each step is one.
    let weightDrag = null;
    ui.weight.addEventListener("pointerdown", () => {
      ib.checkpoint();
      weightDrag = { changed: false };
    });
    const endWeightDrag = () => {
      if (weightDrag && !weightDrag.changed) ib.forget();
      weightDrag = null;
    };
    window.addEventListener("pointerup", endWeightDrag);
    window.addEventListener("pointercancel", endWeightDrag);
    ui.weight.addEventListener("input", () => {
      const selected = Math.min(state.selected, ib.points().length - 1);
      if (!weightDrag) ib.checkpoint();
      const failed = ib.setWeight(selected, Math.pow(10, Number(ui.weight.value)));
      if (weightDrag) weightDrag.changed ||= !failed;
      else if (failed) ib.forget();
      state.typed &&= !!failed;
      report(failed);
      render();
    });
    ui.keyMode.addEventListener("change", () => undoable(() => ib.setKeyMode(Number(ui.keyMode.value))));
    const undo = () => {
      report(ib.undo());
      render();
    };
    ui.undo.addEventListener("click", undo);
    document.addEventListener("keydown", (e) => {
      if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "z" && document.activeElement !== ui.json) {
        e.preventDefault();
        undo();
      }
    });
    for (const input of [ui.tolerance, ui.dots, ui.vertices]) input.addEventListener("input", render);
    ui.time.addEventListener("input", () => {
      state.time = Number(ui.time.value);
      render();
    });
    let previous = null;
    function tick(now) {
      if (!state.playing) return;
      const [t0, t1] = span();
      if (previous !== null) {
        state.time += (now - previous) / 1000;
        if (state.time > t1) state.time = t0;
      }
      previous = now;
      ui.time.value = state.time;
      render();
      requestAnimationFrame(tick);
    }
    ui.play.addEventListener("click", () => {
      state.playing = !state.playing;
      ui.play.textContent = state.playing ? "Pause" : "Play";
      previous = null;
      if (state.playing) requestAnimationFrame(tick);
    });

    render();
    // For the browser tests: the editor's state as the page last drew it.
    window.inbetween = {
      ready: true,
      state: () => ({
        ...state.last,
        keys: ib.keys(),
        marker: ib.marker(state.time),
        time: state.time,
        error: errorLine.textContent,
      }),
      api: ib,
      // Page coordinates of a point of the curve canvas and of the track.
      curveToPage: (x, y) => toPage(curve, [x, y]),
      trackToPage: (t, v) => toPage(track, toTrack([t, v])),
    };
  }

  try {
    const bytes = Uint8Array.from(atob(window.INBETWEEN_WASM), (c) => c.charCodeAt(0));
    WebAssembly.instantiate(bytes, {})
      .then(({ instance }) => start(wrap(instance.exports)))
      .catch((e) => {
        errorLine.textContent = `the WebAssembly module failed to start: ${e.message}`;
      });
  } catch (e) {
    errorLine.textContent = `the WebAssembly module is missing (run scripts/web): ${e.message}`;
  }
})();
