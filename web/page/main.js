// The page: reads the controls and the URL fragment, asks gimbal's WebAssembly core for every
// number, and writes them as text nodes (never as HTML). No rotation maths here.

import { instantiateGimbal } from "./gimbal_wasm.mjs";
import { createView } from "./view.js";

const $ = (id) => document.getElementById(id);

const TAIT_BRYAN = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"];
const PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
const SEQUENCES = [...TAIT_BRYAN, ...PROPER];
const REP_GROUPS = [
  ["Matrix and quaternions", [["matrix", "matrix (9 numbers, row-major)"], ["quat", "quat (w x y z)"], ["quat:xyzw", "quat:xyzw (x y z w)"],
    ["axisangle", "axisangle (x y z angle)"], ["rotvec", "rotvec (axis * angle)"]]],
  ["Euler, intrinsic (about the moving axes)", SEQUENCES.map((s) => [`euler:${s}`, `euler:${s}`])],
  ["Euler, extrinsic (about the fixed axes)", SEQUENCES.map((s) => [`euler:${s.toLowerCase()}`, `euler:${s.toLowerCase()}`])],
  ["Euler presets", [["euler:rpy", "euler:rpy (= xyz: roll pitch yaw)"], ["euler:ypr", "euler:ypr (= ZYX)"]]],
  ["Euler, transforms3d names", SEQUENCES.flatMap((s) => [`r${s.toLowerCase()}`, `s${s.toLowerCase()}`]).map((n) => [`euler:${n}`, `euler:${n}`])],
];
const VALUE_NAMES = { matrix: "r11 r12 r13 r21 r22 r23 r31 r32 r33", quat: "w x y z", "quat:xyzw": "x y z w", axisangle: "x y z angle", rotvec: "x y z" };
const SNIPPETS = [["cpp", "gimbal C++"], ["python", "gimbal Python"], ["cli", "CLI"], ["scipy", "SciPy"], ["eigen", "Eigen"], ["transforms3d", "transforms3d"], ["tf2", "ROS tf2"]];
// tol is replaced at start by the core's default (kInputTolerance, the CLI's --tol default).
// digits: significant digits shown (docs/web.md, "Display precision"); full: shortest round-trip.
// euler: the Euler output's convention when neither the input nor `to` is Euler angles (the last
// one shown, else the tutorial's ZYX). copy: the "Copy as" snippet shown.
// t: the translation p (empty: 0); ff, tf: the input's and the output's frames (world:body, as
// gimbal convert --from-frame / --to-frame; empty: none).
const DEFAULTS = { from: "euler:ZYX", deg: "1", values: "30, 20, 10", t: "", ff: "", tf: "", to: "", split: "third", digits: "10", full: "0", tol: "1e-5", ortho: "0",
  ida: "", euler: "ZYX", copy: "scipy" };
// The frame selectors' presets (any other world:body pair from a link is added as it comes).
const FRAMES = [["", "(none)"], ["enu:flu", "enu:flu (ROS)"], ["ned:frd", "ned:frd (PX4)"], ["unity", "unity (RUF:RUF)"],
  ["unreal", "unreal (FRU:FRU)"], ["blender", "blender (LBU:LBU)"], ["gltf", "gltf (LUF:LUF)"], ["rdf", "rdf (OpenCV camera)"],
  ["rub", "rub (OpenGL camera)"]];
const DIGITS = [3, 4, 5, 6, 8, 10, 12, 15, 17];

let gimbal = null;
let view = null;
let answer = null; // the last successful answer
let snippet = "scipy";
let lastEuler = "ZYX"; // the Euler convention shown last (SEQ, the core's spelling)
const timings = [];

function fillSelect(select, groups, withNone) {
  if (withNone) select.append(new Option("(none)", ""));
  for (const [title, items] of groups) {
    const group = document.createElement("optgroup");
    group.label = title;
    for (const [value, text] of items) group.append(new Option(text, value));
    select.append(group);
  }
}

/// Sets a select to `value`, adding the option when a valid REP spelled otherwise comes in
/// (the core decides whether it is valid).
function selectValue(select, value) {
  if (![...select.options].some((o) => o.value === value)) select.append(new Option(value, value));
  select.value = value;
}

