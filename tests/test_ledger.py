"""The ledger: every stated number present, every reproduced claim checked by its notebook and recomputed."""
import csv
import dataclasses
import io
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from derivations import ledger, paper, validate
from derivations.claims import REGISTRY

ROOT = Path(__file__).resolve().parents[1]
CLAIMS = ledger.claims()
CHECK_CALL = re.compile(r"""ledger\.check\(\s*["']([A-Za-z0-9-]+)["']""")


def notebook_source(path):
    cells = json.loads((ROOT / path).read_text())["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")


def checked_ids(path):
    """Claim ids whose ledger.check line is in the notebook's stored outputs (nbval keeps those outputs honest)."""
    cells = json.loads((ROOT / path).read_text())["cells"]
    outputs = [o for c in cells if c["cell_type"] == "code" for o in c.get("outputs", [])]
    text = "\n".join("".join(o.get("text", "")) + "\n" + "".join(o.get("data", {}).get("text/plain", ""))
                     for o in outputs)
    return set(re.findall(r"^([A-Za-z0-9-]+): stated .*: (?:reproduced|by construction|differs)", text, flags=re.M))


def test_ids_are_well_formed():
    assert all(re.fullmatch(r"[A-Za-z0-9-]+", i) for i in CLAIMS)


@pytest.mark.parametrize("claim_id", [i for i, c in CLAIMS.items() if c.status in paper.CHECKED_STATUSES])
def test_reproduced_claim_is_checked_by_its_notebook(claim_id):
    entry = CLAIMS[claim_id]
    assert (ROOT / entry.notebook).exists(), f"{claim_id}: notebook {entry.notebook} does not exist"
    assert claim_id in checked_ids(entry.notebook), f"no ledger.check output for {claim_id} in {entry.notebook}"


@pytest.mark.parametrize("claim_id", [i for i, c in CLAIMS.items() if c.status in paper.CHECKED_STATUSES])
def test_reproduced_claim_is_recomputed_by_the_package(claim_id, computed_once, monkeypatch):
    assert claim_id in REGISTRY, f"{claim_id} is {CLAIMS[claim_id].status} but derivations.claims does not compute it"
    monkeypatch.setattr(ledger, "compute", computed_once)
    ledger.verify(claim_id)


def test_every_computation_belongs_to_a_reproduced_or_differing_claim():
    assert not set(REGISTRY) - set(CLAIMS), "computations for claims the ledger does not have"
    idle = [i for i in REGISTRY if CLAIMS[i].status not in paper.CHECKED_STATUSES]
    assert not idle, f"computed but marked pending: {idle}"


def test_notebooks_check_only_claims_the_ledger_has():
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        ids = set(CHECK_CALL.findall(notebook_source(nb))) | checked_ids(nb)
        assert ids <= set(CLAIMS), f"{nb.name} checks unknown claims {ids - set(CLAIMS)}"


def test_pending_and_unreproducible_claims_say_why():
    for c in CLAIMS.values():
        if c.status == "pending":
            assert re.match(r"pending \(#\d+\)", c.reason), (c.id, c.reason)
        if c.status in ("by construction", "differs", "not reproducible here", "not comparable"):
            assert len(c.reason) > 20, (c.id, c.reason)


# The structure of the paper (not its results): every numbered equation and every figure
# that states or shows a number must have at least one ledger entry.
EQUATIONS = [f"Eq. ({k})" for k in range(1, 21)] + [f"(A.{k})" for k in range(1, 17)]
FIGURES = [f"Fig. {k}" for k in (2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)]


@pytest.mark.parametrize("label", EQUATIONS + FIGURES)
def test_every_equation_and_figure_of_the_paper_is_in_the_ledger(label):
    where = [c.where for c in CLAIMS.values()]
    number = label.split("(")[-1].rstrip(")") if label.startswith(("Eq", "(")) else label.split()[-1]
    if label.startswith("Fig"):
        pattern = rf"Figs?\.[^;]*\b{number}\b"
    elif label.startswith("(A"):
        pattern = rf"\({re.escape(number)}\)"
    else:
        pattern = rf"Eqs?\.[^;]*\({number}\)"
    assert any(re.search(pattern, w) for w in where), f"no ledger entry cites {label}"


def test_ledger_has_the_foundation_claims_reproduced():
    required = ["count-fcc-2", "count-fcc-3", "count-fcc-7", "count-bcc-9", "count-bcc-18", "count-bcc-27",
                "eq1-fcc-C1", "eq2-bcc-C1", "eq3-sc-C3", "eq4-fcc-nu", "eq6-bcc-nu"]
    assert all(CLAIMS[i].status == "reproduced" for i in required)


