// The live web dashboard in a real browser (issue 16, "Done when"): runs `cellguard monitor` on
// the simulated intrusions scenario at real time with `--http`, opens the page with the token,
// and checks that the page sees the state turn HALT within 200 ms of the intrusion frame (the
// page's receive time of that frame's snapshot against the time the monitor sent the frame's
// decision: frames.csv's timestamp + latency, on the wall clock through the status file), that
// it gets at least 10 updates a second, that STOP from the page reaches the monitor's event
// log, and that the page, the WebSocket and STOP are refused without the token. The same run
// writes the projected UI's PNGs (--projector png:OUT/projector with the engine cell's nominal
// projector) and OUT/markers.json (the AR markers the page got); DashboardProjectorPngs checks
// them after this test. Saves a screenshot for the README. Then `cellguard process --serve` on
// a short simulated recording: the replay page loads the run's snapshots and its time slider
// shows the HALT.
//
//   node dashboard_test.mjs --cellguard build/cellguard --out DIR [--screenshot PNG]
//
// Exits 0 when every check passes, 1 on a failure, 77 (CTest's skip) when Chromium cannot start.
import {spawn, spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

import {check, finish, freePort, launchBrowser, parseArgs, sleep, until} from './support.mjs';

const ROOT = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', '..');
const DURATION_S = 14;  // the first intrusion halts the robot about 5 s in
const RATE_HZ = 30;     // the scenario's camera

function args() {
  return parseArgs('dashboard_test.mjs --cellguard EXE --out DIR [--screenshot PNG]',
                   {screenshot: ''});
}

// The monitor, with its stderr collected; resolves `exited` with its exit code.
function startMonitor(a, port, tokenFile) {
  const out = path.join(a.out, 'monitor');
  const argv = ['monitor', path.join(ROOT, 'config/cells/engine_assembly.yaml'),
                '--source', 'sim:' + path.join(ROOT, 'datasets/scenarios/intrusions.yaml'),
                '--duration', String(DURATION_S), '--out', out, '--quiet',
                '--status', path.join(a.out, 'status.json'),
                '--http', '127.0.0.1:' + port, '--http-token-file', tokenFile,
                // The projected UI at once (issue 16's combined run), checked afterwards by
                // DashboardProjectorPngs (dashboard_projector_check.cpp). At 5 Hz: encoding a
                // 1920 x 1080 PNG costs about 10 ms of CPU (a projector window does not pay it),
                // which this test, at real time on 2 shared cores, keeps small.
                '--projector', 'png:' + path.join(a.out, 'projector'), '--projector-rate', '5',
                '--projector-calibration', path.join(ROOT, 'config/cells/engine_assembly_projector.yaml')];
  const child = spawn(a.cellguard, argv, {stdio: ['ignore', 'pipe', 'pipe']});
  const m = {child, out, log: ''};
  child.stdout.on('data', (d) => (m.log += d));
  child.stderr.on('data', (d) => (m.log += d));
  m.exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  return m;
}

function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const head = lines[0].split(',');
  return lines.slice(1).map((l) => {
    const v = l.split(',');
    return Object.fromEntries(head.map((h, i) => [h, v[i]]));
  });
}

// The first frame that turned RUN into HALT, and when its decision left [ms, wall clock].
// How far the monitor ran behind the simulator's schedule in the second before frame `n`
// [ms]: the least, over those frames, of the moment the monitor handed a snapshot over
// (published_ms) minus its frame's timestamp. Near 0 while the simulator keeps up with real time.
function lagBefore(received, n, offset) {
  const lags = received.filter((x) => x.frame < n && x.frame >= n - RATE_HZ)
    .map((x) => x.published - (offset + x.time) * 1000);
  return lags.length ? Math.min(...lags) : 0;
}

// frames.csv's timestamps are the simulator's schedule: they are the times the frames arrived
// only while the simulator keeps up with real time.
function intrusionFrame(m, status) {
  const rows = readCsv(path.join(m.out, 'frames.csv'));
  const offset = status.unix_time_s - status.time_s;  // wall clock minus monitor clock [s]
  for (let i = 1; i < rows.length; ++i) {
    if (rows[i].state === 'HALT' && rows[i - 1].state === 'RUN') {
      const t = parseFloat(rows[i].timestamp) + parseFloat(rows[i].latency_ms) / 1000;
      return {frame: parseInt(rows[i].index, 10), sentMs: (offset + t) * 1000};
    }
  }
  return null;
}

async function refusedWithoutToken(browser, base) {
  const context = await browser.newContext();
  const page = await context.newPage();
  const res = await page.goto(base + '/');
  check(res.status() === 401, `the page without the token: ${res.status()}`);
  const r = await page.evaluate(async () => {
    const stop = await fetch('/stop', {method: 'POST'});
    const ws = await new Promise((resolve) => {
      const s = new WebSocket('ws://' + location.host + '/ws');
      s.onopen = () => resolve('open');
      s.onerror = () => resolve('refused');
    });
    return {stop: stop.status, ws};
  });
  check(r.stop === 401, `STOP without the token: ${r.stop}`);
  check(r.ws === 'refused', `the WebSocket without the token: ${r.ws}`);
  const wrong = await page.goto(base + '/?token=0000000000000000');
  check(wrong.status() === 401, `a wrong token: ${wrong.status()}`);
  await context.close();
}

