// Video export states in words (the dashboard's "Export video" panel).
import type { VideoPublic } from "../api/types";

/** Still changing: poll until it is done or failed. */
export function videoActive(v: Pick<VideoPublic, "status"> | null | undefined): boolean {
  return v != null && (v.status === "queued" || v.status === "running");
}

/** One line on where the render stands. */
export function videoStatusText(v: Pick<VideoPublic, "status" | "frames_done" | "frames_total" | "error">): string {
  switch (v.status) {
    case "queued":
      return "Queued: waiting for a worker";
    case "running":
      return v.frames_total
        ? `Rendering: ${v.frames_done} / ${v.frames_total} frames (${Math.floor((100 * v.frames_done) / v.frames_total)}%)`
        : "Rendering: starting";
    case "succeeded":
      return v.frames_total ? `Done: ${v.frames_total} frames` : "Done";
    case "failed":
      return `Failed: ${v.error ?? "no reason given"}`;
    default:
      return "Cancelled";
  }
}
