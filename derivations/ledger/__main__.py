"""``python -m derivations.ledger``: see ``derivations.ledger.command.main``."""
import sys

from .command import main

sys.exit(main())
