# A benchmark as a contract: inputs and reference outputs with tolerances, run by
# tests/physics/test_contracts.py (maglev_bridge.analysis.contracts). Every key is required.
name: Yang & Yau (1997) span, a damped two-axle car crossing it
source: >-
  The span and vehicle of Yang, Y.B., Yau, J.D. (1997), J. Struct. Eng. 123(11):1512-1518, as a
  two-axle car (the variant of Yang, Yau & Wu, Vehicle-Bridge Interaction Dynamics, World
  Scientific, 2004, ch. 2; here 4 m axles, radius of gyration 1.5 m, dashpots added: assumed).
  Reference values from an independent solution sharing no code with the project (20 sine
  modes, exact contact kinematics, scipy DOP853 at rtol 1e-10:
  tests/physics/test_contracts.py sine_series_reference, which re-derives them to 6 digits;
  40 modes move them by at most 1.1e-5)
structure:                      # simply supported, Euler-Bernoulli, undamped
  span: 25.0                    # m
  E: 2.87e+9                    # Pa
  I: 2.9                        # m^4
  mass: 2303.0                  # kg/m
vehicle:
  type: sprung_mass
  mass: 5750.0                  # kg
  stiffness: 1.595e+6           # N/m, per axle
  damping: 5.0e+4               # N s/m, per axle (assumed: the heave mode 12 % damped)
  axle_spacing: 4.0             # m (assumed)
  pitch_inertia: 12937.5        # kg m^2: 5750 kg x (1.5 m)^2 (assumed radius of gyration)
g: 9.80665                      # m/s^2
speed_kmh: 100.0                # km/h
start: "the front axle enters at x = 0, the car in static equilibrium on its springs"
reference:                      # quantity: value [SI], tolerance; x: the front axle's position
  midspan_defl_max: {value: 2.22009e-3, rel: 0.01}          # m, downward
  midspan_defl_mass_at_midspan: {value: 2.00074e-3, rel: 0.01}   # m, downward, front axle at L/2
  midspan_defl_mass_leaving: {value: 4.99590e-4, rel: 0.01}  # m, downward, front axle at L
  mass_acc_max: {value: 0.132414, rel: 0.01}                # m/s^2, largest |heave acceleration|
  contact_force_max: {value: 28615.1, abs: 4.0}             # N, front axle: 1 % of its swing above the weight (28194.1 N)
  contact_force_min: {value: 27892.1, abs: 3.0}             # N, front axle: 1 % of its swing below the weight
