// Build the viewer into service/static: index.html, assets/app.js (the page + three.js + apache-arrow, bundled
// and minified by esbuild from node_modules, no network at run time), assets/app.css, assets/LICENSES.txt (the
// licence of every package bundled); and
// docs/: Swagger UI (swagger-ui-dist) and ReDoc (redoc's standalone bundle) as the npm packages ship them, for
// the service's /docs and /redoc pages (service/viewer.py), with their licences in docs/LICENSES.txt.
// Usage: npm --prefix web ci && npm --prefix web run build
import { createHash } from 'node:crypto';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '..', 'service', 'static');
const assets = join(out, 'assets');

rmSync(out, { recursive: true, force: true });
mkdirSync(assets, { recursive: true });

const result = await esbuild.build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'esm',
  target: ['es2020'],
  legalComments: 'none',
  outfile: join(assets, 'app.js'),
  metafile: true,
  logLevel: 'warning',
});

copyFileSync(join(here, 'src', 'style.css'), join(assets, 'app.css'));
// index.html names each asset with a digest of its content, so a browser never keeps a stale copy
const digest = (name) => createHash('sha256').update(readFileSync(join(assets, name))).digest('hex').slice(0, 12);
let html = readFileSync(join(here, 'src', 'index.html'), 'utf8');
for (const name of ['app.js', 'app.css']) html = html.replace(`assets/${name}"`, `assets/${name}?v=${digest(name)}"`);
writeFileSync(join(out, 'index.html'), html);

// the licence (and NOTICE, where a package has one) of every package esbuild took a file from, three.js first
const three = JSON.parse(readFileSync(join(here, 'node_modules', 'three', 'package.json'), 'utf8'));
const bundled = new Set();
for (const input of Object.keys(result.metafile.inputs)) {
  const m = /node_modules\/((?:@[^/]+\/)?[^/]+)\//.exec(input);
  if (m) bundled.add(m[1]);
}
const LICENCE_FILES = ['LICENSE', 'LICENSE.txt', 'LICENSE.md', 'NOTICE.txt', 'NOTICE'];
const notices = [...bundled]
  .sort((a, b) => (a === 'three' ? -1 : b === 'three' ? 1 : a.localeCompare(b)))
  .map((name) => {
    const root = join(here, 'node_modules', name);
    const meta = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
    const files = LICENCE_FILES.filter((f) => existsSync(join(root, f)));
    if (!files.some((f) => f.startsWith('LICENSE'))) throw new Error(`${name}: no licence file to bundle`);
    const texts = files.map((f) => readFileSync(join(root, f), 'utf8').trim());
    return `assets/app.js bundles ${name} ${meta.version}, under the ${meta.license} license:\n\n${texts.join('\n\n')}\n`;
  });
writeFileSync(join(assets, 'LICENSES.txt'), notices.join('\n' + '-'.repeat(72) + '\n\n'));
const arrow = JSON.parse(readFileSync(join(here, 'node_modules', 'apache-arrow', 'package.json'), 'utf8'));

// /docs and /redoc: the packages' own prebuilt browser bundles, copied as they are
const docs = join(out, 'docs');
mkdirSync(docs, { recursive: true });
const pkg = (name) => JSON.parse(readFileSync(join(here, 'node_modules', name, 'package.json'), 'utf8'));
const DOCS_FILES = [
  ['swagger-ui-dist', 'swagger-ui-bundle.js', 'swagger-ui-bundle.js'],
  ['swagger-ui-dist', 'swagger-ui.css', 'swagger-ui.css'],
  ['swagger-ui-dist', 'favicon-32x32.png', 'favicon-32x32.png'],
  ['redoc', join('bundles', 'redoc.standalone.js'), 'redoc.standalone.js'],
];
for (const [name, from, to] of DOCS_FILES) copyFileSync(join(here, 'node_modules', name, from), join(docs, to));
// ReDoc's sidebar shows its maker's logo from a CDN: that one address becomes an empty inline image, so the page
// asks no other host for anything (the build fails if a new version moves it, rather than go online quietly)
const REDOC_LOGO = 'https://cdn.redoc.ly/redoc/logo-mini.svg';
const redocJs = join(docs, 'redoc.standalone.js');
const redocText = readFileSync(redocJs, 'utf8');
if (!redocText.includes(REDOC_LOGO)) throw new Error(`redoc: ${REDOC_LOGO} not found; check the bundle for CDN addresses`);
const EMPTY_SVG = "data:image/svg+xml,%3Csvg xmlns='http://www.w3.org/2000/svg' width='1' height='1'/%3E";
writeFileSync(redocJs, redocText.split(REDOC_LOGO).join(EMPTY_SVG));
const licences = [
  ['swagger-ui-dist', 'LICENSE', 'swagger-ui-bundle.js, swagger-ui.css, favicon-32x32.png'],
  ['redoc', 'LICENSE', 'redoc.standalone.js'],
].map(([name, file, what]) => {
  const text = readFileSync(join(here, 'node_modules', name, file), 'utf8');
  const bundled = readFileSync(join(here, 'node_modules', name, DOCS_FILES.find((f) => f[0] === name)[1] + '.LICENSE.txt'), 'utf8');
  return `docs/${what}: ${name} ${pkg(name).version}\n\n${text}\n\nBundled third-party notices:\n\n${bundled}`;
});
writeFileSync(join(docs, 'LICENSES.txt'), licences.join('\n\n' + '-'.repeat(72) + '\n\n'));
writeFileSync(
  join(docs, 'versions.json'),
  `${JSON.stringify({ 'swagger-ui-dist': pkg('swagger-ui-dist').version, redoc: pkg('redoc').version })}\n`,
);

const bytes = Object.values(result.metafile.outputs).reduce((n, o) => n + o.bytes, 0);
console.log(
  `built ${out} (app.js ${(bytes / 1024).toFixed(0)} KiB, three ${three.version}, apache-arrow ${arrow.version}; ` +
    `docs: swagger-ui-dist ${pkg('swagger-ui-dist').version}, redoc ${pkg('redoc').version})`,
);
