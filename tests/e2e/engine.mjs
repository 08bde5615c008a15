// What the Firefox and WebKit drivers (firefox.mjs, webkit.mjs) share: the suite's operations
// on top of W3C actions and scripts, the app's hook, console problems, the viewport size, and
// the handling of their child processes.
import net from "node:net";

export const VIEWPORT = { width: 1280, height: 720 };

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Kills `proc` (Xvfb, a browser, a driver) if the test process ends without closing it. */
export function killOnExit(proc) {
  const kill = () => proc.kill();
  process.once("exit", kill);
  proc.once("exit", () => process.off("exit", kill));
  return proc;
}

/** A free TCP port on 127.0.0.1. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once("error", reject);
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

// W3C key codes of the keys the suite presses (https://www.w3.org/TR/webdriver2/#keyboard-actions).
export const KEYS = { Enter: "\uE007", Space: " ", Home: "\uE011", ArrowRight: "\uE014", Shift: "\uE008", Control: "\uE009" };

function keyActions(keys) {
  return keys.map((k) => ({ type: "keyDown", value: KEYS[k] ?? k })).concat(keys.slice().reverse().map((k) => ({ type: "keyUp", value: KEYS[k] ?? k })));
}

/** The operations every engine provides, on top of `perform(actions)`, `execute(script, args)`,
 *  `executeAsync(script, args)`, `navigate(url)`, `screenshotPng()` and `quit()`. */
export class Engine {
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
export function lines(stream, onLine) {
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

export function exited(proc) {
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
