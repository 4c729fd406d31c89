"""Spec text as inert LaTeX: escape every special character, write everything else as ASCII TeX.

A spec's names, descriptions, assumptions and units end up in a document that pdflatex runs, so
nothing from a spec may reach TeX as a command (\\input, \\write18), a group, math, or a ^^
character code.
"""

from __future__ import annotations

import unicodedata

from modelgen.expr.syntax import GREEK

# Only OT1 glyphs and math: \textbackslash and friends would pull in TS1 fonts, which a
# minimal TeX installation (texlive-latex-base) has only as metafont sources.
_TEXT_ESCAPES = {
    "\\": r"\ensuremath{\backslash}",
    "{": r"\{",
    "}": r"\}",
    "$": r"\ensuremath{\$}",
    "&": r"\&",
    "#": r"\#",
    "%": r"\%",
    "_": r"\_",
    "~": r"\~{}",
    "^": r"\^{}",
    "<": r"\ensuremath{<}",
    ">": r"\ensuremath{>}",
    "|": r"\ensuremath{|}",
    # After \item or \\ a '[' would open an optional argument.
    "[": "{[}",
    "]": "{]}",
}
_UNICODE_TEXT = {
    "–": r"\textendash{}",
    "—": r"\textemdash{}",
    "‘": "`",
    "’": "'",
    "“": "``",
    "”": "''",
    "…": r"\ldots{}",
    "ß": r"\ss{}",
    "æ": r"\ae{}",
    "Æ": r"\AE{}",
    "ø": r"\o{}",
    "Ø": r"\O{}",
    "œ": r"\oe{}",
    "Œ": r"\OE{}",
    "ł": r"\l{}",
    "Ł": r"\L{}",
    "ı": r"\i{}",
    "\u00a0": "~",
    "°": r"\ensuremath{^{\circ}}",
    "±": r"\ensuremath{\pm}",
    "×": r"\ensuremath{\times}",
    "·": r"\ensuremath{\cdot}",
    "−": r"\ensuremath{-}",
    "≤": r"\ensuremath{\leq}",
    "≥": r"\ensuremath{\geq}",
    "≠": r"\ensuremath{\neq}",
    "≈": r"\ensuremath{\approx}",
    "→": r"\ensuremath{\rightarrow}",
    "²": r"\ensuremath{^{2}}",
    "³": r"\ensuremath{^{3}}",
    "µ": r"\ensuremath{\mu}",
    "§": r"\ensuremath{\S}",
    "¶": r"\ensuremath{\P}",
    "↔": r"\ensuremath{\leftrightarrow}",
    "←": r"\ensuremath{\leftarrow}",
    "⇒": r"\ensuremath{\Rightarrow}",
    "∞": r"\ensuremath{\infty}",
    "∂": r"\ensuremath{\partial}",
    "√": r"\ensuremath{\surd}",
    "∑": r"\ensuremath{\sum}",
    "⋅": r"\ensuremath{\cdot}",
    "∝": r"\ensuremath{\propto}",
    "′": r"\ensuremath{'}",
    "″": r"\ensuremath{''}",
}
_ACCENTS = {
    "\u0301": "'",
    "\u0300": "`",
    "\u0302": "^",
    "\u0308": '"',
    "\u0303": "~",
    "\u0327": "c",
    "\u030c": "v",
    "\u030a": "r",
    "\u0304": "=",
    "\u0307": ".",
    "\u0306": "u",
    "\u030b": "H",
}


# θ -> \ensuremath{\theta}; the parser's table spells λ "lambda_" (lambda is a Python word).
_UNICODE_TEXT.update(
    {letter: rf"\ensuremath{{\{name.rstrip('_')}}}" for letter, name in GREEK.items()}
)


def escape_text(text: str) -> str:
    """Spec text as inert LaTeX text: every special character escaped, every other character
    written as plain ASCII TeX, so no spec can run a command (\\input, \\write18, ^^5c)."""
    out: list[str] = []
    for ch in text:
        if ch in _TEXT_ESCAPES:
            out.append(_TEXT_ESCAPES[ch])
        elif " " <= ch <= "~":
            out.append(ch)
        elif ch in _UNICODE_TEXT:
            out.append(_UNICODE_TEXT[ch])
        elif unicodedata.category(ch)[0] in "CZ":  # newlines, tabs, controls, odd spaces
            out.append(" ")
        else:
            out.append(_accented(ch))
    return "".join(out)


def _accented(ch: str) -> str:
    """é -> \\'{e}; a character pdflatex cannot set from plain TeX becomes '?'."""
    decomposed = unicodedata.normalize("NFD", ch)
    base, marks = decomposed[0], decomposed[1:]
    if not ("a" <= base.lower() <= "z") or not marks or any(m not in _ACCENTS for m in marks):
        return "?"
    text = base
    for mark in marks:
        text = f"\\{_ACCENTS[mark]}{{{text}}}"
    return text
