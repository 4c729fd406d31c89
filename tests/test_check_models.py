"""Every bundled model's own output, fed back as answers, is right: as printed, scaled and
rearranged, and as the LaTeX modelgen writes."""

from __future__ import annotations

import json

import pytest

from modelgen.expr.printer import to_text
from modelgen.render.json_output import model_dict
from modelgen.render.latex_printer import LatexModel
from tests.check_helpers import bundled, checker, grade

MODELS = bundled()


def own_answers(name: str) -> dict[str, object]:
    model = checker(name).ref.model
    data = model_dict(model)
    form = data["state_space"]
    answers: dict[str, object] = {
        "ode": [f"{e['lhs']} = {e['rhs']}" for e in data["equations"]],
        "state": [f"{s['name']}' = {f}" for s, f in zip(form["states"], form["f"])],
        "output": [f"{o} = {h}" for o, h in zip(form["outputs"], form["h"])],
        "order": str(data["classification"]["order"]),
        "initial_conditions": ", ".join(data["classification"]["initial_conditions"]),
        "classification": ", ".join(
            [
                "linear" if data["classification"]["linear"] else "nonlinear",
                "time-invariant" if data["classification"]["time_invariant"] else "time-varying",
            ]
        ),
    }
    for name_ in "ABCDEF":
        rows = form.get(name_)
        if isinstance(rows, list) and rows and rows[0]:
            answers[name_] = json.dumps(rows).replace('"', "")
    return answers


def assert_all_right(result) -> None:  # type: ignore[no-untyped-def]
    wrong = [(r.label, r.answer, r.message) for r in result.results if not r.passed]
    assert not wrong
    assert result.all_right


@pytest.mark.parametrize("name", MODELS)
def test_own_output_is_right(name: str) -> None:
    result = grade(name, **own_answers(name))
    assert_all_right(result)
    assert all(r.verdict == "correct" for r in result.results)


@pytest.mark.parametrize("name", MODELS)
def test_scaled_and_rearranged_odes_are_right(name: str) -> None:
    model = checker(name).ref.model
    if model.classification.static:
        pytest.skip("a static model has no ODE (tests/test_circuit_edges.py checks its outputs)")
    printer = model.order_names
    answers = []
    for ode in model.odes:
        lhs, rhs = to_text(ode.lhs_expr, printer), to_text(ode.rhs_expr, printer)
        lead = to_text(ode.lhs[0].coefficient, printer)
        answers.append(f"3*({lhs}) - 3*({rhs}) = 0")
        answers.append(f"({rhs})/({lead}) = ({lhs})/({lead})")
    result = grade(name, ode=answers)
    assert_all_right(result)
    messages = {r.message.split(" (the same")[0] for r in result.results}
    assert all(
        m.startswith(("equivalent: yours is the model's equation", "correct:")) for m in messages
    )


@pytest.mark.parametrize("name", MODELS)
def test_own_latex_is_right(name: str) -> None:
    model = checker(name).ref.model
    latex = LatexModel(model)
    answers: dict[str, object] = {
        "ode": [f"{lhs} = {rhs}" for lhs, rhs in (latex.ode(o) for o in model.odes)],
        "state": [f"{lhs} = {rhs}" for lhs, rhs in latex.state_equations()],
        "output": [f"{lhs} = {rhs}" for lhs, rhs in latex.output_equations()],
    }
    matrices = model.state_space.matrices
    for name_ in "ABCDEF":
        if matrices and matrices[name_].rows and matrices[name_].cols:
            answers[name_] = latex.bmatrix(matrices[name_])
    assert_all_right(grade(name, latex=True, **answers))


def test_scaled_message_names_the_factor() -> None:
    [result] = grade("mass_spring_damper", ode=["q'' + (b/m)*q' + (k/m)*q = (u + d)/m"]).results
    assert result.message == "equivalent: yours is the model's equation divided by m"
    [result] = grade("mass_spring_damper", ode=["m*q'' = u + d - b*q' - k*q"]).results
    assert result.message == "correct: the model's equation with its terms rearranged"
    [result] = grade("mass_spring_damper", ode=["-m*q'' - b*q' - k*q + u + d = 0"]).results
    assert result.message == "equivalent: yours is the model's equation multiplied by -1"
    [result] = grade("mass_spring_damper", ode=["2*m*q'' + 2*b*q' + 2*k*q = 2*u + 2*d"]).results
    assert result.message == "equivalent: yours is the model's equation multiplied by 2"
    [result] = grade("time_varying_msd", ode=["q'' + b(t)/m(t)*q' + k(t)/m(t)*q = u/m(t)"]).results
    assert result.message == "equivalent: yours is the model's equation divided by m(t)"


def test_system_in_any_order() -> None:
    result = grade(
        "two_inertia_shaft",
        ode=[
            "J2*theta2'' + (b2 + c)*theta2' - c*theta1' + k*theta2 - k*theta1 = -tau_l",
            "J1*theta1'' + (b1 + c)*theta1' - c*theta2' + k*theta1 - k*theta2 = tau",
        ],
    )
    assert [r.verdict for r in result.results] == ["correct", "correct"]
