// Curve smoothing for display. Missing values (null / NaN) stay missing and do not
// contaminate their neighbours.

export type Values = ArrayLike<number | null>;

function ok(v: number | null | undefined): v is number {
  return v != null && Number.isFinite(v);
}

/**
 * Exponential moving average with TensorBoard's debiasing: weight 0 returns the input,
 * weight 0.99 is very smooth; the first points are not pulled towards zero.
 */
export function ema(values: Values, weight: number): (number | null)[] {
  const w = Math.min(Math.max(weight, 0), 0.9999);
  const out: (number | null)[] = new Array(values.length);
  let acc = 0;
  let norm = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (!ok(v)) {
      out[i] = null;
      continue;
    }
    acc = acc * w + (1 - w) * v;
    norm = norm * w + (1 - w);
    out[i] = norm > 0 ? acc / norm : v;
  }
  return out;
}

/** Trailing moving average over the last `window` present values. */
export function movingAverage(values: Values, window: number): (number | null)[] {
  const n = Math.max(1, Math.floor(window));
  const out: (number | null)[] = new Array(values.length);
  const buf: number[] = [];
  let sum = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (!ok(v)) {
      out[i] = null;
      continue;
    }
    buf.push(v);
    sum += v;
    if (buf.length > n) sum -= buf.shift() as number;
    out[i] = sum / buf.length;
  }
  return out;
}

export type SmoothingKind = "ema" | "mean";

export function smooth(values: Values, kind: SmoothingKind, amount: number): (number | null)[] {
  if (amount <= 0) return Array.from(values, (v) => (ok(v) ? v : null));
  return kind === "ema" ? ema(values, amount) : movingAverage(values, Math.round(1 + amount * 99));
}
