// Firefox ESR (Marionette) and WebKitGTK (WebKitWebDriver) behind one small interface for the
// smoke suite (engines.smoke.mjs), each under its own Xvfb display: a display, not headless
// mode, because headless Firefox gets no WebGL2 here. Debian's packages only (firefox-esr,
// webkit2gtk-driver, xvfb: scripts/setup.sh installs them).
//
// Console errors: both engines load the page through `serveInstrumented` (below), which puts
// a first <script> in index.html that records console.error, uncaught errors and unhandled
// rejections in `window.__consoleProblems` before anything else runs. Firefox additionally
// prints errors of web content to stderr ("JavaScript error: <url>, line …"), which the driver
// collects for the test server's origin. (Its stdout "console.error:" lines are not used: the
// browser's own components log there too, e.g. Remote Settings failing offline.)
import { spawn, execFileSync } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import { Marionette } from "./marionette.mjs";
import { WebDriver } from "./webdriver.mjs";
import { serve } from "./serve.mjs";

export const VIEWPORT = { width: 1280, height: 720 };
const FIREFOX = process.env.FIREFOX ?? "/usr/bin/firefox-esr";
const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER ?? "/usr/bin/WebKitWebDriver";

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Kills `proc` (Xvfb, a browser, a driver) if the test process ends without closing it. */
function killOnExit(proc) {
  const kill = () => proc.kill();
  process.once("exit", kill);
  proc.once("exit", () => process.off("exit", kill));
  return proc;
}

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

/** A free TCP port on 127.0.0.1. */
function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once("error", reject);
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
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

// W3C key codes of the keys the suite presses (https://www.w3.org/TR/webdriver2/#keyboard-actions).
export const KEYS = { Enter: "\uE007", Space: " ", Home: "\uE011", ArrowRight: "\uE014", Shift: "\uE008", Control: "\uE009" };

function keyActions(keys) {
  return keys.map((k) => ({ type: "keyDown", value: KEYS[k] ?? k })).concat(keys.slice().reverse().map((k) => ({ type: "keyUp", value: KEYS[k] ?? k })));
}

/** The operations every engine provides, on top of `perform(actions)`, `execute(script, args)`,
 *  `executeAsync(script, args)`, `navigate(url)`, `screenshotPng()` and `quit()`. */
class Engine {
  /** `press("Control", "a")`: the keys down in order, then up in reverse. */
  press(...keys) {
    return this.perform([{ type: "key", id: "kbd", actions: keyActions(keys) }]);
  }

  /** Types text one character at a time (as a user would: key events and text input). */
  type(text) {
    return this.perform([{ type: "key", id: "kbd", actions: [...text].flatMap((c) => keyActions([c])) }]);
  }

  /** Moves the mouse; the pointer stays there for the next actions (they are never released:
   *  releasing puts the pointer back at (0, 0), and every key action ends with its key up). */
  move(x, y) {
    return this.perform([{ type: "pointer", id: "mouse", parameters: { pointerType: "mouse" }, actions: [{ type: "pointerMove", duration: 0, origin: "viewport", x: Math.round(x), y: Math.round(y) }] }]);
  }

  /** Presses and releases the left button where the mouse is (a click, even for an app that
   *  draws one frame a second: egui sees the press and release within its click time). */
  mouseClick() {
    return this.perform([{ type: "pointer", id: "mouse", parameters: { pointerType: "mouse" }, actions: [{ type: "pointerDown", button: 0 }, { type: "pause", duration: 30 }, { type: "pointerUp", button: 0 }] }]);
  }

  /** The app's `window.__smclab` (crates/app/README.md), or null before the first frame. */
  async hook() {
    const s = await this.execute("var w = window.wrappedJSObject || window; return w.__smclab ? JSON.stringify(w.__smclab) : null;");
    return s ? JSON.parse(s) : null;
  }

  /** Console errors collected in the page (and, for Firefox, from its output). */
  async problems() {
    const page = await this.execute("var w = window.wrappedJSObject || window; return w.__consoleProblems ? Array.from(w.__consoleProblems) : ['the console capture script did not run'];");
    return [...page, ...this.logProblems];
  }

