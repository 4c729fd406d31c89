"""modelgen draw: what each layout puts where (vertical systems upright, hanging ones from a
ceiling, forces and rotations in their declared senses, the DC motor's circuit and rotor), the
three backends, the command's errors, and that the same spec draws the same bytes."""

from __future__ import annotations

import math
import os
import pathlib
import shutil
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from modelgen.cli import app
from modelgen.render.draw import drawing
from modelgen.render.draw.placement import DISC
from modelgen.render.draw.scene import Circle, Path, Scene, Text
from modelgen.render.draw.tikz import tikz_document
from modelgen.spec.load import load_spec

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"


def scene_of(name: str) -> Scene:
    return drawing(load_spec(str(MODELS / f"{name}.yaml")))


def label_at(scene: Scene, text: str, math: bool = True) -> tuple[float, float]:
    """Where the label that reads ``text`` is (exactly one such label): a symbol's (in math),
    or with ``math`` False one in words (a node's name, the system's)."""
    found = [
        s.at
        for s in scene.shapes
        if isinstance(s, Text) and _read(s) == text and s.pieces[0].math == math
    ]
    assert len(found) == 1, f"{len(found)} labels read {text!r}"
    return found[0]


def _read(text: Text) -> str:
    return "".join(piece.text for piece in text.pieces)


def heads(scene: Scene) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """Each arrowhead as (tip, direction it points): the filled triangles of the scene."""
    found = []
    for shape in scene.shapes:
        if isinstance(shape, Path) and shape.fill == "black" and len(shape.points) == 3:
            tip, left, right = shape.points
            base = ((left[0] + right[0]) / 2, (left[1] + right[1]) / 2)
            length = math.dist(tip, base)
            found.append((tip, ((tip[0] - base[0]) / length, (tip[1] - base[1]) / length)))
    return found


def head_near(scene: Scene, point: tuple[float, float], reach: float = 1.4):
    """The arrowhead nearest ``point`` (a label), within ``reach``."""
    tip, direction = min(heads(scene), key=lambda h: math.dist(h[0], point))
    assert math.dist(tip, point) < reach, (tip, point)
    return tip, direction


def test_mass_spring_damper_as_fig_2() -> None:
    """Wall on the left, spring above the damper, the mass, u and d pushing right, q to the
    right above the mass."""
    scene = scene_of("mass_spring_damper")
    mass, spring, damper = (label_at(scene, n) for n in ("m", "k", "b"))
    assert spring[0] < mass[0] and damper[0] < mass[0]
    assert spring[1] > damper[1]
    for force in ("u", "d"):
        place = label_at(scene, force)
        assert place[0] > mass[0]
        assert head_near(scene, place)[1] == pytest.approx((1.0, 0.0))
    q = label_at(scene, "q")
    assert q[1] > mass[1]
    assert head_near(scene, q)[1] == pytest.approx((1.0, 0.0))
    # The wall at x = 0, hatched on its left (away from the mass).
    ticks = [s for s in scene.shapes if isinstance(s, Path) and s.width == 0.6 and s.fill == "none"]
    assert len(ticks) == 9
    assert all(s.points[0][0] == 0 and s.points[1][0] < 0 for s in ticks)


def test_quarter_car_is_upright_on_the_road() -> None:
    scene = scene_of("quarter_car")
    body, wheel, road = (label_at(scene, n) for n in ("m_s", "m_u", "y_r"))
    assert body[1] > wheel[1] > road[1]
    assert abs(body[0] - wheel[0]) < 1e-9  # one column
    for coordinate in ("x_s", "x_u"):
        assert head_near(scene, label_at(scene, coordinate))[1] == pytest.approx((0.0, 1.0))
    # The actuator pushes the body up and the wheel down (direction: negative on x_u).
    up, down = sorted(
        (s.at for s in scene.shapes if isinstance(s, Text) and _read(s) == "u"),
        key=lambda p: -p[1],
    )
    assert head_near(scene, up)[1] == pytest.approx((0.0, 1.0))
    assert head_near(scene, down)[1] == pytest.approx((0.0, -1.0))


