"""Hypothesis properties: the loader and the parsers refuse bad input only with modelgen's own
errors; what modelgen prints (text, display, LaTeX) parses back; derived models of random
chains and ladders keep their invariants (one equation per unknown, order = energy stores,
the state form reproduces the ODEs).

tests/test_parser.py already round-trips sympy expressions built from atoms; here the inputs
are source strings, equations and LaTeX, and the structure-level invariants.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from modelgen.analysis.model import Model, analyse
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.expr.build import Builder, build_equation, build_expression
from modelgen.expr.latex import parse_latex
from modelgen.expr.namespace import Namespace, parameter_entry, signal_entry
from modelgen.expr.printer import short_float, to_display, to_text
from modelgen.expr.syntax import Equation, Matrix, parse
from modelgen.laws import derive
from modelgen.render.latex_printer import ModelLatexPrinter
from modelgen.spec import yamltree
from modelgen.spec.load import load_spec_tree

MODELS = sorted((Path(__file__).resolve().parent.parent / "models").glob("*.yaml"))
FAST = settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
SLOW = settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def namespace() -> Namespace:
    space = Namespace()
    for name in ("m", "b", "k", "g", "l", "k1", "k3", "J", "R"):
        space.add(name, parameter_entry(name))
    space.add("c", parameter_entry("c", varying=True))
    for name in ("q", "theta", "x1", "x2"):
        space.add(name, signal_entry("coordinate", name, 9))
    space.add("v", signal_entry("coordinate", "v", 9, base="q", order=1))
    space.add("u", signal_entry("input", "u", 2))
    space.add("d", signal_entry("disturbance", "d", 2))
    return space


NAMESPACE = namespace()
KNOWN = set(NAMESPACE.names())


def refused_only_by_modelgen(run: object) -> None:
    """Run; any exception must be one of modelgen's own errors (which carry a message)."""
    try:
        run()  # type: ignore[operator]
    except ModelgenError as error:
        assert re.match(r"(fuzz\.yaml:\d+:\d+: )?error: \S", error.render()), error.render()


# ----- the loader: random, mutated and structured inputs -------------------------------------
def load_bytes(data: bytes) -> None:
    tree = yamltree.load_tree(yamltree.decode(data, "fuzz.yaml"), "fuzz.yaml")
    load_spec_tree(tree, "fuzz.yaml")


@FAST
@given(st.binary(max_size=400))
def test_loader_random_bytes(data: bytes) -> None:
    refused_only_by_modelgen(lambda: load_bytes(data))


YAML_TOKENS = [
    "name: x\n",
    "parameters:\n",
    "  m: {description: mass}\n",
    "coordinates:\n",
    "  q: {body: mass, inertia: m}\n",
    "elements:\n",
    "  - ",
    "{type: spring, ",
    "k: k, ",
    "between: [q, ground]}",
    "on: q",
    "value: ",
    "equations:\n",
    "outputs:\n",
    "  y: q\n",
    "&a ",
    "*a",
    "<<: ",
    "!!python/name:os.system ",
    "---\n",
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "- ",
    "\t",
    "'",
    '"',
    "\\",
    "\x00",
    "\ufeff",
    "é",
    "q''",
    "1e999",
    "__import__('os')",
    "   ",
    "\n",
    "#",
    "? ",
    "|\n",
    ">\n",
]
_SEEDS = [path.read_bytes() for path in MODELS]


@st.composite
def mutated_spec(draw: st.DrawFn) -> bytes:
    data = bytearray(draw(st.sampled_from(_SEEDS)))
    for _ in range(draw(st.integers(1, 6))):
        at = draw(st.integers(0, len(data)))
        action = draw(st.sampled_from(["insert", "delete", "replace", "duplicate", "truncate"]))
        if action == "insert":
            data[at:at] = draw(st.sampled_from(YAML_TOKENS)).encode()
        elif action == "delete":
            del data[at : at + draw(st.integers(1, 40))]
        elif action == "replace" and at < len(data):
            data[at] = draw(st.integers(0, 255))
        elif action == "duplicate":
            lines = bytes(data).splitlines(keepends=True)
            if lines:
                index = draw(st.integers(0, len(lines) - 1))
                lines.insert(index, lines[index])
                data = bytearray(b"".join(lines))
        elif action == "truncate":
            del data[at:]
    return bytes(data)