const isEuler = (rep) => rep.startsWith("euler:");

function controls() {
  return {
    from: $("from").value, deg: $("deg").checked ? "1" : "0", values: $("values").value, t: $("translation").value,
    ff: $("from-frame").value, tf: $("to-frame").value, to: $("to").value,
    split: $("split").value, digits: $("digits").value, full: $("full").checked ? "1" : "0", tol: $("tol").value.trim() || DEFAULTS.tol,
    ortho: $("ortho").checked ? "1" : "0", ida: $("identify-angles").value, euler: lastEuler, copy: snippet,
  };
}

function applyState(state) {
  selectValue($("from"), state.from);
  $("deg").checked = state.deg === "1";
  $("values").value = state.values;
  $("translation").value = state.t;
  selectValue($("from-frame"), state.ff);
  selectValue($("to-frame"), state.tf);
  selectValue($("to"), state.to);
  $("split").value = state.split === "first" ? "first" : "third";
  // digits=0 (links written before the full-precision toggle) means full precision.
  $("full").checked = state.full === "1" || state.digits === "0";
  $("digits").value = DIGITS.includes(Number(state.digits)) ? String(Number(state.digits)) : DEFAULTS.digits;
  $("tol").value = state.tol;
  $("ortho").checked = state.ortho === "1";
  $("identify-angles").value = state.ida;
  lastEuler = /^[A-Za-z]{3}$/.test(state.euler) ? state.euler : DEFAULTS.euler;
  snippet = SNIPPETS.some(([key]) => key === state.copy) ? state.copy : DEFAULTS.copy;
}

