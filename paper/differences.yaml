# Why a reported value is not reproduced, by id of reported.yaml, for each parameter set it
# differs on: `default` (the config's inferred values) and `identified` (the set fitted by rule
# identify, run as variants A_id / B_id). Each reason names the results file and the number that
# shows the mechanism. The report prints the reason beside the row; tests/reproduction/test_comparison.py marks
# exactly these rows xfail(strict=True) for the listed sets: if a row starts to match, the test
# fails until its entry here is corrected.
f1_A_ge_B:
  sets: [default, identified]
  reason: >-
    results/metrics/modal.json: f1_A = 7.0030 Hz < f1_B = 7.0047 Hz with the paper's uz-only
    rail beds (they add the rail's EI, 6e-5 of the girder's, and its sprung mass makes A
    marginally softer). results/studies/composite_action.csv switches the mechanism on: beds
    that also hold the rail longitudinally at a physical 1.2e7-1.44e8 N/m give f1_A - f1_B =
    +0.063 to +0.248 Hz (A >= B from 3e6 N/m up), at the cost of f1_A = 7.07-7.25 Hz and a
    bridge deflection 1.6-6.0 % smaller; the paper does not describe its fastening, so the
    default keeps uz-only beds.
first_local_mode:
  sets: [default, identified]
  reason: >-
    results/tables/modes_A.csv: the lowest mode with most of its kinetic energy in the F-rail is
    at 64.25 Hz; the girders' 3rd bending pair (modes 7-8, 50.92 / 51.84 Hz) carries 22-25 %
    rail energy (rail_energy_share). An Euler grillage puts that coupled pair near 58 Hz and a
    displacement criterion calls it local (derivations §7.2); Timoshenko shear, as in BEAM188, lowers it
    out of the band. The unknowns do not enter the modes.
local_band:
  sets: [default, identified]
  reason: >-
    results/metrics/modal.json: local modes below 100 Hz span 64.2-98.0 Hz. A beam on periodic
    supports has a pass band up to about the pinned-pinned frequency of one bay (~100 Hz for the
    fitted EI/m): its short-wave end lies at 77-98 Hz (derivations §10). The paper may mean that the local
    modes crowd into 55-75 Hz, which ours do.
local_6p0:
  sets: [default, identified]
  reason: >-
    results/metrics/modal.json: the mode nearest 6.0 m has a 6.28 m wavelength at 67.42 Hz. The
    7.2 m and 4.2 m modes (66.74, 73.84 Hz) lie on one beam-on-periodic-supports dispersion curve
    within 0.7 %; the paper's three points do not fit one curve (derivations §10).
rail_acc20_A:
  sets: [default, identified]
  reason: >-
    results/uq/bands.csv: over the unknowns' ranges the 5-95 % band is 0.217-0.267 m/s^2 with
    spread loads and 0.249-0.291 with point loads; both exclude the paper's 0.110. The 20 Hz
    F-rail response is the load front passing mid-span and the passing of the gaps between magnet
    rows (results/uq/indices.csv: magnet_length has total index 0.98-0.99 under either load model);
    shorter magnets raise the bridge's 80 Hz row,
    so the identified set (0.746 m) gives 0.263 against the default's 0.214 (0.8 m, contiguous
    magnets).
bridge_acc80_A:
  sets: [default]
  reason: >-
    results/identification/design.csv: with the default spread load no design point reaches more
    than 0.037 m/s^2 (32 samples over every other unknown's range; paper 0.147): spreading each
    force over 0.7-0.8 m filters out rail-bed passing (harmonic k of v / 1.2 m by
    sinc(pi k l_s / 1.2 m), tests/test_load_model.py). Point forces, as eq. (7) is printed, reach
    it: the identified set gives 0.132 (results/paper/comparison.csv, identified).
bridge_acc80_B:
  sets: [default, identified]
  reason: >-
    results/uq/bands.csv: the 5-95 % band over the unknowns is 0.020-0.023 m/s^2 with spread loads
    and 0.024-0.029 with point loads; both exclude the paper's 0.048; in results/identification/design.csv no sample exceeds 0.031. Model B on a
    smooth guideway has no source above 20 Hz but the magnets' passing over the girder, which
    neither load model makes strong (derivations §10).
rail_acc80_A:
  sets: [default]
  reason: >-
    results/identification/design.csv: with the spread load the F-rail's 80 Hz acceleration stays
    within 0.22-0.42 m/s^2 over 32 samples (paper 1.225), for the same sinc filtering as
    bridge_acc80_A; the identified point-load set gives 1.23 (results/paper/comparison.csv).
force_55_75_A:
  sets: [default, identified]
  reason: >-
    results/metrics/A_100.json: force_local_prominence = 2.92 (spread) and
    results/metrics/A_id_100.json: 2.49 (point), under the 3x criterion of a distinct peak; point
    loads raise the suspension force's 55-75 Hz content (0.87 -> 18.1 N) but raise its
    neighbourhood more (fastener passing, v / 1.2 m = 23.1 Hz, and its harmonics). In
    results/uq/bands.csv the relation holds in 37.5 % of the 96 spread runs and 5.2 % of the 96
    point runs.
    (Before the line-end fix the row matched on a 41 N peak that was the rail-end artifact,
    measured by hand in the round that fixed it, CHANGELOG.md; no results file of this version
    holds it.)
force_high_peak_order:
  sets: [default]
  reason: >-
    Default (spread): the single kept local mode is driven almost only quasi-statically at
    v/lambda, so the high-band force peaks are 0.27 N (7.2 m) and 0.21 N (4.2 m): they do not
    grow as the wavelength falls (results/metrics/A_100_L7.2.json, A_100_L4.2.json,
    force_local_amp). With point forces they do: the identified set gives 4.9 / 5.1 / 9.0 N for
    7.2 / 6.0 / 4.2 m (results/metrics/A_id_100_L*.json), and the row matches there.
