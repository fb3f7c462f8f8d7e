# Two commands for a newcomer: `make demo` and `make test`. Both build .venv from scratch.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
export MPLBACKEND := Agg

.PHONY: demo test bench docs lint clean aot wheel wheels

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(VENV)/.installed $(VENV)/.installed-docs $@

$(VENV)/.installed-docs: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[docs]'
	touch $(VENV)/.installed $@

# the ahead-of-time compiled kernels for this CPU (docs/kernels.md): 40-80 s once, after an
# install and after a kernel source changes; a no-op when the module is current
AOT_BUILD := $(BIN)/python -m genevakit._aot_build

aot: $(VENV)/.installed
	$(AOT_BUILD)

demo: $(VENV)/.installed
	$(AOT_BUILD)
	$(BIN)/genevakit design examples/paper_packinghouse.toml --out out/paper
	$(BIN)/genevakit compare examples/paper_packinghouse.toml --out out/paper
	$(BIN)/genevakit cad examples/paper_packinghouse.toml --out out/paper/cad

test: $(VENV)/.installed-test
	$(AOT_BUILD)
	@# the browser tests drive Debian's chromium (Playwright never downloads a browser here)
	command -v chromium >/dev/null || (apt-get update && apt-get install -y chromium)
	@# the report's print tests render the PDF's pages with poppler (pdftoppm, pdftotext)
	command -v pdftoppm >/dev/null || (apt-get update && apt-get install -y poppler-utils)
	$(BIN)/ruff check src tests benchmarks docs
	$(BIN)/mypy
	$(BIN)/lint-imports
	$(BIN)/interrogate src/genevakit
	$(BIN)/python -m pytest -q
	$(MAKE) docs

# the documentation site, examples executed, warnings as errors: docs/_build/html/index.html
docs: $(VENV)/.installed-docs
	$(AOT_BUILD)
	$(BIN)/sphinx-build -W --keep-going -q -b html docs docs/_build/html

# the test extra brings the peer (Exudyn) the comparison benchmark runs against
bench: $(VENV)/.installed-test
	$(AOT_BUILD)
	$(BIN)/python benchmarks/run.py

# a wheel of this Python with the compiled kernels (x86-64-v2, docs/kernels.md): dist/
wheel: | $(BIN)/python
	rm -rf build  # setuptools would keep files a previous build copied
	$(BIN)/python -m pip wheel --no-deps -w dist .

# the wheel of every CPython >= 3.11 here, each installed into a fresh venv and run (CI)
wheels:
	.ci/wheels

clean:
	rm -rf $(VENV) out docs/_build docs/auto_examples docs/api/generated build dist .pytest_cache .mypy_cache .ruff_cache src/genevakit/_aot_kernels.*
