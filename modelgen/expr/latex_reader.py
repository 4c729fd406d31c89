"""A LaTeX front-end to the expression parser: LaTeX answers become syntax.py tokens and trees.

``m\\ddot{q} + b\\dot{q} + kq = u + d`` is read into the same tokens the plain syntax gives
(``m * q'' + b * q' + k * q = u + d``), each token keeping its offset in the LaTeX source so an
error's caret points at what the student wrote; the Pratt parser of ``syntax.py`` then builds
the tree and ``build.py`` the sympy objects. Juxtaposed letters (``kq``, ``mgl``) are split into
the declared names they spell. Nothing is ever evaluated.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from modelgen.errors import ExprError, did_you_mean
from modelgen.expr.syntax import GREEK, MAX_DEPTH, MAX_LENGTH, MAX_TOKENS, Node, Parser, Token

_RAW = re.compile(
    r"(?P<ws>\s+|\\[,;:! ]|~|\\q?quad(?![A-Za-z]))"
    r"|(?P<cmd>\\(?:[A-Za-z]+|\\|[{}|]))"
    r"|(?P<num>\d+\.\d+|\.\d+|\d+)"
    r"|(?P<letter>[A-Za-zα-ωΑ-Ω])"
    r"|(?P<sym>[-+*/=()\[\]{}^_',&|]|′|″)"
)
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
_DOTS = {"dot": 1, "ddot": 2, "dddot": 3, "ddddot": 4}
_TIMES = {"cdot", "times", "ast"}
_OPEN = {"left", "bigl", "Bigl", "biggl", "Biggl", "big", "Big", "bigg", "Bigg"}
_CLOSE = {"right", "bigr", "Bigr", "biggr", "Biggr"}
_FONT = {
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
_MATRICES = {"bmatrix", "pmatrix", "Bmatrix", "matrix", "smallmatrix"}
_CLOSERS = {"(": ")", "[": "]", "{": "}"}
# Commands that begin a factor (after a number, as in \sin 2\theta).
_FACTOR_COMMANDS = {
    *GREEK_COMMANDS,
    *FUNCTION_COMMANDS,
    *_DOTS,
    *_FONT,
    "frac",
    "dfrac",
    "tfrac",
    "sqrt",
}


def looks_like_latex(text: str) -> bool:
    """A backslash or a brace marks LaTeX; plain syntax never has either."""
    return any(ch in text for ch in "\\{}")


class _Raw:
    __slots__ = ("end", "kind", "start", "text")

    def __init__(self, kind: str, text: str, start: int, end: int) -> None:
        self.kind, self.text, self.start, self.end = kind, text, start, end


def _lex(source: str) -> list[_Raw]:
    raws: list[_Raw] = []
    pos = 0
    while pos < len(source):
        match = _RAW.match(source, pos)
        if match is None:
            ch = source[pos]
            raise ExprError(f"unexpected character {ch!r} in LaTeX", source, pos, pos + 1)
        kind = match.lastgroup or ""
        raws.append(_Raw(kind, match.group(), pos, match.end()))
        pos = match.end()
        if len(raws) > 4 * MAX_TOKENS:
            raise ExprError(
                f"expression has more than {MAX_TOKENS} tokens; split it or simplify it",
                source,
                match.start(),
                pos,
            )
    raws.append(_Raw("end", "", len(source), len(source)))
    return raws


Factor = list[Token]


class LatexReader:
    """Reads raw LaTeX tokens into plain-syntax tokens, making every product explicit."""

    def __init__(self, source: str, known: Iterable[str], raws: list[_Raw] | None = None) -> None:
        self.source = source
        self.known = set(known) | {"t", "pi"}
        self.raws = _lex(source) if raws is None else raws
        self.index = 0
        self.depth = 0
        self.count = 0

    # ----- raw token access ----------------------------------------------------------------
    def peek(self, skip_ws: bool = True) -> _Raw:
        index = self.index
        while skip_ws and self.raws[index].kind == "ws":
            index += 1
        return self.raws[index]

    def advance(self) -> _Raw:
        while self.raws[self.index].kind == "ws":
            self.index += 1
        raw = self.raws[self.index]
        self.index += 1
        return raw

    def error(self, message: str, raw: _Raw) -> ExprError:
        return ExprError(message, self.source, raw.start, max(raw.end, raw.start + 1))

    def token(self, kind: str, text: str, start: int, end: int) -> Token:
        self.count += 1
        if self.count > MAX_TOKENS:
            raise ExprError(
                f"expression has more than {MAX_TOKENS} tokens; split it or simplify it",
                self.source,
                start,
                max(end, start + 1),
            )
        return Token(kind, text, start, end)

    def op(self, text: str, raw: _Raw) -> Token:
        return self.token("op", text, raw.start, raw.end)

    # ----- sequences ----------------------------------------------------------------------
    def read(self) -> list[Token]:
        tokens = self.sequence(frozenset())
        end = self.peek()
        if end.kind != "end":
            raise self.error(f"unexpected '{end.text}'", end)
        tokens.append(Token("end", "", len(self.source), len(self.source)))
        return tokens

    def sequence(self, stops: frozenset[str]) -> list[Token]:
        """Tokens up to (not including) a stop; a product sign goes between adjacent factors."""
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.error(f"expression is nested more than {MAX_DEPTH} levels deep", self.peek())
        out: list[Token] = []
        previous_factor = False
        while True:
            raw = self.peek()
            if (
                raw.kind == "end"
                or raw.text in stops
                or (raw.kind == "cmd" and raw.text[1:] in stops)
            ):
                break
            operator = self.operator(raw)
            if operator is not None:
                self.advance()
                out.append(self.op(operator, raw))
                previous_factor = False
                if operator == "^":
                    out.extend(self.exponent(raw))
                    previous_factor = True
                continue
            factor = self.factor()
            if previous_factor and factor:
                out.append(Token("op", "*", factor[0].start, factor[0].start))
            out.extend(factor)
            previous_factor = bool(factor) or previous_factor
        self.depth -= 1
        return out

    def operator(self, raw: _Raw) -> str | None:
        if raw.kind == "sym" and raw.text in "+-*/=,^":
            return raw.text
        if raw.kind == "cmd":
            name = raw.text[1:]
            if name in _TIMES:
                return "*"
            if name == "div":
                return "/"
        return None

    def group(self, open_raw: _Raw, close: str) -> list[Token]:
        """The contents of a bracketed group as a parenthesised factor."""
        inner = self.sequence(frozenset({close, *_CLOSE}))
        end = self.peek()
        if end.text != close and not (end.kind == "cmd" and end.text[1:] in _CLOSE):
            raise self.error(f"expected '{close}' to close '{open_raw.text}'", end)
        self.close(close)
        if not inner:
            raise self.error("empty group", open_raw)
        return [
            self.token("op", "(", open_raw.start, open_raw.end),
            *inner,
            self.token("op", ")", end.start, end.end),
        ]

    def close(self, close: str) -> None:
        raw = self.advance()
        if raw.kind == "cmd" and raw.text[1:] in _CLOSE:
            delimiter = self.advance()
            if delimiter.text not in (close, ".", "\\" + close):
                raise self.error(f"expected '\\right{close}'", delimiter)

    def braced(self, what: str) -> list[Token]:
        """A {...} argument, or (LaTeX style) the single next token."""
        raw = self.peek()
        if raw.text == "{":
            self.advance()
            return self.group(raw, "}")
        if raw.kind == "end":
            raise self.error(f"{what} needs an argument", raw)
        return self.single(raw)

    def single(self, raw: _Raw) -> list[Token]:
        """One LaTeX token as an argument: x^2 takes the 2, \\sqrt x the x."""
        if raw.kind == "num":
            self.advance()
            if len(raw.text) > 1 and "." not in raw.text:
                raise self.error(
                    f"LaTeX reads only the first digit here; write {{{raw.text}}} in braces", raw
                )
            return [self.token("num", raw.text, raw.start, raw.end)]
        if raw.kind == "letter":
            self.advance()
            return [self.token("name", _letter(raw.text), raw.start, raw.end)]
        if raw.kind == "sym" and raw.text == "-":
            raise self.error("put a negative exponent in braces, as in x^{-1}", raw)
        factor = self.factor()
        if not factor:
            raise self.error("expected an argument", raw)
        return factor

    def exponent(self, caret: _Raw) -> list[Token]:
        raw = self.peek()
        if raw.kind == "end":
            raise self.error("expected an exponent after '^'", raw)
        if raw.kind == "cmd" and raw.text == "\\prime":
            raise self.error("write a prime as q', not q^\\prime", raw)
        tokens = self.braced("'^'")
        if len(tokens) == 1:
            return tokens
        return [
            self.token("op", "(", caret.start, caret.end),
            *tokens,
            self.token("op", ")", caret.end, caret.end),
        ]

    # ----- factors ------------------------------------------------------------------------
    def factor(self) -> Factor:
        raw = self.peek()
        if raw.kind == "num":
            self.advance()
            return [self.token("num", raw.text, raw.start, raw.end)]
        if raw.kind == "letter":
            return self.run()
        if raw.kind == "sym":
            if raw.text in ("(", "[", "{"):
                self.advance()
                return self.after_group(self.group(raw, _CLOSERS[raw.text]))
            if raw.text == "|":
                self.advance()
                inner = self.sequence(frozenset({"|"}))
                end = self.peek()
                if end.text != "|":
                    raise self.error("expected '|' to close the absolute value", end)
                self.advance()
                return self.call_tokens("abs", raw, inner, end)
            if raw.text in ("'", "′", "″"):
                raise self.error("a prime (') must follow a name, as in q'", raw)
            if raw.text == "_":
                raise self.error("a subscript must follow a name, as in x_1", raw)
            raise self.error(f"unexpected '{raw.text}'", raw)
        if raw.kind == "cmd":
            return self.command(raw)
        raise self.error(f"unexpected '{raw.text}'", raw)

    def after_group(self, tokens: Factor) -> Factor:
        if self.peek(skip_ws=False).text == "_":
            raise self.error("a subscript must follow a name, as in x_1", self.peek())
        return tokens

    def command(self, raw: _Raw) -> Factor:
        name = raw.text[1:]
        if name in ("right", *_CLOSE):
            raise self.error(f"\\{name} without a matching \\left", raw)
        if name in GREEK_COMMANDS:
            self.advance()
            return self.name_factor(GREEK_COMMANDS[name], raw, raw.end)
        if name in FUNCTION_COMMANDS:
            self.advance()
            return self.function(FUNCTION_COMMANDS[name], raw)
        if name in ("frac", "dfrac", "tfrac"):
            self.advance()
            return self.fraction(raw)
        if name == "sqrt":
            self.advance()
            return self.root(raw)
        if name in _DOTS:
            self.advance()
            return self.dotted(raw, _DOTS[name])
        if name in _OPEN:
            self.advance()
            delimiter = self.advance()
            if delimiter.text in ("(", "[", "\\{"):
                close = {"(": ")", "[": "]", "\\{": "\\}"}[delimiter.text]
                return self.after_group(self.group(delimiter, close))
            if delimiter.text in ("|", "\\|", "\\lvert"):
                inner = self.sequence(frozenset({"right", "rvert", "bigr", "Bigr"}))
                self.advance()
                end = self.advance()
                return self.call_tokens("abs", raw, inner, end)
            raise self.error(f"unsupported delimiter after \\{name}", delimiter)
        if name in ("lvert", "vert"):
            self.advance()
            inner = self.sequence(frozenset({"rvert", "vert"}))
            end = self.advance()
            if end.text not in ("\\rvert", "\\vert"):
                raise self.error("expected \\rvert to close the absolute value", end)
            return self.call_tokens("abs", raw, inner, end)
        if name in _FONT:
            self.advance()
            return self.font(raw)
        if name == "begin":
            self.advance()
            return self.matrix(raw)
        if name == "pi":
            self.advance()
            return [self.token("name", "pi", raw.start, raw.end)]
        if name == "{":
            self.advance()
            return self.group(raw, "\\}")
        known = sorted(
            {
                *GREEK_COMMANDS,
                *FUNCTION_COMMANDS,
                "frac",
                "sqrt",
                "dot",
                "ddot",
                "cdot",
                "left",
                "right",
                "operatorname",
                "mathrm",
                "begin",
            }
        )
        raise self.error(f"unknown LaTeX command '\\{name}'{did_you_mean(name, known)}", raw)

    def call_tokens(self, function: str, start: _Raw, inner: list[Token], end: _Raw) -> Factor:
        if not inner:
            raise self.error(f"{function}() needs an argument", start)
        name = self.token("name", function, start.start, start.end)
        return [
            name,
            self.token("op", "(", start.end, start.end),
            *inner,
            self.token("op", ")", end.start, end.end),
        ]

    def function(self, function: str, raw: _Raw) -> Factor:
        """\\sin\\theta, \\sin(\\theta), \\sin{\\theta}, \\sin^2\\theta, \\sin 2\\theta."""
        power: list[Token] = []
        if self.peek().text == "^":
            caret = self.advance()
            power = [self.op("^", caret), *self.exponent(caret)]
        start = self.peek()
        if start.kind == "end" or self.operator(start) is not None:
            raise self.error(f"\\{raw.text[1:]} needs an argument", raw)
        if start.text in ("(", "{") or (start.kind == "cmd" and start.text[1:] in _OPEN):
            argument = self.factor()[1:-1]  # the group without its parentheses
        else:
            argument = self.factor()
            following = self.peek()
            # \sin 2\theta is sin(2 theta); \sin 2 alone (or before + or a closer) is sin(2).
            if start.kind == "num" and (
                following.kind == "letter"
                or following.text == "("
                or (following.kind == "cmd" and following.text[1:] in _FACTOR_COMMANDS)
            ):
                argument += [Token("op", "*", start.end, start.end), *self.factor()]
            if self.peek().text == "^" and not power:
                caret = self.advance()
                argument += [self.op("^", caret), *self.exponent(caret)]
        call = self.call_tokens(function, raw, argument, self.raws[self.index - 1])
        if power:
            return [
                Token("op", "(", raw.start, raw.start),
                *call,
                Token("op", ")", raw.end, raw.end),
                *power,
            ]
        return call

    def fraction(self, raw: _Raw) -> Factor:
        mark = self.index
        derivative = self.derivative(raw)
        if derivative is not None:
            return derivative
        self.index = mark
        top = self.braced("\\frac")
        bottom = self.braced("\\frac")
        return [
            self.token("op", "(", raw.start, raw.end),
            *top,
            self.op("/", raw),
            *bottom,
            self.token("op", ")", raw.end, raw.end),
        ]

    def derivative(self, raw: _Raw) -> Factor | None:
        """\\frac{dq}{dt}, \\frac{d^2 q}{dt^2}, \\frac{\\mathrm{d} q}{\\mathrm{d} t}: q', q''."""
        top = self._braced_raws()
        bottom = self._braced_raws()
        if top is None or bottom is None:
            return None
        top_order, rest = _d_prefix(top)
        if not top_order or not rest or _dt_order(bottom) != top_order:
            return None
        reader = LatexReader(
            self.source, self.known, [*rest, _Raw("end", "", rest[-1].end, rest[-1].end)]
        )
        factor = reader.factor()
        if (
            reader.peek().kind != "end"
            or len(factor) < 1
            or factor[0].kind != "name"
            or any(t.kind not in ("name", "prime") for t in factor)
        ):
            return None
        self.count += len(factor) + top_order
        end = self.raws[self.index - 1].end
        return factor + [Token("prime", "'", end, end) for _ in range(top_order)]

    def _braced_raws(self) -> list[_Raw] | None:
        raw = self.peek()
        if raw.text != "{":
            return None
        self.advance()
        inside: list[_Raw] = []
        level = 0
        while True:
            raw = self.raws[self.index]
            self.index += 1
            if raw.kind == "end":
                self.index -= 1  # stay on the end token: the next peek must not run past it
                return None
            if raw.text == "{":
                level += 1
            elif raw.text == "}":
                if level == 0:
                    return inside
                level -= 1
            if raw.kind != "ws":
                inside.append(raw)

    def root(self, raw: _Raw) -> Factor:
        degree: list[Token] = []
        if self.peek().text == "[":
            open_raw = self.advance()
            degree = self.group(open_raw, "]")
        argument = self.braced("\\sqrt")
        if not degree:
            return self.call_tokens("sqrt", raw, argument, self.raws[self.index - 1])
        return [
            self.token("op", "(", raw.start, raw.end),
            *argument,
            self.op("^", raw),
            self.token("op", "(", raw.end, raw.end),
            self.token("num", "1", raw.end, raw.end),
            self.op("/", raw),
            *degree,
            self.token("op", ")", raw.end, raw.end),
            self.token("op", ")", raw.end, raw.end),
        ]

    def dotted(self, raw: _Raw, dots: int) -> Factor:
        """\\dot{q}, \\ddot q, \\dot{x}_{2}, \\dot{x_2}, \\dot{\\theta}."""
        inner = self.braced(f"\\{raw.text[1:]}")
        names = [t for t in inner if t.kind == "name"]
        others = [t for t in inner if t.kind != "name" and t.text not in ("(", ")")]
        if len(names) != 1 or others:
            raise self.error(f"\\{raw.text[1:]} takes one name, as in \\{raw.text[1:]}{{q}}", raw)
        name = names[0]
        subscript = self.subscript()
        text = name.text
        if subscript is not None:
            text = self.resolve_subscripted(text, subscript)
        primes = [Token("prime", "'", raw.start, raw.end) for _ in range(dots)]
        self.count += dots
        return [
            Token("name", text, raw.start, self.raws[self.index - 1].end),
            *primes,
            *self.primes(),
            *self.drop_time(),
        ]

    def font(self, raw: _Raw) -> Factor:
        """\\mathrm{sgn}(x), \\operatorname{sign}, \\text{...}: a name written whole."""
        inside = self._braced_raws()
        if (
            inside is None
            or not inside
            or any(r.kind not in ("letter", "num") and r.text != "_" for r in inside)
        ):
            raise self.error(f"\\{raw.text[1:]}{{...}} must hold a name", raw)
        text = "".join(r.text for r in inside)
        if text in TEXT_FUNCTIONS:
            return self.function(text, raw)
        return self.name_factor(text, raw, inside[-1].end)

    def matrix(self, raw: _Raw) -> Factor:
        environment = self._braced_raws()
        kind = "".join(r.text for r in environment or [])
        if kind not in _MATRICES:
            raise self.error(f"unsupported environment '{kind}'; use bmatrix or pmatrix", raw)
        rows: list[list[list[Token]]] = [[]]
        while True:
            cell = self.sequence(frozenset({"&", "\\\\", "end"}))
            stop = self.advance()
            rows[-1].append(cell)
            if stop.text == "&":
                continue
            if stop.text == "\\\\":
                rows.append([])
                continue
            if stop.text == "\\end":
                self._braced_raws()
                break
            raise self.error("expected \\end{" + kind + "}", stop)
        if rows[-1] == [[]]:
            rows.pop()  # a trailing \\ before \end
        tokens = [self.token("op", "[", raw.start, raw.end)]
        for index, row in enumerate(rows):
            if index:
                tokens.append(Token("op", ",", raw.start, raw.start))
            tokens.append(Token("op", "[", raw.start, raw.start))
            for position, cell in enumerate(row):
                if not cell:
                    raise self.error("empty matrix entry", raw)
                if position:
                    tokens.append(Token("op", ",", cell[0].start, cell[0].start))
                tokens.extend(cell)
            tokens.append(Token("op", "]", raw.end, raw.end))
        tokens.append(
            self.token("op", "]", self.raws[self.index - 1].start, self.raws[self.index - 1].end)
        )
        return tokens

    # ----- names --------------------------------------------------------------------------
    def run(self) -> Factor:
        """Adjacent letters and digits (kq, mgl, k1, x_1): the declared names they spell."""
        raws = [self.advance()]
        while True:
            nxt = self.raws[self.index]
            if nxt.kind in ("letter", "num") and "." not in nxt.text:
                raws.append(nxt)
                self.index += 1
                continue
            break
        text = "".join(_letter(r.text) if r.kind == "letter" else r.text for r in raws)
        subscript = self.subscript()
        if text in TEXT_FUNCTIONS and subscript is None and text not in self.known:
            return self.function(text, raws[0])
        if text == "e" and subscript is None and "e" not in self.known and self.peek().text == "^":
            caret = self.advance()
            power = self.exponent(caret)
            return self.call_tokens("exp", raws[0], power, self.raws[self.index - 1])
        offsets = _offsets(raws)
        pieces = self.split(text, subscript)
        factor: list[Token] = []
        for index, (piece, begin, finish) in enumerate(_place(pieces, offsets, raws)):
            if index:
                factor.append(Token("op", "*", begin, begin))
            kind = "num" if piece[0].isdigit() else "name"
            factor.append(self.token(kind, piece, begin, finish))
        end = self.raws[self.index - 1].end
        if subscript is not None:
            factor[-1] = Token("name", factor[-1].text, factor[-1].start, end)
        return factor + self.primes() + self.drop_time()

    def name_factor(self, text: str, raw: _Raw, end: int) -> Factor:
        subscript = self.subscript()
        if subscript is not None:
            text = self.resolve_subscripted(text, subscript)
            end = self.raws[self.index - 1].end
        return [self.token("name", text, raw.start, end), *self.primes(), *self.drop_time()]

    def subscript(self) -> str | None:
        if self.raws[self.index].text != "_":
            return None
        underscore = self.raws[self.index]
        self.index += 1
        raw = self.peek()
        if raw.text == "{":
            inside = self._braced_raws() or []
        else:
            self.advance()
            inside = [raw]
        parts = []
        for item in inside:
            if item.kind in ("letter", "num"):
                parts.append(_letter(item.text))
            elif item.kind == "cmd" and item.text[1:] in GREEK_COMMANDS:
                parts.append(GREEK_COMMANDS[item.text[1:]])
            elif (item.kind == "cmd" and item.text[1:] in _FONT) or item.text in "{}":
                continue  # v_{\mathrm{in}} is v_in
            else:
                raise self.error(
                    "a subscript holds letters and digits, as in x_{1} or b_\\theta", item
                )
        if not parts:
            raise self.error("empty subscript", underscore)
        return "".join(parts)

    def resolve_subscripted(self, base: str, subscript: str) -> str:
        for candidate in (f"{base}_{subscript}", f"{base}{subscript}"):
            if candidate in self.known:
                return candidate
        return f"{base}_{subscript}"

    def split(self, text: str, subscript: str | None) -> list[str]:
        """'kq' -> [k, q]; 'mgl' -> [m, g, l]; 'mk' + '_1' -> [m, k_1]; unknown runs stay."""
        if subscript is None:
            return _split_known(text, self.known)
        for cut in range(len(text)):
            last = text[cut:]
            for candidate in (f"{last}_{subscript}", f"{last}{subscript}"):
                if candidate in self.known:
                    head = _split_known(text[:cut], self.known) if cut else []
                    return [*head, candidate]
        head = _split_known(text[:-1], self.known) if len(text) > 1 else []
        return [*head, f"{text[-1]}_{subscript}"]

    def primes(self) -> list[Token]:
        tokens = []
        while self.raws[self.index].text in ("'", "′", "″"):
            raw = self.raws[self.index]
            self.index += 1
            for _ in range(2 if raw.text == "″" else 1):
                tokens.append(self.token("prime", "'", raw.start, raw.end))
        return tokens

    def drop_time(self) -> list[Token]:
        """q(t), \\dot{q}(t), m(t): the (t) marks a signal of time; the name alone means that."""
        mark = self.index
        texts = []
        for _ in range(3):
            if self.peek().kind == "end":
                break
            texts.append(self.advance().text)
        if texts != ["(", "t", ")"]:
            self.index = mark
        return []


