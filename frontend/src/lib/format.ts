// Numbers, step counts, durations and dates as the dashboard writes them.

/** 1234 -> "1.2k", 40_000_000 -> "40M", 33_333_333 -> "33.3M". */
export function compactSteps(n: number | null | undefined): string {
  if (n == null || !Number.isFinite(n)) return "–";
  const a = Math.abs(n);
  const units: [number, string][] = [[1e9, "B"], [1e6, "M"], [1e3, "k"]];
  for (const [size, suffix] of units) {
    if (a >= size) {
      const v = n / size;
      const digits = Math.abs(v) >= 100 ? 0 : 1;
      return `${Number(v.toFixed(digits))}${suffix}`;
    }
  }
  return String(Math.round(n));
}

/** "40M", "2.5e6", "1_000_000", "1,000", "500k" -> integer; null when it is not one. */
export function parseSteps(text: string): number | null {
  const t = text.trim().replace(/[_,\s]/g, "").toLowerCase();
  if (!t) return null;
  const m = /^(\d+(?:\.\d+)?(?:e\d+)?)([kmb]?)$/.exec(t);
  if (!m?.[1]) return null;
  const scale = { "": 1, k: 1e3, m: 1e6, b: 1e9 }[m[2] ?? ""] ?? 1;
  const v = Number(m[1]) * scale;
  return Number.isFinite(v) && Number.isInteger(Math.round(v)) ? Math.round(v) : null;
}

/** Fixed decimals, "–" for missing values. */
export function fixed(v: number | null | undefined, digits: number): string {
  return v == null || !Number.isFinite(v) ? "–" : v.toFixed(digits);
}

/** Short and readable: 3 significant digits, no exponent for everyday magnitudes. */
export function num(v: number | null | undefined): string {
  if (v == null || !Number.isFinite(v)) return "–";
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(2);
  if (Number.isInteger(v)) return v.toLocaleString("en-US");
  return Number(v.toPrecision(3)).toString();
}

export function withThousands(n: number | null | undefined): string {
  return n == null || !Number.isFinite(n) ? "–" : Math.round(n).toLocaleString("en-US");
}

/** 75 -> "1m 15s", 7260 -> "2h 1m", 200000 -> "2d 7h". */
export function duration(seconds: number | null | undefined): string {
  if (seconds == null || !Number.isFinite(seconds) || seconds < 0) return "–";
  const s = Math.round(seconds);
  if (s < 60) return `${s}s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m}m ${s % 60}s`;
  const h = Math.floor(m / 60);
  if (h < 48) return `${h}h ${m % 60}m`;
  return `${Math.floor(h / 24)}d ${h % 24}h`;
}

/** Seconds left at the current speed, or null when the speed is unknown. */
export function etaSeconds(done: number, total: number, stepsPerSecond: number | null): number | null {
  if (!stepsPerSecond || stepsPerSecond <= 0 || !Number.isFinite(stepsPerSecond)) return null;
  return Math.max(0, total - done) / stepsPerSecond;
}

export function relativeTime(iso: string | null | undefined, now: number = Date.now()): string {
  if (!iso) return "–";
  const t = Date.parse(iso);
  if (Number.isNaN(t)) return "–";
  const d = (now - t) / 1000;
  if (d < 0) return "just now";
  if (d < 45) return "just now";
  return `${duration(d).split(" ")[0]} ago`;
}

export function dateTime(iso: string | null | undefined): string {
  if (!iso) return "–";
  const d = new Date(iso);
  if (Number.isNaN(d.getTime())) return "–";
  return d.toLocaleString("en-GB", { dateStyle: "medium", timeStyle: "short" });
}

export function bytes(n: number): string {
  if (n < 1024) return `${n} B`;
  const units = ["KiB", "MiB", "GiB", "TiB"];
  let v = n / 1024;
  let i = 0;
  while (v >= 1024 && i < units.length - 1) {
    v /= 1024;
    i++;
  }
  return `${v.toFixed(v >= 100 ? 0 : 1)} ${units[i]}`;
}
