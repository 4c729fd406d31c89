"""One feedback file per student: Markdown, or a LaTeX document that pdflatex compiles, quoting
each answer (in LaTeX notation in the LaTeX file) with what checking found and the points."""

from __future__ import annotations

from modelgen.check.gradebook.answer_latex import answer_latex, message_latex
from modelgen.check.gradebook.results import item_text, said
from modelgen.check.gradebook.tables import points
from modelgen.check.homework import ClassGrade
from modelgen.check.scoring import MANUAL, NOT_GRADED, REVIEW, ItemScore, StudentGrade
from modelgen.check.verdict import INVALID, VERDICT_WORDS, Result
from modelgen.expr.latex import looks_like_latex
from modelgen.render.latex_escape import escape_text

_STATUS = {
    "correct": "correct",
    "partial": "partly right",
    "wrong": "wrong",
    "missing": "missing",
    "unreadable": "could not be read",
    "review": "to be reviewed by your instructor",
    "manual": "graded by hand",
    "not graded": "not graded",
}


def _score_line(item: ItemScore) -> str:
    # A file that could not be graded earned nothing certain: "–", as its gradebook cell is blank.
    earned = "–" if item.earned is None or item.status == NOT_GRADED else points(item.earned)
    extra = "" if item.required else ", extra credit"
    return f"{earned} / {points(item.points)} points ({_STATUS[item.status]}{extra})"


def _head(student: StudentGrade, grades: ClassGrade) -> list[str]:
    extra = f" ({points(student.extra)} of them extra credit)" if student.extra else ""
    lines = [
        f"{points(student.earned)} of {points(student.possible)} points checked "
        f"automatically{extra}."
    ]
    manual = [i.column for i in student.items if i.status == MANUAL]
    review = [i.column for i in student.items if i.status == REVIEW]
    if manual:
        lines.append(f"Graded by hand later: {', '.join(manual)}.")
    if review:
        lines.append(f"To be reviewed by your instructor: {', '.join(review)}.")
    return lines


def _problems(grades: ClassGrade, student: StudentGrade) -> list[tuple[str, list[ItemScore]]]:
    return [
        (problem.title, [i for i in student.items if i.problem == problem.name])
        for problem in grades.assignment.problems
    ]


# ----- Markdown --------------------------------------------------------------------------------
def _code(text: str) -> str:
    fence = "``" if "`" in text else "`"
    return f"{fence}{text}{fence}" if text else ""


def _result_markdown(result: Result) -> list[str]:
    answer = f" {_code(result.answer)}" if result.answer else ""
    if result.verdict == INVALID:
        lines = [f"- **{result.label}**{answer}: could not be read: {result.message}"]
        if result.excerpt:
            lines += ["", "  ~~~", *(f"  {line}" for line in result.excerpt.splitlines()), "  ~~~"]
        return lines
    word = VERDICT_WORDS[result.verdict]
    if not result.faults:
        return [f"- **{result.label}**{answer}: {result.message}"]
    return [
        f"- **{result.label}**{answer}: {word}:",
        *(f"  - {fault.message}" for fault in result.faults),
    ]


def markdown(student: StudentGrade, grades: ClassGrade) -> str:
    lines = [f"# {grades.assignment.title}: {student.student}", "", *_head(student, grades), ""]
    if student.notes:
        lines += ["## Notes", "", *(f"- {note}" for note in student.notes), ""]
    for title, items in _problems(grades, student):
        lines += [f"## {title}", ""]
        for item in items:
            lines += [f"### {item.title}: {_score_line(item)}", ""]
            if item.status == MANUAL:
                lines += [
                    "Your answer:",
                    "",
                    *(f"> {line}" for line in item.answer.splitlines()),
                    "",
                ]
            for result in item.results:
                lines += _result_markdown(result)
            if item.results:
                lines.append("")
            if not item.results and item.status == "missing":
                lines += ["Not answered.", ""]
            if item.note and not said(item.note, student.notes):
                lines += [f"Note: {item.note}", ""]
    return "\n".join(lines).rstrip("\n") + "\n"


