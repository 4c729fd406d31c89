"""The classification's reasons in words (Lecture 2 §7): each verdict of ``Classification``
with the terms that decide it, as one sentence, its math printed by the caller's ``show``.

Text and JSON print with one ``SyntaxPrinter`` (display or syntax form); LaTeX passes its own
``show``. Keys: order, linearity, smoothness (nonlinear models only), time.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import sympy

from modelgen.analysis.classify import Classification, Kink, Nonlinearity
from modelgen.expr.printer import SyntaxPrinter, display_name

Show = Callable[[sympy.Expr], str]
_DEGREE = {2: "quadratic", 3: "cubic", 4: "quartic", 5: "quintic"}


def printed_reasons(
    c: Classification, order_names: Mapping[str, int], display: bool
) -> tuple[tuple[str, ...], dict[str, str]]:
    """The initial conditions and the reasons in the syntax form (JSON) or the display form
    (θ, sgn: text), printed by one printer."""
    show = SyntaxPrinter(order_names, display=display).doprint
    name = display_name if display else str

    def name_of(signal: sympy.Symbol) -> str:
        return name(signal.name)

    return classification_reasons(c, show, name_of, name)


def classification_reasons(
    c: Classification,
    show: Show,
    name_of: Callable[[sympy.Symbol], str],
    name: Callable[[str], str],
) -> tuple[tuple[str, ...], dict[str, str]]:
    """The initial conditions (q(0), q'(0)) and the reasons by key; ``name_of`` prints a
    signal, ``name`` an input's name."""
    conditions = tuple(f"{name_of(signal)}(0)" for signal in c.conditions)
    words = {"order": _order(c, show, conditions)}
    if c.nonlinear_terms:
        words["linearity"] = "nonlinear: " + "; ".join(
            _nonlinearity(n, show) for n in c.nonlinear_terms
        )
        if c.nonsmooth_terms:
            words["smoothness"] = "nonsmooth: " + "; ".join(
                f"{show(n.value)} {_kink(n.kink, show)}" for n in c.nonsmooth_terms if n.kink
            )
        else:
            words["smoothness"] = _smooth(c.nonlinear_terms, show)
    else:
        names = ", ".join(show(s) for s in c.linear_in)
        words["linearity"] = f"linear: every term is linear in {names}"
        held = [f for f in c.forcing if f not in c.unheld_forcing]
        if held:
            words["linearity"] += (
                f"; {', '.join(show(f) for f in held)} is a constant forcing term "
                "(shift the coordinates to the equilibrium to remove it)"
            )
        if c.unheld_forcing:
            words["linearity"] += (
                f"; {', '.join(show(f) for f in c.unheld_forcing)} is a constant forcing "
                "term that nothing at rest opposes (no position in its equation): a steady "
                "acceleration, with no equilibrium to shift to"
            )
    if c.time_parts:
        words["time"] = "time-varying: " + "; ".join(
            f"{show(part)} depends explicitly on t" for part in c.time_parts
        )
    else:
        example = f" such as {name(c.first_signal)}(t)" if c.first_signal else ""
        words["time"] = (
            "time-invariant: no coefficient depends explicitly on t (input "
            f"signals{example} do not make a model time-varying)"
        )
    return conditions, words


def _order(c: Classification, show: Show, conditions: tuple[str, ...]) -> str:
    highest = [show(sympy.Symbol(signal.name)) for signal in c.highest]
    if c.static:
        return (
            "no derivative: a static (algebraic) model, with no state and no initial "
            "condition; the outputs follow from the inputs at every instant"
        )
    if len(c.orders) == 1:
        plural = "s" if c.order != 1 else ""
        return (
            f"the highest derivative is {highest[0]}: {_ordinal(c.order)} order, {c.order} "
            f"initial condition{plural} ({', '.join(conditions)})"
        )
    return (
        f"highest derivatives {', '.join(highest)}: {c.order} first-order states,"
        f" {c.order} initial conditions ({', '.join(conditions)})"
    )


def _ordinal(n: int) -> str:
    return {1: "first", 2: "second", 3: "third", 4: "fourth"}.get(n, f"{n}th")


def _nonlinearity(n: Nonlinearity, show: Show) -> str:
    text = show(n.value)
    if n.how == "product":
        return f"{text} is a product of {' and '.join(show(f) for f in n.of)}"
    if n.how == "power":
        degree = n.degree
        word = _DEGREE.get(degree, f"of degree {degree}") if degree > 0 else f"of power {degree}"
        return f"{text} is {word} in {show(n.of[0])}"
    kind = "nonlinear and nonsmooth" if n.kink is not None else "nonlinear"
    return f"{text} is {kind} in {', '.join(show(s) for s in n.of)}"


def _smooth(terms: tuple[Nonlinearity, ...], show: Show) -> str:
    """Smooth: every nonlinear term is differentiable, or C¹ where it switches formula; a point
    of unbounded slope (sqrt(h) at h = 0) is said, not hidden."""
    joined, singular = [], []
    said: set[tuple[sympy.Expr, sympy.Expr]] = set()
    for n in terms:
        # One term in two balances (an orifice's flow out of one tank and into the next) is
        # said once: the same switch of the same term up to its sign.
        value = -n.value if n.value.could_extract_minus_sign() else n.value
        for switch in n.joins:
            key = (value, switch.argument)
            if key in said:
                continue
            said.add(key)
            where = f"{show(switch.argument)} = 0"
            if switch.verdict == "C1":
                joined.append(
                    f"{show(n.value)} is continuously differentiable at {where} (its two "
                    "pieces meet with equal slopes)"
                )
            else:
                singular.append(
                    f"{show(n.value)} is not differentiable at {where} (its slope grows "
                    f"without bound there; smooth where {show(switch.argument)} > 0)"
                )
    if singular:
        return "smooth except at isolated points: " + "; ".join([*singular, *joined])
    return "smooth: every nonlinear term is differentiable" + "".join(f"; {j}" for j in joined)


def _kink(kink: Kink, show: Show) -> str:
    where = " = ".join([show(kink.at), "0"]) if kink.at is not None else "its switch points"
    return f"{'jumps' if kink.jumps else 'has a kink'} at {where}"
