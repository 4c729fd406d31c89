"""ASCII notation for a stream that cannot take Unicode (``PYTHONIOENCODING=ascii``, a C locale):
Greek letters by name, operators as the parser writes them (θ -> theta, ≠ -> !=, x₁ -> x_1,
q̇ -> q'), and anything else as a backslash escape. Standard library only."""

from __future__ import annotations

import unicodedata

GREEK_NAMES = {
    "α": "alpha",
    "β": "beta",
    "γ": "gamma",
    "δ": "delta",
    "ε": "epsilon",
    "ζ": "zeta",
    "η": "eta",
    "θ": "theta",
    "ι": "iota",
    "κ": "kappa",
    "λ": "lambda",
    "μ": "mu",
    "ν": "nu",
    "ξ": "xi",
    "π": "pi",
    "ρ": "rho",
    "σ": "sigma",
    "τ": "tau",
    "υ": "upsilon",
    "φ": "phi",
    "χ": "chi",
    "ψ": "psi",
    "ω": "omega",
    "Γ": "Gamma",
    "Δ": "Delta",
    "Θ": "Theta",
    "Λ": "Lambda",
    "Ξ": "Xi",
    "Π": "Pi",
    "Σ": "Sigma",
    "Φ": "Phi",
    "Ψ": "Psi",
    "Ω": "Omega",
}
_SYMBOLS = {
    "≠": "!=",
    "≈": "~=",
    "≤": "<=",
    "≥": ">=",
    "→": "->",
    "←": "<-",
    "↔": "<->",
    "⇒": "=>",
    "·": "*",
    "⋅": "*",
    "×": "x",
    "−": "-",
    "–": "-",
    "—": "--",
    "′": "'",
    "″": "''",
    "‘": "'",
    "’": "'",
    "“": '"',
    "”": '"',
    "…": "...",
    "√": "sqrt",
    "∞": "oo",
    "±": "+/-",
    "∫": "integral ",
    "∂": "d",
    "°": " deg",
    "✓": "ok",
    "✗": "x",
    "•": "-",
    "│": "|",
    "─": "-",
    "\u00a0": " ",
}
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+"))
_SUBSCRIPTS = dict(zip("₀₁₂₃₄₅₆₇₈₉₋₊", "0123456789-+"))
_DOTS = {"\u0307": "'", "\u0308": "''"}  # combining dot and diaeresis: a time derivative


def to_ascii(text: str) -> str:
    """``text`` with every non-ASCII character in ASCII notation (always encodable)."""
    out: list[str] = []
    index = 0
    while index < len(text):
        ch = text[index]
        if ch < "\x80":
            out.append(ch)
        elif ch in GREEK_NAMES:
            name = GREEK_NAMES[ch]
            # θ1 stays readable, θx needs a separator so that the name does not run on
            follows = text[index + 1 : index + 2]
            out.append(name + ("_" if follows.isascii() and follows.isalpha() else ""))
        elif ch in _SYMBOLS:
            out.append(_SYMBOLS[ch])
        elif ch in _SUPERSCRIPTS:
            run = ""
            while index < len(text) and text[index] in _SUPERSCRIPTS:
                run += _SUPERSCRIPTS[text[index]]
                index += 1
            out.append("^" + run if len(run) == 1 else f"^({run})")
            continue
        elif ch in _SUBSCRIPTS:
            out.append("_" + _SUBSCRIPTS[ch])
        elif ch in _DOTS:
            out.append(_DOTS[ch])
        else:
            decomposed = unicodedata.normalize("NFKD", ch)
            if decomposed != ch and all(c < "\x80" or c in _DOTS for c in decomposed):
                out.append("".join(_DOTS.get(c, c) for c in decomposed))
            else:
                out.append(ch.encode("ascii", "backslashreplace").decode("ascii"))
        index += 1
    return "".join(out)
