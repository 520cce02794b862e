# Jupyter Book 1.x configuration. The chapters are notebooks executed by papermill
# (`xr3 studies run`) into book/chapters/; the book build never executes them.
title: "The XR-3 study book"
author: "the xr3model project"
copyright: "2026"
only_build_toc_files: true
# Never read a run's scratch copy of a chapter, `chapters/.<study>.<pid>.<random>.partial.ipynb` while it is being
# copied (xr3model.pipeline.runner._publish renames it into place at once), nor any other hidden file (a failure
# marker `.<study>.failed`, a write check `.xr3-write-check-*`): a build starting during another run's final copy
# would read a half-written notebook and fail, even outside the table of contents.
exclude_patterns:
  - "**.partial.ipynb"
  - ".*"
  - "**/.*"

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath

html:
  favicon: _static/favicon.svg
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true
  extra_footer: >-
    An executable reproduction of L. F. McIntyre, <em>Investigation of a linear, two-degree-of-freedom simulation
    of the XR-3 Captured Air Bubble craft in the frequency domain</em>, NPS thesis, 1977.

sphinx:
  local_extensions:
    offline_mathjax: _ext       # equations typeset to SVG at build time: no MathJax in the pages
    light_pages: _ext           # inline icons, no Thebe, no source maps, each notebook once
    verdict_first: _ext         # each chapter's verdict box moved under its title
    figure_thumbs: _ext         # a small picture of each figure in the figure index
    prose_search: _ext          # the search indexes the prose, not the code cells and their outputs
  config:
    html_show_copyright: false
    html_use_index: false       # no general index page: the book has no index entries, it would be empty
    html_copy_source: false     # the executed notebooks are offered once, as each chapter's download
    numfig: true
    numfig_secnum_depth: 1      # Figure 3.2: the second figure of chapter 3
    numfig_format:
      figure: "Figure %s."
      table: "Table %s."
      code-block: "Listing %s."
      section: "Section %s"
