// The hand-written binding of gimbal.wasm (clang wasm32-wasi, reactor model, no imports):
// a request of fields in, the module's JSON answer out. Used by the page and by the Node
// tests alike. No maths here: every number comes from the module.

const SEPARATOR = "\x1f";

/// Instantiates the module from its bytes (an ArrayBuffer or typed array).
export async function instantiateGimbal(bytes) {
  const { instance } = await WebAssembly.instantiate(bytes, {});
  const exports = instance.exports;
  if (typeof exports._initialize === "function") exports._initialize();
  const encoder = new TextEncoder();
  const decoder = new TextDecoder();
  return {
    /// fields: {from, deg, values, to, split, digits, tol, ortho, op, ...}; returns the parsed answer.
    request(fields) {
      const text = Object.entries(fields)
        .filter(([, v]) => v !== undefined && v !== null)
        .map(([k, v]) => `${k}=${String(v).split(SEPARATOR).join(" ")}`)
        .join(SEPARATOR);
      const bytesIn = encoder.encode(text);
      const at = exports.gw_request_buffer(bytesIn.length);
      new Uint8Array(exports.memory.buffer, at, bytesIn.length).set(bytesIn);
      exports.gw_handle(bytesIn.length);
      const out = new Uint8Array(exports.memory.buffer, exports.gw_answer(), exports.gw_answer_length());
      return JSON.parse(decoder.decode(out));
    },
  };
}
