// Smoke suite of the built tuner (dist/) in Firefox ESR (Marionette) and WebKitGTK
// (WebKitWebDriver), each on its own Xvfb display (engines.mjs). Run by scripts/test-web.sh
// after the Chromium suite; alone: `node --test tests/e2e/engines.smoke.mjs` after
// `trunk build --release` and `cargo build --release -p smclab-cli`.
// SMCLAB_ENGINES=firefox (or webkit) runs one engine. Screenshots go to tests/e2e/out/.
// Not named *.test.mjs: `node --test tests/e2e/*.test.mjs` (the Chromium suite) skips it.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { decodePng, countHue, distinctColours, centre, CLI, cliRun, OUT } from "./lib.mjs";
import { startXvfb, serveInstrumented, launchEngine, missing, VIEWPORT } from "./engines.mjs";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, "../..");

// The controllers' colours (crates/app/src/colors.rs), as in app.test.mjs.
const COLOURS = { smc: [240, 120, 20], nftsmc: [40, 120, 230], ftsmc: [30, 175, 70] };
const CONTROLLERS = ["smc", "nftsmc", "ftsmc"];
const PAPER = "v=1&preset=paper";
const LINK = "v=1&preset=paper&t_end=2&q0=0.2,-0.3,0.1&smc.c=3&nftsmc.varpi=2.5&ftsmc.alpha=0.75&ftsmc.sigma1=30";
const HOSTILE = "v=1&preset=paper&t_end=2&bogus.key=1&ftsmc.alpha=banana&q0=1e400&smc.c=3";

const engines = (process.env.SMCLAB_ENGINES ?? "firefox,webkit").split(",").filter(Boolean);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let xvfb = null;
let server = null;

before(async () => {
  assert.ok(fs.existsSync(CLI), `the smclab CLI is missing at ${CLI}: run \`cargo build --release -p smclab-cli\` (or set SMCLAB_CLI)`);
  const dist = process.env.SMCLAB_DIST ?? path.join(ROOT, "dist");
  assert.ok(fs.existsSync(path.join(dist, "index.html")), "dist/index.html missing: run `trunk build --release` first");
  server = await serveInstrumented(dist);
  xvfb = await startXvfb();
});

after(() => {
  server?.close();
  xvfb?.close();
});

/** Polls `pred(hook)` until true; returns the hook. A panic fails at once. */
async function waitHook(b, pred, what, timeoutMs = 120_000) {
  const t0 = Date.now();
  let h = null;
  while (Date.now() - t0 < timeoutMs) {
    h = await b.hook();
    if (h && h.panic) throw new Error(`app panicked: ${h.panic}`);
    if (h && pred(h)) return h;
    await sleep(100);
  }
  throw new Error(`timed out waiting for ${what}; last hook: ${JSON.stringify(h)?.slice(0, 1500)}`);
}

/** Every enabled run complete and the address bar written, for a scenario matching `pred`. */
const settled = (b, pred, what) => waitHook(b, (h) => h.ready && !h.busy && !h.fragment_pending && pred(h), what, 300_000);

/** A fresh document load of `fragment` (about:blank first, so it is never a same-document
 *  fragment change). */
async function open(b, fragment) {
  await b.navigate("about:blank");
  await b.navigate(`${server.url}#${fragment}`);
}

/** Two more frames drawn, or 1.5 s of an idle app (which draws none). */
async function frames(b) {
  const f0 = (await b.hook()).frame;
  const t0 = Date.now();
  return waitHook(b, (h) => h.frame >= f0 + 2 || Date.now() - t0 > 1500, "two frames");
}

/** Clicks a widget of the hook once its rectangle has stayed put over two frames. Hovers
 *  first and lets two frames pass (or 1.5 s of an idle app): egui lays out on the move, then
 *  sees the press on that layout, even when a loaded machine draws one frame a second. */
async function clickWidget(b, name) {
  let h = await waitHook(b, (h) => h.widgets[name], `widget ${name}`);
  for (let tries = 0; tries < 50; tries++) {
    const r0 = JSON.stringify(h.widgets[name]);
    h = await frames(b);
    if (JSON.stringify(h.widgets[name]) === r0) break;
  }
  for (let tries = 0; tries < 5; tries++) {
    const c = centre(h, name);
    await b.move(c.x, c.y);
    h = await frames(b);
    if (JSON.stringify(h.widgets[name]) === JSON.stringify(c.rect)) break;
  }
  await b.mouseClick();
}

