"""Coverage-guided fuzzing of the spec loader (bytes -> YAML tree -> Spec) with atheris.

    python tests/fuzz/fuzz_loader.py -max_total_time=600 -timeout=10 tests/fuzz/corpus/loader models

Seeded from the bundled models. Any exception other than a ModelgenError, or any input slower
than FUZZ_SLOW_SECONDS, is a crash. With FUZZ_DERIVE=1, a spec that loads is also derived and
analysed (under modelgen.limits, so only real defects, not slow algebra, stop the run).
"""

from __future__ import annotations

import os
import sys

import atheris
import sympy  # noqa: F401  (loaded uninstrumented: coverage of sympy would slow every run)
import yaml  # noqa: F401

# Coverage feedback from modelgen's own code only.
with atheris.instrument_imports(include=["modelgen"]):
    import common

    from modelgen import limits
    from modelgen.analysis.model import analyse
    from modelgen.laws import derive as derive_law
    from modelgen.laws import kirchhoff  # noqa: F401  (imported by derive on first use)
    from modelgen.spec import yamltree
    from modelgen.spec.load import load_spec_tree

DERIVE = os.environ.get("FUZZ_DERIVE") == "1"


def derive(spec: object) -> None:
    with limits.time_limit(common.SLOW_SECONDS, "the fuzzed spec"):
        analyse(derive_law(spec))  # type: ignore[arg-type]


def one_input(data: bytes) -> None:
    def run() -> None:
        tree = yamltree.load_tree(yamltree.decode(data, "fuzz.yaml"), "fuzz.yaml")
        spec = load_spec_tree(tree, "fuzz.yaml")
        if DERIVE:
            derive(spec)

    limit = common.SLOW_SECONDS * (2 if DERIVE else 1)
    common.check_fast(run, limit, repr(data[:200]))


def main() -> None:
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