# ----- LaTeX -----------------------------------------------------------------------------------
_PREAMBLE = r"""\documentclass[11pt]{article}
\usepackage[T1]{fontenc}
\usepackage{amsmath}
\usepackage[margin=2.5cm]{geometry}
\setlength{\parindent}{0pt}
\setlength{\parskip}{4pt}
"""


_MATH = ("ode", "state", "output", "A", "B", "C", "D", "E", "F", "initial_conditions", "states")


def _math(text: str, latex: bool = False) -> str:
    """The answer in LaTeX notation; an answer that does not parse is quoted as text."""
    tex = answer_latex(text, latex)
    if tex is None:
        return r"\texttt{" + escape_text(text) + "}"
    return f"${tex}$"


def _result_latex(result: Result) -> list[str]:
    if not result.answer:
        quoted = ""
    elif result.kind in _MATH:
        quoted = _math(result.answer, looks_like_latex(result.answer))
    else:  # a classification or an order is words
        quoted = r"\emph{" + escape_text(result.answer) + "}"
    label = escape_text(result.label)
    if result.verdict == INVALID:
        quoted = r"\texttt{" + escape_text(result.answer) + "}" if result.answer else ""
        return [
            rf"\item \textbf{{{label}}} {quoted}: could not be read: {escape_text(result.message)}"
        ]
    if not result.faults:
        return [
            rf"\item \textbf{{{label}}} {quoted}: {message_latex(result.message, result.latex)}"
        ]
    word = escape_text(VERDICT_WORDS[result.verdict])
    return [
        rf"\item \textbf{{{label}}} {quoted}: {word}:",
        r"\begin{itemize}",
        *(rf"\item {message_latex(fault.message, result.latex)}" for fault in result.faults),
        r"\end{itemize}",
    ]


def latex(student: StudentGrade, grades: ClassGrade) -> str:
    title = escape_text(f"{grades.assignment.title}: {student.student}")
    lines = [
        _PREAMBLE.rstrip("\n"),
        r"\begin{document}",
        rf"\section*{{{title}}}",
        *(escape_text(line) + r"\par" for line in _head(student, grades)),
    ]
    if student.notes:
        lines += [
            r"\subsection*{Notes}",
            r"\begin{itemize}",
            *(rf"\item {escape_text(note)}" for note in student.notes),
            r"\end{itemize}",
        ]
    for problem_title, items in _problems(grades, student):
        lines.append(rf"\subsection*{{{escape_text(problem_title)}}}")
        for item in items:
            lines.append(
                rf"\paragraph{{{escape_text(item.title)}}} {escape_text(_score_line(item))}\par"
            )
            if item.status == MANUAL:
                lines += [
                    r"\begin{quote}",
                    *(escape_text(line) + r"\par" for line in item.answer.splitlines()),
                    r"\end{quote}",
                ]
            if item.results:
                lines.append(r"\begin{itemize}")
                for result in item.results:
                    lines += _result_latex(result)
                lines.append(r"\end{itemize}")
            if not item.results and item.status == "missing":
                lines.append(r"Not answered.\par")
            if item.note and not said(item.note, student.notes):
                lines.append(rf"Note: {escape_text(item.note)}\par")
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"


def plain(student: StudentGrade, grades: ClassGrade) -> str:
    """The same feedback as plain text (an autograder's console)."""
    lines = [f"{grades.assignment.title}: {student.student}", *_head(student, grades)]
    if student.notes:
        lines += ["", "Notes:", *(f"  - {note}" for note in student.notes)]
    for title, items in _problems(grades, student):
        lines += ["", title]
        for item in items:
            lines.append(f"  {item.title}: {_score_line(item)}")
            lines += [f"    {line}" for line in item_text(item, student.notes).splitlines()]
    return "\n".join(lines) + "\n"
