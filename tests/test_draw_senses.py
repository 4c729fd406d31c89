"""modelgen draw shows the spec's sign conventions: each loop charge's circulation inside its
loop in the sense the loop method writes KVL around it, node voltages at their nodes with
ground the reference, element quantities' senses in element variables, the coupling's dots,
the weight as m g, a body standing on its spring (drawing: {ground: below}), and labels clear
of each other in every bundled model."""

from __future__ import annotations

import math
import pathlib

import pytest
from typer.testing import CliRunner

from modelgen.cli import app
from modelgen.render.draw import drawing, render_scene
from modelgen.render.draw.scene import Circle, Path, Scene, Text
from modelgen.spec.load import load_spec

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"
Point = tuple[float, float]


def scene_of(name: str) -> Scene:
    return drawing(load_spec(str(MODELS / f"{name}.yaml")))


def scene_from(text: str, tmp_path: pathlib.Path) -> Scene:
    spec = tmp_path / "system.yaml"
    spec.write_text(text, encoding="utf-8")
    return drawing(load_spec(str(spec)))


def read(text: Text) -> str:
    return "".join(piece.text for piece in text.pieces)


def label_at(scene: Scene, text: str) -> Point:
    found = [s.at for s in scene.shapes if isinstance(s, Text) and read(s) == text]
    assert len(found) == 1, f"{len(found)} labels read {text!r}"
    return found[0]


def heads(scene: Scene) -> list[tuple[Point, Point]]:
    """Each arrowhead as (tip, the unit direction it points)."""
    found = []
    for shape in scene.shapes:
        if isinstance(shape, Path) and shape.fill == "black" and len(shape.points) == 3:
            tip, left, right = shape.points
            base = ((left[0] + right[0]) / 2, (left[1] + right[1]) / 2)
            length = math.dist(tip, base)
            found.append((tip, ((tip[0] - base[0]) / length, (tip[1] - base[1]) / length)))
    return found


def head_near(scene: Scene, point: Point, reach: float = 1.0) -> tuple[Point, Point]:
    tip, direction = min(heads(scene), key=lambda h: math.dist(h[0], point))
    assert math.dist(tip, point) < reach, (tip, point)
    return tip, direction


def circulation(scene: Scene, name: str) -> str:
    """How the curved arrow round the label ``name`` (its centre) turns: its head's direction
    crossed with the way out from the centre is positive counterclockwise."""
    centre = label_at(scene, name)
    tip, direction = head_near(scene, centre, reach=0.7)
    out = (tip[0] - centre[0], tip[1] - centre[1])
    cross = out[0] * direction[1] - out[1] * direction[0]
    assert abs(cross) > 0.5 * math.hypot(*out)  # the head runs round the centre
    return "counterclockwise" if cross > 0 else "clockwise"


def x_of(scene: Scene, text: str) -> float:
    return label_at(scene, text)[0]


# -- loop charges -------------------------------------------------------------------------


def test_two_meshes_each_turn_clockwise_inside_their_own_loop() -> None:
    """two_mesh declares q1 through R1 and q2 through R2, both from left to right on the top
    rail: both loops run clockwise, q1 between the source and C1, q2 between C1 and C2."""
    scene = scene_of("two_mesh")
    assert circulation(scene, "q1") == "clockwise"
    assert circulation(scene, "q2") == "clockwise"
    source, shared, output = x_of(scene, "v"), x_of(scene, "C1"), x_of(scene, "C2")
    assert source < x_of(scene, "q1") < shared - 0.5
    assert shared < x_of(scene, "q2") < output - 0.5
    assert scene.notes == ()


def test_the_svg_holds_the_loop_arrow_and_its_name() -> None:
    svg = render_scene(scene_of("rlc_series"), "svg")
    assert isinstance(svg, str)
    name = (
        '<tspan font-style="italic">q</tspan><tspan font-size="75%" baseline-shift="sub">'
        "e</tspan></text>"
    )
    assert svg.count(name) == 1
    # The arrowhead: a filled triangle, besides the voltage source's (none) and nothing else.
    assert svg.count('fill="#000"/>') + svg.count('fill="black"') >= 1
    assert circulation(scene_of("rlc_series"), "q_e") == "clockwise"


