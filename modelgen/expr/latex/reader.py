"""The LaTeX reader: sequences, operators, groups and the dispatch on a factor's first token.

Raw tokens (``tokens``) become plain-syntax tokens with every product explicit, so the Pratt
parser of ``expr.parser`` builds the same tree it builds from plain text.
"""

from __future__ import annotations

from modelgen.errors import did_you_mean
from modelgen.expr.latex.commands import (
    CLOSE,
    CLOSERS,
    DOTS,
    FONT,
    FUNCTION_COMMANDS,
    GREEK_COMMANDS,
    OPEN,
    TIMES,
)
from modelgen.expr.latex.constructs import Constructs
from modelgen.expr.latex.cursor import Factor
from modelgen.expr.latex.tokens import Raw, letter
from modelgen.expr.tokens import MAX_DEPTH, Token


class LatexReader(Constructs):
    """Reads raw LaTeX tokens into plain-syntax tokens, making every product explicit."""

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
                    derivative = len(out) > 1 and out[-2].kind == "prime"
                    out.extend(self.exponent(raw))
                    if derivative:
                        self.drop_time()  # \dot\theta^2(t): the rate's (t), not a factor t
                    previous_factor = True
                continue
            factor = self.factor()
            if previous_factor and factor:
                out.append(Token("op", "*", factor[0].start, factor[0].start))
            out.extend(factor)
            previous_factor = bool(factor) or previous_factor
        self.depth -= 1
        return out

    def operator(self, raw: Raw) -> str | None:
        if raw.kind == "sym" and raw.text in "+-*/=,^":
            return raw.text
        if raw.kind == "cmd":
            name = raw.text[1:]
            if name in TIMES:
                return "*"
            if name == "div":
                return "/"
        return None

    def group(self, open_raw: Raw, close: str) -> list[Token]:
        """The contents of a bracketed group as a parenthesised factor."""
        inner = self.sequence(frozenset({close, *CLOSE}))
        end = self.peek()
        if end.text != close and not (end.kind == "cmd" and end.text[1:] in CLOSE):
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
        if raw.kind == "cmd" and raw.text[1:] in CLOSE:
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

    def single(self, raw: Raw) -> list[Token]:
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
            return [self.token("name", letter(raw.text), raw.start, raw.end)]
        if raw.kind == "sym" and raw.text == "-":
            raise self.error("put a negative exponent in braces, as in x^{-1}", raw)
        factor = self.factor()
        if not factor:
            raise self.error("expected an argument", raw)
        return factor

    def exponent(self, caret: Raw) -> list[Token]:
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
                return self.after_group(self.group(raw, CLOSERS[raw.text]))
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

    def command(self, raw: Raw) -> Factor:
        name = raw.text[1:]
        if name in ("right", *CLOSE):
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
        if name in DOTS:
            self.advance()
            return self.dotted(raw, DOTS[name])
        if name in (*OPEN, "lvert", "vert"):
            self.advance()
            return self.delimited(name, raw)
        if name in FONT:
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

    def delimited(self, name: str, raw: Raw) -> Factor:
        """\\left( ... \\right), \\bigl[ ... \\bigr], \\left| ... \\right|, \\lvert ... \\rvert."""
        if name in ("lvert", "vert"):
            inner = self.sequence(frozenset({"rvert", "vert"}))
            end = self.advance()
            if end.text not in ("\\rvert", "\\vert"):
                raise self.error("expected \\rvert to close the absolute value", end)
            return self.call_tokens("abs", raw, inner, end)
        delimiter = self.advance()
        if delimiter.text in ("(", "[", "\\{"):
            close = {"(": ")", "[": "]", "\\{": "\\}"}[delimiter.text]
            return self.after_group(self.group(delimiter, close))
        if delimiter.text in ("|", "\\|", "\\lvert"):
            inner = self.sequence(frozenset({"right", "rvert", "bigr", "Bigr"}))
            end = stop = self.advance()
            if stop.text in ("\\right", "\\bigr", "\\Bigr"):
                end = self.advance()
            if end.text not in ("|", "\\|", "\\rvert"):
                raise self.error(f"expected \\right| to close \\{name}|", end)
            return self.call_tokens("abs", raw, inner, end)
        raise self.error(f"unsupported delimiter after \\{name}", delimiter)
