// page_test.js - the lab's page (index.html) in headless Chromium, used as a
// student uses it, through the DevTools protocol:
//   node --experimental-websocket web/page_test.js SHADING_RENDER OUT_DIR
// The page runs with --trace in its URL, so the lab prints a line per key
// and per frame (src/app/lab_window.c); each check waits for the line that
// says it happened:
//  - the URL's flags are the starting state, the canvas fills the window;
//  - keys, a mouse drag and the wheel do what they do natively (a key, a
//    turn, a notch deeper), and the window's resizing reaches the lab;
//  - s downloads the picture and the state, and SHADING_RENDER draws that
//    state file to the page's picture (within the web bound);
//  - a file chosen in the page's file input, and a file dropped on the
//    page, is opened: a saved state with --scene, a tour with --tour,
//    exercises with --exercise;
//  - a file the lab refuses is named, with the lab's reason, on the page;
//    one too large is refused before the lab sees it.
// Screenshots of the help at 400x300 and 1280x960 go to OUT_DIR for a look.
// Exit 0 when every check holds, 1 when one fails (each printed).
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');
const { execFileSync } = require('child_process');
const { serveFile, startBrowser, stopBrowser, lastLines } = require('./browser.js');
const { readPng } = require('./png.js');

const [native, outArg] = process.argv.slice(2);
if (!native || !outArg) {
  process.stderr.write('usage: node --experimental-websocket web/page_test.js SHADING_RENDER OUT_DIR\n');
  process.exit(2);
}
if (typeof WebSocket === 'undefined') {
  process.stderr.write(`page_test.js: Node ${process.version} has no WebSocket: run it with --experimental-websocket (Node 20) or on Node 22\n`);
  process.exit(2);
}
const out = path.resolve(outArg);
const downloads = path.join(out, 'downloads');
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(downloads, { recursive: true });
const WAIT_MS = 1000 * Number(process.env.WEB_TIMEOUT || 60);

let failures = 0;
const check = (ok, what, detail = '') => {
  console.log(`${ok ? 'ok' : 'FAIL'} ${what}${detail ? `: ${detail}` : ''}`);
  if (!ok) failures++;
  return ok;
};

