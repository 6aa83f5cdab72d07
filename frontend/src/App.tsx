import { api, unwrap } from "./api/client";
import { useApi } from "./api/hooks";
import { AuthProvider, useAuth } from "./auth";
import { ComparePage } from "./pages/ComparePage";
import { LaunchPage } from "./pages/LaunchPage";
import { QueuePage } from "./pages/QueuePage";
import { RunPage } from "./pages/RunPage";
import { RunsPage } from "./pages/RunsPage";
import { ViewerPage } from "./pages/ViewerPage";
import { Link, match, navigate, useLocation } from "./router";
import { EmptyState, Spinner } from "./components/ui";
import { ErrorBanner } from "./components/ErrorBanner";
import type { Meta } from "./api/types";
import { installCatalog } from "./lib/archs";
import { useEffect, useState, type ReactNode } from "react";

const NAV = [
  { to: "/runs", label: "Runs", active: (p: string) => p === "/" || p.startsWith("/runs") },
  { to: "/launch", label: "Launch", active: (p: string) => p.startsWith("/launch") },
  { to: "/compare", label: "Compare", active: (p: string) => p.startsWith("/compare") },
  { to: "/queue", label: "Queue", active: (p: string) => p.startsWith("/queue") },
];

function Health() {
  const h = useApi("health", () => unwrap(api.GET("/api/health")), 5000);
  if (h.error) return <span className="health health-down" title={h.error.message}>service unreachable</span>;
  if (!h.data) return <span className="health">…</span>;
  return (
    <Link to="/queue" className="health health-ok" title={`The queue (database ${h.data.database}, schema ${h.data.schema_revision ?? "?"})`}>
      <i /> {h.data.running_jobs} running · {h.data.queued_jobs} queued
    </Link>
  );
}

function TokenButton() {
  const { token, ask } = useAuth();
  return (
    <button type="button" className={`token-button${token ? " has-token" : ""}`} onClick={() => void ask()}
      title={token ? "A token is saved in this browser" : "Reads work without a token; launching needs one"}>
      {token ? "Token saved" : "Set token"}
    </button>
  );
}

/** The catalogue the service embeds in the page (no round trip), if it did. */
function embeddedCatalog(): Meta | null {
  const text = document.getElementById("hddrl-meta")?.textContent;
  try {
    return text ? (JSON.parse(text) as Meta) : null;
  } catch {
    return null;
  }
}

/** Renders its children once the service's catalogue (GET /api/meta) is installed. */
function Catalog({ children }: { children: ReactNode }) {
  const [embedded] = useState(() => {
    const m = embeddedCatalog();
    if (m) installCatalog(m);
    return m;
  });
  const meta = useApi(embedded ? null : "meta", async () => {
    const m = await unwrap(api.GET("/api/meta"));
    installCatalog(m);
    return m;
  });
  if (embedded || meta.data) return <>{children}</>;
  if (meta.error) return <ErrorBanner error={meta.error} at={meta.at} onRetry={meta.reload} />;
  return <Spinner label="Loading the catalogue" />;
}

function Page() {
  const { path } = useLocation();
  useEffect(() => {
    if (path === "/" || path === "/index.html") navigate("/runs", { replace: true });
  }, [path]);
  let run: Record<string, string> | null;
  if (path === "/" || path === "/runs") return <RunsPage />;
  if ((run = match("/runs/:id", path))) return <RunPage id={Number(run.id)} />;
  if (path === "/launch") return <LaunchPage />;
  if (path === "/compare") return <ComparePage />;
  if (path === "/queue") return <QueuePage />;
  if (path === "/viewer") return <ViewerPage />;
  return (
    <EmptyState title="No such page" action={<Link className="button" to="/runs">Go to the runs</Link>}>
      <code>{path}</code> is not a page of the dashboard.
    </EmptyState>
  );
}

export function App() {
  const { path } = useLocation();
  return (
    <AuthProvider>
      <header className="topbar">
        <Link to="/runs" className="brand">
          <svg viewBox="0 0 16 16" width="18" height="18" aria-hidden><rect width="16" height="16" rx="3" fill="#0b5cad" /><path d="M3 12 L6 6 L9 9 L13 3" stroke="white" strokeWidth="1.8" fill="none" /></svg>
          hddrl
        </Link>
        <nav>
          {NAV.map((n) => (
            <Link key={n.to} to={n.to} className={n.active(path) ? "nav-link active" : "nav-link"}
              aria-current={n.active(path) ? "page" : undefined}>
              {n.label}
            </Link>
          ))}
        </nav>
        <div className="topbar-right">
          <Health />
          <TokenButton />
        </div>
      </header>
      <main className="page">
        <Catalog><Page /></Catalog>
      </main>
    </AuthProvider>
  );
}