def test_hanging_mass_hangs_from_a_ceiling() -> None:
    scene = scene_of("hanging_mass")
    mass = label_at(scene, "m")
    ceiling = max(y for s in scene.shapes if isinstance(s, Path) for _, y in s.points)
    assert ceiling > mass[1] + 2
    assert head_near(scene, label_at(scene, "m g"))[1] == pytest.approx((0.0, -1.0))
    assert head_near(scene, label_at(scene, "z"))[1] == pytest.approx((0.0, 1.0))


def _disc_centre(scene: Scene) -> tuple[float, float]:
    discs = [s for s in scene.shapes if isinstance(s, Circle) and s.radius == DISC]
    assert len(discs) == 1
    return discs[0].center


def test_rotation_is_a_disc_with_curved_arrows_in_the_declared_sense() -> None:
    scene = scene_of("rotational")
    centre = _disc_centre(scene)
    theta_tip, theta_direction = head_near(scene, label_at(scene, "θ"))
    # Counterclockwise: the head points along the circle's counterclockwise tangent.
    radial = (theta_tip[0] - centre[0], theta_tip[1] - centre[1])
    assert radial[0] * theta_direction[1] - radial[1] * theta_direction[0] > 0
    tau_tip, tau_direction = head_near(scene, label_at(scene, "τ"))
    radial = (tau_tip[0] - centre[0], tau_tip[1] - centre[1])
    assert radial[0] * tau_direction[1] - radial[1] * tau_direction[0] > 0
    assert label_at(scene, "k_θ")[0] < centre[0]  # the coil from the wall
    assert label_at(scene, "b_θ")[0] < centre[0]


def test_a_clockwise_angle_and_a_negative_torque_turn_clockwise(tmp_path: pathlib.Path) -> None:
    text = (MODELS / "rotational.yaml").read_text(encoding="utf-8")
    spec = tmp_path / "cw.yaml"
    spec.write_text(
        text.replace("positive: counterclockwise", "positive: clockwise").replace(
            "on: theta, label", "on: theta, direction: negative, label"
        ),
        encoding="utf-8",
    )
    scene = drawing(load_spec(str(spec)))
    centre = _disc_centre(scene)
    for name in ("θ", "τ"):
        tip, direction = head_near(scene, label_at(scene, name))
        radial = (tip[0] - centre[0], tip[1] - centre[1])
        # theta counts clockwise; the torque acts against it, so counterclockwise.
        turn = radial[0] * direction[1] - radial[1] * direction[0]
        assert (turn < 0) if name == "θ" else (turn > 0)


def test_dc_motor_draws_the_circuit_and_the_rotor_on_its_shaft() -> None:
    scene = scene_of("dc_motor")
    motor = label_at(scene, "M", math=False)
    for name in ("V", "R", "L"):
        assert label_at(scene, name)[0] < motor[0]
    centre = _disc_centre(scene)
    assert centre[0] > motor[0] and centre[1] == pytest.approx(motor[1])
    shafts = [s for s in scene.shapes if isinstance(s, Path) and s.width == 2.2]
    assert len(shafts) == 1
    (start, end) = shafts[0].points
    assert start[0] > motor[0] and end[0] == pytest.approx(centre[0] - DISC)
    assert label_at(scene, "b")[0] > centre[0]  # the bearing's damper to the far wall
    tip, direction = head_near(scene, label_at(scene, "tl"))
    radial = (tip[0] - centre[0], tip[1] - centre[1])
    assert radial[0] * direction[1] - radial[1] * direction[0] < 0  # the load torque: negative


def test_rc_ladder_hangs_each_capacitor_from_its_node() -> None:
    scene = scene_of("rc_ladder_node")
    nodes = [label_at(scene, n, math=False) for n in ("s", "n1", "n2", "n3")]
    assert [p[0] for p in nodes] == sorted(p[0] for p in nodes)
    capacitors = sorted(s.at for s in scene.shapes if isinstance(s, Text) and _read(s) == "C")
    resistors = sorted(s.at for s in scene.shapes if isinstance(s, Text) and _read(s) == "R")
    assert len(capacitors) == 3 and len(resistors) == 3
    assert all(c[1] < r[1] for c, r in zip(capacitors, resistors))  # below the rail
    for c, r in zip(capacitors, resistors):
        assert c[0] > r[0]  # each capacitor after the resistor that feeds it


def test_a_spec_of_written_odes_draws_its_boundary() -> None:
    scene = scene_of("first_order")
    box = label_at(scene, "first order", math=False)
    assert label_at(scene, "u")[0] < box[0] < label_at(scene, "y")[0]
    assert scene.notes == (
        "the spec writes its equations out: drawn as the system boundary with its inputs, "
        "disturbances and outputs (Lecture 2, Fig. 1)",
    )


