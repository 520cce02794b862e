"""The chapters of the book, one module per study (see ``xr3model.study.registry``)."""
