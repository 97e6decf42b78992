# What every key of results/metrics/*.json and every column of the result tables means, with its
# unit (SI unless the name says otherwise: *_hz, *_kmh, *_m). Rule `outputs` writes
# results/README.md from this file; tests/workflow/test_outputs.py fails when a result file holds
# a key or column that is not listed here. Metric names are built as
# <line>_<what>: line = bridge (the loaded girder at the structure's output point: mid-span of
# the paper's bridge) or rail (the F-rail above it, models with the F-rail);
# the bands are those of config metrics.acc_bands / force_bands.

quantities:
  # identity of a run
  case: [-, "case name (<model>_<speed_kmh>[_<variant>])"]
  model: [-, "model (an entry of config models) or a study/identified variant"]
  speed: [m/s, "train speed"]
  speed_kmh: [km/h, "train speed"]
  dt: [s, "time step of the stored history"]
  seed: [-, "random-profile seed (empty: smooth guideway)"]
  irregularity_seed: [-, "random-profile seed of a convergence trial (empty: smooth guideway)"]
  grid_step: [m, "table step of the magnet-averaged irregularity profile (empty: smooth guideway)"]
  variant: [-, "model variant of a track-parameter row"]
  n_spans: [-, "girders in sequence of the model's structure"]
  span_m: [m, "length of the structure's first girder"]
  rail_ends: [-, "the F-rail's ends (config track.rail_ends: free or continuous; empty without F-rail)"]
  # deflections (downward positive, maxima over the passage)
  bridge_defl_max: [m, "max mid-span bridge deflection"]
  rail_defl_max: [m, "max mid-span F-rail deflection (model A)"]
  rail_local_defl_max: [m, "max F-rail minus bridge deflection at mid-span (model A)"]
  rail_local_share: [-, "rail_local_defl_max / rail_defl_max"]
  static_defl: [m, "static deflection at the output point under the uniform train load (FE)"]
  daf: [-, "dynamic amplification: bridge_defl_max / static_defl"]
  # accelerations after the zero-phase 4th-order Butterworth low-pass of config metrics.lowpass
  bridge_acc20_max: [m/s^2, "max absolute bridge acceleration after the 20 Hz low-pass"]
  bridge_acc80_max: [m/s^2, "max absolute bridge acceleration after the 80 Hz low-pass"]
  rail_acc20_max: [m/s^2, "max absolute F-rail acceleration after the 20 Hz low-pass"]
  rail_acc80_max: [m/s^2, "max absolute F-rail acceleration after the 80 Hz low-pass"]
  # spectral peaks of the unfiltered accelerations in the acc_bands (fundamental 2-20 Hz, local 55-75 Hz)
  bridge_acc_fundamental_freq: [Hz, "bridge acceleration spectrum: peak frequency in the fundamental band"]
  bridge_acc_fundamental_amp: [m/s^2, "bridge acceleration spectrum: peak amplitude in the fundamental band"]
  bridge_acc_fundamental_prominence: [-, "that peak over the median of its neighbouring bands"]
  bridge_acc_local_freq: [Hz, "bridge acceleration spectrum: peak frequency in the local band"]
  bridge_acc_local_amp: [m/s^2, "bridge acceleration spectrum: peak amplitude in the local band"]
  bridge_acc_local_prominence: [-, "that peak over the median of its neighbouring bands"]
  rail_acc_fundamental_freq: [Hz, "F-rail acceleration spectrum: peak frequency in the fundamental band"]
  rail_acc_fundamental_amp: [m/s^2, "F-rail acceleration spectrum: peak amplitude in the fundamental band"]
  rail_acc_fundamental_prominence: [-, "that peak over the median of its neighbouring bands"]
  rail_acc_local_freq: [Hz, "F-rail acceleration spectrum: peak frequency in the local band"]
  rail_acc_local_amp: [m/s^2, "F-rail acceleration spectrum: peak amplitude in the local band"]
  rail_acc_local_prominence: [-, "that peak over the median of its neighbouring bands"]
  bridge_acc_end_share: [-, "bridge acceleration: largest |value| over the record's last period of its fundamental-band peak, over its largest |value| (0: the record ends at rest, as the spectra assume)"]
  rail_acc_end_share: [-, "F-rail acceleration: the same share at the record's end"]
  # suspension force and gap: force point 0, the rear magnet pair of the leading module (the
  # paper does not say which point its Figs. 11, 12 and 16 show), unless *_front or *_all
  force_std: [N, "standard deviation of the force of point 0 (leading module, rear pair)"]
  gap_std: [m, "standard deviation of the gap of point 0 (leading module, rear pair)"]
  force_range: [N, "max - min of the force of point 0"]
  gap_range: [m, "max - min of the gap of point 0"]
  force_std_front: [N, "standard deviation of the force of the leading module's front pair"]
  gap_std_front: [m, "standard deviation of the gap of the leading module's front pair"]
  force_range_front: [N, "max - min of the force of the leading module's front pair"]
  gap_range_front: [m, "max - min of the gap of the leading module's front pair"]
  force_std_all: [N, "standard deviation of the force over every point"]
  gap_std_all: [m, "standard deviation of the gap over every point"]
  force_mean: [N, "mean force over every point and step"]
  gap_mean: [m, "mean gap over every point and step"]
  force_rated: [N, "static (rated) force per point"]
  gap_rated: [m, "rated gap c0"]
  force_low_freq: [Hz, "force spectrum (deviation from rated): peak frequency in the low band (0.5-5 Hz)"]
  force_low_amp: [N, "force spectrum: peak amplitude in the low band"]
  force_low_prominence: [-, "that peak over the median of its neighbouring bands"]
  force_frame_freq: [Hz, "force spectrum: peak frequency in the frame band (5-20 Hz)"]
  force_frame_amp: [N, "force spectrum: peak amplitude in the frame band"]
  force_frame_prominence: [-, "that peak over the median of its neighbouring bands"]
  force_local_freq: [Hz, "force spectrum: peak frequency in the local band (55-75 Hz)"]
  force_local_amp: [N, "force spectrum: peak amplitude in the local band"]
  force_local_prominence: [-, "that peak over the median of its neighbouring bands"]
  force_end_share: [-, "force of point 0: largest deviation from the rated force over the record's last period of its low-band peak, over its largest deviation"]
  end_share_warnings: [-, "the *_end_share keys above config metrics.ringing_limit: spectra of a record cut while ringing (their amplitudes hold for this record length only)"]
  # modal facts (results/metrics/modal.json)
  f1_A: [Hz, "fundamental frequency of model A"]
  f1_B: [Hz, "fundamental frequency of model B"]
  elements_A: [-, "elements of FE model A (beams + springs)"]
  elements_B: [-, "elements of FE model B"]
  first_local: [Hz, "lowest local F-rail mode below band_below"]
  local_band: [Hz, "[lowest, highest] local mode below band_below"]
  n_local_below: [-, "number of local modes below band_below"]
  band_below: [Hz, "upper limit of the local-mode statistics (Fig. 6: 100 Hz)"]
  global_in_55_75: [Hz, "frequencies of global modes inside 55-75 Hz (empty: none)"]
  local: [-, "per target wavelength [m]: freq [Hz] and wavelength [m] of the nearest local mode"]
  # local-mode study (results/metrics/local_modes.json; per wavelength under `wavelengths`)
  cutoff: [Hz, "low-pass applied to the single-mode histories"]
  wavelengths: [-, "per target wavelength [m]: the quantities below"]
  modes: [-, "indices of the local mode pair in the modal basis"]
  freq: [Hz, "frequencies of the local mode pair"]
  wavelength: [m, "wavelength of the local mode"]
  excitation_freq_nominal: [Hz, "v / target wavelength (eq. 10)"]
  excitation_freq: [Hz, "v / mode wavelength (eq. 10)"]
  rail_acc_peak_freq: [Hz, "peak of the mode pair's F-rail acceleration spectrum"]
  rail_acc_peak_amp: [m/s^2, "its amplitude"]
  rail_acc_max_entering: [m/s^2, "max absolute F-rail acceleration of the pair while the train enters"]
  rail_acc_max_covering: [m/s^2, "... while it covers the span"]
  rail_acc_max_leaving: [m/s^2, "... while it leaves"]
  load_max_entering: [N/kg^0.5, "max absolute generalised load of the mode while the train enters"]
  load_max_covering: [N/kg^0.5, "... while it covers the span"]
  load_max_leaving: [N/kg^0.5, "... while it leaves"]
  # track-parameter study
  k_support: [N/m, "fastener stiffness per rail bed per track"]
  bed_longitudinal_stiffness: [N/m, "longitudinal spring per rail bed per track at the rail axis"]
  physical: [-, "the stiffness lies in the study's physical range"]
  f1: [Hz, "first natural frequency of the variant"]
  f1_reference: [Hz, "first natural frequency of the reference model"]
  f1_diff: [Hz, "f1 minus f1_reference"]
  axial_min_hz: [Hz, "lowest axial mode (empty with uz-only beds)"]
  bridge_defl_max_rel: [-, "bridge_defl_max relative to uz-only beds, minus 1"]
  bridge_acc80_max_rel: [-, "bridge_acc80_max relative to uz-only beds, minus 1"]
  rail_acc80_max_rel: [-, "rail_acc80_max relative to uz-only beds, minus 1"]
  force_std_rel: [-, "force_std relative to uz-only beds, minus 1"]
  support_spacing: [m, "rail-bed spacing"]
  local_min_hz: [Hz, "lowest local mode below 100 Hz"]
  local_median_hz: [Hz, "median local mode below 100 Hz"]
  n_local_below_100: [-, "number of local modes below 100 Hz"]
  # convergence study
  set: [-, "parameter set (default or identified)"]
  f_max: [Hz, "modal cut-off"]
  n_modes: [-, "modes kept"]
  pseudo_modes: [-, "pseudo-modes kept as modal co-ordinates after the modes (modal.truncation: augmented)"]
  study: [-, "what the convergence row varies: dt, shape_step or cut-off"]
  truncation: [-, "modes above the cut-off: none, static (residual flexibility) or augmented (and pseudo-modes; config modal.truncation)"]
  shape_step: [m, "tabulation step of the magnet-seen shapes (config simulation.shape_step)"]
  # comparison with the paper (results/paper/comparison.csv, results/identification/fit.csv)
  id: [-, "row id of paper/reported.yaml"]
  quantity: [-, "what the paper reports"]
  where: [-, "where in the paper"]
  unit: [-, "unit of paper / reproduced"]
  paper: [row unit, "the paper's value"]
  reproduced: [row unit, "ours on the default set"]
  default: [row unit, "ours on the default set"]
  rel_error: [-, "(reproduced - paper) / paper"]
  rel_error_default: [-, "(default - paper) / paper"]
  tolerance: [-, "the tolerance the row is judged with"]
  tolerance_rel: [-, "relative tolerance of the row"]
  status: [-, "match / differs on the default set"]
  identified: [row unit, "ours on the identified set"]
  rel_error_identified: [-, "(identified - paper) / paper"]
  status_identified: [-, "match / differs on the identified set"]
  p05: [row unit, "5 % quantile over the UQ samples"]
  p50: [row unit, "median over the UQ samples"]
  p95: [row unit, "95 % quantile over the UQ samples"]
  inside: [-, "the paper's value lies in [p05, p95]"]
  holds_share: [-, "share of UQ samples in which an ordering or presence row holds"]
  n_runs: [-, "stable UQ samples behind the band"]
  band_flag: [-, "where the default set's status and the band disagree: a match with the paper outside the band, or the reverse"]
  band_flag_identified: [-, "the same for the identified set's status"]
  # UQ and identification samples: the unknowns, then one column per reported row id
  sample: [-, "sample index"]
  load_model: [-, "point or spread (electromagnet.load_model)"]
  fastener_damping: [N s/m, "rail-pad dashpot per rail bed per track"]
  zeta: [-, "Rayleigh damping ratio at both anchors"]
  f_anchor: [Hz, "upper Rayleigh anchor frequency"]
  magnet_length: [m, "magnet length l_s"]
  observer_omega: [rad/s, "observer bandwidth"]
  girder_timoshenko: [-, "share of the girders' shear flexibility and rotary inertia (0 = Euler-Bernoulli)"]
  rail_timoshenko: [-, "share of the F-rail's shear flexibility and rotary inertia (0 = Euler-Bernoulli)"]
  stable: [-, "the coupled system of the sample is stable (else its row is empty)"]
  misfit: [-, "sum of squared relative errors over the fitted rows"]
  objective: [-, "misfit plus the prior penalty"]
  unknown: [-, "name of an unknown"]
  part: [-, "part of an unknown's range (or a choice) in its misfit profile"]
  least_misfit: [-, "least fit misfit of the design's points in that part"]
  points: [-, "design points in that part"]
  consistent: [-, "a point in that part comes within 1 of the best misfit (one fit row at its tolerance edge)"]
  verdict: [-, "determined (one consistent part), or not determined by the fit rows"]
  S1: [-, "first-order Sobol' index (of the row's logarithm where the row is positive)"]
  S1_lo: [-, "lower end of its 95 % bootstrap interval"]
  S1_hi: [-, "upper end of its 95 % bootstrap interval"]
  ST: [-, "total Sobol' index"]
  ST_lo: [-, "lower end of its 95 % bootstrap interval"]
  ST_hi: [-, "upper end of its 95 % bootstrap interval"]
  refused_runs: [-, "samples refused as unstable"]
  scenario: [-, "combination of the categorical unknowns' choices (the load model)"]
  order: [-, "total order of the polynomial chaos (least leave-one-out error)"]
  terms: [-, "terms of the expansion"]
  runs: [-, "stable runs the expansion is fitted to"]
  log: [-, "the expansion is fitted to the logarithm of the row"]
  cv_error: [-, "held-out mean squared error over the row's variance (1 - Q^2)"]
  dominant: [-, "unknown with the largest total index"]
  dominant_ST: [-, "its total index"]
  dominant_half_width: [-, "half-width of its total index's 95 % bootstrap interval"]
  converged: [-, "that half-width is within 0.05"]
  reported row ids: [row unit, "one column per id of paper/reported.yaml (bridge_defl_A, ...), in the row's unit"]
  # modes and paper tables
  mode: [-, "mode number (1-based)"]
  freq_hz: [Hz, "natural frequency"]
  kind: [-, "local (F-rail), global (bridge) or axial (along x, with composite beds only)"]
  wavelength_m: [m, "wavelength of a local mode"]
  rail_energy_share: [-, "share of the mode's kinetic energy in the F-rail lines"]
  description: [-, "what the mode looks like"]
  mode_type: [-, "overall or local F-rail (Table 2)"]
  parameter: [-, "config key (Table 1)"]
  value: [-, "its value, SI"]
  source: [-, "published, inferred, assumed or identified (parameter tables); the design a UQ sample belongs to, uq or identification (samples.csv)"]
  reason: [-, "why that value"]

