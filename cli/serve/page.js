/* cli/serve/page.js -- the designer page of isocont serve (doc/serve.md).
 * Every computation is a POST /api/run with the CLI's own command line;
 * the plots are drawn here as SVG: log axes, units, stable branches solid,
 * unstable dashed, folds and the peak marked, as the CLI's plots. */
'use strict';
const $ = (s) => document.querySelector(s);
const sess = Math.random().toString(36).slice(2, 10);
const stats = window.isocontStats = { frf: [], draws: 0, peak: null, mount: 0, modal: null, opt: null };

async function api (path, body, signal) {
  const init = body ? { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body), signal } : { signal };
  const r = await fetch(path, init);
  return r.json();
}
function esc (s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}
function fmt (v, p) {
  if (v === null || v === undefined || !isFinite(v)) return '–';
  const s = Number(v).toPrecision(p || 4);
  return s.includes('.') ? s.replace(/\.?0+(e|$)/, '$1') : s; /* 100 stays 100 */
}
function download (name, type, data) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(data instanceof Blob ? data : new Blob([data], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}
function parseCSV (text) {
  const lines = (text || '').trim().split('\n');
  const head = lines.shift().split(',');
  return { head, rows: lines.map((l) => l.split(',')) };
}

/* ---- SVG plots ------------------------------------------------------- */
function ticks (lo, hi, log) {
  const t = [];
  if (log) {
    const d0 = Math.floor(Math.log10(lo)), d1 = Math.ceil(Math.log10(hi));
    const sub = d1 - d0 > 4 ? [1] : d1 - d0 > 2 ? [1, 2, 5] : [1, 2, 3, 5];
    for (let d = d0; d <= d1; d++) for (const m of sub) {
      const v = m * Math.pow(10, d);
      if (v >= lo * 0.999 && v <= hi * 1.001) t.push(v);
    }
    return t;
  }
  const span = hi - lo, step0 = Math.pow(10, Math.floor(Math.log10(span / 5)));
  const step = [1, 2, 5, 10].map((m) => m * step0).find((s) => span / s <= 7);
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) t.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return t;
}
/* curves: [{pts: [[x, y, stable, event]], color, label, dash}]; opts: logx,
 * logy, xlabel, ylabel, vlines: [{x, label}] */