def test_check_rejects_a_wrong_or_inexact_value():
    with pytest.raises(AssertionError, match="does NOT reproduce"):
        ledger.check("count-fcc-2", 64)
    with pytest.raises(AssertionError, match="does NOT reproduce"):
        ledger.check("eq4-fcc-nu", sympy.sympify("(1 - alpha)/(2 + alpha)", locals={"alpha": sympy.Symbol("alpha")}))
    with pytest.raises(AssertionError, match="does NOT reproduce"):  # a float is not an exact result
        ledger.check("eq3-sc-C2", sympy.Float(0.0))
    with pytest.raises(KeyError, match="no claim"):
        ledger.check("eq99-nothing", 1)


@pytest.mark.parametrize("status", ["pending", "not reproducible here", "not comparable"])
def test_check_refuses_a_claim_neither_reproduced_nor_differing(status, monkeypatch):
    entry = next(iter(CLAIMS.values()))
    other = dataclasses.replace(entry, status=status, reason="pending (#6): a test entry")
    monkeypatch.setattr(paper, "claims", lambda path=paper.CLAIMS_FILE: {other.id: other})
    with pytest.raises(AssertionError, match=status):
        ledger.check(other.id, entry.value)


def test_command_line_prints_table_counts_and_json(capsys, computed_once, monkeypatch):
    # the table computes nothing: run it as a user would (about a second), the exit code included
    table = subprocess.run([sys.executable, "-m", "derivations.ledger"], capture_output=True, text=True,
                           check=True, cwd=ROOT).stdout
    counts = ledger.status_counts()
    assert f"reproduced: {counts['reproduced']}" in table and f"(total {len(CLAIMS)})" in table
    # --json and --csv in-process, every claim computed once for the module (shared with the tests above)
    monkeypatch.setattr(ledger, "compute", computed_once)
    assert ledger.main(["--json"]) == 0
    text = capsys.readouterr().out
    entries = json.loads(text)
    assert [e["id"] for e in entries] == list(CLAIMS)
    by_id = {e["id"]: e for e in entries}
    assert by_id["count-bcc-27"]["computed"] == "41635" and by_id["count-bcc-27"]["stated"] == "41635"
    assert all(e["computed"] is not None for e in entries if e["status"] in paper.CHECKED_STATUSES)
    assert all((e["computed"] is None) == (e["id"] not in REGISTRY) for e in entries)
    assert text == ledger.json_text(values=ledger.computed_values())  # what --json prints is json_text
    assert ledger.main(["--csv"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert [r["id"] for r in rows] == list(CLAIMS) and tuple(rows[0]) == ledger.CSV_COLUMNS
    assert all(r["computed"] == (by_id[r["id"]]["computed"] or "") for r in rows)


def test_command_line_refuses_json_and_csv_together(capsys):
    with pytest.raises(SystemExit) as exit_:
        ledger.main(["--json", "--csv"])
    assert exit_.value.code == 2 and "not allowed with argument" in capsys.readouterr().err


# ledger.agrees, the comparison of a computed value with the stated one, branch by branch.
# A number agrees when |computed - stated| <= tolerance: the tolerance is absolute (the
# ledger has no relative one) and its boundary is inclusive.
def number_claim(stated, tolerance, status="reproduced"):
    """A number claim of the ledger with another stated value and tolerance."""
    return dataclasses.replace(CLAIMS["s21-fcc-xi-decimal"], stated=stated, tolerance=tolerance, status=status)


def test_a_number_just_inside_its_tolerance_agrees_and_just_outside_does_not():
    entry = CLAIMS["s21-fcc-xi-decimal"]  # 0.733, tolerance 0.0005
    assert (entry.kind, entry.value, entry.tolerance) == ("number", 0.733, 0.0005)
    for computed in (0.733, 0.7334, 0.7326, 0.73349, 0.73251):
        assert ledger.agrees(entry, computed), computed
    for computed in (0.7336, 0.7324, 0.73351, 0.73249, 0.733 + 1, -0.733, 0.0):
        assert not ledger.agrees(entry, computed), computed


def test_a_number_exactly_at_its_tolerance_agrees():
    entry = number_claim(0.5, 0.25)  # every value here is a binary fraction: no rounding at the boundary
    assert ledger.agrees(entry, 0.75) and ledger.agrees(entry, 0.25)
    assert not ledger.agrees(entry, float.fromhex("0x1.8000000000001p-1"))  # the next float above 0.75
    # two floats below 0.25 (0.5 minus the next one rounds back to exactly 0.25 from above)
    assert not ledger.agrees(entry, float.fromhex("0x1.ffffffffffffep-3"))


def test_the_tolerance_of_a_number_is_absolute_not_relative():
    assert ledger.agrees(number_claim(1000.0, 0.5), 1000.4)  # off by 4e-4 of the stated value
    assert not ledger.agrees(number_claim(1000.0, 0.5), 1000.6)  # 6e-4 of it, but beyond 0.5
    assert ledger.agrees(number_claim(0.001, 0.5), 0.4)  # 400 times the stated value, yet within 0.5
    assert not ledger.agrees(number_claim(0.001, 0.5), 0.502)


def test_a_number_accepts_exact_and_numeric_computed_values():
    entry = CLAIMS["s21-fcc-xi-decimal"]  # 0.733 +- 0.0005: 11/15 = 0.7333... is within it
    for computed in (sympy.Rational(11, 15), sympy.Float(0.7333), sympy.sympify("11/15"), 11 / 15):
        assert ledger.agrees(entry, computed), computed
    assert ledger.agrees(number_claim(0.7071, 1e-4), sympy.sqrt(2) / 2)  # an exact irrational, evaluated
    boundary = number_claim(0.5, 0.25)
    assert ledger.agrees(boundary, sympy.Rational(3, 4)) and ledger.agrees(boundary, sympy.Integer(1) / 4)
    assert ledger.agrees(boundary, 1 - sympy.Rational(1, 4)) and ledger.agrees(number_claim(2.0, 0.5), 2)
    assert not ledger.agrees(boundary, sympy.Rational(3, 4) + sympy.Rational(1, 10**9))
    assert not ledger.agrees(boundary, sympy.Rational(4, 5))  # 0.3 from 0.5
    assert not ledger.agrees(entry, sympy.Rational(3, 4))


def test_a_number_read_as_text_is_compared_as_a_float():
    # YAML reads 1e-3 (no decimal point) as text; the ledger's float() of stated and tolerance copes with it
    entry = number_claim("0.5", "2.5e-1")
    assert ledger.agrees(entry, 0.75) and not ledger.agrees(entry, 0.76)


def test_a_number_that_is_not_a_number_never_agrees():
    entry = number_claim(0.5, 0.25)
    for computed in (float("nan"), float("inf"), -float("inf"), sympy.nan, sympy.oo):
        assert not ledger.agrees(entry, computed), computed
    with pytest.raises(TypeError):  # a value still in symbols cannot be compared with a number
        ledger.agrees(entry, sympy.Symbol("alpha") / 2)


def test_given_applies_to_exact_claims_only():
    with pytest.raises(ValueError, match="exact claims only"):
        ledger.agrees(CLAIMS["s21-fcc-xi-decimal"], 0.733, {"xi": 0})
    with pytest.raises(ValueError, match="exact claims only"):
        ledger.agrees(CLAIMS["count-bcc-cell"], 9, {"xi": 0})


def test_an_exact_claim_with_given_parameters_is_compared_after_substituting_them():
    entry = CLAIMS["s21-eq4star"]  # (1 - alpha_star)/(3 + alpha_star)
    alpha = sympy.Symbol("alpha")
    computed = (15 - 11 * alpha) / (45 + 11 * alpha)  # the same with alpha_star = 11 alpha / 15
    assert ledger.agrees(entry, computed, {"alpha_star": sympy.Rational(11, 15) * alpha})
    assert not ledger.agrees(entry, computed)
    assert not ledger.agrees(entry, computed, {"alpha_star": alpha})
    assert ledger.agrees(entry, "(15 - 11*alpha)/(45 + 11*alpha)", {"alpha_star": "11*alpha/15"})  # text is sympified
    assert not ledger.agrees(entry, computed.subs(alpha, 1.0), {"alpha_star": sympy.Rational(11, 15)})  # a float


def test_an_exact_claim_agrees_with_an_exact_equal_value_only():
    entry = CLAIMS["eq3-sc-C2"]  # 0
    assert ledger.agrees(entry, 0) and ledger.agrees(entry, sympy.Integer(0)) and ledger.agrees(entry, "0")
    assert ledger.agrees(entry, sympy.sqrt(2) ** 2 - 2)  # equal after simplification
    assert not ledger.agrees(entry, 0.0) and not ledger.agrees(entry, sympy.Float(0))  # a float, even zero
    assert not ledger.agrees(entry, sympy.Rational(1, 10**12))


def test_a_count_agrees_with_the_same_whole_number_only():
    entry = CLAIMS["count-bcc-cell"]  # 9
    for computed in (9, sympy.Integer(9), 9.0):
        assert ledger.agrees(entry, computed), computed
    for computed in (8, 10, 9.5, 8.999999, sympy.Rational(19, 2)):
        assert not ledger.agrees(entry, computed), computed


def test_a_statement_agrees_with_an_equal_value_only():
    assert ledger.agrees(CLAIMS["appA-eq-a14"], True) and not ledger.agrees(CLAIMS["appA-eq-a14"], False)
    entry = CLAIMS["s3-xi-limits"]
    assert ledger.agrees(entry, entry.stated) and not ledger.agrees(entry, entry.stated + " ")


def test_check_of_a_number_within_and_beyond_its_tolerance():
    assert ledger.check("s21-fcc-xi-decimal", sympy.Rational(11, 15)).status == "reproduced"
    with pytest.raises(AssertionError, match=r"does NOT reproduce \(tolerance 0.0005\)"):
        ledger.check("s21-fcc-xi-decimal", 0.7336)
    differs = CLAIMS["fig5-bcc-zeta-18"]  # 0.98 +- 0.005, marked differs: 0.964 is what the package fits
    assert (differs.status, differs.tolerance) == ("differs", 0.005)
    assert ledger.check(differs.id, 0.964).status == "differs"
    with pytest.raises(AssertionError, match="now reproduces"):
        ledger.check(differs.id, 0.976)


# ---------------------------------------------------------------------------------------------
# A value of the wrong type for the claim's kind is refused by check, never compared.

@pytest.mark.parametrize("claim_id, bad", [
    ("appA-eq-a14", 1), ("appA-eq-a14", 1.0), ("appA-eq-a14", "True"), ("appA-eq-a14", None),  # stated True
    ("s21-fcc-xi-decimal", True), ("s21-fcc-xi-decimal", "0.733"), ("s21-fcc-xi-decimal", float("nan")),
    ("s21-fcc-xi-decimal", float("inf")), ("s21-fcc-xi-decimal", sympy.nan), ("s21-fcc-xi-decimal", sympy.Symbol("x")),
    ("count-bcc-cell", 9.0), ("count-bcc-cell", True), ("count-bcc-cell", "9"), ("count-bcc-cell", sympy.Rational(9, 1) / 2),
    ("eq3-sc-C2", float("nan")), ("eq3-sc-C2", False), ("eq3-sc-C2", "0"), ("eq3-sc-C2", sympy.nan), ("eq3-sc-C2", sympy.zoo),
    ("s3-xi-limits", True)])  # stated as text
def test_check_refuses_a_value_of_the_wrong_type(claim_id, bad):
    with pytest.raises(ValueError, match=rf"^{claim_id}: computed value .* is not "):
        ledger.check(claim_id, bad)


def test_check_accepts_each_kind_in_its_types():
    import numpy as np

    assert ledger.check("appA-eq-a14", np.bool_(True)).status == "reproduced"
    assert ledger.check("count-bcc-cell", np.int64(9)).status == "reproduced"
    assert ledger.check("count-bcc-cell", sympy.Integer(9)).status == "reproduced"
    assert ledger.check("s21-fcc-xi-decimal", np.float64(0.733)).status == "reproduced"
    assert ledger.check("s21-fcc-xi-decimal", sympy.Rational(11, 15)).status == "reproduced"
    assert ledger.check("eq3-sc-C2", 0).status == "reproduced"
    for inexact in (sympy.Float(0.0), 0.0, np.float64(0.0)):  # a float is compared with an exact claim, and fails
        with pytest.raises(AssertionError, match="does NOT reproduce"):
            ledger.check("eq3-sc-C2", inexact)
    with pytest.raises(ValueError, match="given = .* must be a dict"):
        ledger.check("eq7-bcc-C1", *ledger.compute("eq7-bcc-C1")[:1], [("xi", 0)])


# ---------------------------------------------------------------------------------------------
# "by construction": compared (it must agree), shown as such, not counted as reproduced.

def test_a_claim_by_construction_is_compared_and_says_it_cannot_fail():
    entry = CLAIMS["s4-spheres-small"]
    assert entry.status == "by construction" and "paper's sizes" in entry.reason
    result = ledger.check(entry.id, 3430)
    assert result.status == "by construction"
    assert str(result) == f"s4-spheres-small: stated 3430, computed 3430: by construction ({entry.reason})"
    assert "{bdg-primary}`by construction`" in result._repr_markdown_() and "*Why:*" in result._repr_markdown_()
    with pytest.raises(AssertionError, match="does NOT reproduce"):
        ledger.check(entry.id, 3431)


def test_the_counts_keep_by_construction_apart_from_reproduced():
    counts = ledger.status_counts()
    assert tuple(counts) == paper.STATUSES and sum(counts.values()) == len(CLAIMS)
    assert counts["by construction"] == sum(c.status == "by construction" for c in CLAIMS.values()) >= 5
    by_construction = {i for i, c in CLAIMS.items() if c.status == "by construction"}
    assert {"s4-spheres-small", "s4-spheres-large", "s4-specimens", "s3-alpha-star"} <= by_construction
    from derivations import ledger_page
    assert f"{{bdg-primary}}`{counts['by construction']} by construction`" in ledger_page.summary_markdown()


# ---------------------------------------------------------------------------------------------
# The rewritten checks could fail: each breaks when its physics input does.

def test_eq5_and_eq7_C1_are_compared_at_the_xi_of_another_force(monkeypatch):
    from derivations.claims import ch02_fcc_rotation as ch02, ch03_bcc_rotation as ch03

    assert ch02.EQ5_READ_OFF["C1"] == ch03.EQ7_READ_OFF["C1"] == "F22"
    asked = []
    real = ch02.fcc_xi
    monkeypatch.setattr(ch02, "fcc_xi", lambda **kw: asked.append(kw["read_off"]) or real(**kw))
    ch02.eq5_modulus(modulus="C1")
    assert asked == ["F22"]
    C1, _ = ch02.eq5_modulus(modulus="C1")
    with pytest.raises(AssertionError, match="does NOT reproduce"):  # a xi of F22 other than F11's would fail
        ledger.check("eq5-fcc-C1", C1, {"xi": sympy.Rational(3, 4)})
    C1_bcc, _ = ch03.bcc_eq7(modulus="C1")
    with pytest.raises(AssertionError, match="does NOT reproduce"):
        ledger.check("eq7-bcc-C1", C1_bcc, {"xi": sympy.Rational(1, 2)})


def test_eq8_is_compared_at_the_xi_of_the_pure_shear_energy(monkeypatch):
    from derivations.claims import ch04_sc_shear as ch04

    gaps = ch04.sc_gaps("one gap")
    C3, given = ch04.sc_eq8(gaps=gaps)
    assert given == {"xi": ch04.sc_xi(gaps=gaps, route="pure shear")} == {"xi": sympy.Rational(1, 2)}
    real = ch04.sc_moduli  # break the pure-shear route: its C3 of the gapped cell becomes the ungapped one's
    monkeypatch.setattr(ch04, "sc_moduli", lambda **kw: real(**{**kw, "gaps": ()}))
    with pytest.raises(AssertionError, match="does NOT reproduce"):
        ledger.check("eq8-sc-C3", *ch04.sc_eq8(gaps=gaps))


def test_the_bcc_27_claim_fails_for_a_curve_that_only_grows_away():
    import numpy as np
    from derivations import arrays, response
    from derivations.claims import ch06_arrays as ch06

    a = np.linspace(0.1, 2.0, 20)
    matching = np.where(a <= 1, response.nu_eq4star(a, 1.0, "bcc"), response.nu_eq4star(a, 0.97, "bcc"))
    assert ch06.matches_then_diverges(a, matching, kind="bcc")
    assert not ch06.matches_then_diverges(a, response.nu_eq4star(a, 0.98, "bcc"), kind="bcc")  # uniformly off
    assert not ch06.matches_then_diverges(a, response.nu_eq4star(a, 1.0, "bcc"), kind="bcc")  # never diverges
    # the old test (closer at small alpha) passed for the 9^3 array too, far from Eq. (6); the new one does not
    assert ch06.closer_at_small_alpha(kind="bcc", n=9)
    alphas, nu = arrays.cached("bcc", 9, "free")
    assert not ch06.matches_then_diverges(alphas, nu, kind="bcc")
    with pytest.raises(ValueError, match="alpha_split"):
        ch06.split_zetas(a, matching, kind="bcc", alpha_split=3.0)


def test_no_slip_fails_against_a_friction_below_the_largest_force_ratio(monkeypatch):
    from derivations.claims import ch08_dem as ch08

    assert ch08.SLIP_FREE_MU == 0.1 and ch08.slip_free(kind="fcc")
    monkeypatch.setattr(ch08, "SLIP_FREE_MU", 0.005)  # below the runs' largest |F_t|/|F_n| (0.007)
    assert not ch08.slip_free(kind="fcc") and not ch08.slip_free(kind="bcc")


# ---------------------------------------------------------------------------------------------
# Thresholds we chose are stated in the entry; both fits of zeta are quoted as computed.

def test_claims_on_a_threshold_of_ours_state_it_and_pass_it():
    from derivations.claims import ch06_arrays as ch06, ch08_dem as ch08, ch10_specimens as ch10
    from derivations.claims import ch13_coordination as ch13

    for module in (ch06, ch08, ch10, ch13):
        for claim_id, criterion, threshold, value, margin in module.threshold_margins():
            entry = CLAIMS[claim_id]
            assert entry.reason, claim_id
            if entry.status == "reproduced":
                assert "criterion" in entry.reason and margin > 0, (claim_id, criterion, margin)


@pytest.mark.parametrize("claim_id", ["fig3-fcc-zeta-2", "fig3-fcc-zeta-3", "fig3-fcc-zeta-7", "fig5-bcc-zeta-9",
                                      "fig5-bcc-zeta-18", "fig5-bcc-zeta-27"])
def test_each_zeta_entry_quotes_both_fits_as_computed(claim_id):
    from derivations.claims import ch06_arrays as ch06

    kind, n = ch06.ZETA_CLAIMS[claim_id]
    both = ch06.array_zetas(kind=kind, n=n)
    reason = CLAIMS[claim_id].reason
    assert f"{both['linearised']:.4f} linearised" in reason or f"zeta = {both['linearised']:.4f} by the linearised" in reason
    assert f"{both['nu']:.4f}" in reason and "verdict" in reason


# ---------------------------------------------------------------------------------------------
# claims.yaml: a truncated or corrupted file is refused on load, naming the file and the entry.

def ledger_text():
    return paper.CLAIMS_FILE.read_text()


def load(tmp_path, text):
    path = tmp_path / "claims.yaml"
    path.write_text(text)
    return paper.claims(path)


def test_the_ledger_file_ends_with_its_entry_count():
    lines = ledger_text().rstrip().splitlines()
    assert lines[-1] == paper.end_marker(len(CLAIMS))


@pytest.mark.parametrize("cut", [0.33, 0.5, 0.99])
def test_a_truncated_ledger_file_is_refused(tmp_path, cut):
    text = ledger_text()
    with pytest.raises(validate.InvalidFile, match=r"claims\.yaml: the last line is not"):
        load(tmp_path, text[:int(len(text) * cut)])


def test_lost_or_added_entries_are_refused(tmp_path):
    text = ledger_text()
    first = text.index("- id: count-bcc-cell")
    second = text.index("- id: count-sc-cell")
    n = len(CLAIMS)
    with pytest.raises(ValueError, match=rf"claims\.yaml: holds {n - 1} entries but its last line declares {n}"):
        load(tmp_path, text[:first] + text[second:])
    with pytest.raises(ValueError, match="does not match|not valid YAML|last line"):
        load(tmp_path, "")


@pytest.mark.parametrize("anchor, old, new, message", [
    ("count-bcc-cell", "- id: count-bcc-cell\n", "- id: 12\n", "id must be text"),
    ("count-bcc-cell", "- id: count-bcc-cell\n", "- id: count-fcc-cell\n", "appears twice"),
    ("count-bcc-cell", "  stated: 9\n", "  stated: nine\n", "a count's stated value must be a whole number"),
    ("count-bcc-cell", "  stated: 9\n", "  stated: 9.5\n", "a count's stated value must be a whole number"),
    ("count-bcc-cell", "  stated: 9\n", "  stated: true\n", "a count's stated value must be a whole number"),
    ("eq1-fcc-C1", "  stated: (K_n + K_t)/(sqrt(2)*R)\n", "  stated: (K_n + K_t)/(sqrt(2)*R\n", "does not parse"),
    ("s21-fcc-xi-decimal", "  stated: 0.733\n", "  stated: .nan\n", "'.nan' is not a finite number"),
    ("s21-fcc-xi-decimal", "  stated: 0.733\n", "  stated: '0.733'\n", "must be a finite number, got '0.733' (text"),
    ("s21-fcc-xi-decimal", "  tolerance: 0.0005\n", "  tolerance: -0.0005\n", "tolerance must be a finite number >= 0"),
    ("s21-fcc-xi-decimal", "  tolerance: 0.0005\n", "  tolerance: .nan\n", "'.nan' is not a finite number"),
    ("s21-fcc-xi-decimal", "  tolerance: 0.0005\n", "  tolerance: 'nan'\n", "tolerance must be a finite number >= 0"),
    ("s21-fcc-xi-decimal", "  tolerance: 0.0005\n", "  tolerance: 0\n", "a number needs a positive tolerance"),
    ("count-bcc-cell", "  status: reproduced\n", "  status: reproducd\n", "status 'reproducd' is not one of"),
    ("count-bcc-cell", "  kind: count\n", "  kind: integer\n", "kind 'integer' is not one of"),
    ("count-bcc-cell", "  notebook: notebooks/01-cubic-cells-without-rotation.ipynb\n", "  notebook: 12\n",
     "notebook must be non-empty text"),
    ("count-bcc-cell", "  reason: ''\n", "  reason: 3\n", "reason must be text"),
    ("count-bcc-cell", "  where: ", "  whre: ", "has keys"),
    ("appA-eq-a14", "  stated: true\n", "  stated: 1\n", "a claim's stated value must be true, false or non-empty text"),
])
def test_a_corrupted_field_is_refused_naming_the_file_and_the_entry(tmp_path, anchor, old, new, message):
    text = ledger_text()
    block = text.index(f"- id: {anchor}\n")
    at = text.index(old, block)
    broken = text[:at] + new + text[at + len(old):]
    with pytest.raises(validate.InvalidFile, match=rf"claims\.yaml: .*{re.escape(message)}"):
        load(tmp_path, broken)


def test_a_claim_by_construction_needs_a_reason(tmp_path):
    text = ledger_text()
    at = text.index("- id: count-sc-cell")
    broken = text[:at] + text[at:].replace("  status: reproduced\n", "  status: by construction\n", 1)
    with pytest.raises(ValueError, match=r"'count-sc-cell'\) is 'by construction' and needs a reason"):
        load(tmp_path, broken)


def test_the_command_line_reports_a_corrupted_ledger_and_exits_non_zero(capsys, monkeypatch):
    def broken():
        raise validate.InvalidFile(paper.CLAIMS_FILE, "the last line is not '# end of the ledger: N entries'")

    monkeypatch.setattr(ledger, "claims", broken)
    assert ledger.main([]) == 1
    assert "claims.yaml: the last line is not" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["--js"], ["--json", "extra"], ["--cs"], ["--json", "--csv"], ["--stats"]])