files:
  results/metrics/{case}.json: [case, model, speed, dt, bridge_defl_max, bridge_acc20_max, bridge_acc80_max,
    bridge_acc_fundamental_freq, bridge_acc_fundamental_amp, bridge_acc_fundamental_prominence,
    bridge_acc_local_freq, bridge_acc_local_amp, bridge_acc_local_prominence, rail_defl_max,
    rail_acc20_max, rail_acc80_max, rail_acc_fundamental_freq, rail_acc_fundamental_amp,
    rail_acc_fundamental_prominence, rail_acc_local_freq, rail_acc_local_amp,
    rail_acc_local_prominence, bridge_acc_end_share, rail_acc_end_share, rail_local_defl_max, rail_local_share, force_std, gap_std,
    force_range, gap_range, force_std_front, gap_std_front, force_range_front, gap_range_front,
    force_std_all, gap_std_all, force_mean, gap_mean, force_rated,
    gap_rated, force_low_freq, force_low_amp, force_low_prominence, force_frame_freq,
    force_frame_amp, force_frame_prominence, force_local_freq, force_local_amp,
    force_local_prominence, force_end_share, end_share_warnings]
  results/metrics/modal.json: [f1_A, f1_B, elements_A, elements_B, first_local, local_band,
    n_local_below, band_below, global_in_55_75, local]
  results/metrics/local_modes.json: [speed, cutoff, wavelengths, modes, freq, wavelength,
    excitation_freq_nominal, excitation_freq, rail_acc_peak_freq, rail_acc_peak_amp,
    rail_acc_max_entering, rail_acc_max_covering, rail_acc_max_leaving, load_max_entering,
    load_max_covering, load_max_leaving]
  results/studies/speed_sweep.csv: [case, model, speed_kmh, bridge_defl_max, static_defl, daf,
    bridge_acc20_max, bridge_acc80_max, rail_acc20_max, rail_acc80_max, rail_local_defl_max,
    force_std, gap_std, force_local_amp, bridge_acc_local_amp]
  results/studies/irregularity.csv: [case, model, speed_kmh, bridge_defl_max, bridge_acc20_max,
    bridge_acc80_max, rail_acc20_max, rail_acc80_max, rail_local_defl_max, force_std, gap_std,
    force_local_amp, bridge_acc_local_amp, seed]
  results/studies/composite_action.csv: [variant, bed_longitudinal_stiffness, physical, case, f1,
    f1_reference, f1_diff, local_min_hz, n_local_below_100, axial_min_hz, bridge_defl_max,
    bridge_acc80_max, rail_acc80_max, force_std, bridge_defl_max_rel, bridge_acc80_max_rel,
    rail_acc80_max_rel, force_std_rel]
  results/studies/track_parameters.csv: [variant, k_support, support_spacing, case, local_min_hz,
    local_median_hz, n_local_below_100, rail_local_share, rail_local_defl_max, bridge_acc80_max,
    bridge_acc_local_amp, rail_acc80_max, force_local_amp]
  results/studies/viaduct.csv: [case, model, speed_kmh, n_spans, span_m, rail_ends, bridge_defl_max,
    static_defl, daf, bridge_acc20_max, bridge_acc80_max, rail_acc20_max, rail_acc80_max,
    rail_local_defl_max, force_std, gap_std, force_local_amp, bridge_acc_local_amp]
  results/studies/convergence.csv: [set, model, study, dt, f_max, truncation, shape_step,
    irregularity_seed, grid_step, n_modes, pseudo_modes, bridge_acc80_max, rail_acc80_max, bridge_defl_max,
    force_std, force_low_amp, force_local_amp]
  results/paper/comparison.csv: [id, quantity, where, unit, paper, reproduced, rel_error, tolerance,
    status, identified, rel_error_identified, status_identified]
  results/uq/bands.csv: [id, scenario, p05, p50, p95, paper, inside, holds_share, n_runs, status,
    band_flag, status_identified, band_flag_identified]
  results/uq/indices.csv: [id, scenario, unknown, S1, S1_lo, S1_hi, ST, ST_lo, ST_hi]
  results/uq/surrogates.csv: [id, scenario, order, terms, runs, refused_runs, log, cv_error,
    dominant, dominant_ST, dominant_half_width, converged]
  results/uq/samples.csv: [sample, scenario, load_model, fastener_damping, zeta, f_anchor,
    magnet_length, observer_omega, girder_timoshenko, rail_timoshenko, stable, reported row ids,
    source]
  results/identification/design.csv: [sample, load_model, fastener_damping, zeta, f_anchor,
    magnet_length, observer_omega, girder_timoshenko, rail_timoshenko, misfit, stable,
    reported row ids, objective]
  results/identification/identifiability.csv: [unknown, identified, part, least_misfit, points,
    consistent, verdict]
  results/identification/refinement.csv: [load_model, fastener_damping, zeta, f_anchor,
    magnet_length, observer_omega, girder_timoshenko, rail_timoshenko, misfit, stable,
    reported row ids]
  results/identification/fit.csv: [id, paper, default, identified, rel_error_default,
    rel_error_identified, tolerance_rel]
  results/tables/modes_{model}.csv: [mode, freq_hz, kind, wavelength_m, rail_energy_share, description]
  results/tables/table1.csv: [parameter, value, unit, source, reason]
  results/tables/table2.csv: [model, mode_type, mode, description, freq_hz, wavelength_m]
