# The two commands of README.md:  `make run`  and  `make test`.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: setup run test bench bench-quick clean

setup: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --progress-bar on -c constraints.txt -e '.[test]'
	touch $(STAMP)

# The main job on a shipped default: the warehouse under field errors, three map-localized
# Care-O-bots detecting two dead-reckoning Rob@Works with the shipped learned detector, with and
# without cooperative localization: the per-robot table, coop.png, coop_none.gif / coop_ci.gif.
run: setup
	$(BIN)/fleetsim coop --scenario warehouse-mixed --detector learned --fusion none,ci --seeds 0 \
		--out runs/warehouse-mixed

test: setup
	$(BIN)/python -m pytest -q

bench: setup
	$(BIN)/fleetsim bench sim-speed --out benchmarks/results/sim-speed

# Every study in its quick configuration (CI runs it after the tests), into a scratch folder.
bench-quick: setup
	tmp=$$(mktemp -d) && FLEETSIM_BENCH_MODELS=$$tmp/models $(BIN)/fleetsim bench all --quick --out $$tmp --no-progress \
		&& cat $$tmp/suite.md && rm -rf $$tmp

clean:
	rm -rf $(VENV) runs
