// png.js - 8-bit RGB/RGBA PNGs read into RGB and RGB written, for the web
// tests' checks (compare.js, heat_check.js): Node's zlib inflates and
// deflates; the filters are PNG's five.  A bad file ends the process with
// exit 2 and a one-line message naming it.
'use strict';
const fs = require('fs');
const zlib = require('zlib');

function die(msg) {
  process.stderr.write(`${require('path').basename(process.argv[1] || 'png.js', '.js')}: ${msg}\n`);
  process.exit(2);
}

function readPng(file) {
  let b;
  try {
    b = fs.readFileSync(file);
  } catch (e) {
    die(`cannot read '${file}': ${e.code || e.message}`);
  }
  if (b.length < 8 || b.toString('latin1', 1, 4) !== 'PNG') die(`'${file}' is not a PNG`);
  let off = 8, w = 0, h = 0, bpp = 0;
  const idat = [];
  while (off + 8 <= b.length) {
    const len = b.readUInt32BE(off), type = b.toString('latin1', off + 4, off + 8);
    const data = b.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      w = data.readUInt32BE(0); h = data.readUInt32BE(4);
      const depth = data[8], colour = data[9], interlace = data[12];
      if (depth !== 8 || (colour !== 2 && colour !== 6) || interlace)
        die(`'${file}': expected 8-bit RGB or RGBA, not interlaced (depth ${depth}, colour type ${colour})`);
      bpp = colour === 2 ? 3 : 4;
    } else if (type === 'IDAT') idat.push(data);
    else if (type === 'IEND') break;
    off += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = w * bpp, rgb = Buffer.alloc(w * h * 3), prev = Buffer.alloc(stride), cur = Buffer.alloc(stride);
  for (let y = 0; y < h; y++) {
    const f = raw[y * (stride + 1)], row = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? cur[i - bpp] : 0, up = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      let p;
      switch (f) {
        case 0: p = 0; break;
        case 1: p = a; break;
        case 2: p = up; break;
        case 3: p = (a + up) >> 1; break;
        case 4: {
          const pa = Math.abs(up - c), pb = Math.abs(a - c), pc = Math.abs(a + up - 2 * c);
          p = pa <= pb && pa <= pc ? a : pb <= pc ? up : c;
          break;
        }
        default: die(`'${file}': bad filter ${f} in row ${y}`);
      }
      cur[i] = (row[i] + p) & 255;
    }
    for (let x = 0; x < w; x++)
      for (let k = 0; k < 3; k++) rgb[(y * w + x) * 3 + k] = cur[x * bpp + k];
    cur.copy(prev);
  }
  return { w, h, rgb };
}

function writePng(file, w, h, rgb) {
  const chunk = (type, data) => {
    const len = Buffer.alloc(4), crc = Buffer.alloc(4), body = Buffer.concat([Buffer.from(type, 'latin1'), data]);
    len.writeUInt32BE(data.length);
    crc.writeUInt32BE(zlib.crc32(body) >>> 0);
    return Buffer.concat([len, body, crc]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0); ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8; ihdr[9] = 2; /* 8-bit RGB, deflate, no filter choice, no interlace */
  const raw = Buffer.alloc(h * (3 * w + 1));
  for (let y = 0; y < h; y++) rgb.copy(raw, y * (3 * w + 1) + 1, 3 * w * y, 3 * w * (y + 1));
  const png = Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr),
                             chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
  const tmp = `${file}.tmp${process.pid}`;
  fs.writeFileSync(tmp, png);
  fs.renameSync(tmp, file);
}

module.exports = { die, readPng, writePng };
