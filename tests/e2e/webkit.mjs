// WebKitGTK through Debian's WebKitWebDriver (W3C WebDriver over HTTP, webdriver.mjs), which
// launches MiniBrowser in automation mode.
import { spawn, execFileSync } from "node:child_process";
import { WebDriver } from "./webdriver.mjs";
import { Engine, killOnExit, lines, exited, freePort } from "./engine.mjs";

export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER ?? "/usr/bin/WebKitWebDriver";

export class WebKit extends Engine {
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
