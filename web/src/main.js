// The viewer page: pick / paste / upload a surface or a model, show it from the public /v1 API, report
// errors by field, pick a model's faces and a surface's points, colour by deviation against the tolerance,
// curvature or zebra stripes, and compare with another system's file.

import { ApiError, getJSON, postArrow, postBytes, postFile, postForm, postJSON, rowOf } from './api.js';
import { cssDiverging, curvaturePosition, curvatureScale, divergingAt, scaleOf } from './colormap.js';
import { formatJSON, parseWithSpans, spanOf } from './jsonpos.js';
import {
  SURFACE_RGB,
  WITHIN_RGB,
  bodyName,
  bodyRGB,
  deviationGradient,
  deviationRGB,
  faceRGB,
  facesOf,
  hexOf,
  indexReport,
  modelIn,
} from './model.js';
import { View } from './scene.js';

const $ = (id) => document.getElementById(id);
const ISO_GRID = 65; // evaluation grid of the isoparametric lines ...
const ISO_STEP = 8; // ... of which every 8th row and column is drawn (9 lines each way)
const BOUNDARY_GRID = 17;
const MAX_BOUNDARY_PATCHES = 256;
const MODEL_SAMPLES = 9; // cross-check samples per direction of each model face
const MAX_FACE_ROWS = 60; // faces listed in the model's check table (worst first)
const CURVATURE_GRID = 65; // evaluation grid of the curvature maps
const NULL_RGB = [0.35, 0.35, 0.38]; // a curvature map's degenerate points (no value)

const state = {
  surface: null, // the surface object last shown
  kind: 'surface', // what is shown: 'surface' or 'model' (the root of the API's field paths)
  model: null, // the model last loaded (kept while one of its faces is shown alone)
  sources: null, // the imported faces' source types, in the model's face order
  report: null, // the model's cross-check indexed (indexReport), or null
  reportError: null, // why the model's cross-check is missing
  meshInfo: null, // {triangles, meshes, faceMeshes} of the model's GLB
  prefix: '', // '' when the editor holds the surface (or model), 'surface' / 'model' when wrapped
  size: null, // bounding-box diagonal (cross-check report)
  generation: 0,
  deflection: null, // the linear deflection of the mesh shown (what STL / GLB downloads use)
  importedPatches: null,
  map: 'deviation', // what colours the surface: deviation, gaussian, mean, zebra, compare, plain
  check: null, // the cross-check's samples {points, deviation, u, v} and its tolerance
  grid: null, // the iso-line evaluation grid {meta: {us, vs, ...}, columns: {points, params?}} (postArrow)
  curvature: null, // {key, promise} of the curvature grid of the surface shown
  compare: null, // the last v1/compare answer for what is shown
  picks: 0,
};

let view = null;

/**
 * v1/evaluate through the binary path (an Arrow IPC stream): {meta, columns, widths, rows}, each array of the
 * answer a flat Float64Array (`columns.points`: x, y, z of each point in turn; `columns.curvature.gaussian`, ...).
 */
const evaluate = (body) => postArrow('v1/evaluate', body);

/** A number of a column (NaN where the answer has null) as a figure: null for NaN. */
const valueOf = (x) => (typeof x === 'number' && Number.isNaN(x) ? null : x);

/** More digits, for figures a reader may copy (parameters, coordinates, curvatures). */
function fmtLong(x) {
  if (typeof x !== 'number') return x === null || x === undefined ? '—' : String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e-3 && a < 1e6 ? String(Number(x.toPrecision(10))) : x.toExponential(9);
}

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
  const root = state.kind;
  if (field === root) return '';
  if (field.startsWith(`${root}.`)) return field.slice(root.length + 1);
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
  $('legend-mid').textContent = '';
  $('legend-note').textContent = 'no cross-check for this input';
  view.setSamples(null);
}

/**
 * The legend of deviations against a tolerance: within it, one calm colour and its figure; over it, amber to red
 * by decades over (1 to 3+). Rounding noise (1e-17..1e-15 against a 1e-10 tolerance) is thus one colour, not a scale.
 */
function showToleranceLegend(deviation, tolerance, title, what) {
  const scale = scaleOf(deviation);
  const over = deviation.filter((d) => d > tolerance).length;
  $('legend-title').textContent = title;
  $('legend-bar').style.background = over ? deviationGradient() : hexOf(WITHIN_RGB);
  $('legend-min').textContent = fmt(scale.allZero ? 0 : scale.min);
  $('legend-mid').textContent = `tol ${fmt(tolerance)}`;
  $('legend-max').textContent = fmt(scale.max);
  $('legend').dataset.over = String(over);
  $('legend').dataset.tolerance = String(tolerance);
  $('legend').dataset.map = state.map;
  $('legend-note').textContent = over
    ? `${over} of ${deviation.length} ${what} over the tolerance ${fmt(tolerance)}: amber to red, 1 to 3+ decades over; the others in the calm colour (max ${fmt(scale.max)})`
    : `all ${deviation.length} ${what} within the tolerance ${fmt(tolerance)}: one calm colour (max ${fmt(scale.max)})`;
}

function toleranceColours(deviation, tolerance) {
  return Array.from(deviation, (d) => deviationRGB(d, tolerance));
}

/** Numbers as a Float64Array (a column as it is; a JSON list copied, null as NaN). */
const floats = (a) => (ArrayBuffer.isView(a) ? a : Float64Array.from(a, (x) => (typeof x === 'number' ? x : NaN)));

