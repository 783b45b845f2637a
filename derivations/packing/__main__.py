"""``python -m derivations.packing``: the command line of ``derivations.packing`` (``--rebuild``, ``--statistics``)."""
from . import main

if __name__ == "__main__":
    main()
