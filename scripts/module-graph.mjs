#!/usr/bin/env node
// The module graph of every crate under crates/*/src, and the house limits it checks:
//   * no module cycle: a top-level module (src/x.rs or the directory src/x/) never uses one that
//     uses it back, directly or round a circle;
//   * no file in crates/app/src longer than 450 lines.
// A module "uses" another when one of its files names it through `crate::y`, `use crate::{y, …}`,
// `super::y` (resolved from the file's and any inline `mod`'s position) or a name the crate root
// re-exports from y (`pub use y::Name` in lib.rs/main.rs). Doc comments count (a doc link is a
// reference); plain comments and string literals do not.
//
// Hand-written (no npm dependency): the project's scripts run on a fresh clone before `npm ci`,
// and a Rust parser would be far more than these few token rules need.
//
//   node scripts/module-graph.mjs              check the repository (exit 1 on a violation)
//   node scripts/module-graph.mjs --graph      also print every crate's edges
//   node scripts/module-graph.mjs --self-test  check the checker on fixtures it writes to a temp dir

import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const MAX_APP_LINES = 450;

/** Source text without plain comments, string and char literals (doc comments are kept). */
export function stripCode(src) {
  let out = "";
  let i = 0;
  const n = src.length;
  while (i < n) {
    const c = src[i];
    const next = src[i + 1];
    if (c === "/" && next === "/") {
      const isDoc = src[i + 2] === "!" || (src[i + 2] === "/" && src[i + 3] !== "/");
      const end = src.indexOf("\n", i);
      const stop = end < 0 ? n : end;
      if (isDoc) out += src.slice(i, stop);
      i = stop;
      continue;
    }
    if (c === "/" && next === "*") {
      // Block comments nest in Rust.
      let depth = 1;
      i += 2;
      while (i < n && depth > 0) {
        if (src[i] === "/" && src[i + 1] === "*") {
          depth++;
          i += 2;
        } else if (src[i] === "*" && src[i + 1] === "/") {
          depth--;
          i += 2;
        } else i++;
      }
      out += " ";
      continue;
    }
    // Raw strings r"…", r#"…"#, br"…".
    const raw = /^b?r(#*)"/.exec(src.slice(i, i + 260));
    if (raw && !/[A-Za-z0-9_]/.test(src[i - 1] ?? "")) {
      const close = '"' + raw[1];
      const end = src.indexOf(close, i + raw[0].length);
      i = end < 0 ? n : end + close.length;
      out += '""';
      continue;
    }
    if (c === '"') {
      const start = ++i;
      while (i < n && src[i] !== '"') i += src[i] === "\\" ? 2 : 1;
      const body = src.slice(start, i);
      i++;
      // A string that is nothing but a path names code (serde's `with = "crate::j3"`).
      out += /^(?:crate|super)(?:::[A-Za-z_][A-Za-z0-9_]*)+$/.test(body) ? ` ${body} ` : '""';
      continue;
    }
    if (c === "'") {
      // A char literal ('x', '\n', '\u{1F600}', '"'); otherwise a lifetime or label.
      const lit = /^'(?:\\(?:u\{[0-9a-fA-F]{1,6}\}|x[0-9a-fA-F]{2}|.)|[^\\'\n])'/u.exec(src.slice(i, i + 12));
      if (lit) {
        i += lit[0].length;
        out += "' '";
        continue;
      }
    }
    out += c;
    i++;
  }
  return out;
}

/** The first path segment of each item of a `{…}` use group starting at `text[open]` = '{'. */
function groupHeads(text, open) {
  let depth = 0;
  let item = "";
  const heads = [];
  for (let i = open; i < text.length; i++) {
    const c = text[i];
    if (c === "{") {
      depth++;
      if (depth === 1) continue;
    } else if (c === "}") {
      depth--;
      if (depth === 0) {
        heads.push(item);
        break;
      }
    } else if (c === "," && depth === 1) {
      heads.push(item);
      item = "";
      continue;
    }
    if (depth === 1) item += c;
    else if (depth > 1 && !item.includes("::")) item += "::";
  }
  return heads
    .map((h) => /^\s*([A-Za-z_][A-Za-z0-9_]*)/.exec(h)?.[1])
    .filter((h) => h && h !== "self");
}

