import { describe, expect, it } from "vitest";
import { videoActive, videoStatusText } from "./video";

describe("video export states", () => {
  it("says how far the render got", () => {
    const base = { frames_done: 0, frames_total: null, error: null };
    expect(videoStatusText({ ...base, status: "queued" })).toBe("Queued: waiting for a worker");
    expect(videoStatusText({ ...base, status: "running" })).toBe("Rendering: starting");
    expect(videoStatusText({ ...base, status: "running", frames_done: 120, frames_total: 301 }))
      .toBe("Rendering: 120 / 301 frames (39%)");
    expect(videoStatusText({ ...base, status: "succeeded", frames_done: 301, frames_total: 301 })).toBe("Done: 301 frames");
    expect(videoStatusText({ ...base, status: "failed", error: "no GL" })).toBe("Failed: no GL");
  });

  it("polls only while queued or rendering", () => {
    expect(videoActive({ status: "queued" })).toBe(true);
    expect(videoActive({ status: "running" })).toBe(true);
    expect(videoActive({ status: "succeeded" })).toBe(false);
    expect(videoActive({ status: "failed" })).toBe(false);
    expect(videoActive(null)).toBe(false);
  });
});