/**
 * A surface's cross-check through the binary path: {report, map}. `report` is the answer without its map's
 * arrays; `map` the deviation map as flat columns {points (x, y, z in turn), deviation, u, v} (Float64Array),
 * or null. A JSON answer (a service without the binary path) is read into the same shape.
 */
async function crosscheckSurface(surface) {
  const out = await postArrow('v1/crosscheck', { surface, deviation_map: true, operations: false });
  const report = out.meta;
  const raw = out.columns.deviation_map || report.deviation_map;
  const map = raw && raw.points
    ? {
        points: ArrayBuffer.isView(raw.points) ? raw.points : Float64Array.from(raw.points.flat()),
        deviation: floats(raw.deviation),
        u: raw.u ? floats(raw.u) : null,
        v: raw.v ? floats(raw.v) : null,
      }
    : null;
  return { report, map };
}

// ---------------------------------------------------------------- maps: deviation, curvature, zebra, comparison

function selectMap(name) {
  state.map = name;
  const radio = document.querySelector(`input[name="map"][value="${name}"]`);
  if (radio) radio.checked = true;
}

function setMapState(name, note = '') {
  const body = document.body;
  body.dataset.map = state.map;
  body.dataset.mapState = name;
  body.dataset.mapGeneration = String(Number(body.dataset.mapGeneration || 0) + 1);
  $('legend').dataset.map = state.map;
  if (note) $('legend-note').textContent = note;
}

/** The curvature grid of the surface shown (v1/evaluate with "curvature": true), fetched once per surface. */
function curvatureOf(surface) {
  if (!state.curvature || state.curvature.surface !== surface) {
    const promise = evaluate({
      surface,
      grid: { nu: CURVATURE_GRID, nv: CURVATURE_GRID },
      curvature: true,
    });
    state.curvature = { surface, promise };
  }
  return state.curvature.promise;
}

function legendPlain(title, note, background = '#ddd') {
  $('legend-title').textContent = title;
  $('legend-bar').style.background = background;
  $('legend-min').textContent = '–';
  $('legend-mid').textContent = '';
  $('legend-max').textContent = '–';
  $('legend').dataset.over = '';
  $('legend-note').textContent = note;
}

/** Colour what is shown by the chosen map (and say so in the legend). */
async function paint() {
  const mode = state.map;
  const model = state.kind === 'model';
  view.setZebra(mode === 'zebra');
  if (mode === 'zebra') {
    view.setSamples(null);
    legendPlain(
      'Zebra stripes',
      'the environment\'s black and white bands reflected by the normal: a kink in the bands is a break in tangency, a jump in their width a break in curvature',
      'repeating-linear-gradient(to right, #111 0 12px, #f4f4f4 12px 24px)',
    );
    setMapState('ready');
    return;
  }
  if (mode === 'compare') {
    const cmp = state.compare;
    if (!cmp || !cmp.deviation_map) {
      view.setSamples(null);
      setMapState('error', 'no comparison: upload a file under "Compare with a file"');
      return;
    }
    const map = cmp.deviation_map;
    view.setSamples(map.points, toleranceColours(map.deviation, cmp.tolerance));
    showToleranceLegend(map.deviation, cmp.tolerance, 'Deviation from the compared file', 'points of the map');
    setMapState('ready');
    return;
  }
  if (model) {
    // a model: faces by colour or by deviation against their tolerance (the model panel's choice)
    view.setSamples(null);
    colourModel();
    if (state.reportRaw) showModelReport(state.reportRaw);
    if (mode === 'gaussian' || mode === 'mean') {
      setMapState('error', 'curvature maps are drawn for one surface: pick a face and "show this face\'s surface alone"');
    } else setMapState('ready');
    return;
  }
  if (mode === 'plain' || (mode === 'deviation' && !state.check)) {
    view.setSamples(null);
    if (mode === 'plain') legendPlain('Plain shading', 'no colour map');
    setMapState(state.check || mode === 'plain' ? 'ready' : 'error');
    return;
  }
  if (mode === 'deviation') {
    const { points, deviation, tolerance } = state.check;
    view.setSamples(points, toleranceColours(deviation, tolerance));
    showToleranceLegend(deviation, tolerance, 'Deviation |native − OCCT|', 'cross-check samples');
    setMapState('ready');
    return;
  }
  // Gaussian or mean curvature on a diverging scale about zero
  const surface = state.surface;
  let out;
  try {
    out = await curvatureOf(surface);
  } catch (err) {
    if (surface !== state.surface || mode !== state.map) return;
    view.setSamples(null);
    legendPlain(mode === 'gaussian' ? 'Gaussian curvature K' : 'Mean curvature H', '');
    setMapState('error', `no curvature map: ${failureText('v1/evaluate', err)}`);
    return;
  }
  if (surface !== state.surface || mode !== state.map) return;
  const values = out.columns.curvature && out.columns.curvature[mode];
  if (!(values instanceof Float64Array) || !out.columns.points) {
    view.setSamples(null);
    setMapState('error', 'no curvature map: v1/evaluate answered without curvature');
    return;
  }
  const scale = curvatureScale(values, state.size, mode === 'gaussian' ? 2 : 1);
  const colours = Array.from(values, (k) => (Number.isFinite(k) ? divergingAt(curvaturePosition(scale, k)) : NULL_RGB));
  view.setSamples(out.columns.points, colours);
  const name = mode === 'gaussian' ? 'Gaussian curvature K' : 'Mean curvature H';
  $('legend-title').textContent = name;
  $('legend-bar').style.background = cssDiverging();
  $('legend-min').textContent = scale.flat ? '0' : fmt(-scale.lim);
  $('legend-mid').textContent = '0';
  $('legend-max').textContent = scale.flat ? '0' : fmt(scale.lim);
  $('legend').dataset.over = '';
  $('legend').dataset.min = String(scale.min);
  $('legend').dataset.max = String(scale.max);
  const nulls = values.length - scale.count;
  const unit = mode === 'gaussian' ? '1/length²' : '1/length';
  const range = `min ${fmt(scale.min)}, max ${fmt(scale.max)}`;
  $('legend-note').textContent = scale.flat
    ? `${name} is zero to rounding on all ${scale.count} samples (${range} ${unit}): one neutral colour`
    : `${name} (${unit}) at ${values.length} samples, blue < 0 < red, saturated at ±${fmt(scale.lim)} (98th percentile of |${mode === 'gaussian' ? 'K' : 'H'}|); ${range}` +
      `${nulls ? `; ${nulls} degenerate point(s) in dark grey` : ''}`;
  setMapState('ready');
}

