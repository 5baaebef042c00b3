// browser.js - what run.js and page_test.js share: build-web/ served as
// static files, and headless Chromium started on WebGL 1 from SwiftShader
// with a profile of its own, stopped with its helpers and the profile
// removed.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawn } = require('child_process');

const root = process.env.WEB_BUILD_DIR || path.join(__dirname, '..', 'build-web');
const chromium = process.env.CHROMIUM || '/usr/lib/chromium/chromium-headless-shell';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
                '.json': 'application/json', '.css': 'text/css', '.png': 'image/png' };

// A file of root for a GET of url (a URL object); 404 when there is none.
// The path is normalized first, so no request reaches outside root.
function serveFile(url, res) {
  const p = path.join(root, path.normalize(decodeURIComponent(url.pathname)).replace(/^(\.\.[/\\])+/, ''));
  fs.readFile(p, (err, data) => {
    if (err) { res.writeHead(404); return res.end(); }
    res.writeHead(200, { 'Content-Type': types[path.extname(p)] || 'application/octet-stream' });
    res.end(data);
  });
}

// Starts the browser on url with extra flags; returns { child, profile, log }.
// WebGL 1 from SwiftShader (no GPU); no sandbox as root; none of the
// background connections a closed network refuses.
function startBrowser(url, extra = []) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sl-chromium-'));
  const log = path.join(profile, 'chromium.log');
  const flags = ['--headless', '--use-gl=angle', '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--disable-quic',
    '--disable-features=Translate,MediaRouter', '--enable-logging=stderr', '--v=0',
    `--user-data-dir=${profile}`, ...extra, url];
  if (process.getuid && process.getuid() === 0) flags.unshift('--no-sandbox');
  const out = fs.openSync(log, 'w');
  const child = spawn(chromium, flags, { stdio: ['ignore', out, out], detached: true });
  return { child, profile, log };
}

// The browser's last lines, for a failure's message.
function lastLines(b, n = 15) {
  try { return fs.readFileSync(b.log, 'utf8').split('\n').slice(-n).join('\n'); } catch (e) { return ''; }
}

// Stops b and removes its profile, then calls then(). The browser's helpers
// (GPU, renderer, network) share its process group and write to the
// profile until they end: the group is killed, and a profile that cannot
// be removed is reported, never the result.  WEB_KEEP=1 keeps the profile
// and its log, for a look.
function stopBrowser(b, then) {
  const end = () => {
    if (b && b.profile && !process.env.WEB_KEEP) {
      try {
        fs.rmSync(b.profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
      } catch (e) {
        process.stderr.write(`web: could not remove ${b.profile}: ${e.code || e.message}\n`);
      }
    } else if (b && b.profile) process.stderr.write(`web: browser log kept in ${b.log}\n`);
    then();
  };
  const c = b && b.child;
  if (c && c.exitCode === null && c.signalCode === null) {
    c.removeAllListeners('exit');
    c.on('exit', () => setTimeout(end, 200));
    try { process.kill(-c.pid, 'SIGKILL'); } catch (e) { c.kill('SIGKILL'); }
  } else {
    end();
  }
}

module.exports = { root, chromium, serveFile, startBrowser, stopBrowser, lastLines };