def test_the_command_line_refuses_misuse(argv, capsys):
    with pytest.raises(SystemExit) as exit_:
        ledger.main(argv)
    assert exit_.value.code == 2 and "usage:" in capsys.readouterr().err


def test_json_and_csv_refuse_values_that_lack_claims_and_accept_a_subset():
    with pytest.raises(ValueError, match=r"values lacks \d+ of the claims asked for"):
        ledger.json_text(values={"count-bcc-cell": (9, None)})
    with pytest.raises(ValueError, match="values lacks"):
        ledger.csv_table(values={"count-bcc-cell": (9, None)})
    with pytest.raises(ValueError, match="the ledger does not have"):
        ledger.json_text(values={"eq99-nothing": (9, None)}, ids=["count-bcc-cell"])
    with pytest.raises(ValueError, match="must be a pair"):
        ledger.json_text(values={"count-bcc-cell": 9}, ids=["count-bcc-cell"])
    with pytest.raises(ValueError, match="statuses"):
        ledger.csv_table(statuses="differs")
    rows = json.loads(ledger.json_text(values={"count-bcc-cell": (9, None)}, ids=["count-bcc-cell", "s3-suiker-voigt"]))
    assert [(r["id"], r["computed"]) for r in rows] == [("count-bcc-cell", "9"), ("s3-suiker-voigt", None)]


