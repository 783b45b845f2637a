"""The registry's building block: a chapter module's claims, each id mapped to the computation that gives its value.

A chapter module writes one function per claim (with meaningful, keyword-only
parameters) and registers it at its bottom:

>>> claims = Claims()
>>> claims.add("count-two", lambda: 1 + 1)
>>> claims["count-two"]()
2
"""

__all__ = ["Claims"]


class Claims(dict):
    """{claim id: function of no arguments returning the computed value (or (value, given))}.

    >>> claims = Claims()
    >>> claims.add("four", lambda: 2 + 2)
    >>> claims["four"]()
    4
    """

    def add(self, claim_id, function):
        """Register a function of no arguments as the computation of one claim (each claim once)."""
        if claim_id in self:
            raise ValueError(f"{claim_id!r} is computed twice")
        if not callable(function):
            raise TypeError(f"{claim_id!r}: the computation must be a function of no arguments, got {function!r}")
        self[claim_id] = function
