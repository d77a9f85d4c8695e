// The viewer page: pick / paste / upload a surface, show it from the public /v1 API, report errors by field.

import { ApiError, getJSON, postBytes, postFile, postJSON } from './api.js';
import { cssGradient, scaleOf } from './colormap.js';
import { formatJSON, parseWithSpans, spanOf } from './jsonpos.js';
import { View } from './scene.js';

const $ = (id) => document.getElementById(id);
const ISO_GRID = 65; // evaluation grid of the isoparametric lines ...
const ISO_STEP = 8; // ... of which every 8th row and column is drawn (9 lines each way)
const BOUNDARY_GRID = 17;
const MAX_BOUNDARY_PATCHES = 256;

const state = {
  surface: null, // the surface object last shown
  prefix: '', // '' when the editor holds the surface, 'surface' when it holds {"surface": ...}
  size: null, // bounding-box diagonal (cross-check report)
  generation: 0,
  deflection: null, // the linear deflection of the mesh shown (what STL / GLB downloads use)
  importedPatches: null,
};

let view = null;

function fmt(x) {
  if (typeof x !== 'number') return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e-3 && a < 1e4 ? String(Number(x.toPrecision(4))) : x.toExponential(2);
}

function setStatus(text, kind = '') {
  const el = $('status');
  el.textContent = text;
  el.className = kind;
}

function setState(name) {
  document.body.dataset.state = name;
}

// ---------------------------------------------------------------- errors next to their fields

function clearErrors() {
  $('errors').replaceChildren();
  $('field-error').hidden = true;
  $('editor-wrap').classList.remove('invalid');
  $('deflection').classList.remove('invalid');
  $('deflection-error').hidden = true;
  renderBackdrop(null);
}

