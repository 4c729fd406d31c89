"""Analogies of Lecture 2, Table 3: the analogue spec derives to the same structure."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from typer.testing import CliRunner

from modelgen.analysis.analogy.analogue import analog, same_structure
from modelgen.analysis.analogy.table import AnalogyError
from modelgen.analysis.terms import join_terms
from modelgen.analysis.units.consistency import check_units
from modelgen.api import build
from modelgen.expr.printer import SyntaxPrinter
from modelgen.spec.writer import spec_yaml

MODELS = Path(__file__).resolve().parent.parent / "models"


def model(name: str):  # type: ignore[no-untyped-def]
    return build(os.fspath(MODELS / f"{name}.yaml"))


def cli(*args: str):  # type: ignore[no-untyped-def]
    from modelgen.cli import app

    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def equations(found) -> list[str]:  # type: ignore[no-untyped-def]
    printer = SyntaxPrinter(found.order_names, display=False)
    return [f"{join_terms(o.lhs, printer)} = {join_terms(o.rhs, printer)}" for o in found.odes]


def derived_analogue(name: str, target: str, tmp_path: Path):  # type: ignore[no-untyped-def]
    source = model(name)
    found = analog(source, target)
    path = tmp_path / f"{name}_{target}.yaml"
    path.write_text(spec_yaml(found.spec), encoding="utf-8")
    return source, found, build(os.fspath(path))


def test_msd_to_series_rlc(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("mass_spring_damper", "electrical", tmp_path)
    assert equations(twin) == ["L*q_e'' + R*q_e' + q_e/C = u + d"]
    assert same_structure(source, twin, found)
    assert found.names == {"m": "L", "b": "R", "k": "C", "q": "q_e"}
    assert '  C: {description: "capacitance; 1/C is the analogue of k", unit: F}\n' in (
        spec_yaml(found.spec)
    )
    assert check_units(twin).verdict() == "units: consistent"


CIRCUITS = (MODELS / "rlc_series.yaml").exists()


@pytest.mark.skipif(not CIRCUITS, reason="the circuit models are not bundled")
def test_msd_becomes_the_series_circuit_of_table_3(tmp_path: Path) -> None:
    _, found, twin = derived_analogue("mass_spring_damper", "electrical", tmp_path)
    assert "  - {type: inductor, name: L1, L: L, between: [n3, n4]}\n" in spec_yaml(found.spec)
    assert twin.derivation.law != "given equations"
    rlc = model("rlc_series")
    assert equations(rlc) == ["L*q_e'' + R*q_e' + q_e/C = v"]
    assert [o.lhs for o in rlc.odes] == [o.lhs for o in twin.odes]


@pytest.mark.skipif(not CIRCUITS, reason="the circuit models are not bundled")
@pytest.mark.parametrize(
    ("name", "target", "expected"),
    [
        ("rlc_series", "translational", ["m*q'' + b*q' + k*q = v"]),
        ("rlc_series", "rotational", ["J*theta'' + b_theta*theta' + k_theta*theta = v"]),
        ("rl_series", "translational", ["m*v_q' + b*v_q = v"]),
        ("rc_lowpass", "translational", ["b*q' + k*q = v_in"]),
    ],
)
def test_circuits_to_mechanics(name: str, target: str, expected: list[str], tmp_path: Path) -> None:
    source, found, twin = derived_analogue(name, target, tmp_path)
    assert equations(twin) == expected
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"


@pytest.mark.skipif(not CIRCUITS, reason="the circuit models are not bundled")
def test_two_meshes_keep_their_equations(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("two_mesh", "translational", tmp_path)
    assert "equations:\n" in spec_yaml(found.spec)
    assert same_structure(source, twin, found)


def test_msd_to_rotational_is_eq_15(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("mass_spring_damper", "rotational", tmp_path)
    assert equations(twin) == ["J*theta'' + b_theta*theta' + k_theta*theta = u + d"]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"


def test_rotational_to_translational_and_electrical(tmp_path: Path) -> None:
    for target, expected in (
        ("translational", "m*q'' + b*q' + k*q = tau"),
        ("electrical", "L*q_e'' + R*q_e' + q_e/C = tau"),
    ):
        source, found, twin = derived_analogue("rotational", target, tmp_path)
        assert equations(twin) == [expected]
        assert same_structure(source, twin, found)
        assert check_units(twin).consistent


def test_two_bodies_to_two_meshes(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("two_inertia_shaft", "electrical", tmp_path)
    assert equations(twin) == [
        "L1*q_e1'' + (R + R1)*q_e1' - R*q_e2' + q_e1/C - q_e2/C = tau",
        "L2*q_e2'' + (R + R2)*q_e2' - R*q_e1' + q_e2/C - q_e1/C = -tau_l",
    ]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"


def test_velocity_model_becomes_a_current(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("cruise_control", "electrical", tmp_path)
    assert twin.derivation.unknowns == ("i",)
    assert same_structure(source, twin, found)
    _, found, twin = derived_analogue("cruise_control", "rotational", tmp_path)
    assert twin.classification.order == 1


def test_quarter_car_rotational_keeps_the_prescribed_motion(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("quarter_car", "rotational", tmp_path)
    assert same_structure(source, twin, found)
    assert '  y_r: {description: "road height under the tire", unit: rad}\n' in spec_yaml(
        found.spec
    )


def test_time_varying_parameters_stay_time_varying(tmp_path: Path) -> None:
    source, found, twin = derived_analogue("time_varying_msd", "electrical", tmp_path)
    assert not twin.classification.time_invariant
    assert same_structure(source, twin, found)


def test_yaml_is_deterministic() -> None:
    source = model("mass_spring_damper")
    assert spec_yaml(analog(source, "electrical").spec) == spec_yaml(
        analog(model("mass_spring_damper"), "electrical").spec
    )
    assert spec_yaml(analog(source, "rotational").spec).startswith(
        "# The rotational analogue of mass_spring_damper (Lecture 2, Table 3: force-voltage "
        "analogy).\n# Written by 'modelgen analog'; m -> J, b -> b_theta, k -> k_theta.\n"
        "name: mass_spring_damper_rotational\n"
    )


@pytest.mark.parametrize(
    ("name", "target", "message"),
    [
        (
            "mass_spring_damper",
            "translational",
            ("the model is already translational; choose another domain"),
        ),
        (
            "pendulum",
            "electrical",
            (
                "parameter 'm' has no electrical analogue in Table 3 (only "
                "inertias, dampers and springs do)"
            ),
        ),
        (
            "hanging_mass",
            "rotational",
            (
                "a weight has no rotational analogue in Table 3 (a gravity "
                "torque depends on the geometry: write it as a torque)"
            ),
        ),
        (
            "quarter_car",
            "electrical",
            ("a prescribed motion has no analogue in the force-voltage series circuit"),
        ),
        (
            "first_order",
            "electrical",
            (
                "an analogue is made from a translational, rotational or "
                "series-circuit model of elements, or a fluid or thermal network (Table 3); this "
                "spec has no elements (it gives its equations directly)"
            ),
        ),
        (
            "mass_spring_damper",
            "acoustic",
            (
                "the target domain must be one of translational, rotational, electrical, fluid, "
                "thermal, not 'acoustic'"
            ),
        ),
        (
            "mass_spring_damper",
            "thermal",
            (
                "the mass m has no thermal analogue in Table 3: the thermal domain has no "
                "inertance (nothing stores the momentum of a heat flow), so a second-order "
                "mechanical system has none"
            ),
        ),
        (
            "rlc_series",
            "thermal",
            (
                "the inductance L has no thermal analogue in Table 3: the thermal domain has no "
                "inertance (nothing stores the momentum of a heat flow)"
            ),
        ),
        (
            "pendulum",
            "translational",
            (
                "the term -g*l*m*sin(theta) has no translational analogue: sin(theta) needs a "
                "dimensionless argument, and the angle (rad) becomes a displacement (m); Table 3 "
                "maps linear elements, so the analogue would be dimensionally meaningless"
            ),
        ),
        (
            "two_tank",
            "translational",
            (
                "a flow_source has no mechanical analogue in the force-voltage analogy of Table 3 "
                "(only linear laminar resistances, inertances, tanks and pressure sources do)"
            ),
        ),
    ],
)
def test_error_analogues(name: str, target: str, message: str) -> None:
    with pytest.raises(AnalogyError) as caught:
        analog(model(name), target)
    assert caught.value.message == message


def test_cli_analog(tmp_path: Path) -> None:
    target = os.fspath(tmp_path / "rlc.yaml")
    result = cli(
        "analog", os.fspath(MODELS / "mass_spring_damper.yaml"), "--to", "electrical", "-o", target
    )
    assert result.exit_code == 0
    assert result.stdout == (
        f"wrote {target}: the electrical analogue of mass_spring_damper\n"
        "  mass_spring_damper: m q'' + b q' + k q = u + d\n"
        "  mass_spring_damper_electrical: L q_e'' + R q_e' + q_e/C = u + d\n"
        "same structure (Lecture 2, Table 3, force-voltage analogy): m -> L, b -> R, k -> 1/C\n"
    )
    derived = cli("derive", target, "--plain")
    assert derived.exit_code == 0 and "    L q_e'' + R q_e' + q_e/C = u + d\n" in derived.stdout
    printed = cli("analog", os.fspath(MODELS / "mass_spring_damper.yaml"), "--to", "rotational")
    assert printed.stdout == spec_yaml(analog(model("mass_spring_damper"), "rotational").spec)


@pytest.mark.skipif(not CIRCUITS, reason="the circuit models are not bundled")
def test_error_current_source_has_no_twin() -> None:
    with pytest.raises(AnalogyError) as caught:
        analog(model("rlc_parallel"), "translational")
    assert caught.value.message == (
        "a current_source has no mechanical analogue in the force-voltage analogy of Table 3 "
        "(only linear R, L, C and voltage sources do)"
    )
