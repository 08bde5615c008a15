// Helpers of the browser tests: Chromium launch flags per mode, the app's hook, widget
// clicks by the hook's rectangles, and PNG decoding for pixel checks (no npm deps but
// playwright-core).
import { chromium } from "playwright-core";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";
import { fileURLToPath } from "node:url";
import { serve } from "./serve.mjs";

export const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");

/** Where the browser tests write their screenshots and timings (tests/e2e/out, made here). */
export const OUT = path.join(ROOT, "tests", "e2e", "out");
fs.mkdirSync(OUT, { recursive: true });

/** The release CLI the browser's numbers are compared with: $SMCLAB_CLI, else
 *  ${CARGO_TARGET_DIR:-target}/release/smclab (scripts/test-web.sh builds it). */
export const CLI = process.env.SMCLAB_CLI ?? path.resolve(ROOT, process.env.CARGO_TARGET_DIR ?? "target", "release", "smclab");

/** `smclab run --url <fragment> --json`, parsed. */
export function cliRun(fragment, extra = []) {
  const out = execFileSync(CLI, ["run", "--url", fragment, "--json", ...extra], { encoding: "utf8", maxBuffer: 64 << 20 });
  return JSON.parse(out);
}

/** The built tuner's directory: $SMCLAB_DIST, else dist/ (checked to hold a build). */
export function distDir() {
  const dist = process.env.SMCLAB_DIST ?? path.join(ROOT, "dist");
  if (!fs.existsSync(path.join(dist, "index.html"))) throw new Error(`${dist}/index.html missing: run \`trunk build --release\` first`);
  return dist;
}

/** The built tuner under test: $SMCLAB_URL when it names a running server, else dist/ (or
 *  `dir`) served on `port` (0: a free one) under `prefix` (`/smclab/`: a sub-path, as a host
 *  serving it in a sub-directory). Returns its base URL, port and how to stop the server. */
export async function serveApp({ prefix = "/", port = 0, dir = null } = {}) {
  if (process.env.SMCLAB_URL && prefix === "/" && !dir) return { url: process.env.SMCLAB_URL, close() {} };
  const s = await serve(dir ?? distDir(), port, prefix);
  return { url: s.url, port: s.port, close: s.close };
}

/** A new browser in `mode` and its page; console errors and uncaught page errors are pushed
 *  onto `problems` (tests assert it stays empty). `options`: more of the context's options
 *  (`{ serviceWorkers: "block" }` for a test that routes requests itself). */
export async function openPage(mode, problems, options = {}) {
  const browser = await launch(mode, options);
  const page = browser.context.pages()[0] ?? (await browser.context.newPage());
  page.on("console", (msg) => {
    if (msg.type() === "error") problems.push(`console error: ${msg.text()}`);
  });
  page.on("pageerror", (err) => problems.push(`page error: ${err.message}`));
  return { browser, page };
}

const COMMON = [
  "--no-sandbox",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];

export const MODES = {
  webgpu: [
    "--enable-unsafe-webgpu",
    "--enable-features=Vulkan",
    "--use-vulkan=swiftshader",
    "--use-angle=swiftshader",
    "--use-webgpu-adapter=swiftshader",
    "--enable-unsafe-swiftshader",
  ],
  webgl2: ["--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
};

/** Launches Debian's Chromium headless in a mode, with a fresh profile directory. */
export async function launch(mode, options = {}) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), `smclab-${mode}-`));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: [...COMMON, ...MODES[mode]],
    viewport: { width: 1280, height: 720 },
    deviceScaleFactor: 1,
    ...options,
  });
  const close = async () => {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  };
  return { context, close };
}

/** The app's `window.__smclab` (crates/app/README.md). */
export async function hook(page) {
  return page.evaluate(() => (window.__smclab ? JSON.parse(JSON.stringify(window.__smclab)) : null));
}

/** Polls `pred(hook)` until true; returns the hook. */
export async function waitHook(page, pred, what, timeoutMs = 120_000) {
  const t0 = Date.now();
  let h = null;
  while (Date.now() - t0 < timeoutMs) {
    h = await hook(page);
    if (h && h.panic) throw new Error(`app panicked: ${h.panic}`);
    if (h && pred(h)) return h;
    await page.waitForTimeout(100);
  }
  throw new Error(`timed out waiting for ${what}; last hook: ${JSON.stringify(h)?.slice(0, 2000)}`);
}

