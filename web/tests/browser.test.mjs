// The page in a real browser: playwright-core driving Debian's Chromium (headless, WebGL through
// SwiftShader), one browser session for every case. Inputs are typed into the page and every
// data-output is compared with the native CLI's output for the same input.

import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";
import pixelmatch from "pixelmatch";
import { PNG } from "pngjs";
import { execFileSync } from "node:child_process";
import { serve, cli, cliPath, outDir, repo, CHROMIUM_ARGS, CONVENTIONS } from "./support.mjs";

// axe-core (npm, pinned in web/package-lock.json), evaluated in the page through the DevTools
// protocol: the page's Content-Security-Policy admits no injected script tag, and stays as it is.
const AXE = readFileSync(join(repo, "web/node_modules/axe-core/axe.min.js"), "utf8");
const WIDTHS = [360, 768, 1400, 1920];
const SIX = "0.813798 -0.440970 0.378522\n0.469846 0.882564 0.018028\n-0.342020 0.163176 0.925417";

let server, base, context, page;
const dialogs = [];
const pageErrors = [];
const consoleErrors = [];
const loadTimes = [];

before(async () => {
  mkdirSync(outDir, { recursive: true });
  ({ server, url: base } = await serve());
  context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), "gimbal-chromium-")), {
    executablePath: process.env.GIMBAL_CHROMIUM || "/usr/bin/chromium", headless: true, args: CHROMIUM_ARGS,
    viewport: { width: 1500, height: 1000 }, deviceScaleFactor: 1, permissions: ["clipboard-read", "clipboard-write"],
  });
  page = await context.newPage();
  page.on("dialog", (d) => { dialogs.push(d.message()); d.dismiss().catch(() => {}); });
  page.on("pageerror", (e) => pageErrors.push(e.message));
  page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
});

after(async () => {
  await context?.close();
  server?.close();
});

async function open(fragment, target = page) {
  const t0 = Date.now();
  await target.goto(base + fragment);
  await target.waitForSelector("body[data-ready]", { timeout: 20000 });
  loadTimes.push(Date.now() - t0);
}

/// Every data-output's numbers: `numbers` at full precision (each number's data-full, what
/// copying gives), `shown` the text as displayed, `lock` its data-lock.
async function pageOutputs(target = page) {
  return target.evaluate(() => {
    const out = {};
    for (const el of document.querySelectorAll("[data-output]")) {
      out[el.getAttribute("data-output")] = { numbers: [...el.querySelectorAll(".num")].map((n) => Number(n.dataset.full)),
        shown: el.textContent.trim().split(/\s+/), lock: el.getAttribute("data-lock") };
    }
    out.error = document.querySelector("[data-error]").getAttribute("data-error");
    return out;
  });
}

/// Sets the page's input through its controls, as a person would.
async function setInput({ from, deg = false, values, to = "", split = "third" }, { type = false } = {}) {
  if (!(await page.evaluate(() => document.querySelector("details.options").open))) await page.click("details.options summary");
  await page.selectOption("#from", from);
  await page.setChecked("#deg", deg);
  await page.selectOption("#to", to);
  await page.selectOption("#split", split);
  if (type) {
    await page.fill("#values", "");
    await page.locator("#values").pressSequentially(values);
  } else {
    await page.fill("#values", values);
  }
}

const SEQ_OF = (rep) => rep.slice("euler:".length);

/// The CLI's answer for the same input: {matrix, quat, quat:xyzw, axisangle, rotvec, euler}. The
/// Euler output is the page's: `to` when it is Euler angles, else the input's convention, else
/// `fallback` (the page's last one; ZYX on a fresh page).
function nativeOutputs({ from, deg = false, plain, to = "", split = "third", frames = [] }, fallback = "ZYX") {
  const common = ["--format", "json", ...(deg ? ["--deg"] : []), ...(split === "first" ? ["--lock-split", "first"] : []), ...frames];
  const all = JSON.parse(cli(["--from", from, ...common, plain]));
  const eulerTo = to.startsWith("euler:") ? to : from.startsWith("euler:") ? "" : `euler:${fallback}`;
  const euler = eulerTo ? JSON.parse(cli(["--from", from, "--to", eulerTo, ...common, plain])).euler : all.euler;
  const q = all.quat_wxyz;
  return {
    matrix: all.matrix.flat(), quat: q, "quat:xyzw": [q[1], q[2], q[3], q[0]],
    axisangle: [...all.axis_angle.axis, all.axis_angle.angle], rotvec: all.rotvec, euler,
  };
}

/// Within 1e-15 of the output's size, max(1, largest |value|) (the module and the CLI are within 4
/// ulp, wasm.test.mjs; in degrees a vector's small component carries the error of its largest),
/// times scale(i) (1 / lock_distance for the outer Euler angles).
function close(got, want, where, scale = () => 1) {
  assert.equal(got.length, want.length, `${where}: ${got} vs ${want}`);
  const size = Math.max(1, ...want.map(Math.abs));
  got.forEach((g, i) => {
    const tol = 1e-15 * size * scale(i);
    assert.ok(Math.abs(g - want[i]) <= tol, `${where}[${i}]: page ${g} vs CLI ${want[i]}`);
  });
}

function compare(pageOut, native, where) {
  assert.equal(pageOut.error, "", `${where}: unexpected error ${pageOut.error}`);
  for (const rep of ["matrix", "quat", "quat:xyzw", "axisangle", "rotvec"]) close(pageOut[rep].numbers, native[rep], `${where} ${rep}`);
  const e = native.euler;
  const key = `euler:${e.convention}`;
  assert.ok(pageOut[key], `${where}: no data-output="${key}" (have ${Object.keys(pageOut)})`);
  const want = e.gimbal_lock ? e.angles : [...e.angles, ...e.alternate];
  const k = 1 / Math.max(e.lock_distance, 2 ** -52);
  close(pageOut[key].numbers, want, `${where} ${key}`, (i) => (i % 3 === 1 ? 1 : k));
  assert.equal(pageOut[key].lock, e.gimbal_lock ? (e.determined === "first+third" ? "sum" : "difference") : "none", `${where} data-lock`);
}

