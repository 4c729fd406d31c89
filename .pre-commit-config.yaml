# The checks .ci/run makes, before each commit: `pip install pre-commit && pre-commit install`.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check --fix
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: ruff format
        language: system
        types: [python]
      - id: mypy
        name: mypy
        entry: mypy modelgen
        language: system
        pass_filenames: false
        types: [python]
      - id: lint-imports
        name: the layer contract (import-linter)
        entry: lint-imports
        language: system
        pass_filenames: false
        types: [python]
