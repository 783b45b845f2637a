"""``python -m derivations.homogenize``: derive the closed forms of Eqs. (10)-(16)."""
import sys

from .schemes import main

if __name__ == "__main__":
    sys.exit(main())
