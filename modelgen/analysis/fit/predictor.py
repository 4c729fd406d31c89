"""The model's predicted outputs at the measured sample times, as a function of the estimated
quantities (parameters, and initial states when they are estimated).

An LTI model is discretised exactly (the matrix exponential of the augmented matrix, for each
distinct sampling interval): a zero-order hold keeps each input at its sample until the next,
a linear hold interpolates between samples (first-order-hold discretisation). Any other model
(nonlinear, nonsmooth, time-varying) is integrated by scipy's ``solve_ivp`` on the state form
f(x, w, t) that ``simulate`` integrates, at its tolerances, restarted at every sample where a
held input changes (so a step in the data is a break of the integration, as in ``simulate``).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import sympy

from modelgen.analysis.fit.discrete import expm, recurrence
from modelgen.analysis.fit.switching import Switching
from modelgen.analysis.model import Model
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols

Hold = Literal["zoh", "linear"]
HOLDS: tuple[Hold, ...] = ("zoh", "linear")


@dataclass(frozen=True)
class Start:
    """How each state's initial value is found: a given number, the first sample (through the
    outputs that measure it), estimated (its index among the estimated quantities), or 0."""

    given: Mapping[int, float]
    estimated: Mapping[int, int]
    from_sample: tuple[int, ...]


def require_fit() -> tuple[Any, Any]:
    """numpy and scipy, or the error that says what to install."""
    try:
        import numpy
        import scipy
    except ImportError:
        raise ModelgenError(
            "fit needs numpy and scipy: install modelgen[sim] (pip install 'modelgen[sim]')"
        ) from None
    return numpy, scipy


class Predictor:
    """``predict(theta)``: the outputs (samples x measured outputs) for the estimated
    quantities ``theta`` (the free parameters in order, then the estimated initial states)."""

    def __init__(
        self,
        model: Model,
        free: Sequence[sympy.Symbol],
        values: Mapping[sympy.Basic, sympy.Expr],
        times: Any,
        signals: Any,
        outputs: Sequence[int],
        first: Any,
        start: Start,
        hold: Hold,
    ) -> None:
        numpy, _ = require_fit()
        self.np = numpy
        form = model.state_space
        self.model, self.free, self.hold = model, tuple(free), hold
        self.t, self.w, self.rows, self.first = times, signals, list(outputs), first
        self.start = start
        self.readable_estimated: tuple[int, ...] = ()  # estimated states the first sample reads
        self.n = len(form.states)
        self.x = [state.symbol for state in form.states]
        self.w_symbols = [*form.inputs, *form.disturbances]
        where = Location(model.spec.file)
        derivatives = [s for s in self.w_symbols if symbols.split_derivative(s)[1] > 0]
        if derivatives:
            raise ModelgenError(
                f"{derivatives[0].name} enters the state equations: a fit needs the model in "
                "its signals, not their derivatives (measured data has no derivative)",
                where,
            )
        # The state form's entries are sympy expressions already: no conversion.
        f = [sympy.Add(e).subs(values) for e in form.f]
        h = [sympy.Add(form.h[i]).subs(values) for i in self.rows]
        zeros = [f"{k} = 0" for k, v in values.items() if v.is_zero]
        labels = [form.outputs[i] for i in self.rows]
        for label, e in [*zip((f"{s.name}'" for s in form.states), f), *zip(labels, h)]:
            if e.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):  # m = 0 in k/m
                given = f" ({', '.join(zeros)})" if zeros else ""
                raise ModelgenError(
                    f"the equation of {label} is undefined with these parameter values{given}: "
                    "it divides by zero; give the parameters values that keep the model "
                    "defined, or estimate them",
                    Location("--param"),
                )
        known = {*self.x, *self.w_symbols, symbols.t, *self.free}
        stray = set().union(*(e.free_symbols for e in (*f, *h))) - known
        if stray:
            names = ", ".join(sorted(map(str, stray)))
            raise ModelgenError(f"no value for {names}: give it a value or estimate it", where)
        self.lti = (
            model.classification.lti
            and form.matrices is not None
            and not any(e.has(symbols.t) for e in (*f, *h))
        )
        args = [symbols.t, self.x, self.w_symbols, list(self.free)]
        self.h_of = sympy.lambdify(args, h, modules="numpy", dummify=True)
        self.c_of = sympy.lambdify(
            [list(self.free)],
            sympy.Matrix(h).jacobian(self.x).subs(dict.fromkeys(self.x, 0)),
            modules="numpy",
            dummify=True,
        )
        jacobian = sympy.Matrix(h).jacobian(self.x)
        # A state can be read off the first sample when the outputs are linear in it.
        self.readable = tuple(
            i for i in range(self.n) if jacobian[:, i].free_symbols.isdisjoint(self.x)
        )
        if self.lti:
            self._lti_setup(f, h)
        else:
            self.switching = Switching(f, self.x, self.w_symbols, self.free)
            self.f_of, self.jac_of = self.switching.f_of, self.switching.jac_of

    # -- initial states --------------------------------------------------------------------

    def measured_states(self, theta: Any, candidates: Sequence[int]) -> tuple[int, ...]:
        """The states among ``candidates`` that the first sample fixes: those the outputs are
        linear in whose columns of dh/dx are independent (taken in state order)."""
        np = self.np
        c = np.atleast_2d(np.asarray(self.c_of(list(theta[: len(self.free)])), dtype=float))
        chosen: list[int] = []
        for i in candidates:
            if i not in self.readable:
                continue
            trial = c[:, [*chosen, i]]
            if (
                np.linalg.matrix_rank(trial, tol=1e-9 * max(1.0, np.abs(c).max()))
                == len(chosen) + 1
            ):
                chosen.append(i)
        return tuple(chosen)

    def initial(self, theta: Any) -> Any:
        np = self.np
        x0 = np.zeros(self.n)
        for index, value in self.start.given.items():
            x0[index] = value
        p = len(self.free)
        for index, k in self.start.estimated.items():
            x0[index] = theta[p + k]
        if self.start.from_sample:
            # y(0) = h(x0, w(0)): solve for the states the outputs measure (h linear in them).
            chosen = list(self.start.from_sample)
            c = np.atleast_2d(np.asarray(self.c_of(list(theta[:p])), dtype=float))
            rest = x0.copy()
            rest[chosen] = 0.0
            base = np.asarray(self.h_of(self.t[0], rest, self.w[0], list(theta[:p])), dtype=float)
            solution, *_ = np.linalg.lstsq(c[:, chosen], self.first - base, rcond=None)
            x0[chosen] = solution
        return x0

    # -- the LTI path ----------------------------------------------------------------------

    def _lti_setup(self, f: Sequence[sympy.Expr], h: Sequence[sympy.Expr]) -> None:
        x, w = sympy.Matrix(self.x), sympy.Matrix(self.w_symbols)
        fm, hm = sympy.Matrix(f), sympy.Matrix(h)
        a = fm.jacobian(x)
        b = fm.jacobian(w) if self.w_symbols else sympy.zeros(self.n, 0)
        c = hm.jacobian(x)
        d = hm.jacobian(w) if self.w_symbols else sympy.zeros(len(h), 0)
        free = [list(self.free)]
        self.matrices_of = sympy.lambdify(free, [a, b, c, d], modules="numpy", dummify=True)
        rounded = self.np.round(self.np.diff(self.t), 12)
        self.steps, self.step_index = self.np.unique(rounded, return_inverse=True)

    def _discrete(self, a: Any, b: Any) -> tuple[Any, Any, Any]:
        """Φ, Γ0 and Γ1 for each distinct interval: x+ = Φ x + Γ0 w_k + Γ1 (w_k+1 - w_k)."""
        np = self.np
        n, m = a.shape[0], b.shape[1]
        phis, g0s, g1s = [], [], []
        for dt in self.steps:
            big = np.zeros((n + 2 * m, n + 2 * m))
            big[:n, :n] = a * dt
            big[:n, n : n + m] = b * dt
            big[n : n + m, n + m :] = np.eye(m)
            e = expm(big, np)
            phis.append(e[:n, :n])
            g0s.append(e[:n, n : n + m])
            g1s.append(e[:n, n + m :])
        return np.array(phis), np.array(g0s), np.array(g1s)

    def _lti(self, theta: Any, x0: Any) -> Any:
        np = self.np
        a, b, c, d = (
            np.atleast_2d(np.asarray(m, dtype=float))
            for m in self.matrices_of(list(theta[: len(self.free)]))
        )
        b = b.reshape(self.n, -1)
        d = d.reshape(len(self.rows), -1)
        phis, g0s, g1s = self._discrete(a, b)
        w = self.w
        drive = np.einsum("kij,kj->ki", g0s[self.step_index], w[:-1])
        if self.hold == "linear":
            drive += np.einsum("kij,kj->ki", g1s[self.step_index], np.diff(w, axis=0))
        states = recurrence(phis, self.step_index, drive, x0, np)
        return states @ c.T + w @ d.T

    # -- the ODE path ----------------------------------------------------------------------

    def _ode(self, theta: Any, x0: Any) -> Any:
        np = self.np
        p = list(theta[: len(self.free)])
        t, w = self.t, self.w
        if self.hold == "zoh":
            changes = [k for k in range(1, len(t)) if np.any(w[k] != w[k - 1])]
        else:
            changes = []
        breaks = [0, *changes, len(t) - 1]
        out = np.empty((len(t), len(self.rows)))
        state = np.asarray(x0, dtype=float)
        for left, right in itertools.pairwise(breaks):
            if right <= left:
                continue
            states, state = self._piece(left, right, state, p)
            for j, k in enumerate(range(left, right + 1)):
                out[k] = self.h_of(t[k], states[j], w[k], p)
        if len(t) == 1:
            out[0] = self.h_of(t[0], state, w[0], p)
        return out

    def _piece(self, left: int, right: int, state: Any, p: list[Any]) -> tuple[list[Any], Any]:
        """The states at samples left..right, integrated mode by mode (see switching.py)."""
        from scipy import integrate

        np = self.np
        t, switching = self.t, self.switching
        drive = self._drive(left)
        states: list[Any] = []
        now = float(t[left])
        modes: list[Any] = [0.0] * switching.count
        for _ in range(10_000):
            modes = switching.choose(now, state, drive(now), p, modes)
            values = switching.values(modes)
            wanted = t[left + len(states) : right + 1]
            solution = integrate.solve_ivp(
                lambda s, y, drive=drive, values=values: self.f_of(
                    s, y, drive(s), p, values(s, y, drive(s), p)
                ),
                (now, float(t[right])),
                state,
                method="LSODA",
                t_eval=wanted,
                rtol=1e-10,
                atol=1e-12,
                jac=lambda s, y, drive=drive, values=values: self.jac_of(
                    s, y, drive(s), p, values(s, y, drive(s), p)
                ),
                events=switching.events(modes, drive, p) or None,
            )
            if not solution.success:
                raise ModelgenError(
                    f"the solver stopped near t = {now:g}: {solution.message}",
                    Location(self.model.spec.file),
                )
            if len(wanted):
                states.extend(np.asarray(solution.y).T)
            if solution.status != 1:
                return states, solution.y[:, -1]
            now, state = next(
                (float(times[0]), found[0])
                for times, found in zip(solution.t_events, solution.y_events)
                if len(times)
            )
        raise ModelgenError(
            f"the model switches too often near t = {now:g} (more than 10000 times in one "
            "sample interval)",
            Location(self.model.spec.file),
        )

    def _drive(self, left: int) -> Any:
        np = self.np
        if self.hold == "zoh" or not self.w.shape[1]:
            held = list(self.w[left])
            return lambda s: held
        columns = self.w.T
        return lambda s: [np.interp(s, self.t, column) for column in columns]

    def predict(self, theta: Any) -> Any:
        x0 = self.initial(theta)
        return self._lti(theta, x0) if self.lti else self._ode(theta, x0)
