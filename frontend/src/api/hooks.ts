// Data loading with designed states: first load, refresh, error with the last good data kept.
import { useCallback, useEffect, useRef, useState } from "react";
import { ApiError } from "./client";

export interface Loaded<T> {
  data: T | undefined;
  error: ApiError | null;
  /** True until the first answer (data or error). */
  loading: boolean;
  /** When the data last arrived. */
  at: number | null;
  reload: () => void;
}

function asApiError(exc: unknown): ApiError {
  return exc instanceof ApiError ? exc : new ApiError(0, { detail: String(exc) });
}

/**
 * Load `fetcher` when `key` changes and, with `intervalMs`, again while the tab is
 * visible (never two requests at once). A failed refresh keeps the previous data.
 */
export function useApi<T>(key: string | null, fetcher: () => Promise<T>, intervalMs?: number | null): Loaded<T> {
  const [state, setState] = useState<{ key: string | null; data?: T; error: ApiError | null; at: number | null }>(
    { key, error: null, at: null },
  );
  const fetchRef = useRef(fetcher);
  fetchRef.current = fetcher;
  const [tick, setTick] = useState(0);
  const reload = useCallback(() => setTick((t) => t + 1), []);

  useEffect(() => {
    if (key == null) return;
    let alive = true;
    let timer: ReturnType<typeof setTimeout> | undefined;
    let inFlight = false;
    const run = async () => {
      if (inFlight) return;
      inFlight = true;
      try {
        const data = await fetchRef.current();
        if (alive) setState({ key, data, error: null, at: Date.now() });
      } catch (exc) {
        if (alive) setState((prev) => ({ ...(prev.key === key ? prev : { at: null }), key, error: asApiError(exc) }));
      } finally {
        inFlight = false;
        if (alive && intervalMs) timer = setTimeout(loop, intervalMs);
      }
    };
    const loop = () => {
      if (document.hidden) timer = setTimeout(loop, intervalMs ?? 2000);
      else void run();
    };
    void run();
    const onVisible = () => {
      if (!document.hidden && intervalMs) {
        clearTimeout(timer);
        void run();
      }
    };
    document.addEventListener("visibilitychange", onVisible);
    return () => {
      alive = false;
      clearTimeout(timer);
      document.removeEventListener("visibilitychange", onVisible);
    };
  }, [key, intervalMs, tick]);

  const current = state.key === key;
  return {
    data: current ? state.data : undefined,
    error: current ? state.error : null,
    loading: key != null && (!current || (state.data === undefined && state.error === null)),
    at: current ? state.at : null,
    reload,
  };
}
