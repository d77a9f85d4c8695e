// The deviation colour map: a log scale over the cross-check's |native - OCCT| samples (viridis stops).

const STOPS = [
  [0.0, [0.267, 0.005, 0.329]],
  [0.25, [0.229, 0.322, 0.546]],
  [0.5, [0.128, 0.567, 0.551]],
  [0.75, [0.369, 0.789, 0.383]],
  [1.0, [0.993, 0.906, 0.144]],
];

/** RGB in [0, 1] at t in [0, 1]. */
export function colourAt(t) {
  const x = Math.min(1, Math.max(0, t));
  for (let k = 1; k < STOPS.length; k += 1) {
    const [t1, c1] = STOPS[k];
    if (x <= t1) {
      const [t0, c0] = STOPS[k - 1];
      const s = (x - t0) / (t1 - t0);
      return c0.map((a, j) => a + s * (c1[j] - a));
    }
  }
  return STOPS[STOPS.length - 1][1];
}

/** The CSS gradient of the legend bar (low at the left). */
export function cssGradient() {
  const parts = STOPS.map(([t, c]) => `rgb(${c.map((a) => Math.round(a * 255)).join(',')}) ${t * 100}%`);
  return `linear-gradient(to right, ${parts.join(', ')})`;
}

/**
 * The scale of a set of deviations: {min, max, lo, hi, allZero}; lo..hi is the log range coloured
 * (lo is the smallest positive sample, at most six decades under the largest).
 */
export function scaleOf(deviation) {
  let min = Infinity;
  let max = 0;
  let minPositive = Infinity;
  for (const d of deviation) {
    if (d < min) min = d;
    if (d > max) max = d;
    if (d > 0 && d < minPositive) minPositive = d;
  }
  if (!deviation.length) min = 0;
  const allZero = max === 0;
  const hi = allZero ? 1 : max;
  let lo = Number.isFinite(minPositive) ? minPositive : hi;
  lo = Math.max(lo, hi * 1e-6);
  if (lo >= hi) lo = hi / 10;
  return { min, max, lo, hi, allZero };
}

/** t in [0, 1] of deviation d on the scale (log10). */
export function position(scale, d) {
  if (scale.allZero) return 0;
  if (d <= scale.lo) return 0;
  return (Math.log10(d) - Math.log10(scale.lo)) / (Math.log10(scale.hi) - Math.log10(scale.lo));
}

// ---------------------------------------------------------------- curvature: a diverging scale about zero

/** Blue (negative) through a neutral grey (zero) to red (positive): the cool-warm diverging map. */
const NEGATIVE = [0.23, 0.299, 0.754];
const ZERO = [0.865, 0.865, 0.865];
const POSITIVE = [0.706, 0.016, 0.15];

/** RGB in [0, 1] at s in [-1, 1]. */
export function divergingAt(s) {
  const x = Math.min(1, Math.max(-1, s));
  const end = x < 0 ? NEGATIVE : POSITIVE;
  const t = Math.abs(x);
  return ZERO.map((a, j) => a + t * (end[j] - a));
}

export function cssDiverging() {
  const css = (c) => `rgb(${c.map((a) => Math.round(a * 255)).join(',')})`;
  return `linear-gradient(to right, ${css(NEGATIVE)} 0%, ${css(ZERO)} 50%, ${css(POSITIVE)} 100%)`;
}

/**
 * The symmetric range of a curvature map: {lim, min, max, flat, count}. `lim` is the 98th percentile of |value|
 * (so that a spike at a near-degenerate point does not wash the map out); `flat` when every |value| is rounding
 * noise for a surface of this size (|K| size^2, |H| size under 1e-9): the map is then one neutral colour.
 * `power` is 2 for the Gaussian curvature (1/length^2), 1 for the mean curvature. Null values are skipped.
 */
export function curvatureScale(values, size, power) {
  const finite = values.filter((x) => typeof x === 'number' && Number.isFinite(x));
  if (!finite.length) return { lim: 0, min: null, max: null, flat: true, count: 0 };
  const abs = finite.map(Math.abs).sort((a, b) => a - b);
  const top = abs[abs.length - 1];
  const lim = abs[Math.min(abs.length - 1, Math.floor(0.98 * abs.length))] || top;
  const flat = !(top * (size || 1) ** power > 1e-9);
  return { lim: flat ? 0 : lim, min: Math.min(...finite), max: Math.max(...finite), flat, count: finite.length };
}

/** s in [-1, 1] of a curvature value on its scale (0 when flat). */
export function curvaturePosition(scale, value) {
  if (scale.flat || !(scale.lim > 0) || typeof value !== 'number') return 0;
  return value / scale.lim;
}