function cases() {
  const list = [];
  let seed = 7;
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (const conv of CONVENTIONS) {
    const proper = conv[0].toLowerCase() === conv[2].toLowerCase();
    const middle = proper ? (random() * 170 + 5).toFixed(3) : (random() * 170 - 85).toFixed(3);
    const v = `${(random() * 360 - 180).toFixed(4)} ${middle} ${(random() * 360 - 180).toFixed(4)}`;
    list.push({ from: `euler:${conv}`, deg: true, values: v, plain: v });
  }
  for (const conv of ["ZYX", "xyz", "ZXZ", "yzy"]) {
    const proper = conv[0].toLowerCase() === conv[2].toLowerCase();
    for (const pole of proper ? [0, 180] : [90, -90]) list.push({ from: `euler:${conv}`, deg: true, values: `40 ${pole} 15`, plain: `40 ${pole} 15` });
    const near = proper ? "1e-7" : "89.99999";
    list.push({ from: `euler:${conv}`, deg: true, values: `40 ${near} 15`, plain: `40 ${near} 15` });
  }
  list.push({ from: "euler:ZYX", deg: true, values: "40 90 15", plain: "40 90 15", split: "first" });
  list.push({ from: "euler:rpy", deg: true, values: "180 0 0", plain: "180 0 0" });
  list.push({ from: "euler:rzxz", deg: false, values: "3.141592653589793, 1, -3.141592653589793", plain: "3.141592653589793 1 -3.141592653589793" });
  // 180-degree rotations and other representations.
  list.push({ from: "quat", values: "0 1 0 0", plain: "0 1 0 0" });
  list.push({ from: "quat:xyzw", values: "0, 0.6, 0.8, 0", plain: "0 0.6 0.8 0" });
  list.push({ from: "axisangle", deg: true, values: "0 0 1 180", plain: "0 0 1 180" });
  list.push({ from: "rotvec", deg: true, values: "0 -180 0", plain: "0 -180 0" });
  list.push({ from: "rotvec", values: "0.1 -0.2 0.3", plain: "0.1 -0.2 0.3" });
  list.push({ from: "matrix", values: "1 0 0 0 -1 0 0 0 -1", plain: "1 0 0 0 -1 0 0 0 -1", to: "euler:zxz" });
  // Every paste format.
  const plain = "0 -1 0 1 0 0 0 0 1";
  for (const text of ["0, -1, 0\n1, 0, 0\n0, 0, 1", "array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])",
    "[0 -1 0; 1 0 0; 0 0 1]", "[[0,-1,0],[1,0,0],[0,0,1]]"]) {
    list.push({ from: "matrix", values: text, plain, to: "euler:XYZ" });
  }
  list.push({ from: "quat", values: "[0.9515485246437885, 0.03813457647485015, 0.18930785741199999, 0.2392983377447303]",
    plain: "0.9515485246437885 0.03813457647485015 0.18930785741199999 0.2392983377447303" });
  return list;
}

test("the page renders with WebGL through SwiftShader, under the strict CSP, with every control labelled", async () => {
  const renderer = await page.evaluate(() => window.gimbalPage.view.rendererString());
  console.log(`# WebGL renderer: ${renderer}`);
  assert.match(renderer, /SwiftShader/);
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval';/);
  assert.doesNotMatch(csp, /unsafe-inline|'unsafe-eval'/);
  const unlabelled = await page.evaluate(() => [...document.querySelectorAll("input, select, textarea, button, canvas")]
    .filter((el) => !(el.labels && el.labels.length) && !el.getAttribute("aria-label") && !el.textContent.trim())
    .map((el) => el.id || el.outerHTML.slice(0, 60)));
  assert.deepEqual(unlabelled, []);
  assert.deepEqual(pageErrors, []);
});

test("typed input, all 24 conventions, at and near lock, 180 degrees, every paste format: every data-output equals the CLI", async () => {
  const list = cases();
  let fallback = await page.evaluate(() => document.querySelector("#euler-output").getAttribute("data-output").slice(6));
  for (const [i, c] of list.entries()) {
    await setInput(c, { type: i % 10 === 0 });
    const native = nativeOutputs(c, fallback);
    compare(await pageOutputs(), native, `${c.from} ${JSON.stringify(c.values)}${c.to ? " to " + c.to : ""}`);
    fallback = native.euler.convention;
  }
  const t = await page.evaluate(() => window.gimbalPage.timings.slice());
  t.sort((a, b) => a - b);
  const p95 = t[Math.floor(0.95 * (t.length - 1))];
  console.log(`# ${list.length} inputs; input change to all outputs: median ${t[t.length >> 1].toFixed(2)} ms, ` +
    `95th percentile ${p95.toFixed(2)} ms, max ${t[t.length - 1].toFixed(2)} ms, ${t.filter((x) => x >= 16).length} of ` +
    `${t.length} updates at 16 ms or more (target under 16 ms; measured in the page, not asserted)`);
});