def test_a_cycle_of_bodies_falls_back_to_the_layered_layout(tmp_path: pathlib.Path) -> None:
    """Three masses joined in a ring and to the wall: not a chain or a tree, still drawn."""
    spec = tmp_path / "ring.yaml"
    spec.write_text(
        "name: ring\nparameters:\n  m: {}\n  k: {}\ninputs:\n  u: {}\ncoordinates:\n"
        + "".join(f"  x{i}: {{body: mass {i}, inertia: m, positive: right}}\n" for i in (1, 2, 3))
        + "elements:\n"
        "  - {type: spring, k: k, between: [x1, ground]}\n"
        "  - {type: spring, k: k, between: [x1, x2]}\n"
        "  - {type: spring, k: k, between: [x2, x3]}\n"
        "  - {type: spring, k: k, between: [x3, x1]}\n"
        "  - {type: force, value: u, on: x3}\n",
        encoding="utf-8",
    )
    scene = drawing(load_spec(str(spec)))
    places = [label_at(scene, f"x{i}") for i in (1, 2, 3)]
    assert len(set(places)) == 3
    assert sum(1 for s in scene.shapes if isinstance(s, Text) and _read(s) == "k") == 4


def test_a_tree_labels_its_slanted_springs_clear_of_them(tmp_path: pathlib.Path) -> None:
    """Two absorbers on one body: the branches are slanted, and each spring's label sits off
    its zig-zag on the outer side (it used to sit on the teeth), and the two branches leave the
    body's face apart (they used to leave from one point)."""
    spec = tmp_path / "tree.yaml"
    spec.write_text(
        "name: tree\nparameters:\n  M: {}\n  m: {}\n  K: {}\n  k1: {}\n  k2: {}\n"
        "inputs:\n  u: {}\ncoordinates:\n  x: {body: main, inertia: M, positive: right}\n"
        + "".join(f"  y{i}: {{body: absorber {i}, inertia: m, positive: right}}\n" for i in (1, 2))
        + "elements:\n"
        "  - {type: spring, k: K, between: [x, ground]}\n"
        "  - {type: spring, k: k1, between: [x, y1]}\n"
        "  - {type: spring, k: k2, between: [x, y2]}\n"
        "  - {type: force, value: u, on: x}\n",
        encoding="utf-8",
    )
    scene = drawing(load_spec(str(spec)))
    zigzags = [s for s in scene.shapes if isinstance(s, Path) and len(s.points) == 8]
    slanted = [z for z in zigzags if abs(z.points[-1][1] - z.points[0][1]) > 0.05]
    assert len(slanted) == 2
    labels = {_read(s): s for s in scene.shapes if isinstance(s, Text)}
    for name in ("k1", "k2"):
        at = labels[name].at
        spring = min(slanted, key=lambda z: math.dist(at, z.points[len(z.points) // 2]))
        (x0, y0), (x1, y1) = spring.points[0], spring.points[-1]
        off_line = abs((x1 - x0) * (at[1] - y0) - (y1 - y0) * (at[0] - x0)) / math.dist(
            (x0, y0), (x1, y1)
        )
        assert off_line >= 0.45  # the teeth reach 0.22 off the line
        assert labels[name].anchor in ("south east", "south west")
    assert labels["k1"].at[1] > labels["k2"].at[1]

    # The branches leave the main body's face apart, each towards its absorber: no crossing.
    def lead_start(zigzag: Path) -> tuple[float, float]:
        (lead,) = [
            s
            for s in scene.shapes
            if isinstance(s, Path) and len(s.points) == 2 and s.points[1] == zigzag.points[0]
        ]
        return lead.points[0]

    upper, lower = sorted(slanted, key=lambda z: -z.points[-1][1])
    assert lead_start(upper)[0] == pytest.approx(lead_start(lower)[0])  # on the one face
    assert lead_start(upper)[1] > lead_start(lower)[1]


def test_a_hanging_tree_labels_its_slanted_springs_apart(tmp_path: pathlib.Path) -> None:
    """Two absorbers hanging under one body: each slanted spring's label clear of both
    springs (they used to sit side by side between them, reading 'k1k2')."""
    spec = tmp_path / "vtree.yaml"
    spec.write_text(
        "name: vtree\nparameters:\n  M: {}\n  m: {}\n  K: {}\n  k1: {}\n  k2: {}\n"
        "  g: {}\ncoordinates:\n  x: {body: main, inertia: M, positive: down}\n"
        + "".join(f"  y{i}: {{body: absorber {i}, inertia: m, positive: down}}\n" for i in (1, 2))
        + "elements:\n"
        "  - {type: spring, k: K, between: [x, ground]}\n"
        "  - {type: spring, k: k1, between: [x, y1]}\n"
        "  - {type: spring, k: k2, between: [x, y2]}\n"
        "  - {type: weight, on: x, g: g}\n",
        encoding="utf-8",
    )
    scene = drawing(load_spec(str(spec)))
    slanted = [
        s
        for s in scene.shapes
        if isinstance(s, Path)
        and len(s.points) == 8
        and abs(s.points[-1][0] - s.points[0][0]) > 0.05
    ]
    assert len(slanted) == 2
    labels = {_read(s): s for s in scene.shapes if isinstance(s, Text)}
    for name in ("k1", "k2"):
        at = labels[name].at
        for spring in slanted:
            (x0, y0), (x1, y1) = spring.points[0], spring.points[-1]
            off_line = abs((x1 - x0) * (at[1] - y0) - (y1 - y0) * (at[0] - x0)) / math.dist(
                (x0, y0), (x1, y1)
            )
            assert off_line >= 0.45
    assert labels["k1"].at[0] < labels["k2"].at[0]


def test_svg_command_matches_the_golden_file(tmp_path: pathlib.Path) -> None:
    target = tmp_path / "msd.svg"
    result = CliRunner().invoke(app, ["draw", "mass_spring_damper", "-o", str(target)])
    assert result.exit_code == 0, result.output
    golden = (ROOT / "tests" / "golden" / "mass_spring_damper.svg").read_text(encoding="utf-8")
    assert target.read_text(encoding="utf-8") == golden
    assert golden.startswith('<svg xmlns="http://www.w3.org/2000/svg" ')
    assert "<title>Mass-spring-damper with control and disturbance forces" in golden


def test_greek_is_unicode_in_svg_and_latex_in_tikz(tmp_path: pathlib.Path) -> None:
    runner = CliRunner()
    svg = runner.invoke(app, ["draw", "rotational"]).stdout
    assert (
        '<tspan font-style="italic">k</tspan><tspan font-size="75%" baseline-shift="sub">θ</tspan>'
        in svg
    )
    target = tmp_path / "rot.tex"
    assert runner.invoke(app, ["draw", "rotational", "-o", str(target)]).exit_code == 0
    tex = target.read_text(encoding="utf-8")
    assert tex.startswith("\\begin{tikzpicture}[x=1cm,y=1cm,line cap=round,line join=round]\n")
    assert "{$k_{\\theta}$};" in tex and "{$\\theta$};" in tex


@pytest.mark.parametrize(
    "name", ["mass_spring_damper", "dc_motor", "sallen_key_lowpass", "cart_pendulum"]
)
def test_tikz_document_compiles(name: str, tmp_path: pathlib.Path) -> None:
    if shutil.which("pdflatex") is None or shutil.which("kpsewhich") is None:
        pytest.skip("pdflatex is not installed")
    found = subprocess.run(["kpsewhich", "tikz.sty"], check=False, capture_output=True, text=True)
    if not found.stdout.strip():
        pytest.skip("TikZ is not installed (texlive-pictures)")
    (tmp_path / "figure.tex").write_text(tikz_document(scene_of(name)), encoding="utf-8")
    result = subprocess.run(
        ["pdflatex", "-halt-on-error", "-interaction=nonstopmode", "figure.tex"],
        check=False,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stdout[-2000:]


def test_png_is_written_when_matplotlib_is_installed(tmp_path: pathlib.Path) -> None:
    pytest.importorskip("matplotlib")
    target = tmp_path / "dc.png"
    result = CliRunner().invoke(app, ["draw", "dc_motor", "-o", str(target)])
    assert result.exit_code == 0, result.output
    data = target.read_bytes()
    assert data.startswith(b"\x89PNG\r\n\x1a\n")
    again = tmp_path / "again.png"
    CliRunner().invoke(app, ["draw", "dc_motor", "-o", str(again)])
    assert again.read_bytes() == data


def test_png_without_matplotlib_names_the_extra(monkeypatch, tmp_path: pathlib.Path) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    result = CliRunner().invoke(app, ["draw", "dc_motor", "-o", str(tmp_path / "dc.png")])
    assert result.exit_code == 2
    assert result.stderr == (
        "--output: error: a PNG drawing needs matplotlib: install modelgen[sim] "
        "(pip install 'modelgen[sim]'), or write .svg or .tex\n"
    )
    assert not (tmp_path / "dc.png").exists()


@pytest.mark.parametrize(
    "args, message",
    [
        (
            ["-o", "figure.pdf"],
            "--output: error: the figure is written as a .svg, .tex or .png file; give one of "
            "those extensions or --format\n",
        ),
        (["--format", "jpg"], "--format: error: --format is svg, tex or png, not 'jpg'\n"),
        (
            ["--format", "png"],
            "--format: error: a PNG cannot go to standard output; give a file with -o FILE.png\n",
        ),
    ],
)
def test_error_bad_figure_format(args: list[str], message: str, tmp_path: pathlib.Path) -> None:
    previous = os.getcwd()
    os.chdir(tmp_path)
    try:
        result = CliRunner().invoke(app, ["draw", "quarter_car", *args])
    finally:
        os.chdir(previous)
    assert result.exit_code == 2
    assert result.stderr == message
    assert result.stdout == ""
    assert list(tmp_path.iterdir()) == []


def test_error_draw_never_overwrites_its_spec(tmp_path: pathlib.Path) -> None:
    spec = tmp_path / "msd.svg"
    spec.write_text((MODELS / "mass_spring_damper.yaml").read_text(encoding="utf-8"))
    before = spec.read_bytes()
    result = CliRunner().invoke(app, ["draw", str(spec), "-o", str(spec)])
    assert result.exit_code == 2
    assert spec.read_bytes() == before


def test_same_bytes_across_hash_seeds() -> None:
    outputs = []
    for seed in ("1", "2"):
        run = subprocess.run(
            [sys.executable, "-m", "modelgen", "draw", "transformer_coupled", "--format", "tex"],
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONHASHSEED": seed},
            cwd=ROOT,
            check=True,
        )
        outputs.append(run.stdout)
    assert outputs[0] == outputs[1] and outputs[0].startswith("\\begin{tikzpicture}")


def test_a_chain_between_two_walls_has_a_wall_at_each_end(tmp_path: pathlib.Path) -> None:
    """The textbook's two masses between two walls: wall, k1, m1, k2, m2, k3 and b, wall."""
    spec = tmp_path / "walls.yaml"
    spec.write_text(
        "name: walls\nparameters:\n  m1: {}\n  m2: {}\n  k1: {}\n  k2: {}\n  k3: {}\n  b: {}\n"
        "inputs:\n  F: {}\ncoordinates:\n"
        "  x1: {body: mass 1, inertia: m1, positive: right}\n"
        "  x2: {body: mass 2, inertia: m2, positive: right}\n"
        "elements:\n"
        "  - {type: spring, k: k1, between: [x1, ground]}\n"
        "  - {type: spring, k: k2, between: [x1, x2]}\n"
        "  - {type: spring, k: k3, between: [x2, ground]}\n"
        "  - {type: damper, b: b, between: [x2, ground]}\n"
        "  - {type: force, value: F, on: x1}\n",
        encoding="utf-8",
    )
    scene = drawing(load_spec(str(spec)))
    xs = [label_at(scene, name)[0] for name in ("k1", "m1", "k2", "m2", "k3")]
    assert xs == sorted(xs)
    assert label_at(scene, "m1")[1] == label_at(scene, "m2")[1]  # one row
    walls = [
        s
        for s in scene.shapes
        if isinstance(s, Path) and s.width == 1.6 and abs(s.points[0][1] - s.points[-1][1]) > 1.5
    ]
    assert sorted(s.points[0][0] for s in walls) == [0.0, 10.2]
    # Both sides of m1 are taken: F is drawn beside it, still pointing right.
    force = label_at(scene, "F")
    assert force[1] < label_at(scene, "m1")[1]
    assert head_near(scene, force)[1] == pytest.approx((1.0, 0.0))
