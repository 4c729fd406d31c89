"""The inerter (the element added by following CONTRIBUTING.md's "add an element" recipe):
F = b (q1'' - q2''), the equal and opposite loads placed by the pathway, between two bodies and
to the ground. Hand derivation for the bundled inerter_suspension: with the mass matrix
M = [[m_s + b_i, -b_i], [-b_i, m_u + b_i]], det M = m_s m_u + b_i (m_s + m_u)."""

from __future__ import annotations

import sympy

from modelgen.api import build
from modelgen.elements.base import Force
from modelgen.elements.mechanical import Inerter
from modelgen.elements.pathway import End
from modelgen.errors import Location
from modelgen.expr import symbols
from modelgen.render.equations import ModelPrinter
from tests.conftest import model_path

DET = "(m_s*b_i + m_u*b_i + m_s*m_u)"


def test_inerter_loads_are_equal_and_opposite() -> None:
    b = sympy.Symbol("b")
    inerter = Inerter(
        "inerter",
        Location("spec.yaml", 1, 1),
        (End("x1", "coordinate"), End("x2", "coordinate")),
        b=b,
    )
    relative = symbols.signal("x1", 2) - symbols.signal("x2", 2)
    assert inerter.forces({}) == (
        Force("x1", -b * relative, "inerter b", "inerter"),
        Force("x2", b * relative, "inerter b", "inerter"),
    )


def test_suspension_equations_and_matrices() -> None:
    model = build(model_path("inerter_suspension"))
    show = ModelPrinter(model, display=False)
    assert [" = ".join(show.ode(ode)) for ode in model.odes] == [
        "(b_i + m_s)*x_s'' - b_i*x_u'' + b_s*x_s' - b_s*x_u' + k_s*x_s - k_s*x_u = 0",
        "(b_i + m_u)*x_u'' - b_i*x_s'' + b_s*x_u' - b_s*x_s' + (k_s + k_t)*x_u - k_s*x_s = k_t*y_r",
    ]
    matrices = model.state_space.matrices
    assert show.matrix_rows(matrices["A"]) == [
        ["0", "1", "0", "0"],
        [f"-m_u*k_s/{DET}", f"-m_u*b_s/{DET}", f"(m_u*k_s - b_i*k_t)/{DET}", f"m_u*b_s/{DET}"],
        ["0", "0", "0", "1"],
        [
            f"m_s*k_s/{DET}",
            f"m_s*b_s/{DET}",
            f"-(b_i*k_t + m_s*k_s + m_s*k_t)/{DET}",
            f"-m_s*b_s/{DET}",
        ],
    ]
    assert show.matrix_rows(matrices["E"]) == [
        ["0"],
        [f"b_i*k_t/{DET}"],
        ["0"],
        [f"(b_i*k_t + m_s*k_t)/{DET}"],
    ]
    assert show.matrix_rows(matrices["C"]) == [["1", "0", "-1", "0"]]
    assert show.matrix_rows(matrices["F"]) == [["0"]]


def test_inerter_to_ground_adds_to_the_inertia(write_spec) -> None:
    path = write_spec(
        "name: grounded\n"
        "parameters: {m: {description: mass}, b: {description: inertance}, k: {description: k}}\n"
        "inputs: {u: {description: force}}\n"
        "coordinates: {q: {body: cart, inertia: m}}\n"
        "elements:\n"
        "  - {type: inerter, b: b, between: [q, ground]}\n"
        "  - {type: spring, k: k, between: [q, ground]}\n"
        "  - {type: force, value: u, on: q}\n"
    )
    model = build(path)
    show = ModelPrinter(model, display=False)
    assert [" = ".join(show.ode(ode)) for ode in model.odes] == ["(b + m)*q'' + k*q = u"]
    assert show.matrix_rows(model.state_space.matrices["A"]) == [["0", "1"], ["-k/(b + m)", "0"]]
    assert show.matrix_rows(model.state_space.matrices["B"]) == [["0"], ["1/(b + m)"]]
