import { describe, expect, it } from "vitest";
import { configDiff, splitFilters } from "./tracker";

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