function plot (el, curves, opts) {
  const W = 760, H = 400, L = 70, R = 16, T = 14, B = 66;
  let xs = [], ys = [];
  for (const c of curves) for (const p of c.pts) {
    if (isFinite(p[0]) && (!opts.logx || p[0] > 0)) xs.push(p[0]);
    if (isFinite(p[1]) && (!opts.logy || p[1] > 0)) ys.push(p[1]);
  }
  if (!xs.length || !ys.length) { el.innerHTML = '<p class="status">nothing to draw</p>'; return; }
  let x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  if (opts.logy) { y0 /= 1.3; y1 *= 1.3; } else { const m = (y1 - y0) * 0.05 || 1; y0 -= m; y1 += m; }
  if (x1 <= x0) { x1 = x0 + 1; }
  if (y1 <= y0) { y1 = y0 + 1; }
  const fx = (x) => L + (W - L - R) * (opts.logx ? Math.log(x / x0) / Math.log(x1 / x0) : (x - x0) / (x1 - x0));
  const fy = (y) => H - B - (H - T - B) * (opts.logy ? Math.log(y / y0) / Math.log(y1 / y0) : (y - y0) / (y1 - y0));
  let s = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="12">`;
  s += `<rect x="0" y="0" width="${W}" height="${H}" fill="#fff"/>`;
  for (const v of ticks(x0, x1, opts.logx)) {
    const X = fx(v).toFixed(1);
    s += `<line x1="${X}" y1="${T}" x2="${X}" y2="${H - B}" stroke="#eee"/><text x="${X}" y="${H - B + 15}" text-anchor="middle">${fmt(v, 3)}</text>`;
  }
  for (const v of ticks(y0, y1, opts.logy)) {
    const Y = fy(v).toFixed(1);
    s += `<line x1="${L}" y1="${Y}" x2="${W - R}" y2="${Y}" stroke="#eee"/><text x="${L - 5}" y="${Y}" dy="4" text-anchor="end">${fmt(v, 3)}</text>`;
  }
  s += `<rect x="${L}" y="${T}" width="${W - L - R}" height="${H - T - B}" fill="none" stroke="#444"/>`;
  s += `<text x="${(L + W - R) / 2}" y="${H - B + 32}" text-anchor="middle">${esc(opts.xlabel)}</text>`;
  s += `<text transform="translate(16 ${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">${esc(opts.ylabel)}</text>`;
  for (const v of opts.vlines || []) if (v.x > x0 && v.x < x1) {
    const X = fx(v.x).toFixed(1);
    s += `<line x1="${X}" y1="${T}" x2="${X}" y2="${H - B}" stroke="#888" stroke-dasharray="2 3"/><text x="${X}" y="${T + 12}" dx="3" fill="#666">${esc(v.label)}</text>`;
  }
  const ok = (p) => isFinite(p[0]) && isFinite(p[1]) && (!opts.logx || p[0] > 0) && (!opts.logy || p[1] > 0);
  let legend = 0;
  for (const c of curves) {
    let seg = [], st = null;
    const flush = () => {
      if (seg.length > 1) s += `<polyline fill="none" stroke="${c.color}" stroke-width="${c.width || 1.8}"${st === 0 ? ' stroke-dasharray="6 4"' : ''} points="${seg.join(' ')}"/>`;
    };
    for (const p of c.pts) {
      if (!ok(p)) { flush(); seg = []; continue; }
      const xy = fx(p[0]).toFixed(1) + ',' + fy(p[1]).toFixed(1);
      const ps = p[2] === 0 ? 0 : 1;
      if (st !== null && ps !== st) { seg.push(xy); flush(); seg = [xy]; st = ps; continue; }
      st = ps;
      seg.push(xy);
    }
    flush();
    if (!c.marks) continue;
    for (const p of c.pts) {
      if (!ok(p) || !p[3]) continue;
      const X = fx(p[0]), Y = fy(p[1]);
      if (p[3] === 'fold') s += `<path d="M${X - 5},${Y + 4}L${X + 5},${Y + 4}L${X},${Y - 5}Z" fill="#d9480f"><title>fold Ω=${fmt(p[0])}</title></path>`;
      else if (p[3] === 'peak') s += `<circle cx="${X}" cy="${Y}" r="5" fill="none" stroke="#2b8a3e" stroke-width="2"/><text x="${X + 8}" y="${Y - 6}" fill="#2b8a3e">peak ${fmt(p[1])} at ${fmt(p[0])}</text>`;
      else if (p[3] !== 'user') s += `<rect x="${X - 3}" y="${Y - 3}" width="6" height="6" fill="#7048e8"><title>${esc(p[3])}</title></rect>`;
    }
  }
  const nl = curves.filter((c) => c.label).length, lw = (W - L - R) / Math.max(nl, 1);
  for (const c of curves) if (c.label) {
    const X = L + lw * legend++, Y = H - 8;
    s += `<line x1="${X}" y1="${Y - 4}" x2="${X + 22}" y2="${Y - 4}" stroke="${c.color}" stroke-width="2"/><text x="${X + 26}" y="${Y}">${esc(c.label.slice(0, Math.max(8, Math.floor(lw / 6.5) - 5)))}</text>`;
  }
  if (curves.some((c) => c.marks)) {
    const Y = H - B - 8;
    s += `<text x="${L + 6}" y="${Y}" fill="#666">solid stable, dashed unstable, ▲ fold, ○ peak</text>`;
  }
  el.innerHTML = s + '</svg>';
  stats.draws++;
}
function svgToPng (svgEl, name) {
  const xml = new XMLSerializer().serializeToString(svgEl);
  const img = new Image();
  img.onload = () => {
    const c = document.createElement('canvas');
    c.width = 1520; c.height = 760;
    const g = c.getContext('2d');
    g.fillStyle = '#fff'; g.fillRect(0, 0, c.width, c.height);
    g.drawImage(img, 0, 0, c.width, c.height);
    c.toBlob((b) => download(name, 'image/png', b), 'image/png');
  };
  img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(xml);
}

/* ---- tabs ------------------------------------------------------------- */
for (const b of document.querySelectorAll('header nav button')) {
  b.addEventListener('click', () => {
    for (const o of document.querySelectorAll('header nav button')) o.classList.toggle('on', o === b);
    for (const v of document.querySelectorAll('section.view')) v.classList.toggle('on', v.id === b.dataset.view);
    if (b.dataset.view === 'v-mount' && !mount.obj) mountLoad();
  });
}
function view () { return document.querySelector('section.view.on').id; }

/* ---- isolator designer ------------------------------------------------ */
const iso = { models: [], model: null, touched: new Map(), res: null, pins: [], ctl: null, t0: 0, timer: 0, seq: 0 };
const PIN_COLORS = ['#868e96', '#e599f7', '#74c0fc', '#ffa94d'];

function isoArgs (cmd) {
  const a = [cmd || 'frf', iso.model.name];
  if (iso.model.name === 'system') a.push('--model', $('#sysfile').value);
  const pre = $('#preset').value;
  if (pre) a.push('--preset', pre);
  for (const [k, v] of iso.touched) a.push('--set', `${k}=${v}`);
  a.push('--harmonics', String($('#harm').value || 7));
  if ($('#range').value.trim()) a.push('--range', $('#range').value.trim());
  a.push('--stability', $('#stab').value);
  return a;
}
function sliderToValue (sl, s) {
  return sl.scale === 'log' ? sl.min * Math.pow(sl.max / sl.min, s / 1000) : sl.min + (sl.max - sl.min) * s / 1000;
}
function valueToSlider (sl, v) {
  const s = sl.scale === 'log' ? 1000 * Math.log(v / sl.min) / Math.log(sl.max / sl.min) : 1000 * (v - sl.min) / (sl.max - sl.min);
  return Math.max(0, Math.min(1000, s));
}
function presetValues () {
  const out = {};
  const pre = iso.model.presets.find((p) => p.name === $('#preset').value);
  if (pre) for (const kv of pre.settings.split(',')) { const [k, v] = kv.split('='); out[iso.model.aliases[k] || k] = Number(v); }
  return out;
}
function buildParams () {
  const m = iso.model, pv = presetValues();
  const tb = $('#params');
  tb.innerHTML = '<tr><th></th><th></th><th>value</th><th>unit</th></tr>';
  let last = '';
  for (const p of m.params) {
    if (p.kind !== last) {
      last = p.kind;
      tb.insertAdjacentHTML('beforeend', `<tr><td colspan="4"><b>${{ group: 'dimensionless groups', physical: 'physical parameters (SI)', option: 'options' }[p.kind]}</b></td></tr>`);
    }
    const tr = document.createElement('tr');
    tr.dataset.name = p.name;
    const base = iso.touched.has(p.name) ? iso.touched.get(p.name) : (p.name in pv ? pv[p.name] : p.default);
    const sl = p.slider;
    tr.innerHTML = `<td class="name" title="${esc(p.doc)}">${esc(p.name)}</td>` +
      `<td>${sl ? `<input type="range" min="0" max="1000" step="1" id="sl-${esc(p.name)}" title="${sl.scale} ${fmt(sl.min)} … ${fmt(sl.max)} ${esc(p.unit)}">` : ''}</td>` +
      `<td><input class="num" type="text" id="in-${esc(p.name)}" placeholder="${base === null ? 'derived' : fmt(base, 6)}"></td>` +
      `<td class="unit">${esc(p.unit === '1' ? '–' : p.unit)}</td>`;
    tb.appendChild(tr);
    const inp = tr.querySelector('input.num'), rng = tr.querySelector('input[type=range]');
    if (iso.touched.has(p.name)) { inp.value = fmt(base, 6); tr.classList.add('touched'); }
    if (rng) {
      rng.value = base === null || !isFinite(base) || (sl.scale === 'log' && base <= 0) ? 500 : valueToSlider(sl, base);
      rng.addEventListener('input', () => {
        const v = Number(sliderToValue(sl, Number(rng.value)).toPrecision(4));
        inp.value = v;
        setParam(p.name, v, tr);
      });
    }
    inp.addEventListener('change', () => {
      if (inp.value.trim() === '') { iso.touched.delete(p.name); tr.classList.remove('touched'); schedule(); return; }
      const v = inp.value.trim();
      if (rng && isFinite(Number(v))) rng.value = valueToSlider(sl, Number(v));
      setParam(p.name, v, tr);
    });
  }
}
function setParam (name, v, tr) {
  iso.touched.delete(name);
  iso.touched.set(name, v);
  tr.classList.add('touched');
  schedule();
}
function selectModel (name) {
  iso.model = iso.models.find((m) => m.name === name) || iso.models[0];
  iso.touched = new Map();
  $('#model').value = iso.model.name;
  $('#preset').innerHTML = '<option value="">(defaults)</option>' + iso.model.presets.map((p) => `<option title="${esc(p.doc)}">${esc(p.name)}</option>`).join('');
  if (iso.model.presets.length && iso.model.base_excited) $('#preset').value = iso.model.presets[0].name;
  $('#range').value = '';
  $('#range').placeholder = iso.model.range ? iso.model.range.join(':') : 'W0:W1';
  $('#mdoc').textContent = iso.model.doc;
  $('#sysrow').style.display = iso.model.name === 'system' ? '' : 'none';
  buildParams();
  schedule();
}
/* debounced: the slider's newest value wins; the request in flight is
 * aborted here and, as the server runs one job per slot, killed there */
function schedule () {
  if (!iso.t0) iso.t0 = performance.now();
  clearTimeout(iso.timer);
  iso.timer = setTimeout(runFrf, 8);
}
function markField (msg) {
  for (const el of document.querySelectorAll('#params .err')) el.classList.remove('err');
  for (const p of iso.model.params) {
    const re = new RegExp(`(^|[^A-Za-z0-9_])${p.name.replace(/[^A-Za-z0-9_]/g, '\\$&')}([^A-Za-z0-9_]|$)`);
    if (re.test(msg)) { const el = $(`#in-${CSS.escape(p.name)}`); if (el) { el.classList.add('err'); el.title = msg; } }
  }
  if (/harmonics/.test(msg)) $('#harm').classList.add('err');
  if (/range/.test(msg)) $('#range').classList.add('err');
}
async function runFrf () {
  const t0 = iso.t0;
  iso.t0 = 0;
  if (iso.ctl) iso.ctl.abort();
  const ctl = iso.ctl = new AbortController();
  const argv = isoArgs('frf');
  $('#cmd').textContent = 'isocont ' + argv.join(' ');
  $('#frfstat').textContent = 'computing…';
  for (const el of document.querySelectorAll('.err')) el.classList.remove('err');
  let r;
  try {
    r = await api('/api/run', { argv, slot: sess + '-frf', seq: ++iso.seq }, ctl.signal);
  } catch (e) {
    if (e.name !== 'AbortError') $('#frfmsg').textContent = 'server unreachable: ' + e;
    return;
  }
  if (ctl !== iso.ctl) return;
  if (r.cancelled) { iso.t0 = t0; schedule(); return; } /* the newest was cancelled: again */
  if (r.command) $('#cmd').textContent = r.command;
  $('#frfmsg').textContent = r.status === 0 ? '' : r.message || r.stderr;
  if (!r.csv) { markField(r.message || ''); $('#frfstat').textContent = `exit ${r.status}`; return; }
  iso.res = r;
  drawFrf();
  listEvents(r.json);
  const ms = performance.now() - t0;
  stats.frf.push(ms);
  stats.peak = r.json && r.json.peak ? r.json.peak : null;
  $('#frfstat').textContent = `${r.json ? r.json.points : '?'} points, server ${(1000 * r.time_s).toFixed(0)} ms, redraw ${ms.toFixed(0)} ms`;
}
function frfPts (csv) {
  const t = parseCSV(csv);
  const si = t.head.indexOf('stable'), ei = t.head.indexOf('event');
  return { head: t.head, pts: t.rows.map((r) => [Number(r[0]), Number(r[1]), si >= 0 ? Number(r[si]) : 1, ei >= 0 ? r[ei] : '']) };
}
function frfOpts () {
  const m = iso.model;
  return {
    logx: $('#logx').checked, logy: $('#logy').checked,
    xlabel: 'Ω = ω/ω0 (–)',
    ylabel: m.base_excited ? 'T_a = |x_abs|/Z (–)' : '|x1| (–)',
    vlines: m.base_excited ? [{ x: Math.SQRT2, label: 'Ω = √2' }] : []
  };
}
function drawFrf () {
  if (!iso.res) return;
  const cur = frfPts(iso.res.csv);
  const curves = iso.pins.map((p, i) => ({ pts: p.pts, color: PIN_COLORS[i % PIN_COLORS.length], label: 'pinned: ' + p.label, width: 1.4 }));
  curves.push({ pts: cur.pts, color: '#1f6feb', label: 'current', marks: true });
  plot($('#frfplot'), curves, frfOpts());
}
function listEvents (j) {
  const ul = $('#events');
  if (!j) { ul.innerHTML = ''; return; }
  const li = [];
  if (j.peak) li.push(`<li><b>peak</b> ${esc(iso.model.A1)} = ${fmt(j.peak.A1)} at Ω = ${fmt(j.peak.Omega)} (${j.peak.stable ? 'stable' : 'unstable'}${j.peak.exact ? ', located' : ''})</li>`);
  for (const m of j.maxima || []) if (!j.peak || m.Omega !== j.peak.Omega) li.push(`<li>maximum ${fmt(m.A1)} at Ω = ${fmt(m.Omega)}</li>`);
  for (const f of j.folds || []) li.push(`<li><b>fold</b> at Ω = ${fmt(f.Omega)}, ${esc(iso.model.A1)} = ${fmt(f.A1)}</li>`);
  for (const b of j.bifurcations || []) li.push(`<li>${esc(b.type)} at Ω = ${fmt(b.Omega)}, ${fmt(b.A1)}</li>`);
  for (const u of j.unstable || []) li.push(`<li><b>unstable</b> Ω ${fmt(u[0])} … ${fmt(u[1])}</li>`);
  if (!li.length) li.push('<li>no fold, no unstable range</li>');
  ul.innerHTML = li.join('');
}
$('#model').addEventListener('change', () => selectModel($('#model').value));
$('#preset').addEventListener('change', () => { iso.touched = new Map(); buildParams(); schedule(); });
for (const id of ['#harm', '#range', '#stab', '#sysfile']) $(id).addEventListener('change', schedule);
for (const id of ['#logx', '#logy']) $(id).addEventListener('change', drawFrf);
$('#reset').addEventListener('click', () => { iso.touched = new Map(); buildParams(); schedule(); });
$('#pin').addEventListener('click', () => {
  if (!iso.res) return;
  iso.pins.push({ pts: frfPts(iso.res.csv).pts, label: iso.res.command.replace(/^isocont frf /, '') });
  drawFrf();
});
$('#unpin').addEventListener('click', () => { iso.pins = []; drawFrf(); });
$('#copy').addEventListener('click', () => {
  const t = $('#cmd').textContent;
  if (navigator.clipboard) navigator.clipboard.writeText(t).catch(() => {});
  const r = document.createRange(); r.selectNodeContents($('#cmd'));
  const s = getSelection(); s.removeAllRanges(); s.addRange(r);
});
$('#dl-csv').addEventListener('click', () => iso.res && download('frf.csv', 'text/csv', iso.res.csv));
$('#dl-json').addEventListener('click', () => iso.res && download('frf.json', 'application/json', iso.res.json_text || JSON.stringify(iso.res.json)));
$('#dl-png').addEventListener('click', () => { const s = $('#frfplot svg'); if (s) svgToPng(s, 'frf.png'); });

