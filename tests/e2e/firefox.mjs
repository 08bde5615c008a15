// Firefox ESR through Marionette (marionette.mjs), with a fresh profile per launch.
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { Marionette } from "./marionette.mjs";
import { Engine, killOnExit, lines, exited, sleep } from "./engine.mjs";

export const FIREFOX = process.env.FIREFOX ?? "/usr/bin/firefox-esr";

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

export class Firefox extends Engine {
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
