"""``python -m maglev_bridge``: the command line (``pipeline.cli``)."""

import sys

from maglev_bridge.pipeline.cli import main

sys.exit(main())