/* ---- mount designer --------------------------------------------------- */
const mount = { obj: null, name: '', timer: 0, ctl: null, gen: 0, seq: 0 };
const ISO_FIELDS = [['position', 3, 'm'], ['stiffness', 3, 'N/m'], ['loss_factor', 1, '–'], ['orientation.zyx_deg', 3, 'deg']];
function getPath (o, path) { return path.split('.').reduce((a, k) => (a == null ? a : a[k]), o); }
function setPath (o, path, v) {
  const ks = path.split('.'), last = ks.pop();
  let a = o;
  for (const k of ks) { if (a[k] == null || typeof a[k] !== 'object') a[k] = {}; a = a[k]; }
  a[last] = v;
}
function numInput (path, v) {
  return `<input type="text" data-path="${esc(path)}" value="${v === undefined ? '' : esc(v)}">`;
}
function mountForm () {
  const o = mount.obj, b = o.body || {}, I = b.inertia || {};
  let h = `<table class="grid"><tr><th>mass (kg)</th><td>${numInput('body.mass', b.mass)}</td></tr>`;
  for (const k of ['Ixx', 'Iyy', 'Izz', 'Ixy', 'Iyz', 'Ixz']) h += `<tr><th>${k} (kg m²)</th><td>${numInput('body.inertia.' + k, I[k])}</td></tr>`;
  $('#mbody').innerHTML = h + '</table>';
  h = '<table class="grid"><tr><th>name</th><th colspan="3">position x, y, z (m)</th><th colspan="3">stiffness kx, ky, kz (N/m)</th><th>loss η</th><th colspan="3">orientation z, y, x (deg)</th></tr>';
  (o.isolators || []).forEach((is, i) => {
    h += `<tr data-iso="${i}"><td>${esc(is.name || i + 1)}</td>`;
    for (const [f, n] of ISO_FIELDS) {
      const v = getPath(is, f);
      if (n === 1) h += `<td>${numInput(`isolators.${i}.${f}`, v)}</td>`;
      else for (let k = 0; k < n; k++) h += `<td>${numInput(`isolators.${i}.${f}.${k}`, Array.isArray(v) ? v[k] : '')}</td>`;
    }
    h += '</tr>';
  });
  $('#miso').innerHTML = h + '</table>';
  for (const inp of document.querySelectorAll('#mbody input, #miso input')) {
    inp.addEventListener('input', () => {
      const v = inp.value.trim();
      setPath(mount.obj, inp.dataset.path, v !== '' && isFinite(Number(v)) ? Number(v) : v);
      mountText();
      mountSchedule();
    });
  }
  mountText();
}
function mountText () { $('#mtext').value = JSON.stringify(mount.obj, null, 1); }
$('#mtext').addEventListener('change', () => {
  try { mount.obj = JSON.parse($('#mtext').value); $('#mtext').classList.remove('err'); mountForm(); mountSchedule(); }
  catch (e) { $('#mtext').classList.add('err'); $('#mmsg').textContent = 'JSON: ' + e.message; }
});
async function mountFiles () {
  const files = await api('/api/files');
  const sys = files.filter((f) => f.endsWith('.json') && !/mount/.test(f));
  $('#sysfile').innerHTML = sys.map((f) => `<option>${esc(f)}</option>`).join('');
  const sel = $('#mfile');
  sel.innerHTML = files.map((f) => `<option>${esc(f)}</option>`).join('');
  const pref = files.find((f) => /thesis_table2\.json$/.test(f)) || files.find((f) => /mount/.test(f));
  if (pref) sel.value = pref;
}
async function mountLoad () {
  const p = $('#mfile').value;
  if (!p) return;
  const r = await api('/api/file?path=' + encodeURIComponent(p));
  if (!r.ok) { $('#mmsg').textContent = r.message; return; }
  try { mount.obj = JSON.parse(r.text); } catch (e) { $('#mmsg').textContent = p + ': ' + e.message; return; }
  mount.name = p;
  $('#msave').value = p.replace(/\.json$/, '-edit.json');
  mountForm();
  mountSchedule();
}
$('#mload').addEventListener('click', mountLoad);
for (const id of ['#maxis', '#mrange', '#mpsd', '#mamp', '#mdur']) $(id).addEventListener('change', mountSchedule);
function mountSchedule () { clearTimeout(mount.timer); mount.timer = setTimeout(mountRun, 60); }
function mountMark (msg) {
  for (const el of document.querySelectorAll('#v-mount .err')) el.classList.remove('err');
  for (const el of document.querySelectorAll('#v-mount .fieldmsg')) el.remove();
  const m = /key '([^']+)'/.exec(msg || '');
  if (!m) return;
  const path = m[1].replace(/\[(\d+)\]/g, '.$1');
  const els = [...document.querySelectorAll('#v-mount input[data-path]')].filter((e) => e.dataset.path === path || e.dataset.path.startsWith(path + '.'));
  for (const e of els) { e.classList.add('err'); e.title = msg; }
  if (els.length) els[0].insertAdjacentHTML('afterend', `<div class="fieldmsg">${esc(msg.replace(/^.*?key '[^']+': /, ''))}</div>`);
}
async function mountRun () {
  if (!mount.obj) return;
  if (mount.ctl) mount.ctl.abort();
  const ctl = mount.ctl = new AbortController(), gen = ++mount.gen;
  const text = JSON.stringify(mount.obj, null, 1), name = mount.name || 'mount.json';
  const ax = $('#maxis').value;
  const seq = ++mount.seq;
  const run = (slot, argv) => api('/api/run', { argv, slot: sess + slot, seq, text, text_name: name }, ctl.signal);
  drawSketch();
  let rs;
  try {
    rs = await Promise.all([
      run('-m-modal', ['mount', 'modal', '--model', '@text']),
      run('-m-harm', ['mount', 'harmonic', '--model', '@text', '--axis', ax, '--range', $('#mrange').value]),
      run('-m-rand', ['mount', 'random', '--model', '@text', '--axis', ax, '--psd', $('#mpsd').value]),
      run('-m-shock', ['mount', 'shock', '--model', '@text', '--axis', ax, '--amplitude', $('#mamp').value, '--duration', $('#mdur').value])
    ]);
  } catch (e) { if (e.name !== 'AbortError') $('#mmsg').textContent = 'server unreachable: ' + e; return; }
  if (gen !== mount.gen) return;
  if (rs.some((r) => r.cancelled)) { mountSchedule(); return; }
  const [mo, ha, ra, sh] = rs;
  const bad = rs.find((r) => r.status !== 0 && !r.cancelled);
  $('#mmsg').textContent = bad ? bad.message : '';
  mountMark(bad ? bad.message : '');
  if (mo.json) {
    const j = mo.json, ax6 = ['x', 'y', 'z', 'rotX', 'rotY', 'rotZ'];
    let h = '<table class="grid"><tr><th>mode</th><th>f (Hz)</th>' + ax6.map((a) => `<th>${a}</th>`).join('') + '</tr>';
    j.frequencies_hz.forEach((f, i) => {
      h += `<tr><td>${i + 1}</td><td><b>${fmt(f, 5)}</b></td>` + (j.effective_mass_fraction[i] || []).map((v) => `<td style="background:rgba(31,111,235,${(0.6 * v).toFixed(2)})">${v.toFixed(3)}</td>`).join('') + '</tr>';
    });
    $('#mmodal').innerHTML = h + '</table><p class="status">effective mass fractions per axis (mass-normalised modes)</p>';
    stats.modal = j.frequencies_hz;
  } else $('#mmodal').innerHTML = '';
  if (ha.csv) {
    const t = parseCSV(ha.csv), a = ax.toLowerCase();
    const cols = t.head.map((h, i) => [h, i]).filter(([h]) => h.endsWith(`_${a}_mag`));
    const colors = ['#1f6feb', '#e8590c', '#2b8a3e', '#7048e8'];
    plot($('#mharm'), cols.map(([h, i], k) => ({ pts: t.rows.map((r) => [Number(r[0]), Number(r[i]), 1, '']), color: colors[k % 4], label: h.replace(/_mag$/, '') })),
      { logx: true, logy: true, xlabel: 'frequency (Hz)', ylabel: `acceleration transmissibility ${ax} (–)` });
  } else $('#mharm').innerHTML = '';
  if (ra.json && ra.json.grms) {
    let h = `<h3>random: input ${fmt(ra.json.input_grms)} grms along ${ax}</h3><table class="grid"><tr><th>point</th><th>x</th><th>y</th><th>z</th></tr>`;
    for (const [p, v] of Object.entries(ra.json.grms)) h += `<tr><td>${esc(p)}</td><td>${fmt(v.x)}</td><td>${fmt(v.y)}</td><td>${fmt(v.z)}</td></tr>`;
    $('#mrandom').innerHTML = h + '</table><p class="status">response grms (g)</p>';
  } else $('#mrandom').innerHTML = '';
  if (sh.json && sh.json.peak_accel_g) {
    const pu = sh.json.pulse || {};
    let h = `<h3>shock: half-sine ${fmt(pu.amplitude_g)} g, ${fmt(1000 * pu.duration_s)} ms</h3><table class="grid"><tr><th>point</th><th>peak accel x, y, z (g)</th><th>peak rel. displ. z (mm)</th></tr>`;
    for (const [p, v] of Object.entries(sh.json.peak_accel_g)) {
      const d = (sh.json.peak_rel_disp_m || {})[p] || {};
      h += `<tr><td>${esc(p)}</td><td>${fmt(v.x)}, ${fmt(v.y)}, ${fmt(v.z)}</td><td>${fmt(1000 * d[ax.toLowerCase()])}</td></tr>`;
    }
    $('#mshock').innerHTML = h + '</table>';
  } else $('#mshock').innerHTML = '';
  stats.mount++;
}
/* three views of the layout: top (x-y), front (x-z), side (y-z); the
 * isolators as squares, output points as circles, the C.G. at the origin */
