# The documentation site: the Markdown pages of docs/ as they are, and the Python API reference
# generated from the docstrings (mkdocstrings, static analysis by griffe).
# Built by the test suite (tests/test_docs_site.py) with `mkdocs build --strict`:
#   python -m mkdocs build --strict        # writes site/
#   python -m mkdocs serve                 # live preview at http://127.0.0.1:8000
site_name: slipbeam
site_description: Nonlinear analysis of steel-concrete composite beams in partial interaction (slip and uplift)
docs_dir: docs
site_dir: site
use_directory_urls: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

nav:
  - Home: index.md
  - Getting started: tutorial.md
  - How-tos:
      - Continuous beam: howto/continuous-beam.md
      - Stud layout: howto/stud-layout.md
      - Connector models: howto/connector-models.md
      - Solution control: howto/solution-control.md
      - Dead and live loads: howto/dead-load.md
      - Construction stages: howto/construction-stages.md
      - Creep and shrinkage: howto/long-term.md
  - User guide:
      - Python builder: builder.md
      - Rolled sections: sections.md
      - Design checks: design.md
      - Sweeps and Monte Carlo: sweeps.md
      - Output folders: output-folders.md
      - Cross-check in OpenSees: opensees.md
  - Reference:
      - Model file: model-file.md
      - Model-file reference (generated): reference.md
      - Python API: api.md
  - Background:
      - Theory: theory.md
      - Formulation: formulation.md
      - Architecture: architecture.md
  - Verification and validation:
      - Verification: verification.md
      - Validation report (generated): validation.md
      - Validation suite: validation-suite.md
      - Validation study files: validation-studies.md
      - Viest et al. (1952): validation-viest.md
  - Performance: performance.md
  - Dependencies: dependencies.md

# Every page must be in the nav, and every link and anchor must resolve: each of these is a
# warning, so `--strict` fails on it (the defaults would only log them as INFO).
# The generated figures and data (docs/validation/, docs/validation-viest/, docs/performance/)
# are not pages and are copied as they are, linked from the pages that show them.
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn

markdown_extensions:
  # GitHub's heading anchors (lower case, punctuation dropped, each space a hyphen), which the
  # pages' links are written for (docs/reference.md's are generated so): the same links work
  # on GitHub and on the site. Python-Markdown's default would merge the "--" of "type = x".
  - toc:
      permalink: true
      slugify: !!python/object/apply:pymdownx.slugs.slugify
        kwds:
          case: lower
  - tables
  - admonition
  # fenced code blocks highlighted by Pygments (and inline code with #!lang)
  - pymdownx.superfences
  - pymdownx.highlight:
      anchor_linenums: true
  - pymdownx.inlinehilite
  - pymdownx.arithmatex:
      generic: true

# The maths of theory.md and model-file.md ($...$ and $$...$$), written out by arithmatex and
# typeset in the browser by MathJax (configured by docs/javascripts/mathjax.js).
extra_javascript:
  - javascripts/mathjax.js
  - https://unpkg.com/mathjax@3/es5/tex-mml-chtml.js

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: numpy
            show_source: false
            show_if_no_docstring: true
            heading_level: 3  # under the h2 sections of docs/api.md
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            # a module's members in the order of its __all__, a class's in the order of the source
            members_order: [__all__, source]
            filters: ["!^_"]
            merge_init_into_class: true
            separate_signature: true
            show_signature_annotations: true
