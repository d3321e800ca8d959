"""``python -m fkref``: the same as the ``fkref`` command."""

import sys

from fkref.cli.main import main

sys.exit(main())