function drawSketch () {
  const o = mount.obj, W = 230, H = 200, pad = 22;
  const P = (o.isolators || []).map((i) => ({ p: i.position || [0, 0, 0], n: i.name || '', k: 'iso' }))
    .concat((o.points || []).map((i) => ({ p: i.position || [0, 0, 0], n: i.name || '', k: 'pt' })), [{ p: [0, 0, 0], n: 'C.G.', k: 'cg' }]);
  let m = 1e-3;
  for (const q of P) for (const v of q.p) if (isFinite(v)) m = Math.max(m, Math.abs(v));
  m *= 1.25;
  const views = [['top (x, y)', 0, 1], ['front (x, z)', 0, 2], ['side (y, z)', 1, 2]];
  let s = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${3 * W} ${H + 20}" font-family="sans-serif" font-size="10">`;
  views.forEach(([t, a, b], k) => {
    const ox = k * W;
    const X = (v) => ox + W / 2 + (W / 2 - pad) * v / m, Y = (v) => H / 2 + 10 - (H / 2 - pad) * v / m;
    s += `<rect x="${ox + 4}" y="14" width="${W - 8}" height="${H - 4}" fill="#fafbfc" stroke="#ccc"/><text x="${ox + 8}" y="11">${t}</text>`;
    s += `<line x1="${X(-m)}" y1="${Y(0)}" x2="${X(m)}" y2="${Y(0)}" stroke="#eee"/><line x1="${X(0)}" y1="${Y(-m)}" x2="${X(0)}" y2="${Y(m)}" stroke="#eee"/>`;
    for (const q of P) {
      const x = X(q.p[a]), y = Y(q.p[b]);
      if (!isFinite(x) || !isFinite(y)) continue;
      if (q.k === 'iso') s += `<rect x="${x - 6}" y="${y - 6}" width="12" height="12" fill="#1f6feb" opacity="0.8"/><text x="${x + 8}" y="${y - 6}">${esc(q.n)}</text>`;
      else if (q.k === 'pt') s += `<circle cx="${x}" cy="${y}" r="4" fill="none" stroke="#e8590c"/><text x="${x + 6}" y="${y + 10}" fill="#e8590c">${esc(q.n)}</text>`;
      else s += `<path d="M${x - 6},${y}L${x + 6},${y}M${x},${y - 6}L${x},${y + 6}" stroke="#000" stroke-width="2"/>`;
    }
  });
  $('#msketch').innerHTML = s + `<text x="4" y="${H + 18}" fill="#666">■ isolator, ○ output point, + C.G.; scale ±${fmt(m, 2)} m</text></svg>`;
}
$('#msavebtn').addEventListener('click', async () => {
  const r = await api('/api/save', { path: $('#msave').value.trim(), text: JSON.stringify(mount.obj, null, 2) + '\n' });
  $('#msavemsg').textContent = r.ok ? 'saved ' + r.path : r.message;
  if (r.ok) mountFiles().then(() => { $('#mfile').value = r.path; });
});

