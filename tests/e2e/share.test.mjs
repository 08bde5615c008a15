// Browser tests of share links, presets, saved work, import/export and bad input (issue 4), in
// WebGPU and WebGL2 modes. Run by scripts/test-web.sh (which builds dist/ and the CLI); alone:
// `node --test tests/e2e/share.test.mjs` after `trunk build --release` and
// `cargo build --release -p smclab-cli`. The CLI is found at $SMCLAB_CLI, else
// ${CARGO_TARGET_DIR:-target}/release/smclab. Screenshots go to tests/e2e/out/.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { serveApp, openPage, hook, waitHook, centre, decodePng, distinctColours, click, settled, frames, CLI, cliRun, OUT, shot } from "./lib.mjs";

const modes = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean);

let app = null;
let baseUrl = null;

before(async () => {
  assert.ok(fs.existsSync(CLI), `the smclab CLI is missing at ${CLI}: run \`cargo build --release -p smclab-cli\` (or set SMCLAB_CLI)`);
  app = await serveApp();
  baseUrl = app.url;
});

after(() => app?.close());

const historyLength = (page) => page.evaluate(() => history.length);

for (const mode of modes) {
  describe(`share links, presets and saved work in ${mode} mode`, { timeout: 900_000 }, () => {
    let browser, page;
    const problems = [];

    before(async () => {
      ({ browser, page } = await openPage(mode, problems));
      await browser.context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(baseUrl).origin });
    });

    after(async () => {
      await browser?.close();
    });

    test("saved data of format 0 is migrated; unreadable data is backed up and reported", async () => {
      await page.goto(baseUrl, { waitUntil: "load" });
      await settled(page, () => true, "first start");
      const v0 = JSON.stringify({
        last_link: "v=1&preset=paper&t_end=2&smc.c=3",
        presets: { "old one": "v=1&preset=chattering&smc.sigma=30", broken: "v=1&ftsmc.alpha=banana&nftsmc.varpi=3" },
      });
      await page.evaluate((v0) => {
        localStorage.clear();
        localStorage.setItem("smclab", v0);
      }, v0);
      await page.goto(baseUrl, { waitUntil: "load" });
      let h = await settled(page, (h) => h.banner.length > 0, "the migration notes");
      assert.ok(h.banner.some((l) => l.includes("migrated from format 0")), h.banner.join("\n"));
      assert.ok(h.banner.some((l) => l.includes("preset 'broken': ftsmc.alpha")), h.banner.join("\n"));
      assert.deepEqual(h.saved_presets, ["broken", "old one"]);
      assert.ok(h.scenario_diff.includes("smc.c=3") && h.scenario_diff.includes("t_end=2"), `restored last scenario: ${h.scenario_diff}`);
      const stored = await page.evaluate(() => ({ v1: localStorage.getItem("smclab.saved"), v0: localStorage.getItem("smclab"), b: localStorage.getItem("smclab.backup.1") }));
      assert.equal(JSON.parse(stored.v1).schema, 1);
      assert.equal(stored.v0, null, "the old key is moved");
      assert.equal(stored.b, v0, "the original is kept under a backup key");
      await shot(page, `${mode}-share-migrated`);

      // Unreadable data: kept under the next backup key, reported, nothing else breaks.
      await page.evaluate(() => localStorage.setItem("smclab.saved", '{"schema": 1, "presets": 5'));
      await page.goto(baseUrl, { waitUntil: "load" });
      h = await settled(page, (h) => h.banner.length > 0, "the unreadable-data note");
      assert.ok(h.banner.some((l) => l.includes("could not be read") && l.includes("smclab.backup.2")), h.banner.join("\n"));
      assert.equal(await page.evaluate(() => localStorage.getItem("smclab.backup.2")), '{"schema": 1, "presets": 5');
      assert.deepEqual(h.saved_presets, []);
      await click(page, "banner_close");
      await waitHook(page, (h) => h.banner.length === 0, "the banner dismissed");
    });

    test("a link with non-default gains shows them and gives the CLI's E_j digit for digit", async () => {
      const frag = "v=1&preset=paper&t_end=2&q0=0.2,-0.3,0.1&smc.c=3&nftsmc.varpi=2.5&ftsmc.alpha=0.75&ftsmc.sigma1=30";
      await page.goto(`${baseUrl}#${frag}`, { waitUntil: "load" });
      const h = await settled(page, (h) => h.scenario_diff.includes("ftsmc.alpha=0.75"), "the linked scenario");
      for (const kv of ["t_end=2", "q0=0.2,-0.3,0.1", "smc.c=3", "nftsmc.varpi=2.5", "ftsmc.alpha=0.75", "ftsmc.sigma1=30"]) {
        assert.ok(h.scenario_diff.includes(kv), `${kv} in ${h.scenario_diff}`);
      }
      assert.deepEqual(h.errors, []);
      assert.deepEqual(h.banner, [], "a clean link gives no banner");
      assert.equal(h.fragment, frag, "the address bar keeps the (canonical) link");
      const cli = cliRun(frag);
      assert.equal(cli.fragment, frag);
      for (const c of ["smc", "nftsmc", "ftsmc"]) {
        assert.deepEqual(h.controllers[c].e, cli.results[c].mean_abs_error, `${c}: E_j in the browser = smclab run --url`);
      }
      await shot(page, `${mode}-share-link`);
    });

    test("a link's view keys open that view; a link change applies another; the CLI ignores them", async () => {
      const scn = "v=1&preset=paper&t_end=2&smc.c=3";
      const view = "view.figures=theta,tau&view.joints=2,3&view.log_e=1&view.t=1.25";
      const before = (await hook(page))?.fragment ?? scn; // restored at the end for the tests after
      await page.goto(`${baseUrl}#${scn}&${view}`, { waitUntil: "load" });
      // (The widgets are listed from the frame that draws: one after the view is applied.)
      let h = await settled(page, (h) => h.view_link === view && h.widgets["plot:tau"] && !h.widgets["plot:e"], "the link's view");
      assert.equal(h.fragment, `${scn}&${view}`, "the address bar keeps the view");
      assert.equal(h.t, 1.25);
      assert.equal(h.playing, false, "paused at the link's time");
      assert.deepEqual(h.banner, [], "a clean view gives no banner");
      assert.ok(h.widgets["plot:theta"] && h.widgets["plot:tau"], "Figs. 2 and 5 are drawn");
      assert.ok(!h.widgets["plot:e"] && !h.widgets["plot:de"] && !h.widgets["plot:s"], `only the link's figures: ${Object.keys(h.widgets).filter((k) => k.startsWith("plot:"))}`);
      // The CLI runs the same scenario, with or without the view keys.
      assert.deepEqual(cliRun(h.fragment).results, cliRun(scn).results);
      // A same-document change of the link (typed, back/forward) applies its view too, and a bad
      // view key is named in the banner while the rest applies.
      await page.evaluate((f) => { location.hash = f; }, `#${scn}&view.joints=3&view.figures=e,bode`);
      h = await settled(page, (h) => h.view_link === "view.joints=3" && h.widgets["plot:e"], "the changed link's view");
      assert.ok(h.banner.some((l) => l.startsWith("view.figures: unknown figure 'bode'")), h.banner.join("\n"));
      assert.equal(h.playing, true, "no time in the link: playing");
      assert.ok(h.widgets["plot:theta"] && h.widgets["plot:e"], "the default figures are back (Fig. 3 again)");
      await shot(page, `${mode}-share-view`);
      await click(page, "banner_close");
      await waitHook(page, (h) => h.banner.length === 0, "the banner dismissed");
      // Back to the scenario before and the default view for the tests that follow.
      await page.evaluate((f) => { location.hash = f; }, `#${before}`);
      await settled(page, (h) => h.view_link === "" && h.fragment === before, "the default view");
    });

    test("dragging a slider rewrites the fragment without adding history entries", async () => {
      let h = await hook(page);
      const len0 = await historyLength(page);
      const pushes0 = h.history_pushes;
      const replaces0 = h.history_replaces;
      const s = centre(h, "slider:ftsmc.mu1");
      const r = s.rect;
      await page.mouse.move(640, 700);
      await page.mouse.move(r[0] + 6, s.y);
      const tDrag = Date.now();
      await page.mouse.down();
      for (let i = 1; i <= 20; i++) {
        await page.mouse.move(r[0] + 6 + (r[2] * 0.6 * i) / 20, s.y);
        await page.waitForTimeout(25);
      }
      await page.mouse.up();
      const dragMs = Date.now() - tDrag;
      h = await settled(page, (h) => h.fragment.includes("ftsmc.mu1="), "the fragment after the drag");
      const hash = await page.evaluate(() => location.hash);
      assert.equal(hash, `#${h.fragment}`);
      assert.ok(h.scenario_diff.some((kv) => h.fragment.includes(kv)), "fragment carries the scenario");
      assert.equal(await historyLength(page), len0, "history.length unchanged by the drag");
      assert.equal(h.history_pushes, pushes0, "no pushState while dragging");
      // Debounced: a replacement only after 300 ms without change (the software renderer may
      // draw only a few frames per second, so the bound is by time, not by moves).
      const replaced = h.history_replaces - replaces0;
      assert.ok(replaced >= 1 && replaced <= Math.floor(dragMs / 300) + 2 && replaced < 20, `debounced: ${replaced} replaceState calls for a 20-step drag of ${dragMs} ms`);
      // The link still reproduces the CLI's numbers.
      const cli = cliRun(h.fragment);
      assert.deepEqual(h.controllers.ftsmc.e, cli.results.ftsmc.mean_abs_error);
    });

    test("choosing a preset pushes one entry; back and forward move between them", async () => {
      let h = await hook(page);
      const dragged = h.fragment;
      const len0 = await historyLength(page);
      await click(page, "presets_open");
      h = await waitHook(page, (h) => h.presets_open && h.widgets["preset:chattering"], "the presets window");
      await shot(page, `${mode}-share-presets`);
      await click(page, "preset:chattering");
      h = await settled(page, (h) => h.preset === "chattering", "the chattering preset");
      assert.equal(h.fragment, "v=1&preset=chattering");
      assert.equal(await historyLength(page), len0 + 1, "one history entry");
      assert.equal(h.preset_title.length > 0, true);
      const cli = cliRun(h.fragment);
      assert.deepEqual(h.controllers.smc.e, cli.results.smc.mean_abs_error);
      await page.goBack();
      h = await settled(page, (h) => h.fragment === dragged && h.preset === "paper", "back to the dragged scenario");
      assert.ok(h.scenario_diff.includes("ftsmc.alpha=0.75"));
      await page.goForward();
      h = await settled(page, (h) => h.preset === "chattering", "forward to chattering");
      await page.goBack();
      await settled(page, (h) => h.fragment === dragged, "back again");
    });

    test("a reload restores the state; saved presets and the last scenario survive", async () => {
      let h = await hook(page);
      const frag = h.fragment;
      const e = h.controllers.ftsmc.e;
      await page.reload({ waitUntil: "load" });
      h = await settled(page, (h) => h.fragment === frag, "the reloaded link");
      assert.deepEqual(h.controllers.ftsmc.e, e);

      // Save it as a named preset.
      if (!h.presets_open) await click(page, "presets_open");
      h = await waitHook(page, (h) => h.widgets.save_name, "the save field");
      await click(page, "save_name");
      await frames(page);
      await page.keyboard.type("my tuned gains");
      await frames(page);
      await click(page, "save_preset");
      h = await waitHook(page, (h) => h.saved_presets.includes("my tuned gains"), "the saved preset");
      // Rename it.
      const i = h.saved_presets.indexOf("my tuned gains");
      await click(page, `saved:${i}:rename`);
      await waitHook(page, (h) => h.widgets[`saved:${i}:name`], "the rename field");
      await click(page, `saved:${i}:name`);
      await frames(page);
      await page.keyboard.press("Control+A");
      await page.keyboard.type("renamed gains");
      await frames(page);
      await click(page, `saved:${i}:ok`);
      h = await waitHook(page, (h) => h.saved_presets.includes("renamed gains") && !h.saved_presets.includes("my tuned gains"), "the renamed preset");

      // A page opened without a link restores the last scenario and the presets.
      await page.goto(baseUrl, { waitUntil: "load" });
      h = await settled(page, (h) => h.frame > 2, "the app without a link");
      assert.equal(h.fragment, frag, "the last scenario is back (and in the address bar)");
      assert.deepEqual(h.controllers.ftsmc.e, e);
      assert.ok(h.saved_presets.includes("renamed gains"), `${h.saved_presets}`);
      // A link wins over the stored state.
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=1.5`, { waitUntil: "load" });
      h = await settled(page, (h) => h.t_end === 1.5, "the link over the stored state");
      assert.equal(h.fragment, "v=1&preset=paper&t_end=1.5");
      // Load the saved preset: a deliberate action (one history entry).
      if (!h.presets_open) await click(page, "presets_open");
      h = await waitHook(page, (h) => h.widgets[`saved:${h.saved_presets.indexOf("renamed gains")}:load`], "the saved list");
      const len0 = await historyLength(page);
      await click(page, `saved:${h.saved_presets.indexOf("renamed gains")}:load`);
      h = await settled(page, (h) => h.fragment === frag, "the saved preset loaded");
      assert.equal(await historyLength(page), len0 + 1);
      // Delete it.
      await click(page, `saved:${h.saved_presets.indexOf("renamed gains")}:delete`);
      h = await waitHook(page, (h) => !h.saved_presets.includes("renamed gains"), "the preset deleted");
      const stored = JSON.parse(await page.evaluate(() => localStorage.getItem("smclab.saved")));
      assert.ok(!stored.presets.some((p) => p.name === "renamed gains"));
      await click(page, "presets_open");
      await waitHook(page, (h) => !h.presets_open, "the presets window closed");
    });

    test("copy link copies the link and confirms it on screen", async () => {
      let h = await hook(page);
      await page.mouse.move(640, 700);
      await click(page, "copy_link");
      h = await waitHook(page, (h) => h.copy_link === "copied" || (h.copy_link ?? "").startsWith("fallback"), "the copy");
      await page.waitForTimeout(150);
      h = await hook(page);
      if (h.copy_link === "copied") {
        assert.ok(h.widgets.copy_confirmation, "confirmation on screen");
        const text = await page.evaluate(() => navigator.clipboard.readText());
        assert.equal(text, h.link);
        assert.ok(h.link.endsWith(`#${h.fragment}`));
      } else {
        assert.ok(h.widgets.copy_fallback, `the selectable fallback field (${h.copy_link})`);
      }
      await shot(page, `${mode}-share-copied`);
    });

    test("hostile fragments: a banner names every rejection, the rest applies, no panic, still interactive", async () => {
      const cases = [
        ["v=1&preset=paper&t_end=2&bogus.key=1&smc.c=3", ["bogus.key"]],
        ["v=1&preset=paper&t_end=2&ftsmc.alpha=banana&smc.c=3", ["ftsmc.alpha"]],
        ["v=1&preset=paper&t_end=2&q0=1e400&smc.c=3", ["q0"]],
        ["v=1&preset=paper&t_end=2&ftsmc.sigma1=-5&smc.c=3", ["ftsmc.sigma1"]],
        ["v=1&preset=paper&t_end=2&smc.c=3&ftsmc.mu1=%zz&nftsmc.xi=%E2%82", ["ftsmc.mu1", "nftsmc.xi"]],
        ["v=1&preset=paper&t_end=2&smc.c=3&ftsmc.alph", ["ftsmc.alph"]],
        ["v=1&preset=nosuch&t_end=2&smc.c=3", ["preset"]],
        [`v=1&t_end=2&smc.c=3&${"junk&".repeat(20)}${"x".repeat(100_000)}`, ["fragment"]],
      ];
      for (const [i, [frag, keys]] of cases.entries()) {
        // A fragment navigation (same document: hashchange), and for two of them a fresh load.
        const fresh = i === 0 || i === cases.length - 1;
        const t0 = Date.now();
        if (fresh) await page.goto(`${baseUrl}#${frag}`, { waitUntil: "load" });
        else await page.evaluate((f) => (location.hash = f), frag);
        const h = await settled(page, (h) => h.banner.length > 0 && h.banner_sources.includes("link") && keys.every((k) => h.banner.some((l) => l.startsWith(`${k}: `))), `the banner for case ${i}`);
        assert.ok(Date.now() - t0 < 60_000, "no freeze");
        if (i < cases.length - 1) assert.ok(h.scenario_diff.includes("smc.c=3"), `case ${i}: the rest applies (${h.scenario_diff})`);
        assert.ok(h.widgets.banner, "the banner is on screen");
        assert.equal(h.panic ?? null, null);
        assert.ok(!h.fragment.includes("bogus") && !h.fragment.includes("banana") && h.fragment.length < 2000, `case ${i}: the address bar is made canonical: ${h.fragment.slice(0, 200)}`);
        if (i === 1) await shot(page, `${mode}-share-banner`);
        if (i === cases.length - 1) await shot(page, `${mode}-share-banner-junk`);
      }
      // Still interactive: playback toggles, the banner can be dismissed.
      let h = await hook(page);
      const playing = h.playing;
      await page.mouse.move(640, 700);
      await page.keyboard.press("Space");
      h = await waitHook(page, (h) => h.playing !== playing, "space toggles playback");
      await click(page, "banner_close");
      h = await waitHook(page, (h) => h.banner.length === 0 && !h.widgets.banner, "the banner dismissed");
      const text = await page.evaluate(() => document.getElementById("error_text")?.textContent ?? "");
      assert.equal(text, "", "no error box");
      assert.deepEqual(problems, []);
    });

    test("a diverged run is reported with its time and reason, as the CLI reports it", async () => {
      const frag = "v=1&preset=paper&t_end=2&integrator=euler&dt=0.05&smc.c=1000";
      await page.goto(`${baseUrl}#${frag}`, { waitUntil: "load" });
      const h = await settled(page, (h) => h.controllers.smc.status === "diverged", "the SMC divergence");
      const cli = cliRun(frag);
      assert.equal(h.controllers.smc.diverged_t, cli.results.smc.diverged_at);
      assert.equal(h.controllers.smc.diverged_reason, cli.results.smc.diverged_reason);
      assert.equal(h.controllers.ftsmc.status, "finished");
      assert.equal(h.panic ?? null, null);
      await shot(page, `${mode}-share-diverged`);
    });

    test("exports: the CSV equals smclab run --trace, the JSON imports back, the PNG shows the window", async () => {
      const frag = "v=1&preset=paper&t_end=1&smc.sigma=25&ftsmc.alpha=0.7";
      await page.goto(`${baseUrl}#${frag}`, { waitUntil: "load" });
      let h = await settled(page, (h) => h.fragment === frag, "the export scenario");
      const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "smclab-export-"));
      await shot(page, `${mode}-share-before-export`);
      const download = async (name) => {
        const [d] = await Promise.all([
          page.waitForEvent("download", { timeout: 60_000 }).catch(async (e) => {
            const x = await hook(page);
            throw new Error(`no download after clicking ${name}: ${e.message}; status ${x.status}; widget ${JSON.stringify(x.widgets[name])}; busy ${x.busy}`);
          }),
          click(page, name),
        ]);
        return d;
      };
      try {
        const csv = await download("export_csv");
        assert.equal(csv.suggestedFilename(), "smclab-trace.csv");
        const got = path.join(tmp, "app.csv");
        await csv.saveAs(got);
        const want = path.join(tmp, "cli.csv");
        cliRun(frag, ["--trace", want]);
        const a = fs.readFileSync(got, "utf8");
        const b = fs.readFileSync(want, "utf8");
        assert.ok(b.split("\n").length > 3000, "three runs of 1001 samples");
        assert.ok(a === b, `the exported CSV equals smclab run --trace (${a.length} vs ${b.length} bytes)`);

        const json = await download("export_json");
        const jfile = path.join(tmp, json.suggestedFilename());
        await json.saveAs(jfile);
        const scn = JSON.parse(fs.readFileSync(jfile, "utf8"));
        assert.ok(["0.7", "[0.7,0.7,0.7]"].includes(JSON.stringify(scn.ftsmc.alpha)), `α in the JSON: ${JSON.stringify(scn.ftsmc.alpha)}`);
        assert.equal(scn.t_end, 1);

        // PNG: the whole window, the plots or the 3D view (a menu), compressed.
        const pngOf = async (part) => {
          await click(page, "export_png");
          await waitHook(page, (x) => x.widgets[`png:${part}`], "the PNG menu");
          return download(`png:${part}`);
        };
        const png = await pngOf("window");
        assert.equal(png.suggestedFilename(), "smclab.png");
        const pfile = path.join(OUT, `${mode}-share-export.png`);
        await png.saveAs(pfile);
        const bytes = fs.readFileSync(pfile);
        const img = decodePng(bytes);
        const vp = page.viewportSize();
        assert.ok(Math.abs(img.width - vp.width) <= 2 && Math.abs(img.height - vp.height) <= 2, `PNG ${img.width}×${img.height} for a ${vp.width}×${vp.height} page`);
        assert.ok(bytes.length < (img.width * img.height * 4) / 4, `compressed: ${bytes.length} bytes for ${img.width}×${img.height} (it was 3.5 MB uncompressed)`);
        h = await hook(page);
        assert.ok(distinctColours(img, h.widgets.arm) > 8, "the 3D view is in the PNG");
        assert.ok(distinctColours(img, h.widgets["plot:e"] ?? h.widgets["plot:theta"]) > 4, "a plot is in the PNG");
        for (const [part, widget] of [["plots", "plots"], ["arm", "arm"]]) {
          const d = await pngOf(part);
          assert.equal(d.suggestedFilename(), `smclab-${part}.png`);
          const f = path.join(OUT, `${mode}-share-export-${part}.png`);
          await d.saveAs(f);
          const pi = decodePng(fs.readFileSync(f));
          const r = (await hook(page)).widgets[widget];
          assert.ok(Math.abs(pi.width - r[2]) <= 2 && Math.abs(pi.height - r[3]) <= 2, `the ${part} PNG ${pi.width}×${pi.height} is its ${r[2]}×${r[3]} area`);
          assert.ok(distinctColours(pi, [0, 0, pi.width, pi.height]) > 8, `the ${part} PNG shows it`);
        }

        // Import: change something, then open the exported JSON with a bad key added.
        scn.ftsmc.sigma2 = "banana";
        scn.smc.xi = 0.02;
        const ifile = path.join(tmp, "import.json");
        fs.writeFileSync(ifile, JSON.stringify(scn));
        const len0 = await historyLength(page);
        const [chooser] = await Promise.all([page.waitForEvent("filechooser"), click(page, "import")]);
        await chooser.setFiles(ifile);
        h = await settled(page, (h) => h.banner_sources.includes("import") && h.fragment.includes("smc.xi=0.02"), "the imported file");
        assert.ok(h.banner.some((l) => l.startsWith("ftsmc.sigma2: ")), h.banner.join("\n"));
        assert.ok(h.fragment.includes("ftsmc.alpha=0.7"), "the rest of the file applies");
        assert.equal(await historyLength(page), len0 + 1, "loading a file is one history entry");
        await shot(page, `${mode}-share-imported`);

        // Drag and drop of a presets file onto the canvas.
        const bundle = JSON.stringify({ schema: 1, presets: [{ name: "dropped", scenario: { preset: "paper", smc: { c: 5 } } }] });
        const dt = await page.evaluateHandle((text) => {
          const d = new DataTransfer();
          d.items.add(new File([text], "presets.json", { type: "application/json" }));
          return d;
        }, bundle);
        await page.dispatchEvent("#the_canvas_id", "dragenter", { dataTransfer: dt });
        await page.dispatchEvent("#the_canvas_id", "dragover", { dataTransfer: dt });
        await page.dispatchEvent("#the_canvas_id", "drop", { dataTransfer: dt });
        h = await waitHook(page, (h) => h.saved_presets.includes("dropped"), "the dropped presets file");
      } finally {
        fs.rmSync(tmp, { recursive: true, force: true });
      }
      assert.deepEqual(problems, []);
    });

    test("a link beyond the paper (sensor noise, a 5 ms digital controller, a torque limit) gives the CLI's E_j bit for bit", async () => {
      const frag = "v=1&preset=paper&t_end=2&actuator.tau_max=60&control.sample_time=0.005&noise.theta=0.0001&noise.theta_dot=0.01&noise.seed=7";
      await page.goto(`${baseUrl}#${frag}`, { waitUntil: "load" });
      const h = await settled(page, (h) => h.scenario_diff.includes("noise.seed=7"), "the linked scenario");
      assert.deepEqual(h.errors, []);
      assert.deepEqual(h.banner, [], "a clean link gives no banner");
      const cli = cliRun(frag);
      assert.equal(cli.fragment, frag);
      for (const c of ["smc", "nftsmc", "ftsmc"]) {
        assert.deepEqual(h.controllers[c].e, cli.results[c].mean_abs_error, `${c}: E_j in the browser = smclab run --url, with noise, sampling and a torque limit`);
      }
      // The noise is seeded: another seed, another run.
      const other = cliRun(frag.replace("noise.seed=7", "noise.seed=8"));
      assert.notDeepEqual(other.results.ftsmc.mean_abs_error, cli.results.ftsmc.mean_abs_error);
    });
  });
}
