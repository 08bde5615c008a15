// Browser tests of the pool's Web Worker (crates/worker, started by web/smclab-worker_loader.js),
// in WebGPU and WebGL2 modes (the renderer is the page's; a worker has none, but it starts
// beside either). First a worker started by the test itself in the page's context, as
// platform/pool_web/ starts one: its hello (the page's protocol and build), the CLI's numbers
// bit for bit, named errors, a failed load reported rather than left silent. Then the app's
// own pool (the sweep UI does not submit yet: the hook's probe, crates/app/src/probe.rs, takes
// tasks from `window.__smclab_pool_probe`): the CLI's numbers, a worker of another build or
// protocol refused in words (a fake loader served by page.route), a worker handed its next task
// before it answers, a task after a crash run again, a worker that does not load. Run by scripts/test-web.sh
// (which builds dist/ and the CLI); alone: `node --test tests/e2e/workers.test.mjs` after
// `trunk build --release` and `cargo build --release -p smclab-cli`.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import { serveApp, openPage, waitHook, CLI } from "./lib.mjs";

const modes = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean);
const LOADER = "smclab-worker_loader.js";

let app = null;

before(async () => {
  assert.ok(fs.existsSync(CLI), `the smclab CLI is missing at ${CLI}: run \`cargo build --release -p smclab-cli\` (or set SMCLAB_CLI)`);
  app = await serveApp();
});

after(() => app?.close());

/** In the page: a worker from `loader`, its first message, then its answer to each request
 *  (a worker error event rejects). Float64Arrays come back as arrays, flagged. */
function talk(page, loader, requests) {
  return page.evaluate(
    ([loader, requests]) =>
      new Promise((resolve, reject) => {
        const t0 = performance.now();
        const w = new Worker(loader);
        const got = [];
        w.onerror = (e) => {
          w.terminate();
          reject(new Error(`worker error event: ${e.message || "(no message: the script did not load)"}`));
        };
        w.onmessage = (e) => {
          const d = e.data;
          const floats = d.floats instanceof Float64Array ? Array.from(d.floats) : undefined;
          got.push({ ...d, floats, f64: d.floats instanceof Float64Array, ms: performance.now() - t0 });
          if (got.length === 1 && d.hello === true) for (const r of requests) w.postMessage(r);
          if (got.length === 1 + requests.length || d.hello === false) {
            w.terminate();
            resolve(got);
          }
        };
      }),
    [loader, requests],
  );
}

/** Leaves `tasks` for the app's pool probe (crates/app/src/probe.rs) and moves the mouse
 *  until the hook satisfies `pred` (an idle app draws a frame only on input). */