async function shot(b, name) {
  const buf = await b.screenshotPng();
  fs.writeFileSync(path.join(OUT, `${name}.png`), buf);
  return decodePng(buf);
}

for (const name of engines) {
  describe(`smoke test in ${name}`, { timeout: 900_000 }, () => {
    let b = null;

    before(async () => {
      const need = missing(name);
      assert.equal(need, null, `${name}: missing ${need} (scripts/setup.sh installs firefox-esr, webkit2gtk-driver and xvfb)`);
      b = await launchEngine(name, xvfb.display, new URL(server.url).origin);
    });

    after(async () => {
      await b?.quit();
    });

    test("loads the paper preset without console errors, on the renderer the engine offers", async (t) => {
      t.diagnostic(`engine: ${b.version}`);
      const t0 = Date.now();
      await open(b, PAPER);
      const h = await settled(b, (h) => h.preset === "paper", "the three paper runs");
      t.diagnostic(`${name}: ready ${Date.now() - t0} ms after navigating; first frame ${h.first_frame_ms?.toFixed(0)} ms after navigation start`);
      for (const c of CONTROLLERS) t.diagnostic(`${name}: ${c} 30 s run computed in ${h.controllers[c].last_run_ms?.toFixed(1)} ms over ${h.controllers[c].last_run_frames} frames`);
      const gpu = await b.webgpuAdapter();
      const want = gpu === "adapter" ? "webgpu" : "webgl2";
      if (want === "webgl2") t.diagnostic(`${name}: WebGPU not offered (${gpu}), so the app must run on WebGL2`);
      assert.equal(h.backend, want, `the backend (hook: ${h.backend}; WebGPU: ${gpu})`);
      assert.equal(h.arm_view, "wgpu", "the wgpu 3D view draws the arms");
      assert.equal(h.last_error ?? null, null);
      assert.deepEqual(h.errors, []);
      assert.deepEqual(h.banner, [], "no banner for the paper preset");
      const text = await b.execute("var e = document.getElementById('error_text'); return e ? e.textContent : '';");
      assert.equal(text, "", "error box on the page");
      assert.deepEqual(await b.problems(), [], "console errors");
      for (const c of CONTROLLERS) assert.equal(h.controllers[c].status, "finished", `${c} status`);
    });

    test("every controller's E_j equals the CLI's for the paper preset", async () => {
      const h = await b.hook();
      const cli = cliRun(PAPER);
      for (const c of CONTROLLERS) {
        assert.deepEqual(h.controllers[c].e, cli.results[c].mean_abs_error, `${c}: E_j in ${name} = smclab run --url '${PAPER}'`);
      }
      // The paper's ordering, so equal numbers are also the right ones: FTSMC < NFTSMC < SMC.
      for (let j = 0; j < 3; j++) assert.ok(h.controllers.ftsmc.e[j] < h.controllers.nftsmc.e[j] && h.controllers.nftsmc.e[j] < h.controllers.smc.e[j], `ordering on joint ${j + 1}`);
    });

    test("the screenshot shows the three arms and the three controllers in every plot", async () => {
      let h = await b.hook();
      await b.move(640, 715);
      if (h.playing) {
        await b.press("Space");
        h = await waitHook(b, (h) => !h.playing, "pause");
      }
      // t = 0.4 s: the arms are still apart (app.test.mjs).
      await b.press("Home");
      for (let i = 0; i < 4; i++) await b.press("Shift", "ArrowRight");
      await waitHook(b, (h) => Math.abs(h.t - 0.4) < 1e-6, "t = 0.4 s");
      await frames(b);
      h = await b.hook();
      const img = await shot(b, `${name}-1280x720`);
      assert.equal(img.width, VIEWPORT.width);
      assert.equal(img.height, VIEWPORT.height);
      assert.ok(distinctColours(img, [0, 0, img.width, img.height]) > 20, "the page is not blank");
      for (const [c, rgb] of Object.entries(COLOURS)) {
        const n = countHue(img, h.widgets.arm, rgb);
        assert.ok(n > 150, `${c} arm visible in the 3D view: ${n} pixels of its colour`);
      }
      let plots = 0;
      for (const fig of ["theta", "e", "de", "tau", "s"]) {
        const r = h.widgets[`plot:${fig}`];
        assert.ok(r, `plot ${fig} laid out`);
        const vis = [r[0], Math.max(r[1], 0), r[2], Math.min(r[1] + r[3], img.height) - Math.max(r[1], 0)];
        if (vis[3] < 40) continue; // scrolled out of view
        plots++;
        for (const [c, rgb] of Object.entries(COLOURS)) {
          const n = countHue(img, vis, rgb);
          assert.ok(n > 20, `${c} trace visible in plot ${fig}: ${n} pixels`);
        }
      }
      assert.ok(plots >= 3, `${plots} plots on screen`);
    });

    test("typing a gain re-runs only that controller, with the CLI's E_j for the new link", async (t) => {
      const before = (await b.hook()).controllers;
      await clickWidget(b, "text:ftsmc.sigma1");
      await frames(b);
      await b.press("Control", "a");
      await b.type("8");
      await b.press("Enter");
      const h = await settled(b, (h) => h.controllers.ftsmc.version > before.ftsmc.version && h.fragment.includes("ftsmc.sigma1=8"), "the FTSMC re-run");
      t.diagnostic(`${name}: FTSMC re-run ${h.controllers.ftsmc.last_run_ms?.toFixed(1)} ms over ${h.controllers.ftsmc.last_run_frames} frames`);
      assert.equal(h.controllers.smc.version, before.smc.version, "SMC not re-run");
      assert.equal(h.controllers.nftsmc.version, before.nftsmc.version, "NFTSMC not re-run");
      assert.ok(h.scenario_diff.includes("ftsmc.sigma1=8"), `scenario: ${h.scenario_diff}`);
      assert.notDeepEqual(h.controllers.ftsmc.e, before.ftsmc.e, "FTSMC E_j changed");
      assert.deepEqual(h.controllers.ftsmc.e, cliRun(h.fragment).results.ftsmc.mean_abs_error, `FTSMC E_j = smclab run --url '${h.fragment}'`);
      await shot(b, `${name}-after-edit`);
    });

    test("a share link gives every controller the CLI's E_j", async () => {
      await open(b, LINK);
      const h = await settled(b, (h) => h.scenario_diff.includes("ftsmc.alpha=0.75"), "the linked scenario");
      for (const kv of ["t_end=2", "q0=0.2,-0.3,0.1", "smc.c=3", "nftsmc.varpi=2.5", "ftsmc.alpha=0.75", "ftsmc.sigma1=30"]) {
        assert.ok(h.scenario_diff.includes(kv), `${kv} in ${h.scenario_diff}`);
      }
      assert.deepEqual(h.banner, [], "a clean link gives no banner");
      assert.equal(h.fragment, LINK, "the address bar keeps the (canonical) link");
      const cli = cliRun(LINK);
      for (const c of CONTROLLERS) {
        assert.deepEqual(h.controllers[c].e, cli.results[c].mean_abs_error, `${c}: E_j in ${name} = smclab run --url`);
      }
    });

    test("a hostile link: the banner names each rejected key, the rest applies", async () => {
      await open(b, HOSTILE);
      const keys = ["bogus.key", "ftsmc.alpha", "q0"];
      let h = await settled(b, (h) => keys.every((k) => h.banner.some((l) => l.startsWith(`${k}: `))), "the banner");
      assert.ok(h.banner_sources.includes("link"), `banner sources ${h.banner_sources}`);
      assert.ok(h.scenario_diff.includes("smc.c=3") && h.scenario_diff.includes("t_end=2"), `the rest applies: ${h.scenario_diff}`);
      assert.ok(!h.fragment.includes("bogus") && !h.fragment.includes("banana") && !h.fragment.includes("1e400"), `canonical address: ${h.fragment}`);
      await frames(b);
      h = await b.hook();
      assert.ok(h.widgets.banner, "the banner is on screen");
      const img = await shot(b, `${name}-hostile-banner`);
      assert.ok(distinctColours(img, h.widgets.banner) > 3, "the banner is drawn");
      await clickWidget(b, "banner_close");
      await waitHook(b, (h) => h.banner.length === 0 && !h.widgets.banner, "the banner dismissed");
      assert.deepEqual(await b.problems(), [], "console errors");
    });

    test("copy link: copied, or the link in a selectable field where the clipboard is refused", async (t) => {
      await b.move(640, 700);
      await clickWidget(b, "copy_link");
      let h = await waitHook(b, (h) => h.copy_link === "copied" || (h.copy_link ?? "").startsWith("fallback"), "the copy");
      await frames(b);
      h = await b.hook();
      if (h.copy_link === "copied") {
        assert.ok(h.widgets.copy_confirmation, "the confirmation on screen");
        t.diagnostic(`${name}: navigator.clipboard.writeText accepted; reading it back is not checked (WebDriver cannot grant clipboard-read; the Chromium suite reads it)`);
      } else {
        t.diagnostic(`${name}: clipboard refused (${h.copy_link}): the link is shown in a selectable field`);
        assert.ok(h.widgets.copy_fallback, `the selectable fallback field (${h.copy_link})`);
      }
      await shot(b, `${name}-copy-link`);
      assert.deepEqual(await b.problems(), [], "console errors");
    });

    test("WebGPU", async (t) => {
      const gpu = await b.webgpuAdapter();
      if (gpu !== "adapter") {
        t.skip(`${b.version} offers no WebGPU (${gpu}); the app runs on WebGL2 (checked above)`);
        return;
      }
      assert.equal((await b.hook()).backend, "webgpu");
    });

    test("importing a file through the file picker", (t) => {
      t.skip(`WebDriver cannot answer the file chooser that the app's Import button opens (no file-chooser hook as playwright has); the picker is tested in Chromium (share.test.mjs), the import itself by a drop below`);
    });

    test("a file dropped on the window is imported; its bad value is reported in the banner", async () => {
      // The import path behind the picker, fed by a drop event carrying a File (the engine's own
      // DataTransfer, File and FileReader).
      const drop = (text, file) =>
        b.execute(
          "var d = new DataTransfer(); d.items.add(new File([arguments[0]], arguments[1], { type: 'application/json' }));" +
            " var c = document.getElementById('the_canvas_id');" +
            " ['dragenter', 'dragover', 'drop'].forEach(function (t) { c.dispatchEvent(new DragEvent(t, { dataTransfer: d, bubbles: true, cancelable: true })); });",
          [text, file],
        );
      await drop(JSON.stringify({ t_end: 1.5, smc: { xi: 0.02 }, ftsmc: { sigma2: "banana" } }), "scenario.json");
      const h = await settled(b, (h) => h.banner_sources.includes("import") && h.fragment.includes("smc.xi=0.02"), "the dropped scenario");
      assert.ok(h.banner.some((l) => l.startsWith("ftsmc.sigma2: ")), h.banner.join("\n"));
      assert.ok(h.fragment.includes("t_end=1.5"), `the rest of the file applies: ${h.fragment}`);
      assert.deepEqual(h.controllers.smc.e, cliRun(h.fragment).results.smc.mean_abs_error, "SMC E_j = the CLI's for the imported scenario");
      await drop(JSON.stringify({ schema: 1, presets: [{ name: "dropped", scenario: { preset: "paper", smc: { c: 5 } } }] }), "presets.json");
      await waitHook(b, (h) => h.saved_presets.includes("dropped"), "the dropped presets file");
      assert.deepEqual(await b.problems(), [], "console errors");
    });

    test("without WebGL the page shows a message, never a blank page", async (t) => {
      if (!b.setPref) {
        t.skip(`${b.version}: MiniBrowser under automation ignores WebKitSettings (enable-webgl), so WebGL cannot be switched off here; checked in Firefox`);
        return;
      }
      await b.setPref("webgl.disabled", true);
      try {
        await open(b, PAPER);
        const t0 = Date.now();
        let text = "";
        while (Date.now() - t0 < 60_000) {
          text = await b.execute("var e = document.getElementById('error_text'); return e && getComputedStyle(e).display !== 'none' ? e.textContent : '';");
          if (text) break;
          await sleep(200);
        }
        t.diagnostic(`${name} without WebGL: "${text}"`);
        // The user-facing message (platform/web.rs): what happened, what to try, the detail last.
        assert.match(text, /could not start its graphics/, "the error box says what failed");
        assert.match(text, /Try the WebGL2 renderer/, "and offers the other renderer");
        assert.match(text, /Details: .*webgl2 not available/, "with the technical detail last");
        await shot(b, `${name}-no-webgl`);
      } finally {
        await b.setPref("webgl.disabled", false);
      }
    });
  });
}
