// run.js - one shading-render command line, run in headless Chromium
// through the browser build (scripts/web.sh --render and --run).
//
//   node web/run.js [--prog NAME] -- ARGS...
//   node web/run.js --serve PORT      build-web/ on localhost:PORT, until ^C
//
// Serves build-web/ on 127.0.0.1 (a free port), opens the page in
// chromium-headless-shell and waits for it to report.  The page runs
// shading-render.js with ARGS in the host's working directory: every file
// ARGS name (a scene, a saved state, a tour, an exercise) is handed to the
// page with the files beside it (a tour's scenes/), and every output ARGS
// name (-o, --save-state, --export-c) is written back where ARGS say.  The
// program's standard output and error are passed on, and its exit status
// is this script's; 1 when the browser fails or does not report in time.
// WEB_TIMING=1 adds the page's times to standard error: from navigation to
// the program's start (fetches, wasm compile) and its run.
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');
const { root, chromium, serveFile, startBrowser, stopBrowser, lastLines } = require('./browser.js');
const timeoutMs = 1000 * Number(process.env.WEB_TIMEOUT || 120);
const OUTPUT_FLAGS = new Set(['-o', '--output', '--save-state', '--export-c']);
const MAX_SIDE_FILES = 400, MAX_SIDE_BYTES = 8 << 20;

function fail(msg) {
  process.stderr.write(`web: ${msg}\n`);
  process.exit(1);
}

let argv = process.argv.slice(2), prog = 'shading-render', servePort = null;
while (argv.length && argv[0] !== '--') {
  if (argv[0] === '--prog' && argv.length > 1) { prog = argv[1]; argv = argv.slice(2); }
  else if (argv[0] === '--serve' && argv.length === 2 && /^\d+$/.test(argv[1])) { servePort = Number(argv[1]); argv = ['--']; }
  else { process.stderr.write(`web: run.js: unknown argument '${argv[0]}': expected --prog NAME or -- ARGS\n`); process.exit(2); }
}
const page = 'render.html';
const args = argv.slice(1);
if (!fs.existsSync(path.join(root, `${prog}.wasm`))) fail(`${path.join(root, prog)}.wasm is missing: run scripts/web.sh first`);

// Inputs: each existing file an argument names (alone or as --flag=FILE),
// and the files under its folder, so that a tour finds its scenes.
const inputs = new Map();          // absolute host path -> true
function addTree(dir, depth) {
  let names;
  try { names = fs.readdirSync(dir, { withFileTypes: true }); } catch (e) { return; }
  for (const d of names) {
    const p = path.join(dir, d.name);
    if (inputs.size >= MAX_SIDE_FILES) return;
    if (d.isFile() && fs.statSync(p).size <= MAX_SIDE_BYTES) inputs.set(p, true);
    else if (d.isDirectory() && depth > 0) addTree(p, depth - 1);
  }
}
// Outputs: the file after an output flag is written in the page to
// /sl-out/N and copied back to the host path here.
// The page's name keeps the host name's ending, which the program checks.
const outputs = [];
const pageOut = (host) => `/sl-out/${outputs.length - 1}${path.extname(host)}`;
const pageArgs = [];
for (let i = 0; i < args.length; i++) {
  let a = args[i], flag = null, value = a;
  const eq = a.startsWith('--') ? a.indexOf('=') : -1;
  if (eq > 0) { flag = a.slice(0, eq); value = a.slice(eq + 1); }
  if (OUTPUT_FLAGS.has(a) && i + 1 < args.length && args[i + 1] !== '-') {
    outputs.push(path.resolve(args[i + 1]));
    pageArgs.push(a, pageOut(args[i + 1]));
    i++;
    continue;
  }
  if (flag && OUTPUT_FLAGS.has(flag) && value !== '-') {
    outputs.push(path.resolve(value));
    pageArgs.push(`${flag}=${pageOut(value)}`);
    continue;
  }
  pageArgs.push(a);
  let st = null;
  try { st = value ? fs.statSync(value) : null; } catch (e) { st = null; }
  if (st && st.isFile()) {
    inputs.set(path.resolve(value), true);
    addTree(path.dirname(path.resolve(value)), 2);
  }
}
const job = {
  args: pageArgs,
  cwd: process.cwd(),
  files: [...inputs.keys()],
  timing: Boolean(process.env.WEB_TIMING),
  outputs: pageArgs.filter((a) => a.includes('/sl-out/')).map((a) => a.slice(a.indexOf('/sl-out/'))),
};

let browser = null, finished = false;
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://localhost');
  if (req.method === 'POST') {
    const chunks = [];
    req.on('data', (c) => chunks.push(c));
    req.on('end', () => {
      res.end('ok');
      const body = Buffer.concat(chunks);
      const m = url.pathname.match(/^\/sl-out\/(\d+)[^/]*$/);
      if (m && Number(m[1]) < outputs.length) fs.writeFileSync(outputs[Number(m[1])], body);
      else if (url.pathname === '/sl-done') done(JSON.parse(body.toString()));
    });
    return;
  }
  if (url.pathname === '/sl-job.json') {
    res.writeHead(200, { 'Content-Type': 'application/json' });
    return res.end(JSON.stringify(job));
  }
  const f = url.pathname.match(/^\/sl-file\/(\d+)$/);
  if (f && Number(f[1]) < job.files.length) return res.end(fs.readFileSync(job.files[Number(f[1])]));
  serveFile(url, res);
});

function done(r) {
  if (finished) return;
  finished = true;
  process.stdout.write(r.stdout || '');
  process.stderr.write(r.stderr || '');
  finish(typeof r.status === 'number' ? r.status : 1);
}

function finish(status) {
  server.close();
  stopBrowser(browser, () => process.exit(status));
}

if (servePort !== null) {
  server.listen(servePort, '127.0.0.1', () => {
    console.log(`web: serving ${root} at http://127.0.0.1:${servePort}/ (Ctrl+C stops)`);
  });
} else server.listen(0, '127.0.0.1', () => {
  const url = `http://127.0.0.1:${server.address().port}/${page}?prog=${prog}`;
  browser = startBrowser(url);
  browser.child.on('error', (e) => { if (!finished) { finished = true; process.stderr.write(`web: cannot start ${chromium}: ${e.message}\n`); finish(1); } });
  browser.child.on('exit', (code) => {
    if (finished) return;
    finished = true;
    process.stderr.write(`web: ${chromium} ended (status ${code}) before the page reported\n`);
    process.stderr.write(lastLines(browser) + '\n');
    finish(1);
  });
  setTimeout(() => {
    if (finished) return;
    finished = true;
    process.stderr.write(`web: the page did not report within ${timeoutMs / 1000} s; the browser's last lines:\n`);
    process.stderr.write(lastLines(browser) + '\n');
    finish(1);
  }, timeoutMs);
});
