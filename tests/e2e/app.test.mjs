// Browser end-to-end tests of the built tuner (dist/), in WebGPU and WebGL2 modes.
// Run by scripts/test-web.sh; alone: `node --test tests/e2e/` after `trunk build --release`
// (or with SMCLAB_URL pointing at a running server). Screenshots go to tests/e2e/out/.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { serveApp, openPage, hook, waitHook, centre, click, reveal, countHue, distinctColours, meanLuminance, shot } from "./lib.mjs";

// The controllers' colours (crates/app/src/colors.rs).
const COLOURS = { smc: [240, 120, 20], nftsmc: [40, 120, 230], ftsmc: [30, 175, 70] };

const modes = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean);

let app = null;
let baseUrl = null;

before(async () => {
  app = await serveApp();
  baseUrl = app.url;
});

after(() => app?.close());

/** Moves the mouse out of the way (no tooltips over the next target), lets a few frames
 *  render so widget rectangles are current, and returns the hook. */
async function settled(page) {
  await page.mouse.move(640, 715);
  await page.waitForTimeout(250);
  await page.mouse.move(641, 715);
  await page.waitForTimeout(250);
  return hook(page);
}

/** *Reset all* (scrolled into view): the tests after it see the paper's scenario, not the
 *  gains the drags before them left (whose values depend on the sliders' widths). */
async function resetAll(page) {
  await reveal(page, "reset_all");
  await click(page, "reset_all");
  return waitHook(page, (h) => h.scenario_diff.length === 0 && !h.busy, "the paper's scenario again");
}

