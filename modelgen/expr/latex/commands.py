"""The LaTeX vocabulary the reader knows: Greek letters, functions, accents, fonts, delimiters."""

from __future__ import annotations

from modelgen.expr.tokens import GREEK

GREEK_COMMANDS = {name.rstrip("_"): name for name in GREEK.values()}
GREEK_COMMANDS.update(
    {
        "varphi": "phi",
        "vartheta": "theta",
        "varepsilon": "epsilon",
        "varrho": "rho",
        "varsigma": "sigma",
        "varpi": "pi",
    }
)
FUNCTION_COMMANDS = {
    "sin": "sin",
    "cos": "cos",
    "tan": "tan",
    "arcsin": "asin",
    "arccos": "acos",
    "arctan": "atan",
    "sinh": "sinh",
    "cosh": "cosh",
    "tanh": "tanh",
    "exp": "exp",
    "log": "log",
    "ln": "ln",
    "sgn": "sgn",
    "sign": "sign",
    "min": "min",
    "max": "max",
}
TEXT_FUNCTIONS = {
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sinh",
    "cosh",
    "tanh",
    "exp",
    "log",
    "ln",
    "sqrt",
    "abs",
    "sign",
    "sgn",
    "heaviside",
    "min",
    "max",
}
DOTS = {"dot": 1, "ddot": 2, "dddot": 3, "ddddot": 4}
TIMES = {"cdot", "times", "ast"}
OPEN = {"left", "bigl", "Bigl", "biggl", "Biggl", "big", "Big", "bigg", "Bigg"}
CLOSE = {"right", "bigr", "Bigr", "biggr", "Biggr"}
FONT = {
    "mathrm",
    "mathit",
    "operatorname",
    "text",
    "textrm",
    "mathbf",
    "boldsymbol",
    "bm",
    "mathsf",
    "mathnormal",
}
MATRICES = {"bmatrix", "pmatrix", "Bmatrix", "matrix", "smallmatrix"}
CLOSERS = {"(": ")", "[": "]", "{": "}"}
# Commands that begin a factor (after a number, as in \sin 2\theta).
FACTOR_COMMANDS = {
    *GREEK_COMMANDS,
    *FUNCTION_COMMANDS,
    *DOTS,
    *FONT,
    "frac",
    "dfrac",
    "tfrac",
    "sqrt",
}