def _letter(text: str) -> str:
    return GREEK.get(text, text)


def _d_prefix(raws: list[_Raw]) -> tuple[int, list[_Raw]]:
    """'d', 'd^2', 'd^{2}', '\\mathrm{d}' at the front: (order, the rest); (0, raws) if none."""
    items = list(raws)
    if items[:4] and [r.text for r in items[:4]] == ["\\mathrm", "{", "d", "}"]:
        items = [items[2], *items[4:]]
    if not items or items[0].text != "d":
        return 0, raws
    rest = items[1:]
    order = 1
    if rest and rest[0].text == "^":
        if len(rest) > 1 and rest[1].kind == "num":
            order, rest = int(rest[1].text), rest[2:]
        elif (
            len(rest) > 3 and rest[1].text == "{" and rest[2].kind == "num" and rest[3].text == "}"
        ):
            order, rest = int(rest[2].text), rest[4:]
        else:
            return 0, raws
    if not 1 <= order <= 9:
        return 0, raws
    return order, rest


def _dt_order(raws: list[_Raw]) -> int:
    """'dt', 'dt^2', 'dt^{2}', '\\mathrm{d}t': the order of the denominator of d^n q/dt^n."""
    order, rest = _d_prefix(raws)
    if order != 1 or not rest or rest[0].text != "t":
        return 0
    power = [r.text for r in rest[1:]]
    if not power:
        return 1
    if len(power) == 2 and power[0] == "^" and power[1].isdigit():
        return int(power[1])
    if (
        len(power) == 4
        and power[0] == "^"
        and power[1] == "{"
        and power[2].isdigit()
        and power[3] == "}"
    ):
        return int(power[2])
    return 0


