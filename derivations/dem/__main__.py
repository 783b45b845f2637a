"""``python -m derivations.dem``: see ``derivations.dem.main``."""
import sys

from . import main

sys.exit(main())
