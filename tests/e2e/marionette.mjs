// A small client of Firefox's Marionette protocol, enough for the smoke suite
// (engines.smoke.mjs). Hand-written because the npm clients of Marionette are unmaintained or
// pull in geckodriver (a download): the protocol is small. Each message on the TCP socket is
// `<byte length>:<JSON>`; a command is `[0, id, name, params]`, its answer
// `[1, id, error, result]`. The first message is the server's greeting.
// Commands: https://firefox-source-docs.mozilla.org/testing/marionette/Protocol.html
import net from "node:net";

export class Marionette {
  /** Connects to 127.0.0.1:`port`, retrying until Firefox listens (or `timeoutMs` passes). */
  static async connect(port, timeoutMs = 60_000) {
    const t0 = Date.now();
    for (;;) {
      try {
        const m = new Marionette();
        await m.#open(port);
        return m;
      } catch (e) {
        if (Date.now() - t0 > timeoutMs) throw new Error(`Marionette on port ${port}: ${e.message}`);
        await new Promise((r) => setTimeout(r, 250));
      }
    }
  }

  #socket = null;
  #buf = Buffer.alloc(0);
  #nextId = 1;
  #pending = new Map();
  #greeting = null;

  #open(port) {
    return new Promise((resolve, reject) => {
      const s = net.connect(port, "127.0.0.1");
      this.#greeting = { resolve, reject };
      s.once("error", reject);
      s.on("data", (d) => this.#onData(d));
      s.on("close", () => {
        for (const { reject: rj } of this.#pending.values()) rj(new Error("Marionette connection closed"));
        this.#pending.clear();
      });
      this.#socket = s;
    });
  }

  #onData(d) {
    this.#buf = Buffer.concat([this.#buf, d]);
    for (;;) {
      const colon = this.#buf.indexOf(0x3a);
      if (colon < 0) return;
      const len = Number(this.#buf.subarray(0, colon).toString("ascii"));
      if (this.#buf.length < colon + 1 + len) return;
      const msg = JSON.parse(this.#buf.subarray(colon + 1, colon + 1 + len).toString("utf8"));
      this.#buf = this.#buf.subarray(colon + 1 + len);
      if (this.#greeting) {
        const g = this.#greeting;
        this.#greeting = null;
        if (msg.marionetteProtocol !== 3) g.reject(new Error(`unexpected greeting ${JSON.stringify(msg)}`));
        else g.resolve();
        continue;
      }
      const [, id, error, result] = msg;
      const p = this.#pending.get(id);
      if (!p) continue;
      this.#pending.delete(id);
      if (error) p.reject(new Error(`${p.name}: ${error.error}: ${error.message}`));
      else p.resolve(result);
    }
  }

  /** Sends one command; resolves to its result, rejects with the protocol's error. */
  send(name, params = {}) {
    const id = this.#nextId++;
    const body = Buffer.from(JSON.stringify([0, id, name, params]), "utf8");
    return new Promise((resolve, reject) => {
      this.#pending.set(id, { resolve, reject, name });
      this.#socket.write(`${body.length}:`);
      this.#socket.write(body);
    });
  }

  /** Runs `script` (a function body; `arguments` are `args`) in the current context. */
  async execute(script, args = []) {
    const r = await this.send("WebDriver:ExecuteScript", { script, args });
    return r.value;
  }

  close() {
    this.#socket?.destroy();
  }
}
