"""Check one submission against a model: every answer, each under a time limit, then the
state-space answers as a whole (a different state choice), then the instructor's anticipated
mistakes."""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import replace
from functools import partial
from typing import TypeVar

import sympy

from modelgen.analysis.model import Model
from modelgen.check.amend import (
    STATE_SPACE,
    TIMED,
    assumed_positive,
    fixed_states,
    reread,
    time_use,
)
from modelgen.check.compare.equations import compare_odes
from modelgen.check.compare.readings import positive_reading, reading, signed_coordinates
from modelgen.check.compare.similarity import Realisation, Similarity, compare, simple
from modelgen.check.kinds.classification import check_classification, check_conditions, check_order
from modelgen.check.kinds.linearized import equilibrium_points
from modelgen.check.kinds.matrices import Grid, check_matrices, expected_matrices
from modelgen.check.kinds.mistakes import Prepared, matching, prepare
from modelgen.check.kinds.operating_point import check_linear_matrices
from modelgen.check.kinds.outputs import check_outputs
from modelgen.check.kinds.state_equations import Checked, check_states, linear_parts
from modelgen.check.limits import DEFAULT_TIME_LIMIT, Deadline, deadline
from modelgen.check.notation import in_notations, latex_twin
from modelgen.check.per_item import check_errors, each_answer
from modelgen.check.read.answers import MATRICES, Answer, Submission
from modelgen.check.read.state_choice import Frame, convention, convention_text, frame, named
from modelgen.check.reference import Reference, reference, with_states
from modelgen.check.rereading import near_values_read, quantities_read
from modelgen.check.verdict import (
    DIFFERENT_STATES,
    UNDECIDED,
    WRONG,
    Fault,
    Grade,
    Result,
    joined,
)
from modelgen.errors import Location, ModelgenError

T = TypeVar("T")
__all__ = ["Checker", "check_errors"]
_STATE_SPACE = STATE_SPACE


