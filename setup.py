"""Build hook: the bundled models and docs go into the wheel as package data.

The repository's ``models/`` and ``docs/`` stay where tests, README and docs name them (the one
source of truth); building a wheel copies them to ``modelgen/models/`` and ``modelgen/docs/``,
where ``modelgen.bundled`` finds them with ``importlib.resources``. An editable install reads
them from the checkout instead, so nothing is copied then.
"""

from __future__ import annotations

import os

from setuptools import setup
from setuptools.command.build_py import build_py

BUNDLED = ("models", "docs")


class BuildWithBundled(build_py):
    def run(self) -> None:
        super().run()
        if self.editable_mode:
            return
        root = os.path.dirname(os.path.abspath(__file__))
        for folder in BUNDLED:
            self.copy_tree(
                os.path.join(root, folder), os.path.join(self.build_lib, "modelgen", folder)
            )


setup(cmdclass={"build_py": BuildWithBundled})
