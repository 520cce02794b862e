format: jb-book
root: intro
parts:
  - caption: The thesis, chapter by chapter
    chapters:
      - file: chapters/trim_table
      - file: chapters/time_validation
  - caption: Notes
    chapters:
      - file: reading_the_source
