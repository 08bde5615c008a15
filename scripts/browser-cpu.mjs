// Where the browser's CPU goes (a benchmark, not a test: it asserts nothing; Linux only, it
// reads /proc). For each mode (SMCLAB_MODES, default webgpu,webgl2), at 1280 × 720:
//  1. the app idle but playing the paper run: frames a second and the CPU of each kind of thread
//     (software rendering's raster threads, the GPU process, the page, the test driver);
//  2. issue 9's 32 × 32 FTSMC map over 10 s, run again from its Run button (the workers
//     started): when the first 8 × 8 map's last cell reached the page (the 64th answer of a
//     worker after the first task was posted: the coarse cells are handed out first, so with
//     one worker this is exact and with several an estimate), when the
//     app had it on screen (the hook's coarse_ms), the frames drawn between, and the CPU of
//     each kind of thread over the whole map.
// It tells the map's computation from the wait for a frame and shows who else wants the two
// cores. Prints a table and writes tests/e2e/out/browser-cpu.json. Run by scripts/bench.sh.
//
// Threads are told apart by their process's `--type=` and their name: SwiftShader's raster
// threads are `Thread<NN>` in the GPU process, the Web Workers are
// `DedicatedWorker` in the page's (renderer) process, the page's main thread is its first.
import fs from "node:fs";
import path from "node:path";
import { serveApp, openPage, waitHook, click, OUT } from "../tests/e2e/lib.mjs";

const TICK = 100; // USER_HZ: /proc's CPU times are in 1/100 s
const modes = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean);
const MAP = "v=1&preset=paper&t_end=10&sweep.x=ftsmc.sigma1:10:100:32:log&sweep.y=ftsmc.sigma2:10:100:32:log&sweep.metric=e";

/** Chromium's process type (`--type=…` of its command line: renderer, gpu-process, …), the
 *  browser process for none; null for another program. */
function processType(pid) {
  let argv;
  try {
    // Chromium rewrites its children's titles into one space-separated string.
    argv = fs.readFileSync(`/proc/${pid}/cmdline`, "utf8").split(/[\0 ]/);
  } catch {
    return null;
  }
  if (!argv[0] || !/chrom/.test(path.basename(argv[0]))) return null;
  return argv.find((x) => x.startsWith("--type="))?.slice(7) ?? "browser";
}

/** CPU ticks of every thread of every process: tid → { pid, name, ticks }. */
function threads() {
  const all = new Map();
  for (const pid of fs.readdirSync("/proc").filter((d) => /^\d+$/.test(d))) {
    let tids;
    try {
      tids = fs.readdirSync(`/proc/${pid}/task`);
    } catch {
      continue;
    }
    for (const tid of tids) {
      try {
        const s = fs.readFileSync(`/proc/${pid}/task/${tid}/stat`, "utf8");
        const name = s.slice(s.indexOf("(") + 1, s.lastIndexOf(")"));
        const f = s.slice(s.lastIndexOf(")") + 2).split(" ");
        // Fields 14 and 15 of proc(5) (utime, stime), counted here from field 3.
        all.set(tid, { pid, name, ticks: Number(f[11]) + Number(f[12]) });
      } catch {
        // The thread ended meanwhile.
      }
    }
  }
  return all;
}

/** Each kind of thread's share of one core (%) between two `threads()` readings `dt` s apart. */
function split(a, b, dt) {
  const types = new Map();
  const kinds = new Map();
  for (const [tid, t] of b) {
    const d = t.ticks - (a.get(tid)?.ticks ?? t.ticks);
    if (d <= 0) continue;
    if (!types.has(t.pid)) types.set(t.pid, processType(t.pid));
    const type = types.get(t.pid);
    let kind;
    if (type === null) kind = t.name === "node" ? "test driver (node)" : "rest of the machine";
    else if (type === "gpu-process") kind = /^Thread<\d+>$/.test(t.name) ? "raster threads (GPU process)" : tid === t.pid ? "GPU process main" : "GPU process, other";
    else if (type === "renderer") kind = t.name === "DedicatedWorker" ? "sweep worker" : tid === t.pid ? "page main thread" : "page, other";
    else kind = "browser, other";
    kinds.set(kind, (kinds.get(kind) ?? 0) + d);
  }
  return Object.fromEntries([...kinds].sort((x, y) => y[1] - x[1]).map(([k, d]) => [k, Math.round((100 * d) / TICK / dt)]));
}

