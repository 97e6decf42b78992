# Why a reported value is not reproduced, by id of reported.yaml, for each parameter set it
# differs on: `default` (the config's inferred values) and `identified` (the set fitted by rule
# identify, run as variants A_id / B_id). Each reason names the results file and the number that
# shows the mechanism; a number of ours is a placeholder filled in from the file that holds it
# (report.placeholders: {source.keys:format}, e.g. {modal.f1_A:.4f}), the paper's and the
# config's may be typed. The report prints the reason beside the row;
# tests/reproduction/test_comparison.py marks exactly these rows xfail(strict=True) for the
# listed sets: if a row starts to match, the test fails until its entry here is corrected.
f1_A_ge_B:
  sets: [default, identified]
  reason: >-
    results/metrics/modal.json: f1_A = {modal.f1_A:.4f} Hz < f1_B = {modal.f1_B:.4f} Hz with the
    paper's uz-only rail beds (they add the rail's small EI, derivations §3.4, and its sprung mass
    makes A marginally softer). results/studies/composite_action.csv switches the mechanism on:
    beds that also hold the rail longitudinally at a physical
    {values.reasons.composite.physical_range.0:.3g}-{values.reasons.composite.physical_range.1:.3g} N/m give f1_A - f1_B =
    {values.reasons.composite.f1_diff.min:+.3f} to {values.reasons.composite.f1_diff.max:+.3f} Hz (A >= B from
    {values.reasons.composite.a_ge_b_from:.3g} N/m up), at the cost of f1_A =
    {values.reasons.composite.f1.min:.2f}-{values.reasons.composite.f1.max:.2f} Hz and a bridge deflection
    {values.reasons.composite.drop_pct.bridge_defl_max.min:.1f}-{values.reasons.composite.drop_pct.bridge_defl_max.max:.1f} %
    smaller; the paper does not describe its fastening, so the default keeps uz-only beds.
first_local_mode:
  sets: [default, identified]
  reason: >-
    results/tables/modes_A.csv: the lowest mode with most of its kinetic energy in the F-rail is
    at {modal.first_local:.2f} Hz; the girders' pair of modes
    {values.reasons.rail_coupled_pair.modes.0}-{values.reasons.rail_coupled_pair.modes.1}
    ({values.reasons.rail_coupled_pair.freq_hz.0:.2f} / {values.reasons.rail_coupled_pair.freq_hz.1:.2f} Hz,
    {values.reasons.rail_coupled_pair.description}) carries
    {values.reasons.rail_coupled_pair.rail_share_pct.min:.0f}-{values.reasons.rail_coupled_pair.rail_share_pct.max:.0f} %
    rail energy (rail_energy_share). An Euler grillage puts that coupled pair near 58 Hz and a
    displacement criterion calls it local (derivations §7.2); Timoshenko shear, as in BEAM188,
    lowers it out of the band. The unknowns do not enter the modes.
local_band:
  sets: [default, identified]
  reason: >-
    results/metrics/modal.json: local modes below 100 Hz span
    {modal.local_band.0:.1f}-{modal.local_band.1:.1f} Hz. A beam on periodic supports has a pass
    band up to about the pinned-pinned frequency of one bay (near 100 Hz for the fitted EI/m,
    derivations §10): the short-wave end of ours lies there. The paper may mean that the local
    modes crowd into 55-75 Hz, which ours do.
local_6p0:
  sets: [default, identified]
  reason: >-
    results/metrics/modal.json: the mode nearest 6.0 m has a {modal.local.6.wavelength:.2f} m
    wavelength at {modal.local.6.freq:.2f} Hz. The curve f^2 = a + b kappa^4 of a beam on an
    elastic bed through our 7.2 m and 4.2 m modes ({modal.local.7.2.freq:.2f} and
    {modal.local.4.2.freq:.2f} Hz) puts 6.0 m at {values.reasons.dispersion.6.at_target_hz:.2f} Hz, and our mode
    lies {values.reasons.dispersion.6.mode_offset_pct:+.2f} % off that curve at its own wavelength; the
    paper's three points do not fit one curve (derivations §10).
