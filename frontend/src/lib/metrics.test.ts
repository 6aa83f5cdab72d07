import { describe, expect, it } from "vitest";
import { groupMetricKeys } from "./metrics";

describe("groupMetricKeys", () => {
  it("makes one chart per statistic with a line per controller, and groups legs", () => {
    const groups = groupMetricKeys([
      "physics_steps", "steps_per_second", "episode/length", "episode/return", "reward/ctrl_cost_FL",
      "reward/ctrl_cost_HR", "reward/velocity", "policy_FL/value_loss", "policy_FL/policy_loss",
      "policy_HR/policy_loss", "time/train_s", "weird",
    ]);
    expect(groups.map((g) => `${g.section}:${g.title}`)).toEqual([
      "Episode:episode/return", "Episode:episode/length", "Reward terms:reward/ctrl_cost",
      "Reward terms:reward/velocity", "Learning:policy_loss", "Learning:value_loss",
      "Speed:steps_per_second", "Speed:time/train_s", "Other:weird",
    ]);
    expect(groups[2]?.lines.map((l) => l.label)).toEqual(["FL", "HR"]);
    expect(groups[4]?.lines.map((l) => l.label)).toEqual(["policy_FL", "policy_HR"]);
  });
});
