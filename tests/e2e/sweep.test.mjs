// Browser tests of the gain map and the auto-tune (issue 9), in WebGPU and WebGL2 modes: a
// link's map opens the "Sweep and tune" window and fills in coarse to fine on the workers while
// frames keep coming; its cells equal `smclab sweep`'s for the same link bit for bit; a click on
// a tile loads that cell's gains and the loaded run's E_j is the cell's; Cancel stops a map and
// keeps its cells; diverged cells are drawn in their own red; the tracking-vs-chattering view
// draws the cells; the open window starts the workers; an auto-tune finds the gains `smclab
// tune` finds for its seed, its steps driven by the workers' answers rather than one a frame
// (fewer frames pass than it has generations); Stop holds a tune and Resume ends it where the
// CLI does. Timings (first 8 × 8 map, whole map; from a link and from Run; the issue's
// auto-tune) are written to tests/e2e/out/sweep-timings.json for docs/benchmarks.md, never
// asserted.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { execFileSync } from "node:child_process";
import { serveApp, openPage, hook, waitHook, centre, click, decodePng, countColour, CLI, OUT } from "./lib.mjs";

const modes = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean);
// ui/heatmap.rs's colour of a diverged cell.
const DIVERGED = [214, 39, 40];

let app = null;
before(async () => {
  app = await serveApp();
});
after(() => app?.close());

/** `smclab <args…> --json`, parsed. */
function cli(args) {
  return JSON.parse(execFileSync(CLI, [...args, "--json"], { encoding: "utf8", maxBuffer: 64 << 20 }));
}

const SCENARIO = "v=1&preset=paper&t_end=2";
const MAP = "sweep.x=ftsmc.sigma1:10:100:8:log&sweep.y=ftsmc.sigma2:10:100:8:log&sweep.metric=e";

/** Opens a link and waits for its map to finish, sampling the frame counter meanwhile. A new
 *  page each time (a fragment alone would navigate the page already open). */
async function openMap(page, fragment) {
  await page.goto("about:blank");
  await page.goto(`${app.url}#${fragment}`, { waitUntil: "load" });
  const text = fragment.split("&").filter((e) => e.startsWith("sweep.")).join("&");
  await waitHook(page, (h) => h.sweep && h.sweep.open && h.sweep.text === text, "the link's map to start", 300_000);
  const frames = [];
  const h = await waitHook(page, (h) => {
    frames.push(h.frame);
    return h.sweep.state !== "running";
  }, "the map to finish", 600_000);
  return { h, frames };
}

/** Opens a link (a new page) and the window's Auto-tune tab (the open window starts the
 *  workers). Returns whether the workers had started before the window opened. */
async function openTune(page, fragment) {
  await page.goto("about:blank");
  await page.goto(`${app.url}#${fragment}`, { waitUntil: "load" });
  await waitHook(page, (h) => h.ready && !h.busy, "the runs", 300_000);
  const startedBefore = (await hook(page)).sweep.started;
  await click(page, "sweep_open");
  // The open window starts the workers ahead of a Run (they fetch and compile meanwhile).
  await waitHook(page, (x) => x.sweep.started, "the workers' start when the window opens");
  await click(page, "sweep_page:tune");
  return startedBefore;
}

/** `smclab tune` with the Auto-tune tab's defaults on a link. */
function cliTune(fragment) {
  return cli(["tune", "--url", fragment, "--free", "ftsmc.gamma1=0.1:10", "--free", "ftsmc.sigma1=5:200", "--free", "ftsmc.sigma2=5:200", "--cost", "e=1,tv=0.1", "--seed", "1", "--budget", "100"]);
}

/** Runs the Auto-tune tab's default search on a link (`openTune`) and waits for its end.
 *  `ms` counts from before the click on Run (the click helper waits for frames itself: an
 *  upper bound); `frames`: drawn from then to the end. */