class Checker:
    """Checks submissions against one model (built once; reused across a batch)."""

    def __init__(
        self,
        model: Model,
        time_limit: float | None = DEFAULT_TIME_LIMIT,
        ref: Reference | None = None,
        numbers: str | None = None,
    ) -> None:
        """``numbers``: "symbols" (a parameter's value written for it is wrong) or "values"
        (right, with a note); None: as the spec's check: {numbers: ...} says."""
        self.ref = reference(model) if ref is None else ref
        self.time_limit = time_limit
        self.numbers = numbers or model.spec.check_numbers
        self.convention = convention(self.ref)
        self.mistakes: list[Prepared] = []
        # Definitions and values (9.81 for g): the answers read once more, only when wrong.
        self.reading = reading(self.ref) if ref is None else None
        self._other: Checker | None = None
        # Coordinates whose sign the model keeps (a spring's |r|): answers read once more as if
        # they were positive, only when wrong, to say why k (r - L0) is not the model's.
        self.signed = signed_coordinates(self.ref) if ref is None else ()
        self._positive: Checker | None = None
        self._latex: Checker | None = None  # the same checker wording feedback in LaTeX
        if ref is not None:
            return
        if model.spec.mistakes:
            with deadline(
                time_limit and time_limit * len(model.spec.mistakes),
                "an anticipated mistake of the spec",
            ):
                self.mistakes = prepare(self.ref, self.convention)

    def timed(self, answers: list[Answer], action: Callable[[], T]) -> T:
        limit = None if self.time_limit is None else self.time_limit * max(1, len(answers))
        try:
            with deadline(limit, "answer", answers[0].loc if answers else None):
                return action()
        except Deadline as error:
            where = answers[0].loc if answers else None
            raise ModelgenError(error.message, where) from None
        except RecursionError:
            where = answers[0].loc if answers else Location("<answer>")
            raise ModelgenError("answer is nested too deeply to compare", where) from None

    def check(self, submission: Submission) -> Grade:
        """Every answer of the submission, each on its own (see check/per_item.py)."""
        return each_answer(self._check, submission)

    def _check(self, submission: Submission) -> tuple[Result, ...]:
        """Every answer graded, its feedback in its notation (check/notation.py)."""
        # (The LaTeX twin is built on the first LaTeX answer only.)
        return in_notations(submission, self._graded, lambda s: self.in_latex()._graded(s))

    def in_latex(self) -> Checker:
        """This checker with its feedback worded in LaTeX (built once, on first use)."""
        if self.ref.latex:
            return self
        if self._latex is None:
            twin = copy.copy(self)
            twin.ref = latex_twin(self.ref)
            twin.convention = convention(twin.ref)
            twin.reading = reading(twin.ref) if self.reading is not None else None
            twin._other = None
            twin._positive = None
            twin._latex = twin
            self._latex = twin
        return self._latex

    def _graded(self, submission: Submission, rewritten: bool = True) -> tuple[Result, ...]:
        """Every answer graded, and read once more where wrong (a parameter's value for its
        name, ...); ``rewritten``: also graded once more with one thing written otherwise
        (check/rereading.py), which never itself rewrites again."""
        definitions = submission.definitions
        fixed = self.ref.model.spec.check_states == "fixed"
        if definitions is not None and definitions.text.strip().lower() == "fixed":
            # --states fixed: the homework's states are the spec's; no answer to grade.
            fixed = True
            kept = tuple(a for a in submission.answers if a is not definitions)
            submission = replace(submission, answers=kept)
        results = self.grade(submission, fixed)
        if self.reading is not None and any(
            r.verdict == WRONG and r.kind in TIMED for r in results
        ):
            if self._other is None:
                self._other = Checker(self.ref.model, self.time_limit, self.reading.ref)
            try:
                others = self._other.grade(submission, fixed)
            except ModelgenError:
                others = ()
            if others:
                symbols_only = self.numbers == "symbols"
                results = tuple(
                    reread(self.ref, self.reading, submission, list(results), others, symbols_only)
                )
        if rewritten:
            once = partial(self._graded, rewritten=False)
            if self.reading is not None and self.reading.values:
                results = near_values_read(self.ref, self.reading, submission, results, once)
            results = quantities_read(self.ref, submission, results, once)
        if self.signed and any(r.verdict == WRONG and r.kind in TIMED for r in results):
            # k (r - L0) for the model's k r - k L0 sgn(r): right only where r > 0.
            if self._positive is None:
                self._positive = Checker(
                    self.ref.model, self.time_limit, positive_reading(self.ref, self.signed)
                )
            try:
                others = self._positive.grade(submission, fixed)
            except ModelgenError:
                others = ()
            results = tuple(assumed_positive(self.ref, self.signed, list(results), others))
        return results

    def grade(self, submission: Submission, fixed: bool = False) -> tuple[Result, ...]:
        """Every answer of the submission graded together (``fixed``: only the spec's states
        are right, as the homework fixed them); an error stops the whole."""
        ref = self.ref
        results: list[Result] = []
        definitions = submission.definitions
        chosen, verdict = self.timed(
            [definitions] if definitions else list(submission.answers[:1]),
            lambda: frame(ref, definitions),
        )
        if verdict is not None:
            results.append(verdict)
        elif submission.of("state"):
            # z1' = ... without --states: states of the student's own, whatever they stand for.
            written = [
                *submission.of("state"),
                *(a for a in submission.withdrawn if a.kind == "state"),
            ]
            renamed = self.timed(submission.of("state"), lambda: named(ref, written))
            chosen = renamed or chosen
        odes = submission.of("ode")
        if odes and ref.model.classification.static:
            raise ModelgenError(
                "the model is static (order 0): it has no differential equation to check; "
                'give its algebraic equations as outputs (--output "y = ...")',
                odes[0].loc,
            )
        if odes:
            # --states "v=v_C1, iL=i_L1": the student's names of coordinates read in ODEs too.
            given = {s.name: s.definition for s in chosen.states} if definitions else {}
            own = with_states(ref, given)
            results += self.timed(odes, lambda: compare_odes(own, odes))
        states = submission.of("state")
        checked_states = self.timed(states, lambda: check_states(chosen, states))
        results += checked_states.results
        outputs = submission.of("output")
        checked_outputs = self.timed(outputs, lambda: check_outputs(chosen, outputs))
        results += checked_outputs.results
        matrices = [a for a in submission.answers if a.kind in MATRICES]
        at = submission.of("at")
        if at or submission.of("K"):
            # A linearization (--at) or the constant forcing K: no other states are sought.
            linear = matrices + submission.of("K")
            matrix_results, _ = self.timed(
                linear or at,
                lambda: check_linear_matrices(chosen, at[0] if at else None, linear),
            )
            grids: dict[str, Grid] = {}
        else:
            if matrices and not ref.model.classification.lti:
                # The model's equilibria, once, under the run's limit and the solve's own, not
                # an answer's: their time is the model's, not the answer's.
                equilibrium_points(ref.model)
            matrix_results, grids = self.timed(matrices, lambda: check_matrices(chosen, matrices))
        results += matrix_results
        meanings = {
            s.name: s.definition.name
            for s in chosen.states
            if isinstance(s.definition, sympy.Symbol)
        }
        for answer in submission.answers:
            single: Callable[[Answer], Result] | None = {
                "classification": lambda a: check_classification(ref, a),
                "order": lambda a: check_order(ref, a),
                "initial_conditions": lambda a: check_conditions(ref, a, meanings),
            }.get(answer.kind)
            if single is not None:
                results.append(self.timed([answer], partial(single, answer)))
        state_answers = [a for a in submission.answers if a.kind in _STATE_SPACE]
        if fixed:
            results = fixed_states(ref, chosen, results)
        else:
            results = self.timed(
                state_answers,
                lambda: self.other_states(chosen, results, checked_states, checked_outputs, grids),
            )
        results = self.timed(
            list(submission.answers), lambda: self.anticipated(chosen, submission, results)
        )
        results = self.timed(list(submission.answers), lambda: time_use(ref, submission, results))
        return tuple(results)

    def other_states(
        self,
        chosen: Frame,
        results: list[Result],
        states: Checked,
        outputs: Checked,
        grids: dict[str, Grid],
    ) -> list[Result]:
        """Wrong state-space answers that are right for another choice of states."""
        ref = self.ref
        failing = [r for r in results if r.kind in _STATE_SPACE and r.verdict == WRONG]
        if chosen.explicit or not failing or not ref.model.classification.lti:
            return results
        if any(
            f.kind in ("not_state_form", "non_state", "extra_equation")
            for r in failing
            for f in r.faults
        ):
            return results
        model = expected_matrices(chosen)
        if isinstance(model, str) or ref.model.state_space.constant:
            return results  # (a constant forcing term K would need T K as well)
        student = _realisation(chosen, states, outputs, grids, model)
        if student is None:
            return results
        G = sympy.Matrix.hstack(sympy.Matrix(model["B"]), sympy.Matrix(model["E"]))
        H = sympy.Matrix.hstack(sympy.Matrix(model["D"]), sympy.Matrix(model["F"]))
        mine = Realisation(sympy.Matrix(model["A"]), G, sympy.Matrix(model["C"]), H)
        if student.G is not None and student.G.cols == sympy.Matrix(model["B"]).cols:
            mine = Realisation(mine.A, sympy.Matrix(model["B"]), mine.C, sympy.Matrix(model["D"]))
        found = compare(chosen, mine, student)
        if found.holds is False:
            return results
        if not chosen.renamed:
            # The spec's state names mean the spec's states (x1 = q, x2 = q', Lecture 2 Eq. 12):
            # the answer stays wrong in them; what it would be right for is a hint only.
            if found.holds is None or not simple(found.T):
                return results
            return _hinted(results, failing, student, found)
        if found.holds and not simple(found.T, alike=True):
            # States of the student's own, undefined (w1' = w2, ...): right only for a choice
            # no first course makes (w = (M2/M1) x: a 1/M1 written for 1/M2) is a mistake.
            return results
        if found.holds is None:
            message = (
                "undecided: it may be right for a different choice of states, but the "
                "symbolic and numeric checks disagree"
            )
            return [
                replace(r, verdict=UNDECIDED, message=message, faults=()) if r in failing else r
                for r in results
            ]
        if found.states:
            message = (
                f"correct for a different state choice: your states are "
                f"{found.states} (the spec's are {convention_text(ref)}); the "
                f"characteristic polynomial is the model's, {found.polynomial}"
            )
        else:
            message = (
                f"correct for a different state choice: it has the model's "
                f"characteristic polynomial {found.polynomial} (the spec's states are "
                f"{convention_text(ref)})"
            )
        return [
            replace(r, verdict=DIFFERENT_STATES, message=message, faults=())
            if r.kind in _STATE_SPACE and r.verdict == WRONG and _covered(r, student)
            else r
            for r in results
        ]

    def anticipated(
        self, chosen: Frame, submission: Submission, results: list[Result]
    ) -> list[Result]:
        if not self.mistakes:
            return results
        by_label = {a.label: a for a in submission.answers}
        updated = []
        for result in results:
            answer = by_label.get(result.label)
            feedback = ""
            if result.verdict == WRONG and answer is not None and answer.kind == result.kind:
                feedback = matching(self.ref, chosen, answer, self.mistakes)
            if feedback:
                faults = (Fault("anticipated", feedback), *result.faults)
                result = replace(result, faults=faults, message=joined(faults))
            updated.append(result)
        return updated