def test_undeclared_loop_charges_are_named_as_derive_names_them() -> None:
    """two_mesh_rlc declares no coordinate: the loop method names its charges q1 and q2 and
    runs each from the source's - to + (clockwise here) or along its link."""
    scene = scene_of("two_mesh_rlc")
    assert circulation(scene, "q1") == "clockwise"
    assert circulation(scene, "q2") == "clockwise"
    result = CliRunner().invoke(app, ["derive", str(MODELS / "two_mesh_rlc.yaml"), "--plain"])
    # derive's own loops, in the drawn senses: up through V1 from - to +, along R1 from a to
    # b, down C1; up C1, along L1 from b to c, down R2.
    assert "Kirchhoff's voltage law around loop 1 (V1, R1, C1)" in result.stdout
    assert "    -V + R1 q1' + (q1 - q2)/C = 0\n" in result.stdout
    assert "Kirchhoff's voltage law around loop 2 (C1, L1, R2)" in result.stdout
    assert "    -(q1 - q2)/C + L q2'' + R2 q2' = 0\n" in result.stdout


RLC = """\
name: rlc_reversed
domain: electrical
parameters:
  R: {description: resistance, unit: ohm}
  L: {description: inductance, unit: H}
  C: {description: capacitance, unit: F}
inputs:
  v: {description: applied voltage, unit: V}
coordinates:
  q: {body: C1, description: charge of the capacitor, positive: clockwise}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, b]}
  - {type: inductor, name: L1, L: L, between: [b, c]}
  - {type: capacitor, name: C1, C: C, between: [ground, c]}
"""


def test_a_loop_charge_the_capacitor_turns_counterclockwise_and_its_caption_is_noted(
    tmp_path: pathlib.Path,
) -> None:
    """C1 between [ground, c]: its charge flows up through it, so the loop turns
    counterclockwise, whatever the caption says; the note says so."""
    scene = scene_from(RLC, tmp_path)
    assert circulation(scene, "q") == "counterclockwise"
    assert scene.notes == (
        "'q' is captioned 'clockwise', but the loop method runs its loop counterclockwise in "
        "this drawing: its sense is the node order of the element its 'body' names (else its "
        "voltage source's, from - to +)",
    )
    flipped = scene_from(RLC.replace("[ground, c]", "[c, ground]"), tmp_path)
    assert circulation(flipped, "q") == "clockwise"
    assert flipped.notes == ()


def test_a_dc_motor_s_armature_loop_is_marked() -> None:
    scene = scene_of("dc_motor")
    assert circulation(scene, "q") == "clockwise"
    # Inside the circuit: between the source and the motor.
    assert x_of(scene, "V") < x_of(scene, "q") < x_of(scene, "M")


# -- node variables ------------------------------------------------------------------------


def test_node_voltages_are_named_at_their_nodes_and_ground_is_the_reference() -> None:
    scene = scene_of("rc_ladder_node")
    nodes = {read(s): s.at for s in scene.shapes if isinstance(s, Text) and s.gray}
    # The source's node s is e_s: v_s is the source's own name (as derive names it).
    for node, voltage in (("s", "e_s"), ("n1", "v_n1"), ("n2", "v_n2"), ("n3", "v_n3")):
        name = label_at(scene, voltage)
        assert name[0] > nodes[node][0] and abs(name[1] - nodes[node][1]) < 0.05
        dot = [
            s
            for s in scene.shapes
            if isinstance(s, Circle) and s.fill == "black" and abs(s.center[0] - name[0]) < 0.2
        ]
        assert dot, node
    reference = label_at(scene, "v = 0: the reference")
    assert reference[1] < min(y for _, y in nodes.values()) - 2
    assert not any(read(s).startswith("q") for s in scene.shapes if isinstance(s, Text))


