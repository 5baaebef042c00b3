// heat_check.js - the error view by its definition (src/core/light/error_map.h):
//   node web/heat_check.js GEOMETRY.png REFERENCE.png ERROR.png
// GEOMETRY is the compared mode's picture, REFERENCE the per-pixel
// reference's and ERROR the error view's, all of one state.  Where either
// picture covers a pixel (not black: the scenes it is run on light every
// covered pixel), the error view must be the heat colour of the largest
// channel difference, or cyan where only one of them covers it.  Prints
// "checked=N differ=M" and exits 0 when no covered pixel differs, 1 when
// one does (the first named), 2 for a bad file or sizes that differ.
// This holds a build's error view to its own GL's picture: the page's
// heat map differs from the native one where the page's shading does.
'use strict';
const { die, readPng } = require('./png.js');

const HEAT_SCALE_LEVELS = 128;
const COVERAGE_RGB = [0, 255, 255];

// sl_heat_color: black -> red -> yellow -> white over 0..128 levels, each
// channel rounded as GL's unorm conversion rounds.
function heatColor(levels) {
  const t = Math.min(1, Math.max(0, levels / HEAT_SCALE_LEVELS));
  return [3 * t, 3 * t - 1, 3 * t - 2].map(c => Math.floor(Math.min(1, Math.max(0, c)) * 255 + 0.5));
}

const [fg, fr, fe] = process.argv.slice(2);
if (!fg || !fr || !fe) die('usage: node web/heat_check.js GEOMETRY.png REFERENCE.png ERROR.png');
const G = readPng(fg), R = readPng(fr), E = readPng(fe);
for (const [name, P] of [[fr, R], [fe, E]])
  if (P.w !== G.w || P.h !== G.h) die(`'${name}' is ${P.w}x${P.h}, expected ${G.w}x${G.h} as '${fg}'`);
const lit = (P, i) => P.rgb[3 * i] | P.rgb[3 * i + 1] | P.rgb[3 * i + 2];
let checked = 0, differ = 0, first = '';
for (let i = 0; i < G.w * G.h; i++) {
  const g = lit(G, i) !== 0, r = lit(R, i) !== 0;
  if (!g && !r) continue;
  let want = COVERAGE_RGB;
  if (g && r) {
    let d = 0;
    for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(G.rgb[3 * i + k] - R.rgb[3 * i + k]));
    want = heatColor(d);
  }
  checked++;
  const got = [0, 1, 2].map(k => E.rgb[3 * i + k]);
  if (got.some((v, k) => v !== want[k])) {
    if (!differ) first = ` first at (${i % G.w},${Math.floor(i / G.w)}): ${got} where ${want} was expected`;
    differ++;
  }
}
console.log(`checked=${checked} differ=${differ}${first}`);
process.exit(differ ? 1 : 0);