@FAST
@given(mutated_spec())
def test_loader_mutated_models(data: bytes) -> None:
    refused_only_by_modelgen(lambda: load_bytes(data))


_FIELDS = [
    "name",
    "description",
    "domain",
    "parameters",
    "inputs",
    "disturbances",
    "reference",
    "coordinates",
    "elements",
    "equations",
    "outputs",
    "states",
    "method",
    "mistakes",
    "boundary",
    "assumptions",
    "version",
    "type",
    "k",
    "b",
    "law",
    "between",
    "on",
    "value",
    "body",
    "inertia",
    "velocity",
    "positive",
    "time_varying",
    "unit",
    "answer",
    "feedback",
    "kind",
    "R",
    "L",
    "C",
    "direction",
    "g",
    "mass",
    "tracks",
]
_VALUES = [
    "m",
    "k",
    "q",
    "u",
    "ground",
    "spring",
    "damper",
    "force",
    "resistor",
    "capacitor",
    "voltage_source",
    "a",
    "b",
    "q'' + q",
    "k*delta",
    "x = 1",
    "1",
    "0",
    "-1",
    "true",
    "translational",
    "electrical",
    "loop",
    "t",
    "sin",
    "n1",
    "V1",
    "9.81",
    "1e400",
]
_scalars = st.one_of(
    st.sampled_from(_VALUES),
    st.integers(-3, 3),
    st.booleans(),
    st.none(),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
)
_trees = st.recursive(
    _scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(st.sampled_from(_FIELDS + _VALUES), inner, max_size=5),
    ),
    max_leaves=25,
)


@FAST
@given(st.dictionaries(st.sampled_from(_FIELDS), _trees, max_size=8))
def test_loader_structured_specs(tree: dict[str, object]) -> None:
    """JSON is YAML: random field structures reach the validator, not only the YAML layer."""
    text = json.dumps(tree, allow_nan=True).encode()
    refused_only_by_modelgen(lambda: load_bytes(text))


# ----- the expression parsers: random and mutated text -------------------------------------
EXPR_TOKENS = [
    "m",
    "k",
    "q",
    "q'",
    "q''",
    "u",
    "theta",
    "v",
    "c(t)",
    "t",
    "pi",
    "2",
    "0",
    "1.5",
    "1e3",
    "+",
    "-",
    "*",
    "/",
    "^",
    "**",
    "(",
    ")",
    "[",
    "]",
    ",",
    "=",
    " ",
    "sin(",
    "diff(q, t, 2)",
    "diff(",
    "sqrt(",
    "abs(",
    "atan2(",
    "min(",
    "'",
    "′",
    "θ",
    "\\frac{",
    "}{",
    "}",
    "\\dot{",
    "\\ddot{",
    "\\sin",
    "\\left(",
    "\\right)",
    "\\cdot",
    "_{",
    "_1",
    "&",
    "\\\\",
    "\\begin{bmatrix}",
    "\\end{bmatrix}",
    "$",
    "__import__",
    ".",
    "\x00",
    "а",
    "10^10^10",
    "9" * 70,
    "\\input{x}",
]
_token_soup = st.lists(st.sampled_from(EXPR_TOKENS), max_size=25).map("".join)


def parse_everything(source: str) -> None:
    for form in ("expression", "equation", "either"):
        refused_only_by_modelgen(lambda form=form: parse(source, form))
        refused_only_by_modelgen(lambda form=form: parse_latex(source, KNOWN, form))
    refused_only_by_modelgen(lambda: build_expression(source, NAMESPACE))
    refused_only_by_modelgen(lambda: build_equation(source, NAMESPACE))

    def latex_build() -> None:
        tree = parse_latex(source, KNOWN, "either")
        if not isinstance(tree, (Equation, Matrix)):
            Builder(source, NAMESPACE).build(tree)

    refused_only_by_modelgen(latex_build)


@FAST
@given(st.text(max_size=60))
def test_parser_random_text(source: str) -> None:
    parse_everything(source)


