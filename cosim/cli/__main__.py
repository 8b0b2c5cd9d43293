"""``python -m cosim.cli``: the ``cosim`` command."""

import sys

from cosim.cli import main

if __name__ == "__main__":  # not when a spawned process imports this module as its main
    sys.exit(main())