  /** Whether the engine exposes a WebGPU adapter to the page (resolved in the page). */
  webgpuAdapter() {
    return this.executeAsync(
      "var done = arguments[arguments.length - 1]; var n = navigator.gpu; if (!n) { done('no navigator.gpu'); return; }" +
        " n.requestAdapter().then(function (a) { done(a ? 'adapter' : 'navigator.gpu without an adapter'); }, function (e) { done('requestAdapter failed: ' + e); });",
    );
  }

  /** Makes the page's viewport exactly `VIEWPORT` (the window's chrome added around it). */
  async fitViewport() {
    for (let i = 0; i < 3; i++) {
      const [iw, ih, ow, oh] = await this.execute("return [innerWidth, innerHeight, outerWidth, outerHeight]");
      if (iw === VIEWPORT.width && ih === VIEWPORT.height) return;
      await this.setWindowSize(VIEWPORT.width + ow - iw, VIEWPORT.height + oh - ih);
      await sleep(300);
    }
    const [iw, ih] = await this.execute("return [innerWidth, innerHeight]");
    throw new Error(`viewport is ${iw}×${ih}, not ${VIEWPORT.width}×${VIEWPORT.height}`);
  }
}

/** Lines of a child's output stream, fed to `onLine`. */
function lines(stream, onLine) {
  let buf = "";
  stream.setEncoding("utf8");
  stream.on("data", (d) => {
    buf += d;
    let i;
    while ((i = buf.indexOf("\n")) >= 0) {
      onLine(buf.slice(0, i));
      buf = buf.slice(i + 1);
    }
  });
}

const FIREFOX_PREFS = {
  "marionette.port": 0, // a free port, written to <profile>/MarionetteActivePort
  "devtools.console.stdout.content": true,
  "layout.css.devPixelsPerPx": "1.0",
  "browser.shell.checkDefaultBrowser": false,
  "browser.startup.homepage_override.mstone": "ignore",
  "browser.aboutwelcome.enabled": false,
  "datareporting.policy.dataSubmissionEnabled": false,
  "toolkit.telemetry.reportingpolicy.firstRun": false,
  "app.update.disabledForTesting": true,
  "network.proxy.type": 0,
};

class Firefox extends Engine {
  static async launch(display, origin) {
    const profile = fs.mkdtempSync(path.join(os.tmpdir(), "smclab-firefox-"));
    fs.writeFileSync(path.join(profile, "user.js"), Object.entries(FIREFOX_PREFS).map(([k, v]) => `user_pref(${JSON.stringify(k)}, ${JSON.stringify(v)});\n`).join(""));
    // -remote-allow-system-access: Marionette's privileged ("chrome") context, for setPref.
    const proc = killOnExit(
      spawn(FIREFOX, ["--marionette", "-remote-allow-system-access", "-no-remote", "-profile", profile, "about:blank"], {
        env: { ...process.env, DISPLAY: display, MOZ_CRASHREPORTER_DISABLE: "1", MOZ_HEADLESS: "" },
        stdio: ["ignore", "pipe", "pipe"],
      }),
    );
    const ff = new Firefox();
    ff.proc = proc;
    ff.profile = profile;
    ff.logProblems = [];
    ff.log = [];
    const onLine = (l) => {
      ff.log.push(l);
      if (l.startsWith("JavaScript error: ") && l.includes(origin)) ff.logProblems.push(`firefox: ${l}`);
    };
    lines(proc.stdout, onLine);
    lines(proc.stderr, onLine);
    const portFile = path.join(profile, "MarionetteActivePort");
    const t0 = Date.now();
    while (!fs.existsSync(portFile) || !fs.readFileSync(portFile, "utf8").trim()) {
      if (proc.exitCode !== null) throw new Error(`firefox exited (${proc.exitCode}): ${ff.log.slice(-20).join("\n")}`);
      if (Date.now() - t0 > 60_000) throw new Error("firefox: no Marionette port after 60 s");
      await sleep(100);
    }
    ff.m = await Marionette.connect(Number(fs.readFileSync(portFile, "utf8").trim()));
    const caps = await ff.m.send("WebDriver:NewSession", { pageLoadStrategy: "normal" });
    ff.version = `Firefox ESR ${caps.capabilities.browserVersion}`;
    return ff;
  }