def _hinted(
    results: list[Result], failing: list[Result], student: Realisation, found: Similarity
) -> list[Result]:
    """Wrong answers that would be right for other states, with those states named."""
    hint = (
        f"it would be right for the states {found.states}"
        if found.states
        else f"it would be right for another choice of states: it has the model's "
        f"characteristic polynomial {found.polynomial}"
    )
    hinted = []
    for result in results:
        if result in failing and _covered(result, student):
            faults = (*result.faults, Fault("other_states", hint))
            result = replace(result, faults=faults, message=joined(faults))
        hinted.append(result)
    return hinted


def _covered(result: Result, student: Realisation) -> bool:
    if result.kind in ("output", "C", "D", "F"):
        return student.C is not None
    return True


def _realisation(
    chosen: Frame, states: Checked, outputs: Checked, grids: dict[str, Grid], model: dict[str, Grid]
) -> Realisation | None:
    """The student's A, [B E], C, [D F], from their state equations or their matrices."""
    n = len(chosen.states)
    A = G = C = H = None
    if len(states.values) == n:
        parts = linear_parts(chosen, [states.values[i] for i in range(n)])
        if parts is None:
            return None
        A = sympy.Matrix(parts["x"])
        G = sympy.Matrix.hstack(
            sympy.Matrix(n, len(parts["u"][0]) if parts["u"] else 0, lambda i, j: parts["u"][i][j]),
            sympy.Matrix(n, len(parts["d"][0]) if parts["d"] else 0, lambda i, j: parts["d"][i][j]),
        )
    elif "A" in grids:
        A = sympy.Matrix(grids["A"])
        if "B" in grids:
            G = sympy.Matrix(grids["B"])
            if "E" in grids and sympy.Matrix(model["E"]).cols:
                G = sympy.Matrix.hstack(G, sympy.Matrix(grids["E"]))
    else:
        return None
    outputs_count = len(chosen.ref.outputs)
    if outputs_count and len(outputs.values) == outputs_count:
        parts = linear_parts(chosen, [outputs.values[i] for i in range(outputs_count)])
        if parts is not None:
            C = sympy.Matrix(parts["x"])
            H = sympy.Matrix.hstack(
                *(sympy.Matrix(parts[k]) for k in ("u", "d") if parts[k] and parts[k][0])
            )
    elif "C" in grids:
        C = sympy.Matrix(grids["C"])
    if G is not None and G.rows != n:
        return None
    return Realisation(A, G, C, H if H is not None and H.cols else None)
