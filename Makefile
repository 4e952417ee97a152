# Two entry points: `make run` (the TUI on a default scene) and `make test` (fast tier).
# Both go through `make setup`, which builds .venv once and then only when pyproject.toml changes.
PY := .venv/bin/python
STAMP := .venv/.installed

.PHONY: setup run test test-slow lint clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	@test -x $(PY) || python3.11 -m venv .venv
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	@command -v tmux >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 \
	    && apt-get update -qq >/dev/null && apt-get install -y -qq tmux >/dev/null; } \
	    || echo "setup: tmux is missing (the real-terminal TUI tests skip without it): apt-get install tmux"
	@touch $(STAMP)

run: setup
	.venv/bin/robochat

test: setup
	$(PY) -m pytest -q

test-slow: setup
	$(PY) -m pytest -q -m slow

lint: setup
	.venv/bin/ruff check .

clean:
	rm -rf .venv build *.egg-info
