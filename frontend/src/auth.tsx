// The API token in the browser: taken from `/#token=...` (what `hddrl up` prints) or pasted
// once, then kept in local storage. Actions that get 401 ask for it and retry.
import { createContext, useCallback, useContext, useEffect, useRef, useState, type ReactNode } from "react";
import { ApiError, getToken, onTokenChange, setToken } from "./api/client";
import { Field, Modal } from "./components/ui";

interface Auth {
  token: string | null;
  /** Open the token dialog; resolves true once a token was saved. */
  ask: (reason?: string) => Promise<boolean>;
  /** Run a mutating call; on 401 ask for the token and try once more. */
  withToken: <T>(call: () => Promise<T>) => Promise<T>;
}

const AuthContext = createContext<Auth | null>(null);

export function useAuth(): Auth {
  const a = useContext(AuthContext);
  if (!a) throw new Error("useAuth outside AuthProvider");
  return a;
}

export function AuthProvider({ children }: { children: ReactNode }) {
  const [token, setTok] = useState(getToken());
  const [prompt, setPrompt] = useState<string | null>(null);
  const resolver = useRef<((ok: boolean) => void) | null>(null);

  useEffect(() => onTokenChange(() => setTok(getToken())), []);

  const ask = useCallback((reason?: string) => {
    setPrompt(reason ?? "");
    return new Promise<boolean>((resolve) => {
      resolver.current?.(false);
      resolver.current = resolve;
    });
  }, []);

  const finish = (ok: boolean) => {
    setPrompt(null);
    resolver.current?.(ok);
    resolver.current = null;
  };

  const withToken = useCallback(async <T,>(call: () => Promise<T>): Promise<T> => {
    try {
      return await call();
    } catch (exc) {
      if (exc instanceof ApiError && exc.status === 401) {
        const had = getToken();
        if (await ask(had ? "The service refused the saved token." : "Launching and cancelling need the API token.")) {
          return call();
        }
      }
      throw exc;
    }
  }, [ask]);

  return (
    <AuthContext.Provider value={{ token, ask, withToken }}>
      {children}
      {prompt !== null && <TokenDialog reason={prompt} onDone={finish} />}
    </AuthContext.Provider>
  );
}

function TokenDialog({ reason, onDone }: { reason: string; onDone: (ok: boolean) => void }) {
  const [value, setValue] = useState("");
  const saved = getToken();
  const save = () => {
    if (!value.trim()) return;
    setToken(value.trim());
    onDone(true);
  };
  return (
    <Modal title="API token" onClose={() => onDone(false)}>
      <form onSubmit={(e) => { e.preventDefault(); save(); }} className="stack">
        {reason && <p className="muted">{reason}</p>}
        <p>
          Open the address <code>hddrl up</code> printed (it ends in <code>#token=…</code>), or paste the
          token from <code>DATA_DIR/token</code>. It is kept in this browser only.
        </p>
        <Field label="Token" htmlFor="token-input">
          <input id="token-input" type="password" autoComplete="off" value={value}
            onChange={(e) => setValue(e.target.value)} placeholder="paste the token" />
        </Field>
        <div className="row gap">
          <button type="submit" className="primary" disabled={!value.trim()}>Save token</button>
          {saved && (
            <button type="button" className="danger-ghost" onClick={() => { setToken(null); onDone(false); }}>
              Forget saved token
            </button>
          )}
          <button type="button" onClick={() => onDone(false)}>Cancel</button>
        </div>
      </form>
    </Modal>
  );
}
