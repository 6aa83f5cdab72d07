import { describe, expect, it } from "vitest";
import { rewardTermsUsed } from "./archs";
import { groupMetricKeys, unusedRewardKeys } from "./metrics";

describe("groupMetricKeys", () => {
  it("makes one chart per statistic with a line per controller, and groups legs", () => {
    const groups = groupMetricKeys([
      "physics_steps", "steps_per_second", "episode/length", "episode/return", "reward/ctrl_cost_FL",
      "reward/ctrl_cost_HR", "reward/ctrl_cost_FR_ankle", "reward/velocity", "policy_FL/value_loss", "policy_FL/policy_loss",
      "policy_HR/policy_loss", "time/train_s", "weird", "pack/runs", "system/rss_mb", "system/cpu_percent",
    ]);
    expect(groups.map((g) => `${g.section}:${g.title}`)).toEqual([
      "Episode:episode/return", "Episode:episode/length", "Reward terms:reward/ctrl_cost",
      "Reward terms:reward/velocity", "Learning:policy_loss", "Learning:value_loss",
      "Speed:steps_per_second", "Speed:time/train_s", "System:system/cpu_percent", "System:system/rss_mb",
      "Other:weird",
    ]);
    // Per-leg terms of older runs and per-motor terms (issue 20.8) share the chart.
    expect(groups[2]?.lines.map((l) => l.label)).toEqual(["FL", "HR", "FR_ankle"]);
    expect(groups[4]?.lines.map((l) => l.label)).toEqual(["policy_FL", "policy_HR"]);
  });
});

describe("unusedRewardKeys", () => {
  it("hides the terms an architecture is not trained on (Dec in Task 1)", () => {
    const keys = ["reward/velocity", "reward/ctrl_cost_FL_hip", "reward/hl_success_bonus", "reward/window_progress",
      "reward/subgoal", "episode/return"];
    expect([...unusedRewardKeys(keys, rewardTermsUsed("dec", 1))].sort()).toEqual(
      ["reward/hl_success_bonus", "reward/subgoal", "reward/window_progress"]);
    expect([...unusedRewardKeys(keys, rewardTermsUsed("cd", 1))]).toEqual(["reward/subgoal"]);
    expect(unusedRewardKeys(keys, rewardTermsUsed("nope", 1)).size).toBe(0);
  });
});