/** Centre of a widget listed in the hook (CSS px). */
export function centre(h, name) {
  const r = h.widgets[name];
  if (!r) throw new Error(`widget ${name} not in hook (have: ${Object.keys(h.widgets).join(", ")})`);
  return { x: r[0] + r[2] / 2, y: r[1] + r[3] / 2, rect: r };
}

/** Turns the mouse wheel over the panel of a widget of the hook until the widget lies whole
 *  in the viewport (a gain below the fold of a 720-pixel screen); returns the hook. */
export async function reveal(page, name) {
  const vh = page.viewportSize().height;
  let h = await waitHook(page, (h) => h.widgets[name], `widget ${name}`);
  for (let i = 0; i < 30; i++) {
    const r = h.widgets[name];
    if (r[1] >= 0 && r[1] + r[3] <= vh) return h;
    await page.mouse.move(r[0] + 4, Math.min(Math.max(r[1], 10), vh - 10));
    await page.mouse.wheel(0, r[1] + r[3] > vh ? 100 : -100);
    const f = h.frame;
    h = await waitHook(page, (x) => x.widgets[name] && x.frame > f + 2, `a frame after scrolling to ${name}`);
  }
  throw new Error(`${name} never scrolled into view: ${JSON.stringify(h.widgets[name])}`);
}

/** Clicks a widget of the hook once its rectangle has stayed put for a moment (a new egui
 *  window lays itself out over its first frames; an idle app draws no frames at all). */
export async function click(page, name) {
  let h = await waitHook(page, (h) => h.widgets[name], `widget ${name}`);
  for (let tries = 0; tries < 50; tries++) {
    const r0 = JSON.stringify(h.widgets[name]);
    const f0 = h.frame;
    // Two more frames (the software renderer may draw only one per second), or 1.5 s of an
    // idle app (which draws none).
    const t0 = Date.now();
    h = await waitHook(page, (x) => x.widgets[name] && (x.frame >= f0 + 2 || Date.now() - t0 > 1500), `widget ${name}`);
    if (JSON.stringify(h.widgets[name]) === r0) break;
  }
  const c = centre(h, name);
  // Hover first: an idle egui app lays out on the move, then sees the press on that layout.
  await page.mouse.move(c.x, c.y);
  await page.waitForTimeout(120);
  await page.mouse.click(c.x, c.y);
}

/** Waits until every enabled run is complete for a scenario whose fragment satisfies `pred`. */
export async function settled(page, pred, what) {
  return waitHook(page, (h) => h.ready && !h.busy && !h.fragment_pending && pred(h), what, 300_000);
}

/** Lets the app draw two more frames (or 3 s pass), e.g. so a clicked text field has focus
 *  before typing. */
export async function frames(page) {
  const f0 = (await hook(page)).frame;
  const t0 = Date.now();
  await waitHook(page, (h) => h.frame >= f0 + 2 || Date.now() - t0 > 3000, "two frames");
}

/** Drops a file with `text` on the app's canvas (the browser's drag-and-drop events). */
export async function dropFile(page, name, text) {
  const dt = await page.evaluateHandle(([name, text]) => {
    const d = new DataTransfer();
    d.items.add(new File([text], name, { type: "application/json" }));
    return d;
  }, [name, text]);
  for (const ev of ["dragenter", "dragover", "drop"]) await page.dispatchEvent("#the_canvas_id", ev, { dataTransfer: dt });
}

/** A screenshot of the page, written to OUT/<name>.png and decoded (`decodePng`). */
export async function shot(page, name) {
  return decodePng(await page.screenshot({ path: path.join(OUT, `${name}.png`) }));
}

