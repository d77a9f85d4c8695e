// JSON text for the editor: a compact pretty-printer and a parser that records where every value sits,
// so an API error's field path ("surface.u_knot_vector.3") can be shown next to that value in the text.

function isNumberArray(v) {
  return Array.isArray(v) && v.every((x) => typeof x === 'number' || x === null);
}

function isFlat(v) {
  return isNumberArray(v) || (Array.isArray(v) && v.every(isNumberArray));
}

/** Objects one key per line; arrays of numbers (and arrays of points) inline when they fit. */
export function formatJSON(value, indent = '') {
  const inner = `${indent}  `;
  if (Array.isArray(value)) {
    if (value.length === 0) return '[]';
    const flat = JSON.stringify(value);
    if (isFlat(value) && flat.length + indent.length <= 110) return flat.replace(/,/g, ', ');
    return `[\n${value.map((v) => inner + formatJSON(v, inner)).join(',\n')}\n${indent}]`;
  }
  if (value !== null && typeof value === 'object') {
    const keys = Object.keys(value);
    if (keys.length === 0) return '{}';
    const rows = keys.map((k) => `${inner}${JSON.stringify(k)}: ${formatJSON(value[k], inner)}`);
    return `{\n${rows.join(',\n')}\n${indent}}`;
  }
  return JSON.stringify(value);
}

/**
 * Parse JSON text, recording [start, end) of every value under its dotted path ("" for the root,
 * "poles.1.0" ...). Returns {value, spans}; throws SyntaxError with `.position` on bad text.
 */
export function parseWithSpans(text) {
  const spans = new Map();
  let i = 0;

  function fail(message) {
    const err = new SyntaxError(`${message} at character ${i}`);
    err.position = i;
    throw err;
  }
  function ws() {
    while (i < text.length && ' \t\n\r'.includes(text[i])) i += 1;
  }
  function literal(word, value) {
    if (text.startsWith(word, i)) {
      i += word.length;
      return value;
    }
    return fail('unexpected token');
  }
  function string() {
    const start = i;
    i += 1;
    while (i < text.length && text[i] !== '"') i += text[i] === '\\' ? 2 : 1;
    if (i >= text.length) fail('unterminated string');
    i += 1;
    return JSON.parse(text.slice(start, i));
  }
  function number() {
    const m = /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?/.exec(text.slice(i, i + 64));
    if (!m) fail('unexpected token');
    i += m[0].length;
    return Number(m[0]);
  }
  function value(path) {
    ws();
    const start = i;
    let out;
    const c = text[i];
    if (c === '{') {
      i += 1;
      out = {};
      ws();
      if (text[i] === '}') i += 1;
      else {
        for (;;) {
          ws();
          if (text[i] !== '"') fail('expected a key');
          const key = string();
          ws();
          if (text[i] !== ':') fail("expected ':'");
          i += 1;
          out[key] = value(path === '' ? key : `${path}.${key}`);
          ws();
          if (text[i] === ',') i += 1;
          else if (text[i] === '}') {
            i += 1;
            break;
          } else fail("expected ',' or '}'");
        }
      }
    } else if (c === '[') {
      i += 1;
      out = [];
      ws();
      if (text[i] === ']') i += 1;
      else {
        for (;;) {
          out.push(value(path === '' ? `${out.length}` : `${path}.${out.length}`));
          ws();
          if (text[i] === ',') i += 1;
          else if (text[i] === ']') {
            i += 1;
            break;
          } else fail("expected ',' or ']'");
        }
      }
    } else if (c === '"') out = string();
    else if (c === 't') out = literal('true', true);
    else if (c === 'f') out = literal('false', false);
    else if (c === 'n') out = literal('null', null);
    else out = number();
    spans.set(path, [start, i]);
    return out;
  }

  const out = value('');
  ws();
  if (i < text.length) fail('unexpected text after the JSON value');
  return { value: out, spans };
}

/** The span of `path` (dotted, relative to the editor's root), or of its longest recorded prefix. */
export function spanOf(spans, path) {
  const parts = path ? path.split('.') : [];
  while (parts.length) {
    const key = parts.join('.');
    if (spans.has(key)) return { path: key, span: spans.get(key) };
    parts.pop();
  }
  return { path: '', span: spans.get('') };
}
