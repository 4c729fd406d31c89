"""Integrating a nonsmooth state form: each sign(g(x)) (Coulomb friction's sgn(q')) is a mode
s = ±1 held while g keeps its sign, and the integration stops where g crosses zero to pick the
next mode (Filippov's convention). When the flow on both sides points into g = 0 (a mass whose
spring cannot overcome its friction), the motion slides along it: s takes the value in [-1, 1]
that keeps g' = 0 (the friction equals the other forces: the mass sticks), until that value
would leave [-1, 1]. The solver never steps across a discontinuity, and never chatters.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import sympy

from modelgen.expr import symbols

LEVEL = 1e-9  # |g| below this (relative to the state's size) counts as on the surface


class Switching:
    def __init__(
        self,
        f: Sequence[sympy.Expr],
        x: Sequence[sympy.Symbol],
        w: Sequence[sympy.Symbol],
        free: Sequence[sympy.Symbol],
    ) -> None:
        terms = sorted(
            {a for e in f for a in e.atoms(sympy.sign) if a.args[0].free_symbols & set(x)},
            key=sympy.default_sort_key,
        )
        modes = [sympy.Dummy(f"s{j}") for j in range(len(terms))]
        changed = [e.xreplace(dict(zip(terms, modes))) for e in f]
        # Only modes that enter f affinely can slide; otherwise the model keeps its sign().
        affine = all(sympy.diff(e, s, 2) == 0 for e in changed for s in modes)
        self.count = len(terms) if affine and terms else 0
        if not self.count:
            modes, changed = [], list(f)
        args = [symbols.t, list(x), list(w), list(free), modes]
        self.f_of = sympy.lambdify(args, changed, modules="numpy", dummify=True)
        jac = sympy.Matrix(changed).jacobian(x)
        jac = jac.replace(lambda e: isinstance(e, sympy.DiracDelta), lambda e: sympy.S.Zero)
        self.jac_of = sympy.lambdify(args, jac, modules="numpy", dummify=True)
        guards = [term.args[0] for term in terms[: self.count]]
        rates = [(sympy.Matrix([g]).jacobian(x) * sympy.Matrix(changed))[0] for g in guards]
        self.g_of = [sympy.lambdify(args, g, modules="numpy", dummify=True) for g in guards]
        self.rate_of = [sympy.lambdify(args, r, modules="numpy", dummify=True) for r in rates]
        self.slide_of = []
        for j, rate in enumerate(rates):
            gain = sympy.diff(rate, modes[j])
            rest = rate.subs(modes[j], 0)
            self.slide_of.append(
                sympy.lambdify(args, -rest / gain, modules="numpy", dummify=True)
                if gain != 0 and not gain.has(modes[j])
                else None
            )

    def choose(self, t: float, y: Any, w: Any, p: Any, previous: Sequence[float]) -> list[Any]:
        """The mode of each sign: +1, -1, or "slide" where the flow holds g = 0."""
        scale = 1.0 + float(max(abs(v) for v in y)) if len(y) else 1.0
        modes: list[Any] = list(previous)
        for j in range(self.count):
            numeric = [m if not isinstance(m, str) else 0.0 for m in modes]
            g = float(self.g_of[j](t, y, w, p, numeric))
            if abs(g) > LEVEL * scale:
                modes[j] = 1.0 if g > 0 else -1.0
                continue
            up = float(self.rate_of[j](t, y, w, p, _with(numeric, j, 1.0)))
            down = float(self.rate_of[j](t, y, w, p, _with(numeric, j, -1.0)))
            if up > 0 and not down < 0:
                modes[j] = 1.0
            elif down < 0 and not up > 0:
                modes[j] = -1.0
            elif up > 0 and down < 0:
                modes[j] = 1.0 if up >= -down else -1.0
            elif self.slide_of[j] is not None:
                modes[j] = "slide"
            else:
                modes[j] = 0.0
        return modes

    def values(self, modes: Sequence[Any]) -> Callable[[float, Any, Any, Any], list[float]]:
        """The modes' numbers at (t, y): a sliding one from its equivalent value."""
        sliding = [j for j, m in enumerate(modes) if m == "slide"]
        fixed = [0.0 if m == "slide" else float(m) for m in modes]

        def at(t: float, y: Any, w: Any, p: Any) -> list[float]:
            if not sliding:
                return fixed
            numeric = list(fixed)
            for j in sliding:
                value = float(self.slide_of[j](t, y, w, p, numeric))  # type: ignore[misc]
                numeric[j] = min(1.0, max(-1.0, value))
            return numeric

        return at

    def events(self, modes: Sequence[Any], drive: Any, p: Any) -> list[Any]:
        """Where a mode ends: g crosses zero against its mode, or a sliding value leaves
        [-1, 1]."""
        values = self.values(modes)
        found = []
        for j, mode in enumerate(modes):
            if mode == "slide":

                def leave(t: float, y: Any, j: int = j) -> float:
                    numeric = [0.0 if m == "slide" else float(m) for m in modes]
                    value = float(self.slide_of[j](t, y, drive(t), p, numeric))  # type: ignore[misc]
                    return value * value - 1.0

                leave.terminal, leave.direction = True, 1  # type: ignore[attr-defined]
                found.append(leave)
            elif mode != 0.0:

                def cross(t: float, y: Any, j: int = j) -> float:
                    return float(self.g_of[j](t, y, drive(t), p, values(t, y, drive(t), p)))

                cross.terminal = True  # type: ignore[attr-defined]
                cross.direction = -1.0 if mode > 0 else 1.0  # type: ignore[attr-defined]
                found.append(cross)
        return found


def _with(values: Sequence[float], j: int, value: float) -> list[float]:
    result = list(values)
    result[j] = value
    return result
