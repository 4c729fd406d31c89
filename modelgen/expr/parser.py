"""The Pratt parser of the plain expression syntax, from ``tokens`` to a ``tree``.

The grammar (EBNF; ``tokens`` defines NUMBER, NAME and PRIME; spaces are skipped):

    input      = sum [ "=" sum ] ;              (the caller's form: expression, equation or either)
    sum        = term { ("+" | "-") term } ;
    term       = unary { ("*" | "/") unary | SPACE unary } ;
    unary      = ("-" | "+") unary | power ;
    power      = postfix [ ("^" | "**") unary ] ;  (right-associative: a^b^c = a^(b^c))
    postfix    = primary { PRIME } ;              (q'' is q's second derivative)
    primary    = NUMBER
               | NAME [ "(" items ")" ]           (a call: no space before '(')
               | "(" input ")"
               | matrix ;
    matrix     = "[" row [ "," | ";" ] { row [ "," | ";" ] } "]"   (rows of equal length)
               | "[" [ entries ] { ";" entries } "]" ;   (MATLAB: [0 1; -k/m -b/m])
    row        = "[" [ entries ] "]" ;
    entries    = sum { ( "," | SPACE ) sum } ;    (inside brackets whitespace separates
                                                  entries: [0 1] is two; a sign after a
                                                  space and before a factor starts one:
                                                  [a -b] is a and -b, [a - b] a difference)
    items      = sum { "," sum } ;

Notes the EBNF leaves out. SPACE is the implicit product of the textbook form ``m q''``: a
number, name or '(' after whitespace that follows a number, name, prime or ')' (``2k`` and
``kq`` with no space stay errors, being far more often typos). A unary sign binds tighter than
'*' and '/' but looser than '^' (-x^2 is -(x^2)), so ``-a*b`` is ``(-a)*b``. A prime may follow
a name or a one-argument call (``q(t)'``), also in parentheses; ``q'(t)`` (the argument right
after the primes) is read as ``q(t)'``. A call needs at least one
argument. One '=' at most: a second one is an error, and ``build`` rejects an equation where
an expression belongs (inside parentheses). The limits of ``tokens`` (length, tokens, nesting
depth, digits) apply throughout.
"""

from __future__ import annotations

from modelgen.errors import ExprError
from modelgen.expr.tokens import MAX_DEPTH, MAX_DIGITS, Token, tokenize
from modelgen.expr.tree import Binary, Call, Equation, Matrix, Name, Node, Num, Unary

# Binding powers of the infix operators: (left, right). '^' is right-associative.
_INFIX = {
    "=": (1, 2),
    "+": (10, 11),
    "-": (10, 11),
    "*": (20, 21),
    "/": (20, 21),
    "^": (41, 40),
    "**": (41, 40),
}
_UNARY_POWER = 30  # -x^2 is -(x^2); -a*b is (-a)*b which is the same product


