// What the browser tests say: `log` stamps a line with the seconds since the script
// started, `check` fails the test with its message. One copy for every e2e script.
export const started = Date.now();

/** Seconds since the script started, as the log lines show them. */
export function elapsed() {
  return (Date.now() - started) / 1000;
}

export function log(msg) {
  console.log(`[${elapsed().toFixed(1).padStart(6)}s] ${msg}`);
}

export function check(cond, msg) {
  if (!cond) throw new Error(`check failed: ${msg}`);
}
