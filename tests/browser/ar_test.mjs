// The AR view (/ar) in headless Chromium with the npm `iwer` WebXR emulator (issue 16): runs
// `cellguard monitor` on sim:intrusions with --http, opens /ar with the token, enters an
// immersive-ar session, registers the view by "touching" the four markers the server sends
// (with the engine cell's nominal projector calibration: the points that projector shows, under
// its image's corners 20 % in) with the emulated controller at the places a known
// robot-to-room transform puts them, and checks that the
// solved transform is that one (small residual), that live frames arrive and are drawn, and
// that the fence drawn in the room lies on the danger zone mask's border within one cell.
//
//   node ar_test.mjs --cellguard build/cellguard --out DIR
//
// Exits 0 when every check passes, 1 on a failure, 77 (CTest's skip) when Chromium cannot start.
import {spawn} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {createRequire} from 'node:module';

import {check, finish, freePort, launchBrowser, parseArgs, sleep, until} from './support.mjs';

const ROOT = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', '..');
const require = createRequire(import.meta.url);
const IWER = fs.readFileSync(require.resolve('iwer/build/iwer.min.js'), 'utf8');

function args() {
  return parseArgs('ar_test.mjs --cellguard EXE --out DIR');
}

// The robot-to-room transform the test places the cell with (column-major 4x4): the robot
// frame's z up becomes y up, then 30° about the vertical and 0.5 m right, 1.2 m ahead.
function trueTransform() {
  const a = Math.PI / 6;
  const c = Math.cos(a), s = Math.sin(a);
  // room = Ry(a) * [x, z, -y] + t: the robot's z up is the room's y up.
  const m = [[c, -s, 0], [0, 0, 1], [-s, -c, 0]];
  const t = [0.5, 0.0, -1.2];
  return {
    apply: (p) => [0, 1, 2].map((r) => m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + t[r]),
    invert: (q) => {
      const d = [q[0] - t[0], q[1] - t[1], q[2] - t[2]];
      return [0, 1, 2].map((k) => m[0][k] * d[0] + m[1][k] * d[1] + m[2][k] * d[2]);
    },
  };
}

// The table homography of the engine cell's nominal projector, from its pose file (row-major).
function projectorHomography() {
  const text = fs.readFileSync(path.join(ROOT, 'config/cells/engine_assembly_projector_pose.yaml'), 'utf8');
  const block = text.slice(text.indexOf('H_projector_table'));
  return block.match(/data: \[([^\]]*)\]/)[1].split(',').map(Number);
}

// The markers are the server's, and lie under the projector's pixels 20 % in from its corners.
function markerChecks(m) {
  check(Array.isArray(m.server) && m.server.length === 4, `the server sends 4 markers`);
  if (!Array.isArray(m.server)) return;
  const same = m.server.every((s, i) => m.page[i] && m.page[i][0] === s.x && m.page[i][1] === s.y &&
                                        m.page[i][2] === s.z);
  check(same && m.page.length === 4, 'the page registers with the server\'s markers');
  const H = projectorHomography();
  const want = [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8]].map(([u, v]) => [u * 1920, v * 1080]);
  let worst = 0;
  m.server.forEach((s, i) => {
    const w = H[6] * s.x + H[7] * s.y + H[8];
    const px = [(H[0] * s.x + H[1] * s.y + H[2]) / w, (H[3] * s.x + H[4] * s.y + H[5]) / w];
    worst = Math.max(worst, Math.hypot(px[0] - want[i][0], px[1] - want[i][1]));
  });
  check(worst < 0.5, `the markers lie under the projector's inset corners (${worst.toFixed(3)} px off)`);
}

function decodeRuns(runs, n) {
  const out = new Uint8Array(n);
  let i = 0, v = 0;
  for (const r of runs) {
    if (v) out.fill(1, i, i + r);
    i += r;
    v ^= 1;
  }
  return out;
}

