# A structure of your own, as config (README "Adding a structure"): a single-track girder
# continuous over two 30 m spans (a middle bearing), the paper's box section and F-rail.
structures:
  continuous_2x30:
    girder_lines_y: [0.0]           # m; one girder line: one track
    spans: [60.0]                   # m; one girder ...
    bearings_x: [0.0, 30.0, 60.0]   # m; ... on three bearings: continuous over two spans
    girder_dx: 0.2                  # m
    output: {span: 0, line: 0, x: 15.0}   # m; the first span's centre
models:
  cont2x30: {structure: continuous_2x30, track: f_rail}
cases:
  cont2x30_100: {model: cont2x30, speed_kmh: 100.0}
