// Browser end-to-end tests of the classroom features, in WebGPU and WebGL2 modes: the lesson
// bar (Lessons menu, PageDown, presentation mode, phone), the video of the playback, the keys
// window and the colour-blind-safe palette. Run by scripts/test-web.sh (every
// tests/e2e/*.test.mjs); alone: `node --test tests/e2e/classroom.test.mjs` after
// `trunk build --release`. Screenshots go to tests/e2e/out/.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { serveApp, openPage, hook, waitHook, click, countHue, shot } from "./lib.mjs";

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

for (const mode of modes) {
  describe(`classroom in ${mode} mode`, { timeout: 600_000 }, () => {
    let browser, page;
    const problems = [];

    before(async () => {
      ({ browser, page } = await openPage(mode, problems));
      await page.setViewportSize({ width: 1280, height: 720 });
    });

    after(async () => {
      await browser?.close();
    });

    test("lesson bar: opened from the Lessons menu, PageDown moves on, readable in presentation mode and on a phone", async () => {
      await page.setViewportSize({ width: 1920, height: 1080 });
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=5`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 5, "the runs", 300_000);
      await click(page, "lessons_open");
      h = await waitHook(page, (x) => x.widgets["lesson:paper-in-six-steps"], "the Lessons menu");
      await click(page, "lesson:paper-in-six-steps");
      h = await waitHook(page, (x) => x.lesson?.step === 1 && !x.busy, "step 1", 300_000);
      // The step's Try by its button: the step's scenario with the Try's key set (SMC's Σ = 5),
      // one undo step, the bar still at its step.
      assert.ok(h.scenario_diff.includes("smc.sigma=60"), `the step's scenario (the chattering preset): ${h.scenario_diff.join("&")}`);
      await click(page, "lesson_try");
      h = await waitHook(page, (x) => x.scenario_diff.includes("smc.sigma=5") && !x.busy, "the Try applied", 300_000);
      assert.ok(h.scenario_diff.includes("t_end=10"), `the rest of the step's scenario stays: ${h.scenario_diff.join("&")}`);
      assert.equal(h.undo_what, "the lesson's Try");
      assert.equal(h.lesson.step, 1);
      h = await settled(page);
      await shot(page, `${mode}-lesson-try`);
      await click(page, "undo");
      await waitHook(page, (x) => x.scenario_diff.includes("smc.sigma=60") && !x.busy, "the Try undone", 300_000);
      await click(page, "presentation");
      h = await waitHook(page, (x) => x.presentation, "Present on");
      await page.keyboard.press("PageDown");
      // The step's scenario lands first, its view in the frame after (as a link's).
      h = await waitHook(page, (x) => x.lesson?.step === 2 && !x.busy && x.view_link.includes("view.log_e=1") && x.fragment.endsWith("lesson=paper-in-six-steps&step=2"), "step 2 and its view in the link", 300_000);
      assert.equal(h.lesson.steps, 6);
      assert.ok(h.view_link.includes("view.log_e=1"), `step 2's view: log |e| (${h.view_link})`);
      h = await settled(page);
      await shot(page, `${mode}-lesson-present`);
      const bar = h.widgets.lesson_bar, W = 1920, H = 1080;
      assert.ok(bar[0] >= 0 && bar[1] >= 0 && bar[0] + bar[2] <= W && bar[1] + bar[3] <= H, `the bar on screen: ${bar}`);
      for (const [n, r] of Object.entries(h.widgets).filter(([n]) => n.startsWith("plot_box:"))) {
        assert.ok(r[1] + r[3] <= bar[1] + 1, `${n} ${r} above the bar ${bar}`);
      }
      // Its text is larger than the body text in presentation mode (read from the back).
      assert.ok(h.widgets.lesson_text[3] >= 22, `the step text's line ${h.widgets.lesson_text[3]} px high`);
      await click(page, "presentation");
      await waitHook(page, (x) => !x.presentation, "Present off");
      await page.setViewportSize({ width: 390, height: 844 });
      h = await settled(page);
      await shot(page, `${mode}-lesson-phone`);
      const pb = h.widgets.lesson_bar;
      assert.ok(pb[0] >= 0 && pb[0] + pb[2] <= 391 && pb[1] + pb[3] <= 845, `the bar fits the phone: ${pb}`);
      await click(page, "lesson_close");
      h = await waitHook(page, (x) => !x.lesson, "the bar closed");
      await page.setViewportSize({ width: 1280, height: 720 });
      assert.deepEqual(problems, []);
    });
    test("Video: records the playback from the start to the end as a WebM whose duration matches", async (t) => {
      await page.setViewportSize({ width: 1280, height: 720 });
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=2`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 2, "the runs", 300_000);
      // The recording's own span, from the frame it starts to the frame it stops (the hook
      // says so), not counting the click's and the download's frames.
      const downloaded = page.waitForEvent("download", { timeout: 180_000 });
      await click(page, "record");
      await waitHook(page, (x) => x.recording != null, "the recording started", 30_000);
      const t0 = Date.now();
      await waitHook(page, (x) => x.recording == null, "the recording ended", 180_000);
      const wall = (Date.now() - t0) / 1000;
      const dl = await downloaded;
      assert.match(dl.suggestedFilename(), /^smclab-paper\.webm$/);
      const bytes = fs.readFileSync(await dl.path());
      assert.ok(bytes.length > 2000, `a non-empty video: ${bytes.length} bytes`);
      assert.equal(bytes.subarray(0, 4).toString("hex"), "1a45dfa3", "an EBML (WebM) file");
      assert.ok(bytes.includes(Buffer.from("webm")), "its DocType is webm");
      // Its duration, as the browser's own player reads it (MediaRecorder leaves it unset in
      // the header: seeking to the end makes the player find it).
      const duration = await page.evaluate(async (b64) => {
        const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const v = document.createElement("video");
        v.muted = true;
        v.src = URL.createObjectURL(new Blob([data], { type: "video/webm" }));
        await new Promise((ok, fail) => { v.onloadedmetadata = ok; v.onerror = () => fail(new Error("the video does not load")); });
        if (!Number.isFinite(v.duration)) {
          v.currentTime = 1e9;
          await new Promise((ok) => { v.ontimeupdate = ok; setTimeout(ok, 5000); });
        }
        return v.duration;
      }, bytes.toString("base64"));
      t.diagnostic(`${mode}: ${wall.toFixed(1)} s of playback recorded as ${duration.toFixed(2)} s of video (${bytes.length} bytes)`);
      assert.ok(Number.isFinite(duration) && duration > 0.5, `a duration: ${duration}`);
      assert.ok(Math.abs(duration - wall) < Math.max(1.5, 0.3 * wall), `the video lasts as long as the recording: ${duration} s vs ${wall} s`);
      // The status line says so from the frame after the download.
      h = await waitHook(page, (x) => /downloaded smclab-paper\.webm/.test(x.status ?? ""), "the recording's status line", 20_000);
      assert.equal(h.recording, null, "the recording ended with the run");
      assert.deepEqual(problems, []);
    });
    test("? lists the keys; the colour-blind-safe palette redraws every controller in its new colour", async () => {
      await page.setViewportSize({ width: 1280, height: 720 });
      await page.goto(`${baseUrl}#v=1&preset=paper&t_end=2`, { waitUntil: "load" });
      let h = await waitHook(page, (x) => x.ready && !x.busy && x.t_end === 2, "the runs", 300_000);
      h = await settled(page);
      await page.mouse.move(640, 400);
      await page.keyboard.press("?");
      h = await waitHook(page, (x) => x.widgets.help_window, "the keys window");
      await shot(page, `${mode}-help`);
      await click(page, "palette_cb");
      h = await waitHook(page, (x) => x.palette === "colour-blind", "the palette");
      await page.keyboard.press("?");
      h = await waitHook(page, (x) => !x.widgets.help_window, "the window closed");
      // At t = 0.4 s, where the arms are apart (they start together and converge later).
      if (h.playing) await page.keyboard.press("Space");
      await page.keyboard.press("Home");
      for (let i = 0; i < 4; i++) await page.keyboard.press("Shift+ArrowRight");
      await waitHook(page, (x) => Math.abs(x.t - 0.4) < 1e-6, "t = 0.4 s");
      await page.waitForTimeout(800);
      h = await settled(page);
      const img = await shot(page, `${mode}-colour-blind`);
      for (const [c, rgb] of Object.entries(h.colours)) {
        assert.ok(countHue(img, h.widgets["plot:theta"], rgb) > 20, `${c} in Fig. 2 in ${rgb}`);
      }
      let arms = 0;
      for (const rgb of Object.values(h.colours)) arms += countHue(img, h.widgets.arm, rgb) > 50 ? 1 : 0;
      assert.ok(arms >= 2, `arms in the new colours: ${arms}`);
      await page.keyboard.press("?");
      await waitHook(page, (x) => x.widgets.help_window, "the keys window");
      await click(page, "palette_cb");
      await waitHook(page, (x) => x.palette === "standard", "back to the standard palette");
      await page.keyboard.press("?");
      assert.deepEqual(problems, []);
    });
  });
}
