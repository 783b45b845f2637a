"""The book's ledger page: the claims grouped by the paper's sections, one typeset card a claim.

``book/ledger.md`` renders every group with :func:`group_markdown` under a heading of its
own, the counts with :func:`summary_markdown`, and offers the ledger as CSV and JSON
(:func:`write_downloads`); ``book/errata.md`` renders the differing claims with
:func:`markdown_table`.

>>> [g.key for g in claim_groups()][:3]
['section-2', 'section-2-1', 'section-2-2']
"""
import os
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from .ledger import (ROOT, STATUSES, chapter_title, claim, claims, compute, computed_values, csv_table, json_text,
                     status_counts)
from .ledger_display import (Check, badge, claim_link, claim_target, escape_markdown, latex_value, reason_markdown, stacking_table,
                             statement_markdown, value_markdown)
from . import validate
from .show import table_cell

__all__ = ["GROUPS", "BEYOND_THE_PAPER", "ClaimGroup", "claim_group", "claim_groups", "chapter_reference", "claim_markdown",
           "group_markdown", "summary_markdown", "markdown_table", "page_values", "write_downloads", "VALUES_ENV"]


def markdown_table(*, statuses=STATUSES, literature=True, values=None):
    """The claims with these statuses as a MyST table (the errata page): the claim and its statement, the stated
    and the computed value typeset, a status badge with the reason, and the chapter that checks it, by its title.

    A reason that several claims share (the four numbers of Eq. (20)) is written out at the first of them; the
    others point to it. ``values``: what :func:`computed_values` returned for these claims (by default each is
    computed here); a claim the package does not compute shows "not computed". At phone width the table stacks
    (:func:`ledger_display.stacking_table`).

    ``literature=False`` leaves out the claims beyond the paper (:data:`BEYOND_THE_PAPER`: chapter 12's claims about
    the command, ``tool-`` ids, and chapter 13's published statements, ``lit-`` ids): the paper's errata are the
    paper's claims only.

    >>> from derivations.claims import REGISTRY
    >>> zeros = {i: (0, None) for i in REGISTRY}
    >>> markdown_table(statuses=("differs",), values=zeros).splitlines()[1]
    '| claim | stated | computed | status | checked in |'
    >>> table = markdown_table(statuses=("differs",), literature=False, values=zeros)
    >>> "lit-" in table or "tool-" in table
    False
    """
    from .claims import REGISTRY

    shown = [c for c in claims().values() if c.status in statuses and (literature or claim_group(c.id) not in BEYOND_THE_PAPER)]
    if values is None:
        values = computed_values(ids=[c.id for c in shown if c.id in REGISTRY])
    lines = ["| claim | stated | computed | status | checked in |", "|---|---|---|---|---|"]
    first_with = {}
    for c in shown:
        if c.id in REGISTRY:
            value, given = values[c.id]
            stated, computed = (table_cell(t) for t in Check.of(c, value, given).latex_cells())
        else:
            stated, computed = table_cell(value_markdown(c.value)), "not computed here"
        reason = reason_markdown(c) if c.reason else ""
        if reason and reason in first_with:
            reason = f"the same reason as {claim_link(first_with[reason])}, above"
        elif reason:
            first_with[reason] = c.id
        status = badge(c.status) + (f" {table_cell(reason)}" if reason else "")
        claim_text = f"**`{c.id}`** ({escape_markdown(c.where)}): {table_cell(statement_markdown(c))}"
        lines.append("| " + " | ".join([claim_text, stated, computed, status, chapter_reference(c)]) + " |")
    return stacking_table("\n".join(lines), kind="errata")


# The ledger page's sections, in the paper's order: (key, heading, rule on the claim id).
# A claim's id names where the paper first states it: eq7-... Eq. (7), s22-... Section 2.2,
# fig5-... the caption of Fig. 5, appA-... Appendix A, count-... the number of spheres of a
# packing (implied by Fig. 1 and the array captions), lit-... a statement of another paper that chapter 13
# compares with, tool-... the book's own claim about its command that chapter 12 checks (neither the paper's). The arrays of Figs. 3 and 5 are one topic
# across Sections 2.1, 2.2 and Appendix A, so the ids naming one (fig3-, fig5-, -array-) form a
# group of their own and the section rules exclude them. The rules are disjoint: every claim
# matches exactly one of them (claim_group raises otherwise).
GROUPS = (
    ("section-2", "Section 2: the three cubic cells without rotation", r"^eq[1-3]-"),
    ("section-2-1", "Section 2.1: the FCC cell", r"^(?!.*-array-)(eq[45]|s21)-"),
    ("section-2-2", "Section 2.2: the BCC cell", r"^(?!.*-array-)(eq[67]|s22)-"),
    ("section-2-3", "Section 2.3: the SC cell in shear", r"^(eq8|s23|fig7)-"),
    ("arrays", "Figs. 3 and 5: arrays of cells", r"^fig[35]-|-array-"),
    ("section-3", "Section 3: isotropic homogenization", r"^(eq(9|1[0-6])|s3)-"),
    ("section-4", "Section 4: random specimens", r"^(s4|fig9)-"),
    ("section-5", "Section 5: the literature and the experiments", r"^(eq(1[7-9]|20)|s5)-"),
    ("section-6", "Section 6: conclusions", r"^s6-"),
    ("appendix-a", "Appendix A: the lone FCC cell with rotation, solved", r"^(?!.*-array-)appA-"),
    ("counts", "The number of spheres in the cells and arrays", r"^count-"),
    ("tool", "Beyond the paper: the command on packings made by LAMMPS and jax-md (chapter 12)", r"^tool-"),
    ("literature", "Beyond the paper: published results on moduli against coordination (chapter 13)", r"^lit-"),
)

