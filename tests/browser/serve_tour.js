// tests/browser/serve_tour.js URL OUTDIR -- the browser scenario of
// isocont serve (doc/serve.md, "Tests"), in headless chromium driven over
// the Chrome DevTools protocol on a pipe (--remote-debugging-pipe: no npm
// package, no WebSocket): load the page, drag a slider and see the FRF
// redraw with a new peak, pin a curve, open the mount designer on
// examples/mount/thesis_table2.json, change a stiffness and see the
// natural frequencies change, start and stop an optimisation; one
// screenshot per view in OUTDIR.  Prints TAP; CHROMIUM names the browser.
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const path = require('path');

const [url, outdir] = process.argv.slice(2);
const exe = process.env.CHROMIUM || '/usr/bin/chromium';
let n = 0, failed = 0;
function ok (cond, name, diag) {
  n++;
  if (!cond) failed++;
  console.log(`${cond ? 'ok' : 'not ok'} ${n} - ${name}`);
  if (!cond && diag) console.log('# ' + String(diag).split('\n').join('\n# '));
}

const prof = fs.mkdtempSync(path.join(outdir, 'prof-'));
const ch = spawn(exe, ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic',
  '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--disable-dev-shm-usage', '--remote-debugging-pipe',
  '--user-data-dir=' + prof, '--window-size=1400,900', 'about:blank'],
{ stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
let errlog = '';
ch.stderr.on('data', (d) => { errlog += d; });
const toB = ch.stdio[3], fromB = ch.stdio[4];
let id = 0, buf = Buffer.alloc(0);
const waiting = new Map();
fromB.on('data', (d) => {
  buf = Buffer.concat([buf, d]);
  let z;
  while ((z = buf.indexOf(0)) >= 0) {
    const msg = JSON.parse(buf.slice(0, z).toString());
    buf = buf.slice(z + 1);
    if (msg.id && waiting.has(msg.id)) {
      const w = waiting.get(msg.id);
      waiting.delete(msg.id);
      msg.error ? w.reject(new Error(JSON.stringify(msg.error))) : w.resolve(msg.result);
    }
  }
});
function cdp (method, params, sessionId) {
  const m = { id: ++id, method, params: params || {} };
  if (sessionId) m.sessionId = sessionId;
  toB.write(JSON.stringify(m) + '\0');
  return new Promise((resolve, reject) => {
    const t = setTimeout(() => reject(new Error(method + ': no answer in 60 s')), 60000);
    waiting.set(m.id, { resolve: (v) => { clearTimeout(t); resolve(v); }, reject: (e) => { clearTimeout(t); reject(e); } });
  });
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
let S;
async function ev (expr) {
  const r = await cdp('Runtime.evaluate', { expression: expr, returnByValue: true, awaitPromise: true }, S);
  if (r.exceptionDetails) throw new Error(expr + ': ' + JSON.stringify(r.exceptionDetails));
  return r.result.value;
}
async function until (expr, ms) {
  const t0 = Date.now();
  for (;;) {
    const v = await ev(expr).catch(() => false);
    if (v) return v;
    if (Date.now() - t0 > ms) return false;
    await sleep(100);
  }
}
async function shot (name) {
  const r = await cdp('Page.captureScreenshot', { format: 'png' }, S);
  fs.writeFileSync(path.join(outdir, name), Buffer.from(r.data, 'base64'));
  return fs.statSync(path.join(outdir, name)).size;
}
async function box (sel) {
  return ev(`(() => { const r = document.querySelector(${JSON.stringify(sel)}).getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })()`);
}
async function click (sel) {
  const [x, y, w, h] = await box(sel);
  for (const type of ['mousePressed', 'mouseReleased'])
    await cdp('Input.dispatchMouseEvent', { type, x: x + w / 2, y: y + h / 2, button: 'left', clickCount: 1 }, S);
}
async function drag (sel, dx) {
  const [x, y, w, h] = await box(sel);
  const v = await ev(`Number(document.querySelector(${JSON.stringify(sel)}).value)`);
  const x0 = x + 8 + (w - 16) * v / 1000, y0 = y + h / 2;
  await cdp('Input.dispatchMouseEvent', { type: 'mousePressed', x: x0, y: y0, button: 'left', clickCount: 1 }, S);
  for (let k = 1; k <= 5; k++) {
    await cdp('Input.dispatchMouseEvent', { type: 'mouseMoved', x: x0 + dx * k / 5, y: y0, button: 'left', buttons: 1 }, S);
    await sleep(12);
  }
  await cdp('Input.dispatchMouseEvent', { type: 'mouseReleased', x: x0 + dx, y: y0, button: 'left', clickCount: 1 }, S);
}
async function type (sel, text) {
  await ev(`(() => { const e = document.querySelector(${JSON.stringify(sel)}); e.focus(); e.select(); return 1; })()`);
  await cdp('Input.insertText', { text }, S);
}

(async () => {
  try {
    const { targetId } = await cdp('Target.createTarget', { url: 'about:blank' });
    S = (await cdp('Target.attachToTarget', { targetId, flatten: true })).sessionId;
    await cdp('Emulation.setDeviceMetricsOverride', { width: 1400, height: 900, deviceScaleFactor: 1, mobile: false }, S);
    await cdp('Page.enable', {}, S);
    await cdp('Runtime.enable', {}, S);
    await cdp('Page.navigate', { url }, S);
    ok(await until('window.isocontReady === true && isocontStats.draws > 0 && isocontStats.peak !== null', 30000),
      'page loads and draws the default Duffing FRF');
    const p0 = await ev('isocontStats.peak');
    ok(p0 && p0.A1 > 2 && p0.A1 < 2.5, 'default peak |x1| ~ 2.24 (F = 0.1, zeta = 0.01)', JSON.stringify(p0));
    const nhttp = (await ev('location.href')).startsWith('http://127.0.0.1');
    ok(nhttp, 'served on loopback');
    ok(await ev("[...document.querySelectorAll('script[src],link[href],img[src]')].length === 0"), 'the page references no other file (self-contained)');

    // drag the force slider to the left: a smaller force, a lower peak at a
    // lower frequency (the backbone of the hardening spring)
    const nf = await ev('isocontStats.frf.length');
    await drag('#sl-F', -25);
    ok(await until(`isocontStats.frf.length > ${nf} && isocontStats.peak && isocontStats.peak.A1 < ${p0.A1} * 0.95 && document.querySelector('#in-F').value !== ''`, 20000),
      'slider moved: the FRF is redrawn with a lower peak', await ev("JSON.stringify([isocontStats.peak, document.querySelector('#in-F').value, document.querySelector('#frfmsg').textContent])"));
    const p1 = await ev('isocontStats.peak');
    ok(p1 && Math.abs(p1.Omega - p0.Omega) > 0.01, `the peak moved (Omega ${p0.Omega.toFixed(3)} -> ${p1 ? p1.Omega.toFixed(3) : '?'})`);
    ok(await ev("document.querySelector('#cmd').textContent.includes('--set F=')"), 'the command line shows --set F=...');
    const lat = await ev('isocontStats.frf.slice(-1)[0]');
    console.log(`# slider -> redrawn FRF: ${lat.toFixed(1)} ms (last redraw)`);

    // pin, then move again: two curves
    await click('#pin');
    const nf2 = await ev('isocontStats.frf.length');
    await drag('#sl-zeta', 15);
    ok(await until(`isocontStats.frf.length > ${nf2}`, 20000), 'second slider move redrawn',
      await ev("document.querySelector('#frfmsg').textContent + ' / ' + document.querySelector('#frfstat').textContent + ' / ' + document.querySelector('#in-zeta').value"));
    ok(await until("document.querySelectorAll('#frfplot svg polyline[stroke=\"#868e96\"]').length > 0", 5000), 'the pinned curve is drawn beside the current one');
    ok(await ev("document.querySelector('#events').textContent.includes('peak')"), 'the peak is listed');
    ok(await shot('serve-isolator.png') > 10000, 'screenshot of the isolator designer');

    // mount designer
    await click('#tab-mount');
    ok(await until("isocontStats.modal !== null && document.querySelector('#mfile').value.endsWith('thesis_table2.json')", 30000), 'mount designer opens thesis_table2.json and computes the modes');
    const f0 = await ev('isocontStats.modal');
    ok(Math.abs(f0[0] - 10.474) < 0.01 && Math.abs(f0[5] - 25.080) < 0.01, `natural frequencies of Table 2-4 (${f0.map((f) => f.toFixed(3)).join(', ')})`);
    for (let i = 0; i < 4; i++) await type(`#miso input[data-path="isolators.${i}.stiffness.2"]`, '60000');
    ok(await until(`isocontStats.modal[2] < ${f0[2]} * 0.9`, 20000), 'vertical stiffness halved: the frequencies change');
    const f1 = await ev('isocontStats.modal');
    ok(Math.abs(f1[2] / f0[2] - Math.SQRT1_2) < 0.05 || f1.some((f, i) => Math.abs(f - f0[i]) > 0.5), `frequencies now ${f1.map((f) => f.toFixed(3)).join(', ')}`);
    await type('#miso input[data-path="isolators.1.stiffness.0"]', '-5');
    ok(await until("document.querySelector('#miso input.err') !== null && document.querySelector('.fieldmsg') !== null", 20000), 'a negative stiffness: the error is shown at its field');
    await type('#miso input[data-path="isolators.1.stiffness.0"]', '120000');
    ok(await until("document.querySelector('#miso input.err') === null && document.querySelector('#mmsg').textContent === ''", 20000), 'corrected: the error goes');
    ok(await until("document.querySelector('#msketch svg') !== null && document.querySelector('#mharm svg') !== null", 5000), 'three-view sketch and transmissibility drawn');
    ok(await shot('serve-mount.png') > 10000, 'screenshot of the mount designer');
    // the report opens in a new window: kept here (a background tab
    // would stop this page's frames, and so its screenshots)
    await ev("window.open = (u) => { window.isocontOpened = u; return null; }, 1");
    await click('#report');
    ok(await until("isocontStats.report && isocontStats.report.status === 0 && isocontStats.report.html.includes('data:image') && String(window.isocontOpened).startsWith('blob:')", 60000),
      'Report: the HTML report of the edited mount, its images inlined');

    // optimiser: friction isolator 2 of Table 3-6, the slip force
    await click('#tab-iso');
    await ev("(() => { const m = document.querySelector('#model'); m.value = 'friction2'; m.dispatchEvent(new Event('change')); return 1; })()");
    await ev("(() => { const p = document.querySelector('#preset'); p.value = 'table3-6'; p.dispatchEvent(new Event('change')); return 1; })()");
    await type('#in-Zhat', '0.045');
    await ev("document.querySelector('#in-Zhat').dispatchEvent(new Event('change')), 1");
    await click('#tab-opt');
    await click('#ostart');
    ok(await until('isocontStats.opt && isocontStats.opt.running && isocontStats.opt.evals >= 3', 60000), 'optimisation started: live history of the evaluations');
    ok(await until("document.querySelector('#ohist svg') !== null", 5000), 'history plotted while it runs');
    await click('#ostop');
    ok(await until('isocontStats.opt && isocontStats.opt.running === false', 30000), 'stop: the optimisation ends');
    const st = await ev('isocontStats.opt');
    ok(st.stopped === true && st.evals < 200, `stopped early after ${st.evals} evaluations (exit ${st.result ? st.result.status : '?'})`);
    ok(await until("document.querySelector('#ofrf svg') !== null", 30000), 'the FRF of the best design is drawn');
    ok(await shot('serve-optimiser.png') > 10000, 'screenshot of the optimiser');
  } catch (e) {
    ok(false, 'scenario ran to its end', e.stack + '\n' + errlog.slice(-2000));
  }
  console.log(`1..${n}`);
  ch.on('exit', () => {
    try { fs.rmSync(prof, { recursive: true, force: true }); } catch (e) { /* left for the test's tmpdir */ }
    process.exit(failed ? 1 : 0);
  });
  ch.kill('SIGKILL');
})();