for (const mode of modes) {
  describe(`tuner in ${mode} mode`, { timeout: 600_000 }, () => {
    let browser, page;
    const problems = [];

    before(async () => {
      ({ browser, page } = await openPage(mode, problems));
      await page.goto(baseUrl, { waitUntil: "load" });
    });

    after(async () => {
      await browser?.close();
    });

    test("loads, picks the right renderer and computes every run without an error", async (t) => {
      const h = await waitHook(page, (h) => h.ready && !h.busy, "all three runs", 300_000);
      if (h.first_frame_ms != null) t.diagnostic(`${mode}: first frame ${h.first_frame_ms.toFixed(0)} ms after navigation start`);
      for (const c of ["smc", "nftsmc", "ftsmc"]) {
        t.diagnostic(`${mode}: ${c} 30 s run computed in ${h.controllers[c].last_run_ms?.toFixed(1)} ms over ${h.controllers[c].last_run_frames} frames`);
      }
      assert.equal(h.backend, mode, `renderer backend (hook: ${h.backend})`);
      assert.equal(h.last_error ?? null, null);
      assert.deepEqual(problems, []);
      const text = await page.evaluate(() => document.getElementById("error_text")?.textContent ?? "");
      assert.equal(text, "", "error box on the page");
      for (const c of ["smc", "nftsmc", "ftsmc"]) {
        const ch = h.controllers[c];
        assert.equal(ch.status, "finished", `${c} status`);
        assert.ok(ch.e.every((x) => x > 1e-4 && x < 0.1), `${c} E_j in range: ${ch.e}`);
      }
      // The paper's ordering: FTSMC < NFTSMC < SMC on every joint.
      for (let j = 0; j < 3; j++) {
        assert.ok(h.controllers.ftsmc.e[j] < h.controllers.nftsmc.e[j] && h.controllers.nftsmc.e[j] < h.controllers.smc.e[j], `ordering on joint ${j + 1}`);
      }
    });

    test("the screenshot shows the three arms and the three controllers in every plot", async () => {
      await page.keyboard.press("Space"); // pause
      let h = await waitHook(page, (h) => !h.playing, "pause");
      // Home, then 4 × 100 ms: at t = 0.4 s the three arms are still apart (they converge
      // onto the same pose after a few seconds and then overlap).
      await page.keyboard.press("Home");
      for (let i = 0; i < 4; i++) await page.keyboard.press("Shift+ArrowRight");
      h = await waitHook(page, (h) => Math.abs(h.t - 0.4) < 1e-6, "t = 0.4 s");
      await page.waitForTimeout(300);
      h = await hook(page);
      assert.equal(h.arm_view, "wgpu", "the wgpu 3D view draws the arms");
      const scrub = centre(h, "scrubber");
      const img = await shot(page, `${mode}-1280x720`);
      assert.ok(distinctColours(img, [0, 0, 1280, 720]) > 20, "the page is not blank");
      const arm = h.widgets.arm;
      for (const [c, rgb] of Object.entries(COLOURS)) {
        const n = countHue(img, arm, rgb);
        assert.ok(n > 150, `${c} arm visible in the 3D view: ${n} pixels of its colour`);
      }
      for (const fig of ["theta", "e", "de", "tau", "s"]) {
        const r = h.widgets[`plot:${fig}`];
        assert.ok(r, `plot ${fig} on screen`);
        const vis = [r[0], Math.max(r[1], 0), r[2], Math.min(r[1] + r[3], 720) - Math.max(r[1], 0)];
        if (vis[3] < 40) continue; // scrolled out of view
        for (const [c, rgb] of Object.entries(COLOURS)) {
          const n = countHue(img, vis, rgb);
          assert.ok(n > 20, `${c} trace visible in plot ${fig}: ${n} pixels`);
        }
      }
      assert.ok(scrub.rect[2] > 50);
    });

    test("editing a gain re-runs only that controller and changes its metric", async (t) => {
      let h = await hook(page);
      const before = h.controllers;
      // Type a new Σ1 into the FTSMC entry.
      h = await settled(page);
      const field = centre(h, "text:ftsmc.sigma1");
      await page.mouse.click(field.x, field.y);
      await page.keyboard.press("Control+A");
      await page.keyboard.type("8");
      await page.keyboard.press("Enter");
      h = await waitHook(page, (h) => h.controllers.ftsmc.version > before.ftsmc.version && !h.busy, "the FTSMC re-run");
      t.diagnostic(`${mode}: FTSMC re-run ${h.controllers.ftsmc.last_run_ms?.toFixed(1)} ms of computation over ${h.controllers.ftsmc.last_run_frames} frames`);
      assert.equal(h.controllers.smc.version, before.smc.version, "SMC not re-run");
      assert.equal(h.controllers.nftsmc.version, before.nftsmc.version, "NFTSMC not re-run");
      assert.notDeepEqual(h.controllers.ftsmc.e, before.ftsmc.e, "FTSMC E_j changed");
      assert.ok(h.scenario_diff.includes("ftsmc.sigma1=8"), `scenario: ${h.scenario_diff}`);
      assert.ok(h.controllers.ftsmc.last_run_ms > 0);
      await shot(page, `${mode}-after-edit`);

      // An invalid value is reported by name and the last valid runs stay.
      h = await settled(page);
      const alpha = centre(h, "text:ftsmc.alpha");
      await page.mouse.click(alpha.x, alpha.y);
      await page.keyboard.press("Control+A");
      await page.keyboard.type("1.5");
      await page.keyboard.press("Enter");
      h = await waitHook(page, (h) => h.errors.some((e) => e.startsWith("ftsmc.alpha")), "the α error");
      await page.waitForTimeout(300);
      const h2 = await hook(page);
      assert.equal(h2.controllers.ftsmc.status, "finished");
      assert.equal(h2.busy, false, "nothing re-runs for an invalid scenario");
      await shot(page, `${mode}-invalid-alpha`);

      // Reset FTSMC: back to the paper's gains (and its paper E_j).
      const h3 = await settled(page);
      const reset = centre(h3, "reset:ftsmc");
      await page.mouse.click(reset.x, reset.y);
      h = await waitHook(page, (h) => h.errors.length === 0 && !h.busy && h.scenario_diff.length === 0, "the reset");
      for (let j = 0; j < 3; j++) assert.ok(Math.abs(h.controllers.ftsmc.e[j] - before.ftsmc.e[j]) < 1e-12);
    });

    test("dragging a slider changes a displayed metric", async () => {
      let h = await settled(page);
      const v0 = h.controllers.ftsmc.version;
      const e0 = h.controllers.ftsmc.e;
      const s = centre(h, "slider:ftsmc.mu1");
      const r = s.rect;
      await page.mouse.move(r[0] + 8, s.y);
      await page.mouse.down();
      await page.mouse.move(r[0] + r[2] * 0.5, s.y, { steps: 5 });
      await page.mouse.up();
      h = await waitHook(page, (h) => h.controllers.ftsmc.version > v0 && !h.busy, "the FTSMC re-run");
      assert.notDeepEqual(h.controllers.ftsmc.e, e0);
      assert.ok(h.scenario_diff.some((k) => k.startsWith("ftsmc.mu1=")), `${h.scenario_diff}`);
      await shot(page, `${mode}-after-slider`);
    });

    test("a slider drag is one undo step: Ctrl+Z gives back the exact scenario, link and E_j", async () => {
      await waitHook(page, (h) => h.ready && !h.busy && !h.fragment_pending, "the runs", 300_000);
      let h = await settled(page);
      const link0 = h.link, frag0 = h.fragment, diff0 = h.scenario_diff;
      const e0 = Object.fromEntries(["smc", "nftsmc", "ftsmc"].map((c) => [c, h.controllers[c].e]));
      const v0 = h.controllers.ftsmc.version;
      const s = centre(h, "slider:ftsmc.gamma2");
      const r = s.rect;
      await page.mouse.move(r[0] + 8, s.y);
      await page.mouse.down();
      await page.mouse.move(r[0] + r[2] * 0.3, s.y, { steps: 4 });
      await page.mouse.move(r[0] + r[2] * 0.6, s.y, { steps: 4 });
      await page.mouse.up();
      h = await waitHook(page, (h) => h.controllers.ftsmc.version > v0 && !h.busy && !h.fragment_pending, "the FTSMC re-run after the drag");
      assert.notEqual(h.link, link0, "the drag changed the scenario");
      assert.ok(h.can_undo, "undo possible");
      assert.equal(h.undo_what, "edit of ftsmc.gamma2", "the whole drag is one step");
      assert.ok(h.preset_modified && h.preset_changes.some((c) => c.startsWith("ftsmc.gamma2: ")), `${h.preset_changes}`);
      assert.notDeepEqual(h.controllers.ftsmc.e, e0.ftsmc);
      const pushes = h.history_pushes;
      await page.keyboard.press("Control+Z");
      h = await waitHook(page, (h) => h.link === link0 && !h.busy && !h.fragment_pending, "the undone scenario");
      assert.equal(h.fragment, frag0, "the address bar follows the undo");
      assert.equal(h.history_pushes, pushes, "undo replaces the history entry, it pushes none");
      assert.deepEqual(h.scenario_diff, diff0);
      for (const c of ["smc", "nftsmc", "ftsmc"]) assert.deepEqual(h.controllers[c].e, e0[c], `${c} E_j exactly as before`);
      assert.ok(h.can_redo, "redo possible");
      // Redo and undo again by the buttons.
      await click(page, "redo");
      h = await waitHook(page, (h) => h.link !== link0 && !h.busy, "redo");
      await click(page, "undo");
      h = await waitHook(page, (h) => h.link === link0 && !h.busy, "undo by the button");
      for (const c of ["smc", "nftsmc", "ftsmc"]) assert.deepEqual(h.controllers[c].e, e0[c]);
    });

    test("a pinned reference: after an edit Table 2 shows the change, readable at 1280×720 and 1920×1080", async () => {
      await waitHook(page, (h) => h.ready && !h.busy && !h.fragment_pending, "the runs", 300_000);
      let h = await settled(page);
      await click(page, "pin_reference");
      h = await waitHook(page, (h) => h.reference_pinned, "the reference pinned");
      assert.equal(h.reference_runs, 3);
      const ref = h.controllers.ftsmc.e;
      const v0 = h.controllers.ftsmc.version;
      h = await settled(page);
      // Σ1's slider is just below the fold of a 720-pixel screen.
      h = await reveal(page, "slider:ftsmc.sigma1");
      const s = centre(h, "slider:ftsmc.sigma1");
      await page.mouse.move(s.rect[0] + 8, s.y);
      await page.mouse.down();
      await page.mouse.move(s.rect[0] + s.rect[2] * 0.45, s.y, { steps: 5 });
      await page.mouse.up();
      h = await waitHook(page, (h) => h.controllers.ftsmc.version > v0 && !h.busy, "the FTSMC re-run");
      const ft = h.controllers.ftsmc;
      assert.deepEqual(ft.ref_e, ref, "the reference's E_j kept");
      for (let j = 0; j < 3; j++) {
        assert.equal(ft.delta_e[j], ft.e[j] - ref[j], `Δ of joint ${j + 1}`);
        assert.ok(Math.abs(ft.delta_pct_e[j] - (100 * (ft.e[j] - ref[j])) / ref[j]) < 1e-9, `% of joint ${j + 1}`);
      }
      assert.ok(ft.delta_e.some((d) => d !== 0), "FTSMC changed");
      assert.deepEqual(h.controllers.smc.delta_e, [0, 0, 0], "SMC did not re-run: no change");
      for (const [w, hgt] of [[1280, 720], [1920, 1080]]) {
        await page.setViewportSize({ width: w, height: hgt });
        h = await waitHook(page, (h) => h.widgets["metrics_joint:3"] && h.widgets.metrics && h.widgets.metrics[2] > 0, "the metrics table");
        h = await settled(page);
        await shot(page, `${mode}-metrics-reference-${w}x${hgt}`);
        const area = h.widgets.metrics;
        // Scroll the table to FTSMC's rows: the header stays where it was.
        const head0 = h.widgets["metrics_joint:1"];
        await page.mouse.move(area[0] + area[2] / 2, Math.min(area[1] + area[3] - 20, hgt - 20));
        await page.mouse.wheel(0, 400);
        await page.waitForTimeout(400);
        await page.mouse.wheel(0, 1);
        h = await waitHook(page, (x) => x.frame >= h.frame + 2, "frames after the scroll");
        await page.waitForTimeout(300);
        await shot(page, `${mode}-metrics-reference-${w}x${hgt}-scrolled`);
        h = await hook(page);
        assert.deepEqual(h.widgets["metrics_joint:1"], head0, `${w}x${hgt}: the header stays while the rows scroll`);
        for (let j = 1; j <= 3; j++) {
          const c = h.widgets[`metrics_joint:${j}`];
          assert.ok(c[0] >= area[0] - 0.5 && c[0] + c[2] <= area[0] + area[2] + 0.5, `${w}x${hgt}: joint ${j} column ${c} inside the metrics area ${area}`);
          assert.ok(c[0] + c[2] <= w && c[1] >= 0 && c[1] + c[3] <= hgt, `${w}x${hgt}: joint ${j} header on screen`);
        }
      }
      await page.setViewportSize({ width: 1280, height: 720 });
      // A new horizon drops it, with a notice.
      h = await settled(page);
      const tEnd = centre(h, "text:t_end");
      await page.mouse.click(tEnd.x, tEnd.y);
      await page.keyboard.press("Control+A");
      await page.keyboard.type("20");
      await page.keyboard.press("Enter");
      h = await waitHook(page, (h) => h.t_end === 20 && !h.reference_pinned, "the reference dropped");
      assert.match(h.reference_notice, /horizon/);
      // Undo the horizon (and the Σ1 drag) for the tests that follow.
      await page.mouse.move(640, 715);
      await page.keyboard.press("Control+Z");
      await page.keyboard.press("Control+Z");
      await waitHook(page, (h) => h.t_end === 30 && !h.busy && !h.fragment_pending, "back to 30 s");
    });

    test("keyboard playback: space plays, arrows step, and the arms move", async (t) => {
      let h = await hook(page);
      if (h.playing) {
        await page.keyboard.press("Space");
        h = await waitHook(page, (h) => !h.playing, "pause");
      }
      const t0 = h.t;
      await page.keyboard.press("ArrowRight");
      h = await waitHook(page, (h) => Math.abs(h.t - (t0 + 0.01)) < 1e-9 || h.t > t0, "a step");
      assert.ok(Math.abs(h.t - Math.min(t0 + 0.01, h.t_end)) < 1e-6, `stepped to ${h.t} from ${t0}`);
      const ee0 = h.controllers.ftsmc.ee;
      const tA = h.t;
      await page.keyboard.press("Space");
      await waitHook(page, (h) => h.playing, "play");
      await page.waitForTimeout(1500);
      h = await hook(page);
      if (h.fps != null) t.diagnostic(`${mode}: ${h.fps.toFixed(1)} frames/s while playing (software rendering)`);
      assert.ok(h.t !== tA, "playback time moved");
      const ee1 = h.controllers.ftsmc.ee;
      const moved = Math.hypot(ee1[0] - ee0[0], ee1[1] - ee0[1], ee1[2] - ee0[2]);
      assert.ok(moved > 1e-4, `the FTSMC end effector moved ${moved} m`);
      const img = await shot(page, `${mode}-playing`);
      // Once converged the arms overlap: the last drawn (FTSMC) must show.
      assert.ok(countHue(img, h.widgets.arm, COLOURS.ftsmc) > 150, "FTSMC arm visible while playing");
    });

    test("phone width, light theme and presentation mode render without errors", async () => {
      await resetAll(page);
      let h = await settled(page);
      const theme = centre(h, "theme");
      const dark = await shot(page, `${mode}-dark`);
      await page.mouse.click(theme.x, theme.y);
      h = await waitHook(page, (h) => h.theme === "light", "light theme");
      // The plots' panel background really turns light (frames are slow on a loaded machine
      // with software rendering: poll for a few seconds).
      const r = h.widgets["plot:theta"];
      const lumDark = meanLuminance(dark, r);
      let lumLight = 0;
      for (let i = 0; i < 20 && !(lumLight > lumDark + 60 && lumLight > 150); i++) {
        await page.waitForTimeout(300);
        await page.mouse.move(640 + (i % 2), 715);
        lumLight = meanLuminance(await shot(page, `${mode}-light`), r);
      }
      assert.ok(lumLight > lumDark + 60 && lumLight > 150, `light theme drawn: luminance ${lumDark.toFixed(0)} -> ${lumLight.toFixed(0)}`);
      const pres = centre(h, "presentation");
      await page.mouse.click(pres.x, pres.y);
      h = await waitHook(page, (h) => h.presentation, "presentation mode");
      await page.waitForTimeout(300);
      await shot(page, `${mode}-presentation`);
      h = await settled(page);
      const pres2 = centre(h, "presentation");
      await page.mouse.click(pres2.x, pres2.y);
      await waitHook(page, (h) => !h.presentation, "presentation off");
      await page.setViewportSize({ width: 390, height: 844 });
      if ((await hook(page)).playing) {
        await page.keyboard.press("Space");
        await waitHook(page, (h) => !h.playing, "pause");
      }
      await page.keyboard.press("Home");
      for (let i = 0; i < 4; i++) await page.keyboard.press("Shift+ArrowRight");
      await waitHook(page, (h) => Math.abs(h.t - 0.4) < 1e-6, "t = 0.4 s");
      await page.waitForTimeout(800);
      const img = await shot(page, `${mode}-phone`);
      h = await hook(page);
      assert.ok(h.widgets.arm[2] <= 390, "the arm view fits the phone width");
      // From this viewpoint one arm may hide behind the others: at least two colours show.
      let arms = 0;
      for (const rgb of Object.values(COLOURS)) arms += countHue(img, h.widgets.arm, rgb) > 50 ? 1 : 0;
      assert.ok(arms >= 2, `arms on the phone layout: ${arms} colours`);
      const theta = h.widgets["plot:theta"];
      assert.ok(theta && theta[0] >= 0 && theta[0] + theta[2] <= 391, "Fig. 2 fits the phone width");
      assert.ok(countHue(img, theta, COLOURS.ftsmc) > 20, "FTSMC trace in Fig. 2 on the phone");
      assert.deepEqual(problems, []);
      assert.equal((await hook(page)).last_error ?? null, null);
    });

    test("phone: a one-finger swipe over a plot scrolls the page and leaves its axes; a tapped plot pans", async (t) => {
      // Still 390×844 from the test before. Touch events as a phone sends them (CDP).
      const cdp = await page.context().newCDPSession(page);
      await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: true, maxTouchPoints: 2 });
      const touch = (type, x, y) => cdp.send("Input.dispatchTouchEvent", { type, touchPoints: type === "touchEnd" ? [] : [{ x, y }] });
      const swipe = async (x0, y0, x1, y1) => {
        await touch("touchStart", x0, y0);
        for (let k = 1; k <= 12; k++) {
          await touch("touchMove", x0 + ((x1 - x0) * k) / 12, y0 + ((y1 - y0) * k) / 12);
          await page.waitForTimeout(30);
        }
        await touch("touchEnd");
        await page.waitForTimeout(600);
        return settled(page);
      };
      let h = await settled(page);
      // A phone has no mouse: the one the tests before used leaves the page (eframe's
      // PointerGone). The swipe is then the page's first touch.
      await page.dispatchEvent("canvas", "mouseleave");
      await page.waitForTimeout(300);
      h = await settled(page);
      const r0 = h.widgets["plot:theta"];
      assert.ok(r0 && r0[1] + r0[3] < 844 && r0[1] > 0, `Fig. 2 on screen: ${r0}`);
      const b0 = h.plots.drawn["theta:1"].bounds;
      h = await swipe(r0[0] + r0[2] / 2, r0[1] + r0[3] / 2, r0[0] + r0[2] / 2 - 20, r0[1] + r0[3] / 2 - 250);
      const r1 = h.widgets["plot:theta"];
      assert.ok(r1[1] < r0[1] - 100, `the page scrolled: plot top ${r0[1]} -> ${r1[1]}`);
      assert.deepEqual(h.plots.drawn["theta:1"].bounds, b0, "the swipe left the plot's axes as they were");
      assert.equal(h.plots.zoom, null);
      // A swipe over its y axis does not rescale it (it used to: ±200 rad).
      const ax = [r1[0] - 25, r1[1] + r1[3] / 2];
      h = await swipe(ax[0], ax[1], ax[0], ax[1] + 200);
      const r2 = h.widgets["plot:theta"];
      t.diagnostic(`swipe over the y axis moved the page ${r2[1] - r1[1]} px`);
      assert.deepEqual(h.plots.drawn["theta:1"].bounds, b0, "the y axis did not rescale");
      // A tap activates the plot (outlined; the legend says how to release it), a tap
      // elsewhere releases it. Its one-finger pan and pinch: crates/app/tests/plots.rs.
      const tap = async (x, y) => {
        await touch("touchStart", x, y);
        await page.waitForTimeout(60);
        await touch("touchEnd");
        await page.waitForTimeout(400);
      };
      await tap(r2[0] + r2[2] / 2, r2[1] + r2[3] / 2);
      h = await waitHook(page, (x) => x.plots.active === "theta:1", "a tap activates Fig. 2", 20_000);
      await shot(page, `${mode}-phone-touch`);
      const lg = h.widgets.legend;
      await tap(lg[0] + 10, lg[1] + 10);
      h = await waitHook(page, (x) => x.plots.active == null, "a tap elsewhere releases it", 20_000);
      await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: false });
      await cdp.detach();
      assert.deepEqual(problems, []);
    });

    test("legends lie outside the plots; a legend chip hides a controller in every figure", async () => {
      await page.setViewportSize({ width: 1280, height: 720 });
      await resetAll(page);
      await page.mouse.move(640, 700);
      await page.mouse.move(641, 701);
      let h = await settled(page);
      const legends = Object.entries(h.widgets).filter(([k]) => k === "legend" || k.startsWith("legend:"));
      const plots = Object.entries(h.widgets).filter(([k]) => k.startsWith("plot:"));
      assert.ok(legends.length >= 4 && plots.length >= 5, `legend and plots in the hook: ${Object.keys(h.widgets)}`);
      const overlap = (a, b) => a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3];
      for (const [ln, l] of legends) for (const [pn, p] of plots) assert.ok(!overlap(l, p), `${ln} ${l} lies over ${pn} ${p}`);
      await click(page, "legend:smc");
      h = await waitHook(page, (x) => x.plots.hidden.includes("smc"), "SMC hidden");
      await page.mouse.move(640, 715);
      await page.waitForTimeout(800);
      h = await settled(page);
      const img = await shot(page, `${mode}-smc-hidden`);
      for (const fig of ["theta", "e", "de", "tau", "s"]) {
        assert.ok(!h.plots.drawn[`${fig}:1`].traces.includes("smc"), `${fig}: ${h.plots.drawn[`${fig}:1`].traces}`);
        const r = h.widgets[`plot:${fig}`];
        const vis = [r[0], Math.max(r[1], 0), r[2], Math.min(r[1] + r[3], 720) - Math.max(r[1], 0)];
        if (vis[3] < 40) continue;
        assert.ok(countHue(img, vis, COLOURS.smc) < 5, `no SMC pixels left in ${fig}: ${countHue(img, vis, COLOURS.smc)}`);
        assert.ok(countHue(img, vis, COLOURS.nftsmc) > 20, `NFTSMC still drawn in ${fig}`);
      }
      await click(page, "legend:smc");
      await waitHook(page, (x) => x.plots.hidden.length === 0, "SMC shown again");
    });

    test("chattering preset: SMC's chattering shows under NFTSMC in the τ plot", async () => {
      await page.goto(`${baseUrl}#v=1&preset=chattering`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.preset === "chattering", "the chattering runs", 300_000);
      if (h.playing) await page.keyboard.press("Space");
      await page.mouse.move(640, 715);
      await page.waitForTimeout(800);
      h = await settled(page);
      const img = await shot(page, `${mode}-chattering`);
      const r = h.widgets["plot:tau"];
      const vis = [r[0], Math.max(r[1], 0), r[2], Math.min(r[1] + r[3], 720) - Math.max(r[1], 0)];
      assert.ok(vis[3] >= 40, `the τ plot is on screen: ${r}`);
      for (const [c, rgb] of Object.entries(COLOURS)) {
        const n = countHue(img, vis, rgb);
        assert.ok(n > 20, `${c} visible in the τ plot of the chattering preset: ${n} pixels`);
      }
      assert.deepEqual(problems, []);
    });
  });
}
