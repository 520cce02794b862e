format: jb-book
root: intro
parts:
  - caption: The operating point and the time domain (ch. II–IV)
    numbered: true
    chapters:
      - file: chapters/trim_table
      - file: chapters/time_validation
  - caption: The frequency domain (ch. V–VI)
    numbered: true
    chapters:
      - file: chapters/bode_ahead
      - file: chapters/wavelength_nulls
      - file: chapters/bode_cross
      - file: chapters/bode_following
      - file: chapters/pitch_spectra
  - caption: Beyond the thesis (listing 3, ch. V.E, VII.B)
    numbered: true
    chapters:
      - file: chapters/root_locus
      - file: chapters/describing_function
      - file: chapters/locking_atlas
  - caption: Irregular seas and the sea trial (ch. I, V.E.1, VI, VII)
    numbered: true
    chapters:
      - file: chapters/cushion_waves
      - file: chapters/irregular_seas
      - file: chapters/irregular_nonlinear
      - file: chapters/sea_trial
  - caption: Ride control (ch. VII.B)
    numbered: true
    chapters:
      - file: chapters/ride_control
  - caption: Reference
    chapters:
      - file: chapters/claims
      - file: chapters/figure_index
      - file: reading_the_source
      - file: ocr_repairs
  - caption: Developing
    chapters:
      - file: developing
