// The public /v1 API of the service, and its problem+json errors (the page uses nothing else).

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
