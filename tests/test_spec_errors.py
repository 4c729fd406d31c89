"""Every class of bad spec: the exact message, its FILE:LINE:COL, exit code 2, no traceback."""

from __future__ import annotations

import os

import pytest

VALID_TAIL = (
    "parameters: {m: mass, k: stiffness}\ninputs: {u: force}\n"
    "coordinates: {q: {inertia: m}}\n"
    "elements:\n  - {type: spring, k: k, between: [q, ground]}\n"
    "  - {type: force, value: u, on: q}\n"
)

CASES = {
    "syntax": (
        "name: x\nparameters: {m: mass\n",
        ["3:1: error: invalid YAML: did not find expected ',' or '}'"],
    ),
    "unknown_field": (
        "name: x\nparamters: {m: mass}\n" + VALID_TAIL,
        ["2:1: error: unknown field 'paramters' in the spec; did you mean 'parameters'?"],
    ),
    "wrong_type": (
        "name: x\nassumptions: {a: b}\nparameters: [m]\ncoordinates: {q: {}}\n"
        'equations: ["q\' = 0"]\n',
        [
            "2:14: error: assumptions must be a list of text, not a mapping",
            "3:13: error: parameters must be a mapping, not a list",
        ],
    ),
    "unknown_name": (
        "name: x\nparameters: {mass: kg}\ncoordinates: {q: {inertia: mas}}\n"
        "elements:\n  - {type: spring, k: kk, between: [q, gruond]}\n",
        [
            "3:28: error: unknown name 'mas'; did you mean 'mass'?",
            "5:23: error: unknown name 'kk'; declare it in the spec (parameters, "
            "inputs, disturbances or coordinates)",
            "5:40: error: 'between' of a spring: unknown end 'gruond'; did you mean 'ground'?",
        ],
    ),
    "unknown_element": (
        "name: x\nparameters: {m: mass}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: sprung, k: m, between: [q, ground]}\n",
        ["5:12: error: unknown element type 'sprung'; did you mean 'spring'?"],
    ),
    "reserved": (
        "name: x\nparameters: {t: time, sin: s, ground: g}\ncoordinates: {q: {}}\n"
        'equations: ["q\' = 0"]\n',
        [
            "2:14: error: 't' is reserved (the time); choose another name",
            "2:23: error: 'sin' is reserved (a function); choose another name",
            "2:31: error: 'ground' is reserved (the fixed ground); choose another name",
        ],
    ),
    "duplicate_key": (
        "name: x\nparameters:\n  m: mass\n  m: again\n",
        ["4:3: error: duplicate key 'm' (first given at line 3); remove one"],
    ),
    "duplicate_name": (
        "name: x\nparameters: {u: gain}\ninputs: {u: force}\n"
        'coordinates: {q: {}}\nequations: ["q\' = u"]\n',
        ["3:10: error: 'u' is already declared as a parameter at line 2; names must be unique"],
    ),
    "python_tag": (
        "name: !!python/object/apply:os.system [echo hacked]\n",
        [
            "1:7: error: YAML tag '!!python/object/apply:os.system' is not allowed; "
            "write plain values"
        ],
    ),
    "custom_tag": (
        "name: x\nparameters: !include other.yaml\n",
        ["2:13: error: YAML tag '!include' is not allowed; write plain values"],
    ),
    "alias_bomb": (
        "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a]\n"
        "c: &c [*b, *b, *b, *b, *b, *b]\nd: [*c, *c, *c, *c, *c, *c]\n",
        ["2:8: error: YAML aliases (*name) are not allowed in a spec; write the value out"],
    ),
    "merge_key": (
        "name: x\nbase: &b {m: mass}\nparameters:\n  <<: {m: mass}\n",
        ["4:3: error: YAML merge keys (<<) are not allowed in a spec; write the fields out"],
    ),
    "two_documents": (
        "name: x\n---\nname: y\n",
        ["2:1: error: a spec holds one YAML document; remove the second '---'"],
    ),
    "not_a_mapping": (
        "- a\n- b\n",
        ["1:1: error: a spec is a mapping of fields (name, parameters, ...), not a list"],
    ),
    "expression_syntax": (
        "name: x\nparameters: {k: stiffness, m: mass}\n"
        "coordinates: {q: {inertia: m}}\n"
        'elements:\n  - {type: spring, k: "2k", between: [q, ground]}\n',
        ["5:25: error: missing '*' between 2 and k?", "    2k", "     ^"],
    ),
    "hostile_expression": (
        "name: x\nparameters: {m: mass}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: force, on: q, value: \"__import__('os')\"}\n",
        [
            "5:34: error: '__import__' is not a valid name: names may not start with '__'",
            "    __import__('os')",
            "    ^^^^^^^^^^",
        ],
    ),
    "missing_field": (
        "name: x\nparameters: {m: mass}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: spring, between: [q, ground]}\n",
        ["5:5: error: a spring needs exactly one of 'k' or 'law'"],
    ),
    # A misspelt field is said once, at the typo, not again as the field it means missing.
    "misspelt_exclusive_field": (
        "name: x\nparameters: {m: mass, k: stiffness}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: spring, kk: k, between: [q, ground]}\n",
        ["5:20: error: unknown field 'kk' in a spring; did you mean 'k'?"],
    ),
    "misspelt_required_field": (
        "name: x\nparameters: {m: mass, k: stiffness}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: spring, k: k, betwen: [q, ground]}\n",
        ["5:26: error: unknown field 'betwen' in a spring; did you mean 'between'?"],
    ),
    "unknown_field_and_missing_one": (
        "name: x\nparameters: {m: mass, k: stiffness}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: spring, zzz: k, between: [q, ground]}\n",
        [
            "5:5: error: a spring needs exactly one of 'k' or 'law'",
            "5:20: error: unknown field 'zzz' in a spring; known fields: between, k, law, "
            "label, name, type",
        ],
    ),
    "reference_in_plant": (
        "name: x\nparameters: {m: mass}\nreference: {r: target}\n"
        "coordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: force, on: q, value: r}\n",
        [
            "6:33: error: 'r' is the reference: it specifies the desired "
            "behaviour and does not enter the plant equations (Lecture 2 §3)"
        ],
    ),
    "negative_value": (
        "name: x\nparameters: {m: {value: -2}}\ncoordinates: {q: {inertia: m}}\n"
        "elements:\n  - {type: force, on: q, value: m}\n",
        [
            "2:25: error: parameter 'm' is positive but its value is -2; give a "
            "positive value or declare positive: false"
        ],
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_error_spec(case: str, run, write_spec) -> None:
    text, expected = CASES[case]
    path = write_spec(text, f"{case}.yaml")
    result = run("validate", path)
    assert result.exit_code == 2
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    located = [f"{path}:{line}" if line[0].isdigit() else line for line in expected]
    assert lines == located
    assert "Traceback" not in result.stderr


def test_error_oversize_file(run, write_spec, monkeypatch) -> None:
    monkeypatch.setenv("MODELGEN_MAX_SPEC_MB", "1")
    path = write_spec("name: x\n" + "#" * 1_100_000 + "\n")
    result = run("validate", path)
    assert result.exit_code == 2
    assert (
        result.stderr == f"{path}: error: file is larger than 1000000 bytes, the limit "
        "for a spec; set MODELGEN_MAX_SPEC_MB to raise it\n"
    )


def test_a_large_spec_is_read_under_the_default_limits(run, write_spec) -> None:
    """A spec of a few MB (a 10,000-body chain is 2.4 MB) is work, not an attack."""
    names = "\n".join(f"  m{i}: {{description: mass {i}}}" for i in range(60_000))
    path = write_spec(f"name: big\nparameters:\n{names}\n")
    assert os.path.getsize(path) > 2_000_000
    result = run("validate", path)
    # Read whole and validated: the error is the spec's own, past every size limit.
    assert result.exit_code == 2
    assert result.stderr == (
        f"{path}:1:1: error: the spec declares no coordinates; add a 'coordinates' section\n"
    )


@pytest.mark.parametrize("value", ["x", "-1", "0", "2000", "nan", "１"])
def test_error_bad_spec_size_variable(run, write_spec, monkeypatch, value: str) -> None:
    monkeypatch.setenv("MODELGEN_MAX_SPEC_MB", value)
    result = run("validate", write_spec("name: x\n"))
    assert result.exit_code == 2
    assert result.stderr == (
        "error: MODELGEN_MAX_SPEC_MB must be a number of megabytes above 0 and at most 1024, "
        f"not {value!r}\n"
    )


def test_error_bad_utf8(run, write_spec) -> None:
    path = write_spec(b"name: x\ndescription: caf\xe9\n")
    result = run("validate", path)
    assert result.exit_code == 2
    assert (
        result.stderr == f"{path}:2:17: error: invalid UTF-8 (byte 0xe9); save the file as UTF-8\n"
    )


def test_error_utf16(run, write_spec) -> None:
    path = write_spec("name: x\n".encode("utf-16"))
    result = run("validate", path)
    assert result.exit_code == 2
    assert result.stderr == f"{path}:1:1: error: file is UTF-16-encoded; save it as UTF-8\n"


def test_utf8_bom_is_accepted(run, write_spec) -> None:
    path = write_spec(
        b"\xef\xbb\xbf"
        + (
            b"name: x\nparameters: {T: time constant}\ncoordinates: {y: {}}\n"
            b'equations: ["T*y\' + y = 0"]\n'
        )
    )
    result = run("validate", path)
    assert result.exit_code == 0, result.stderr
    assert result.stdout == f"{path}: ok (x: 1 coordinate(s), 1 equation(s))\n"


def test_error_nul_byte(run, write_spec) -> None:
    path = write_spec(b"name: x\x00\n")
    result = run("validate", path)
    assert result.exit_code == 2
    assert result.stderr == f"{path}:1:8: error: NUL byte in file; a spec is a text file\n"


def test_error_missing_file(run, tmp_path) -> None:
    result = run("validate", str(tmp_path / "nope.yaml"))
    assert result.exit_code == 2
    assert result.stderr == f"{tmp_path / 'nope.yaml'}: error: no such file\n"


def test_error_deep_yaml(run, write_spec) -> None:
    path = write_spec("name: " + "[" * 5000 + "]" * 5000 + "\n")
    result = run("validate", path)
    assert result.exit_code == 2
    assert result.stderr == f"{path}:1:46: error: spec is nested more than 40 levels deep\n"


def test_all_errors_in_one_pass(run, write_spec) -> None:
    path = write_spec(
        "name: x\nparameters: {m: mass}\ncoordinates: {q: {inertia: mm}}\n"
        "elements:\n  - {type: spring, k: kk, between: [q, ground]}\n"
        "  - {type: dampr, b: m, between: [q, ground]}\n"
        "outputs: {y: qq}\n"
    )
    result = run("validate", path)
    assert result.exit_code == 2
    assert len(result.stderr.splitlines()) == 4
    assert [line.split(": error")[0] for line in result.stderr.splitlines()] == [
        f"{path}:3:28",
        f"{path}:5:23",
        f"{path}:6:12",
        f"{path}:7:14",
    ]


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "name: x\nparameters:\n  m: mass\n   k: stiff\n",
            "4:5: error: invalid YAML: mapping values are not allowed in this context (check the "
            "indentation, and quote values that contain ': ')",
        ),
        (
            "name: x\nparameters:\n\tm: mass\n",
            "3:1: error: invalid YAML: found character that cannot start any token (a tab: indent "
            "with spaces)",
        ),
    ],
)
def test_error_yaml_hints(text: str, message: str, run, write_spec) -> None:
    path = write_spec(text)
    result = run("validate", path)
    assert result.exit_code == 2
    assert result.stderr == f"{path}:{message}\n"


def test_error_deep_flow_nesting_is_ours(run, write_spec) -> None:
    """Refused by modelgen's own depth limit, at the same place whatever libyaml's own limit."""
    path = write_spec("name: x\nassumptions: " + "{a: " * 3000 + "b" + "}" * 3000 + "\n")
    result = run("validate", path)
    assert result.stderr == f"{path}:2:170: error: spec is nested more than 40 levels deep\n"