// ---------------------------------------------------------------- comparison with another system's file

function clearCompare() {
  figureRows($('compare-figures'), []);
  $('compare-note').textContent = '';
  $('compare-note').className = 'hint';
}

/** POST v1/compare: the surface or model shown against an uploaded file; its figures and its deviation map. */
async function compareFile(file) {
  const what = state.kind === 'model' ? { model: state.model } : { surface: state.surface };
  if (!(state.kind === 'model' ? state.model : state.surface)) return;
  clearCompare();
  setState('loading');
  setStatus(`comparing with ${file.name}…`);
  const request = { ...what };
  const tol = $('compare-tolerance').value.trim();
  if (tol !== '') request.tolerance = Number(tol);
  const form = new FormData();
  form.append('request', new Blob([JSON.stringify(request)], { type: 'application/json' }), 'request.json');
  form.append('file', file, file.name);
  try {
    const out = await postForm('v1/compare', form);
    state.compare = out;
    const a = out.artifact_to_definition || {};
    const d = out.definition_to_artifact || {};
    const rows = [
      ['file', file.name],
      ['passed', out.passed ? 'yes' : 'NO', out.passed ? 'ok' : 'bad'],
      ['tolerance', fmt(out.tolerance)],
      ['file → definition max', fmt(a.max), a.max <= out.tolerance ? 'ok' : 'bad'],
      ['file → definition rms', fmt(a.rms)],
      ['file → definition points', String(a.count)],
      ['definition → file max', fmt(d.max), d.max <= out.tolerance ? 'ok' : 'bad'],
      ['definition → file rms', fmt(d.rms)],
      ['definition → file points', String(d.count)],
    ];
    const faces = out.faces || [];
    if (faces.length > 1) {
      const over = faces.filter((f) => f.max > out.tolerance);
      rows.push(['faces compared', String(faces.length)], ['faces over tolerance', String(over.length), over.length ? 'bad' : 'ok']);
      const worst = [...faces].sort((x, y) => y.max - x.max)[0];
      rows.push(['worst face', `${worst.field.replace(/^model\./, '')} ${fmt(worst.max)}`]);
    }
    figureRows($('compare-figures'), rows);
    $('compare-note').textContent = 'file → definition: each point of the file projected onto the definition; definition → file: the definition sampled, each sample\'s distance to the file';
    $('map-compare').disabled = false;
    selectMap('compare');
    await paint();
    setStatus(`${file.name}: ${out.passed ? 'within' : 'NOT within'} the tolerance ${fmt(out.tolerance)}`, out.passed ? 'ok' : 'bad');
    setState('ready');
  } catch (err) {
    state.compare = null;
    $('compare-note').textContent = failureText('v1/compare', err);
    $('compare-note').className = 'bad';
    $('map-compare').disabled = true;
    if (state.map === 'compare') {
      selectMap('deviation');
      await paint();
    }
    setStatus('comparison failed', 'bad');
    setState('ready');
  }
  document.body.dataset.compare = String(Number(document.body.dataset.compare || 0) + 1);
}

// ---------------------------------------------------------------- point picking on a surface

/** The (u, v) of the evaluation grid's point nearest p (the fallback when no projection answers). */
function nearestGridParams(p) {
  const g = state.grid;
  const xyz = g && g.columns.points;
  if (!xyz) return null;
  let best = -1;
  let bestD = Infinity;
  for (let k = 0; k < g.rows; k += 1) {
    const d = (xyz[3 * k] - p[0]) ** 2 + (xyz[3 * k + 1] - p[1]) ** 2 + (xyz[3 * k + 2] - p[2]) ** 2;
    if (d < bestD) {
      bestD = d;
      best = k;
    }
  }
  if (best < 0) return null;
  if (g.columns.params) return rowOf(g.columns.params, g.widths.params || 2, best);
  // a grid's answer names its parameters once per direction (us, vs; u index outer)
  const { us, vs } = g.meta;
  if (!Array.isArray(us) || !Array.isArray(vs) || us.length * vs.length !== g.rows) return null;
  return [us[Math.floor(best / vs.length)], vs[best % vs.length]];
}

