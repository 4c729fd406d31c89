"""ODEs the spec writes out directly (T y' + y = K u): they are the governing equations."""

from __future__ import annotations

from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.laws.derivation import Derivation
from modelgen.spec.model import Spec


def given(spec: Spec) -> Derivation:
    names = [c.name for c in spec.coordinates]
    if len(spec.equations) != len(names):
        raise SpecError(
            f"{len(spec.equations)} equation(s) for {len(names)} coordinate(s): give "
            "one equation per coordinate",
            spec.equations[0].loc,
        )
    for equation in spec.equations:
        residual = equation.lhs - equation.rhs
        if not any(
            s.name.rstrip("'") in names
            for s in residual.free_symbols
            if isinstance(s, type(symbols.t))
        ):
            raise SpecError(
                f"equation '{equation.text}' contains no coordinate ({', '.join(names)})",
                equation.loc,
            )
    return Derivation(
        spec,
        "given equations",
        tuple(names),
        tuple(e.lhs - e.rhs for e in spec.equations),
        outputs=tuple((o.name, o.expr) for o in spec.outputs),
    )