// Every fence wall's foot in the robot frame lies on the mask's border (a Z_d cell and a cell
// outside within one cell of it), and every border cell has a wall within one cell.
function fenceChecks(cell, frame, feet) {
  const g = cell.grid;
  const n = g.width * g.height;
  const danger = decodeRuns(frame.masks.danger, n);
  const inside = (ix, iy) => ix >= 0 && iy >= 0 && ix < g.width && iy < g.height &&
                             danger[iy * g.width + ix] === 1;
  const near = (x, y, want) => {
    const fx = (x - g.origin_x) / g.cell_size, fy = (y - g.origin_y) / g.cell_size;
    for (let iy = Math.floor(fy - 1); iy <= Math.ceil(fy + 1); ++iy) {
      for (let ix = Math.floor(fx - 1); ix <= Math.ceil(fx + 1); ++ix) {
        if (Math.hypot(ix + 0.5 - fx, iy + 0.5 - fy) <= 1.5 && inside(ix, iy) === want) return true;
      }
    }
    return false;
  };
  let off = 0;
  for (const [x, y] of feet) if (!near(x, y, true) || !near(x, y, false)) ++off;
  check(feet.length > 50 && off === 0,
        `the fence's ${feet.length} walls lie on Z_d's border within one cell (${off} off)`);
  const mids = new Set(feet.map(([x, y]) => `${Math.floor((x - g.origin_x) / g.cell_size)},` +
                                            `${Math.floor((y - g.origin_y) / g.cell_size)}`));
  let missing = 0, border = 0;
  for (let iy = 0; iy < g.height; ++iy) {
    for (let ix = 0; ix < g.width; ++ix) {
      if (!inside(ix, iy)) continue;
      if (inside(ix - 1, iy) && inside(ix + 1, iy) && inside(ix, iy - 1) && inside(ix, iy + 1)) continue;
      ++border;
      let found = false;
      for (let dy = -1; dy <= 1 && !found; ++dy) {
        for (let dx = -1; dx <= 1 && !found; ++dx) found = mids.has(`${ix + dx},${iy + dy}`);
      }
      if (!found) ++missing;
    }
  }
  check(border > 0 && missing === 0, `every one of Z_d's ${border} border cells has a wall (${missing} without)`);
}

async function register(page, T) {
  const markers = await until('the markers', () => page.evaluate(
    () => window.cellguardAR.markers.length && window.cellguardAR.markers), 10000);
  markerChecks({page: markers, server: await page.evaluate(() => window.cellguardAR.cell.markers)});
  for (const m of markers) {
    const p = T.apply(m);
    await page.evaluate((q) => window.iwerDevice.controllers.right.position.set(q[0], q[1], q[2]), p);
    const seen = await until('the controller there', () => page.evaluate((q) => {
      const c = window.cellguardAR.controller;
      return c && Math.hypot(c[0] - q[0], c[1] - q[1], c[2] - q[2]) < 1e-4 && c;
    }, p), 3000).catch(() => null);
    check(seen !== null, `the controller is at the marker's place in the room (${p.map((v) => v.toFixed(2))})`);
    const before = await page.evaluate(() => window.cellguardAR.touched.length);
    await page.evaluate(() => window.iwerDevice.controllers.right.updateButtonValue('trigger', 1));
    await sleep(150);
    await page.evaluate(() => window.iwerDevice.controllers.right.updateButtonValue('trigger', 0));
    await until('the touch', () => page.evaluate((b) => window.cellguardAR.touched.length > b, before), 3000);
  }
  const reg = await page.evaluate(() => ({
    rms: window.cellguardAR.registration ? window.cellguardAR.registration.rms : null,
    matrix: window.cellguardAR.robotToXr,
    text: document.getElementById('residual').textContent,
  }));
  check(reg.rms !== null && reg.rms < 0.001, `registration residual ${reg.text}`);
  let err = 0;
  for (const m of markers) {
    const want = T.apply(m);
    const x = reg.matrix;
    const got = [0, 1, 2].map((r) => x[r] * m[0] + x[4 + r] * m[1] + x[8 + r] * m[2] + x[12 + r]);
    err = Math.max(err, Math.hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]));
  }
  check(err < 0.001, `the solved transform places the markers within ${(err * 1000).toFixed(2)} mm`);
}