@FAST
@given(_token_soup)
def test_parser_token_soup(source: str) -> None:
    parse_everything(source)


# ----- round trips from source text ----------------------------------------------------------
_leaf = st.sampled_from(
    [
        "m",
        "b",
        "k",
        "g",
        "k1",
        "q",
        "q'",
        "q''",
        "theta",
        "u",
        "d",
        "v",
        "c",
        "c(t)",
        "t",
        "pi",
        "2",
        "3",
        "1/2",
        "0.25",
        "diff(q, t)",
    ]
)


def _grow(inner: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    pair = st.tuples(inner, inner)
    return st.one_of(
        pair.map(lambda p: f"{p[0]} + {p[1]}"),
        pair.map(lambda p: f"{p[0]} - {p[1]}"),
        pair.map(lambda p: f"({p[0]})*({p[1]})"),
        pair.map(lambda p: f"({p[0]})/({p[1]})"),
        st.tuples(inner, st.integers(-3, 4)).map(lambda p: f"({p[0]})^{p[1]}"),
        st.tuples(
            st.sampled_from(["sin", "cos", "exp", "sqrt", "abs", "sign", "tanh", "atan"]), inner
        ).map(lambda p: f"{p[0]}({p[1]})"),
        inner.map(lambda e: f"-({e})"),
        pair.map(lambda p: f"atan2({p[0]}, {p[1]})"),
        pair.map(lambda p: f"min({p[0]}, {p[1]})"),
    )


sources = st.recursive(_leaf, _grow, max_leaves=7)


def same(left: sympy.Expr, right: sympy.Expr) -> bool:
    if left == right or sympy.simplify(left - right) == 0:
        return True
    # A float prints as its shortest decimal at 15 significant digits (sin(0.25) as
    # 0.247403959254523): it reads back as that decimal, equal to the value it came from at
    # those digits, not in the last bit.
    left, right = _short(left), _short(right)
    return left == right or sympy.simplify(left - right) == 0


def _short(value: sympy.Expr) -> sympy.Expr:
    return value.xreplace({f: sympy.Float(short_float(float(f))) for f in value.atoms(sympy.Float)})


def built(source: str) -> sympy.Expr:
    try:
        value = build_expression(source, NAMESPACE)
    except ModelgenError:
        assume(False)  # division by zero, log(0) and the like: refused, rightly
        raise
    assume(not value.has(sympy.I, sympy.zoo, sympy.nan))
    return value


@FAST
@given(sources)
def test_source_round_trip_text_and_display(source: str) -> None:
    value = built(source)
    assert same(build_expression(to_text(value), NAMESPACE), value)
    assert same(build_expression(to_display(value), NAMESPACE), value)
    # Printing is a fixed point after one round: the same text again, byte for byte.
    assert to_text(build_expression(to_text(value), NAMESPACE)) == to_text(value) or same(
        build_expression(to_text(build_expression(to_text(value), NAMESPACE)), NAMESPACE), value
    )


@FAST
@given(sources, sources)
def test_equation_round_trip(left_source: str, right_source: str) -> None:
    left, right = built(left_source), built(right_source)
    text = f"{to_text(left)} = {to_text(right)}"
    again = build_equation(text, NAMESPACE)
    assert same(again[0], left) and same(again[1], right)


def latex_round_trip(value: sympy.Expr) -> None:
    text = ModelLatexPrinter().doprint(value)
    tree = parse_latex(text, KNOWN, "expression")
    assert same(Builder(text, NAMESPACE).build(tree), value), text


@FAST
@given(sources)
def test_latex_round_trip(source: str) -> None:
    """modelgen's LaTeX (what `modelgen latex` writes) reads back through the answer parser."""
    latex_round_trip(built(source))


_b, _k, _m, _q = (NAMESPACE.entries[name].value for name in ("b", "k", "m", "q"))


# Found by test_latex_round_trip: each once printed LaTeX that reads as another expression.
@pytest.mark.parametrize(
    "value",
    [
        sympy.atan(_b * _k),  # \operatorname{atan}b k read as atan(b)*k
        sympy.Rational(1, 2) / (_m + _b),  # \frac{1}{2 b + m}
        sympy.Mul(sympy.Rational(-1, 3), 1 / (-_m - _q)),  # -\frac{1}{3 -q - m}
        sympy.exp(_k / _k),  # e, a name to the reader
        # -(((0.25)/(3))^4): once -4.82253086419753 \cdot 10^{-5}, read back as a product
        # rounded twice, one unit in the last place off the float.
        build_expression("-(((0.25)/(3))^4)", NAMESPACE),
    ],
    ids=[
        "inverse_trig_of_a_product",
        "sum_beside_a_numeric_denominator",
        "negative_sum_denominator",
        "euler_number",
        "float_times_a_power_of_ten",
    ],
)
def test_latex_printer_regressions(value: sympy.Expr) -> None:
    latex_round_trip(value)


def test_a_float_prints_its_own_digits_in_latex() -> None:
    from modelgen.render.latex_printer import float_latex

    value = build_expression("-(((0.25)/(3))^4)", NAMESPACE)
    assert ModelLatexPrinter().doprint(value) == "-0.0000482253086419753"
    assert float(value) == -0.0000482253086419753
    # Beyond 10^16 an integer mantissa: read back exactly, not as a rounded product.
    assert [float_latex(x) for x in (6.626e-34, 1.5e17, 1.5e-5, 2.0, 0.1)] == [
        r"6626 \cdot 10^{-37}",
        r"15 \cdot 10^{16}",
        "0.000015",
        "2.0",
        "0.1",
    ]
    for number in (6.626e-34, 1.5e17, 1.5e-5, 4.822530864197531e-05, 1.2345678901234567e-40):
        latex_round_trip(sympy.Float(number))


# ----- derivation invariants: random chains and ladders --------------------------------------
def derive_text(text: str) -> Model:
    tree = yamltree.load_tree(text, "random.yaml")
    return analyse(derive(load_spec_tree(tree, "random.yaml")))


@st.composite
def chains(draw: st.DrawFn) -> tuple[str, int, list[str]]:
    """(spec, bodies, springs): n bodies in a line, each link (to the previous body or, for
    the first, to ground) a spring, a damper or both; forces on random bodies."""
    n = draw(st.integers(1, 4))
    links = draw(st.lists(st.sampled_from(["spring", "damper", "both"]), min_size=n, max_size=n))
    forced = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    # x and z are also the default state letters: a clash must change nothing.
    c = draw(st.sampled_from(["p", "x", "z"]))
    lines = ["name: chain", "domain: translational", "parameters:"]
    lines += [f"  {p}{i}: {{description: {p}{i}}}" for i in range(1, n + 1) for p in "mkb"]
    lines += ["inputs:", "  F: {description: force}", "coordinates:"]
    lines += [f"  {c}{i}: {{body: body{i}, inertia: m{i}}}" for i in range(1, n + 1)]
    lines.append("elements:")
    for i, link in enumerate(links, 1):
        other = f"{c}{i - 1}" if i > 1 else "ground"
        if link in ("spring", "both"):
            lines.append(f"  - {{type: spring, k: k{i}, between: [{c}{i}, {other}]}}")
        if link in ("damper", "both"):
            lines.append(f"  - {{type: damper, b: b{i}, between: [{c}{i}, {other}]}}")
    for i, push in enumerate(forced, 1):
        if push or (i == n and not any(forced)):
            lines.append(f"  - {{type: force, value: F, on: {c}{i}}}")
    # The last body's velocity: its position as an output would need a state of its own
    # (a free integrator) that no energy store accounts for.
    lines += ["outputs:", f'  y: "{c}{n}\'"']
    return "\n".join(lines) + "\n", n, links


def free_spring_clusters(links: list[str]) -> int:
    """Runs of spring links not anchored to ground: each such cluster of bodies has a free
    absolute position, a state that is no energy store (a rigid-body mode)."""
    clusters, previous = 0, False
    for index, link in enumerate(links):
        spring = link in ("spring", "both")
        if spring and not previous and index > 0:
            clusters += 1
        previous = spring
    return clusters


def state_form_reproduces(model: Model) -> None:
    """x' = f(x) with x the states' meanings (q, q', ...) turns every ODE into 0 = 0."""
    space = model.state_space
    meaning = {state.symbol: state.meaning for state in space.states}
    rates: dict[sympy.Symbol, sympy.Expr] = {}
    for state, f in zip(space.states, space.f):
        name = state.meaning.name
        base = name.rstrip("'")
        rates[symbols.signal(base, len(name) - len(base) + 1)] = f.subs(meaning, simultaneous=True)
    for state in space.states:  # x1' = x2 means q' is the state x2 stands for
        if state.meaning in rates:
            assert sympy.simplify(rates[state.meaning] - state.meaning) == 0
    for residual in model.derivation.residuals:
        assert sympy.simplify(residual.subs(rates, simultaneous=True)) == 0, residual


@SLOW
@given(chains())
def test_chain_invariants(chain: tuple[str, int, list[str]]) -> None:
    text, n, links = chain
    model = derive_text(text)
    springs = sum(link in ("spring", "both") for link in links)
    # One equation per unknown, one unknown per body (in position, or velocity if its
    # position never enters).
    assert len(model.derivation.residuals) == len(model.derivation.unknowns) == n
    assert model.classification.order == n + springs + free_spring_clusters(links)
    assert len(model.state_space.states) == model.classification.order
    state_form_reproduces(model)


def test_free_cluster_counts_its_rigid_mode() -> None:
    """Two bodies joined only by a spring: 4 states for 3 energy stores (m1, m2, k2)."""
    assert free_spring_clusters(["damper", "spring"]) == 1
    assert free_spring_clusters(["spring", "spring", "damper", "both"]) == 1
    assert free_spring_clusters(["spring", "both"]) == 0


@st.composite
def ladders(draw: st.DrawFn) -> tuple[str, int, int]:
    """(spec, sections, energy stores): section i runs n{i-1} -series- n{i} -shunt- ground,
    series R, L or R then L; shunt C, R or C parallel to R (every node has a shunt, so there
    is no loop of capacitors and no cutset of inductors)."""
    n = draw(st.integers(1, 3))
    series = draw(st.lists(st.sampled_from(["R", "L", "RL"]), min_size=n, max_size=n))
    shunts = draw(st.lists(st.sampled_from(["C", "G", "CG"]), min_size=n, max_size=n))
    assume(any("L" in s for s in series) or any("C" in s for s in shunts))
    lines = ["name: ladder", "domain: electrical", "parameters:"]
    for i in range(1, n + 1):
        lines += [f"  {p}{i}: {{description: {p}{i}}}" for p in ("R", "L", "C", "G")]
    lines += [
        "inputs:",
        "  v: {description: source voltage}",
        "elements:",
        "  - {type: voltage_source, name: V1, value: v, between: [n0, ground]}",
    ]
    for i, (kind, shunt) in enumerate(zip(series, shunts), 1):
        start, end = f"n{i - 1}", f"n{i}"
        if kind == "RL":
            lines += [
                f"  - {{type: resistor, name: RS{i}, R: R{i}, between: [{start}, m{i}]}}",
                f"  - {{type: inductor, name: LS{i}, L: L{i}, between: [m{i}, {end}]}}",
            ]
        elif kind == "R":
            lines.append(f"  - {{type: resistor, name: RS{i}, R: R{i}, between: [{start}, {end}]}}")
        else:
            lines.append(f"  - {{type: inductor, name: LS{i}, L: L{i}, between: [{start}, {end}]}}")
        if "C" in shunt:
            lines.append(f"  - {{type: capacitor, name: CP{i}, C: C{i}, between: [{end}, ground]}}")
        if "G" in shunt:
            lines.append(f"  - {{type: resistor, name: RP{i}, R: G{i}, between: [{end}, ground]}}")
    stores = sum("L" in s for s in series) + sum("C" in s for s in shunts)
    return "\n".join(lines) + "\n", n, stores


@SLOW
@given(ladders())
def test_ladder_invariants(ladder: tuple[str, int, int]) -> None:
    text, _, stores = ladder
    model = derive_text(text)
    assert len(model.derivation.residuals) == len(model.derivation.unknowns)
    assert model.classification.order == stores
    assert len(model.state_space.states) == stores
    state_form_reproduces(model)


def test_coordinate_named_like_a_state() -> None:
    """A coordinate x1 once was the same symbol as the default state x1 (y = x1 refused)."""
    text = (
        "name: one\nparameters:\n  m: {description: mass}\n  k: {description: k}\n"
        "inputs:\n  F: {description: force}\ncoordinates:\n  x1: {body: b, inertia: m}\n"
        "elements:\n  - {type: spring, k: k, between: [x1, ground]}\n"
        "  - {type: force, value: F, on: x1}\noutputs:\n  y: x1\n"
    )
    model = derive_text(text)
    space = model.state_space
    assert [state.meaning for state in space.states] == [
        symbols.signal("x1"),
        symbols.signal("x1", 1),
    ]
    assert space.h == (space.states[0].symbol,)
    assert not {state.symbol for state in space.states} & {symbols.signal("x1")}
    state_form_reproduces(model)


@pytest.mark.parametrize("path", MODELS, ids=[path.stem for path in MODELS])
def test_bundled_state_forms_reproduce_their_odes(path: Path) -> None:
    """The same substitution property on every bundled model (nonlinear ones included)."""
    from modelgen.api import build

    model = build(str(path))
    assert len(model.derivation.residuals) == len(model.derivation.unknowns)
    assert len(model.state_space.states) == model.classification.order
    state_form_reproduces(model)


# ----- regressions: what the properties and the fuzzers found --------------------------------
def test_loader_keeps_nothing_between_files() -> None:
    """The module's YAML constructor once remembered every node of every file it read."""
    for path in MODELS[:3]:
        yamltree.read_tree(str(path))
    assert yamltree._constructor.constructed_objects == {}


@pytest.mark.parametrize(
    "source, expected",
    [
        ("min(m, b, k)", sympy.Min(*(NAMESPACE.entries[n].value for n in ("m", "b", "k")))),
        ("max(q, u, 0)", sympy.Max(NAMESPACE.entries["q"].value, NAMESPACE.entries["u"].value, 0)),
    ],
)
def test_min_max_take_the_arguments_they_print(source: str, expected: sympy.Expr) -> None:
    assert build_expression(source, NAMESPACE) == expected
    assert build_expression(to_text(expected), NAMESPACE) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        (r"\sin 2", "sin(2)"),
        (r"\tanh 3 + q", "q + tanh(3)"),
        (r"\sin 2\theta", "sin(2*theta)"),
        (r"\sin 2q", "sin(2*q)"),
        (r"\min\left(b, m\right)", "Min(b, m)"),
        (r"\max(q, 0)", "Max(0, q)"),
    ],
)
def test_latex_function_of_a_number(text: str, expected: str) -> None:
    tree = parse_latex(text, KNOWN, "expression")
    assert str(Builder(text, NAMESPACE).build(tree)) == expected


