"""Print the service's OpenAPI schema without a running server.

The app factory needs a migrated database, so a throwaway one is made in a temporary
directory; nothing outside it is touched.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from backend import migrate
from backend.app import create_app
from backend.settings import Settings


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="hddrl-openapi-") as tmp:
        settings = Settings(data_dir=Path(tmp), dashboard_dir=Path(tmp) / "no-dashboard")
        migrate.upgrade(settings.db_url)
        app = create_app(settings)
        sys.stdout.write(json.dumps(app.openapi(), indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