/**
 * Every path a file names, as absolute segment lists from the crate root, e.g. ["scenario", "J3"].
 * `modPath` is the file's module path (["x"] for src/x.rs, ["x", "y"] for src/x/y.rs).
 */
export function referencedPaths(code, modPath) {
  const refs = [];
  // Inline modules: track `mod name {` by brace depth, so `super::` inside `mod tests` resolves.
  const inline = [];
  let depth = 0;
  const tok = /\bmod\s+([A-Za-z_][A-Za-z0-9_]*)\s*\{|[{}]|((?:\$crate|\bcrate|\bsuper)(?:\s*::\s*super\b)*)\s*::\s*(\{|[A-Za-z_][A-Za-z0-9_]*)/g;
  let m;
  while ((m = tok.exec(code))) {
    if (m[1]) {
      depth++;
      inline.push({ name: m[1], depth });
      continue;
    }
    if (m[0] === "{") {
      depth++;
      continue;
    }
    if (m[0] === "}") {
      if (inline.length && inline[inline.length - 1].depth === depth) inline.pop();
      depth--;
      continue;
    }
    const head = m[2].replace(/\s+/g, "");
    const what = m[3];
    const at = m.index + m[0].length - m[3].length;
    let base;
    if (head === "crate" || head === "$crate") base = [];
    else {
      const ups = head.split("::").length;
      const here = [...modPath, ...inline.map((x) => x.name)];
      base = here.slice(0, Math.max(0, here.length - ups));
    }
    if (what === "{") {
      for (const h of groupHeads(code, at)) refs.push([...base, h]);
      // The group's own brace is counted by the tokenizer when it reaches it.
    } else {
      // The next segment too (crate::x::Name), for root re-exports.
      const rest = /^[A-Za-z_][A-Za-z0-9_]*(?:\s*::\s*([A-Za-z_][A-Za-z0-9_]*))?/.exec(code.slice(at));
      refs.push(rest && rest[1] ? [...base, what, rest[1]] : [...base, what]);
    }
  }
  return refs;
}

/** Names the crate root re-exports: `pub use x::…::Name;` and `pub use x::{A, b::B};` → Name → x. */
export function rootReexports(rootCode) {
  const map = new Map();
  const re = /\bpub\s+use\s+(?:crate\s*::\s*)?([A-Za-z_][A-Za-z0-9_]*)\s*::\s*([^;]*);/g;
  let m;
  while ((m = re.exec(rootCode))) {
    const module = m[1];
    const rest = m[2];
    const names = rest.match(/[A-Za-z_][A-Za-z0-9_]*(?=\s*(?:[,}]|$))|(?<=\bas\s+)[A-Za-z_][A-Za-z0-9_]*/g) ?? [];
    for (const n of names) if (n !== "self" && n !== "as") map.set(n, module);
  }
  return map;
}

function rsFiles(dir) {
  const out = [];
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) out.push(...rsFiles(p));
    else if (e.name.endsWith(".rs")) out.push(p);
  }
  return out;
}

/** The module graph of one crate's src/: Map<module, Set<module>> and the files of each module. */
export function crateGraph(src) {
  const files = rsFiles(src);
  const modules = new Map(); // name -> files
  const rootFiles = [];
  for (const f of files) {
    const rel = path.relative(src, f).split(path.sep);
    if (rel.length === 1 && (rel[0] === "lib.rs" || rel[0] === "main.rs")) {
      rootFiles.push(f);
      continue;
    }
    if (rel[0] === "bin") continue; // separate binary crates
    const name = rel[0].replace(/\.rs$/, "");
    if (!modules.has(name)) modules.set(name, []);
    modules.get(name).push(f);
  }
  const reexports = new Map();
  for (const f of rootFiles) {
    for (const [k, v] of rootReexports(stripCode(fs.readFileSync(f, "utf8")))) reexports.set(k, v);
  }
  const graph = new Map([...modules.keys()].map((m) => [m, new Set()]));
  const why = new Map(); // "a->b" -> "file: path"
  for (const [name, fs_] of modules) {
    for (const f of fs_) {
      const rel = path.relative(src, f).split(path.sep);
      let modPath = rel.map((s) => s.replace(/\.rs$/, ""));
      if (modPath[modPath.length - 1] === "mod") modPath = modPath.slice(0, -1);
      const code = stripCode(fs.readFileSync(f, "utf8"));
      for (const ref of referencedPaths(code, modPath)) {
        let target = ref[0];
        if (ref.length === 0) continue;
        if (!modules.has(target)) {
          target = reexports.get(ref[0]);
          if (!target && ref[0] === undefined) continue;
        }
        if (!target || target === name || !modules.has(target)) continue;
        graph.get(name).add(target);
        const key = `${name}->${target}`;
        if (!why.has(key)) why.set(key, `${path.relative(process.cwd(), f)}: ${ref.join("::")}`);
      }
    }
  }
  return { graph, why };
}

