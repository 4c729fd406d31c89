"""Coverage-guided fuzzing of the expression parsers (plain syntax and LaTeX) with atheris.

    python tests/fuzz/fuzz_parser.py -max_total_time=600 -timeout=5 tests/fuzz/corpus/parser

Any exception other than a ModelgenError, any input slower than FUZZ_SLOW_SECONDS, and any
successful parse whose text form does not parse back to the same expression is a crash.
"""

from __future__ import annotations

import sys

import atheris
import sympy
import yaml  # noqa: F401

# Coverage feedback from modelgen's own code only.
with atheris.instrument_imports(include=["modelgen"]):
    import common

    from modelgen.expr import latex, syntax
    from modelgen.expr.build import Builder, build_equation, build_expression
    from modelgen.expr.printer import to_text

NAMESPACE = common.namespace()
KNOWN = set(NAMESPACE.names())
FORMS = ("expression", "equation", "either")


def check_round_trip(value: object, source: str) -> None:

    if not isinstance(value, sympy.Expr) or value.has(sympy.I):
        return
    text = to_text(value)
    try:
        again = build_expression(text, NAMESPACE)
    except common.ModelgenError as error:
        raise AssertionError(
            f"printed form {text!r} of {source!r} does not parse: {error}"
        ) from error
    if again != value and sympy.simplify(again - value) != 0:
        raise AssertionError(f"{source!r} -> {text!r} -> {again!r}, not {value!r}")


def one_input(data: bytes) -> None:
    provider = atheris.FuzzedDataProvider(data)
    mode = provider.ConsumeIntInRange(0, 3)
    source = provider.ConsumeUnicodeNoSurrogates(len(data))

    def run() -> None:
        if mode == 0:
            check_round_trip(build_expression(source, NAMESPACE), source)
        elif mode == 1:
            build_equation(source, NAMESPACE)
        elif mode == 2:
            tree = latex.parse_latex(source, KNOWN, FORMS[len(source) % 3])
            if not isinstance(tree, (syntax.Equation, syntax.Matrix)):
                Builder(source, NAMESPACE).build(tree)
        else:
            syntax.parse(source, FORMS[len(source) % 3])

    common.check_fast(run, common.SLOW_SECONDS, repr(source[:200]))


def main() -> None:
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