async function dashboardChecks(page, m) {
  const dash = () => page.evaluate(() => window.cellguardDashboard.received.slice());
  await until('the first frame', async () => (await dash()).length > 0, 10000);
  // The first RUN, then the first HALT after it.
  await until('RUN', async () => (await dash()).some((x) => x.state === 'RUN'), 10000);
  const halt = await until('HALT after RUN', async () => {
    const r = await dash();
    const run = r.findIndex((x) => x.state === 'RUN');
    return r.slice(run).find((x) => x.state === 'HALT');
  }, 10000);
  console.log(`page: HALT at frame ${halt.frame}`);
  // The rate while the robot ran: the 2 s before the halt (learning, earlier, is slower).
  const got = await dash();
  const recent = got.filter((x) => x.at > halt.at - 2000 && x.at <= halt.at).length;
  check(recent >= 20, `at least 10 updates a second: ${recent} in the 2 s before the halt`);
  await sleep(400);
  const facts = await page.evaluate(() => ({
    state: document.getElementById('state').textContent,
    events: window.cellguardDashboard.events,
    charts: window.cellguardCharts.instances.map((u) => u.data[0].length),
    canvas: document.getElementById('topview').width,
  }));
  check(/^HALT/.test(facts.state), `the page shows HALT in big letters: "${facts.state}"`);
  check(facts.events >= 4, `the event log grows: ${facts.events} events`);
  check(facts.charts.length === 2 && facts.charts.every((n) => n > 20),
        `distance and latency plots drawn: ${facts.charts.join(', ')} points`);
  check(facts.canvas >= 320, `the top view is drawn: ${facts.canvas} px wide`);
  return halt;
}

async function stopChecks(page) {
  await page.click('#stop');
  const stop = await until('STOP sent', () => page.evaluate(() => window.cellguardDashboard.stops[0]), 3000);
  check(stop.ok && stop.via === 'POST /stop', `STOP sent by ${stop.via}`);
  const shown = await until('state STOP', () => page.evaluate(
    () => window.cellguardDashboard.frame.state === 'STOP'), 3000).catch(() => false);
  check(shown, 'the page shows the monitor in STOP');
}

// `process --serve` on a simulated recording; the replay page shows the run with a slider.
async function replayChecks(a, browser, token, tokenFile) {
  const data = path.join(a.out, 'sim');
  const sim = spawnSync(a.cellguard, ['simulate', path.join(ROOT, 'datasets/scenarios/intrusions.yaml'),
                                      '--out', data, '--duration', '6', '--force'],
                        {encoding: 'utf8', timeout: 60000});
  check(sim.status === 0, 'simulate a 6 s recording');
  const port = await freePort();
  const child = spawn(a.cellguard, ['process', data, '--out', path.join(a.out, 'processed'),
                                    '--no-video', '--serve', '127.0.0.1:' + port,
                                    '--http-token-file', tokenFile, '--serve-for', '60'],
                      {stdio: ['ignore', 'pipe', 'pipe']});
  let log = '';
  child.stderr.on('data', (d) => (log += d));
  try {
    await until('the replay server', () => /snapshots at http/.test(log), 60000);
    const context = await browser.newContext({viewport: {width: 1280, height: 1100}});
    const page = await context.newPage();
    await page.goto('http://127.0.0.1:' + port + '/replay?token=' + token);
    const n = await until('the recording', () => page.evaluate(
      () => window.cellguardDashboard.replay && window.cellguardDashboard.replay.frames), 10000);
    check(n > 30, `the replay holds the run's snapshots: ${n}`);
    const facts = await page.evaluate(async () => {
      const d = window.cellguardDashboard;
      const doc = await (await fetch('/recording.json')).json();
      const run = doc.frames.findIndex((f) => f.state === 'RUN');
      const halt = doc.frames.findIndex((f, i) => i > run && f.state === 'HALT');
      d.replay.show(halt);
      await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50)));
      return {run, halt, state: document.getElementById('state').textContent,
              slider: Number(document.getElementById('slider').value),
              stopHidden: document.getElementById('control').hidden,
              events: d.events, canvas: document.getElementById('topview').width};
    });
    check(facts.run >= 0 && facts.halt > facts.run && /^HALT/.test(facts.state) &&
          facts.slider === facts.halt, `the slider shows the HALT at snapshot ${facts.halt}`);
    check(facts.stopHidden, 'no STOP on a replay');
    check(facts.events >= 4 && facts.canvas >= 320, `events (${facts.events}) and the top view`);
    await context.close();
  } finally {
    child.kill('SIGTERM');
  }
  const code = await new Promise((r) => (child.exitCode !== null ? r(child.exitCode) : child.on('exit', r)));
  check(code === 0, `process --serve stops cleanly on SIGTERM: ${code}`);
}

