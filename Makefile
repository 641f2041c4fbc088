# saytree: `make demo` runs the demonstration, `make test` runs the checks. Both create .venv.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint typecheck pytest bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[dev,robots]"
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/saytree demo

test: $(STAMP) lint typecheck pytest

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/pytest -q -n auto

# Writes benchmarks/results/<name>.json (with date, load and cores), then the ratios to the committed ones.
bench: $(STAMP)
	$(BIN)/python benchmarks/run.py
	$(BIN)/python benchmarks/compare.py

clean:
	rm -rf $(VENV) saytree-out .pytest_cache .mypy_cache .ruff_cache
