// The layouts (crates/app/src/ui/layout.rs) at a projector, a laptop, a small laptop and a
// phone, in normal and Present mode, in WebGPU and WebGL2: nothing is clipped or overlaps.
// The hook's widget rectangles (CSS px) must lie inside the viewport and not overlap each
// other; the top bar and the strip are one row each; Present must give the plots most of the
// screen with every figure whole on it; Table 2 must fit its column; the
// presets window must fit the screen and close after a choice. One page load per layout.
// Screenshots go to tests/e2e/out/layout-<mode>-<layout>.png (the README's come from here).
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { serveApp, openPage, hook, waitHook, click, settled, OUT } from "./lib.mjs";

const modes = (process.env.SMCLAB_MODES ?? "webgpu,webgl2").split(",").filter(Boolean);

/** The layouts: name, viewport, Present on, and whether the presets window is tried there. */
const LAYOUTS = [
  { name: "1920x1080-present", width: 1920, height: 1080, present: true },
  { name: "1280x720", width: 1280, height: 720, present: false, presets: true },
  { name: "1280x720-present", width: 1280, height: 720, present: true },
  // Three joints: side by side under one header, every figure still whole on screen.
  { name: "1280x720-present-3-joints", width: 1280, height: 720, present: true, joints: [1, 2, 3] },
  { name: "1024x768", width: 1024, height: 768, present: false },
  { name: "390x844", width: 390, height: 844, present: false, presets: true },
];

/** The top bar's pieces, on every layout (the toggles: behind the "View" menu on a phone). */
const TOP = ["title", "play", "step_back", "step_forward", "speed", "scrubber", "progress"];
const TOGGLES = ["gains_toggle", "metrics_toggle", "theme", "presentation", "help_open"];
/** The regions of the screen (wide layouts). */
const REGIONS = ["arm", "arm_legend", "metrics", "plots"];

const TOL = 1; // px of rounding

function inside(r, w, h) {
  return r[0] >= -TOL && r[1] >= -TOL && r[0] + r[2] <= w + TOL && r[1] + r[3] <= h + TOL;
}

function overlap(a, b) {
  const x = Math.min(a[0] + a[2], b[0] + b[2]) - Math.max(a[0], b[0]);
  const y = Math.min(a[1] + a[3], b[1] + b[3]) - Math.max(a[1], b[1]);
  return x > TOL && y > TOL;
}

/** Every pair of `names` (all present in `h.widgets`) is disjoint. */
function assertDisjoint(h, names, what) {
  for (let i = 0; i < names.length; i++) {
    for (let j = i + 1; j < names.length; j++) {
      const a = h.widgets[names[i]], b = h.widgets[names[j]];
      assert.ok(!overlap(a, b), `${what}: ${names[i]} ${JSON.stringify(a)} overlaps ${names[j]} ${JSON.stringify(b)}`);
    }
  }
}

/** The hook once the layout has settled: two hooks a few frames apart with the same rects. */
async function stable(page) {
  let h = await hook(page);
  for (let i = 0; i < 20; i++) {
    const f0 = h.frame, t0 = Date.now();
    const prev = JSON.stringify(h.widgets);
    h = await waitHook(page, (x) => x.frame >= f0 + 3 || Date.now() - t0 > 2000, "frames");
    if (JSON.stringify(h.widgets) === prev) return h;
  }
  return h;
}