async function tune(page, fragment) {
  const startedBefore = await openTune(page, fragment);
  const f0 = (await hook(page)).frame;
  const t0 = Date.now();
  await click(page, "tune_run");
  const h = await waitHook(page, (x) => x.sweep.tune && !["starting", "running"].includes(x.sweep.tune.state), "the tune", 900_000);
  return { h, frames: h.frame - f0, ms: Date.now() - t0, startedBefore };
}

/** The screen centre of tile (ix, iy) of an nx × ny map (y up). */
function tile(h, ix, iy, nx, ny) {
  const [x, y, w, hh] = h.widgets.sweep_map_tiles;
  return { x: x + ((ix + 0.5) / nx) * w, y: y + hh - ((iy + 0.5) / ny) * hh };
}

for (const mode of modes) {
  describe(`sweep and tune in ${mode} mode`, { timeout: 1_200_000 }, () => {
    let browser, page;
    const problems = [];

    before(async () => {
      ({ browser, page } = await openPage(mode, problems));
    });
    after(async () => {
      await browser?.close();
    });

    test("a link's map fills in off the page's thread, frames keep coming, and its cells are the CLI's", async () => {
      const { h, frames } = await openMap(page, `${SCENARIO}&${MAP}`);
      assert.equal(h.sweep.state, "done", JSON.stringify(h.sweep.error));
      assert.equal(h.sweep.total, 64);
      assert.equal(h.sweep.done, 64);
      assert.ok(h.sweep.workers >= 1, `workers: ${h.sweep.workers}`);
      assert.equal(h.sweep.text, MAP);
      // The page kept drawing while the workers computed.
      assert.ok(frames.length >= 3 && frames[frames.length - 1] > frames[0], `frames while running: ${frames}`);
      const want = cli(["sweep", "--url", SCENARIO, "--x", "ftsmc.sigma1=10:100:8:log", "--y", "ftsmc.sigma2=10:100:8:log", "--metric", "e"]);
      const byCell = new Map(want.cells.map((c) => [`${c.ix},${c.iy}`, c.value]));
      for (const [ix, iy, value] of h.sweep.cells) assert.equal(value, byCell.get(`${ix},${iy}`), `cell (${ix}, ${iy})`);
      assert.ok(h.fragment.includes(MAP), `the address bar carries the map: ${h.fragment}`);
      const img = decodePng(await page.screenshot({ path: path.join(OUT, `sweep-map-${mode}.png`) }));
      // Viridis runs from purple to yellow: both ends are on screen.
      const r = h.widgets.sweep_map_tiles;
      assert.ok(countColour(img, r, [68, 1, 84], 60) + countColour(img, r, [253, 231, 37], 60) > 50, "the map is coloured");
      assert.deepEqual(problems, []);
    });

    test("a click on a tile loads its gains, and the loaded run's E_j is the cell's", async () => {
      let h = await hook(page);
      const [ix, iy] = [5, 2];
      const p = tile(h, ix, iy, 8, 8);
      await page.mouse.move(p.x, p.y);
      await page.waitForTimeout(200);
      await page.mouse.click(p.x, p.y);
      const v0 = h.controllers.ftsmc.version;
      h = await waitHook(page, (x) => x.controllers.ftsmc.version > v0 && x.ready && !x.busy, "the cell's run");
      assert.equal(h.undo_what, "a gain map's cell");
      const cell = h.sweep.cells.find((c) => c[0] === ix && c[1] === iy);
      const e = h.controllers.ftsmc.e;
      assert.equal((e[0] + e[1] + e[2]) / 3, cell[2], "the loaded run is the cell");
      assert.ok(h.fragment.includes("ftsmc.sigma1="), h.fragment);
      assert.deepEqual(problems, []);
    });

    test("the tracking-vs-chattering view draws the cells and its Pareto front", async () => {
      await click(page, "sweep_tab:tradeoff");
      const h = await waitHook(page, (x) => x.sweep.tab === "tradeoff" && x.widgets.sweep_tradeoff, "the trade-off view");
      const img = decodePng(await page.screenshot({ path: path.join(OUT, `sweep-tradeoff-${mode}.png`) }));
      // FTSMC's colour (the front) is on the plot.
      assert.ok(countColour(img, h.widgets.sweep_tradeoff, [30, 175, 70], 50) > 20, "the front is drawn");
      await click(page, "sweep_tab:map");
      await waitHook(page, (x) => x.sweep.tab === "map", "back to the map");
    });

    test("Cancel stops a map and keeps its cells", async () => {
      await page.goto("about:blank");
      await page.goto(`${app.url}#v=1&preset=paper&t_end=3&sweep.x=ftsmc.sigma1:10:100:32:log&sweep.y=ftsmc.sigma2:10:100:32:log&sweep.metric=tv`, { waitUntil: "load" });
      await waitHook(page, (h) => h.sweep.state === "running" && h.sweep.done > 0, "a running map", 300_000);
      await click(page, "sweep_cancel");
      const h = await waitHook(page, (x) => x.sweep.state === "cancelled", "the cancel");
      assert.ok(h.sweep.done < h.sweep.total, `${h.sweep.done} of ${h.sweep.total}`);
      await page.waitForTimeout(1500);
      const later = await hook(page);
      assert.equal(later.sweep.done, h.sweep.done, "nothing lands after a cancel");
      assert.deepEqual(problems, []);
    });

    test("diverged cells are marked in their own colour", async () => {
      const frag = "v=1&preset=paper&t_end=1&dt=0.01&sweep.x=ftsmc.sigma1:10:1e5:4:log&sweep.y=ftsmc.sigma2:40:50:2:lin&sweep.metric=e";
      const { h } = await openMap(page, frag);
      assert.equal(h.sweep.state, "done");
      const diverged = h.sweep.cells.filter((c) => c[3]);
      assert.ok(diverged.length > 0 && diverged.length < h.sweep.total, `diverged: ${JSON.stringify(h.sweep.cells)}`);
      const img = decodePng(await page.screenshot({ path: path.join(OUT, `sweep-diverged-${mode}.png`) }));
      assert.ok(countColour(img, h.widgets.sweep_map_tiles, DIVERGED, 30) > 100, "red tiles");
    });

    test("an auto-tune finds the gains smclab tune finds for its seed", async () => {
      const { h, frames, ms, startedBefore } = await tune(page, SCENARIO);
      assert.equal(startedBefore, false, "no worker before the window opens");
      assert.equal(h.sweep.tune.state, "done", JSON.stringify(h.sweep.tune.error));
      // Each generation needs the last one's costs. Asked for once a frame, a tune takes at
      // least a frame a generation (a software frame: hundreds of ms); asked for in the
      // workers' answers (the tune is the pool's feeder), it does not wait for frames.
      const generations = h.sweep.tune.history.length;
      console.log(`tune in ${mode}: ${h.sweep.tune.evaluations} evaluations, ${generations} generations, ${frames} frames, ${ms} ms`);
      assert.ok(frames * 2 < generations, `${frames} frames for ${generations} generations`);
      const want = cliTune(SCENARIO);
      assert.equal(h.sweep.tune.best_cost, want.best.cost.cost);
      assert.deepEqual(Object.fromEntries(h.sweep.tune.best), want.best.gains);
      await page.screenshot({ path: path.join(OUT, `sweep-tune-${mode}.png`) });
      assert.deepEqual(problems, []);
    });

    test("Stop holds an auto-tune, Resume takes it to the end smclab tune reaches", async () => {
      // Over 60 s a run takes ≈ 0.1 s here: the 100 evaluations take ≈ 10 s, and the press on
      // Stop lands within a frame or two (up to ≈ 1.5 s) of the first evaluations.
      const frag = "v=1&preset=paper&t_end=60";
      await openTune(page, frag);
      // Stop is laid out (disabled) before Run: its centre now, to press it without waiting.
      const stop = centre(await hook(page), "tune_stop");
      await click(page, "tune_run");
      await waitHook(page, (x) => x.sweep.tune && x.sweep.tune.state === "running" && x.sweep.tune.evaluations > 0, "the tune's first evaluations");
      await page.mouse.move(stop.x, stop.y);
      await page.waitForTimeout(120);
      await page.mouse.click(stop.x, stop.y);
      let h = await waitHook(page, (x) => x.sweep.tune.state !== "running", "the stop");
      assert.equal(h.sweep.tune.state, "stopped", `stopped after ${h.sweep.tune.evaluations} evaluations`);
      // A batch already out still lands; after it, nothing is evaluated.
      await page.waitForTimeout(2000);
      const held = (await hook(page)).sweep.tune.evaluations;
      await page.waitForTimeout(2000);
      h = await hook(page);
      assert.equal(h.sweep.tune.evaluations, held, "no evaluation while stopped");
      console.log(`tune in ${mode}: held at ${held} of ${h.sweep.tune.budget} evaluations`);
      assert.ok(held > 0 && held < h.sweep.tune.budget, `held at ${held}`);
      await click(page, "tune_resume");
      h = await waitHook(page, (x) => !["starting", "running", "stopped"].includes(x.sweep.tune.state), "the resumed tune", 600_000);
      assert.equal(h.sweep.tune.state, "done", JSON.stringify(h.sweep.tune.error));
      assert.equal(h.sweep.tune.evaluations, 100);
      const want = cliTune(frag);
      assert.equal(h.sweep.tune.best_cost, want.best.cost.cost);
      assert.deepEqual(Object.fromEntries(h.sweep.tune.best), want.best.gains);
      assert.deepEqual(problems, []);
    });

    if (process.env.SMCLAB_BENCH) {
      test("timing: a 32 × 32 FTSMC map over 10 s", async () => {
        const frag = "v=1&preset=paper&t_end=10&sweep.x=ftsmc.sigma1:10:100:32:log&sweep.y=ftsmc.sigma2:10:100:32:log&sweep.metric=e";
        const { h, frames } = await openMap(page, frag);
        // The same map again by its Run button, the window open and its workers started (the
        // issue's "after pressing Run"); the link's map above includes the workers' start.
        await click(page, "sweep_run");
        await waitHook(page, (x) => x.sweep.state === "running" && x.sweep.done < x.sweep.total, "the map to start again");
        const again = [];
        const r = await waitHook(page, (x) => {
          again.push(x.frame);
          return x.sweep.state !== "running";
        }, "the map to finish again", 600_000);
        const file = path.join(OUT, "sweep-timings.json");
        const all = fs.existsSync(file) ? JSON.parse(fs.readFileSync(file, "utf8")) : {};
        all[mode] = {
          workers: h.sweep.workers,
          link: { coarse_ms: h.sweep.coarse_ms, full_ms: h.sweep.full_ms, frames: frames[frames.length - 1] - frames[0] },
          run: { coarse_ms: r.sweep.coarse_ms, full_ms: r.sweep.full_ms, frames: again[again.length - 1] - again[0] },
        };
        fs.writeFileSync(file, JSON.stringify(all, null, 2));
      });

      test("timing: the issue's auto-tune (three FTSMC gains, 100 evaluations over 10 s)", async () => {
        const { h, frames, ms } = await tune(page, "v=1&preset=paper&t_end=10");
        assert.equal(h.sweep.tune.state, "done", JSON.stringify(h.sweep.tune.error));
        const file = path.join(OUT, "sweep-timings.json");
        const all = fs.existsSync(file) ? JSON.parse(fs.readFileSync(file, "utf8")) : {};
        all[mode] = { ...all[mode], tune: { ms, frames, evaluations: h.sweep.tune.evaluations, generations: h.sweep.tune.history.length, best_cost: h.sweep.tune.best_cost } };
        fs.writeFileSync(file, JSON.stringify(all, null, 2));
      });
    }
  });
}
