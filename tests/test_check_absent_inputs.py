"""B and D for the inputs that enter the model: a pendulum whose support is moved by s(t) has
u = [s, s''], but s itself never enters (only s''), so the textbook's B for u = s'' is right,
said so; a wrong one is compared with that B, and a column that does enter, left out, is named
by its input."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade

POINT = "θ = 0, θ' = 0, s = 0, s'' = 0"
LEFT = "u = [s'']: s enters only through s'', so its column of zeros is left out"

# A mass on a spring and damper inside a cart whose position s(t) is prescribed: LTI, and
# u = [s, s''] with s absent, as for the driven pivot.
CART = """name: moving_frame
description: a mass on a spring and damper in a cart at a prescribed position s(t)
domain: translational
parameters: {m: {description: mass}, k: {description: stiffness}, b: {description: damping}}
inputs: {s: {description: cart position}}
coordinates: {z: {description: position in the cart, positive: right, domain: translational}}
bodies: {mass: {mass: m, position: ["s + z", "0"]}}
elements:
  - {type: spring, k: k, between: [z, ground]}
  - {type: damper, b: b, between: [z, ground]}
outputs: {y: z}
"""
# A force u and a base at s: both inputs enter, none is absent.
BASE = """name: base_spring
description: a mass with a force u on a spring to a base at s(t)
domain: translational
parameters: {m: {description: mass}, k: {description: stiffness}}
inputs: {u: {description: force}, s: {description: base position}}
coordinates: {x: {description: position, positive: right, inertia: m}}
elements:
  - {type: spring, k: k, between: [x, s]}
  - {type: force, value: u, on: x}
outputs: {y: x}
"""


@functools.cache
def written(text: str) -> Checker:
    path = Path(tempfile.mkdtemp()) / "spec.yaml"
    path.write_text(text, encoding="utf-8")
    return Checker(build(str(path)))


def verdicts(checker: Checker, **answers: object) -> list[tuple[str, str]]:
    graded = checker.check(from_options(answers, False))  # type: ignore[arg-type]
    return [(r.verdict, r.message) for r in graded.results]


def test_the_driven_pivot_linearized_for_u_the_support_acceleration() -> None:
    graded = grade("driven_pivot", at="theta=0", B="[0; -1/l]", D="[0]").results
    assert [(r.verdict, r.message) for r in graded] == [
        ("correct", f"correct ({LEFT}) (linearized at {POINT})"),
        ("correct", f"correct ({LEFT}) (linearized at {POINT})"),
    ]
    # With the column of s, as modelgen writes it, it is right too.
    full = grade("driven_pivot", at="theta=0", B="[0 0; 0 -1/l]").results[0]
    assert (full.verdict, full.message) == ("correct", f"correct (linearized at {POINT})")


def test_a_wrong_b_for_the_support_acceleration_is_compared_with_that_b() -> None:
    result = grade("driven_pivot", at="theta=0", B="[0; 1/l]").results[0]
    assert result.verdict == "wrong"
    assert [(f.kind, f.message) for f in result.faults] == [
        ("linearised", f"compared with the linearization at the equilibrium {POINT}"),
        ("read_as", f"compared with B for u = [s''] ({LEFT.split(': ', 1)[1]})"),
        ("sign_error", "sign error in B[2,1]: 1/l where -1/l is expected"),
    ]


def test_an_lti_model_in_a_moving_frame() -> None:
    cart = written(CART)
    assert verdicts(cart, B="[0; -1]") == [("correct", f"correct ({LEFT})")]
    assert verdicts(cart, B="[0, -1]") == [("correct", f"correct (read as a column; {LEFT})")]
    assert verdicts(cart, B="[0 0; 0 -1]") == [("correct", "correct")]
    assert verdicts(cart, B="[0; -1/m]") == [
        (
            "wrong",
            f"compared with B for u = [s''] ({LEFT.split(': ', 1)[1]}); "
            "B[2,1]: -1/m where -1 is expected",
        )
    ]
    assert verdicts(cart, B="[1; -1; 0]") == [
        ("wrong", "B has the shape 3x1; it must be 2x2 (a column per input)")
    ]


def test_a_missing_column_of_an_input_that_enters_is_named_by_it() -> None:
    assert verdicts(written(BASE), B="[0; 1/m]") == [
        ("wrong", "B lacks the column of s (u = [u, s], so it must be 2x2)")
    ]
    assert verdicts(written(BASE), B="[0 0 0; 1/m k/m 0]") == [
        ("wrong", "B has an extra column 3 (u = [u, s], so it must be 2x2)")
    ]
