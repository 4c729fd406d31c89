"""What a new user's trial of `modelgen check` found: each answer's exact verdict, message and
exit code."""

from __future__ import annotations

import json

import pytest

from tests.check_helpers import grade, messages, one
from tests.conftest import model_path

HW4 = model_path("hw4_state_form")
MSD = model_path("mass_spring_damper")
VELOCITY = model_path("msd_velocity_output")
X1 = "x1' = x2"


def answers(result) -> list[tuple[str, str, str]]:  # type: ignore[no-untyped-def]
    return [(r.label, r.verdict, r.message) for r in result.results]


# 1. Without --states, the spec's state names mean the spec's states (x1 = q, x2 = q').


def test_sign_error_on_the_input_is_wrong_in_the_specs_states(run) -> None:
    result = run("check", HW4, "--state", X1, "--state", "x2' = -(k/m)*x1 - (b/m)*x2 - u/m")
    assert result.exit_code == 1
    assert result.stdout == (
        "state 1: x1' = x2\n"
        "  correct\n"
        "state 2: x2' = -(k/m)*x1 - (b/m)*x2 - u/m\n"
        "  wrong:\n"
        "    - sign error on the input term: -u/m on the right-hand side should be u/m\n"
        "score: 1/2 answers right\n"
    )


# A sign or a factor off on every state (z = -x, z = 2 x) leaves A as it is: that is the
# mistake in the input term, and no hint of other states is given (issue 16).
@pytest.mark.parametrize(
    "model, second, fault",
    [
        (
            "hw4_state_form",
            "x2' = -(k/m)*x1 - (b/m)*x2 + 2*u/m",
            "wrong coefficient on the input term (u): 2/m where 1/m is expected",
        ),
        (
            "rotational",
            "x2' = -(k_theta/J)*x1 - (b_theta/J)*x2 - tau/J",
            "sign error on the input term: -τ/J on the right-hand side should be τ/J",
        ),
    ],
)
def test_wrong_input_terms_are_wrong(model: str, second: str, fault: str) -> None:
    result = grade(model, state=[X1, second])
    assert answers(result)[1] == ("state 2", "wrong", fault)
    assert not result.all_right


def test_wrong_b_matrix_is_wrong() -> None:
    result = grade("hw4_state_form", B="[[0], [-1/m]]")
    assert answers(result) == [("B", "wrong", "sign error in B[2,1]: -1/m where 1/m is expected")]
    result = grade("hw4_state_form", A="[[0, 1], [-k/m, -b/m]]", B="[[0], [-1/m]]")
    assert answers(result) == [
        ("A", "correct", "correct"),
        (
            "B",
            "wrong",
            "sign error in B[2,1]: -1/m where 1/m is expected",
        ),
    ]


def test_other_states_declared_or_named_are_a_different_choice() -> None:
    message = "correct for a different state choice"
    result = grade(
        "hw4_state_form", states="x1 = -q, x2 = -q'", state=[X1, "x2' = -(k/m)*x1 - (b/m)*x2 - u/m"]
    )
    assert answers(result)[1:] == [
        ("state 1", "different_states", message),
        ("state 2", "different_states", message),
    ]
    result = grade("hw4_state_form", state=["z1' = z2", "z2' = -(k/m)*z1 - (b/m)*z2 - u/m"])
    implied = (
        f"{message}: your states are z1 = -q, z2 = -q' (the spec's are x1 = q, x2 = q'); "
        "the characteristic polynomial is the model's, s^2 + (b/m) s + k/m"
    )
    assert answers(result) == [
        ("state 1", "correct", "correct"),
        ("state 2", "different_states", implied),
    ]
    assert result.all_right


# 2. A missing input term is named, not "undecided".


def test_missing_input_term_is_named(run) -> None:
    result = run("check", HW4, "--state", X1, "--state", "x2' = -(k/m)*x1 - (b/m)*x2")
    assert result.exit_code == 1
    assert result.stdout == (
        "state 1: x1' = x2\n"
        "  correct\n"
        "state 2: x2' = -(k/m)*x1 - (b/m)*x2\n"
        "  wrong:\n"
        "    - the input term u/m is missing\n"
        "score: 1/2 answers right\n"
    )
    result = grade("mass_spring_damper", state=[X1, "x2' = -(k/m)*x1 - (b/m)*x2"])
    assert answers(result)[1] == (
        "state 2",
        "wrong",
        ("the input term u/m is missing; the disturbance term d/m is missing"),
    )


# 3. An output in the coordinates is read in the states (Homework 2: y = q-dot).


@pytest.mark.parametrize(
    ("args", "reading"),
    [
        (("--output", "y = q'"), "y = x2"),
        (("--output", r"y = \dot{q}"), "$y = x_{2}$"),
        (("--latex", "--output", r"y = \dot{q}"), "$y = x_{2}$"),
    ],
)
def test_velocity_output_in_the_coordinates(run, args: tuple[str, ...], reading: str) -> None:
    result = run("check", VELOCITY, *args)
    assert result.exit_code == 0
    assert result.stdout.splitlines()[1:] == [
        f"  correct (in the states: {reading})",
        "score: 1/1 answer right",
    ]


