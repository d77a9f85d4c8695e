// Models (bodies of trimmed faces): their field paths, colours and the per-face cross-check, without the DOM.

/** A face's GLB node name and API field path; a body's node name when it has no name of its own. */
export const FACE_FIELD = /^model\.bodies\.(\d+)\.faces\.(\d+)$/;
export const BODY_NODE = /^body\.(\d+)$/;

export const faceField = (b, f) => `model.bodies.${b}.faces.${f}`;
export const bodyField = (b) => `model.bodies.${b}`;

/** The colour of a body without one of its own (one body: the surface grey; several: distinct muted hues). */
export const SURFACE_RGB = [0xb8 / 255, 0xc4 / 255, 0xd6 / 255];
const PALETTE = [
  [0.722, 0.769, 0.839],
  [0.851, 0.667, 0.42],
  [0.49, 0.71, 0.6],
  [0.702, 0.573, 0.784],
  [0.859, 0.553, 0.553],
  [0.537, 0.675, 0.859],
  [0.78, 0.745, 0.455],
  [0.565, 0.565, 0.565],
];

/** Within tolerance: one calm colour; over it, amber to red by decades over the tolerance. */
export const WITHIN_RGB = [0.435, 0.682, 0.612];
const OVER_LOW = [0.957, 0.659, 0.235];
const OVER_HIGH = [0.824, 0.196, 0.204];

/**
 * The model in a parsed JSON document: `{"model": {...}}` (prefix "model") or a bare model with
 * `bodies` (prefix ""); null for anything else (a surface).
 */
export function modelIn(parsed) {
  if (!parsed || typeof parsed !== 'object' || Array.isArray(parsed)) return null;
  if ('model' in parsed && !('kind' in parsed) && !('surface' in parsed)) return { model: parsed.model, prefix: 'model' };
  if (Array.isArray(parsed.bodies) && !('kind' in parsed)) return { model: parsed, prefix: '' };
  return null;
}

export function bodyName(model, b) {
  const body = model.bodies[b];
  return (body && body.name) || `body.${b}`;
}

/** Every face as {b, f, field, face, flat}: `flat` is the face's position in the import answer's `faces`. */
export function facesOf(model) {
  const out = [];
  (model.bodies || []).forEach((body, b) =>
    (body.faces || []).forEach((face, f) => out.push({ b, f, field: faceField(b, f), face, flat: out.length })),
  );
  return out;
}

/** RGB in [0, 1] of body b: its own colour, else the GLB material's (when given), else the palette. */
export function bodyRGB(model, b, gltfRGB = null) {
  const c = model.bodies[b] && model.bodies[b].color;
  if (Array.isArray(c) && c.length === 3) return c;
  if (gltfRGB) return gltfRGB;
  return model.bodies.length === 1 ? SURFACE_RGB : PALETTE[b % PALETTE.length];
}

/** RGB of face f of body b: the face's own colour, else its GLB material's, else its body's. */
export function faceRGB(model, b, f, gltfRGB = null) {
  const body = model.bodies[b];
  const c = body && body.faces && body.faces[f] && body.faces[f].color;
  if (Array.isArray(c) && c.length === 3) return c;
  if (gltfRGB && !(body && Array.isArray(body.color))) return gltfRGB;
  return bodyRGB(model, b, null);
}

export function hexOf(rgb) {
  return `#${rgb.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0')).join('')}`;
}

/** The cross-check answer indexed: face entries by field, body entries by body index. */
export function indexReport(report) {
  const faces = new Map();
  for (const entry of report.faces || []) {
    const field = entry.field || faceField(entry.body, entry.face);
    faces.set(field, entry);
  }
  const bodies = new Map();
  (report.bodies || []).forEach((entry, k) => bodies.set(entry.body ?? k, entry));
  return { faces, bodies };
}

/** RGB of a face's deviation against its tolerance: within, the calm colour; over, by decades over (1..3+). */
export function deviationRGB(deviation, tolerance) {
  if (!(deviation > tolerance)) return WITHIN_RGB;
  const t = Math.min(1, Math.log10(deviation / tolerance) / 3);
  return OVER_LOW.map((a, j) => a + t * (OVER_HIGH[j] - a));
}

/** The CSS background of the model's deviation legend: the calm block, then amber to red. */
export function deviationGradient() {
  const css = (c) => `rgb(${c.map((a) => Math.round(a * 255)).join(',')})`;
  return `linear-gradient(to right, ${css(WITHIN_RGB)} 0%, ${css(WITHIN_RGB)} 50%, ${css(OVER_LOW)} 50%, ${css(OVER_HIGH)} 100%)`;
}
