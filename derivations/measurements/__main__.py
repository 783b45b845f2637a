"""``python -m derivations.measurements``: see ``derivations.measurements.main``."""
import sys

from . import main

sys.exit(main())