function stateFromFragment() {
  const params = new URLSearchParams(location.hash.replace(/^#/, ""));
  const state = { ...DEFAULTS };
  if (params.has("from") || params.has("values")) state.values = "";
  for (const key of Object.keys(DEFAULTS)) if (params.has(key)) state[key] = params.get(key);
  if (params.has("from") && !params.has("deg")) state.deg = "0";
  return state;
}

/// The fragment keeps every choice that is not the default. `euler` only where it decides the
/// Euler output (neither the input nor `to` is Euler angles).
function writeFragment(state) {
  const params = new URLSearchParams();
  params.set("from", state.from);
  params.set("deg", state.deg);
  params.set("values", state.values);
  for (const key of ["t", "ff", "tf", "to", "split", "digits", "full", "tol", "ortho", "ida", "euler", "copy"]) {
    if (key === "euler" && (isEuler(state.from) || isEuler(state.to))) continue;
    if (state[key] !== DEFAULTS[key]) params.set(key, state[key]);
  }
  const hash = "#" + params.toString().replace(/%2C/g, ",").replace(/%3A/g, ":");
  if (location.hash !== hash) history.replaceState(null, "", hash);
}

// ---- writing numbers as text -----------------------------------------------------------

/// One number as the core wrote it; data-full keeps the full-precision text that copying gives.
function numberSpan(shown, full) {
  const span = document.createElement("span");
  span.className = "num";
  span.dataset.full = full;
  span.textContent = shown;
  return span;
}

/// Characters from the decimal point (or the exponent) to the end: "-0.25" 3, "30" 0.
const fractionLength = (t) => { const k = t.search(/[.e]/); return k < 0 ? 0 : t.length - k; };

/// Lines the decimal points of a grid's columns up: the numbers are right-aligned in a monospace
/// font, each padded on the right by the characters its fraction is shorter than the longest of
/// its column (of the whole grid when stacked in one column). CSSOM, which the CSP allows.
function alignDecimals(grid) {
  const rows = [...grid.querySelectorAll(".mrow")].map((r) => [...r.querySelectorAll(".num")]);
  const stacked = grid.classList.contains("stacked");
  const width = [];
  for (const row of rows) row.forEach((n, c) => { const k = stacked ? 0 : c; width[k] = Math.max(width[k] || 0, fractionLength(n.textContent)); });
  for (const row of rows) row.forEach((n, c) => { n.style.paddingRight = `${width[stacked ? 0 : c] - fractionLength(n.textContent)}ch`; });
}

/// Writes the numbers into `target`: with `perRow`, in rows (span.mrow, labelled by `labels`
/// for the narrow layout and the Euler solutions), separated by newlines; else in one line.
/// The element's text is only the numbers, separated by white space (docs/web.md).
function numbers(target, cells, full, perRow = 0, labels = null) {
  const parts = [];
  if (!perRow) {
    cells.forEach((c, i) => { if (i) parts.push(" "); parts.push(numberSpan(c, full[i])); });
  } else {
    for (let r = 0; r * perRow < cells.length; ++r) {
      const row = document.createElement("span");
      row.className = "mrow";
      if (labels) row.dataset.label = labels[r];
      for (let c = 0; c < perRow; ++c) {
        if (c) row.append(" ");
        row.append(numberSpan(cells[r * perRow + c], full[r * perRow + c]));
      }
      if (r) parts.push("\n");
      parts.push(row);
    }
  }
  target.replaceChildren(...parts);
  if (perRow) alignDecimals(target);
}

const ROWS = ["row 1", "row 2", "row 3"];
const ROWS4 = ["row 1", "row 2", "row 3", "row 4"];
function matrixInto(target, member) { numbers(target, member.cells, member.cells_full, 3, ROWS); }

/// Numbers inline in a sentence (each still carries its full text for copying).
function inlineNumbers(target, cells, full, suffix = "") {
  const parts = [];
  cells.forEach((c, i) => { if (i) parts.push(", "); parts.push(numberSpan(c, full[i])); });
  if (suffix) parts.push(suffix);
  target.replaceChildren(...parts);
}

/// Sets an element's text; unchanged text is not rewritten (a live region then stays quiet).
function text(id, value) {
  const el = typeof id === "string" ? $(id) : id;
  if (el.textContent !== value) el.textContent = value;
}

/// A matrix or the Euler angles too wide for their box (full precision on a narrow screen)
/// switch to one value a line. Measured on the next animation frame after every update and
/// resize (the browser lays the page out then anyway; update() itself forces no layout).
let fitting = 0;
function scheduleFit() {
  cancelAnimationFrame(fitting);
  fitting = requestAnimationFrame(fitGrids);
}
function fitGrids() {
  const overflows = (g) => g.offsetParent !== null && g.scrollWidth > g.clientWidth;
  const grids = [...document.querySelectorAll(".matrix, .euler-values")];
  const was = grids.filter((g) => g.classList.contains("stacked") || g.classList.contains("wrapped"));
  for (const g of was) { g.classList.remove("stacked", "wrapped"); alignDecimals(g); }
  const wide = grids.filter(overflows);
  // The Euler angles first try their solution labels above the rows (three columns left).
  const euler = wide.filter((g) => g.classList.contains("euler-values"));
  for (const g of euler) g.classList.add("wrapped");
  const still = [...wide.filter((g) => !euler.includes(g)), ...euler.filter(overflows)];
  for (const g of still) { g.classList.remove("wrapped"); g.classList.add("stacked"); alignDecimals(g); }
}

/// The full-precision text of the numbers in `el`, rows on lines (what the Copy buttons copy).
function fullText(el) {
  const rows = el.querySelectorAll(".mrow");
  const line = (node) => [...node.querySelectorAll(".num")].map((n) => n.dataset.full).join(" ");
  return rows.length ? [...rows].map(line).join("\n") : line(el);
}

/// Copying a selection that holds numbers gives them at full precision: the selected text with
/// each number (even part of one) replaced by its full text.
function copySelection(event) {
  const selection = document.getSelection();
  if (!selection || selection.rangeCount === 0 || selection.isCollapsed) return;
  const range = selection.getRangeAt(0);
  const root = range.commonAncestorContainer.nodeType === Node.ELEMENT_NODE ? range.commonAncestorContainer : range.commonAncestorContainer.parentElement;
  const single = root.closest(".num");
  const nums = single ? [single] : [...root.querySelectorAll(".num")].filter((n) => range.intersectsNode(n));
  if (!nums.length) return;
  let out = "";
  if (single) {
    out = single.dataset.full;
  } else {
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    let lastBlock = null;
    let lastNum = null;
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (!range.intersectsNode(node)) continue;
      const num = node.parentElement.closest(".num");
      let block = node.parentElement;
      while (block !== root && getComputedStyle(block).display.match(/^(inline|contents)/)) block = block.parentElement;
      if (lastBlock && block !== lastBlock && !out.endsWith("\n")) out += "\n";
      lastBlock = block;
      if (num) {
        if (num !== lastNum) out += num.dataset.full;
        lastNum = num;
        continue;
      }
      lastNum = null;
      let t = node.data;
      if (node === range.endContainer) t = t.slice(0, range.endOffset);
      if (node === range.startContainer) t = t.slice(range.startOffset);
      out += t;
    }
  }
  event.clipboardData.setData("text/plain", out);
  event.preventDefault();
}

/// The message goes next to the input; the field it is about is marked invalid.
function showError(message, field = "values") {
  $("error").textContent = message;
  $("error").setAttribute("data-error", message);
  const ids = { values: "values", tol: "tol", from: "from", to: "to", t: "translation", ff: "from-frame", tf: "to-frame" };
  for (const id of Object.values(ids)) $(id).setAttribute("aria-invalid", message && ids[field] === id ? "true" : "false");
}

function showCheck(check) {
  const box = $("check");
  if (!check) { box.hidden = true; return; }
  box.hidden = false;
  box.classList.toggle("ok", check.rotation);
  const measured = `max |M^T M - I| = ${check.orthogonality_error_text}, det = ${check.determinant_text} (tolerance ${check.tolerance_text})`;
  text("check-verdict", check.rotation
    ? `A rotation: ${measured}.`
    : `Not a rotation: ${check.reason.replace(/, not a rotation$/, "")}; ${measured}.`);
  if (check.nearest) {
    matrixInto($("check-nearest"), check.nearest);
    text("check-distance", check.distance_text + (check.nearest_usable ? ""
      : "; for information only: a matrix with det <= 0 is never replaced by it"));
  } else {
    $("check-nearest").replaceChildren();
    text("check-distance", "none: a NaN or infinite entry");
  }
}

function showOutputs(a, state) {
  for (const out of a.outputs) {
    if (isEuler(out.rep)) continue;
    text(`label-${out.rep}`, out.label);
    const target = document.querySelector(`[data-output="${out.rep}"]`);
    if (out.rep === "matrix") matrixInto(target, out);
    else numbers(target, out.cells, out.cells_full);
  }
  for (const out of a.pose_outputs) {
    text(`label-${out.rep}`, out.label);
    const target = document.querySelector(`[data-output="${out.rep}"]`);
    if (out.rep === "matrix4") numbers(target, out.cells, out.cells_full, 4, ROWS4);
    else numbers(target, out.cells, out.cells_full);
  }
  const e = a.outputs.find((o) => isEuler(o.rep));
  const target = $("euler-output");
  target.setAttribute("data-output", e.rep);
  target.setAttribute("data-lock", e.lock);
  target.closest(".card").setAttribute("data-lock-state", e.lock);
  text("label-euler", e.label);
  if (e.gimbal_lock) numbers(target, e.cells, e.cells_full, 3, ["solution (at lock)"]);
  else numbers(target, [...e.cells, ...e.alt_cells], [...e.cells_full, ...e.alt_cells_full], 3, ["solution 1", "solution 2"]);
  text("euler-note", e.note);
  const seq = e.rep.slice("euler:".length);
  text("euler-source", isEuler(state.to) ? "Convention chosen under Options (\"Emphasise / Euler output in\")."
    : isEuler(state.from) ? "Convention: the input's (another can be chosen under Options)."
      : seq === "ZYX" && state.euler === "ZYX" ? "Convention: ZYX, the tutorial's (the input has none; another can be chosen under Options)."
        : "Convention: the last one shown (the input has none; another can be chosen under Options).");
  lastEuler = seq;
  for (const card of document.querySelectorAll("[data-card]")) {
    const rep = card.getAttribute("data-card");
    card.classList.toggle("emphasis", !!a.emphasis && (rep === a.emphasis || (rep === "euler" && a.emphasis.startsWith("euler:"))));
  }
  text("replaced", a.replaced || "");
}

function showPanels(p, units) {
  const f = $("p-elementary");
  f.replaceChildren(...p.elementary.factors.map((factor) => {
    const box = document.createElement("div");
    const h = document.createElement("h4");
    h.textContent = factor.name;
    const m = document.createElement("div");
    m.className = "matrix";
    matrixInto(m, factor.matrix);
    box.append(h, m);
    return box;
  }));
  text("p-elementary-distance", p.elementary.distance_text);
  inlineNumbers($("p-order-angles"), p.order.psi_theta_phi, p.order.psi_theta_phi_full, " " + units);
  matrixInto($("p-order-zyx"), p.order.zyx);
  matrixInto($("p-order-xyz"), p.order.xyz);
  text("p-order-distance", p.order.distance_text);
  $("p-inverse").replaceChildren(...p.inverse.solutions.map((s, i) => {
    const tr = document.createElement("tr");
    const name = document.createElement("td");
    name.textContent = i ? "2 (alternate)" : "1 (primary)";
    const angles = document.createElement("td");
    angles.className = "n";
    inlineNumbers(angles, s.cells, s.cells_full, " " + units);
    const distance = document.createElement("td");
    distance.className = "n";
    distance.textContent = s.round_trip_text;
    tr.append(name, angles, distance);
    return tr;
  }));
  text("p-inverse-note", p.inverse.gimbal_lock
    ? "This matrix is at gimbal lock: the two solutions coincide, and every pair of outer angles with the determined combination is a solution (panel 4)."
    : "");
  text("p-lock-middle", `a2 = ${p.lock.middle} ${units}`);
  text("p-lock-combination", `${p.lock.determined} = ${p.lock.determined_angle} ${units}`);
  matrixInto($("p-lock-matrix"), p.lock.matrix);
  text("p-lock-splitname", $("split").value === "first" ? "a1 = 0" : "a3 = 0");
  inlineNumbers($("p-lock-split"), p.lock.split, p.lock.split_full, " " + units + (p.lock.flag ? " (gimbal lock flagged)" : ""));
  inlineNumbers($("p-lock-other"), p.lock.other, p.lock.other_full, " " + units);
  text("p-lock-other-distance", p.lock.other_distance_text);
  inlineNumbers($("p-small-angles"), p.small.angles_rad, p.small.angles_rad_full);
  matrixInto($("p-small-exact"), p.small.exact);
  matrixInto($("p-small-first"), p.small.first);
  matrixInto($("p-small-second"), p.small.second);
  text("p-small-first-error", `error ${p.small.first_error_text} <= bound ${p.small.first_bound_text}`);
  text("p-small-second-error", `error ${p.small.second_error_text} <= bound ${p.small.second_bound_text}`);
  text("p-small-note", p.small.not_small ? "These angles are not small (some is over 0.1 rad): the dropped terms are large, so both forms are far from the exact matrix." : "");
}

/// The "Which convention is this?" panel: gimbal's identify on the input rotation and the
/// three printed angles.
function showIdentify(state) {
  const summary = $("identify-summary");
  const list = $("identify-result");
  const advice = $("identify-advice");
  if (!state.ida.trim()) {
    summary.textContent = "";
    summary.setAttribute("data-identify", "");
    list.replaceChildren();
    advice.replaceChildren();
    return;
  }
  const a = gimbal.request({ ...state, op: "identify" });
  const r = a.identify;
  if (!a.ok || !r) {
    summary.textContent = "The rotation above is not valid input: " + (a.error ? a.error.message : "");
    summary.setAttribute("data-identify", "error");
    list.replaceChildren();
    advice.replaceChildren();
    return;
  }
  if (!r.ok) {
    summary.textContent = r.message;
    summary.setAttribute("data-identify", "error");
    list.replaceChildren();
    advice.replaceChildren();
    return;
  }
  const shown = r.groups.length ? r.groups : r.nearest;
  summary.textContent = r.groups.length
    ? `${r.groups.length} reading${r.groups.length > 1 ? "s" : ""} reproduce${r.groups.length > 1 ? "" : "s"} these angles:`
    : "No convention reproduces these angles within their printed precision. The nearest:";
  summary.setAttribute("data-identify", r.groups.length ? "match" : "none");
  list.replaceChildren(...shown.map((g) => {
    const li = document.createElement("li");
    li.setAttribute("data-convention", g.text);
    const head = document.createElement("b");
    head.textContent = g.text;
    li.append(head, document.createTextNode(` (residual ${g.residual_text} rad)`));
    for (const m of g.members) {
      const d = document.createElement("div");
      d.textContent = "= " + m;
      li.append(d);
    }
    if (g.software.length) {
      const d = document.createElement("div");
      d.textContent = "Printed by: " + g.software.join("; ");
      li.append(d);
    }
    if (g.calls.length) {
      const details = document.createElement("details");
      const sum = document.createElement("summary");
      sum.textContent = "Calls that give these numbers";
      const pre = document.createElement("pre");
      pre.textContent = g.calls.map((c) => `${c.library}:\n  ${c.code}`).join("\n");
      details.append(sum, pre);
      li.append(details);
    }
    return li;
  }));
  advice.replaceChildren(...r.advice.map((line) => { const li = document.createElement("li"); li.textContent = line; return li; }));
}

function showSnippet() {
  if (!answer) return;
  text("snippet", answer.snippets[snippet]);
  $("snippet").setAttribute("data-snippet", snippet);
  for (const b of $("copy-buttons").children) b.setAttribute("aria-pressed", b.dataset.snippet === snippet ? "true" : "false");
}

// ---- the update cycle --------------------------------------------------------------------

function update() {
  const t0 = performance.now();
  const state = controls();
  text("value-names", state.from.startsWith("euler:") ? "a1 a2 a3" : VALUE_NAMES[state.from] || "");
  const a = gimbal.request(state);
  showCheck(a.check);
  if (!a.ok) {
    // Nothing else changes: the outputs keep the last valid rotation.
    showError(a.error.message, a.error.field);
    timings.push(performance.now() - t0);
    // A matrix or quaternion printed with few digits is not a rotation to the converter's
    // tolerance, but identify judges it against its printed precision.
    showIdentify(state);
    writeFragment(state);
    return a;
  }
  showError("");
  text("copied", "");
  answer = a;
  showOutputs(a, state);
  showPanels(a.panels, a.units);
  showSnippet();
  showIdentify(state);
  text("view-words", a.scene.words);
  text("display-hint", state.full === "1"
    ? "Every number in the shortest form that reads back as the same double."
    : `${state.digits} significant digits, counted from the largest value of each matrix, vector or set of angles; below that, 0. Copying gives full precision.`);
  view.setScene(a.scene);
  showStep();
  scheduleFit();
  timings.push(performance.now() - t0);
  window.gimbalPage.lastUpdateMs = timings[timings.length - 1];
  // The fragment is rewritten on every change too, after the outputs (history.replaceState
  // can take long when the browser throttles it).
  writeFragment({ ...state, euler: lastEuler });
  return a;
}

function showStep() {
  if (!answer) return;
  const s = Number($("step").value);
  if (s >= 3) {
    view.setStep(null);
    text("step-text", `Body at the full rotation (${answer.scene.intrinsic ? "intrinsic: about the moving axes" : "extrinsic: about the fixed axes"}).`);
    return;
  }
  const a = gimbal.request({ ...controls(), op: "step", s });
  if (!a.ok) return;
  view.setStep(a);
  const k = Math.min(2, Math.floor(s));
  const axis = answer.scene.axes[k];
  text("step-text", `Step ${k + 1} of 3: turning about ${answer.scene.intrinsic ? `the moving ${axis}${"'".repeat(k)} axis` : `the fixed ${axis} axis`} (angle a${k + 1}).`);
}

let playing = 0;
function play() {
  cancelAnimationFrame(playing);
  const start = performance.now();
  const tick = (now) => {
    const s = Math.min(3, (now - start) / 1000);
    $("step").value = String(s);
    showStep();
    if (s < 3) playing = requestAnimationFrame(tick);
  };
  playing = requestAnimationFrame(tick);
}

/// Puts `value` on the clipboard and says so (politely) next to the results.
function copyText(value, what) {
  window.gimbalPage.copied = value;
  const done = () => text("copied", `Copied ${what}.`);
  if (navigator.clipboard) navigator.clipboard.writeText(value).then(done, () => text("copied", `Could not copy ${what}: the browser refused.`));
  else done();
}

function drag(dx, dy, cameraQuaternion) {
  const a = gimbal.request({ ...controls(), op: "drag", dx, dy, cam: cameraQuaternion.join(",") });
  if (!a.ok) return;
  $("values").value = a.values;
  update();
}

async function main() {
  fillSelect($("from"), REP_GROUPS, false);
  fillSelect($("to"), REP_GROUPS, true);
  for (const id of ["from-frame", "to-frame"]) for (const [value, name] of FRAMES) $(id).append(new Option(name, value));
  for (const d of DIGITS) $("digits").append(new Option(d === 10 ? "10 (default)" : String(d), String(d)));
  const buttons = SNIPPETS.map(([key, name]) => {
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = name;
    b.dataset.snippet = key;
    b.setAttribute("aria-label", `${name}: show and copy the snippet`);
    b.addEventListener("click", () => {
      snippet = key;
      showSnippet();
      writeFragment(controls());
      copyText(answer ? answer.snippets[key] : "", `${name} snippet`);
    });
    return b;
  });
  $("copy-buttons").replaceChildren(...buttons);
  for (const b of document.querySelectorAll("button[data-copy]")) {
    const rep = b.dataset.copy;
    const target = () => (rep === "euler" ? $("euler-output") : document.querySelector(`[data-output="${rep}"]`));
    const name = { matrix: "the matrix", quat: "the quaternion (w x y z)", "quat:xyzw": "the quaternion (x y z w)", axisangle: "the axis-angle",
      rotvec: "the rotation vector", euler: "the Euler angles", matrix4: "the 4x4 matrix", "pose:xyz+quat": "the translation and quaternion",
      dualquat: "the dual quaternion", twist: "the twist" }[rep];
    b.setAttribute("aria-label", `Copy ${name} at full precision`);
    b.addEventListener("click", () => copyText(fullText(target()), `${name} at full precision`));
  }
  document.addEventListener("copy", copySelection);
  window.addEventListener("resize", scheduleFit);
  const bytes = await (await fetch("gimbal.wasm")).arrayBuffer();
  gimbal = await instantiateGimbal(bytes);
  DEFAULTS.tol = gimbal.request({ op: "defaults" }).tolerance.toExponential();  // "1e-5"
  view = createView($("canvas"), { onDrag: drag });
  window.gimbalPage = { request: (f) => gimbal.request(f), update, timings, lastUpdateMs: 0, view };
  applyState(stateFromFragment());
  for (const id of ["from", "deg", "values", "translation", "from-frame", "to-frame", "to", "split", "digits", "full", "tol", "ortho", "identify-angles"]) {
    $(id).addEventListener(["values", "translation", "tol", "identify-angles"].includes(id) ? "input" : "change", update);
  }
  $("step").addEventListener("input", showStep);
  $("play").addEventListener("click", play);
  $("show-gimbal").addEventListener("change", () => view.setVisible({ gimbal: $("show-gimbal").checked }));
  $("show-frames").addEventListener("change", () => view.setVisible({ frames: $("show-frames").checked }));
  window.addEventListener("hashchange", () => {
    const state = stateFromFragment();
    const current = controls();
    if (Object.keys(state).some((k) => state[k] !== current[k])) {
      applyState(state);
      update();
    }
  });
  update();
  text("status", "Ready: every number below comes from gimbal's C++ core (WebAssembly).");
  document.body.setAttribute("data-ready", "1");
}

main().catch((e) => {
  text("status", "Could not start: " + e);
});
