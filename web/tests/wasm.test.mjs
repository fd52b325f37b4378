// The WebAssembly module under Node's test runner, against the native CLI (the same C++ core
// compiled by g++ for x86-64 with glibc's libm) on a golden set: every convention, random
// angles (fixed seed), exactly at and near gimbal lock, +-180 degrees, the identity, 180-degree
// rotations, and matrix, quaternion, axis-angle and rotation-vector input.
//
// "Same" means within 4 ulp: |wasm - native| <= 4 ulp(max(|wasm|, |native|, 1)) (entries and
// angles are O(1), and a result near 0 carries an absolute error of that size), times
// 1 / lock_distance for the outer Euler angles, whose condition number that is
// (docs/conventions.md): the two libms may round sin or cos of the same input differently by
// one ulp. Round trips in the module are held to the native limit (1e-15 Frobenius).

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { execFileSync } from "node:child_process";
import { join } from "node:path";
import { instantiateGimbal } from "../src/gimbal_wasm.mjs";
import { cli, cliPath, webDir, CONVENTIONS } from "./support.mjs";

const gimbal = await instantiateGimbal(readFileSync(join(webDir, "gimbal.wasm")));
/// The module's request, compared with the CLI: for a non-Euler input without an Euler `to`, the
/// Euler output in rpy (= xyz), the CLI's choice (the page's own default, ZYX, is tested below).
const request = (f) => gimbal.request(String(f.from || "").startsWith("euler:") || String(f.to || "").startsWith("euler:") ? f : { euler: "xyz", ...f });
const EPS = 2 ** -52;

function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/// ulp of |x| (the spacing of doubles at x), at least that of 1.
function ulp(x) {
  const a = Math.max(Math.abs(x), 1);
  return 2 ** (Math.floor(Math.log2(a)) - 52);
}

let worst = { ulps: 0, where: "" };
function same(wasm, native, scale, where) {
  assert.equal(wasm.length, native.length, where);
  for (let i = 0; i < wasm.length; ++i) {
    const d = Math.abs(wasm[i] - native[i]);
    const unit = ulp(Math.max(Math.abs(wasm[i]), Math.abs(native[i]))) * (scale ? scale[i] : 1);
    const ulps = d / unit;
    if (ulps > worst.ulps) worst = { ulps, where: `${where}[${i}]: wasm ${wasm[i]} native ${native[i]}` };
    assert.ok(ulps <= 4, `${where}[${i}]: wasm ${wasm[i]} vs native ${native[i]} (${ulps.toFixed(1)} ulp)`);
  }
}

function frobenius(a, b) {
  return Math.sqrt(a.reduce((s, v, i) => s + (v - b[i]) ** 2, 0));
}

const byRep = (answer) => Object.fromEntries(answer.outputs.map((o) => [o.rep.startsWith("euler:") ? "euler" : o.rep, o]));

/// The golden angle triples of one convention, radians.
function goldenAngles(conv, random) {
  const proper = conv[0].toLowerCase() === conv[2].toLowerCase();
  const poles = proper ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
  const rows = [[0, 0, 0], [Math.PI, 0, 0], [0, 0, Math.PI], [-Math.PI, 0.3, Math.PI], [Math.PI, proper ? 1 : 0.5, -Math.PI]];
  for (const pole of poles) {
    rows.push([0.7, pole, -0.4], [-2.5, pole, 3], [0.7, pole, 0]);
    for (const k of [1, 4, 7, 10, 13]) {
      const off = 10 ** -k * (pole > 0 || (proper && pole === 0) ? -1 : 1);
      rows.push([0.7, pole + (proper && pole === 0 ? -off : off), -0.4]);
    }
  }
  for (let i = 0; i < 40; ++i) {
    const middle = proper ? random() * Math.PI : (random() - 0.5) * Math.PI;
    rows.push([(2 * random() - 1) * Math.PI, middle, (2 * random() - 1) * Math.PI]);
  }
  return rows;
}

function compareAnswer(a, row, where) {
  const out = byRep(a);
  same(out.matrix.values, row.matrix.flat(), null, `${where} matrix`);
  same(out.quat.values, row.quat_wxyz, null, `${where} quat`);
  same(out.axisangle.values, [...row.axis_angle.axis, row.axis_angle.angle], null, `${where} axisangle`);
  same(out.rotvec.values, row.rotvec, null, `${where} rotvec`);
  compareEuler(out.euler, row.euler, where);
}