/** Every elementary cycle's strongly connected component, each with one concrete circle. */
export function findCycles(graph) {
  // Tarjan's strongly connected components; each component of more than one module is a knot.
  let index = 0;
  const idx = new Map();
  const low = new Map();
  const stack = [];
  const on = new Set();
  const comps = [];
  const visit = (v) => {
    idx.set(v, index);
    low.set(v, index);
    index++;
    stack.push(v);
    on.add(v);
    for (const w of [...graph.get(v)].sort()) {
      if (!idx.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v), low.get(w)));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v), idx.get(w)));
    }
    if (low.get(v) === idx.get(v)) {
      const comp = [];
      let w;
      do {
        w = stack.pop();
        on.delete(w);
        comp.push(w);
      } while (w !== v);
      if (comp.length > 1) comps.push(comp.sort());
    }
  };
  for (const v of [...graph.keys()].sort()) if (!idx.has(v)) visit(v);
  // One circle through each component: breadth-first from its first module back to itself.
  return comps.map((comp) => {
    const inComp = new Set(comp);
    const start = comp[0];
    const prev = new Map();
    const queue = [start];
    const seen = new Set([start]);
    let end = null;
    while (queue.length && end === null) {
      const v = queue.shift();
      for (const w of [...graph.get(v)].sort()) {
        if (!inComp.has(w)) continue;
        if (w === start) {
          end = v;
          break;
        }
        if (!seen.has(w)) {
          seen.add(w);
          prev.set(w, v);
          queue.push(w);
        }
      }
    }
    const circle = [start];
    for (let v = end; v !== start; v = prev.get(v)) circle.splice(1, 0, v);
    circle.push(start);
    return { modules: comp, circle };
  });
}

/** Checks every crate under `root`/crates; returns the problems as lines of text. */
export function check(root, { printGraph = false, log = console.log } = {}) {
  const problems = [];
  const cratesDir = path.join(root, "crates");
  for (const c of fs.readdirSync(cratesDir).sort()) {
    const src = path.join(cratesDir, c, "src");
    if (!fs.existsSync(src)) continue;
    const { graph, why } = crateGraph(src);
    if (printGraph) {
      log(`crates/${c}:`);
      for (const [m, ts] of [...graph].sort()) log(`  ${m} -> ${[...ts].sort().join(", ") || "(none)"}`);
    }
    for (const { modules, circle } of findCycles(graph)) {
      const steps = circle.slice(0, -1).map((m, i) => `    ${m} -> ${circle[i + 1]}   (${why.get(`${m}->${circle[i + 1]}`)})`);
      problems.push(
        `crates/${c}: module cycle ${circle.join(" -> ")} (knot: ${modules.join(", ")})\n${steps.join("\n")}`,
      );
    }
  }
  const app = path.join(cratesDir, "app", "src");
  if (fs.existsSync(app)) {
    for (const f of rsFiles(app).sort()) {
      const text = fs.readFileSync(f, "utf8");
      const lines = text.split("\n").length - (text.endsWith("\n") ? 1 : 0);
      if (lines > MAX_APP_LINES) {
        problems.push(`${path.relative(root, f)}: ${lines} lines (limit ${MAX_APP_LINES})`);
      }
    }
  }
  return problems;
}

