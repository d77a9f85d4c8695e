// Build the viewer into service/static: index.html, assets/app.js (the page + three.js, bundled and
// minified by esbuild from node_modules, no network at run time), assets/app.css, assets/LICENSES.txt.
// Usage: npm --prefix web ci && npm --prefix web run build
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

copyFileSync(join(here, 'src', 'index.html'), join(out, 'index.html'));
copyFileSync(join(here, 'src', 'style.css'), join(assets, 'app.css'));

const three = JSON.parse(readFileSync(join(here, 'node_modules', 'three', 'package.json'), 'utf8'));
const license = readFileSync(join(here, 'node_modules', 'three', 'LICENSE'), 'utf8');
writeFileSync(
  join(assets, 'LICENSES.txt'),
  `assets/app.js bundles three.js ${three.version}, under the MIT license:\n\n${license}`,
);

const bytes = Object.values(result.metafile.outputs).reduce((n, o) => n + o.bytes, 0);
console.log(`built ${out} (app.js ${(bytes / 1024).toFixed(0)} KiB, three ${three.version})`);
