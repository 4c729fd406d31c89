"""Table 3 in five domains: fluid and thermal analogues, with their units checked."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from typer.testing import CliRunner

from modelgen.analysis.analogy.analogue import analog, same_structure
from modelgen.analysis.terms import join_terms
from modelgen.analysis.units.consistency import check_units
from modelgen.api import build
from modelgen.expr.printer import SyntaxPrinter
from modelgen.spec.writer import spec_yaml

MODELS = Path(__file__).resolve().parent.parent / "models"


def equations(found) -> list[str]:  # type: ignore[no-untyped-def]
    printer = SyntaxPrinter(found.order_names, display=False)
    return [f"{join_terms(o.lhs, printer)} = {join_terms(o.rhs, printer)}" for o in found.odes]


def derived(path: str, target: str, tmp_path: Path):  # type: ignore[no-untyped-def]
    source = build(path)
    found = analog(source, target)
    out = tmp_path / f"{source.spec.name}_{target}.yaml"
    out.write_text(spec_yaml(found.spec), encoding="utf-8")
    return source, found, build(os.fspath(out)), os.fspath(out)


def bundled(name: str) -> str:
    return os.fspath(MODELS / f"{name}.yaml")


def test_msd_to_fluid_is_the_force_voltage_ode_in_volume(tmp_path: Path) -> None:
    source, found, twin, _ = derived(bundled("mass_spring_damper"), "fluid", tmp_path)
    assert equations(twin) == ["I*V'' + R*V' + V/C = u + d"]
    assert found.analogy == "force-voltage"
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    text = spec_yaml(found.spec)
    assert (
        '  I: {description: "fluid inertance (head units); I is the analogue of m", '
        'unit: "s^2/m^2"}\n' in text
    )
    assert '  u: {description: "applied control head", unit: m}\n' in text
    assert '  V: {description: "volume (analogue of q)", unit: "m^3"}\n' in text


def test_rc_to_thermal_is_the_same_network_in_element_variables(tmp_path: Path) -> None:
    source, found, twin, _ = derived(bundled("rc_lowpass"), "thermal", tmp_path)
    assert equations(twin) == ["R*C*T_C1' + T_C1 = v_in"]
    assert found.analogy == "effort-effort"
    assert found.compared is not None and equations(found.compared) == ["R*C*v_C1' + v_C1 = v_in"]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    text = spec_yaml(found.spec)
    assert "variables: element\nelements:\n" in text
    assert "  - {type: temperature_source, name: V1, value: v_in, between: [in, ground]}\n" in text
    assert "  - {type: thermal_resistance, name: R1, R: R, between: [in, out]}\n" in text
    assert "  - {type: thermal_capacitance, name: C1, C: C, between: [out, ground]}\n" in text
    assert '  v_out: {value: T_C1, description: "output temperature"}\n' in text
    assert '  v_in: {description: "input temperature", unit: K}\n' in text


def test_thermal_to_electrical(tmp_path: Path) -> None:
    source, found, twin, _ = derived(bundled("thermal_two_capacity"), "electrical", tmp_path)
    assert equations(twin) == [
        "C1*v_Cb1' + (1/R1 + 1/R12)*v_Cb1 - v_Cb2/R12 = q_h + T_a/R1",
        "C2*v_Cb2' + (1/R12 + 1/R2)*v_Cb2 - v_Cb1/R12 = T_a/R2",
    ]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    text = spec_yaml(found.spec)
    assert "  - {type: current_source, name: H, value: q_h, between: [ground, b1]}\n" in text
    assert '  q_h: {description: "heater power", unit: A}\n' in text
    assert '  q_loss: {value: i_R_1, description: "heat lost by body 1 to the ambient"}\n' in text


def test_two_tank_to_electrical_keeps_the_orifice_law_with_units(tmp_path: Path) -> None:
    source, found, twin, _ = derived(bundled("two_tank"), "electrical", tmp_path)
    assert equations(twin) == [
        "C1*v_T1' + a1*sqrt(g)*sqrt(2)*sqrt(v_T1 - v_T2) = q_in",
        "C2*v_T2' - a1*sqrt(g)*sqrt(2)*sqrt(v_T1 - v_T2) + a2*sqrt(g)*sqrt(2)*sqrt(v_T2) = 0",
    ]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    text = spec_yaml(found.spec)
    assert (
        '  a1: {description: "effective area of the orifice between the tanks", '
        'unit: "A*s/(m*V)^(1/2)"}\n' in text
    )
    assert '  C1: {description: "capacitance; C1 is the analogue of A1", unit: F}\n' in text


def test_fluid_network_to_electrical_and_back(tmp_path: Path) -> None:
    spec = tmp_path / "tank.yaml"
    spec.write_text(LEVEL, encoding="utf-8")
    source, _, twin, path = derived(os.fspath(spec), "electrical", tmp_path)
    assert equations(source) == ["A*h_T' + h_T/R = q_in"]
    assert equations(twin) == ["C*v_T' + v_T/R = q_in"]
    assert check_units(twin).verdict() == "units: consistent"
    back, again, twice, _ = derived(path, "fluid", tmp_path)
    # The tank's A comes back as C, the fluid capacitance's name in Table 3.
    assert equations(twice) == ["C*h_T' + h_T/R = q_in"]
    assert same_structure(back, twice, again)


@pytest.mark.parametrize("middle", ["electrical", "fluid"])
def test_thermal_round_trip_gives_back_its_equations(middle: str, tmp_path: Path) -> None:
    source, _, _, path = derived(bundled("thermal_two_capacity"), middle, tmp_path)
    _, _, back, _ = derived(path, "thermal", tmp_path)
    assert equations(back) == equations(source)
    assert equations(back) == [
        "C1*T_Cb1' + (1/R1 + 1/R12)*T_Cb1 - T_Cb2/R12 = q_h + T_a/R1",
        "C2*T_Cb2' + (1/R12 + 1/R2)*T_Cb2 - T_Cb1/R12 = T_a/R2",
    ]


def test_mechanical_round_trip_through_the_circuit(tmp_path: Path) -> None:
    source, _, _, path = derived(bundled("mass_spring_damper"), "electrical", tmp_path)
    _, _, back, _ = derived(path, "translational", tmp_path)
    assert equations(back) == equations(source) == ["m*q'' + b*q' + k*q = u + d"]


RESERVOIR = """\
name: reservoir_tank
description: "A tank filled from a reservoir through a long pipe (Palm §7.4)"
domain: fluid
parameters:
  A: {description: tank cross-section, unit: m^2}
  R: {description: laminar resistance of the pipe, unit: s/m^2}
  I: {description: inertance of the pipe, unit: s^2/m^2}
