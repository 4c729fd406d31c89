"""Sign conventions as data: directions signing weights, stretches and loads; located errors for
directions that cannot be read or that contradict each other; a property over random chains."""

from __future__ import annotations

import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from modelgen.analysis.model import Model, analyse
from modelgen.errors import ErrorList
from modelgen.expr import symbols
from modelgen.laws import derive
from modelgen.render.equations import ModelPrinter
from modelgen.render.text import steps_section
from modelgen.spec import yamltree
from modelgen.spec.direction import Direction, read_direction
from modelgen.spec.load import load_spec_tree


def model_of(text: str) -> Model:
    return analyse(derive(load_spec_tree(yamltree.load_tree(text, "s.yaml"), "s.yaml")))


def equations(model: Model) -> list[str]:
    show = ModelPrinter(model, display=False)
    return [" = ".join(show.ode(ode)) for ode in model.odes]


def errors_of(text: str) -> list[str]:
    with pytest.raises(ErrorList) as caught:
        load_spec_tree(yamltree.load_tree(text, "s.yaml"), "s.yaml")
    return [error.render() for error in caught.value.errors]


HANGING = """name: hang
domain: translational
parameters: {m: mass, b: damping, k: stiffness, g: gravity}
inputs: {f: force}
coordinates:
  y: {body: mass, inertia: m, positive: DIRECTION}
elements:
  - {type: spring, k: k, between: [y, ground]}
  - {type: damper, b: b, between: [y, ground]}
  - {type: weight, on: y, g: g}
  - {type: force, value: f, on: y}
outputs: {z: y}
"""

CARTS = """name: carts
domain: translational
parameters: {m1: m1, m2: m2, k: k, b: b}
inputs: {u: force}
coordinates:
  x1: {body: cart 1, inertia: m1, positive: right}
  x2: {body: cart 2, inertia: m2, positive: SECOND}
elements:
  - {type: spring, k: k, between: [x1, x2]}
  - {type: damper, b: b, between: [x2, x1]}
  - {type: force, value: u, on: x1, direction: FORCE}
outputs: {y: x1}
"""


def test_vocabulary() -> None:
    assert read_direction("right") == Direction("horizontal", 1, "right")
    assert read_direction(" Down ") == Direction("vertical", -1, "Down")
    assert read_direction("ccw") == Direction("rotation", 1, "ccw")
    assert read_direction("clockwise") == Direction("rotation", -1, "clockwise")
    assert read_direction("forward") == Direction("travel", 1, "forward")
    assert read_direction("-y") == Direction("axis y", -1, "-y")
    assert read_direction("\u2212 y") == Direction("axis y", -1, "\u2212 y")
    assert read_direction("current out of the + terminal") is None


def test_gravity_follows_the_coordinate() -> None:
    """Positive down: the weight pulls along y and the equilibrium is y = m g/k, below."""
    down = model_of(HANGING.replace("DIRECTION", "down"))
    assert equations(down) == ["m*y'' + b*y' + k*y = f + m*g"]
    up = model_of(HANGING.replace("DIRECTION", "up"))
    assert equations(up) == ["m*y'' + b*y' + k*y = f - m*g"]


def test_weight_override_and_reasons() -> None:
    text = HANGING.replace("DIRECTION", "down").replace(
        "{type: weight, on: y, g: g}", "{type: weight, on: y, g: g, direction: up}"
    )
    model = model_of(text)
    assert equations(model) == ["m*y'' + b*y' + k*y = f - m*g"]
    forces = model.derivation.balances[0].forces
    assert [(f.label, f.reason) for f in forces] == [
        ("spring k", "opposes the stretch y"),
        ("damper b", "opposes the relative velocity y'"),
        ("weight g m", "acts up, against y (positive down)"),
        ("force f", "given along y"),
    ]


def test_free_body_table_shows_the_reasons() -> None:
    model = model_of(HANGING.replace("DIRECTION", "down"))
    show = ModelPrinter(model, display=False)
    table = steps_section(model, show).blocks[2]
    assert table.header == ("body", "load", "value", "sign")  # type: ignore[union-attr]
    assert table.rows[2] == (  # type: ignore[union-attr]
        "mass",
        "weight g m",
        "m*g",
        "gravity acts down, along the coordinate (positive down)",
    )


