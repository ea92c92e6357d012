"""``python -m springworm_sim.cli``: the ``springworm`` command, run without its console script
(as the tests and the speed benchmark run it)."""

import sys

from springworm_sim.cli import main

sys.exit(main())