// --- the DevTools protocol, flat sessions ----------------------------------
let ws = null, nextId = 1;
const pending = new Map(), listeners = [];
function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  ws.send(JSON.stringify({ id, method, params, sessionId }));
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject, method });
  });
}
function onMessage(ev) {
  const m = JSON.parse(ev.data);
  if (m.id && pending.has(m.id)) {
    const p = pending.get(m.id);
    pending.delete(m.id);
    if (m.error) p.reject(new Error(`${p.method}: ${m.error.message}`));
    else p.resolve(m.result);
  } else if (m.method) {
    for (const l of listeners.slice()) l(m);
  }
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// --- the page's printed lines ----------------------------------------------
let lines = [];
// The first line from index `from` on that test() accepts, or null after WAIT_MS.
async function waitLine(test, from = 0, ms = WAIT_MS) {
  const t0 = Date.now();
  for (;;) {
    for (let i = from; i < lines.length; i++) if (test(lines[i])) return { line: lines[i], at: i };
    if (Date.now() - t0 > ms) return null;
    await sleep(50);
  }
}
const field = (line, name) => {
  const m = line.match(new RegExp(`(?:^| )${name}=(\\S+)`));
  return m ? m[1] : null;
};
const frameWith = (pairs) => (l) => l.startsWith('frame ') &&
  Object.entries(pairs).every(([k, v]) => field(l, k) === String(v));

// A download named name: its PNG and the state beside it, once both are
// there (or after WAIT_MS); ok says whether they are.
async function download(name) {
  const png = path.join(downloads, name), ini = png.replace(/\.png$/, '.ini');
  const both = () => fs.existsSync(png) && fs.existsSync(ini);
  const t0 = Date.now();
  while (!both() && Date.now() - t0 < WAIT_MS) await sleep(100);
  return { png, ini, ok: both() };
}
// The state ini drawn natively at the picture pic's size, into OUT/name.
function drawnNatively(ini, pic, name) {
  const nat = path.join(out, name);
  execFileSync(native, ['--scene', ini, '--size', `${pic.w}x${pic.h}`, '-o', nat]);
  return nat;
}

async function main() {
  const server = http.createServer((req, res) => serveFile(new URL(req.url, 'http://localhost'), res));
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = startBrowser('about:blank', ['--remote-debugging-port=0', '--window-size=640,480']);
  const stop = (status) => {
    server.close();
    stopBrowser(browser, () => process.exit(status));
  };
  try {
    // Chromium writes its DevTools port and path into the profile.
    const portFile = path.join(browser.profile, 'DevToolsActivePort');
    const t0 = Date.now();
    while (!fs.existsSync(portFile) || fs.readFileSync(portFile, 'utf8').split('\n').length < 2) {
      if (Date.now() - t0 > WAIT_MS) throw new Error(`no DevTools port from the browser:\n${lastLines(browser)}`);
      await sleep(50);
    }
    const [port, wsPath] = fs.readFileSync(portFile, 'utf8').split('\n');
    ws = new WebSocket(`ws://127.0.0.1:${port}${wsPath}`);
    await new Promise((resolve, reject) => { ws.onopen = resolve; ws.onerror = () => reject(new Error('DevTools refused')); });
    ws.onmessage = onMessage;
    const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
    const { sessionId: s } = await send('Target.attachToTarget', { targetId, flatten: true });
    const page = (method, params) => send(method, params, s);
    listeners.push((m) => {
      if (m.sessionId !== s) return;
      if (m.method === 'Runtime.consoleAPICalled')
        lines.push(m.params.args.map((a) => (a.value !== undefined ? String(a.value) : '')).join(' '));
    });
    await page('Runtime.enable');
    await page('Page.enable');
    await page('DOM.enable');
    await send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads, eventsEnabled: true });
    const size = async (w, h) => page('Emulation.setDeviceMetricsOverride',
      { width: w, height: h, deviceScaleFactor: 1, mobile: false });
    const evaluate = async (expr) => (await page('Runtime.evaluate', { expression: expr, awaitPromise: true, returnByValue: true })).result.value;
    const key = async (k, code, text, modifiers = 0) => {
      await page('Input.dispatchKeyEvent', { type: 'keyDown', key: k, code, text, modifiers,
        windowsVirtualKeyCode: text ? text.toUpperCase().charCodeAt(0) : 0 });
      await page('Input.dispatchKeyEvent', { type: 'keyUp', key: k, code, modifiers });
    };
    // A new load each time (a URL differing only in its fragment would
    // not reload the page).
    let loads = 0;
    const navigate = async (hash) => {
      lines = [];
      await page('Page.navigate', { url: `${base}/index.html?load=${++loads}#${hash}` });
    };

    // The URL's flags, the canvas the window's size.
    await size(640, 480);
    await navigate('--trace&--scene=spot&--mode=flat&--depth=2');
    let f = await waitLine(frameWith({ mode: 'flat', depth: 2 }));
    check(f !== null, 'the URL starts the lab in its state (--scene=spot&--mode=flat&--depth=2)', f ? f.line : lines.slice(-3).join(' | '));
    if (!f) return stop(1);
    check(field(f.line, 'size') === '640x480', 'the canvas fills the window', `size=${field(f.line, 'size')}`);

    // Keys: 3 subdivides, + goes a level deeper, the right arrow turns.
    await key('3', 'Digit3', '3');
    f = await waitLine(frameWith({ mode: 'subdivide', depth: 2 }), f.at);
    check(f !== null, 'key 3: subdivide');
    await key('+', 'Equal', '+', 8);
    f = f && await waitLine(frameWith({ mode: 'subdivide', depth: 3 }), f.at);
    check(f !== null, 'key +: depth 3');
    const rot0 = f ? field(f.line, 'rotate') : null;
    await key('ArrowRight', 'ArrowRight', '');
    f = f && await waitLine((l) => l.startsWith('frame ') && field(l, 'rotate') !== rot0, f.at);
    check(f !== null, 'the right arrow turns the model', f ? `rotate ${rot0} -> ${field(f.line, 'rotate')}` : '');

    // A drag with the left button turns it; the wheel is a notch deeper.
    const rot1 = f ? field(f.line, 'rotate') : null;
    const mouse = (type, x, y, extra = {}) => page('Input.dispatchMouseEvent',
      { type, x, y, button: 'left', buttons: type === 'mouseReleased' ? 0 : 1, clickCount: 1, ...extra });
    await mouse('mousePressed', 320, 240);
    for (let i = 1; i <= 6; i++) await mouse('mouseMoved', 320 + 10 * i, 240 + 4 * i);
    await mouse('mouseReleased', 380, 264);
    f = f && await waitLine((l) => l.startsWith('frame ') && field(l, 'rotate') !== rot1, f.at);
    check(f !== null, 'a left drag turns the model', f ? `rotate ${rot1} -> ${field(f.line, 'rotate')}` : '');
    await page('Input.dispatchMouseEvent', { type: 'mouseWheel', x: 320, y: 240, deltaX: 0, deltaY: -100 });
    f = f && await waitLine(frameWith({ depth: 4 }), f.at);
    check(f !== null, 'the wheel away from the student: a level deeper (depth 4)');

    // The window resized: the lab's size follows.
    await size(800, 500);
    f = f && await waitLine(frameWith({ size: '800x500' }), f.at);
    check(f !== null, 'a resized window resizes the lab');

    // s: the picture and the state, downloaded.
    const before = f;
    await key('s', 'KeyS', 's');
    const saved = await waitLine((l) => /^saved .*\.png$/.test(l), before ? before.at : 0);
    check(saved !== null && saved.line === 'saved /lab-0001.png', 's saves, and says where (saved /lab-0001.png)',
      saved ? saved.line : '');
    const got = await download(saved ? path.basename(saved.line.slice(6)) : 'lab-0001.png');
    const pngPath = got.png, iniPath = got.ini;
    if (check(got.ok, 's downloads the picture and the state', fs.readdirSync(downloads).join(' '))) {
      const ini = fs.readFileSync(iniPath, 'utf8');
      check(/^mode = subdivide$/m.test(ini) && /^depth = 4$/m.test(ini), 'the downloaded state is the lab\'s (subdivide, depth 4)');
      // The state drawn natively at the picture's size: the page's picture.
      const pic = readPng(pngPath);
      const nat = drawnNatively(iniPath, pic, 'saved.native.png');
      const cmp = execFileSync('node', [path.join(__dirname, 'compare.js'), nat, pngPath, path.join(out, 'saved.diff.png')]).toString().trim();
      const rmse = Number(cmp.match(/rmse=(\S+)/)[1]), off = Number(cmp.match(/off2=(\S+)/)[1]);
      check(rmse <= 1.5 && off <= 0.2, 'the downloaded state, drawn natively, is the downloaded picture', cmp);
    }

    // p: the wireframe, at depth 4 drawn from buffer objects.  WebGL
    // rasterises lines otherwise than Mesa, so the bound above does not
    // hold; the page's lines must light about as many pixels as Mesa's
    // (they once lit none).
    f = f && await waitLine((l) => l.startsWith('frame '), before ? before.at : 0);
    await key('p', 'KeyP', 'p');
    f = f && await waitLine(frameWith({ polygon: 'line' }), f.at);
    check(f !== null, 'key p: the wireframe');
    await key('s', 'KeyS', 's');
    const saved2 = f && await waitLine((l) => l === 'saved /lab-0002.png', f.at);
    const wire = saved2 ? await download('lab-0002.png') : { ok: false };
    if (check(wire.ok, 's downloads the wireframe', fs.readdirSync(downloads).join(' '))) {
      const pic = readPng(wire.png);
      const nat = drawnNatively(wire.ini, pic, 'wire.native.png');
      const lit = (img) => {
        let n = 0;
        for (let i = 0; i < img.w * img.h; i++)
          if (Math.max(img.rgb[3 * i], img.rgb[3 * i + 1], img.rgb[3 * i + 2]) > 32) n++;
        return n;
      };
      const a = lit(readPng(nat)), b = lit(pic);
      check(a > 0 && Math.abs(b - a) <= 0.25 * a, 'the wireframe lights as many pixels as natively (within 25%)',
        `page ${b}, native ${a}`);
    }

    // Opening files.  choose(file): the file as if picked in the page's
    // file input; seen(until): the URL's fragment, the title and the
    // status line once until() accepts them (or the last read after
    // WAIT_MS), half a second after, so that a page reloading has settled.
    const choose = async (file) => {
      const { root: doc } = await page('DOM.getDocument');
      const { nodeId } = await page('DOM.querySelector', { nodeId: doc.nodeId, selector: '#open' });
      await page('DOM.setFileInputFiles', { nodeId, files: [file] });
    };
    const PAGE_SEEN = 'location.hash + " " + document.title + " | " + document.getElementById("status").textContent';
    const seen = async (until) => {
      let v = '';
      for (const t = Date.now(); Date.now() - t < WAIT_MS; await sleep(100)) {
        v = (await evaluate(PAGE_SEEN).catch(() => '')) || '';
        if (until(v)) break;
      }
      await sleep(500);
      return (await evaluate(PAGE_SEEN).catch(() => v)) || v;
    };

    // A saved state through the file input: --scene.
    const stateFile = path.join(out, 'my state.ini');
    execFileSync(native, ['--scene', 'highlight', '--mode', 'interpolate', '--depth', '5', '--save-state', stateFile]);
    await size(640, 480);
    await navigate('--trace');
    await waitLine((l) => l.startsWith('frame '));
    await choose(stateFile);
    let v = await seen((t) => t.includes('depth 5'));
    check(v.startsWith('#--scene=opened/my_state.ini ') && v.includes('interpolate, depth 5'),
      'a state chosen in the file input opens (--scene)', v);

    // A tour dropped on the page: --tour, at the first step's mode.
    const tour = path.resolve(__dirname, '..', 'tours', 'lecture10.ini');
    for (const type of ['dragEnter', 'dragOver', 'drop'])
      await page('Input.dispatchDragEvent', { type, x: 300, y: 200, data: { items: [], files: [tour], dragOperationsMask: 1 } });
    const stepState = path.join(out, 'tour-step1.ini');
    execFileSync(native, ['--tour', tour, '--step', '1', '--save-state', stepState]);
    const mode = fs.readFileSync(stepState, 'utf8').match(/^mode = (\S+)$/m)[1];
    v = await seen((t) => t.startsWith('#--tour='));
    check(v.startsWith('#--tour=tours/lecture10.ini ') && v.includes(mode) && v.endsWith(' | '),
      `a tour dropped on the page opens at its first step (${mode})`, v);

    // Exercises chosen: --exercise, the lab running.
    await choose(path.resolve(__dirname, '..', 'exercises', 'lecture10.ini'));
    v = await seen((t) => t.startsWith('#--exercise='));
    check(v.startsWith('#--exercise=exercises/lecture10.ini ') && v.endsWith(' | '),
      'exercises chosen open (--exercise), the lab running', v);

    // A file the lab refuses: its reason on the page.
    const bad = path.join(out, 'bad.ini');
    fs.writeFileSync(bad, '[view]\nmode = sideways\n');
    await choose(bad);
    v = await seen((t) => t.includes('sideways'));
    check(v.includes('sideways') && v.includes('status 2') && v.includes('to start afresh'),
      'a file the lab refuses: its reason on the page, and the way out',
      v.trim().replace(/\n/g, ' | '));

    // One too large: refused by the page, the lab left running.
    const big = path.join(out, 'big.ini');
    fs.writeFileSync(big, `; ${'x'.repeat(2 << 20)}\n`);
    await navigate('--trace');
    const running = await waitLine((l) => l.startsWith('frame '));
    check(running !== null, 'the page starts again after the lab stopped');
    await choose(big);
    v = await seen((t) => t.includes('MB'));
    check(v.startsWith('#--trace ') && v.includes("'big.ini' is 2.0 MB"), 'a file over 1 MB is refused, the lab kept', v);
    const n0 = lines.length;
    await key('2', 'Digit2', '2');
    const after = await waitLine(frameWith({ mode: 'interpolate' }), n0);
    const st = (await evaluate('document.getElementById("status").textContent')) || '';
    check(after !== null && st === '', 'the lab runs on under the refusal, which the next key clears', st);

    // The help at a small window and a projector's, for a look.
    for (const [w, h] of [[400, 300], [1280, 960]]) {
      await size(w, h);
      await navigate('--trace');
      const g = await waitLine(frameWith({ size: `${w}x${h}` }));
      await key('h', 'KeyH', 'h');
      if (g) await waitLine((l) => l.startsWith('frame '), g.at + 1);
      await sleep(300);
      const shot = await page('Page.captureScreenshot', { format: 'png' });
      fs.writeFileSync(path.join(out, `help-${w}x${h}.png`), Buffer.from(shot.data, 'base64'));
    }
    console.log(`screenshots of the help: ${out}/help-400x300.png, help-1280x960.png`);
    stop(failures ? 1 : 0);
  } catch (e) {
    console.log(`FAIL ${e.message}`);
    stop(1);
  }
}

main();
