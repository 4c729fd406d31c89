"""A coordinate declared ``range: positive`` (a distance r from a pivot): the laws take |r| = r,
so a spring along r pulls with k (r - L0), and check grades the textbook's form right. Without
the declaration the model keeps k r - k L0 sgn(r), and check says why k (r - L0) is not it."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade
from tests.conftest import MODELS

RADIAL = "m r'' + b r' - m r theta'^2 + k (r - L0) - m g cos(theta) = 0"
ANGULAR = "m r^2 theta'' + 2 m r r' theta' + m g r sin(theta) = d"
ASSUMES = (
    "right only where r > 0: r may be negative in this spec, and a length along r is then |r| "
    "(the model keeps sgn(r)); if r is never negative (a distance from a pivot), declare "
    "range: positive on r in the spec"
)


def results(checker: Checker, **answers: object) -> list[tuple[str, str]]:
    graded = checker.check(from_options(answers, False))  # type: ignore[arg-type]
    return [(r.verdict, r.message) for r in graded.results]


@functools.cache
def undeclared() -> Checker:
    """radial_spring_pendulum with r's range: positive left out."""
    text = (MODELS / "radial_spring_pendulum.yaml").read_text(encoding="utf-8")
    assert "range: positive, " in text
    folder = Path(tempfile.mkdtemp())
    path = folder / "radial_any.yaml"
    path.write_text(text.replace("range: positive, ", ""), encoding="utf-8")
    return Checker(build(str(path)))


def test_the_declared_model_has_the_textbook_spring_force() -> None:
    model = build(str(MODELS / "radial_spring_pendulum.yaml"))
    assert model.derivation.conventions == {"r": "never negative (range: positive), so |r| = r"}
    equations = [str(residual) for residual in model.derivation.residuals]
    assert equations == [
        "-L0*k + b*r' - g*m*cos(theta) + k*r - m*r*theta'**2 + m*r''",
        "-d + g*m*r*sin(theta) + m*r**2*theta'' + 2*m*r*r'*theta'",
    ]


def test_without_the_declaration_the_model_keeps_sgn() -> None:
    residual = undeclared().ref.model.derivation.residuals[0]
    assert str(residual) == (
        "-L0*k*sign(r) + b*r'*sign(r)**2 - g*m*cos(theta) + k*r - m*r*theta'**2 + m*r''"
    )


def test_the_textbook_form_is_right_for_a_positive_r() -> None:
    assert [
        (r.verdict, r.message)
        for r in grade("radial_spring_pendulum", ode=[RADIAL, ANGULAR]).results
    ] == [
        ("correct", "correct: the model's equation with its terms rearranged"),
        ("correct", "correct: matches the model's equation"),
    ]
    state = "x2' = -(k/m) (x1 - L0) - (b/m) x2 + x1 x4^2 + g cos(x3)"
    graded = grade("radial_spring_pendulum", state=[state]).results
    assert (graded[0].verdict, graded[0].message) == ("correct", "correct")


def test_the_textbook_form_says_why_it_is_wrong_for_an_r_of_any_sign() -> None:
    assert results(undeclared(), ode=[RADIAL, ANGULAR]) == [
        ("wrong", ASSUMES),
        ("correct", "correct: matches the model's equation"),
    ]
    signed = "m r'' + b r' - m r theta'^2 + k r - k L0 sgn(r) - m g cos(theta) = 0"
    assert results(undeclared(), ode=[signed, ANGULAR])[0] == (
        "correct",
        "correct: the model's equation with its terms rearranged",
    )


def test_a_fault_elsewhere_is_named_with_the_reason() -> None:
    flipped = RADIAL.replace("- m g cos", "+ m g cos")
    graded = undeclared().check(from_options({"ode": [flipped, ANGULAR]}, False)).results[0]
    assert graded.verdict == "wrong"
    assert [(f.kind, f.message) for f in graded.faults] == [
        ("assumes_positive", ASSUMES),
        (
            "sign_error",
            "sign error on the term: m g cos(θ) on the left-hand side should be -m g cos(θ)",
        ),
    ]
    # Declared positive, the same answer has only its sign error.
    declared = grade("radial_spring_pendulum", ode=[flipped, ANGULAR]).results[0]
    assert [(f.kind, f.message) for f in declared.faults] == [
        (
            "sign_error",
            "sign error on the term: m g cos(θ) on the left-hand side should be -m g cos(θ)",
        ),
    ]


def test_error_an_unknown_range(run, write_spec) -> None:
    text = (MODELS / "radial_spring_pendulum.yaml").read_text(encoding="utf-8")
    path = write_spec(text.replace("range: positive", "range: outward"))
    result = run("validate", path)
    assert result.exit_code == 2
    assert result.stderr == (
        f"{path}:24:82: error: the range of 'r' is 'outward'; use 'positive' (never zero or "
        "negative, as a distance from a pivot) or 'any' (the default)\n"
    )
