"""The claims file read strictly (issue 26): a key twice and YAML 1.1's surprises are errors naming the line."""
import json
import re

import pytest
import yaml

from derivations import paper
from derivations.validate import InvalidFile


def typed(data):
    """The data with the type of every scalar beside it: 1, 1.0 and True are equal in Python, not here."""
    if isinstance(data, dict):
        return {typed(k): typed(v) for k, v in data.items()}
    if isinstance(data, list):
        return [typed(v) for v in data]
    return type(data).__name__, data


def test_the_committed_claims_file_reads_as_safe_load_read_it():
    text = paper.CLAIMS_FILE.read_text()
    assert typed(paper.read_yaml(text)) == typed(yaml.safe_load(text))


def replaced(old, new):
    """The committed claims file with its first ``old`` replaced by ``new``."""
    text = paper.CLAIMS_FILE.read_text()
    at = text.index(old)
    return text[:at] + new + text[at + len(old):]


@pytest.mark.parametrize("old, new, message, at", [
    ("  kind: count\n", "  kind: count\n  stated: 10\n", "the key 'stated' appears twice in one mapping", "stated: 14"),
    ("  where: ", "  id: again\n  where: ", "the key 'id' appears twice in one mapping", "id: again"),
    ("  tolerance: 0\n", "  tolerance: 014\n", "'014' has a leading zero (YAML 1.1 reads 014 as the octal 12", "014"),
    ("  tolerance: 0\n", "  tolerance: 00\n", "'00' has a leading zero", "00"),
    ("  stated: 14\n", "  stated: 1:30\n", "'1:30' is a base-60 number in YAML 1.1", "1:30"),
    ("  stated: 14\n", "  stated: 0x0E\n", "'0x0E' is a hexadecimal, octal or binary number", "0x0E"),
    ("  stated: 14\n", "  stated: 0o16\n", "'0o16' is a hexadecimal, octal or binary number", "0o16"),
    ("  stated: 14\n", "  stated: 1_4\n", "'1_4' is a number with underscores", "1_4"),
    ("  stated: 14\n", "  stated: yes\n", "'yes' is a truth value in YAML 1.1 but text in YAML 1.2", "yes"),
    ("  stated: 14\n", "  stated: Off\n", "'Off' is a truth value in YAML 1.1", "Off"),
    ("  stated: 14\n", "  stated: .inf\n", "'.inf' is not a finite number", ".inf"),
    ("  stated: 14\n", "  stated: -.Inf\n", "'-.Inf' is not a finite number", "-.Inf"),
    ("  stated: 14\n", "  stated: .NaN\n", "'.NaN' is not a finite number", ".NaN"),
    ("  stated: 14\n", "  stated: 1e999\n", "'1e999' is beyond the floats", "1e999"),
    ("  stated: 14\n", "  stated: " + "1" * 101 + "\n", "... is a whole number of more than 100 digits", "1" * 101),
    ("  stated: 14\n", "  stated: &fourteen 14\n", "an anchor or alias", "&fourteen"),
    ("  stated: 14\n", "  stated: !!int '14'\n", "the tag 'tag:yaml.org,2002:int'", "!!int"),
    ("  stated: 14\n", "  stated: !!python/object/apply:os.getcwd []\n", "the tag 'tag:yaml.org,2002:python/object",
     "!!python"),
])
def test_a_key_twice_or_a_surprising_value_is_refused_naming_the_file_and_the_line(tmp_path, old, new, message, at):
    text = replaced(old, new)
    path = tmp_path / "claims.yaml"
    path.write_text(text)
    with pytest.raises(InvalidFile, match=rf"claims\.yaml: line \d+: .*{re.escape(message)}") as refused:
        paper.claims(path)
    line = int(re.search(r"claims\.yaml: line (\d+):", str(refused.value)).group(1))
    assert at in text.splitlines()[line - 1], f"line {line} is {text.splitlines()[line - 1]!r}"


