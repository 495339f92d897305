"""``python -m analyses.cli`` is the ``landscape`` command."""

import sys

from analyses.cli.main import main

sys.exit(main())
