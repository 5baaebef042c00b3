// compare.js - two PNGs of the same size, pixel by pixel, in 8-bit levels:
//   node web/compare.js A.png B.png [DIFF.png]
// prints "rmse=R off2=P max=M px=N": the RMSE over all channels, the share
// of pixels (in %) with a channel off by more than 2 levels, the largest
// difference.  Exit 0, or 2 when a file is no 8-bit RGB/RGBA PNG or the
// sizes differ.  With DIFF.png it also writes where they differ: A dimmed
// to a quarter, each pixel off by more than 2 levels in red (brighter the
// larger the difference).  PNGs through png.js.
'use strict';
const { die, readPng, writePng } = require('./png.js');

const [fa, fb, fdiff] = process.argv.slice(2);
if (!fa || !fb) die('usage: node web/compare.js A.png B.png [DIFF.png]');
const A = readPng(fa), B = readPng(fb);
if (A.w !== B.w || A.h !== B.h) die(`sizes differ: ${A.w}x${A.h} and ${B.w}x${B.h}`);
let sq = 0, off2 = 0, max = 0;
const n = A.w * A.h, diff = fdiff ? Buffer.alloc(3 * n) : null;
for (let i = 0; i < n; i++) {
  let worst = 0;
  for (let k = 0; k < 3; k++) {
    const d = Math.abs(A.rgb[3 * i + k] - B.rgb[3 * i + k]);
    sq += d * d;
    if (d > worst) worst = d;
  }
  if (worst > 2) off2++;
  if (worst > max) max = worst;
  if (diff)
    for (let k = 0; k < 3; k++)
      diff[3 * i + k] = worst > 2 ? (k === 0 ? 128 + Math.min(127, worst) : 0) : A.rgb[3 * i + k] >> 2;
}
if (diff) writePng(fdiff, A.w, A.h, diff);
console.log(`rmse=${Math.sqrt(sq / (3 * n)).toFixed(3)} off2=${(100 * off2 / n).toFixed(3)} max=${max} px=${off2}`);
