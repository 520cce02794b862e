"""The craft in the time domain (ch. IV.C and beyond): step and wave runs, the batched ensemble, fixed-step runs in an irregular sea."""
