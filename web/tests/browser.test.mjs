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
import { serve, cli, outDir, repo, CHROMIUM_ARGS, CONVENTIONS } from "./support.mjs";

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
    viewport: { width: 1500, height: 1000 }, deviceScaleFactor: 1,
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

/// Every data-output's numbers, read from the page's text.
async function pageOutputs(target = page) {
  return target.evaluate(() => {
    const out = {};
    for (const el of document.querySelectorAll("[data-output]")) {
      out[el.getAttribute("data-output")] = { numbers: el.textContent.trim().split(/\s+/).map(Number), lock: el.getAttribute("data-lock") };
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

/// The CLI's answer for the same input: {matrix, quat, quat:xyzw, axisangle, rotvec, euler}.
function nativeOutputs({ from, deg = false, plain, to = "", split = "third" }) {
  const common = ["--format", "json", ...(deg ? ["--deg"] : []), ...(split === "first" ? ["--lock-split", "first"] : [])];
  const all = JSON.parse(cli(["--from", from, ...common, plain]));
  const euler = to.startsWith("euler:") ? JSON.parse(cli(["--from", from, "--to", to, ...common, plain])).euler : all.euler;
  const q = all.quat_wxyz;
  return {
    matrix: all.matrix.flat(), quat: q, "quat:xyzw": [q[1], q[2], q[3], q[0]],
    axisangle: [...all.axis_angle.axis, all.axis_angle.angle], rotvec: all.rotvec, euler,
  };
}

function close(got, want, where, scale = () => 1) {
  assert.equal(got.length, want.length, `${where}: ${got} vs ${want}`);
  got.forEach((g, i) => {
    const tol = 1e-12 * Math.max(Math.abs(g), Math.abs(want[i]), 1) * scale(i);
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
  for (const [i, c] of list.entries()) {
    await setInput(c, { type: i % 10 === 0 });
    compare(await pageOutputs(), nativeOutputs(c), `${c.from} ${JSON.stringify(c.values)}${c.to ? " to " + c.to : ""}`);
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
  await page.locator("section.input").screenshot({ path: join(outDir, "input-reflection.png") });
  await page.setChecked("#ortho", false);
  await page.fill("#tol", "1e-5");
  // 0.02 off (diag(1, 1, 1.01)): refused with the measured deviation 1.01^2 - 1 = 0.0201 and the
  // tolerance that accepts it; accepted as it is with that tolerance; replaced with the nearest rotation.
  await page.fill("#values", "1 0 0 0 1 0 0 0 1.01");
  assert.match((await pageOutputs()).error, /max \|M\^T M - I\| = 0\.0201, \|det M - 1\| = 0\.01 > tolerance 1e-05; "Rotation tolerance" 0\.021 accepts it as it is, "Use the nearest rotation" replaces it/);
  await page.locator("section.input").screenshot({ path: join(outDir, "input-refused.png") });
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
  await page.locator("section.input").screenshot({ path: join(outDir, "input-nearest.png") });
  await page.setChecked("#ortho", false);
  assert.doesNotMatch(await page.evaluate(() => location.hash), /tol=|ortho=/);
});

test("display precision: the outputs show the chosen digits and agree with the CLI to them", async () => {
  await setInput({ from: "euler:yxz", deg: true, values: "12.5 -33.25 101" });
  await page.selectOption("#digits", "6");
  const out = await pageOutputs();
  const native = nativeOutputs({ from: "euler:yxz", deg: true, plain: "12.5 -33.25 101" });
  for (const rep of ["matrix", "quat", "axisangle", "rotvec"]) {
    const cells = await page.evaluate((r) => [...document.querySelector(`[data-output="${r}"]`).querySelectorAll("span")].map((x) => x.textContent), rep);
    for (const c of cells) assert.ok(c.replace(/^-/, "").replace(/e.*$/, "").replace(".", "").replace(/^0+/, "").length <= 6, `${rep}: ${c}`);
    out[rep].numbers.forEach((v, i) => assert.ok(Math.abs(v - native[rep][i]) <= 5e-6 * Math.max(Math.abs(native[rep][i]), 1e-300) + 1e-300,
      `${rep}[${i}]: ${v} vs ${native[rep][i]} to 6 digits`));
  }
  assert.match(await page.evaluate(() => location.hash), /&digits=6/);
  await page.selectOption("#digits", "0");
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