function escapeHTML(s) {
  return s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

function renderBackdrop(span) {
  const text = $('editor').value;
  if (!span) {
    $('editor-backdrop').innerHTML = `${escapeHTML(text)}\n`;
    return;
  }
  const [a, b] = span;
  $('editor-backdrop').innerHTML =
    `${escapeHTML(text.slice(0, a))}<mark>${escapeHTML(text.slice(a, Math.max(b, a + 1)))}</mark>` +
    `${escapeHTML(text.slice(Math.max(b, a + 1)))}\n`;
}

function lineHeight() {
  return parseFloat(getComputedStyle($('editor')).lineHeight) || 16;
}

/** Place the bubble of the first error right under the offending value's line. */
function placeBubble() {
  const bubble = $('field-error');
  if (bubble.hidden) return;
  const editor = $('editor');
  const start = Number(bubble.dataset.offset || 0);
  const line = editor.value.slice(0, start).split('\n').length; // 1-based
  const pad = parseFloat(getComputedStyle(editor).paddingTop) || 0;
  const top = pad + line * lineHeight() - editor.scrollTop + 4;
  bubble.style.top = `${Math.max(0, Math.min(top, editor.clientHeight - 8))}px`;
}

function editorPathOf(field) {
  if (!field) return null;
  if (state.prefix) return field;
  if (field === 'surface') return '';
  if (field.startsWith('surface.')) return field.slice('surface.'.length);
  return null;
}

/** Show API / parse errors: each in the list, the first one also as a bubble at its field in the editor. */
function showErrors(items) {
  const list = $('errors');
  let bubbleDone = false;
  for (const item of items) {
    const li = document.createElement('li');
    li.dataset.field = item.field || '';
    li.dataset.code = item.code;
    li.innerHTML = `<code>${escapeHTML(item.field || '(request)')}</code> ${escapeHTML(item.message)} ` +
      `<span class="code">${escapeHTML(item.code)}</span>`;
    list.appendChild(li);
    if (item.field && item.field.startsWith('mesh')) {
      const msg = $('deflection-error');
      $('deflection').classList.add('invalid');
      msg.dataset.field = item.field;
      msg.dataset.code = item.code;
      msg.innerHTML = `<strong>${escapeHTML(item.field)}</strong>: ${escapeHTML(item.message)} ` +
        `<span class="code">${escapeHTML(item.code)}</span>`;
      msg.hidden = false;
      continue;
    }
    const path = item.position !== undefined ? null : editorPathOf(item.field);
    if (bubbleDone || (path === null && item.position === undefined)) continue;
    let span;
    if (item.position !== undefined) span = [item.position, item.position + 1];
    else {
      let spans;
      try {
        spans = parseWithSpans($('editor').value).spans;
      } catch {
        continue;
      }
      span = spanOf(spans, path).span;
    }
    if (!span) continue;
    bubbleDone = true;
    $('editor-wrap').classList.add('invalid');
    renderBackdrop(span);
    const bubble = $('field-error');
    bubble.dataset.field = item.field || '';
    bubble.dataset.code = item.code;
    bubble.dataset.offset = String(span[0]);
    bubble.innerHTML = `<strong>${escapeHTML(item.field || 'JSON')}</strong>: ${escapeHTML(item.message)} ` +
      `<span class="code">${escapeHTML(item.code)}</span>`;
    bubble.hidden = false;
    const editor = $('editor');
    const line = editor.value.slice(0, span[0]).split('\n').length;
    editor.scrollTop = Math.max(0, (line - 3) * lineHeight());
    editor.setSelectionRange(span[0], span[1]);
    placeBubble();
  }
}

function errorItems(err) {
  if (err instanceof ApiError) return err.items;
  return [{ field: null, code: 'network', message: String(err && err.message ? err.message : err) }];
}

// ---------------------------------------------------------------- the report and the legend

function showReport(report) {
  const rows = [
    ['passed', report.passed ? 'yes' : 'NO'],
    ['max point deviation', fmt(report.max_point_deviation)],
    ['rms point deviation', fmt(report.rms_point_deviation)],
    ['max derivative deviation (rel.)', fmt(report.max_derivative_deviation)],
    ['max normal angle (deg)', fmt(report.max_normal_angle_deg)],
    ['point tolerance', fmt(report.tolerance)],
    ['model size (diagonal)', fmt(report.size)],
    ['samples', String(report.samples)],
    ['patches', String(report.patches)],
    ['conversion', report.exact ? 'exact' : `approximate, max error ${fmt(report.max_error)}`],
    ['OCCT', report.occt_version],
  ];
  const dl = $('report-figures');
  dl.replaceChildren();
  for (const [k, v] of rows) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dd.dataset.figure = k;
    if (k === 'passed') dd.className = report.passed ? 'ok' : 'bad';
    dl.append(dt, dd);
  }
  $('method').textContent = `method: ${report.method}`;
  const body = $('checks').querySelector('tbody');
  body.replaceChildren();
  for (const c of report.checks) {
    const tr = document.createElement('tr');
    tr.innerHTML = `<td>${escapeHTML(c.name)}</td><td>${fmt(c.max_deviation)}</td><td>${fmt(c.tolerance)}</td>` +
      `<td class="${c.passed ? 'ok' : 'bad'}">${c.passed ? '✓' : '✗'}</td>`;
    tr.title = c.detail || '';
    body.appendChild(tr);
  }
}

function clearReport() {
  $('report-figures').replaceChildren();
  $('checks').querySelector('tbody').replaceChildren();
  $('method').textContent = '';
  $('legend-min').textContent = '–';
  $('legend-max').textContent = '–';
  $('legend-note').textContent = 'no cross-check for this input';
  view.samples = null;
}

function showLegend(deviation) {
  const scale = scaleOf(deviation);
  $('legend-bar').style.background = cssGradient();
  $('legend-min').textContent = fmt(scale.allZero ? 0 : scale.min);
  $('legend-max').textContent = fmt(scale.max);
  $('legend-note').textContent = scale.allZero
    ? `every one of ${deviation.length} samples agrees exactly (0)`
    : `${deviation.length} samples; colours on a log scale from ${fmt(scale.lo)} to ${fmt(scale.hi)} (model units)`;
  return scale;
}

