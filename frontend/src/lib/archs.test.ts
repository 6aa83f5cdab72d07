import { describe, expect, it } from "vitest";
import { latestOf } from "../api/latest";
import type { RunPublic } from "../api/types";
import { ARCHS, HIERARCHICAL, archColor, archLabel, catalog, terrainLabel } from "./archs";
import { bounds, defaultSteps, evalDefaults, hyperParams } from "./spec";

describe("the catalogue from /api/meta", () => {
  it("gives codes, labels, colours and levels as the engine defines them", () => {
    expect(ARCHS).toEqual(catalog().architectures.map((a) => a.code));
    expect(ARCHS).toContain("cd");
    expect(HIERARCHICAL.has("cd") && !HIERARCHICAL.has("cen")).toBe(true);
    expect(archLabel("cd", "transfer")).toBe("C_D_TL");
    expect(archColor("cd")).toMatch(/^#[0-9A-Fa-f]{6}$/);
    expect(archColor("nope")).toBe("#6b7280");
    expect(terrainLabel("0.8")).toBe("0.8 uneven");
    expect(defaultSteps("cen")).toBe(40_000_000);
  });

  it("fills the launch form's defaults, per task where they depend on it", () => {
    const hp = Object.fromEntries(hyperParams().map((h) => [h.key, h]));
    expect(hp.batch_size?.defaultFor(1)).toBe(16_000);
    expect(hp.lr?.defaultFor(1)).toBe(3e-4);
    expect(hp.lr?.defaultFor(2)).toBe(3e-5);
    expect(hp.n_envs?.integer).toBe(true);
    expect(bounds(hp.n_envs!.field)).toBe("1 to 64");
    expect(evalDefaults()).toEqual({ episodes: 100, smoothness: [1.0, 0.8, 0.6], deterministic: false,
      weak_factor: 0.5, payload_factor: 1.5, obs_noise_std: 0.1 });
  });

  it("reads a run's latest values from the list, not from a request per row", () => {
    const run = { latest: { "episode/success_ratio": 0.5, steps_per_second: 1200, "system/rss_peak_mb": 812.5 } } as unknown as RunPublic;
    expect(latestOf(run)).toEqual({ successRatio: 0.5, stepsPerSecond: 1200, peakMemoryMb: 812.5 });
    expect(latestOf({ latest: {} } as unknown as RunPublic)).toEqual({ successRatio: null, stepsPerSecond: null, peakMemoryMb: null });
  });
});