def test_loop_variables_draw_no_node_voltages() -> None:
    texts = [read(s) for s in scene_of("two_mesh").shapes if isinstance(s, Text)]
    assert "v = 0: the reference" not in texts
    assert not any(t.startswith("v") and len(t) > 1 for t in texts)


# -- element variables -----------------------------------------------------------------------


def test_element_variables_mark_the_inductor_current_and_capacitor_polarity() -> None:
    """parallel_rlc_element_states: L1 and C1 between [a, ground], a on the top rail: i_L1
    runs down, and v_C1 has its + above its -."""
    scene = scene_of("parallel_rlc_element_states")
    current = label_at(scene, "i_L1")
    assert head_near(scene, current, reach=0.5)[1] == pytest.approx((0.0, -1.0))
    plus, minus = label_at(scene, "+"), label_at(scene, "\u2212")
    assert plus[0] == pytest.approx(minus[0]) and plus[1] > minus[1]
    voltage = label_at(scene, "v_C1")
    assert voltage[1] < minus[1]


def test_coupled_coils_carry_their_dots() -> None:
    """ideal_transformer: primary [p, ground], secondary [o, ground]: a dot at the top of each
    winding, either side of the core."""
    scene = scene_of("ideal_transformer")
    dots = [s for s in scene.shapes if isinstance(s, Circle) and s.radius == 0.07]
    assert len(dots) == 2
    core = label_at(scene, "n")[0]
    (left, right) = sorted(d.center for d in dots)
    assert left[0] < core < right[0]
    assert left[1] == pytest.approx(right[1]) and left[1] > label_at(scene, "n")[1] + 1


# -- mechanics ------------------------------------------------------------------------------


def test_the_weight_reads_mass_then_g() -> None:
    assert label_at(scene_of("atwood"), "m2 g")
    assert label_at(scene_of("hanging_mass"), "m g")


STANDING = """\
name: standing_mass
domain: translational
parameters:
  g: {description: gravity, unit: m/s^2, value: 9.81}
  m: {description: mass, unit: kg}
  k: {description: stiffness, unit: N/m}
inputs:
  u: {description: upward force, unit: N}
coordinates:
  z: {body: mass, inertia: m, description: height, positive: up}
drawing: {ground: below}
elements:
  - {type: spring, k: k, between: [z, ground]}
  - {type: weight, on: z, g: g}
  - {type: force, value: u, on: z}
"""


def test_drawing_ground_below_stands_the_body_on_its_spring(tmp_path: pathlib.Path) -> None:
    """g declared before m still reads m g; the floor is under the spring, the body above it,
    its weight pressing down on its top and z up."""
    scene = scene_from(STANDING, tmp_path)
    mass, spring = label_at(scene, "m"), label_at(scene, "k")
    assert spring[1] < mass[1] - 1
    floor = min(y for s in scene.shapes if isinstance(s, Path) for _, y in s.points)
    assert floor < spring[1] < mass[1]
    weight = label_at(scene, "m g")
    assert weight[1] > mass[1]
    # Its arrow is the one beside its label (on the label's right: the label is east of it).
    [(tip, direction)] = [h for h in heads(scene) if abs(h[0][0] - weight[0] - 0.12) < 0.05]
    assert direction == pytest.approx((0.0, -1.0))
    assert tip[1] == pytest.approx(mass[1] + 0.65)  # on the block's top
    assert head_near(scene, label_at(scene, "z"))[1] == pytest.approx((0.0, 1.0))
    hanging = scene_from(STANDING.replace("drawing: {ground: below}\n", ""), tmp_path)
    assert label_at(hanging, "k")[1] > label_at(hanging, "m")[1]


