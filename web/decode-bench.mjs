// How long the page's decoding takes for one grid answer, Arrow against JSON, from a running service.
// Usage: node web/decode-bench.mjs http://127.0.0.1:8000 [N=300] [example=nurbs_wave]
// (an N x N grid with first derivatives and normals; the median of 5 runs of each, in one run of the script)
import { columnsFromArrow, columnsFromJSON } from './src/api.js';

const [base, n = '300', name = 'nurbs_wave'] = process.argv.slice(2);
const surface = await (await fetch(`${base}/v1/examples/${name}`)).json();
const body = JSON.stringify({ surface, grid: { nu: Number(n), nv: Number(n) }, derivatives: 1, normals: true });

async function once(accept) {
  const t0 = performance.now();
  const resp = await fetch(`${base}/v1/evaluate`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Accept: accept },
    body,
  });
  const bytes = new Uint8Array(await resp.arrayBuffer());
  const t1 = performance.now();
  const arrow = (resp.headers.get('Content-Type') || '').startsWith('application/vnd.apache.arrow.stream');
  const out = arrow ? columnsFromArrow(bytes) : columnsFromJSON(JSON.parse(new TextDecoder().decode(bytes)));
  const t2 = performance.now();
  return { type: resp.headers.get('Content-Type'), bytes: bytes.length, fetch: t1 - t0, decode: t2 - t1, rows: out.rows };
}

for (const accept of ['application/vnd.apache.arrow.stream', 'application/json']) {
  const runs = [];
  for (let k = 0; k < 5; k += 1) runs.push(await once(accept));
  const median = (f) => runs.map(f).sort((a, b) => a - b)[2].toFixed(1);
  const r = runs[0];
  console.log(
    `${r.type}: ${r.rows} points, ${(r.bytes / 1e6).toFixed(2)} MB, fetch ${median((x) => x.fetch)} ms, ` +
      `decode ${median((x) => x.decode)} ms`,
  );
}