def test_opposite_senses_on_one_line() -> None:
    """x2 counts leftward: the spring stretches by x1 + x2 and each reaction keeps its sign."""
    model = model_of(CARTS.replace("SECOND", "left").replace("FORCE", "left"))
    assert equations(model) == [
        "m1*x1'' + b*x1' + b*x2' + k*x1 + k*x2 = -u",
        "m2*x2'' + b*x2' + b*x1' + k*x2 + k*x1 = 0",
    ]
    assert model.derivation.conventions == {
        "x2": "opposite to x1 along the horizontal line: the spring between them stretches "
        "by x1 + x2"
    }
    same = model_of(CARTS.replace("SECOND", "right").replace("FORCE", "positive"))
    assert equations(same) == [
        "m1*x1'' + b*x1' - b*x2' + k*x1 - k*x2 = u",
        "m2*x2'' + b*x2' - b*x1' + k*x2 - k*x1 = 0",
    ]
    assert same.derivation.conventions == {}
    assert all(not f.reason for b in same.derivation.balances for f in b.forces)


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            "positive: right}",
            "positive: sideways}",
            "s.yaml:6:45: error: the positive direction of 'x1' must be a direction (right, "
            "left, up, down, forward, backward, counterclockwise, clockwise, or +x / -x along "
            "a named axis), not 'sideways'; put free text in 'description'",
        ),
        (
            "positive: SECOND}",
            "positive: up}",
            "s.yaml:9:5: error: a spring between 'x1' (positive right) and 'x2' (positive up): "
            "its ends move along different lines (the horizontal line and the vertical line); "
            "give both coordinates directions on one line\n"
            "s.yaml:10:5: error: a damper between 'x2' (positive up) and 'x1' (positive "
            "right): its ends move along different lines (the vertical line and the "
            "horizontal line); give both coordinates directions on one line",
        ),
        (
            "direction: FORCE}",
            "direction: down}",
            "s.yaml:11:5: error: 'direction: down' of a force is not along 'x1' (positive "
            "right) (the horizontal line); use 'positive', 'negative' or a direction on that "
            "line",
        ),
        (
            "direction: FORCE}",
            "direction: sideways}",
            "s.yaml:11:48: error: 'direction' of a force must be 'positive', 'negative' (along "
            "the coordinate) or a direction (right, left, up, down, forward, backward, "
            "counterclockwise, clockwise, or +x / -x along a named axis), not 'sideways'",
        ),
    ],
)
def test_error_directions(old: str, new: str, message: str) -> None:
    text = CARTS.replace(old, new).replace("SECOND", "left").replace("FORCE", "left")
    assert errors_of(text) == message.split("\n")


def test_error_weight_on_a_horizontal_coordinate() -> None:
    assert errors_of(HANGING.replace("DIRECTION", "right")) == [
        "s.yaml:10:5: error: a weight on 'y' (positive right): gravity acts down, which is "
        "not along the horizontal line; give 'direction: positive' or 'negative' for a "
        "coordinate along an incline"
    ]


def test_error_angle_with_a_translation_word() -> None:
    text = (
        "name: r\ndomain: rotational\nparameters: {J: inertia, k: k}\n"
        "coordinates:\n  theta: {inertia: J, positive: up}\n"
        "elements:\n  - {type: spring, k: k, between: [theta, ground]}\n"
    )
    assert errors_of(text) == [
        "s.yaml:5:33: error: 'theta' is an angle: its positive direction is counterclockwise "
        "or clockwise (or +z along a named axis), not 'up'"
    ]


# ----- property: the physics does not depend on which way each coordinate counts -------------
@st.composite
def hanging_chains(draw: st.DrawFn) -> tuple[str, str, list[int]]:
    """(spec with random directions, the same spec all 'up', the senses): n bodies hanging in a
    vertical line, each linked to the previous one (or the ceiling) by a spring, a damper or
    both, the ends in random order, weights on every body and forces up or down on some."""
    n = draw(st.integers(1, 4))
    senses = draw(st.lists(st.sampled_from([1, -1]), min_size=n, max_size=n))
    links = draw(st.lists(st.sampled_from(["spring", "damper", "both"]), min_size=n, max_size=n))
    swaps = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    pushes = draw(st.lists(st.sampled_from(["", "up", "down"]), min_size=n, max_size=n))

    def spec(directions: list[str]) -> str:
        lines = ["name: chain", "domain: translational", "parameters:", "  g: gravity"]
        lines += [f"  {p}{i}: {p}{i}" for i in range(1, n + 1) for p in "mkb"]
        lines += ["inputs:", "  F: force", "coordinates:"]
        lines += [
            f"  y{i}: {{body: body{i}, inertia: m{i}, positive: {directions[i - 1]}}}"
            for i in range(1, n + 1)
        ]
        lines.append("elements:")
        for i, link in enumerate(links, 1):
            ends = [f"y{i}", f"y{i - 1}" if i > 1 else "ground"]
            if swaps[i - 1] and i > 1:
                ends.reverse()
            pair = ", ".join(ends)
            if link in ("spring", "both"):
                lines.append(f"  - {{type: spring, k: k{i}, between: [{pair}]}}")
            if link in ("damper", "both"):
                lines.append(f"  - {{type: damper, b: b{i}, between: [{pair}]}}")
            lines.append(f"  - {{type: weight, on: y{i}, g: g}}")
            if pushes[i - 1]:
                lines.append(f"  - {{type: force, value: F, on: y{i}, direction: {pushes[i - 1]}}}")
        lines += ["outputs:", "  y: y1"]
        return "\n".join(lines) + "\n"

    words = ["up" if s > 0 else "down" for s in senses]
    return spec(words), spec(["up"] * n), senses


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(hanging_chains())
def test_directions_change_only_signs(chain: tuple[str, str, list[int]]) -> None:
    """Flipping y_i (y_i -> -y_i) turns the all-up model into the declared one, equation by
    equation (each flipped body's balance, read in its own sense, changes sign)."""
    declared, all_up, senses = chain
    model, reference = model_of(declared), model_of(all_up)
    flip = {
        symbols.signal(f"y{i}", order): sense * symbols.signal(f"y{i}", order)
        for i, sense in enumerate(senses, 1)
        for order in range(3)
    }
    for rate, meaning in model.derivation.meanings.items():  # a body written in its velocity
        sense = senses[int(meaning.rstrip("'")[1:]) - 1]
        flip.update({symbols.signal(rate, k): sense * symbols.signal(rate, k) for k in range(2)})
    for residual, ideal, sense in zip(
        model.derivation.residuals, reference.derivation.residuals, senses
    ):
        assert sympy.expand(residual - sense * ideal.xreplace(flip)) == 0
    assert model.classification.order == reference.classification.order