@pytest.mark.parametrize(
    ("drawing_line", "message"),
    [
        (
            "drawing: {ground: floor}",
            "11:19: error: unknown drawing ground 'floor'; use above or below",
        ),
        (
            "drawing: {floor: below}",
            "11:11: error: unknown field 'floor' in drawing; known fields: ground",
        ),
    ],
)
def test_error_bad_drawing_field(drawing_line: str, message: str, tmp_path: pathlib.Path) -> None:
    spec = tmp_path / "system.yaml"
    spec.write_text(STANDING.replace("drawing: {ground: below}", drawing_line), encoding="utf-8")
    result = CliRunner().invoke(app, ["draw", str(spec)])
    assert result.exit_code == 2
    assert result.stderr == f"{spec}:{message}\n"


def test_a_motor_drives_its_rotor_with_no_wall_across_the_shaft() -> None:
    """dc_motor_element_states: both discs held by bearings to ground; the shaft runs from the
    motor straight to the rotor J_m, and every hatched wall is beyond the discs."""
    scene = scene_of("dc_motor_element_states")
    shaft = [s for s in scene.shapes if isinstance(s, Path) and s.width == 2.2]
    assert len(shaft) == 1
    rotor = label_at(scene, "J_m")
    (start, end) = shaft[0].points
    assert start[0] < end[0] < rotor[0] and abs(end[1] - rotor[1]) < 0.8
    hatches = [s for s in scene.shapes if isinstance(s, Path) and s.width == 1.6]
    assert hatches and all(min(x for x, _ in h.points) > rotor[0] for h in hatches)


def test_a_massless_point_shows_its_positive_sense() -> None:
    scene = scene_of("maxwell_element")
    assert head_near(scene, label_at(scene, "x2"))[1] == pytest.approx((1.0, 0.0))


def _overlaps(scene: Scene) -> list[tuple[str, str]]:
    texts = [s for s in scene.shapes if isinstance(s, Text)]
    found = []
    for index, first in enumerate(texts):
        for second in texts[index + 1 :]:
            a, b = first.box(), second.box()
            if (
                min(a[2], b[2]) - max(a[0], b[0]) > 0.02
                and min(a[3], b[3]) - max(a[1], b[1]) > 0.02
            ):
                found.append((read(first), read(second)))
    return found


@pytest.mark.parametrize("name", sorted(p.stem for p in MODELS.glob("*.yaml")))
def test_no_two_labels_overlap(name: str) -> None:
    assert _overlaps(scene_of(name)) == []


def test_a_long_law_label_stays_clear_of_the_body() -> None:
    """quadratic_drag's damper is labelled in words wider than the damper: its law goes
    there instead, left of the mass."""
    scene = scene_of("quadratic_drag")
    label = next(s for s in scene.shapes if isinstance(s, Text) and "δ" in read(s))
    mass = next(s for s in scene.shapes if isinstance(s, Text) and read(s) == "m")
    assert label.box()[2] < mass.at[0] - 0.65


ABSORBER = """\
name: vibration_absorber
domain: translational
parameters:
  m1: {description: machine mass, unit: kg}
  m2: {description: absorber mass, unit: kg}
  k1: {description: mount stiffness, unit: N/m}
  k2: {description: absorber stiffness, unit: N/m}
  g: {description: gravity, unit: m/s^2, value: 9.81}
inputs:
  F: {description: force on the machine, unit: N}
coordinates:
  x1: {body: machine, inertia: m1, positive: up}
  x2: {body: absorber, inertia: m2, positive: up}
drawing: {ground: below}
elements:
  - {type: spring, k: k1, between: [x1, ground]}
  - {type: spring, k: k2, between: [x2, x1]}
  - {type: weight, on: x1, g: g}
  - {type: force, value: F, on: x1}
"""


