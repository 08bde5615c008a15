// A tiny static file server for dist/ (no npm dependencies). Used by the browser tests and
// runnable alone: `node tests/e2e/serve.mjs [dir] [port] [prefix]` prints the URL. With a
// prefix (e.g. `/smclab/`) the files are served under that path only, as a host serving the
// build in a sub-directory would (everything else is 404).
import http from "node:http";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
  ".ico": "image/x-icon",
};

/** Serves `root` on 127.0.0.1:`port` (0 = a free port) under `prefix` (a path that starts and
 *  ends with `/`). Resolves to { server, url, close() } (close also drops open connections). */
export function serve(root, port = 0, prefix = "/") {
  if (!prefix.startsWith("/") || !prefix.endsWith("/")) throw new Error(`prefix must start and end with /: ${prefix}`);
  const base = path.resolve(root);
  const server = http.createServer((req, res) => {
    let rel;
    try {
      rel = decodeURIComponent(new URL(req.url, "http://x").pathname);
    } catch {
      res.writeHead(400).end("bad url");
      return;
    }
    if (rel + "/" === prefix) {
      res.writeHead(301, { location: prefix }).end();
      return;
    }
    if (!rel.startsWith(prefix)) {
      res.writeHead(404, { "content-type": "text/plain" }).end("not found (outside the prefix)");
      return;
    }
    rel = rel.slice(prefix.length - 1);
    if (rel.endsWith("/")) rel += "index.html";
    const file = path.resolve(base, "." + rel);
    if (!file.startsWith(base + path.sep) && file !== base) {
      res.writeHead(403).end("forbidden");
      return;
    }
    fs.readFile(file, (err, data) => {
      if (err) {
        res.writeHead(404, { "content-type": "text/plain" }).end("not found");
        return;
      }
      res.writeHead(200, {
        "content-type": TYPES[path.extname(file)] ?? "application/octet-stream",
        "cache-control": "no-store",
      });
      res.end(data);
    });
  });
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(port, "127.0.0.1", () => {
      const { port: p } = server.address();
      const close = () =>
        new Promise((done) => {
          server.close(() => done());
          server.closeAllConnections();
        });
      resolve({ server, url: `http://127.0.0.1:${p}${prefix}`, port: p, close });
    });
  });
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const root = process.argv[2] ?? "dist";
  const port = Number(process.argv[3] ?? 0);
  const { url } = await serve(root, port, process.argv[4] ?? "/");
  console.log(`serving ${root} at ${url}`);
}
