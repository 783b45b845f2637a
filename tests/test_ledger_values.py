"""ledger_values: the computed ledger values travel to the book build as JSON, and nothing in the file runs (issue 26).

One claim of every kind the ledger computes (a truth value, an int, a float, text, exact numbers and formulas, with
and without given parameters) reads back equal to itself; the known escapes in an exact value are refused naming
the entry; so is every malformed file, a pickle among them.
"""
import json
import pickle

import pytest
import sympy

from derivations import ledger, ledger_values
from derivations.validate import InvalidFile

ONE_OF_EACH_KIND = ["appA-eq-a14", "eq1-fcc-C1", "s21-fcc-xi-decimal", "count-fcc-cell", "eq3-sc-C2", "appA-eq-a1",
                    "s21-fcc-xi", "s3-xi-limits", "eq5-fcc-C1", "s21-eq4star", "s22-eq6star"]


def test_every_kind_of_computed_value_reads_back_as_itself():
    values = {i: ledger.compute(i) for i in ONE_OF_EACH_KIND}
    back = ledger_values.load_values(ledger_values.dump_values(values), where="values.json")
    assert back == values
    for i in values:  # the same types too: 14 stays an int, True a bool, 11/15 a Rational
        assert type(back[i][0]) is type(values[i][0]), i


@pytest.mark.parametrize("text, says", [
    ("__import__('os').remove('x')", "is not allowed in an expression tree"),
    ("Symbol('K_n').__class__", "is not allowed"),
    ("(lambda: 1)()", "is not allowed"),
    ("exp(Integer(1))", "'exp\\(Integer\\(1\\)\\)' is not allowed"),
    ("Integer(10**400)", "is not allowed"),
    ("Symbol('os')", "not one of the package's symbols"),
    ("Symbol('alpha', positive=True)", "does not print back as itself"),  # not the package's alpha
    ("Add(Integer(1), " * 70 + "Integer(1)" + ")" * 70, "is not allowed"),  # too deep
    ("Integer(1)" + " " * 20_000, "at most 20000 characters"),
])
def test_an_exact_value_that_would_run_is_refused_naming_the_entry(text, says):
    data = json.dumps({"eq1-fcc-C1": {"value": {"exact": text}, "given": None}})
    with pytest.raises(InvalidFile, match=f"values.json: eq1-fcc-C1: .*{says}"):
        ledger_values.load_values(data, where="values.json")


@pytest.mark.parametrize("data, says", [
    (pickle.dumps({"x": (1, None)}).decode("latin-1"), "not JSON"),
    ('{"x": {"value": {"int": 1}, "given": null}, "x": {"value": {"int": 2}, "given": null}}', "'x' appears twice"),
    ('{"x": {"value": {"int": true}, "given": null}}', "x: expected one of"),
    ('{"x": {"value": {"float": NaN}, "given": null}}', "not finite"),
    ('{"x": {"value": {"eval": "1"}, "given": null}}', "x: expected one of"),
    ('{"x": {"value": {"int": 1}}}', "x: expected"),
    ('{"x": {"value": {"int": 1}, "given": [1]}}', "given must be null"),
    ('[1, 2]', "expected {claim id"),
])
def test_a_malformed_values_file_is_refused_naming_it(data, says):
    with pytest.raises(InvalidFile, match=f"values.json: .*{says}"):
        ledger_values.load_values(data, where="values.json")


def test_values_json_cannot_hold_are_refused_when_written():
    with pytest.raises(ValueError, match="not finite"):
        ledger_values.dump_values({"x": (float("inf"), None)})
    with pytest.raises(ValueError, match="a value of type list"):
        ledger_values.dump_values({"x": ([1, 2], None)})
    with pytest.raises(ValueError, match="x: the exact value pi cannot be written"):
        ledger_values.dump_values({"x": (sympy.pi, None)})


def test_the_ledger_page_reads_the_values_file_and_refuses_a_pickle(tmp_path, monkeypatch):
    from derivations import claims, ledger_page

    few = {i: claims.REGISTRY[i] for i in ONE_OF_EACH_KIND[:3]}
    monkeypatch.setattr(claims, "REGISTRY", few)
    values = {i: ledger.compute(i) for i in few}
    path = tmp_path / "values.json"
    path.write_text(ledger_values.dump_values(values))
    monkeypatch.setenv(ledger_page.VALUES_ENV, str(path))
    assert ledger_page.page_values() == values
    path.write_text(ledger_values.dump_values(dict(list(values.items())[:2])))
    with pytest.raises(ValueError, match="for exactly the 3 claims"):
        ledger_page.page_values()
    path.write_bytes(pickle.dumps(values))  # not text: refused before anything reads it
    with pytest.raises(ValueError, match="values.json: not a readable file of the ledger's values"):
        ledger_page.page_values()
    path.write_text(pickle.dumps({"count-fcc-cell": (14, None)}, protocol=0).decode("ascii"))  # a text pickle
    with pytest.raises(InvalidFile, match="values.json: not JSON"):
        ledger_page.page_values()
