# Jupyter Book 1.x configuration. The chapters are notebooks executed by papermill
# (`xr3 studies run`) into book/chapters/; the book build never executes them.
title: "The XR-3 study book"
author: "after L. F. McIntyre, NPS thesis, 1977"
copyright: "2026"
only_build_toc_files: true

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath

html:
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true

sphinx:
  local_extensions:
    offline_mathjax: _ext
  config:
    html_show_copyright: false