def _split_known(text: str, known: set[str]) -> list[str]:
    """The fewest declared names (and numbers) that spell ``text``; ``[text]`` if none do."""
    if text in known or len(text) > 40:
        return [text]
    best: list[list[str] | None] = [None] * (len(text) + 1)
    best[0] = []
    for end in range(1, len(text) + 1):
        for begin in range(end):
            head = best[begin]
            if head is None:
                continue
            piece = text[begin:end]
            if piece in known or piece.isdigit():
                candidate = [*head, piece]
                current = best[end]
                if current is None or len(candidate) < len(current):
                    best[end] = candidate
    result = best[len(text)]
    return result if result and len(result) > 1 else [text]


def _offsets(raws: list[_Raw]) -> list[tuple[int, int]]:
    """Source span of each character of a run (a Greek letter is one character, many names)."""
    spans = []
    for raw in raws:
        text = _letter(raw.text) if raw.kind == "letter" else raw.text
        if raw.kind == "letter":
            spans.extend([(raw.start, raw.end)] * len(text))
        else:
            spans.extend((raw.start + i, raw.start + i + 1) for i in range(len(text)))
    return spans


def _place(
    pieces: list[str], spans: list[tuple[int, int]], raws: list[_Raw]
) -> list[tuple[str, int, int]]:
    placed = []
    position = 0
    for piece in pieces:
        # A subscripted last piece (k_1) is longer than the letters it covers.
        width = min(len(piece), len(spans) - position) if spans else 0
        begin = spans[min(position, len(spans) - 1)][0]
        finish = spans[min(position + max(width, 1), len(spans)) - 1][1]
        placed.append((piece, begin, finish))
        position += len(piece)
    return placed


class _TokenParser(Parser):
    """The Pratt parser of syntax.py, run over tokens read from LaTeX."""

    def __init__(self, source: str, tokens: list[Token]) -> None:
        super().__init__("")
        self.source = source
        self.tokens = tokens

    def _implicit_product(self, token: Token) -> bool:
        return False  # the reader has made every product explicit


def parse_latex(source: str, known: Iterable[str], form: str = "expression") -> Node:
    """Parse a LaTeX answer into a syntax tree; ``known`` are the declared names."""
    if len(source) > MAX_LENGTH:
        raise ExprError(
            f"expression is {len(source)} characters long; the limit is {MAX_LENGTH}", source, 0, 1
        )
    stripped = source.strip()
    if stripped.startswith("$") or stripped.endswith("$"):
        offset = source.index("$") if "$" in source else 0
        raise ExprError("remove the $ signs around the LaTeX", source, offset, offset + 1)
    tokens = LatexReader(source, known).read()
    return _TokenParser(source, tokens).parse(form)
