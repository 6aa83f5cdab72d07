"""``python -m hddrl``: the same as the ``hddrl`` command."""

import sys

from hddrl.cli import main

sys.exit(main())