/* ---- optimiser -------------------------------------------------------- */
const opt = { running: false, poll: 0 };
function optArgs () {
  const a = isoArgs('optimise').filter((w, i, arr) => !(w === '--harmonics' || arr[i - 1] === '--harmonics' || w === '--stability' || arr[i - 1] === '--stability'));
  for (const v of $('#ovars').value.split(/\s+/).filter(Boolean)) a.push('--vars', v);
  a.push('--objective', $('#oobj').value.trim() || 'peak', '--harmonics', String($('#oharm').value || 1));
  if ($('#omax').value) a.push('--maxeval', String($('#omax').value));
  return a;
}
function drawHistory (h) {
  const best = [];
  let b = Infinity;
  for (const [i, f] of h) { if (isFinite(f) && f < b) b = f; best.push([i + 1, b, 1, '']); }
  plot($('#ohist'), [{ pts: h.map(([i, f]) => [i + 1, f, 1, '']), color: '#adb5bd', label: 'objective' }, { pts: best, color: '#1f6feb', label: 'best so far' }],
    { logx: false, logy: true, xlabel: 'evaluation', ylabel: 'objective (–)' });
  $('#ostat').textContent = `${h.length} evaluations, best ${fmt(b)}`;
}
$('#ostart').addEventListener('click', async () => {
  if (opt.running) return;
  const argv = optArgs();
  $('#ocmd').textContent = 'isocont ' + argv.join(' ');
  $('#omsg').textContent = '';
  $('#ostat').textContent = 'running…';
  $('#ostart').disabled = true; $('#ostop').disabled = false;
  opt.running = true;
  stats.opt = { running: true, evals: 0, result: null };
  opt.poll = setInterval(async () => {
    const j = await api('/api/job?slot=' + sess + '-opt');
    if (j.history.length) { drawHistory(j.history); stats.opt.evals = j.history.length; }
  }, 250);
  let r;
  try { r = await api('/api/run', { argv, slot: sess + '-opt' }); } catch (e) { r = { message: String(e), status: -1 }; }
  clearInterval(opt.poll);
  opt.running = false;
  $('#ostart').disabled = false; $('#ostop').disabled = true;
  if (r.command) $('#ocmd').textContent = r.command;
  $('#omsg').textContent = r.status === 0 ? '' : r.message;
  if (r.history) {
    const t = parseCSV(r.history), oi = t.head.indexOf('objective');
    drawHistory(t.rows.map((row, i) => [i, Number(row[oi >= 0 ? oi : 1])]));
  }
  stats.opt = { running: false, evals: r.json ? r.json.evaluations : 0, result: r, stopped: r.status === 130 || r.status === 143 };
  if (r.json && r.json.design) {
    const d = r.json.design;
    $('#oresult').innerHTML = `<li>${r.status === 0 ? 'optimum' : 'best so far (' + esc(r.message) + ')'}: ` + Object.entries(d).map(([k, v]) => `${esc(k)} = ${fmt(v, 6)}`).join(', ') +
      `; objective ${fmt(r.json.objective)} after ${r.json.evaluations} evaluations</li>`;
    const fa = isoArgs('frf').filter((w, i, arr) => !(w === '--harmonics' || arr[i - 1] === '--harmonics'));
    for (const [k, v] of Object.entries(d)) fa.push('--set', `${k}=${v}`);
    fa.push('--harmonics', String($('#oharm').value || 1));
    const f = await api('/api/run', { argv: fa, slot: sess + '-ofrf' });
    if (f.csv) {
      plot($('#ofrf'), [{ pts: frfPts(f.csv).pts, color: '#1f6feb', label: 'optimum', marks: true }], frfOpts());
      $('#oresult').insertAdjacentHTML('beforeend', `<li><code>${esc(f.command)}</code></li>`);
    }
  }
});
$('#ostop').addEventListener('click', () => {
  api('/api/cancel', { slot: sess + '-opt', stop: true });
  $('#ostat').textContent = 'stopping…';
});