test("bad input: a message that says what and where, and nothing else on the page changes", async () => {
  await setInput({ from: "euler:ZYX", deg: true, values: "30 20 10" });
  const good = await pageOutputs();
  const bad = [
    ["1 2", /too few numbers, found 2/],
    ["30 abc 10", /value 2 \("abc"\), column 4: not a number/],
    ["1,,2,3", /empty field/],
    ["30 20 nan", /NaN is not allowed/],
    ["[30 20 10", /never closed/],
    ["<b>30</b> 20 10", /not a number/],
  ];
  for (const [values, message] of bad) {
    await page.fill("#values", values);
    const now = await pageOutputs();
    assert.match(now.error, message, values);
    assert.equal(await page.getAttribute("#values", "aria-invalid"), "true");
    for (const key of Object.keys(good)) if (key !== "error") assert.deepEqual(now[key], good[key], `${values}: ${key} changed`);
  }
  // The input tolerance policy (docs/guarantees.md, "Input tolerance"): the field shows the
  // core's default, the CLI's --tol default.
  assert.equal(await page.inputValue("#tol"), "1e-5");
  assert.equal(await page.evaluate(() => window.gimbalPage.request({ op: "defaults" }).tolerance), 1e-5);
  // A rotation printed with 6 decimals is accepted as it is.
  const six = "0.813798 -0.440970 0.378522\n0.469846 0.882564 0.018028\n-0.342020 0.163176 0.925417";
  await setInput({ from: "matrix", values: six, to: "euler:ZYX" });
  const sixOut = await pageOutputs();
  assert.equal(sixOut.error, "");
  assert.deepEqual(sixOut.matrix.numbers, six.split(/\s+/).map(Number));
  assert.match(await page.textContent("#check-verdict"), /^A rotation: .*tolerance 1e-05/);
  assert.equal(await page.textContent("#replaced"), "");
  // A reflection: refused with and without "Use the nearest rotation", at any tolerance; the
  // verdict, its reason and the nearest rotation are shown as information only.
  for (const [ortho, tol] of [[false, "1e-5"], [true, "1e-5"], [true, "5"]]) {
    await page.setChecked("#ortho", false);
    await page.fill("#tol", "1e-5");
    await setInput({ from: "matrix", values: "1 0 0 0 1 0 0 0 -1", to: "euler:ZYX" });
    await page.setChecked("#ortho", ortho);
    await page.fill("#tol", tol);
    const out = await pageOutputs();
    const where = `reflection, ortho ${ortho}, tol ${tol}`;
    assert.match(out.error, /^not a rotation: det = -1 <= 0 \(a reflection; max \|M\^T M - I\| = 0\); neither "Rotation tolerance" nor "Use the nearest rotation" accepts a matrix with det <= 0$/, where);
    assert.equal(await page.getAttribute("#values", "aria-invalid"), "true", where);
    for (const key of Object.keys(sixOut)) if (key !== "error") assert.deepEqual(out[key], sixOut[key], `${where}: ${key} changed`);
    assert.equal(await page.isVisible("#check"), true);
    assert.match(await page.textContent("#check-verdict"), /Not a rotation: a reflection/);
    assert.deepEqual((await page.textContent("#check-nearest")).trim().split(/\s+/).map(Number), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    assert.match(await page.textContent("#check-distance"), /^2; for information only: a matrix with det <= 0 is never replaced by it$/);
  }
  await page.locator("main").screenshot({ path: join(outDir, "input-reflection.png") });
  await page.setChecked("#ortho", false);
  await page.fill("#tol", "1e-5");
  // 0.02 off (diag(1, 1, 1.01)): refused with the measured deviation 1.01^2 - 1 = 0.0201 and the
  // tolerance that accepts it; accepted as it is with that tolerance; replaced with the nearest rotation.
  await page.fill("#values", "1 0 0 0 1 0 0 0 1.01");
  assert.match((await pageOutputs()).error, /max \|M\^T M - I\| = 0\.0201, \|det M - 1\| = 0\.01 > tolerance 1e-05; "Rotation tolerance" 0\.021 accepts it as it is, "Use the nearest rotation" replaces it/);
  await page.locator("main").screenshot({ path: join(outDir, "input-refused.png") });
  await page.fill("#tol", "0.02");
  assert.match((await pageOutputs()).error, /> tolerance 0\.02;/);
  await page.fill("#tol", "0.021");
  const accepted = await pageOutputs();
  assert.equal(accepted.error, "");
  assert.deepEqual(accepted.matrix.numbers, [1, 0, 0, 0, 1, 0, 0, 0, 1.01]);
  assert.match(await page.evaluate(() => location.hash), /&tol=0\.021/);
  await page.fill("#tol", "1e-5");
  await page.setChecked("#ortho", true);
  const replaced = await pageOutputs();
  assert.equal(replaced.error, "");
  assert.deepEqual(replaced.matrix.numbers, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  assert.match(await page.textContent("#replaced"), /using the nearest rotation \(Frobenius distance 0\.01\)/);
  await page.locator("main").screenshot({ path: join(outDir, "input-nearest.png") });
  await page.setChecked("#ortho", false);
  assert.doesNotMatch(await page.evaluate(() => location.hash), /tol=|ortho=/);
});

test("display precision: the outputs show the chosen digits and agree with the CLI to them", async () => {
  await setInput({ from: "euler:yxz", deg: true, values: "12.5 -33.25 101" });
  await page.selectOption("#digits", "6");
  const out = await pageOutputs();
  const native = nativeOutputs({ from: "euler:yxz", deg: true, plain: "12.5 -33.25 101" });
  // Digits count from each group's largest value (at least 0.1): the axis and the angle of the
  // axis-angle are two groups.
  for (const rep of ["matrix", "quat", "axisangle", "rotvec"]) {
    const groups = rep === "axisangle" ? [[0, 3], [3, 4]] : [[0, native[rep].length]];
    for (const [from, to] of groups) {
      const lead = Math.floor(Math.log10(Math.max(0.1, ...native[rep].slice(from, to).map(Math.abs))));
      for (let i = from; i < to; ++i) {
        const shown = out[rep].shown[i];
        assert.ok(Math.abs(Number(shown) - native[rep][i]) <= 0.5 * 10 ** (lead - 5) * (1 + 1e-9), `${rep}[${i}]: ${shown} vs ${native[rep][i]} to 6 digits`);
        assert.ok((shown.split(".")[1] || "").length <= 5 - lead, `${rep}[${i}]: ${shown} has more than 6 digits`);
      }
    }
  }
  assert.match(await page.evaluate(() => location.hash), /&digits=6/);
  await page.selectOption("#digits", "10");
  assert.doesNotMatch(await page.evaluate(() => location.hash), /digits=/);
});

test("URL fragment: set on every change, and a link reproduces the view", async () => {
  await setInput({ from: "euler:zxz", deg: true, values: "10, 120, -35", to: "euler:XYZ" });
  const hash = await page.evaluate(() => location.hash);
  assert.equal(hash, "#from=euler:zxz&deg=1&values=10,+120,+-35&to=euler:XYZ");
  const before = await pageOutputs();
  const other = await context.newPage();
  await open(hash, other);
  assert.deepEqual(await pageOutputs(other), before);
  assert.equal(await other.inputValue("#from"), "euler:zxz");
  assert.equal(await other.inputValue("#values"), "10, 120, -35");
  await other.close();
  // The tutorial's worked example (yaw 30, pitch 20, roll 10 degrees).
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  compare(await pageOutputs(), nativeOutputs({ from: "euler:ZYX", deg: true, plain: "30 20 10" }), "fragment example");
});

/// The CLI's pose outputs for a rotation REP input with the translation `t` (x y z):
/// `gimbal convert --from pose:xyz+REP --to POSE --format csv` (full precision), each of the
/// page's four pose outputs.
function nativePose({ from, deg = false, plain, t, frames = [] }) {
  const out = {};
  for (const to of ["matrix4", "pose:xyz+quat", "dualquat", "twist"]) {
    // (The row on standard input: a value such as -0.25 is not taken for an option.)
    const text = cli(["--from", `pose:xyz+${from}`, "--to", to, "--format", "csv", ...(deg ? ["--deg"] : []), ...frames], `${t} ${plain}\n`);
    out[to] = text.trim().split(",").map(Number);
  }
  return out;
}

test("poses and frames: a translation and the frame selectors give the CLI's pose and rotation outputs; the URL keeps them; the view moves the body by p and labels the frames' axes", async () => {
  const cases = [
    { from: "quat", values: "0.9515485246437885 0.03813457647485015 0.18930785741199999 0.2392983377447303", t: "1, 2, 3" },
    { from: "euler:ZYX", deg: true, values: "30 20 10", t: "1 2 3", ff: "enu:flu", tf: "ned:frd" },
    { from: "quat:xyzw", values: "0.1 -0.2 0.3 0.927361849549570", t: "1e6, -2e6, 0.5", ff: "unity", tf: "enu:flu" },
    { from: "matrix", values: "1 0 0 0 -1 0 0 0 -1", t: "", ff: "rdf", tf: "rub" },
    { from: "euler:xyz", deg: true, values: "180 0 0", t: "-0.25 0 4", ff: "ned:frd", tf: "enu:flu" },
    { from: "rotvec", values: "0 0 0", t: "1 2 3" },
  ];
  let last = "ZYX";  // the page's Euler output for a non-Euler input: the last convention shown
  for (const c of cases) {
    await setInput({ from: c.from, deg: !!c.deg, values: c.values });
    await page.fill("#translation", c.t);
    await page.selectOption("#from-frame", c.ff || "");
    await page.selectOption("#to-frame", c.tf || "");
    const where = `${c.from} ${c.values} t=${c.t} ${c.ff || ""}->${c.tf || ""}`;
    const frames = c.ff ? ["--from-frame", c.ff, "--to-frame", c.tf] : [];
    const plain = c.values.replace(/,/g, " ");
    const t = c.t ? c.t.replace(/,/g, " ").trim().split(/\s+/).join(" ") : "0 0 0";
    const got = await pageOutputs();
    compare(got, nativeOutputs({ from: c.from, deg: !!c.deg, plain, frames }, last), where);
    if (c.from.startsWith("euler:")) last = c.from.slice("euler:".length);
    const native = nativePose({ from: c.from, deg: !!c.deg, plain, t, frames });
    for (const rep of ["matrix4", "pose:xyz+quat", "dualquat", "twist"]) close(got[rep].numbers, native[rep], `${where} ${rep}`);
    // Displayed like every other output: 10 digits of each group, full text in data-full.
    assert.equal(got.matrix4.shown.length, 16, where);
    assert.deepEqual(got.matrix4.shown.slice(12), ["0", "0", "0", "1"], where);
    // The view: the body frame at p (scaled to at most 1.2), the arrow p drawn; the frames' letters.
    const view = await page.evaluate(() => {
      const v = window.gimbalPage.view;
      return { carrier: v.carrier.position.toArray(), arrow: v.pArrow.visible, world: v.referenceLabels.map((l) => l.userData.text),
        body: v.bodyLabels.map((l) => l.userData.text), q: v.body.quaternion.toArray() };
    });
    const p = native.matrix4.filter((_, i) => i % 4 === 3).slice(0, 3);  // the CLI's translation column
    const length = Math.hypot(...p);
    const k = length > 1.2 ? 1.2 / length : 1;
    view.carrier.forEach((v, i) => assert.ok(Math.abs(v - k * p[i]) < 1e-12, `${where}: carrier ${view.carrier} vs ${p} scaled`));
    assert.equal(view.arrow, length > 0, `${where}: arrow p`);
    close(view.q, got["quat:xyzw"].numbers, `${where}: body quaternion`);
    if (c.ff) {
      const letters = (pair) => { const [w, b] = nativeFrames(pair); return [w, b]; };
      const [w, b] = letters(c.tf);
      assert.deepEqual(view.world, ["x", "y", "z"].map((a, i) => `${a} ${w[i]}`), where);
      assert.deepEqual(view.body, ["n", "o", "a"].map((a, i) => `${a} ${b[i]}`), where);
    } else {
      assert.deepEqual(view.world, ["x", "y", "z"], where);
      assert.deepEqual(view.body, ["n", "o", "a"], where);
    }
  }
  // Closed forms: the identity rotation with p = (1, 2, 3): matrix4 [I p; 0 0 0 1], twist (0, 0, 0, 1, 2, 3),
  // dual part p q_r / 2 = (0, 0.5, 1, 1.5).
  const id = await pageOutputs();
  assert.deepEqual(id.matrix4.numbers, [1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]);
  assert.deepEqual(id.twist.numbers, [0, 0, 0, 1, 2, 3]);
  assert.deepEqual(id.dualquat.numbers, [1, 0, 0, 0, 0, 0.5, 1, 1.5]);
  assert.deepEqual(id["pose:xyz+quat"].numbers, [1, 2, 3, 1, 0, 0, 0]);

  // The URL keeps the translation and the frames; a second tab on it shows the same numbers.
  await setInput({ from: "euler:ZYX", deg: true, values: "30, 20, 10" });
  await page.fill("#translation", "1, 2, 3");
  await page.selectOption("#from-frame", "enu:flu");
  await page.selectOption("#to-frame", "ned:frd");
  const hash = await page.evaluate(() => location.hash);
  assert.equal(hash, "#from=euler:ZYX&deg=1&values=30,+20,+10&t=1,+2,+3&ff=enu:flu&tf=ned:frd");
  const before = await pageOutputs();
  const other = await context.newPage();
  await open(hash, other);
  assert.deepEqual(await pageOutputs(other), before);
  assert.equal(await other.inputValue("#translation"), "1, 2, 3");
  assert.equal(await other.inputValue("#from-frame"), "enu:flu");
  assert.equal(await other.inputValue("#to-frame"), "ned:frd");
  const words = await other.textContent("#view-words");
  assert.match(words, /Frames: input ENU:FLU, shown in NED:FRD/);
  assert.match(words, /moved by p = \(2, 1, -3\)/);
  await other.close();
  // What a user sees (looked at): the page at 1400 and 360 px with a translation and frames, the 3D view.
  for (const width of [1400, 360]) {
    await page.setViewportSize({ width, height: 1000 });
    await open("#from=euler:ZYX&deg=1&values=30,20,10&t=1,2,3&ff=enu:flu&tf=ned:frd");
    await settle();
    assert.deepEqual(await layoutProblems(), [], `${width} px, pose`);
    await page.screenshot({ path: join(outDir, `pose-${width}.png`) });
    await page.locator("section.outputs").screenshot({ path: join(outDir, `pose-results-${width}.png`) });
  }
  await page.locator("#canvas").screenshot({ path: join(outDir, "pose-view.png") });
  // docs/web.png: the page as a user sees it on load, 1400 x 1000.
  await page.setViewportSize({ width: 1400, height: 1000 });
  await open("");
  await settle();
  await page.screenshot({ path: join(outDir, "web-1400.png") });
  await page.setViewportSize({ width: 1500, height: 1000 });
  // A pair from a link that the selector does not list is added as it comes.
  await open("#from=euler:ZYX&deg=1&values=30,20,10&ff=enu:rdf&tf=ned:frd");
  assert.equal(await page.inputValue("#from-frame"), "enu:rdf");
  compare(await pageOutputs(), nativeOutputs({ from: "euler:ZYX", deg: true, plain: "30 20 10", frames: ["--from-frame", "enu:rdf", "--to-frame", "ned:frd"] }), "enu:rdf");

  // Bad input: a message, the field marked, nothing else changes.
  await open("#from=euler:ZYX&deg=1&values=30,20,10&t=1,2,3");
  const good = await pageOutputs();
  await page.fill("#translation", "1 2");
  let bad = await pageOutputs();
  assert.match(bad.error, /^translation: .*too few numbers, found 2/);
  assert.equal(await page.getAttribute("#translation", "aria-invalid"), "true");
  assert.deepEqual({ ...bad, error: "" }, good);
  await page.fill("#translation", "1 2 3");
  await page.selectOption("#from-frame", "unity");
  bad = await pageOutputs();
  assert.match(bad.error, /"Input frames" needs "Output frames" too/);
  assert.equal(await page.getAttribute("#to-frame", "aria-invalid"), "true");
  await open("#from=euler:ZYX&deg=1&values=30,20,10&ff=enu:unity&tf=ned:frd");
  bad = await pageOutputs();
  assert.match(bad.error, /mix handedness/);
  await open("#from=euler:ZYX&deg=1&values=30,20,10&ff=enu:xyz&tf=ned:frd");
  assert.match((await pageOutputs()).error, /^input frames: /);
  // The drag in the output frames writes the input frames' rotation back: the page's output
  // after the drag is the CLI's change of frames of the new input.
  await open("#from=euler:ZYX&deg=1&values=30,20,10&ff=enu:flu&tf=ned:frd");
  await page.focus("#canvas");
  await page.keyboard.press("ArrowRight");
  const dragged = await page.inputValue("#values");
  assert.notEqual(dragged, "30,20,10");
  compare(await pageOutputs(), nativeOutputs({ from: "euler:ZYX", deg: true, plain: dragged.replace(/,/g, " "), frames: ["--from-frame", "enu:flu", "--to-frame", "ned:frd"] }), "after a drag with frames");
});

/// The world and body letters of a frame pair, from `gimbal frames`' table of presets (an
/// independent source for the labels): [world letters, body letters].
function nativeFrames(pair) {
  const table = execFileSync(cliPath, ["frames"], { encoding: "utf8" });
  const letters = {};
  for (const m of table.matchAll(/^  ([a-z0-9]+) +([A-Z]{3}) +(left|right) /gm)) letters[m[1]] = m[2];
  for (const m of table.matchAll(/^  ([a-z0-9]+) +([A-Z]{3}):([A-Z]{3}) /gm)) letters[`eco:${m[1]}`] = [m[2], m[3]];
  if (letters[`eco:${pair}`]) return letters[`eco:${pair}`];
  const [w, b] = pair.includes(":") ? pair.split(":") : [pair, pair];
  return [letters[w], letters[b]];
}

test("a fragment carrying markup or script shows an input error and runs nothing", async () => {
  for (const fragment of ["#from=euler:ZYX&deg=1&values=<img src=x onerror=alert(1)>",
    "#from=<script>alert(2)</script>&values=1,2,3", "#from=euler:ZYX&values=%3Csvg%20onload%3Dalert(3)%3E"]) {
    await open(fragment);
    await page.waitForTimeout(100);
    const out = await pageOutputs();
    assert.notEqual(out.error, "", fragment);
    const injected = await page.evaluate(() => document.querySelectorAll("img, svg, script:not([src])").length);
    assert.equal(injected, 0, `${fragment}: markup became elements`);
  }
  assert.deepEqual(dialogs, []);
  assert.deepEqual(pageErrors, []);
});

test("3D view: the body's orientation is the core's quaternion; the step animation and the drag follow the core", async () => {
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  const quat = async () => (await pageOutputs())["quat:xyzw"].numbers;
  const bodyQ = () => page.evaluate(() => window.gimbalPage.view.body.quaternion.toArray());
  close(await bodyQ(), await quat(), "body quaternion");
  // Part way through the elementary rotations: the core's partial product.
  await page.fill("#step", "1.5");
  await page.dispatchEvent("#step", "input");
  const step = await page.evaluate(() => window.gimbalPage.request({ from: "euler:ZYX", deg: "1", values: "30,20,10", op: "step", s: 1.5 }));
  close(await bodyQ(), step.q, "body at step 1.5");
  // The gimbal animates with the steps: the innermost ring carries the body.
  const inner = await page.evaluate(() => window.gimbalPage.view.rings[2].group.quaternion.toArray());
  inner.forEach((v, i) => assert.ok(Math.abs(v - step.q[i]) < 1e-15, `inner ring ${inner} vs body ${step.q}`));
  await page.fill("#step", "3");
  await page.dispatchEvent("#step", "input");
  close(await bodyQ(), await quat(), "body at the end of the steps");
  // Drag 120 px to the right: one turn of 1.2 rad about the camera's up axis, in any number of moves.
  const box = await page.locator("#canvas").boundingBox();
  const start = await quat();
  const cam = await page.evaluate(() => window.gimbalPage.view.camera.quaternion.toArray());
  const expected = await page.evaluate((c) => window.gimbalPage.request({ from: "quat:xyzw", values: c.start.join(" "), op: "drag", dx: 120, dy: 0, cam: c.cam.join(",") }), { start, cam });
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 6; ++k) {
    await page.mouse.move(box.x + box.width / 2 + 20 * k, box.y + box.height / 2);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await page.waitForTimeout(100);
  const after = await quat();
  const want = expected.values.split(",").map(Number);
  const sign = Math.sign(after[3] * want[3] + after[0] * want[0]) || 1;
  after.forEach((v, i) => assert.ok(Math.abs(v - sign * want[i]) < 1e-9, `drag: ${after} vs ${want}`));
  close(await bodyQ(), after, "body after the drag");
  const values = await page.inputValue("#values");
  assert.notEqual(values, "30,20,10");
  // The keyboard does the same: an arrow key on the focused view is a 10-pixel drag.
  const beforeKey = await quat();
  const byKey = await page.evaluate((c) => window.gimbalPage.request({ from: "quat:xyzw", values: c.q.join(" "), op: "drag", dx: 0, dy: 10, cam: c.cam.join(",") }), { q: beforeKey, cam });
  await page.focus("#canvas");
  await page.keyboard.press("ArrowDown");
  const afterKey = await quat();
  const wantKey = byKey.values.split(",").map(Number);
  const s2 = Math.sign(afterKey[3] * wantKey[3] + afterKey[0] * wantKey[0]) || 1;
  afterKey.forEach((v, i) => assert.ok(Math.abs(v - s2 * wantKey[i]) < 1e-9, `arrow key: ${afterKey} vs ${wantKey}`));
  await page.screenshot({ path: join(outDir, "after-drag.png") });
});

test("guided panels: a screenshot of each, and their numbers", async () => {
  await open("#from=euler:ZYX&deg=1&values=40,90,15");
  const names = await page.evaluate(() => [...document.querySelectorAll("details[data-panel]")].map((d) => d.getAttribute("data-panel")));
  assert.deepEqual(names, ["elementary", "order", "inverse", "lock", "small", "identify"]);
  for (const name of names) {
    await page.evaluate((n) => { document.querySelector(`details[data-panel="${n}"]`).open = true; }, name);
    const panel = page.locator(`details[data-panel="${name}"]`);
    await panel.screenshot({ path: join(outDir, `panel-${name}.png`) });
  }
  assert.match(await page.textContent("#p-lock-combination"), /a1 - a3 = 25/);
  assert.ok(Number(await page.textContent("#p-lock-other-distance")) < 1e-15);
  assert.ok(Number(await page.textContent("#p-elementary-distance")) < 1e-15);
  await open("#from=euler:ZYX&values=0.02,-0.01,0.03");
  const [err, bound] = (await page.textContent("#p-small-first-error")).match(/-?\d[\d.]*(?:e[-+]?\d+)?/g).map(Number);
  assert.ok(err > 0 && err <= bound, `first order error ${err} <= bound ${bound}`);
  await page.screenshot({ path: join(outDir, "page.png"), fullPage: true });
});

test("which convention is this: typed angles list the matching conventions, and the fragment keeps them", async () => {
  // SciPy's as_euler("ZYX", degrees=True) of this rotation, printed with 4 decimals.
  const m = "0.813798 -0.440970 0.378522 0.469846 0.882564 0.018028 -0.342020 0.163176 0.925417";
  await open(`#from=matrix&values=${m.replace(/ /g, ",")}`);
  await page.evaluate(() => { document.querySelector('details[data-panel="identify"]').open = true; });
  await page.fill("#identify-angles", "30.0000 20.0000 10.0000");
  assert.equal(await page.getAttribute("#identify-summary", "data-identify"), "match");
  const items = await page.evaluate(() => [...document.querySelectorAll("#identify-result > li")].map((li) => li.textContent));
  assert.ok(items.some((t) => t.includes("intrinsic ZYX, printed (t1, t2, t3), degrees, angles of the rotation as given")), items.join("\n"));
  assert.match(await page.evaluate(() => location.hash), /&ida=30.0000\+20.0000\+10.0000/);
  await page.locator('details[data-panel="identify"]').screenshot({ path: join(outDir, "panel-identify.png") });
  await page.fill("#identify-angles", "1 2");
  assert.equal(await page.getAttribute("#identify-summary", "data-identify"), "error");
  assert.match(await page.textContent("#identify-summary"), /too few numbers/);
});

test("copy as: the buttons show each peer's snippet for the page's rotation", async () => {
  await open("#from=euler:xyz&deg=1&values=10,20,30");
  for (const [button, pattern] of [["SciPy", /Rotation\.from_euler\("xyz", \[10\.0, 20\.0, 30\.0\], degrees=True\)/],
    ["transforms3d", /axes="sxyz"/], ["ROS tf2", /setRPY/], ["CLI", /gimbal convert --from euler:xyz --deg 10\.0 20\.0 30\.0/],
    ["Eigen", /AngleAxisd/], ["gimbal C++", /Convention::parse\("xyz"\)/], ["gimbal Python", /gimbal\.euler_to_matrix/]]) {
    await page.click(`#copy-buttons button:text-is("${button}")`);
    assert.match(await page.textContent("#snippet"), pattern, button);
  }
  // gimbal Python's quaternions are x y z w unless scalar_first=True (as SciPy's).
  await open("#from=quat&values=0,1,0,0");
  await page.click('#copy-buttons button:text-is("gimbal Python")');
  assert.match(await page.textContent("#snippet"), /gimbal\.quaternion_to_matrix\(\[\[0\.0, 1\.0, 0\.0, 0\.0\]\], scalar_first=True\)/);
  await open("#from=quat:xyzw&values=0,1,0,0");
  await page.click('#copy-buttons button:text-is("gimbal Python")');
  assert.match(await page.textContent("#snippet"), /gimbal\.quaternion_to_matrix\(\[\[0\.0, 1\.0, 0\.0, 0\.0\]\]\)\[0\]/);
});

/// Two animation frames: the page has fitted its matrices (main.js, fitGrids) and drawn the view.
const settle = (target = page) => target.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));

