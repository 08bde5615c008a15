// Screenshots of the plots at the three reference screens (1920×1080 projector, 1280×720
// laptop, 390×844 phone), normal and presentation mode, to look at (not a test):
//   node tests/e2e/plot-shots.mjs [outdir]   (after `trunk build --release`; SMCLAB_MODES=webgl2)
import fs from "node:fs";
import path from "node:path";
import { serveApp, openPage, waitHook, hook, click } from "./lib.mjs";

const out = path.resolve(process.argv[2] ?? "tests/e2e/out/plots");
fs.mkdirSync(out, { recursive: true });
const mode = (process.env.SMCLAB_MODES ?? "webgl2").split(",")[0];
const screens = [
  ["1920x1080", 1920, 1080],
  ["1280x720", 1280, 720],
  ["390x844", 390, 844],
];
const views = [
  ["paper", ""],
  ["chattering", "#v=1&preset=chattering"],
  ["sigma1-140", "#v=1&preset=paper&ftsmc.sigma1=140"],
  // The phase planes (off by default) and Fig. 3's exponential reference line.
  ["phase", "#v=1&preset=paper&t_end=5&view.figures=phase,sv&view.t=0.3"],
  ["all-figures", "#v=1&preset=paper&view.figures=theta,e,de,tau,s,phase,sv&view.t=0.3"],
  ["log-e", "#v=1&preset=paper&t_end=5&view.figures=e,phase&view.log_e=1&view.t=1"],
];

const app = await serveApp();
const problems = [];
const { browser, page } = await openPage(mode, problems);
try {
  for (const [size, w, h] of screens) {
    await page.setViewportSize({ width: w, height: h });
    for (const [name, frag] of views) {
      await page.goto(`${app.url.replace(/\/$/, "")}/${frag}`, { waitUntil: "load" });
      const x0 = await waitHook(page, (x) => x.ready && !x.busy, "runs", 300_000);
      if (x0.playing) await page.keyboard.press("Space");
      await page.waitForTimeout(800);
      await page.screenshot({ path: path.join(out, `${size}-${name}.png`) });
      if ((name === "paper" || name === "all-figures") && w >= 900) {
        await click(page, "presentation");
        await waitHook(page, (x) => x.presentation, "presentation");
        await page.waitForTimeout(1200);
        await page.screenshot({ path: path.join(out, `${size}-${name}-present.png`) });
        await click(page, "presentation");
        await waitHook(page, (x) => !x.presentation, "presentation off");
      }
      if (name === "paper") {
        await click(page, "joint:2");
        await page.waitForTimeout(600);
        await click(page, "joint:3");
        await page.waitForTimeout(1200);
        await page.screenshot({ path: path.join(out, `${size}-${name}-joints.png`) });
        await click(page, "joint:2");
        await page.waitForTimeout(600);
        await click(page, "joint:3");
      }
      if (name === "chattering") {
        const tau = (await hook(page)).widgets["plot:tau"];
        if (tau) await page.mouse.move(tau[0] + tau[2] / 2, Math.min(tau[1] + 20, h - 5));
        await page.keyboard.press("4"); // focus τ (with the pointer over the plots)
        await page.waitForTimeout(1200);
        await page.screenshot({ path: path.join(out, `${size}-${name}-tau-focus.png`) });
        await page.keyboard.press("Escape");
      }
    }
  }
  console.log(`screenshots in ${out}; problems: ${JSON.stringify(problems)}; last hook plots: ${JSON.stringify((await hook(page)).plots).slice(0, 400)}`);
} finally {
  await browser.close();
  app.close();
}
