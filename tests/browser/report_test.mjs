// Opens the report.html of a short `cellguard demo` in headless Chromium and checks what a
// reader sees (issue 21, "Done when"): a verdict first, no JSON text, no number printed with more
// than 4 decimals, an overlay <video> the browser reports as playable and that loads, every
// chart with labelled axes (units on each), and event filters and seeking that work. Saves a
// screenshot of the top of the page. Then runs `cellguard evaluate` on two scenarios cut to 4 s
// and checks that its index.html links every scenario's report.
//
//   node report_test.mjs --cellguard build/cellguard --out DIR [--duration 10]
//                        [--screenshot docs/images/report.png]
//
// Exits 0 when every check passes, 1 on a failure, 77 (CTest's skip) when Chromium is missing.
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {pathToFileURL} from 'node:url';

import {check, findChromium, finish, launchBrowser, parseArgs} from './support.mjs';

function args() {
  return parseArgs('report_test.mjs --cellguard EXE --out DIR [--duration S] [--screenshot PNG]',
                   {duration: '10', screenshot: ''});
}

function runDemo(a) {
  fs.rmSync(a.out, {recursive: true, force: true});
  const t0 = Date.now();
  const r = spawnSync(a.cellguard, ['demo', '--duration', a.duration, '--out', a.out],
                      {encoding: 'utf8', timeout: 150000});
  console.log(`demo: ${a.duration} s simulated in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  if (r.status !== 0) {
    console.error(r.stdout, r.stderr, r.error || '');
    throw new Error(`cellguard demo exited with ${r.status}`);
  }
  return path.join(a.out, 'report.html');
}

// What the page shows as text, and the facts the checks need, read inside the page.
async function pageFacts(page) {
  return page.evaluate(() => {
    const summary = document.getElementById('summary');
    const charts = window.cellguardCharts ? window.cellguardCharts.instances : [];
    const video = document.getElementById('overlay-video');
    const source = video ? video.querySelector('source') : null;
    return {
      verdict: (document.getElementById('verdict') || {}).innerText || '',
      summaryText: summary ? summary.innerText : '',
      bodyText: document.body.innerText,
      charts: charts.map((u) => ({
        title: u.root.querySelector('.u-title') ? u.root.querySelector('.u-title').innerText : '',
        axes: u.axes.filter((x) => x.show !== false).map((x) => x.label || ''),
        width: u.width,
        points: u.data[0].length,
      })),
      video: video ? {type: source ? source.type : '', src: source ? source.src : '',
                      canPlay: video.canPlayType(source ? source.type : '')} : null,
      events: document.querySelectorAll('#events tbody tr').length,
    };
  });
}

// Resolves with the video's readyState once it has loaded a frame (loadeddata), or rejects.
async function videoLoads(page) {
  return page.evaluate(() => new Promise((resolve, reject) => {
    const v = document.getElementById('overlay-video');
    const done = () => resolve({readyState: v.readyState, duration: v.duration,
                                width: v.videoWidth, height: v.videoHeight});
    if (v.readyState >= 2) return done();
    v.addEventListener('loadeddata', done, {once: true});
    v.addEventListener('error', () => reject(new Error('video error ' +
                                                       (v.error ? v.error.code : '?'))));
    setTimeout(() => reject(new Error('no loadeddata within 15 s')), 15000);
    v.load();
  }));
}

function textChecks(f) {
  check(/^(Safe|NOT SAFE|No truth)/.test(f.verdict), `verdict first: "${f.verdict}"`);
  check(f.summaryText.length > 0, 'the summary has text');
  const json = /[{}]|"\w+"\s*:|\[\s*[\d"]/.exec(f.summaryText);
  check(!json, 'no JSON text in the summary' + (json ? `: "${json[0]}"` : ''));
  const long = /\d+[.,]\d{5,}/.exec(f.bodyText);
  check(!long, 'no number with more than 4 decimals on the page' + (long ? `: ${long[0]}` : ''));
  check(/ ms\b/.test(f.summaryText) && / s\b/.test(f.summaryText), 'figures carry units');
}

function chartChecks(f) {
  check(f.charts.length >= 3, `at least 3 charts (${f.charts.length})`);
  for (const c of f.charts) {
    const labelled = c.axes.length >= 2 && c.axes.every((l) => l.trim().length > 0);
    check(labelled, `chart "${c.title}": labelled axes ${JSON.stringify(c.axes)}`);
    check(c.axes[0] === 'time [s]', `chart "${c.title}": time axis in seconds`);
    check(c.axes.slice(1).every((l) => /\[.+\]/.test(l) || l === 'state'),
          `chart "${c.title}": a unit on the y axis`);
    check(c.width > 300 && c.points > 1, `chart "${c.title}": drawn (${c.points} points)`);
  }
}

async function videoChecks(page, f) {
  check(f.video !== null, 'an overlay <video> element');
  if (!f.video) return;
  check(f.video.canPlay !== '', `the browser can play ${f.video.type} ("${f.video.canPlay}")`);
  try {
    const v = await videoLoads(page);
    check(v.readyState >= 2 && v.duration > 0 && v.width > 0,
          `the video loads: ${v.width}x${v.height}, ${v.duration.toFixed(1)} s`);
  } catch (e) {
    check(false, 'the video loads: ' + e.message);
  }
}

async function eventChecks(page, f) {
  check(f.events > 0, `the event table lists events (${f.events})`);
  const shown = await page.evaluate(() => {
    document.querySelector("#event-filters button[data-filter='press']").click();
    const rows = [...document.querySelectorAll('#events tbody tr')];
    const visible = rows.filter((r) => !r.hidden);
    const ok = visible.every((r) => r.dataset.kind === 'press');
    document.querySelector("#event-filters button[data-filter='all']").click();
    return {ok, visible: visible.length, all: rows.filter((r) => !r.hidden).length};
  });
  check(shown.ok && shown.all === f.events, `filter "press" shows ${shown.visible} press rows`);
  const seek = await page.evaluate(() => {
    const a = document.querySelector('#events [data-video]');
    if (!a) return null;
    a.click();
    return {want: parseFloat(a.dataset.video),
            got: document.getElementById('overlay-video').currentTime};
  });
  check(seek !== null && Math.abs(seek.got - seek.want) < 0.05,
        'an event time seeks the video' + (seek ? ` (${seek.want} s -> ${seek.got} s)` : ''));
  // A click in the middle of the distance chart (zoomed out again) seeks the video there.
  await page.evaluate(() => window.cellguardCharts.zoomTo(window.CELLGUARD_REPORT.t0,
                                                          window.CELLGUARD_REPORT.t1));
  const over = page.locator('#chart-distance .u-over');
  const box = await over.boundingBox();
  await over.click({position: {x: box.width / 2, y: box.height / 2}});
  const click = await page.evaluate(() => {
    const u = window.cellguardCharts.instances[1];
    return {t: u.posToVal(u.over.clientWidth / 2, 'x'),
            video: document.getElementById('overlay-video').currentTime};
  });
  check(Math.abs(click.video - click.t) < 0.5,
        `a click on a chart seeks the video (${click.t.toFixed(2)} s -> ${click.video.toFixed(2)} s)`);
}

// `cellguard evaluate` over two shipped scenarios cut to a few seconds, in a copy of the
// repository's layout (a scenario names its cell by a relative path).
function runEvaluate(a) {
  const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', '..');
  const tree = path.join(a.out, 'eval_tree');
  const scenarios = path.join(tree, 'datasets', 'scenarios');
  fs.mkdirSync(scenarios, {recursive: true});
  fs.cpSync(path.join(root, 'config', 'cells'), path.join(tree, 'config', 'cells'),
            {recursive: true});
  for (const name of ['intrusions', 'buttons']) {
    const yaml = fs.readFileSync(path.join(root, 'datasets', 'scenarios', name + '.yaml'), 'utf8');
    fs.writeFileSync(path.join(scenarios, name + '.yaml'),
                     yaml.replace(/^duration: *[\d.]+/m, 'duration: 4'));
  }
  const out = path.join(a.out, 'evaluation');
  const r = spawnSync(a.cellguard, ['evaluate', '--scenarios', scenarios, '--out', out],
                      {encoding: 'utf8', timeout: 150000});
  if (r.status !== 0) {
    console.error(r.stdout, r.stderr, r.error || '');
    throw new Error(`cellguard evaluate exited with ${r.status}`);
  }
  return path.join(out, 'index.html');
}

async function indexChecks(browser, index) {
  const page = await browser.newPage();
  await page.goto(pathToFileURL(index).href, {waitUntil: 'load'});
  const f = await page.evaluate(() => ({
    verdict: document.getElementById('verdict').innerText,
    links: [...document.querySelectorAll('#scenarios a')].map((x) => x.getAttribute('href')),
    rows: document.querySelectorAll('#scenarios tbody tr').length,
    text: document.body.innerText,
  }));
  check(/^(Safe|NOT SAFE)/.test(f.verdict), `index.html: verdict "${f.verdict}"`);
  check(f.rows === 2 && f.links.length === 2, `index.html: a row per scenario (${f.rows})`);
  const reports = f.links.map((l) => path.join(path.dirname(index), l));
  check(reports.every((r) => r.endsWith('report.html') && fs.existsSync(r)),
        'index.html links every scenario\'s report: ' + f.links.join(', '));
  check(!/\d+[.,]\d{5,}/.test(f.text), 'index.html: no number with more than 4 decimals');
  await page.click('#scenarios a');
  check(/report\.html$/.test(page.url()) && (await page.locator('#verdict').count()) === 1,
        'a scenario link opens its report');
  await page.close();
}

async function main() {
  const a = args();
  const exe = findChromium();
  if (!exe) {
    console.log('SKIP: no Chromium (/usr/bin/chromium; Debian package `chromium`, or set CHROMIUM)');
    process.exit(77);
  }
  const report = runDemo(a);
  const size = fs.statSync(report).size;
  check(size < 3e6, `report.html is small: ${(size / 1e6).toFixed(2)} MB`);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({viewport: {width: 1200, height: 1800}});
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('request', (r) => !r.url().startsWith('file:') && errors.push('network: ' + r.url()));
    await page.goto(pathToFileURL(report).href, {waitUntil: 'load'});
    const f = await pageFacts(page);
    textChecks(f);
    chartChecks(f);
    await videoChecks(page, f);
    // The screenshot before the event checks: they zoom the charts to an event.
    const shot = path.join(a.out, 'report.png');
    await page.screenshot({path: shot});
    if (a.screenshot) fs.copyFileSync(shot, a.screenshot);
    console.log('screenshot: ' + (a.screenshot || shot));
    await eventChecks(page, f);
    check(errors.length === 0, 'no script errors and no network requests ' + errors.join('; '));
    await indexChecks(browser, runEvaluate(a));
  } finally {
    await browser.close();
  }
  finish();
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
