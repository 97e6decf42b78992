# A benchmark as a contract: inputs and published outputs with tolerances, run by
# tests/physics/test_contracts.py (maglev_bridge.analysis.contracts). Every key is required.
name: Yang & Yau (1997), a sprung mass crossing a simple span
source: >-
  Yang, Y.B., Yau, J.D. (1997), Vehicle-bridge interaction element for dynamic analysis,
  J. Struct. Eng. 123(11):1512-1518; reference values computed independently (20 sine modes, an
  adaptive high-order integrator, relative tolerance 1e-11, g = 9.80665 m/s^2; a second
  recomputation agreed to 3e-5), ../shared/reference/benchmarks.md
structure:                      # simply supported, Euler-Bernoulli, undamped
  span: 25.0                    # m
  E: 2.87e+9                    # Pa
  I: 2.9                        # m^4
  mass: 2303.0                  # kg/m (f1 = pi / (2 L^2) sqrt(E I / m) = 4.78 Hz)
vehicle:
  type: sprung_mass
  mass: 5750.0                  # kg
  stiffness: 1.595e+6           # N/m (2.65 Hz on its spring)
  damping: 0.0                  # N s/m
g: 9.80665                      # m/s^2
speed_kmh: 100.0                # km/h: 27.78 m/s, over the span in 0.9 s
start: "the mass enters at x = 0 in static equilibrium on its spring"
reference:                      # quantity: value [SI], relative tolerance
  midspan_defl_max: {value: 2.40658e-3, rel: 0.01}          # m, downward
  midspan_defl_mass_at_midspan: {value: 2.01271e-3, rel: 0.01}   # m, downward, the mass at L/2
  midspan_defl_mass_leaving: {value: -1.6563e-4, rel: 0.01}  # m, downward (upward 0.166 mm), at L/v
  mass_acc_max: {value: 0.14794, rel: 0.01}                 # m/s^2, largest |acceleration|
  contact_force_max: {value: 57238.9, abs: 8.0}             # N: 1 % of its swing above the weight (56388.2 N)
  contact_force_min: {value: 55570.8, abs: 8.0}             # N: 1 % of its swing below the weight