inputs:
  h_s: {description: head of the reservoir, unit: m}
elements:
  - {type: pressure_source, name: S, value: h_s, between: [s, ground]}
  - {type: laminar_resistance, name: Rp, R: R, between: [s, m]}
  - {type: inertance, name: Ip, I: I, between: [m, a]}
  - {type: tank, name: T, A: A, between: [a, ground]}
outputs:
  level: {value: h_T, description: level in the tank}
  inflow: {value: q_Rp, description: flow in the pipe}
"""


def test_fluid_series_loop_to_translational_through_the_circuit(tmp_path: Path) -> None:
    spec = tmp_path / "reservoir.yaml"
    spec.write_text(RESERVOIR, encoding="utf-8")
    source, found, twin, _ = derived(os.fspath(spec), "translational", tmp_path)
    assert equations(source) == ["A*h_T' - q_Ip = 0", "I*q_Ip' + R*q_Ip + h_T = h_s"]
    assert found.compared is not None
    assert equations(found.compared) == ["L*q1'' + R*q1' + q1/C = h_s"]
    assert equations(twin) == ["m*q'' + b*q' + k*q = h_s"]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    text = spec_yaml(found.spec)
    assert text.startswith(
        "# The translational analogue of reservoir_tank through its electrical analogue in loop "
        "charges (Lecture 2, Table 3: force-voltage analogy).\n"
        "# Written by 'modelgen analog'; A -> 1/k, R -> b, I -> m.\n"
    )
    assert '  k: {description: "spring stiffness; 1/k is the analogue of A", unit: "N/m"}\n' in text
    # The level is an effort: its analogue is the spring's force, not the displacement.
    assert '  level: {value: "k*q"}\n  inflow: {value: "q\'"}\n' in text


def test_element_variables_circuit_to_mechanics_is_in_charges(tmp_path: Path) -> None:
    _, _, _, path = derived(bundled("rc_lowpass"), "thermal", tmp_path)
    _, _, circuit, circuit_path = derived(path, "electrical", tmp_path)
    assert equations(circuit) == ["R*C*v_C1' + v_C1 = v_in"]
    source, found, twin, _ = derived(circuit_path, "translational", tmp_path)
    assert found.compared is not None and equations(found.compared) == ["R*q1' + q1/C = v_in"]
    assert equations(twin) == ["b*q' + k*q = v_in"]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"


LEVEL = """\
name: level
description: "A tank filled by a pump, drained through a laminar pipe (Ogata Example 4-1)"
domain: fluid
parameters:
  A: {description: tank cross-section, unit: m^2}
  R: {description: laminar resistance of the outlet, unit: s/m^2}
inputs:
  q_in: {description: inflow from the pump, unit: m^3/s}
