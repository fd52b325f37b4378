// Prints, as one JSON array, the "copy as" snippets the WebAssembly module writes for a set of
// inputs (every convention, both units, every REP, gimbal lock), with the matrix the page shows
// for each: python/tests/test_web_snippets.py runs the SciPy, transforms3d and gimbal Python ones.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { instantiateGimbal } from "../src/gimbal_wasm.mjs";
import { webDir, CONVENTIONS } from "./support.mjs";

const gimbal = await instantiateGimbal(readFileSync(join(webDir, "gimbal.wasm")));
const inputs = [];
for (const conv of [...CONVENTIONS, "rpy", "ypr", "rzxz", "sxyz"]) {
  inputs.push({ from: `euler:${conv}`, deg: "1", values: "30, -20, 100" }, { from: `euler:${conv}`, deg: "0", values: "-2.5 1.25 0.125" });
}
inputs.push(
  { from: "euler:ZYX", deg: "1", values: "40 90 15" },
  { from: "euler:zxz", deg: "1", values: "40 180 15" },
  { from: "matrix", deg: "0", values: "[[0, -1, 0], [1, 0, 0], [0, 0, 1]]" },
  { from: "matrix", deg: "0", values: "1 0 0 0 -1 0 0 0 -1" },
  { from: "quat", deg: "0", values: "0.9515485246437885 0.03813457647485015 0.18930785741199999 0.2392983377447303" },
  { from: "quat:xyzw", deg: "0", values: "0 0 1 0" },
  { from: "axisangle", deg: "1", values: "1 2 3 120" },
  { from: "axisangle", deg: "0", values: "0 0 -2 3.141592653589793" },
  { from: "rotvec", deg: "1", values: "10 -20 30" },
  { from: "rotvec", deg: "0", values: "0.1 0.2 -0.3" },
  // Quaternions accepted only with the page's tolerance or "Use the nearest rotation" (the
  // gimbal Python and CLI snippets carry them).
  { from: "quat", deg: "0", values: "1 0 0 0.1", ortho: "1" },
  { from: "quat:xyzw", deg: "0", values: "0 0 0.1 1", tol: "0.005" },
);
const out = inputs.map((input) => {
  const a = gimbal.request(input);
  if (!a.ok) throw new Error(`${JSON.stringify(input)}: ${a.error.message}`);
  return { input, matrix: a.outputs.find((o) => o.rep === "matrix").values, snippets: a.snippets };
});
process.stdout.write(JSON.stringify(out));
