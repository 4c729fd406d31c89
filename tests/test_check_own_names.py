"""An unknown name in an answer whose states are the student's own (z1' = z2, or --states
"z1=q, z2=q'"): the hint lists the names the answer defined, not the spec's x1, x2, and the
other state equations are still graded in those names."""

from __future__ import annotations

from tests.check_helpers import grade

MODEL = "mass_spring_damper"
NAMES = "the model's coordinate is q; its parameters and inputs are m, b, k, u, d"


def results(**answers: object) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(MODEL, **answers).results]


def test_an_unknown_name_among_the_students_own_states() -> None:
    assert results(state=["z1' = z2", "z2' = -(k/m) z1 - (b/m) z3 + u/m + d/m"]) == [
        ("correct", "correct"),
        (
            "invalid",
            f"--state:2:25: error: unknown name 'z3': {NAMES} (your states are z1, z2)",
        ),
    ]


def test_a_twin_of_the_students_own_state_is_suggested() -> None:
    assert results(state=["z1' = z2", "z2' = -(k/m) z1 - (b/m) Z2 + u/m + d/m"])[1] == (
        "invalid",
        "--state:2:25: error: unknown name 'Z2'; did you mean 'z2'? The model's coordinate is "
        "q; its parameters and inputs are m, b, k, u, d (your states are z1, z2)",
    )


def test_defined_states_are_the_ones_listed() -> None:
    assert results(states="z1=q, z2=q'", output=["y = x1"])[1] == (
        "invalid",
        f"--output:1:5: error: unknown name 'x1': {NAMES} (your states are z1, z2)",
    )


def test_the_spec_states_are_listed_when_the_answer_names_none() -> None:
    assert results(state=["x1' = x2", "x2' = -(k/m) x1 - (b/m) x3 + u/m + d/m"])[1] == (
        "invalid",
        f"--state:2:25: error: unknown name 'x3': {NAMES} (its states are x1, x2)",
    )
