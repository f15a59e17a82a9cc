// How long a `view` page takes to open: from navigation start to the first frame drawn, measured
// by the page's own clock (window.danceproView: performance.now() when the first frame was drawn,
// which counts from the navigation's start), in headless chromium driven over the DevTools
// protocol on a pipe (--remote-debugging-pipe: no port, no network). Each run is a fresh browser
// with a fresh profile, so nothing is cached between runs.
//
//   node bench/view_open_time.mjs PAGE.html [RUNS=10] [CHROMIUM=chromium]
//
// Prints every run (with the page's performance marks: response end, DOM interactive, and the
// viewer's own steps), then min / median / max of the first frame, and of the wall time from the
// navigation command until the page is ready (its dances unpacked and its controls live).
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const [page, runsArg, chromium = 'chromium'] = process.argv.slice(2);
if (!page) {
  console.error('usage: node bench/view_open_time.mjs PAGE.html [RUNS] [CHROMIUM]');
  process.exit(2);
}
const runs = Number(runsArg || 10);
const url = `file://${resolve(page)}`;

// One browser, spoken to in NUL-separated JSON messages on fds 3 (to it) and 4 (from it).
function startBrowser() {
  const profile = mkdtempSync(join(tmpdir(), 'view-bench-'));
  const child = spawn(chromium, [
    '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    `--user-data-dir=${profile}`, '--remote-debugging-pipe', 'about:blank',
  ], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
  const out = child.stdio[3];
  let buffer = '';
  let nextId = 1;
  const pending = new Map();
  child.stdio[4].on('data', (chunk) => {
    buffer += chunk.toString();
    let end;
    while ((end = buffer.indexOf('\0')) >= 0) {
      const message = JSON.parse(buffer.slice(0, end));
      buffer = buffer.slice(end + 1);
      if (message.id && pending.has(message.id)) {
        const { resolve: done, reject } = pending.get(message.id);
        pending.delete(message.id);
        if (message.error) reject(new Error(JSON.stringify(message.error)));
        else done(message.result);
      }
    }
  });
  const send = (method, params = {}, sessionId = undefined) => new Promise((done, reject) => {
    const id = nextId++;
    pending.set(id, { resolve: done, reject });
    out.write(`${JSON.stringify({ id, method, params, sessionId })}\0`);
  });
  const exited = new Promise((done) => child.on('exit', done));
  const close = async () => {
    send('Browser.close').catch(() => {});
    await exited;
    // Helper processes may still be finishing their writes to the profile for a moment.
    rmSync(profile, { recursive: true, force: true, maxRetries: 20, retryDelay: 100 });
  };
  return { send, close };
}

async function openOnce() {
  const browser = startBrowser();
  try {
    const { targetId } = await browser.send('Target.createTarget', { url: 'about:blank' });
    const { sessionId } = await browser.send('Target.attachToTarget', { targetId, flatten: true });
    await browser.send('Page.enable', {}, sessionId);
    const start = performance.now();
    await browser.send('Page.navigate', { url }, sessionId);
    // Ask until the page's handle exists, then wait for its first frame.
    for (;;) {
      const { result } = await browser.send('Runtime.evaluate', {
        expression: 'window.danceproView ? window.danceproView.ready.then((v) => v.firstFrameMs) : null',
        awaitPromise: true, returnByValue: true,
      }, sessionId);
      if (result.value !== null && result.value !== undefined) {
        const wallMs = performance.now() - start;
        const steps = await browser.send('Runtime.evaluate', {
          expression: `JSON.stringify(Object.fromEntries([
            ...performance.getEntriesByType('navigation').flatMap((n) => [['response-end', n.responseEnd], ['dom-interactive', n.domInteractive]]),
            ...performance.getEntriesByType('mark').map((m) => [m.name.replace('dancepro:', ''), m.startTime])]))`,
          returnByValue: true,
        }, sessionId);
        return { firstFrameMs: result.value, wallMs, steps: JSON.parse(steps.result.value) };
      }
      await new Promise((done) => setTimeout(done, 5));
    }
  } finally {
    await browser.close();
  }
}

const summary = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const median = sorted.length % 2 ? sorted[(sorted.length - 1) / 2]
    : (sorted[sorted.length / 2 - 1] + sorted[sorted.length / 2]) / 2;
  return `${sorted[0].toFixed(0)} / ${median.toFixed(0)} / ${sorted[sorted.length - 1].toFixed(0)} ms`;
};

const first = [];
const wall = [];
for (let i = 0; i < runs; i++) {
  const r = await openOnce();
  first.push(r.firstFrameMs);
  wall.push(r.wallMs);
  const steps = Object.entries(r.steps).map(([k, v]) => `${k} ${v.toFixed(0)}`).join(', ');
  console.log(`run ${i + 1}: first frame ${r.firstFrameMs.toFixed(1)} ms after navigation start, ` +
              `ready ${r.wallMs.toFixed(1)} ms wall (${steps})`);
}
console.log(`first frame (min / median / max): ${summary(first)}`);
console.log(`ready, wall from the navigate command (min / median / max): ${summary(wall)}`);