  async perform(actions) {
    await this.m.send("WebDriver:PerformActions", { actions });
  }

  execute(script, args = []) {
    return this.m.execute(script, args);
  }

  async executeAsync(script, args = []) {
    return (await this.m.send("WebDriver:ExecuteAsyncScript", { script, args })).value;
  }

  navigate(url) {
    return this.m.send("WebDriver:Navigate", { url });
  }

  setWindowSize(width, height) {
    return this.m.send("WebDriver:SetWindowRect", { width, height });
  }

  /** The viewport, as PNG bytes. */
  async screenshotPng() {
    return Buffer.from((await this.m.send("WebDriver:TakeScreenshot", { full: false })).value, "base64");
  }

  /** Sets a preference at run time (privileged "chrome" context), e.g. to switch WebGL off. */
  async setPref(name, value) {
    await this.m.send("Marionette:SetContext", { value: "chrome" });
    try {
      await this.m.execute("Services.prefs.setBoolPref(arguments[0], arguments[1]);", [name, value]);
    } finally {
      await this.m.send("Marionette:SetContext", { value: "content" });
    }
  }

  async quit() {
    await this.m.send("Marionette:Quit", { flags: ["eForceQuit"] }).catch(() => {});
    this.m.close();
    await exited(this.proc);
    fs.rmSync(this.profile, { recursive: true, force: true });
  }
}

class WebKit extends Engine {
  static async launch(display) {
    const port = await freePort();
    const proc = killOnExit(spawn(WEBKIT_DRIVER, [`--port=${port}`], { env: { ...process.env, DISPLAY: display }, stdio: ["ignore", "pipe", "pipe"] }));
    const wk = new WebKit();
    wk.proc = proc;
    wk.log = [];
    // MiniBrowser under automation ignores --enable-write-console-messages-to-stdout: the
    // page's own capture script (serveInstrumented) is the only console source here.
    wk.logProblems = [];
    lines(proc.stdout, (l) => wk.log.push(l));
    lines(proc.stderr, (l) => wk.log.push(l));
    wk.wd = await WebDriver.connect(`http://127.0.0.1:${port}`);
    const caps = await wk.wd.newSession({
      "webkitgtk:browserOptions": { binary: miniBrowser(), args: ["--automation"] },
      pageLoadStrategy: "normal",
    });
    wk.version = `WebKitGTK ${caps.browserVersion}`;
    return wk;
  }

  async perform(actions) {
    await this.wd.cmd("POST", "/actions", { actions });
  }

  execute(script, args = []) {
    return this.wd.execute(script, args);
  }

  executeAsync(script, args = []) {
    return this.wd.cmd("POST", "/execute/async", { script, args });
  }

  navigate(url) {
    return this.wd.cmd("POST", "/url", { url });
  }

  setWindowSize(width, height) {
    return this.wd.cmd("POST", "/window/rect", { width, height });
  }

  async screenshotPng() {
    return Buffer.from(await this.wd.cmd("GET", "/screenshot"), "base64");
  }

  async quit() {
    await this.wd.deleteSession().catch(() => {});
    this.proc.kill();
    await exited(this.proc);
  }
}

/** MiniBrowser of libwebkit2gtk-4.1-0 (the browser WebKitWebDriver automates). */
function miniBrowser() {
  if (process.env.WEBKIT_BROWSER) return process.env.WEBKIT_BROWSER;
  const arch = execFileSync("dpkg-architecture", ["-qDEB_HOST_MULTIARCH"], { encoding: "utf8" }).trim();
  return `/usr/lib/${arch}/webkit2gtk-4.1/MiniBrowser`;
}

function exited(proc) {
  if (proc.exitCode !== null || proc.signalCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    const t = setTimeout(() => {
      proc.kill("SIGKILL");
      resolve();
    }, 10_000);
    proc.once("exit", () => {
      clearTimeout(t);
      resolve();
    });
  });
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
