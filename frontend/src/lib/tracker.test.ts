import { describe, expect, it } from "vitest";
import { configDiff, runsNote, splitFilters, withNote } from "./tracker";

describe("configDiff", () => {
  it("keeps only the settings that differ, seeds aside", () => {
    const a = { config: { seed: 0, n_envs: 8, ppo: { lr: 3e-4, hidden: [64, 64] } } };
    const b = { config: { seed: 1, n_envs: 8, ppo: { lr: 1e-4, hidden: [64, 64] } } };
    const c = { config: { seed: 2, n_envs: 8, ppo: { lr: 1e-4, hidden: [128] }, extra: true } };
    expect(configDiff([a, b])).toEqual([{ key: "ppo.lr", values: ["0.0003", "0.0001"] }]);
    expect(configDiff([a, b, c]).map((r) => r.key)).toEqual(["extra", "ppo.hidden", "ppo.lr"]);
    expect(configDiff([a, c])[0]).toEqual({ key: "extra", values: ["–", "true"] });
    expect(configDiff([a, { config: { ...a.config, seed: 9 } }])).toEqual([]);
  });
});

describe("splitFilters", () => {
  it("splits on semicolons and drops blanks", () => {
    expect(splitFilters(" lr < 1e-4 ;; n_envs = 8 ")).toEqual(["lr < 1e-4", "n_envs = 8"]);
    expect(splitFilters(null)).toEqual([]);
  });
});

describe("runsNote", () => {
  const labels = { 1: { name: "fast-lr", tags: ["ablation", "lr"] }, 2: { name: null, tags: ["ablation"] },
    3: { name: "slow", tags: [] }, 4: { name: "third", tags: [] } };
  it("names the runs and keeps the tags all of them carry", () => {
    expect(runsNote([1], labels).text).toBe("fast-lr · #ablation #lr");
    expect(runsNote([1, 2], labels)).toEqual({ names: ["fast-lr"], tags: ["ablation"], namesText: "fast-lr", text: "fast-lr · #ablation" });
    expect(runsNote([1, 2, 3, 4], labels).text).toBe("fast-lr, slow +1");
    expect(runsNote([5], labels).text).toBe("");
    expect(runsNote([], labels).text).toBe("");
  });
  it("adds the note to a label only when there is one", () => {
    expect(withNote("Dec", runsNote([1], labels))).toBe("Dec — fast-lr · #ablation #lr");
    expect(withNote("Dec", runsNote([5], labels))).toBe("Dec");
  });
});
