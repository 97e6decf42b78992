"""Floor 5, the pipeline: config, guards, case expansion, file I/O and one stage module per rule
family (paths and config sections in, files out)."""
