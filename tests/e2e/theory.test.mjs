// Browser end-to-end tests of "see why it works", in WebGPU and WebGL2 modes: the Theory tab
// (eq. 23's badge, the Equations tab), a drag on its (Σ1, Σ2) plane, Fig. 3's marks of the
// paper's times, Fig. 5's commanded torque, and the phase portraits. Run by scripts/test-web.sh
// (every tests/e2e/*.test.mjs); alone: `node --test tests/e2e/theory.test.mjs` after
// `trunk build --release`. Screenshots go to tests/e2e/out/.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { serveApp, openPage, hook, waitHook, click, countHue, frames, shot } from "./lib.mjs";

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

/** A gain's value in the hook's scenario (its difference from the paper preset). */
function gain(h, key) {
  const kv = h.scenario_diff.find((d) => d.startsWith(`${key}=`));
  return kv ? Number(kv.slice(key.length + 1)) : null;
}

for (const mode of modes) {
  describe(`see why it works in ${mode} mode`, { timeout: 600_000 }, () => {
    let browser, page;
    const problems = [];

    before(async () => {
      ({ browser, page } = await openPage(mode, problems));
      await page.setViewportSize({ width: 1280, height: 720 });
    });

    after(async () => {
      await browser?.close();
    });

    test("Theory tab: the eq. 23 badge flips when Σ2 is set below its bound; Equations tab shows live values", async () => {
      await page.setViewportSize({ width: 1280, height: 720 });
      // The paper's arm without friction and disturbance (exact model): the perturbation D is 0,
      // so eq. 23 holds for any Σ1, Σ2 > 0 and fails at Σ2 = 0 (its (ii) asks Σ2 > 0).
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=2&friction.coulomb=0&friction.viscous=0&disturbance.amplitude=0`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 2, "the ideal-plant runs", 300_000);
      if (h.playing) await page.keyboard.press("Space");
      await click(page, "side_tab:theory");
      h = await waitHook(page, (x) => x.side_tab === "theory" && x.widgets["eq23:ftsmc:1"], "the Theory tab");
      const ft = () => h.theory.find((r) => r.controller === "ftsmc");
      assert.deepEqual(ft().joints.map((j) => j.eq23.verdict.verdict), ["satisfied", "satisfied", "satisfied"]);
      assert.deepEqual(ft().joints.map((j) => j.eq23.measured.k), [0, 0, 0], "D = 0 on the ideal plant");
      h = await settled(page);
      let img = await shot(page, `${mode}-theory-satisfied`);
      const badge = h.widgets["eq23:ftsmc:1"];
      assert.ok(badge[1] >= 0 && badge[1] + badge[3] <= 720, `FTSMC's badge on screen (it comes first): ${badge}`);
      const GREEN = [120, 220, 120], RED = [255, 110, 110];
      assert.ok(countHue(img, badge, GREEN) > 30 && countHue(img, badge, RED) < 5, "a green badge");
      // Σ2 = 0, as a link sets it (the gain panel's field is below the fold at this size).
      await page.evaluate(() => { location.hash = `${location.hash.slice(1)}&ftsmc.sigma2=0`; });
      h = await waitHook(page, (x) => x.theory.find((r) => r.controller === "ftsmc")?.joints[0].eq23.verdict.verdict === "violated" && !x.busy, "the badge flipped", 120_000);
      assert.deepEqual(ft().joints.map((j) => j.eq23.verdict.verdict), ["violated", "violated", "violated"]);
      h = await settled(page);
      img = await shot(page, `${mode}-theory-violated`);
      assert.ok(countHue(img, h.widgets["eq23:ftsmc:1"], RED) > 30, "a red badge");
      // SMC has no super-twisting gains: not applicable, with the reason.
      const smc = h.theory.find((r) => r.controller === "smc");
      assert.equal(smc.joints[0].eq23.verdict.verdict, "not_applicable");
      assert.match(smc.joints[0].eq23.verdict.reason, /FTSMC only/);
      // The side column keeps its width on every tab (its grip stays put): a line wider than
      // the column would grow it, and egui keeps a panel's grown width.
      const grip = h.widgets["grip:side"];
      await click(page, "side_tab:equations");
      h = await waitHook(page, (x) => x.side_tab === "equations" && x.widgets["equations:ftsmc"], "the Equations tab");
      h = await settled(page);
      await shot(page, `${mode}-equations`);
      assert.ok(h.widgets["eqgain:ftsmc.sigma1"], "FTSMC's Σ1 beside its equation");
      assert.ok(Math.abs(h.widgets["grip:side"][0] - grip[0]) < 1, `the side column kept its width: grip at ${h.widgets["grip:side"]}, ${grip} before`);
      await click(page, "side_tab:table2");
      await waitHook(page, (x) => x.side_tab === "table2", "back to Table 2");
      assert.deepEqual(problems, []);
    });

    test("a drag on the (Σ1, Σ2) plane sets both gains to the values under the pointer, in one undo step", async () => {
      // Tall enough for the Theory tab to show the plane under FTSMC's grid without scrolling.
      await page.setViewportSize({ width: 1280, height: 1100 });
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=2&ftsmc.sigma1=30&ftsmc.sigma2=60`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 2 && !x.fragment_pending, "the runs", 300_000);
      if (h.playing) await page.keyboard.press("Space");
      await click(page, "side_tab:theory");
      await waitHook(page, (x) => x.side_tab === "theory" && x.widgets.sigma_plane && x.sigma_plane, "the plane");
      h = await settled(page);
      const [bx0, bx1, by0, by1] = h.sigma_plane;
      const r = h.widgets.sigma_plane;
      assert.ok(r[1] >= 0 && r[1] + r[3] <= 1100 && r[2] > 100 && r[3] > 80, `the plane on screen: ${r}`);
      assert.equal(gain(h, "ftsmc.sigma1"), 30);
      assert.equal(gain(h, "ftsmc.sigma2"), 60);
      // Screen ↔ (log10 Σ1, log10 Σ2) of the view (y grows downwards on screen).
      const toScreen = (lx, ly) => [r[0] + ((lx - bx0) / (bx1 - bx0)) * r[2], r[1] + ((by1 - ly) / (by1 - by0)) * r[3]];
      const fromScreen = (x, y) => [bx0 + ((x - r[0]) / r[2]) * (bx1 - bx0), by1 - ((y - r[1]) / r[3]) * (by1 - by0)];
      const [px, py] = toScreen(Math.log10(30), Math.log10(60));
      assert.ok(px > r[0] && px < r[0] + r[2] && py > r[1] && py < r[1] + r[3], `the point inside the plane: ${px}, ${py} in ${r}`);
      const link0 = h.link, undo0 = h.undo_what, v0 = h.controllers.ftsmc.version;
      // From the point to half a decade up and right of it (the view has a decade of margin
      // around the point), in steps, and a pause before the release.
      const [tx, ty] = toScreen(Math.log10(30) + 0.5, Math.log10(60) + 0.5);
      assert.ok(tx < r[0] + r[2] && ty > r[1], `the target inside the plane: ${tx}, ${ty} in ${r}`);
      await page.mouse.move(px, py);
      await page.waitForTimeout(150);
      await page.mouse.down();
      await page.mouse.move((px + tx) / 2, (py + ty) / 2, { steps: 6 });
      await page.mouse.move(tx, ty, { steps: 6 });
      await frames(page);
      h = await hook(page);
      assert.deepEqual(h.sigma_plane, [bx0, bx1, by0, by1], "the view stays put during the drag");
      await page.mouse.up();
      h = await waitHook(page, (x) => x.controllers.ftsmc.version > v0 && !x.busy && !x.fragment_pending, "the FTSMC re-run after the drag", 300_000);
      const [lx, ly] = fromScreen(tx, ty);
      const [s1, s2] = [gain(h, "ftsmc.sigma1"), gain(h, "ftsmc.sigma2")];
      // Within a pixel and a half of the release point (and the three digits a drag keeps).
      const tol = [1.5 * (bx1 - bx0) / r[2] + 0.003, 1.5 * (by1 - by0) / r[3] + 0.003];
      assert.ok(Math.abs(Math.log10(s1) - lx) < tol[0], `Σ1 = ${s1}, under the pointer 10^${lx.toFixed(4)} = ${10 ** lx}`);
      assert.ok(Math.abs(Math.log10(s2) - ly) < tol[1], `Σ2 = ${s2}, under the pointer 10^${ly.toFixed(4)} = ${10 ** ly}`);
      assert.ok(h.link.includes(`ftsmc.sigma1=${s1}`) && h.link.includes(`ftsmc.sigma2=${s2}`), `the link: ${h.link}`);
      assert.equal(h.undo_what, "edit of ftsmc.sigma1, ftsmc.sigma2", "the whole drag is one step");
      await shot(page, `${mode}-sigma-plane-dragged`);
      // One Ctrl+Z gives the gains before the drag back.
      await page.mouse.move(640, 400);
      await page.keyboard.press("Control+Z");
      h = await waitHook(page, (x) => x.link === link0 && !x.busy && !x.fragment_pending, "the undone drag", 300_000);
      assert.equal(gain(h, "ftsmc.sigma1"), 30);
      assert.equal(gain(h, "ftsmc.sigma2"), 60);
      assert.equal(h.undo_what, undo0, "one step undone, the one before it next");
      await click(page, "side_tab:table2");
      await waitHook(page, (x) => x.side_tab === "table2", "back to Table 2");
      assert.deepEqual(problems, []);
    });

    test("Fig. 3 marks the reaching and convergence times and eq. 15's T_s as the Theory tab states them", async () => {
      await page.setViewportSize({ width: 1280, height: 720 });
      await page.goto(`${baseUrl}#v=1&preset=large-initial-error&t_end=6&view.figures=e&view.joints=1,2,3`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 6 && x.plots.drawn["e:3"] && x.theory.length === 3, "the runs and Fig. 3", 300_000);
      if (h.playing) await page.keyboard.press("Space");
      h = await settled(page);
      let eq15 = 0;
      for (let j = 0; j < 3; j++) {
        const curves = h.plots.drawn[`e:${j + 1}`].curves;
        for (const rc of h.theory) {
          const jc = rc.joints[j];
          const want = { reach: jc.reaching_time, converged: jc.converged_at, eq15: jc.eq15?.state === "bound" ? jc.eq15.total : null };
          for (const [kind, t] of Object.entries(want)) {
            const m = curves[`mark:${kind}:${rc.controller}`];
            if (t == null || t > 6) assert.equal(m, undefined, `${kind} ${rc.controller} joint ${j + 1}`);
            else assert.equal(m?.[0]?.[0], t, `${kind} ${rc.controller} joint ${j + 1}`);
            if (kind === "eq15" && m) eq15++;
          }
        }
      }
      assert.equal(eq15, 3, "|e(0)| > ϕ on every joint: T_s marked on each");
      const img = await shot(page, `${mode}-fig3-marks`);
      assert.ok(countHue(img, h.widgets["plot:e"], COLOURS.ftsmc) > 30, "FTSMC in Fig. 3");
      assert.deepEqual(problems, []);
    });

    test("Fig. 5 draws the commanded torque dashed where the torque limit clipped it", async () => {
      await page.setViewportSize({ width: 1280, height: 720 });
      await page.goto(`${baseUrl}#v=1&preset=torque-limit-40&t_end=10&view.figures=tau&view.joints=1,2`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 10 && x.plots.drawn["tau:2"], "the runs and Fig. 5", 300_000);
      if (h.playing) await page.keyboard.press("Space");
      h = await settled(page);
      const tau2 = h.plots.drawn["tau:2"];
      assert.ok(tau2.traces.includes("commanded:ftsmc"), `FTSMC's commanded torque drawn: ${tau2.traces}`);
      await shot(page, `${mode}-fig5-commanded`);
      assert.deepEqual(problems, []);
    });

    test("phase portrait and (s, v) plane from a view link: every controller in its colour, at 1280×720 and on a phone", async () => {
      await page.setViewportSize({ width: 1280, height: 720 });
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=5&view.figures=phase,sv&view.t=0.3`, { waitUntil: "load" });
      // A fresh page (the plots of the tests above were focused and zoomed).
      await page.reload({ waitUntil: "load" });
      let h = await waitHook(
        page,
        (x) => x.ready && !x.busy && x.t_end === 5 && x.plots.figures.join() === "phase,sv" && x.plots.drawn["phase:1"],
        "the phase portrait",
        300_000,
      );
      if (h.playing) await page.keyboard.press("Space");
      for (const [w, hgt] of [[1280, 720], [390, 844]]) {
        await page.setViewportSize({ width: w, height: hgt });
        await page.mouse.move(w / 2, hgt - 5);
        await page.waitForTimeout(800);
        h = await settled(page);
        const img = await shot(page, `${mode}-phase-${w}x${hgt}`);
        const phase = h.plots.drawn["phase:1"];
        assert.deepEqual(phase.traces, ["smc", "nftsmc", "ftsmc"], `${w}: traces ${phase.traces}`);
        for (const c of Object.keys(COLOURS)) assert.ok(phase.curves[`manifold:${c}`]?.length > 4, `${w}: ${c}'s manifold drawn`);
        const vis = (r) => [r[0], Math.max(r[1], 0), Math.min(r[2], w - r[0]), Math.min(r[1] + r[3], hgt) - Math.max(r[1], 0)];
        const r = vis(h.widgets["plot:phase"]);
        assert.ok(r[2] >= 200 && r[3] >= 80, `${w}: the phase portrait on screen: ${h.widgets["plot:phase"]}`);
        for (const [c, rgb] of Object.entries(COLOURS)) {
          const n = countHue(img, r, rgb);
          assert.ok(n > 30, `${w}: ${c} drawn in the phase portrait: ${n} pixels`);
        }
        assert.deepEqual(h.plots.drawn["sv:1"]?.traces, ["ftsmc"], `${w}: the (s, v) plane is FTSMC's`);
        const sv = h.widgets["plot:sv"];
        if (sv[1] + 60 < hgt) {
          const rs = vis(sv);
          assert.ok(countHue(img, rs, COLOURS.ftsmc) > 30, `${w}: FTSMC in the (s, v) plane`);
          assert.ok(countHue(img, rs, COLOURS.smc) < 5, `${w}: no SMC in the (s, v) plane`);
        }
      }
      await page.setViewportSize({ width: 1280, height: 720 });
      assert.deepEqual(problems, []);
      assert.equal((await hook(page)).last_error ?? null, null);
    });
  });
}