class Parser:
    # Whitespace separates the entries of a matrix written in plain text (the LaTeX reader's
    # tokens separate them by & and \\ instead).
    SPACED_ENTRIES = True

    def __init__(self, source: str) -> None:
        self.source = source
        self.tokens = tokenize(source)
        self.index = 0
        self.depth = 0
        self.entry = False  # parsing a matrix entry at its own level (not inside parentheses)
        self.split_sign = False  # the last entry ended at a sign that starts the next one

    def error(self, message: str, token: Token) -> ExprError:
        return ExprError(message, self.source, token.start, token.end)

    def peek(self) -> Token:
        return self.tokens[self.index]

    def advance(self) -> Token:
        token = self.tokens[self.index]
        self.index += 1
        return token

    def expect(self, text: str, what: str) -> Token:
        token = self.peek()
        if token.text != text:
            found = "end of input" if token.kind == "end" else f"'{token.text}'"
            raise self.error(f"expected {what}, found {found}", token)
        return self.advance()

    def parse(self, form: str) -> Node:
        if self.peek().kind == "end":
            raise self.error("empty expression", self.peek())
        node = self.expression(0)
        token = self.peek()
        if token.kind != "end":
            raise self.error(self._junk_message(node, token), token)
        if isinstance(node, Equation) and form == "expression":
            at = self.source.index("=", node.left.end)
            raise ExprError(
                "an equation ('=') is not allowed here; write an expression",
                self.source,
                at,
                at + 1,
            )
        if not isinstance(node, Equation) and form == "equation":
            raise ExprError("expected an equation 'left = right'", self.source, 0, len(self.source))
        return node

    def _junk_message(self, node: Node, token: Token) -> str:
        if token.text == ";":
            return "unexpected ';': it separates the rows of a matrix, as in [a b; c d]"
        previous = self.tokens[self.index - 1]
        if token.kind in ("num", "name") or token.text in ("(", "["):
            left = self.source[previous.start : previous.end]
            right = token.text
            return f"missing '*' between {left} and {right}?"
        if token.text == ")":
            return "unmatched ')'"
        return f"unexpected '{token.text}'"

    def expression(self, min_power: int) -> Node:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.error(f"expression is nested more than {MAX_DEPTH} levels deep", self.peek())
        left = self.prefix()
        while True:
            token = self.peek()
            op = token.text if token.kind == "op" else ""
            if op not in _INFIX:
                if self._implicit_product(token):
                    power = _INFIX["*"]
                    if power[0] < min_power:
                        break
                    right = self.expression(power[1])
                    left = Binary(left.start, right.end, "*", left, right)
                    continue
                break
            left_power, right_power = _INFIX[op]
            if left_power < min_power:
                break
            if op in ("-", "+") and self._starts_entry(token):
                self.split_sign = True
                break
            self.advance()
            if op == "=":
                if isinstance(left, Equation):
                    raise self.error("only one '=' is allowed in an equation", token)
                right = self.expression(right_power)
                left = Equation(left.start, right.end, left, right)
                continue
            if self.peek().kind == "end":
                raise self.error(f"expected an expression after '{op}'", self.peek())
            right = self.expression(right_power)
            left = Binary(left.start, right.end, "^" if op == "**" else op, left, right)
        self.depth -= 1
        return left

    def _implicit_product(self, token: Token) -> bool:
        """Whitespace between two factors multiplies them, as in the textbook form `m q''`.

        A factor written right against another (`2k`, `kq`) stays an error, because it is far
        more often a typo than a product.
        """
        if token.kind not in ("num", "name") and token.text != "(":
            return False
        if self.entry and self.SPACED_ENTRIES:
            return False  # [0 1]: two entries, not a product
        previous = self.tokens[self.index - 1]
        if previous.end == token.start:
            return False
        return previous.kind in ("num", "name", "prime") or previous.text == ")"

    def _starts_entry(self, sign: Token) -> bool:
        """[a -b]: a sign after a space and right before a factor starts a new entry."""
        if not (self.entry and self.SPACED_ENTRIES):
            return False
        previous, following = self.tokens[self.index - 1], self.tokens[self.index + 1]
        return previous.end < sign.start and sign.end == following.start

    def prefix(self) -> Node:
        token = self.advance()
        if token.kind == "num":
            digits = len(token.text.replace(".", ""))
            if digits > MAX_DIGITS:
                raise self.error(f"number has more than {MAX_DIGITS} digits", token)
            return self.postfix(Num(token.start, token.end, token.text))
        if token.kind == "name":
            if self.peek().text == "(" and self.peek().start == token.end:
                return self.postfix(self.call(token))
            return self.postfix(Name(token.start, token.end, token.text))
        if token.text in ("-", "+"):
            operand = self.expression(_UNARY_POWER)
            return Unary(token.start, operand.end, token.text, operand)
        if token.text == "(":
            if self.peek().text == ")":
                raise self.error("empty parentheses", self.peek())
            entry, self.entry = self.entry, False
            inner = self.expression(0)
            self.entry = entry
            close = self.expect(")", "')'")
            del close
            return self.postfix(inner)
        if token.text == "[":
            return self.matrix(token)
        if token.kind == "end":
            raise self.error("unexpected end of expression", token)
        if token.kind == "prime":
            raise self.error("a prime (') must follow a name, as in q'", token)
        raise self.error(f"unexpected '{token.text}'", token)

    def postfix(self, node: Node) -> Node:
        primes = 0
        end = node.end
        while self.peek().kind == "prime":
            token = self.advance()
            primes += len(token.text)
            end = token.end
        if not primes:
            return node
        if isinstance(node, Name) and self.peek().text == "(" and self.peek().start == end:
            # q'(t), q''(t): the textbook's derivative with its argument, read as q(t)'.
            marks = "'" * (node.primes + primes)
            called = self.call(Token("name", node.name + marks, node.start, end))
            return Call(node.start, called.end, called.function, called.args)
        if isinstance(node, Name):
            return Name(node.start, end, node.name, node.primes + primes)
        if isinstance(node, Call) and len(node.args) == 1:
            # q(t)' or m(t)' : the derivative of a signal written with its argument.
            return Call(node.start, end, node.function + "'" * primes, node.args)
        raise ExprError("a prime (') may only follow a name, as in q'", self.source, node.end, end)

    def call(self, name: Token) -> Call:
        self.advance()  # '('
        args: list[Node] = []
        if self.peek().text == ")":
            raise self.error(f"{name.text}() needs an argument", self.peek())
        entry, self.entry = self.entry, False
        while True:
            args.append(self.expression(2))
            if self.peek().text == ",":
                self.advance()
                continue
            close = self.expect(")", f"',' or ')' to close {name.text}(")
            self.entry = entry
            return Call(name.start, close.end, name.text, tuple(args))

    def matrix(self, open_token: Token) -> Matrix:
        rows: list[tuple[Node, ...]] = []
        readings: list[str] = []
        if self.peek().text == "[":
            while self.peek().text == "[":
                start = self.advance()
                row, closer = self._row(start, readings)
                if closer == ";":
                    raise self.error(
                        "';' separates rows of [a b; c d], not entries of [a, b]", start
                    )
                rows.append(row)
                if self.peek().text in (",", ";"):
                    self.advance()
            close = self.expect("]", "']' to close the matrix")
        else:
            while True:
                # [a, b] is a row vector; [a b; c d] has its rows split by ';'.
                row, closer = self._row(open_token, readings)
                rows.append(row)
                if closer == "]":
                    break
            close = self.tokens[self.index - 1]
        widths = {len(row) for row in rows}
        if len(widths) > 1:
            raise ExprError(
                "matrix rows have different lengths", self.source, open_token.start, close.end
            )
        # With several rows of equal length, only one reading keeps them equal: [0 1; -a -b]
        # is unambiguous. A single row [a -b] reads two ways, and says which it took.
        said = tuple(readings) if len(rows) == 1 else ()
        return Matrix(open_token.start, close.end, tuple(rows), said)

    def _row(self, start: Token, readings: list[str]) -> tuple[tuple[Node, ...], str]:
        """The entries up to ']' or ';', and which of the two ended them."""
        items: list[Node] = []
        if self.peek().text in ("]", ";"):
            return (), self.advance().text
        entry, self.entry = self.entry, True
        pending: Node | None = None  # the entry a sign split from the one being read
        try:
            while True:
                self.split_sign = False
                items.append(self.expression(2))
                if pending is not None:
                    readings.append(self._reading(pending, items[-1]))
                    pending = None
                token = self.peek()
                if self.split_sign:
                    pending = items[-1]
                    continue
                if token.text == ",":
                    self.advance()
                    continue
                if token.text in ("]", ";"):
                    return tuple(items), self.advance().text
                previous = self.tokens[self.index - 1]
                spaced = self.SPACED_ENTRIES and previous.end < token.start
                if spaced and (token.kind in ("num", "name") or token.text in ("(", "[")):
                    continue  # [0 1]: the space ends an entry
                self.expect("]", "',' or ']'")
        finally:
            self.entry = entry

    def _reading(self, before: Node, after: Node) -> str:
        """How '[a -b]' was read, and how to write the other reading."""
        left = self.source[before.start : before.end]
        right = self.source[after.start : after.end]
        sign, rest = right[0], right[1:]
        word = "difference" if sign == "-" else "sum"
        return (
            f"'{left} {right}' is read as two entries, {left} and {right}; write "
            f"{left} {sign} {rest} for a {word}"
        )


def parse(source: str, form: str = "expression") -> Node:
    """Parse plain-text syntax into a tree; ``form`` is "expression", "equation" or "either"."""
    return Parser(source).parse(form)
