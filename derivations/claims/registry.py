"""The registry's building block: a chapter module's claims, each id mapped to the computation that gives its value.

>>> claims = Claims()
>>> @claims.computes("two")
... def two(claim_id):
...     return 2
>>> claims["two"]()
2
"""

__all__ = ["Claims"]


class Claims(dict):
    """{claim id: function of no arguments returning the computed value (or (value, given))}."""

    def computes(self, *claim_ids):
        """Register a function of the claim id as the computation of these claims."""

        def register(function):
            for claim_id in claim_ids:
                if claim_id in self:
                    raise ValueError(f"{claim_id!r} is computed twice")
                self[claim_id] = (lambda f=function, c=claim_id: f(c))
            return function

        return register

    def add(self, claim_id, function):
        """Register a function of no arguments as the computation of one claim."""
        if claim_id in self:
            raise ValueError(f"{claim_id!r} is computed twice")
        self[claim_id] = function
