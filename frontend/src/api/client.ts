// The typed API client: openapi-fetch over the generated schema, plus the bearer token.
import createClient, { type Middleware } from "openapi-fetch";
import type { paths } from "./schema";

const TOKEN_KEY = "hddrl.token";
const listeners = new Set<() => void>();

/** The API token, from the address fragment (`/#token=...`) or local storage. */
export function getToken(): string | null {
  try {
    return localStorage.getItem(TOKEN_KEY);
  } catch {
    return null;
  }
}

export function setToken(token: string | null): void {
  try {
    if (token) localStorage.setItem(TOKEN_KEY, token.trim());
    else localStorage.removeItem(TOKEN_KEY);
    localStorage.removeItem(VIEWER_TOKEN_KEY);
  } catch {
    /* storage disabled: the token lives until reload */
  }
  listeners.forEach((fn) => fn());
  void refreshViewerToken();
}

// The 3D viewer only reads: it gets the service's read-only token (GET /api/auth tells a
// valid token's holder which it is), never the dashboard's own.
const VIEWER_TOKEN_KEY = "hddrl.viewer-token";

/** The read-only token handed to the viewer, once the service has named it. */
export function getViewerToken(): string | null {
  try {
    return localStorage.getItem(VIEWER_TOKEN_KEY);
  } catch {
    return null;
  }
}

/** Ask the service for the viewer's token (with the saved token); forget it if refused. */
export async function refreshViewerToken(): Promise<void> {
  const token = getToken();
  let viewer: string | null = null;
  if (token) {
    try {
      const r = await fetch("/api/auth", { headers: { Authorization: `Bearer ${token}` } });
      const body = r.ok ? ((await r.json()) as { viewer_token?: unknown }) : {};
      viewer = typeof body.viewer_token === "string" ? body.viewer_token : null;
    } catch {
      viewer = null;
    }
  }
  if (viewer === getViewerToken()) return;
  try {
    if (viewer) localStorage.setItem(VIEWER_TOKEN_KEY, viewer);
    else localStorage.removeItem(VIEWER_TOKEN_KEY);
  } catch {
    /* storage disabled */
  }
  listeners.forEach((fn) => fn());
}

export function onTokenChange(fn: () => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

/** `hddrl up` prints `http://host:port/#token=...`; take it and clean the address bar. */
export function takeTokenFromFragment(): void {
  const m = /(?:^#|&)token=([^&]+)/.exec(window.location.hash);
  if (!m?.[1]) return;
  setToken(decodeURIComponent(m[1]));
  history.replaceState(history.state, "", window.location.pathname + window.location.search);
}

/** One field-level message of a rejected request, as the API words it. */
export interface FieldError {
  field: string;
  message: string;
}

/** An API error body: `{detail, field, error, errors?}` (backend/api/errors.py). */
export class ApiError extends Error {
  readonly status: number;
  readonly field: string | null;
  readonly kind: string;
  readonly errors: FieldError[];

  constructor(status: number, body: unknown) {
    const b = (body ?? {}) as { detail?: unknown; field?: unknown; error?: unknown; errors?: unknown };
    const detail = typeof b.detail === "string" ? b.detail : `request failed (HTTP ${status})`;
    super(detail);
    this.status = status;
    this.field = typeof b.field === "string" ? b.field : null;
    this.kind = typeof b.error === "string" ? b.error : "HTTPError";
    const list = Array.isArray(b.errors) ? (b.errors as FieldError[]) : [];
    this.errors = list.length ? list : this.field ? [{ field: this.field, message: detail }] : [];
  }
}

const auth: Middleware = {
  onRequest({ request }) {
    const token = getToken();
    if (token) request.headers.set("Authorization", `Bearer ${token}`);
    return request;
  },
};

export const api = createClient<paths>({ baseUrl: "" });
api.use(auth);

/** The data of an openapi-fetch result, or an ApiError (network failures become status 0). */
export async function unwrap<T>(
  call: Promise<{ data?: T; error?: unknown; response: Response }>,
): Promise<T> {
  let result: { data?: T; error?: unknown; response: Response };
  try {
    result = await call;
  } catch (exc) {
    throw new ApiError(0, { detail: `cannot reach the service (${String(exc)})` });
  }
  if (!result.response.ok || result.data === undefined) {
    throw new ApiError(result.response.status, result.error);
  }
  return result.data;
}