/// The numbers of a text (white space, commas, newlines).
const numbersOf = (text) => text.trim().split(/[\s,]+/).map(Number);

test("formatting: the worked example reads 30 20 10, the lock 25 deg, rounding noise 0, never -0", async () => {
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  const worked = await pageOutputs();
  assert.equal(worked["euler:ZYX"].shown.join(" "), "30 20 10 -150 160 -170");
  assert.notDeepEqual(worked["euler:ZYX"].numbers.slice(0, 3), [30, 20, 10], "the full-precision values are the doubles the core computed");
  assert.equal(worked.matrix.shown.slice(0, 3).join(" "), "0.8137976813 -0.4409696105 0.3785223064");
  assert.equal(await page.inputValue("#digits"), "10");
  assert.equal(await page.isChecked("#full"), false);
  await open("#from=euler:ZYX&deg=1&values=40,90,15");
  const lock = await pageOutputs();
  assert.equal(lock["euler:ZYX"].shown.join(" "), "25 90 0");
  const note = await page.textContent("#euler-note");
  assert.match(note, /^Gimbal lock: a2 = 90 deg /);
  assert.match(note, /fixes only a1 - a3 \(first minus third angle\) = 25 deg\./);
  assert.match(await page.textContent("#p-lock-combination"), /^a1 - a3 = 25 deg$/);
  lock.matrix.numbers.forEach((v, i) => { if (Math.abs(v) < 1e-15) assert.equal(lock.matrix.shown[i], "0", `matrix[${i}] ${v}`); });
  assert.ok(lock.matrix.numbers.some((v) => v !== 0 && Math.abs(v) < 1e-15));
  for (const fragment of ["#from=euler:ZYX&deg=1&values=40,90,15", "#from=euler:xyz&deg=1&values=-0,-1e-20,180", "#from=matrix&values=1,0,0,0,-1,0,0,0,-1&to=euler:zxz"]) {
    await open(fragment);
    await page.evaluate(() => document.querySelectorAll("details").forEach((d) => { d.open = true; }));
    const body = await page.evaluate(() => document.body.innerText);
    assert.doesNotMatch(body, /(^|[\s(,=[])-0(\.0*)?(?![.\d])/m, `${fragment}: a -0 on the page`);
  }
});

test("full precision, copied values and copy-as keep the exact digits: the native CLI's numbers to 1e-15", async () => {
  const input = { from: "euler:ZYX", deg: true, plain: "30 20 10" };
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  const native = nativeOutputs(input);
  await page.check("#full");
  const full = await pageOutputs();
  assert.match(await page.evaluate(() => location.hash), /&full=1/);
  for (const [key, o] of Object.entries(full)) if (key !== "error") assert.deepEqual(o.shown.map(Number), o.numbers, `${key}: the text is the full precision`);
  assert.ok(full["euler:ZYX"].shown[0] !== "30", "at full precision 30 is the double the core computed");
  compare(full, native, "full precision text");
  const asText = (o) => ({ ...o, numbers: o.shown.map(Number) });
  compare(Object.fromEntries(Object.entries(full).map(([k, o]) => [k, k === "error" ? o : asText(o)])), native, "full precision, read from the text");
  await page.uncheck("#full");
  assert.doesNotMatch(await page.evaluate(() => location.hash), /full=/);
  // The Copy buttons copy full precision, rows on lines, whatever the display.
  const clipboard = () => page.evaluate(() => navigator.clipboard.readText());
  const wants = { matrix: native.matrix, quat: native.quat, "quat:xyzw": native["quat:xyzw"], axisangle: native.axisangle, rotvec: native.rotvec,
    euler: [...native.euler.angles, ...native.euler.alternate] };
  for (const [rep, want] of Object.entries(wants)) {
    await page.click(`button[data-copy="${rep}"]`);
    const copied = await clipboard();
    close(numbersOf(copied), want, `copied ${rep}`);
    if (rep === "matrix") assert.equal(copied.split("\n").length, 3, copied);
    assert.match(await page.textContent("#copied"), /^Copied .* at full precision\.$/);
  }
  // A selection copied with the keyboard gives its numbers at full precision too.
  await page.evaluate(() => {
    const range = document.createRange();
    range.selectNodeContents(document.querySelector('[data-output="matrix"]'));
    document.getSelection().removeAllRanges();
    document.getSelection().addRange(range);
  });
  await page.keyboard.press("Control+C");
  close(numbersOf(await clipboard()), native.matrix, "selected matrix copied");
  await page.evaluate(() => document.getSelection().removeAllRanges());
  // Copy as: the CLI snippet, run natively, gives the page's numbers (full precision) to 1e-15;
  // for a matrix input its second command prints the page's Euler convention.
  for (const fragment of ["#from=euler:ZYX&deg=1&values=30,20,10", `#from=matrix&deg=1&values=${SIX.replace(/\s+/g, ",")}`]) {
    await open(fragment);
    await page.click('#copy-buttons button:text-is("CLI")');
    const snippet = await page.textContent("#snippet");
    assert.equal(await clipboard(), snippet);
    const commands = snippet.trim().split("\n").filter((l) => l.startsWith("gimbal convert"));
    const runs = commands.map((c) => JSON.parse(cli([...c.split(" ").slice(2), "--format", "json"])));
    const all = runs[0];
    const q = all.quat_wxyz;
    const want = { matrix: all.matrix.flat(), quat: q, "quat:xyzw": [q[1], q[2], q[3], q[0]], axisangle: [...all.axis_angle.axis, all.axis_angle.angle],
      rotvec: all.rotvec, euler: runs[runs.length - 1].euler };
    compare(await pageOutputs(), want, `copy as CLI ${fragment}`);
    assert.equal(commands.length, fragment.includes("matrix") ? 2 : 1, snippet);
  }
});

test("the Euler output follows the input's convention, else the last one shown, else ZYX; the choice is kept in the URL", async () => {
  const shownEuler = () => page.getAttribute("#euler-output", "data-output");
  await open(`#from=matrix&values=${SIX.replace(/\s+/g, ",")}`);
  assert.equal(await shownEuler(), "euler:ZYX");
  assert.match(await page.textContent("#euler-source"), /ZYX, the tutorial's/);
  await open("#from=euler:zxz&deg=1&values=10,120,-35");
  assert.equal(await shownEuler(), "euler:zxz");
  await page.selectOption("#from", "matrix");
  await page.fill("#values", SIX);
  assert.equal((await pageOutputs()).error, "");
  assert.equal(await shownEuler(), "euler:zxz", "a matrix after zxz input keeps zxz");
  assert.match(await page.textContent("#euler-source"), /the last one shown/);
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /&euler=zxz/);
  const other = await context.newPage();
  await open(hash, other);
  assert.equal(await other.getAttribute("#euler-output", "data-output"), "euler:zxz");
  await other.close();
  // Options' "Emphasise / Euler output in" wins, and is kept as `to`.
  if (!(await page.evaluate(() => document.querySelector("details.options").open))) await page.click("details.options summary");
  await page.selectOption("#to", "euler:XYZ");
  assert.equal(await shownEuler(), "euler:XYZ");
  assert.match(await page.evaluate(() => location.hash), /&to=euler:XYZ/);
  await page.selectOption("#to", "");
  assert.equal(await shownEuler(), "euler:XYZ", "the last one shown");
});

/// What overflows: a box whose content is wider than it ([data-output], panels, sections,
/// cards, matrices, snippets, tables), an element outside the viewport horizontally, a page that
/// scrolls sideways.
function layoutProblems() {
  return page.evaluate(() => {
    const problems = [];
    const name = (el) => `${el.tagName.toLowerCase()}${el.id ? "#" + el.id : ""}${el.dataset.output ? `[data-output=${el.dataset.output}]` : ""}${el.dataset.panel ? `[data-panel=${el.dataset.panel}]` : ""}.${el.className}`;
    const vw = document.documentElement.clientWidth;
    if (document.documentElement.scrollWidth > vw) problems.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} > ${vw}`);
    for (const el of document.querySelectorAll("[data-output], details[data-panel], main > section, .card, .matrix, .euler-values, .numbers, pre, table, .check, header, footer")) {
      if (el.getClientRects().length === 0) continue; // not shown
      if (el.scrollWidth > el.clientWidth) problems.push(`${name(el)}: scrollWidth ${el.scrollWidth} > clientWidth ${el.clientWidth}`);
    }
    for (const el of document.body.querySelectorAll("*")) {
      const r = el.getBoundingClientRect();
      if (r.width === 0 && r.height === 0) continue;
      if (r.left < -0.5 || r.right > vw + 0.5) problems.push(`${name(el)}: outside the viewport, x ${r.left.toFixed(1)} to ${r.right.toFixed(1)} of ${vw}`);
    }
    return problems;
  });
}

/// For each matrix laid out in columns: the decimal points of a column line up.
function misalignedColumns() {
  return page.evaluate(() => {
    const bad = [];
    for (const m of document.querySelectorAll(".matrix:not(.stacked)")) {
      if (m.getClientRects().length === 0) continue;
      // Where each number's fraction starts (its decimal point or exponent; the end of an integer).
      const point = (n) => {
        const t = n.firstChild;
        const k = t.data.search(/[.e]/);
        const range = document.createRange();
        range.setStart(t, k < 0 ? 0 : k);
        range.setEnd(t, k < 0 ? t.data.length : k + 1);
        const r = range.getBoundingClientRect();
        return k < 0 ? r.right : r.left;
      };
      const rows = [...m.querySelectorAll(".mrow")].map((r) => [...r.querySelectorAll(".num")].map(point));
      for (let c = 0; c < 3; ++c) {
        const xs = rows.map((r) => r[c]);
        if (Math.max(...xs) - Math.min(...xs) > 0.5) bad.push(`${m.id || m.dataset.output || m.parentElement.textContent.slice(0, 20)} column ${c + 1}: ${xs.map((x) => x.toFixed(1))}`);
      }
    }
    return bad;
  });
}

test("layout at 360, 768, 1400 and 1920 px: nothing overflows its box or the viewport, matrices in aligned columns, columns stack input, results, view", async () => {
  const states = [
    ["worked", "#from=euler:ZYX&deg=1&values=30,20,10"],
    ["matrix", `#from=matrix&values=${SIX.replace(/\s+/g, ",")}`],
    ["matrix-full", `#from=matrix&values=${SIX.replace(/\s+/g, ",")}&full=1`],
    ["lock-full", "#from=euler:ZYX&deg=1&values=40,90,15&full=1&ida=40,90,15"],
    ["pose", "#from=euler:ZYX&deg=1&values=30,20,10&t=1,2,3&ff=enu:flu&tf=ned:frd"],
    ["pose-full", "#from=quat:xyzw&values=0.1,-0.2,0.3,0.927361849549570&t=1e6,-2e6,0.5&ff=unity&tf=enu:flu&full=1"],
  ];
  for (const width of WIDTHS) {
    await page.setViewportSize({ width, height: 1000 });
    for (const [state, fragment] of states) {
      await open(fragment);
      await page.evaluate(() => document.querySelectorAll("details").forEach((d) => { d.open = true; }));
      await page.evaluate(() => window.gimbalPage.update());
      await settle();
      const where = `${width} px, ${state}`;
      assert.deepEqual(await layoutProblems(), [], where);
      assert.deepEqual(await misalignedColumns(), [], where);
      if (!state.endsWith("full")) {
        // (The Euler angles may put their solution labels above the rows: still in columns.)
        assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll(".stacked")].map((e) => e.id || e.dataset.output)), [],
          `${where}: 10 digits keep every matrix in columns`);
      }
      await page.screenshot({ path: join(outDir, `layout-${width}-${state}.png`), fullPage: true });
    }
    const box = (sel) => page.locator(sel).boundingBox();
    const [input, outputs, view3d] = [await box("section.input"), await box("section.outputs"), await box("section.view")];
    if (width <= 768) {
      assert.ok(input.y + input.height <= outputs.y && outputs.y + outputs.height <= view3d.y, `${width} px: input, results, view stacked in that order`);
    } else if (width >= 1400) {
      assert.ok(Math.abs(input.y - outputs.y) < 1 && Math.abs(outputs.y - view3d.y) < 1 && input.x < outputs.x && outputs.x < view3d.x, `${width} px: three columns`);
    }
  }
  await page.setViewportSize({ width: 1500, height: 1000 });
});

