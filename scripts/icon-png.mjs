// The app's icon (web/favicon.svg: a dark rounded square, a green tracking line, an orange and
// a blue dot) drawn as a PNG of any size, for the manifest (Android and some installers want
// PNG icons at 192 and 512 px besides the SVG). Hand-written because nothing on this machine
// rasterises SVG without a download: the three shapes are drawn analytically with 4×4
// supersampling and encoded with node's zlib (PNG: RGBA, 8 bits, no filter). Used by pwa.mjs.
import zlib from "node:zlib";

const BG = [0x1e, 0x1e, 0x1e], LINE = [0x1f, 0xaf, 0x46], ORANGE = [0xf0, 0x78, 0x14], BLUE = [0x28, 0x78, 0xe6];
// The SVG's shapes in its 64-unit viewBox.
const PATH = [[10, 50], [26, 30], [40, 38], [54, 14]];
const HALF_STROKE = 3, RADIUS = 12, DOT = 5;

function segDist(px, py, [ax, ay], [bx, by]) {
  const dx = bx - ax, dy = by - ay;
  const t = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/** The colour (RGBA) at a point of the 64-unit square, or null outside the rounded square. */
function sample(x, y) {
  const cx = Math.min(Math.max(x, RADIUS), 64 - RADIUS), cy = Math.min(Math.max(y, RADIUS), 64 - RADIUS);
  if (x < 0 || y < 0 || x > 64 || y > 64 || Math.hypot(x - cx, y - cy) > RADIUS) return null;
  if (Math.hypot(x - 26, y - 30) <= DOT) return ORANGE;
  if (Math.hypot(x - 40, y - 38) <= DOT) return BLUE;
  for (let i = 0; i + 1 < PATH.length; i++) if (segDist(x, y, PATH[i], PATH[i + 1]) <= HALF_STROKE) return LINE;
  return BG;
}

const CRC = new Uint32Array(256).map((_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(buf) {
  let c = 0xffffffff;
  for (const b of buf) c = CRC[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
  const len = Buffer.alloc(4);
  len.writeUInt32BE(data.length);
  const td = Buffer.concat([Buffer.from(type, "ascii"), data]);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(td));
  return Buffer.concat([len, td, crc]);
}

/** The icon as a `size`×`size` PNG (a Buffer). */
export function iconPng(size) {
  const S = 4; // supersamples per axis
  const raw = Buffer.alloc(size * (size * 4 + 1));
  for (let y = 0; y < size; y++) {
    raw[y * (size * 4 + 1)] = 0; // filter: none
    for (let x = 0; x < size; x++) {
      let r = 0, g = 0, b = 0, a = 0;
      for (let sy = 0; sy < S; sy++) {
        for (let sx = 0; sx < S; sx++) {
          const c = sample(((x + (sx + 0.5) / S) * 64) / size, ((y + (sy + 0.5) / S) * 64) / size);
          if (c) {
            r += c[0];
            g += c[1];
            b += c[2];
            a += 1;
          }
        }
      }
      const o = y * (size * 4 + 1) + 1 + x * 4;
      // Colour averaged over the covered samples, coverage as alpha (straight alpha).
      raw[o] = a ? Math.round(r / a) : 0;
      raw[o + 1] = a ? Math.round(g / a) : 0;
      raw[o + 2] = a ? Math.round(b / a) : 0;
      raw[o + 3] = Math.round((255 * a) / (S * S));
    }
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(size, 0);
  ihdr.writeUInt32BE(size, 4);
  ihdr[8] = 8; // bit depth
  ihdr[9] = 6; // RGBA
  return Buffer.concat([
    Buffer.from("89504e470d0a1a0a", "hex"),
    chunk("IHDR", ihdr),
    chunk("IDAT", zlib.deflateSync(raw, { level: 9 })),
    chunk("IEND", Buffer.alloc(0)),
  ]);
}