OUT_OF_RANGE = "is out of the range of floating-point numbers (about 1e-308 to 1e308)"


@pytest.mark.parametrize(
    "source, message",
    [
        ("62^36/83", "62^36 has too many digits"),
        ("(9/10)^100", "(9/10)^100 has too many digits"),
        ("10^40*10^40", "10^40*10^40 gives a number with more than 60 digits"),
        ("1e999999*k", "1e999999 " + OUT_OF_RANGE),
        ("k*1e300*1e300", "expression " + OUT_OF_RANGE),
        ("exp(1000.0)", "expression " + OUT_OF_RANGE),
    ],
)
def test_numbers_stay_printable(source: str, message: str) -> None:
    """Every number the parser builds prints as text the parser reads back."""
    with pytest.raises(ModelgenError) as caught:
        build_expression(source, NAMESPACE)
    assert caught.value.message == message


def test_latex_reader_stops_at_an_unclosed_brace() -> None:
    with pytest.raises(ModelgenError) as caught:
        parse_latex("\\frac{&", KNOWN, "either")
    assert caught.value.message == "unexpected '&'"


def test_power_tower_prints_within_the_depth_limit() -> None:
    """a^b^c... once printed as a^(b^(c^...)), twice as deep as the parser allows."""
    source = "^".join(["q", "k"] * 20)
    value = build_expression(source, NAMESPACE)
    assert to_text(value) == source
    assert build_expression(to_text(value), NAMESPACE) == value
