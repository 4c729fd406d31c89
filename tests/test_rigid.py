"""Rigid connections as kinematic constraints: a rigid link (inertias add), a pulley with an
inextensible rope (the Atwood machine, the pulley's inertia reflected), a lever with two arms
between translations; the senses read from the directions; refused pairings with reasons."""

from __future__ import annotations

import pytest

from modelgen.analysis.model import Model, analyse
from modelgen.errors import ErrorList, ModelgenError
from modelgen.laws import derive
from modelgen.render.equations import ModelPrinter
from modelgen.spec import yamltree
from modelgen.spec.load import load_spec_tree

PAIR = """name: pair
domain: translational
parameters: {m1: m1, m2: m2, k: k, b: b, l1: l1, l2: l2, J: J}
inputs: {u: force}
coordinates:
  x1: {body: cart 1, inertia: m1, positive: right}
  x2: {body: cart 2, inertia: m2, positive: SECOND}
  theta: {body: rotor, inertia: J, domain: rotational, positive: ccw}
elements:
  - {type: spring, k: k, between: [x1, ground]}
  - {type: damper, b: b, between: [x2, ground]}
  - {type: torque, value: 0, on: theta}
  - LINK
  - {type: force, value: u, on: x2}
outputs: {y: x1}
"""

ATWOOD = """name: atwood
domain: translational
parameters: {m1: m1, m2: m2, J: J, r: r, g: g}
coordinates:
  y1: {body: mass 1, inertia: m1, positive: up}
  y2: {body: mass 2, inertia: m2, positive: SECOND}
elements:
  - {type: pulley, between: [y1, y2], radius: r, inertia: J}
  - {type: weight, on: y1, g: g}
  - {type: weight, on: y2, g: g}
outputs: {y: y1}
"""


def spec_text(link: str, second: str = "right") -> str:
    return PAIR.replace("LINK", link).replace("SECOND", second)


def model_of(text: str) -> Model:
    return analyse(derive(load_spec_tree(yamltree.load_tree(text, "s.yaml"), "s.yaml")))


def equations(model: Model) -> list[str]:
    show = ModelPrinter(model, display=False)
    return [
        " = ".join(show.ode(ode)) for ode in model.odes if ode.unknown not in ("theta", "omega")
    ]


def test_rigid_link_adds_the_inertias() -> None:
    model = model_of(spec_text("{type: rigid_link, between: [x1, x2]}"))
    assert equations(model) == ["(m1 + m2)*x1'' + b*x1' + k*x1 = u"]
    assert model.derivation.notes[:2] == (
        "the rigid link (x2 = x1) eliminates x2 = x1, and adds the balance of x2, times 1, to "
        "that of x1 (the ideal constraint force does no net work)",
        "the link makes them one moving body: x1 and x2 carry one kinetic energy, not two (a "
        "dependent store, as two capacitors in parallel are one), so their inertias add: "
        "m1 + m2",
    )


def test_rigid_link_between_opposite_senses() -> None:
    model = model_of(spec_text("{type: rigid_link, between: [x1, x2]}", "left"))
    assert equations(model) == ["(m1 + m2)*x1'' + b*x1' + k*x1 = -u"]


def test_atwood_machine() -> None:
    model = model_of(ATWOOD.replace("SECOND", "up"))
    assert equations(model) == ["(m1 + m2 + J/r^2)*y1'' = -g*(m1 - m2)"]
    assert model.classification.order == 2
    assert model.derivation.notes[1].endswith(
        "so their inertias add and the pulley's J/r^2 reflected to the rope: m1 + m2 + J/r^2"
    )
    from modelgen.render.reasons import printed_reasons

    reasons = printed_reasons(model.classification, model.order_names, display=False)[1]
    assert reasons["linearity"] == (
        "linear: every term is linear in y1, y1', y1''; -g*(m1 - m2) is a constant forcing "
        "term that nothing at rest opposes (no position in its equation): a steady "
        "acceleration, with no equilibrium to shift to"
    )
    # y2 counted downward: the rope makes y2 = y1, and the physics is the same.
    down = model_of(ATWOOD.replace("SECOND", "down"))
    assert equations(down) == ["(m1 + m2 + J/r^2)*y1'' = -g*(m1 - m2)"]


def test_lever_between_two_translations() -> None:
    model = model_of(spec_text("{type: lever, arm: l1, arm2: l2, between: [x1, x2]}"))
    assert equations(model) == ["(m1 + m2*l2^2/l1^2)*x1'' + (b*l2^2/l1^2)*x1' + k*x1 = -(l2/l1)*u"]


@pytest.mark.parametrize(
    ("link", "message"),
    [
        (
            "{type: rigid_link, between: [x1, theta]}",
            "a rigid_link joins two coordinates of one kind; 'x1' (positive right) and 'theta' "
            "(positive ccw) are a translation and a rotation (a rack_and_pinion or a lever "
            "ties an angle to a translation)",
        ),
        (
            "{type: lever, arm: l1, between: [x1, x2]}",
            "a lever between the translations 'x1' (positive right) and 'x2' (positive right) "
            "needs 'arm2' too: the distances from the pivot to each end ('arm' to the first, "
            "'arm2' to the second)",
        ),
        (
            "{type: lever, arm: l1, arm2: l2, between: [theta, x1]}",
            "a lever with 'arm2' joins two translations; 'theta' (positive ccw) and 'x1' "
            "(positive right) are not both translations (a lever between an angle and a "
            "translation takes 'arm' alone)",
        ),
        (
            "{type: lever, arm: l1, between: [x1, theta]}",
            "a lever's ends are [angle, translation]: write [theta, x1]",
        ),
        (
            "{type: pulley, between: [x1, x2], inertia: J}",
            "a pulley with an inertia needs its 'radius': the rope turns it by theta = y1/r",
        ),
    ],
)
def test_error_rigid_connections(link: str, message: str) -> None:
    with pytest.raises(ModelgenError) as caught:
        load_spec_tree(yamltree.load_tree(spec_text(link), "s.yaml"), "s.yaml")
    error = caught.value
    errors = error.errors if isinstance(error, ErrorList) else [error]
    assert [e.render() for e in errors] == [f"s.yaml:13:5: error: {message}"]


def test_error_setting_that_divides_by_zero() -> None:
    """--set r=0 on the Atwood machine would print zoo: it is an error naming the term."""
    from modelgen.analysis.substitute import apply_settings, settings_map

    spec = load_spec_tree(yamltree.load_tree(ATWOOD.replace("SECOND", "up"), "s.yaml"), "s.yaml")
    with pytest.raises(ModelgenError) as caught:
        apply_settings(derive(spec), settings_map(spec, ["r=0"], "--set"))
    assert caught.value.render() == (
        "--set: error: r = 0 makes J y1''/r^2 undefined (a division by zero) in the "
        "equation of y1: that limiting case has no model; give a nonzero value or leave the "
        "parameter out"
    )
