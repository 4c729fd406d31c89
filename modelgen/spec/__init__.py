"""Spec loading: YAML text to a validated, located Spec."""

from modelgen.spec.load import load_spec
from modelgen.spec.model import Coordinate, GivenEquation, Output, Parameter, Signal, Spec

__all__ = ["Coordinate", "GivenEquation", "Output", "Parameter", "Signal", "Spec", "load_spec"]
