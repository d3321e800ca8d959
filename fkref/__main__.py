"""``python -m fkref``: the same as the ``fkref`` command."""

import sys

from .cli import main

sys.exit(main())
