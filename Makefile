# Two commands a user needs: `make reproduce` and `make test`. Both set themselves up.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup test reproduce lint clean

setup: $(STAMP)

# Reinstall only when the dependency pins change. setuptools announces every editable install with
# an informational "Editable installation." notice (a warning class, no problem to act on): it is
# silenced by its message, and every other warning still shows.
# The pinned engines publish wheels for Python 3.11: say so in one line instead of failing later
# in pip with another interpreter (set PYTHON=python3.11 when `python3` is another version).
$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' \
		|| { echo "suctionbench needs Python 3.11: $(PYTHON) is $$($(PYTHON) -V 2>&1); run e.g. make PYTHON=python3.11" >&2; exit 2; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	PYTHONWARNINGS="ignore:Editable installation" $(BIN)/python -m pip install --quiet -e '.[dev]'
	$(BIN)/python -m pip check
	touch $(STAMP)

lint: setup
	$(BIN)/ruff check .

# The suite in one worker process per core (at most 8): a test file stays in one worker
# (--dist loadfile), so its module fixtures are built once.
test: setup lint
	$(BIN)/pytest -q -n auto --maxprocesses 8 --dist loadfile

reproduce: setup
	$(BIN)/suctionbench reproduce --profile quick

clean:
	rm -rf $(VENV) hand_description/build .pytest_cache .ruff_cache
