// Which charts a run's metric keys make: episode statistics, reward terms, per-controller
// learning statistics (one chart per statistic, one line per controller), speed.

export interface ChartGroup {
  section: "Episode" | "Reward terms" | "Learning" | "Speed" | "System" | "Other";
  title: string;
  /** Metric keys drawn in this chart, with the label of each line. */
  lines: { key: string; label: string }[];
}

const EPISODE_ORDER = [
  "episode/return", "episode/success_ratio", "episode/power_success", "episode/length",
  "episode/return_high", "episode/return_low",
];
const SPEED = new Set(["steps_per_second", "time/collect_s", "time/train_s"]);
// A per-leg term (``ctrl_cost_FL``, runs before issue 20.8) or a per-motor one (``ctrl_cost_FL_hip``).
const LEG = /^(.*?)_((?:FL|FR|HL|HR)(?:_hip|_ankle)?)$/;
const SECTIONS: ChartGroup["section"][] = ["Episode", "Reward terms", "Learning", "Speed", "System", "Other"];
const LEARNING_ORDER = [
  "policy_loss", "value_loss", "entropy", "kl", "kl_coeff", "clip_fraction", "explained_variance", "grad_norm",
];

/** Keys the x axis or the chart machinery uses, not drawn on their own; ``pack/runs`` (how
 * many runs share the process) is the run page's Pack fact, a constant 1 for most runs. */
export const HIDDEN_KEYS = new Set(["physics_steps", "iteration", "pack/runs"]);

export function groupMetricKeys(keys: readonly string[]): ChartGroup[] {
  const groups = new Map<string, ChartGroup>();
  const add = (section: ChartGroup["section"], title: string, key: string, label: string) => {
    const id = `${section}|${title}`;
    const g = groups.get(id) ?? { section, title, lines: [] };
    g.lines.push({ key, label });
    groups.set(id, g);
  };
  for (const key of keys) {
    if (HIDDEN_KEYS.has(key)) continue;
    if (key.startsWith("episode/")) add("Episode", key, key, key.slice(8));
    else if (key.startsWith("reward/")) {
      const m = LEG.exec(key);
      if (m?.[1] && m[2]) add("Reward terms", m[1], key, m[2]);
      else add("Reward terms", key, key, key.slice(7));
    } else if (SPEED.has(key)) add("Speed", key, key, key);
    else if (key.startsWith("system/")) add("System", key, key, key.slice(7));
    else if (key.includes("/")) {
      const i = key.lastIndexOf("/");
      add("Learning", key.slice(i + 1), key, key.slice(0, i));
    } else add("Other", key, key, key);
  }
  const rank = (g: ChartGroup) => {
    if (g.section === "Episode") {
      const i = EPISODE_ORDER.indexOf(g.title);
      return i < 0 ? 99 : i;
    }
    if (g.section === "Learning") {
      const i = LEARNING_ORDER.indexOf(g.title);
      return i < 0 ? 99 : i;
    }
    return 0;
  };
  return [...groups.values()].sort(
    (a, b) => SECTIONS.indexOf(a.section) - SECTIONS.indexOf(b.section) || rank(a) - rank(b) || a.title.localeCompare(b.title),
  );
}

/** ``reward/<term>`` keys whose term is not in ``used`` (the env logs every term, whatever
 * the architecture is trained on); none when ``used`` is unknown. */
export function unusedRewardKeys(keys: readonly string[], used: ReadonlySet<string> | null): Set<string> {
  if (!used) return new Set();
  return new Set(keys.filter((k) => k.startsWith("reward/") && !used.has(k.slice(7))));
}

/** Line colours inside one run's chart (controllers, legs); architectures keep their own. */
export const LINE_COLORS = ["#0b5cad", "#d9480f", "#2b8a3e", "#862e9c", "#e67700", "#0c8599", "#c2255c", "#5c940d"];
export const LEG_COLORS: Record<string, string> = { FL: "#0b5cad", FR: "#d9480f", HL: "#2b8a3e", HR: "#862e9c" };