async function main() {
  const a = args();
  fs.rmSync(a.out, {recursive: true, force: true});
  fs.mkdirSync(a.out, {recursive: true});
  const browser = await launchBrowser(['--no-sandbox']);
  const token = 'dashboardtest' + Math.random().toString(16).slice(2).padEnd(16, '0');
  const tokenFile = path.join(a.out, 'token.txt');
  fs.writeFileSync(tokenFile, token + '\n');
  const port = await freePort();
  const base = 'http://127.0.0.1:' + port;
  const m = startMonitor(a, port, tokenFile);
  try {
    await until('the dashboard', () => /dashboard: http/.test(m.log), 15000);
    const context = await browser.newContext({viewport: {width: 1280, height: 1100}});
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (c) => c.type() === 'error' && errors.push(c.text()));
    await page.goto(base + '/?token=' + token);
    check(page.url() === base + '/', `the token leaves the address bar: ${page.url()}`);
    const cookie = (await context.cookies()).find((c) => c.name === 'cellguard_token');
    check(cookie && cookie.httpOnly && cookie.sameSite === 'Strict', 'an HttpOnly SameSite=Strict cookie');
    const halt = await dashboardChecks(page, m);
    // The AR markers the page got, for DashboardProjectorPngs to compare with the projector's.
    const markers = await page.evaluate(() => window.cellguardDashboard.cell.markers);
    check(Array.isArray(markers) && markers.length === 4, 'the cell message carries 4 AR markers');
    fs.writeFileSync(path.join(a.out, 'markers.json'), JSON.stringify(markers));
    const shot = path.join(a.out, 'dashboard.png');
    await page.screenshot({path: shot});
    if (a.screenshot) fs.copyFileSync(shot, a.screenshot);
    console.log('screenshot: ' + (a.screenshot || shot));
    await stopChecks(page);
    await refusedWithoutToken(browser, base);
    check(errors.length === 0, 'no script errors ' + errors.join('; '));
    const code = await Promise.race([m.exited, sleep(30000).then(() => 'timeout')]);
    check(code === 0, `the monitor exits cleanly: ${code}`);
    const status = JSON.parse(fs.readFileSync(path.join(a.out, 'status.json'), 'utf8'));
    const intrusion = intrusionFrame(m, status);
    check(intrusion !== null, 'frames.csv has a RUN -> HALT frame');
    if (intrusion) {
      const received = await page.evaluate(() => window.cellguardDashboard.received);
      const seen = received.find((x) => x.frame >= intrusion.frame && x.state === 'HALT');
      // For the reader: how late the frames of the second before arrived against their
      // timestamps (the simulator's lag plus the web path); not a check.
      const offset = status.unix_time_s - status.time_s;
      const before = received.filter((x) => x.frame < intrusion.frame && x.frame >= intrusion.frame - RATE_HZ)
        .map((x) => x.at - (offset + x.time) * 1000).sort((p, q) => p - q);
      if (before.length) {
        console.log(`info: the second before, frames reached the page ${before[0].toFixed(0)}-` +
                    `${before[before.length - 1].toFixed(0)} ms after their timestamps`);
      }
      const delay = seen ? seen.at - intrusion.sentMs : Infinity;
      check(seen && seen.frame === intrusion.frame,
            `the page got the intrusion frame ${intrusion.frame} itself (${seen ? seen.frame : '-'})`);
      const lag = lagBefore(received, intrusion.frame, offset);
      if (lag < 100) {
        check(delay < 200, `HALT on the page ${delay.toFixed(0)} ms after the monitor decided it` +
              (seen ? ` (${(seen.sent - intrusion.sentMs).toFixed(0)} ms to leave the server)` : ''));
      } else {
        // A busy machine: the simulator fell behind real time, so frames.csv's timestamps (its
        // schedule) are earlier than the frames' arrival. The reference is then the moment the
        // monitor handed the snapshot over, right after its decision (the server's stamp).
        const web = seen ? seen.at - seen.published : Infinity;
        check(web < 200, `HALT on the page ${web.toFixed(0)} ms after the monitor handed over ` +
              `the intrusion frame's snapshot (the machine is busy: the monitor ran ` +
              `${lag.toFixed(0)} ms behind the simulator's schedule, which frames.csv's times are)`);
      }
    }
    const events = fs.readFileSync(path.join(m.out, 'events.jsonl'), 'utf8').trim().split('\n')
      .map((l) => JSON.parse(l));
    const stopEvent = events.find((e) => e.state === 'STOP' && /dashboard 127\.0\.0\.1/.test(e.detail));
    check(Boolean(stopEvent), 'the monitor logged the STOP from the dashboard' +
          (stopEvent ? `: "${stopEvent.detail}"` : ''));
    check(/web: refused GET \/ from 127\.0\.0\.1/.test(m.log), 'the monitor logged the refusals');
    await replayChecks(a, browser, token, tokenFile);
  } catch (e) {
    console.error(m.log.split('\n').slice(-15).join('\n'));
    throw e;
  } finally {
    if (m.child.exitCode === null) m.child.kill('SIGTERM');
    await browser.close();
  }
  finish(m.log.split('\n').slice(-15).join('\n'));
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
