import { StrictMode } from "react";
import { createRoot } from "react-dom/client";
import { refreshViewerToken, takeTokenFromFragment } from "./api/client";
import { App } from "./App";
import "./styles.css";

takeTokenFromFragment();
void refreshViewerToken();
createRoot(document.getElementById("root") as HTMLElement).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