def test_wrong_output_in_the_coordinates_says_how_it_was_read() -> None:
    result = one("msd_velocity_output", "output", "y = 2*q'")
    assert (result.verdict, messages(result)) == (
        "wrong",
        [
            "read in the states as y = 2 x2",
            "wrong coefficient on the term (x2): 2 where 1 is expected",
        ],
    )


# 4. A missing term has the sign of the side it goes to; 0 has any units.


def test_missing_term_of_a_zero_side(run) -> None:
    result = run("check", HW4, "--ode", "m*q'' + b*q' + k*q = 0", "--format", "json")
    assert result.exit_code == 1
    [answer] = json.loads(result.stdout)["answers"]
    assert answer["faults"] == [
        {
            "kind": "missing_term",
            "message": ("the input term u is missing (on the right-hand side)"),
        }
    ]
    assert messages(one("mass_spring_damper", "ode", "m*q'' + k*q = 0")) == [
        "the damping term b q' is missing",
        "the input term u is missing (on the right-hand side)",
        "the disturbance term d is missing (on the right-hand side)",
    ]


def test_missing_term_follows_the_students_sides() -> None:
    # Terms of the unknown all on the right: the missing one goes there too, with its sign.
    assert messages(one("hw4_state_form", "ode", "0 = u - m*q'' - k*q")) == [
        "the damping term -b q' is missing"
    ]
    # The input moved to the left: a missing disturbance goes to the left as well.
    assert messages(one("mass_spring_damper", "ode", "m*q'' + b*q' + k*q - u = 0")) == [
        "the disturbance term -d is missing"
    ]


# 5. Plain click help: no rich-markup escapes.


def test_help_has_no_markup_escapes(run) -> None:
    result = run("check", "--help")
    assert result.exit_code == 0
    assert "\\" not in result.stdout
    assert "--A MATRIX                  The matrix A, as [[a, b], [c, d]]." in result.stdout


# 6. An unknown name in an answer names the model's variables.


def test_unknown_name_names_the_coordinate_and_states(run) -> None:
    result = run("check", MSD, "--ode", "m*x'' + b*x' + k*x = u + d")
    assert result.exit_code == 1
    assert result.stdout.splitlines()[1:4] == [
        "  invalid: --ode:1:3: error: unknown name 'x': the model's coordinate is q; its "
        "parameters and inputs are m, b, k, u, d (its states are x1, x2)",
        "      m*x'' + b*x' + k*x = u + d",
        "        ^^^",
    ]
    result = run("check", model_path("two_inertia_shaft"), "--ode", "J1*w'' = u")
    assert result.stdout.splitlines()[1] == (
        "  invalid: --ode:1:4: error: unknown name 'w': the model's coordinates are θ1, θ2; its "
        "parameters and inputs are J1, J2, k, c, b1, b2, τ, τ_l (its states are x1, x2, x3, x4)"
    )
    # A name that splits into declared ones keeps its more precise hint.
    result = run("check", MSD, "--ode", "m*q'' + b*q' + kq = u + d")
    assert result.stdout.splitlines()[1] == (
        "  invalid: --ode:1:16: error: unknown name 'kq'; did you mean k*q?"
    )


# 7. An output that measures another signal says so.


def test_output_measuring_another_signal(run) -> None:
    result = run("check", VELOCITY, "--output", "y = x1")
    assert result.exit_code == 1
    assert result.stdout == (
        "output: y = x1\n"
        "  wrong:\n"
        "    - y = x1 measures q, but this model's output y is q' (= x2)\n"
        "score: 0/1 answer right\n"
    )
    assert messages(one("msd_velocity_output", "output", "y = q")) == [
        "y = q, but this model's output y is q' (= x2)"
    ]
    assert messages(one("mass_spring_damper", "output", "y = x2")) == [
        "y = x2 measures q', but this model's output y is q (= x1)"
    ]


# 8. A matrix written with its rows has the shape it is written in.


def test_row_for_a_column_is_wrong(run) -> None:
    result = run("check", MSD, "--B", "[[0, 1/m]]")
    assert result.exit_code == 1
    assert result.stdout == (
        "B: [[0, 1/m]]\n"
        "  wrong:\n"
        "    - B has the shape 1x2; it must be 2x1 (a column per input)\n"
        "score: 0/1 answer right\n"
    )
    assert answers(grade("mass_spring_damper", C="[[1], [0]]")) == [
        ("C", "wrong", "C has the shape 2x1; it must be 1x2 (a row per output)")
    ]
    # A bare list is a vector: read as the column (or row) expected.
    assert answers(grade("mass_spring_damper", B="[0, 1/m]")) == [
        ("B", "correct", "correct (read as a column)")
    ]


def test_answers_file_lists_keep_their_shape(run, tmp_path) -> None:
    path = tmp_path / "vectors.yaml"
    path.write_text("B: [0, 1/m]\nC: [1, 0]\nE: [[0, 1/m]]\n", encoding="utf-8")
    result = run("check", MSD, "--answers", str(path), "--format", "json")
    assert [
        (a["label"], a["verdict"], a["message"]) for a in json.loads(result.stdout)["answers"]
    ] == [
        ("B", "correct", "correct (read as a column)"),
        ("C", "correct", "correct"),
        ("E", "wrong", "E has the shape 1x2; it must be 2x1 (a column per disturbance)"),
    ]
