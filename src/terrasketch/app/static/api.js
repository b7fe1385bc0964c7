// The status line and the one way the page talks to the server.
import { state } from "./store.js";

const $ = (id) => document.getElementById(id);

export function status(text, error = false) {
  const el = $("statusline");
  el.textContent = text;
  el.classList.toggle("error", error);
  if (error) state.lastError = text;
}

export async function call(path, body, { raw = false, file = null, signal = undefined, accept = undefined } = {}) {
  const opts = file ? { method: "POST", headers: { "Content-Type": "application/octet-stream" }, body: file }
    : body === undefined ? { headers: {} } : { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) };
  opts.signal = signal;
  if (accept) opts.headers.Accept = accept;
  let res;
  try {
    res = await fetch(path, opts);
  } catch (e) {
    if (e.name === "AbortError") throw e;   // superseded or cancelled: not a failure
    throw new Error("the terrasketch server is not answering; is `terrasketch serve` still running?");
  }
  if (!res.ok) {
    let msg = `${res.status} ${res.statusText}`;
    try { msg = (await res.json()).detail || msg; } catch (_) { /* not JSON */ }
    const err = new Error(msg);
    err.status = res.status;
    throw err;
  }
  return raw ? res : res.json();
}

export function report(e) { status(e.message || String(e), true); }


// A terrain from /api/generate as raw bytes: the answer's fields (width, height, token, box,
// ms, ...) with ``heights``, a Float32Array of the rows it carries. No base64 and no JSON to
// parse: a 1024 px terrain is 4 MB of floats, 5.6 MB as JSON text.
export async function terrain(body, { signal = undefined } = {}) {
  const res = await call("/api/generate", body, { raw: true, signal, accept: "application/octet-stream" });
  const head = res.headers.get("X-Terrasketch-Heights");
  if (!head) throw new Error("the server sent no heights; is it an older terrasketch?");
  return { ...JSON.parse(head), heights: new Float32Array(await res.arrayBuffer()) };
}