#: The groups of claims that are not the paper's (the book's command, the jamming literature): no errata of the paper.
BEYOND_THE_PAPER = ("tool", "literature")


@dataclass(frozen=True)
class ClaimGroup:
    """One section of the ledger page: a part of the paper and the ids of the claims it states.

    ``target`` is the MyST target of its heading on the page (``ledger-<key>``).

    >>> claim_groups()[0].target
    'ledger-section-2'
    """

    key: str
    title: str
    rule: str
    ids: tuple

    @property
    def target(self):
        return f"ledger-{self.key}"


def claim_group(claim_id):
    """The key of the ledger page's group holding a claim (see ``GROUPS`` for the rule).

    >>> claim_group("eq7-bcc-C1"), claim_group("s22-bcc-array-min"), claim_group("appA-eq-a5")
    ('section-2-2', 'arrays', 'appendix-a')
    """
    claim(claim_id)
    keys = [key for key, _, rule in GROUPS if re.search(rule, claim_id)]
    if len(keys) != 1:
        raise ValueError(f"ledger id {claim_id!r} matches {len(keys)} of the page's groups {keys}; "
                         "name it after where the paper states it or add a rule to ledger_page.GROUPS")
    return keys[0]


def claim_groups():
    """The ledger page's groups in the paper's order, each with its claims' ids in the ledger's order.

    Every claim is in exactly one group:

    >>> groups = claim_groups()
    >>> sorted(i for g in groups for i in g.ids) == sorted(claims())
    True
    >>> [g.title for g in groups if "count-fcc-cell" in g.ids]
    ['The number of spheres in the cells and arrays']
    """
    ids = {key: [] for key, _, _ in GROUPS}
    for claim_id in claims():
        ids[claim_group(claim_id)].append(claim_id)
    return tuple(ClaimGroup(key, title, rule, tuple(ids[key])) for key, title, rule in GROUPS)


def chapter_reference(entry, *, root=ROOT):
    """The chapter that checks a claim as a MyST {doc} link labelled by its title (plain text if not written yet).

    >>> chapter_reference(claim("count-fcc-cell")).startswith("{doc}`1. ")
    True
    >>> chapter_reference(claim("count-fcc-cell")).endswith(" </notebooks/01-cubic-cells-without-rotation>`")
    True
    """
    title = chapter_title(entry.notebook, root=root)
    path = Path(entry.notebook)
    if title is None:
        return f"{escape_markdown(path.stem)} (planned)"
    title = title.replace("`", "'").replace("<", "\\<")
    return f"{{doc}}`{title} </{path.with_suffix('').as_posix()}>`"


#: Set by the test command when it builds the book: a JSON file (``ledger_values``) of the values its session computed.
VALUES_ENV = "GRANULAR_LEDGER_VALUES"


def page_values():
    """The values the ledger page shows: every claim computed now, or those named by ``$GRANULAR_LEDGER_VALUES``.

    The test command computes every claim once (the ledger tests) and, when it
    builds the book, hands them to the page in a JSON file named by that
    variable (``ledger_values.dump_values``; never a pickle: nothing in the file
    runs); the file must hold (value, given) for exactly the claims the package computes.

    >>> import os
    >>> os.environ.get(VALUES_ENV) is None or isinstance(page_values(), dict)
    True
    """
    from .claims import REGISTRY
    from .ledger_values import load_values

    path = os.environ.get(VALUES_ENV)
    if not path:
        return computed_values()
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"${VALUES_ENV} = {path}: not a readable file of the ledger's values ({error})") from None
    values = load_values(text, where=path)
    if set(values) != set(REGISTRY):
        raise ValueError(f"${VALUES_ENV} = {path}: expected {{claim id: (value, given)}} for exactly the "
                         f"{len(REGISTRY)} claims the package computes")
    return values


def write_downloads(folder, *, values=None, stem="ledger"):
    """Write the ledger as ``<stem>.csv`` and ``<stem>.json`` into ``folder``; return the two paths.

    The ledger page does this at build time and links both files with MyST's {download} role.

    >>> import tempfile
    >>> from derivations.claims import REGISTRY
    >>> zeros = {i: (0, None) for i in REGISTRY}  # stand-in values (by default every claim is computed: a minute)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     [p.name for p in write_downloads(folder, values=zeros)]
    ['ledger.csv', 'ledger.json']
    """
    folder = Path(folder)
    if values is None:
        values = computed_values()
    paths = folder / f"{stem}.csv", folder / f"{stem}.json"
    for path, text in zip(paths, (csv_table(values=values), json_text(values=values))):
        validate.write_atomically(path, text)
    return paths