# ---------------------------------------------------------------- bad input (issue 13)


@pytest.mark.parametrize("call, named", [
    (lambda: ledger.claim_target("nope"), "no claim 'nope'"),
    (lambda: ledger.agrees(None, 1), "not NoneType"),
    (lambda: ledger.expected_type({}), "not dict"),
    (lambda: ledger.check_value_type(None, 1), "not NoneType"),
    (lambda: ledger.check("eq1-fcc-C1", 1, given={"zz": 1}), "given names \\['zz'\\]"),
    (lambda: ledger.json_text(ids="count-fcc-cell"), "ids = 'count-fcc-cell'"),
    (lambda: ledger.computed_values(ids="count-fcc-cell"), "ids = 'count-fcc-cell'"),
    (lambda: ledger.chapter_title(None), "notebook = None"),
    (lambda: ledger.chapter_title(["notebooks/01-x.ipynb"]), r"notebook = \['notebooks/01-x.ipynb'\] must be a path"),
    (lambda: ledger.chapter_title("notebooks/x.ipynb", root={}), r"root = \{\} must be a path"),
    (lambda: ledger.check(123, 1), "claim_id = 123 must be a claim id"),
    (lambda: ledger.compute(["count-fcc-cell"]), r"claim_id = \['count-fcc-cell'\] must be a claim id"),
    (lambda: ledger.csv_table(statuses=123), "statuses = 123: a sequence of"),
    (lambda: ledger.csv_table(statuses=None), "statuses = None: a sequence of"),
    (lambda: ledger.main(123), r"argv = 123 must be a list of the command's arguments as text"),
    (lambda: ledger.main([b"--json"]), r"argv = \[b'--json'\] must be a list"),
    (lambda: ledger.check("s21-eq4star", 0, {"alpha_star": [1]}), r"s21-eq4star: given\['alpha_star'\] = \[1\] \(list\)"),
    (lambda: ledger.agrees(CLAIMS["eq3-sc-C2"], (0,)), r"eq3-sc-C2: computed value \(0,\) \(tuple\) is not a number"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_the_packages_claims_must_name_existing_notebooks(tmp_path, monkeypatch):
    from derivations import paper

    text = paper.CLAIMS_FILE.read_text().replace("notebooks/01-cubic-cells-without-rotation.ipynb",
                                                 "notebooks/01-not-there.ipynb", 1)
    copy = tmp_path / "claims.yaml"
    copy.write_text(text)
    assert len(paper.claims(copy)) == len(paper.claims())  # another file's notebooks are not looked for
    monkeypatch.setattr(paper, "CLAIMS_FILE", copy)  # as if it were the package's own
    paper.claims.cache_clear()
    try:
        with pytest.raises(ValueError, match="notebook 'notebooks/01-not-there.ipynb' does not exist"):
            paper.claims(copy)
    finally:
        monkeypatch.undo()
        paper.claims.cache_clear()
    assert ledger.claim_target("count-fcc-cell") == "claim-count-fcc-cell"


def test_a_notebook_that_cannot_be_read_is_an_invalid_file_naming_it(tmp_path):
    (tmp_path / "notebooks").mkdir()
    (tmp_path / "notebooks" / "01-broken.ipynb").write_text("{")
    with pytest.raises(validate.InvalidFile, match=r"01-broken\.ipynb: cannot be read as a notebook \(JSONDecodeError"):
        ledger.chapter_title("notebooks/01-broken.ipynb", root=tmp_path)


# ---------------------------------------------------------------- the command's output (issue 26)
# The table is the command itself; --json and --csv run its main() in a child whose claims registry and compute()
# are stand-ins (importing the one takes seconds, computing every claim a minute): each form still writes its whole
# output, a computed value for every claim, into the sink.
FAST = ("import sys, types; from derivations import ledger; "
        "sys.modules['derivations.claims'] = types.SimpleNamespace(REGISTRY=dict.fromkeys(ledger.claims())); "
        "ledger.compute = lambda claim_id: (0, None); sys.exit(ledger.main(sys.argv[1:]))")
FORMS = {"table": ["-m", "derivations.ledger"], "json": ["-c", FAST, "--json"], "csv": ["-c", FAST, "--csv"],
         "help": ["-m", "derivations.ledger", "--help"]}


def run_into(form, sink, tmp_path):
    """Run one form of the command with its stdout going to ``sink``: (exit code, stderr)."""
    import os
    import shlex

    command = [sys.executable, *FORMS[form]]
    if sink == "a pipe whose reader has gone":
        read, write = os.pipe()
        os.close(read)  # before the child writes: its first write meets a broken pipe, whatever the output's size
        try:
            child = subprocess.run(command, stdout=write, stderr=subprocess.PIPE, text=True, cwd=ROOT, timeout=300)
        finally:
            os.close(write)
        return child.returncode, child.stderr
    if sink == "head -1":
        script = f"set -o pipefail; {shlex.join(command)} 2>{shlex.quote(str(tmp_path / 'err'))} | head -1 >/dev/null"
        child = subprocess.run(["bash", "-c", script], cwd=ROOT, timeout=300)
        return child.returncode, (tmp_path / "err").read_text()
    if sink == "/dev/full":
        with open("/dev/full", "w") as full:
            child = subprocess.run(command, stdout=full, stderr=subprocess.PIPE, text=True, cwd=ROOT, timeout=300)
        return child.returncode, child.stderr
    assert sink == "a closed stdout"
    child = subprocess.run(["bash", "-c", f"{shlex.join(command)} >&-"], stderr=subprocess.PIPE, text=True, cwd=ROOT,
                           timeout=300)
    return child.returncode, child.stderr


@pytest.mark.parametrize("form", ["table", "json", "csv", "help"])
@pytest.mark.parametrize("sink", ["a pipe whose reader has gone", "head -1"])
def test_output_into_a_pipe_whose_reader_stopped_ends_quietly_with_exit_0(form, sink, tmp_path):
    code, err = run_into(form, sink, tmp_path)
    assert (code, err) == (0, "")


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full here")
@pytest.mark.parametrize("form", ["table", "json", "csv", "help"])
def test_output_onto_a_full_disk_is_a_one_line_error_and_exit_1(form, tmp_path):
    code, err = run_into(form, "/dev/full", tmp_path)
    assert code == 1 and "Traceback" not in err and len(err.splitlines()) == 1, err
    assert err.startswith("python -m derivations.ledger: error: cannot write the output to standard output: No space "
                          "left on device (free some space")


@pytest.mark.parametrize("form", ["table", "json", "csv"])
def test_output_to_a_closed_stdout_is_a_one_line_error_and_exit_1(form, tmp_path):
    code, err = run_into(form, "a closed stdout", tmp_path)
    assert code == 1 and "Traceback" not in err and len(err.splitlines()) == 1, err
    assert "cannot write the output to standard output: standard output is closed (give the command an output" in err


def test_output_that_is_written_whole_exits_0(tmp_path):
    for form in ("json", "csv"):
        out = subprocess.run([sys.executable, *FORMS[form]], capture_output=True, text=True, cwd=ROOT, timeout=300)
        assert out.returncode == 0 and out.stderr == ""
        assert len(out.stdout.splitlines()) > len(CLAIMS)
