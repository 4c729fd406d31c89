"""Issue 16, item 6: faults name the element by the spec's label, each part of a shared
monomial by its own element, and an inverted coefficient's units in the units the spec
declared (1/F)."""

from __future__ import annotations

from tests.check_helpers import one


def test_the_label_names_the_element() -> None:
    result = one(
        "quarter_car",
        "ode",
        "m_u x_u'' + b_s x_u' - b_s x_s' + k_s x_u - k_s x_s = -u + k_t y_r",
    )
    assert (result.verdict, result.message) == (
        "wrong",
        "the tire stiffness term k_t x_u is missing",
    )


def test_the_inverted_coefficient_in_declared_units() -> None:
    result = one("rlc_series", "ode", "L q_e'' + R q_e' + C q_e = v")
    assert [f.message for f in result.faults] == [
        "wrong coefficient on the capacitor C1 (C) term (q_e): C where 1/C is expected",
        "dimensionally inconsistent: C q_e has units F*C (s^5*A^3/(kg*m^2)), not V (kg*m^2/(s^3*A)): "
        "C is in F (s^4*A^2/(kg*m^2)) where 1/F (kg*m^2/(s^4*A^2)) is needed",
    ]