// ---------------------------------------------------------------- mesh

function deflectionFromSlider() {
  return state.size * 10 ** Number($('deflection-slider').value);
}

function syncSlider(deflection) {
  if (state.size) $('deflection-slider').value = String(Math.log10(deflection / state.size));
}

async function fetchMesh(surface, deflection) {
  const body = { surface, crosscheck: false };
  if (deflection !== null) body.mesh = { linear_deflection: deflection, relative: false };
  const { blob, headers } = await postFile('v1/export/glb', body);
  const triangles = await view.setMesh(await blob.arrayBuffer());
  const stated = Number(headers.get('X-Surfbridge-Triangles'));
  $('triangles').textContent = String(Number.isFinite(stated) && stated > 0 ? stated : triangles);
  const used = Number(headers.get('X-Surfbridge-Linear-Deflection') || deflection);
  const bound = headers.get('X-Surfbridge-Mesh-Bound');
  if (bound !== null) {
    $('bound-label').textContent = 'guaranteed bound';
    $('bound').textContent = fmt(Number(bound));
    $('bound-note').textContent = 'the mesher certifies every triangle lies within this distance of the surface';
  } else {
    $('bound-label').textContent = 'requested deflection';
    $('bound').textContent = fmt(used);
    $('bound-note').textContent = "OCCT BRepMesh's target chordal deflection — not a certified bound";
  }
  $('deflection').value = String(Number(used.toPrecision(4)));
  state.deflection = used;
  syncSlider(used);
  return used;
}

async function remesh(deflection) {
  if (!state.surface) return;
  clearErrors();
  setState('loading');
  setStatus('meshing…');
  try {
    await fetchMesh(state.surface, deflection);
    setStatus('ready', 'ok');
  } catch (err) {
    showErrors(errorItems(err));
    setStatus('mesh failed', 'bad');
  }
  state.generation += 1;
  document.body.dataset.generation = String(state.generation);
  setState('ready');
}

// ---------------------------------------------------------------- lines

function gridLines(points, nu, nv, step) {
  const lines = [];
  for (let i = 0; i < nu; i += step) lines.push(points.slice(i * nv, (i + 1) * nv));
  for (let j = 0; j < nv; j += step) {
    const line = [];
    for (let i = 0; i < nu; i += 1) line.push(points[i * nv + j]);
    lines.push(line);
  }
  return lines;
}

async function patchBoundaries(patches) {
  const lines = [];
  const todo = patches.slice(0, MAX_BOUNDARY_PATCHES);
  for (let k = 0; k < todo.length; k += 8) {
    const batch = todo.slice(k, k + 8).map((patch) =>
      postJSON('v1/evaluate', { surface: patch, grid: { nu: BOUNDARY_GRID, nv: BOUNDARY_GRID } }),
    );
    for (const out of await Promise.all(batch)) {
      lines.push(...gridLines(out.points, BOUNDARY_GRID, BOUNDARY_GRID, BOUNDARY_GRID - 1));
    }
  }
  return lines;
}

// ---------------------------------------------------------------- load a surface

