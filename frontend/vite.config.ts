import { copyFileSync } from "node:fs";
import { resolve } from "node:path";
import react from "@vitejs/plugin-react";
import { defineConfig, type Plugin } from "vitest/config";

// `npm run dev` proxies the API to a running `hddrl up` (HDDRL_API, default :8000).
const api = process.env.HDDRL_API ?? "http://127.0.0.1:8000";

/**
 * dist/404.html = index.html: a server that only knows static files (Starlette's
 * StaticFiles(html=True)) then still opens deep links such as /runs/12 in the app.
 * backend/static.py serves index.html itself and does not need it.
 */
function spaFallback(): Plugin {
  return {
    name: "hddrl-spa-fallback",
    apply: "build",
    closeBundle() {
      const dist = resolve(import.meta.dirname, "dist");
      copyFileSync(resolve(dist, "index.html"), resolve(dist, "404.html"));
    },
  };
}

export default defineConfig({
  plugins: [react(), spaFallback()],
  build: { outDir: "dist", emptyOutDir: true, sourcemap: false, chunkSizeWarningLimit: 800 },
  server: { proxy: { "/api": api } },
  test: { include: ["src/**/*.test.ts"], environment: "node", setupFiles: ["src/test-setup.ts"] },
});
