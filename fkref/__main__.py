"""``python -m fkref``: the same as the ``fkref`` command."""

import sys

from fkref.cli import main

sys.exit(main())