function compareEuler(e, native, where) {
  assert.equal(e.gimbal_lock, native.gimbal_lock, `${where} lock flag`);
  const k = 1 / Math.max(Math.min(e.lock_distance, native.lock_distance), EPS);
  const scale = [k, 1, k];
  same(e.values, native.angles, scale, `${where} euler`);
  same(e.alternate, native.alternate, scale, `${where} euler alternate`);
  if (native.gimbal_lock) assert.equal(e.lock, native.determined === "first+third" ? "sum" : "difference", `${where} determined`);
}

test("Euler input, all 24 conventions: every output equals the native CLI's within 4 ulp", () => {
  const random = mulberry32(15);
  let cases = 0;
  for (const conv of CONVENTIONS) {
    const rows = goldenAngles(conv, random);
    const native = cli(["--from", `euler:${conv}`, "--format", "json"], rows.map((r) => r.join(" ")).join("\n") + "\n")
      .trim().split("\n").map((l) => JSON.parse(l));
    assert.equal(native.length, rows.length);
    rows.forEach((r, i) => {
      const a = request({ from: `euler:${conv}`, values: r.join(" ") });
      assert.ok(a.ok, JSON.stringify(a.error));
      compareAnswer(a, native[i], `euler:${conv} ${r.join(",")}`);
      cases++;
    });
  }
  console.log(`# ${cases} Euler inputs; worst difference ${worst.ulps.toFixed(2)} ulp (scaled) at ${worst.where}`);
});

test("matrix input to every convention (the CLI's matrices, 17 digits): same angles within 4 ulp", () => {
  const random = mulberry32(16);
  let cases = 0;
  for (const conv of CONVENTIONS) {
    const rows = goldenAngles(conv, random);
    const matrices = cli(["--from", `euler:${conv}`, "--to", "matrix", "--format", "csv"], rows.map((r) => r.join(" ")).join("\n") + "\n")
      .trim().split("\n");
    const native = cli(["--from", "matrix", "--to", `euler:${conv}`, "--format", "json"], matrices.join("\n") + "\n")
      .trim().split("\n").map((l) => JSON.parse(l));
    matrices.forEach((m, i) => {
      const a = request({ from: "matrix", to: `euler:${conv}`, values: m });
      assert.ok(a.ok, `${m}: ${JSON.stringify(a.error)}`);
      compareEuler(byRep(a).euler, native[i].euler, `matrix ${m} -> ${conv}`);
      cases++;
    });
  }
  console.log(`# ${cases} matrix inputs; worst so far ${worst.ulps.toFixed(2)} ulp`);
});

test("quaternion, axis-angle and rotation-vector input, with 180-degree rotations: same as the CLI", () => {
  const random = mulberry32(17);
  const inputs = {
    quat: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0.6, 0.8, 0], [-0.5, 0.5, 0.5, 0.5], [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
    "quat:xyzw": [[0, 0, 0, 1], [1, 0, 0, 0], [0.5, -0.5, 0.5, -0.5]],
    axisangle: [[1, 0, 0, Math.PI], [0, 0, 2, 0], [1, 1, 1, Math.PI], [0.3, -0.2, 0.9, 2.5], [0, 1, 0, -Math.PI]],
    rotvec: [[0, 0, 0], [Math.PI, 0, 0], [0, 0, -Math.PI], [1e-9, 2e-9, -1e-9], [1, 2, 3]],
  };
  for (let i = 0; i < 30; ++i) {
    const q = [random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5];
    const n = Math.hypot(...q);
    inputs.quat.push(q.map((x) => x / n));
    inputs.rotvec.push([4 * random() - 2, 4 * random() - 2, 4 * random() - 2]);
  }
  for (const [rep, rows] of Object.entries(inputs)) {
    const native = cli(["--from", rep, "--format", "json"], rows.map((r) => r.join(" ")).join("\n") + "\n")
      .trim().split("\n").map((l) => JSON.parse(l));
    rows.forEach((r, i) => {
      const a = request({ from: rep, values: r.join(" ") });
      assert.ok(a.ok, JSON.stringify(a.error));
      compareAnswer(a, native[i], `${rep} ${r.join(",")}`);
    });
  }
  for (const deg of ["0", "1"]) {
    const v = "10 -20 95";
    const native = JSON.parse(cli(["--from", "euler:zxy", "--format", "json", ...(deg === "1" ? ["--deg"] : []), ...v.split(" ")]));
    compareAnswer(request({ from: "euler:zxy", deg, values: v }), native, `degrees=${deg}`);
  }
  console.log(`# worst difference over the golden set: ${worst.ulps.toFixed(2)} ulp (scaled) at ${worst.where}`);
});

