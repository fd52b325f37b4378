// Shared by the web tests: a static file server for build/web on 127.0.0.1 (an ephemeral
// port), the native CLI, and the headless Chromium launch.
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { execFileSync } from "node:child_process";
import { extname, join, normalize, resolve } from "node:path";
import { fileURLToPath } from "node:url";

export const repo = resolve(fileURLToPath(new URL("../..", import.meta.url)));
export const webDir = process.env.GIMBAL_WEB_DIR || join(repo, "build/web");
export const cliPath = process.env.GIMBAL_CLI || join(repo, "build/apps/cli/gimbal");
export const outDir = process.env.GIMBAL_WEB_TEST_OUT || join(repo, "build/web-test");

const TYPES = { ".html": "text/html", ".js": "text/javascript", ".mjs": "text/javascript", ".css": "text/css",
  ".wasm": "application/wasm", ".png": "image/png", ".txt": "text/plain" };

export function serve(dir = webDir) {
  return new Promise((ok) => {
    const server = createServer(async (req, res) => {
      const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname)).replace(/^(\.\.[/\\])+/, "");
      const file = join(dir, path.endsWith("/") ? path + "index.html" : path);
      try {
        const body = await readFile(file);
        res.writeHead(200, { "content-type": TYPES[extname(file)] || "application/octet-stream" });
        res.end(body);
      } catch {
        res.writeHead(404);
        res.end("not found");
      }
    });
    server.listen(0, "127.0.0.1", () => ok({ server, url: `http://127.0.0.1:${server.address().port}/` }));
  });
}

/// `gimbal convert ARGS` with rows on standard input; returns stdout.
export function cli(args, input = "") {
  return execFileSync(cliPath, ["convert", ...args], { input, encoding: "utf8", maxBuffer: 1 << 26, stdio: ["pipe", "pipe", "pipe"] });
}

export const CHROMIUM_ARGS = ["--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
  "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
  "--disable-default-apps", "--disable-extensions"];

/// All 24 conventions in the CLI's spelling.
export const SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
export const CONVENTIONS = [...SEQUENCES, ...SEQUENCES.map((s) => s.toLowerCase())];
