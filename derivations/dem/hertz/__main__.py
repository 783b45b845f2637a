"""``python -m derivations.dem.hertz``: see ``derivations.dem.hertz.main``."""
import sys

from . import main

sys.exit(main())
