"""Floor 1, the structure: beam and spring elements, assembly, the structure description (girders,
diaphragms, rails, fasteners, supports), modal extraction and classification, line shapes and the
modal track the train sees."""
