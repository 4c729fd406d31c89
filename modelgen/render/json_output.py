"""The model as JSON (keys documented in docs/json.md); every expression in syntax form."""

from __future__ import annotations

from typing import Any

from modelgen.analysis.model import Model
from modelgen.analysis.statespace import Matrix
from modelgen.jsontext import dumps
from modelgen.render.energy import energy_json, inversion_json
from modelgen.render.equations import ModelPrinter
from modelgen.render.reasons import printed_reasons

SPARSE_LIMIT = 2500  # matrices with more entries than this are written as nonzero triples


def matrix_json(matrix: Matrix, show: ModelPrinter) -> Any:
    if matrix.rows * matrix.cols <= SPARSE_LIMIT:
        return show.matrix_rows(matrix)
    nonzeros = [[i, j, show.expr(value)] for (i, j), value in sorted(matrix.entries.items())]
    return {"shape": [matrix.rows, matrix.cols], "nonzeros": nonzeros}


def model_dict(model: Model) -> dict[str, Any]:
    show = ModelPrinter(model, display=False)
    spec = model.spec
    derivation = model.derivation
    classification = model.classification
    _, reasons = printed_reasons(classification, model.order_names, display=False)
    form = model.state_space

    def quantity(q: Any) -> dict[str, Any]:
        return {"name": q.name, "description": q.description, "unit": q.unit}

    equations = []
    for ode in model.odes:
        lhs, rhs = show.ode(ode)
        equations.append({"unknown": ode.unknown, "lhs": lhs, "rhs": rhs, "order": ode.order})
    balances = []
    for balance in derivation.balances:
        balances.append(
            {
                "coordinate": balance.coordinate,
                "body": balance.body,
                "law": balance.law,
                "quantity": balance.quantity,
                "forces": [
                    {
                        "label": f.label,
                        "value": show.expr(f.value),
                        "element": f.element,
                        **({"reason": f.reason} if f.reason else {}),
                    }
                    for f in balance.forces
                ],
                "inertia_term": show.expr(balance.inertia_term),
            }
        )
    matrices = form.matrices
    state_space = {
        "states": [{"name": s.name, "meaning": s.meaning.name} for s in form.states],
        "inputs": [s.name for s in form.inputs],
        "disturbances": [s.name for s in form.disturbances],
        "outputs": list(form.outputs),
        "f": [show.terms(f) for f in form.f_terms],
        "h": [show.terms(h) for h in form.h_terms],
        **{
            name: (matrix_json(matrices[name], show) if matrices else None)
            for name in ("A", "B", "E", "C", "D", "F")
        },
        "constant": [show.expr(k) for k in form.constant] if form.constant else None,
        **(
            {"inversion": inversion_json(form.inversion, show.expr)}
            if form.inversion is not None
            else {}
        ),
    }
    return {
        "model": {
            "name": spec.name,
            "description": spec.description,
            "domain": spec.domain,
            "objective": spec.objective,
            "boundary": {"includes": list(spec.includes), "excludes": list(spec.excludes)},
            "assumptions": list(spec.assumptions),
        },
        "quantities": {
            "parameters": [
                {
                    **quantity(p),
                    "symbol": show.expr(p.symbol),
                    "time_varying": p.time_varying,
                    "value": p.value,
                    "definition": show.expr(p.definition) if p.definition is not None else None,
                }
                for p in spec.parameters
            ],
            "inputs": [quantity(s) for s in spec.inputs],
            "disturbances": [quantity(s) for s in spec.disturbances],
            "references": [{**quantity(s), "tracks": s.tracks} for s in spec.references],
            "outputs": [
                {"name": o.name, "value": show.expr(o.expr), "description": o.description}
                for o in spec.outputs
            ],
        },
        "coordinates": [
            {
                "name": c.name,
                "body": c.body,
                "description": c.description,
                "positive": c.positive,
                "unit": c.unit,
                "domain": c.domain,
                "inertia": show.expr(c.inertia) if c.inertia is not None else None,
                # Only where a sign convention needs saying (a sense opposite its line's).
                **(
                    {"convention": derivation.conventions[c.name]}
                    if c.name in derivation.conventions
                    else {}
                ),
            }
            for c in spec.coordinates
        ],
        "derivation": {
            "law": derivation.law,
            "unknowns": list(derivation.unknowns),
            "balances": balances,
            "notes": list(derivation.notes),
            **(
                {"energy": energy_json(derivation.energy, show.expr)}
                if derivation.energy is not None
                else {}
            ),
        },
        "equations": equations,
        "classification": {
            "order": classification.order,
            "orders": list(classification.orders),
            "initial_conditions": list(classification.initial_conditions),
            "linear": classification.linear,
            "smooth": classification.smooth,
            "time_invariant": classification.time_invariant,
            "lti": classification.lti,
            "constant_forcing": [show.expr(f) for f in classification.forcing],
            "summary": classification.summary(),
            "reasons": dict(sorted(reasons.items())),
        },
        "state_space": state_space,
    }


def derive_json(model: Model) -> str:
    return dumps(model_dict(model))


def classify_json(model: Model) -> str:
    data = model_dict(model)
    return dumps({key: data[key] for key in ("model", "equations", "classification")})


def state_json(model: Model) -> str:
    data = model_dict(model)
    return dumps({key: data[key] for key in ("model", "equations", "state_space")})
