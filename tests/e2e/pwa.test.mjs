// Browser tests of the classroom build (issue 11): served under a sub-path (/smclab/), the
// tuner loads, computes and round-trips a share link; it is installable (manifest, icon,
// service worker); it reloads with the server gone and the browser offline; and a rebuild
// replaces the cached build on the next load. One Chromium mode (the first of SMCLAB_MODES):
// nothing here depends on the renderer. Run by scripts/test-web.sh; alone:
// `node --test tests/e2e/pwa.test.mjs` after `trunk build --release`.
//
// The "rebuild" is dist/ copied with a changed index.html (a build marker) and the post_build
// step (scripts/pwa.mjs) run on it again, exactly as trunk's hook runs it: a second release
// build would cost minutes and change nothing the service worker sees but bytes.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { serveApp, openPage, distDir, settled, waitHook, decodePng, OUT } from "./lib.mjs";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const PWA = path.resolve(HERE, "../../scripts/pwa.mjs");
const mode = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean)[0];
const PREFIX = "/smclab/";

/** dist/ copied to a temporary directory, with `edit(dir)` applied and the post_build step run. */
function build(marker) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), `smclab-pwa-${marker}-`));
  fs.cpSync(distDir(), dir, { recursive: true });
  const index = path.join(dir, "index.html");
  const html = fs.readFileSync(index, "utf8");
  fs.writeFileSync(index, html.replace("<head>", `<head><meta name="smclab-test-build" content="${marker}">`));
  execFileSync("node", [PWA, dir], { stdio: "pipe" });
  const cache = /const CACHE = "(smclab-[0-9a-f]{16})"/.exec(fs.readFileSync(path.join(dir, "sw.js"), "utf8"))?.[1];
  assert.ok(cache, "sw.js names its cache");
  return { dir, cache };
}

const marker = (page) => page.evaluate(() => document.querySelector('meta[name="smclab-test-build"]')?.content ?? null);
const cacheKeys = (page) => page.evaluate(() => caches.keys());

/** Waits until `pred()` (async) is true. */
async function until(pred, what, timeoutMs = 60_000) {
  const t0 = Date.now();
  let last;
  while (Date.now() - t0 < timeoutMs) {
    last = await pred();
    if (last) return last;
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`timed out waiting for ${what}`);
}