rail_acc20_A:
  sets: [default, identified]
  reason: >-
    results/uq/bands.csv: over the unknowns' ranges the 5-95 % band is
    {bands.rail_acc20_A.spread.p05:.3f}-{bands.rail_acc20_A.spread.p95:.3f} m/s^2 with spread loads
    and {bands.rail_acc20_A.point.p05:.3f}-{bands.rail_acc20_A.point.p95:.3f} with point loads; both
    exclude the paper's 0.110. The 20 Hz F-rail response is the load front passing mid-span and
    the passing of the gaps between magnet rows (results/uq/indices.csv: magnet_length has total
    index {indices.rail_acc20_A.spread.magnet_length.ST:.2f} with spread and
    {indices.rail_acc20_A.point.magnet_length.ST:.2f} with point loads); shorter magnets raise the
    bridge's 80 Hz row, so the identified set ({identified.identified.magnet_length:.3f} m) gives
    {metrics.A_id_100.rail_acc20_max:.3f} against the default's {metrics.A_100.rail_acc20_max:.3f}
    (0.8 m, contiguous magnets).
bridge_acc80_A:
  sets: [default]
  reason: >-
    results/identification/design.csv: with the default spread load no design point reaches more
    than {values.reasons.design.spread.bridge_acc80_A.max:.3f} m/s^2 ({values.reasons.design.spread.n} stable samples over
    every other unknown's range; paper 0.147): spreading each force over its magnet filters out
    rail-bed passing (harmonic k of v / 1.2 m by sinc(pi k l_s / 1.2 m),
    tests/physics/test_load_model.py). Point forces, as eq. (7) is printed, reach it: the
    identified set gives {metrics.A_id_100.bridge_acc80_max:.3f} (results/metrics/A_id_100.json).
bridge_acc80_B:
  sets: [default, identified]
  reason: >-
    results/uq/bands.csv: the 5-95 % band over the unknowns is
    {bands.bridge_acc80_B.spread.p05:.3f}-{bands.bridge_acc80_B.spread.p95:.3f} m/s^2 with spread
    loads and {bands.bridge_acc80_B.point.p05:.3f}-{bands.bridge_acc80_B.point.p95:.3f} with point
    loads; both exclude the paper's 0.048; in results/identification/design.csv no sample exceeds
    {values.reasons.design.point.bridge_acc80_B.max:.3f} (point) or {values.reasons.design.spread.bridge_acc80_B.max:.3f}
    (spread). Model B on a smooth guideway has no source above 20 Hz but the magnets' passing over
    the girder, which neither load model makes strong (derivations §10).
rail_acc80_A:
  sets: [default]
  reason: >-
    results/identification/design.csv: with the spread load the F-rail's 80 Hz acceleration stays
    within {values.reasons.design.spread.rail_acc80_A.min:.2f}-{values.reasons.design.spread.rail_acc80_A.max:.2f} m/s^2
    over {values.reasons.design.spread.n} stable samples (paper 1.225), for the same sinc filtering as
    bridge_acc80_A; the identified point-load set gives {metrics.A_id_100.rail_acc80_max:.3f}
    (results/metrics/A_id_100.json).
force_55_75_A:
  sets: [default, identified]
  reason: >-
    results/metrics/A_100.json: force_local_prominence = {metrics.A_100.force_local_prominence:.2f}
    (spread) and results/metrics/A_id_100.json: {metrics.A_id_100.force_local_prominence:.2f}
    (point), under the 3x criterion of a distinct peak; point loads raise the suspension force's
    55-75 Hz content ({metrics.A_100.force_local_amp:.2f} -> {metrics.A_id_100.force_local_amp:.1f} N)
    but raise its neighbourhood more (fastener passing at v / 1.2 m and its harmonics). In
    results/uq/bands.csv the relation holds in {bands.force_55_75_A.spread.holds_share:.1f %} of the
    {bands.force_55_75_A.spread.n_runs} spread runs and {bands.force_55_75_A.point.holds_share:.1f %}
    of the {bands.force_55_75_A.point.n_runs} point runs. (Before the line-end fix the row matched
    on a peak that was the rail-end artifact, measured by hand in the round that fixed it,
    CHANGELOG.md; no results file of this version holds it.)
force_high_peak_order:
  sets: [default]
  reason: >-
    Default (spread): the single kept local mode is driven almost only quasi-statically at
    v/lambda, so the high-band force peaks are {metrics.A_100_L7.2.force_local_amp:.2f} N (7.2 m)
    and {metrics.A_100_L4.2.force_local_amp:.2f} N (4.2 m): they do not grow as the wavelength falls
    (results/metrics/A_100_L7.2.json, A_100_L4.2.json, force_local_amp). With point forces they
    do: the identified set gives {metrics.A_id_100_L7.2.force_local_amp:.1f} /
    {metrics.A_id_100_L6.0.force_local_amp:.1f} / {metrics.A_id_100_L4.2.force_local_amp:.1f} N for
    7.2 / 6.0 / 4.2 m (results/metrics/A_id_100_L*.json), and the row matches there.