@pytest.mark.parametrize("value, read", [
    ("'014'", "014"), ("'yes'", "yes"), ("'1:30'", "1:30"), ("2002-12-14", "2002-12-14"), ("y", "y"),
    ("'.inf'", ".inf"), ("=", "="), ("<<", "<<"), ("1e-3", 0.001), ("5.0e-05", 5e-05), ("+3", 3), ("-0", 0),
    (".5", 0.5), ("1.", 1.0), ("true", True), ("False", False), ("~", None), ("null", None), ("''", ""),
])
def test_the_forms_yaml_1_2_reads_alike_are_read_and_everything_quoted_is_text(value, read):
    assert typed(paper.read_yaml(f"x: {value}\n")) == typed({"x": read})


def test_a_key_twice_in_a_flow_mapping_on_one_line_is_refused():
    with pytest.raises(InvalidFile, match=r"^<text>: line 1: the key 'a' appears twice .*\(first on line 1\)"):
        paper.read_yaml("{a: 1, a: 2}")


def test_a_number_in_quotes_where_the_ledger_needs_one_is_refused_with_the_fix(tmp_path):
    text = replaced("  stated: 14\n", "  stated: '14'\n")
    path = tmp_path / "claims.yaml"
    path.write_text(text)
    with pytest.raises(InvalidFile, match=r"a count's stated value must be a whole number, got '14' \(text: write "
                                          r"the number without quotes\)"):
        paper.claims(path)


def test_a_yaml_syntax_error_names_the_line():
    with pytest.raises(InvalidFile, match=r"^f\.yaml: line 2: is not valid YAML"):
        paper.read_yaml("a: [1\nb: 2\n", path="f.yaml")


@pytest.mark.parametrize("call, named", [
    (lambda: paper.claims(123), r"path = 123 must be the path of a claims file \(str or pathlib.Path\)"),
    (lambda: paper.claims(["claims.yaml"]), r"path = \['claims.yaml'\] must be the path of a claims file"),
    (lambda: paper.claims(b"claims.yaml"), r"path = b'claims.yaml' must be the path"),
    (lambda: paper.claims(""), r"path = '' must be the path"),
    (lambda: paper.claim(123), r"claim_id = 123 must be a claim id: text such as 'count-fcc-cell', not int"),
    (lambda: paper.claim(["count-fcc-cell"]), r"claim_id = \['count-fcc-cell'\] must be a claim id"),
    (lambda: paper.read_yaml(b"a: 1"), r"text = b'a: 1' must be the file's text \(a str\), not bytes"),
    (lambda: paper.read_yaml("a: 1", path=3), r"path = 3 must be the path the text was read from"),
])
def test_a_path_or_an_id_of_the_wrong_type_is_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_an_id_of_the_right_type_the_ledger_lacks_is_still_a_key_error_and_a_path_still_reads():
    with pytest.raises(KeyError, match="no claim 'count-fcc-99'"):
        paper.claim("count-fcc-99")
    assert paper.claims(str(paper.CLAIMS_FILE)) == paper.claims()


def test_a_text_claims_file_of_json_is_read_too(tmp_path):  # JSON is YAML: a generated file reads the same
    data = paper.read_yaml(paper.CLAIMS_FILE.read_text())
    path = tmp_path / "claims.yaml"
    path.write_text(json.dumps(data, indent=1) + "\n" + paper.end_marker(len(data)) + "\n")
    assert list(paper.claims(path)) == list(paper.claims())


# ASCII mathematics in a statement or a reason (K_n, sqrt(2), 6 x 6, 1e-5, alpha, U''(r), d2U): the entry carries
# its typeset form beside it (statement_tex, reason_tex), which the book shows (issue 25). A claim id inside the
# text (s5-xi-fit-glass) is no mathematics.
ASCII_MATH = re.compile(r"\b[A-Za-z]+_[A-Za-z0-9{]|sqrt\(|\b\d+ ?x ?\d+\b|\b\d+(\.\d+)?e-?\d+\b|\^|\bd2[A-Za-z]|\w''"
                        r"|(?<![-\w])(alpha|beta|xi|nu|mu|zeta|kappa|delta|theta|phi|sigma|epsilon)(?![-\w])")


def test_every_statement_and_reason_in_ascii_maths_has_its_typeset_form():
    untypeset = [f"{c.id} ({field}: {m.group(0)!r})" for c in paper.claims().values() for field in ("statement", "reason")
                 if (m := ASCII_MATH.search(getattr(c, field))) and not getattr(c, field + "_tex")]
    assert not untypeset, f"entries in ASCII maths without {{statement,reason}}_tex: {untypeset}"