describe(`the classroom build under ${PREFIX}, offline and updated (${mode} mode)`, { timeout: 600_000 }, () => {
  let a, b, server, browser, page, url;
  const problems = [];
  const requests = [];

  before(async () => {
    a = build("A");
    b = build("B");
    assert.notEqual(a.cache, b.cache, "a changed build has a new cache name");
    server = await serveApp({ prefix: PREFIX, dir: a.dir });
    url = server.url;
    ({ browser, page } = await openPage(mode, problems));
    page.on("request", (r) => requests.push(r.url()));
  });

  after(async () => {
    await browser?.close();
    await server?.close();
    for (const d of [a?.dir, b?.dir]) if (d) fs.rmSync(d, { recursive: true, force: true });
  });

  test("under a sub-path: everything resolves below it, it computes, a share link round-trips", async () => {
    const frag = "v=1&preset=paper&t_end=2&smc.c=3&ftsmc.alpha=0.75"; // canonical order
    await page.goto(`${url}#${frag}`, { waitUntil: "load" });
    let h = await settled(page, (h) => h.scenario_diff.includes("ftsmc.alpha=0.75"), "the linked scenario under the sub-path");
    for (const c of ["smc", "nftsmc", "ftsmc"]) assert.equal(h.controllers[c].status, "finished", `${c}: ${JSON.stringify(h.controllers[c])}`);
    assert.deepEqual(h.errors, []);
    assert.equal(h.fragment, frag);
    assert.equal(h.link, `${url}#${frag}`, "the share link keeps the sub-path");
    const e = Object.fromEntries(["smc", "nftsmc", "ftsmc"].map((c) => [c, h.controllers[c].e]));
    const outside = requests.filter((r) => !r.startsWith(url));
    assert.deepEqual(outside, [], "every request stays under the sub-path");
    for (const kind of [".js", "_bg.wasm", "favicon-"]) assert.ok(requests.some((r) => r.includes(kind)), `${kind} requested: ${requests.join(", ")}`);

    // The manifest and installability, as Chromium judges them.
    const cdp = await browser.context.newCDPSession(page);
    const m = await cdp.send("Page.getAppManifest");
    assert.equal(m.url, `${url}manifest.webmanifest`);
    assert.deepEqual(m.errors, [], JSON.stringify(m.errors));
    const manifest = JSON.parse(m.data);
    assert.equal(manifest.start_url, "./");
    const icon = await page.evaluate(async (src) => (await fetch(src)).headers.get("content-type"), new URL(manifest.icons[0].src, m.url).href);
    assert.equal(icon, "image/svg+xml");
    // The PNG icons: real PNGs of the sizes they declare, drawn as the SVG (a dark square, the
    // green line, the orange and blue dots).
    const pngs = manifest.icons.filter((i) => i.type === "image/png");
    assert.deepEqual(pngs.map((i) => i.sizes), ["192x192", "512x512"]);
    for (const i of pngs) {
      const b64 = await page.evaluate(async (src) => {
        const r = await fetch(src);
        const bytes = new Uint8Array(await r.arrayBuffer());
        let s = "";
        for (const x of bytes) s += String.fromCharCode(x);
        return { type: r.headers.get("content-type"), data: btoa(s) };
      }, new URL(i.src, m.url).href);
      assert.equal(b64.type, "image/png", i.src);
      const img = decodePng(Buffer.from(b64.data, "base64"));
      const n = Number(i.sizes.split("x")[0]);
      assert.deepEqual([img.width, img.height], [n, n], `${i.src} is ${n}×${n}`);
      const at = (fx, fy) => {
        const o = (Math.floor(fy * n) * n + Math.floor(fx * n)) * 4;
        return [...img.data.subarray(o, o + 4)];
      };
      assert.deepEqual(at(0.5, 0.08), [0x1e, 0x1e, 0x1e, 255], `${i.src}: the dark square`);
      assert.deepEqual(at(26 / 64, 30 / 64), [0xf0, 0x78, 0x14, 255], `${i.src}: the orange dot`);
      assert.deepEqual(at(40 / 64, 38 / 64), [0x28, 0x78, 0xe6, 255], `${i.src}: the blue dot`);
      assert.equal(at(0.005, 0.005)[3], 0, `${i.src}: transparent outside the rounded corner`);
    }

    // The service worker: registered relative, so its scope is the sub-path.
    const scope = await page.evaluate(() => navigator.serviceWorker.ready.then((r) => r.scope));
    assert.equal(scope, url);
    await until(() => page.evaluate(() => navigator.serviceWorker.controller?.scriptURL ?? null), "the worker to control the page");
    const { installabilityErrors } = await cdp.send("Page.getInstallabilityErrors");
    assert.deepEqual(installabilityErrors, [], `installable: ${JSON.stringify(installabilityErrors)}`);
    await cdp.detach();

    // The link opened afresh (the address bar's link, as a student would) gives the same runs.
    await page.goto("about:blank");
    await page.goto(h.link, { waitUntil: "load" });
    h = await settled(page, (h) => h.scenario_diff.includes("smc.c=3"), "the shared link reopened");
    for (const c of ["smc", "nftsmc", "ftsmc"]) assert.deepEqual(h.controllers[c].e, e[c], `${c}: the same E_j from the link`);
    assert.deepEqual(problems, []);
  });

  test("the build is cached; with the server gone and the browser offline a reload still runs", async () => {
    const keys = await until(async () => {
      const k = await cacheKeys(page);
      return k.includes(a.cache) ? k : null;
    }, `cache ${a.cache}`);
    assert.deepEqual(keys, [a.cache]);
    const cached = await page.evaluate((name) => caches.open(name).then((c) => c.keys()).then((r) => r.map((x) => x.url)), a.cache);
    for (const f of fs.readdirSync(a.dir).filter((f) => f !== "index.html" && f !== "sw.js")) assert.ok(cached.includes(url + f), `${f} cached: ${cached}`);

    await server.close();
    await browser.context.setOffline(true);
    await page.reload({ waitUntil: "load" });
    let h = await settled(page, (h) => h.scenario_diff.includes("smc.c=3"), "the tuner offline");
    for (const c of ["smc", "nftsmc", "ftsmc"]) assert.equal(h.controllers[c].status, "finished");
    assert.equal(await marker(page), "A");
    // The Web Worker of sweeps and tuning starts offline too (its files are in the cache).
    const hello = await page.evaluate(
      () =>
        new Promise((resolve, reject) => {
          const w = new Worker("smclab-worker_loader.js");
          w.onmessage = (e) => (w.terminate(), resolve(e.data));
          w.onerror = () => reject(new Error("the Web Worker did not load offline"));
        }),
    );
    assert.deepEqual([hello.hello, hello.build], [true, h.build], JSON.stringify(hello));
    // Another scenario, by a fresh load of a new link (not a fragment change), still offline.
    const loaded = page.waitForEvent("load");
    await page.evaluate(() => {
      location.hash = "v=1&preset=chattering&t_end=1";
      location.reload();
    });
    await loaded;
    h = await settled(page, (h) => h.preset === "chattering" && h.t_end === 1, "a new link offline");
    assert.deepEqual(h.errors, []);
    await page.screenshot({ path: path.join(OUT, `${mode}-pwa-offline.png`) });
    assert.deepEqual(problems, []);
  });

  test("after a rebuild the next load shows the new build, and the old cache is gone", async () => {
    await browser.context.setOffline(false);
    server = await serveApp({ prefix: PREFIX, dir: b.dir, port: server.port });
    assert.equal(server.url, url, "the same origin and path");
    await page.reload({ waitUntil: "load" });
    assert.equal(await marker(page), "B", "the first load after the rebuild is the new build");
    await settled(page, (h) => h.preset === "chattering", "the new build runs");
    // The new worker replaces the old one at once and deletes its cache.
    await until(async () => JSON.stringify(await cacheKeys(page)) === JSON.stringify([b.cache]), `only cache ${b.cache} (old: ${a.cache})`);
    // Offline again: the reload is the new build, from the new cache.
    await server.close();
    await browser.context.setOffline(true);
    await page.reload({ waitUntil: "load" });
    assert.equal(await marker(page), "B");
    const h = await settled(page, (h) => h.preset === "chattering", "the new build offline");
    assert.equal(h.controllers.ftsmc.status, "finished");
    await waitHook(page, (h) => h.ready, "ready");
    assert.deepEqual(problems, []);
  });
});