/** Counts the page's worker messages and animation frames (before the app's script runs). */
function instrument() {
  window.__bench = { posts: [], answers: [], frames: [] };
  const W = window.Worker;
  window.Worker = class extends W {
    constructor(...args) {
      super(...args);
      this.addEventListener("message", () => window.__bench.answers.push(performance.now()));
    }
    postMessage(...args) {
      window.__bench.posts.push(performance.now());
      return super.postMessage(...args);
    }
  };
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((t) => {
    window.__bench.frames.push(performance.now());
    cb(t);
  });
}

const results = {};
const app = await serveApp();
try {
  for (const mode of modes) {
    const problems = [];
    const { browser, page } = await openPage(mode, problems);
    try {
      await page.addInitScript(instrument);
      // 1. Idle, playing.
      await page.goto(`${app.url}#v=1&preset=paper`, { waitUntil: "load" });
      await waitHook(page, (h) => h.ready && !h.busy && h.playing, "the paper run, playing", 300_000);
      await page.waitForTimeout(2000);
      let f0 = await page.evaluate(() => window.__smclab.frame);
      let a = threads();
      let t0 = Date.now();
      await page.waitForTimeout(6000);
      let b = threads();
      let dt = (Date.now() - t0) / 1000;
      const idle = { fps: +((await page.evaluate(() => window.__smclab.frame)) - f0) / dt, cpu: split(a, b, dt) };
      idle.fps = +idle.fps.toFixed(1);

      // 2. The map, once from its link (the workers start), then again from Run.
      await page.goto("about:blank");
      await page.goto(`${app.url}#${MAP}`, { waitUntil: "load" });
      await waitHook(page, (h) => h.sweep && h.sweep.open && h.sweep.state === "running", "the link's map", 300_000);
      await waitHook(page, (h) => h.sweep.state !== "running", "the link's map to finish", 600_000);
      await page.evaluate(() => {
        for (const k of ["posts", "answers", "frames"]) window.__bench[k].length = 0;
      });
      await click(page, "sweep_run");
      a = threads();
      t0 = Date.now();
      // Light polling (a few fields, not the whole hook), so the driver takes little CPU.
      let s;
      for (;;) {
        s = await page.evaluate(() => ({ state: window.__smclab.sweep.state, full: window.__smclab.sweep.full_ms, coarse: window.__smclab.sweep.coarse_ms }));
        if (s.state !== "running" && s.full) break;
        await page.waitForTimeout(250);
      }
      b = threads();
      dt = (Date.now() - t0) / 1000;
      const m = await page.evaluate(() => window.__bench);
      const first = m.posts[0];
      const arrived = m.answers.filter((x) => x >= first)[63];
      const framesIn = (lo, hi) => m.frames.filter((x) => x >= lo && x <= hi);
      const during = framesIn(first, first + s.full);
      const gaps = during.slice(1).map((x, i) => x - during[i]).sort((x, y) => x - y);
      results[mode] = {
        idle,
        map: {
          coarse_arrived_ms: arrived === undefined ? null : Math.round(arrived - first),
          coarse_ms: Math.round(s.coarse),
          full_ms: Math.round(s.full),
          frames: during.length,
          median_frame_gap_ms: gaps.length ? Math.round(gaps[gaps.length >> 1]) : null,
          cpu: split(a, b, dt),
        },
      };
      if (problems.length) results[mode].problems = problems;
    } finally {
      await browser.context.close();
    }
  }
} finally {
  app.close();
}
fs.writeFileSync(path.join(OUT, "browser-cpu.json"), JSON.stringify(results, null, 2));
for (const [mode, r] of Object.entries(results)) {
  console.log(`${mode}, idle and playing: ${r.idle.fps} frames/s; CPU, % of one core: ${JSON.stringify(r.idle.cpu)}`);
  const x = r.map;
  console.log(`${mode}, the 32 × 32 map from Run: first 8 × 8 map's last cell in the page at ${x.coarse_arrived_ms} ms, on screen at ${x.coarse_ms} ms; whole map ${x.full_ms} ms, ${x.frames} frames (median ${x.median_frame_gap_ms} ms apart); CPU: ${JSON.stringify(x.cpu)}`);
}