def _values_markdown(entry, computed):
    """The stated and computed values of a claim block, typeset, and whether they are display maths: beside
    each other on one line (which wraps on a phone), or, when either is a long formula, one above the other."""
    if computed is None:
        stated, computed_text = value_markdown(entry.value), "not computed here"
    else:
        value, given = computed
        stated, computed_text = Check.of(entry, value, given).latex_cells()
    long = [re.fullmatch(r"\$([^$]*)\$", t) for t in (stated, computed_text)]
    if any(m and len(m.group(1)) > LONG_FORMULA for m in long):
        shown = [f"$$\n{m.group(1)}\n$$" if m else t for m, t in zip(long, (stated, computed_text))]
        return [f"**Stated**\n\n{shown[0]}", f"**Computed**\n\n{shown[1]}"], True
    return [f"**Stated** {stated} · **Computed** {computed_text}"], False


LONG_FORMULA = 70  # LaTeX characters: a longer value is typeset as display maths, which scrolls on a phone


def claim_markdown(claim_id, *, values=None):
    """One claim of the ledger page as a MyST block (a card): its target, status badge, id and where the
    paper states it; the statement; the stated and computed values typeset side by side; the tolerance
    of a number; why, for a claim not reproduced; the chapter that checks it, by its title.

    ``values``: what :func:`computed_values` returned (by default the claim is computed here).

    >>> text = claim_markdown("count-bcc-cell", values={"count-bcc-cell": (9, None)})
    >>> text.splitlines()[0]
    '(claim-count-bcc-cell)='
    >>> "{bdg-success}`reproduced`" in text and "**Stated** $9$ · **Computed** $9$" in text
    True
    """
    from .claims import REGISTRY

    entry = claim(claim_id)
    if entry.id not in REGISTRY:
        computed = None
    elif values is not None:
        computed = values[entry.id]
    else:
        computed = compute(entry.id)
    target = claim_target(entry.id)
    # docutils lower-cases the id of a MyST target; a link to the id as spelled needs its own anchor
    anchor = f'<span id="{target}"></span>' if target != target.lower() else ""
    shown, display = _values_markdown(entry, computed)
    tolerance = f"tolerance $\\pm {latex_value(float(entry.tolerance))}$" if entry.kind == "number" else ""
    lines = [
        f"({target})=",
        "::::{card}",
        f":class-card: ledger-claim ledger-{entry.status.replace(' ', '-')}",
        ":shadow: none",
        ":margin: 0 2 0 0",
        "",
        f"{anchor}{badge(entry.status)} **`{entry.id}`** · *{escape_markdown(entry.where)}*\\",
        statement_markdown(entry),
        "",
    ]
    checked = f"checked in {chapter_reference(entry)}"
    if display:  # display maths: the tolerance and the chapter on lines of their own
        lines += [text + "\n" for text in shown] + ([tolerance[0].upper() + tolerance[1:], ""] if tolerance else [])
        lines += [checked[0].upper() + checked[1:], ""]
    else:  # the values (and tolerance), and on the next line the chapter
        lines += [shown[0] + (f" · {tolerance}" if tolerance else "") + "\\", checked, ""]
    if entry.reason:  # why it is not reproduced, or (reproduced) the criterion a threshold of ours sets
        label = "Criterion" if entry.status == "reproduced" else "Why"
        lines += [f"*{label}:* {reason_markdown(entry)}", ""]
    lines += ["::::", ""]
    return "\n".join(lines)


def group_markdown(key, *, values=None):
    """The claims of one group of the ledger page (see :func:`claim_groups`) as MyST blocks, in ledger order.

    >>> group_markdown("section-6", values=computed_values(ids=["s6-chang-not-upper-bound"])).count("(claim-")
    1
    """
    group = next((g for g in claim_groups() if g.key == key), None)
    if group is None:
        raise KeyError(f"no group {key!r} on the ledger page; the groups are {[k for k, _, _ in GROUPS]}")
    return "\n".join(claim_markdown(i, values=values) for i in group.ids)


def summary_markdown():
    """The count summary at the top of the ledger page: the claims per status (badges), then per group (linked).

    >>> print(summary_markdown().splitlines()[0])  # doctest: +ELLIPSIS
    {bdg-success}`... reproduced` {bdg-primary}`... by construction` {bdg-warning}`... differs` ... of **...** claims.
    """
    counts = status_counts()
    lines = [" ".join(badge(s, f"{n} {s}") for s, n in counts.items()) + f" of **{sum(counts.values())}** claims.", ""]
    for group in claim_groups():
        by_status = Counter(claims()[i].status for i in group.ids)
        badges = " ".join(badge(s, f"{by_status[s]} {s}") for s in STATUSES if by_status[s])
        lines.append(f"- [{escape_markdown(group.title)}](#{group.target}): {badges}")
    return "\n".join(lines)
