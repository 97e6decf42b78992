# Which keys and columns each result file holds. Every name is a row of maglev_bridge.quantities
# (unit, sign, meaning, label: declared once there). Rule `outputs` writes results/README.md
# from both; tests/workflow/test_outputs.py fails when a result file holds a key or column not
# listed for it. `run metrics` stands for the keys of one run (quantities.RUN, for the config's
# metrics.lowpass cut-offs and bands), `study columns` for the run columns of every study table
# (quantities.STUDY_COLUMNS), `reported row ids` for one column per row of paper/reported.yaml.

files:
  results/metrics/{case}.json: [run metrics]
  results/metrics/modal.json: [f1_A, f1_B, elements_A, elements_B, first_local, local_band,
    n_local_below, band_below, global_in_55_75, local]
  results/metrics/local_modes.json: [speed, cutoff, wavelengths, modes, freq, wavelength,
    excitation_freq_nominal, excitation_freq, rail_acc_peak_freq, rail_acc_peak_amp,
    rail_acc_max_entering, rail_acc_max_covering, rail_acc_max_leaving, load_max_entering,
    load_max_covering, load_max_leaving]
  results/studies/speed_sweep.csv: [case, model, speed_kmh, study columns, static_defl, daf]
  results/studies/irregularity.csv: [case, model, speed_kmh, study columns, seed]
  results/studies/composite_action.csv: [variant, bed_longitudinal_stiffness, physical, case, f1,
    f1_reference, f1_diff, local_min_hz, n_local_below_100, axial_min_hz, bridge_defl_max,
    bridge_acc80_max, rail_acc80_max, force_std, bridge_defl_max_rel, bridge_acc80_max_rel,
    rail_acc80_max_rel, force_std_rel]
  results/studies/track_parameters.csv: [variant, k_support, support_spacing, case, local_min_hz,
    local_median_hz, n_local_below_100, rail_local_share, rail_local_defl_max, bridge_acc80_max,
    bridge_acc_local_amp, rail_acc80_max, force_local_amp]
  results/studies/viaduct.csv: [case, model, speed_kmh, n_spans, span_m, rail_ends, study columns,
    static_defl, daf]
  results/studies/vehicles.csv: [case, model, speed_kmh, vehicle, study columns]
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
  results/identification/design.csv: [source, sample, load_model, fastener_damping, zeta, f_anchor,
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
