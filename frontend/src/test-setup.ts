// Unit tests run against the catalogue the backend serves with its default settings
// (src/api/meta.sample.json, regenerated and drift-checked by scripts/gen-api.sh).
import sample from "./api/meta.sample.json";
import type { Meta } from "./api/types";
import { installCatalog } from "./lib/archs";

installCatalog(sample as unknown as Meta);