for (const mode of modes) {
  describe(`layouts in ${mode} mode`, { timeout: 900_000 }, () => {
    let app, browser, page;
    const problems = [];

    before(async () => {
      app = await serveApp();
      ({ browser, page } = await openPage(mode, problems));
    });

    after(async () => {
      await browser?.close();
      app?.close();
    });

    for (const L of LAYOUTS) {
      test(`${L.name}: nothing clipped, nothing overlapping`, async (t) => {
        const t0 = Date.now();
        await page.setViewportSize({ width: L.width, height: L.height });
        // A short horizon: the layout, not the simulation, is under test. A fresh document
        // (only the fragment changing would keep the last layout's Present mode).
        await page.goto("about:blank");
        const joints = L.joints ? `&view.joints=${L.joints.join(",")}` : "";
        await page.goto(`${app.url}#v=1&preset=paper&t_end=5${joints}`, { waitUntil: "load" });
        let h = await settled(page, (h) => h.t_end === 5, "the runs");
        if (L.present) {
          await click(page, "presentation");
          await waitHook(page, (h) => h.presentation, "Present on");
        }
        await page.mouse.move(L.width - 2, L.height - 2); // no tooltip over anything
        h = await stable(page);
        await page.screenshot({ path: path.join(OUT, `layout-${mode}-${L.name}.png`) });
        const W = L.width, H = L.height, w = h.widgets;
        const phone = W < 900;
        const top = phone ? [...TOP, "view_menu"] : [...TOP, ...TOGGLES];
        for (const n of [...top, "arm", "arm_legend", "metrics", "plot:theta", "copy_link", "presets_open"]) {
          assert.ok(w[n], `${n} on screen (have ${Object.keys(w).join(", ")})`);
        }
        // The top bar and the strip: whole, inside the viewport, apart.
        const strip = ["copy_link", "presets_open", "lessons_open", "export_csv", "export_json", "export_png", "record", "import"];
        for (const n of [...top, ...strip]) assert.ok(inside(w[n], W, H), `${n} ${JSON.stringify(w[n])} inside ${W}×${H}`);
        assertDisjoint(h, [...top, ...strip], "top bar");
        if (!phone) {
          // The top bar is one row (it wrapped at 1280×720 and 1920×1080 in Present), and so is the strip.
          for (const [what, names] of [["top bar", top], ["strip", strip]]) {
            const lowestTop = Math.max(...names.map((n) => w[n][1]));
            const highestBottom = Math.min(...names.map((n) => w[n][1] + w[n][3]));
            assert.ok(lowestTop < highestBottom, `the ${what} is one row: ${names.map((n) => `${n} ${JSON.stringify(w[n])}`).join(", ")}`);
          }
        }
        const barBottom = Math.max(...[...top, ...strip].map((n) => w[n][1] + w[n][3]));
        if (phone) {
          // One scrolling column: everything within the width, below the bars.
          for (const [n, r] of Object.entries(w)) {
            if (n === "presets_window" || n === "metrics_table") continue; // the table scrolls sideways
            assert.ok(r[0] >= -TOL && r[0] + r[2] <= W + TOL, `${n} ${JSON.stringify(r)} within the phone's width`);
          }
          assertDisjoint(h, ["arm_legend", "arm", "plot:theta"], "phone column");
          assert.ok(w.arm[1] >= barBottom - TOL, "the arm below the bars");
        } else {
          for (const n of REGIONS) assert.ok(inside(w[n], W, H), `${n} ${JSON.stringify(w[n])} inside ${W}×${H}`);
          assertDisjoint(h, REGIONS, "regions");
          for (const n of REGIONS) assert.ok(w[n][1] >= barBottom - TOL, `${n} below the bars`);
          // The figures within the plots area's width; they scroll vertically in it when they
          // do not all fit (the first one is always whole on screen).
          for (const n of Object.keys(w).filter((n) => n.startsWith("plot:"))) {
            const r = w[n], p = w.plots;
            assert.ok(r[0] >= p[0] - TOL && r[0] + r[2] <= p[0] + p[2] + TOL, `${n} ${JSON.stringify(r)} within the plots area ${JSON.stringify(p)}`);
          }
          assert.ok(inside(w["plot:theta"], W, H), `plot:theta ${JSON.stringify(w["plot:theta"])} inside the viewport`);
          // Table 2 is whole in its column (not cut at the right, as "3.30e" was).
          if (W >= 1280) {
            assert.ok(w.metrics_table[2] <= w.metrics[2] + TOL, `Table 2 ${w.metrics_table[2]} px wide in a ${w.metrics[2]} px column`);
          }
          // The legend above the arm, not over it; the grips on the dividers.
          assert.ok(w.arm_legend[1] + w.arm_legend[3] <= w.arm[1] + TOL, "the arm's legend above it");
          assert.ok(w["grip:side"], "a grip on the side column's divider");
          const area = (r) => r[2] * r[3];
          if (L.present) {
            // Most of the working area under the bars (55 % of it, 48 % of the whole screen at 1280×720,
            // where the bars wrap to three rows at the presentation zoom).
            const work = W * (H - barBottom);
            assert.ok(area(w.plots) > 0.5 * work, `Present: the plots ${area(w.plots).toFixed(0)} px² of ${work} under the bars`);
            assert.ok(area(w.arm) < 0.4 * area(w.plots), "Present: the arm is an inset beside the plots");
            assert.ok(!w["grip:gains"], "Present: the gains folded away");
            // Every figure whole on screen, title, plots and time axis (the fifth was below
            // the fold at 1280×720), each plot tall enough for three labelled ticks.
            for (const f of ["theta", "e", "de", "tau", "s"]) {
              const b = w[`plot_box:${f}`], p = w.plots, r = w[`plot:${f}`];
              assert.ok(b && inside(b, W, H), `Present: plot_box:${f} ${JSON.stringify(b)} inside ${W}×${H}`);
              assert.ok(b[1] + b[3] <= p[1] + p[3] + TOL, `Present: plot_box:${f} ${JSON.stringify(b)} inside the plots area ${JSON.stringify(p)}`);
              assert.ok(r[3] >= 60, `Present: plot:${f} ${JSON.stringify(r)} at least 60 px high`);
              for (const j of L.joints ?? []) {
                const rj = w[`plot:${f}:${j}`];
                assert.ok(rj && rj[3] >= 48 && inside(rj, W, H), `Present: plot:${f}:${j} ${JSON.stringify(rj)} on screen, at least 48 px high`);
              }
            }
          }
        }
        if (L.presets) {
          await click(page, "presets_open");
          h = await waitHook(page, (h) => h.presets_open && h.widgets.presets_window && h.widgets["preset:chattering"], "the presets window");
          h = await stable(page);
          await page.screenshot({ path: path.join(OUT, `layout-${mode}-${L.name}-presets.png`) });
          assert.ok(inside(h.widgets.presets_window, W, H), `presets window ${JSON.stringify(h.widgets.presets_window)} inside ${W}×${H}`);
          if (!phone) assert.ok(!overlap(h.widgets.presets_window, h.widgets.plots), "the presets window leaves the plots visible");
          await click(page, "preset:chattering");
          h = await waitHook(page, (h) => h.preset === "chattering" && !h.presets_open, "the window closed after the choice");
        }
        assert.deepEqual(problems, []);
        t.diagnostic(`${mode} ${L.name}: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
      });
    }
  });
}