/// axe-core's wcag2a and wcag2aa rules on the page as it is now; the violations, in words.
async function axeViolations() {
  if (!(await page.evaluate(() => typeof window.axe === "object"))) await page.evaluate(AXE);
  const result = await page.evaluate(() => window.axe.run(document, { runOnly: { type: "tag", values: ["wcag2a", "wcag2aa"] }, resultTypes: ["violations"] }));
  return result.violations.map((v) => `${v.id} (${v.impact}): ${v.help}: ${v.nodes.map((n) => n.target.join(" ")).slice(0, 5).join(", ")}`);
}

test("accessibility: axe-core finds no wcag2a/wcag2aa violation on the page and in each panel state; labels, keyboard order, visible focus, polite live regions, the 3D view in words", async () => {
  const audited = [];
  const audit = async (state) => {
    await settle();
    assert.deepEqual(await axeViolations(), [], state);
    audited.push(state);
  };
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  await audit("main page");
  await page.click("details.options summary");
  await audit("options open");
  for (const panel of ["elementary", "order", "inverse", "lock", "small", "identify"]) {
    await page.evaluate((p) => document.querySelectorAll("details[data-panel]").forEach((d) => { d.open = d.dataset.panel === p; }), panel);
    if (panel === "identify") await page.fill("#identify-angles", "30 20 10");
    await audit(`panel ${panel}`);
  }
  await page.evaluate(() => document.querySelectorAll("details[data-panel]").forEach((d) => { d.open = true; }));
  await audit("every panel open");
  await open("#from=euler:ZYX&deg=1&values=40,90,15&full=1");
  await audit("gimbal lock, full precision");
  await open(`#from=matrix&values=${SIX.replace(/\s+/g, ",")}`);
  await audit("matrix input: is it a rotation?");
  await page.fill("#values", "1 0 0 0 1 0 0 0 -1");
  assert.notEqual((await pageOutputs()).error, "");
  await audit("refused input (error message, invalid field)");
  await page.setViewportSize({ width: 360, height: 1000 });
  await open("#from=euler:ZYX&deg=1&values=40,90,15&full=1");
  await audit("360 px, full precision");
  await open("#from=euler:ZYX&deg=1&values=30,20,10&t=1,2,3&ff=enu:flu&tf=ned:frd");
  await audit("360 px, translation and frames");
  await page.fill("#translation", "1 2");
  await audit("360 px, refused translation");
  await page.setViewportSize({ width: 1500, height: 1000 });
  console.log(`# axe-core ${await page.evaluate(() => window.axe.version)}: no wcag2a/wcag2aa violation in ${audited.length} states (${audited.join("; ")})`);

  // Keyboard: Tab reaches the controls in reading order (input, results, view, panels), each
  // with a visible focus ring.
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  await page.reload();
  await page.waitForSelector("body[data-ready]", { timeout: 20000 });
  const order = [];
  for (let k = 0; k < 80; ++k) {
    await page.keyboard.press("Tab");
    const focused = await page.evaluate(() => {
      const el = document.activeElement;
      if (el === document.body) return null;
      const style = getComputedStyle(el);
      return { id: el.id || el.dataset.copy && `copy-${el.dataset.copy}` || el.dataset.snippet && `snippet-${el.dataset.snippet}` || el.tagName.toLowerCase() + ":" + el.textContent.trim().slice(0, 24),
        ring: style.outlineStyle !== "none" && parseFloat(style.outlineWidth) >= 2 };
    });
    if (!focused) break; // past the last control
    order.push(focused.id);
    assert.ok(focused.ring, `${focused.id}: no visible focus ring`);
  }
  const expected = ["from", "deg", "values", "digits", "full", "copy-matrix", "copy-euler", "snippet-cpp", "snippet-tf2", "canvas", "step", "play", "show-gimbal", "show-frames"];
  const at = expected.map((id) => order.indexOf(id));
  assert.ok(at.every((i) => i >= 0), `not reached by Tab: ${expected.filter((id, k) => at[k] < 0)} (order: ${order.join(", ")})`);
  assert.deepEqual([...at].sort((a, b) => a - b), at, `Tab order: ${order.join(", ")}`);
  assert.ok(order.some((id) => id.startsWith("summary:1. Elementary")), "the panels are reached");
  // Results are announced politely; the 3D view has its orientation in words.
  assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll("[data-output]")].filter((el) => el.closest('[aria-live="polite"]') === null).map((el) => el.dataset.output)), []);
  for (const id of ["error", "view-words", "step-text", "copied", "identify-summary"]) assert.equal(await page.getAttribute(`#${id}`, "aria-live"), "polite", id);
  assert.equal(await page.getAttribute("#canvas", "aria-describedby"), "view-words");
  assert.match(await page.textContent("#view-words"), /^3D view in words: the body is turned 35\.8 degrees about the axis mostly \+z, tilted toward \+y \(0\.124, 0\.616, 0\.778\)\. Its axis n \(body x\) points mostly \+x.* a1 = 30, a2 = 20, a3 = 10 degrees\.$/);
  await open("#from=euler:ZYX&deg=1&values=40,90,15");
  assert.match(await page.textContent("#view-words"), /gimbal lock, one degree of freedom lost\.$/);
});

