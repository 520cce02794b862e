"""The sea (ch. V.B): dispersion and the encounter map, wave spectra, a realised irregular sea. No craft dynamics."""