/** Decodes an 8-bit RGB/RGBA, non-interlaced PNG (what Chromium's screenshots are). */
export function decodePng(buf) {
  const sig = buf.subarray(0, 8).toString("hex");
  if (sig !== "89504e470d0a1a0a") throw new Error("not a PNG");
  let off = 8;
  let width = 0, height = 0, colorType = 0;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.subarray(off + 4, off + 8).toString("ascii");
    const data = buf.subarray(off + 8, off + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const depth = data[8];
      colorType = data[9];
      if (depth !== 8 || (colorType !== 2 && colorType !== 6) || data[12] !== 0) {
        throw new Error(`unsupported PNG (depth ${depth}, colour type ${colorType}, interlace ${data[12]})`);
      }
    } else if (type === "IDAT") {
      idat.push(data);
    } else if (type === "IEND") {
      break;
    }
    off += 12 + len;
  }
  const bpp = colorType === 6 ? 4 : 3;
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * bpp;
  const out = Buffer.alloc(width * height * 4);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0;
      const b = prev[i];
      const c = i >= bpp ? prev[i - bpp] : 0;
      let v = line[i];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = v & 255;
    }
    for (let x = 0; x < width; x++) {
      out[(y * width + x) * 4] = line[x * bpp];
      out[(y * width + x) * 4 + 1] = line[x * bpp + 1];
      out[(y * width + x) * 4 + 2] = line[x * bpp + 2];
      out[(y * width + x) * 4 + 3] = bpp === 4 ? line[x * bpp + 3] : 255;
    }
    prev = line;
  }
  return { width, height, data: out };
}

/** Pixels within `tol` (per channel) of `rgb` inside rect [x, y, w, h] (CSS px = image px). */
export function countColour(img, rect, rgb, tol = 40) {
  const [x0, y0, w, h] = rect.map(Math.round);
  let n = 0;
  for (let y = Math.max(0, y0); y < Math.min(img.height, y0 + h); y++) {
    for (let x = Math.max(0, x0); x < Math.min(img.width, x0 + w); x++) {
      const i = (y * img.width + x) * 4;
      if (
        Math.abs(img.data[i] - rgb[0]) <= tol &&
        Math.abs(img.data[i + 1] - rgb[1]) <= tol &&
        Math.abs(img.data[i + 2] - rgb[2]) <= tol
      ) {
        n++;
      }
    }
  }
  return n;
}

/** Number of distinct colours (quantised to 4 bits per channel) inside a rect. */
export function distinctColours(img, rect) {
  const [x0, y0, w, h] = rect.map(Math.round);
  const seen = new Set();
  for (let y = Math.max(0, y0); y < Math.min(img.height, y0 + h); y += 2) {
    for (let x = Math.max(0, x0); x < Math.min(img.width, x0 + w); x += 2) {
      const i = (y * img.width + x) * 4;
      seen.add(((img.data[i] >> 4) << 8) | ((img.data[i + 1] >> 4) << 4) | (img.data[i + 2] >> 4));
    }
  }
  return seen.size;
}

function hsv(r, g, b) {
  const mx = Math.max(r, g, b), mn = Math.min(r, g, b), d = mx - mn;
  let h = 0;
  if (d > 0) {
    if (mx === r) h = 60 * (((g - b) / d) % 6);
    else if (mx === g) h = 60 * ((b - r) / d + 2);
    else h = 60 * ((r - g) / d + 4);
  }
  if (h < 0) h += 360;
  return [h, mx === 0 ? 0 : d / mx, mx / 255];
}

/** Pixels of the hue of `rgb` (±`dh` degrees, saturation ≥ 0.35, value ≥ 0.2) inside a rect:
 *  robust to lighting and anti-aliasing, unlike an exact colour match. */
export function countHue(img, rect, rgb, dh = 14) {
  const [h0] = hsv(...rgb);
  const [x0, y0, w, hgt] = rect.map(Math.round);
  let n = 0;
  for (let y = Math.max(0, y0); y < Math.min(img.height, y0 + hgt); y++) {
    for (let x = Math.max(0, x0); x < Math.min(img.width, x0 + w); x++) {
      const i = (y * img.width + x) * 4;
      const [h, s, v] = hsv(img.data[i], img.data[i + 1], img.data[i + 2]);
      const dist = Math.min(Math.abs(h - h0), 360 - Math.abs(h - h0));
      if (s >= 0.35 && v >= 0.2 && dist <= dh) n++;
    }
  }
  return n;
}

/** Mean luminance (0–255) inside a rect. */
export function meanLuminance(img, rect) {
  const [x0, y0, w, h] = rect.map(Math.round);
  let sum = 0, n = 0;
  for (let y = Math.max(0, y0); y < Math.min(img.height, y0 + h); y++) {
    for (let x = Math.max(0, x0); x < Math.min(img.width, x0 + w); x++) {
      const i = (y * img.width + x) * 4;
      sum += 0.2126 * img.data[i] + 0.7152 * img.data[i + 1] + 0.0722 * img.data[i + 2];
      n++;
    }
  }
  return n ? sum / n : 0;
}
