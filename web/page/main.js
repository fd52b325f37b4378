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
const DEFAULTS = { from: "euler:ZYX", deg: "1", values: "30, 20, 10", to: "", split: "third", digits: "0", tol: "1e-5", ortho: "0", ida: "" };

let gimbal = null;
let view = null;
let answer = null; // the last successful answer
let snippet = "scipy";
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

function controls() {
  return {
    from: $("from").value, deg: $("deg").checked ? "1" : "0", values: $("values").value, to: $("to").value,
    split: $("split").value, digits: $("digits").value, tol: $("tol").value.trim() || DEFAULTS.tol, ortho: $("ortho").checked ? "1" : "0",
    ida: $("identify-angles").value,
  };
}

function applyState(state) {
  selectValue($("from"), state.from);
  $("deg").checked = state.deg === "1";
  $("values").value = state.values;
  selectValue($("to"), state.to);
  $("split").value = state.split === "first" ? "first" : "third";
  $("digits").value = [...$("digits").options].some((o) => o.value === state.digits) ? state.digits : "0";
  $("tol").value = state.tol;
  $("ortho").checked = state.ortho === "1";
  $("identify-angles").value = state.ida;
}

function stateFromFragment() {
  const params = new URLSearchParams(location.hash.replace(/^#/, ""));
  const state = { ...DEFAULTS };
  if (params.has("from") || params.has("values")) state.values = "";
  for (const key of Object.keys(DEFAULTS)) if (params.has(key)) state[key] = params.get(key);
  if (params.has("from") && !params.has("deg")) state.deg = "0";
  return state;
}

function writeFragment(state) {
  const params = new URLSearchParams();
  params.set("from", state.from);
  params.set("deg", state.deg);
  params.set("values", state.values);
  for (const key of ["to", "split", "digits", "tol", "ortho", "ida"]) if (state[key] !== DEFAULTS[key]) params.set(key, state[key]);
  const hash = "#" + params.toString().replace(/%2C/g, ",").replace(/%3A/g, ":");
  if (location.hash !== hash) history.replaceState(null, "", hash);
}

// ---- writing numbers as text -----------------------------------------------------------

function numbers(target, cells, perRow) {
  const parts = [];
  cells.forEach((c, i) => {
    const span = document.createElement("span");
    span.textContent = c;
    parts.push(span, document.createTextNode(perRow && (i + 1) % perRow === 0 ? "\n" : " "));
  });
  target.replaceChildren(...parts);
}

function matrixInto(target, member) { numbers(target, member.cells, 3); }

function text(id, value) { $(id).textContent = value; }

/// The message goes next to the input; the field it is about is marked invalid.
function showError(message, field = "values") {
  $("error").textContent = message;
  $("error").setAttribute("data-error", message);
  const ids = { values: "values", tol: "tol", from: "from", to: "to" };
  for (const id of Object.values(ids)) $(id).setAttribute("aria-invalid", message && ids[field] === id ? "true" : "false");
}

function showCheck(check) {
  const box = $("check");
  if (!check) { box.hidden = true; return; }
  box.hidden = false;
  box.classList.toggle("ok", check.rotation);
  const fmt = (x) => (x === null ? "not finite" : String(x));
  text("check-verdict", check.rotation
    ? `A rotation: max |M^T M - I| = ${fmt(check.orthogonality_error)}, det = ${fmt(check.determinant)} (tolerance ${check.tolerance_text}).`
    : `Not a rotation: ${check.reason.replace(/, not a rotation$/, "")}; max |M^T M - I| = ${fmt(check.orthogonality_error)}, det = ${fmt(check.determinant)} (tolerance ${check.tolerance_text}).`);
  if (check.nearest) {
    matrixInto($("check-nearest"), check.nearest);
    text("check-distance", String(check.distance) + (check.nearest_usable ? ""
      : "; for information only: a matrix with det <= 0 is never replaced by it"));
  } else {
    $("check-nearest").replaceChildren();
    text("check-distance", "none: a NaN or infinite entry");
  }
}

function showOutputs(a) {
  for (const out of a.outputs) {
    if (out.rep.startsWith("euler:")) continue;
    text(`label-${out.rep}`, out.label);
    numbers(document.querySelector(`[data-output="${out.rep}"]`), out.cells, out.rep === "matrix" ? 3 : 0);
  }
  const e = a.outputs.find((o) => o.rep.startsWith("euler:"));
  const target = $("euler-output");
  target.setAttribute("data-output", e.rep);
  target.setAttribute("data-lock", e.lock);
  target.closest(".card").setAttribute("data-lock-state", e.lock);
  text("label-euler", e.label);
  numbers(target, e.gimbal_lock ? e.cells : [...e.cells, ...e.alt_cells], 3);
  const names = e.gimbal_lock ? ["solution (at lock)"] : ["solution 1", "solution 2"];
  $("solution-names").replaceChildren(...names.map((n) => { const d = document.createElement("div"); d.textContent = n; return d; }));
  text("euler-note", e.note);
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
  text("p-elementary-distance", String(p.elementary.distance));
  text("p-order-angles", p.order.psi_theta_phi.join(", ") + " " + units);
  matrixInto($("p-order-zyx"), p.order.zyx);
  matrixInto($("p-order-xyz"), p.order.xyz);
  text("p-order-distance", String(p.order.distance));
  $("p-inverse").replaceChildren(...p.inverse.solutions.map((s, i) => {
    const tr = document.createElement("tr");
    for (const [value, cls] of [[i ? "2 (alternate)" : "1 (primary)", ""], [s.cells.join("  ") + " " + units, "n"], [String(s.round_trip), "n"]]) {
      const td = document.createElement("td");
      td.textContent = value;
      if (cls) td.className = cls;
      tr.append(td);
    }
    return tr;
  }));
  text("p-inverse-note", p.inverse.gimbal_lock
    ? "This matrix is at gimbal lock: the two solutions coincide, and every pair of outer angles with the determined combination is a solution (panel 4)."
    : "");
  text("p-lock-middle", `a2 = ${p.lock.middle} ${units}`);
  text("p-lock-combination", `${p.lock.determined} = ${p.lock.determined_angle} ${units}`);
  matrixInto($("p-lock-matrix"), p.lock.matrix);
  text("p-lock-splitname", $("split").value === "first" ? "a1 = 0" : "a3 = 0");
  text("p-lock-split", p.lock.split.join(", ") + " " + units + (p.lock.flag ? " (gimbal lock flagged)" : ""));
  text("p-lock-other", p.lock.other.join(", ") + " " + units);
  text("p-lock-other-distance", String(p.lock.other_distance));
  text("p-small-angles", p.small.angles_rad.join(", "));
  matrixInto($("p-small-exact"), p.small.exact);
  matrixInto($("p-small-first"), p.small.first);
  matrixInto($("p-small-second"), p.small.second);
  text("p-small-first-error", `error ${p.small.first_error} <= bound ${p.small.first_bound}`);
  text("p-small-second-error", `error ${p.small.second_error} <= bound ${p.small.second_bound}`);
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
    li.append(head, document.createTextNode(` (residual ${g.residual} rad)`));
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
  answer = a;
  showOutputs(a);
  showPanels(a.panels, a.units);
  showSnippet();
  showIdentify(state);
  view.setScene(a.scene);
  showStep();
  timings.push(performance.now() - t0);
  window.gimbalPage.lastUpdateMs = timings[timings.length - 1];
  // The fragment is rewritten on every change too, after the outputs (history.replaceState
  // can take long when the browser throttles it).
  writeFragment(state);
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

function drag(dx, dy, cameraQuaternion) {
  const a = gimbal.request({ ...controls(), op: "drag", dx, dy, cam: cameraQuaternion.join(",") });
  if (!a.ok) return;
  $("values").value = a.values;
  update();
}

async function main() {
  fillSelect($("from"), REP_GROUPS, false);
  fillSelect($("to"), REP_GROUPS, true);
  const buttons = SNIPPETS.map(([key, name]) => {
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = name;
    b.dataset.snippet = key;
    b.addEventListener("click", () => {
      snippet = key;
      showSnippet();
      if (navigator.clipboard) navigator.clipboard.writeText(answer ? answer.snippets[key] : "").catch(() => {});
    });
    return b;
  });
  $("copy-buttons").replaceChildren(...buttons);
  const bytes = await (await fetch("gimbal.wasm")).arrayBuffer();
  gimbal = await instantiateGimbal(bytes);
  DEFAULTS.tol = gimbal.request({ op: "defaults" }).tolerance.toExponential();  // "1e-5"
  view = createView($("canvas"), { onDrag: drag });
  window.gimbalPage = { request: (f) => gimbal.request(f), update, timings, lastUpdateMs: 0, view };
  applyState(stateFromFragment());
  for (const id of ["from", "deg", "values", "to", "split", "digits", "tol", "ortho", "identify-angles"]) {
    $(id).addEventListener(["values", "tol", "identify-angles"].includes(id) ? "input" : "change", update);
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