/** The cross-check sample nearest p: {deviation, u, v, point}. */
function nearestSample(p) {
  const c = state.check;
  if (!c || !c.points) return null;
  const xyz = c.points;
  let best = -1;
  let bestD = Infinity;
  for (let k = 0; 3 * k < xyz.length; k += 1) {
    const d = (xyz[3 * k] - p[0]) ** 2 + (xyz[3 * k + 1] - p[1]) ** 2 + (xyz[3 * k + 2] - p[2]) ** 2;
    if (d < bestD) {
      bestD = d;
      best = k;
    }
  }
  if (best < 0) return null;
  return { deviation: c.deviation[best], u: c.u ? c.u[best] : null, v: c.v ? c.v[best] : null };
}

/** A point of the surface under the cursor: (u, v), xyz, the deviation and the curvatures. */
async function pickPoint(hit) {
  const token = ++state.picks;
  const panel = $('pick');
  panel.hidden = false;
  panel.dataset.field = '';
  $('pick-title').textContent = 'Picked point';
  $('pick-open').hidden = true;
  const done = () => {
    document.body.dataset.pick = String(token);
  };
  if (!hit) {
    view.setMarker(null);
    $('pick-empty').hidden = false;
    $('pick-empty').textContent = 'click the surface in the view';
    figureRows($('pick-figures'), []);
    $('pick-note').textContent = '';
    done();
    return;
  }
  $('pick-empty').hidden = true;
  view.setMarker(hit.point);
  const surface = state.surface;
  const notes = [];
  let uv = hit.uv;
  let source = "the mesh's own (u, v)";
  let distance = null;
  if (!uv) {
    try {
      const out = await postJSON('v1/operations/project', { surface, points: [hit.point] });
      uv = out.params[0];
      distance = out.distances ? out.distances[0] : null;
      source = 'projected (v1/operations/project)';
    } catch (err) {
      uv = nearestGridParams(hit.point);
      source = `nearest of the ${ISO_GRID}×${ISO_GRID} grid`;
      notes.push(`no projection: ${failureText('v1/operations/project', err)}`);
    }
  }
  let ev = null;
  if (uv) {
    try {
      ev = await evaluate({ surface, params: [uv], curvature: true });
    } catch (err) {
      notes.push(`no curvature: ${failureText('v1/evaluate', err)}`);
      try {
        ev = await evaluate({ surface, params: [uv] });
      } catch (err2) {
        notes.push(failureText('v1/evaluate', err2));
      }
    }
  }
  if (token !== state.picks || surface !== state.surface) return;
  const rows = [];
  if (uv) rows.push(['u', fmtLong(uv[0])], ['v', fmtLong(uv[1])], ['(u, v) from', source]);
  const xyz = ev ? rowOf(ev.columns.points, 3, 0) : null;
  if (xyz) rows.push(['x', fmtLong(xyz[0])], ['y', fmtLong(xyz[1])], ['z', fmtLong(xyz[2])]);
  if (distance !== null) rows.push(['mesh to surface', fmt(distance)]);
  const sample = nearestSample(xyz || hit.point);
  if (sample) {
    const tol = state.check.tolerance;
    const within = sample.deviation <= tol;
    rows.push(['deviation', fmt(sample.deviation), within ? 'ok' : 'bad'], ['tolerance', fmt(tol)]);
    if (sample.u !== null) rows.push(['deviation at sample', `(${fmt(sample.u)}, ${fmt(sample.v)})`]);
  } else notes.push('no deviation: the cross-check did not answer');
  const c = ev && ev.columns.curvature;
  if (c) {
    const first = (column) => (column ? valueOf(column[0]) : null);
    rows.push(
      ['Gaussian K', fmtLong(first(c.gaussian))],
      ['mean H', fmtLong(first(c.mean))],
      ['k1', fmtLong(first(c.k1))],
      ['k2', fmtLong(first(c.k2))],
      ['curvature status', String(c.status ? c.status[0] : '—')],
    );
    const dir1 = rowOf(c.dir1, 3, 0);
    const dir2 = rowOf(c.dir2, 3, 0);
    if (dir1) rows.push(['dir1', dir1.map(fmt).join(', ')]);
    if (dir2) rows.push(['dir2', dir2.map(fmt).join(', ')]);
    if (c.reason && c.reason[0]) notes.push(c.reason[0]);
  }
  figureRows($('pick-figures'), rows);
  $('pick-note').textContent = notes.join(' · ');
  done();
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
  return meshFigures(headers, triangles, deflection);
}

