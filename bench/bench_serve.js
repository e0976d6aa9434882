// bench/bench_serve.js URL N -- latency of the designer page of isocont
// serve: slider change -> redrawn FRF (the page's own measure: from the
// input event to the SVG drawn, through the debounce, POST /api/run, the
// CLI job and the plot), N slider steps each for the Duffing oscillator
// at H = 7 and the QZS isolator (preset table3-1) at H = 5, in headless
// chromium over the DevTools protocol on a pipe (as
// tests/browser/serve_tour.js).  Prints the median, minimum and maximum.
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const [url, nArg] = process.argv.slice(2);
const N = Number(nArg || 15);
const prof = fs.mkdtempSync(path.join(os.tmpdir(), 'bench-serve-'));
const ch = spawn(process.env.CHROMIUM || '/usr/bin/chromium', ['--headless', '--no-sandbox',
  '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage',
  '--remote-debugging-pipe', '--user-data-dir=' + prof, 'about:blank'],
{ stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
let id = 0, buf = Buffer.alloc(0), S;
const waiting = new Map();
ch.stdio[4].on('data', (d) => {
  buf = Buffer.concat([buf, d]);
  let z;
  while ((z = buf.indexOf(0)) >= 0) {
    const m = JSON.parse(buf.slice(0, z).toString());
    buf = buf.slice(z + 1);
    if (m.id && waiting.has(m.id)) { waiting.get(m.id)(m.result); waiting.delete(m.id); }
  }
});
function cdp (method, params, sessionId) {
  const m = { id: ++id, method, params: params || {} };
  if (sessionId) m.sessionId = sessionId;
  ch.stdio[3].write(JSON.stringify(m) + '\0');
  return new Promise((resolve) => waiting.set(m.id, resolve));
}
const ev = async (e) => (await cdp('Runtime.evaluate', { expression: e, returnByValue: true, awaitPromise: true }, S)).result.value;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
async function until (e) { for (let k = 0; k < 600; k++) { if (await ev(e)) return true; await sleep(20); } return false; }
// one slider step: the value set and its input event dispatched, as a
// drag does; waits for the redraw and returns the page's latency
async function step (name, k) {
  const n0 = await ev('isocontStats.frf.length');
  await ev(`(() => { const r = document.querySelector('#sl-${name}'); r.value = ${450 + 10 * (k % 10)}; r.dispatchEvent(new Event('input')); return 1; })()`);
  await until(`isocontStats.frf.length > ${n0}`);
  return ev('isocontStats.frf.slice(-1)[0]');
}
function report (label, v) {
  v.sort((a, b) => a - b);
  const med = v[Math.floor(v.length / 2)];
  console.log(`${label}: median ${med.toFixed(1)} ms, min ${v[0].toFixed(1)} ms, max ${v[v.length - 1].toFixed(1)} ms (${v.length} slider steps)`);
}
(async () => {
  const { targetId } = await cdp('Target.createTarget', { url: 'about:blank' });
  S = (await cdp('Target.attachToTarget', { targetId, flatten: true })).sessionId;
  await cdp('Runtime.enable', {}, S);
  await cdp('Page.navigate', { url }, S);
  await until('window.isocontReady === true && isocontStats.draws > 0');
  let v = [];
  for (let k = 0; k < N; k++) v.push(await step('F', k));
  report('duffing H 7 (slider F)', v);
  await ev("(() => { const m = document.querySelector('#model'); m.value = 'qzs'; m.dispatchEvent(new Event('change')); return 1; })()");
  await ev("(() => { const h = document.querySelector('#harm'); h.value = 5; h.dispatchEvent(new Event('change')); return 1; })()");
  await sleep(1500);
  const name = await ev("document.querySelector('#params input[type=range]').id.slice(3)");
  v = [];
  for (let k = 0; k < N; k++) v.push(await step(name, k));
  report(`qzs table3-1 H 5 (slider ${name})`, v);
  console.log('# server time of the last job: ' + (await ev("document.querySelector('#frfstat').textContent")));
  ch.on('exit', () => { try { fs.rmSync(prof, { recursive: true, force: true }); } catch (e) {} process.exit(0); });
  ch.kill('SIGKILL');
})();
