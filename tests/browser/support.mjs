// What the browser tests share: their command line, the pass/fail tally, Chromium, free ports
// and waiting with a deadline.
import fs from 'node:fs';
import net from 'node:net';

import {chromium} from 'playwright-core';

// `--key value` pairs over `defaults`; exits 2 with `usage` when --cellguard or --out is missing.
export function parseArgs(usage, defaults = {}) {
  const a = {...defaults};
  const argv = process.argv.slice(2);
  for (let i = 0; i + 1 < argv.length; i += 2) a[argv[i].replace(/^--/, '')] = argv[i + 1];
  if (!a.cellguard || !a.out) {
    console.error('usage: ' + usage);
    process.exit(2);
  }
  return a;
}

// The failed checks so far; check() prints every check as it goes.
export const failures = [];
export function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures.push(what);
}

// Exits 1 when any check failed (after `context`, e.g. the end of a log), else says all passed.
export function finish(context = '') {
  if (failures.length) {
    if (context) console.error(context);
    console.error(`${failures.length} check(s) failed`);
    process.exit(1);
  }
  console.log('all checks passed');
}

// Debian's chromium (or $CHROMIUM); undefined when there is none.
export function findChromium() {
  const candidates = [process.env.CHROMIUM, '/usr/bin/chromium', '/usr/bin/chromium-browser'];
  return candidates.find((c) => c && fs.existsSync(c));
}

// A free TCP port on the loopback address.
export function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.on('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const port = s.address().port;
      s.close(() => resolve(port));
    });
  });
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Polls fn every `stepMs` until it returns something truthy (returned) or timeoutMs passes.
export async function until(what, fn, timeoutMs, stepMs = 20) {
  const end = Date.now() + timeoutMs;
  while (Date.now() < end) {
    const v = await fn();
    if (v) return v;
    await sleep(stepMs);
  }
  throw new Error('timed out waiting for ' + what);
}

// Debian's headless Chromium with `args`, or exit 77 (a skip, saying why) when there is none or
// it cannot start here.
export async function launchBrowser(args = ['--no-sandbox']) {
  const exe = findChromium();
  if (!exe) {
    console.log('SKIP: no Chromium (/usr/bin/chromium; Debian package `chromium`, or set CHROMIUM)');
    process.exit(77);
  }
  try {
    return await chromium.launch({executablePath: exe, args});
  } catch (e) {
    console.log('SKIP: Chromium cannot start here: ' + String(e.message || e).split('\n')[0]);
    process.exit(77);
  }
}
