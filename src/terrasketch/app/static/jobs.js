// Long work: a progress bar and Cancel for anything that can take over a second.
import { status } from "./api.js";
import { state } from "./store.js";

const $ = (id) => document.getElementById(id);

// Work that can take over a second (variants, animations, downloads) shows a progress bar
// and a Cancel button (also Esc). ``work(signal, progress)`` does it; ``progress(f)`` moves
// the bar to f (0..1); work that cannot report moves it by the time ``estimateMs`` expects.
// Cancelling aborts the requests: the server drops queued ones and stops animations between
// frames. Returns work's value, or null when cancelled.
let job = null;
export async function longJob(kind, label, estimateMs, work) {
  if (job) job.abort();
  const ctl = job = new AbortController();
  ctl.kind = kind;
  const bar = $("progress"), t0 = performance.now();
  let reported = false;
  bar.value = 0;
  const tick = () => {
    const s = (performance.now() - t0) / 1000;
    if (!reported) bar.value = Math.min(0.95, (1000 * s) / Math.max(estimateMs, 1));
    status(`${label}… ${s.toFixed(1)} s (Esc cancels)`);
  };
  tick();
  const timer = setInterval(tick, 100);
  const reveal = setTimeout(() => { bar.hidden = $("cancel").hidden = false; }, 250);   // quick work: no flicker
  try {
    return await work(ctl.signal, (f) => { reported = true; bar.value = f; });
  } catch (e) {
    if (e.name === "AbortError") { state.cancelled++; status(`${label}: cancelled`); return null; }
    throw e;
  } finally {
    clearInterval(timer);
    clearTimeout(reveal);
    if (job === ctl) { job = null; bar.hidden = $("cancel").hidden = true; }
  }
}
export function cancelJob(kind = null) { if (job && (kind === null || job.kind === kind)) job.abort(); }
// the model's last measured speed, for estimates: ms per output pixel
export function estimateMs(pixels) { return state.msPerPixel * pixels + 150; }

export function jobRunning() { return job !== null; }
