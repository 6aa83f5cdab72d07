import { describe, expect, it } from "vitest";
import { isValidElement } from "react";
import { rstInline } from "./rst";

describe("rstInline", () => {
  it("renders ``literals`` as code and drops single backticks", () => {
    const out = rstInline("same as ``sgd_minibatch_size`` in `RLlib`");
    expect(out[0]).toBe("same as ");
    expect(isValidElement(out[1]) && (out[1].props as { children: string }).children).toBe("sgd_minibatch_size");
    expect(out[2]).toBe(" in RLlib");
    expect(rstInline("plain")).toEqual(["plain"]);
  });
});
