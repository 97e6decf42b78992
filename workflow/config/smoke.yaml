# Smoke configuration for tests and CI: merged over config.yaml (snakemake --configfile).
# Same models and cases; a lower modal cut-off and a coarser time step so every stage runs in
# seconds. Not for results: dt = 2.5e-4 s is off by up to 6 % on 80 Hz accelerations (README).
# It is the coarsest step the time-step guard accepts with the top of the identification's
# observer range (identification.unknowns.observer_omega; the guard asks
# omega dt <= sqrt(12 simulation.dt_guard.period_error)).
modal:
  f_max: 110.0                  # Hz; smoke only
  augmented_f_max: 200.0        # Hz; smoke only: below sqrt(12 period_error) / (2 pi dt), what the smoke dt resolves to 1 %
simulation:
  dt: 2.5e-4                    # s; smoke only
cases:
  A_100: {model: A, speed_kmh: 100.0}
  B_100: {model: B, speed_kmh: 100.0}
  A_100_L7.2: {model: A, speed_kmh: 100.0, local_wavelengths: [7.2]}   # global modes + the 7.2 m local pair
run: smoke
metrics:
  lowpass: [20.0, 50.0, 80.0]   # Hz; smoke only: a cut-off beyond the paper's, so every smoke run carries its rows
studies:
  speed_sweep:
    speeds_kmh: {start: 90.0, stop: 100.0, step: 10.0}   # km/h; smoke only: two speeds