elements:
  - {type: pump, name: P, value: q_in, between: [ground, a]}
  - {type: tank, name: T, A: A, between: [a, ground]}
  - {type: laminar_resistance, name: Ro, R: R, between: [a, ground]}
outputs:
  q_out: {value: q_Ro, description: outflow}
"""


def test_thermal_refuses_an_inertance(tmp_path: Path) -> None:
    from modelgen.analysis.analogy.table import AnalogyError

    spec = tmp_path / "pipe.yaml"
    text = LEVEL.replace(
        "  - {type: laminar_resistance, name: Ro, R: R, between: [a, ground]}\n",
        "  - {type: laminar_resistance, name: Ro, R: R, between: [a, b]}\n"
        "  - {type: inertance, name: Pi, I: I, between: [b, ground]}\n",
    ).replace("parameters:\n", "parameters:\n  I: {description: pipe inertance, unit: s^2/m^2}\n")
    spec.write_text(text, encoding="utf-8")
    with pytest.raises(AnalogyError) as caught:
        analog(build(os.fspath(spec)), "thermal")
    assert caught.value.message == (
        "the inertance I has no thermal analogue in Table 3: the thermal domain has no "
        "inertance (nothing stores the momentum of a heat flow)"
    )


def test_cli_table_and_the_analogy_named() -> None:
    from modelgen.cli import app

    result = CliRunner().invoke(app, ["analog", "--table"], catch_exceptions=False)
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert lines[2].split() == [
        "Mathematical",
        "role",
        "translational",
        "rotational",
        "electrical",
        "fluid",
        "thermal",
    ]
    assert " ".join(lines[8].split()) == (
        "Second-derivative coefficient (inertia) m [kg] J [kg*m^2] L [H] I [s^2/m^2] "
        "none (no inertance)"
    )
    assert " ".join(lines[10].split()) == (
        "Coordinate coefficient (store) k [N/m] k_θ [N*m/rad] 1/C (C [F]) 1/C (C [m^2]) "
        "1/C (C [J/K])"
    )
    missing = CliRunner().invoke(app, ["analog"], catch_exceptions=False)
    assert missing.exit_code == 2
    assert missing.stderr == (
        "SPEC: error: SPEC is missing: write 'modelgen analog SPEC --to DOMAIN', or "
        "'modelgen analog --table'\n"
    )


def test_cli_names_the_effort_effort_analogy(tmp_path: Path) -> None:
    from modelgen.cli import app

    target = os.fspath(tmp_path / "th.yaml")
    result = CliRunner().invoke(
        app, ["analog", bundled("rc_lowpass"), "--to", "thermal", "-o", target]
    )
    assert result.exit_code == 0
    assert result.stdout == (
        f"wrote {target}: the thermal analogue of rc_lowpass\n"
        "  (the thermal network has no charge variables: rc_lowpass is compared in element "
        "variables)\n"
        "  rc_lowpass: R C v_C1' + v_C1 = v_in\n"
        "  rc_lowpass_thermal: R C T_C1' + T_C1 = v_in\n"
        "same structure (Lecture 2, Table 3, effort-effort analogy: voltage -> temperature, "
        "current -> heat flow, charge -> heat): R -> R, C -> C\n"
    )


ROOM = """\
name: room
description: "A room with a heater and convective wall losses (Palm §7.3)"
domain: thermal
variables: node
parameters:
  C: {description: heat capacity of the air, unit: J/K}
  h_c: {description: convection coefficient, unit: W/(m^2*K)}
  A_w: {description: wall area, unit: m^2}
  R: {description: wall resistance, unit: K/W, value: "1/(h_c*A_w)"}
inputs:
  q_h: {description: heater power, unit: W}
disturbances:
  T_o: {description: outside temperature, unit: K}
elements:
  - {type: heat_source, name: H, value: q_h, between: [ground, room]}
  - {type: thermal_capacitance, name: Ca, C: C, between: [room, ground]}
  - {type: thermal_resistance, name: Rw, R: R, between: [room, out]}
  - {type: temperature_source, name: O, value: T_o, between: [out, ground]}
outputs:
  T: {value: T_room, description: room temperature}
