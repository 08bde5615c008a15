// Firefox ESR (Marionette) and WebKitGTK (WebKitWebDriver) behind one small interface for the
// smoke suite (engines.smoke.mjs), each under its own Xvfb display: a display, not headless
// mode, because headless Firefox gets no WebGL2 here. Debian's packages only (firefox-esr,
// webkit2gtk-driver, xvfb: scripts/setup.sh installs them). The drivers are firefox.mjs and
// webkit.mjs, their shared operations engine.mjs.
//
// Console errors: both engines load the page through `serveInstrumented` (below), which puts
// a first <script> in index.html that records console.error, uncaught errors and unhandled
// rejections in `window.__consoleProblems` before anything else runs. Firefox additionally
// prints errors of web content to stderr ("JavaScript error: <url>, line …"), which the driver
// collects for the test server's origin. (Its stdout "console.error:" lines are not used: the
// browser's own components log there too, e.g. Remote Settings failing offline.)
import { spawn, execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { serve } from "./serve.mjs";
import { killOnExit } from "./engine.mjs";
import { Firefox, FIREFOX } from "./firefox.mjs";
import { WebKit, WEBKIT_DRIVER } from "./webkit.mjs";

export { VIEWPORT } from "./engine.mjs";

/** Starts `Xvfb` on a free display (it writes the number to `-displayfd`). */
export async function startXvfb() {
  const p = killOnExit(spawn("Xvfb", ["-displayfd", "3", "-screen", "0", "1600x1000x24", "-nolisten", "tcp"], {
    stdio: ["ignore", "ignore", "pipe", "pipe"],
  }));
  let err = "";
  p.stderr.on("data", (d) => (err += d));
  const display = await new Promise((resolve, reject) => {
    let out = "";
    p.stdio[3].on("data", (d) => {
      out += d;
      if (out.includes("\n")) resolve(`:${out.trim()}`);
    });
    p.once("exit", (code) => reject(new Error(`Xvfb exited (${code}): ${err.slice(-500)}`)));
    p.once("error", (e) => reject(new Error(`cannot start Xvfb (scripts/setup.sh installs xvfb): ${e.message}`)));
  });
  return { display, close: () => p.kill() };
}

/** The script put first into index.html's <head>: records console errors for the tests. */
const CAPTURE = `<script>(function () {
  var list = (window.__consoleProblems = []);
  var orig = console.error;
  console.error = function () {
    try { list.push("console error: " + Array.prototype.map.call(arguments, String).join(" ")); } catch (e) {}
    return orig.apply(console, arguments);
  };
  window.addEventListener("error", function (ev) {
    list.push(ev.message ? "page error: " + ev.message : "failed to load: " + ((ev.target && (ev.target.src || ev.target.href)) || "?"));
  }, true);
  window.addEventListener("unhandledrejection", function (ev) { list.push("unhandled rejection: " + String(ev.reason)); });
})();</script>`;

/** Serves `dist` like serve.mjs, with the console capture script first in index.html. */
export async function serveInstrumented(dist) {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "smclab-dist-"));
  fs.cpSync(dist, tmp, { recursive: true });
  const index = path.join(tmp, "index.html");
  const html = fs.readFileSync(index, "utf8");
  if (!/<head>/i.test(html)) throw new Error("dist/index.html has no <head>");
  fs.writeFileSync(index, html.replace(/<head>/i, (m) => `${m}${CAPTURE}`));
  const s = await serve(tmp, 0);
  return {
    url: s.url,
    close: () => {
      s.server.close();
      fs.rmSync(tmp, { recursive: true, force: true });
    },
  };
}

/** What an engine needs installed, or null when it is there. */
export function missing(name) {
  const need = name === "firefox" ? [FIREFOX] : [WEBKIT_DRIVER];
  return need.filter((f) => !fs.existsSync(f)).concat(has("Xvfb") ? [] : ["Xvfb"]).join(", ") || null;
}

function has(cmd) {
  try {
    execFileSync("sh", ["-c", `command -v ${cmd}`], { stdio: "ignore" });
    return true;
  } catch {
    return false;
  }
}

/** Launches `firefox` or `webkit` on `display`; `origin` is the test server's (for logs). */
export async function launchEngine(name, display, origin) {
  const e = name === "firefox" ? await Firefox.launch(display, origin) : name === "webkit" ? await WebKit.launch(display) : null;
  if (!e) throw new Error(`unknown engine ${name} (firefox or webkit)`);
  await e.fitViewport();
  return e;
}