def test_loads_beside_a_body_are_named_at_their_tips_apart(tmp_path: pathlib.Path) -> None:
    """The machine of a vibration absorber has springs above and below it: its weight and F
    go beside it, the weight named under its downward tip and F over its upward one."""
    scene = scene_from(ABSORBER, tmp_path)
    assert _overlaps(scene) == []
    machine = label_at(scene, "m1")
    weight, force = label_at(scene, "m1 g"), label_at(scene, "F")
    assert weight[1] < machine[1] < force[1]
    assert force[0] > weight[0] > machine[0]
    [(tip, direction)] = [h for h in heads(scene) if abs(h[0][0] - weight[0]) < 0.01]
    assert direction == pytest.approx((0.0, -1.0)) and tip[1] > weight[1]


def test_a_two_link_arm_is_drawn_joint_to_joint_with_each_torque_at_its_joint() -> None:
    """two_link_arm: link 1 turns about the base, link 2 about the elbow (l1 along link 1);
    q1 and tau1 are marked at the base, q2 and tau2 at the elbow, once each."""
    scene = scene_of("two_link_arm")
    joints = [s.center for s in scene.shapes if isinstance(s, Circle) and s.fill == "white"]
    base = (0.0, 0.0)
    [elbow] = [j for j in joints if math.dist(j, base) > 0.5]
    bars = [s.points for s in scene.shapes if isinstance(s, Path) and s.width == 3.0]
    assert any(p[0] == pytest.approx(base) and p[1] == pytest.approx(elbow) for p in bars)
    assert len(bars) == 2

    def arcs(centre: Point, radius: float) -> int:
        return sum(
            1
            for s in scene.shapes
            if isinstance(s, Path)
            and len(s.points) >= 3
            and all(abs(math.dist(p, centre) - radius) < 1e-6 for p in s.points)
        )

    # One angle arc (radius 1) and one torque arc (radius 0.6) round each joint.
    assert [arcs(base, 1.0), arcs(base, 0.6), arcs(elbow, 1.0), arcs(elbow, 0.6)] == [1, 1, 1, 1]
    for name, joint, other in (("τ1", base, elbow), ("τ2", elbow, base)):
        label = label_at(scene, name)
        assert math.dist(label, joint) < 1.0 < math.dist(label, other), name
    assert _overlaps(scene) == []


def test_thermal_node_temperatures_are_measured_from_the_ambient(tmp_path: pathlib.Path) -> None:
    scene = scene_from(
        """\
name: wall_node
domain: thermal
variables: node
parameters:
  C1: {description: capacity, unit: J/K}
  R1: {description: resistance, unit: K/W}
inputs:
  q: {description: heat in, unit: W}
elements:
  - {type: heat_source, name: Q1, value: q, between: [ground, a]}
  - {type: thermal_capacitance, name: Ca, C: C1, between: [a, ground]}
  - {type: thermal_resistance, name: Ra, R: R1, between: [a, ground]}
""",
        tmp_path,
    )
    assert label_at(scene, "T measured from the ambient (ground)")
    assert label_at(scene, "T_a")


def test_a_weight_along_an_incline_is_drawn_along_the_coordinate(tmp_path: pathlib.Path) -> None:
    """A weight whose direction: says how gravity acts along a horizontal coordinate (an
    incline) keeps the layout horizontal: the weight points left, x right."""
    scene = scene_from(
        """\
name: incline_block
domain: translational
parameters:
  m: {description: mass, unit: kg}
  k: {description: spring, unit: N/m}
  g: {description: gravity, unit: m/s^2}
coordinates:
  x: {body: block, inertia: m, positive: right}
elements:
  - {type: spring, k: k, between: [x, ground]}
  - {type: weight, on: x, g: g, direction: negative}
""",
        tmp_path,
    )
    mass, spring = label_at(scene, "m"), label_at(scene, "k")
    assert spring[0] < mass[0] and abs(spring[1] - mass[1]) < 1
    assert head_near(scene, label_at(scene, "m g"), reach=1.6)[1] == pytest.approx((-1.0, 0.0))
    assert head_near(scene, label_at(scene, "x"))[1] == pytest.approx((1.0, 0.0))