# ----- property: massless points; the order counts the independent energy stores -----------
@st.composite
def chains_with_massless_points(draw: st.DrawFn) -> tuple[str, int]:
    """(spec, independent energy stores): bodies in a line from the ground, each link a spring
    or a spring parallel to a damper; some bodies massless (never the last), forces on
    bodies with mass, directions left or right at random."""
    n = draw(st.integers(2, 5))
    massless = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    massless[-1] = False
    links = draw(st.lists(st.sampled_from(["spring", "both"]), min_size=n, max_size=n))
    senses = draw(st.lists(st.sampled_from(["right", "left"]), min_size=n, max_size=n))
    lines = ["name: chain", "domain: translational", "parameters:"]
    lines += [f"  {p}{i}: {p}{i}" for i in range(1, n + 1) for p in "mkb"]
    lines += ["inputs:", "  F: force", "coordinates:"]
    for i in range(1, n + 1):
        inertia = "" if massless[i - 1] else f", inertia: m{i}"
        lines.append(f"  x{i}: {{body: body{i}{inertia}, positive: {senses[i - 1]}}}")
    lines.append("elements:")
    for i, link in enumerate(links, 1):
        other = f"x{i - 1}" if i > 1 else "ground"
        lines.append(f"  - {{type: spring, k: k{i}, between: [x{i}, {other}]}}")
        if link == "both":
            lines.append(f"  - {{type: damper, b: b{i}, between: [x{i}, {other}]}}")
    first = massless.index(False) + 1  # the force pushes rightward, whatever x counts
    lines.append(f"  - {{type: force, value: F, on: x{first}, direction: right}}")
    lines += ["outputs:", f"  y: x{n}"]
    # Stores: each mass; a link between bodies with mass (or the ground) is one store; along a
    # run of massless points every link carries the same force, so its plain springs share
    # one store and each spring parallel to a damper keeps its own.
    stores = massless.count(False)
    index = 0
    while index < n:
        if not massless[index]:
            stores += 1  # the link into a body with mass from one with mass (or the ground)
            index += 1
            continue
        end = index
        while massless[end]:
            end += 1
        run = links[index : end + 1]  # the links into and out of the massless points
        stores += ("spring" in run) + run.count("both")
        index = end + 1
    return "\n".join(lines) + "\n", stores


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(chains_with_massless_points())
def test_massless_chain_order_counts_energy_stores(chain: tuple[str, int]) -> None:
    """The order is the number of independent stores, and the equations are those of the same
    chain with every coordinate counting rightward, after x_i -> -x_i for the leftward ones
    (each equation the same or negated)."""
    text, stores = chain
    model = model_of(text)
    assert model.classification.order == stores
    assert len(model.state_space.states) == stores
    senses = {
        line.split(":")[0].strip(): -1 if "positive: left" in line else 1
        for line in text.splitlines()
        if "positive:" in line
    }
    reference = model_of(text.replace("positive: left", "positive: right"))
    assert model.derivation.unknowns == reference.derivation.unknowns
    flip: dict[sympy.Basic, sympy.Expr] = {}
    for name, sense in senses.items():
        rates = [n for n, m in model.derivation.meanings.items() if m == f"{name}'"]
        for base in [name, *rates]:
            for order in range(3):
                flip[symbols.signal(base, order)] = sense * symbols.signal(base, order)
    for residual, ideal in zip(model.derivation.residuals, reference.derivation.residuals):
        mirrored = ideal.xreplace(flip)
        assert sympy.expand(residual - mirrored) == 0 or sympy.expand(residual + mirrored) == 0


def test_json_carries_the_convention_and_the_reasons() -> None:
    from modelgen.render.json_output import model_dict

    data = model_dict(model_of(CARTS.replace("SECOND", "left").replace("FORCE", "left")))
    assert data["coordinates"][1]["convention"] == (
        "opposite to x1 along the horizontal line: the spring between them stretches by x1 + x2"
    )
    assert "convention" not in data["coordinates"][0]
    assert data["derivation"]["balances"][0]["forces"][0] == {
        "label": "spring k",
        "value": "-k*(x1 + x2)",
        "element": "spring",
        "reason": "opposes the stretch x1 + x2 (x2 counts the other way)",
    }
