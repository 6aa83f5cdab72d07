// The engine's field docs are reStructuredText: ``literal`` renders as code, the rest as text.
import type { ReactNode } from "react";

export function rstInline(text: string): ReactNode[] {
  return text.split(/(``[^`]+``)/g).filter(Boolean).map((part, i) =>
    part.startsWith("``") && part.endsWith("``") && part.length > 4
      ? <code key={i}>{part.slice(2, -2)}</code>
      : part.replace(/`([^`]+)`/g, "$1"));
}
