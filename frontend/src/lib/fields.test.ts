import { describe, expect, it } from "vitest";
import { errorsByField, fieldOf, stripField } from "./fields";

describe("fieldOf", () => {
  it("maps request fields to the form's fields", () => {
    expect(fieldOf("overrides.minibatch_size", false)).toBe("hp.minibatch_size");
    expect(fieldOf("overrides.gamma", false)).toBe("extra");
    expect(fieldOf("overrides", true)).toBe("extra");
    expect(fieldOf("llc_from", false)).toBe("llc");
    expect(fieldOf("llc_from.cd", true)).toBe("llc.cd");
    expect(fieldOf("body.total_steps", false)).toBe("steps");
    expect(fieldOf("seeds.3", true)).toBe("seeds");
    expect(fieldOf("seed", false)).toBe("firstSeed");
    expect(fieldOf("archs.0", true)).toBe("archs");
    expect(fieldOf("tasks", true)).toBe("task");
    expect(fieldOf("something_else", true)).toBe("form");
  });
});

describe("stripField", () => {
  it("drops a leading field name the form already shows", () => {
    expect(stripField("overrides.lr: lr must be positive", "overrides.lr")).toBe("lr must be positive");
    expect(stripField("lr: must be positive", "overrides.lr")).toBe("must be positive");
    expect(stripField("task 2, cd, seed 0: no source", "llc_from.cd")).toBe("task 2, cd, seed 0: no source");
  });
});

describe("errorsByField", () => {
  it("joins several messages for one field", () => {
    expect(errorsByField([
      { field: "seeds.0", message: "too big" }, { field: "seeds.1", message: "too small" },
      { field: "overrides.epochs", message: "overrides.epochs: epochs must be in [1, 1000], got 0" },
    ], true)).toEqual({ seeds: "too big; too small", "hp.epochs": "epochs must be in [1, 1000], got 0" });
  });
});
