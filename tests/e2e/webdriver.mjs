// A minimal W3C WebDriver client over HTTP (Node's fetch), for Debian's `WebKitWebDriver`
// (webkit2gtk-driver): sessions, navigation, scripts, actions and screenshots are all the
// smoke suite needs, so no npm client (selenium-webdriver would fetch its own drivers).
// Endpoints: https://www.w3.org/TR/webdriver2/#endpoints

export class WebDriver {
  /** `base` is the driver's URL (http://127.0.0.1:port); waits until it answers /status. */
  static async connect(base, timeoutMs = 30_000) {
    const t0 = Date.now();
    for (;;) {
      try {
        const r = await fetch(`${base}/status`);
        if (r.ok) return new WebDriver(base);
      } catch {
        // not listening yet
      }
      if (Date.now() - t0 > timeoutMs) throw new Error(`no WebDriver at ${base}`);
      await new Promise((r) => setTimeout(r, 200));
    }
  }

  constructor(base) {
    this.base = base;
    this.session = null;
  }

  /** One command of the session (`path` below /session/{id}), or of the driver when there is
   *  no session yet; resolves to its `value`, throws the protocol's error and message. */
  async cmd(method, path, body) {
    const url = this.session ? `${this.base}/session/${this.session}${path}` : `${this.base}${path}`;
    const r = await fetch(url, {
      method,
      headers: { "content-type": "application/json; charset=utf-8" },
      body: body === undefined ? undefined : JSON.stringify(body),
    });
    const j = await r.json();
    if (!r.ok || (j.value && j.value.error)) throw new Error(`${method} ${path}: ${j.value?.error}: ${j.value?.message}`);
    return j.value;
  }

  async newSession(capabilities) {
    const v = await this.cmd("POST", "/session", { capabilities: { alwaysMatch: capabilities } });
    this.session = v.sessionId;
    return v.capabilities;
  }

  async deleteSession() {
    if (!this.session) return;
    await this.cmd("DELETE", "");
    this.session = null;
  }

  /** Runs `script` (a function body; `arguments` are `args`) in the page. */
  execute(script, args = []) {
    return this.cmd("POST", "/execute/sync", { script, args });
  }
}
