"""``python -m symrv.cli``: the ``symrv`` command line (:func:`symrv.cli.main`)."""

import sys

from symrv.cli import main

if __name__ == "__main__":
    sys.exit(main())