function selfTest() {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "module-graph-"));
  const write = (rel, text) => {
    const p = path.join(tmp, rel);
    fs.mkdirSync(path.dirname(p), { recursive: true });
    fs.writeFileSync(p, text);
  };
  let failed = 0;
  const expect = (cond, what) => {
    if (!cond) {
      failed++;
      console.error(`self-test FAILED: ${what}`);
    }
  };
  try {
    // A crate with a circle a -> b -> c -> a, through `use crate::{..}`, a dir module, `super::`
    // and a root re-export; and decoys that must not count (comments, strings, inline tests).
    write("crates/knot/src/lib.rs", "pub mod a;\npub mod b;\npub mod c;\npub mod d;\npub use c::Gamma;\n");
    write("crates/knot/src/a.rs", "use crate::{d::X, b::{self, Beta}};\n// crate::c is only a comment\n");
    write("crates/knot/src/b/mod.rs", "mod inner;\n");
    write("crates/knot/src/b/inner.rs", "pub fn f() -> super::super::Gamma { todo!() }\n");
    write("crates/knot/src/c.rs", 'pub struct Gamma; const S: &str = "not crate::d"; fn g() { super::a::h(); }\n');
    write("crates/knot/src/d.rs", "pub struct X;\n#[cfg(test)]\nmod tests { use super::a; }\n");
    // An acyclic crate: a chain with doc links and re-exports, an inline mod's super.
    write("crates/fine/src/lib.rs", "pub mod w;\npub mod x;\npub mod y;\npub mod z;\npub use z::Zed;\n");
    write("crates/fine/src/w.rs", '#[serde(with = "crate::x::helper")]\nstruct W;\n');
    write("crates/fine/src/x.rs", "//! See [`crate::Zed`].\nuse crate::y::Y;\nmod t { use super::super::z; }\n");
    write("crates/fine/src/y.rs", "pub struct Y(crate::z::Zed);\nlet c = '\"'; let s = r#\"crate::x\"#;\n");
    write("crates/fine/src/z.rs", "pub struct Zed;\n#[cfg(test)]\nmod tests { use super::*; }\n");
    const knot = crateGraph(path.join(tmp, "crates/knot/src")).graph;
    expect([...knot.get("a")].sort().join() === "b,d", `a uses b and d, got ${[...knot.get("a")]}`);
    expect([...knot.get("b")].join() === "c", `b uses c (super::super::Gamma), got ${[...knot.get("b")]}`);
    expect([...knot.get("c")].join() === "a", `c uses a (super::a), got ${[...knot.get("c")]}`);
    expect(knot.get("d").size === 0, `d's inline tests use d itself, got ${[...knot.get("d")]}`);
    const cycles = findCycles(knot);
    expect(
      cycles.length === 1 && cycles[0].circle.join(" -> ") === "a -> b -> c -> a",
      `the circle a -> b -> c -> a is found, got ${JSON.stringify(cycles)}`,
    );
    const fine = crateGraph(path.join(tmp, "crates/fine/src")).graph;
    expect([...fine.get("x")].sort().join() === "y,z", `x uses y and z, got ${[...fine.get("x")]}`);
    expect([...fine.get("y")].join() === "z", `y uses z only, got ${[...fine.get("y")]}`);
    expect([...fine.get("w")].join() === "x", `w uses x through serde's with, got ${[...fine.get("w")]}`);
    expect(findCycles(fine).length === 0, "the acyclic crate passes");
    // The line limit on crates/app/src.
    write("crates/app/src/lib.rs", "pub mod big;\n");
    write("crates/app/src/big.rs", "// line\n".repeat(MAX_APP_LINES + 1));
    write("crates/app/src/ok.rs", "// line\n".repeat(MAX_APP_LINES));
    const problems = check(tmp, { log: () => {} });
    expect(problems.some((p) => p.startsWith("crates/knot: module cycle a -> b -> c -> a")), "check reports the knot");
    expect(!problems.some((p) => p.startsWith("crates/fine")), "check passes the acyclic crate");
    expect(problems.some((p) => p.includes("big.rs: 451 lines")), "check reports a 451-line app file");
    expect(!problems.some((p) => p.includes("ok.rs")), "a 450-line app file passes");
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
  if (failed) {
    console.error(`module-graph self-test: ${failed} failure(s)`);
    process.exit(1);
  }
  console.log("module-graph self-test: ok");
}

if (process.argv[1] && fileURLToPath(import.meta.url) === path.resolve(process.argv[1])) {
  const args = process.argv.slice(2);
  if (args.includes("--self-test")) {
    selfTest();
  } else {
    const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
    const problems = check(root, { printGraph: args.includes("--graph") });
    for (const p of problems) console.error(p);
    if (problems.length) {
      console.error(`module-graph: ${problems.length} problem(s)`);
      process.exit(1);
    }
    console.log("module-graph: no module cycle, no app file over 450 lines");
  }
}