test("round trips in the module: matrix -> both Euler solutions -> matrix within 1e-15 (Frobenius)", () => {
  const random = mulberry32(18);
  let max = 0;
  for (const conv of CONVENTIONS) {
    for (const r of goldenAngles(conv, random)) {
      const R = byRep(request({ from: `euler:${conv}`, values: r.join(" ") })).matrix.values;
      const e = byRep(request({ from: "matrix", to: `euler:${conv}`, values: R.join(" ") })).euler;
      for (const angles of [e.values, e.alternate]) {
        const back = byRep(request({ from: `euler:${conv}`, values: angles.join(" ") })).matrix.values;
        const d = frobenius(back, R);
        max = Math.max(max, d);
        assert.ok(d <= 1e-15, `${conv} ${r}: round trip ${d}`);
      }
    }
  }
  console.log(`# worst round trip ${max.toExponential(2)} (limit 1e-15)`);
});

test("bad input is an error with what and where, and the CLI rejects the same rows", () => {
  const cases = [
    ["matrix", "1 0 0 0 1 0 0 0", /too few numbers, found 8/],
    ["matrix", "1 0 0 0 1 0 0 0 -1", /det = -1 <= 0 \(a reflection/],
    ["matrix", "1 0 0 0 1 0 0 0 1.01", /max \|M\^T M - I\| = 0\.0201, \|det M - 1\| = 0\.01 > tolerance 1e-05/],
    ["quat", "1 0 0 0.1", /not a unit quaternion: \| \|q\| - 1 \| = 0\.00499 > tolerance 1e-05 \(norm 1\.004987562112089\)/],
    ["quat", "0 0 0 0", /zero quaternion/],
    ["axisangle", "0 0 0 1", /zero vector/],
    ["euler:ZYX", "1 nan 2", /value 2 \("nan"\), column 3: NaN is not allowed/],
    ["euler:ZYX", "1 2 1e999", /number too large/],
    ["euler:ZYX", "1,,2,3", /empty field/],
    ["euler:ZYX", "1 2 3 4", /too many numbers/],
  ];
  for (const [rep, values, message] of cases) {
    const a = request({ from: rep, values });
    assert.equal(a.ok, false, `${rep} ${values}`);
    assert.match(a.error.message, message);
    assert.throws(() => cli(["--from", rep, "--format", "json", values], ""),
      undefined, `the CLI also rejects ${rep} ${values}`);
  }
  assert.match(request({ from: "euler:ZZY", values: "1 2 3" }).error.message, /unknown Euler convention "ZZY"/);
});

/// The CLI's message for VALUES on the command line (stderr without "gimbal: "), or null when it accepts them.
function cliMessage(args) {
  try {
    cli(["--format", "json", ...args]);
    return null;
  } catch (e) {
    return e.stderr.trim().replace(/^gimbal: /, "");
  }
}
/// The CLI's remedies are options, the page's are its controls.
const pageWords = (m) => m.replaceAll("--tol", '"Rotation tolerance"').replaceAll("--orthonormalize", '"Use the nearest rotation"');

test("input tolerance policy: the module's default is the CLI's, and it accepts and refuses what the CLI does, in the CLI's words", () => {
  // The default tolerance is kInputTolerance = 1e-5: the CLI's message for a 0.02-off matrix names it.
  const tolerance = request({ op: "defaults" }).tolerance;
  assert.equal(tolerance, 1e-5);
  assert.match(cliMessage(["--from", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "1.01"]), /> tolerance 1e-05;/);
  // A rotation printed with 6 decimals (the CLI's own 17-digit matrix rounded): accepted by both,
  // used as it is, with the same outputs; refused by both at the old 1e-9.
  const random = mulberry32(20);
  let worstDefect = 0, strictRefused = 0;
  for (let i = 0; i < 20; ++i) {
    const angles = [random() * 360 - 180, random() * 170 - 85, random() * 360 - 180];
    const m = cli(["--from", "euler:ZYX", "--to", "matrix", "--format", "csv", "--deg", ...angles.map(String)]).trim().split(",").map((x) => Number(x).toFixed(6));
    const a = request({ from: "matrix", values: m.join(" ") });
    assert.ok(a.ok && a.check.rotation && !a.replaced, `${m}: ${JSON.stringify(a.error)}`);
    worstDefect = Math.max(worstDefect, a.check.orthogonality_error, Math.abs(a.check.determinant - 1));
    compareAnswer(a, JSON.parse(cli(["--from", "matrix", "--format", "json", ...m])), `6 decimals ${m}`);
    const strict = request({ from: "matrix", values: m.join(" "), tol: "1e-9" });
    if (a.check.orthogonality_error > 1e-9) {
      assert.equal(strict.ok, false);
      assert.equal(strict.error.message, pageWords(cliMessage(["--from", "matrix", "--tol", "1e-9", ...m])));
      strictRefused++;
    }
  }
  assert.ok(strictRefused >= 15, `only ${strictRefused} of 20 six-decimal matrices are beyond 1e-9`);
  console.log(`# 20 matrices printed with 6 decimals accepted; worst max(|M^T M - I|, |det M - 1|) ${worstDefect.toExponential(2)} (tolerance 1e-5)`);
  const cases = [
    // [values, options]: the module and the CLI give the same verdict and the same message.
    ["1 0 0 0 1 0 0 0 -1", {}], ["1 0 0 0 1 0 0 0 -1", { ortho: "1" }], ["1 0 0 0 1 0 0 0 -1", { tol: "3", ortho: "1" }],
    ["-1 0 0 0 -1 0 0 0 -1", { ortho: "1" }], ["2 0 0 0 2 0 0 0 0", { tol: "10" }],
    ["1 0 0 0 1 0 0 0 1.01", {}], ["1 0 0 0 1 0 0 0 1.01", { tol: "0.02" }], ["1 0 0 0 1 0 0 0 1.01", { tol: "0.021" }],
    ["1 0 0 0 1 0 0 0 1.01", { ortho: "1" }], ["0 -1 0 1 0 0 0 0 1.000001", {}],
  ];
  for (const [values, options] of cases) {
    const args = [...(options.tol ? ["--tol", options.tol] : []), ...(options.ortho ? ["--orthonormalize"] : [])];
    const a = request({ from: "matrix", values, ...options });
    const native = cliMessage(["--from", "matrix", ...args, ...values.split(" ")]);
    const where = `${values} ${JSON.stringify(options)}`;
    assert.equal(a.ok, native === null, `${where}: module ${JSON.stringify(a.error)}, CLI ${native}`);
    if (!a.ok) assert.equal(a.error.message, pageWords(native), where);
    else compareAnswer(a, JSON.parse(cli(["--from", "matrix", "--format", "json", ...args, ...values.split(" ")])), where);
  }
  // A reflection is refused with and without the nearest rotation, at any tolerance, and says so.
  for (const ortho of ["0", "1"]) {
    const a = request({ from: "matrix", values: "1 0 0 0 1 0 0 0 -1", ortho, tol: "100" });
    assert.match(a.error.message, /neither "Rotation tolerance" nor "Use the nearest rotation" accepts a matrix with det <= 0/);
    assert.equal(a.check.rotation, false);
    assert.deepEqual(a.check.nearest.values, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  }
  // 0.02 off: refused with the measured deviation (1.01^2 - 1 = 0.0201) and the tolerance that accepts it.
  const off = request({ from: "matrix", values: "1 0 0 0 1 0 0 0 1.01" });
  assert.ok(Math.abs(off.check.orthogonality_error - (1.01 ** 2 - 1)) < 1e-15);
  assert.match(off.error.message, /"Rotation tolerance" 0\.021 accepts it as it is/);
  assert.deepEqual(byRep(request({ from: "matrix", values: "1 0 0 0 1 0 0 0 1.01", tol: "0.021" })).matrix.values, [1, 0, 0, 0, 1, 0, 0, 0, 1.01]);
  // Quaternions: the same policy on | |q| - 1 |.
  for (const [values, options] of [["1 0 0 0.1", {}], ["1 0 0 0.1", { tol: "0.005" }], ["1 0 0 0.1", { ortho: "1" }], ["0.5 0.5 0.5 0.500001", {}]]) {
    const args = [...(options.tol ? ["--tol", options.tol] : []), ...(options.ortho ? ["--orthonormalize"] : [])];
    const a = request({ from: "quat", values, ...options });
    const native = cliMessage(["--from", "quat", ...args, ...values.split(" ")]);
    assert.equal(a.ok, native === null, `quat ${values} ${JSON.stringify(options)}`);
    if (!a.ok) assert.equal(a.error.message, pageWords(native));
    else compareAnswer(a, JSON.parse(cli(["--from", "quat", "--format", "json", ...args, ...values.split(" ")])), `quat ${values}`);
  }
});

test("paste formats: plain, commas, NumPy repr, MATLAB, JSON all read the same nine numbers", () => {
  const R = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  const texts = [
    "0 -1 0 1 0 0 0 0 1",
    "0, -1, 0\n1, 0, 0\n0, 0, 1\n",
    "array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])",
    "np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])",
    "[0 -1 0; 1 0 0; 0 0 1]",
    "[[0,-1,0],[1,0,0],[0,0,1]]",
    "  [ [0, -1, 0],\r\n [1, 0, 0], [0, 0, 1] ]  ",
  ];
  for (const t of texts) {
    const a = request({ from: "matrix", values: t });
    assert.ok(a.ok, `${JSON.stringify(t)}: ${JSON.stringify(a.error)}`);
    assert.deepEqual(a.input, R, JSON.stringify(t));
  }
  for (const [t, message] of [["[[0,-1,0],[1,0,0],[0,0,1]", /'\[' is never closed/], ["0 -1 0] 1 0 0 0 0 1", /']' without/],
    ["[0 -1 0; 1 0 0;\n 0 0 x]", /value 9 \("x"\), line 2, column 6: not a number/], ["0x1p0 0 0 0 1 0 0 0 1", /not a number/]]) {
    assert.match(request({ from: "matrix", values: t }).error.message, message, t);
  }
});

test("which convention is this: the module's identify answers as the CLI's gimbal identify, and finds the convention that printed the angles", () => {
  const random = mulberry32(19);
  const descriptions = (groups) => groups.map((g) => [g.text, ...g.members].sort().join(" | ")).sort();
  let checked = 0;
  for (const conv of ["ZYX", "xyz", "ZXZ", "yzx", "XZX", "zyz"]) {
    const angles = [random() * 300 - 150, conv[0].toLowerCase() === conv[2].toLowerCase() ? random() * 150 + 15 : random() * 150 - 75, random() * 300 - 150];
    // Another program prints the matrix with 6 decimals and the angles with 3, in degrees.
    const m = cli(["--from", `euler:${conv}`, "--to", "matrix", "--format", "csv", "--deg", angles.join(" ")]).trim().split(",").map((x) => Number(x).toFixed(6));
    const printed = angles.map((a) => a.toFixed(3));
    const a = request({ from: "matrix", values: m.join(" "), op: "identify", ida: printed.join(", ") });
    assert.ok(a.identify && a.identify.ok, JSON.stringify(a));
    const native = JSON.parse(execFileSync(cliPath, ["identify", "--rotation", "matrix", ...m, "--angles", ...printed, "--format", "json"], { encoding: "utf8" }));
    assert.deepEqual(descriptions(a.identify.groups), native.groups.map((g) => g.members.map((x) => x.description).sort().join(" | ")).sort(), conv);
    const frame = conv === conv.toUpperCase() ? "intrinsic" : "extrinsic";
    const want = `${frame} ${conv}, printed (t1, t2, t3), degrees, angles of the rotation as given`;
    assert.ok(a.identify.groups.some((g) => g.text === want || g.members.includes(want)), `${conv}: ${want} not in ${JSON.stringify(descriptions(a.identify.groups))}`);
    checked++;
  }
  // A quaternion in the page's scalar-last REP, and angles that fit nothing.
  const q = request({ from: "quat:xyzw", values: "0.0381 0.1893 0.2393 0.9515", op: "identify", ida: "0.1745 0.3491 0.5236" }).identify;
  assert.ok(q.ok && q.groups.length > 0 && q.groups.every((g) => g.text.includes("quaternion x y z w")), JSON.stringify(q).slice(0, 400));
  const none = request({ from: "euler:ZYX", deg: "1", values: "30 20 10", op: "identify", ida: "1.5, 2.5, -0.5" }).identify;
  assert.ok(none.ok && none.groups.length === 0 && none.nearest.length > 0);
  assert.match(request({ from: "euler:ZYX", values: "1 2 3", op: "identify", ida: "1 2" }).identify.message, /too few numbers/);
  assert.equal(checked, 6);
});

test("display precision: 10 significant digits by default, rounding noise reads 0 (never -0), integers as integers, full precision on request", () => {
  const decimals = (t) => (t.includes(".") ? t.length - t.indexOf(".") - 1 : 0);
  // The tutorial's worked example: 30 20 10, not 29.999999999999993 20 9.999999999999998.
  const worked = gimbal.request({ from: "euler:ZYX", deg: "1", values: "30 20 10" });
  const e = byRep(worked).euler;
  assert.deepEqual(e.cells, ["30", "20", "10"]);
  assert.deepEqual(e.alt_cells, ["-150", "160", "-170"]);
  assert.notDeepEqual(e.cells_full, e.cells, "the full-precision text keeps the double the core computed");
  e.cells_full.forEach((t, i) => assert.equal(Number(t), e.values[i]));
  // Every entry of a group rounded at the 10th significant digit of its largest value.
  for (const out of worked.outputs) {
    const groups = out.rep === "axisangle" ? [[0, 3], [3, 4]] : [[0, out.values.length]];
    for (const [from, to] of groups) {
      const part = out.values.slice(from, to);
      const lead = Math.floor(Math.log10(Math.max(0.1, ...part.map(Math.abs))));
      for (let i = from; i < to; ++i) {
        assert.ok(Math.abs(Number(out.cells[i]) - out.values[i]) <= 0.5 * 10 ** (lead - 9) * (1 + 1e-9), `${out.rep}[${i}] ${out.cells[i]} vs ${out.values[i]}`);
        assert.ok(decimals(out.cells[i]) <= 9 - lead, `${out.rep}[${i}] ${out.cells[i]}: more digits than asked`);
        assert.equal(Number(out.cells_full[i]), out.values[i], `${out.rep}[${i}] full precision`);
      }
    }
  }
  assert.deepEqual(byRep(worked).matrix.cells.slice(0, 3), ["0.8137976813", "-0.4409696105", "0.3785223064"]);
  // At gimbal lock: 25 deg in the outputs, the note and the lock panel; the matrix's tiny entries read 0.
  const lock = gimbal.request({ from: "euler:ZYX", deg: "1", values: "40 90 15" });
  const le = byRep(lock).euler;
  assert.deepEqual(le.cells, ["25", "90", "0"]);
  assert.match(le.note, /^Gimbal lock: a2 = 90 deg .* a1 - a3 \(first minus third angle\) = 25 deg\. .* a1 - a3 = 25 deg gives this matrix\.$/);
  assert.equal(lock.panels.lock.determined_angle, "25");
  const m = byRep(lock).matrix;
  assert.ok(m.values.some((v) => v !== 0 && Math.abs(v) < 1e-15), "the lock matrix has rounding noise");
  m.values.forEach((v, i) => { if (Math.abs(v) < 1e-15) assert.equal(m.cells[i], "0", `matrix[${i}] = ${v}`); });
  // Never -0, in any output or panel text, over many rotations.
  const random = mulberry32(21);
  for (let k = 0; k < 200; ++k) {
    const conv = CONVENTIONS[k % 24];
    const special = [[0, 0, 0], [-0, -1e-20, 180], [90, -90, -1e-17], [-180, 1e-12, -0.0]][k % 4];
    const angles = k < 24 ? special : [random() * 360 - 180, random() * 180 - 90, random() * 360 - 180];
    const text = JSON.stringify(gimbal.request({ from: `euler:${conv}`, deg: "1", values: angles.join(" ") }));
    assert.doesNotMatch(text, /"-0(\.0*)?"|[ (=]-0(\.0*)?[ ,);]/, `${conv} ${angles}`);
  }
  // Fewer digits, more digits, full precision (also the older digits=0).
  assert.deepEqual(byRep(gimbal.request({ from: "euler:ZYX", deg: "1", values: "30 20 10", digits: "3" })).matrix.cells.slice(0, 3), ["0.814", "-0.441", "0.379"]);
  for (const f of [{ full: "1" }, { digits: "0" }]) {
    const a = byRep(gimbal.request({ from: "euler:ZYX", deg: "1", values: "30 20 10", ...f }));
    assert.deepEqual(a.euler.cells, a.euler.cells_full);
    assert.deepEqual(a.matrix.cells, a.matrix.cells_full);
  }
  // Measures (distances, errors) with 3 significant digits.
  assert.match(worked.panels.inverse.solutions[0].round_trip_text, /^\d\.\d\de-\d\d$|^0$/);
});

test("the Euler output's convention: the input's, else the page's last one (`euler`), else ZYX; an Euler `to` wins", () => {
  const shown = (f) => byRep(gimbal.request(f)).euler.rep;
  assert.equal(shown({ from: "matrix", values: "1 0 0 0 1 0 0 0 1" }), "euler:ZYX");
  assert.equal(shown({ from: "quat", values: "1 0 0 0" }), "euler:ZYX");
  assert.equal(shown({ from: "quat", values: "1 0 0 0", euler: "zxz" }), "euler:zxz");
  assert.equal(shown({ from: "quat", values: "1 0 0 0", euler: "nonsense" }), "euler:ZYX");
  assert.equal(shown({ from: "euler:yxy", values: "1 2 3", euler: "zxz" }), "euler:yxy");
  assert.equal(shown({ from: "euler:rpy", values: "1 2 3" }), "euler:xyz");
  assert.equal(shown({ from: "matrix", values: "1 0 0 0 1 0 0 0 1", to: "euler:XYZ", euler: "zxz" }), "euler:XYZ");
  // The CLI snippet of such an input adds the command that prints the page's Euler angles (the
  // CLI's own default there is rpy); run natively, it gives the module's angles.
  const values = "0.813798 -0.440970 0.378522 0.469846 0.882564 0.018028 -0.342020 0.163176 0.925417";
  const a = gimbal.request({ from: "matrix", values, deg: "1" });
  const lines = a.snippets.cli.trim().split("\n");
  assert.equal(lines.length, 3, a.snippets.cli);
  assert.match(lines[2], /^gimbal convert --from matrix --to euler:ZYX --deg /);
  const native = JSON.parse(cli([...lines[2].split(" ").slice(2), "--format", "json"]));
  compareEuler(byRep(a).euler, native.euler, "CLI snippet");
  assert.equal(gimbal.request({ from: "euler:ZYX", values: "1 2 3" }).snippets.cli.trim().split("\n").length, 1);
});

test("poses and frames: the module's pose outputs and changed rotations equal gimbal convert's (--from pose:xyz+REP, --from-frame/--to-frame) within 4 ulp of each output's size", () => {
  const random = mulberry32(27);
  const rows = [[0, 0, 0, 0, 0, 0], [1, 2, 3, 0, 0, 0], [0, 0, 0, 180, 0, 0], [1e6, -2e6, 0.5, 1e-7, 2e-7, -1e-7], [-0.25, 0, 4, 40, 90, 15]];
  for (let i = 0; i < 10; ++i) rows.push([10 * random() - 5, 10 * random() - 5, 10 * random() - 5, 360 * random() - 180, 180 * random() - 90, 360 * random() - 180]);
  const pairs = [[], ["enu:flu", "ned:frd"], ["unity", "ros"], ["rdf", "rub"], ["ned:frd", "enu:flu"], ["blender", "gltf"]];
  const input = rows.map((r) => r.join(" ")).join("\n");
  const near = (wasm, native, where) => {
    assert.equal(wasm.length, native.length, where);
    const unit = ulp(Math.max(...native.map(Math.abs), 1));
    wasm.forEach((v, i) => assert.ok(Math.abs(v - native[i]) <= 4 * unit, `${where}[${i}]: wasm ${v} vs native ${native[i]}`));
  };
  for (const pair of pairs) {
    const frames = pair.length ? ["--from-frame", pair[0], "--to-frame", pair[1]] : [];
    const native = {};
    for (const to of ["matrix4", "pose:xyz+quat", "dualquat", "twist"]) {
      native[to] = cli(["--from", "pose:xyz+euler:ZYX", "--deg", "--to", to, "--format", "csv", ...frames], input).trim().split("\n").map((l) => l.split(",").map(Number));
    }
    const rotations = cli(["--from", "euler:ZYX", "--deg", "--format", "json", ...frames], rows.map((r) => r.slice(3).join(" ")).join("\n")).trim().split("\n").map((l) => JSON.parse(l));
    rows.forEach((r, k) => {
      const where = `${r} ${pair.join("->")}`;
      const a = gimbal.request({ from: "euler:ZYX", deg: "1", values: r.slice(3).join(" "), t: r.slice(0, 3).join(", "), ff: pair[0] || "", tf: pair[1] || "" });
      assert.ok(a.ok, `${where}: ${a.error && a.error.message}`);
      for (const o of a.pose_outputs) {
        near(o.values, native[o.rep][k], `${where} ${o.rep}`);
        o.cells_full.forEach((t, i) => assert.ok(Number(t) === o.values[i], `${where} ${o.rep} full text ${t}`));
      }
      // (In degrees a vector's small component carries the error of its largest: each output's size.)
      const out = byRep(a), row = rotations[k];
      near(out.matrix.values, row.matrix.flat(), `${where} matrix`);
      near(out.quat.values, row.quat_wxyz, `${where} quat`);
      near(out.axisangle.values, [...row.axis_angle.axis, row.axis_angle.angle], `${where} axisangle`);
      near(out.rotvec.values, row.rotvec, `${where} rotvec`);
      compareEuler(out.euler, row.euler, where);
      assert.equal(a.frames, pair.length ? a.frames : "", where);
    });
  }
  // The translation: a translation-only pose is [I p], twist (0, 0, 0, p), dual part (0, p / 2).
  const t = gimbal.request({ from: "rotvec", values: "0 0 0", t: "[1, -2, 3]" });
  assert.deepEqual(t.pose_outputs.map((o) => o.values), [[1, 0, 0, 1, 0, 1, 0, -2, 0, 0, 1, 3, 0, 0, 0, 1], [1, -2, 3, 1, 0, 0, 0],
    [1, 0, 0, 0, 0, 0.5, -1, 1.5], [0, 0, 0, 1, -2, 3]]);
  assert.deepEqual(t.scene.p, [1, -2, 3]);
  const k = 1.2 / Math.hypot(1, 2, 3);
  t.scene.p_shown.forEach((v, i) => assert.ok(Math.abs(v - k * [1, -2, 3][i]) < 1e-15));
  // Display: each group rounded on its own (the translation column of 1e6 does not zero the rotation block).
  const big = gimbal.request({ from: "euler:ZYX", deg: "1", values: "30 20 10", t: "1e6 0 0" });
  assert.deepEqual(big.pose_outputs[0].cells.slice(0, 4), ["0.8137976813", "-0.4409696105", "0.3785223064", "1000000"]);
  // Bad input: the translation's and the frames' errors name their field.
  const bad = [[{ t: "1 2" }, "t", /^translation: .*too few numbers, found 2/], [{ t: "1 2 x" }, "t", /^translation: value 3/], [{ ff: "enu:flu" }, "tf", /needs "Input frames"|needs "Output frames"/],
    [{ ff: "enu:unity", tf: "ned:frd" }, "ff", /mix handedness/], [{ ff: "enu:flu", tf: "ned:unity" }, "tf", /mix handedness/], [{ ff: "abc", tf: "ned:frd" }, "ff", /^input frames: /]];
  for (const [fields, field, message] of bad) {
    const a = gimbal.request({ from: "euler:ZYX", deg: "1", values: "30 20 10", ...fields });
    assert.equal(a.ok, false, JSON.stringify(fields));
    assert.equal(a.error.field, field, JSON.stringify(fields));
    assert.match(a.error.message, message);
  }
  // The CLI refuses the same frame pairs (exit 2, a usage error).
  assert.throws(() => cli(["--from", "euler:ZYX", "--deg", "--from-frame", "enu:unity", "--to-frame", "ned:frd", "30", "20", "10"]), (e) => e.status === 2);
});
