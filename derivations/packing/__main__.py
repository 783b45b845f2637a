"""``python -m derivations.packing``: the command line of ``derivations.packing`` (``--rebuild``, ``--statistics``)."""
import sys

from . import main

if __name__ == "__main__":
    sys.exit(main())
