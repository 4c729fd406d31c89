"""Names in LaTeX: runs of letters split into the declared names they spell, subscripts,
primes and a trailing (t)."""

from __future__ import annotations

from modelgen.expr.latex.commands import FONT, GREEK_COMMANDS, TEXT_FUNCTIONS
from modelgen.expr.latex.cursor import Cursor, Factor
from modelgen.expr.latex.tokens import Raw, letter, offsets, place, split_known
from modelgen.expr.tokens import Token


class Names(Cursor):
    """Reads names: kq is k*q when k and q are declared, x_1 is x_1 or x1, whichever is."""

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
        text = "".join(letter(r.text) if r.kind == "letter" else r.text for r in raws)
        subscript = self.subscript()
        if text in TEXT_FUNCTIONS and subscript is None and text not in self.known:
            return self.function(text, raws[0])
        if text == "e" and subscript is None and "e" not in self.known and self.peek().text == "^":
            caret = self.advance()
            power = self.exponent(caret)
            return self.call_tokens("exp", raws[0], power, self.raws[self.index - 1])
        spans = offsets(raws)
        pieces = self.split(text, subscript)
        factor: list[Token] = []
        for index, (piece, begin, finish) in enumerate(place(pieces, spans, raws)):
            if index:
                factor.append(Token("op", "*", begin, begin))
            kind = "num" if piece[0].isdigit() else "name"
            factor.append(self.token(kind, piece, begin, finish))
        end = self.raws[self.index - 1].end
        if subscript is not None:
            factor[-1] = Token("name", factor[-1].text, factor[-1].start, end)
        primes = self.primes()
        return factor + primes + self.drop_time(keep=not primes)

    def name_factor(self, text: str, raw: Raw, end: int) -> Factor:
        subscript = self.subscript()
        if subscript is not None:
            text = self.resolve_subscripted(text, subscript)
            end = self.raws[self.index - 1].end
        primes = self.primes()
        return [self.token("name", text, raw.start, end), *primes, *self.drop_time(not primes)]

    def subscript(self) -> str | None:
        if self.raws[self.index].text != "_":
            return None
        underscore = self.raws[self.index]
        self.index += 1
        raw = self.peek()
        if raw.text == "{":
            inside = self.braced_raws() or []
        else:
            self.advance()
            inside = [raw]
        parts = []
        for item in inside:
            if item.kind in ("letter", "num"):
                parts.append(letter(item.text))
            elif item.kind == "cmd" and item.text[1:] in GREEK_COMMANDS:
                parts.append(GREEK_COMMANDS[item.text[1:]])
            elif (item.kind == "cmd" and item.text[1:] in FONT) or item.text in "{}":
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
            return split_known(text, self.known)
        for cut in range(len(text)):
            last = text[cut:]
            for candidate in (f"{last}_{subscript}", f"{last}{subscript}"):
                if candidate in self.known:
                    head = split_known(text[:cut], self.known) if cut else []
                    return [*head, candidate]
        head = split_known(text[:-1], self.known) if len(text) > 1 else []
        return [*head, f"{text[-1]}_{subscript}"]

    def primes(self) -> list[Token]:
        tokens = []
        while self.raws[self.index].text in ("'", "′", "″"):
            raw = self.raws[self.index]
            self.index += 1
            for _ in range(2 if raw.text == "″" else 1):
                tokens.append(self.token("prime", "'", raw.start, raw.end))
        return tokens

    def drop_time(self, keep: bool = False) -> list[Token]:
        """q(t), \\dot{q}(t), m(t): the (t) marks a signal of time; the name alone means that.
        ``keep``: a bare name keeps its (t), as the plain syntax reads it (b(t) on a constant
        parameter is a fault the checker names, so it must not vanish here)."""
        mark = self.index
        raws = []
        for _ in range(3):
            if self.peek().kind == "end":
                break
            raws.append(self.advance())
        if [raw.text for raw in raws] != ["(", "t", ")"]:
            self.index = mark
            return []
        if not keep:
            return []
        return [
            self.token("op", "(", raws[0].start, raws[0].end),
            self.token("name", "t", raws[1].start, raws[1].end),
            self.token("op", ")", raws[2].start, raws[2].end),
        ]
