// The status line and the one way the page talks to the server.
import { state } from "./store.js";

const $ = (id) => document.getElementById(id);

export function status(text, error = false) {
  const el = $("statusline");
  el.textContent = text;
  el.classList.toggle("error", error);
  if (error) state.lastError = text;
}

export async function call(path, body, { raw = false, file = null, signal = undefined } = {}) {
  const opts = file ? { method: "POST", headers: { "Content-Type": "application/octet-stream" }, body: file }
    : body === undefined ? {} : { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) };
  opts.signal = signal;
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
    throw new Error(msg);
  }
  return raw ? res : res.json();
}

export function report(e) { status(e.message || String(e), true); }

