format: jb-book
root: intro
parts:
  - caption: The operating point and the time domain (ch. II–IV)
    chapters:
      - file: chapters/trim_table
      - file: chapters/time_validation
  - caption: The frequency domain (ch. V–VI)
    chapters:
      - file: chapters/bode_ahead
      - file: chapters/wavelength_nulls
      - file: chapters/bode_cross
      - file: chapters/bode_following
      - file: chapters/pitch_spectra
  - caption: Beyond the thesis (listing 3, ch. V.E, VII.B)
    chapters:
      - file: chapters/root_locus
      - file: chapters/describing_function
  - caption: Reference
    chapters:
      - file: chapters/claims
      - file: chapters/figure_index
      - file: reading_the_source