/** The mesh's figures (triangles, bound or requested deflection) from the export's headers. */
function meshFigures(headers, triangles, deflection) {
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
  if (state.kind === 'model' ? !state.model : !state.surface) return;
  clearErrors();
  setState('loading');
  setStatus('meshing…');
  try {
    if (state.kind === 'model') {
      await fetchModelMesh(state.model, deflection);
      colourModel();
      showPick(null);
    } else await fetchMesh(state.surface, deflection);
    await paint();
    view.setMarker(null);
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

/** Every step-th row and column of a grid's points (flat x, y, z, u index outer) as polylines of [x, y, z]. */
function gridLines(xyz, nu, nv, step) {
  const at = (i, j) => Array.from(xyz.subarray(3 * (i * nv + j), 3 * (i * nv + j) + 3));
  const lines = [];
  for (let i = 0; i < nu; i += step) {
    const line = [];
    for (let j = 0; j < nv; j += 1) line.push(at(i, j));
    lines.push(line);
  }
  for (let j = 0; j < nv; j += step) {
    const line = [];
    for (let i = 0; i < nu; i += 1) line.push(at(i, j));
    lines.push(line);
  }
  return lines;
}

async function patchBoundaries(patches) {
  const lines = [];
  const todo = patches.slice(0, MAX_BOUNDARY_PATCHES);
  for (let k = 0; k < todo.length; k += 8) {
    const batch = todo.slice(k, k + 8).map((patch) =>
      evaluate({ surface: patch, grid: { nu: BOUNDARY_GRID, nv: BOUNDARY_GRID } }),
    );
    for (const out of await Promise.all(batch)) {
      lines.push(...gridLines(out.columns.points, BOUNDARY_GRID, BOUNDARY_GRID, BOUNDARY_GRID - 1));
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
  state.kind = 'surface';
  $('model').hidden = true;
  $('pick').hidden = true;
  const [conv, check, iso] = await Promise.allSettled([
    postJSON('v1/convert', { surface }),
    crosscheckSurface(surface),
    evaluate({ surface, grid: { nu: ISO_GRID, nv: ISO_GRID } }),
  ]);
  const failures = [conv, check, iso].filter((r) => r.status === 'rejected').map((r) => r.reason);
  state.check = null;
  state.curvature = null;
  state.compare = null;
  $('map-compare').disabled = true;
  if (state.map === 'compare') selectMap('deviation');
  clearCompare();
  view.setMarker(null);
  if (check.status === 'fulfilled') {
    const { report, map } = check.value;
    state.size = report.size;
    showReport(report);
    state.check = map ? { ...map, tolerance: report.tolerance } : null;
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
  state.grid = iso.status === 'fulfilled' ? iso.value : null;
  if (iso.status === 'fulfilled') {
    const g = iso.value.meta.grid || { nu: ISO_GRID, nv: ISO_GRID };
    view.setPolylines('iso', gridLines(iso.value.columns.points, g.nu, g.nv, ISO_STEP));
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
  if (mesh !== null) await paint();
  view.render();
  if (fit && mesh !== null) view.fit();
  state.generation += 1;
  document.body.dataset.generation = String(state.generation);
  setState(failures.length ? 'error' : 'ready');
}

// ---------------------------------------------------------------- load a model

function forgetModel() {
  state.model = null;
  state.sources = null;
  state.importNotes = [];
  $('face-row').hidden = true;
  $('model').hidden = true;
  $('pick').hidden = true;
}

/** The model's GLB (one mesh per face when the service gives them); when the file does not tell several
 * bodies apart, one GLB per body (each exported alone at the whole model's deflection). */
async function fetchModelMesh(model, deflection) {
  const names = model.bodies.map((_, b) => bodyName(model, b));
  const request = (m, d) => {
    const body = { model: m, crosscheck: false };
    if (d !== null) body.mesh = { linear_deflection: d, relative: false };
    return postFile('v1/export/glb', body);
  };
  const { blob, headers } = await request(model, deflection);
  const whole = await blob.arrayBuffer();
  let info = await view.setModelMesh([{ data: whole, body: null }], names);
  state.bodiesApart = true;
  if (model.bodies.length > 1 && info.bodyMeshes < info.meshes) {
    const used = Number(headers.get('X-Surfbridge-Linear-Deflection')) || deflection;
    try {
      const files = [];
      for (let b = 0; b < model.bodies.length; b += 4) {
        const batch = model.bodies.slice(b, b + 4).map((body, k) =>
          request({ ...model, bodies: [body] }, used).then(async (r) => ({ data: await r.blob.arrayBuffer(), body: b + k })),
        );
        files.push(...(await Promise.all(batch)));
      }
      info = await view.setModelMesh(files, names);
    } catch {
      info = await view.setModelMesh([{ data: whole, body: null }], names);
      state.bodiesApart = false;
    }
  }
  state.meshInfo = info;
  state.size = view.meshDiagonal();
  state.modelHeaders = headers;
  $('view').dataset.meshes = String(info.meshes);
  $('view').dataset.faceMeshes = String(info.faceMeshes);
  $('view').dataset.bodyMeshes = String(info.bodyMeshes);
  const figures = meshFigures(headers, info.triangles, deflection);
  $('triangles').textContent = String(info.triangles);
  return figures;
}

function colourBy() {
  return $('colour-deviation').checked ? 'deviation' : 'body';
}

/** The worst face of body b against its tolerance, as {deviation, tolerance}, from the cross-check. */
function worstOfBody(b) {
  let worst = null;
  for (const [, entry] of state.report ? state.report.faces : []) {
    if (entry.body !== b) continue;
    const r = entry.max_point_deviation / entry.tolerance;
    if (!worst || r > worst.r) worst = { r, deviation: entry.max_point_deviation, tolerance: entry.tolerance };
  }
  return worst;
}

/** Colour the model's meshes: by body / face colours, or by each face's deviation against its tolerance. */
function colourModel() {
  const model = state.model;
  if (!model || state.kind !== 'model') return;
  const byDeviation = colourBy() === 'deviation';
  view.colourModel((ud) => {
    if (byDeviation) {
      if (!state.report) return SURFACE_RGB;
      const entry = ud.face !== null ? state.report.faces.get(ud.field) : null;
      const worst = entry ? { deviation: entry.max_point_deviation, tolerance: entry.tolerance } : worstOfBody(ud.body);
      return worst ? deviationRGB(worst.deviation, worst.tolerance) : SURFACE_RGB;
    }
    if (ud.face !== null) return faceRGB(model, ud.body, ud.face, ud.gltfRGB);
    if (ud.body !== null) return bodyRGB(model, ud.body, ud.gltfRGB);
    return SURFACE_RGB;
  });
}

function figureRows(dl, rows) {
  dl.replaceChildren();
  for (const [k, v, cls] of rows) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dd.dataset.figure = k;
    if (cls) dd.className = cls;
    dl.append(dt, dd);
  }
}

/** The model section: its figures (export headers, cross-check), its bodies with their colours. */
function showModelPanel() {
  const model = state.model;
  const faces = facesOf(model);
  const h = state.modelHeaders;
  $('model-name').textContent = model.name ? `"${model.name}"` : '';
  const rows = [
    ['bodies', String(model.bodies.length)],
    ['faces', String(faces.length)],
    ['face meshes', state.meshInfo ? String(state.meshInfo.faceMeshes) : '–'],
  ];
  if (h) {
    const valid = h.get('X-Surfbridge-Valid');
    if (h.get('X-Surfbridge-Solids') !== null) rows.push(['solids', h.get('X-Surfbridge-Solids')]);
    if (h.get('X-Surfbridge-Free-Edges') !== null) rows.push(['free edges', h.get('X-Surfbridge-Free-Edges')]);
    if (valid !== null) rows.push(['valid (BRepCheck)', valid === 'true' ? 'yes' : 'NO', valid === 'true' ? 'ok' : 'bad']);
    if (h.get('X-Surfbridge-Area') !== null) rows.push(['area (OCCT)', fmt(Number(h.get('X-Surfbridge-Area')))]);
    if (h.get('X-Surfbridge-Volume') !== null) rows.push(['volume (OCCT)', fmt(Number(h.get('X-Surfbridge-Volume')))]);
  }
  figureRows($('model-figures'), rows);
  const list = $('bodies');
  list.replaceChildren();
  model.bodies.forEach((body, b) => {
    const gltf = view.groups.mesh.children.find((m) => m.userData.body === b && m.userData.face === null);
    const rgb = bodyRGB(model, b, gltf ? gltf.userData.gltfRGB : null);
    const li = document.createElement('li');
    li.dataset.body = String(b);
    li.dataset.colour = hexOf(rgb);
    const entry = state.report ? state.report.bodies.get(b) : null;
    const extra = entry && typeof entry.volume === 'number' ? `, volume ${fmt(entry.volume)}` : '';
    li.innerHTML =
      `<label><input type="checkbox" checked data-body="${b}"><span class="swatch" style="background:${hexOf(rgb)}"></span>` +
      `<span class="name">${escapeHTML(bodyName(model, b))}</span></label>` +
      `<span class="what">${escapeHTML(body.kind || '')}, ${(body.faces || []).length} face${(body.faces || []).length === 1 ? '' : 's'}${escapeHTML(extra)}</span>`;
    li.querySelector('input').addEventListener('change', (e) => view.setBodyVisible(b, e.target.checked));
    list.appendChild(li);
  });
  const notes = [...(state.importNotes || [])];
  if (state.meshInfo && state.meshInfo.faceMeshes === 0) {
    notes.unshift(
      state.bodiesApart
        ? "the service's GLB holds no mesh per face: faces are not separable (picking shows the body)"
        : "the service's GLB holds one mesh for the model: bodies and faces are not separable",
    );
  }
  if (state.reportError) notes.push(`no per-face area or deviation: ${state.reportError}`);
  $('model-note').textContent = notes.join(' · ');
  $('model').hidden = false;
}

/** The model's cross-check in the report and the legend: each face's deviation against its tolerance. */
function showModelReport(report) {
  const faces = report.faces || [];
  const over = faces.filter((f) => !(f.max_point_deviation <= f.tolerance));
  const rows = [
    ['passed', report.passed ? 'yes' : 'NO', report.passed ? 'ok' : 'bad'],
    ['max point deviation', fmt(report.max_point_deviation)],
    ['faces checked', String(faces.length)],
    ['faces over tolerance', String(over.length), over.length ? 'bad' : 'ok'],
    ['samples', String(faces.reduce((n, f) => n + (f.samples || 0), 0))],
  ];
  for (const [key, label] of [['area', 'area'], ['volume', 'volume']]) {
    const pair = report[key] || {};
    if (typeof pair.native === 'number') rows.push([label, fmt(pair.native)]);
    if (typeof pair.occt === 'number') rows.push([`${label} (OCCT)`, fmt(pair.occt)]);
  }
  figureRows($('report-figures'), rows);
  $('method').textContent = `each face: native evaluator vs OCCT at ${MODEL_SAMPLES}×${MODEL_SAMPLES} samples inside its loops`;
  const body = $('checks').querySelector('tbody');
  body.replaceChildren();
  const ranked = [...faces].sort((a, b) => b.max_point_deviation / b.tolerance - a.max_point_deviation / a.tolerance);
  for (const c of ranked.slice(0, MAX_FACE_ROWS)) {
    const tr = document.createElement('tr');
    tr.dataset.field = c.field;
    tr.innerHTML = `<td>${escapeHTML(c.field.replace(/^model\./, ''))}</td><td>${fmt(c.max_point_deviation)}</td>` +
      `<td>${fmt(c.tolerance)}</td><td class="${c.passed ? 'ok' : 'bad'}">${c.passed ? '✓' : '✗'}</td>`;
    tr.title = [c.name, c.kind].filter(Boolean).join(', ');
    body.appendChild(tr);
  }
  $('legend-title').textContent = 'Deviation |native − OCCT| per face';
  $('legend-mid').textContent = '';
  $('legend-bar').style.background = deviationGradient();
  const devs = faces.map((f) => f.max_point_deviation);
  $('legend-min').textContent = devs.length ? fmt(Math.min(...devs)) : '–';
  $('legend-max').textContent = devs.length ? fmt(Math.max(...devs)) : '–';
  const tols = faces.map((f) => f.tolerance);
  const tolText = tols.length ? `tolerance ${fmt(Math.min(...tols))}${Math.max(...tols) > Math.min(...tols) ? `..${fmt(Math.max(...tols))}` : ''}` : '';
  $('legend-note').textContent = over.length
    ? `${over.length} of ${faces.length} faces over their tolerance (${tolText}): amber to red, 1 to 3+ decades over; the others in the calm colour`
    : `all ${faces.length} faces within their tolerance (${tolText}): one calm colour; max ${fmt(report.max_point_deviation)}`;
  $('legend').dataset.over = String(over.length);
}

/** The picked face (or body, when the mesh does not separate faces), with its cross-check figures. */
function showPick(ud) {
  const panel = $('pick');
  panel.hidden = false;
  $('pick-title').textContent = 'Picked face';
  $('pick-empty').textContent = 'click a face in the view';
  panel.dataset.field = ud && ud.face !== null ? ud.field : '';
  $('pick-open').hidden = !(ud && ud.face !== null);
  $('pick-empty').hidden = Boolean(ud);
  const notes = [];
  if (!ud) {
    figureRows($('pick-figures'), []);
    $('pick-note').textContent = '';
    return;
  }
  const model = state.model;
  const rows = [['field', ud.field]];
  if (ud.body !== null) rows.push(['body', bodyName(model, ud.body)]);
  if (ud.face !== null) {
    const face = model.bodies[ud.body].faces[ud.face];
    const entry = state.report ? state.report.faces.get(ud.field) : null;
    const flat = facesOf(model).find((x) => x.field === ud.field);
    const source = state.sources && flat ? state.sources[flat.flat] : null;
    rows.push(['name', face.name || (entry && entry.name) || '—']);
    rows.push(['kind', (entry && entry.kind) || face.surface.kind]);
    if (source) rows.push(['imported from', `${source.source_type}${source.converted ? ' (converted)' : ''}`]);
    rows.push(['holes', String((face.holes || []).length)]);
    if (entry) {
      const within = entry.max_point_deviation <= entry.tolerance;
      rows.push(['area', fmt(entry.area)]);
      if (typeof entry.area_occt === 'number') rows.push(['area (OCCT)', fmt(entry.area_occt)]);
      rows.push(['deviation', fmt(entry.max_point_deviation), within ? 'ok' : 'bad']);
      rows.push(['tolerance', fmt(entry.tolerance)]);
      rows.push(['within tolerance', within ? 'yes' : 'NO', within ? 'ok' : 'bad']);
      if (entry.samples !== undefined) rows.push(['samples', String(entry.samples)]);
    } else if (state.reportError) notes.push(`area and deviation unavailable: ${state.reportError}`);
    else notes.push('area and deviation unavailable: the cross-check has no entry for this face');
  } else {
    notes.push(
      'faces are not separable in this mesh (the GLB holds no mesh per face): the body is shown, not the face',
    );
    const entry = ud.body !== null && state.report ? state.report.bodies.get(ud.body) : null;
    if (ud.body !== null) rows.push(['faces', String(model.bodies[ud.body].faces.length)]);
    if (entry) {
      if (typeof entry.area === 'number') rows.push(['area', fmt(entry.area)]);
      if (typeof entry.volume === 'number') rows.push(['volume', fmt(entry.volume)]);
      const worst = worstOfBody(ud.body);
      if (worst) rows.push(['worst face deviation', fmt(worst.deviation), worst.r <= 1 ? 'ok' : 'bad']);
    } else if (state.reportError) notes.push(`area and deviation unavailable: ${state.reportError}`);
  }
  figureRows($('pick-figures'), rows);
  $('pick-note').textContent = notes.join(' · ');
}

/** Why an API call failed, in one line. */
function failureText(path, err) {
  const items = errorItems(err);
  const first = items[0];
  const status = err instanceof ApiError ? `HTTP ${err.status}` : 'no answer';
  return `${path} answered ${status}, ${first.code}${first.field ? ` at ${first.field}` : ''}: ${first.message}`;
}

function fillFaceSelector(model) {
  const select = $('face');
  select.replaceChildren();
  const faces = facesOf(model);
  const whole = document.createElement('option');
  whole.value = '';
  whole.textContent = `whole model (${faces.length} face${faces.length === 1 ? '' : 's'})`;
  select.appendChild(whole);
  for (const x of faces) {
    const opt = document.createElement('option');
    opt.value = x.field;
    const source = state.sources ? state.sources[x.flat] : null;
    const what = [x.face.surface && x.face.surface.kind, source && source.source_type].filter(Boolean).join(', ');
    opt.textContent = `${x.field.replace(/^model\./, '')}${x.face.name ? ` "${x.face.name}"` : ''} (${what})`;
    select.appendChild(opt);
  }
  select.value = '';
  $('face-row').hidden = false;
}

/** One face of the model alone, as a surface (its whole untrimmed surface); '' goes back to the model. */
async function showModelFace(field) {
  if (!field) {
    if (state.modelPrefix === 'model') setEditor({ model: state.model }, 'model');
    else setEditor(state.model);
    await showModel(state.model);
    return;
  }
  const x = facesOf(state.model).find((f) => f.field === field);
  if (!x) return;
  setEditor(x.face.surface);
  await show(x.face.surface);
}

async function showModel(model, { fit = true } = {}) {
  clearErrors();
  setState('loading');
  setStatus('meshing the model…');
  state.kind = 'model';
  state.model = model;
  state.modelPrefix = state.prefix;
  state.surface = null;
  state.report = null;
  state.reportRaw = null;
  state.reportError = null;
  state.meshInfo = null;
  state.modelHeaders = null;
  state.compare = null;
  state.check = null;
  clearCompare();
  $('map-compare').disabled = true;
  if (state.map === 'compare') selectMap('deviation');
  for (const g of ['net', 'iso', 'boundaries']) View.clear(view.groups[g]);
  clearReport();
  let failures = [];
  if (!model || !Array.isArray(model.bodies)) {
    failures = [{ field: 'model.bodies', code: 'not_a_model', message: 'a model needs a list of bodies' }];
  } else {
    fillFaceSelector(model);
    const [mesh, check] = await Promise.allSettled([
      fetchModelMesh(model, null),
      postJSON('v1/crosscheck', { model, samples: MODEL_SAMPLES }),
    ]);
    if (check.status === 'fulfilled' && Array.isArray(check.value.faces)) {
      state.report = indexReport(check.value);
      state.reportRaw = check.value;
      showModelReport(check.value);
    } else {
      state.reportError = check.status === 'rejected'
        ? failureText('v1/crosscheck', check.reason)
        : 'v1/crosscheck answered without faces';
      $('legend-bar').style.background = deviationGradient();
      $('legend-note').textContent = `no per-face cross-check: ${state.reportError}`;
    }
    if (mesh.status === 'rejected') failures = errorItems(mesh.reason);
  }
  if (failures.length) {
    View.clear(view.groups.mesh);
    $('triangles').textContent = '–';
    $('bound').textContent = '–';
    $('model').hidden = true;
    $('pick').hidden = true;
    clearReport();
    showErrors(failures);
    setStatus(`${failures[0].code}: ${failures[0].message}`, 'bad');
  } else {
    await paint();
    showModelPanel();
    showPick(null);
    const n = facesOf(model).length;
    const dev = state.report ? `, max deviation ${fmt(maxFaceDeviation())}` : '';
    setStatus(`ready — ${model.bodies.length} bod${model.bodies.length === 1 ? 'y' : 'ies'}, ${n} face${n === 1 ? '' : 's'}${dev}`, 'ok');
    if (fit) view.fit();
  }
  view.render();
  state.generation += 1;
  document.body.dataset.generation = String(state.generation);
  setState(failures.length ? 'error' : 'ready');
}

function maxFaceDeviation() {
  let m = 0;
  for (const [, e] of state.report.faces) m = Math.max(m, e.max_point_deviation);
  return m;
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
  const found = modelIn(parsed);
  if (found) {
    state.prefix = found.prefix;
    state.sources = null;
    state.importNotes = [];
    await showModel(found.model);
    return;
  }
  forgetModel();
  const wrapped = parsed && typeof parsed === 'object' && !Array.isArray(parsed) && 'surface' in parsed;
  state.prefix = wrapped && !('kind' in parsed) ? 'surface' : '';
  await show(state.prefix ? parsed.surface : parsed);
}

async function showExample(name) {
  forgetModel();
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
    $('example').value = '';
    if (out.model && out.model.bodies && out.model.bodies.length) {
      const nFaces = facesOf(out.model).length;
      const failed = (out.failed_faces || []).length;
      $('example-description').textContent =
        `${file.name}: ${out.format.toUpperCase()}, ${out.model.bodies.length} bod${out.model.bodies.length > 1 ? 'ies' : 'y'}, ` +
        `${nFaces} face${nFaces > 1 ? 's' : ''}${failed ? `, ${failed} face(s) not converted` : ''}`;
      state.sources = out.faces.length === nFaces ? out.faces : null;
      state.importNotes = [
        ...(out.failed_faces || []).map((f) => `face ${f.index} of the file not converted: ${f.reason}`),
        ...(out.warnings || []).slice(0, 5),
      ];
      setEditor(out.model);
      await showModel(out.model);
      return;
    }
    forgetModel();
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
  const model = state.kind === 'model';
  if (model ? !state.model : !state.surface) return;
  const body = model ? { model: state.model, crosscheck: false } : { surface: state.surface };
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
    if (state.model) {
      showModelFace(e.target.value);
      return;
    }
    const patch = state.importedPatches[Number(e.target.value)];
    setEditor(patch);
    show(patch);
  });
  view.onPick = (hit) => {
    if (state.kind !== 'model') {
      if (state.surface) pickPoint(hit);
      return;
    }
    view.highlight(hit ? hit.mesh : null);
    showPick(hit ? hit.mesh.userData : null);
  };
  for (const id of ['colour-body', 'colour-deviation']) {
    $(id).addEventListener('change', () => {
      if (state.map === 'compare' || state.map === 'zebra') selectMap('deviation');
      paint();
    });
  }
  for (const radio of document.querySelectorAll('input[name="map"]')) {
    radio.addEventListener('change', (e) => {
      if (!e.target.checked) return;
      state.map = e.target.value;
      paint();
    });
  }
  $('show-wire').addEventListener('change', (e) => view.setWireframe(e.target.checked));
  $('upload-compare').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (file) await compareFile(file);
    e.target.value = '';
  });
  $('pick-open').addEventListener('click', () => {
    const field = $('pick').dataset.field;
    if (!field) return;
    $('face').value = field;
    showModelFace(field);
  });
  $('upload-json').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    $('example').value = '';
    $('example-description').textContent = '';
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
