// Build the viewer into service/static: index.html, assets/app.js (the page + three.js, bundled and
// minified by esbuild from node_modules, no network at run time), assets/app.css, assets/LICENSES.txt.
// Usage: npm --prefix web ci && npm --prefix web run build
import { createHash } from 'node:crypto';
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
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

const three = JSON.parse(readFileSync(join(here, 'node_modules', 'three', 'package.json'), 'utf8'));
const license = readFileSync(join(here, 'node_modules', 'three', 'LICENSE'), 'utf8');
writeFileSync(
  join(assets, 'LICENSES.txt'),
  `assets/app.js bundles three.js ${three.version}, under the MIT license:\n\n${license}`,
);

const bytes = Object.values(result.metafile.outputs).reduce((n, o) => n + o.bytes, 0);
console.log(`built ${out} (app.js ${(bytes / 1024).toFixed(0)} KiB, three ${three.version})`);