async function main() {
  const a = args();
  fs.rmSync(a.out, {recursive: true, force: true});
  fs.mkdirSync(a.out, {recursive: true});
  const browser = await launchBrowser(['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader']);
  const token = 'artest' + Math.random().toString(16).slice(2).padEnd(16, '0');
  const tokenFile = path.join(a.out, 'token.txt');
  fs.writeFileSync(tokenFile, token + '\n');
  const port = await freePort();
  const child = spawn(a.cellguard, ['monitor', path.join(ROOT, 'config/cells/engine_assembly.yaml'),
                                    '--source', 'sim:' + path.join(ROOT, 'datasets/scenarios/intrusions.yaml'),
                                    '--duration', '40', '--out', path.join(a.out, 'monitor'), '--quiet',
                                    '--http', '127.0.0.1:' + port, '--http-token-file', tokenFile,
                                    '--projector-calibration',
                                    path.join(ROOT, 'config/cells/engine_assembly_projector.yaml')],
                      {stdio: ['ignore', 'pipe', 'pipe']});
  let log = '';
  child.stderr.on('data', (d) => (log += d));
  try {
    await until('the dashboard', () => /dashboard: http/.test(log), 15000);
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (c) => c.type() === 'error' && errors.push(c.text()));
    await page.addInitScript({content: IWER + `
      ;window.iwerDevice = new IWER.XRDevice(IWER.metaQuest3);
      window.iwerDevice.installRuntime({forceInstall: true});`});
    await page.goto(`http://127.0.0.1:${port}/ar?token=${token}`);
    check(new URL(page.url()).pathname === '/ar' && !page.url().includes('token'),
          `the AR page, the token in a cookie: ${page.url()}`);
    await until('immersive-ar supported', () => page.evaluate(
      () => !document.getElementById('enter').disabled), 5000);
    await until('frames', () => page.evaluate(() => window.cellguardAR.frames > 0), 10000);
    await page.click('#enter');
    await until('the session', () => page.evaluate(() => window.cellguardAR.xrFrames > 10), 10000);
    const s = await page.evaluate(() => ({mode: window.cellguardAR.mode,
                                          active: window.cellguardAR.session !== null,
                                          support: document.getElementById('xr-support').textContent}));
    check(s.active && s.mode === 'immersive-ar', `an immersive-ar session runs (${s.support})`);
    const T = trueTransform();
    await register(page, T);
    const f0 = await page.evaluate(() => window.cellguardAR.frames);
    const x0 = await page.evaluate(() => window.cellguardAR.xrFrames);
    await sleep(2000);
    const live = await page.evaluate(() => ({frames: window.cellguardAR.frames,
                                             xr: window.cellguardAR.xrFrames}));
    check(live.frames - f0 >= 10, `live frames arrive: ${live.frames - f0} in 2 s`);
    check(live.xr - x0 >= 10, `the XR session draws: ${live.xr - x0} XR frames in 2 s`);
    // The fence as drawn in the room, taken back to the robot frame with the true transform.
    const drawn = await page.evaluate(() => {
      const ar = window.cellguardAR;
      const M = window.cellguardARMath;
      const v = ar.geometry.fence;
      const feet = [];
      for (let k = 0; k < v.length; k += 18) {
        const a = M.apply(ar.robotToXr, [v[k], v[k + 1], v[k + 2]]);
        const b = M.apply(ar.robotToXr, [v[k + 3], v[k + 4], v[k + 5]]);
        feet.push([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2]);
      }
      return {cell: ar.cell, frame: ar.frame, feet,
              top: M.apply(ar.robotToXr, [v[6], v[7], v[8]])};
    });
    const feet = drawn.feet.map((q) => T.invert(q));
    const table = drawn.cell.table_height;
    check(feet.every((p) => Math.abs(p[2] - table) < 0.001), 'the fence stands on the table');
    check(Math.abs(T.invert(drawn.top)[2] - table - 1.0) < 0.001, 'the fence is 1 m high');
    fenceChecks(drawn.cell, drawn.frame, feet);
    check(errors.length === 0, 'no script errors ' + errors.join('; '));
  } finally {
    child.kill('SIGTERM');
    await browser.close();
  }
  finish(log.split('\n').slice(-10).join('\n'));
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
