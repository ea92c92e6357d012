# pre-commit install; then each commit runs what CI runs before the tests (.ci/run).
# The hooks are local, so they use the versions the dev extra installed (pip install -e ".[dev]").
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
        entry: mypy springworm_sim
        language: system
        types: [python]
        pass_filenames: false
      - id: lint-imports
        name: import-linter (layer contracts)
        entry: lint-imports
        language: system
        types: [python]
        pass_filenames: false