async function show(surface, { fit = true } = {}) {
  clearErrors();
  setState('loading');
  setStatus('computing…');
  state.surface = surface;
  const [conv, check, iso] = await Promise.allSettled([
    postJSON('v1/convert', { surface }),
    postJSON('v1/crosscheck', { surface, deviation_map: true, operations: false }),
    postJSON('v1/evaluate', { surface, grid: { nu: ISO_GRID, nv: ISO_GRID } }),
  ]);
  const failures = [conv, check, iso].filter((r) => r.status === 'rejected').map((r) => r.reason);
  if (check.status === 'fulfilled') {
    state.size = check.value.size;
    showReport(check.value);
    const map = check.value.deviation_map;
    view.setDeviation(map.points, map.deviation, showLegend(map.deviation));
  }
  let mesh = null;
  if (!failures.length) {
    try {
      mesh = await fetchMesh(surface, null);
    } catch (err) {
      failures.push(err);
    }
  }
  if (conv.status === 'fulfilled') {
    view.setNets(conv.value.patches);
    const many = conv.value.patches.length > 1;
    try {
      view.setPolylines('boundaries', many ? await patchBoundaries(conv.value.patches) : []);
    } catch (err) {
      failures.push(err);
    }
  }
  if (iso.status === 'fulfilled') {
    const g = iso.value.grid || { nu: ISO_GRID, nv: ISO_GRID };
    view.setPolylines('iso', gridLines(iso.value.points, g.nu, g.nv, ISO_STEP));
  }
  if (failures.length) {
    const seen = new Set();
    const items = failures.flatMap(errorItems).filter((e) => {
      const key = `${e.field}|${e.code}|${e.message}`;
      if (seen.has(key)) return false;
      seen.add(key);
      return true;
    });
    showErrors(items);
    setStatus(`${items[0].code}: ${items[0].message}`, 'bad');
  } else {
    setStatus(`ready — ${conv.value.patches.length} patch${conv.value.patches.length > 1 ? 'es' : ''}`, 'ok');
  }
  // nothing stale stays on screen: what failed is cleared
  if (check.status === 'rejected') clearReport();
  if (mesh === null) {
    View.clear(view.groups.mesh);
    $('triangles').textContent = '–';
    $('bound').textContent = '–';
  }
  if (conv.status === 'rejected') {
    View.clear(view.groups.net);
    View.clear(view.groups.boundaries);
  }
  if (iso.status === 'rejected') View.clear(view.groups.iso);
  view.render();
  if (fit && mesh !== null) view.fit();
  state.generation += 1;
  document.body.dataset.generation = String(state.generation);
  setState(failures.length ? 'error' : 'ready');
}

function setEditor(value, prefix = '') {
  state.prefix = prefix;
  $('editor').value = formatJSON(value);
  $('editor').scrollTop = 0;
  renderBackdrop(null);
}

async function showEditor() {
  clearErrors();
  let parsed;
  try {
    parsed = parseWithSpans($('editor').value).value;
  } catch (err) {
    showErrors([{ field: 'JSON', code: 'json_syntax', message: err.message, position: err.position ?? 0 }]);
    setStatus('the text is not valid JSON', 'bad');
    setState('error');
    return;
  }
  const wrapped = parsed && typeof parsed === 'object' && !Array.isArray(parsed) && 'surface' in parsed;
  state.prefix = wrapped && !('kind' in parsed) ? 'surface' : '';
  await show(state.prefix ? parsed.surface : parsed);
}

async function showExample(name) {
  $('face-row').hidden = true;
  const info = state.examples.find((e) => e.name === name);
  $('example-description').textContent = info ? `${info.kind}: ${info.description}` : '';
  try {
    const surface = await getJSON(`v1/examples/${encodeURIComponent(name)}`);
    setEditor(surface);
    await show(surface);
  } catch (err) {
    showErrors(errorItems(err));
  }
}

async function importCad(file) {
  clearErrors();
  setState('loading');
  setStatus(`importing ${file.name}…`);
  try {
    const out = await postBytes('v1/import', await file.arrayBuffer());
    state.importedPatches = out.patches;
    const face = $('face');
    face.replaceChildren();
    out.faces.forEach((f, k) => {
      const opt = document.createElement('option');
      opt.value = String(k);
      opt.textContent = `face ${k + 1} of ${out.faces.length} (${f.source_type}${f.converted ? ', converted' : ''})`;
      face.appendChild(opt);
    });
    $('face-row').hidden = out.patches.length < 2;
    $('example').value = '';
    $('example-description').textContent = `${file.name}: ${out.format.toUpperCase()}, ${out.patches.length} face(s)`;
    setEditor(out.patches[0]);
    await show(out.patches[0]);
  } catch (err) {
    showErrors(errorItems(err).map((e) => ({ ...e, field: e.field === 'surface' ? null : e.field })));
    setStatus('import failed', 'bad');
    setState('error');
  }
}

