"""Floor 3, analysis: filters and spectra, metrics of a run, modal facts, the local-mode study,
study tables, the comparison with the paper, identification of the unknowns and the UQ."""
