# Two commands on a fresh machine with only python3: `make run` and `make test`.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin

.PHONY: run test paper bench clean

$(BIN)/harness: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $@

run: $(BIN)/harness
	$(BIN)/harness run

paper: $(BIN)/harness
	$(BIN)/harness paper

bench: $(BIN)/harness
	$(BIN)/harness bench

# two processes, each test file in one of them (its module fixtures are made once)
test: $(BIN)/harness
	$(BIN)/python -m pytest -n 2 --dist loadfile

clean:
	rm -rf $(VENV)
