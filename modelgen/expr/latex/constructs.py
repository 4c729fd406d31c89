"""LaTeX constructs: \\frac (and d/dt), \\sqrt, \\dot, fonts, functions and matrices."""

from __future__ import annotations

from modelgen.expr.latex.commands import FACTOR_COMMANDS, MATRICES, OPEN, TEXT_FUNCTIONS
from modelgen.expr.latex.cursor import Factor
from modelgen.expr.latex.names import Names
from modelgen.expr.latex.tokens import Raw, d_prefix, dt_order
from modelgen.expr.tokens import Token


class Constructs(Names):
    """Each construct becomes the plain-syntax tokens of the same expression."""

    def function(self, function: str, raw: Raw) -> Factor:
        """\\sin\\theta, \\sin(\\theta), \\sin{\\theta}, \\sin^2\\theta, \\sin 2\\theta."""
        power: list[Token] = []
        if self.peek().text == "^":
            caret = self.advance()
            power = [self.op("^", caret), *self.exponent(caret)]
        start = self.peek()
        if start.kind == "end" or self.operator(start) is not None:
            raise self.error(f"\\{raw.text[1:]} needs an argument", raw)
        if start.text in ("(", "{") or (start.kind == "cmd" and start.text[1:] in OPEN):
            argument = self.factor()[1:-1]  # the group without its parentheses
        else:
            argument = self.factor()
            following = self.peek()
            # \sin 2\theta is sin(2 theta); \sin 2 alone (or before + or a closer) is sin(2).
            if start.kind == "num" and (
                following.kind == "letter"
                or following.text == "("
                or (following.kind == "cmd" and following.text[1:] in FACTOR_COMMANDS)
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

    def fraction(self, raw: Raw) -> Factor:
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

    def derivative(self, raw: Raw) -> Factor | None:
        """\\frac{dq}{dt}, \\frac{d^2 q}{dt^2}, \\frac{\\mathrm{d} q}{\\mathrm{d} t}: q', q''."""
        top = self.braced_raws()
        bottom = self.braced_raws()
        if top is None or bottom is None:
            return None
        top_order, rest = d_prefix(top)
        if not top_order or not rest or dt_order(bottom) != top_order:
            return None
        reader = type(self)(
            self.source, self.known, [*rest, Raw("end", "", rest[-1].end, rest[-1].end)]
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

    def root(self, raw: Raw) -> Factor:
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

    def dotted(self, raw: Raw, dots: int) -> Factor:
        """\\dot{q}, \\ddot q, \\dot{x}_{2}, \\dot{x_2}, \\dot{\\theta}."""
        inner = self.braced(f"\\{raw.text[1:]}")
        if len(inner) == 4 and [t.text for t in inner[1:]] == ["(", "t", ")"]:
            inner = inner[:1]  # \ddot\theta(t): the unbraced name took its (t) along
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

    def font(self, raw: Raw) -> Factor:
        """\\mathrm{sgn}(x), \\operatorname{sign}, \\text{...}: a name written whole."""
        inside = self.braced_raws()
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

    def matrix(self, raw: Raw) -> Factor:
        environment = self.braced_raws()
        kind = "".join(r.text for r in environment or [])
        if kind not in MATRICES:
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
                self.braced_raws()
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
