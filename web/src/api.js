// The public /v1 API of the service, and its problem+json errors (the page uses nothing else); array answers
// come as Arrow IPC streams (Accept: application/vnd.apache.arrow.stream), decoded into flat typed arrays.

import { DataType, tableFromIPC } from 'apache-arrow';

/** The media type of the service's binary answers: an Arrow IPC stream of one record batch. */
export const ARROW = 'application/vnd.apache.arrow.stream';
/** The schema metadata key holding an Arrow answer's non-array fields (a JSON object). */
export const META_KEY = 'surfbridge';

/** An API answer that is not 2xx: the problem+json body (code, detail, field, errors[]). */
export class ApiError extends Error {
  constructor(status, problem) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.status = status;
    this.problem = problem;
  }

  /** Every error as {field, code, message}; `field` is the API's dotted path (e.g. "surface.poles.1"). */
  get items() {
    const p = this.problem;
    if (Array.isArray(p.errors) && p.errors.length) {
      return p.errors.map((e) => ({ field: e.field || null, code: `schema_${e.code}`, message: e.message }));
    }
    return [{ field: p.field || null, code: p.code || 'error', message: p.detail || p.title || this.message }];
  }
}

function url(path) {
  return new URL(path, document.baseURI).toString();
}

async function failure(resp) {
  let problem;
  try {
    problem = await resp.json();
  } catch {
    problem = { title: resp.statusText, detail: `HTTP ${resp.status}`, code: 'http_error' };
  }
  return new ApiError(resp.status, problem);
}

/** GET a JSON document. */
export async function getJSON(path) {
  const resp = await fetch(url(path), { headers: { Accept: 'application/json' } });
  if (!resp.ok) throw await failure(resp);
  return resp.json();
}

/** POST a JSON body, answer JSON. */
export async function postJSON(path, body) {
  const resp = await fetch(url(path), {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Accept: 'application/json' },
    body: JSON.stringify(body),
  });
  if (!resp.ok) throw await failure(resp);
  return resp.json();
}

/** POST a JSON body, answer a file: {blob, filename, headers}. */
export async function postFile(path, body) {
  const resp = await fetch(url(path), {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
  if (!resp.ok) throw await failure(resp);
  const blob = await resp.blob();
  const disposition = resp.headers.get('Content-Disposition') || '';
  const match = /filename="?([^";]+)"?/.exec(disposition);
  return { blob, filename: match ? match[1] : 'surface', headers: resp.headers };
}

/** POST raw file bytes (STEP / IGES import), answer JSON. */
export async function postBytes(path, bytes) {
  const resp = await fetch(url(path), {
    method: 'POST',
    headers: { 'Content-Type': 'application/octet-stream', Accept: 'application/json' },
    body: bytes,
  });
  if (!resp.ok) throw await failure(resp);
  return resp.json();
}

/** POST a multipart form (a file and its JSON request part), answer JSON. */
export async function postForm(path, form) {
  const resp = await fetch(url(path), { method: 'POST', headers: { Accept: 'application/json' }, body: form });
  if (!resp.ok) throw await failure(resp);
  return resp.json();
}

/**
 * An answer's arrays as columns: {meta, columns, widths, rows}. `columns[name]` is a Float64Array of
 * rows × width numbers, row-major (a point's x, y, z side by side; NaN where the answer has null), or an array of
 * strings / nulls for text; a nested object of the answer (e.g. `curvature`) is a nested object of columns.
 * `widths[name]` is the width of each numeric column by its dotted path ("points": 3, "curvature.gaussian": 1).
 * `meta` holds every other field (kind, grid, us, vs, ...).
 */
function emptyColumns(meta) {
  return { meta, columns: {}, widths: {}, rows: 0 };
}

const isPlain = (x) => x !== null && typeof x === 'object' && !Array.isArray(x) && !ArrayBuffer.isView(x);

/** Set obj's value at a dotted path ("curvature.gaussian"), making the objects on the way. */
function setPath(obj, path, value) {
  const parts = path.split('.');
  let o = obj;
  for (const p of parts.slice(0, -1)) o = isPlain(o[p]) ? o[p] : (o[p] = {});
  o[parts[parts.length - 1]] = value;
}

/**
 * The flat numbers of a vector (a numeric or fixed-size-list column of `width` numbers a row), NaN at its null
 * rows and values: the Arrow buffer itself (no copy) for one chunk of float64 without nulls, else a copy.
 */