async function probe(page, tasks, pred, what, timeoutMs = 120_000) {
  await page.evaluate((tasks) => {
    window.__smclab_pool_probe = tasks;
  }, tasks);
  const t0 = Date.now();
  for (let i = 0; ; i++) {
    await page.mouse.move(600 + (i % 2), 700);
    const h = await page.evaluate(() => JSON.parse(JSON.stringify(window.__smclab ?? null)));
    if (h && pred(h)) return h;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}: ${JSON.stringify(h?.pool)}`);
    await page.waitForTimeout(100);
  }
}

/** A fresh load of the page (a new pool), `route`d first: [glob, handler] pairs. */
async function fresh(page, routes = []) {
  for (const [glob, handler] of routes) await page.context().route(glob, handler);
  await page.goto(`${app.url}?t=${Date.now()}`, { waitUntil: "load" });
  return waitHook(page, (h) => h.ready, "the app", 300_000);
}

for (const mode of modes) {
  describe(`the pool's Web Worker in ${mode} mode`, { timeout: 600_000 }, () => {
    let browser, page;
    const problems = [];

    before(async () => {
      // No service worker: the last test routes the worker's requests itself.
      ({ browser, page } = await openPage(mode, problems, { serviceWorkers: "block" }));
      await page.goto(app.url, { waitUntil: "load" });
    });

    after(async () => {
      await browser?.close();
    });

    test("a worker says hello with the page's build and returns the CLI's numbers bit for bit", async (t) => {
      const h = await waitHook(page, (h) => h.ready && typeof h.build === "string" && h.build.length > 0, "the app and its build id", 300_000);
      assert.equal(h.backend, mode);
      const cli = JSON.parse(
        execFileSync(CLI, ["run", "--preset", "paper", "--set", "t_end=1", "--controller", "ftsmc", "--json"], { encoding: "utf8", maxBuffer: 64 << 20 }),
      );
      const fragment = cli.fragment;
      assert.ok(fragment.includes("t_end=1"), fragment);
      const [hello, ok, unknownKey, unknownLaw, empty] = await talk(page, LOADER, [
        { id: 7, fragment, controller: "ftsmc" },
        { id: 8, fragment: `${fragment}&nosuch=1`, controller: "smc" },
        { id: 9, fragment, controller: "pid" },
        { id: 10 },
      ]);
      t.diagnostic(`${mode}: a worker said hello ${hello.ms.toFixed(0)} ms after new Worker(), ran FTSMC over 1 s by ${ok.ms.toFixed(0)} ms (diagnostic only)`);
      assert.deepEqual([hello.hello, hello.protocol, hello.build], [true, 1, h.build], "the hello names the page's protocol and build");
      assert.match(hello.build, /^[0-9a-f]{16}$/);

      assert.equal(ok.id, 7, "the answer carries the request's id");
      assert.ok(ok.f64, "the outcome travels as a Float64Array");
      assert.equal(ok.floats.length, 5 + 9 * 3 + 6);
      assert.equal(ok.floats[0], 1, "the first float is the protocol");
      assert.equal(ok.floats[1], 1, "a summary");
      assert.equal(ok.floats[2], 0, "not diverged");
      assert.ok(Math.abs(ok.floats[4] - 1) < 1e-9, `the last sample's time is T = 1 s: ${ok.floats[4]}`);
      assert.deepEqual(ok.floats.slice(5, 8), cli.results.ftsmc.mean_abs_error, "E_1..E_3 from the worker = smclab run");
      assert.equal(ok.error, undefined);

      assert.equal(unknownKey.id, 8);
      assert.match(unknownKey.error, /nosuch/);
      assert.equal(unknownKey.floats, undefined);
      assert.equal(unknownLaw.id, 9);
      assert.match(unknownLaw.error, /'pid'/);
      assert.equal(empty.id, 10);
      assert.match(empty.error, /fragment and a controller/);
      assert.deepEqual(problems, []);
    });

    test("a worker whose .wasm does not load says so at once instead of going quiet", async () => {
      await browser.context.route("**/smclab-worker_bg.wasm", (r) => r.fulfill({ status: 404, contentType: "text/plain", body: "not here" }));
      try {
        const got = await talk(page, LOADER, []);
        assert.equal(got.length, 1);
        assert.equal(got[0].hello, false);
        assert.match(got[0].error, /did not start/);
      } finally {
        await browser.context.unroute("**/smclab-worker_bg.wasm");
      }
      // A loader that is not there at all: an error event at the page (the pool reports it).
      await assert.rejects(talk(page, "no-such-loader.js", []), /worker error event/);
      // And afterwards the real worker starts again.
      const [hello] = await talk(page, LOADER, []);
      assert.equal(hello.hello, true);
      // The routed 404 and the missing loader show as failed loads in the console; nothing else.
      assert.deepEqual(problems.filter((p) => !/404|Failed to load resource/.test(p)), []);
    });

    test("the app's pool runs tasks on its workers, with the CLI's numbers and named errors", async () => {
      let h = await fresh(page);
      assert.equal(h.pool.started, false, "no pool before the first task");
      const cli = JSON.parse(execFileSync(CLI, ["run", "--preset", "paper", "--set", "t_end=1", "--json"], { encoding: "utf8", maxBuffer: 64 << 20 }));
      const tasks = [
        ...["smc", "nftsmc", "ftsmc"].map((controller, i) => ({ id: i + 1, fragment: cli.fragment, controller })),
        { id: 4, fragment: `${cli.fragment}&nosuch=1`, controller: "smc" },
        { id: 5, fragment: cli.fragment, controller: "pid" },
      ];
      h = await probe(page, tasks, (h) => h.pool.done.length === 5, "five tasks back");
      assert.equal(h.pool.failure, null);
      assert.equal(h.pool.pending, 0);
      assert.ok(h.pool.workers >= 1, `workers: ${h.pool.workers}`);
      const byId = Object.fromEntries(h.pool.done.map((d) => [d.id, d]));
      ["smc", "nftsmc", "ftsmc"].forEach((c, i) => {
        assert.equal(byId[i + 1].error, null, `${c}: ${byId[i + 1].error}`);
        assert.deepEqual(byId[i + 1].e, cli.results[c].mean_abs_error, `${c}: E_j from the app's pool = smclab run`);
      });
      assert.match(byId[4].error, /nosuch/);
      assert.match(byId[5].error, /'pid'/);
      assert.deepEqual(problems, []);
    });

    test("a worker of another build is refused in words, and tasks come back as errors", async () => {
      const fake = (protocol, build) => (r) =>
        r.fulfill({ contentType: "text/javascript", body: `postMessage({ hello: true, protocol: ${protocol}, build: "${build}" }); onmessage = () => {};` });
      const glob = "**/smclab-worker_loader.js";
      try {
        let h = await fresh(page, [[glob, fake(1, "0000000000000000")]]);
        const task = (id) => ({ id, fragment: "v=1&preset=paper&t_end=0.2", controller: "smc" });
        h = await probe(page, [task(1), task(2)], (h) => h.pool.done.length === 2, "the refused tasks back");
        const why = h.pool.failure;
        assert.match(why, /^The sweep worker is from another build of SMC Lab \(build 0000000000000000, this page [0-9a-f]{16}\); reload the page\.$/);
        assert.ok(why.includes(h.build));
        assert.deepEqual(h.pool.done.map((d) => [d.id, d.error]), [[1, why], [2, why]]);
        // Later tasks are refused at once.
        h = await probe(page, [task(3)], (h) => h.pool.done.length === 3, "a later task refused");
        assert.equal(h.pool.done[2].error, why);
        assert.equal(h.pool.pending, 0);
        await page.context().unroute(glob);

        h = await fresh(page, [[glob, fake(2, h.build)]]);
        h = await probe(page, [task(1)], (h) => h.pool.done.length === 1, "the refused task back");
        assert.match(h.pool.failure, /another build of SMC Lab \(it speaks protocol 2, this page 1\); reload the page\./);
      } finally {
        await page.context().unroute(glob);
      }
    });

    test("a worker is handed its next task before it answers, and a task after a crash runs again", async () => {
      const glob = "**/smclab-worker_loader.js";
      const { build } = await waitHook(page, (h) => h.ready && typeof h.build === "string", "the build id");
      const hello = `postMessage({ hello: true, protocol: 1, build: "${build}" });`;
      const script = (body) => (r) => r.fulfill({ contentType: "text/javascript", body: `${hello} ${body}` });
      try {
        // A worker that answers only with two tasks in hand: the pool must have handed it the
        // second before the first came back (platform/pool_web/mod.rs, DEPTH), on every worker.
        const holds = `const held = []; onmessage = (e) => { held.push(e.data.id); if (held.length === 2) for (const id of held.splice(0)) postMessage({ id, error: "answered with two in hand" }); };`;
        let h = await fresh(page, [[glob, script(holds)]]);
        // platform/pool.rs's worker_count: two tasks for each worker the pool will start.
        const cores = await page.evaluate(() => navigator.hardwareConcurrency);
        const n = 2 * Math.min(Math.max(cores - 1, 1), 8);
        const tasks = Array.from({ length: n }, (_, i) => ({ id: i + 1, fragment: `task ${i + 1}`, controller: "smc" }));
        h = await probe(page, tasks, (h) => h.pool.done.length === n, `${n} tasks back from workers that hold two`);
        assert.equal(h.pool.failure, null);
        assert.equal(2 * h.pool.workers, n);
        assert.deepEqual(h.pool.done.map((d) => d.error), Array(n).fill("answered with two in hand"));
        assert.deepEqual(h.pool.done.map((d) => d.id).sort((a, b) => a - b), tasks.map((t) => t.id));
        await page.context().unroute(glob);

        // A worker that stops in a task: that task comes back as an error, the one handed to it
        // behind it runs on the fresh worker that replaces it, and so does the rest.
        const crashes = `onmessage = (e) => { if (e.data.fragment === "crash") throw new Error("fake crash"); postMessage({ id: e.data.id, error: "ran " + e.data.fragment }); };`;
        h = await fresh(page, [[glob, script(crashes)]]);
        const three = ["crash", "a", "b"].map((fragment, i) => ({ id: i + 1, fragment, controller: "smc" }));
        h = await probe(page, three, (h) => h.pool.done.length === 3, "three tasks back, one of them crashed");
        const byId = Object.fromEntries(h.pool.done.map((d) => [d.id, d.error]));
        assert.match(byId[1], /^the sweep worker stopped: .*fake crash/);
        assert.deepEqual([byId[2], byId[3]], ["ran a", "ran b"]);
        assert.equal(h.pool.failure, null);
        assert.equal(h.pool.pending, 0);
      } finally {
        await page.context().unroute(glob);
      }
      assert.deepEqual(problems.filter((p) => !/fake crash/.test(p)), []);
    });

    test("a worker that does not load stops the pool with a sentence, never a hang", async () => {
      const task = { id: 1, fragment: "v=1&preset=paper&t_end=0.2", controller: "ftsmc" };
      for (const [glob, expect] of [
        ["**/smclab-worker_bg.wasm", /^The sweep worker did not start \(its WebAssembly did not start: .+\); reload the page\.$/],
        ["**/smclab-worker_loader.js", /^The sweep worker did not start \(.+\); reload the page\.$/],
      ]) {
        try {
          await fresh(page, [[glob, (r) => r.fulfill({ status: 404, contentType: "text/plain", body: "not here" })]]);
          const h = await probe(page, [task], (h) => h.pool.done.length === 1, `the task back (${glob} missing)`);
          assert.match(h.pool.failure, expect);
          assert.equal(h.pool.done[0].error, h.pool.failure);
        } finally {
          await page.context().unroute(glob);
        }
      }
      assert.deepEqual(problems.filter((p) => !/404|Failed to load resource/.test(p)), []);
    });
  });
}