/* ---- report ----------------------------------------------------------- */
$('#report').addEventListener('click', async () => {
  const m = view() === 'v-mount' && mount.obj;
  const argv = m ? ['report', '--mount', '@text', '--title', 'isocont serve: ' + (mount.name || 'mount')]
    : isoArgs('report').filter((w, i, arr) => !(w === '--stability' || arr[i - 1] === '--stability'));
  $('#report').disabled = true;
  $('#srv').textContent = 'writing the report…';
  const r = await api('/api/run', { argv, slot: sess + '-report', text: m ? JSON.stringify(mount.obj, null, 1) : undefined, text_name: mount.name });
  $('#report').disabled = false;
  $('#srv').textContent = r.html ? 'report: ' + r.command : r.message;
  stats.report = r;
  if (r.html) window.open(URL.createObjectURL(new Blob([r.html], { type: 'text/html' })), '_blank');
});

/* ---- start ------------------------------------------------------------ */
(async function init () {
  iso.models = await api('/api/models');
  $('#model').innerHTML = iso.models.map((m) => `<option>${esc(m.name)}</option>`).join('');
  selectModel('duffing');
  const h = await api('/api/health');
  $('#srv').textContent = 'isocont ' + h.version;
  await mountFiles();
  window.isocontReady = true;
})();
