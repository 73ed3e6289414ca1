// The palettes of the npm peers for `bench/palette_quality.sh`: colorthief (modified median
// cut) and node-vibrant (MMCQ + the six Vibrant/Muted swatches), on the same picture and,
// for colorthief, the same number of colours. Prints {"colorthief": [...], "vibrant": [...]}.
// Usage: node palette_peers.mjs PEERS_DIR IMAGE N
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";

const [peers, image, countArg] = process.argv.slice(2);
const count = Number(countArg);
const mod = (p) => import(pathToFileURL(join(peers, "node_modules", p)).href);

const colorthief = await mod("colorthief/dist/index.js");
const { PNG } = await mod("pngjs/lib/png.js").then((m) => m.default ?? m);
const jpeg = await mod("jpeg-js/index.js").then((m) => m.default ?? m);
const { Vibrant } = await mod("node-vibrant/dist/esm/node.js");

// colorthief's Node loader wants sharp; decode with pngjs / jpeg-js instead (same pixels).
function decode(path) {
  const bytes = readFileSync(path);
  if (bytes[0] === 0x89) {
    const png = PNG.sync.read(bytes);
    return { data: new Uint8Array(png.data), width: png.width, height: png.height };
  }
  const j = jpeg.decode(bytes, { useTArray: true, formatAsRGBA: true });
  return { data: j.data, width: j.width, height: j.height };
}
colorthief.configure({ loader: { load: async (p) => decode(p) } });

const hex = (r, g, b) =>
  "#" + [r, g, b].map((v) => Math.round(v).toString(16).padStart(2, "0")).join("");
const t0 = performance.now();
const ct = await colorthief.getPalette(image, { colorCount: count, quality: 1, colorSpace: "rgb", ignoreWhite: false });
const t1 = performance.now();
const vib = await Vibrant.from(readFileSync(image)).quality(1).getPalette();
const t2 = performance.now();
const out = {
  colorthief: (ct ?? []).map((c) => c.hex()),
  vibrant: Object.values(vib).filter((s) => s).map((s) => hex(...s.rgb)),
  seconds: { colorthief: (t1 - t0) / 1000, vibrant: (t2 - t1) / 1000 },
};
console.log(JSON.stringify(out));
