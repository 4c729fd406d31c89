"""Physical laws: pick the law from the kinds of element a spec uses, and apply it."""

from __future__ import annotations

from collections.abc import Callable

from modelgen.errors import SpecError
from modelgen.laws.derivation import Balance, Derivation
from modelgen.laws.given import given
from modelgen.laws.massless import has_massless_points
from modelgen.laws.newton import newton
from modelgen.laws.stretch import in_ends, keep_quantities
from modelgen.spec.model import Spec

__all__ = ["Balance", "Derivation", "derive"]


def _forms() -> dict[str, Callable[[Spec], Derivation]]:
    """The law of each spec form that does not depend on its elements' domains."""
    from modelgen.laws.lagrange import lagrange

    return {"equations": given, "planar": lagrange}


def _laws() -> dict[frozenset[str], Callable[[Spec], Derivation]]:
    from modelgen.laws.kirchhoff import LAWS

    table: dict[frozenset[str], Callable[[Spec], Derivation]] = {
        frozenset({"mechanical"}): newton,
    }
    table.update(LAWS)
    return table


def derive(spec: Spec) -> Derivation:
    """Apply the law the spec's form calls for (given equations, planar bodies), or for a
    spec of 1-D elements the law of its elements' domains. A named spring's or damper's
    quantities (delta_s, f_s) are written in its ends' motions first."""
    return keep_quantities(_derive(in_ends(spec)), spec)


def _derive(spec: Spec) -> Derivation:
    by_form = _forms().get(spec.form)
    if by_form is not None:
        return by_form(spec)
    if not spec.elements:
        raise SpecError("the spec has neither elements nor equations", None)
    domains = frozenset(type(element).domain for element in spec.elements)
    if domains == {"mechanical"} and has_massless_points(spec):
        # A massless point's balance may be algebraic: the coupled machinery eliminates it.
        domains = frozenset({"coupling", "mechanical"})
    # Newton's law needs none of the circuit machinery (importing it costs a start-up).
    law = newton if domains == {"mechanical"} else _laws().get(domains)
    if law is None:
        raise SpecError(
            f"no law combines elements of the domains {', '.join(sorted(domains))}",
            spec.elements[0].loc,
        )
    return law(spec)