function flatNumbers(vector, width) {
  const chunks = [];
  let direct = true; // one chunk of float64 without nulls: its values are shown without a copy
  for (const data of vector.data) {
    let d = data;
    let nested = 0;
    while (DataType.isFixedSizeList(d.type)) {
      d = d.children[0];
      nested += 1;
    }
    // a sliced Data's values start at its first row (apache-arrow slices the value buffer, keeps `offset`
    // for the validity bits only): its rows are values[0 .. length × width)
    const values = d.values.subarray(0, data.length * width);
    if (!(values instanceof Float64Array) || nested > 1) direct = false;
    chunks.push({ data, values });
  }
  const nulls = vector.nullCount > 0 || vector.data.some((data) => data.children.some((c) => c.nullCount > 0));
  if (direct && !nulls && chunks.length === 1) return chunks[0].values;
  const out = new Float64Array(vector.length * width);
  let row = 0;
  for (const { data, values } of chunks) {
    out.set(values, row * width); // converts other numeric types (float32, ints) to float64
    if (data.nullCount > 0 || data.children.some((c) => c.nullCount > 0)) {
      const child = data.children[0];
      for (let i = 0; i < data.length; i += 1) {
        if (!data.getValid(i)) out.fill(NaN, (row + i) * width, (row + i + 1) * width);
        else if (child && child.nullCount > 0) {
          for (let j = 0; j < width; j += 1) if (!child.getValid(i * width + j)) out[(row + i) * width + j] = NaN;
        }
      }
    }
    row += data.length;
  }
  return out;
}

function isNumeric(type) {
  return DataType.isFloat(type) || DataType.isInt(type) || DataType.isDecimal(type);
}

/** Width of a numeric or fixed-size-list-of-numbers type; 0 for anything else. */
function widthOf(type) {
  let width = 1;
  let t = type;
  while (DataType.isFixedSizeList(t)) {
    width *= t.listSize;
    t = t.children[0].type;
  }
  return isNumeric(t) && !(DataType.isInt(t) && t.bitWidth === 64) ? width : 0;
}

function addVector(out, path, vector) {
  const type = vector.type;
  if (DataType.isStruct(type)) {
    type.children.forEach((field, k) => addVector(out, `${path}.${field.name}`, vector.getChildAt(k)));
    return;
  }
  const width = widthOf(type);
  if (width) {
    setPath(out.columns, path, flatNumbers(vector, width));
    out.widths[path] = width;
  } else {
    // text, booleans, 64-bit integers: value by value (numbers as numbers, a missing value as null)
    setPath(out.columns, path, Array.from(vector, (x) => (x === undefined ? null : typeof x === 'bigint' ? Number(x) : x)));
  }
}

/** An Arrow IPC stream (bytes) decoded into {meta, columns, widths, rows} (see emptyColumns). */
export function columnsFromArrow(bytes) {
  const table = tableFromIPC(bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes));
  const text = table.schema.metadata.get(META_KEY);
  const out = emptyColumns(text ? JSON.parse(text) : {});
  out.rows = table.numRows;
  table.schema.fields.forEach((field, k) => addVector(out, field.name, table.getChildAt(k)));
  return out;
}

const isNumberRows = (a) =>
  a.every((x) => x === null || typeof x === 'number' || (Array.isArray(x) && x.every((y) => typeof y === 'number')));

function addJSON(out, path, value, rows) {
  if (Array.isArray(value) && rows > 0 && value.length === rows) {
    if (!isNumberRows(value)) {
      setPath(out.columns, path, value);
      return;
    }
    const first = value.find((x) => x !== null);
    const width = Array.isArray(first) ? first.length : 1;
    const flat = new Float64Array(rows * width).fill(NaN);
    value.forEach((x, i) => {
      if (Array.isArray(x)) flat.set(x.slice(0, width), i * width);
      else if (typeof x === 'number') flat[i] = x;
    });
    setPath(out.columns, path, flat);
    out.widths[path] = width;
  } else if (isPlain(value) && Object.values(value).some((v) => Array.isArray(v) && v.length === rows)) {
    for (const [k, v] of Object.entries(value)) addJSON(out, `${path}.${k}`, v, rows);
  } else setPath(out.meta, path, value);
}

/**
 * A JSON answer in the shape columnsFromArrow gives: its arrays of one entry per point (as long as `points`) as
 * columns, its objects of such arrays (e.g. `curvature`) as nested columns, everything else in `meta`.
 */
export function columnsFromJSON(answer) {
  const rows = Array.isArray(answer.points) ? answer.points.length : 0;
  const out = emptyColumns({});
  out.rows = rows;
  for (const [key, value] of Object.entries(answer)) addJSON(out, key, value, rows);
  return out;
}

/**
 * POST a JSON body asking for an Arrow IPC stream; answer {meta, columns, widths, rows} (columnsFromArrow). A
 * service that answers JSON instead (one without the binary path) is read the same way (columnsFromJSON);
 * errors are problem+json whatever was asked, and throw ApiError.
 */
export async function postArrow(path, body) {
  const resp = await fetch(url(path), {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Accept: ARROW },
    body: JSON.stringify(body),
  });
  if (!resp.ok) throw await failure(resp);
  const type = (resp.headers.get('Content-Type') || '').split(';')[0].trim().toLowerCase();
  if (type === ARROW) return columnsFromArrow(new Uint8Array(await resp.arrayBuffer()));
  return columnsFromJSON(await resp.json());
}

/** Row i of a column of width `width` as an array (null when out of range or all NaN). */
export function rowOf(column, width, i) {
  if (!column || i < 0 || (i + 1) * width > column.length) return null;
  const row = Array.from(column.subarray ? column.subarray(i * width, (i + 1) * width) : column.slice(i * width, (i + 1) * width));
  return row.every((x) => Number.isNaN(x)) ? null : row;
}