"""


def test_a_defined_resistance_stays_one_parameter(tmp_path: Path) -> None:
    spec = tmp_path / "room.yaml"
    spec.write_text(ROOM, encoding="utf-8")
    source, found, twin, _ = derived(os.fspath(spec), "electrical", tmp_path)
    assert equations(source) == ["C*T_room' + h_c*A_w*T_room = q_h + h_c*A_w*T_o"]
    assert equations(twin) == ["C*v_room' + v_room/R = q_h + T_o/R"]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    text = spec_yaml(found.spec)
    # Only in the note: the convection coefficient and the wall area are thermal.
    assert "  h_c:" not in text and "  A_w:" not in text and text.count("h_c") == 2
    assert "  - \"R = 1/(A_w*h_c) in room is one parameter R here (A_w, h_c: of the source's " in (
        text
    )
    assert "  - {type: resistor, name: Rw, R: R, between: [room, out]}\n" in text
    assert "variables: node\n" in text


def test_a_defined_resistance_of_a_parameter_with_a_role_is_refused(tmp_path: Path) -> None:
    from modelgen.analysis.analogy.table import AnalogyError

    spec = tmp_path / "room.yaml"
    spec.write_text(
        ROOM.replace(
            "  - {type: temperature_source,",
            '  - {type: thermal_resistance, name: Rx, R: "2/h_c", between: [room, ground]}\n'
            "  - {type: temperature_source,",
        ),
        encoding="utf-8",
    )
    with pytest.raises(AnalogyError) as caught:
        analog(build(os.fspath(spec)), "electrical")
    assert caught.value.message == (
        "parameter 'R' is defined by h_c, which plays a role of its own; Table 3 maps one "
        "parameter per role: give it a number, or no value"
    )
    assert str(caught.value.location).endswith("room.yaml:9:3")


@pytest.mark.parametrize(
    ("name", "message"),
    [
        (
            "inverting_amplifier",
            "an opamp has no fluid analogue in Table 3 (only linear resistances, capacitances, "
            "inductances and independent sources have one)",
        ),
        (
            "transformer_coupled",
            "a mutual_inductance has no fluid analogue in Table 3 (only linear resistances, "
            "capacitances, inductances and independent sources have one)",
        ),
    ],
)
def test_active_and_coupling_elements_have_no_fluid_twin(name: str, message: str) -> None:
    from modelgen.analysis.analogy.table import AnalogyError

    with pytest.raises(AnalogyError) as caught:
        analog(build(bundled(name)), "fluid")
    assert caught.value.message == message


def test_two_tank_to_thermal_keeps_the_orifice_law(tmp_path: Path) -> None:
    source, found, twin, _ = derived(bundled("two_tank"), "thermal", tmp_path)
    assert equations(twin) == [
        "C1*T_T1' + a1*sqrt(g)*sqrt(2)*sqrt(T_T1 - T_T2) = q_in",
        "C2*T_T2' - a1*sqrt(g)*sqrt(2)*sqrt(T_T1 - T_T2) + a2*sqrt(g)*sqrt(2)*sqrt(T_T2) = 0",
    ]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
    assert '  q_in: {description: "inflow to tank 1", unit: W}\n' in spec_yaml(found.spec)


PRESSURE_TANK = """\
name: pressure_tank
description: "A tank whose capacitance is written as a product of parameters"
domain: fluid
parameters:
  A: {description: cross-section, unit: m^2}
  rho: {description: density, unit: kg/m^3}
  g: {description: gravity, unit: m/s^2}
  R: {description: outlet resistance, unit: s/m^2}
inputs:
  q_in: {description: inflow, unit: m^3/s}
elements:
  - {type: flow_source, name: Q, value: q_in, between: [ground, a]}
  - {type: tank, name: T, C: "A/(rho*g)", between: [a, ground]}
  - {type: laminar_resistance, name: Ro, R: R, between: [a, ground]}
outputs:
  h: {value: h_T, description: level}
"""


def test_a_product_of_parameters_in_a_role_is_refused(tmp_path: Path) -> None:
    from modelgen.analysis.analogy.table import AnalogyError

    spec = tmp_path / "tank.yaml"
    spec.write_text(PRESSURE_TANK, encoding="utf-8")
    with pytest.raises(AnalogyError) as caught:
        analog(build(os.fspath(spec)), "electrical")
    assert caught.value.message == (
        "the coefficient A/(g*rho) is a product of parameters (A, g, rho); Table 3 maps one "
        "parameter per role, and each would get the role's unit: declare one parameter whose "
        "value is A/(g*rho)"
    )
    assert str(caught.value.location).endswith("tank.yaml:13:5")


@pytest.mark.parametrize(
    ("target", "expected"),
    [
        ("electrical", "L*q_e1'' + q_e1/(C1*C2*(1/C1 + 1/C2)) = u"),
        ("fluid", "I*V1'' + V1/(C1*C2*(1/C1 + 1/C2)) = u"),
    ],
)
def test_a_massless_junction_is_no_coordinate_of_the_analogue(
    target: str, expected: str, tmp_path: Path
) -> None:
    source, found, twin, _ = derived(bundled("springs_in_series"), target, tmp_path)
    assert equations(twin) == [expected]
    assert [name for name, _ in found.spec.coordinates] == [
        "q_e1" if target == "electrical" else "V1"
    ]
    assert same_structure(source, twin, found)
    assert check_units(twin).verdict() == "units: consistent"
