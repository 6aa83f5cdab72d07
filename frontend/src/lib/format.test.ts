import { describe, expect, it } from "vitest";
import { compactSteps, duration, etaSeconds, num, parseSteps, relativeTime } from "./format";

describe("steps", () => {
  it("writes step counts compactly", () => {
    expect(compactSteps(40_000_000)).toBe("40M");
    expect(compactSteps(33_333_333)).toBe("33.3M");
    expect(compactSteps(1234)).toBe("1.2k");
    expect(compactSteps(999)).toBe("999");
    expect(compactSteps(null)).toBe("–");
  });

  it("parses what people type", () => {
    expect(parseSteps("40M")).toBe(40_000_000);
    expect(parseSteps("2.5e6")).toBe(2_500_000);
    expect(parseSteps("1_000_000")).toBe(1_000_000);
    expect(parseSteps("20,000")).toBe(20_000);
    expect(parseSteps("500k")).toBe(500_000);
    expect(parseSteps("")).toBeNull();
    expect(parseSteps("lots")).toBeNull();
    expect(parseSteps("-5")).toBeNull();
  });
});

describe("time", () => {
  it("writes durations", () => {
    expect(duration(5)).toBe("5s");
    expect(duration(75)).toBe("1m 15s");
    expect(duration(7260)).toBe("2h 1m");
    expect(duration(200_000)).toBe("2d 7h");
    expect(duration(null)).toBe("–");
  });

  it("estimates the time left", () => {
    expect(etaSeconds(1000, 3000, 100)).toBe(20);
    expect(etaSeconds(1000, 3000, 0)).toBeNull();
    expect(etaSeconds(5000, 3000, 10)).toBe(0);
  });

  it("writes relative times", () => {
    const now = Date.parse("2025-01-01T12:00:00Z");
    expect(relativeTime("2025-01-01T11:59:50Z", now)).toBe("just now");
    expect(relativeTime("2025-01-01T11:00:00Z", now)).toBe("1h ago");
    expect(relativeTime(null, now)).toBe("–");
  });
});

describe("num", () => {
  it("keeps three significant digits", () => {
    expect(num(0.123456)).toBe("0.123");
    expect(num(12345)).toBe("12,345");
    expect(num(3e-5)).toBe("3.00e-5");
    expect(num(Number.NaN)).toBe("–");
  });
});
