"""Print the catalogue (GET /api/meta) with the default settings, without a server.

The committed copy (src/api/meta.sample.json) is what the unit tests install as the
dashboard's catalogue; ``npm run gen:api:check`` fails when it drifts from the backend.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from backend.services.meta import meta
from backend.settings import Settings


def main() -> None:
    # The defaults, whatever HDDRL_* variables this shell has.
    data = meta(Settings.model_construct()).model_dump(mode="json")
    sys.stdout.write(json.dumps(data, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