test("golden screenshot of the 3D view (pixelmatch, tolerance)", async () => {
  await open("#from=euler:ZYX&deg=1&values=30,20,10");
  // The canvas's own pixels (560 x 440, whatever the layout), after the next frame is drawn.
  const dataUrl = await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() =>
    done(document.getElementById("canvas").toDataURL("image/png"))))));
  const shot = Buffer.from(dataUrl.slice(dataUrl.indexOf(",") + 1), "base64");
  writeFileSync(join(outDir, "view.png"), shot);
  const goldenPath = join(repo, "web/tests/golden/view.png");
  assert.ok(existsSync(goldenPath) || process.env.GIMBAL_WEB_UPDATE_GOLDEN === "1",
    `${goldenPath} is missing: GIMBAL_WEB_UPDATE_GOLDEN=1 writes it from this run (look at it first)`);
  if (process.env.GIMBAL_WEB_UPDATE_GOLDEN === "1") {
    mkdirSync(join(repo, "web/tests/golden"), { recursive: true });
    writeFileSync(goldenPath, shot);
    console.log(`# wrote the golden screenshot ${goldenPath}`);
  }
  const a = PNG.sync.read(shot), b = PNG.sync.read(readFileSync(goldenPath));
  assert.equal(`${a.width}x${a.height}`, `${b.width}x${b.height}`);
  const diff = new PNG({ width: a.width, height: a.height });
  const differing = pixelmatch(a.data, b.data, diff.data, a.width, a.height, { threshold: 0.15 });
  writeFileSync(join(outDir, "view-diff.png"), PNG.sync.write(diff));
  const share = differing / (a.width * a.height);
  console.log(`# golden screenshot: ${differing} of ${a.width * a.height} pixels differ (${(100 * share).toFixed(3)} %, at most 1 % allowed)`);
  assert.ok(share < 0.01);
  // No script error and no Content-Security-Policy violation in any case above.
  assert.deepEqual(pageErrors, []);
  assert.deepEqual(consoleErrors, []);
  loadTimes.sort((x, y) => x - y);
  console.log(`# page load to ready: median ${loadTimes[loadTimes.length >> 1]} ms, max ${loadTimes[loadTimes.length - 1]} ms over ${loadTimes.length} loads`);
});