async function download(format) {
  if (!state.surface) return;
  const body = { surface: state.surface };
  if (['stl', 'glb'].includes(format) && state.deflection) {
    body.mesh = { linear_deflection: state.deflection, relative: false };
  }
  setStatus(`exporting ${format.toUpperCase()}…`);
  try {
    const { blob, filename } = await postFile(`v1/export/${format}`, body);
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = filename;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 60000);
    setStatus(`${filename} downloaded`, 'ok');
  } catch (err) {
    clearErrors();
    showErrors(errorItems(err));
    setStatus(`${format.toUpperCase()} export failed`, 'bad');
  }
}

// ---------------------------------------------------------------- wiring

async function main() {
  view = new View($('view'));
  $('apply').addEventListener('click', showEditor);
  $('fit-surface').addEventListener('click', () => view.fit(false));
  $('fit-all').addEventListener('click', () => view.fit(true));
  $('editor').addEventListener('input', () => {
    $('field-error').hidden = true;
    $('editor-wrap').classList.remove('invalid');
    renderBackdrop(null);
  });
  $('editor').addEventListener('scroll', () => {
    $('editor-backdrop').scrollTop = $('editor').scrollTop;
    $('editor-backdrop').scrollLeft = $('editor').scrollLeft;
    placeBubble();
  });
  $('example').addEventListener('change', (e) => e.target.value && showExample(e.target.value));
  $('face').addEventListener('change', (e) => {
    const patch = state.importedPatches[Number(e.target.value)];
    setEditor(patch);
    show(patch);
  });
  $('upload-json').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    $('example').value = '';
    $('face-row').hidden = true;
    $('editor').value = await file.text();
    e.target.value = '';
    await showEditor();
  });
  $('upload-cad').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (file) await importCad(file);
    e.target.value = '';
  });
  $('deflection-slider').addEventListener('change', () => {
    const d = deflectionFromSlider();
    $('deflection').value = String(Number(d.toPrecision(3)));
    remesh(d);
  });
  $('deflection').addEventListener('change', () => {
    // the API judges the value (its 422 is shown under the field); an empty field keeps the mesh
    if ($('deflection').value.trim() !== '') remesh(Number($('deflection').value));
  });
  $('editor').addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) {
      e.preventDefault();
      showEditor();
    }
  });
  for (const id of ['show-net', 'show-iso', 'show-boundaries']) {
    $(id).addEventListener('change', (e) => view.setVisible(id.slice(5), e.target.checked));
  }
  $('show-deviation').addEventListener('change', (e) => view.setColourByDeviation(e.target.checked));
  for (const b of document.querySelectorAll('.downloads button')) {
    b.addEventListener('click', () => download(b.dataset.format));
  }

  try {
    state.examples = await getJSON('v1/examples');
  } catch (err) {
    showErrors(errorItems(err));
    setStatus('the service does not answer', 'bad');
    return;
  }
  const select = $('example');
  select.replaceChildren();
  const blank = document.createElement('option');
  blank.value = '';
  blank.textContent = '— choose —';
  select.appendChild(blank);
  for (const e of state.examples) {
    const opt = document.createElement('option');
    opt.value = e.name;
    opt.textContent = `${e.name} (${e.kind})`;
    opt.title = e.description;
    select.appendChild(opt);
  }
  const wanted = decodeURIComponent(window.location.hash.slice(1));
  const first = state.examples.some((e) => e.name === wanted) ? wanted : state.examples[0].name;
  select.value = first;
  await showExample(first);
}

main();
